// Forward simulation of the closed loop
//
//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = sat(tau) + J^T F,
//   tau = controller(t, q, qd, ref(t))
//
// on the articulated-body algorithm (recursive::forward_dynamics). The state integrated is
// x = (q, qd, W, z), W = int qd^T (tau - tau_f + J^T F) dt the work done on the arm by the
// actuators, friction and the external wrenches, so that E(t) - E(0) = W(t) can be checked to the
// integrator's accuracy, and z the controller's own state (Controller::state_size(): an adaptive
// law's estimate; none for a static law), integrated by the same method with the same steps.
//
//   eldyn::simulation::Options opt;                  // rk4, dt = 1 ms, 1 s
//   eldyn::simulation::Simulator sim(plant, opt, &controller, &trajectory);
//   auto report = sim.run(q0, qd0, [](const eldyn::simulation::Sample& s) { ... });
//
// Integrators (docs/simulate.md): fixed-step classic RK4 (4th order); semi-implicit
// (symplectic) Euler, qd += h qdd(q, qd), q += h qd (1st order, bounded energy error); adaptive
// Dormand-Prince RK5(4) with error control on every component of x and its 4th-order dense
// output at the sample times. The controller is evaluated at every stage (continuous time).
#pragma once

#include <eldyn/control/controller.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/model.hpp>
#include <eldyn/wrench.hpp>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace eldyn::simulation {

enum class Integrator { rk4, semi_implicit_euler, rk45 };
/// "rk4", "euler", "rk45".
ELDYN_API const char* to_string(Integrator integrator);
/// The integrator named "rk4", "euler" or "rk45"; ArgumentError naming the choices otherwise.
ELDYN_API Integrator parse_integrator(const std::string& name);

/// What a joint leaving its position limits does.
enum class LimitMode {
  ignore,  ///< nothing: the limits are not enforced
  clamp,   ///< a perfectly inelastic stop: q is clamped to the limit, the velocity into it zeroed
  stop,    ///< the simulation ends with a message naming the joint, the limit and the time
};
/// "ignore", "clamp", "stop".
ELDYN_API const char* to_string(LimitMode mode);
/// The mode named "ignore", "clamp" or "stop"; ArgumentError naming the choices otherwise.
ELDYN_API LimitMode parse_limit_mode(const std::string& name);

/// An external wrench that acts from t0 to t1 (t0 <= t < t1): a push, a contact, a collision.
struct TimedWrench {
  ExternalWrench wrench;
  double t0 = 0;                                        ///< s
  double t1 = std::numeric_limits<double>::infinity();  ///< s
};

struct Options {
  Integrator integrator = Integrator::rk4;
  double duration = 1.0;  ///< T, s: the run covers [0, T]
  /// h, s: the step of rk4 and euler, and the spacing of the samples of every integrator
  /// (rk45 chooses its own steps and interpolates the samples)
  double dt = 1e-3;
  double rtol = 1e-8;   ///< rk45: relative tolerance per component of x
  double atol = 1e-10;  ///< rk45: absolute tolerance per component of x
  double max_step = std::numeric_limits<double>::infinity();  ///< rk45: largest step, s
  LimitMode position_limits = LimitMode::ignore;
  /// Clip each |tau_i| to the joint's effort limit (where finite); reported in Report.
  bool saturate_torque = true;
  /// Friction of the plant (its Friction parameters) in simulation; false: no friction.
  bool friction = true;
  FrictionRegularization coulomb;  ///< how the Coulomb term is smoothed (tanh, v_s = 0.01)
  /// Constant external wrenches on the links (a payload, a push): the J^T F of the equations
  /// of motion, included in the work W.
  std::vector<ExternalWrench> wrenches;
  /// External wrenches acting in a time window each (a schedule), added to `wrenches`; an
  /// explicit integrator steps over a window's ends as over any other discontinuity.
  std::vector<TimedWrench> timed_wrenches;
};

/// One output sample, at t = 0, dt, 2 dt, ... (the run's last sample may be earlier when a
/// stop ends it).
struct Sample {
  double t = 0;                  ///< s
  Eigen::VectorXd q, qd;         ///< the state (n)
  control::Reference reference;  ///< q_d, qd_d, qdd_d (n); q_d = q when there is no trajectory
  Eigen::VectorXd tau;           ///< the applied torque, after saturation (n), N m (N)
  Eigen::VectorXd tau_f;         ///< friction torque (n)
  Eigen::VectorXd tau_ext;       ///< J^T F of the wrenches acting at t (n), N m (N)
  double kinetic_energy = 0;     ///< K = 1/2 qd^T M qd, J (rotor inertia included)
  double potential_energy = 0;   ///< P(q), J
  double energy = 0;             ///< E = K + P
  double work = 0;  ///< W = int_0^t qd^T (tau - tau_f + J^T F) dt, J: E(t) - E(0) = W(t)
  double lyapunov = std::numeric_limits<double>::quiet_NaN();  ///< the controller's V, if any
};

struct Report {
  double t_end = 0;         ///< the time reached, s
  long steps = 0;           ///< accepted steps
  long rejected_steps = 0;  ///< rk45: steps rejected by the error control
  long evaluations = 0;     ///< evaluations of the closed-loop dynamics (ABA)
  long samples = 0;         ///< samples given to the observer
  /// per joint: evaluations of the dynamics at which its torque was clipped (of `evaluations`)
  std::vector<long> saturated;
  std::vector<long> limit_hits;  ///< per joint: steps that ended beyond a limit (clamp) (n)
  bool stopped = false;          ///< a LimitMode::stop ended the run early
  std::string message;           ///< why it stopped ("" when it ran to the end)
};

using Observer = std::function<void(const Sample&)>;

class ELDYN_API Simulator {
 public:
  /// The plant, the options, and optionally a controller (none: tau = 0) and the trajectory it
  /// tracks (none: the reference is the current state). The controller and the trajectory are
  /// borrowed and must outlive the Simulator. Throws ArgumentError on bad options (dt <= 0, T < 0,
  /// tolerances <= 0) or a controller or trajectory of the wrong size.
  Simulator(const Model& plant, const Options& options, control::Controller* controller = nullptr,
            const control::Trajectory* trajectory = nullptr);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Runs from (q0, qd0) at t = 0 to options.duration, calling `observer` (if any) at every
  /// sample. After the first call of a given size, allocates nothing per step. Throws
  /// NumericalError when the state stops being finite or rk45's step underflows. A controller
  /// with a state starts from the state it has (Controller::get_state) and is left with the
  /// state of the run's end.
  Report run(const VectorRef& q0, const VectorRef& qd0, const Observer& observer = {});

  /// One step of options.dt of the fixed-step integrator (rk4 or euler) from (t, q, qd), in
  /// place, the position limits enforced as in run(): a plant step for the user's own loop
  /// (the controller, if any, runs at every stage; its state, if it has one, is integrated over
  /// the step from and back into the controller). Returns false when LimitMode::stop met a
  /// limit (the state is the step's end). Allocates nothing while within limits. ArgumentError
  /// for rk45 (which chooses its own steps: use run) and for vectors of the wrong size;
  /// NumericalError when the state stops being finite.
  bool step(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd);

  const Options& options() const { return options_; }

 private:
  struct Impl;
  Options options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eldyn::simulation
