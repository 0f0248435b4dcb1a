// Task-space passivity-based tracking with the reference rate as the controller's state
// (control/task_controllers.hpp).
#include <Eigen/Cholesky>
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/gravity.hpp>
#include <eldyn/recursive/mass_matrix.hpp>

namespace eldyn::control {

TaskPassivity::TaskPassivity(const Model& model, const TaskFrame& task, const TaskGains& gains)
    : TaskController(model, task, gains) {
  const int n = model_.n();
  check_gain("lambda", gains_.lambda, m_);
  check_gain("kd", gains_.kd, n);
  check_gain("kp_null", gains_.kp_null, n);
  check_gain("kd_null", gains_.kd_null, n);
  z_ = zdot_ = s_ = tmp_n_ = Eigen::VectorXd::Zero(n);
  JJt_.resize(m_, m_);
  llt_ = Eigen::LLT<Eigen::MatrixXd>(m_);
}

TaskPassivity::~TaskPassivity() = default;

void TaskPassivity::task_torque(const TaskReference& x, const Reference& posture,
                                const VectorRef& q, const VectorRef& qd,
                                Eigen::Ref<Eigen::VectorXd> tau) {
  check_vector("tau", tau, model_.n());
  task_errors(x, posture, q, qd);
  const Eigen::VectorXd& lambda = gains_.lambda;
  // xm = xd_r - J z,  xd_r = v_d + lambda e
  xm_ = x.v.segment(row0_, m_) + lambda.cwiseProduct(e_);
  xm_.noalias() -= J_ * z_;
  // b = xdd_r - Jdot z + lambda (xd_r - J z),  xdd_r = a_d + lambda ed
  tmp_m_ = x.a.segment(row0_, m_) + lambda.cwiseProduct(ed_) + lambda.cwiseProduct(xm_);
  tmp_m_.noalias() -= Jdot6_.middleRows(row0_, m_) * z_;
  // z' = a_n + J^T (J J^T + d^2)^-1 (b - J a_n) = J# b + N# a_n,  a_n = kp_n (q_p - q) - kd_n z
  tmp_n_ = gains_.kp_null.cwiseProduct(posture.q - q) - gains_.kd_null.cwiseProduct(z_);
  tmp_m_.noalias() -= J_ * tmp_n_;
  JJt_.noalias() = J_ * J_.transpose();
  JJt_.diagonal().array() += task_.damping * task_.damping;
  llt_.compute(JJt_);
  if (llt_.info() != Eigen::Success)
    throw NumericalError(std::string(name()) +
                         ": J J^T is singular (the task at a singularity; give it a damping)");
  llt_.solveInPlace(tmp_m_);
  zdot_ = tmp_n_;
  zdot_.noalias() += J_.transpose() * tmp_m_;
  // tau = M z' + C(q, qd) z + g + tau_f - Kd s,  s = qd - z
  s_ = qd - z_;
  recursive::mass_matrix(model_, data_, q);
  recursive::coriolis_matrix(model_, data_, q, qd);
  recursive::gravity(model_, data_, q);
  friction_torque(model_, qd, data_.tau_f);
  tau.noalias() = data_.M * zdot_;
  tau.noalias() += data_.C * z_;
  tau += data_.g + data_.tau_f - gains_.kd.cwiseProduct(s_);
}

double TaskPassivity::task_lyapunov(const TaskReference&, const Reference&, const VectorRef& q,
                                    const VectorRef& qd) {
  // V = 1/2 s^T M s,  s = qd - z
  check_vector("q", q, model_.n());
  check_vector("qd", qd, model_.n());
  s_ = qd - z_;
  recursive::mass_matrix(model_, data_, q);
  tmp_n_.noalias() = data_.M * s_;
  return 0.5 * s_.dot(tmp_n_);
}

void TaskPassivity::get_state(Eigen::Ref<Eigen::VectorXd> z) const {
  check_state_size("z", z.size(), model_.n());
  z = z_;
}

void TaskPassivity::set_state(const VectorRef& z) {
  check_vector("z", z, model_.n());
  z_ = z;
}

void TaskPassivity::state_derivative(Eigen::Ref<Eigen::VectorXd> zdot) const {
  check_state_size("zdot", zdot.size(), model_.n());
  zdot = zdot_;
}

}  // namespace eldyn::control
