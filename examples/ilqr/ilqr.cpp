// eldyn_ilqr: iLQR trajectory optimisation on eldyn's derivatives of forward dynamics
// (docs/derivatives.md). Moves a fixed-base arm (the Panda by default) from a start to a goal
// configuration, at rest, in a given time with minimal torque:
//
//   state x = (q, qd), control u = tau, N steps of dt = T / N by semi-implicit Euler
//     qd+ = qd + dt qdd(q, qd, u),  q+ = q + dt qd+
//   cost  sum_k 1/2 (r |u_k|^2 + (x_k - x_goal)' W (x_k - x_goal))
//         + 1/2 (x_N - x_goal)' Q_f (x_N - x_goal)
//
// W a small running cost on the velocities (without it the minimal-torque motion lets the arm
// fall and whip through the goal). The step's Jacobians A = df/dx, B = df/du come from
// eldyn::recursive::forward_dynamics_derivatives (dqdd/dq, dqdd/dqd, Minv = dqdd/dtau), or, for
// comparison, from central differences of eldyn::aba (h = 1e-6, 6 n calls per step). iLQR:
// backward pass on the Q-function's expansion with Levenberg-Marquardt regularisation of Q_uu,
// forward pass with feedback and a line search on the feed-forward step, from gravity
// compensation. Every buffer is made before the first iteration: the iterations allocate nothing.
#include <CLI/CLI.hpp>
#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <eldyn/eldyn.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Clock = std::chrono::steady_clock;

constexpr double kMuMin = 1e-6, kMuMax = 1e10, kMuFactor = 2.0;  // regularisation schedule
constexpr int kAlphas = 10;                                      // line search: 1, 1/2, ..., 1/512
constexpr double kArmijo = 1e-4;  // accepted: decrease >= kArmijo of the expected one

/// The command line.
struct Options {
  std::string model = "models/panda.urdf";
  std::vector<double> start{0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};  // "ready" pose, rad
  std::vector<double> goal{0.8, -0.2, -0.5, -1.6, 0.4, 1.9, -0.3};         // rad, at rest
  double horizon = 1.0;
  int steps = 100, iterations = 100, repeat = 1;
  double tolerance = 1e-6, r = 1e-3, qf_position = 1e6, qf_velocity = 1e5, w_velocity = 3e-2;
  double h = 1e-6;
  std::string derivatives = "both";
  bool json = false;
};

/// The problem: the model, the horizon, the weights, the start and the goal.
struct Problem {
  const eldyn::Model& model;
  int n, N;         // joints, steps
  double dt, r, h;  // step, control weight, difference step
  VectorXd x0, xg;  // start and goal states (2 n)
  VectorXd qf, w;   // terminal and running state weights (diagonals, 2 n)
};

/// Every buffer of the optimiser, sized once.
struct Workspace {
  explicit Workspace(const Problem& p);
  eldyn::Data data;
  std::vector<VectorXd> X, U, Xn, Un, k;  // trajectory, candidate, feed-forward steps
  std::vector<MatrixXd> A, B, K;          // step Jacobians, feedback gains
  VectorXd Vx, Qx, Qu, Quk, dx, z, plus;  // backward pass, rollout, differences
  MatrixXd Vxx, VA, VB, Qxx, Quu, Qux, Quu_mu, QuuK, Vxx_t, J;
  Eigen::LLT<MatrixXd> llt;
};

Workspace::Workspace(const Problem& p)
    : data(p.model),
      X(p.N + 1, VectorXd::Zero(2 * p.n)),
      U(p.N, VectorXd::Zero(p.n)),
      Xn(X),
      Un(U),
      k(U),
      A(p.N, MatrixXd::Zero(2 * p.n, 2 * p.n)),
      B(p.N, MatrixXd::Zero(2 * p.n, p.n)),
      K(p.N, MatrixXd::Zero(p.n, 2 * p.n)),
      Vx(2 * p.n),
      Qx(2 * p.n),
      Qu(p.n),
      Quk(p.n),
      dx(2 * p.n),
      z(3 * p.n),
      plus(p.n),
      Vxx(2 * p.n, 2 * p.n),
      VA(2 * p.n, 2 * p.n),
      VB(2 * p.n, p.n),
      Qxx(2 * p.n, 2 * p.n),
      Quu(p.n, p.n),
      Qux(p.n, 2 * p.n),
      Quu_mu(p.n, p.n),
      QuuK(p.n, 2 * p.n),
      Vxx_t(2 * p.n, 2 * p.n),
      J(p.n, 3 * p.n),
      llt(p.n) {
  data.reserve_mass_matrix_inverse();
}

