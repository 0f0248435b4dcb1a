// Computed-torque control, inverse dynamics by RNEA (Spong, Hutchinson & Vidyasagar 2006,
// Sec. 8.4):
//
//   a = qdd_d + Kd (qd_d - qd) + Kp (q_d - q),   tau = M(q) a + C(q, qd) qd + g(q) + tau_f(qd)
//
// With the exact model the error e = q_d - q obeys e'' + Kd e' + Kp e = 0 on every joint:
// critically damped for Kd = 2 sqrt(Kp).
#pragma once

#include <eldyn/control/controller.hpp>
#include <eldyn/data.hpp>

namespace eldyn::control {

class ELDYN_API ComputedTorque final : public Controller {
 public:
  /// kp (n) 1/s^2, kd (n) 1/s: gains of the error dynamics; each >= 0.
  ComputedTorque(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd);
  ~ComputedTorque() override;
  const char* name() const override { return "computed-torque"; }
  int n() const override { return model_.n(); }
  void torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
              Eigen::Ref<Eigen::VectorXd> tau) override;
  const Eigen::VectorXd& kp() const { return kp_; }  ///< n, 1/s^2
  const Eigen::VectorXd& kd() const { return kd_; }  ///< n, 1/s

 private:
  Model model_;
  Data data_;
  Eigen::VectorXd kp_, kd_, a_;
};

}  // namespace eldyn::control
