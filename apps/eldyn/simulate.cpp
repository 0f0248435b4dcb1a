// eldyn simulate MODEL [...]: forward simulation of the closed loop
//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = sat(tau),  tau = controller(q, qd, q_d(t))
// with eldyn::simulation::Simulator: a controller (none, PD + gravity, computed torque,
// Slotine-Li) on the model, or on the model with parameter error, tracking a set point, a quintic
// or a sine. Writes the run as CSV (--out), streamed from the observer, draws it with gnuplot
// (--plot, plot.cpp) and prints a summary (text, or --json). Exit code 1 when a joint limit
// stopped the run (--limits stop), like a failed check.
#include "simulate.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common.hpp"

namespace eldyn::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// max|E - E(0) - W| / S above which the summary warns that the integration is off
constexpr double kBalanceWarning = 1e-3;
constexpr long kPlotRows = 1500;  // the figure's data has at most about this many rows

/// The options as given. Numbers and vectors are kept as text and parsed with parse_number and
/// parse_joint_vector, so that every bad value is reported the same way, naming its option.
struct SimulateOptions {
  ModelOptions model;
  std::string controller = "none";
  std::string trajectory;  ///< empty: quintic with a controller, none without
  std::string integrator = "rk4", factorization = "christoffel", limits = "ignore",
              friction = "tanh";
  std::string qgoal, tf = "2", amplitude, frequency = "0.5";
  std::string duration, dt = "0.001", rtol, atol;
  std::string q0, qd0 = "0", model_error = "0", seed = "0";
  std::string friction_velocity, stribeck_ratio, stribeck_velocity, max_step;
  std::string omega = "10", kp, kd, lambda;
  std::string out, plot;
  bool no_saturation = false, json = false, no_friction = false;
};

/// Everything the run is made of, resolved and checked.
struct Plan {
  std::string controller, trajectory;
  simulation::Options sim;
  lagrange::Factorization factorization = lagrange::Factorization::christoffel;
  double tf = 2, omega = 10, model_error = 0;
  std::uint64_t seed = 0;
  Eigen::VectorXd q0, qd0, qgoal, amplitude, frequency;
  Eigen::VectorXd kp, kd, lambda;  ///< the gains the controller uses (empty: not used)
};

const std::vector<std::string> kControllers{"none", "pd-gravity", "computed-torque", "slotine-li"};
const std::vector<std::string> kTrajectories{"setpoint", "quintic", "sine", "none"};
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

bool given(const CLI::App& sub, const std::string& option) {
  return sub.count(option) > 0;
}

// an option given where nothing uses it is an error, never silently ignored
void refuse_unused(const CLI::App& sub, const std::string& option, bool used,
                   const std::string& why) {
  if (given(sub, option) && !used) throw std::invalid_argument(option + ": " + why);
}

