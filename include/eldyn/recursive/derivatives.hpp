// The derivatives of the dynamics on the recursive path (docs/derivatives.md), for MPC, iLQR /
// DDP and trajectory optimisation:
//
//   inverse dynamics  tau = M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) - sum J_i^T F_i
//                     dtau/dq, dtau/dqd (n x n) and dtau/dqdd = M
//   forward dynamics  qdd = M^-1 (tau - C qd - g - tau_f + sum J_i^T F_i)
//                     dqdd/dq = -M^-1 dtau/dq, dqdd/dqd = -M^-1 dtau/dqd at that qdd,
//                     dqdd/dtau = M^-1
//
// In O(n^2) (src/recursive/derivatives.cpp): in the root frame, turning joint k moves its whole
// subtree rigidly except for the motion of k's parent, so each body force's derivative is its
// rotation by S_k less two terms, psi_k = S_k x v_parent(k) and alpha_k = S_k x a_parent(k) -
// psi_k x v_parent(k), acting through the subtree's composite inertia IC, its rate ICdot and
// momentum hC:
//   k ancestor of j (or j):  dtau_j/dq_k  = -(IC_j S_j) . alpha_k - (D_j^T S_j) . psi_k
//                            dtau_j/dqd_k = (D_j^T S_j) . S_k - 2 (IC_j S_j) . psi_k
//   j strict ancestor of k:  dtau_j/dq_k  = S_j . (S_k x* F_k - IC_k alpha_k - D_k psi_k)
//                            dtau_j/dqd_k = S_j . (D_k S_k - 2 IC_k psi_k)
// with D x = ICdot x + x x* hC and F_k the subtree's net force (Carpentier & Mansard 2018 reach
// the same terms). For the lecture's C, dtau/dqd = 2 C + dtau_f/dqd exactly (the Christoffel
// symbols are symmetric in their first two indices).
//
// The external wrenches (fixed in the root frame, at points fixed in their bodies) are
// included; so are the rotor inertias (in M) and friction: the viscous term's b_i on the
// diagonal of dtau/dqd; the Coulomb term's derivative is zero away from qd_i = 0 and taken as
// zero there (the step has none; the simulator's regularised law has its own,
// friction_torque_derivative in friction.hpp). Mimic joints: the derivatives in the
// coordinates, G^T (d/dq_b) G.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::recursive {

/// data.dtau_dq, data.dtau_dqd (n x n), data.M (= dtau/dqdd) and data.tau of inverse dynamics
/// at (q, qd, qdd) with the external wrenches. O(n^2), allocation-free.
ELDYN_API void inverse_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& qdd,
                                            std::span<const ExternalWrench> wrenches = {});

/// data.dqdd_dq, data.dqdd_dqd (n x n), data.Minv (= dqdd/dtau) and data.qdd of forward
/// dynamics at (q, qd, tau) with the external wrenches; data.dtau_dq, dtau_dqd, M and tau are
/// those of inverse dynamics at the qdd found, qdd = M^-1 (tau - RNEA(q, qd, 0)). O(n^2) and
/// two n x n products (O(n^3)). Throws NumericalError when M is singular (as
/// mass_matrix_inverse).
ELDYN_API void forward_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& tau,
                                            std::span<const ExternalWrench> wrenches = {});

}  // namespace eldyn::recursive
