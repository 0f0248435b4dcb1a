// Inverse and forward dynamics from the Euler-Lagrange equations
//   M qdd + C qd + g + tau_f(qd) = tau + sum_i J_i^T F_i   (Spong 2006, Sec. 7.3).
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/lagrange/dynamics.hpp>

#include "../kinematics_detail.hpp"
#include "../mimic.hpp"
#include "detail.hpp"

namespace eldyn::lagrange {

namespace detail {

void assemble_generalized_forces(const Model& model, Data& data,
                                 std::span<const ExternalWrench> wrenches,
                                 Eigen::Ref<Eigen::VectorXd> out) {
  check_wrenches(model, wrenches);
  out.setZero();
  for (const ExternalWrench& w : wrenches) {
    // tau_ext += J^T [f; n] at the point of application
    const Eigen::Vector3d p = data.X_world[static_cast<size_t>(w.body)] * w.point;
    eldyn::detail::point_jacobian(model, data, w.body, p, data.J6);
    out.noalias() += data.J6.topRows<3>().transpose() * w.force;
    out.noalias() += data.J6.bottomRows<3>().transpose() * w.moment;
  }
}

}  // namespace detail

void generalized_forces(const Model& model, Data& data, const VectorRef& q,
                        std::span<const ExternalWrench> wrenches, Eigen::Ref<Eigen::VectorXd> out) {
  check_data(model, data);
  if (out.size() != model.n())
    throw ArgumentError("out: expected " + std::to_string(model.n()) + " values, got " +
                        std::to_string(out.size()));
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    return mimic::lagrange::generalized_forces(model, data, q, wrenches, out);
  }
  forward_kinematics(model, data, q);
  detail::assemble_generalized_forces(model, data, wrenches, out);
}

void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    check_vector("qd", qd, model.n());
    return mimic::lagrange::compute_all(model, data, q, qd);
  }
  check_data(model, data);
  check_vector("qd", qd, model.n());
  detail::kinematics(model, data, q);
  detail::assemble_mass_matrix(model, data);
  detail::assemble_mass_matrix_derivatives(model, data);
  detail::assemble_christoffel(model, data);
  detail::assemble_coriolis(model, data, qd);
  detail::assemble_mass_matrix_dot(model, data, qd);
  detail::assemble_gravity(model, data);
  friction_torque(model, qd, data.tau_f);
}

void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  check_vector("qdd", qdd, model.n());
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    check_vector("qd", qd, model.n());
    return mimic::lagrange::inverse_dynamics(model, data, q, qd, qdd, wrenches);
  }
  compute_all(model, data, q, qd);
  // tau = M qdd + C qd + g + tau_f - sum J^T F
  detail::assemble_generalized_forces(model, data, wrenches, data.tmp_n);
  data.tau.noalias() = data.M * qdd;
  data.tau.noalias() += data.C * qd;
  data.tau += data.g + data.tau_f - data.tmp_n;
}

void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  check_vector("tau", tau, model.n());
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    check_vector("qd", qd, model.n());
    return mimic::lagrange::forward_dynamics(model, data, q, qd, tau, wrenches);
  }
  compute_all(model, data, q, qd);
  // qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f)
  detail::assemble_generalized_forces(model, data, wrenches, data.tmp_n);
  data.qdd = tau + data.tmp_n - data.g - data.tau_f;
  data.qdd.noalias() -= data.C * qd;
  data.llt.compute(data.M);
  if (data.llt.info() != Eigen::Success)
    throw NumericalError("forward dynamics: M(q) is not positive definite at this q");
  data.llt.solveInPlace(data.qdd);
}

}  // namespace eldyn::lagrange
