// Error measures of the identities of the Euler-Lagrange model (identities.hpp).
//
// The state's vectors belong to the caller, whose Eigen may align its buffers less than the
// library's does: they are read through VectorRef (no alignment assumed) and never resized.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/identities.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/dynamics.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>
#include <eldyn/recursive/aba.hpp>
#include <eldyn/recursive/compute_all.hpp>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/recursive/rnea.hpp>
#include <limits>

namespace eldyn::identities {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using lagrange::Factorization;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The caller's state, read without assuming the alignment of its buffers.
struct StateRef {
  VectorRef q, qd, qdd;
  explicit StateRef(const State& s) : q(s.q), qd(s.qd), qdd(s.qdd) {}
};

// The quantities at one state on one path, copied out of the Data the measures reuse.
struct Quantities {
  MatrixXd M, C, Mdot;
  std::vector<MatrixXd> christoffel;
  VectorXd g, tau, tau_f;
  MatrixXd C_christoffel;  ///< the Christoffel C; C is the chosen factorization's

  bool finite() const {
    return M.allFinite() && C.allFinite() && Mdot.allFinite() && tau.allFinite() &&
           C_christoffel.allFinite();
  }
};

// throws ArgumentError unless f is a Factorization that `path` computes
void check_factorization(Path path, Factorization f) {
  if (f != Factorization::christoffel && f != Factorization::alternative)
    throw ArgumentError("factorization: not a Factorization (" +
                        std::to_string(static_cast<int>(f)) + ")");
  if (path == Path::recursive && f != Factorization::christoffel)
    throw ArgumentError(std::string("factorization: ") + lagrange::to_string(f) +
                        " is on the textbook path only (Path::lagrange); the recursive path "
                        "computes the Christoffel C");
}

// tau by inverse dynamics, with M, C, Mdot, c_ijk, g and tau_f at (q, qd), on `path`; C and
// tau = M qdd + C qd + g + tau_f from factorization f
Quantities evaluate(const Model& model, Data& data, const StateRef& s, Path path,
                    Factorization f = Factorization::christoffel) {
  check_factorization(path, f);
  if (path == Path::recursive) {
    rnea(model, data, s.q, s.qd, s.qdd);
    recursive::compute_all(model, data, s.q, s.qd);
  } else {
    lagrange::inverse_dynamics(model, data, s.q, s.qd, s.qdd);
  }
  Quantities x{data.M, data.C, data.Mdot, data.christoffel, data.g, data.tau, data.tau_f, data.C};
  if (f == Factorization::alternative) {
    lagrange::alternative_coriolis_matrix(model, data, s.q, s.qd);
    x.C = data.C;
    x.tau = x.M * s.qdd + x.C * s.qd + x.g + x.tau_f;
  }
  return x;
}

// err / scale, 0 when err = 0 (scale floored so that a zero scale cannot divide)
double relative(double err, double scale) {
  if (err == 0) return 0;
  return err / std::max(scale, std::numeric_limits<double>::min());
}

// max |entry|, 0 for an empty matrix
double max_abs(const MatrixXd& m) {
  return m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
}

// max |c_ijk| over the whole tensor
double max_abs(const std::vector<MatrixXd>& c) {
  double m = 0;
  for (const MatrixXd& ck : c) m = std::max(m, max_abs(ck));
  return m;
}

// the size of Mdot-like matrices; max|M| max|qd| keeps it away from 0 when C and Mdot vanish
double mdot_scale(const Quantities& x, const StateRef& s) {
  return max_abs(x.Mdot) + max_abs(x.C) + max_abs(x.M) * s.qd.lpNorm<Eigen::Infinity>();
}

// M(q) on `path`
const MatrixXd& mass(const Model& model, Data& data, const VectorRef& q, Path path) {
  if (path == Path::recursive)
    crba(model, data, q);
  else
    lagrange::mass_matrix(model, data, q);
  return data.M;
}

// E = 1/2 qd^T M qd + P on `path`
double energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, Path path) {
  return 0.5 * qd.dot(mass(model, data, q, path) * qd) + lagrange::potential_energy(model, data, q);
}

// C(q, 0) on `path`, factorization f
const MatrixXd& coriolis_at_zero_velocity(const Model& model, Data& data, const VectorRef& q,
                                          Path path, Factorization f) {
  const VectorXd zero = VectorXd::Zero(model.n());
  if (path == Path::recursive)
    recursive::coriolis_matrix(model, data, q, zero);
  else
    lagrange::coriolis_matrix(model, data, q, zero, f);
  return data.C;
}

// ||a - b|| / max(||b||, floor)
double rel(const MatrixXd& a, const MatrixXd& b, double floor) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

}  // namespace

const char* to_string(Path path) {
  return path == Path::recursive ? "recursive" : "lagrange";
}

