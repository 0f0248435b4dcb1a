// PD control with gravity compensation (Spong, Hutchinson & Vidyasagar 2006, Sec. 8.3):
//
//   tau = Kp (q_d - q) + Kd (qd_d - qd) + g(q)
//
// With the exact g and a set point, q -> q_d for any positive Kp, Kd (Lyapunov function
// V = 1/2 qd^T M qd + 1/2 e^T Kp e). With a model's g^ != g the arm settles where
// Kp (q_d - q) = g(q) - g^(q): an error of about Kp^-1 (g - g^)(q_d).
#pragma once

#include <eldyn/control/controller.hpp>
#include <eldyn/data.hpp>

namespace eldyn::control {

class ELDYN_API PdGravity final : public Controller {
 public:
  /// kp (n) N m/rad, kd (n) N m s/rad; each >= 0. `model` is the controller's model.
  PdGravity(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd);
  ~PdGravity() override;
  const char* name() const override { return "pd-gravity"; }
  int n() const override { return model_.n(); }
  void torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
              Eigen::Ref<Eigen::VectorXd> tau) override;
  /// V = 1/2 qd^T M qd + 1/2 (q - q_d)^T Kp (q - q_d), non-increasing at a set point.
  double lyapunov(const Reference& r, const VectorRef& q, const VectorRef& qd) override;
  const Eigen::VectorXd& kp() const { return kp_; }  ///< n, N m/rad
  const Eigen::VectorXd& kd() const { return kd_; }  ///< n, N m s/rad

 private:
  Model model_;
  Data data_;
  Eigen::VectorXd kp_, kd_;
};

/// The offset at which PD + gravity settles when its model's gravity g^ is not the plant's g.
/// At rest at a set point q_d the law gives Kp (q_d - q) + g^(q) = g(q), so
///
///   q - q_d = Kp^-1 (g^(q) - g(q)).
///
/// `offset` = Kp^-1 (g^(q) - g(q)) at the given q: at q = q_d it is the first-order prediction
/// of the steady-state error, at the q where a run came to rest it checks the rest point's
/// equation. `plant` has g, `controller_model` has g^ (the model the PdGravity was made with;
/// the same joints); kp (n) N m/rad; q (n) rad or m. A joint with kp_i = 0 has no such
/// equation: its entry is NaN. Throws ArgumentError on a wrong size or a non-finite q.
/// @param[out] offset n, rad or m
ELDYN_API void pd_gravity_offset(const Model& plant, const Model& controller_model,
                                 const VectorRef& kp, const VectorRef& q,
                                 Eigen::Ref<Eigen::VectorXd> offset);

}  // namespace eldyn::control
