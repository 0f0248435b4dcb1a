// Identities of the Euler-Lagrange model on random robots (chains and trees, revolute and
// prismatic, fixed joints, rotor inertia, friction), and the analytic derivatives against
// five-point finite differences.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "random_robot.hpp"

namespace {

using eldyn::Data;
using eldyn::Model;
using eldyn::testing::relative_error;
namespace lagrange = eldyn::lagrange;

// Five-point central difference of f along t at 0: (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h.
template <class F>
Eigen::MatrixXd five_point(F f, double h) {
  return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

constexpr double kFd = 1e-3;  // finite-difference step; truncation ~h^4, rounding ~eps/h

class RandomRobots : public ::testing::Test {
 protected:
  std::mt19937_64 rng{20261213};
};

TEST_F(RandomRobots, SkewSymmetryAndMdotEqualsCPlusCTranspose) {
  double worst_skew = 0, worst_mdot = 0;
  for (int r = 0; r < 100; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    Data data(model);
    for (int s = 0; s < 10; ++s) {
      const auto x = eldyn::testing::random_state(model, rng);
      lagrange::compute_all(model, data, x.q, x.qd);
      const Eigen::MatrixXd N = data.Mdot - 2 * data.C;
      const double scale = data.Mdot.norm() + data.C.norm() + 1e-12;
      worst_skew = std::max(worst_skew, (N + N.transpose()).norm() / scale);
      worst_mdot = std::max(worst_mdot, relative_error(data.C + data.C.transpose(), data.Mdot));
      // x^T N x = 0 for any x
      const Eigen::VectorXd v = Eigen::VectorXd::Random(model.n());
      EXPECT_LT(std::abs(v.dot(N * v)), 1e-9 * scale * v.squaredNorm());
    }
  }
  EXPECT_LT(worst_skew, 1e-9);
  EXPECT_LT(worst_mdot, 1e-9);
}

TEST_F(RandomRobots, MassMatrixIsSymmetricPositiveDefinite) {
  for (int r = 0; r < 100; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    Data data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    lagrange::mass_matrix(model, data, x.q);
    EXPECT_LT((data.M - data.M.transpose()).norm(), 1e-14 * data.M.norm());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(data.M).info(), Eigen::Success);
  }
}

TEST_F(RandomRobots, MassMatrixDerivativesMatchFiniteDifferences) {
  double worst = 0;
  for (int r = 0; r < 50; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    Data data(model), fd(model);
    const auto x = eldyn::testing::random_state(model, rng);
    lagrange::mass_matrix_derivatives(model, data, x.q);
    for (int k = 0; k < model.n(); ++k) {
      const Eigen::MatrixXd dM_fd = five_point(
          [&](double t) {
            Eigen::VectorXd q = x.q;
            q[k] += t;
            lagrange::mass_matrix(model, fd, q);
            return Eigen::MatrixXd(fd.M);
          },
          kFd);
      worst = std::max(
          worst, (data.dM[static_cast<size_t>(k)] - dM_fd).norm() / std::max(data.M.norm(), 1e-12));
    }
  }
  EXPECT_LT(worst, 1e-8);
}

TEST_F(RandomRobots, ChristoffelSymbolsAreSymmetricAndGiveC) {
  for (int r = 0; r < 50; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    Data data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    lagrange::coriolis_matrix(model, data, x.q, x.qd);
    const int n = model.n();
    const double scale = data.M.norm();
    for (int k = 0; k < n; ++k) {
      const Eigen::MatrixXd& G = data.christoffel[static_cast<size_t>(k)];
      // c_ijk = c_jik
      EXPECT_LT((G - G.transpose()).norm(), 1e-12 * scale);
      // sum_i c_ijk qd_i = C_kj
      for (int j = 0; j < n; ++j) {
        double Ckj = 0;
        for (int i = 0; i < n; ++i) Ckj += G(i, j) * x.qd[i];
        EXPECT_NEAR(Ckj, data.C(k, j), 1e-12 * scale);
      }
    }
    // C(q, 0) = 0
    lagrange::coriolis_matrix(model, data, x.q, Eigen::VectorXd::Zero(n));
    EXPECT_EQ(data.C.norm(), 0.0);
  }
}

TEST_F(RandomRobots, JacobiansMatchFiniteDifferencesOfPositionsAndOrientations) {
  double worst_v = 0, worst_w = 0, worst_dot = 0;
  for (int r = 0; r < 50; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    const int n = model.n();
    Data data(model), fd(model);
    const auto x = eldyn::testing::random_state(model, rng);
    eldyn::forward_kinematics(model, data, x.q);
    eldyn::com_jacobians(model, data);
    for (int i = 0; i < n; ++i) {
      const size_t s = static_cast<size_t>(i);
      const Eigen::Matrix3d R = data.X_world[s].linear();
      for (int k = 0; k < n; ++k) {
        auto at = [&](double t) {
          Eigen::VectorXd q = x.q;
          q[k] += t;
          eldyn::forward_kinematics(model, fd, q);
          Eigen::MatrixXd out(3, 4);
          out << fd.com_world[s], fd.X_world[s].linear();
          return out;
        };
        const Eigen::MatrixXd d = five_point(at, kFd);
        // J_v,i col k = dp_c,i/dq_k;  [J_w,i col k]x = dR_i/dq_k R_i^T
        const Eigen::Matrix3d W = d.rightCols<3>() * R.transpose();
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        worst_v = std::max(worst_v, (data.Jv[s].col(k) - d.col(0)).norm());
        worst_w = std::max(worst_w, (data.Jw[s].col(k) - w).norm());
      }
      // Jdot of the centre of mass point = dJ/dt along qd
      eldyn::Matrix6X Jdot(6, n);
      eldyn::point_jacobian_dot(model, data, i, data.com_world[s], x.qd, Jdot);
      const Eigen::MatrixXd Jdot_fd = five_point(
          [&](double t) {
            eldyn::forward_kinematics(model, fd, x.q + t * x.qd);
            eldyn::Matrix6X J(6, n);
            // the same material point: the centre of mass of body i
            eldyn::point_jacobian(model, fd, i, fd.com_world[s], J);
            return Eigen::MatrixXd(J);
          },
          kFd);
      worst_dot = std::max(worst_dot, (Jdot - Jdot_fd).norm() / std::max(1.0, Jdot.norm()));
    }
  }
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_w, 1e-9);
  EXPECT_LT(worst_dot, 1e-8);
}

