// The generalized momentum p = dK/dqd = M(q) qd (Featherstone, RBDA 2008, Sec. 5.3), the
// quantity a momentum observer integrates.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.p = M(q) qd, rotor inertia included, without forming M: the subtree momenta of the
/// body velocities projected on the joint axes. O(n).
ELDYN_API void generalized_momentum(const Model& model, Data& data, const VectorRef& q,
                                    const VectorRef& qd);

}  // namespace eldyn::recursive