// a number of `option` that must be > 0 (or >= 0)
double positive(const std::string& option, const std::string& text, bool zero_allowed = false) {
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

// the options that do not need the model: names, numbers, and which options go together
Plan parse_settings(const CLI::App& sub, const SimulateOptions& o) {
  Plan p;
  p.controller = o.controller;
  const bool controlled = p.controller != "none";
  p.trajectory = o.trajectory.empty() ? (controlled ? "quintic" : "none") : o.trajectory;
  const bool slotine = p.controller == "slotine-li";
  const bool goal = p.trajectory == "setpoint" || p.trajectory == "quintic";
  // options the chosen controller, trajectory, integrator or friction law does not use
  const std::string ctrl = "not used by --controller " + p.controller;
  refuse_unused(sub, "--omega", controlled, ctrl);
  refuse_unused(sub, "--kp", controlled && !slotine,
                ctrl + (slotine ? " (its gains are --lambda and --kd)" : ""));
  refuse_unused(sub, "--kd", controlled, ctrl);
  refuse_unused(sub, "--lambda", slotine, ctrl + " (only slotine-li has a lambda)");
  refuse_unused(sub, "--factorization", slotine,
                ctrl + " (only slotine-li uses a factorization of C)");
  refuse_unused(sub, "--model-error", controlled, ctrl + " (it is the controller's model)");
  refuse_unused(sub, "--seed", given(sub, "--model-error"), "needs --model-error");
  const std::string traj = "not used by --trajectory " + p.trajectory;
  refuse_unused(sub, "--qgoal", goal, traj);
  refuse_unused(sub, "--tf", p.trajectory == "quintic", traj);
  refuse_unused(sub, "--amplitude", p.trajectory == "sine", traj);
  refuse_unused(sub, "--frequency", p.trajectory == "sine", traj);
  refuse_unused(sub, "--rtol", o.integrator == "rk45", "applies to --integrator rk45 only");
  refuse_unused(sub, "--atol", o.integrator == "rk45", "applies to --integrator rk45 only");
  refuse_unused(sub, "--friction-velocity", o.friction == "tanh" || o.friction == "stribeck",
                "applies to --friction tanh or stribeck only");
  refuse_unused(sub, "--stribeck-ratio", o.friction == "stribeck",
                "applies to --friction stribeck only");
  refuse_unused(sub, "--stribeck-velocity", o.friction == "stribeck",
                "applies to --friction stribeck only");
  refuse_unused(sub, "--max-step", o.integrator == "rk45", "applies to --integrator rk45 only");
  // the integration
  simulation::Options& s = p.sim;
  s.integrator = simulation::parse_integrator(o.integrator);
  s.dt = positive("--dt", o.dt);
  if (p.trajectory == "quintic") p.tf = positive("--tf", o.tf);
  s.duration = o.duration.empty() ? (p.trajectory == "quintic" ? p.tf + 1 : 3.0)
                                  : positive("--duration", o.duration, true);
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
  // the controller
  p.factorization = lagrange::parse_factorization(o.factorization);
  if (controlled) p.omega = positive("--omega", o.omega);
  p.model_error = parse_number("--model-error", o.model_error);
  if (!(p.model_error >= 0 && p.model_error < 100))
    throw std::invalid_argument("--model-error = " + fmt(p.model_error, 17) +
                                ": must be >= 0 and < 100 (percent)");
  p.seed = parse_seed(o.seed);
  return p;
}

// the vectors, which need the model's size and limits, and the gains
void resolve_vectors(const SimulateOptions& o, const Model& model, const Model& controller_model,
                     Plan& p) {
  const int n = model.n();
  p.q0 = o.q0.empty() ? middle_of_limits(model) : parse_joint_vector("--q0", o.q0, n);
  p.qd0 = parse_joint_vector("--qd0", o.qd0, n);
  if (p.trajectory == "setpoint" || p.trajectory == "quintic") {
    if (o.qgoal.empty()) {
      // q0 + 0.5 rad (0.1 m), clipped into the limits
      p.qgoal = p.q0 + per_joint_type(model, 0.5, 0.1);
      for (int i = 0; i < n; ++i) {
        const JointLimits& l = model.coordinate_joint(i).limits;
        if (l.has_position) p.qgoal[i] = std::clamp(p.qgoal[i], l.lower, l.upper);
      }
    } else {
      p.qgoal = parse_joint_vector("--qgoal", o.qgoal, n);
    }
  }
  if (p.trajectory == "sine") {
    p.amplitude = o.amplitude.empty() ? per_joint_type(model, 0.3, 0.05)
                                      : parse_joint_vector("--amplitude", o.amplitude, n);
    p.frequency = parse_joint_vector("--frequency", o.frequency, n);
    require_nonnegative("--frequency", o.frequency, p.frequency, "a frequency");
  }
  if (p.controller == "none") return;
  // the gains: inertia-scaled at the goal (the centre of a sine, the start without a reference),
  // on the controller's model; computed torque's are accelerations
  const Eigen::VectorXd& at = p.qgoal.size() ? p.qgoal : p.q0;
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(controller_model, at, p.omega, kp, kd);
  if (p.controller == "computed-torque") {
    kp.setConstant(p.omega * p.omega);
    kd.setConstant(2 * p.omega);
  }
  if (!o.kp.empty()) kp = parse_joint_vector("--kp", o.kp, n);
  if (!o.kd.empty()) kd = parse_joint_vector("--kd", o.kd, n);
  require_nonnegative("--kp", o.kp, kp, "a gain");
  require_nonnegative("--kd", o.kd, kd, "a gain");
  p.kd = kd;
  if (p.controller == "slotine-li") {
    p.lambda = o.lambda.empty() ? Eigen::VectorXd::Constant(n, p.omega)
                                : parse_joint_vector("--lambda", o.lambda, n);
    require_nonnegative("--lambda", o.lambda, p.lambda, "a gain");
  } else {
    p.kp = kp;
  }
}

std::unique_ptr<control::Controller> make_controller(const Plan& p, const Model& m) {
  if (p.controller == "pd-gravity") return std::make_unique<control::PdGravity>(m, p.kp, p.kd);
  if (p.controller == "computed-torque")
    return std::make_unique<control::ComputedTorque>(m, p.kp, p.kd);
  if (p.controller == "slotine-li")
    return std::make_unique<control::SlotineLi>(m, p.lambda, p.kd, p.factorization);
  return nullptr;
}

std::unique_ptr<control::Trajectory> make_trajectory(const Plan& p) {
  if (p.trajectory == "setpoint") return std::make_unique<control::Setpoint>(p.qgoal);
  if (p.trajectory == "quintic") return std::make_unique<control::Quintic>(p.q0, p.qgoal, p.tf);
  if (p.trajectory == "sine")
    return std::make_unique<control::Sinusoid>(p.q0, p.amplitude, p.frequency);
  return nullptr;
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

  void row(const simulation::Sample& s, bool lyapunov) {
    line_.clear();
    put(s.t);
    for (const Eigen::VectorXd* v : {&s.q, &s.qd, &s.reference.q, &s.tau})
      for (Eigen::Index i = 0; i < v->size(); ++i) put((*v)[i]);
    put(s.kinetic_energy);
    put(s.potential_energy);
    put(s.energy);
    if (lyapunov) put(s.lyapunov);
    put(s.work);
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

/// What the summary reports, gathered sample by sample.
struct Stats {
  long samples = 0;
  double E0 = 0, P0 = 0, K_max = 0, drift = 0, balance = 0;  // max|E - E0|, max|E - E0 - W|
  double E_end = 0, W_end = 0, t_end = 0;
  double err_max = 0, err_max_t = 0, err_end = 0;
  int err_max_joint = -1, err_end_joint = -1;
  Eigen::VectorXd e_end, q_end;  // q - q_d and q at the last sample
  double V0 = 0, V_end = 0, V_min = 0, V_max = 0, V_rise = 0, V_positive_min = 0;

  void add(const simulation::Sample& s, bool lyapunov) {
    if (samples++ == 0) {
      E0 = s.energy;
      P0 = s.potential_energy;
      V0 = V_min = V_max = s.lyapunov;
      V_positive_min = std::numeric_limits<double>::infinity();
    }
    K_max = std::max(K_max, s.kinetic_energy);
    drift = std::max(drift, std::abs(s.energy - E0));
    balance = std::max(balance, std::abs(s.energy - E0 - s.work));
    E_end = s.energy;
    W_end = s.work;
    t_end = s.t;
    // the tracking error: max over joints, and its largest value over the run
    e_end = s.q - s.reference.q;
    q_end = s.q;
    Eigen::Index j = 0;
    err_end = e_end.size() ? e_end.cwiseAbs().maxCoeff(&j) : 0;
    err_end_joint = static_cast<int>(j);
    if (err_end > err_max || err_max_joint < 0) {
      err_max = err_end;
      err_max_t = s.t;
      err_max_joint = err_end_joint;
    }
    if (lyapunov) {
      // the largest rise of V above its running minimum: 0 when V never increases
      V_end = s.lyapunov;
      V_min = std::min(V_min, s.lyapunov);
      V_max = std::max(V_max, s.lyapunov);
      V_rise = std::max(V_rise, s.lyapunov - V_min);
      if (s.lyapunov > 0) V_positive_min = std::min(V_positive_min, s.lyapunov);
    }
  }
  /// The scale of the energy errors: S = max(|E(0)|, max K), 1 J when both are 0.
  double scale() const {
    const double s = std::max(std::abs(E0), K_max);
    return s > 0 ? s : 1;
  }
};

/// Where PD + gravity with a wrong g^ settles: Kp (q_d - q) = g(q) - g^(q), i.e. q - q_d =
/// Kp^-1 (g^ - g)(q); a priori at q = q_d, and at the final q as a check of the equilibrium.
struct Offsets {
  Eigen::VectorXd at_goal, at_end;  ///< empty when it does not apply (another controller, ...)
};

Offsets predicted_offsets(const Plan& p, const Model& model, const Model& controller,
                          const Eigen::VectorXd& q_end) {
  if (p.controller != "pd-gravity" || p.model_error == 0 || p.qgoal.size() == 0) return {};
  Data d(model), dc(controller);
  auto offset = [&](const Eigen::VectorXd& q) {
    recursive::gravity(model, d, q);
    recursive::gravity(controller, dc, q);
    Eigen::VectorXd e = (dc.g - d.g).cwiseQuotient(p.kp);
    for (Eigen::Index i = 0; i < e.size(); ++i)
      if (p.kp[i] == 0) e[i] = std::numeric_limits<double>::quiet_NaN();
    return e;
  };
  return {offset(p.qgoal), offset(q_end)};
}

// "panda_joint3 12, panda_joint5 40" for the non-zero counts, "none" when all are zero
std::string nonzero_counts(const std::vector<long>& counts, const std::vector<std::string>& names,
                           const std::string& of) {
  std::string s;
  for (size_t i = 0; i < counts.size(); ++i)
    if (counts[i] > 0) s += (s.empty() ? "" : ", ") + names[i] + " " + std::to_string(counts[i]);
  return s.empty() ? "none" : s + of;
}

nlohmann::ordered_json nonzero_json(const std::vector<long>& counts,
                                    const std::vector<std::string>& names) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (size_t i = 0; i < counts.size(); ++i)
    if (counts[i] > 0) j[names[i]] = counts[i];
  return j;
}

nlohmann::ordered_json vec_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.begin(), v.end());
}

