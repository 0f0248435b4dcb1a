// Dense linear algebra of the kernels (dense.hpp): every step a sum of columns scaled by
// scalars, c -= sum_k A[:, k] s_k, with the rows of c held in up to eight registers of L lanes
// (8 with AVX-512, else 4), so that the inner loop only loads and multiply-adds, in two
// interleaved sums where the registers allow (half the chain of dependent additions). The
// factors L and U are stored padded to a multiple of eight rows, their other triangle and their
// padding zero.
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
#else
constexpr int kRegisters = 8, kWidest = 4;  // a 4-lane vector is two SSE2 (or NEON) registers
#endif

// L doubles in one vector
template <int L>
struct Lanes;
template <>
struct Lanes<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct Lanes<8> {
  typedef double type __attribute__((vector_size(64)));
};

#define ELDYN_DENSE inline __attribute__((always_inline))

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

// c[r] -= sum_{k0 <= k < k1} A[row0 + L r .. row0 + L (r + 1), k] s[k stride], r < R (A with
// leading dimension ld): even and odd k in two sums when 2 R registers leave room for the loads
template <int L, int R, class V>
ELDYN_DENSE void subtract_columns(const double* A, std::size_t ld, std::size_t row0, std::size_t k0,
                                  std::size_t k1, const double* s, std::size_t stride, V* c) {
  constexpr int kSums = 2 * R + 4 <= kRegisters ? 2 : 1;
  V sum[kSums][R]{};
  for (int r = 0; r < R; ++r) sum[0][r] = c[r];
  std::size_t k = k0;
  for (; k + kSums <= k1; k += kSums)
    for (int u = 0; u < kSums; ++u) {
      const double* a = A + (k + u) * ld + row0;
      const double b = s[(k + u) * stride];
      for (int r = 0; r < R; ++r) sum[u][r] -= load<L>(a + L * r) * b;
    }
  for (; k < k1; ++k)
    for (int r = 0; r < R; ++r) sum[0][r] -= load<L>(A + k * ld + row0 + L * r) * s[k * stride];
  for (int r = 0; r < R; ++r) c[r] = kSums == 2 ? sum[0][r] + sum[kSums - 1][r] : sum[0][r];
}

// L L^T = M: column j of L = (M[j:, j] - sum_{k<j} L[j:, k] L[j, k]) / sqrt(d_j), d_j the
// diagonal entry of the bracket; L is first M's lower triangle, padded with zeros. False when a
// d_j is not > 0.
template <int L>
bool cholesky(std::size_t n, const double* M, double* F) {
  using V = typename Lanes<L>::type;
  const std::size_t P = padded(n);
  for (std::size_t j = 0; j < n; ++j) {
    double* Fj = F + j * P;
    std::memset(Fj, 0, sizeof(double) * P);
    std::memcpy(Fj + j, M + j + j * n, sizeof(double) * (n - j));
  }
  for (std::size_t j = 0; j < n; ++j) {
    double* Fj = F + j * P;
    const std::size_t j0 = j & ~std::size_t{L - 1};
    double d = 0;
    for (std::size_t row0 = j0; row0 < P; row0 += 8 * L)
      with_chunks(std::min<std::size_t>(8, (P - row0 + L - 1) / L), [&]<int R>() {
        V c[R];
        for (int r = 0; r < R; ++r) c[r] = load<L>(Fj + row0 + L * r);
        subtract_columns<L, R>(F, P, row0, 0, j, F + j, P, c);
        // the first block holds the diagonal
        if (row0 == j0) d = c[0][j - j0];
        const double scale = 1.0 / std::sqrt(d);
        for (int r = 0; r < R; ++r) store(Fj + row0 + L * r, c[r] * scale);
      });
    if (!(d > 0)) [[unlikely]]
      return false;
    // the rows above the diagonal that the first chunk covered stay zero
    for (std::size_t i = j0; i < j; ++i) Fj[i] = 0;
  }
  return true;
}

