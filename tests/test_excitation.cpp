// Excitation trajectories (identification/excitation.hpp, eldyn excite) and the file trajectory
// that follows them (control::FileTrajectory, simulate --trajectory file:...): the optimised
// series stays within the limits, starts and ends at rest, is far better conditioned than its
// random start; the CSV's qd and qdd are the derivatives of its q; the interpolation is exact on
// cubics; bad files are named by file, line and column; simulate follows the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <eldyn/control/factory.hpp>
#include <eldyn/eldyn.hpp>
#include <eldyn/identification/excitation.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "csv_reader.hpp"

namespace eldyn {
namespace {

using identification::ExcitationOptions;
using identification::ExcitationResult;
using identification::FourierTrajectory;

Model bundled(const std::string& file) {
  return load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
}

// The largest violation of the limits the result states, over `points` instants of a period:
// max(0, lower - q, q - upper, |qd| - v, |qdd| - a), relative to each limit's scale.
double worst_violation(const ExcitationResult& r, int points) {
  const FourierTrajectory& f = r.trajectory;
  std::vector<double> q(f.n), qd(f.n), qdd(f.n);
  double worst = 0;
  for (int k = 0; k <= points; ++k) {
    f.evaluate(f.period * k / points, q.data(), qd.data(), qdd.data());
    for (size_t j = 0; j < q.size(); ++j) {
      const double range = std::isfinite(r.lower[j]) ? r.upper[j] - r.lower[j] : 1;
      worst = std::max({worst, (r.lower[j] - q[j]) / range, (q[j] - r.upper[j]) / range,
                        std::abs(qd[j]) / r.velocity_limit[j] - 1,
                        std::abs(qdd[j]) / r.acceleration_limit[j] - 1});
    }
  }
  return worst;
}

void expect_feasible_and_better(const Model& model, const ExcitationOptions& o, double factor) {
  const ExcitationResult r = identification::optimize_excitation(model, o);
  SCOPED_TRACE(model.name());
  // within the limits (after the margin) on a grid 10 times finer than the optimiser's
  EXPECT_LE(worst_violation(r, 10 * o.grid), 1e-4);
  for (int j = 0; j < model.n(); ++j) {
    const JointLimits& l = model.coordinate_joint(j).limits;
    const size_t J = static_cast<size_t>(j);
    if (l.has_position) {
      EXPECT_GT(r.lower[J], l.lower);
      EXPECT_LT(r.upper[J], l.upper);
    }
    EXPECT_LT(r.velocity_limit[J], std::isfinite(l.velocity) ? l.velocity : o.velocity_limit);
  }
  // at rest at t = 0 and t = T, and periodic
  const FourierTrajectory& f = r.trajectory;
  std::vector<double> q0(f.n), qd0(f.n), qdd0(f.n), qT(f.n), qdT(f.n), qddT(f.n);
  f.evaluate(0, q0.data(), qd0.data(), qdd0.data());
  f.evaluate(f.period, qT.data(), qdT.data(), qddT.data());
  for (int j = 0; j < f.n; ++j) {
    EXPECT_NEAR(qd0[j], 0, 1e-12);
    EXPECT_NEAR(qdd0[j], 0, 1e-12);
    EXPECT_NEAR(qT[j], q0[j], 1e-12);
    EXPECT_NEAR(qdT[j], 0, 1e-12);
  }
  // far better conditioned than the random start, and the figure is the trajectory's
  EXPECT_LT(r.condition_number * factor, r.start_condition_number)
      << r.condition_number << " vs " << r.start_condition_number;
  EXPECT_NEAR(identification::excitation_condition_number(model, f, o.selection, o.samples),
              r.condition_number, 1e-9 * r.condition_number);
  EXPECT_LE(r.evaluations, o.max_evaluations);
  EXPECT_GT(r.base_parameters, 0);
}

TEST(Excitation, WithinTheLimitsAtRestAndFarBetterConditionedThanTheStart) {
  ExcitationOptions o;
  expect_feasible_and_better(bundled("two_link.urdf"), o, 2.5);
  o.selection.friction = FrictionParameters::coulomb_viscous;  // harder: 50 -> 38 at 1500
  o.max_evaluations = 1500;
  expect_feasible_and_better(bundled("two_link.urdf"), o, 1.2);
  ExcitationOptions panda;
  panda.max_evaluations = 800;
  expect_feasible_and_better(bundled("panda.urdf"), panda, 3);
}

TEST(Excitation, TheSeedChoosesTheStartAndTheResult) {
  const Model m = bundled("two_link.urdf");
  ExcitationOptions o;
  o.max_evaluations = 200;
  const ExcitationResult a = identification::optimize_excitation(m, o);
  const ExcitationResult b = identification::optimize_excitation(m, o);
  o.seed = 2;
  const ExcitationResult c = identification::optimize_excitation(m, o);
  EXPECT_EQ(a.trajectory.a, b.trajectory.a);
  EXPECT_EQ(a.condition_number, b.condition_number);
  EXPECT_NE(a.start_condition_number, c.start_condition_number);
}

TEST(Excitation, BadOptionsAndTrajectoriesAreRefused) {
  const Model m = bundled("two_link.urdf");
  const auto refused = [&m](void (*change)(ExcitationOptions&), const std::string& word) {
    ExcitationOptions o;
    change(o);
    try {
      identification::optimize_excitation(m, o);
      ADD_FAILURE() << "accepted: " << word;
    } catch (const ArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  refused([](ExcitationOptions& o) { o.harmonics = 1; }, "harmonics");
  refused([](ExcitationOptions& o) { o.period = 0; }, "period");
  refused([](ExcitationOptions& o) { o.margin = 1; }, "margin");
  refused([](ExcitationOptions& o) { o.acceleration_limit = -1; }, "acceleration_limit");
  refused([](ExcitationOptions& o) { o.samples = 0; }, "samples");
  FourierTrajectory f{3, 2, 10, {0, 0, 0}, std::vector<double>(6), std::vector<double>(6)};
  EXPECT_THROW(identification::excitation_condition_number(m, f, {}), ArgumentError);
  // a motion that excites nothing: the base columns are dependent
  f = {2, 2, 10, {0, 0}, std::vector<double>(4), std::vector<double>(4)};
  EXPECT_EQ(identification::excitation_condition_number(m, f, {}), INFINITY);
}

// --- the file trajectory ---

std::string write(const std::string& name, const std::string& text) {
  return testing::cli::scratch_file(name, text);
}

// q = t^3 - t on joint a and 2 - t^2 on joint b, with their derivatives, at t = 0, 0.5, 1.5, 2
std::string cubic_file() {
  std::ostringstream s;
  s << "t,q_a,\"q_b\",extra,qd_a,qd_b,qdd_a,qdd_b\n";
  for (double t : {0.0, 0.5, 1.5, 2.0})
    s << t << "," << t * t * t - t << "," << 2 - t * t << ",7," << 3 * t * t - 1 << "," << -2 * t
      << "," << 6 * t << ",-2\n";
  return write("cubic.csv", s.str());
}

TEST(FileTrajectory, InterpolationIsExactOnCubicsAndHoldsOutside) {
  const control::FileTrajectory f(cubic_file(), {"a", "b"});
  EXPECT_EQ(f.n(), 2);
  EXPECT_EQ(f.samples(), 4);
  EXPECT_EQ(f.t_end(), 2);
  control::Reference r(2);
  for (double t : {0.0, 0.1, 0.5, 0.77, 1.2, 1.5, 1.99, 2.0}) {
    f.evaluate(t, r);
    EXPECT_NEAR(r.q[0], t * t * t - t, 1e-13) << t;
    EXPECT_NEAR(r.q[1], 2 - t * t, 1e-13) << t;
    EXPECT_NEAR(r.qd[0], 3 * t * t - 1, 1e-13) << t;
    EXPECT_NEAR(r.qd[1], -2 * t, 1e-13) << t;
    EXPECT_NEAR(r.qdd[0], 6 * t, 1e-13) << t;
    EXPECT_NEAR(r.qdd[1], -2, 1e-13) << t;
  }
  f.evaluate(3, r);
  EXPECT_NEAR(r.q[0], 6, 1e-13);
  EXPECT_EQ(r.qd.norm() + r.qdd.norm(), 0);
  f.evaluate(-1, r);
  EXPECT_EQ(r.q[1], 2);
  EXPECT_EQ(r.qd.norm(), 0);
}

void expect_file_error(const std::string& text, const std::string& message) {
  const std::string path = write("bad.csv", text);
  try {
    control::FileTrajectory f(path, {"a"});
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), path + message);
  }
}

TEST(FileTrajectory, BadFilesAreNamedByFileLineAndColumn) {
  expect_file_error("t,q_a,qd_a\n0,0,0\n1,1,1\n",
                    ":1: no column 'qdd_a' (a trajectory file needs t and q_<joint>, "
                    "qd_<joint>, qdd_<joint> for every joint)");
  expect_file_error("t,q_a,qd_a,qdd_a\n0,0,0,0\n1,x,0,0\n",
                    ":3: column 'q_a': 'x' is not a number");
  expect_file_error("t,q_a,qd_a,qdd_a\n0,0,0,0\n1,0,inf,0\n",
                    ":3: column 'qd_a': inf is not finite");
  expect_file_error("t,q_a,qd_a,qdd_a\n0,0,0,0\n0,0,0,0\n", ":3: t = 0 does not increase");
  expect_file_error("t,q_a,qd_a,qdd_a\n0,0,0,0\n1,0,0\n", ":3: 3 fields, the header has 4");
  expect_file_error("t,q_a,qd_a,qdd_a\n0,0,0,0\n", ": has 1 rows: a trajectory needs at least 2");
  expect_file_error("", ":1: empty file: no header line");
  EXPECT_THROW(control::FileTrajectory("/no/such/file.csv", {"a"}), ModelError);
}

TEST(FileTrajectory, TheFactoryMakesItFromAPathAndTheJoints) {
  control::TrajectoryOptions o;
  o.path = cubic_file();
  EXPECT_THROW(control::make_trajectory("file", o), ArgumentError);  // no joints
  o.joints = {"a", "b"};
  const auto t = control::make_trajectory("file", o);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->n(), 2);
  o.q0 = Eigen::VectorXd::Zero(2), o.amplitude = o.q0, o.frequency = o.q0;
  EXPECT_THROW(control::make_trajectory("sine", o), ArgumentError);  // a path it does not use
  const auto& names = control::trajectory_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "file"), names.end());
}

