// RNEA and the bias terms it gives (recursive/rnea.hpp) against the textbook path
// (lagrange/dynamics.hpp) on the bundled models and on random robots (chains and trees,
// revolute and prismatic, fixed joints, rotor inertia, friction): tau without and with an
// external wrench, g, C qd and C qd + g.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// A wrench on a random body of `model` at a random point, drawn from rng.
eldyn::ExternalWrench random_wrench(const eldyn::Model& model, std::mt19937_64& rng) {
  return {static_cast<int>(rng() % static_cast<unsigned>(model.n())),
          eldyn::testing::random_vector(rng, 0.2), eldyn::testing::random_vector(rng, 10),
          eldyn::testing::random_vector(rng, 2)};
}

// rnea, gravity, coriolis_forces and bias_forces at state x against the textbook path
void expect_rnea_agrees(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  eldyn::Data ref(model), data(model);
  eldyn::lagrange::inverse_dynamics(model, ref, x.q, x.qd, x.qdd);
  // natural sizes: of the torques, and of C qd (which vanishes for one joint)
  const double torque = ref.M.norm() * (x.qdd.norm() + x.qd.squaredNorm()) + ref.g.norm();
  const double coriolis = ref.M.norm() * x.qd.squaredNorm();
  eldyn::rnea(model, data, x.q, x.qd, x.qdd);
  EXPECT_TRUE(agree(at, "tau (rnea)", data.tau, ref.tau, torque, kExact));
  eldyn::recursive::gravity(model, data, x.q);
  EXPECT_TRUE(agree(at, "g (recursive::gravity)", data.g, ref.g, torque, kExact));
  const Eigen::VectorXd Cqd = ref.C * x.qd;
  eldyn::recursive::coriolis_forces(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "C qd (coriolis_forces)", data.Cqd, Cqd, coriolis, kExact));
  eldyn::recursive::bias_forces(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "C qd + g (bias_forces)", data.b, Cqd + ref.g, torque, kExact));
  // with an external wrench: tau - J^T F
  const eldyn::ExternalWrench w = random_wrench(model, robot.rng);
  eldyn::lagrange::inverse_dynamics(model, ref, x.q, x.qd, x.qdd, {&w, 1});
  eldyn::rnea(model, data, x.q, x.qd, x.qdd, {&w, 1});
  EXPECT_TRUE(agree(at, "tau (rnea with a wrench)", data.tau, ref.tau, torque, kExact));
}

TEST(Rnea, AgreesWithTheTextbookPathOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1000);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 100, expect_rnea_agrees);
}

TEST(Rnea, AgreesWithTheTextbookPathOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(31000, 200);
  eldyn::testing::for_each_state(robots, 2, expect_rnea_agrees);
}

}  // namespace
