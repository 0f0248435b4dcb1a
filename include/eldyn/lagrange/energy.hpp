// The energies and the gravity vector (Spong, Hutchinson & Vidyasagar 2006, Secs. 7.2-7.3):
//
//   K = 1/2 qd^T M(q) qd,   P(q) = -sum_i m_i g0^T p_c,i,   g(q) = dP/dq
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.g = dP/dq, g_k = -sum_i m_i g0^T J_v,i col k. O(n^2).
ELDYN_API void gravity(const Model& model, Data& data, const VectorRef& q);

/// K = 1/2 qd^T M qd (sets data.M).
ELDYN_API double kinetic_energy(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd);

/// P = -sum_i m_i g0^T p_c,i.
ELDYN_API double potential_energy(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::lagrange
