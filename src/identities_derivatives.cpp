// The derivatives of the dynamics as error measures (identities.hpp): dtau/dqd = 2C + diag(b)
// on one path, dtau/dq and dqdd/dq against five-point differences of that path's tau and qdd,
// and the recursive path's derivatives against the textbook path's.
#include <algorithm>
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/identities.hpp>
#include <eldyn/lagrange/derivatives.hpp>
#include <eldyn/lagrange/forward_dynamics.hpp>
#include <eldyn/lagrange/inverse_dynamics.hpp>
#include <eldyn/recursive/derivatives.hpp>
#include <eldyn/recursive/forward_dynamics.hpp>
#include <eldyn/recursive/inverse_dynamics.hpp>

#include "identities_detail.hpp"

namespace eldyn::identities {
namespace {

using detail::kNaN, detail::max_abs, detail::relative, detail::StateRef;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// the quantities of `path` at s (tau, M, C, c_ijk, g, tau_f)
PathQuantities quantities_on(const Model& model, Data& data, const State& s, Path path) {
  return path == Path::recursive ? recursive_quantities(model, data, s)
                                 : textbook_quantities(model, data, s);
}

// tau(q, qd, qdd) on `path`
VectorXd tau_on(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                const VectorRef& qdd, Path path) {
  if (path == Path::recursive)
    recursive::inverse_dynamics(model, data, q, qd, qdd);
  else
    lagrange::inverse_dynamics(model, data, q, qd, qdd);
  return data.tau;
}

// qdd(q, qd, tau) on `path`
VectorXd qdd_on(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                const VectorRef& tau, Path path) {
  if (path == Path::recursive)
    recursive::forward_dynamics(model, data, q, qd, tau);
  else
    lagrange::forward_dynamics(model, data, q, qd, tau);
  return data.qdd;
}

// data.dtau_dq, dtau_dqd at s on `path`
void inverse_derivatives_on(const Model& model, Data& data, const StateRef& s, Path path) {
  if (path == Path::recursive)
    recursive::inverse_dynamics_derivatives(model, data, s.q, s.qd, s.qdd);
  else
    lagrange::inverse_dynamics_derivatives(model, data, s.q, s.qd, s.qdd);
}

// data.dqdd_dq, dqdd_dqd at (s.q, s.qd, tau) on `path`
void forward_derivatives_on(const Model& model, Data& data, const StateRef& s, const VectorRef& tau,
                            Path path) {
  if (path == Path::recursive)
    recursive::forward_dynamics_derivatives(model, data, s.q, s.qd, tau);
  else
    lagrange::forward_dynamics_derivatives(model, data, s.q, s.qd, tau);
}

// the n x n matrix of df/dq_k, column k the five-point difference along q_k
template <class F>
MatrixXd q_differences(F&& f, const VectorRef& q, double h) {
  MatrixXd D(q.size(), q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k)
    D.col(k) = five_point(
        [&](double t) -> VectorXd {
          VectorXd y = q;
          y[k] += t;
          return f(y);
        },
        h);
  return D;
}

// max|a - b| / scale, NaN unless both are finite
double difference(const MatrixXd& a, const MatrixXd& b, double scale) {
  if (!a.allFinite() || !b.allFinite() || std::isnan(scale)) return kNaN;
  return relative(max_abs(a - b), scale);
}

// The steps of the differences along q_k: derivative_step, then an eighth of it, twice, where
// the difference has not converged. A near-singular M (iCub's fingers of 1e-5 kg m^2 beside its
// arms: lambda_min / S_M = 1e-5) makes qdd vary over a few mrad, and the five-point truncation
// error h^4 f^(5) / 30 at 1e-3 reached 8e-4 of the scale though the derivative is right (the
// recursive and the textbook derivatives agree to 4e-14 there); at 1.6e-5 the difference's
// rounding error, ~eps cond(M) |qdd| / h, is still ~1e-12 of the scale.
constexpr double kSteps[] = {derivative_step, derivative_step / 8, derivative_step / 64};
constexpr double kConverged = 1e-9;  // a difference this close needs no smaller step

// The error of the best-converged difference of f along each q_k against D: the smallest over
// the steps (a wrong D is off by much more than the truncation error at every step); NaN if any
// difference is not finite.
template <class F>
double difference_to(F&& f, const VectorRef& q, const MatrixXd& D, double scale) {
  double best = kInfinity;
  for (const double h : kSteps) {
    const double e = difference(q_differences(f, q, h), D, scale);
    if (std::isnan(e)) return kNaN;
    best = std::min(best, e);
    if (best <= kConverged) break;
  }
  return best;
}

// the larger of two errors, NaN if either is
double worse(double a, double b) {
  return std::isnan(a) || std::isnan(b) ? kNaN : std::max(a, b);
}

}  // namespace

double velocity_derivative_error(const Model& model, Data& data, const State& state, Path path) {
  const StateRef s(state);
  const PathQuantities x = quantities_on(model, data, state, path);
  const PathScales k = path_scales(model, data, state, x);
  // dtau/dqd against 2 C + G^T diag(b) G
  inverse_derivatives_on(model, data, s, path);
  const MatrixXd expected = 2 * x.C + detail::viscous_friction_matrix(model);
  return difference(data.dtau_dqd, expected, k.dtau_dqd);
}

double inverse_dynamics_derivative_error(const Model& model, Data& data, const State& state,
                                         Path path) {
  const StateRef s(state);
  const PathScales k = path_scales(model, data, state, quantities_on(model, data, state, path));
  inverse_derivatives_on(model, data, s, path);
  const MatrixXd D = data.dtau_dq;
  // dtau/dq_k by differences of tau(q + t e_k)
  return difference_to([&](const VectorXd& q) { return tau_on(model, data, q, s.qd, s.qdd, path); },
                       s.q, D, max_abs(D) + k.tau);
}

double forward_dynamics_derivative_error(const Model& model, Data& data, const State& state,
                                         Path path) {
  const StateRef s(state);
  const PathQuantities x = quantities_on(model, data, state, path);
  const PathScales k = path_scales(model, data, state, x);
  if (!(k.lambda_min > 0)) return kNaN;  // no forward dynamics (M positive definite fails)
  // at the tau of the state's qdd
  forward_derivatives_on(model, data, s, x.tau, path);
  const MatrixXd D = data.dqdd_dq;
  const double s_qdd = (k.M * s.qdd.lpNorm<Eigen::Infinity>() + k.tau) / k.lambda_min;
  return difference_to([&](const VectorXd& q) { return qdd_on(model, data, q, s.qd, x.tau, path); },
                       s.q, D, max_abs(D) + s_qdd);
}

Measurement inverse_derivatives_paths_difference(const Model& model, Data& data,
                                                 const State& state) {
  const StateRef s(state);
  const PathScales k = path_scales(model, data, state, recursive_quantities(model, data, state));
  recursive::inverse_dynamics_derivatives(model, data, s.q, s.qd, s.qdd);
  const MatrixXd dq = data.dtau_dq, dqd = data.dtau_dqd;
  lagrange::inverse_dynamics_derivatives(model, data, s.q, s.qd, s.qdd);
  return {
      worse(difference(dq, data.dtau_dq, k.dtau_dq), difference(dqd, data.dtau_dqd, k.dtau_dqd)),
      detail::path_tolerance_base(model)};
}

Measurement forward_derivatives_paths_difference(const Model& model, Data& data,
                                                 const State& state) {
  const StateRef s(state);
  const PathQuantities r = recursive_quantities(model, data, state);
  const PathScales k = path_scales(model, data, state, r);
  if (!(k.lambda_min > 0)) return {kNaN, std::isnan(k.lambda_min) ? kNaN : kInfinity};
  // both at the recursive tau of the state's qdd
  recursive::forward_dynamics_derivatives(model, data, s.q, s.qd, r.tau);
  const MatrixXd dq = data.dqdd_dq, dqd = data.dqdd_dqd;
  lagrange::forward_dynamics_derivatives(model, data, s.q, s.qd, r.tau);
  const double e_q = difference(dq, data.dqdd_dq, max_abs(dq) + k.dtau_dq / k.M);
  const double e_qd = difference(dqd, data.dqdd_dqd, max_abs(dqd) + k.dtau_dqd / k.M);
  return {worse(e_q, e_qd), detail::path_tolerance_base(model) * k.M / k.lambda_min};
}

namespace detail {

Eigen::MatrixXd viscous_friction_matrix(const Model& model) {
  // G^T diag(b) G: each body's b on the diagonal entry of its coordinate, times its gain squared
  const MatrixXd G = model.coordinate_map();
  VectorXd b(model.num_bodies());
  for (int j = 0; j < model.num_bodies(); ++j) b[j] = model.body(j).friction.viscous;
  return G.transpose() * b.asDiagonal() * G;
}

namespace {

// the comparisons' error and tolerance as plain measures
double inverse_comparison_error(const Model& m, Data& d, const State& s, Path) {
  return inverse_derivatives_paths_difference(m, d, s).error;
}
double forward_comparison_error(const Model& m, Data& d, const State& s, Path) {
  return forward_derivatives_paths_difference(m, d, s).error;
}
// 32 (n + 4) eps
double base_tolerance(const Model& m, Data&, const State&, Path) {
  return path_tolerance_base(m);
}
// 32 (n + 4) eps S_M / lambda_min(M), from the recursive path's scales
double forward_comparison_tolerance(const Model& m, Data& d, const State& s, Path) {
  const PathScales k = path_scales(m, d, s, recursive_quantities(m, d, s));
  if (!(k.lambda_min > 0)) return std::isnan(k.lambda_min) ? kNaN : kInfinity;
  return path_tolerance_base(m) * k.M / k.lambda_min;
}

}  // namespace

std::vector<Property> derivative_properties() {
  return {
      {"dtau/dqd = 2C + diag(b)", "max|dtau/dqd - 2C - diag(b)| / S_dqd", kNaN, false,
       velocity_derivative_error, false, base_tolerance, tolerance_words()},
      {"dtau/dq against tau (5-point FD)", "max|FD - dtau/dq| / (max|dtau/dq| + S_tau)", 1e-7,
       false, inverse_dynamics_derivative_error},
      {"dqdd/dq against qdd (5-point FD)",
       "max|FD - dqdd/dq| / (max|dqdd/dq| + S_qdd), S_qdd = (S_M max|qdd| + S_tau) / lambda_min",
       1e-7, false, forward_dynamics_derivative_error},
  };
}

std::vector<Property> derivative_path_properties() {
  return {
      {"recursive = textbook: dtau/dq, dtau/dqd",
       "max(max|d dtau/dq| / S_dq, max|d dtau/dqd| / S_dqd)", kNaN, false, inverse_comparison_error,
       false, base_tolerance, tolerance_words()},
      {"recursive = textbook: dqdd/dq, dqdd/dqd (at the rnea tau)",
       "max(max|d dqdd/dq| / (max|dqdd/dq| + S_dq / S_M), the same of qd with S_dqd)", kNaN, false,
       forward_comparison_error, false, forward_comparison_tolerance,
       tolerance_words() + " S_M / lambda_min(M)"},
  };
}

}  // namespace detail
}  // namespace eldyn::identities
