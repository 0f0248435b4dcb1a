// The packed spatial algebra (src/algebra/packed.hpp, joint.hpp's packed overloads) against the
// plain spatial.hpp operations it replaces in the hot loops, on random transforms, inertias and
// vectors. Both are exact formulas for the same quantities, so they agree to rounding.
#include <gtest/gtest.h>

#include "algebra/joint.hpp"
#include "algebra/packed.hpp"
#include "algebra/packed_convert.hpp"
#include "algebra/spatial.hpp"
#include "random_robot.hpp"

namespace {

using namespace eldyn;
using eldyn::testing::random_inertia;
using eldyn::testing::random_rotation;
using eldyn::testing::random_vector;

constexpr double kTol = 1e-13;

Eigen::Matrix<double, 6, 1> six(const packed::Force& f) {
  Eigen::Matrix<double, 6, 1> x;
  x << packed::to_eigen(f.n), packed::to_eigen(f.f);
  return x;
}
Eigen::Matrix<double, 6, 1> six(const packed::Motion& m) {
  Eigen::Matrix<double, 6, 1> x;
  x << packed::to_eigen(m.w), packed::to_eigen(m.v);
  return x;
}
Eigen::Matrix<double, 6, 1> six(const spatial::Force& f) {
  Eigen::Matrix<double, 6, 1> x;
  x << f.n, f.f;
  return x;
}
Eigen::Matrix<double, 6, 1> six(const spatial::Motion& m) {
  Eigen::Matrix<double, 6, 1> x;
  x << m.w, m.v;
  return x;
}
// The 6x6 matrix of an articulated inertia, [A B; B^T D].
Eigen::Matrix<double, 6, 6> six(const spatial::ArticulatedInertia& I) {
  Eigen::Matrix<double, 6, 6> M;
  M << I.A, I.B, I.B.transpose(), I.D;
  return M;
}
Eigen::Matrix<double, 6, 6> six(const packed::ArticulatedInertia& I) {
  Eigen::Matrix<double, 6, 6> M;
  for (int k = 0; k < 6; ++k) M.col(k) = six(I.col[k]);
  return M;
}
// lane 3 of every packed vector stays 0
bool lane3_zero(const packed::Force& f) {
  return f.n[3] == 0 && f.f[3] == 0;
}
bool lane3_zero(const packed::Motion& m) {
  return m.w[3] == 0 && m.v[3] == 0;
}

struct Sample {
  spatial::Transform X;
  spatial::Inertia I;
  spatial::Motion m;
  spatial::Force f;
};

Sample draw(std::mt19937_64& rng) {
  Sample s;
  s.X.E = random_rotation(rng);
  s.X.r = random_vector(rng, 1.0);
  const RigidInertia ri = random_inertia(rng);
  s.I = spatial::Inertia::from_com(ri.mass, ri.com, ri.inertia);
  s.m = {random_vector(rng, 2.0), random_vector(rng, 2.0)};
  s.f = {random_vector(rng, 2.0), random_vector(rng, 2.0)};
  return s;
}

TEST(Packed, TransformsAndProductsMatchSpatial) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Sample s = draw(rng);
    const packed::Transform X = packed::load(s.X);
    const packed::Motion m = packed::load(s.m);
    const packed::Force f = packed::load(s.f);
    EXPECT_LT((six(packed::apply(X, m)) - six(s.X.apply(s.m))).norm(), kTol);
    EXPECT_LT((six(packed::apply_transpose(X, f)) - six(s.X.apply_transpose(s.f))).norm(), kTol);
    EXPECT_LT((six(packed::apply_inverse(X, m)) - six(s.X.apply_inverse(s.m))).norm(), kTol);
    EXPECT_TRUE(lane3_zero(packed::apply(X, m)) && lane3_zero(packed::apply_transpose(X, f)));
    // composition: (CXB)(BXA) applied = CXB applied after BXA
    const Sample s2 = draw(rng);
    const packed::Transform XC = packed::compose(packed::load(s2.X), X);
    EXPECT_LT((six(packed::apply(XC, m)) - six(s2.X.apply(s.X.apply(s.m)))).norm(), kTol);
    EXPECT_LT(
        (six(packed::apply_transpose(XC, f)) - six(s.X.apply_transpose(s2.X.apply_transpose(s.f))))
            .norm(),
        kTol);
    // the back part of the composition, composed on its own
    const packed::BackTransform BC = packed::compose(packed::load(s2.X), packed::back(X));
    EXPECT_LT(
        (six(packed::apply_transpose(BC, f)) - six(s.X.apply_transpose(s2.X.apply_transpose(s.f))))
            .norm(),
        kTol);
    EXPECT_LT((six(packed::apply_inverse(BC, m)) - six(s.X.apply_inverse(s2.X.apply_inverse(s.m))))
                  .norm(),
              kTol);
    // cross products and the dot product
    const packed::Motion m2 = packed::load(s2.m);
    EXPECT_LT((six(packed::cross(m, f)) - six(spatial::cross(s.m, s.f))).norm(), kTol);
    EXPECT_LT((six(packed::cross(m, m2)) - six(spatial::cross(s.m, s2.m))).norm(), kTol);
    EXPECT_NEAR(packed::dot(m, f), s.m.dot_force(s.f), kTol);
    // rigid inertia: I m, X^T I X
    const packed::Inertia I = packed::load(s.I);
    EXPECT_LT((six(I * m) - six(s.I * s.m)).norm(), kTol);
    const packed::Inertia IA = packed::transformed_back(I, X);
    const spatial::Inertia IA_ref = s.I.transformed_back(s.X);
    EXPECT_LT((six(IA * m) - six(IA_ref * s.m)).norm(), kTol);
    EXPECT_NEAR(IA.m, IA_ref.m, kTol);
    // articulated inertia: from, product, rank-one update, X^T IA X
    spatial::ArticulatedInertia A_ref = spatial::ArticulatedInertia::from(s.I);
    packed::ArticulatedInertia A = packed::as_articulated(I);
    EXPECT_LT((six(A) - six(A_ref)).norm(), kTol);
    A_ref.subtract_outer(s.f, 0.25);
    packed::subtract_outer(A, f, 0.25);
    EXPECT_LT((six(A) - six(A_ref)).norm(), kTol);
    EXPECT_LT((six(A * m) - six(A_ref * s.m)).norm(), kTol);
    EXPECT_LT((six(packed::transformed_back(A, X)) - six(A_ref.transformed_back(s.X))).norm(),
              1e-12);
  }
}

