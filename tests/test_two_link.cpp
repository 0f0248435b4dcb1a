// The planar two-link arm against its closed form (Spong, Hutchinson & Vidyasagar 2006,
// Ch. 7, the planar elbow manipulator; values from the closed form in
// tests/data/two_link_closed_form.md), built in code.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <eldyn/model_builder.hpp>

namespace {

constexpr double l1 = 1.0, lc1 = 0.5, lc2 = 0.4, m1 = 2.0, m2 = 1.5, I1 = 0.2, I2 = 0.1, g0 = 9.81;

eldyn::Model two_link() {
  eldyn::ModelBuilder b("two_link", "base");
  b.set_gravity({0, -g0, 0});
  Eigen::Matrix3d J1 = Eigen::Vector3d(0.01, I1, I1).asDiagonal();
  Eigen::Matrix3d J2 = Eigen::Vector3d(0.005, I2, I2).asDiagonal();
  eldyn::JointSpec j1{.name = "joint1", .type = eldyn::JointKind::revolute};
  eldyn::JointSpec j2{.name = "joint2", .type = eldyn::JointKind::revolute};
  j2.placement.translation() = Eigen::Vector3d(l1, 0, 0);
  b.add_link({.name = "link1", .parent = "base", .joint = j1, .inertia = {m1, {lc1, 0, 0}, J1}});
  b.add_link({.name = "link2", .parent = "link1", .joint = j2, .inertia = {m2, {lc2, 0, 0}, J2}});
  return b.build();
}

struct ClosedForm {
  Eigen::Matrix2d M, C;
  Eigen::Vector2d g;
};

ClosedForm closed_form(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  ClosedForm r;
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  r.M << m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2,
      m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2, m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2,
      m2 * lc2 * lc2 + I2;
  const double h = -m2 * l1 * lc2 * s2;
  r.C << h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], 0;
  r.g << (m1 * lc1 + m2 * l1) * g0 * std::cos(q[0]) + m2 * lc2 * g0 * std::cos(q[0] + q[1]),
      m2 * lc2 * g0 * std::cos(q[0] + q[1]);
  return r;
}

TEST(TwoLink, MatchesClosedFormAtTheDocumentedStates) {
  const eldyn::Model model = two_link();
  eldyn::Data data(model);
  struct State {
    Eigen::Vector2d q, qd, qdd, tau;
  };
  // S1, S2 and S3 of two_link_closed_form.md, tau as printed there (10 decimals)
  const State states[] = {
      {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {30.4110000000, 5.8860000000}},
      {{0.7853981633974483, 1.0471975511965976},
       {1.0, -0.5},
       {0.5, 2.0},
       {19.0580963408, -0.0037936572}},
      {{-0.7, 2.1}, {-1.5, 2.5}, {-3.0, 1.0}, {14.6401265850, 2.3944822364}},
  };
  for (const State& s : states) {
    const ClosedForm ref = closed_form(s.q, s.qd);
    eldyn::lagrange::inverse_dynamics(model, data, s.q, s.qd, s.qdd);
    EXPECT_LT((data.M - ref.M).norm(), 1e-12 * ref.M.norm());
    EXPECT_LT((data.C - ref.C).norm(), 1e-12 * (1 + ref.C.norm()));
    EXPECT_LT((data.g - ref.g).norm(), 1e-12 * ref.g.norm());
    EXPECT_LT((data.tau - s.tau).norm(), 1e-9);
    const Eigen::Vector2d tau_ref = ref.M * s.qdd + ref.C * s.qd + ref.g;
    EXPECT_LT((data.tau - tau_ref).norm(), 1e-12 * tau_ref.norm());
  }
}

TEST(TwoLink, ChristoffelSymbolsAreTheTextbookOnes) {
  const eldyn::Model model = two_link();
  eldyn::Data data(model);
  const Eigen::Vector2d q(0.3, -1.1);
  eldyn::lagrange::christoffel(model, data, q);
  const double h = -m2 * l1 * lc2 * std::sin(q[1]);
  // c121 = c211 = c221 = h, c112 = -h, all others zero; christoffel[k](i, j) = c_ijk
  auto c = [&](int i, int j, int k) { return data.christoffel[k - 1](i - 1, j - 1); };
  EXPECT_NEAR(c(1, 2, 1), h, 1e-14);
  EXPECT_NEAR(c(2, 1, 1), h, 1e-14);
  EXPECT_NEAR(c(2, 2, 1), h, 1e-14);
  EXPECT_NEAR(c(1, 1, 2), -h, 1e-14);
  EXPECT_NEAR(c(1, 1, 1), 0, 1e-14);
  EXPECT_NEAR(c(1, 2, 2), 0, 1e-14);
  EXPECT_NEAR(c(2, 1, 2), 0, 1e-14);
  EXPECT_NEAR(c(2, 2, 2), 0, 1e-14);
}

}  // namespace
