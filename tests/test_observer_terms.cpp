// The momentum observer's terms in one pass (recursive::observer_terms, recursive/momentum.hpp):
// p against M(q) qd of CRBA and beta = g - C^T qd against gravity and
// coriolis_transpose_forces, and against C(q, qd)^T qd of the Coriolis matrix, on the bundled
// models (the PUMA 560 with rotor inertia), random trees (branches, prismatic joints, rotor
// inertia) and a model with mimic joints; three observer updates against their equations written
// out on the separate calls, with friction and rotor inertia, for 1 to 9 joints, also with mimic
// joints; the argument checks.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <string>
#include <vector>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// p and beta of observer_terms at x against M qd and g - C^T qd of the separate calls
void expect_terms_agree(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  eldyn::Data data(model), ref(model);
  eldyn::crba(model, ref, x.q);
  eldyn::recursive::gravity(model, ref, x.q);
  eldyn::recursive::coriolis_transpose_forces(model, ref, x.q, x.qd);
  eldyn::recursive::coriolis_matrix(model, ref, x.q, x.qd);
  const Eigen::VectorXd Mqd = ref.M * x.qd;
  const Eigen::VectorXd beta = ref.g - ref.CTqd;
  const Eigen::VectorXd beta_of_C = ref.g - ref.C.transpose() * x.qd;
  eldyn::recursive::observer_terms(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "p against M qd", data.p, Mqd, ref.M.norm() * x.qd.norm(), kExact));
  const double scale = ref.g.norm() + ref.CTqd.norm();
  EXPECT_TRUE(agree(at, "beta against g - C^T qd", data.beta, beta, scale, kExact));
  EXPECT_TRUE(agree(at, "beta against g - C(q, qd)^T qd", data.beta, beta_of_C, scale, kExact));
}

TEST(ObserverTerms, AreMQdAndGMinusCTransposeQdOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(2401);
  ASSERT_GE(robots.size(), 7u);
  bool rotor = false;
  for (const TestRobot& r : robots)
    for (const eldyn::Body& b : r.model.bodies()) rotor = rotor || b.rotor_inertia != 0;
  ASSERT_TRUE(rotor) << "no bundled model with rotor inertia";
  eldyn::testing::for_each_state(robots, 20, expect_terms_agree);
}

TEST(ObserverTerms, AreMQdAndGMinusCTransposeQdOnRandomTrees) {
  auto robots = eldyn::testing::random_robots(2501, 60);
  // the draw has branches and rotor inertia
  bool branch = false, rotor = false;
  for (const TestRobot& r : robots)
    for (int i = 0; i < r.model.n(); ++i) {
      branch = branch || r.model.parent(i) != i - 1;
      rotor = rotor || r.model.body(i).rotor_inertia != 0;
    }
  ASSERT_TRUE(branch && rotor);
  eldyn::testing::for_each_state(robots, 5, expect_terms_agree);
}

TEST(ObserverTerms, AreMQdAndGMinusCTransposeQdWithMimicJoints) {
  // the Panda with its hand: the finger mimics the other
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 2601, std::mt19937_64(2601)});
  ASSERT_TRUE(robots[0].model.has_mimic_joints());
  eldyn::testing::for_each_state(robots, 20, expect_terms_agree);
}