TEST(Packed, JointOperationsMatchSpatial) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(-3.5, 3.5);
  for (int trial = 0; trial < 200; ++trial) {
    const Sample s = draw(rng);
    const JointType type = trial % 2 == 0 ? JointType::revolute : JointType::prismatic;
    const double q = angle(rng), x = angle(rng);
    spatial::Transform X_ref;
    joint::transform(type, q, std::sin(q), std::cos(q), s.X, X_ref);
    packed::Transform X;
    joint::transform(type, q, std::sin(q), std::cos(q), packed::load(s.X), X);
    const packed::Motion m = packed::load(s.m);
    EXPECT_LT((six(packed::apply(X, m)) - six(X_ref.apply(s.m))).norm(), kTol);
    EXPECT_LT((six(packed::apply_transpose(X, packed::load(s.f))) - six(X_ref.apply_transpose(s.f)))
                  .norm(),
              kTol);
    // S x added, S^T f, m x (S x), I S, IA S, 0X_i S
    packed::Motion mS = m;
    joint::add_S_times(type, x, mS);
    EXPECT_LT((six(mS) - six(s.m + joint::S_times(type, x))).norm(), kTol);
    EXPECT_EQ(joint::S_transpose(type, packed::load(s.f)), joint::S_transpose(type, s.f));
    EXPECT_LT((six(joint::cross_S(type, m, x)) - six(joint::cross_S(type, s.m, x))).norm(), kTol);
    EXPECT_TRUE(lane3_zero(joint::cross_S(type, m, x)));
    const packed::Inertia I = packed::load(s.I);
    EXPECT_LT((six(joint::I_S(type, I)) - six(joint::I_S(type, s.I))).norm(), kTol);
    const spatial::ArticulatedInertia A_ref = spatial::ArticulatedInertia::from(s.I);
    EXPECT_LT(
        (six(joint::I_S(type, packed::as_articulated(I))) - six(joint::I_S(type, A_ref))).norm(),
        kTol);
    EXPECT_LT((six(joint::S_transformed_back(type, packed::back(X))) -
               six(joint::S_transformed_back(type, X_ref)))
                  .norm(),
              kTol);
  }
}

}  // namespace
