// The recursive Coriolis matrix, Mdot, C^T qd and Christoffel symbols (recursive/coriolis.hpp,
// recursive/christoffel.hpp) against the textbook path (lagrange/christoffel.hpp), and the
// recursive algorithms against each other, on the bundled models and on random chains and trees
// (revolute and prismatic, fixed links, rotor inertia). The identities they obey on both paths
// (N skew, Mdot = dM/dt, C(q, 0) = 0, c_ijk = c_jik) are in test_identities.cpp.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <stdexcept>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// Every recursive Coriolis quantity at x against the textbook path and against the other
// recursive algorithms.
void expect_coriolis_agrees(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  const int n = model.n();
  eldyn::Data ref(model), data(model);
  eldyn::lagrange::compute_all(model, ref, x.q, x.qd);
  // natural sizes: of C and Mdot, of C qd, and of c_ijk (C and the tensor vanish for one joint)
  const double sC = ref.M.norm() * x.qd.norm(), sCqd = ref.M.norm() * x.qd.squaredNorm(),
               sM = ref.M.norm();
  // against the textbook path
  eldyn::recursive::christoffel(model, data, x.q);
  EXPECT_TRUE(agree(at, "c_ijk (recursive::christoffel)", eldyn::testing::stacked(data.christoffel),
                    eldyn::testing::stacked(ref.christoffel), sM, kExact));
  eldyn::recursive::mass_matrix_dot(model, data, x.q, x.qd);  // also C
  EXPECT_TRUE(agree(at, "C (recursive::mass_matrix_dot)", data.C, ref.C, sC, kExact));
  EXPECT_TRUE(agree(at, "Mdot (recursive::mass_matrix_dot)", data.Mdot, ref.Mdot, sC, kExact));
  eldyn::recursive::coriolis_transpose_forces(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "C^T qd (coriolis_transpose_forces)", data.CTqd, ref.C.transpose() * x.qd,
                    sCqd, kExact));
  // the recursive C against the recursive tensor (C_kj = sum_i c_ijk qd_i) and the RNEA bias
  eldyn::recursive::coriolis_matrix(model, data, x.q, x.qd);
  Eigen::MatrixXd C_from_christoffel(n, n);
  for (int k = 0; k < n; ++k)
    C_from_christoffel.row(k) = x.qd.transpose() * data.christoffel[static_cast<size_t>(k)];
  EXPECT_TRUE(agree(at,
                    "C (recursive::coriolis_matrix) against sum_i c_ijk qd_i of "
                    "recursive::christoffel",
                    data.C, C_from_christoffel, sC, kExact));
  eldyn::recursive::coriolis_forces(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "C qd (recursive::coriolis_matrix times qd, against coriolis_forces)",
                    data.C * x.qd, data.Cqd, sCqd, kExact));
}

TEST(Coriolis, AgreesWithTheTextbookPathOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(1005);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 50, expect_coriolis_agrees);
}

TEST(Coriolis, AgreesWithTheTextbookPathOnRandomRobots) {
  auto robots = eldyn::testing::random_robots(36000, 250);
  eldyn::testing::for_each_state(robots, 1, expect_coriolis_agrees);
}

TEST(Coriolis, AgreesOnBranchyTrees) {
  eldyn::testing::RandomRobotOptions opt;
  opt.min_joints = 4;
  opt.max_joints = 14;
  opt.branch_probability = 0.7;
  opt.prismatic_probability = 0.4;
  auto robots = eldyn::testing::random_robots(37000, 60, opt);
  eldyn::testing::for_each_state(robots, 1, expect_coriolis_agrees);
}

TEST(Coriolis, AgreesOnLongChains) {
  for (int n : {20, 30}) {
    eldyn::testing::RandomRobotOptions opt;
    opt.min_joints = opt.max_joints = n;
    opt.branch_probability = 0;
    auto robots = eldyn::testing::random_robots(38000 + static_cast<std::uint64_t>(n), 3, opt);
    eldyn::testing::for_each_state(robots, 1, expect_coriolis_agrees);
  }
}

TEST(Coriolis, RejectsBadSizes) {
  std::mt19937_64 rng(2013);
  const eldyn::Model model = eldyn::testing::random_robot(rng);
  eldyn::Data data(model);
  const Eigen::VectorXd good = Eigen::VectorXd::Zero(model.n()),
                        bad = Eigen::VectorXd::Zero(model.n() + 1);
  EXPECT_THROW(eldyn::recursive::coriolis_matrix(model, data, bad, good), std::invalid_argument);
  EXPECT_THROW(eldyn::recursive::mass_matrix_dot(model, data, good, bad), std::invalid_argument);
  EXPECT_THROW(eldyn::recursive::coriolis_transpose_forces(model, data, good, bad),
               std::invalid_argument);
  EXPECT_THROW(eldyn::recursive::christoffel(model, data, bad), std::invalid_argument);
}

}  // namespace
