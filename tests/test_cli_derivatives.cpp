// `eldyn derivatives`, run as a process: the JSON keys of each mode, the matrices equal to the
// library's at the state given, row-major; the loader options reach the model (--no-friction);
// one-line refusals for a missing or doubled mode and a vector of the wrong length.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "expect.hpp"
#include "json_matrices.hpp"

namespace {

using namespace eldyn::testing::cli;
const auto matrix = eldyn::testing::json_matrix;

class DerivativesCli : public CliTest {};

TEST_F(DerivativesCli, PrintsTheLibrarysDerivativesInBothModes) {
  const std::string file = model("panda.urdf");
  const eldyn::Model panda = eldyn::load_model(file);
  const std::string q = "0.1,-0.4,0.2,-1.8,0.3,1.2,0.5", qd = "0.5,-0.2,0.3,0.1,-0.6,0.4,0.2";
  const Eigen::VectorXd qv{{0.1, -0.4, 0.2, -1.8, 0.3, 1.2, 0.5}};
  const Eigen::VectorXd qdv{{0.5, -0.2, 0.3, 0.1, -0.6, 0.4, 0.2}};
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(7, -1, 2);
  std::ostringstream text;
  text.precision(17);
  for (int i = 0; i < 7; ++i) text << (i ? "," : "") << u[i];
  const std::string uv = text.str();
  eldyn::Data data(panda);
  // inverse dynamics: dtau_dq, dtau_dqd, M
  Outcome r = run({"derivatives", file, "--q", q, "--qd", qd, "--qdd", uv, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  eldyn::recursive::inverse_dynamics_derivatives(panda, data, qv, qdv, u);
  EXPECT_TRUE(eldyn::testing::agree("cli", "dtau_dq", matrix(j["dtau_dq"]), data.dtau_dq,
                                    data.dtau_dq.norm(), 1e-12));
  EXPECT_TRUE(eldyn::testing::agree("cli", "dtau_dqd", matrix(j["dtau_dqd"]), data.dtau_dqd,
                                    data.dtau_dqd.norm(), 1e-12));
  EXPECT_TRUE(eldyn::testing::agree("cli", "M", matrix(j["M"]), data.M, data.M.norm(), 1e-12));
  EXPECT_FALSE(j.contains("Minv"));
  // forward dynamics: dqdd_dq, dqdd_dqd, Minv
  r = run({"derivatives", file, "--q", q, "--qd", qd, "--tau", uv, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  eldyn::recursive::forward_dynamics_derivatives(panda, data, qv, qdv, u);
  EXPECT_TRUE(eldyn::testing::agree("cli", "dqdd_dq", matrix(j["dqdd_dq"]), data.dqdd_dq,
                                    data.dqdd_dq.norm(), 1e-12));
  EXPECT_TRUE(eldyn::testing::agree("cli", "dqdd_dqd", matrix(j["dqdd_dqd"]), data.dqdd_dqd,
                                    data.dqdd_dqd.norm(), 1e-12));
  EXPECT_TRUE(
      eldyn::testing::agree("cli", "Minv", matrix(j["Minv"]), data.Minv, data.Minv.norm(), 1e-12));
  EXPECT_FALSE(j.contains("dtau_dq"));
}

TEST_F(DerivativesCli, NoFrictionDropsTheViscousDiagonal) {
  // the bundled Panda's joints have viscous friction 0.003 (its file): dtau/dqd loses it
  const std::string file = model("panda.urdf");
  const std::vector<std::string> base{
      "derivatives",   file,    "--qd", "0.1,0.2,0.3,0.4,0.5,0.6,0.7", "--qdd",
      "0,0,0,0,0,0,0", "--json"};
  Outcome with = run(base);
  std::vector<std::string> args = base;
  args.push_back("--no-friction");
  Outcome without = run(args);
  ASSERT_EQ(with.code, 0) << with.err;
  ASSERT_EQ(without.code, 0) << without.err;
  const Eigen::MatrixXd a = matrix(nlohmann::json::parse(with.out)["dtau_dqd"]);
  const Eigen::MatrixXd b = matrix(nlohmann::json::parse(without.out)["dtau_dqd"]);
  const eldyn::Model panda = eldyn::load_model(file);
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(a(i, i) - b(i, i), panda.body(i).friction.viscous, 1e-12) << i;
}

TEST_F(DerivativesCli, RefusesAMissingOrDoubledModeInOneLine) {
  const std::string file = model("two_link.urdf");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"derivatives", file},
        std::vector<std::string>{"derivatives", file, "--qdd", "1,2", "--tau", "1,2"},
        std::vector<std::string>{"derivatives", file, "--tau", "1,2,3"}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

}  // namespace
