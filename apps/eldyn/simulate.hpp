// `eldyn simulate`, by job: the options made into a plan (simulate_plan.cpp), the command that
// runs it and writes the CSV (simulate.cpp), the summary (simulate_summary.cpp), and the figure
// gnuplot draws from the CSV (plot.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common.hpp"

namespace eldyn::cli {

// --- the plan (simulate_plan.cpp) ---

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
  std::string q0, qd0, model_error = "0", seed = "0";  ///< qd0 empty: 0 (a file's qd_d(0))
  std::string friction_velocity, stribeck_ratio, stribeck_velocity, max_step;
  std::string omega = "10", kp, kd, lambda, gamma;
  std::string out, plot, view;  ///< --out CSV, --plot PNG, --view HTML
  bool no_saturation = false, json = false, no_friction = false;
  // interaction (simulate_interaction.cpp): the task of osc, impedance, task-passivity, the
  // external wrenches and the momentum observer
  std::string frame, rows = "all", damping, xgoal, radius = "0.05", period = "2";
  std::vector<std::string> wrenches;  ///< --wrench FRAME:T0:T1:fx,fy,fz[,mx,my,mz], repeatable
  std::string observer, threshold = "1", observer_factorization = "christoffel";
};

/// Everything the run is made of, resolved and checked.
struct Plan {
  std::string controller, trajectory;
  std::string trajectory_file;  ///< --trajectory file:PATH: the PATH
  simulation::Options sim;
  lagrange::Factorization factorization = lagrange::Factorization::christoffel;
  double tf = 2, omega = 10, model_error = 0;
  double gamma = 0;  ///< adaptive-slotine-li: given (0: the default), then the one it took
  std::uint64_t seed = 0;
  Eigen::VectorXd q0, qd0, qgoal, amplitude, frequency;
  /// The gains given (empty: the controller's default), then (make_controller) the gains the
  /// controller took (empty: one it does not have).
  Eigen::VectorXd kp, kd, lambda;
  // interaction (simulate_interaction.cpp)
  bool task = false;  ///< a task-space controller: task_frame, start, xgoal; the posture q0
  TaskFrame task_frame;
  Pose start = Pose::Identity(), xgoal = Pose::Identity();  ///< the frame's at q0; the goal
  double radius = 0.05, period = 2;                         ///< --trajectory circle
  Eigen::VectorXd observer, threshold;  ///< K_O and the collision thresholds (n; empty: none)
  lagrange::Factorization observer_factorization = lagrange::Factorization::christoffel;
};

/// `option` was given on the command line.
bool given(const CLI::App& sub, const std::string& option);
/// An option given where nothing uses it is an error, never silently ignored: throws
/// std::invalid_argument "OPTION: why" when it was given and is not `used`.
void refuse_unused(const CLI::App& sub, const std::string& option, bool used,
                   const std::string& why);
/// A number of `option` that must be > 0 (or >= 0 when `zero_allowed`).
double positive(const std::string& option, const std::string& text, bool zero_allowed = false);
/// Every entry of a per-joint vector of `option` is >= 0 ("... : <what> must be >= 0").
void require_nonnegative(const std::string& option, const std::string& text,
                         const Eigen::VectorXd& v, const std::string& what);

/// The options that do not need the model: names, numbers, and which options go together.
/// Throws std::invalid_argument naming the option.
Plan parse_settings(const CLI::App& sub, const SimulateOptions& o);

/// The vectors, which need the model's size and limits, and the gains given. A file trajectory
/// (`file`, made first) gives the defaults of --q0, --qd0 (its q_d(0), qd_d(0)) and --duration
/// (its last t).
void resolve_vectors(const SimulateOptions& o, const Model& model, Plan& p,
                     const control::FileTrajectory* file = nullptr);

/// The plan's controller on the controller's model (control::make_controller; empty for none);
/// the gains it took are written into p.kp, p.kd, p.lambda, p.gamma. The adaptive controller is
/// given the plant's pi for its Lyapunov function.
std::unique_ptr<control::Controller> make_controller(Plan& p, const Model& plant,
                                                     const Model& controller_model);

/// Slotine-Li, its adaptive form and task-passivity: the controllers with a lambda.
inline bool has_lambda(const std::string& controller) {
  return controller == "slotine-li" || controller == "adaptive-slotine-li" ||
         controller == "task-passivity";
}

/// The plan's reference (control::make_trajectory; empty for none). A task-space controller's
/// is its posture, a set point at q0.
std::unique_ptr<control::Trajectory> make_trajectory(const Plan& p, const Model& model);