TEST_F(RandomRobots, GravityIsTheGradientOfPotentialEnergy) {
  double worst = 0;
  for (int r = 0; r < 50; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    Data data(model), fd(model);
    const auto x = eldyn::testing::random_state(model, rng);
    lagrange::gravity(model, data, x.q);
    Eigen::VectorXd g_fd(model.n());
    for (int k = 0; k < model.n(); ++k)
      g_fd[k] = five_point(
          [&](double t) {
            Eigen::VectorXd q = x.q;
            q[k] += t;
            return Eigen::MatrixXd::Constant(1, 1, lagrange::potential_energy(model, fd, q));
          },
          kFd)(0, 0);
    worst = std::max(worst, relative_error(data.g, g_fd, 1e-6));
  }
  EXPECT_LT(worst, 1e-8);
}

// d/dt (dL/dqd) - dL/dq = tau - tau_f, every derivative of the Lagrangian L = K - P taken by
// finite differences of the energies alone: this checks M, C and g together.
TEST_F(RandomRobots, EulerLagrangeEquationsHoldByFiniteDifferencesOfTheEnergy) {
  double worst = 0;
  for (int r = 0; r < 50; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    const int n = model.n();
    Data data(model), fd(model);
    const auto x = eldyn::testing::random_state(model, rng);
    lagrange::inverse_dynamics(model, data, x.q, x.qd, x.qdd);
    const Eigen::VectorXd rigid = data.tau - data.tau_f;
    // d/dt (M qd) along q(t) = q + qd t + qdd t^2 / 2
    const Eigen::VectorXd ddt = five_point(
        [&](double t) {
          const Eigen::VectorXd qt = x.q + t * x.qd + 0.5 * t * t * x.qdd;
          const Eigen::VectorXd qdt = x.qd + t * x.qdd;
          lagrange::mass_matrix(model, fd, qt);
          return Eigen::MatrixXd(fd.M * qdt);
        },
        kFd);
    // dL/dq_k = dK/dq_k - dP/dq_k
    Eigen::VectorXd dLdq(n);
    for (int k = 0; k < n; ++k)
      dLdq[k] = five_point(
          [&](double t) {
            Eigen::VectorXd q = x.q;
            q[k] += t;
            const double L = lagrange::kinetic_energy(model, fd, q, x.qd) -
                             lagrange::potential_energy(model, fd, q);
            return Eigen::MatrixXd::Constant(1, 1, L);
          },
          kFd)(0, 0);
    worst = std::max(worst, relative_error(ddt - dLdq, rigid, 1e-6));
  }
  EXPECT_LT(worst, 1e-8);
}

