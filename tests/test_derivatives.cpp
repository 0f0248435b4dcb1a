// The derivatives of the dynamics, recursive path (recursive/derivatives.hpp): dtau/dq and
// dtau/dqd against fourth-order central differences of inverse dynamics, dqdd/dq and dqdd/dqd
// against those of forward dynamics (1e-7 relative), on random trees (prismatic joints,
// branches, rotors, friction, external wrenches), the bundled models and a model with mimic
// joints; dtau/dqd = 2 C + b against the Christoffel C (1e-12); M, tau, Minv and qdd against
// their own algorithms; the regularised friction's derivative against its differences.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "differences.hpp"
#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::kExactSolve;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

constexpr double kDifference = 1e-7;  // fourth-order differences: ~1e-11 here, 1e-7 asked

using eldyn::testing::differences;
using eldyn::testing::random_wrenches;

void expect_inverse_dynamics_derivatives(const eldyn::Model& model, const State& x,
                                         const std::vector<eldyn::ExternalWrench>& wrenches,
                                         const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::recursive::inverse_dynamics_derivatives(model, data, x.q, x.qd, x.qdd, wrenches);
  // tau and M against RNEA and CRBA
  eldyn::recursive::inverse_dynamics(model, ref, x.q, x.qd, x.qdd, wrenches);
  eldyn::crba(model, ref, x.q);
  EXPECT_TRUE(agree(at, "tau", data.tau, ref.tau, ref.tau.norm() + 1e-3, kExact));
  EXPECT_TRUE(agree(at, "M", data.M, ref.M, ref.M.norm(), kExact));
  // dtau/dq and dtau/dqd against the differences of RNEA
  auto tau_of_q = [&](const Eigen::VectorXd& q) {
    eldyn::recursive::inverse_dynamics(model, ref, q, x.qd, x.qdd, wrenches);
    return Eigen::VectorXd(ref.tau);
  };
  auto tau_of_qd = [&](const Eigen::VectorXd& qd) {
    eldyn::recursive::inverse_dynamics(model, ref, x.q, qd, x.qdd, wrenches);
    return Eigen::VectorXd(ref.tau);
  };
  const Eigen::MatrixXd Dq = differences(tau_of_q, x.q, nullptr);
  const Eigen::MatrixXd Dqd = differences(tau_of_qd, x.qd, &x.qd);
  EXPECT_TRUE(agree(at, "dtau/dq", data.dtau_dq, Dq, Dq.norm() + 1e-3, kDifference));
  EXPECT_TRUE(agree(at, "dtau/dqd", data.dtau_dqd, Dqd, Dqd.norm() + 1e-3, kDifference));
}

// dtau/dqd = 2 C + diag(b): the Christoffel symbols are symmetric in their first two indices
void expect_twice_the_christoffel_c(const eldyn::Model& model, const State& x,
                                    const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::recursive::inverse_dynamics_derivatives(model, data, x.q, x.qd, x.qdd);
  eldyn::recursive::coriolis_matrix(model, ref, x.q, x.qd);
  Eigen::MatrixXd expected = 2 * ref.C;
  for (int j = 0; j < model.n(); ++j) expected(j, j) += model.body(j).friction.viscous;
  EXPECT_TRUE(
      agree(at, "dtau/dqd = 2 C + b", data.dtau_dqd, expected, expected.norm() + 1e-3, kExact));
}

void expect_forward_dynamics_derivatives(const eldyn::Model& model, const State& x,
                                         const std::vector<eldyn::ExternalWrench>& wrenches,
                                         const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::recursive::inverse_dynamics(model, ref, x.q, x.qd, x.qdd, wrenches);
  const Eigen::VectorXd tau = ref.tau;
  eldyn::recursive::forward_dynamics_derivatives(model, data, x.q, x.qd, tau, wrenches);
  // qdd and Minv against ABA and M^-1
  eldyn::recursive::forward_dynamics(model, ref, x.q, x.qd, tau, wrenches);
  eldyn::recursive::mass_matrix_inverse(model, ref, x.q);
  EXPECT_TRUE(agree(at, "qdd", data.qdd, ref.qdd, ref.qdd.norm() + 1e-3, kExactSolve));
  EXPECT_TRUE(agree(at, "Minv", data.Minv, ref.Minv, ref.Minv.norm(), kExactSolve));
  auto qdd_of_q = [&](const Eigen::VectorXd& q) {
    eldyn::recursive::forward_dynamics(model, ref, q, x.qd, tau, wrenches);
    return Eigen::VectorXd(ref.qdd);
  };
  auto qdd_of_qd = [&](const Eigen::VectorXd& qd) {
    eldyn::recursive::forward_dynamics(model, ref, x.q, qd, tau, wrenches);
    return Eigen::VectorXd(ref.qdd);
  };
  const Eigen::MatrixXd Dq = differences(qdd_of_q, x.q, nullptr);
  const Eigen::MatrixXd Dqd = differences(qdd_of_qd, x.qd, &x.qd);
  EXPECT_TRUE(agree(at, "dqdd/dq", data.dqdd_dq, Dq, Dq.norm() + 1e-3, kDifference));
  EXPECT_TRUE(agree(at, "dqdd/dqd", data.dqdd_dqd, Dqd, Dqd.norm() + 1e-3, kDifference));
}

