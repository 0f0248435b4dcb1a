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

#include "../recursive/observer_step_api.hpp"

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
      b_(p0_),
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

// data.p = M(q) qd, and b = g(q) - C(q, qd)^T qd + tau_f(qd) (= -sigma), C of the factorization;
// returns b: data.beta itself for the Christoffel C without friction, else data.tmp_n; tau_f
// only if `friction`
const Eigen::VectorXd& momentum_and_b(const Model& model, Data& data, lagrange::Factorization f,
                                      bool friction, const VectorRef& q, const VectorRef& qd) {
  if (f == lagrange::Factorization::christoffel) {
    recursive::observer_terms(model, data, q, qd);
    if (!friction) return data.beta;
    friction_torque(model, qd, data.tau_f);
    data.tmp_n = data.beta + data.tau_f;
    return data.tmp_n;
  }
  recursive::generalized_momentum(model, data, q, qd);
  lagrange::alternative_coriolis_matrix(model, data, q, qd);
  recursive::gravity(model, data, q);
  data.tmp_n = data.g;
  data.tmp_n.noalias() -= data.C.transpose() * qd;
  if (!friction) return data.tmp_n;
  friction_torque(model, qd, data.tau_f);
  data.tmp_n += data.tau_f;
  return data.tmp_n;
}

}  // namespace

void MomentumObserver::reset(const VectorRef& q, const VectorRef& qd) {
  // p(0) = M(q) qd and b at (q, qd);  the integral and r from zero
  b_ = momentum_and_b(model_, data_, factorization_, friction_, q, qd);
  p0_ = data_.p;
  integral_.setZero();
  r_.setZero();
}

const Eigen::VectorXd& MomentumObserver::update(const VectorRef& q, const VectorRef& qd,
                                                const VectorRef& tau, double dt) {
  if (!(dt > 0 && std::isfinite(dt)))
    throw ArgumentError("dt: must be positive and finite, got " + std::to_string(dt));
  // K / (1 + K dt / 2), made again when dt changes
  if (dt != lag_dt_) {
    lag_ = (gains_.array() / (1 + 0.5 * dt * gains_.array())).matrix();
    lag_dt_ = dt;
  }
  const kernels::ObserverStep step{tau.data(), nullptr,          dt,        lag_.data(),
                                   p0_.data(), integral_.data(), r_.data(), b_.data()};
  // the Christoffel C: the terms and the period in one pass over the tree (friction first)
  if (factorization_ == lagrange::Factorization::christoffel) [[likely]] {
    if (!friction_) {
      recursive::observer_step(model_, data_, q, qd, tau, step);
      return r_;
    }
    friction_torque(model_, qd, data_.tau_f);
    kernels::ObserverStep with_friction = step;
    with_friction.tau_f = data_.tau_f.data();
    recursive::observer_step(model_, data_, q, qd, tau, with_friction);
    return r_;
  }
  // another C: its terms, then the period
  check_vector("tau", tau, n());
  const Eigen::VectorXd& b = momentum_and_b(model_, data_, factorization_, friction_, q, qd);
  recursive::observer_advance(step, n(), data_.p.data(), b.data());  // b has tau_f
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
