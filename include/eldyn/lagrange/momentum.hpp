// The generalized momentum of the Lagrangian (Spong, Hutchinson & Vidyasagar 2006, Sec. 7.1):
//
//   p = dL/dqd = dK/dqd = M(q) qd
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.p = M(q) qd from the textbook M (sets data.M too). O(n^2) after M.
ELDYN_API void generalized_momentum(const Model& model, Data& data, const VectorRef& q,
                                    const VectorRef& qd);

}  // namespace eldyn::lagrange
