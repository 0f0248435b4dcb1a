// The gravity vector, the gradient of the potential energy (Spong, Hutchinson & Vidyasagar
// 2006, Sec. 7.3):
//
//   g(q) = dP/dq,   g_k = -sum_i m_i g0^T J_v,i col k
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.g = dP/dq from the centre-of-mass Jacobians. O(n^2).
ELDYN_API void gravity(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::lagrange
