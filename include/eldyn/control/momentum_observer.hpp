// The generalized-momentum observer (De Luca & Mattone, ICRA 2005): a residual r that converges
// to the external joint torque tau_ext = sum J^T F without joint accelerations and without
// inverting M. With p = M(q) qd, the equations of motion give
//
//   pdot = tau - tau_f + C(q, qd)^T qd - g(q) + tau_ext        (Mdot = C + C^T)
//
// and the observer
//
//   r(t) = K_O ( p(t) - p(0) - int_0^t (tau - tau_f + C^T qd - g + r) ds )
//
// obeys rdot = K_O (tau_ext - r): each r_i follows tau_ext,i through a first-order lag of time
// constant 1 / K_O,i (after 5 / K_O within 1 % of a constant tau_ext). The step pdot = ... uses
// Mdot = C + C^T, true for the Christoffel C only: an observer built on another factorization
// C' (lagrange::Factorization::alternative) converges to tau_ext + (C' - C)^T qd, wrong while
// the arm moves. docs/interaction.md.
//
//   eldyn::control::MomentumObserver obs(model, Eigen::VectorXd::Constant(n, 50.0));
//   obs.reset(q0, qd0);
//   for (;;) {                      // every control period dt, with the torque applied over it
//     const Eigen::VectorXd& r = obs.update(q, qd, tau, dt);
//     if (obs.collision(thresholds)) stop();
//   }
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::control {

class ELDYN_API MomentumObserver {
 public:
  /// gains K_O (n, > 0, 1/s); `model` is the observer's model (its friction is subtracted);
  /// `factorization` the C of the C^T qd term (christoffel: the right one; alternative: to show
  /// why). Throws ArgumentError on a wrong size or a gain that is not positive and finite.
  MomentumObserver(const Model& model, const VectorRef& gains,
                   lagrange::Factorization factorization = lagrange::Factorization::christoffel);
  ~MomentumObserver();
  MomentumObserver(const MomentumObserver&) = delete;
  MomentumObserver& operator=(const MomentumObserver&) = delete;

  /// Starts at (q, qd): p(0) = M(q) qd, the integral and r zero.
  void reset(const VectorRef& q, const VectorRef& qd);
  /// One period of dt > 0 s ending at (q, qd), with the actuator torque tau held over it
  /// (zero-order hold): the integral advanced by tau dt, by the trapezoid of
  /// sigma = -tau_f + C^T qd - g between the period's ends and of r (Tustin: r of the period's
  /// end solved for), then r = K_O (p - p(0) - integral). Second order in dt; at a constant
  /// tau_ext and rest, r = tau_ext exactly. Returns r (n), N m (N). Allocates nothing.
  const Eigen::VectorXd& update(const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                                double dt);
  /// r after the last update (n), N m.
  const Eigen::VectorXd& residual() const { return r_; }
  /// The wrench [f; m] (6, root axes, at the frame's origin) at frame `frame` whose J^T F is
  /// closest to r in the least-squares sense (F = (J^T)^+ r, J the frame's Jacobian at q): the
  /// contact wrench when the contact is at that frame and J^T has full column rank.
  Eigen::Matrix<double, 6, 1> wrench(const VectorRef& q, int frame);
  /// True when |r_i| > thresholds_i for some joint (thresholds n, >= 0).
  bool collision(const VectorRef& thresholds) const;
  const Eigen::VectorXd& gains() const { return gains_; }  ///< K_O (n), 1/s
  int n() const { return model_.n(); }

 private:
  Model model_;
  Data data_;
  lagrange::Factorization factorization_;
  /// (n) each: K_O, p(0), int (tau + sigma + r), r, b = -sigma = g - C^T qd + tau_f at the last
  /// update, and K_O / (1 + K_O dt / 2) for the dt of the last update
  Eigen::VectorXd gains_, p0_, integral_, r_, b_, lag_;
  double lag_dt_ = 0;  ///< the dt of lag_ (0: none yet)
  bool friction_;      ///< some joint of the model has friction (else tau_f = 0, not computed)
  Matrix6X J_;         ///< (6 x n) scratch
};

}  // namespace eldyn::control