TEST_F(RandomRobots, ForwardDynamicsInvertsInverseDynamics) {
  double worst = 0;
  for (int r = 0; r < 100; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    Data data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    eldyn::ExternalWrench w{static_cast<int>(rng() % static_cast<unsigned>(model.n())),
                            eldyn::testing::random_vector(rng, 0.2),
                            eldyn::testing::random_vector(rng, 10),
                            eldyn::testing::random_vector(rng, 2)};
    lagrange::inverse_dynamics(model, data, x.q, x.qd, x.qdd, {&w, 1});
    const Eigen::VectorXd tau = data.tau;
    lagrange::forward_dynamics(model, data, x.q, x.qd, tau, {&w, 1});
    worst = std::max(worst, relative_error(data.qdd, x.qdd));
  }
  EXPECT_LT(worst, 1e-9);
}

// An external wrench's generalized force is its virtual work: tau_k = f . dx/dq_k + n . w_k.
TEST_F(RandomRobots, ExternalWrenchGeneralizedForceIsVirtualWork) {
  for (int r = 0; r < 30; ++r) {
    const Model model = eldyn::testing::random_robot(rng);
    const int n = model.n();
    Data data(model), fd(model);
    const auto x = eldyn::testing::random_state(model, rng);
    const int body = static_cast<int>(rng() % static_cast<unsigned>(n));
    eldyn::ExternalWrench w{body, eldyn::testing::random_vector(rng, 0.2),
                            eldyn::testing::random_vector(rng, 10),
                            eldyn::testing::random_vector(rng, 2)};
    Eigen::VectorXd tau(n);
    lagrange::generalized_forces(model, data, x.q, {&w, 1}, tau);
    const Eigen::Matrix3d R = data.X_world[static_cast<size_t>(body)].linear();
    for (int k = 0; k < n; ++k) {
      const Eigen::MatrixXd d = five_point(
          [&](double t) {
            Eigen::VectorXd q = x.q;
            q[k] += t;
            eldyn::forward_kinematics(model, fd, q);
            const Eigen::Isometry3d X = fd.X_world[static_cast<size_t>(body)];
            Eigen::MatrixXd out(3, 4);
            out << X * w.point, X.linear();
            return out;
          },
          kFd);
      const Eigen::Matrix3d W = d.rightCols<3>() * R.transpose();
      const double work =
          w.force.dot(d.col(0)) + w.moment.dot(Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)));
      EXPECT_NEAR(tau[k], work, 1e-8 * (1 + std::abs(work)));
    }
  }
}

TEST(Friction, ViscousCoulombAndOffsetWithSignedDirections) {
  eldyn::ModelBuilder b("one", "world");
  eldyn::LinkSpec l;
  l.name = "l";
  l.parent = "world";
  l.joint = {.name = "j", .type = eldyn::JointKind::revolute};
  l.joint.friction = {0.5, 0.3, -0.2, 0.05};
  l.inertia = {1.0, {0.1, 0, 0}, Eigen::Matrix3d::Identity() * 0.01};
  b.add_link(l);
  const Model model = b.build();
  Eigen::VectorXd tau_f(1);
  eldyn::friction_torque(model, Eigen::VectorXd::Constant(1, 2.0), tau_f);
  EXPECT_DOUBLE_EQ(tau_f[0], 0.5 * 2.0 + 0.3 + 0.05);
  eldyn::friction_torque(model, Eigen::VectorXd::Constant(1, -2.0), tau_f);
  EXPECT_DOUBLE_EQ(tau_f[0], -0.5 * 2.0 - 0.2 + 0.05);
  eldyn::friction_torque(model, Eigen::VectorXd::Zero(1), tau_f);
  EXPECT_DOUBLE_EQ(tau_f[0], 0.05);
}

}  // namespace
