// CRBA (recursive/crba.hpp) against the textbook mass matrix (lagrange/mass_matrix.hpp), every
// entry of both triangles, rotor inertia included, on the bundled models and on random robots.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// crba's M at x against lagrange::mass_matrix's
void expect_crba_agrees(TestRobot& robot, const State& x, const std::string& at) {
  eldyn::Data ref(robot.model), data(robot.model);
  eldyn::lagrange::mass_matrix(robot.model, ref, x.q);
  eldyn::crba(robot.model, data, x.q);
  EXPECT_TRUE(agree(at, "M (crba)", data.M, ref.M, 0, kExact));
}

TEST(Crba, AgreesWithTheTextbookPathOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1001);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 100, expect_crba_agrees);
}

TEST(Crba, AgreesWithTheTextbookPathOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(32000, 200);
  eldyn::testing::for_each_state(robots, 2, expect_crba_agrees);
}

}  // namespace
