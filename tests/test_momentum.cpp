// The generalized momentum p = M(q) qd = dK/dqd (recursive/momentum.hpp, lagrange/momentum.hpp):
// both paths against M qd and against each other, against the finite difference of the kinetic
// energy, on the bundled models, random trees (prismatic joints, rotor inertia) and models with
// mimic joints; its argument checks.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <string>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// p of both paths at x against M qd (recursive CRBA's M), and against dK/dqd.
void expect_momentum_agrees(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  eldyn::Data data(model), ref(model);
  eldyn::crba(model, ref, x.q);
  const Eigen::VectorXd Mqd = ref.M * x.qd;
  const double scale = ref.M.norm() * x.qd.norm();
  eldyn::recursive::generalized_momentum(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "p (recursive) against M qd", data.p, Mqd, scale, kExact));
  const Eigen::VectorXd p_recursive = data.p;
  eldyn::lagrange::generalized_momentum(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "p (lagrange) against M qd", data.p, Mqd, scale, kExact));
  EXPECT_TRUE(agree(at, "p (lagrange) against p (recursive)", data.p, p_recursive, scale, kExact));
  // p_i = dK/dqd_i: K is quadratic in qd, so the 5-point difference is exact up to rounding
  Eigen::VectorXd dK(model.n());
  for (int i = 0; i < model.n(); ++i)
    dK[i] = eldyn::identities::five_point(
        [&](double h) {
          Eigen::VectorXd qd = x.qd;
          qd[i] += h;
          return eldyn::lagrange::kinetic_energy(model, data, x.q, qd);
        },
        1e-3);
  EXPECT_TRUE(agree(at, "p (recursive) against dK/dqd", p_recursive, dK, scale, 1e-9));
}

TEST(Momentum, IsMTimesQdOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(2101);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 20, expect_momentum_agrees);
}

TEST(Momentum, IsMTimesQdOnRandomTrees) {
  auto robots = eldyn::testing::random_robots(2201, 60);
  eldyn::testing::for_each_state(robots, 5, expect_momentum_agrees);
}

TEST(Momentum, IsMTimesQdWithMimicJoints) {
  // the Panda with its hand: the finger mimics the other; p = G^T M_b G qd = M qd
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 2301, std::mt19937_64(2301)});
  ASSERT_TRUE(robots[0].model.has_mimic_joints());
  eldyn::testing::for_each_state(robots, 20, expect_momentum_agrees);
}

TEST(Momentum, VanishesAtRestAndChecksItsArguments) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  eldyn::Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3), zero = Eigen::VectorXd::Zero(7);
  eldyn::recursive::generalized_momentum(model, data, q, zero);
  EXPECT_EQ(data.p, zero);
  eldyn::lagrange::generalized_momentum(model, data, q, zero);
  EXPECT_EQ(data.p, zero);
  EXPECT_THROW(eldyn::recursive::generalized_momentum(model, data, q, Eigen::VectorXd::Zero(6)),
               eldyn::ArgumentError);
  Eigen::VectorXd bad = zero;
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  try {
    eldyn::lagrange::generalized_momentum(model, data, bad, zero);
    ADD_FAILURE() << "a NaN in q was accepted";
  } catch (const eldyn::ArgumentError& e) {
    EXPECT_STREQ(e.what(), "q[2] is not a finite number (nan)");
  }
}

}  // namespace
