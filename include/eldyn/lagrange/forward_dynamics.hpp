// Forward dynamics from the Euler-Lagrange equations (Spong, Hutchinson & Vidyasagar 2006,
// Sec. 7.3):
//
//   qdd = M(q)^-1 (tau + sum_i J_i^T F_i - C(q, qd) qd - g(q) - tau_f(qd))
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::lagrange {

/// data.qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)), by Cholesky of M. Throws
/// NumericalError when M(q) is not positive definite.
ELDYN_API void forward_dynamics(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& tau,
                                std::span<const ExternalWrench> wrenches = {});

}  // namespace eldyn::lagrange
