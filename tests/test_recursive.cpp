// The recursive algorithms against the textbook path on random robots (chains and trees,
// revolute and prismatic, fixed joints, rotor inertia, friction, external wrenches).
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "random_robot.hpp"

namespace {

using eldyn::testing::relative_error;

TEST(Recursive, AgreeWithTheTextbookPathOnRandomRobots) {
  std::mt19937_64 rng(31);
  double worst_tau = 0, worst_M = 0, worst_g = 0, worst_Cqd = 0, worst_b = 0, worst_qdd = 0;
  for (int r = 0; r < 200; ++r) {
    const eldyn::Model model = eldyn::testing::random_robot(rng);
    eldyn::Data ref(model), data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    const eldyn::ExternalWrench w{static_cast<int>(rng() % static_cast<unsigned>(model.n())),
                                  eldyn::testing::random_vector(rng, 0.2),
                                  eldyn::testing::random_vector(rng, 10),
                                  eldyn::testing::random_vector(rng, 2)};
    eldyn::lagrange::inverse_dynamics(model, ref, x.q, x.qd, x.qdd, {&w, 1});
    eldyn::rnea(model, data, x.q, x.qd, x.qdd, {&w, 1});
    worst_tau = std::max(worst_tau, relative_error(data.tau, ref.tau));
    eldyn::crba(model, data, x.q);
    worst_M = std::max(worst_M, relative_error(data.M, ref.M));
    eldyn::recursive::gravity(model, data, x.q);
    worst_g = std::max(worst_g, relative_error(data.g, ref.g, 1e-9));
    eldyn::recursive::coriolis_forces(model, data, x.q, x.qd);
    const Eigen::VectorXd Cqd = ref.C * x.qd;
    // C qd vanishes for one joint: below its natural scale |M| |qd|^2 the error is relative to that
    const double scale = ref.M.norm() * x.qd.squaredNorm();
    worst_Cqd = std::max(worst_Cqd, relative_error(data.Cqd, Cqd, scale));
    eldyn::recursive::bias_forces(model, data, x.q, x.qd);
    worst_b = std::max(worst_b, relative_error(data.b, Eigen::VectorXd(Cqd + ref.g), 1e-9));
    eldyn::aba(model, data, x.q, x.qd, ref.tau, {&w, 1});
    worst_qdd = std::max(worst_qdd, relative_error(data.qdd, x.qdd));
  }
  EXPECT_LT(worst_tau, 1e-10);
  EXPECT_LT(worst_M, 1e-10);
  EXPECT_LT(worst_g, 1e-10);
  EXPECT_LT(worst_Cqd, 1e-10);
  EXPECT_LT(worst_b, 1e-10);
  EXPECT_LT(worst_qdd, 1e-10);
}

}  // namespace

namespace {

TEST(Recursive, MassMatrixInverseAndJacobians) {
  std::mt19937_64 rng(32);
  double worst_minv = 0, worst_J = 0;
  for (int r = 0; r < 200; ++r) {
    const eldyn::Model model = eldyn::testing::random_robot(rng);
    const int n = model.n();
    eldyn::Data ref(model), data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    eldyn::lagrange::mass_matrix(model, ref, x.q);
    eldyn::recursive::mass_matrix_inverse(model, data, x.q);
    worst_minv =
        std::max(worst_minv, relative_error(data.Minv * ref.M, Eigen::MatrixXd::Identity(n, n)));
    // every link's point Jacobian from the root-frame joint axes
    eldyn::forward_kinematics(model, ref, x.q);
    eldyn::Matrix6X J(6, n), J_ref(6, n);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = ref.com_world[static_cast<size_t>(i)];
      eldyn::recursive::point_jacobian(model, data, x.q, i, p, J);
      eldyn::point_jacobian(model, ref, i, p, J_ref);
      worst_J = std::max(worst_J, relative_error(J, J_ref));
    }
  }
  EXPECT_LT(worst_minv, 1e-10);
  EXPECT_LT(worst_J, 1e-12);
}

}  // namespace
