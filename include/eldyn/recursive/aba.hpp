// The articulated-body algorithm (Featherstone, RBDA 2008, Table 7.1).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::recursive {

/// Forward dynamics: data.qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)), rotor inertia
/// included. O(n).
ELDYN_API void forward_dynamics(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& tau,
                                std::span<const ExternalWrench> wrenches = {});

}  // namespace eldyn::recursive

namespace eldyn {

/// ABA, the field's name for recursive::forward_dynamics: data.qdd.
inline void aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                const VectorRef& tau, std::span<const ExternalWrench> wrenches = {}) {
  recursive::forward_dynamics(model, data, q, qd, tau, wrenches);
}

}  // namespace eldyn
