// All link Jacobians at once (recursive/jacobians.hpp) against the textbook geometric Jacobians
// (kinematics.hpp) on the bundled models and on random robots: the joint axes in the root frame
// and the Jacobian of a point of every body.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// "<what> of body <i>"
std::string of_body(const char* what, int i) {
  std::string s(what);
  s += " of body ";
  s += std::to_string(i);
  return s;
}

// data.J column j is the textbook Jacobian column j of the root-origin point fixed to body j
void expect_joint_axes_agree(const eldyn::Model& model, const State& x, const std::string& at) {
  const int n = model.n();
  eldyn::Data ref(model), data(model);
  eldyn::recursive::jacobians(model, data, x.q);
  eldyn::Matrix6X J_ref(6, n);
  for (int j = 0; j < n; ++j) {
    eldyn::point_jacobian(model, ref, x.q, j, Eigen::Vector3d::Zero(), J_ref);
    EXPECT_TRUE(agree(at, of_body("J column (recursive::jacobians)", j), data.J.col(j),
                      J_ref.col(j), 1, kExact));
  }
}

// recursive::point_jacobian = the textbook point Jacobian at the centre of mass and at a random
// point of every body
void expect_point_jacobians_agree(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  const int n = model.n();
  eldyn::Data ref(model), data(model);
  eldyn::forward_kinematics(model, ref, x.q);
  eldyn::Matrix6X J(6, n), J_ref(6, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d com = ref.com_world[static_cast<size_t>(i)];
    const Eigen::Vector3d p = com + eldyn::testing::random_vector(robot.rng, 0.5);
    for (const Eigen::Vector3d& point : {com, p}) {
      eldyn::recursive::point_jacobian(model, data, x.q, i, point, J);
      eldyn::point_jacobian(model, ref, x.q, i, point, J_ref);
      EXPECT_TRUE(
          agree(at, of_body("point Jacobian (recursive::point_jacobian)", i), J, J_ref, 1, kExact));
    }
  }
}

// both comparisons at one state
void expect_jacobians_agree(TestRobot& robot, const State& x, const std::string& at) {
  expect_joint_axes_agree(robot.model, x, at);
  expect_point_jacobians_agree(robot, x, at);
}

TEST(Jacobians, AgreeWithTheTextbookPathOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1004);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 50, expect_jacobians_agree);
}

TEST(Jacobians, AgreeWithTheTextbookPathOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(35000, 200);
  eldyn::testing::for_each_state(robots, 2, expect_jacobians_agree);
}

}  // namespace