bool passes(const Property& p, double value) {
  if (std::isnan(value)) return false;
  return p.lower_bound ? value > p.tolerance : value <= p.tolerance;
}

double mass_matrix_asymmetry(const Model& model, Data& data, const State& state, Path path) {
  const Quantities x = evaluate(model, data, StateRef(state), path);
  if (!x.finite()) return kNaN;
  return relative(max_abs(x.M - x.M.transpose()), max_abs(x.M));
}

double mass_matrix_smallest_eigenvalue(const Model& model, Data& data, const State& state,
                                       Path path) {
  const Quantities x = evaluate(model, data, StateRef(state), path);
  if (!x.finite()) return kNaN;
  if (Eigen::LLT<MatrixXd>(x.M).info() != Eigen::Success)
    return -std::numeric_limits<double>::infinity();
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(x.M, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

double skew_symmetry_error(const Model& model, Data& data, const State& state, Path path) {
  return skew_symmetry_error(model, data, state, path, Factorization::christoffel);
}

double skew_symmetry_error(const Model& model, Data& data, const State& state, Path path,
                           Factorization f) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, path, f);
  if (!x.finite()) return kNaN;
  const MatrixXd N = x.Mdot - 2 * x.C;
  return relative(max_abs(N + N.transpose()), mdot_scale(x, s));
}

double mass_matrix_dot_error(const Model& model, Data& data, const State& state, Path path) {
  return mass_matrix_dot_error(model, data, state, path, Factorization::christoffel);
}

double mass_matrix_dot_error(const Model& model, Data& data, const State& state, Path path,
                             Factorization f) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, path, f);
  if (!x.finite()) return kNaN;
  // dM/dt along qd by finite differences of M
  const double h = mass_matrix_step / std::max(1.0, s.qd.lpNorm<Eigen::Infinity>());
  const MatrixXd fd =
      five_point([&](double t) -> MatrixXd { return mass(model, data, s.q + t * s.qd, path); }, h);
  // C + C^T = Mdot is the Christoffel factorization's (the alternative C' breaks it)
  double err = max_abs(fd - x.Mdot);
  if (f == Factorization::christoffel) err = std::max(max_abs(fd - x.C - x.C.transpose()), err);
  return relative(err, mdot_scale(x, s));
}

double coriolis_at_rest(const Model& model, Data& data, const State& state, Path path) {
  return coriolis_at_rest(model, data, state, path, Factorization::christoffel);
}

double coriolis_at_rest(const Model& model, Data& data, const State& state, Path path,
                        Factorization f) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, path, f);
  if (!x.finite()) return kNaN;
  return relative(max_abs(coriolis_at_zero_velocity(model, data, s.q, path, f)),
                  max_abs(x.christoffel));
}

double christoffel_asymmetry(const Model& model, Data& data, const State& state, Path path) {
  const Quantities x = evaluate(model, data, StateRef(state), path);
  if (!x.finite()) return kNaN;
  double err = 0;
  for (const MatrixXd& ck : x.christoffel) err = std::max(err, max_abs(ck - ck.transpose()));
  return relative(err, max_abs(x.christoffel));
}

double power_balance_error(const Model& model, Data& data, const State& state, Path path) {
  return power_balance_error(model, data, state, path, Factorization::christoffel);
}

double power_balance_error(const Model& model, Data& data, const State& state, Path path,
                           Factorization f) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, path, f);
  if (!x.finite()) return kNaN;
  const double power_scale =
      s.qd.cwiseAbs().dot((x.M * s.qdd).cwiseAbs() + (x.C * s.qd).cwiseAbs() + x.g.cwiseAbs());
  // dE/dt along q(t) = q + qd t + qdd t^2 / 2 by finite differences of E
  const double h = energy_step /
                   std::max({1.0, s.qd.lpNorm<Eigen::Infinity>(), s.qdd.lpNorm<Eigen::Infinity>()});
  const double dE = five_point(
      [&](double t) {
        const VectorXd q = s.q + s.qd * t + s.qdd * (t * t / 2), qd = s.qd + s.qdd * t;
        return energy(model, data, q, qd, path);
      },
      h);
  return relative(std::abs(dE - s.qd.dot(x.tau - x.tau_f)), power_scale);
}

double factorization_product_error(const Model& model, Data& data, const State& state, Path path,
                                   Factorization f) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, path, f);
  if (!x.finite()) return kNaN;
  const double err = max_abs(x.C * s.qd - x.C_christoffel * s.qd);
  return relative(err, mdot_scale(x, s) * s.qd.lpNorm<Eigen::Infinity>());
}

double velocity_quadratic_form_error(const Model& model, Data& data, const State& state, Path path,
                                     Factorization f) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, path, f);
  if (!x.finite()) return kNaN;
  const MatrixXd N = x.Mdot - 2 * x.C;
  return relative(std::abs(s.qd.dot(N * s.qd)), s.qd.squaredNorm() * mdot_scale(x, s));
}

