// Inverse dynamics from the Euler-Lagrange equations (Spong, Hutchinson & Vidyasagar 2006,
// Sec. 7.3), and the generalized forces of external wrenches it subtracts:
//
//   tau = M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) - sum_i J_i^T F_i
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::lagrange {

/// out = sum_w J_w^T [f_w; n_w] at q, J_w the geometric Jacobian of wrench w's point (n).
ELDYN_API void generalized_forces(const Model& model, Data& data, const VectorRef& q,
                                  std::span<const ExternalWrench> wrenches,
                                  Eigen::Ref<Eigen::VectorXd> out);

/// data.tau = M qdd + C qd + g + tau_f(qd) - sum J^T F. Sets M, dM, christoffel, C, g, tau_f.
ELDYN_API void inverse_dynamics(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& qdd,
                                std::span<const ExternalWrench> wrenches = {});

}  // namespace eldyn::lagrange
