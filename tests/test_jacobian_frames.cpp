// frame_jacobian in its three reference frames against finite differences of the frame's
// pose: the origin's velocity and the angular velocity, in the root axes, in the frame's axes,
// and the spatial velocity at the root origin.
#include <gtest/gtest.h>

#include <algorithm>
#include <eldyn/eldyn.hpp>
#include <string>
#include <vector>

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

// the names of the tip frames of a model
std::vector<std::string> tip_names(const eldyn::Model& model) {
  std::vector<std::string> names;
  for (int f : eldyn::tip_frames(model))
    names.push_back(model.frames()[static_cast<size_t>(f)].name);
  return names;
}

// a bundled model
eldyn::Model bundled(const std::string& file) {
  return eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
}

TEST(TipFrames, AreTheEndEffectorsOfTheBundledModels) {
  using V = std::vector<std::string>;
  EXPECT_EQ(tip_names(bundled("panda.urdf")), V{"panda_link8"});
  EXPECT_EQ(tip_names(bundled("ur5.urdf")), (V{"ee_link", "tool0"}));
  EXPECT_EQ(tip_names(bundled("iiwa14.urdf")), (V{"iiwa_link_ee_kuka", "iiwa_link_ee"}));
  EXPECT_EQ(tip_names(bundled("two_link.urdf")), V{"tip"});
  // standard DH: the last DH frame hangs from the last body (modified DH: it is the body)
  EXPECT_EQ(tip_names(bundled("puma560.yaml")), V{"link6"});
  // --tip cuts the tree: the Panda up to link 4
  eldyn::LoadOptions o;
  o.urdf.tips = {"panda_link4"};
  const eldyn::Model cut = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf", o);
  EXPECT_EQ(tip_names(cut), V{"panda_link4"});
}

TEST(TipFrames, OfATreeAreTheTipsOfEveryBranchAndNeverTheRoot) {
  // world - a - b - (c with welded c_tool, c_camera), b - d (nothing welded), world - w (welded)
  eldyn::ModelBuilder b("tree", "world");
  const auto link = [&](const std::string& name, const std::string& parent) {
    eldyn::LinkSpec l;
    l.name = name;
    l.parent = parent;
    l.joint = {.name = "j_" + name,
               .type = eldyn::JointKind::revolute,
               .placement = eldyn::Pose(Eigen::Translation3d(0.1, 0, 0)),
               .axis = Eigen::Vector3d::UnitY()};
    l.inertia = {1.0, {0.05, 0, 0}, Eigen::Matrix3d::Identity() * 0.01};
    b.add_link(l);
  };
  link("a", "world");
  link("b", "a");
  link("c", "b");
  link("d", "b");
  b.add_frame("c_tool", "c", eldyn::Pose::Identity());
  b.add_frame("c_camera", "c", eldyn::Pose::Identity());
  b.add_frame("w", "world", eldyn::Pose::Identity());
  const eldyn::Model model = b.build();
  std::vector<std::string> tips = tip_names(model);
  std::sort(tips.begin(), tips.end());
  EXPECT_EQ(tips, (std::vector<std::string>{"c_camera", "c_tool", "d"}));
  // in frame order
  const std::vector<int> f = eldyn::tip_frames(model);
  EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
}

}  // namespace
