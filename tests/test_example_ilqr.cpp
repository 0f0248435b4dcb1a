// The iLQR example (examples/ilqr/ilqr.cpp, docs/derivatives.md) run as a user runs it, on a
// short horizon: it converges with the analytical derivatives and with central differences of
// ABA to the same cost, its cost never rises, it reaches the goal at rest, and the trajectory it
// prints is the Euler rollout of eldyn::aba under the torques it prints, from the cost of
// gravity compensation. No timing is checked.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

namespace cli = eldyn::testing::cli;
using nlohmann::json;

// runs the example as cli::run runs the tool: stdout and stderr captured, stdin empty
cli::Outcome run_ilqr(const std::vector<std::string>& args) {
  const cli::fs::path out = cli::scratch() / "ilqr_stdout", err = cli::scratch() / "ilqr_stderr";
  std::string cmd = cli::quote(ELDYN_ILQR);
  for (const std::string& a : args) cmd.append(" ").append(cli::quote(a));
  cmd.append(" >").append(cli::quote(out.string())).append(" 2>").append(cli::quote(err.string()));
  cmd.append(" </dev/null");
  const int status = std::system(cmd.c_str());
  cli::Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = cli::slurp(out);
  r.err = cli::slurp(err);
  return r;
}

// 0.5 s in 50 steps of 10 ms: converges in 6 iterations to a goal error of 3.5e-5 rad
const std::vector<std::string> kArgs = {"--horizon",    "0.5", "--steps", "50",
                                        "--iterations", "30",  "--json"};
constexpr double kGoalPosition = 1e-4, kGoalVelocity = 3e-4;  // rad, rad/s

class ExampleIlqr : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::string(ELDYN_ILQR).empty()) return;
    std::vector<std::string> args = {cli::model("panda.urdf")};
    args.insert(args.end(), kArgs.begin(), kArgs.end());
    const cli::Outcome r = run_ilqr(args);
    ASSERT_EQ(r.code, 0) << r.err;
    report_ = json::parse(r.out);
  }
  void SetUp() override {
    if (std::string(ELDYN_ILQR).empty()) GTEST_SKIP() << "eldyn_ilqr is not built";
    ASSERT_TRUE(report_.is_object()) << "the example's JSON report";
    ASSERT_EQ(report_["runs"].size(), 2u);
  }
  static json report_;
};
json ExampleIlqr::report_;

Eigen::VectorXd vec(const json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TEST_F(ExampleIlqr, ConvergesWithEitherDerivativesAndTheCostNeverRises) {
  for (const json& run : report_["runs"]) {
    SCOPED_TRACE(run["derivatives"].get<std::string>());
    EXPECT_TRUE(run["converged"].get<bool>());
    const std::vector<double> cost = run["cost"], alpha = run["alpha"];
    ASSERT_EQ(cost.size(), alpha.size() + 1);
    EXPECT_EQ(run["iterations"].get<size_t>(), alpha.size());
    EXPECT_LT(alpha.size(), 30u);
    // an accepted step (alpha > 0) lowers the cost, a rejected one keeps it
    for (size_t i = 0; i < alpha.size(); ++i)
      if (alpha[i] > 0)
        EXPECT_LT(cost[i + 1], cost[i]) << "iteration " << i + 1;
      else
        EXPECT_EQ(cost[i + 1], cost[i]) << "iteration " << i + 1;
    EXPECT_LT(cost.back(), 1e-4 * cost.front());
    EXPECT_EQ(run["final_cost"].get<double>(), cost.back());
  }
}

TEST_F(ExampleIlqr, AnalyticalAndDifferencesReachTheSameOptimum) {
  const json &a = report_["runs"][0], &d = report_["runs"][1];
  EXPECT_EQ(a["derivatives"], "analytical");
  EXPECT_EQ(d["derivatives"], "differences");
  const double ca = a["final_cost"], cd = d["final_cost"];
  EXPECT_NEAR(cd, ca, 1e-8 * ca);
  for (size_t i = 0; i < a["tau"].size(); ++i)
    EXPECT_LT((vec(a["tau"][i]) - vec(d["tau"][i])).cwiseAbs().maxCoeff(), 1e-5) << "step " << i;
}

TEST_F(ExampleIlqr, ReachesTheGoalAtRest) {
  const Eigen::VectorXd goal = vec(report_["goal"]);
  for (const json& run : report_["runs"]) {
    const Eigen::VectorXd qN = vec(run["q"].back()), qdN = vec(run["qd"].back());
    const double position = (qN - goal).cwiseAbs().maxCoeff(), velocity = qdN.cwiseAbs().maxCoeff();
    EXPECT_LT(position, kGoalPosition);
    EXPECT_LT(velocity, kGoalVelocity);
    EXPECT_DOUBLE_EQ(run["goal_error_position"].get<double>(), position);
    EXPECT_DOUBLE_EQ(run["goal_error_velocity"].get<double>(), velocity);
  }
}

// the printed trajectory: q_0 the start at rest, then qd+ = qd + dt aba(q, qd, tau), q+ = q + dt
// qd+
TEST_F(ExampleIlqr, TrajectoryIsTheEulerRolloutOfAba) {
  const eldyn::Model model = eldyn::load_model(cli::model("panda.urdf"));
  eldyn::Data data(model);
  const double dt = report_["dt"];
  EXPECT_DOUBLE_EQ(dt, 0.01);
  for (const json& run : report_["runs"]) {
    ASSERT_EQ(run["tau"].size(), 50u);
    ASSERT_EQ(run["q"].size(), 51u);
    EXPECT_EQ(vec(run["q"][0]), vec(report_["start"]));
    EXPECT_EQ(vec(run["qd"][0]), Eigen::VectorXd::Zero(7));
    for (size_t i = 0; i < 50; ++i) {
      const Eigen::VectorXd q = vec(run["q"][i]), qd = vec(run["qd"][i]);
      eldyn::aba(model, data, q, qd, vec(run["tau"][i]));
      const Eigen::VectorXd qd1 = qd + dt * data.qdd, q1 = q + dt * qd1;
      EXPECT_LT((vec(run["qd"][i + 1]) - qd1).cwiseAbs().maxCoeff(), 1e-12) << "step " << i;
      EXPECT_LT((vec(run["q"][i + 1]) - q1).cwiseAbs().maxCoeff(), 1e-12) << "step " << i;
    }
  }
}

// cost[0]: gravity compensation holds the arm at the start, 1/2 (r N |g(q0)|^2 + Qf |q0 - qg|^2)
TEST_F(ExampleIlqr, StartsFromTheCostOfGravityCompensation) {
  const eldyn::Model model = eldyn::load_model(cli::model("panda.urdf"));
  eldyn::Data data(model);
  const Eigen::VectorXd q0 = vec(report_["start"]), goal = vec(report_["goal"]);
  eldyn::recursive::gravity(model, data, q0);
  const json& w = report_["weights"];
  const double expected = 0.5 * (w["r"].get<double>() * 50 * data.g.squaredNorm() +
                                 w["qf_position"].get<double>() * (q0 - goal).squaredNorm());
  for (const json& run : report_["runs"])
    EXPECT_NEAR(run["cost"][0].get<double>(), expected, 1e-12 * expected);
}

TEST_F(ExampleIlqr, RefusesAGoalOfTheWrongSize) {
  const cli::Outcome r =
      run_ilqr({cli::model("panda.urdf"), "--goal", "0.1,0.2", "--steps", "5", "--json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--start and --goal need 7 values each"), std::string::npos) << r.err;
}

}  // namespace
