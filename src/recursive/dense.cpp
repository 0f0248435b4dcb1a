// Dense linear algebra of the kernels (dense.hpp). Every step is a sum of columns scaled by
// scalars, c -= sum_k A[:, k] s_k, with the rows of c held in registers of L lanes (8 with
// AVX-512, 4 with AVX, 2 with SSE2 alone or NEON), so that the inner loop only loads and
// multiply-adds; where the columns are independent (U = Lu^-T's sums over earlier columns, U D^-1
// U^T, -A B), kColumns of them share each load. The factors F = Lu D and Lu have P = padded(n)
// columns of factor_rows(n) rows (their upper triangles never read), U is P x P with its lower
// triangle zero; padding rows are zero. Up to 8 x 8, spd_inverse is unrolled on scalars instead.
#include "dense.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

// the vector registers: how many, and the widest lane count
#if defined(__AVX512F__)
constexpr int kRegisters = 32, kWidest = 8;
#elif defined(__AVX__)
constexpr int kRegisters = 16, kWidest = 4;
#elif defined(__aarch64__)
constexpr int kRegisters = 32, kWidest = 2;  // NEON: 32 registers of 128 bits
#else
constexpr int kRegisters = 16, kWidest = 2;  // SSE2
#endif

// L doubles in one vector
template <int L>
struct Lanes;
template <>
struct Lanes<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct Lanes<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct Lanes<8> {
  typedef double type __attribute__((vector_size(64)));
};

#define ELDYN_DENSE inline __attribute__((always_inline))
#define ELDYN_DENSE_LAMBDA __attribute__((always_inline))

