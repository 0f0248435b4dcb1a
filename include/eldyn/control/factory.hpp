// Controllers and trajectories made by name, as `eldyn simulate --controller NAME --trajectory
// NAME` and the Python module name them:
//
//   eldyn::control::ControllerOptions o;          // the default gains: bandwidth omega = 10 rad/s
//   o.q = q_goal;                                 // ... on the inertia at the goal
//   auto ctrl = eldyn::control::make_controller("slotine-li", model, o);
//   eldyn::control::TrajectoryOptions t;
//   t.q0 = q0, t.q_goal = q_goal, t.tf = 2;
//   auto path = eldyn::control::make_trajectory("quintic", t);
//
// The name "none" gives an empty pointer: no controller (tau = 0) or no reference, as
// simulation::Simulator takes them. Every option that the named controller or trajectory does
// not use must be left empty: an ArgumentError says so, never silently ignored.
#pragma once

#include <eldyn/control/controller.hpp>
#include <eldyn/control/task_trajectory.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/export.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/task_space.hpp>
#include <memory>
#include <string>
#include <vector>

namespace eldyn::control {

/// "none", "pd-gravity", "computed-torque", "slotine-li", "adaptive-slotine-li", and the
/// task-space "osc", "impedance", "task-passivity": the names make_controller knows.
ELDYN_API const std::vector<std::string>& controller_names();

/// "setpoint", "quintic", "sine", "file", "none": the names make_trajectory knows.
ELDYN_API const std::vector<std::string>& trajectory_names();

/// What a controller is made with. A gain left empty takes its default from omega:
///   pd-gravity       kp = omega^2 M_ii(q) N m/rad,  kd = 2 omega M_ii(q) N m s/rad
///   computed-torque  kp = omega^2 1/s^2,            kd = 2 omega 1/s
///   slotine-li       lambda = omega 1/s,            kd = 2 omega M_ii(q) N m s/rad
///   adaptive-slotine-li  as slotine-li, and gamma = 1 (Gamma = gamma 1)
/// (inertia_scaled_gains: M on the controller's model, rotor inertia included). A gain given has
/// n entries, all finite and >= 0. The task-space controllers (task_controllers.hpp) need `task`
/// and take kp, kd, lambda per task row (m), their posture gains per joint:
///   osc             kp = omega^2, kd = 2 omega (m);  kp_null = omega^2 / 4, kd_null = omega
///   impedance       kp = omega^2 Lambda_kk(q), kd = 2 omega Lambda_kk(q) (m, the task's
///                   inertia, the orientation rows' mean for all three: an isotropic
///                   stiffness); kp_null = 0, kd_null = 0.2 omega M_ii(q) (joint damping)
///   task-passivity  lambda = omega (m), kd = 2 omega M_ii(q) (n); kp_null = omega^2 / 4,
///                   kd_null = omega
struct ControllerOptions {
  double omega = 10;       ///< the default gains' bandwidth, rad/s, > 0 (used when one is empty)
  Eigen::VectorXd kp;      ///< pd-gravity, computed-torque (n)
  Eigen::VectorXd kd;      ///< every controller (n)
  Eigen::VectorXd lambda;  ///< slotine-li, adaptive-slotine-li (n)
  Eigen::VectorXd q;       ///< where M_ii(q) of the default gains is taken (n); empty: q = 0
  /// slotine-li: the C of its law (alternative only with slotine-li).
  lagrange::Factorization factorization = lagrange::Factorization::christoffel;
  /// adaptive-slotine-li: the adaptation gain, > 0; 0 (not given): the default, 1.
  double gamma = 0;
  /// adaptive-slotine-li: the plant's pi (num_parameters), known in simulation, for its
  /// Lyapunov function (AdaptiveSlotineLi::set_true_parameters); empty: V is NaN.
  Eigen::VectorXd true_parameters;
  /// osc, impedance, task-passivity: the task (its frame >= 0; -1: none), the posture gains
  /// (n; empty: the defaults) and the reference torque() follows (may be set later).
  TaskFrame task{};
  Eigen::VectorXd kp_null, kd_null;
  std::shared_ptr<const TaskTrajectory> task_trajectory;
};

/// The task-space controller names: osc, impedance, task-passivity.
ELDYN_API bool is_task_controller(const std::string& name);

/// The controller `name` (controller_names()) on `model` (the controller's model, which may
/// differ from the plant's: model_error.hpp), with the given gains or their defaults: a
/// PdGravity, ComputedTorque, SlotineLi or AdaptiveSlotineLi, whose kp(), kd(), lambda(),
/// gamma() say the gains it took;
/// an empty pointer for "none". Throws ArgumentError "unknown controller 'x' (valid: none,
/// pd-gravity, ...)" on another name, naming the option when one is given that the controller
/// does not use or a gain or omega is bad.
ELDYN_API std::unique_ptr<Controller> make_controller(const std::string& name, const Model& model,
                                                      const ControllerOptions& options = {});

/// What a trajectory is made with; each one uses only some of them:
///   setpoint  q_goal                            q_d = q_goal
///   quintic   q0, q_goal, tf                    from q0 to q_goal in tf s, then holds (Quintic)
///   sine      q0, amplitude, frequency          q_d = q0 + A sin(2 pi f t) (Sinusoid)
///   file      path, joints                      interpolated from a CSV file (FileTrajectory)
/// The vectors have one entry per joint, all of the same size n.
struct TrajectoryOptions {
  Eigen::VectorXd q0;               ///< quintic: the start; sine: the centre (rad or m)
  Eigen::VectorXd q_goal;           ///< setpoint, quintic: the goal (rad or m)
  double tf = 2;                    ///< quintic: its duration, s, > 0
  Eigen::VectorXd amplitude;        ///< sine: A, rad or m
  Eigen::VectorXd frequency;        ///< sine: f >= 0, Hz
  std::string path;                 ///< file: the CSV file
  std::vector<std::string> joints;  ///< file: the joint names in q order (its columns' names)
};

/// The trajectory `name` (trajectory_names()): a Setpoint, Quintic, Sinusoid or FileTrajectory;
/// an empty pointer for "none". Throws ArgumentError "unknown trajectory 'x' (valid: setpoint,
/// ...)" on another name, naming the vector when one it needs is missing, one it does not use is
/// given, or one has the wrong size or a bad value; ModelError naming the file, line and column
/// for a bad file (FileTrajectory).
ELDYN_API std::unique_ptr<Trajectory> make_trajectory(const std::string& name,
                                                      const TrajectoryOptions& options);

}  // namespace eldyn::control