double paths_difference(const Model& model, Data& data, const State& state, Path) {
  const StateRef s(state);
  const Quantities x = evaluate(model, data, s, Path::lagrange);
  if (!x.finite()) return kNaN;
  const double scale = x.M.norm() * (1 + s.qd.squaredNorm()) + x.g.norm();
  // tau, M, C, Mdot, g, c_ijk of the recursive path against the textbook's
  rnea(model, data, s.q, s.qd, s.qdd);
  double e = rel(data.tau, x.tau, scale);
  crba(model, data, s.q);
  e = std::max(e, rel(data.M, x.M, scale));
  recursive::compute_all(model, data, s.q, s.qd);
  e = std::max(
      {e, rel(data.C, x.C, scale), rel(data.Mdot, x.Mdot, scale), rel(data.g, x.g, scale)});
  for (size_t k = 0; k < x.christoffel.size(); ++k)
    e = std::max(e, rel(data.christoffel[k], x.christoffel[k], x.M.norm()));
  // ABA at the textbook tau gives back qdd
  aba(model, data, s.q, s.qd, x.tau);
  return std::max(e, rel(data.qdd, s.qdd, 1e-9 * (1 + s.qdd.norm())));
}

const std::vector<Property>& properties() {
  static const std::vector<Property> p{
      {"M symmetric", "max|M - M^T| / max|M|", 1e-12, false, mass_matrix_asymmetry},
      {"M positive definite", "smallest eigenvalue of M (Cholesky must succeed)", 0, true,
       mass_matrix_smallest_eigenvalue},
      {"N = Mdot - 2C skew-symmetric", "max|N + N^T| / S, S = max|Mdot| + max|C| + max|M| max|qd|",
       1e-10, false, skew_symmetry_error},
      {"Mdot = C + C^T = dM/dt (5-point FD)", "max(|FD - (C + C^T)|, |FD - Mdot|) / S", 1e-7, false,
       mass_matrix_dot_error},
      {"C(q, 0) = 0", "max|C(q, 0)| / max|c_ijk|", 1e-14, false, coriolis_at_rest},
      {"c_ijk = c_jik", "max|c_ijk - c_jik| / max|c_ijk|", 1e-12, false, christoffel_asymmetry},
      {"dE/dt = qd^T (tau - tau_f) (5-point FD)",
       "|dE/dt - qd^T (tau - tau_f)| / sum|qd_i| (|M qdd| + |C qd| + |g|)_i", 1e-7, false,
       power_balance_error},
      {"recursive = textbook path (tau, M, C, Mdot, g, c_ijk, ABA qdd)",
       "max ||recursive - textbook|| / (||M|| (1 + |qd|^2) + ||g||)", 1e-10, false,
       paths_difference},
  };
  return p;
}

namespace {

// The measure F taken on the alternative factorization, as a plain Measure.
template <double (*F)(const Model&, Data&, const State&, Path, Factorization)>
double on_alternative(const Model& m, Data& d, const State& s, Path path) {
  return F(m, d, s, path, Factorization::alternative);
}

}  // namespace

const std::vector<Property>& properties(Factorization f) {
  if (f == Factorization::christoffel) return properties();
  check_factorization(Path::lagrange, f);
  // the measures of C'
  static const std::vector<Property> p{
      properties()[0],
      properties()[1],
      {"N' = Mdot - 2C' skew-symmetric (or Mdot = C' + C'^T)",
       "max|N' + N'^T| / S, S = max|Mdot| + max|C'| + max|M| max|qd|", 1e-10, false,
       on_alternative<skew_symmetry_error>, true},
      {"qd^T N' qd = 0", "|qd^T N' qd| / (|qd|^2 S)", 1e-10, false,
       on_alternative<velocity_quadratic_form_error>, false},
      {"C' qd = C qd (C: Christoffel)", "max|C' qd - C qd| / (S max|qd|)", 1e-10, false,
       on_alternative<factorization_product_error>, false},
      {"Mdot = dM/dt (5-point FD)", "|FD - Mdot| / S", 1e-7, false,
       on_alternative<mass_matrix_dot_error>, false},
      {"C'(q, 0) = 0", "max|C'(q, 0)| / max|c_ijk|", 1e-14, false, on_alternative<coriolis_at_rest>,
       false},
      properties()[5],
      {"dE/dt = qd^T (tau - tau_f) (5-point FD), tau with C' qd",
       "|dE/dt - qd^T (tau - tau_f)| / sum|qd_i| (|M qdd| + |C' qd| + |g|)_i", 1e-7, false,
       on_alternative<power_balance_error>, false},
      {"recursive = textbook path (tau, M, Christoffel C, Mdot, g, c_ijk, ABA qdd)",
       properties()[7].measure, properties()[7].tolerance, false, paths_difference, false},
  };
  return p;
}

}  // namespace eldyn::identities
