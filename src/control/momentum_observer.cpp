// The generalized-momentum observer (include/eldyn/control/momentum_observer.hpp).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <eldyn/control/momentum_observer.hpp>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/recursive/gravity.hpp>
#include <eldyn/recursive/momentum.hpp>
#include <string>

namespace eldyn::control {

MomentumObserver::MomentumObserver(const Model& model, const VectorRef& gains,
                                   lagrange::Factorization factorization)
    : model_(model),
      data_(model_),
      factorization_(factorization),
      gains_(gains),
      p0_(Eigen::VectorXd::Zero(model.n())),
      integral_(p0_),
      r_(p0_),
      sigma_(p0_),
      sigma_new_(p0_),
      lag_(p0_),
      friction_(std::any_of(model.bodies().begin(), model.bodies().end(),
                            [](const Body& b) { return !b.friction.is_zero(); })),
      J_(6, model.n()) {
  check_vector("gains", gains, model.n());
  for (int i = 0; i < model.n(); ++i)
    if (!(gains[i] > 0))
      throw ArgumentError("gains: K_O must be positive, got " + std::to_string(gains[i]) +
                          " for joint " + std::to_string(i));
}

MomentumObserver::~MomentumObserver() = default;

namespace {

// data.p = M(q) qd and sigma = -tau_f(qd) + C(q, qd)^T qd - g(q), C of the factorization
// (christoffel: both in one pass, recursive::observer_terms), tau_f only if `friction`
void momentum_and_sigma(const Model& model, Data& data, lagrange::Factorization f, bool friction,
                        const VectorRef& q, const VectorRef& qd, Eigen::VectorXd& out) {
  if (f == lagrange::Factorization::christoffel) {
    recursive::observer_terms(model, data, q, qd);
    out = -data.beta;
  } else {
    recursive::generalized_momentum(model, data, q, qd);
    lagrange::alternative_coriolis_matrix(model, data, q, qd);
    out.noalias() = data.C.transpose() * qd;
    recursive::gravity(model, data, q);
    out -= data.g;
  }
  if (!friction) return;
  friction_torque(model, qd, data.tmp_n);
  out -= data.tmp_n;
}

}  // namespace

void MomentumObserver::reset(const VectorRef& q, const VectorRef& qd) {
  // p(0) = M(q) qd;  the integral and r from zero
  momentum_and_sigma(model_, data_, factorization_, friction_, q, qd, sigma_);
  p0_ = data_.p;
  integral_.setZero();
  r_.setZero();
}

const Eigen::VectorXd& MomentumObserver::update(const VectorRef& q, const VectorRef& qd,
                                                const VectorRef& tau, double dt) {
  check_vector("tau", tau, n());
  if (!(dt > 0 && std::isfinite(dt)))
    throw ArgumentError("dt: must be positive and finite, got " + std::to_string(dt));
  momentum_and_sigma(model_, data_, factorization_, friction_, q, qd, sigma_new_);
  // K / (1 + K dt / 2), made again when dt changes
  if (dt != lag_dt_) {
    lag_ = (gains_.array() / (1 + 0.5 * dt * gains_.array())).matrix();
    lag_dt_ = dt;
  }
  // int += tau dt + (sigma_old + sigma_new) dt / 2 + (r_old + r_new) dt / 2, r_new solved for:
  // r_new = K (p - p0 - int_partial) / (1 + K dt / 2), int_partial the sum without r_new
  integral_ += (tau + 0.5 * (sigma_ + sigma_new_) + 0.5 * r_) * dt;
  r_ = lag_.cwiseProduct(data_.p - p0_ - integral_);
  integral_ += 0.5 * r_ * dt;
  sigma_.swap(sigma_new_);
  return r_;
}

Eigen::Matrix<double, 6, 1> MomentumObserver::wrench(const VectorRef& q, int frame) {
  // F = (J^T)^+ r = (J J^T)^-1 J r (least squares; J J^T 6 x 6)
  frame_jacobian(model_, data_, q, frame, J_);
  const Eigen::Matrix<double, 6, 6> JJt = J_ * J_.transpose();
  const Eigen::Matrix<double, 6, 1> Jr = J_ * r_;
  return JJt.ldlt().solve(Jr);
}

bool MomentumObserver::collision(const VectorRef& thresholds) const {
  check_vector("thresholds", thresholds, r_.size());
  return ((r_.array().abs() - thresholds.array()) > 0).any();
}

}  // namespace eldyn::control
