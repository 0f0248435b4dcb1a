// eldyn simulate MODEL [...]: forward simulation of the closed loop
//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = sat(tau),  tau = controller(q, qd, q_d(t))
// with eldyn::simulation::Simulator: a controller (none, PD + gravity, computed torque,
// Slotine-Li) on the model, or on the model with parameter error, tracking a set point, a quintic
// or a sine. Writes the run as CSV (--out), streamed from the observer, draws it with gnuplot
// (--plot, plot.cpp) and prints a summary (text, or --json; simulate_summary.cpp). Exit code 1
// when a joint limit stopped the run (--limits stop), like a failed check. This file is the
// command: its options, the run and its outputs; the plan is made in simulate_plan.cpp.
#include "simulate.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <eldyn/control/factory.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "view.hpp"
#include "view_command.hpp"

namespace eldyn::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// max|E - E(0) - W| / S above which the summary warns that the integration is off
constexpr double kBalanceWarning = 1e-3;
constexpr long kPlotRows = 1500;  // the figure's data has at most about this many rows
constexpr const char* kVector = "V or V1,...,Vn";  // the type name of a per-joint vector

const std::vector<std::string> kIntegrators{"rk4", "euler", "rk45"};
const std::vector<std::string> kLimitModes{"ignore", "clamp", "stop"};
const std::vector<std::string> kFrictionLaws{"tanh", "stribeck", "sign", "none"};

// "a, b, c"
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// a validator accepting the names of `valid` only; an unknown one names them all
CLI::Validator choice(const std::string& what, const std::vector<std::string>& valid) {
  return CLI::Validator(
      [what, valid](std::string& v) -> std::string {
        if (std::find(valid.begin(), valid.end(), v) != valid.end()) return "";
        return "unknown " + what + " '" + v + "' (valid: " + join(valid) + ")";
      },
      "{" + join(valid) + "}");
}

// --trajectory: a name of the library's, or file:PATH (the name "file" alone has no path)
CLI::Validator trajectory_choice() {
  std::vector<std::string> valid;
  for (const std::string& name : control::trajectory_names())
    valid.push_back(name == "file" ? "file:PATH" : name);
  // the task-space controllers' references
  valid.insert(valid.end(), {"line", "circle"});
  return CLI::Validator(
      [valid](std::string& v) -> std::string {
        if (v == "file" || v == "file:") return "file needs a path: file:TRAJ.csv";
        if (!trajectory_file(v).empty()) return "";
        if (v != "file:PATH" && std::find(valid.begin(), valid.end(), v) != valid.end()) return "";
        return "unknown trajectory '" + v + "' (valid: " + join(valid) + ")";
      },
      "{" + join(valid) + "}");
}

// the controller has a Lyapunov function: V is a number at the start (Controller::lyapunov is
// NaN for a controller without one)
bool has_lyapunov(control::Controller* c, const control::Trajectory* trajectory, const Plan& p) {
  if (!c) return false;
  control::Reference r(static_cast<int>(p.q0.size()));
  if (trajectory) {
    trajectory->evaluate(0, r);
  } else {
    r.q = p.q0;
    r.qd = p.qd0;
  }
  return std::isfinite(c->lyapunov(r, p.q0, p.qd0));
}

// "cannot write <path>: <why>" unless the file can be made in an existing, writable directory
void require_writable(const std::string& option, const std::string& path) {
  const fs::path dir =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw std::invalid_argument(option + " " + path + ": is a directory");
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument(option + " " + path + ": no such directory " + dir.string());
  if (access(dir.c_str(), W_OK) != 0)
    throw std::invalid_argument(option + " " + path + ": cannot write in " + dir.string() + ": " +
                                std::strerror(errno));
}

