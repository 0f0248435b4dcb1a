// The generalized-momentum observer (include/eldyn/control/momentum_observer.hpp).
#include <Eigen/Cholesky>
#include <cmath>
#include <eldyn/control/momentum_observer.hpp>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/recursive/coriolis.hpp>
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
      J_(6, model.n()) {
  check_vector("gains", gains, model.n());
  for (int i = 0; i < model.n(); ++i)
    if (!(gains[i] > 0))
      throw ArgumentError("gains: K_O must be positive, got " + std::to_string(gains[i]) +
                          " for joint " + std::to_string(i));
}

MomentumObserver::~MomentumObserver() = default;

namespace {

// sigma = -tau_f(qd) + C(q, qd)^T qd - g(q), C of the factorization
void sigma(const Model& model, Data& data, lagrange::Factorization f, const VectorRef& q,
           const VectorRef& qd, Eigen::VectorXd& out) {
  if (f == lagrange::Factorization::christoffel) {
    recursive::coriolis_transpose_forces(model, data, q, qd);
    out = data.CTqd;
  } else {
    lagrange::alternative_coriolis_matrix(model, data, q, qd);
    out.noalias() = data.C.transpose() * qd;
  }
  recursive::gravity(model, data, q);
  out -= data.g;
  friction_torque(model, qd, data.tmp_n);
  out -= data.tmp_n;
}

}  // namespace

void MomentumObserver::reset(const VectorRef& q, const VectorRef& qd) {
  // p(0) = M(q) qd;  the integral and r from zero
  recursive::generalized_momentum(model_, data_, q, qd);
  p0_ = data_.p;
  integral_.setZero();
  r_.setZero();
  sigma(model_, data_, factorization_, q, qd, sigma_);
}

const Eigen::VectorXd& MomentumObserver::update(const VectorRef& q, const VectorRef& qd,
                                                const VectorRef& tau, double dt) {
  check_vector("tau", tau, n());
  if (!(dt > 0 && std::isfinite(dt)))
    throw ArgumentError("dt: must be positive and finite, got " + std::to_string(dt));
  recursive::generalized_momentum(model_, data_, q, qd);
  sigma(model_, data_, factorization_, q, qd, sigma_new_);
  for (int i = 0; i < n(); ++i) {
    // int += tau dt + (sigma_old + sigma_new) dt / 2 + (r_old + r_new) dt / 2, r_new solved for:
    // r_new = K (p - p0 - int_partial) / (1 + K dt / 2)
    const double partial =
        integral_[i] + (tau[i] + 0.5 * (sigma_[i] + sigma_new_[i]) + 0.5 * r_[i]) * dt;
    const double K = gains_[i];
    r_[i] = K * (data_.p[i] - p0_[i] - partial) / (1 + 0.5 * K * dt);
    integral_[i] = partial + 0.5 * r_[i] * dt;
  }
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
