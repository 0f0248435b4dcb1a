// What the identities' measures share (identities.cpp, identities_derivatives.cpp; private).
#pragma once

#include <algorithm>
#include <eldyn/identities.hpp>
#include <limits>
#include <string>
#include <vector>

namespace eldyn::identities::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The caller's state, read without assuming the alignment of its buffers.
struct StateRef {
  VectorRef q, qd, qdd;
  explicit StateRef(const State& s) : q(s.q), qd(s.qd), qdd(s.qdd) {}
};

/// err / scale, 0 when err = 0 (scale floored so that a zero scale cannot divide).
inline double relative(double err, double scale) {
  if (err == 0) return 0;
  return err / std::max(scale, std::numeric_limits<double>::min());
}

/// max |entry|, 0 for an empty matrix.
inline double max_abs(const Eigen::MatrixXd& m) {
  return m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
}

/// "32 (n + 4) eps": the path comparisons' tolerance in words.
inline std::string tolerance_words() {
  return std::to_string(static_cast<int>(path_tolerance_factor)) + " (n + " +
         std::to_string(path_tolerance_offset) + ") eps";
}

/// The path comparisons' tolerance 32 (n + 4) eps for this model.
inline double path_tolerance_base(const Model& model) {
  return path_tolerance_factor * (model.n() + path_tolerance_offset) *
         std::numeric_limits<double>::epsilon();
}

/// dtau_f/dqd of the viscous friction in the coordinates, G^T diag(b_bodies) G (n x n,
/// diagonal).
Eigen::MatrixXd viscous_friction_matrix(const Model& model);

/// The identities of the derivatives of the dynamics, on one path: dtau/dqd = 2C + diag(b),
/// dtau/dq and dqdd/dq against five-point differences (identities_derivatives.cpp).
std::vector<Property> derivative_properties();
/// recursive = textbook for the derivatives of inverse and of forward dynamics.
std::vector<Property> derivative_path_properties();

}  // namespace eldyn::identities::detail
