// Forward dynamics from the Euler-Lagrange equations
//   qdd = M^-1 (tau + sum_i J_i^T F_i - C qd - g - tau_f(qd))   (Spong 2006, Sec. 7.3).
#include <eldyn/error.hpp>
#include <eldyn/lagrange/forward_dynamics.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void forward_dynamics_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  // qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f), M's Cholesky factor kept
  all_terms(model, data, q, qd);
  assemble_generalized_forces(model, data, wrenches, data.tmp_n);
  data.qdd = tau + data.tmp_n - data.g - data.tau_f;
  data.qdd.noalias() -= data.C * qd;
  data.llt.compute(data.M);
  if (data.llt.info() != Eigen::Success)
    throw NumericalError("forward dynamics: M(q) is not positive definite at this q");
  data.llt.solveInPlace(data.qdd);
}

}  // namespace detail

using eldyn::detail::Checked, eldyn::detail::Q, eldyn::detail::Qd, eldyn::detail::Wrenches;

void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  // qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f); coupled joints: mimic.hpp
  eldyn::detail::run_or(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& tau, auto w) {
        detail::forward_dynamics_terms(m, d, q, qd, tau, w);
      },
      mimic::lagrange::forward_dynamics, Q{q}, Qd{qd}, Checked{"tau", tau}, Wrenches{wrenches});
}

}  // namespace eldyn::lagrange
