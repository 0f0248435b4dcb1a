// frame_jacobian in its three reference frames against finite differences of the frame's
// pose: the origin's velocity and the angular velocity, in the root axes, in the frame's axes,
// and the spatial velocity at the root origin.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>

#include "random_robot.hpp"

namespace {

using eldyn::ReferenceFrame;

// [v_o; w] of frame f along qd, by a central difference of its pose (root axes)
Eigen::Matrix<double, 6, 1> twist_by_differences(const eldyn::Model& model, eldyn::Data& data,
                                                 const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd, int f) {
  const double h = 1e-6;
  const Eigen::Isometry3d Xp = eldyn::frame_pose(model, data, q + h * qd, f);
  const Eigen::Isometry3d Xm = eldyn::frame_pose(model, data, q - h * qd, f);
  const Eigen::Matrix3d Rdot = (Xp.linear() - Xm.linear()) / (2 * h);
  const Eigen::Matrix3d W = Rdot * eldyn::frame_pose(model, data, q, f).linear().transpose();
  Eigen::Matrix<double, 6, 1> t;
  t << (Xp.translation() - Xm.translation()) / (2 * h), W(2, 1), W(0, 2), W(1, 0);
  return t;
}

TEST(FrameJacobian, ThreeReferenceFramesMatchTheMotionOfThePose) {
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    std::mt19937_64 rng(seed);
    const eldyn::Model model = eldyn::testing::random_robot(rng);
    eldyn::Data data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    const int f = model.frame_index(model.body(model.n() - 1).name);
    const Eigen::Matrix<double, 6, 1> t = twist_by_differences(model, data, x.q, x.qd, f);
    const Eigen::Isometry3d X = eldyn::frame_pose(model, data, x.q, f);
    eldyn::Matrix6X J(6, model.n());
    const double tol = 1e-7 * (1 + t.norm());
    // local-world-aligned: the origin's velocity and w, root axes
    eldyn::frame_jacobian(model, data, x.q, f, J);
    EXPECT_LT((J * x.qd - t).norm(), tol) << model.name() << " seed " << seed << " aligned";
    // local: both in the frame's axes
    eldyn::frame_jacobian(model, data, x.q, f, J, ReferenceFrame::local);
    Eigen::Matrix<double, 6, 1> local;
    local << X.linear().transpose() * t.head<3>(), X.linear().transpose() * t.tail<3>();
    EXPECT_LT((J * x.qd - local).norm(), tol) << model.name() << " seed " << seed << " local";
    // world: the velocity of the point at the root origin moving with the frame
    eldyn::frame_jacobian(model, data, x.q, f, J, ReferenceFrame::world);
    Eigen::Matrix<double, 6, 1> spatial;
    spatial << t.head<3>() - t.tail<3>().cross(X.translation()), t.tail<3>();
    EXPECT_LT((J * x.qd - spatial).norm(), tol) << model.name() << " seed " << seed << " world";
    // the world Jacobian of the frame's body is the sum of its joints' axes (recursive path)
    eldyn::recursive::jacobians(model, data, x.q);
    const int b = model.frames()[static_cast<size_t>(f)].body;
    for (int j = 0; j < model.n(); ++j) {
      const Eigen::Matrix<double, 6, 1> expected = model.supports(j, b)
                                                       ? Eigen::Matrix<double, 6, 1>(data.J.col(j))
                                                       : Eigen::Matrix<double, 6, 1>::Zero();
      EXPECT_LT((J.col(j) - expected).norm(), 1e-12 * (1 + expected.norm()))
          << model.name() << " seed " << seed << " column " << j;
    }
  }
}

}  // namespace
