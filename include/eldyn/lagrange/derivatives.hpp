// The derivatives of the dynamics on the textbook path, from the Lagrangian (Spong, Hutchinson &
// Vidyasagar 2006, Sec. 7.3 differentiated once more; the recursive path's are in
// recursive/derivatives.hpp, and the two agree to rounding):
//
//   tau = M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) - sum_i J_i^T F_i
//
//   dtau/dq_k  = (dM/dq_k) qdd + d(C qd)/dq_k + dg/dq_k - sum_i (dJ_i/dq_k)^T F_i
//   dtau/dqd   = 2 C + dtau_f/dqd          (the Christoffel symbols are symmetric in i, j)
//   dtau/dqdd  = M
//
// with (C qd)_l = sum_ij c_ijl qd_i qd_j = (Mdot qd)_l - 1/2 qd^T (dM/dq_l) qd, so
//
//   d(C qd)_l/dq_k = sum_ij (d^2 m_lj / dq_i dq_k) qd_i qd_j - 1/2 qd^T (d^2 M / dq_l dq_k) qd,
//
// dg/dq the Hessian of the potential energy P = -sum_i m_i g0^T p_c,i, and the second
// derivatives of M those of the centre-of-mass Jacobians J_v,i, J_w,i (dz_j/dq_k = z_k x z_j,
// dp/dq_k = z_k x (p - o_k) for a revolute joint k, applied twice), contracted with qd as they
// are needed: no n^4 tensor is formed. O(n^3) beyond inverse dynamics, whose M, dM/dq, c_ijk
// and C they use (O(n^4), docs/theory.md Sec. 14; n^3 doubles each for dM and c_ijk).
//
// The forward dynamics qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f) differentiate through
// M qdd = tau - ...: dqdd/dq = -M^-1 dtau/dq and dqdd/dqd = -M^-1 dtau/dqd at the qdd found,
// dqdd/dtau = M^-1.
//
// External wrenches (fixed in the root frame, at points fixed in their bodies), rotor inertias
// (in M, constant) and friction as on the recursive path: the viscous b_i on the diagonal of
// dtau/dqd, the Coulomb term's derivative zero (friction_torque_derivative). Mimic joints: the
// derivatives in the coordinates, G^T (d/dq_b) G. No call allocates after the first (which
// reserves dM and c_ijk).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::lagrange {

/// data.dtau_dq, data.dtau_dqd (n x n), data.M (= dtau/dqdd) and data.tau of inverse dynamics at
/// (q, qd, qdd) with the external wrenches, from the Lagrangian. Sets dM, christoffel, C, Mdot,
/// g and tau_f too (as inverse_dynamics).
ELDYN_API void inverse_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& qdd,
                                            std::span<const ExternalWrench> wrenches = {});

/// data.dqdd_dq, data.dqdd_dqd (n x n), data.Minv (= dqdd/dtau) and data.qdd of forward dynamics
/// at (q, qd, tau) with the external wrenches: qdd by forward_dynamics (Cholesky of M), then
/// dtau/dq and dtau/dqd at that qdd (inverse_dynamics_derivatives: data.dtau_dq, dtau_dqd, M and
/// tau are those) solved with M. Throws NumericalError when M(q) is not positive definite.
ELDYN_API void forward_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& tau,
                                            std::span<const ExternalWrench> wrenches = {});

}  // namespace eldyn::lagrange
