// The alternative factorization of the Coriolis matrix (eldyn/lagrange/factorization.hpp):
//
//   C'_kj = sum_i dm_kj/dq_i qd_i - 1/2 sum_i dm_ij/dq_k qd_i      (C' = Mdot - A)
//
// gives the Christoffel C qd and qd^T (Mdot - 2C') qd = 0, but Mdot - 2C' is not
// skew-symmetric. Checked on the bundled models and random robots, against finite differences
// of M, against the closed form of the two-link arm, and through `eldyn check` / `eldyn eval`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <eldyn/eldyn.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "expect.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using eldyn::ArgumentError;
using eldyn::Data;
using eldyn::Model;
using eldyn::identities::five_point;
using eldyn::identities::Path;
using eldyn::identities::Property;
using eldyn::lagrange::Factorization;
using eldyn::testing::agree;
using eldyn::testing::State;
using eldyn::testing::TestRobot;
namespace identities = eldyn::identities;
namespace lagrange = eldyn::lagrange;

// the tolerance of identities that hold exactly up to rounding
constexpr double kExact = eldyn::testing::kExact;
// N' + N'^T must be at least this far from 0 (relative): the skew symmetry genuinely fails
constexpr double kNotSkew = 1e-3;
// C' against its finite-difference construction from M
constexpr double kFdTolerance = 1e-7;
constexpr double kFd = 1e-3;

// C'(q, qd)
MatrixXd alternative_c(const Model& model, Data& data, const State& x) {
  lagrange::alternative_coriolis_matrix(model, data, x.q, x.qd);
  return data.C;
}

// the Christoffel C(q, qd) and Mdot of the textbook path
MatrixXd christoffel_c(const Model& model, Data& data, const State& x) {
  lagrange::coriolis_matrix(model, data, x.q, x.qd);
  return data.C;
}

// Success when value <= tolerance; the failure names where, what and both numbers.
::testing::AssertionResult at_most(const std::string& where, const std::string& what, double value,
                                   double tolerance) {
  if (value <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << where << ": " << what << ": " << value << " > tolerance " << tolerance;
}

// C' qd = C qd, qd^T N' qd = 0 to rounding, and the Christoffel N skew-symmetric, at x
void expect_same_torques(TestRobot& robot, const State& x, const std::string& at) {
  const Model& m = robot.model;
  Data data(m);
  const MatrixXd Cp = alternative_c(m, data, x);
  const MatrixXd C = christoffel_c(m, data, x);
  lagrange::mass_matrix_dot(m, data, x.q, x.qd);
  const MatrixXd Mdot = data.Mdot;
  // C' qd = C qd, relative to the size of C qd (|Mdot| |qd|^2, which stays > 0 when C qd = 0;
  // |M| |qd|^2 when M is constant and both vanish, as on a one-joint robot)
  const double size = (Mdot.norm() + C.norm()) * x.qd.norm() + data.M.norm() * x.qd.squaredNorm();
  EXPECT_TRUE(agree(at, "C' qd", Cp * x.qd, C * x.qd, size, kExact));
  // qd^T N' qd = 0 relative to |qd|^2 (|Mdot| + |C'|)
  const MatrixXd Np = Mdot - 2 * Cp;
  const double qd2 = x.qd.squaredNorm();
  if (qd2 > 0) {
    EXPECT_TRUE(at_most(at, "|qd^T N' qd| / (|qd|^2 (|Mdot| + |C'|))",
                        std::abs(x.qd.dot(Np * x.qd)) / (qd2 * (Mdot.norm() + Cp.norm() + 1e-300)),
                        kExact));
  }
  // the Christoffel N stays skew-symmetric
  const MatrixXd N = Mdot - 2 * C;
  EXPECT_TRUE(agree(at, "N + N^T (Christoffel)", N + N.transpose(), MatrixXd::Zero(m.n(), m.n()),
                    Mdot.norm() + C.norm() + 1e-300, kExact));
  // the library's measures say the same
  for (auto [name, value] : {
           std::pair{"factorization_product_error",
                     identities::factorization_product_error(m, data, x, Path::lagrange,
                                                             Factorization::alternative)},
           std::pair{"velocity_quadratic_form_error",
                     identities::velocity_quadratic_form_error(m, data, x, Path::lagrange,
                                                               Factorization::alternative)},
           std::pair{"skew_symmetry_error (Christoffel)",
                     identities::skew_symmetry_error(m, data, x, Path::lagrange,
                                                     Factorization::christoffel)},
       })
    EXPECT_TRUE(at_most(at, name, value, kExact));
}

TEST(Factorization, AlternativeGivesTheChristoffelTorquesOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1300);
  ASSERT_GE(robots.size(), 6u);
  eldyn::testing::for_each_state(robots, 50, expect_same_torques);
}