/// "--trajectory file:PATH": the PATH, else "".
std::string trajectory_file(const std::string& trajectory);

// --- interaction (simulate_interaction.cpp) ---

/// --frame, --rows, --damping, --xgoal, --radius, --period; --wrench; --observer, --threshold,
/// --observer-factorization.
void add_interaction_options(CLI::App& sub, SimulateOptions& o);

/// The options of the task and the observer that do not need the model, and which go together
/// (called by parse_settings). Throws std::invalid_argument naming the option.
void parse_interaction_settings(const CLI::App& sub, const SimulateOptions& o, Plan& p);

/// The task frame, its start pose and goal, the timed wrenches (into p.sim.timed_wrenches) and
/// the observer's vectors, which need the model (called by resolve_vectors, after q0).
void resolve_interaction(const SimulateOptions& o, const Model& model, Plan& p);

/// The task trajectory of a task-space controller (setpoint, line, circle), else empty.
std::shared_ptr<const control::TaskTrajectory> make_task_trajectory(const Plan& p);

/// What the task and the observer gave over the run.
struct InteractionStats {
  bool task = false, observer = false;
  double position_max = 0, position_end = 0;        ///< |p_d - p|, m
  double orientation_max = 0, orientation_end = 0;  ///< |log(R_d R^T)|, rad
  /// max_k |r - tau_ext|_inf over the samples at least 5 / min K_O from every change of the
  /// wrenches (and from the start), N m (N); and max_k |tau_ext|_inf
  double observer_error = 0, tau_ext_max = 0;
  long settled = 0;                                     ///< the samples observer_error counts
  double collision_first = -1, collision_cleared = -1;  ///< s; -1: never
  int collision_rises = 0;
};

/// The CSV's columns after `work` at one sample: the task's 8 (x, y, z, x_d, y_d, z_d,
/// position_error, orientation_error), tau_ext (n), r (n), collision.
struct ExtraColumns {
  double task[8] = {};
  Eigen::VectorXd tau_ext, r;
  bool collision = false;
};

/// The task's pose and the momentum observer, sample by sample.
class Interaction {
 public:
  /// `model` is the controller's model (the observer's); the plant's J^T F is in the samples.
  Interaction(const Plan& p, const Model& model, const control::Controller* controller);
  ~Interaction();
  void sample(const simulation::Sample& s);
  const ExtraColumns& columns() const { return columns_; }
  const InteractionStats& stats() const { return stats_; }

 private:
  void task_sample(const simulation::Sample& s);
  void observer_sample(const simulation::Sample& s);

  const Plan& p_;
  Model model_;
  Data data_;
  std::unique_ptr<control::MomentumObserver> observer_;
  const control::TaskTrajectory* trajectory_ = nullptr;
  control::TaskReference x_;
  Eigen::VectorXd tau_prev_;  ///< (n) the applied torque at the last sample
  double t_prev_ = -1;        ///< s, the last sample's t (-1: none yet)
  double settle_ = 0;         ///< 5 / min K_O, s
  ExtraColumns columns_;
  InteractionStats stats_;
  bool flag_ = false;
};

/// A task-space controller's gains in its units, for the summary.
std::string task_gains_text(const Plan& p);

/// The task's, the wrenches' and the observer's rows of the text summary, and their JSON keys.
void add_interaction_rows(Table& t, const Plan& p, const Model& model, const InteractionStats& st);
void interaction_json(nlohmann::ordered_json& j, const Plan& p, const Model& model,
                      const InteractionStats& st);

// --- the summary (simulate_summary.cpp) ---

/// What the summary reports, gathered sample by sample.
struct Stats {
  long samples = 0;
  double E0 = 0, P0 = 0, K_max = 0, drift = 0, balance = 0;  ///< max|E - E0|, max|E - E0 - W|
  double E_end = 0, W_end = 0, t_end = 0;
  double err_max = 0, err_max_t = 0, err_end = 0;
  int err_max_joint = -1, err_end_joint = -1;
  Eigen::VectorXd e_end, q_end;  ///< q - q_d and q at the last sample
  double V0 = 0, V_end = 0, V_min = 0, V_max = 0, V_rise = 0, V_positive_min = 0;

  void add(const simulation::Sample& s, bool lyapunov);
  /// The scale of the energy errors: S = max(|E(0)|, max K), 1 J when both are 0.
  double scale() const;
};