// a rate as a whole number with thousands separators: "71,803"
std::string grouped(double x) {
  const std::string digits = std::to_string(static_cast<long long>(std::llround(x)));
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ",";
    out += digits[i];
  }
  return out;
}

// a vector in 6 digits: "[1, 2, 3]", or one number when all entries are equal
std::string vec_text(const Eigen::VectorXd& v) {
  if (v.size() && (v.array() == v[0]).all()) return fmt(v[0], 6) + " (every joint)";
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i], 6);
  return s + "]";
}

/// The run and what it gave.
struct Result {
  simulation::Report report;
  Stats stats;
  double wall = 0;  ///< s
  long rows = 0;    ///< CSV rows
};

// the one-line description of the run (the summary's and the figure's title)
std::string describe(const Plan& p, const Model& model) {
  std::ostringstream s;
  s << model.name() << ": ";
  if (p.controller == "none")
    s << "no controller";
  else
    s << p.controller;
  if (p.controller == "slotine-li") s << " (C: " << lagrange::to_string(p.factorization) << ")";
  if (p.model_error > 0)
    s << ", model error " << fmt(p.model_error, 6) << " % (seed " << p.seed << ")";
  if (p.trajectory == "quintic")
    s << ", quintic to q_goal in " << fmt(p.tf, 6) << " s";
  else if (p.trajectory == "setpoint")
    s << ", set point";
  else if (p.trajectory == "sine")
    s << ", sine about q0";
  s << ", " << simulation::to_string(p.sim.integrator);
  if (p.sim.integrator == simulation::Integrator::rk45)
    s << " (rtol " << fmt(p.sim.rtol, 3) << ")";
  else
    s << " (dt = " << fmt(p.sim.dt, 6) << " s)";
  return s.str();
}