TEST(Factorization, AlternativeGivesTheChristoffelTorquesOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(13000, 60);
  eldyn::testing::for_each_state(robots, 5, expect_same_torques);
}

// N' + N'^T is far from zero at x: the skew symmetry genuinely fails
void expect_not_skew(TestRobot& robot, const State& x, const std::string& at) {
  Data data(robot.model);
  const double e = identities::skew_symmetry_error(robot.model, data, x, Path::lagrange,
                                                   Factorization::alternative);
  EXPECT_GT(e, kNotSkew) << at << ": max|N' + N'^T| / S";
  // and so is Mdot - C' - C'^T = (N' + N'^T) / 2
  const MatrixXd Cp = alternative_c(robot.model, data, x);
  lagrange::mass_matrix_dot(robot.model, data, x.q, x.qd);
  EXPECT_GT((data.Mdot - Cp - Cp.transpose()).norm(), kNotSkew * data.Mdot.norm()) << at;
}

TEST(Factorization, AlternativeIsNotSkewSymmetricOnTheBundledModels) {
  std::vector<TestRobot> robots;
  for (TestRobot& r : eldyn::testing::bundled_robots(1400))
    if (r.model.n() >= 2) robots.push_back(std::move(r));
  ASSERT_GE(robots.size(), 6u);
  eldyn::testing::for_each_state(robots, 50, expect_not_skew);
}

TEST(Factorization, AlternativeIsNotSkewSymmetricOnRandomRevoluteChains) {
  // chains of revolute joints with random axes: M depends on q, so dM and A do not vanish
  eldyn::testing::RandomRobotOptions opt;
  opt.min_joints = 2;
  opt.branch_probability = 0;
  opt.prismatic_probability = 0;
  auto robots = eldyn::testing::random_robots(14000, 40, opt);
  eldyn::testing::for_each_state(robots, 5, expect_not_skew);
}

// C' from finite differences of M alone (crba): Mdot along qd, and A_kj = 1/2 (dM/dq_k qd)_j
MatrixXd alternative_c_by_finite_differences(const Model& model, Data& data, const State& x) {
  const auto M = [&](const VectorXd& q) -> MatrixXd {
    eldyn::crba(model, data, q);
    return data.M;
  };
  MatrixXd C = five_point([&](double t) { return M(x.q + t * x.qd); }, kFd);
  for (int k = 0; k < model.n(); ++k) {
    const VectorXd e = VectorXd::Unit(model.n(), k);
    const MatrixXd dM_k = five_point([&](double t) { return M(x.q + t * e); }, kFd);
    C.row(k) -= 0.5 * (dM_k * x.qd).transpose();
  }
  return C;
}

void expect_matches_finite_differences(TestRobot& robot, const State& x, const std::string& at) {
  Data data(robot.model);
  const MatrixXd fd = alternative_c_by_finite_differences(robot.model, data, x);
  const MatrixXd Cp = alternative_c(robot.model, data, x);
  EXPECT_TRUE(agree(at, "C' vs finite differences of M", Cp, fd,
                    data.M.norm() * std::max(x.qd.norm(), 1e-3), kFdTolerance));
}

TEST(Factorization, AlternativeMatchesFiniteDifferencesOfTheMassMatrix) {
  auto bundled = eldyn::testing::bundled_robots(1500);
  eldyn::testing::for_each_state(bundled, 10, expect_matches_finite_differences);
  auto random = eldyn::testing::random_robots(15000, 30);
  eldyn::testing::for_each_state(random, 3, expect_matches_finite_differences);
}

