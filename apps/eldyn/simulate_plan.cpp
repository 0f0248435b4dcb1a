// eldyn simulate: the options as given made into a plan (simulate.hpp): the names, numbers and
// vectors parsed and checked, every option the run would not use refused, the defaults that
// need the model filled in; the controller and the reference made by the library by name
// (control/factory.hpp).
#include <algorithm>
#include <charconv>
#include <eldyn/control/adaptive_slotine_li.hpp>
#include <eldyn/control/factory.hpp>
#include <stdexcept>

#include "simulate.hpp"

namespace eldyn::cli {

bool given(const CLI::App& sub, const std::string& option) {
  return sub.count(option) > 0;
}

// an option given where nothing uses it is an error, never silently ignored
void refuse_unused(const CLI::App& sub, const std::string& option, bool used,
                   const std::string& why) {
  if (given(sub, option) && !used) throw std::invalid_argument(option + ": " + why);
}

// a number of `option` that must be > 0 (or >= 0)
double positive(const std::string& option, const std::string& text, bool zero_allowed) {
  const double x = parse_number(option, text);
  if (x > 0 || (zero_allowed && x == 0)) return x;
  throw std::invalid_argument(option + " = " + fmt(x, 17) + ": must be a finite number " +
                              (zero_allowed ? ">= 0" : "> 0"));
}

// every entry of a per-joint vector of `option` >= 0
void require_nonnegative(const std::string& option, const std::string& text,
                         const Eigen::VectorXd& v, const std::string& what) {
  const bool one = text.find(',') == std::string::npos;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (v[i] < 0)
      throw std::invalid_argument(
          (one ? option + " = " : option + ": value " + std::to_string(i + 1) + " = ") +
          fmt(v[i], 17) + ": " + what + " must be >= 0");
}

namespace {

// a whole number in [0, 2^64 - 1]
std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(
        "--seed: must be a whole number from 0 to 18446744073709551615, "
        "got " +
        text);
  return x;
}

// the start: the middle of each joint's position limits, 0 where it has none
Eigen::VectorXd middle_of_limits(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.n());
  for (int i = 0; i < model.n(); ++i) {
    const JointLimits& l = model.coordinate_joint(i).limits;
    if (l.has_position) q[i] = 0.5 * (l.lower + l.upper);
  }
  return q;
}

// per joint: `revolute` for a revolute joint, `prismatic` for a prismatic one
Eigen::VectorXd per_joint_type(const Model& model, double revolute, double prismatic) {
  Eigen::VectorXd v(model.n());
  for (int i = 0; i < model.n(); ++i)
    v[i] = model.coordinate_joint(i).joint_type == JointType::prismatic ? prismatic : revolute;
  return v;
}

// the options the chosen controller and trajectory do not use
void refuse_unused_by_law(const CLI::App& sub, const Plan& p) {
  const bool controlled = p.controller != "none", slotine = has_lambda(p.controller);
  const bool goal = !p.task && (p.trajectory == "setpoint" || p.trajectory == "quintic");
  const std::string ctrl = "not used by --controller " + p.controller;
  refuse_unused(sub, "--omega", controlled, ctrl);
  refuse_unused(sub, "--kp", controlled && !slotine,
                ctrl + (slotine ? " (its gains are --lambda and --kd)" : ""));
  refuse_unused(sub, "--kd", controlled, ctrl);
  refuse_unused(sub, "--lambda", slotine,
                ctrl + " (only slotine-li and adaptive-slotine-li have a lambda)");
  refuse_unused(sub, "--factorization", p.controller == "slotine-li",
                ctrl + " (only slotine-li uses a factorization of C)");
  refuse_unused(sub, "--gamma", p.controller == "adaptive-slotine-li",
                ctrl + " (only adaptive-slotine-li adapts)");
  refuse_unused(sub, "--model-error", controlled, ctrl + " (it is the controller's model)");
  refuse_unused(sub, "--seed", given(sub, "--model-error"), "needs --model-error");
  const std::string traj = "not used by --trajectory " + p.trajectory;
  refuse_unused(sub, "--qgoal", goal, traj);
  refuse_unused(sub, "--tf", p.trajectory == "quintic" || p.trajectory == "line", traj);
  refuse_unused(sub, "--amplitude", p.trajectory == "sine", traj);
  refuse_unused(sub, "--frequency", p.trajectory == "sine", traj);
}

