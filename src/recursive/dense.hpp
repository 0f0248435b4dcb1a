// Dense linear algebra on the n x n matrices of the recursive kernels (private to the library):
// the inverse of a symmetric positive definite M and the product -A B, column-major, vectorised
// along the columns in 4- or 8-lane vectors (dense.cpp, compiled per kernel
// variant like every kernel).
#pragma once

#include <cstddef>

#include "../algebra/isa.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

/// The leading dimension of the scratch factors: n rounded up to a multiple of 8 (the widest
/// vector's lanes).
constexpr std::size_t padded(std::size_t n) {
  return (n + 7) & ~std::size_t{7};
}

/// The largest model whose M^-1 kernel (minv.cpp) inverts M densely rather than by the
/// articulated-body recursions on unit torques, O(n^2), which are faster beyond.
inline constexpr std::size_t kDenseJoints = 96;

/// The rows of the factors' columns: padded(n) and one more vector's, so that a column computed
/// from its diagonal row down stays in its own column.
constexpr std::size_t factor_rows(std::size_t n) {
  return padded(n) + 8;
}

/// The scratch spd_inverse needs: two factor_rows(n) x padded(n) factors, padded(n) x
/// padded(n) for U = Lu^-T, and padded(n) pivots.
constexpr std::size_t spd_inverse_scratch(std::size_t n) {
  return (2 * factor_rows(n) + padded(n) + 1) * padded(n);
}

/// Minv = M^-1 for a symmetric positive definite n x n M (both triangles; Minv may be M):
/// M = Lu D Lu^T (Lu unit lower, left-looking), U = Lu^-T, Minv = U D^-1 U^T, the upper
/// triangle by columns and the lower one mirrored, so that Minv is exactly symmetric. About
/// n^3 / 2 multiply-adds.
/// scratch holds spd_inverse_scratch(n) doubles. Returns false, Minv unset, when a pivot of the
/// factorization is not > 0 (M not positive definite, or not finite).
bool spd_inverse(std::size_t n, const double* M, double* Minv, double* scratch);

/// C = -A B for n x n A, B (C distinct from both).
void minus_product(std::size_t n, const double* A, const double* B, double* C);

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