// --- the dynamics and the cost ---

/// out = f(x, u): one semi-implicit Euler step of eldyn::aba (out must not be x).
void step(const Problem& p, eldyn::Data& data, const VectorXd& x, const VectorXd& u,
          VectorXd& out) {
  eldyn::aba(p.model, data, x.head(p.n), x.tail(p.n), u);
  out.tail(p.n) = x.tail(p.n) + p.dt * data.qdd;
  out.head(p.n) = x.head(p.n) + p.dt * out.tail(p.n);
}

/// The cost of a trajectory.
double cost(const Problem& p, const std::vector<VectorXd>& X, const std::vector<VectorXd>& U) {
  double J = 0.0;
  for (int i = 0; i < p.N; ++i) J += p.r * U[i].squaredNorm() + (X[i] - p.xg).cwiseAbs2().dot(p.w);
  return 0.5 * (J + (X[p.N] - p.xg).cwiseAbs2().dot(p.qf));
}

/// A, B of the Euler step from the continuous derivatives: dqd+/dq = dt dqdd/dq,
/// dqd+/dqd = I + dt dqdd/dqd, dqd+/du = dt Minv, and dq+/d. = dt dqd+/d. (+ I on q).
void discretize(const Problem& p, MatrixXd& A, MatrixXd& B,
                const Eigen::Ref<const MatrixXd>& dqdd_dq,
                const Eigen::Ref<const MatrixXd>& dqdd_dqd,
                const Eigen::Ref<const MatrixXd>& minv) {
  const int n = p.n;
  A.bottomLeftCorner(n, n) = p.dt * dqdd_dq;
  A.bottomRightCorner(n, n) = p.dt * dqdd_dqd;
  A.bottomRightCorner(n, n).diagonal().array() += 1.0;
  B.bottomRows(n) = p.dt * minv;
  A.topRows(n) = p.dt * A.bottomRows(n);
  A.topLeftCorner(n, n).diagonal().array() += 1.0;
  B.topRows(n) = p.dt * B.bottomRows(n);
}

/// A_i, B_i along the trajectory from eldyn's analytical derivatives.
void analytical(const Problem& p, Workspace& ws) {
  eldyn::Data& d = ws.data;
  for (int i = 0; i < p.N; ++i) {
    eldyn::recursive::forward_dynamics_derivatives(p.model, d, ws.X[i].head(p.n), ws.X[i].tail(p.n),
                                                   ws.U[i]);
    discretize(p, ws.A[i], ws.B[i], d.dqdd_dq, d.dqdd_dqd, d.Minv);
  }
}

/// A_i, B_i along the trajectory from central differences of eldyn::aba in (q, qd, tau).
void differences(const Problem& p, Workspace& ws) {
  const int n = p.n;
  eldyn::Data& d = ws.data;
  for (int i = 0; i < p.N; ++i) {
    ws.z << ws.X[i], ws.U[i];
    // column j of J = dqdd/d(q, qd, tau): (qdd(z + h e_j) - qdd(z - h e_j)) / 2 h
    for (int j = 0; j < 3 * n; ++j) {
      const double zj = ws.z[j];
      ws.z[j] = zj + p.h;
      eldyn::aba(p.model, d, ws.z.head(n), ws.z.segment(n, n), ws.z.tail(n));
      ws.plus = d.qdd;
      ws.z[j] = zj - p.h;
      eldyn::aba(p.model, d, ws.z.head(n), ws.z.segment(n, n), ws.z.tail(n));
      ws.J.col(j) = (ws.plus - d.qdd) / (2.0 * p.h);
      ws.z[j] = zj;
    }
    discretize(p, ws.A[i], ws.B[i], ws.J.leftCols(n), ws.J.middleCols(n, n), ws.J.rightCols(n));
  }
}

// --- iLQR ---

