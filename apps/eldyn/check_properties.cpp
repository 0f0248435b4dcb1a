// Error measures of the identities of the Euler-Lagrange model (Spong 2006, Ch. 7):
// M symmetric positive definite, N = Mdot - 2C skew, Mdot = C + C^T = dM/dt, C(q, 0) = 0,
// c_ijk = c_jik, the power balance dE/dt = qd^T (tau - tau_f), and recursive = textbook path.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <eldyn/eldyn.hpp>
#include <limits>
#include <type_traits>

#include "check.hpp"

namespace eldyn::cli {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Step of the finite differences of M along qd (divided by max(1, |qd|)) and of E along t.
constexpr double kStepM = 1e-4;
constexpr double kStepE = 1e-3;

// err / scale, 0 when err = 0 (scale floored so that a zero scale cannot divide)
double relative(double err, double scale) {
  if (err == 0) return 0;
  return err / std::max(scale, std::numeric_limits<double>::min());
}

// max |entry|, 0 for an empty matrix
double max_abs(const MatrixXd& m) {
  return m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
}

// 4th-order central difference (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / (12 h) of f at 0
template <class F>
std::invoke_result_t<F, double> five_point(F f, double h) {
  return ((f(-2 * h) - f(2 * h)) + 8 * (f(h) - f(-h))) / (12 * h);
}

// smallest eigenvalue of M, -inf when the Cholesky factorization fails
double smallest_eigenvalue(const MatrixXd& M) {
  if (Eigen::LLT<MatrixXd>(M).info() != Eigen::Success)
    return -std::numeric_limits<double>::infinity();
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

// M(q) on the chosen path
const MatrixXd& mass(const Model& model, Data& data, const VectorXd& q, bool recursive) {
  if (recursive)
    crba(model, data, q);
  else
    lagrange::mass_matrix(model, data, q);
  return data.M;
}

// E = 1/2 qd^T M qd + P
double energy(const Model& model, Data& data, const VectorXd& q, const VectorXd& qd,
              bool recursive) {
  return 0.5 * qd.dot(mass(model, data, q, recursive) * qd) +
         lagrange::potential_energy(model, data, q);
}

// dM/dt along qd by finite differences of M, against C + C^T and the analytic Mdot
double mdot_error(const Model& model, Data& data, const State& s, const MatrixXd& C,
                  const MatrixXd& Mdot, double scale, bool recursive) {
  const double h = kStepM / std::max(1.0, s.qd.lpNorm<Eigen::Infinity>());
  const MatrixXd fd = five_point(
      [&](double t) -> MatrixXd { return mass(model, data, s.q + t * s.qd, recursive); }, h);
  const double err = std::max(max_abs(fd - C - C.transpose()), max_abs(fd - Mdot));
  return relative(err, scale);
}

// dE/dt along q(t) = q + qd t + qdd t^2/2 by finite differences, against qd^T (tau - tau_f)
double energy_error(const Model& model, Data& data, const State& s, const VectorXd& tau,
                    const VectorXd& tau_f, double power_scale, bool recursive) {
  const double h =
      kStepE / std::max({1.0, s.qd.lpNorm<Eigen::Infinity>(), s.qdd.lpNorm<Eigen::Infinity>()});
  const double dE = five_point(
      [&](double t) {
        const VectorXd q = s.q + s.qd * t + s.qdd * (t * t / 2), qd = s.qd + s.qdd * t;
        return energy(model, data, q, qd, recursive);
      },
      h);
  return relative(std::abs(dE - s.qd.dot(tau - tau_f)), power_scale);
}

// max |c_ijk - c_jik| over max |c_ijk|
double christoffel_symmetry(const std::vector<MatrixXd>& c) {
  double err = 0, scale = 0;
  for (const MatrixXd& ck : c) {
    err = std::max(err, max_abs(ck - ck.transpose()));
    scale = std::max(scale, max_abs(ck));
  }
  return relative(err, scale);
}

// relative difference of two matrices, against a floor
double rel(const MatrixXd& a, const MatrixXd& b, double floor) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

// largest relative difference between the recursive and the textbook path: tau, M, C, Mdot, g,
// c_ijk, and ABA's qdd for the textbook tau
double paths_difference(const Model& model, Data& data, const State& s) {
  lagrange::inverse_dynamics(model, data, s.q, s.qd, s.qdd);
  const MatrixXd M = data.M, C = data.C, Mdot = data.Mdot;
  const VectorXd tau = data.tau, g = data.g;
  const std::vector<MatrixXd> c = data.christoffel;
  const double scale = M.norm() * (1 + s.qd.squaredNorm()) + g.norm();
  double e = 0;
  rnea(model, data, s.q, s.qd, s.qdd);
  e = std::max(e, rel(data.tau, tau, scale));
  crba(model, data, s.q);
  e = std::max(e, rel(data.M, M, scale));
  recursive::compute_all(model, data, s.q, s.qd);
  e = std::max({e, rel(data.C, C, scale), rel(data.Mdot, Mdot, scale)});
  e = std::max(e, rel(data.g, g, scale));
  for (size_t k = 0; k < c.size(); ++k) e = std::max(e, rel(data.christoffel[k], c[k], M.norm()));
  aba(model, data, s.q, s.qd, tau);
  return std::max(e, rel(data.qdd, s.qdd, 1e-9 * (1 + s.qdd.norm())));
}

}  // namespace

const std::vector<Property>& properties() {
  static const std::vector<Property> p{
      {"M symmetric", "max|M - M^T| / max|M|", 1e-12},
      {"M positive definite", "smallest eigenvalue of M (Cholesky must succeed)", 0, true},
      {"N = Mdot - 2C skew-symmetric", "max|N + N^T| / S, S = max|Mdot| + max|C| + max|M| max|qd|",
       1e-10},
      {"Mdot = C + C^T = dM/dt (5-point FD)", "max(|FD - (C + C^T)|, |FD - Mdot|) / S", 1e-7},
      {"C(q, 0) = 0", "max|C(q, 0)| / max|c_ijk|", 1e-14},
      {"c_ijk = c_jik", "max|c_ijk - c_jik| / max|c_ijk|", 1e-12},
      {"dE/dt = qd^T (tau - tau_f) (5-point FD)",
       "|dE/dt - qd^T (tau - tau_f)| / sum|qd_i| (|M qdd| + |C qd| + |g|)_i", 1e-7},
      {"recursive = textbook path (tau, M, C, Mdot, g, c_ijk, ABA qdd)",
       "max ||recursive - textbook|| / (||M|| (1 + |qd|^2) + ||g||)", 1e-10},
  };
  return p;
}

std::vector<double> property_errors(const Model& model, Data& data, const State& s,
                                    bool recursive) {
  // tau by inverse dynamics, with M, C, Mdot, christoffel, g, tau_f at (q, qd)
  if (recursive) {
    rnea(model, data, s.q, s.qd, s.qdd);
    recursive::compute_all(model, data, s.q, s.qd);
  } else {
    lagrange::inverse_dynamics(model, data, s.q, s.qd, s.qdd);
  }
  const MatrixXd M = data.M, C = data.C, Mdot = data.Mdot;
  const std::vector<MatrixXd> c = data.christoffel;
  const VectorXd tau = data.tau, tau_f = data.tau_f;
  const double power_scale =
      s.qd.cwiseAbs().dot((M * s.qdd).cwiseAbs() + (C * s.qd).cwiseAbs() + data.g.cwiseAbs());
  std::vector<double> e;
  e.push_back(relative(max_abs(M - M.transpose()), max_abs(M)));
  e.push_back(smallest_eigenvalue(M));
  // the size of Mdot-like matrices; max|M| |qd| keeps it away from 0 when C and Mdot vanish
  const double mdot_scale =
      max_abs(Mdot) + max_abs(C) + max_abs(M) * s.qd.lpNorm<Eigen::Infinity>();
  const MatrixXd N = Mdot - 2 * C;
  e.push_back(relative(max_abs(N + N.transpose()), mdot_scale));
  e.push_back(mdot_error(model, data, s, C, Mdot, mdot_scale, recursive));
  // C(q, 0) at zero velocity
  if (recursive)
    recursive::coriolis_matrix(model, data, s.q, VectorXd::Zero(model.n()));
  else
    lagrange::coriolis_matrix(model, data, s.q, VectorXd::Zero(model.n()));
  e.push_back(relative(max_abs(data.C), [&] {
    double m = 0;
    for (const MatrixXd& ck : c) m = std::max(m, max_abs(ck));
    return m;
  }()));
  e.push_back(christoffel_symmetry(c));
  e.push_back(energy_error(model, data, s, tau, tau_f, power_scale, recursive));
  e.push_back(paths_difference(model, data, s));
  // a non-finite input to any measure makes it NaN
  const bool finite = M.allFinite() && C.allFinite() && Mdot.allFinite() && tau.allFinite();
  if (!finite) std::fill(e.begin(), e.end(), std::numeric_limits<double>::quiet_NaN());
  return e;
}

}  // namespace eldyn::cli