// the two-link arm (two_link_closed_form.md): h = -m2 l1 lc2 sin q2 = -0.6 sin q2, only
// dM/dq2 non-zero (dM11/dq2 = 2h, dM12/dq2 = h), so
//   Mdot = [[2h qd2, h qd2], [h qd2, 0]],  A = 1/2 [[0, 0], [2h qd1 + h qd2, h qd1]],
//   C' = Mdot - A = [[2h qd2, h qd2], [h (qd2/2 - qd1), -h qd1/2]],
//   Mdot - 2C' = [[-2h qd2, -h qd2], [2h qd1, h qd1]]
TEST(Factorization, AlternativeMatchesTheTwoLinkClosedForm) {
  const Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  ASSERT_EQ(model.n(), 2);
  Data data(model);
  std::vector<State> states{
      {VectorXd::Zero(2), VectorXd::Zero(2), VectorXd::Zero(2)},            // S1
      {(VectorXd(2) << 0.7853981633974483, 1.0471975511965976).finished(),  // S2
       (VectorXd(2) << 1, -0.5).finished(), VectorXd::Zero(2)},
      {(VectorXd(2) << -0.7, 2.1).finished(), (VectorXd(2) << -1.5, 2.5).finished(),  // S3
       VectorXd::Zero(2)},
  };
  std::mt19937_64 rng(16);
  for (int k = 0; k < 20; ++k) states.push_back(eldyn::testing::random_state(model, rng));
  for (size_t k = 0; k < states.size(); ++k) {
    const State& x = states[k];
    const std::string at = "two_link.urdf, state " + std::to_string(k);
    const double h = -0.6 * std::sin(x.q[1]), qd1 = x.qd[0], qd2 = x.qd[1];
    MatrixXd expected(2, 2), N(2, 2);
    expected << 2 * h * qd2, h * qd2, h * (qd2 / 2 - qd1), -h * qd1 / 2;
    N << -2 * h * qd2, -h * qd2, 2 * h * qd1, h * qd1;
    const MatrixXd Cp = alternative_c(model, data, x);
    const double size = 0.6 * (1 + x.qd.norm());  // |dM/dq2| (1 + |qd|)
    EXPECT_TRUE(agree(at, "C'", Cp, expected, size, kExact));
    lagrange::mass_matrix_dot(model, data, x.q, x.qd);
    EXPECT_TRUE(agree(at, "Mdot - 2C'", data.Mdot - 2 * Cp, N, size, kExact));
    // C' qd = [h (2 qd1 qd2 + qd2^2), -h qd1^2], the Christoffel C qd
    const VectorXd Cqd =
        (VectorXd(2) << h * (2 * qd1 * qd2 + qd2 * qd2), -h * qd1 * qd1).finished();
    EXPECT_TRUE(agree(at, "C' qd", Cp * x.qd, Cqd, size * (1 + x.qd.norm()), kExact));
  }
  // S2: C' = [[2h qd2, h qd2], [h (qd2/2 - qd1), -h qd1/2]] with h = -0.6 sin(pi/3)
  const MatrixXd Cp = alternative_c(model, data, states[1]);
  const double h = -0.6 * std::sin(1.0471975511965976);
  EXPECT_NEAR(Cp(0, 0), -h, 1e-15);
  EXPECT_NEAR(Cp(0, 1), -h / 2, 1e-15);
  EXPECT_NEAR(Cp(1, 0), -1.25 * h, 1e-15);
  EXPECT_NEAR(Cp(1, 1), -h / 2, 1e-15);
}

TEST(Factorization, CoriolisMatrixDispatchesOnTheFactorization) {
  std::mt19937_64 rng(17);
  const Model model = eldyn::testing::random_robot(rng);
  const State x = eldyn::testing::random_state(model, rng);
  Data data(model);
  const MatrixXd C = christoffel_c(model, data, x);
  const MatrixXd Cp = alternative_c(model, data, x);
  lagrange::coriolis_matrix(model, data, x.q, x.qd, Factorization::christoffel);
  EXPECT_EQ(data.C, C);
  lagrange::coriolis_matrix(model, data, x.q, x.qd, Factorization::alternative);
  EXPECT_EQ(data.C, Cp);
  // C'(q, 0) = 0
  lagrange::alternative_coriolis_matrix(model, data, x.q, VectorXd::Zero(model.n()));
  EXPECT_EQ(data.C, MatrixXd::Zero(model.n(), model.n()));
}