/// The Q-function's expansion at step i from the value function's (ws.Vx, ws.Vxx).
void expand(const Problem& p, Workspace& ws, int i) {
  const MatrixXd &A = ws.A[i], &B = ws.B[i];
  ws.VA.noalias() = ws.Vxx * A;
  ws.VB.noalias() = ws.Vxx * B;
  ws.Qx = p.w.cwiseProduct(ws.X[i] - p.xg);
  ws.Qx.noalias() += A.transpose() * ws.Vx;
  ws.Qu = p.r * ws.U[i];
  ws.Qu.noalias() += B.transpose() * ws.Vx;
  ws.Qxx = p.w.asDiagonal();
  ws.Qxx.noalias() += A.transpose() * ws.VA;
  ws.Quu.noalias() = B.transpose() * ws.VB;
  ws.Quu.diagonal().array() += p.r;
  ws.Qux.noalias() = B.transpose() * ws.VA;
}

/// The value function at step i under the gains k_i, K_i:
/// Vx = Qx + K'Quu k + K'Qu + Qux'k, Vxx = Qxx + K'Quu K + K'Qux + Qux'K (symmetrised).
void value(Workspace& ws, int i) {
  const VectorXd& k = ws.k[i];
  const MatrixXd& K = ws.K[i];
  ws.Quk += ws.Qu;  // Quu k + Qu
  ws.Vx = ws.Qx;
  ws.Vx.noalias() += K.transpose() * ws.Quk;
  ws.Vx.noalias() += ws.Qux.transpose() * k;
  ws.QuuK.noalias() = ws.Quu * K;
  ws.QuuK += ws.Qux;  // Quu K + Qux
  ws.Vxx = ws.Qxx;
  ws.Vxx.noalias() += K.transpose() * ws.QuuK;
  ws.Vxx.noalias() += ws.Qux.transpose() * K;
  ws.Vxx_t = ws.Vxx.transpose();
  ws.Vxx = 0.5 * (ws.Vxx + ws.Vxx_t);
}

/// The backward pass with mu added to Q_uu: the gains k_i, K_i and the expected decrease
/// (d1, d2) of the cost, dJ(alpha) = alpha d1 + alpha^2 d2; false when some Q_uu + mu I is not
/// positive definite.
bool backward(const Problem& p, Workspace& ws, double mu, double& d1, double& d2) {
  ws.Vx = p.qf.cwiseProduct(ws.X[p.N] - p.xg);
  ws.Vxx = p.qf.asDiagonal();
  d1 = d2 = 0.0;
  for (int i = p.N - 1; i >= 0; --i) {
    expand(p, ws, i);
    // k = -(Quu + mu I)^-1 Qu, K = -(Quu + mu I)^-1 Qux
    ws.Quu_mu = ws.Quu;
    ws.Quu_mu.diagonal().array() += mu;
    ws.llt.compute(ws.Quu_mu);
    if (ws.llt.info() != Eigen::Success) return false;
    ws.k[i] = -ws.Qu;
    ws.llt.solveInPlace(ws.k[i]);
    ws.K[i] = -ws.Qux;
    ws.llt.solveInPlace(ws.K[i]);
    // the expected decrease and the value function
    ws.Quk.noalias() = ws.Quu * ws.k[i];
    d1 += ws.k[i].dot(ws.Qu);
    d2 += 0.5 * ws.k[i].dot(ws.Quk);
    value(ws, i);
  }
  return true;
}

/// The forward pass u_i = U_i + alpha k_i + K_i (x_i - X_i) into (Xn, Un); false when it
/// diverges (a state or a torque that is not finite).
bool rollout(const Problem& p, Workspace& ws, double alpha) {
  ws.Xn[0] = p.x0;
  for (int i = 0; i < p.N; ++i) {
    ws.dx = ws.Xn[i] - ws.X[i];
    ws.Un[i] = ws.U[i] + alpha * ws.k[i];
    ws.Un[i].noalias() += ws.K[i] * ws.dx;
    if (!ws.Un[i].allFinite() || !ws.Xn[i].allFinite()) return false;
    step(p, ws.data, ws.Xn[i], ws.Un[i], ws.Xn[i + 1]);
  }
  return ws.Xn[p.N].allFinite();
}

/// The line search: the first alpha of 1, 1/2, ... whose decrease is at least kArmijo of the
/// expected one; its trajectory becomes (X, U) and its cost J. 0 when none is.
double line_search(const Problem& p, Workspace& ws, double& J, double d1, double d2) {
  double alpha = 1.0;
  for (int a = 0; a < kAlphas; ++a, alpha *= 0.5) {
    bool finite = false;
    try {
      finite = rollout(p, ws, alpha);
    } catch (const eldyn::NumericalError&) {  // M not positive definite along the way
    }
    if (!finite) continue;
    const double Jn = cost(p, ws.Xn, ws.Un), expected = -(alpha * d1 + alpha * alpha * d2);
    if (Jn < J && J - Jn >= kArmijo * expected) {
      std::swap(ws.X, ws.Xn);
      std::swap(ws.U, ws.Un);
      J = Jn;
      return alpha;
    }
  }
  return 0.0;
}