template <int L, class V = typename Lanes<L>::type>
ELDYN_DENSE V load(const double* p) {
  V x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
template <class V>
ELDYN_DENSE void store(double* p, const V& x) {
  std::memcpy(p, &x, sizeof x);
}
// the vector whose lane `lane` is 1 and the others 0 (lane may be outside [0, L): all 0), by a
// comparison in registers: writing one lane through memory and reading the vector back would
// stall the store-to-load forwarding
template <int L, class V = typename Lanes<L>::type>
ELDYN_DENSE V unit(long lane) {
  V iota, one, zero{};
  for (int i = 0; i < L; ++i) iota[i] = i, one[i] = 1.0;
  return iota == static_cast<double>(lane) ? one : zero;
}

// f.template operator()<R>() for the run-time chunk count R in [1, 8]
template <class F>
ELDYN_DENSE void with_chunks(std::size_t R, F&& f) {
  switch (R) {
    case 1:
      f.template operator()<1>();
      break;
    case 2:
      f.template operator()<2>();
      break;
    case 3:
      f.template operator()<3>();
      break;
    case 4:
      f.template operator()<4>();
      break;
    case 5:
      f.template operator()<5>();
      break;
    case 6:
      f.template operator()<6>();
      break;
    case 7:
      f.template operator()<7>();
      break;
    default:
      f.template operator()<8>();
      break;
  }
}

// The columns computed together: as many as the registers hold beside four row chunks and
// their loads
constexpr std::size_t kColumns = kRegisters >= 32 ? 4 : kRegisters >= 16 ? 2 : 1;

// c[r] -= sum_{k<j} A[row0 + L r .. row0 + L (r + 1), k] s[k ld], r < R (A with leading
// dimension ld): even and odd k in two sums when 2 R registers leave room for the loads (half
// the chain of dependent additions)
template <int L, int R, class V>
ELDYN_DENSE void subtract_columns(const double* A, std::size_t ld, std::size_t row0, std::size_t j,
                                  const double* s, V* c) {
  constexpr int kSums = 2 * R + 4 <= kRegisters ? 2 : 1;
  V sum[kSums][R]{};
  for (int r = 0; r < R; ++r) sum[0][r] = c[r];
  std::size_t k = 0;
  for (; k + kSums <= j; k += kSums)
    for (int u = 0; u < kSums; ++u) {
      const double* a = A + (k + u) * ld + row0;
      const double b = s[(k + u) * ld];
      for (int r = 0; r < R; ++r) sum[u][r] -= load<L>(a + L * r) * b;
    }
  for (; k < j; ++k)
    for (int r = 0; r < R; ++r) sum[0][r] -= load<L>(A + k * ld + row0 + L * r) * s[k * ld];
  for (int r = 0; r < R; ++r) c[r] = kSums == 2 ? sum[0][r] + sum[kSums - 1][r] : sum[0][r];
}

// M = Lu D Lu^T, Lu unit lower: F[:, j] = Lu[:, j] d_j = M[j:, j] - sum_{k<j} F[j:, k] Lu[j, k]
// and d_j its diagonal entry (no square root on the chain from one pivot to the next), then
// Lu[:, j] = F[:, j] / d_j. Column j is computed from its diagonal row down, so that d_j is lane
// 0 of the first register: F and Lu have P = padded(n) columns of Q = factor_rows(n) rows, the
// rows from n on zero, and the identity's columns on the padding (pivots 1 that no real column
// reads, for inverse_transpose's groups); their upper triangles are never read. False when a
// d_j is not > 0.
template <int L>
bool factor(std::size_t n, const double* M, double* F, double* Lu, double* d_inv) {
  using V = typename Lanes<L>::type;
  const std::size_t P = padded(n), Q = factor_rows(n);
  for (std::size_t j = 0; j < P; ++j)
    for (std::size_t i = j; i < Q; ++i) {
      F[i + j * Q] = j < n ? (i < n ? M[i + j * n] : 0.0) : (i == j ? 1.0 : 0.0);
      if (j >= n) Lu[i + j * Q] = 0.0;
    }
  for (std::size_t j = n; j < P; ++j) d_inv[j] = 1.0;
  for (std::size_t j = 0; j < n; ++j) {
    double* Fj = F + j * Q;
    double d = 0;
    for (std::size_t row0 = j; row0 < P; row0 += 8 * L)
      with_chunks(std::min<std::size_t>(8, (P - row0 + L - 1) / L),
                  [&]<int R>() ELDYN_DENSE_LAMBDA {
                    V c[R];
                    for (int r = 0; r < R; ++r) c[r] = load<L>(Fj + row0 + L * r);
                    subtract_columns<L, R>(F, Q, row0, j, Lu + j, c);
                    for (int r = 0; r < R; ++r) store(Fj + row0 + L * r, c[r]);
                    if (row0 == j) d = c[0][0];
                  });
    if (!(d > 0)) [[unlikely]]
      return false;
    d_inv[j] = 1.0 / d;
    for (std::size_t i = j; i < P; i += L) store(Lu + j * Q + i, load<L>(Fj + i) * d_inv[j]);
  }
  return true;
}

// rows [row0, row0 + L R) of the columns k .. k + kColumns of U = Lu^-T (unit upper), from
// U Lu^T = I: U[:, k'] = e_k' - sum_{m<k'} U[:, m] Lu[k', m]. The terms m < k are shared by the
// group (one load of U[:, m] for all its columns), then the group's own triangle; Us = U D^-1
// too, for the product
template <int L, int R>
ELDYN_DENSE void inverse_transpose_block(std::size_t P, std::size_t Q, const double* Lu,
                                         const double* d_inv, std::size_t row0, std::size_t k,
                                         double* U, double* Us) {
  using V = typename Lanes<L>::type;
  constexpr std::size_t G = kColumns;
  V c[G][R];
  for (std::size_t g = 0; g < G; ++g)
    for (int r = 0; r < R; ++r)
      c[g][r] = unit<L>(static_cast<long>(k + g) - static_cast<long>(row0) - L * r);
  for (std::size_t m = 0; m < k; ++m) {
    V a[R];
    for (int r = 0; r < R; ++r) a[r] = load<L>(U + m * P + row0 + L * r);
    for (std::size_t g = 0; g < G; ++g) {
      const double b = Lu[k + g + m * Q];
      for (int r = 0; r < R; ++r) c[g][r] -= a[r] * b;
    }
  }
  for (std::size_t g = 1; g < G; ++g)
    for (std::size_t h = 0; h < g; ++h) {
      const double b = Lu[k + g + (k + h) * Q];
      for (int r = 0; r < R; ++r) c[g][r] -= c[h][r] * b;
    }
  for (std::size_t g = 0; g < G; ++g)
    for (int r = 0; r < R; ++r) {
      store(U + (k + g) * P + row0 + L * r, c[g][r]);
      store(Us + (k + g) * P + row0 + L * r, c[g][r] * d_inv[k + g]);
    }
}

// U = Lu^-T and Us = U D^-1 (P x P, the padding's columns unit ones), kColumns columns at a
// time, rows [0, k] of each and the few below (they come out 0); the rows below zero (later
// groups read them)
template <int L>
void inverse_transpose(std::size_t n, const double* Lu, const double* d_inv, double* U,
                       double* Us) {
  const std::size_t P = padded(n), Q = factor_rows(n);
  for (std::size_t k = 0; k < P; k += kColumns) {
    const std::size_t end = ((k + kColumns - 1) & ~std::size_t{L - 1}) + L;
    for (std::size_t row0 = 0; row0 < end; row0 += 4 * L)
      with_chunks(std::min<std::size_t>(4, (end - row0) / L), [&]<int R>() ELDYN_DENSE_LAMBDA {
        if constexpr (R <= 4) inverse_transpose_block<L, R>(P, Q, Lu, d_inv, row0, k, U, Us);
      });
    for (std::size_t g = k; g < k + kColumns; ++g)
      for (std::size_t i = end; i < P; ++i) U[i + g * P] = Us[i + g * P] = 0;
  }
}

// rows [row0, min(row0 + L R, n)) of column p of an n x n matrix: p[row0 + i] = c[i / L][i % L]
template <int L, int R, class V>
ELDYN_DENSE void store_rows(double* p, std::size_t n, std::size_t row0, const V* c) {
  for (int r = 0; r < R; ++r) {
    const std::size_t first = row0 + L * static_cast<std::size_t>(r);
    if (first + L <= n) {
      store(p + first, c[r]);
    } else {
      for (std::size_t i = first; i < n; ++i) p[i] = c[r][i - first];
    }
  }
}

// rows [row0, row0 + L R) of the columns j .. j + kColumns of Minv = Us U^T, Us = U D^-1:
// sum_{k >= j} Us[:, k] U[j', k] for each column j' (the terms k < j' are 0: U is upper)
template <int L, int R>
ELDYN_DENSE void upper_product_block(std::size_t n, const double* U, const double* Us,
                                     std::size_t row0, std::size_t j, double* Minv) {
  using V = typename Lanes<L>::type;
  const std::size_t P = padded(n);
  V c[kColumns][R]{};
  for (std::size_t k = j; k < n; ++k) {
    V a[R];
    for (int r = 0; r < R; ++r) a[r] = load<L>(Us + k * P + row0 + L * r);
    for (std::size_t col = 0; col < kColumns; ++col) {
      const double b = U[j + col + k * P];
      for (int r = 0; r < R; ++r) c[col][r] += a[r] * b;
    }
  }
  for (std::size_t col = 0; col < kColumns; ++col)
    store_rows<L, R>(Minv + (j + col) * n, n, row0, c[col]);
}

// the transpose of the 4 x 4 block whose columns are a[0..3]
ELDYN_DENSE void transpose4(typename Lanes<4>::type* a) {
  const auto t0 = __builtin_shufflevector(a[0], a[1], 0, 4, 2, 6);
  const auto t1 = __builtin_shufflevector(a[0], a[1], 1, 5, 3, 7);
  const auto t2 = __builtin_shufflevector(a[2], a[3], 0, 4, 2, 6);
  const auto t3 = __builtin_shufflevector(a[2], a[3], 1, 5, 3, 7);
  a[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  a[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  a[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  a[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

// X's lower triangle from its upper one (n x n): the 4 x 4 blocks below the diagonal blocks
// transposed in registers, the diagonal blocks and the rows past the last whole block entry by
// entry
void mirror_upper(std::size_t n, double* X) {
  const std::size_t whole = n & ~std::size_t{3};
  for (std::size_t jb = 0; jb < whole; jb += 4) {
    for (std::size_t ib = jb + 4; ib < whole; ib += 4) {
      typename Lanes<4>::type a[4];
      for (std::size_t c = 0; c < 4; ++c) a[c] = load<4>(X + jb + (ib + c) * n);
      transpose4(a);
      for (std::size_t c = 0; c < 4; ++c) store(X + ib + (jb + c) * n, a[c]);
    }
    for (std::size_t j = jb; j < jb + 4; ++j)
      for (std::size_t i = j + 1; i < jb + 4; ++i) X[i + j * n] = X[j + i * n];
  }
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = std::max(j + 1, whole); i < n; ++i) X[i + j * n] = X[j + i * n];
}

// Minv = U D^-1 U^T: kColumns columns at a time, rows [0, j] of each and the few below (exact:
// U[i, k] = 0 below k), the last group ending at column n; the lower triangle then mirrored
// from the upper
template <int L>
void upper_product(std::size_t n, const double* U, const double* Us, double* Minv) {
  for (std::size_t j0 = 0; j0 < n; j0 += kColumns) {
    const std::size_t j = std::min(j0, n - kColumns);
    const std::size_t end = ((j + kColumns - 1) & ~std::size_t{L - 1}) + L;
    for (std::size_t row0 = 0; row0 < end; row0 += 4 * L)
      with_chunks(std::min<std::size_t>(4, (end - row0) / L), [&]<int R>() ELDYN_DENSE_LAMBDA {
        if constexpr (R <= 4) upper_product_block<L, R>(n, U, Us, row0, j, Minv);
      });
  }
  mirror_upper(n, Minv);
}

// rows start[r] .. start[r] + L (r < R) of the columns j .. j + kColumns of C = -A B
template <int L, int R>
ELDYN_DENSE void minus_product_block(std::size_t n, const double* __restrict A,
                                     const double* __restrict B, double* __restrict C,
                                     const std::size_t* start, std::size_t j) {
  using V = typename Lanes<L>::type;
  V c[kColumns][R]{};
  for (std::size_t k = 0; k < n; ++k) {
    V a[R];
    for (int r = 0; r < R; ++r) a[r] = load<L>(A + k * n + start[r]);
    for (std::size_t col = 0; col < kColumns; ++col) {
      const double b = B[k + (j + col) * n];
      for (int r = 0; r < R; ++r) c[col][r] -= a[r] * b;
    }
  }
  for (std::size_t col = 0; col < kColumns; ++col)
    for (int r = 0; r < R; ++r) store(C + (j + col) * n + start[r], c[col][r]);
}

// C = -A B for n >= L: blocks of kColumns columns by up to four chunks of L rows; the last chunk
// ends at row n and the last block at column n (each overlapping its neighbour, which it writes
// alike)
template <int L>
void minus_product_lanes(std::size_t n, const double* __restrict A, const double* __restrict B,
                         double* __restrict C) {
  std::size_t start[4];
  for (std::size_t first = 0; first < n; first += 4 * L) {
    std::size_t R = 0;
    for (std::size_t i = first; i < std::min(n, first + 4 * L); i += L)
      start[R++] = std::min(i, n - L);
    for (std::size_t j0 = 0; j0 < n; j0 += kColumns) {
      const std::size_t j = std::min(j0, n - kColumns);
      with_chunks(R, [&]<int Rc>() ELDYN_DENSE_LAMBDA {
        if constexpr (Rc <= 4) minus_product_block<L, Rc>(n, A, B, C, start, j);
      });
    }
  }
}

// spd_inverse for n = N <= 8, the same three steps on scalars with N known, so that the compiler
// unrolls them and keeps the triangles in registers (no loop, no chunk, no memory round trip
// on the chain from one pivot to the next)
template <int N>
bool small_spd_inverse(const double* M, double* Minv) {
  double F[N][N], U[N][N], d_inv[N];  // F[j][i] = (Lu D)_ij, U[k][i] = (Lu^-T)_ik
  // M = Lu D Lu^T: F[j][i] = M_ij - sum_{k<j} F[k][i] F[k][j] / d_k, i >= j
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j) {
#pragma GCC unroll 8
    for (int i = j; i < N; ++i) F[j][i] = M[i + j * N];
#pragma GCC unroll 8
    for (int k = 0; k < j; ++k) {
      const double s = F[k][j] * d_inv[k];
#pragma GCC unroll 8
      for (int i = j; i < N; ++i) F[j][i] -= F[k][i] * s;
    }
    if (!(F[j][j] > 0)) [[unlikely]]
      return false;
    d_inv[j] = 1.0 / F[j][j];
  }
  // U = Lu^-T: U[k][i] = delta_ik - sum_{i <= m < k} U[m][i] F[m][k] / d_m, i <= k
#pragma GCC unroll 8
  for (int k = 0; k < N; ++k) {
#pragma GCC unroll 8
    for (int i = 0; i <= k; ++i) U[k][i] = i == k ? 1.0 : 0.0;
#pragma GCC unroll 8
    for (int m = 0; m < k; ++m) {
      const double s = F[m][k] * d_inv[m];
#pragma GCC unroll 8
      for (int i = 0; i <= m; ++i) U[k][i] -= U[m][i] * s;
    }
  }
  // Minv_ij = Minv_ji = sum_{k >= j} U[k][i] U[k][j] / d_k, i <= j
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j)
#pragma GCC unroll 8
    for (int i = 0; i <= j; ++i) {
      double x = 0;
#pragma GCC unroll 8
      for (int k = j; k < N; ++k) x += U[k][i] * U[k][j] * d_inv[k];
      Minv[i + j * N] = Minv[j + i * N] = x;
    }
  return true;
}

}  // namespace

bool spd_inverse(std::size_t n, const double* M, double* Minv, double* scratch) {
  switch (n) {
    case 1:
      return small_spd_inverse<1>(M, Minv);
    case 2:
      return small_spd_inverse<2>(M, Minv);
    case 3:
      return small_spd_inverse<3>(M, Minv);
    case 4:
      return small_spd_inverse<4>(M, Minv);
    case 5:
      return small_spd_inverse<5>(M, Minv);
    case 6:
      return small_spd_inverse<6>(M, Minv);
    case 7:
      return small_spd_inverse<7>(M, Minv);
    case 8:
      return small_spd_inverse<8>(M, Minv);
    default:
      break;
  }
  const std::size_t P = padded(n);
  double* F = scratch;  // F = Lu D, then Us = U D^-1 over it
  double* Lu = F + factor_rows(n) * P;
  double* U = Lu + factor_rows(n) * P;
  double* d_inv = U + P * P;
  if (!factor<kWidest>(n, M, F, Lu, d_inv)) return false;
  inverse_transpose<kWidest>(n, Lu, d_inv, U, F);
  upper_product<kWidest>(n, U, F, Minv);
  return true;
}

void minus_product(std::size_t n, const double* __restrict A, const double* __restrict B,
                   double* __restrict C) {
  if (n >= static_cast<std::size_t>(kWidest) && n >= kColumns) {
    minus_product_lanes<kWidest>(n, A, B, C);
  } else if (kWidest > 4 && n >= 4 && n >= kColumns) {
    if constexpr (kWidest > 4) minus_product_lanes<4>(n, A, B, C);
  } else {
    // small matrices entry by entry
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        double acc = 0;
        for (std::size_t k = 0; k < n; ++k) acc -= A[i + k * n] * B[k + j * n];
        C[i + j * n] = acc;
      }
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
