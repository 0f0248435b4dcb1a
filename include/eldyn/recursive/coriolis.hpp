// The Coriolis and centrifugal terms: C(q, qd) qd and C qd + g by RNEA (Featherstone, RBDA
// 2008, Table 5.1 at qdd = 0), and the Christoffel-consistent Coriolis matrix C(q, qd),
// Mdot = C + C^T and C^T qd by the
// recursive algorithm of S. Echeandia and P. M. Wensing, "Numerical methods to compute the
// Coriolis matrix and Christoffel symbols for rigid-body systems", ASME J. Computational and
// Nonlinear Dynamics, 2021, doi 10.1115/1.4051169 (arXiv 2010.01033): Sec. 3 (the body-level
// Coriolis matrix) and Algorithm 1 (the Coriolis matrix).
//
// Every spatial quantity is in the root frame (about its origin), so sums over a subtree are
// plain sums. J_b, the Jacobian of body b, has columns S_j for the joints j that support b:
//   M      = sum_b J_b^T I_b J_b
//   C      = sum_b J_b^T (I_b Jdot_b + B_b J_b),  Jdot_b columns Sdot_j = v_j x S_j
//   B_b    = B(I_b, v_b) = 1/2 [ (v_b x*) I_b + (I_b v_b) xbar* - I_b (v_b x) ]
// with (f xbar*) m = m x* f. B + B^T = dI/dt = (v x*) I - I (v x) gives Mdot = C + C^T, and
// B(I, v) v = v x* I v makes C qd the RNEA bias; C_kj = sum_i c_ijk qd_i (christoffel.hpp).
// Summed over the subtree of j, like IC in CRBA, with the composites
//   IC_j = sum I_k,  BC_j = sum B_k = 1/2 [ dIC_j/dt + (hC_j xbar*) ],  hC_j = sum I_k v_k,
// and for i = j or an ancestor of j:
//   C_ij = S_i^T (IC_j Sdot_j + BC_j S_j),  C_ji = Sdot_i^T IC_j S_j + S_i^T BC_j^T S_j,
// zero for joints on different branches. Rotor inertia adds a constant to M, not to C.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.Cqd = C(q, qd) qd, the Coriolis and centrifugal torques. O(n).
ELDYN_API void coriolis_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

/// data.b = C(q, qd) qd + g(q). O(n).
ELDYN_API void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

/// data.C = C(q, qd), the Coriolis matrix made of the Christoffel symbols of the first kind,
/// C_kj = sum_i c_ijk qd_i (n x n). Allocation-free.
/// @warning O(N d), d the depth of the tree.
ELDYN_API void coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

/// data.Mdot = dM/dt = C + C^T (n x n), and data.C.
/// @warning O(N d) + O(n^2).
ELDYN_API void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

/// data.CTqd = C(q, qd)^T qd (n). Since B(I, v)^T v = 0, C^T qd = sum_b Jdot_b^T I_b v_b, so
/// (C^T qd)_j = Sdot_j^T hC_j = -S_j^T (v_j x* hC_j) with hC_j the momentum of the subtree of j,
/// here in the aligned joint frames. Equals Mdot qd - C qd.
/// @warning O(n).
ELDYN_API void coriolis_transpose_forces(const Model& model, Data& data, const VectorRef& q,
                                         const VectorRef& qd);

}  // namespace eldyn::recursive
