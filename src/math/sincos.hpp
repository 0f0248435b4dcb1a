// sin and cos of many angles in one pass: the joint transforms need sin q_i and cos q_i of
// every revolute joint, and one libm sincos call per joint costs more than the rest of the
// joint's transform. This computes four angles at a time in SIMD lanes (two without AVX),
// without branches or calls.
#pragma once

#include "../algebra/isa.hpp"

namespace eldyn::math {
inline namespace ELDYN_ISA {  // compiled once per kernel variant (isa.hpp)

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n. For |x[i]| <= 1e5: Cody-Waite reduction by
/// pi/2 and Taylor series to degree 17 / 18 on [-pi/4, pi/4]: absolute error <= 2.3e-16, and
/// within 4 ulp of glibc for |x| <= 1e4 (tests/test_sincos.cpp); other x (large, inf, NaN) go
/// to std::sin and std::cos. s and c must not overlap x.
void sincos(const double* x, double* s, double* c, int n);

}  // namespace ELDYN_ISA
}  // namespace eldyn::math
