// One period of the momentum observer (control::MomentumObserver::update) done at the end of
// the pass over the tree that makes its terms p = M(q) qd and beta = g(q) - C(q, qd)^T qd, in the
// same kernel (observer.cpp; private to the library): one call, the period's loop vectorised for
// the instruction set the kernel runs. This is the kernel's side (no Eigen: kernels.hpp); the
// front door's is observer_step_api.hpp.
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

}  // namespace eldyn::kernels
