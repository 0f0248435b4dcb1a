// The Christoffel symbols of the first kind
//   c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) = dC_kj/dqd_i
// by the recursive algorithm of S. Echeandia and P. M. Wensing, "Numerical methods to compute
// the Coriolis matrix and Christoffel symbols for rigid-body systems", ASME J. Computational and
// Nonlinear Dynamics, 2021, doi 10.1115/1.4051169 (arXiv 2010.01033), Sec. 4 and Algorithm 2.
//
// Differentiating C (coriolis.hpp) with respect to qd_i: v_b -> S_i, Sdot_j -> S_i x S_j
// (i supporting j). c_ijk is nonzero only when i, j, k lie on one path to the root; with d the
// deepest of them, IC_d the composite inertia of its subtree and {a, b} = {i, j}, a supporting b:
//   c_ijk = 1/2 S_k^T [ IC_d (S_a x S_b) + S_i x* (IC_d S_j) + S_j x* (IC_d S_i) ].
// For one d and its ancestors m (m = d included), with
//   F = IC_d S_d,  G_m = IC_d S_m,  T_m = S_m x S_d,  P_m = S_m x* F,
//   R_mn = Y_mn + Q_mn,  Y_mn = T_m^T G_n + G_m^T T_n = Y_nm,  Q_mn = P_m^T S_n = -Q_nm
// (only m supporting n is computed) gives every symbol that has d as its deepest index:
//   c_ijd = c_jid = -1/2 R_ij  (i supporting j, j supporting d),
//   c_idk = c_dik =  1/2 R_ik  (i supporting d, k a proper ancestor of d).
// All in the root frame. Rotor inertia is constant and does not enter.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.christoffel[k](i, j) = c_ijk (n x n x n), the layout of lagrange::christoffel.
/// Allocation-free.
/// @warning O(N d^2), d the depth of the tree, plus O(n^3) to zero the tensor when the tree is
/// not a single chain.
ELDYN_API void christoffel(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::recursive
