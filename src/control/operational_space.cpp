// Operational-space control with a null-space posture (control/task_controllers.hpp).
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/recursive/inverse_dynamics.hpp>

namespace eldyn::control {

OperationalSpace::OperationalSpace(const Model& model, const TaskFrame& task,
                                   const TaskGains& gains)
    : TaskController(model, task, gains), a0_(Eigen::VectorXd::Zero(model.n())) {
  check_gain("kp", gains_.kp, m_);
  check_gain("kd", gains_.kd, m_);
  check_gain("kp_null", gains_.kp_null, model_.n());
  check_gain("kd_null", gains_.kd_null, model_.n());
}

OperationalSpace::~OperationalSpace() = default;

void OperationalSpace::task_torque(const TaskReference& x, const Reference& posture,
                                   const VectorRef& q, const VectorRef& qd,
                                   Eigen::Ref<Eigen::VectorXd> tau) {
  check_vector("tau", tau, model_.n());
  task_errors(x, posture, q, qd);
  // a_0 = kp_n (q_p - q) + kd_n (qd_p - qd)
  a0_ = gains_.kp_null.cwiseProduct(posture.q - q) + gains_.kd_null.cwiseProduct(posture.qd - qd);
  // x* - Jdot qd - J a_0,  x* = a_d + kd ed + kp e
  xm_ = x.a.segment(row0_, m_) + gains_.kd.cwiseProduct(ed_) + gains_.kp.cwiseProduct(e_) - Jdqd_;
  xm_.noalias() -= J_ * a0_;
  // tau = RNEA(q, qd, a_0) + J^T Lambda (x* - Jdot qd - J a_0)
  task_space_inertia(model_, data_, q, task_);
  tmp_m_.noalias() = data_.Lambda * xm_;
  recursive::inverse_dynamics(model_, data_, q, qd, a0_);
  tau = data_.tau;
  tau.noalias() += J_.transpose() * tmp_m_;
}

double OperationalSpace::task_lyapunov(const TaskReference& x, const Reference& posture,
                                       const VectorRef& q, const VectorRef& qd) {
  // V = 1/2 ed^T ed + 1/2 e^T kp e
  task_errors(x, posture, q, qd);
  return 0.5 * ed_.squaredNorm() + 0.5 * e_.dot(gains_.kp.cwiseProduct(e_));
}

}  // namespace eldyn::control
