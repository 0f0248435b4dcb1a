// Forward dynamics by the articulated-body algorithm (Featherstone, RBDA 2008, Table 7.1).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::recursive {

/// Forward dynamics: data.qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)), rotor inertia
/// included. O(n). NumericalError when M(q) is not positive definite at q (an articulated
/// inertia about a joint axis, d_i = S_i^T IA_i S_i + rotor inertia, is not > 0), naming the
/// joint: never an inf or NaN qdd.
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