// the options the chosen integrator and friction law do not use
void refuse_unused_by_integration(const CLI::App& sub, const SimulateOptions& o) {
  const bool rk45 = o.integrator == "rk45";
  refuse_unused(sub, "--rtol", rk45, "applies to --integrator rk45 only");
  refuse_unused(sub, "--atol", rk45, "applies to --integrator rk45 only");
  refuse_unused(sub, "--friction-velocity", o.friction == "tanh" || o.friction == "stribeck",
                "applies to --friction tanh or stribeck only");
  refuse_unused(sub, "--stribeck-ratio", o.friction == "stribeck",
                "applies to --friction stribeck only");
  refuse_unused(sub, "--stribeck-velocity", o.friction == "stribeck",
                "applies to --friction stribeck only");
  refuse_unused(sub, "--max-step", rk45, "applies to --integrator rk45 only");
}

// the integration: integrator, steps, tolerances, limits, saturation, friction
void parse_integration(const SimulateOptions& o, Plan& p) {
  simulation::Options& s = p.sim;
  s.integrator = simulation::parse_integrator(o.integrator);
  s.dt = positive("--dt", o.dt);
  const bool timed = p.trajectory == "quintic" || p.trajectory == "line";
  if (timed) p.tf = positive("--tf", o.tf);
  s.duration = !o.duration.empty()        ? positive("--duration", o.duration, true)
               : timed                    ? p.tf + 1
               : p.trajectory == "circle" ? 2 * p.period
                                          : 3.0;
  if (!o.rtol.empty()) s.rtol = positive("--rtol", o.rtol);
  if (!o.atol.empty()) s.atol = positive("--atol", o.atol);
  s.position_limits = simulation::parse_limit_mode(o.limits);
  s.saturate_torque = !o.no_saturation;
  s.friction = o.friction != "none";
  if (s.friction) s.coulomb.law = parse_coulomb_law(o.friction);
  if (!o.friction_velocity.empty())
    s.coulomb.velocity_scale = positive("--friction-velocity", o.friction_velocity);
  if (!o.stribeck_ratio.empty())
    s.coulomb.stribeck_ratio = positive("--stribeck-ratio", o.stribeck_ratio);
  if (!o.stribeck_velocity.empty())
    s.coulomb.stribeck_velocity = positive("--stribeck-velocity", o.stribeck_velocity);
  if (!o.max_step.empty()) s.max_step = positive("--max-step", o.max_step);
}

// q_goal: given, or q0 + 0.5 rad (0.1 m) clipped into the limits
Eigen::VectorXd goal(const SimulateOptions& o, const Model& model, const Eigen::VectorXd& q0) {
  if (!o.qgoal.empty()) return parse_joint_vector("--qgoal", o.qgoal, model.n());
  Eigen::VectorXd q = q0 + per_joint_type(model, 0.5, 0.1);
  for (int i = 0; i < model.n(); ++i) {
    const JointLimits& l = model.coordinate_joint(i).limits;
    if (l.has_position) q[i] = std::clamp(q[i], l.lower, l.upper);
  }
  return q;
}

// the gains given on the command line (each checked >= 0); the controller's defaults otherwise.
// A task-space controller's are per task row (m), task-passivity's kd per joint.
void parse_gains(const SimulateOptions& o, int n, Plan& p) {
  const int m = p.task ? task_dimension(p.task_frame.rows) : n;
  if (!o.kp.empty()) p.kp = parse_joint_vector("--kp", o.kp, m);
  if (!o.kd.empty())
    p.kd = parse_joint_vector("--kd", o.kd, p.controller == "task-passivity" ? n : m);
  require_nonnegative("--kp", o.kp, p.kp, "a gain");
  require_nonnegative("--kd", o.kd, p.kd, "a gain");
  if (!has_lambda(p.controller)) return;
  if (!o.lambda.empty()) p.lambda = parse_joint_vector("--lambda", o.lambda, m);
  require_nonnegative("--lambda", o.lambda, p.lambda, "a gain");
}

}  // namespace

Plan parse_settings(const CLI::App& sub, const SimulateOptions& o) {
  Plan p;
  p.controller = o.controller;
  const bool controlled = p.controller != "none";
  const bool task = control::is_task_controller(p.controller);
  p.trajectory = !o.trajectory.empty() ? o.trajectory
                 : task                ? "line"
                 : controlled          ? "quintic"
                                       : "none";
  p.trajectory_file = trajectory_file(p.trajectory);
  if (!p.trajectory_file.empty()) p.trajectory = "file";
  parse_interaction_settings(sub, o, p);
  refuse_unused_by_law(sub, p);
  refuse_unused_by_integration(sub, o);
  parse_integration(o, p);
  // the controller
  p.factorization = lagrange::parse_factorization(o.factorization);
  if (controlled) p.omega = positive("--omega", o.omega);
  p.model_error = parse_number("--model-error", o.model_error);
  if (!(p.model_error >= 0 && p.model_error < 100))
    throw std::invalid_argument("--model-error = " + fmt(p.model_error, 17) +
                                ": must be >= 0 and < 100 (percent)");
  p.seed = parse_seed(o.seed);
  if (!o.gamma.empty()) p.gamma = positive("--gamma", o.gamma);
  return p;
}

