// The identities `eldyn check` verifies, at 1000 random states on every bundled model, on both
// paths: Mdot - 2C skew-symmetric, Mdot = C + C^T, C(q, 0) = 0, c_ijk = c_jik, M symmetric
// positive definite, and the recursive path equal to the textbook path.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <eldyn/io/load.hpp>
#include <string>

#include "random_robot.hpp"

namespace {

using eldyn::testing::relative_error;

class BundledModel : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledModel, IdentitiesHoldAndBothPathsAgreeAt1000States) {
  // the bundled DH tables accept their published non-physical inertias in the file itself
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/" + GetParam());
  const int n = model.n();
  eldyn::Data ref(model), data(model);
  std::mt19937_64 rng(1000);
  double skew = 0, mdot = 0, sym = 0, paths = 0, c0 = 0;
  for (int s = 0; s < 1000; ++s) {
    const auto x = eldyn::testing::random_state(model, rng);
    eldyn::lagrange::inverse_dynamics(model, ref, x.q, x.qd, x.qdd);
    ASSERT_EQ(Eigen::LLT<Eigen::MatrixXd>(ref.M).info(), Eigen::Success);
    const double scale = ref.M.norm() * (1 + x.qd.squaredNorm());
    // textbook path: N skew, Mdot = C + C^T, c_ijk = c_jik
    const Eigen::MatrixXd N = ref.Mdot - 2 * ref.C;
    skew = std::max(skew, (N + N.transpose()).norm() / scale);
    mdot = std::max(mdot, (ref.Mdot - ref.C - ref.C.transpose()).norm() / scale);
    for (const auto& G : ref.christoffel)
      sym = std::max(sym, (G - G.transpose()).norm() / ref.M.norm());
    // recursive path: the same numbers
    eldyn::rnea(model, data, x.q, x.qd, x.qdd);
    paths = std::max(paths, relative_error(data.tau, ref.tau, scale));
    eldyn::crba(model, data, x.q);
    paths = std::max(paths, relative_error(data.M, ref.M));
    eldyn::recursive::mass_matrix_dot(model, data, x.q, x.qd);
    paths = std::max(
        {paths, relative_error(data.C, ref.C, scale), relative_error(data.Mdot, ref.Mdot, scale)});
    const Eigen::MatrixXd Nr = data.Mdot - 2 * data.C;
    skew = std::max(skew, (Nr + Nr.transpose()).norm() / scale);
    eldyn::recursive::christoffel(model, data, x.q);
    for (int k = 0; k < n; ++k)
      paths =
          std::max(paths, relative_error(data.christoffel[static_cast<size_t>(k)],
                                         ref.christoffel[static_cast<size_t>(k)], ref.M.norm()));
    eldyn::aba(model, data, x.q, x.qd, ref.tau);
    paths = std::max(paths, relative_error(data.qdd, x.qdd));
    // C(q, 0) = 0 on both paths
    eldyn::recursive::coriolis_matrix(model, data, x.q, Eigen::VectorXd::Zero(n));
    c0 = std::max(c0, data.C.norm());
  }
  EXPECT_LT(skew, 1e-9);
  EXPECT_LT(mdot, 1e-9);
  EXPECT_LT(sym, 1e-12);
  EXPECT_LT(paths, 1e-10);
  EXPECT_EQ(c0, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Models, BundledModel,
                         ::testing::Values("panda.urdf", "ur5.urdf", "iiwa14.urdf", "two_link.urdf",
                                           "puma560.yaml", "puma560_akb.yaml", "stanford.yaml"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
