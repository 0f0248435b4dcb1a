// Controllers and trajectories by name (control/factory.hpp).
#include <algorithm>
#include <cmath>
#include <eldyn/control/adaptive_slotine_li.hpp>
#include <eldyn/control/computed_torque.hpp>
#include <eldyn/control/factory.hpp>
#include <eldyn/control/pd_gravity.hpp>
#include <eldyn/control/slotine_li.hpp>
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/error.hpp>

namespace eldyn::control {
namespace {

// "a, b, c"
std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& x : names) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// ArgumentError "unknown <what> 'name' (valid: ...)" unless `name` is one of `valid`
void require_known(const char* what, const std::string& name,
                   const std::vector<std::string>& valid) {
  if (std::find(valid.begin(), valid.end(), name) == valid.end())
    throw ArgumentError("unknown " + std::string(what) + " '" + name +
                        "' (valid: " + joined(valid) + ")");
}

// an option given to a controller or trajectory that does not use it
void refuse_unused(const char* option, const Eigen::VectorXd& value, bool used,
                   const std::string& why) {
  if (value.size() && !used) throw ArgumentError(std::string(option) + ": " + why);
}

// the options that `name` does not use are empty
void refuse_unused(const std::string& name, const ControllerOptions& o) {
  const bool controlled = name != "none", adaptive = name == "adaptive-slotine-li";
  const bool task = is_task_controller(name), passivity = name == "task-passivity";
  const bool slotine = name == "slotine-li" || adaptive || passivity;
  const std::string why = "not used by controller " + name;
  refuse_unused("kp", o.kp, controlled && !slotine,
                why + (slotine ? " (its gains are lambda and kd)" : ""));
  refuse_unused("kd", o.kd, controlled, why);
  refuse_unused("lambda", o.lambda, slotine,
                why + " (only slotine-li, adaptive-slotine-li and task-passivity have a lambda)");
  const std::string task_why = why + " (only osc, impedance and task-passivity have a task)";
  refuse_unused("kp_null", o.kp_null, task, task_why);
  refuse_unused("kd_null", o.kd_null, task, task_why);
  if (!task && (o.task.frame != -1 || o.task_trajectory))
    throw ArgumentError(std::string(o.task_trajectory ? "task_trajectory" : "task") + ": " +
                        task_why);
  if (task && o.task.frame < 0)
    throw ArgumentError("task: controller " + name + " needs a task frame (task.frame >= 0)");
  refuse_unused("q", o.q, controlled, why);
  if (o.factorization != lagrange::Factorization::christoffel && name != "slotine-li")
    throw ArgumentError("factorization " + std::string(lagrange::to_string(o.factorization)) +
                        ": " + why + " (only slotine-li uses a factorization of C)");
  refuse_unused("true_parameters", o.true_parameters, adaptive,
                why + " (only adaptive-slotine-li has a parameter estimate)");
  if (o.gamma != 0 && !adaptive)
    throw ArgumentError("gamma: " + why + " (only adaptive-slotine-li adapts)");
}

// the adaptive law with its gamma (default 1) and, when given, the plant's pi for V
std::unique_ptr<Controller> adaptive(const Model& model, const Eigen::VectorXd& lambda,
                                     const Eigen::VectorXd& kd, const ControllerOptions& o) {
  auto c = std::make_unique<AdaptiveSlotineLi>(model, lambda, kd, o.gamma == 0 ? 1.0 : o.gamma);
  if (o.true_parameters.size()) c->set_true_parameters(o.true_parameters);
  return c;
}

// the inertia-scaled defaults kp = omega^2 M_ii(q), kd = 2 omega M_ii(q) on `model`
void inertia_scaled(const Model& model, const ControllerOptions& o, Eigen::VectorXd& kp,
                    Eigen::VectorXd& kd) {
  const int n = model.n();
  const Eigen::VectorXd q = o.q.size() ? o.q : Eigen::VectorXd::Zero(n);
  check_vector("q", q, n);
  kp.resize(n);
  kd.resize(n);
  inertia_scaled_gains(model, q, o.omega, kp, kd);
}

// the default posture gains: kp_null = omega^2 / 4, kd_null = omega (1/s^2, 1/s), unless given
void posture_defaults(const ControllerOptions& o, int n, TaskGains& g) {
  g.kp_null = o.kp_null.size() ? o.kp_null : Eigen::VectorXd::Constant(n, 0.25 * o.omega * o.omega);
  g.kd_null = o.kd_null.size() ? o.kd_null : Eigen::VectorXd::Constant(n, o.omega);
}

// impedance: K = omega^2 Lambda_kk(q), D = 2 omega Lambda_kk(q); joint damping 0.2 omega M_ii(q)
void impedance_defaults(const Model& model, const ControllerOptions& o, TaskGains& g) {
  const int n = model.n();
  const Eigen::VectorXd q = o.q.size() ? o.q : Eigen::VectorXd::Zero(n);
  check_vector("q", q, n);
  Data data(model);
  task_space_inertia(model, data, q, o.task);
  // the orientation rows share their mean inertia: an isotropic stiffness, whose potential
  // 1/2 k |e_o|^2 has the law's torque as its exact gradient
  Eigen::VectorXd lambda = data.Lambda.diagonal();
  if (o.task.rows != TaskRows::position) {
    const Eigen::Index first = o.task.rows == TaskRows::all ? 3 : 0;
    lambda.segment<3>(first).setConstant(lambda.segment<3>(first).mean());
  }
  if (!g.kp.size()) g.kp = o.omega * o.omega * lambda;
  if (!g.kd.size()) g.kd = 2 * o.omega * lambda;
  Eigen::VectorXd kp0(n), kd0(n);
  inertia_scaled_gains(model, q, o.omega, kp0, kd0);
  g.kp_null = o.kp_null.size() ? o.kp_null : Eigen::VectorXd::Zero(n);
  g.kd_null = o.kd_null.size() ? o.kd_null : Eigen::VectorXd(0.1 * kd0);
}

// osc, impedance, task-passivity with the given gains or their defaults, and the trajectory
std::unique_ptr<TaskController> task_controller(const std::string& name, const Model& model,
                                                const ControllerOptions& o) {
  const int m = task_dimension(o.task.rows), n = model.n();
  TaskGains g;
  g.kp = o.kp, g.kd = o.kd, g.lambda = o.lambda;
  std::unique_ptr<TaskController> c;
  if (name == "osc") {
    if (!g.kp.size()) g.kp = Eigen::VectorXd::Constant(m, o.omega * o.omega);
    if (!g.kd.size()) g.kd = Eigen::VectorXd::Constant(m, 2 * o.omega);
    posture_defaults(o, n, g);
    c = std::make_unique<OperationalSpace>(model, o.task, g);
  } else if (name == "impedance") {
    impedance_defaults(model, o, g);
    c = std::make_unique<CartesianImpedance>(model, o.task, g);
  } else {
    if (!g.lambda.size()) g.lambda = Eigen::VectorXd::Constant(m, o.omega);
    if (!g.kd.size()) {
      Eigen::VectorXd kp0;
      inertia_scaled(model, o, kp0, g.kd);
    }
    posture_defaults(o, n, g);
    c = std::make_unique<TaskPassivity>(model, o.task, g);
  }
  c->set_trajectory(o.task_trajectory);
  return c;
}

}  // namespace