/// The CSV, one row per sample, written as the run goes.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::string& option) : path_(path), option_(option) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_)
      throw std::invalid_argument(option + " " + path + ": cannot write: " + std::strerror(errno));
  }
  ~CsvWriter() {
    if (file_) std::fclose(file_);
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// The header row; a name with a comma, a quote or a line break is quoted (RFC 4180).
  void header(const std::vector<std::string>& names) {
    std::string line;
    for (size_t i = 0; i < names.size(); ++i) {
      const std::string& name = names[i];
      line += i ? "," : "";
      if (name.find_first_of(",\"\r\n") == std::string::npos) {
        line += name;
        continue;
      }
      line += '"';
      for (char c : name) line += c == '"' ? std::string("\"\"") : std::string(1, c);
      line += '"';
    }
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), file_);
  }

  void row(const simulation::Sample& s, const CsvColumns& c, const ExtraColumns& extra) {
    line_.clear();
    put(s.t);
    for (const Eigen::VectorXd* v : {&s.q, &s.qd, &s.reference.q, &s.tau})
      for (Eigen::Index i = 0; i < v->size(); ++i) put((*v)[i]);
    put(s.kinetic_energy);
    put(s.potential_energy);
    put(s.energy);
    if (c.lyapunov) put(s.lyapunov);
    put(s.work);
    // the task's pose, the true J^T F, the observer's r and its flag
    if (c.task)
      for (const double x : extra.task) put(x);
    if (c.external)
      for (Eigen::Index i = 0; i < extra.tau_ext.size(); ++i) put(extra.tau_ext[i]);
    if (c.observer) {
      for (Eigen::Index i = 0; i < extra.r.size(); ++i) put(extra.r[i]);
      put(extra.collision ? 1 : 0);
    }
    line_.back() = '\n';
    std::fwrite(line_.data(), 1, line_.size(), file_);
    ++rows_;
  }

  /// Flushes and closes; throws when anything failed to be written (a full disk).
  void close() {
    const bool failed = std::ferror(file_) != 0;
    const int rc = std::fclose(file_);
    file_ = nullptr;
    if (failed || rc != 0)
      throw std::runtime_error(option_ + " " + path_ + ": writing failed: " + std::strerror(errno));
  }

  long rows() const { return rows_; }

 private:
  // x in the shortest form that reads back exactly (at most 17 significant digits), then ','
  void put(double x) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    line_.append(buf, ec == std::errc() ? end : buf);
    line_ += ',';
  }

  std::string path_, option_;
  std::FILE* file_ = nullptr;
  std::string line_;
  long rows_ = 0;
};

