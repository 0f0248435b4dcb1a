// Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone, "Rigid Body Dynamics
// Algorithms", 2008, Table 5.1). O(n), allocation-free; the result in Data.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::recursive {

/// Inverse dynamics: data.tau = M qdd + C qd + g + tau_f(qd) - sum J^T F, rotor inertia
/// included. O(n).
ELDYN_API void inverse_dynamics(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& qdd,
                                std::span<const ExternalWrench> wrenches = {});

}  // namespace eldyn::recursive

namespace eldyn {

/// RNEA, the field's name for recursive::inverse_dynamics: data.tau.
inline void rnea(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                 const VectorRef& qdd, std::span<const ExternalWrench> wrenches = {}) {
  recursive::inverse_dynamics(model, data, q, qd, qdd, wrenches);
}

}  // namespace eldyn
