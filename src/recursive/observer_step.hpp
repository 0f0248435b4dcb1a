// One period of the momentum observer (control::MomentumObserver::update) done in the pass over
// the tree that makes its terms p = M(q) qd and beta = g(q) - C(q, qd)^T qd (observer.cpp;
// private to the library): joint i's period runs as soon as p_i and beta_i are known, so that
// it overlaps the rest of the backward pass instead of following it.
// The kernel's side: no Eigen (kernels.hpp); the front door's: observer_step_api.hpp.
#pragma once

namespace eldyn::kernels {

/// The observer's state and one period's inputs: arrays of n (no Eigen: a kernel reads it).
struct ObserverStep {
  const double* tau = nullptr;    ///< actuator torque held over the period (n), N m (N)
  const double* tau_f = nullptr;  ///< friction torque tau_f(qd) at the period's end (n), or none
  double dt = 0;                  ///< the period, s (> 0)
  const double* lag = nullptr;    ///< K_O / (1 + K_O dt / 2) (n), 1/s
  const double* p0 = nullptr;     ///< p(0) (n)
  double* integral = nullptr;     ///< int_0^t (tau + sigma + r) ds (n), advanced by the period
  double* r = nullptr;            ///< the residual (n): the period's start in, its end out
  double* b = nullptr;            ///< b = -sigma = g - C^T qd + tau_f (n): start in, end out
};

/// Joint i's period, p_i = (M qd)_i and beta_i = (g - C^T qd)_i at its end (sigma = -b):
/// int += tau dt + (sigma_start + sigma_end) dt / 2 + (r_start + r_end) dt / 2, r_end solved for:
/// r_end = K (p - p0 - int_partial) / (1 + K dt / 2), int_partial the sum without r_end.
inline void advance(const ObserverStep& s, int i, double p, double beta) {
  const double b = s.tau_f ? beta + s.tau_f[i] : beta;
  const double partial = s.integral[i] + (s.tau[i] - 0.5 * (s.b[i] + b) + 0.5 * s.r[i]) * s.dt;
  s.r[i] = s.lag[i] * (p - s.p0[i] - partial);
  s.integral[i] = partial + 0.5 * s.r[i] * s.dt;
  s.b[i] = b;
}

}  // namespace eldyn::kernels