/// Levenberg-Marquardt regularisation (Tassa, Erez & Todorov 2012): mu grows by a growing
/// factor after a failure and shrinks after a success, to 0 below kMuMin.
struct Schedule {
  double mu = 0.0, delta = 1.0;
  void increase() {
    delta = std::max(kMuFactor, delta * kMuFactor);
    mu = std::max(kMuMin, mu * delta);
  }
  void decrease() {
    delta = std::min(1.0 / kMuFactor, delta / kMuFactor);
    mu = mu * delta > kMuMin ? mu * delta : 0.0;
  }
};

/// What a run gives.
struct Run {
  std::string derivatives;
  int iterations = 0;
  bool converged = false;
  std::vector<double> cost, alpha, mu;          // cost[0]: the initial guess's
  double goal_position = 0, goal_velocity = 0;  // max |q_N - q_goal|, max |qd_N|
  double peak_velocity = 0, peak_torque = 0;    // max |qd| / limit, max |tau| / limit
  double seconds = 0, derivative_seconds = 0;   // the iterations', their derivatives'
  std::vector<VectorXd> X, U;
};

/// The initial guess: gravity compensation at the start, u_i = g(q_0), and its rollout.
void initial_guess(const Problem& p, Workspace& ws) {
  eldyn::recursive::gravity(p.model, ws.data, p.x0.head(p.n));
  ws.X[0] = p.x0;
  for (int i = 0; i < p.N; ++i) {
    ws.U[i] = ws.data.g;
    step(p, ws.data, ws.X[i], ws.U[i], ws.X[i + 1]);
  }
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Prints one row of the iteration table.
void print_row(bool print, int it, double J, double alpha, double mu) {
  if (!print) return;
  if (it == 0)
    std::printf("%5s %16s %8s %10s\n%5d %16.10g %8s %10s\n", "iter", "cost", "alpha", "mu", 0, J,
                "-", "-");
  else
    std::printf("%5d %16.10g %8.4g %10.3g\n", it, J, alpha, mu);
}

/// The backward pass, with mu raised until every Q_uu + mu I is positive definite; the mu used,
/// or a negative number when it passed kMuMax.
double regularised_backward(const Problem& p, Workspace& ws, Schedule& reg, double& d1,
                            double& d2) {
  while (!backward(p, ws, reg.mu, d1, d2)) {
    reg.increase();
    if (reg.mu > kMuMax) return -1.0;
  }
  return reg.mu;
}

/// The figures of the trajectory in ws: goal errors, peaks against the limits.
void measure(const Problem& p, const Workspace& ws, Run& run) {
  const int n = p.n;
  run.goal_position = (ws.X[p.N].head(n) - p.xg.head(n)).cwiseAbs().maxCoeff();
  run.goal_velocity = ws.X[p.N].tail(n).cwiseAbs().maxCoeff();
  for (int j = 0; j < n; ++j) {
    const eldyn::JointLimits& l = p.model.coordinate_joint(j).limits;
    for (int i = 0; i <= p.N; ++i) {
      run.peak_velocity = std::max(run.peak_velocity, std::abs(ws.X[i][n + j]) / l.velocity);
      if (i < p.N) run.peak_torque = std::max(run.peak_torque, std::abs(ws.U[i][j]) / l.effort);
    }
  }
  run.X = ws.X;
  run.U = ws.U;
}

/// iLQR from gravity compensation until the relative cost decrease is below `tolerance` or
/// `iterations` iterations.
Run ilqr(const Problem& p, Workspace& ws, bool exact, int iterations, double tolerance,
         bool print) {
  Run run;
  run.derivatives = exact ? "analytical" : "differences";
  run.cost.reserve(iterations + 1), run.alpha.reserve(iterations), run.mu.reserve(iterations);
  initial_guess(p, ws);
  double J = cost(p, ws.X, ws.U), d1 = 0, d2 = 0;
  run.cost.push_back(J);
  print_row(print, 0, J, 0, 0);
  Schedule reg;
  bool stale = true;
  while (run.iterations < iterations && !run.converged) {
    const Clock::time_point t0 = Clock::now();
    // the Jacobians along the trajectory (again only when it changed)
    if (stale) {
      exact ? analytical(p, ws) : differences(p, ws);
      run.derivative_seconds += seconds_since(t0);
    }
    // the backward pass, then the forward pass; a failed line search raises mu
    const double mu = regularised_backward(p, ws, reg, d1, d2);
    if (mu < 0) break;
    const double J0 = J, alpha = line_search(p, ws, J, d1, d2);
    stale = alpha > 0;
    stale ? reg.decrease() : reg.increase();
    run.seconds += seconds_since(t0);
    run.converged = stale && J0 - J < tolerance * J0;
    run.cost.push_back(J), run.alpha.push_back(alpha), run.mu.push_back(mu);
    print_row(print, ++run.iterations, J, alpha, mu);
    if (reg.mu > kMuMax) break;
  }
  measure(p, ws, run);
  return run;
}

/// The run, with the times of the fastest of `repeat` runs (the same iterations each).
Run fastest(const Problem& p, Workspace& ws, bool exact, const Options& o, bool print) {
  Run run = ilqr(p, ws, exact, o.iterations, o.tolerance, print);
  for (int i = 1; i < o.repeat; ++i) {
    const Run again = ilqr(p, ws, exact, o.iterations, o.tolerance, false);
    run.seconds = std::min(run.seconds, again.seconds);
    run.derivative_seconds = std::min(run.derivative_seconds, again.derivative_seconds);
  }
  return run;
}

// --- the report ---

/// The figures of one run, as text.
void print_summary(const Run& r) {
  const double per = r.seconds / std::max(r.iterations, 1);
  std::printf(
      "%s derivatives: %d iterations (%s), final cost %.10g\n"
      "  goal error %.3g rad, %.3g rad/s (max over the joints); peak |qd| %.2f and |tau| %.2f of "
      "the limits\n"
      "  time %.3f ms, %.3f ms per iteration, of which derivatives %.3f ms\n",
      r.derivatives.c_str(), r.iterations, r.converged ? "converged" : "not converged",
      r.cost.back(), r.goal_position, r.goal_velocity, r.peak_velocity, r.peak_torque,
      1e3 * r.seconds, 1e3 * per, 1e3 * r.derivative_seconds / std::max(r.iterations, 1));
}

nlohmann::ordered_json rows(const std::vector<VectorXd>& V) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const VectorXd& v : V) j.push_back(std::vector<double>(v.data(), v.data() + v.size()));
  return j;
}

