// M^-1 without forming M (recursive/minv.hpp) against the textbook mass matrix
// (lagrange/mass_matrix.hpp), every entry of both triangles, on the bundled models and on
// random robots.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExactSolve;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// mass_matrix_inverse at x times the textbook M is the identity, from both sides
void expect_minv_agrees(TestRobot& robot, const State& x, const std::string& at) {
  const int n = robot.model.n();
  eldyn::Data ref(robot.model), data(robot.model);
  eldyn::lagrange::mass_matrix(robot.model, ref, x.q);
  eldyn::recursive::mass_matrix_inverse(robot.model, data, x.q);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  EXPECT_TRUE(agree(at, "Minv M (mass_matrix_inverse)", data.Minv * ref.M, I, 0, kExactSolve));
  EXPECT_TRUE(agree(at, "M Minv (mass_matrix_inverse)", ref.M * data.Minv, I, 0, kExactSolve));
}

TEST(Minv, InvertsTheTextbookMassMatrixOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1003);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 100, expect_minv_agrees);
}

TEST(Minv, InvertsTheTextbookMassMatrixOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(34000, 200);
  eldyn::testing::for_each_state(robots, 2, expect_minv_agrees);
}

}  // namespace
