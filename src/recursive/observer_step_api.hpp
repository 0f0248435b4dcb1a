// The front door of the observer's fused period (observer_step.hpp; private to the library):
// control::MomentumObserver::update calls it.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

#include "observer_step.hpp"

namespace eldyn::recursive {

/// data.p and data.beta at (q, qd) (as recursive::observer_terms) and the observer's period
/// `step` (whose step.tau is tau.data()), in one pass; on a model with mimic joints the terms first
/// (in its coordinates), then the period. Checks q, qd and tau (n, finite).
void observer_step(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                   const VectorRef& tau, const kernels::ObserverStep& step);

/// The observer's period alone, p = M qd and b = g - C^T qd (+ tau_f when step.tau_f is null)
/// at its end (arrays of n): for an observer whose terms come from elsewhere (another C).
void observer_advance(const kernels::ObserverStep& step, int n, const double* p, const double* b);

}  // namespace eldyn::recursive
