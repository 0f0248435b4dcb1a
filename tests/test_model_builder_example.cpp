// The example of include/eldyn/model_builder.hpp's header comment, verbatim, compiles and builds
// the planar two-link arm it describes: its size, masses, M(q) and g(q) against the closed form
// of a planar two-link arm.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <numbers>

namespace {

// the example of model_builder.hpp, verbatim (its layout too: clang-format off)
eldyn::Model example_model() {
  // clang-format off
  eldyn::ModelBuilder b("two_link", "base");
  b.set_gravity({0, -9.81, 0});
  b.add_link({.name = "link1", .parent = "base",
              .joint = {.name = "joint1", .type = eldyn::JointKind::revolute},
              .inertia = {2.0, {0.5, 0, 0}, Eigen::Matrix3d::Identity() * 0.2}});
  b.add_link({.name = "link2", .parent = "link1",
              .joint = {.name = "joint2", .type = eldyn::JointKind::revolute,
                        .placement = eldyn::Pose(Eigen::Translation3d(1, 0, 0))},
              .inertia = {1.0, {0.4, 0, 0}, Eigen::Matrix3d::Identity() * 0.1}});
  eldyn::Model model = b.build();
  // clang-format on
  return model;
}

TEST(ModelBuilderExample, HasTwoJointsWithTheGivenMasses) {
  const eldyn::Model model = example_model();
  EXPECT_EQ(model.name(), "two_link");
  EXPECT_EQ(model.root_name(), "base");
  ASSERT_EQ(model.n(), 2);
  EXPECT_EQ(model.joint_names(), (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(model.body(0).inertia.mass, 2.0);
  EXPECT_EQ(model.body(1).inertia.mass, 1.0);
  EXPECT_EQ(model.parent(1), 0);
  EXPECT_TRUE(model.warnings().empty());
}

// Planar two-link arm, link lengths l1 = 1, centres of mass at r1 = 0.5 and r2 = 0.4 along the
// links, masses m1 = 2 and m2 = 1, inertias about z I1 = 0.2 and I2 = 0.1, gravity 9.81 along -y:
//   M11 = I1 + m1 r1^2 + I2 + m2 (l1^2 + r2^2 + 2 l1 r2 cos q2) = 1.96 + 0.8 cos q2
//   M12 = I2 + m2 (r2^2 + l1 r2 cos q2) = 0.26 + 0.4 cos q2,   M22 = I2 + m2 r2^2 = 0.26
//   g1 = 9.81 ((m1 r1 + m2 l1) cos q1 + m2 r2 cos(q1 + q2)) = 9.81 (2 cos q1 + 0.4 cos(q1 + q2))
//   g2 = 9.81 m2 r2 cos(q1 + q2) = 9.81 * 0.4 cos(q1 + q2)
TEST(ModelBuilderExample, MassMatrixAndGravityMatchTheClosedForm) {
  const eldyn::Model model = example_model();
  eldyn::Data data(model);
  const Eigen::Vector2d q(0.3, std::numbers::pi / 3);  // cos q2 = 1/2
  Eigen::Matrix2d M;
  M << 2.36, 0.46, 0.46, 0.26;
  const Eigen::Vector2d g(9.81 * (2 * std::cos(0.3) + 0.4 * std::cos(0.3 + std::numbers::pi / 3)),
                          9.81 * 0.4 * std::cos(0.3 + std::numbers::pi / 3));
  // the recursive path
  eldyn::crba(model, data, q);
  EXPECT_LT((data.M - M).norm(), 1e-12) << data.M;
  eldyn::recursive::gravity(model, data, q);
  EXPECT_LT((data.g - g).norm(), 1e-12) << data.g;
  // the textbook path
  eldyn::lagrange::mass_matrix(model, data, q);
  EXPECT_LT((data.M - M).norm(), 1e-12) << data.M;
  eldyn::lagrange::gravity(model, data, q);
  EXPECT_LT((data.g - g).norm(), 1e-12) << data.g;
}

}  // namespace