/// The run and what it gave.
struct Result {
  simulation::Report report;
  Stats stats;
  InteractionStats interaction;
  double wall = 0;  ///< s
  long rows = 0;    ///< CSV rows
};

/// Where PD + gravity with a wrong g^ settles, q - q_d = Kp^-1 (g^ - g)(q)
/// (control::pd_gravity_offset): a priori at q = q_d, and at the final q as a check of the
/// equilibrium.
struct Offsets {
  Eigen::VectorXd at_goal, at_end;  ///< empty when it does not apply (another controller, ...)
};

/// The offsets of the run, when its controller is PD + gravity with model error and a goal.
Offsets predicted_offsets(const Plan& p, const Model& model, const Model& controller,
                          const Eigen::VectorXd& q_end);

/// The one-line description of the run (the summary's and the figure's title).
std::string describe(const Plan& p, const Model& model);

/// The summary as text or as JSON.
std::string text_summary(const Plan& p, const Model& model, const Result& r,
                         const SimulateOptions& o, const Offsets& offset);
std::string json_summary(const Plan& p, const Model& model, const Result& r,
                         const SimulateOptions& o, const Offsets& offset);

// --- the CSV and the figure (plot.cpp) ---

/// The CSV's columns, 0-based: t, then q_<joint> for every joint, then qd_, qdes_, tau_, then
/// kinetic_energy, potential_energy, energy, lyapunov (only for a controller that has one), work.
/// After work: the task's 8 columns (a task-space controller), tau_ext_<joint> (--wrench or
/// --observer), r_<joint> and collision (--observer).
struct CsvColumns {
  int n = 0;              ///< joints
  bool lyapunov = false;  ///< the lyapunov column is there
  bool task = false, external = false, observer = false;

  int t() const { return 0; }
  int q(int j) const { return 1 + j; }
  int qd(int j) const { return 1 + n + j; }
  int qdes(int j) const { return 1 + 2 * n + j; }
  int tau(int j) const { return 1 + 3 * n + j; }
  int kinetic() const { return 1 + 4 * n; }
  int potential() const { return 2 + 4 * n; }
  int energy() const { return 3 + 4 * n; }
  int lyapunov_column() const { return 4 + 4 * n; }  ///< only when `lyapunov`
  int work() const { return lyapunov ? 5 + 4 * n : 4 + 4 * n; }
  int task_column(int k) const { return work() + 1 + k; }               ///< only when `task`, k < 8
  int tau_ext(int j) const { return work() + 1 + (task ? 8 : 0) + j; }  ///< when `external`
  int r(int j) const { return tau_ext(0) + (external ? n : 0) + j; }    ///< when `observer`
  int collision() const { return r(0) + n; }                            ///< when `observer`
  int count() const { return observer ? collision() + 1 : r(0); }

  /// The header row's names, in column order.
  std::vector<std::string> header(const std::vector<std::string>& joints) const;
};

/// What the figure shows and where it goes.
struct Figure {
  std::string csv;                  ///< the CSV to read (CsvColumns), at most a few thousand rows
  std::string png;                  ///< the PNG to write
  std::string title;                ///< the figure's title
  std::vector<std::string> joints;  ///< joint names, in q order
  CsvColumns columns;
  bool prismatic = false;     ///< some joint is prismatic: positions in rad or m
  bool reference = true;      ///< a trajectory: q_des and q - q_des (else q_des = q: qd instead)
  bool task = false;          ///< a task-space controller: q_des is its posture
  bool actuated = true;       ///< a controller: torques (else E - E(0) - W instead)
  bool lyapunov_log = false;  ///< V on a logarithmic axis
  double energy0 = 0;         ///< E(0), J
  double potential0 = 0;      ///< P(0), J
  long rows = 0;              ///< data rows of the CSV
};

/// A fresh private directory under the system's temporary directory, removed with its contents
/// when this goes out of scope: the CSV of a --plot without --out, the gnuplot script.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// dir/name
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// Throws std::invalid_argument "--plot needs gnuplot (apt-get install gnuplot-nox): ..." when
/// no gnuplot is on PATH.
void require_gnuplot();

/// Draws the figure with gnuplot (pngcairo): a 2 x 2 multiplot of positions, tracking error,
/// torques and energies, and a full-width panel of V under it when the CSV has one. Throws
/// std::invalid_argument naming --plot when gnuplot fails or writes no image.
void draw(const Figure& figure);

}  // namespace eldyn::cli
