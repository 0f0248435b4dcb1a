// The recursive Coriolis matrix, Mdot, C^T qd and Christoffel symbols (coriolis.hpp,
// christoffel.hpp) against the textbook path (lagrange.hpp) and the identities they obey, on
// random chains and trees (revolute and prismatic, fixed links, rotor inertia).
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <stdexcept>

#include "random_robot.hpp"

namespace {

using eldyn::testing::relative_error;

// ||a - b|| over the whole tensor, relative to max(||b||, scale).
double tensor_error(const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b,
                    double scale) {
  double diff = 0, norm = 0;
  for (size_t k = 0; k < b.size(); ++k) {
    diff += (a[k] - b[k]).squaredNorm();
    norm += b[k].squaredNorm();
  }
  return std::sqrt(diff) / std::max(std::sqrt(norm), scale);
}

struct Worst {
  double C = 0, Mdot = 0, Mdot_fd = 0, chr = 0, chr_contract = 0, Cqd = 0, CTqd = 0, C_at_rest = 0,
         chr_sym = 0;
};

// Compares every recursive result with the textbook path at one random state of `model`.
void check(const eldyn::Model& model, std::mt19937_64& rng, Worst& w) {
  const int n = model.n();
  eldyn::Data ref(model), data(model);
  const auto x = eldyn::testing::random_state(model, rng);
  eldyn::lagrange::coriolis_matrix(model, ref, x.q, x.qd);  // christoffel, dM, M, C
  eldyn::lagrange::mass_matrix_dot(model, ref, x.q, x.qd);
  // natural scales: C and the tensor vanish for one joint
  const double sC = ref.M.norm() * x.qd.norm(), sM = ref.M.norm();

  eldyn::recursive::christoffel(model, data, x.q);
  w.chr = std::max(w.chr, tensor_error(data.christoffel, ref.christoffel, sM));
  for (int k = 0; k < n; ++k) {
    const Eigen::MatrixXd& ck = data.christoffel[static_cast<size_t>(k)];
    w.chr_sym = std::max(w.chr_sym, (ck - ck.transpose()).norm() / sM);  // c_ijk = c_jik
  }

  eldyn::recursive::mass_matrix_dot(model, data, x.q, x.qd);  // also C
  w.C = std::max(w.C, relative_error(data.C, ref.C, sC));
  w.Mdot = std::max(w.Mdot, relative_error(data.Mdot, ref.Mdot, sC));
  // Mdot = C + C^T against central differences of CRBA along qd: M(q + h qd) - M(q - h qd) / 2h
  const double h = 1e-6;
  const Eigen::MatrixXd Mdot = data.Mdot;
  eldyn::crba(model, data, x.q + h * x.qd);
  const Eigen::MatrixXd M_plus = data.M;
  eldyn::crba(model, data, x.q - h * x.qd);
  w.Mdot_fd = std::max(w.Mdot_fd, relative_error((M_plus - data.M) / (2 * h), Mdot, sC));
  // C_kj = sum_i c_ijk qd_i, from the recursive tensor
  Eigen::MatrixXd C_from_chr(n, n);
  for (int k = 0; k < n; ++k)
    C_from_chr.row(k) = x.qd.transpose() * data.christoffel[static_cast<size_t>(k)];
  w.chr_contract = std::max(w.chr_contract, relative_error(C_from_chr, data.C, sC));
  // C qd = the RNEA Coriolis forces;  C^T qd
  const double sCqd = ref.M.norm() * x.qd.squaredNorm();
  eldyn::recursive::coriolis_forces(model, data, x.q, x.qd);
  w.Cqd = std::max(w.Cqd, relative_error(Eigen::VectorXd(data.C * x.qd), data.Cqd, sCqd));
  eldyn::recursive::coriolis_transpose_forces(model, data, x.q, x.qd);
  w.CTqd =
      std::max(w.CTqd, relative_error(data.CTqd, Eigen::VectorXd(ref.C.transpose() * x.qd), sCqd));

  // C(q, 0) = 0
  eldyn::recursive::coriolis_matrix(model, data, x.q, Eigen::VectorXd::Zero(n));
  w.C_at_rest = std::max(w.C_at_rest, data.C.norm() / sM);
}

void expect_all_below(const Worst& w, double tol) {
  EXPECT_LT(w.C, tol);
  EXPECT_LT(w.Mdot, tol);
  EXPECT_LT(w.Mdot_fd, 1e-7);  // central differences: O(h^2) truncation, O(eps / h) rounding
  EXPECT_LT(w.chr, tol);
  EXPECT_LT(w.chr_sym, tol);
  EXPECT_LT(w.chr_contract, tol);
  EXPECT_LT(w.Cqd, tol);
  EXPECT_LT(w.CTqd, tol);
  EXPECT_LT(w.C_at_rest, tol);
}

TEST(Coriolis, AgreesWithTheTextbookPathOnRandomRobots) {
  std::mt19937_64 rng(2010);
  Worst w;
  for (int r = 0; r < 250; ++r) check(eldyn::testing::random_robot(rng), rng, w);
  expect_all_below(w, 1e-10);
}

TEST(Coriolis, AgreesOnBranchyTrees) {
  std::mt19937_64 rng(2011);
  eldyn::testing::RandomRobotOptions opt;
  opt.min_joints = 4;
  opt.max_joints = 14;
  opt.branch_probability = 0.7;
  opt.prismatic_probability = 0.4;
  Worst w;
  for (int r = 0; r < 60; ++r) check(eldyn::testing::random_robot(rng, opt), rng, w);
  expect_all_below(w, 1e-10);
}

TEST(Coriolis, AgreesOnLongChains) {
  std::mt19937_64 rng(2012);
  for (int n : {20, 30}) {
    eldyn::testing::RandomRobotOptions opt;
    opt.min_joints = opt.max_joints = n;
    opt.branch_probability = 0;
    Worst w;
    for (int r = 0; r < 3; ++r) check(eldyn::testing::random_robot(rng, opt), rng, w);
    SCOPED_TRACE("chain of " + std::to_string(n));
    expect_all_below(w, 1e-10);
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