std::string text_summary(const Plan& p, const Model& model, const Result& r,
                         const SimulateOptions& o, const Offsets& offset) {
  const auto names = model.joint_names();
  const Stats& st = r.stats;
  const simulation::Report& rep = r.report;
  const bool controlled = p.controller != "none";
  const bool reference = p.trajectory != "none";
  const bool has_v = std::isfinite(st.V0);
  const double S = st.scale();
  std::string unit = "rad";
  for (int i = 0; i < model.n(); ++i)
    if (model.coordinate_joint(i).joint_type == JointType::prismatic) unit = "rad or m";
  Table t({"", ""});
  t.add_row({"model", model.name() + " (n = " + std::to_string(model.n()) + ")"});
  t.add_row({"controller", controlled ? p.controller : "none (tau = 0)"});
  if (p.controller == "slotine-li")
    t.add_row({"", "lambda " + vec_text(p.lambda) + " 1/s, kd " + vec_text(p.kd) + " N m s/rad, " +
                       "C: " + lagrange::to_string(p.factorization)});
  else if (p.controller == "computed-torque")
    t.add_row({"", "kp " + vec_text(p.kp) + " 1/s^2, kd " + vec_text(p.kd) + " 1/s"});
  else if (controlled)
    t.add_row({"", "kp " + vec_text(p.kp) + " N m/rad, kd " + vec_text(p.kd) + " N m s/rad"});
  if (controlled && p.model_error > 0)
    t.add_row({"", "controller's model: parameters off by up to " + fmt(p.model_error, 6) +
                       " % (seed " + std::to_string(p.seed) + ")"});
  t.add_row(
      {"trajectory", p.trajectory == "quintic" ? "quintic, " + fmt(p.tf, 6) + " s" : p.trajectory});
  t.add_row(
      {"integrator", std::string(simulation::to_string(p.sim.integrator)) +
                         (p.sim.integrator == simulation::Integrator::rk45
                              ? ", rtol " + fmt(p.sim.rtol, 3) + ", atol " + fmt(p.sim.atol, 3) +
                                    ", samples every " + fmt(p.sim.dt, 6) + " s"
                              : ", dt = " + fmt(p.sim.dt, 6) + " s")});
  t.add_row({"run", "t = 0 ... " + fmt(rep.t_end, 10) + " s of " + fmt(p.sim.duration, 10) +
                        " s: " + std::to_string(rep.steps) + " steps" +
                        (p.sim.integrator == simulation::Integrator::rk45
                             ? " (" + std::to_string(rep.rejected_steps) + " rejected)"
                             : "") +
                        ", " + std::to_string(rep.evaluations) + " evaluations, " +
                        std::to_string(rep.samples) + " samples"});
  t.add_row({"wall time", fmt(r.wall, 3) + " s (" +
                              grouped(r.wall > 0 ? static_cast<double>(rep.steps) / r.wall : 0) +
                              " steps/s)"});
  if (reference) {
    t.add_row({"tracking", "max|q - q_des| at t = " + fmt(st.t_end, 10) +
                               " s: " + fmt(st.err_end, 3) + " " + unit + " (" +
                               names[static_cast<size_t>(st.err_end_joint)] + ")"});
    t.add_row({"", "over the run: " + fmt(st.err_max, 3) + " " + unit + " (" +
                       names[static_cast<size_t>(st.err_max_joint)] +
                       " at t = " + fmt(st.err_max_t, 6) + " s)"});
  }
  t.add_row({"energy", "E(0) = " + fmt(st.E0, 10) + " J, E(T) = " + fmt(st.E_end, 10) +
                           " J; drift max|E(t) - E(0)| / S = " + fmt(st.drift / S, 3)});
  t.add_row({"", "S = max(|E(0)|, max K) = " + fmt(S, 6) + " J"});
  t.add_row({"power balance", "E(T) - E(0) = " + fmt(st.E_end - st.E0, 10) +
                                  " J, work W(T) = " + fmt(st.W_end, 10) +
                                  " J; max|E(t) - E(0) - W(t)| / S = " + fmt(st.balance / S, 3)});
  if (has_v)
    t.add_row({"lyapunov", "V(0) = " + fmt(st.V0, 6) + ", V(T) = " + fmt(st.V_end, 6) +
                               ", max V = " + fmt(st.V_max, 6) +
                               " J; largest rise above its running minimum " + fmt(st.V_rise, 3) +
                               " J"});
  t.add_row(
      {"saturated", nonzero_counts(rep.saturated, names,
                                   " of " + std::to_string(rep.evaluations) + " evaluations")});
  t.add_row({"limit hits", p.sim.position_limits == simulation::LimitMode::ignore
                               ? "not enforced (--limits ignore)"
                               : nonzero_counts(rep.limit_hits, names, " steps")});
  if (rep.stopped) t.add_row({"stopped", rep.message + " (--limits stop)"});
  if (!o.out.empty()) t.add_row({"csv", o.out + " (" + std::to_string(r.rows) + " rows)"});
  if (!o.plot.empty()) t.add_row({"plot", o.plot});
  std::string s =
      "eldyn simulate: " + describe(p, model) + "\n\n" + t.str().substr(t.str().find('\n') + 1);
  if (offset.at_goal.size()) {
    // PD + gravity with a wrong g^: the offset it settles at against the prediction
    Table e({"joint", "q - q_d at T", "Kp^-1 (g^ - g)(q_d)", "Kp^-1 (g^ - g)(q(T))"},
            {false, true, true, true});
    for (int i = 0; i < model.n(); ++i)
      e.add_row({names[static_cast<size_t>(i)], fmt(st.e_end[i], 4), fmt(offset.at_goal[i], 4),
                 fmt(offset.at_end[i], 4)});
    s +=
        "\nsteady-state error of PD + gravity with the controller's g^ (" + unit + "):\n" + e.str();
  }
  return s;
}

