// Helpers of the derivative tests (test_derivatives.cpp, test_lagrange_derivatives.cpp): the
// fourth-order central differences of a vector function, and random external wrenches.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <eldyn/model.hpp>
#include <eldyn/wrench.hpp>
#include <functional>
#include <random>
#include <vector>

namespace eldyn::testing {

/// The n x n matrix of d f / d x_k by the fourth-order central difference
///   (-f(x + 2h) + 8 f(x + h) - 8 f(x - h) + f(x - 2h)) / (12 h),  h = 1e-3,
/// with h_k below a fifth of |rates_k| when `rates` is given (the Coulomb step at qd_k = 0 is
/// not crossed).
inline Eigen::MatrixXd differences(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                   const Eigen::VectorXd& x,
                                   const Eigen::VectorXd* rates = nullptr) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd D(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    double h = 1e-3;
    if (rates) h = std::min(h, 0.2 * std::abs((*rates)[k]) + 1e-12);
    auto at = [&](double s) {
      Eigen::VectorXd y = x;
      y[k] += s * h;
      return f(y);
    };
    D.col(k) = (-at(2) + 8 * at(1) - 8 * at(-1) + at(-2)) / (12 * h);
  }
  return D;
}

/// One to three wrenches on random bodies at random points.
inline std::vector<ExternalWrench> random_wrenches(const Model& model, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(1, 3), body(0, model.num_bodies() - 1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<ExternalWrench> out(static_cast<size_t>(count(rng)));
  for (ExternalWrench& e : out) {
    e.body = body(rng);
    for (int a = 0; a < 3; ++a) {
      e.point[a] = 0.3 * u(rng);
      e.force[a] = 5 * u(rng);
      e.moment[a] = 2 * u(rng);
    }
  }
  return out;
}

}  // namespace eldyn::testing