/// The figures of one run and its trajectory (q, qd: N + 1 rows; tau: N rows), as JSON.
nlohmann::ordered_json json_run(const Problem& p, const Run& r) {
  nlohmann::ordered_json j;
  const int it = std::max(r.iterations, 1);
  j["derivatives"] = r.derivatives, j["iterations"] = r.iterations, j["converged"] = r.converged;
  j["cost"] = r.cost, j["alpha"] = r.alpha, j["regularization"] = r.mu;
  j["final_cost"] = r.cost.back();
  j["goal_error_position"] = r.goal_position, j["goal_error_velocity"] = r.goal_velocity;
  j["peak_velocity_ratio"] = r.peak_velocity, j["peak_torque_ratio"] = r.peak_torque;
  j["time_s"] = r.seconds, j["time_per_iteration_s"] = r.seconds / it;
  j["derivatives_time_per_iteration_s"] = r.derivative_seconds / it;
  std::vector<VectorXd> q, qd;
  for (const VectorXd& x : r.X) q.push_back(x.head(p.n)), qd.push_back(x.tail(p.n));
  j["q"] = rows(q), j["qd"] = rows(qd), j["tau"] = rows(r.U);
  return j;
}

/// The whole report as JSON.
std::string json_report(const Problem& p, const Options& o, const std::vector<Run>& runs) {
  nlohmann::ordered_json j;
  j["model"] = p.model.name(), j["n"] = p.n, j["steps"] = p.N, j["dt"] = p.dt;
  j["start"] = o.start, j["goal"] = o.goal;
  j["weights"] = {{"r", o.r},
                  {"qf_position", o.qf_position},
                  {"qf_velocity", o.qf_velocity},
                  {"w_velocity", o.w_velocity}};
  j["runs"] = nlohmann::ordered_json::array();
  for (const Run& r : runs) j["runs"].push_back(json_run(p, r));
  return j.dump(2) + "\n";
}