// U = L^-T, from U L^T = I: column k of U = (e_k - sum_{m<k} U[:, m] L[k, m]) / L[k, k], rows
// [0, k] (the rows below k of its last chunk come out 0)
template <int L>
void inverse_transpose(std::size_t n, const double* F, double* U) {
  using V = typename Lanes<L>::type;
  const std::size_t P = padded(n);
  for (std::size_t k = 0; k < n; ++k) {
    double* Uk = U + k * P;
    const std::size_t end = (k & ~std::size_t{L - 1}) + L;
    const double scale = 1.0 / F[k + k * P];
    for (std::size_t row0 = 0; row0 < end; row0 += 8 * L)
      with_chunks(std::min<std::size_t>(8, (end - row0) / L), [&]<int R>() {
        V c[R]{};
        if (k >= row0 && k < row0 + L * R) c[(k - row0) / L][k % L] = 1.0;
        subtract_columns<L, R>(U, P, row0, 0, k, F + k, P, c);
        for (int r = 0; r < R; ++r) store(Uk + row0 + L * r, c[r] * scale);
      });
    // the rows below the last chunk are zero (later columns read them)
    std::memset(Uk + end, 0, sizeof(double) * (P - end));
  }
}

// rows [row0, min(row0 + L R, n)) of column p of an n x n matrix: p[row0 + i] = -c[i / L][i % L]
template <int L, int R, class V>
ELDYN_DENSE void store_negated_rows(double* p, std::size_t n, std::size_t row0, const V* c) {
  for (int r = 0; r < R; ++r) {
    const std::size_t first = row0 + L * static_cast<std::size_t>(r);
    if (first + L <= n) {
      store(p + first, -c[r]);
    } else {
      for (std::size_t i = first; i < n; ++i) p[i] = -c[r][i - first];
    }
  }
}

// Minv = U U^T: column j, rows [0, j] = sum_{k >= j} U[:, k] U[j, k] (U[i, k] = 0 below k), the
// lower triangle then mirrored from the upper
template <int L>
void upper_product(std::size_t n, const double* U, double* Minv) {
  using V = typename Lanes<L>::type;
  const std::size_t P = padded(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t end = (j & ~std::size_t{L - 1}) + L;
    for (std::size_t row0 = 0; row0 < end; row0 += 8 * L)
      with_chunks(std::min<std::size_t>(8, (end - row0) / L), [&]<int R>() {
        V c[R]{};
        subtract_columns<L, R>(U, P, row0, j, n, U + j, P, c);
        store_negated_rows<L, R>(Minv + j * n, n, row0, c);
      });
  }
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = j + 1; i < n; ++i) Minv[i + j * n] = Minv[j + i * n];
}

// The columns of C = -A B computed together: as many as the registers hold beside four row
// chunks and their loads
constexpr std::size_t kColumns = kRegisters >= 32 ? 4 : kRegisters >= 16 ? 2 : 1;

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
      with_chunks(R, [&]<int Rc>() {
        if constexpr (Rc <= 4) minus_product_block<L, Rc>(n, A, B, C, start, j);
      });
    }
  }
}

}  // namespace

bool spd_inverse(std::size_t n, const double* M, double* Minv, double* scratch) {
  double* F = scratch;
  double* U = scratch + padded(n) * padded(n);
  if (!cholesky<kWidest>(n, M, F)) return false;
  inverse_transpose<kWidest>(n, F, U);
  upper_product<kWidest>(n, U, Minv);
  return true;
}

void minus_product(std::size_t n, const double* __restrict A, const double* __restrict B,
                   double* __restrict C) {
  if (n >= static_cast<std::size_t>(kWidest) && n >= kColumns) {
    minus_product_lanes<kWidest>(n, A, B, C);
  } else if (n >= 4 && n >= kColumns) {
    minus_product_lanes<4>(n, A, B, C);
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