const std::vector<std::string>& controller_names() {
  static const std::vector<std::string> names{
      "none", "pd-gravity", "computed-torque", "slotine-li", "adaptive-slotine-li",
      "osc",  "impedance",  "task-passivity"};
  return names;
}

bool is_task_controller(const std::string& name) {
  return name == "osc" || name == "impedance" || name == "task-passivity";
}

const std::vector<std::string>& trajectory_names() {
  static const std::vector<std::string> names{"setpoint", "quintic", "sine", "file", "none"};
  return names;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const Model& model,
                                            const ControllerOptions& options) {
  require_known("controller", name, controller_names());
  refuse_unused(name, options);
  if (name == "none") return nullptr;
  const int n = model.n();
  if (is_task_controller(name)) {
    if (!(options.omega > 0) || !std::isfinite(options.omega))
      throw ArgumentError("omega = " + std::to_string(options.omega) +
                          ": the bandwidth must be > 0 rad/s");
    return task_controller(name, model, options);
  }
  // the defaults of the gains not given: computed torque's are accelerations, the others'
  // inertia-scaled on the controller's model
  Eigen::VectorXd kp = options.kp, kd = options.kd, lambda = options.lambda;
  if (name == "computed-torque") {
    if (!(options.omega > 0) || !std::isfinite(options.omega))
      throw ArgumentError("omega = " + std::to_string(options.omega) +
                          ": the bandwidth must be > 0 rad/s");
    if (!kp.size()) kp = Eigen::VectorXd::Constant(n, options.omega * options.omega);
    if (!kd.size()) kd = Eigen::VectorXd::Constant(n, 2 * options.omega);
    return std::make_unique<ComputedTorque>(model, kp, kd);
  }
  const bool slotine = name == "slotine-li" || name == "adaptive-slotine-li";
  if (!kd.size() || (!slotine && !kp.size())) {
    Eigen::VectorXd kp0, kd0;
    inertia_scaled(model, options, kp0, kd0);
    if (!kp.size() && !slotine) kp = kp0;
    if (!kd.size()) kd = kd0;
  }
  if (!slotine) return std::make_unique<PdGravity>(model, kp, kd);
  if (!lambda.size()) lambda = Eigen::VectorXd::Constant(n, options.omega);
  if (name == "adaptive-slotine-li") return adaptive(model, lambda, kd, options);
  return std::make_unique<SlotineLi>(model, lambda, kd, options.factorization);
}

