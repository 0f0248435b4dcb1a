// Cartesian impedance control (control/task_controllers.hpp).
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/recursive/gravity.hpp>
#include <eldyn/recursive/momentum.hpp>
#include <limits>

namespace eldyn::control {

CartesianImpedance::CartesianImpedance(const Model& model, const TaskFrame& task,
                                       const TaskGains& gains)
    : TaskController(model, task, gains), tmp_n_(Eigen::VectorXd::Zero(model.n())) {
  check_gain("kp", gains_.kp, m_);
  check_gain("kd", gains_.kd, m_);
  check_gain("kp_null", gains_.kp_null, model_.n());
  check_gain("kd_null", gains_.kd_null, model_.n());
}

CartesianImpedance::~CartesianImpedance() = default;

void CartesianImpedance::task_torque(const TaskReference& x, const Reference& posture,
                                     const VectorRef& q, const VectorRef& qd,
                                     Eigen::Ref<Eigen::VectorXd> tau) {
  check_vector("tau", tau, model_.n());
  task_errors(x, posture, q, qd);
  // tau = g + tau_f - D_n qd + J^T (K e + D ed)
  recursive::gravity(model_, data_, q);
  friction_torque(model_, qd, data_.tau_f);
  tau = data_.g + data_.tau_f - gains_.kd_null.cwiseProduct(qd);
  tmp_m_ = gains_.kp.cwiseProduct(e_) + gains_.kd.cwiseProduct(ed_);
  tau.noalias() += J_.transpose() * tmp_m_;
  // + N^T K_n (q_p - q), N = 1 - Jbar J, when there is a posture stiffness
  if (gains_.kp_null.isZero(0)) return;
  task_space_dynamics(model_, data_, q, qd, task_);
  tmp_n_ = gains_.kp_null.cwiseProduct(posture.q - q);
  tau.noalias() += data_.N.transpose() * tmp_n_;
}

double CartesianImpedance::task_lyapunov(const TaskReference& x, const Reference& posture,
                                         const VectorRef& q, const VectorRef& qd) {
  // V = 1/2 qd^T M qd + 1/2 e^T K e (none with a posture stiffness)
  if (!gains_.kp_null.isZero(0)) return std::numeric_limits<double>::quiet_NaN();
  task_errors(x, posture, q, qd);
  recursive::generalized_momentum(model_, data_, q, qd);
  return 0.5 * qd.dot(data_.p) + 0.5 * e_.dot(gains_.kp.cwiseProduct(e_));
}

}  // namespace eldyn::control
