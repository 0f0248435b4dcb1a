// eldyn simulate: interaction. The task of a task-space controller (--frame, --rows, --damping,
// and its reference --trajectory setpoint|line|circle with --xgoal, --tf, --radius, --period),
// the external wrenches (--wrench FRAME:T0:T1:fx,fy,fz[,mx,my,mz], repeatable) and the momentum
// observer (--observer K, --threshold, --observer-factorization): their options, what they add
// to the CSV sample by sample, and their part of the summary (simulate.hpp).
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "simulate.hpp"

namespace eldyn::cli {
namespace {

const std::vector<std::string> kTaskTrajectories{"setpoint", "line", "circle"};

// "a:b:c" split at every ':'
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  std::string part;
  while (std::getline(s, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

// one --wrench FRAME:T0:T1:fx,fy,fz[,mx,my,mz] at the frame's origin (the frame name may hold
// ':', the last three fields are read from the right)
simulation::TimedWrench parse_wrench(const std::string& spec, const Model& model,
                                     const std::string& path) {
  const std::string option = "--wrench " + spec;
  std::vector<std::string> parts = split(spec, ':');
  if (parts.size() < 4)
    throw std::invalid_argument(option + ": expected FRAME:T0:T1:fx,fy,fz[,mx,my,mz]");
  const std::string values = parts.back(), t1 = parts[parts.size() - 2],
                    t0 = parts[parts.size() - 3];
  parts.resize(parts.size() - 3);
  std::string name = parts[0];
  for (size_t i = 1; i < parts.size(); ++i) name += ":" + parts[i];
  const Frame& frame =
      model.frames()[static_cast<size_t>(frame_named(model, path, name, "--wrench"))];
  if (frame.body < 0)
    throw std::invalid_argument(option + ": frame '" + name +
                                "' is fixed to the root: a wrench there moves nothing");
  simulation::TimedWrench w;
  w.t0 = parse_number(option + ": T0", t0);
  w.t1 = parse_number(option + ": T1", t1);
  if (!(w.t0 >= 0 && w.t1 > w.t0))
    throw std::invalid_argument(option + ": needs 0 <= T0 < T1, got T0 = " + fmt(w.t0, 6) +
                                ", T1 = " + fmt(w.t1, 6));
  const std::vector<std::string> f = split(values, ',');
  if (f.size() != 3 && f.size() != 6)
    throw std::invalid_argument(option + ": expected 3 force or 6 force and moment values, got " +
                                std::to_string(f.size()));
  w.wrench.body = frame.body;
  w.wrench.point = frame.pose.translation();
  for (int k = 0; k < 3; ++k) w.wrench.force[k] = parse_number(option, f[static_cast<size_t>(k)]);
  if (f.size() == 6)
    for (int k = 0; k < 3; ++k)
      w.wrench.moment[k] = parse_number(option, f[static_cast<size_t>(3 + k)]);
  return w;
}

// --xgoal x,y,z[,roll,pitch,yaw]: R = Rz(yaw) Ry(pitch) Rx(roll); the start's orientation when
// only the position is given
Pose parse_goal(const std::string& text, const Pose& start) {
  const std::vector<std::string> f = split(text, ',');
  if (f.size() != 3 && f.size() != 6)
    throw std::invalid_argument("--xgoal " + text +
                                ": expected x,y,z (m) or x,y,z,roll,pitch,yaw (rad), got " +
                                std::to_string(f.size()) + " values");
  double v[6] = {};
  for (size_t k = 0; k < f.size(); ++k) v[k] = parse_number("--xgoal", f[k]);
  Pose goal = start;
  goal.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  if (f.size() == 6)
    goal.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  return goal;
}

// the task's options go with a task-space controller, its reference's with that reference
void refuse_unused_by_task(const CLI::App& sub, const Plan& p) {
  const std::string why = "applies to --controller osc, impedance or task-passivity only";
  for (const char* option : {"--frame", "--rows", "--damping"})
    refuse_unused(sub, option, p.task, why);
  const bool goal = p.task && (p.trajectory == "setpoint" || p.trajectory == "line");
  refuse_unused(sub, "--xgoal", goal, p.task ? "not used by --trajectory " + p.trajectory : why);
  for (const char* option : {"--radius", "--period"})
    refuse_unused(sub, option, p.task && p.trajectory == "circle",
                  p.task ? "not used by --trajectory " + p.trajectory : why);
  const bool task_reference = p.trajectory == "line" || p.trajectory == "circle";
  if (task_reference && !p.task)
    throw std::invalid_argument("--trajectory " + p.trajectory + ": " + why +
                                " (a joint controller follows setpoint, quintic, sine or a file)");
  if (p.task && std::find(kTaskTrajectories.begin(), kTaskTrajectories.end(), p.trajectory) ==
                    kTaskTrajectories.end())
    throw std::invalid_argument("--trajectory " + p.trajectory + ": --controller " + p.controller +
                                " follows setpoint, line or circle");
}

}  // namespace

void add_interaction_options(CLI::App& sub, SimulateOptions& o) {
  sub.add_option("--frame", o.frame,
                 "osc, impedance, task-passivity: the frame whose pose they control (its origin, "
                 "root axes)")
      ->type_name("F");
  sub.add_option("--rows", o.rows, "the task's rows: all (default), position, orientation")
      ->type_name("ROWS")
      ->check(CLI::IsMember({"all", "position", "orientation"}));
  sub.add_option("--damping", o.damping,
                 "the task's damping lambda >= 0 (default 0): Lambda = (J M^-1 J^T + lambda^2 "
                 "1)^-1 stays bounded at a singularity")
      ->type_name("L");
  sub.add_option("--xgoal", o.xgoal,
                 "setpoint, line: the frame's goal x,y,z (m, root frame) or x,y,z,roll,pitch,yaw "
                 "(rad, R = Rz Ry Rx); default: the start 0.1 m along the root's x, its "
                 "orientation kept")
      ->type_name("X");
  sub.add_option("--radius", o.radius, "circle: its radius, m (default 0.05)")->type_name("R");
  sub.add_option("--period", o.period, "circle: one turn, s (default 2)")->type_name("T");
  sub.add_option("--wrench", o.wrenches,
                 "an external wrench fx,fy,fz[,mx,my,mz] (N, N m, root axes) at the frame's "
                 "origin from T0 to T1 s; repeatable")
      ->type_name("FRAME:T0:T1:F");
  sub.add_option("--observer", o.observer,
                 "the momentum observer with gains K_O (1/s): CSV columns r_<joint>, "
                 "tau_ext_<joint> and collision")
      ->type_name("K");
  sub.add_option("--threshold", o.threshold,
                 "--observer: the collision flag rises when some |r_i| exceeds it, N m or N "
                 "(default 1)")
      ->type_name("V or V1,...,Vn");
  sub.add_option("--observer-factorization", o.observer_factorization,
                 "--observer: the C of its C^T qd, christoffel (default) or alternative (C': "
                 "the estimate is wrong while the arm moves)")
      ->type_name("F")
      ->check(CLI::IsMember({"christoffel", "alternative"}));
}

void parse_interaction_settings(const CLI::App& sub, const SimulateOptions& o, Plan& p) {
  p.task = control::is_task_controller(p.controller);
  refuse_unused_by_task(sub, p);
  if (p.task && o.frame.empty())
    throw std::invalid_argument("--frame: needed by --controller " + p.controller +
                                " (the frame whose pose it controls)");
  if (p.task) p.task_frame.rows = task_rows_from_string(o.rows);
  if (!o.damping.empty()) p.task_frame.damping = positive("--damping", o.damping, true);
  p.radius = positive("--radius", o.radius);
  p.period = positive("--period", o.period);
  refuse_unused(sub, "--threshold", !o.observer.empty(), "needs --observer");
  refuse_unused(sub, "--observer-factorization", !o.observer.empty(), "needs --observer");
  p.observer_factorization = lagrange::parse_factorization(o.observer_factorization);
}

void resolve_interaction(const SimulateOptions& o, const Model& model, Plan& p) {
  const int n = model.n();
  for (const std::string& spec : o.wrenches)
    p.sim.timed_wrenches.push_back(parse_wrench(spec, model, o.model.path));
  if (!o.observer.empty()) {
    p.observer = parse_joint_vector("--observer", o.observer, n);
    for (int i = 0; i < n; ++i)
      if (!(p.observer[i] > 0))
        throw std::invalid_argument("--observer: K_O must be > 0, got " + fmt(p.observer[i], 6));
    p.threshold = parse_joint_vector("--threshold", o.threshold, n);
    require_nonnegative("--threshold", o.threshold, p.threshold, "a threshold");
  }
  if (!p.task) return;
  // the task: its frame, the pose at q0 and the goal
  p.task_frame.frame = frame_named(model, o.model.path, o.frame);
  if (model.frames()[static_cast<size_t>(p.task_frame.frame)].body < 0)
    throw std::invalid_argument("--frame " + o.frame + ": fixed to the root, no joint moves it");
  Data data(model);
  p.start = frame_pose(model, data, p.q0, p.task_frame.frame);
  p.xgoal = p.start;
  p.xgoal.translation() += Eigen::Vector3d(0.1, 0, 0);
  if (!o.xgoal.empty()) p.xgoal = parse_goal(o.xgoal, p.start);
}

std::shared_ptr<const control::TaskTrajectory> make_task_trajectory(const Plan& p) {
  if (!p.task) return nullptr;
  if (p.trajectory == "setpoint") return std::make_shared<control::TaskSetpoint>(p.xgoal);
  if (p.trajectory == "line") return std::make_shared<control::TaskLine>(p.start, p.xgoal, p.tf);
  return std::make_shared<control::TaskCircle>(p.start, p.radius, p.period);
}

Interaction::Interaction(const Plan& p, const Model& model, const control::Controller* controller)
    : p_(p), model_(model), data_(model_) {
  const int n = model_.n();
  stats_.task = p.task;
  stats_.observer = p.observer.size() > 0;
  if (const auto* c = dynamic_cast<const control::TaskController*>(controller))
    trajectory_ = c->trajectory();
  if (stats_.observer) {
    observer_ =
        std::make_unique<control::MomentumObserver>(model_, p.observer, p.observer_factorization);
    settle_ = 5 / p.observer.minCoeff();
  }
  columns_.tau_ext = columns_.r = tau_prev_ = Eigen::VectorXd::Zero(n);
}

Interaction::~Interaction() = default;

void Interaction::sample(const simulation::Sample& s) {
  columns_.tau_ext = s.tau_ext;
  if (trajectory_) task_sample(s);
  if (observer_) observer_sample(s);
}

void Interaction::task_sample(const simulation::Sample& s) {
  // the frame's position and the reference's; |p_d - p| and |log(R_d R^T)|
  trajectory_->evaluate(s.t, x_);
  const Pose pose = frame_pose(model_, data_, s.q, p_.task_frame.frame);
  const double dp = (x_.p - pose.translation()).norm();
  const double de = control::orientation_error(x_.R, pose.linear()).norm();
  for (int k = 0; k < 3; ++k) {
    columns_.task[k] = pose.translation()[k];
    columns_.task[3 + k] = x_.p[k];
  }
  columns_.task[6] = dp;
  columns_.task[7] = de;
  stats_.position_max = std::max(stats_.position_max, dp);
  stats_.orientation_max = std::max(stats_.orientation_max, de);
  stats_.position_end = dp;
  stats_.orientation_end = de;
}

void Interaction::observer_sample(const simulation::Sample& s) {
  // r: reset at the first sample, then one update per sample spacing with the mean torque of
  // the period (the applied torque varies within it)
  if (t_prev_ < 0) {
    observer_->reset(s.q, s.qd);
  } else {
    observer_->update(s.q, s.qd, 0.5 * (tau_prev_ + s.tau), s.t - t_prev_);
  }
  t_prev_ = s.t;
  tau_prev_ = s.tau;
  columns_.r = observer_->residual();
  // the collision flag, its first rise and its last fall
  const bool flag = observer_->collision(p_.threshold);
  if (flag && !flag_) {
    ++stats_.collision_rises;
    if (stats_.collision_first < 0) stats_.collision_first = s.t;
  }
  if (!flag && flag_) stats_.collision_cleared = s.t;
  flag_ = columns_.collision = flag;
  // the error at the samples 5 / K_O or more after every change of the wrenches
  const double tau_ext = s.tau_ext.cwiseAbs().maxCoeff();
  stats_.tau_ext_max = std::max(stats_.tau_ext_max, tau_ext);
  bool settled = s.t >= settle_;
  for (const simulation::TimedWrench& w : p_.sim.timed_wrenches)
    for (const double change : {w.t0, w.t1})
      settled = settled && !(change <= s.t && s.t < change + settle_);
  if (!settled) return;
  ++stats_.settled;
  stats_.observer_error =
      std::max(stats_.observer_error, (columns_.r - s.tau_ext).cwiseAbs().maxCoeff());
}

namespace {

// a vector in 6 digits, or one number "(every row)" when its entries are equal
std::string gains_text(const Eigen::VectorXd& v, const char* every) {
  if (v.size() && (v.array() == v[0]).all()) return fmt(v[0], 6) + " (" + every + ")";
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i], 6);
  return s + "]";
}

}  // namespace

std::string task_gains_text(const Plan& p) {
  if (p.controller == "osc")
    return "kp " + gains_text(p.kp, "every row") + " 1/s^2, kd " + gains_text(p.kd, "every row") +
           " 1/s";
  if (p.controller == "impedance")
    return "K " + gains_text(p.kp, "every row") + " N/m or N m/rad, D " +
           gains_text(p.kd, "every row") + " N s/m or N m s/rad";
  return "lambda " + gains_text(p.lambda, "every row") + " 1/s, kd " +
         gains_text(p.kd, "every joint") + " N m s/rad";
}

namespace {

// "[a, b, c]" of a 3-vector
std::string vec3(const Eigen::Vector3d& v) {
  return "[" + fmt(v[0], 6) + ", " + fmt(v[1], 6) + ", " + fmt(v[2], 6) + "]";
}

// the observer's settled error, relative to the largest tau_ext when a wrench acts
double observer_relative_error(const InteractionStats& st) {
  return st.tau_ext_max > 0 ? st.observer_error / st.tau_ext_max : st.observer_error;
}

}  // namespace

void add_interaction_rows(Table& t, const Plan& p, const Model& model, const InteractionStats& st) {
  if (p.task) {
    const std::string frame = model.frames()[static_cast<size_t>(p.task_frame.frame)].name;
    t.add_row({"task", frame + ", " + to_string(p.task_frame.rows) + " rows, damping " +
                           fmt(p.task_frame.damping, 6)});
    t.add_row({"", "|p_d - p| max " + fmt(st.position_max, 3) + " m, at T " +
                       fmt(st.position_end, 3) + " m; |log(R_d R^T)| max " +
                       fmt(st.orientation_max, 3) + " rad, at T " + fmt(st.orientation_end, 3) +
                       " rad"});
  }
  for (const simulation::TimedWrench& w : p.sim.timed_wrenches)
    t.add_row({"wrench", "on " + model.bodies()[static_cast<size_t>(w.wrench.body)].name + " at " +
                             vec3(w.wrench.point) + " m: f " + vec3(w.wrench.force) + " N, m " +
                             vec3(w.wrench.moment) + " N m, t in [" + fmt(w.t0, 6) + ", " +
                             fmt(w.t1, 6) + ") s"});
  if (!st.observer) return;
  t.add_row({"observer", "K_O " + gains_text(p.observer, "every joint") +
                             " 1/s, C: " + lagrange::to_string(p.observer_factorization)});
  t.add_row(
      {"", "max|r - tau_ext| = " +
               (st.tau_ext_max > 0 ? fmt(observer_relative_error(st), 3) +
                                         " of max|tau_ext| = " + fmt(st.tau_ext_max, 6) + " N m"
                                   : fmt(st.observer_error, 3) + " N m (no wrench)") +
               ", over the " + std::to_string(st.settled) + " samples 5/K_O after each " +
               "change"});
  t.add_row(
      {"collision", st.collision_rises == 0
                        ? "never (threshold " + gains_text(p.threshold, "every joint") + ")"
                        : "first at t = " + fmt(st.collision_first, 6) + " s, " +
                              (st.collision_cleared >= 0
                                   ? "last cleared at t = " + fmt(st.collision_cleared, 6) + " s"
                                   : "not cleared") +
                              " (" + std::to_string(st.collision_rises) + " rises)"});
}

void interaction_json(nlohmann::ordered_json& j, const Plan& p, const Model& model,
                      const InteractionStats& st) {
  if (p.task) {
    nlohmann::ordered_json& task = j["task"];
    task["frame"] = model.frames()[static_cast<size_t>(p.task_frame.frame)].name;
    task["rows"] = to_string(p.task_frame.rows);
    task["damping"] = p.task_frame.damping;
    task["position_error_max"] = st.position_max;
    task["position_error_final"] = st.position_end;
    task["orientation_error_max"] = st.orientation_max;
    task["orientation_error_final"] = st.orientation_end;
  }
  if (!p.sim.timed_wrenches.empty()) j["wrenches"] = nlohmann::ordered_json::array();
  for (const simulation::TimedWrench& w : p.sim.timed_wrenches)
    j["wrenches"].push_back(
        {{"body", model.bodies()[static_cast<size_t>(w.wrench.body)].name},
         {"point", {w.wrench.point[0], w.wrench.point[1], w.wrench.point[2]}},
         {"force", {w.wrench.force[0], w.wrench.force[1], w.wrench.force[2]}},
         {"moment", {w.wrench.moment[0], w.wrench.moment[1], w.wrench.moment[2]}},
         {"t0", w.t0},
         {"t1", w.t1}});
  if (!st.observer) return;
  nlohmann::ordered_json& o = j["observer"];
  o["gains"] = std::vector<double>(p.observer.data(), p.observer.data() + p.observer.size());
  o["factorization"] = lagrange::to_string(p.observer_factorization);
  o["threshold"] = std::vector<double>(p.threshold.data(), p.threshold.data() + p.threshold.size());
  o["error"] = st.observer_error;
  o["error_relative"] =
      st.tau_ext_max > 0 ? nlohmann::ordered_json(observer_relative_error(st)) : nullptr;
  o["tau_ext_max"] = st.tau_ext_max;
  o["settled_samples"] = st.settled;
  const auto time_or_null = [](double t) {
    return t >= 0 ? nlohmann::ordered_json(t) : nlohmann::ordered_json(nullptr);
  };
  o["collision_first"] = time_or_null(st.collision_first);
  o["collision_cleared"] = time_or_null(st.collision_cleared);
  o["collision_rises"] = st.collision_rises;
}

}  // namespace eldyn::cli
