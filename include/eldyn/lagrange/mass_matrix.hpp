// The inertia matrix, derived the textbook way (Spong, Hutchinson & Vidyasagar, "Robot
// Modeling and Control", 2006, Sec. 7.2; docs/theory.md):
//
//   M(q) = sum_i m_i J_v,i^T J_v,i + J_w,i^T R_i I_i R_i^T J_w,i + diag(rotor inertia)
//
// and its analytic partial derivatives dM/dq_k (from dJ/dq_k, kinematics.hpp), not finite
// differences. Every function takes the state, recomputes what it needs and writes into Data;
// none allocates.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.M = M(q), and the kinematics it comes from (data.X_world, com_world, Jv, Jw). O(n^3).
ELDYN_API void mass_matrix(const Model& model, Data& data, const VectorRef& q);

/// data.dM[k] = dM/dq_k for every k, and data.M. O(n^4).
ELDYN_API void mass_matrix_derivatives(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::lagrange