/// A progress bar on stderr, when it is a terminal and the run has taken more than a second;
/// redrawn at most 10 times a second, erased at the end (and when an exception leaves the run).
class Progress {
 public:
  explicit Progress(double duration)
      : duration_(duration), enabled_(isatty(2) != 0), start_(Clock::now()), last_(start_) {}
  ~Progress() { clear(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(double t) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
      return;
    last_ = now;
    const double f = duration_ > 0 ? std::clamp(t / duration_, 0.0, 1.0) : 1.0;
    constexpr int kWidth = 30;
    const int done = static_cast<int>(f * kWidth);
    std::string bar(static_cast<size_t>(done), '=');
    if (done < kWidth) bar += '>';
    bar.resize(kWidth, ' ');
    char line[160];
    const int len = std::snprintf(line, sizeof line, "\r[%s] %3d%%  t = %.2f / %g s", bar.c_str(),
                                  static_cast<int>(100 * f), t, duration_);
    width_ = std::max(width_, len - 1);
    std::fputs(line, stderr);
    std::fflush(stderr);
  }

  void clear() {
    if (width_ == 0) return;
    std::fprintf(stderr, "\r%*s\r", width_, "");
    std::fflush(stderr);
    width_ = 0;
  }

 private:
  double duration_;
  bool enabled_;
  Clock::time_point start_, last_;
  int width_ = 0;
};

/// Where the samples go: the CSV of --out and, for --plot, a copy with at most kPlotRows rows
/// for gnuplot, which reads its file once per curve.
struct Outputs {
  CsvColumns columns;
  std::unique_ptr<CsvWriter> csv, plot_csv;
  std::unique_ptr<TempDir> tmp;
  long stride = 1;            ///< every stride-th sample goes into the plot's copy
  simulation::Sample last;    ///< the last sample, which the plot always shows
  ExtraColumns last_extra;    ///< its task, J^T F and observer columns
  bool last_plotted = false;  ///< it is in the plot's copy already
  std::string csv_path;       ///< the CSV: --out's, or the scratch copy for --view
};

// the CSV files, their headers written
void open_outputs(const SimulateOptions& o, const Plan& p, const Model& model, Outputs& out) {
  // --view without --out: the page's run from a CSV in a scratch directory
  out.csv_path = o.out;
  if (o.out.empty() && !o.view.empty()) {
    out.tmp = std::make_unique<TempDir>();
    out.csv_path = out.tmp->file("run.csv");
  }
  if (!out.csv_path.empty()) {
    out.csv = std::make_unique<CsvWriter>(out.csv_path, o.out.empty() ? "--view" : "--out");
    out.csv->header(out.columns.header(model.joint_names()));
  }
  const long samples = static_cast<long>(std::ceil(p.sim.duration / p.sim.dt - 1e-9)) + 1;
  out.stride = std::max(1L, (samples + kPlotRows - 1) / kPlotRows);
  if (!o.plot.empty()) {
    if (!out.tmp) out.tmp = std::make_unique<TempDir>();
    out.plot_csv = std::make_unique<CsvWriter>(out.tmp->file("plot.csv"), "--plot");
    out.plot_csv->header(out.columns.header(model.joint_names()));
  }
}

// the run: every sample into the CSV, the plot's copy and the statistics; the task's pose and
// the observer (on the controller's model) sample by sample
Result run_loop(const Plan& p, const Model& model, const Model& controller_model,
                control::Controller* controller, const control::Trajectory* trajectory,
                Outputs& out) {
  simulation::Simulator sim(model, p.sim, controller, trajectory);
  Interaction interaction(p, controller_model, controller);
  Result r;
  const CsvColumns& c = out.columns;
  {
    Progress progress(p.sim.duration);
    const auto t0 = Clock::now();
    r.report = sim.run(p.q0, p.qd0, [&](const simulation::Sample& s) {
      interaction.sample(s);
      const ExtraColumns& extra = interaction.columns();
      if (out.csv) out.csv->row(s, c, extra);
      if (out.plot_csv) {
        out.last_plotted = r.stats.samples % out.stride == 0;
        if (out.last_plotted) {
          out.plot_csv->row(s, c, extra);
        } else {
          out.last = s;
          out.last_extra = extra;
        }
      }
      r.stats.add(s, c.lyapunov);
      progress.update(s.t);
    });
    r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  r.interaction = interaction.stats();
  if (out.csv) {
    r.rows = out.csv->rows();
    out.csv->close();
  }
  return r;
}

// the figure of --plot, from the plot's copy of the CSV
void draw_figure(const SimulateOptions& o, const Plan& p, const Model& model, const Result& r,
                 Outputs& out) {
  if (!out.last_plotted) out.plot_csv->row(out.last, out.columns, out.last_extra);
  Figure f;
  f.csv = out.tmp->file("plot.csv");
  f.png = o.plot;
  f.title = describe(p, model) +
            (r.report.stopped ? " - stopped at t = " + fmt(r.report.t_end, 6) + " s" : "");
  f.joints = model.joint_names();
  f.columns = out.columns;
  for (int i = 0; i < model.n(); ++i)
    f.prismatic = f.prismatic || model.coordinate_joint(i).joint_type == JointType::prismatic;
  f.reference = p.trajectory != "none";
  f.task = p.task;
  f.actuated = p.controller != "none";
  // V on a log axis when it spans more than three decades
  const Stats& st = r.stats;
  f.lyapunov_log = out.columns.lyapunov && st.V_positive_min > 0 &&
                   std::isfinite(st.V_positive_min) && st.V_max > 1e3 * st.V_positive_min &&
                   st.V_min > 0;
  f.energy0 = st.E0;
  f.potential0 = st.P0;
  f.rows = out.plot_csv->rows();
  out.plot_csv->close();
  draw(f);
}

int run(const CLI::App& sub, const SimulateOptions& o) {
  Plan p = parse_settings(sub, o);
  if (!o.out.empty() && o.out == o.plot)
    throw std::invalid_argument("--out and --plot: the same file " + o.out);
  // gnuplot and the image's directory are checked before the run, not after it
  if (!o.plot.empty()) {
    require_gnuplot();
    require_writable("--plot", o.plot);
  }
  // the viewer and the page's directory too
  if (!o.view.empty()) {
    if (!view::available()) throw std::invalid_argument(view::unavailable_reason());
    require_writable("--view", o.view);
  }
  Model model = load(o.model);
  // --friction none (or --no-friction) removes it from the plant and the controller
  if (!p.sim.friction) model = without_friction(model);
  const Model controller_model =
      p.model_error > 0 ? control::with_parameter_error(model, p.model_error, p.seed) : model;
  // a file trajectory first: its start and duration are the defaults of the run's
  std::unique_ptr<control::Trajectory> trajectory;
  if (p.trajectory == "file") trajectory = make_trajectory(p, model);
  resolve_vectors(o, model, p, dynamic_cast<const control::FileTrajectory*>(trajectory.get()));
  const auto controller = make_controller(p, model, controller_model);
  if (!trajectory) trajectory = make_trajectory(p, model);
  Outputs out;
  out.columns = {model.n(), has_lyapunov(controller.get(), trajectory.get(), p)};
  out.columns.task = p.task;
  out.columns.observer = p.observer.size() > 0;
  out.columns.external = out.columns.observer || !p.sim.timed_wrenches.empty();
  open_outputs(o, p, model, out);
  const Result r = run_loop(p, model, controller_model, controller.get(), trajectory.get(), out);
  if (!o.plot.empty()) draw_figure(o, p, model, r, out);
  if (!o.view.empty()) write_view(o.model, model, out.csv_path, o.view);
  // an integration that no longer follows the dynamics is said so (the results are still given)
  if (r.stats.balance > kBalanceWarning * r.stats.scale())
    std::cerr << "warning: the power balance is off by "
              << fmt(r.stats.balance / r.stats.scale(), 3)
              << " of the energy scale: the step is too large for these dynamics (try a smaller "
                 "--dt, a larger --friction-velocity, or --integrator rk45)\n";
  const Offsets offset = predicted_offsets(p, model, controller_model, r.stats.q_end);
  std::cout << (o.json ? json_summary(p, model, r, o, offset)
                       : text_summary(p, model, r, o, offset));
  return r.report.stopped ? 1 : 0;
}

// --controller, its gains, its factorization and its model
void add_controller_options(CLI::App& sub, SimulateOptions& o) {
  sub.add_option("--controller", o.controller,
                 "none (unactuated, tau = 0; default), pd-gravity, computed-torque, slotine-li, "
                 "adaptive-slotine-li; in task space (with --frame): osc, impedance, "
                 "task-passivity")
      ->type_name("C")
      ->check(choice("controller", control::controller_names()));
  sub.add_option("--omega", o.omega,
                 "bandwidth of the default gains, rad/s (default 10): kp = omega^2 M_ii, kd = 2 "
                 "omega M_ii (pd-gravity), lambda = omega, kd = 2 omega M_ii (slotine-li), "
                 "kp = omega^2, kd = 2 omega (computed-torque)")
      ->type_name("W");
  sub.add_option("--kp", o.kp,
                 "proportional gains, overriding --omega's (osc, impedance: one per task row)")
      ->type_name(kVector);
  sub.add_option("--kd", o.kd,
                 "derivative gains, overriding --omega's (osc, impedance: one per task row)")
      ->type_name(kVector);
  sub.add_option("--lambda", o.lambda,
                 "slotine-li, adaptive-slotine-li: Lambda, 1/s (default omega)")
      ->type_name(kVector);
  sub.add_option("--gamma", o.gamma,
                 "adaptive-slotine-li: the adaptation gain, Gamma = gamma 1 (> 0; default 1)")
      ->type_name("G");
  add_factorization_option(sub, o.factorization,
                           "slotine-li: the C of its law, christoffel (default) or alternative "
                           "(C' = Mdot - A: Mdot - 2C' is not skew-symmetric)");
  sub.add_option("--model-error", o.model_error,
                 "the controller's model has every mass, inertia and centre-of-mass coordinate "
                 "off by up to PCT percent (0 <= PCT < 100; default 0); the plant is the model")
      ->type_name("PCT");
  sub.add_option("--seed", o.seed, "seed of --model-error's factors (default 0)")
      ->type_name("UINT");
}

// --trajectory and its parameters; the start, --q0 and --qd0
void add_reference_options(CLI::App& sub, SimulateOptions& o) {
  sub.add_option("--trajectory", o.trajectory,
                 "setpoint, quintic, sine, file:PATH (a CSV of t, q_, qd_, qdd_, as eldyn excite "
                 "writes) or none (default: quintic with a controller, none without); a "
                 "task-space controller: setpoint, line (default) or circle of its frame")
      ->type_name("T")
      ->check(trajectory_choice());
  sub.add_option("--qgoal", o.qgoal,
                 "setpoint, quintic: the goal (default q0 + 0.5 rad, 0.1 m for a prismatic "
                 "joint, clipped into the limits)")
      ->type_name(kVector);
  sub.add_option("--tf", o.tf, "quintic, line: its duration, s (default 2)")->type_name("T");
  sub.add_option("--amplitude", o.amplitude,
                 "sine: amplitude about q0 (default 0.3 rad, 0.05 m for a prismatic joint)")
      ->type_name(kVector);
  sub.add_option("--frequency", o.frequency, "sine: frequency, Hz (default 0.5)")
      ->type_name(kVector);
  // the start
  sub.add_option("--q0", o.q0,
                 "initial positions (default the middle of the limits, 0 where "
                 "a joint has none; a file trajectory's q_d(0))")
      ->type_name(kVector);
  sub.add_option("--qd0", o.qd0, "initial velocities (default 0; a file trajectory's qd_d(0))")
      ->type_name(kVector);
}

// the integrator, its step and tolerances, the limits, saturation and friction
void add_integration_options(CLI::App& sub, SimulateOptions& o) {
  sub.add_option("--duration", o.duration,
                 "simulated time, s (default tf + 1 for quintic, a file's last t, else 3)")
      ->type_name("T");
  sub.add_option("--dt", o.dt, "step of rk4 and euler, and the sample spacing, s (default 0.001)")
      ->type_name("H");
  sub.add_option("--integrator", o.integrator,
                 "rk4 (fixed step, default), euler (symplectic Euler on the momentum), rk45 "
                 "(adaptive Dormand-Prince with dense output)")
      ->type_name("I")
      ->check(choice("integrator", kIntegrators));
  sub.add_option("--rtol", o.rtol, "rk45: relative tolerance (default 1e-8)")->type_name("R");
  sub.add_option("--atol", o.atol, "rk45: absolute tolerance (default 1e-10)")->type_name("A");
  sub.add_option("--max-step", o.max_step, "rk45: the largest step, s (default: none)")
      ->type_name("H");
  sub.add_option("--limits", o.limits,
                 "position limits: ignore (default), clamp (inelastic stop), stop (end the run, "
                 "exit code 1)")
      ->type_name("MODE")
      ->check(choice("limits mode", kLimitModes));
  sub.add_flag("--no-saturation", o.no_saturation,
               "do not clip the torques to the joints' effort limits");
  sub.add_option("--friction", o.friction,
                 "the plant's Coulomb friction: tanh (default), stribeck, sign, or none (no "
                 "friction at all, in the plant and the controller)")
      ->type_name("LAW")
      ->check(choice("friction law", kFrictionLaws));
  sub.add_option("--friction-velocity", o.friction_velocity,
                 "tanh, stribeck: the velocity scale v_s, rad/s (default 0.01)")
      ->type_name("V");
  sub.add_option("--stribeck-ratio", o.stribeck_ratio,
                 "stribeck: breakaway over Coulomb torque r (default 1.5)")
      ->type_name("R");
  sub.add_option("--stribeck-velocity", o.stribeck_velocity,
                 "stribeck: the Stribeck velocity v_b, rad/s (default 0.1)")
      ->type_name("V");
}

// --out, --plot, --view, --json
void add_output_options(CLI::App& sub, SimulateOptions& o) {
  sub.add_option("--out", o.out, "write the run as CSV to FILE")->type_name("FILE");
  sub.add_option("--plot", o.plot, "draw the run with gnuplot into FILE (PNG)")->type_name("FILE");
  sub.add_option("--view", o.view,
                 "write the page of eldyn view for the run into FILE (HTML; docs/view.md)")
      ->type_name("FILE");
  sub.add_flag("--json", o.json, "print the summary as JSON");
}

}  // namespace

void add_simulate(CLI::App& app, int& status) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "simulate the arm under a controller; CSV, gnuplot figure and a summary");
  add_model_options(*sub, o->model);
  add_controller_options(*sub, *o);
  add_reference_options(*sub, *o);
  add_integration_options(*sub, *o);
  add_interaction_options(*sub, *o);
  add_output_options(*sub, *o);
  add_no_friction_option(*sub, o->no_friction);
  sub->callback([o, sub, &status] {
    // --no-friction is --friction none; with another law it is a contradiction
    if (o->no_friction && sub->count("--friction") > 0 && o->friction != "none")
      throw std::invalid_argument("--no-friction: contradicts --friction " + o->friction +
                                  " (--no-friction is --friction none)");
    if (o->no_friction) o->friction = "none";
    status = run(*sub, *o);
  });
}

}  // namespace eldyn::cli
