// Computed-torque control (control/computed_torque.hpp).
#include <eldyn/control/computed_torque.hpp>
#include <eldyn/recursive/rnea.hpp>

namespace eldyn::control {

ComputedTorque::ComputedTorque(const Model& model, const Eigen::VectorXd& kp,
                               const Eigen::VectorXd& kd)
    : model_(model), data_(model_), kp_(kp), kd_(kd), a_(Eigen::VectorXd::Zero(model_.n())) {
  check_gain("kp", kp_, model_.n());
  check_gain("kd", kd_, model_.n());
}

void ComputedTorque::torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
                            Eigen::Ref<Eigen::VectorXd> tau) {
  check_vector("q_d", r.q, n());
  check_vector("qd_d", r.qd, n());
  check_vector("qdd_d", r.qdd, n());
  check_vector("q", q, n());
  check_vector("qd", qd, n());
  // a = qdd_d + Kd (qd_d - qd) + Kp (q_d - q)
  a_ = r.qdd + kd_.cwiseProduct(r.qd - qd) + kp_.cwiseProduct(r.q - q);
  // tau = M a + C qd + g + tau_f: RNEA
  recursive::inverse_dynamics(model_, data_, q, qd, a_);
  tau = data_.tau;
}

ComputedTorque::~ComputedTorque() = default;

}  // namespace eldyn::control
