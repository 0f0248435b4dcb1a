// Inverse dynamics from the Euler-Lagrange equations
//   tau = M qdd + C qd + g + tau_f(qd) - sum_i J_i^T F_i   (Spong 2006, Sec. 7.3),
// and the generalized forces sum_i J_i^T F_i of external wrenches.
#include <eldyn/lagrange/inverse_dynamics.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void assemble_generalized_forces(const Model& model, Data& data,
                                 std::span<const ExternalWrench> wrenches,
                                 Eigen::Ref<Eigen::VectorXd> out) {
  out.setZero();
  for (const ExternalWrench& w : wrenches) {
    // tau_ext += J^T [f; n] at the point of application
    const Eigen::Vector3d p = data.X_world[static_cast<size_t>(w.body)] * w.point;
    eldyn::detail::point_jacobian(model, data, w.body, p, data.J6);
    out.noalias() += data.J6.topRows<3>().transpose() * w.force;
    out.noalias() += data.J6.bottomRows<3>().transpose() * w.moment;
  }
}

void inverse_dynamics_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  // tau = M qdd + C qd + g + tau_f - sum J^T F
  all_terms(model, data, q, qd);
  assemble_generalized_forces(model, data, wrenches, data.tmp_n);
  data.tau.noalias() = data.M * qdd;
  data.tau.noalias() += data.C * qd;
  data.tau += data.g + data.tau_f - data.tmp_n;
}

}  // namespace detail

using eldyn::detail::Q, eldyn::detail::Qd, eldyn::detail::Qdd, eldyn::detail::VectorOut,
    eldyn::detail::Wrenches;

void generalized_forces(const Model& model, Data& data, const VectorRef& q,
                        std::span<const ExternalWrench> wrenches, Eigen::Ref<Eigen::VectorXd> out) {
  // sum_w J_w^T [f_w; n_w] at the kinematics of q
  eldyn::detail::run(
      model, data,
      [](const Model& m, Data& d, const auto& q, auto w, Eigen::Ref<Eigen::VectorXd> out) {
        eldyn::detail::forward_kinematics(m, d, q);
        detail::assemble_generalized_forces(m, d, w, out);
      },
      Q{q}, Wrenches{wrenches}, VectorOut{"out", out});
}

void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  // tau = M qdd + C qd + g + tau_f - sum J^T F
  eldyn::detail::run<detail::M, detail::dM, detail::Christoffel, detail::C, detail::Mdot, detail::g,
                     detail::tau_f, detail::tau>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& qdd, auto w) {
        detail::inverse_dynamics_terms(m, d, q, qd, qdd, w);
      },
      Q{q}, Qd{qd}, Qdd{qdd}, Wrenches{wrenches});
}

}  // namespace eldyn::lagrange