std::unique_ptr<Trajectory> make_trajectory(const std::string& name,
                                            const TrajectoryOptions& options) {
  require_known("trajectory", name, trajectory_names());
  const TrajectoryOptions& o = options;
  const bool goal = name == "setpoint" || name == "quintic", sine = name == "sine";
  const std::string why = "not used by trajectory " + name;
  refuse_unused("q0", o.q0, name == "quintic" || sine, why);
  refuse_unused("q_goal", o.q_goal, goal, why);
  refuse_unused("amplitude", o.amplitude, sine, why);
  refuse_unused("frequency", o.frequency, sine, why);
  const bool file = name == "file";
  if (!file && (!o.path.empty() || !o.joints.empty()))
    throw ArgumentError(std::string(o.path.empty() ? "joints" : "path") + ": " + why +
                        " (only a file trajectory reads a file)");
  if (file && (o.path.empty() || o.joints.empty()))
    throw ArgumentError(std::string(o.path.empty() ? "path" : "joints") +
                        ": needed by trajectory file");
  // the vectors it needs
  const auto need = [&name](const char* option, const Eigen::VectorXd& v) {
    if (!v.size()) throw ArgumentError(std::string(option) + ": needed by trajectory " + name);
  };
  if (name == "quintic" || sine) need("q0", o.q0);
  if (goal) need("q_goal", o.q_goal);
  if (sine) {
    need("amplitude", o.amplitude);
    need("frequency", o.frequency);
  }
  if (name == "setpoint") return std::make_unique<Setpoint>(o.q_goal);
  if (name == "quintic") return std::make_unique<Quintic>(o.q0, o.q_goal, o.tf);
  if (sine) return std::make_unique<Sinusoid>(o.q0, o.amplitude, o.frequency);
  if (file) return std::make_unique<FileTrajectory>(o.path, o.joints);
  return nullptr;
}

}  // namespace eldyn::control
