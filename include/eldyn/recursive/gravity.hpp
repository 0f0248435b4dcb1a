// The gravity vector g(q) = dP/dq by RNEA at qd = 0, qdd = 0 (Featherstone, RBDA 2008,
// Sec. 5.3). O(n), allocation-free.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.g = g(q), the torque that holds the arm still. O(n).
ELDYN_API void gravity(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::recursive
