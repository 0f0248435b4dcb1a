// The derivatives of the dynamics on the textbook path (lagrange/derivatives.hpp): dtau/dq,
// dtau/dqd, M, tau and dqdd/dq, dqdd/dqd, Minv, qdd equal the recursive path's (1e-10 relative;
// those are checked against differences in test_derivatives.cpp) on random trees (prismatic
// joints, branches, rotors, friction, external wrenches), the bundled models and a model with
// mimic joints; dtau/dqd = 2 C + b against the textbook C (1e-12); and each term of dtau/dq on
// its own against fourth-order central differences of the textbook quantity it differentiates
// (1e-7): the Hessian of P (of g), d(C qd)/dq (of C(q, qd) qd), dM/dq qdd (of M qdd) and the
// wrenches' (of their generalized forces).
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
using eldyn::testing::State;
using eldyn::testing::TestRobot;

constexpr double kPaths = 1e-10;      // the two paths: the same maths, rounded differently
constexpr double kDifference = 1e-7;  // fourth-order differences: ~1e-11 here

using eldyn::testing::differences;
using eldyn::testing::random_wrenches;

// the textbook dtau/dq, dtau/dqd, M, tau against the recursive path's
void expect_inverse_derivatives_agree(const eldyn::Model& model, const State& x,
                                      const std::vector<eldyn::ExternalWrench>& wrenches,
                                      const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::lagrange::inverse_dynamics_derivatives(model, data, x.q, x.qd, x.qdd, wrenches);
  eldyn::recursive::inverse_dynamics_derivatives(model, ref, x.q, x.qd, x.qdd, wrenches);
  const std::string where = at + ", textbook vs recursive";
  EXPECT_TRUE(
      agree(where, "dtau/dq", data.dtau_dq, ref.dtau_dq, ref.dtau_dq.norm() + 1e-3, kPaths));
  EXPECT_TRUE(
      agree(where, "dtau/dqd", data.dtau_dqd, ref.dtau_dqd, ref.dtau_dqd.norm() + 1e-3, kPaths));
  EXPECT_TRUE(agree(where, "M", data.M, ref.M, ref.M.norm(), kPaths));
  EXPECT_TRUE(agree(where, "tau", data.tau, ref.tau, ref.tau.norm() + 1e-3, kPaths));
}

// the textbook dqdd/dq, dqdd/dqd, Minv, qdd against the recursive path's, at the tau of x
void expect_forward_derivatives_agree(const eldyn::Model& model, const State& x,
                                      const std::vector<eldyn::ExternalWrench>& wrenches,
                                      const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::recursive::inverse_dynamics(model, ref, x.q, x.qd, x.qdd, wrenches);
  const Eigen::VectorXd tau = ref.tau;
  eldyn::lagrange::forward_dynamics_derivatives(model, data, x.q, x.qd, tau, wrenches);
  eldyn::recursive::forward_dynamics_derivatives(model, ref, x.q, x.qd, tau, wrenches);
  const std::string where = at + ", textbook vs recursive";
  EXPECT_TRUE(
      agree(where, "dqdd/dq", data.dqdd_dq, ref.dqdd_dq, ref.dqdd_dq.norm() + 1e-3, kPaths));
  EXPECT_TRUE(
      agree(where, "dqdd/dqd", data.dqdd_dqd, ref.dqdd_dqd, ref.dqdd_dqd.norm() + 1e-3, kPaths));
  EXPECT_TRUE(agree(where, "Minv", data.Minv, ref.Minv, ref.Minv.norm(), kPaths));
  EXPECT_TRUE(agree(where, "qdd", data.qdd, ref.qdd, ref.qdd.norm() + 1e-3, kPaths));
  EXPECT_TRUE(agree(where, "qdd = the state's", data.qdd, x.qdd, x.qdd.norm() + 1e-3, kPaths));
}

