// The recursive Newton-Euler algorithm and the bias terms it gives (Featherstone, "Rigid Body
// Dynamics Algorithms", 2008, Table 5.1). O(n), allocation-free; results in Data.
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

/// data.g = g(q), the torque that holds the arm still. O(n).
ELDYN_API void gravity(const Model& model, Data& data, const VectorRef& q);

/// data.Cqd = C(q, qd) qd, the Coriolis and centrifugal torques. O(n).
ELDYN_API void coriolis_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

/// data.b = C(q, qd) qd + g(q). O(n).
ELDYN_API void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

}  // namespace eldyn::recursive

namespace eldyn {

/// RNEA, the field's name for recursive::inverse_dynamics: data.tau.
inline void rnea(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                 const VectorRef& qdd, std::span<const ExternalWrench> wrenches = {}) {
  recursive::inverse_dynamics(model, data, q, qd, qdd, wrenches);
}

}  // namespace eldyn
