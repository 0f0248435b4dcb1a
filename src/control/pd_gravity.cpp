// PD control with gravity compensation (control/pd_gravity.hpp).
#include <eldyn/control/pd_gravity.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/recursive/rnea.hpp>

namespace eldyn::control {

PdGravity::PdGravity(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd)
    : model_(model), data_(model_), kp_(kp), kd_(kd) {
  check_gain("kp", kp_, model_.n());
  check_gain("kd", kd_, model_.n());
}

void PdGravity::torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
                       Eigen::Ref<Eigen::VectorXd> tau) {
  check_vector("q_d", r.q, n());
  check_vector("qd_d", r.qd, n());
  check_vector("q", q, n());
  // g(q)
  recursive::gravity(model_, data_, q);
  check_vector("qd", qd, n());
  // tau = Kp (q_d - q) + Kd (qd_d - qd) + g(q)
  tau = kp_.cwiseProduct(r.q - q) + kd_.cwiseProduct(r.qd - qd) + data_.g;
}

double PdGravity::lyapunov(const Reference& r, const VectorRef& q, const VectorRef& qd) {
  check_vector("q_d", r.q, n());
  recursive::mass_matrix(model_, data_, q);
  check_vector("qd", qd, n());
  // V = 1/2 qd^T M qd + 1/2 e^T Kp e
  data_.tmp_n.noalias() = data_.M * qd;
  const double kinetic = 0.5 * qd.dot(data_.tmp_n);
  data_.tmp_n = q - r.q;
  return kinetic + 0.5 * data_.tmp_n.dot(kp_.cwiseProduct(data_.tmp_n));
}

PdGravity::~PdGravity() = default;

}  // namespace eldyn::control
