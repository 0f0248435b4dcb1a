// math::sincos against glibc's std::sin / std::cos.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "math/sincos.hpp"

namespace {

// Distance of a from b in units of the spacing of doubles at b.
double ulps(double a, double b) {
  return std::abs(a - b) / std::abs(std::nextafter(b, b >= 0 ? 2.0 : -2.0) - b);
}

TEST(Sincos, MatchesLibmOnEachRange) {
  std::mt19937_64 rng(7);
  for (double range : {1.0, 4.0, 10.0, 100.0, 1e4, 1e5}) {
    std::uniform_real_distribution<double> draw(-range, range);
    std::vector<double> x(100003), s(x.size()), c(x.size());  // odd size: a vector remainder
    for (double& xi : x) xi = draw(rng);
    eldyn::math::sincos(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
    double abs_err = 0, ulp_err = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double ref_s = std::sin(x[i]), ref_c = std::cos(x[i]);
      abs_err = std::max({abs_err, std::abs(s[i] - ref_s), std::abs(c[i] - ref_c)});
      ulp_err = std::max({ulp_err, ulps(s[i], ref_s), ulps(c[i], ref_c)});
    }
    EXPECT_LE(abs_err, 2.3e-16) << "|x| <= " << range;
    // near the zeros of sin and cos the reduction's ~1e-21 absolute error shows in ulps
    if (range <= 1e4) {
      EXPECT_LE(ulp_err, 4.0) << "|x| <= " << range;
    }
  }
}

TEST(Sincos, SpecialAngles) {
  const double pi = 3.14159265358979323846;
  std::vector<double> x = {0.0, -0.0,   pi / 6, pi / 4, pi / 2,  3 * pi / 4, pi,   -pi / 2,
                           -pi, 2 * pi, 1e5,    -1e5,   1e5 + 1, 1e6,        -3e8, 1e300};
  std::vector<double> s(x.size()), c(x.size());
  eldyn::math::sincos(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(s[i], std::sin(x[i]), 2.3e-16) << "x = " << x[i];
    EXPECT_NEAR(c[i], std::cos(x[i]), 2.3e-16) << "x = " << x[i];
  }
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
}

TEST(Sincos, EveryLengthAndBlockRemainder) {
  // blocks of four with an overlapping last block, and the padded path for n < 4
  for (int n = 0; n <= 9; ++n) {
    std::vector<double> x(static_cast<size_t>(n)), s(x.size(), 7.0), c(x.size(), 7.0);
    for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = 0.7 * i - 2.0;
    eldyn::math::sincos(x.data(), s.data(), c.data(), n);
    for (size_t i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(s[i], std::sin(x[i]), 2.3e-16) << "n = " << n << ", i = " << i;
      EXPECT_NEAR(c[i], std::cos(x[i]), 2.3e-16) << "n = " << n << ", i = " << i;
    }
  }
}

TEST(Sincos, NonFiniteGiveNaN) {
  std::vector<double> x = {std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  std::vector<double> s(3), c(3);
  eldyn::math::sincos(x.data(), s.data(), c.data(), 3);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isnan(s[i]));
    EXPECT_TRUE(std::isnan(c[i]));
  }
}

}  // namespace