// dtau/dqd = 2 C + diag(b) for the textbook (Christoffel) C
void expect_twice_the_christoffel_c(const eldyn::Model& model, const State& x,
                                    const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::lagrange::inverse_dynamics_derivatives(model, data, x.q, x.qd, x.qdd);
  eldyn::lagrange::coriolis_matrix(model, ref, x.q, x.qd);
  Eigen::MatrixXd expected = 2 * ref.C;
  for (int j = 0; j < model.n(); ++j) expected(j, j) += model.body(j).friction.viscous;
  EXPECT_TRUE(
      agree(at, "dtau/dqd = 2 C + b", data.dtau_dqd, expected, expected.norm() + 1e-3, kExact));
}

// dtau/dq at (q, qd, qdd) with the wrenches
Eigen::MatrixXd dtau_dq(const eldyn::Model& model, eldyn::Data& data, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                        const std::vector<eldyn::ExternalWrench>& wrenches = {}) {
  eldyn::lagrange::inverse_dynamics_derivatives(model, data, q, qd, qdd, wrenches);
  return data.dtau_dq;
}

// each term of dtau/dq on its own, against the differences of what it differentiates: at
// qd = qdd = 0 without wrenches dtau/dq is the Hessian of P alone; each of qd, qdd and the
// wrenches adds its own term to it
void expect_terms_are_their_differences(const eldyn::Model& model, const State& x,
                                        const std::vector<eldyn::ExternalWrench>& wrenches,
                                        const std::string& at) {
  eldyn::Data data(model), ref(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.n());
  const Eigen::MatrixXd hessian = dtau_dq(model, data, x.q, zero, zero);
  const Eigen::MatrixXd coriolis = dtau_dq(model, data, x.q, x.qd, zero) - hessian;
  const Eigen::MatrixXd inertia = dtau_dq(model, data, x.q, zero, x.qdd) - hessian;
  const Eigen::MatrixXd external = dtau_dq(model, data, x.q, zero, zero, wrenches) - hessian;
  // d^2 P/dq^2 = dg/dq
  const Eigen::MatrixXd Dg = differences(
      [&](const Eigen::VectorXd& q) {
        eldyn::lagrange::gravity(model, ref, q);
        return Eigen::VectorXd(ref.g);
      },
      x.q);
  EXPECT_TRUE(agree(at, "d^2 P/dq^2", hessian, Dg, Dg.norm() + 1e-3, kDifference));
  // d(C qd)/dq at fixed qd
  const Eigen::MatrixXd DCqd = differences(
      [&](const Eigen::VectorXd& q) {
        eldyn::lagrange::coriolis_matrix(model, ref, q, x.qd);
        return Eigen::VectorXd(ref.C * x.qd);
      },
      x.q);
  EXPECT_TRUE(agree(at, "d(C qd)/dq", coriolis, DCqd, DCqd.norm() + 1e-3, kDifference));
  // d(M qdd)/dq at fixed qdd
  const Eigen::MatrixXd DMqdd = differences(
      [&](const Eigen::VectorXd& q) {
        eldyn::lagrange::mass_matrix(model, ref, q);
        return Eigen::VectorXd(ref.M * x.qdd);
      },
      x.q);
  EXPECT_TRUE(agree(at, "d(M qdd)/dq", inertia, DMqdd, DMqdd.norm() + 1e-3, kDifference));
  // -d(sum J^T F)/dq
  const Eigen::MatrixXd DF = differences(
      [&](const Eigen::VectorXd& q) {
        Eigen::VectorXd out(model.n());
        eldyn::lagrange::generalized_forces(model, ref, q, wrenches, out);
        return Eigen::VectorXd(-out);
      },
      x.q);
  EXPECT_TRUE(agree(at, "-d(J^T F)/dq", external, DF, DF.norm() + 1e-3, kDifference));
}

