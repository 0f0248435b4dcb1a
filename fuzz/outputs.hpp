// What a fuzz target asks of a loader (check_loader) and of a model it accepted: every algorithm of
// both paths runs at a state inside the limits, and every number it gives is finite. A violation
// aborts, which libFuzzer reports as a crash with the input that caused it.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <eldyn/eldyn.hpp>

namespace eldyn::fuzz {

// aborts with `what` when `x` holds a NaN or an infinity
template <class Derived>
void require_finite(const Eigen::DenseBase<Derived>& x, const char* what) {
  if (x.allFinite()) return;
  std::fprintf(stderr, "fuzz: an accepted model gives a non-finite %s\n", what);
  std::abort();
}

// The state the builder validates M at (q_i = 0.3 + 0.17 i, clamped into the limits), at rest
// and moving slowly: tau, M, C, g, qdd = ABA and the textbook path's tau.
inline void check_outputs(const Model& model) {
  const int n = model.n();
  Eigen::VectorXd q(n), qd = Eigen::VectorXd::Constant(n, 0.1), qdd = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& L = model.coordinate_joint(i).limits;
    q[i] =
        std::clamp(0.3 + 0.17 * i, L.has_position ? L.lower : -1e9, L.has_position ? L.upper : 1e9);
  }
  Data data(model);
  rnea(model, data, q, Eigen::VectorXd::Zero(n), qdd);
  require_finite(data.tau, "g(q) (rnea at rest)");
  recursive::mass_matrix(model, data, q);
  require_finite(data.M, "M(q) (crba)");
  aba(model, data, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
  require_finite(data.qdd, "qdd at rest (aba)");
  rnea(model, data, q, qd, qdd);
  require_finite(data.tau, "tau (rnea)");
  lagrange::inverse_dynamics(model, data, q, qd, qdd);
  require_finite(data.tau, "tau (textbook path)");
}

// The loaders' contract: `load()` either gives a model whose outputs are finite, or throws
// ModelError (a bad file) or ResourceError (a model too large to hold). Any other exception
// escapes, and libFuzzer reports it.
template <class Load>
void check_loader(Load&& load) {
  try {
    check_outputs(load());
  } catch (const ModelError&) {
  } catch (const ResourceError&) {
  }
}

}  // namespace eldyn::fuzz
