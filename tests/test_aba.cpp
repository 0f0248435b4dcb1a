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

// A point mass on link 2 that lies on joint 1's axis at q2 = 0: M(q) is singular there only
// (the builder checks M at one generic q). aba and mass_matrix_inverse say which joint's
// articulated inertia vanished rather than return inf or NaN; elsewhere they are finite.
TEST(Aba, SingularMassMatrixIsANumericalErrorNamingTheJoint) {
  eldyn::ModelBuilder b("singular");
  b.add_link({.name = "l1",
              .parent = "world",
              .joint = {.name = "j1", .type = eldyn::JointKind::revolute}});
  b.add_link({.name = "l2",
              .parent = "l1",
              .joint = {.name = "j2",
                        .type = eldyn::JointKind::revolute,
                        .axis = Eigen::Vector3d::UnitX()},
              .inertia = {1.0, {0, 0, 1}, Eigen::Matrix3d::Zero()}});
  const eldyn::Model model = b.build();
  eldyn::Data data(model);
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero(), tau(1, 0);
  eldyn::aba(model, data, Eigen::Vector2d(0, 0.5), zero, tau);
  EXPECT_TRUE(data.qdd.allFinite()) << data.qdd;
  eldyn::recursive::mass_matrix_inverse(model, data, Eigen::Vector2d(0, 0.5));
  EXPECT_TRUE(data.Minv.allFinite()) << data.Minv;
  const std::string expected =
      ": M(q) is not positive definite at this q (the articulated inertia about joint 'j1' is 0)";
  try {
    eldyn::aba(model, data, zero, zero, tau);
    ADD_FAILURE() << "aba at a singular M(q) did not throw; qdd = " << data.qdd.transpose();
  } catch (const eldyn::NumericalError& e) {
    EXPECT_EQ(e.what(), "forward dynamics" + expected);
  }
  try {
    eldyn::recursive::mass_matrix_inverse(model, data, zero);
    ADD_FAILURE() << "mass_matrix_inverse at a singular M(q) did not throw";
  } catch (const eldyn::NumericalError& e) {
    EXPECT_EQ(e.what(), "mass matrix inverse" + expected);
  }
}

}  // namespace