void expect_all(TestRobot& robot, const State& x, const std::string& at) {
  const std::vector<eldyn::ExternalWrench> none;
  expect_inverse_dynamics_derivatives(robot.model, x, none, at);
  expect_inverse_dynamics_derivatives(robot.model, x, random_wrenches(robot.model, robot.rng),
                                      at + ", wrenches");
  expect_twice_the_christoffel_c(robot.model, x, at);
  expect_forward_dynamics_derivatives(robot.model, x, none, at);
  expect_forward_dynamics_derivatives(robot.model, x, random_wrenches(robot.model, robot.rng),
                                      at + ", wrenches");
}

TEST(Derivatives, AgreeWithDifferencesOnRandomTrees) {
  auto robots = eldyn::testing::random_robots(7701, 30);
  eldyn::testing::for_each_state(robots, 2, expect_all);
}

TEST(Derivatives, AgreeWithDifferencesOnLongTrees) {
  // more than 32 joints: the products -M^-1 dtau run over several groups of rows
  eldyn::testing::RandomRobotOptions options;
  options.min_joints = 33;
  options.max_joints = 40;
  auto robots = eldyn::testing::random_robots(7751, 2, options);
  eldyn::testing::for_each_state(robots, 1,
                                 [](TestRobot& robot, const State& x, const std::string& at) {
                                   expect_forward_dynamics_derivatives(robot.model, x, {}, at);
                                 });
}

TEST(Derivatives, AgreeWithDifferencesOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(7801);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 2, expect_all);
}

TEST(Derivatives, AgreeWithDifferencesWithMimicJoints) {
  // the Panda with its hand: the derivatives in the coordinates, G^T (d/dq_b) G
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 7901, std::mt19937_64(7901)});
  ASSERT_TRUE(robots[0].model.has_mimic_joints());
  eldyn::testing::for_each_state(robots, 4,
                                 [](TestRobot& robot, const State& x, const std::string& at) {
                                   expect_inverse_dynamics_derivatives(
                                       robot.model, x, random_wrenches(robot.model, robot.rng), at);
                                   expect_forward_dynamics_derivatives(robot.model, x, {}, at);
                                 });
}

TEST(Derivatives, RegularisedFrictionDerivativeIsItsDifference) {
  const eldyn::Friction f{0.3, 1.2, -0.8, 0.05};
  for (eldyn::CoulombLaw law :
       {eldyn::CoulombLaw::sign, eldyn::CoulombLaw::tanh, eldyn::CoulombLaw::stribeck}) {
    eldyn::FrictionRegularization reg;
    reg.law = law;
    for (double qd : {-0.7, -0.05, -0.004, 0.003, 0.02, 0.4}) {
      const double h = 1e-6;
      const double expected =
          (eldyn::friction_torque(f, qd + h, reg) - eldyn::friction_torque(f, qd - h, reg)) /
          (2 * h);
      EXPECT_NEAR(eldyn::friction_torque_derivative(f, qd, reg), expected,
                  1e-6 * (std::abs(expected) + 1))
          << eldyn::to_string(law) << " at qd = " << qd;
    }
  }
  // at rest: the mean of the two one-sided slopes (tanh: (1.2 + 0.8) / 2 / v_s, plus b)
  eldyn::FrictionRegularization tanh;
  EXPECT_NEAR(eldyn::friction_torque_derivative(f, 0.0, tanh), 0.3 + 1.0 / 0.01, 1e-12);
  EXPECT_EQ(eldyn::friction_torque_derivative(f, 0.0), 0.3);
}

TEST(Derivatives, RefuseBadArgumentsWithTheUsualMessage) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  eldyn::Data data(model);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(2), bad = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(eldyn::recursive::inverse_dynamics_derivatives(model, data, ok, bad, ok),
               eldyn::ArgumentError);
  Eigen::VectorXd nan = ok;
  nan[1] = std::nan("");
  EXPECT_THROW(eldyn::recursive::forward_dynamics_derivatives(model, data, ok, ok, nan),
               eldyn::ArgumentError);
}

}  // namespace
