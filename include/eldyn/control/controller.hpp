// Model-based joint controllers: one small interface, usable in a simulation (simulation/
// simulator.hpp) or in a user's own control loop.
//
//   eldyn::control::ComputedTorque ctrl(model, kp, kd);        // the model the controller knows
//   eldyn::control::Reference r(model.n());
//   for (;;) {                                                  // the user's loop, e.g. 1 kHz
//     trajectory.evaluate(t, r);                                // q_d, qd_d, qdd_d
//     ctrl.torque(r, q, qd, tau);                               // allocates nothing
//     send(tau);
//   }
//
// A controller keeps its own copy of the model and its own workspace: one controller per thread.
// Its model may differ from the plant's (control/model_error.hpp) to show robustness.
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::control {

/// The desired motion at one instant.
struct Reference {
  Reference() = default;
  explicit Reference(int n)
      : q(Eigen::VectorXd::Zero(n)), qd(Eigen::VectorXd::Zero(n)), qdd(Eigen::VectorXd::Zero(n)) {}
  Eigen::VectorXd q;    ///< q_d (n), rad or m
  Eigen::VectorXd qd;   ///< qd_d (n), rad/s or m/s
  Eigen::VectorXd qdd;  ///< qdd_d (n), rad/s^2 or m/s^2
  /// s: the time the reference is for (simulation::Simulator sets it); a task-space controller
  /// (task_controllers.hpp) reads its own task reference at t and takes q, qd as its posture
  double t = 0;
};

// Controllers and trajectories are made, copied and freed inside the library (out-of-line
// constructors and destructors, no copies): their Eigen buffers never cross into a program built
// with other SIMD flags (docs/architecture.md).
class ELDYN_API Controller {
 public:
  Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  virtual ~Controller();
  /// "pd-gravity", "computed-torque", "slotine-li", "adaptive-slotine-li": the name the command
  /// line uses.
  virtual const char* name() const = 0;
  /// Number of joints the controller drives.
  virtual int n() const = 0;
  /// tau = the control law at the state (q, qd) for the reference r. @param[out] tau n, N m (N).
  /// Allocates nothing; throws ArgumentError on a vector of the wrong size or not finite.
  virtual void torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
                      Eigen::Ref<Eigen::VectorXd> tau) = 0;
  /// The Lyapunov function of the closed loop at this state, computed with the controller's
  /// model; NaN for a controller whose proof has none written here.
  virtual double lyapunov(const Reference& r, const VectorRef& q, const VectorRef& qd);

  // A controller with a state of its own, z' = f_c(z, r, q, qd) (an adaptive law's parameter
  // estimate), has it integrated with the plant's: a simulation appends z to its state x and
  // integrates z' with the same method and step (simulation/simulator.hpp). A static law has
  // none (the defaults).

  /// The size of z: 0 for a static law.
  virtual int state_size() const { return 0; }
  /// @param[out] z state_size(): the state the next torque() uses.
  virtual void get_state(Eigen::Ref<Eigen::VectorXd> z) const;
  /// Sets z (state_size() finite entries, else ArgumentError). Allocates nothing.
  virtual void set_state(const VectorRef& z);
  /// z' at the (r, q, qd) of the last torque() call and the current z. Allocates nothing.
  /// @param[out] zdot state_size()
  virtual void state_derivative(Eigen::Ref<Eigen::VectorXd> zdot) const;
};

/// Gains that give every joint the bandwidth omega (rad/s), critically damped, on its own
/// inertia at q: kp_i = omega^2 M_ii(q), kd_i = 2 omega M_ii(q) (M with rotor inertia), in
/// N m/rad and N m s/rad: for PD + gravity (kp, kd) and Slotine-Li (lambda = omega, kd).
/// (Computed torque's gains are accelerations: omega^2 and 2 omega on every joint.)
/// @param[out] kp n  @param[out] kd n
ELDYN_API void inertia_scaled_gains(const Model& model, const VectorRef& q, double omega,
                                    Eigen::Ref<Eigen::VectorXd> kp, Eigen::Ref<Eigen::VectorXd> kd);

/// Throws ArgumentError unless an output vector `name` for a controller's state has `expected`
/// entries.
ELDYN_API void check_state_size(const char* name, Eigen::Index size, int expected);

/// Throws ArgumentError unless `gain` has n entries, all finite and >= 0 ("kp", "kd", "lambda").
ELDYN_API void check_gain(const char* name, const Eigen::VectorXd& gain, int n);

}  // namespace eldyn::control
