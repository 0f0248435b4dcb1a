// PD control with gravity compensation (control/pd_gravity.hpp).
#include <eldyn/control/pd_gravity.hpp>
#include <eldyn/error.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/recursive/rnea.hpp>
#include <limits>
#include <string>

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

void pd_gravity_offset(const Model& plant, const Model& controller_model, const VectorRef& kp,
                       const VectorRef& q, Eigen::Ref<Eigen::VectorXd> offset) {
  const int n = plant.n();
  if (controller_model.n() != n)
    throw ArgumentError("controller_model: has " + std::to_string(controller_model.n()) +
                        " joints, the plant " + std::to_string(n));
  check_vector("kp", kp, n);
  check_vector("q", q, n);
  if (offset.size() != n)
    throw ArgumentError("offset: must have " + std::to_string(n) + " entries, has " +
                        std::to_string(offset.size()));
  // g(q) of the plant, g^(q) of the controller's model
  Data d(plant), dc(controller_model);
  recursive::gravity(plant, d, q);
  recursive::gravity(controller_model, dc, q);
  // Kp^-1 (g^ - g), NaN where kp_i = 0
  offset = (dc.g - d.g).cwiseQuotient(kp);
  for (Eigen::Index i = 0; i < n; ++i)
    if (kp[i] == 0) offset[i] = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace eldyn::control
