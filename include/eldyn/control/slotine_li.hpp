// Slotine-Li passivity-based tracking control (Slotine & Li 1987; Spong, Hutchinson &
// Vidyasagar 2006, Sec. 8.5):
//
//   e = q - q_d,  qd_r = qd_d - Lambda e,  qdd_r = qdd_d - Lambda (qd - qd_d),  s = qd - qd_r
//   tau = M(q) qdd_r + C(q, qd) qd_r + g(q) + tau_f(qd) - Kd s
//
// With the exact model, M s' + C s + Kd s = 0, and
//   V = 1/2 s^T M s + e^T Lambda Kd e,   V' = 1/2 s^T (Mdot - 2C) s - e'^T Kd e' - e^T Lambda Kd
//   Lambda e
// The first term vanishes for every s only when Mdot - 2C is skew-symmetric: when C comes from
// the Christoffel symbols. With another factorization C' (C' qd = C qd, lagrange/
// factorization.hpp) the loop is the same for s = qd only, and V can grow.
#pragma once

#include <eldyn/control/controller.hpp>
#include <eldyn/data.hpp>
#include <eldyn/lagrange/factorization.hpp>

namespace eldyn::control {

class ELDYN_API SlotineLi final : public Controller {
 public:
  /// lambda (n) 1/s, kd (n) N m s/rad; each >= 0. `factorization` chooses the C the law uses:
  /// christoffel (recursive::coriolis_matrix) or alternative
  /// (lagrange::alternative_coriolis_matrix).
  SlotineLi(const Model& model, const Eigen::VectorXd& lambda, const Eigen::VectorXd& kd,
            lagrange::Factorization factorization = lagrange::Factorization::christoffel);
  ~SlotineLi() override;
  const char* name() const override { return "slotine-li"; }
  int n() const override { return model_.n(); }
  void torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
              Eigen::Ref<Eigen::VectorXd> tau) override;
  /// V = 1/2 s^T M(q) s + e^T Lambda Kd e.
  double lyapunov(const Reference& r, const VectorRef& q, const VectorRef& qd) override;
  lagrange::Factorization factorization() const { return factorization_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }  ///< n, 1/s
  const Eigen::VectorXd& kd() const { return kd_; }          ///< n, N m s/rad

 private:
  // e, qd_r, s into e_, qd_r_, s_
  void errors(const Reference& r, const VectorRef& q, const VectorRef& qd);

  Model model_;
  Data data_;
  Eigen::VectorXd lambda_, kd_;
  lagrange::Factorization factorization_;
  Eigen::VectorXd e_, qd_r_, qdd_r_, s_;
};

}  // namespace eldyn::control