void resolve_vectors(const SimulateOptions& o, const Model& model, Plan& p,
                     const control::FileTrajectory* file) {
  const int n = model.n();
  // a file's start: q_d(0), qd_d(0), and its duration
  control::Reference start(n);
  if (file) file->evaluate(0, start);
  if (file && o.duration.empty()) p.sim.duration = file->t_end();
  p.q0 = !o.q0.empty() ? parse_joint_vector("--q0", o.q0, n)
         : file        ? start.q
                       : middle_of_limits(model);
  p.qd0 = !o.qd0.empty() ? parse_joint_vector("--qd0", o.qd0, n)
          : file         ? start.qd
                         : Eigen::VectorXd::Zero(n);
  if (!p.task && (p.trajectory == "setpoint" || p.trajectory == "quintic"))
    p.qgoal = goal(o, model, p.q0);
  if (p.trajectory == "sine") {
    p.amplitude = o.amplitude.empty() ? per_joint_type(model, 0.3, 0.05)
                                      : parse_joint_vector("--amplitude", o.amplitude, n);
    p.frequency = parse_joint_vector("--frequency", o.frequency, n);
    require_nonnegative("--frequency", o.frequency, p.frequency, "a frequency");
  }
  if (p.controller != "none") parse_gains(o, n, p);
  resolve_interaction(o, model, p);
}

std::unique_ptr<control::Controller> make_controller(Plan& p, const Model& plant,
                                                     const Model& controller_model) {
  // the default gains: inertia-scaled at the goal (the centre of a sine, the start without a
  // reference), on the controller's model
  control::ControllerOptions c;
  if (p.controller != "none") {
    c.omega = p.omega;
    c.kp = p.kp, c.kd = p.kd, c.lambda = p.lambda;
    c.q = p.qgoal.size() ? p.qgoal : p.q0;
    c.factorization = p.factorization;
  }
  if (p.controller == "adaptive-slotine-li") {
    c.gamma = p.gamma;
    c.true_parameters = parameters(plant);
  }
  if (p.task) {
    c.task = p.task_frame;
    c.task_trajectory = make_task_trajectory(p);
  }
  auto controller = control::make_controller(p.controller, controller_model, c);
  // the gains it took, for the summary
  p.kp = p.kd = p.lambda = Eigen::VectorXd();
  if (const auto* pd = dynamic_cast<const control::PdGravity*>(controller.get()))
    p.kp = pd->kp(), p.kd = pd->kd();
  if (const auto* ct = dynamic_cast<const control::ComputedTorque*>(controller.get()))
    p.kp = ct->kp(), p.kd = ct->kd();
  if (const auto* sl = dynamic_cast<const control::SlotineLi*>(controller.get()))
    p.lambda = sl->lambda(), p.kd = sl->kd();
  if (const auto* a = dynamic_cast<const control::AdaptiveSlotineLi*>(controller.get()))
    p.lambda = a->lambda(), p.kd = a->kd(), p.gamma = a->gamma();
  if (const auto* t = dynamic_cast<const control::TaskController*>(controller.get()))
    p.kp = t->gains().kp, p.kd = t->gains().kd, p.lambda = t->gains().lambda;
  return controller;
}

std::string trajectory_file(const std::string& trajectory) {
  return trajectory.rfind("file:", 0) == 0 ? trajectory.substr(5) : "";
}

std::unique_ptr<control::Trajectory> make_trajectory(const Plan& p, const Model& model) {
  // a task-space controller's joint reference: its posture, q0
  if (p.task) return std::make_unique<control::Setpoint>(p.q0);
  control::TrajectoryOptions t;
  if (p.trajectory == "file") {
    t.path = p.trajectory_file;
    t.joints = model.joint_names();
  }
  if (p.trajectory == "quintic" || p.trajectory == "sine") t.q0 = p.q0;
  if (p.trajectory == "setpoint" || p.trajectory == "quintic") t.q_goal = p.qgoal;
  t.tf = p.tf;
  t.amplitude = p.amplitude;
  t.frequency = p.frequency;
  return control::make_trajectory(p.trajectory, t);
}

}  // namespace eldyn::cli