// --- eldyn excite and simulate --trajectory file: ---

using testing::cli::CliTest;

class ExciteCli : public CliTest {};
using eldyn::testing::Csv;
using eldyn::testing::read_csv;

// max over the interior rows of |(x_k+1 - x_k-1) / 2h - dx_k|, and max |dx|
std::pair<double, double> derivative_error(const Csv& c, size_t x, size_t dx) {
  double err = 0, scale = 0;
  for (size_t k = 1; k + 1 < c.rows.size(); ++k) {
    const double h2 = c.rows[k + 1][0] - c.rows[k - 1][0];
    err = std::max(err, std::abs((c.rows[k + 1][x] - c.rows[k - 1][x]) / h2 - c.rows[k][dx]));
    scale = std::max(scale, std::abs(c.rows[k][dx]));
  }
  return {err, scale};
}

TEST_F(ExciteCli, WritesATrajectoryWhoseRatesAreTheDerivativesOfItsPositions) {
  const std::string out = testing::cli::scratch_path("excite.csv");
  const auto r = testing::cli::run(
      {"excite", testing::cli::model("two_link.urdf"), "--out", out, "--rate", "500", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(2 * j["condition_number"].get<double>(), j["start_condition_number"].get<double>());
  EXPECT_EQ(j["rows"], 5001);
  for (const auto& [name, joint] : j["joints"].items()) {
    EXPECT_GT(joint["q_min"].get<double>(), joint["lower"].get<double>()) << name;
    EXPECT_LT(joint["q_max"].get<double>(), joint["upper"].get<double>()) << name;
    EXPECT_LT(joint["qd_max"].get<double>(), joint["velocity_limit"].get<double>()) << name;
    EXPECT_LT(joint["qdd_max"].get<double>(), joint["acceleration_limit"].get<double>()) << name;
  }
  const Csv c = read_csv(out);
  ASSERT_EQ(c.rows.size(), 5001u);
  EXPECT_EQ(c.header, (std::vector<std::string>{"t", "q_joint1", "q_joint2", "qd_joint1",
                                                "qd_joint2", "qdd_joint1", "qdd_joint2"}));
  EXPECT_EQ(c.rows.back()[0], 10);
  // central differences at h = 2 ms: error h^2/6 max|x'''| (~1e-4 of the scale here)
  for (const std::string joint : {"joint1", "joint2"}) {
    const auto [eq, sq] = derivative_error(c, c.column("q_" + joint), c.column("qd_" + joint));
    EXPECT_LT(eq, 1e-4 * sq) << joint;
    const auto [ev, sv] = derivative_error(c, c.column("qd_" + joint), c.column("qdd_" + joint));
    EXPECT_LT(ev, 1e-3 * sv) << joint;
    EXPECT_GT(sq, 0.1);
  }
}

TEST_F(ExciteCli, SimulateFollowsTheFile) {
  const std::string out = testing::cli::scratch_path("excite_panda.csv");
  auto r = testing::cli::run({"excite", testing::cli::model("panda.urdf"), "--out", out, "--period",
                              "5", "--harmonics", "3", "--max-evaluations", "100"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("condition number"), std::string::npos);
  r = testing::cli::run({"simulate", testing::cli::model("panda.urdf"), "--controller",
                         "computed-torque", "--trajectory", "file:" + out, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trajectory"], "file:" + out);
  EXPECT_EQ(j["t_end"], 5);  // the file's duration
  // it starts on the file's q_d(0) at rest and follows it: only the interpolation's error
  EXPECT_LT(j["max_tracking_error"].get<double>(), 1e-6);
  // a file for another arm, a missing file, no path
  r = testing::cli::run({"simulate", testing::cli::model("two_link.urdf"), "--controller",
                         "computed-torque", "--trajectory", "file:" + out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: " + out +
                       ":1: no column 'q_joint1' (a trajectory file needs t and q_<joint>, "
                       "qd_<joint>, qdd_<joint> for every joint)\n");
  r = testing::cli::run({"simulate", testing::cli::model("panda.urdf"), "--trajectory", "file"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("file needs a path: file:TRAJ.csv"), std::string::npos) << r.err;
}

TEST_F(ExciteCli, BadOptionsAreNamed) {
  const std::string out = testing::cli::scratch_path("never.csv");
  const auto m = testing::cli::model("two_link.urdf");
  auto r = testing::cli::run({"excite", m, "--out", out, "--harmonics", "1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: --harmonics: must be a whole number from 2 to 50, got '1'\n");
  r = testing::cli::run({"excite", m, "--out", out, "--period", "-1"});
  EXPECT_EQ(r.err, "error: --period = -1: must be a finite number > 0\n");
  r = testing::cli::run({"excite", m, "--out", out, "--friction", "dry"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("dry"), std::string::npos) << r.err;
  r = testing::cli::run({"excite", m, "--out", "/no/such/dir/x.csv"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out /no/such/dir/x.csv: cannot write"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace eldyn