// --- the command line ---

void add_options(CLI::App& app, Options& o) {
  app.add_option("model", o.model, "the robot (default models/panda.urdf)");
  app.add_option("--start", o.start, "start configuration, rad (comma-separated)")->delimiter(',');
  app.add_option("--goal", o.goal, "goal configuration, reached at rest (comma-separated)")
      ->delimiter(',');
  app.add_option("--horizon", o.horizon, "duration T of the motion, s")->check(CLI::PositiveNumber);
  app.add_option("--steps", o.steps, "time steps N (dt = T / N)")->check(CLI::Range(1, 100000));
  app.add_option("--iterations", o.iterations, "at most this many iterations")
      ->check(CLI::Range(1, 100000));
  app.add_option("--tolerance", o.tolerance, "stop when the relative cost decrease is below");
  app.add_option("--r", o.r, "control weight R = r I")->check(CLI::PositiveNumber);
  app.add_option("--qf-position", o.qf_position, "terminal weight on q - q_goal");
  app.add_option("--qf-velocity", o.qf_velocity, "terminal weight on qd");
  app.add_option("--w-velocity", o.w_velocity, "running weight on qd");
  app.add_option("--h", o.h, "step of the central differences")->check(CLI::PositiveNumber);
  app.add_option("--repeat", o.repeat, "times: the fastest of this many runs (the same iterations)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--derivatives", o.derivatives, "analytical, differences or both (default)")
      ->check(CLI::IsMember({"analytical", "differences", "both"}));
  app.add_flag("--json", o.json, "print the figures and the trajectories as JSON");
}

/// The model file: the one given, or, when the default models/panda.urdf is not under the
/// working directory, the source tree's.
std::string model_path(const std::string& path) {
  if (path != "models/panda.urdf" || std::filesystem::exists(path)) return path;
  return std::string(ELDYN_EXAMPLE_MODELS_DIR) + "/panda.urdf";
}

Problem make_problem(const eldyn::Model& model, const Options& o) {
  const int n = model.n();
  if (static_cast<int>(o.start.size()) != n || static_cast<int>(o.goal.size()) != n)
    throw std::invalid_argument("--start and --goal need " + std::to_string(n) + " values each");
  Problem p{model,
            n,
            o.steps,
            o.horizon / o.steps,
            o.r,
            o.h,
            VectorXd::Zero(2 * n),
            VectorXd::Zero(2 * n),
            VectorXd(2 * n),
            VectorXd(2 * n)};
  p.x0.head(n) = Eigen::Map<const VectorXd>(o.start.data(), n);
  p.xg.head(n) = Eigen::Map<const VectorXd>(o.goal.data(), n);
  p.qf << VectorXd::Constant(n, o.qf_position), VectorXd::Constant(n, o.qf_velocity);
  p.w << VectorXd::Zero(n), VectorXd::Constant(n, o.w_velocity);
  return p;
}

int optimise(const Options& o) {
  const eldyn::Model model = eldyn::load_model(model_path(o.model));
  const Problem p = make_problem(model, o);
  Workspace ws(p);
  const bool print = !o.json;
  if (print) std::printf("%s: %d joints, %d steps of %g s\n", model.name().c_str(), p.n, p.N, p.dt);
  std::vector<Run> runs;
  for (const bool exact : {true, false}) {
    if (o.derivatives != "both" && (o.derivatives == "analytical") != exact) continue;
    if (print) std::printf("\n%s derivatives\n", exact ? "analytical" : "differences");
    runs.push_back(fastest(p, ws, exact, o, print));
  }
  if (o.json) {
    std::cout << json_report(p, o, runs);
    return 0;
  }
  std::printf("\n");
  for (const Run& r : runs) print_summary(r);
  if (runs.size() == 2)
    std::printf("per iteration: differences / analytical = %.2f (derivatives alone: %.2f)\n",
                (runs[1].seconds / runs[1].iterations) / (runs[0].seconds / runs[0].iterations),
                (runs[1].derivative_seconds / runs[1].iterations) /
                    (runs[0].derivative_seconds / runs[0].iterations));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "iLQR: a minimal-torque motion to a goal on eldyn's derivatives of forward dynamics"};
  Options o;
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);
  try {
    return optimise(o);
  } catch (const std::exception& e) {
    std::cerr << "eldyn_ilqr: " << e.what() << "\n";
    return 2;
  }
}
