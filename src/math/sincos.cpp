// sin / cos four angles at a time with AVX, two with SSE2 or NEON (see sincos.hpp). x = j pi/2 + r
// with j = round(x 2/pi), |r| <= pi/4; sin x and cos x are +-sin r or +-cos r by the quadrant j
// mod 4.
#include "sincos.hpp"

#include <array>
#include <cmath>

namespace eldyn::math {
inline namespace ELDYN_ISA {
namespace {

// pi/2 = kPio2Hi + kPio2Lo to 3.5e-27; kPio2Hi has 33 significant bits, so j kPio2Hi is exact
// for |j| < 2^20 and x - j kPio2Hi is exact (Sterbenz).
constexpr double kPio2Hi = 1.57079632673412561417e+00;
constexpr double kPio2Lo = 6.07710050650619224932e-11;
constexpr double k2OverPi = 6.36619772367581382433e-01;
// (y + kRound) - kRound rounds y to the nearest integer for |y| < 2^51.
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
constexpr double kMaxReduced = 1e5;

// kLanes at a time, one register (GCC/Clang vector extensions): 4 with AVX, 2 with SSE2 or
// NEON (a 4-lane vector without AVX lives in memory).
#ifdef __AVX__
constexpr int kLanes = 4;
#else
constexpr int kLanes = 2;
#endif
using V = double __attribute__((vector_size(8 * kLanes)));
using Mask = long long __attribute__((vector_size(8 * kLanes)));  // lanes all ones (true) or zero

// c[0] + z (c[1] + z (c[2] + ...)) by Horner's rule.
template <size_t N>
inline V horner(const std::array<double, N>& c, V z) {
  V p = V{} + c[N - 1];
  for (size_t k = N - 1; k > 0; --k) p = c[k - 1] + z * p;
  return p;
}

// Taylor coefficients (-1)^k / (2k + 1)! for k >= 1 and (-1)^k / (2k)! for k >= 2.
constexpr std::array<double, 8> kSin = {
    -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
    -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
constexpr std::array<double, 8> kCos = {
    1.0 / 24,        -1.0 / 720,         1.0 / 40320,          -1.0 / 3628800,
    1.0 / 479001600, -1.0 / 87178291200, 1.0 / 20922789888000, -1.0 / 6402373705728000};

// sin and cos of kLanes angles; `outside` marks the lanes beyond the reduction's range.
inline void sincos_lanes(V x, V& s, V& c, Mask& outside) {
  // j = round(x 2/pi), r = x - j pi/2, quadrant m = j mod 4 = j - 4 floor(j / 4)
  const V j = (x * k2OverPi + kRound) - kRound;
  const V r = (x - j * kPio2Hi) - j * kPio2Lo;
  const V m = j - 4.0 * (((0.25 * j - 0.375) + kRound) - kRound);
  // sin r = r + r z (-1/3! + z (1/5! - ...)), cos r = 1 - z / 2 + z^2 (1/4! - ...), z = r^2:
  // truncation below 1e-19 on |r| <= pi/4
  const V z = r * r;
  const V sr = r + r * z * horner(kSin, z);
  const V cr = 1.0 - 0.5 * z + z * z * horner(kCos, z);
  // m = 0: (sin r, cos r); 1: (cos r, -sin r); 2: (-sin r, -cos r); 3: (-cos r, sin r)
  const Mask odd = (m == 1.0) | (m == 3.0);
  const V sv = odd ? cr : sr, cv = odd ? sr : cr;
  s = m >= 2.0 ? -sv : sv;
  c = ((m == 1.0) | (m == 2.0)) ? -cv : cv;
  outside |= ~((x <= kMaxReduced) & (x >= -kMaxReduced));  // NaN compares false
}

}  // namespace

void sincos(const double* x, double* s, double* c, int n) {
  Mask outside{};
  V xv, sv, cv;
  if (n >= kLanes) {
    // blocks of kLanes; the last block is x[n - kLanes, n), overlapping the one before
    for (int i = 0;; i += kLanes) {
      if (i > n - kLanes) i = n - kLanes;
      __builtin_memcpy(&xv, x + i, sizeof(V));
      sincos_lanes(xv, sv, cv, outside);
      __builtin_memcpy(s + i, &sv, sizeof(V));
      __builtin_memcpy(c + i, &cv, sizeof(V));
      if (i == n - kLanes) break;
    }
  } else if (n > 0) {
    double in[kLanes] = {}, out_s[kLanes], out_c[kLanes];
    for (int i = 0; i < n; ++i) in[i] = x[i];
    __builtin_memcpy(&xv, in, sizeof(V));
    sincos_lanes(xv, sv, cv, outside);
    __builtin_memcpy(out_s, &sv, sizeof(V));
    __builtin_memcpy(out_c, &cv, sizeof(V));
    for (int i = 0; i < n; ++i) {
      s[i] = out_s[i];
      c[i] = out_c[i];
    }
  }
  long long any_outside = 0;
  for (int k = 0; k < kLanes; ++k) any_outside |= outside[k];
  if (!any_outside) return;
  // outside the reduction's range (rare: joint angles are small)
  for (int i = 0; i < n; ++i) {
    if (!(std::abs(x[i]) <= kMaxReduced)) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::math