std::string json_summary(const Plan& p, const Model& model, const Result& r,
                         const SimulateOptions& o, const Offsets& offset) {
  const auto names = model.joint_names();
  const Stats& st = r.stats;
  const simulation::Report& rep = r.report;
  const double S = st.scale();
  const bool reference = p.trajectory != "none";
  nlohmann::ordered_json j;
  j["model"] = model.name();
  j["n"] = model.n();
  j["joints"] = names;
  j["controller"] = p.controller;
  if (p.controller == "slotine-li") j["factorization"] = lagrange::to_string(p.factorization);
  if (p.kp.size()) j["kp"] = vec_json(p.kp);
  if (p.kd.size()) j["kd"] = vec_json(p.kd);
  if (p.lambda.size()) j["lambda"] = vec_json(p.lambda);
  j["model_error"] = p.model_error;
  j["seed"] = p.seed;
  j["trajectory"] = p.trajectory;
  j["integrator"] = simulation::to_string(p.sim.integrator);
  j["dt"] = p.sim.dt;
  j["duration"] = p.sim.duration;
  j["t_end"] = rep.t_end;
  j["steps"] = rep.steps;
  j["rejected_steps"] = rep.rejected_steps;
  j["evaluations"] = rep.evaluations;
  j["samples"] = rep.samples;
  j["wall_time_s"] = r.wall;
  j["steps_per_second"] = r.wall > 0 ? static_cast<double>(rep.steps) / r.wall : 0;
  j["final_tracking_error"] = reference ? nlohmann::ordered_json(st.err_end) : nullptr;
  j["max_tracking_error"] = reference ? nlohmann::ordered_json(st.err_max) : nullptr;
  j["final_error"] = reference ? vec_json(st.e_end) : nullptr;
  if (offset.at_goal.size()) {
    j["predicted_offset"] = vec_json(offset.at_goal);
    j["equilibrium_offset"] = vec_json(offset.at_end);
  }
  j["energy_initial"] = st.E0;
  j["energy_final"] = st.E_end;
  j["energy_scale"] = S;
  j["energy_drift"] = st.drift / S;
  j["work"] = st.W_end;
  j["energy_balance_error"] = st.balance / S;
  if (std::isfinite(st.V0)) {
    j["lyapunov_initial"] = st.V0;
    j["lyapunov_final"] = st.V_end;
    j["lyapunov_max"] = st.V_max;
    j["lyapunov_max_rise"] = st.V_rise;
  }
  j["saturated"] = nonzero_json(rep.saturated, names);
  j["limit_hits"] = nonzero_json(rep.limit_hits, names);
  j["stopped"] = rep.stopped;
  j["message"] = rep.message;
  j["csv"] = o.out.empty() ? nullptr : nlohmann::ordered_json(o.out);
  j["plot"] = o.plot.empty() ? nullptr : nlohmann::ordered_json(o.plot);
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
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
  Model model = load(o.model);
  // --friction none (or --no-friction) removes it from the plant and the controller
  if (!p.sim.friction) model = without_friction(model);
  const Model controller_model =
      p.model_error > 0 ? control::with_parameter_error(model, p.model_error, p.seed) : model;
  resolve_vectors(o, model, controller_model, p);
  const auto controller = make_controller(p, controller_model);
  const auto trajectory = make_trajectory(p);
  // the CSV (--out), and for --plot a copy with at most kPlotRows rows for gnuplot, which reads
  // its file once per curve
  CsvColumns columns{model.n(), has_lyapunov(controller.get(), trajectory.get(), p)};
  std::unique_ptr<CsvWriter> csv, plot_csv;
  if (!o.out.empty()) {
    csv = std::make_unique<CsvWriter>(o.out, "--out");
    csv->header(columns.header(model.joint_names()));
  }
  std::unique_ptr<TempDir> tmp;
  const long samples = static_cast<long>(std::ceil(p.sim.duration / p.sim.dt - 1e-9)) + 1;
  const long stride = std::max(1L, (samples + kPlotRows - 1) / kPlotRows);
  if (!o.plot.empty()) {
    tmp = std::make_unique<TempDir>();
    plot_csv = std::make_unique<CsvWriter>(tmp->file("plot.csv"), "--plot");
    plot_csv->header(columns.header(model.joint_names()));
  }
  // the run
  simulation::Simulator sim(model, p.sim, controller.get(), trajectory.get());
  Result r;
  simulation::Sample last;  // the last sample, which the plot always shows
  bool last_plotted = false;
  {
    Progress progress(p.sim.duration);
    const auto t0 = Clock::now();
    r.report = sim.run(p.q0, p.qd0, [&](const simulation::Sample& s) {
      if (csv) csv->row(s, columns.lyapunov);
      if (plot_csv) {
        last_plotted = r.stats.samples % stride == 0;
        if (last_plotted)
          plot_csv->row(s, columns.lyapunov);
        else
          last = s;
      }
      r.stats.add(s, columns.lyapunov);
      progress.update(s.t);
    });
    r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  if (csv) {
    r.rows = csv->rows();
    csv->close();
  }
  if (!o.plot.empty()) {
    if (!last_plotted) plot_csv->row(last, columns.lyapunov);
    Figure f;
    f.csv = tmp->file("plot.csv");
    f.png = o.plot;
    f.title = describe(p, model) +
              (r.report.stopped ? " - stopped at t = " + fmt(r.report.t_end, 6) + " s" : "");
    f.joints = model.joint_names();
    f.columns = columns;
    for (int i = 0; i < model.n(); ++i)
      f.prismatic = f.prismatic || model.coordinate_joint(i).joint_type == JointType::prismatic;
    f.reference = p.trajectory != "none";
    f.actuated = p.controller != "none";
    // V on a log axis when it spans more than three decades
    const Stats& st = r.stats;
    f.lyapunov_log = columns.lyapunov && st.V_positive_min > 0 &&
                     std::isfinite(st.V_positive_min) && st.V_max > 1e3 * st.V_positive_min &&
                     st.V_min > 0;
    f.energy0 = st.E0;
    f.potential0 = st.P0;
    f.rows = plot_csv->rows();
    plot_csv->close();
    draw(f);
  }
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

}  // namespace

void add_simulate(CLI::App& app, int& status) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "simulate the arm under a controller; CSV, gnuplot figure and a summary");
  add_model_options(*sub, o->model);
  const std::string vec = "V or V1,...,Vn";
  // the controller
  sub->add_option("--controller", o->controller,
                  "none (unactuated, tau = 0; default), pd-gravity, computed-torque, slotine-li")
      ->type_name("C")
      ->check(choice("controller", kControllers));
  sub->add_option("--omega", o->omega,
                  "bandwidth of the default gains, rad/s (default 10): kp = omega^2 M_ii, kd = 2 "
                  "omega M_ii (pd-gravity), lambda = omega, kd = 2 omega M_ii (slotine-li), "
                  "kp = omega^2, kd = 2 omega (computed-torque)")
      ->type_name("W");
  sub->add_option("--kp", o->kp, "proportional gains, overriding --omega's")->type_name(vec);
  sub->add_option("--kd", o->kd, "derivative gains, overriding --omega's")->type_name(vec);
  sub->add_option("--lambda", o->lambda, "slotine-li: Lambda, 1/s (default omega)")->type_name(vec);
  add_factorization_option(*sub, o->factorization,
                           "slotine-li: the C of its law, christoffel (default) or alternative "
                           "(C' = Mdot - A: Mdot - 2C' is not skew-symmetric)");
  sub->add_option("--model-error", o->model_error,
                  "the controller's model has every mass, inertia and centre-of-mass coordinate "
                  "off by up to PCT percent (0 <= PCT < 100; default 0); the plant is the model")
      ->type_name("PCT");
  sub->add_option("--seed", o->seed, "seed of --model-error's factors (default 0)")
      ->type_name("UINT");
  // the reference
  sub->add_option("--trajectory", o->trajectory,
                  "setpoint, quintic, sine or none (default: quintic with a controller, none "
                  "without)")
      ->type_name("T")
      ->check(choice("trajectory", kTrajectories));
  sub->add_option("--qgoal", o->qgoal,
                  "setpoint, quintic: the goal (default q0 + 0.5 rad, 0.1 m for a prismatic "
                  "joint, clipped into the limits)")
      ->type_name(vec);
  sub->add_option("--tf", o->tf, "quintic: its duration, s (default 2)")->type_name("T");
  sub->add_option("--amplitude", o->amplitude,
                  "sine: amplitude about q0 (default 0.3 rad, 0.05 m for a prismatic joint)")
      ->type_name(vec);
  sub->add_option("--frequency", o->frequency, "sine: frequency, Hz (default 0.5)")->type_name(vec);
  // the start
  sub->add_option("--q0", o->q0,
                  "initial positions (default the middle of the limits, 0 where "
                  "a joint has none)")
      ->type_name(vec);
  sub->add_option("--qd0", o->qd0, "initial velocities (default 0)")->type_name(vec);
  // the integration
  sub->add_option("--duration", o->duration,
                  "simulated time, s (default tf + 1 for quintic, else 3)")
      ->type_name("T");
  sub->add_option("--dt", o->dt, "step of rk4 and euler, and the sample spacing, s (default 0.001)")
      ->type_name("H");
  sub->add_option("--integrator", o->integrator,
                  "rk4 (fixed step, default), euler (symplectic Euler on the momentum), rk45 "
                  "(adaptive Dormand-Prince with dense output)")
      ->type_name("I")
      ->check(choice("integrator", kIntegrators));
  sub->add_option("--rtol", o->rtol, "rk45: relative tolerance (default 1e-8)")->type_name("R");
  sub->add_option("--atol", o->atol, "rk45: absolute tolerance (default 1e-10)")->type_name("A");
  sub->add_option("--max-step", o->max_step, "rk45: the largest step, s (default: none)")
      ->type_name("H");
  sub->add_option("--limits", o->limits,
                  "position limits: ignore (default), clamp (inelastic stop), stop (end the run, "
                  "exit code 1)")
      ->type_name("MODE")
      ->check(choice("limits mode", kLimitModes));
  sub->add_flag("--no-saturation", o->no_saturation,
                "do not clip the torques to the joints' effort limits");
  sub->add_option("--friction", o->friction,
                  "the plant's Coulomb friction: tanh (default), stribeck, sign, or none (no "
                  "friction at all, in the plant and the controller)")
      ->type_name("LAW")
      ->check(choice("friction law", kFrictionLaws));
  sub->add_option("--friction-velocity", o->friction_velocity,
                  "tanh, stribeck: the velocity scale v_s, rad/s (default 0.01)")
      ->type_name("V");
  sub->add_option("--stribeck-ratio", o->stribeck_ratio,
                  "stribeck: breakaway over Coulomb torque r (default 1.5)")
      ->type_name("R");
  sub->add_option("--stribeck-velocity", o->stribeck_velocity,
                  "stribeck: the Stribeck velocity v_b, rad/s (default 0.1)")
      ->type_name("V");
  // the output
  sub->add_option("--out", o->out, "write the run as CSV to FILE")->type_name("FILE");
  sub->add_option("--plot", o->plot, "draw the run with gnuplot into FILE (PNG)")
      ->type_name("FILE");
  sub->add_flag("--json", o->json, "print the summary as JSON");
  add_no_friction_option(*sub, o->no_friction);
  sub->callback([o, sub, &status] {
    // --no-friction is --friction none; with another law it is a contradiction
    if (o->no_friction && given(*sub, "--friction") && o->friction != "none")
      throw std::invalid_argument("--no-friction: contradicts --friction " + o->friction +
                                  " (--no-friction is --friction none)");
    if (o->no_friction) o->friction = "none";
    status = run(*sub, *o);
  });
}

}  // namespace eldyn::cli
