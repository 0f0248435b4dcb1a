// ABA (recursive/aba.hpp) against the textbook path (lagrange/dynamics.hpp) on the bundled
// models and on random robots: it inverts the textbook inverse dynamics, with and without an
// external wrench, and equals the textbook forward dynamics at any torque.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExactSolve;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// the size below which an acceleration is compared absolutely, rad/s^2 (m/s^2)
constexpr double kAccelerationFloor = 1e-9;

// aba at the textbook tau of x gives back x.qdd; aba = lagrange::forward_dynamics at a random tau
void expect_aba_agrees(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  eldyn::Data ref(model), data(model);
  eldyn::lagrange::inverse_dynamics(model, ref, x.q, x.qd, x.qdd);
  eldyn::aba(model, data, x.q, x.qd, ref.tau);
  EXPECT_TRUE(
      agree(at, "qdd (aba at the textbook tau)", data.qdd, x.qdd, kAccelerationFloor, kExactSolve));
  // with an external wrench on the last body
  const eldyn::ExternalWrench w{model.n() - 1, eldyn::testing::random_vector(robot.rng, 0.2),
                                eldyn::testing::random_vector(robot.rng, 10),
                                eldyn::testing::random_vector(robot.rng, 2)};
  eldyn::lagrange::inverse_dynamics(model, ref, x.q, x.qd, x.qdd, {&w, 1});
  eldyn::aba(model, data, x.q, x.qd, ref.tau, {&w, 1});
  EXPECT_TRUE(agree(at, "qdd (aba with a wrench at the textbook tau)", data.qdd, x.qdd,
                    kAccelerationFloor, kExactSolve));
  // at a torque that is not the inverse dynamics of a chosen qdd
  const Eigen::VectorXd tau = ref.tau + ref.M * Eigen::VectorXd::Ones(model.n());
  eldyn::lagrange::forward_dynamics(model, ref, x.q, x.qd, tau);
  eldyn::aba(model, data, x.q, x.qd, tau);
  EXPECT_TRUE(agree(at, "qdd (aba against lagrange::forward_dynamics)", data.qdd, ref.qdd,
                    kAccelerationFloor, kExactSolve));
}

TEST(Aba, AgreesWithTheTextbookPathOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1002);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 100, expect_aba_agrees);
}

TEST(Aba, AgreesWithTheTextbookPathOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(33000, 200);
  eldyn::testing::for_each_state(robots, 2, expect_aba_agrees);
}

}  // namespace