TEST(Factorization, NamesAndBadArguments) {
  EXPECT_STREQ(lagrange::to_string(Factorization::christoffel), "christoffel");
  EXPECT_STREQ(lagrange::to_string(Factorization::alternative), "alternative");
  for (Factorization f : {Factorization::christoffel, Factorization::alternative})
    EXPECT_EQ(lagrange::parse_factorization(lagrange::to_string(f)), f);
  try {
    (void)lagrange::parse_factorization("bogus");
    ADD_FAILURE() << "parse_factorization(\"bogus\") did not throw";
  } catch (const ArgumentError& e) {
    const std::string msg = e.what();
    for (const char* w : {"bogus", "christoffel", "alternative"})
      EXPECT_NE(msg.find(w), std::string::npos) << msg;
  }
  const Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  const Model other = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/ur5.urdf");
  Data data(model), foreign(other);
  const VectorXd q = VectorXd::Zero(2), qd3 = VectorXd::Zero(3);
  VectorXd qd_nan = VectorXd::Zero(2);
  qd_nan[1] = std::nan("");
  EXPECT_THROW(lagrange::alternative_coriolis_matrix(model, data, q, qd3), ArgumentError);
  EXPECT_THROW(lagrange::alternative_coriolis_matrix(model, data, q, qd_nan), ArgumentError);
  EXPECT_THROW(lagrange::alternative_coriolis_matrix(model, data, qd3, q), ArgumentError);
  EXPECT_THROW(lagrange::alternative_coriolis_matrix(model, foreign, q, q), ArgumentError);
  EXPECT_THROW(lagrange::coriolis_matrix(model, data, q, q, static_cast<Factorization>(7)),
               ArgumentError);
  // C' is on the textbook path only
  const State x{q, q, q};
  EXPECT_THROW(
      identities::skew_symmetry_error(model, data, x, Path::recursive, Factorization::alternative),
      ArgumentError);
}

// every property of the alternative list holds at x, except the one expected to fail, which
// fails (n >= 2, qd != 0)
void expect_alternative_properties(TestRobot& robot, const State& x, const std::string& at) {
  Data data(robot.model);
  const auto& props = identities::properties(Factorization::alternative);
  const std::vector<identities::Measurement> m =
      identities::measure(props, robot.model, data, x, Path::lagrange);
  for (size_t i = 0; i < props.size(); ++i) {
    const Property& p = props[i];
    if (p.name == "M symmetric") continue;  // by construction (test_identities.cpp)
    if (p.expected_to_fail)
      EXPECT_FALSE(identities::passes(p, m[i])) << at << ": " << p.name << ": " << m[i].error;
    else
      EXPECT_TRUE(identities::passes(p, m[i]))
          << at << ": " << p.name << ": " << m[i].error << " vs " << m[i].tolerance << " ("
          << p.measure << ")";
  }
}

TEST(Factorization, PropertiesOfTheAlternativeFactorizationHoldButTheSkewSymmetry) {
  std::vector<TestRobot> robots;
  for (TestRobot& r : eldyn::testing::bundled_robots(1800))
    if (r.model.n() >= 2) robots.push_back(std::move(r));
  eldyn::testing::for_each_state(robots, 10, expect_alternative_properties);
  // exactly one property of the alternative list is expected to fail, none of the Christoffel's
  int expected = 0;
  for (const Property& p : identities::properties(Factorization::alternative))
    expected += p.expected_to_fail;
  EXPECT_EQ(expected, 1);
  for (const Property& p : identities::properties(Factorization::christoffel))
    EXPECT_FALSE(p.expected_to_fail) << p.name;
  EXPECT_EQ(&identities::properties(Factorization::christoffel), &identities::properties());
}

// --- the command line ---

using namespace eldyn::testing::cli;

// number of occurrences of `word` in s
int occurrences(const std::string& s, const std::string& word) {
  int n = 0;
  for (size_t p = s.find(word); p != std::string::npos; p = s.find(word, p + 1)) ++n;
  return n;
}

using FactorizationCli = CliTest;