void expect_all(TestRobot& robot, const State& x, const std::string& at) {
  const std::vector<eldyn::ExternalWrench> none;
  const std::vector<eldyn::ExternalWrench> some = random_wrenches(robot.model, robot.rng);
  expect_inverse_derivatives_agree(robot.model, x, none, at);
  expect_inverse_derivatives_agree(robot.model, x, some, at + ", wrenches");
  expect_forward_derivatives_agree(robot.model, x, none, at);
  expect_forward_derivatives_agree(robot.model, x, some, at + ", wrenches");
  expect_twice_the_christoffel_c(robot.model, x, at);
  expect_terms_are_their_differences(robot.model, x, some, at);
}

TEST(LagrangeDerivatives, EqualTheRecursiveOnRandomTrees) {
  auto robots = eldyn::testing::random_robots(8701, 30);
  eldyn::testing::for_each_state(robots, 2, expect_all);
}

TEST(LagrangeDerivatives, EqualTheRecursiveOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(8801);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 2, expect_all);
}

TEST(LagrangeDerivatives, EqualTheRecursiveOnLongerChains) {
  // 20 to 30 joints, no branches: the depth where the second derivatives of deep Jacobians add up
  eldyn::testing::RandomRobotOptions o;
  o.min_joints = 20, o.max_joints = 30, o.branch_probability = 0;
  auto robots = eldyn::testing::random_robots(8901, 3, o);
  eldyn::testing::for_each_state(robots, 1,
                                 [](TestRobot& robot, const State& x, const std::string& at) {
                                   const auto wrenches = random_wrenches(robot.model, robot.rng);
                                   expect_inverse_derivatives_agree(robot.model, x, wrenches, at);
                                   expect_forward_derivatives_agree(robot.model, x, wrenches, at);
                                 });
}

TEST(LagrangeDerivatives, EqualTheRecursiveWithMimicJoints) {
  // the Panda with its hand: the derivatives in the coordinates, G^T (d/dq_b) G
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 9001, std::mt19937_64(9001)});
  ASSERT_TRUE(robots[0].model.has_mimic_joints());
  eldyn::testing::for_each_state(
      robots, 4, [](TestRobot& robot, const State& x, const std::string& at) {
        const auto wrenches = random_wrenches(robot.model, robot.rng);
        expect_inverse_derivatives_agree(robot.model, x, {}, at);
        expect_inverse_derivatives_agree(robot.model, x, wrenches, at + ", wrenches");
        expect_forward_derivatives_agree(robot.model, x, {}, at);
        expect_forward_derivatives_agree(robot.model, x, wrenches, at + ", wrenches");
      });
}

TEST(LagrangeDerivatives, ACopiedDataGivesTheSameDerivatives) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  std::mt19937_64 rng(9101);
  const State x = eldyn::testing::random_state(model, rng);
  eldyn::Data data(model);
  eldyn::lagrange::inverse_dynamics_derivatives(model, data, x.q, x.qd, x.qdd);
  const Eigen::VectorXd tau = data.tau;
  eldyn::Data copy(data);  // its scratch copied too: it computes on its own
  eldyn::lagrange::forward_dynamics_derivatives(model, copy, x.q, x.qd, tau);
  eldyn::lagrange::forward_dynamics_derivatives(model, data, x.q, x.qd, tau);
  EXPECT_EQ(copy.dqdd_dq, data.dqdd_dq);
  EXPECT_EQ(copy.dqdd_dqd, data.dqdd_dqd);
}

TEST(LagrangeDerivatives, RefuseBadArgumentsWithTheUsualMessage) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  eldyn::Data data(model);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(2), bad = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(eldyn::lagrange::inverse_dynamics_derivatives(model, data, ok, bad, ok),
               eldyn::ArgumentError);
  Eigen::VectorXd nan = ok;
  nan[1] = std::nan("");
  EXPECT_THROW(eldyn::lagrange::forward_dynamics_derivatives(model, data, ok, ok, nan),
               eldyn::ArgumentError);
  std::vector<eldyn::ExternalWrench> wrong(1);
  wrong[0].body = 5;
  EXPECT_THROW(eldyn::lagrange::inverse_dynamics_derivatives(model, data, ok, ok, ok, wrong),
               eldyn::ArgumentError);
}

}  // namespace