// Three updates of the observer on `model` from a reset at a random state, each against
// int += (tau + (sigma_start + sigma_end) / 2 + (r_start + r_end) / 2) dt,
// r_end = K (p - p0 - int_partial) / (1 + K dt / 2), sigma = -tau_f + C^T qd - g of the separate
// calls (the period's start carried from the update before: sigma and r)
void expect_updates_follow_their_equations(const eldyn::Model& model, std::uint64_t seed,
                                           const std::string& at, bool friction = true) {
  std::mt19937_64 rng(seed);
  const int n = model.n();
  const Eigen::VectorXd K = Eigen::VectorXd::LinSpaced(n, 20, 80);
  const double dt = 2e-3;
  eldyn::Data data(model);
  const auto momentum_and_sigma = [&](const State& x, Eigen::VectorXd& sigma) {
    eldyn::recursive::gravity(model, data, x.q);
    eldyn::recursive::coriolis_transpose_forces(model, data, x.q, x.qd);
    eldyn::friction_torque(model, x.qd, data.tau_f);
    sigma = data.CTqd - data.g - data.tau_f;
    eldyn::recursive::generalized_momentum(model, data, x.q, x.qd);
    return Eigen::VectorXd(data.p);
  };
  State x = eldyn::testing::random_state(model, rng);
  Eigen::VectorXd sigma, sigma_end;
  const Eigen::VectorXd p0 = momentum_and_sigma(x, sigma);
  ASSERT_EQ(data.tau_f.norm() > 0, friction) << at << ": the model's friction";
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(n), r = integral;
  eldyn::control::MomentumObserver obs(model, K);
  obs.reset(x.q, x.qd);
  for (int k = 0; k < 3; ++k) {
    x = eldyn::testing::random_state(model, rng);
    const Eigen::VectorXd tau = x.qdd;
    const Eigen::VectorXd p = momentum_and_sigma(x, sigma_end);
    const Eigen::VectorXd partial = integral + (tau + 0.5 * (sigma + sigma_end) + 0.5 * r) * dt;
    r = (K.array() * (p - p0 - partial).array() / (1 + 0.5 * K.array() * dt)).matrix();
    integral = partial + 0.5 * r * dt;
    sigma = sigma_end;
    const Eigen::VectorXd& r_obs = obs.update(x.q, x.qd, tau, dt);
    const double scale = (K.array() * (p.array().abs() + p0.array().abs())).matrix().norm();
    EXPECT_TRUE(agree(at + ", update " + std::to_string(k + 1), "r", r_obs, r, scale, kExact));
  }
}

TEST(ObserverTerms, MakeTheObserverUpdateItsEquationsOnTheSeparateCalls) {
  // a random tree with friction and rotor inertia
  std::mt19937_64 rng(2701);
  eldyn::testing::RandomRobotOptions opt;
  opt.min_joints = 6;
  const eldyn::Model model = eldyn::testing::random_robot(rng, opt);
  expect_updates_follow_their_equations(model, 2702, "random tree, seed 2701");
}

TEST(ObserverTerms, MakeTheObserverUpdateItsEquationsForEveryNumberOfJoints) {
  // 1 to 9 joints: the period one joint at a time (n < 4), four at a time, and four at a time
  // with the last four overlapping the four before; with and without friction
  for (int n = 1; n <= 9; ++n)
    for (bool friction : {true, false}) {
      std::mt19937_64 rng(2800 + 2 * n + friction);
      eldyn::testing::RandomRobotOptions opt;
      opt.min_joints = opt.max_joints = n;
      opt.rotor_and_friction = friction;
      const eldyn::Model model = eldyn::testing::random_robot(rng, opt);
      ASSERT_EQ(model.n(), n);
      expect_updates_follow_their_equations(
          model, 2900 + n, std::to_string(n) + " joints, friction " + std::to_string(friction),
          friction);
    }
}

TEST(ObserverTerms, MakeTheObserverUpdateItsEquationsWithMimicJoints) {
  // the Panda with its hand (the finger mimics the other), its joint damping
  const eldyn::Model model =
      eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf");
  ASSERT_TRUE(model.has_mimic_joints());
  expect_updates_follow_their_equations(model, 2703, "panda_with_hand.urdf");
}

TEST(ObserverTerms, CheckTheirArgumentsAndAreCopiedWithTheData) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/ur5.urdf");
  eldyn::Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.4), qd = Eigen::VectorXd::Zero(6);
  // at rest beta = g
  eldyn::recursive::observer_terms(model, data, q, qd);
  EXPECT_EQ(data.p, qd);
  eldyn::Data ref(model);
  eldyn::recursive::gravity(model, ref, q);
  EXPECT_TRUE(agree("ur5 at rest", "beta against g", data.beta, ref.g, ref.g.norm(), kExact));
  const eldyn::Data copy(data);
  EXPECT_EQ(copy.beta, data.beta);
  EXPECT_THROW(eldyn::recursive::observer_terms(model, data, q, Eigen::VectorXd::Zero(5)),
               eldyn::ArgumentError);
  Eigen::VectorXd bad = q;
  bad[1] = std::numeric_limits<double>::infinity();
  try {
    eldyn::recursive::observer_terms(model, data, bad, qd);
    ADD_FAILURE() << "an infinity in q was accepted";
  } catch (const eldyn::ArgumentError& e) {
    EXPECT_STREQ(e.what(), "q[1] is not a finite number (inf)");
  }
}

}  // namespace