TEST_F(FactorizationCli, CheckAlternativeShowsTheSkewSymmetryFailingAsExpectedAndExitsZero) {
  for (const char* m : {"panda.urdf", "two_link.urdf", "puma560.yaml"}) {
    const Outcome r = run({"check", model(m), "--factorization", "alternative", "--samples", "5"});
    EXPECT_EQ(r.code, 0) << m << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("method lagrange, factorization alternative"), std::string::npos) << r.out;
    // the skew-symmetry line fails, as expected, and every other property passes
    EXPECT_EQ(occurrences(r.out, "FAIL"), 1) << r.out;
    EXPECT_EQ(occurrences(r.out, "FAIL (expected)"), 1) << r.out;
    EXPECT_EQ(occurrences(r.out, "PASS"), 15) << r.out;  // 8 identities, 7 path comparisons
    EXPECT_NE(r.out.find("N' = Mdot - 2C' is not skew-symmetric (expected for the alternative "
                         "factorization): max|N' + N'^T| / S = "),
              std::string::npos)
        << r.out;
    for (const char* s : {"C' qd = C qd", "qd^T N' qd = 0", "all 15 checks passed"})
      EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
  // with --method lagrange given, the same
  const Outcome l = run({"check", model("ur5.urdf"), "--factorization", "alternative", "--method",
                         "lagrange", "--samples", "3"});
  EXPECT_EQ(l.code, 0) << l.out << l.err;
  EXPECT_EQ(occurrences(l.out, "FAIL (expected)"), 1) << l.out;
}

TEST_F(FactorizationCli, CheckChristoffelIsTheDefaultAndPasses) {
  const Outcome r =
      run({"check", model("two_link.urdf"), "--factorization", "christoffel", "--samples", "5"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("method recursive, factorization christoffel"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("all 19 checks passed\n"), std::string::npos) << r.out;
}

TEST_F(FactorizationCli, EvalAlternativePrintsCPrimeAndTheSameTau) {
  const std::vector<std::string> s2{
      "--q", "0.7853981633974483,1.0471975511965976", "--qd", "1,-0.5", "--qdd", "0.5,2"};
  std::vector<std::string> args{"eval", model("two_link.urdf"), "--json", "--factorization",
                                "alternative"};
  args.insert(args.end(), s2.begin(), s2.end());
  const Outcome r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["factorization"], "alternative");
  // C' = [[2h qd2, h qd2], [h (qd2/2 - qd1), -h qd1/2]], h = -0.6 sin q2, qd = (1, -0.5)
  const double h = -0.6 * std::sin(1.0471975511965976);
  EXPECT_NEAR(j["C"][0][0].get<double>(), -h, 1e-12);
  EXPECT_NEAR(j["C"][0][1].get<double>(), -h / 2, 1e-12);
  EXPECT_NEAR(j["C"][1][0].get<double>(), -1.25 * h, 1e-12);
  EXPECT_NEAR(j["C"][1][1].get<double>(), -h / 2, 1e-12);
  // tau = M qdd + C' qd + g: the closed-form values (two_link_closed_form.md, S2)
  EXPECT_NEAR(j["tau"][0].get<double>(), 19.0580963408, 1e-9);
  EXPECT_NEAR(j["tau"][1].get<double>(), -0.0037936572, 1e-9);
  // the text output names the factorization
  args.erase(args.begin() + 2);  // --json
  const Outcome t = run(args);
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("method lagrange, factorization alternative"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("C(q, qd), alternative factorization"), std::string::npos) << t.out;
  // the default says christoffel
  const Outcome d = run({"eval", model("two_link.urdf"), "--json"});
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_EQ(nlohmann::json::parse(d.out)["factorization"], "christoffel");
}

TEST_F(FactorizationCli, BadFactorizationGivesOneLineAndExitCode2) {
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> words;
  };
  const std::string two = model("two_link.urdf");
  const std::vector<Case> cases{
      {{"check", two, "--factorization", "bogus"},
       {"--factorization", "bogus", "christoffel", "alternative"}},
      {{"eval", two, "--factorization", "bogus"},
       {"--factorization", "bogus", "christoffel", "alternative"}},
      {{"eval", two, "--factorization", "alternative", "--method", "recursive"},
       {"--factorization alternative", "--method recursive", "lagrange"}},
      {{"check", two, "--method", "recursive", "--factorization", "alternative"},
       {"--factorization alternative", "--method recursive", "lagrange"}},
  };
  for (const Case& c : cases) {
    std::string cmd;
    for (const std::string& a : c.args) cmd += a + " ";
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_EQ(occurrences(r.err, "\n"), 1) << cmd << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << cmd << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << "\n" << r.out;
    for (const std::string& w : c.words)
      EXPECT_NE(r.err.find(w), std::string::npos) << cmd << ": " << w << "\n" << r.err;
  }
}

}  // namespace
