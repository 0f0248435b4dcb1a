// M^-1 (recursive/minv.hpp) against the textbook mass matrix (lagrange/mass_matrix.hpp), every
// entry of both triangles, on the bundled models and on random robots; and at every size the
// kernel's two methods meet (the dense inverse up to 96 joints, in its unrolled, one-block and
// many-block forms, and the articulated-body recursions beyond), on random trees.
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

// M^-1 M = M M^-1 = I and M^-1 exactly symmetric, for random trees of 1-41 joints and the sizes
// about the chunk and method boundaries (64 rows, the 96-joint switch), M from CRBA; and the
// M^-1 that forward_dynamics_derivatives forms (densely at every size) equal to it
TEST(Minv, InvertsAtEverySizeAndOnBothSidesOfTheDenseLimit) {
  std::vector<int> sizes;
  for (int n = 1; n <= 41; ++n) sizes.push_back(n);
  for (int n : {63, 64, 65, 96, 97, 110}) sizes.push_back(n);
  for (int n : sizes) {
    eldyn::testing::RandomRobotOptions options;
    options.min_joints = options.max_joints = n;
    auto robots = eldyn::testing::random_robots(51000 + static_cast<std::uint64_t>(n), 1, options);
    eldyn::testing::for_each_state(
        robots, 2, [](TestRobot& robot, const State& x, const std::string& at) {
          const int n = robot.model.n();
          eldyn::Data data(robot.model), fd(robot.model);
          eldyn::recursive::mass_matrix_inverse(robot.model, data, x.q);
          eldyn::crba(robot.model, data, x.q);
          const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
          EXPECT_TRUE(agree(at, "Minv M", data.Minv * data.M, I, 0, kExactSolve));
          EXPECT_TRUE(agree(at, "M Minv", data.M * data.Minv, I, 0, kExactSolve));
          EXPECT_EQ(data.Minv, data.Minv.transpose()) << at;
          eldyn::recursive::forward_dynamics_derivatives(robot.model, fd, x.q, x.qd, x.qdd);
          EXPECT_TRUE(agree(at, "Minv of the derivatives", fd.Minv, data.Minv, 0, kExactSolve));
        });
  }
}

}  // namespace
