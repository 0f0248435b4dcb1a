// Packed spatial algebra, the production algebra of the recursive algorithms (private to the
// library): the quantities of spatial.hpp, each 3-vector [x, y, z, 0] held in SIMD registers
// (GCC/Clang vector extensions): one 4-lane register with AVX (x86-64-v3 and later), two 2-lane
// registers [x, y] and [z, 0] on plain x86-64 (SSE2) and on aarch64 (NEON). A 3x3 product: three
// broadcasts and multiply-adds, a cross product three shuffles and two multiplies, not nine and
// six scalar operations and loads.
//
// The types are plain data, laid out alike whatever the instruction set (32 bytes a 3-vector,
// 32-byte aligned everywhere), so a Model stores them once for every kernel variant. The
// operations are free functions in the namespace of the translation unit's instruction set
// (isa.hpp), always inlined: no out-of-line copy exists, and none is shared between variants.
//
// Lane 3 of every vector is 0 and stays 0 under every operation below.
// Featherstone's symbols as in spatial.hpp: motion [w; v], force [n; f], BXA = plx(E, r).
#pragma once

#include <type_traits>

#include "isa.hpp"

namespace eldyn::packed {

/// A 3-vector [x, y, z, 0]. With AVX one 4-lane vector, aligned to 32 bytes explicitly (GCC
/// aligns a 32-byte vector only to 16 without AVX). Without AVX GCC cannot hold a 4-lane vector
/// in registers: it lives on the stack and every lane read, broadcast and scalar product goes
/// through memory (3x the time of the layout below, measured on the kernels). There a Vec is
/// two 2-lane registers, lo = [x, y] and hi = [z, 0], with the same bytes in the same place.
/// Two definitions, one per kind of instruction set, of one layout (the static_asserts below);
/// the kernel objects share no symbol (tests/check_kernel_symbols.sh), and the Model and the
/// Workspace, built outside the kernels, are read alike by every variant.
#ifdef __AVX__
typedef double Vec __attribute__((vector_size(32), aligned(32)));
#else
struct alignas(32) Vec {
  typedef double Half __attribute__((vector_size(16)));
  Half lo, hi;  ///< [x, y] and [z, 0]
  constexpr Vec() = default;
  constexpr Vec(Half l, Half h) : lo(l), hi(h) {}
  constexpr Vec(double x, double y, double z, double t) : lo{x, y}, hi{z, t} {}
  /// lane k (k a constant once inlined)
  __attribute__((always_inline)) double operator[](int k) const {
    return k < 2 ? lo[k] : hi[k - 2];
  }
};
static_assert(std::is_trivially_copyable_v<Vec> && std::is_standard_layout_v<Vec>);
#endif
static_assert(alignof(Vec) == 32 && sizeof(Vec) == 32);

/// Spatial motion vector [w; v].
struct Motion {
  Vec w{}, v{};
};

/// Spatial force vector [n; f].
struct Force {
  Vec n{}, f{};
};

/// Plucker transform BXA = plx(E, r), E held by columns (for E x) and by rows (for E^T x).
struct Transform {
  Vec col[3]{};  ///< columns of E
  Vec row[3]{};  ///< rows of E = columns of E^T
  Vec r{};       ///< origin of B in A coordinates
};

/// The part of BXA = plx(E, r) that maps back from B to A: E by rows (= E^T by columns) and
/// r. Enough for B's forces and motions expressed in A, at half the cost of composing a full
/// Transform; used for iX_0 (B = body i, A = the root).
struct BackTransform {
  Vec row[3]{};  ///< rows of E
  Vec r{};       ///< origin of B in A coordinates
};

/// Rigid-body spatial inertia about the frame origin: m, h = m c, Ibar (symmetric: its
/// columns are its rows).
struct Inertia {
  Vec Ibar[3]{};
  Vec h{};
  double m = 0;
};

/// A symmetric 6x6 spatial inertia (articulated-body inertia) by its six columns: column k is
/// the force IA e_k for the unit motion e_k (k < 3: angular, k >= 3: linear).
struct ArticulatedInertia {
  Force col[6]{};
};

/// A symmetric 6x6 map from spatial forces to spatial motions (an inverse inertia: the
/// acceleration a body gets from a force on it) by its six columns: column k is the motion for
/// the unit force e_k (k < 3: moment, k >= 3: force).
struct InverseInertia {
  Motion col[6]{};
};

// one layout for every instruction set (the Model and the Workspace store these)
static_assert(sizeof(Transform) == 7 * 32 && sizeof(BackTransform) == 4 * 32);
static_assert(sizeof(Inertia) == 5 * 32 && sizeof(ArticulatedInertia) == 12 * 32);

inline namespace ELDYN_ISA {

/// The unit vectors e_0, e_1, e_2 (constants: writing one lane of a vector in memory and
/// reading the vector back stalls the store-to-load forwarding). In the instruction set's
/// namespace like everything here: a compiler that keeps the array as a symbol (clang -O1) keeps
/// one per variant.
inline constexpr Vec kUnit[3] = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}};

#define ELDYN_PACKED inline __attribute__((always_inline))
#ifndef __AVX__
// a Vec of two halves: lane-wise arithmetic half by half (with AVX the vector extensions')
ELDYN_PACKED Vec operator+(const Vec& a, const Vec& b) {
  return {a.lo + b.lo, a.hi + b.hi};
}
ELDYN_PACKED Vec operator-(const Vec& a, const Vec& b) {
  return {a.lo - b.lo, a.hi - b.hi};
}
ELDYN_PACKED Vec operator*(const Vec& a, const Vec& b) {
  return {a.lo * b.lo, a.hi * b.hi};
}
ELDYN_PACKED Vec operator*(const Vec& a, double s) {
  return {a.lo * s, a.hi * s};
}
ELDYN_PACKED Vec operator*(double s, const Vec& a) {
  return {a.lo * s, a.hi * s};
}
ELDYN_PACKED Vec operator-(const Vec& a) {
  return {-a.lo, -a.hi};
}
ELDYN_PACKED Vec& operator+=(Vec& a, const Vec& b) {
  a.lo += b.lo;
  a.hi += b.hi;
  return a;
}
ELDYN_PACKED Vec& operator-=(Vec& a, const Vec& b) {
  a.lo -= b.lo;
  a.hi -= b.hi;
  return a;
}
#endif

/// [p_0, p_1, p_2, 0] from three doubles.
ELDYN_PACKED Vec load(const double* p) {
  return Vec{p[0], p[1], p[2], 0.0};
}
/// [a_i0, a_i1, a_i2, a_i3]: one 4-lane shuffle, or without AVX two 2-lane ones, each half of
/// the result picked from the two halves of a.
template <int i0, int i1, int i2, int i3>
ELDYN_PACKED Vec shuffle(const Vec& a) {
#ifdef __AVX__
  return __builtin_shufflevector(a, a, i0, i1, i2, i3);
#else
  return {__builtin_shufflevector(a.lo, a.hi, i0, i1), __builtin_shufflevector(a.lo, a.hi, i2, i3)};
#endif
}
/// [y, z, x, 0]
ELDYN_PACKED Vec yzx(const Vec& a) {
  return shuffle<1, 2, 0, 3>(a);
}
/// [a_k, a_k, a_k, a_k]
template <int k>
ELDYN_PACKED Vec broadcast(const Vec& a) {
  return shuffle<k, k, k, k>(a);
}
/// a x b = yzx(a * yzx(b) - yzx(a) * b).
ELDYN_PACKED Vec cross(const Vec& a, const Vec& b) {
  return yzx(a * yzx(b) - yzx(a) * b);
}
/// a . b
ELDYN_PACKED double dot(const Vec& a, const Vec& b) {
  const Vec p = a * b;
  return p[0] + p[1] + p[2];
}
/// A x for A given by its columns c.
ELDYN_PACKED Vec mul(const Vec c[3], const Vec& x) {
  return c[0] * broadcast<0>(x) + c[1] * broadcast<1>(x) + c[2] * broadcast<2>(x);
}

// --- motion and force vectors ---

ELDYN_PACKED Motion operator+(const Motion& a, const Motion& b) {
  return {a.w + b.w, a.v + b.v};
}
ELDYN_PACKED Motion operator-(const Motion& a, const Motion& b) {
  return {a.w - b.w, a.v - b.v};
}
ELDYN_PACKED Motion operator*(const Motion& a, double s) {
  return {a.w * s, a.v * s};
}
ELDYN_PACKED Motion& operator+=(Motion& a, const Motion& b) {
  a.w += b.w;
  a.v += b.v;
  return a;
}
ELDYN_PACKED Force operator+(const Force& a, const Force& b) {
  return {a.n + b.n, a.f + b.f};
}
ELDYN_PACKED Force operator-(const Force& a, const Force& b) {
  return {a.n - b.n, a.f - b.f};
}
ELDYN_PACKED Force operator*(const Force& a, double s) {
  return {a.n * s, a.f * s};
}
ELDYN_PACKED Force& operator+=(Force& a, const Force& b) {
  a.n += b.n;
  a.f += b.f;
  return a;
}
ELDYN_PACKED Force& operator-=(Force& a, const Force& b) {
  a.n -= b.n;
  a.f -= b.f;
  return a;
}

/// m x* f (crf): [w x n + v x f; w x f].
ELDYN_PACKED Force cross(const Motion& m, const Force& f) {
  return {cross(m.w, f.n) + cross(m.v, f.f), cross(m.w, f.f)};
}
/// m1 x m2 (crm): [w1 x w2; w1 x v2 + v1 x w2].
ELDYN_PACKED Motion cross(const Motion& a, const Motion& b) {
  return {cross(a.w, b.w), cross(a.w, b.v) + cross(a.v, b.w)};
}
/// m . f
ELDYN_PACKED double dot(const Motion& m, const Force& f) {
  const Vec p = m.w * f.n + m.v * f.f;
  return p[0] + p[1] + p[2];
}

// --- Plucker transforms ---

/// E x
ELDYN_PACKED Vec rotate(const Transform& X, const Vec& x) {
  return mul(X.col, x);
}
/// E^T x
ELDYN_PACKED Vec rotate_back(const Transform& X, const Vec& x) {
  return mul(X.row, x);
}
ELDYN_PACKED Vec rotate_back(const BackTransform& X, const Vec& x) {
  return mul(X.row, x);
}
/// BXA m: [E w; E (v - r x w)].
ELDYN_PACKED Motion apply(const Transform& X, const Motion& m) {
  return {rotate(X, m.w), rotate(X, m.v - cross(X.r, m.w))};
}
/// BX*A f: [E (n - r x f); E f].
ELDYN_PACKED Force apply(const Transform& X, const Force& f) {
  return {rotate(X, f.n - cross(X.r, f.f)), rotate(X, f.f)};
}
/// AXB m: motion in B back to A: [E^T w; E^T v + r x E^T w].
template <class X_BA>
ELDYN_PACKED Motion apply_inverse(const X_BA& X, const Motion& m) {
  const Vec wa = rotate_back(X, m.w);
  return {wa, rotate_back(X, m.v) + cross(X.r, wa)};
}
/// BXA^T f = AX*B f: force in B back to A: [E^T n + r x E^T f; E^T f].
template <class X_BA>
ELDYN_PACKED Force apply_transpose(const X_BA& X, const Force& f) {
  const Vec fa = rotate_back(X, f.f);
  return {rotate_back(X, f.n) + cross(X.r, fa), fa};
}
/// CXA = (CXB)(BXA) for X = BXA, left = CXB: E = E_left E, r = r + E^T r_left.
ELDYN_PACKED Transform compose(const Transform& left, const Transform& X) {
  Transform out;
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) {
    out.col[k] = rotate(left, X.col[k]);       // E_left (E e_k)
    out.row[k] = rotate_back(X, left.row[k]);  // (E_left E)^T e_k = E^T (E_left^T e_k)
  }
  out.r = X.r + rotate_back(X, left.r);
  return out;
}
/// The back part of (CXB)(BXA) for X = BXA, left = CXB: rows of E_left E are
/// E^T (rows of E_left), and r = r + E^T r_left.
ELDYN_PACKED BackTransform compose(const Transform& left, const BackTransform& X) {
  return {{rotate_back(X, left.row[0]), rotate_back(X, left.row[1]), rotate_back(X, left.row[2])},
          X.r + rotate_back(X, left.r)};
}
/// The back part of a transform.
ELDYN_PACKED BackTransform back(const Transform& X) {
  return {{X.row[0], X.row[1], X.row[2]}, X.r};
}
/// The whole transform of a back part: the columns of E from its rows (a 3x3 transpose).
ELDYN_PACKED Transform full(const BackTransform& X) {
  Transform out;
  out.row[0] = X.row[0];
  out.row[1] = X.row[1];
  out.row[2] = X.row[2];
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) out.col[k] = Vec{X.row[0][k], X.row[1][k], X.row[2][k], 0.0};
  out.r = X.r;
  return out;
}

// --- rigid-body inertias ---

/// I x = [Ibar w + h x v; m v - h x w].
ELDYN_PACKED Force operator*(const Inertia& I, const Motion& x) {
  return {mul(I.Ibar, x.w) + cross(I.h, x.v), I.m * x.v - cross(I.h, x.w)};
}
ELDYN_PACKED Inertia& operator+=(Inertia& a, const Inertia& b) {
  a.Ibar[0] += b.Ibar[0];
  a.Ibar[1] += b.Ibar[1];
  a.Ibar[2] += b.Ibar[2];
  a.h += b.h;
  a.m += b.m;
  return a;
}
/// X^T I X: the inertia I, expressed in B, expressed in A (RBDA eq. 2.66). With a = E^T h:
/// h_A = a + m r and Ibar_A = E^T Ibar E - [r][a] - [h_A][r]
///                          = E^T Ibar E + (2 r.a + m r.r) 1 - a r^T - r h_A^T.
ELDYN_PACKED Inertia transformed_back(const Inertia& I, const Transform& X) {
  Inertia out;
  const Vec a = rotate_back(X, I.h);
  out.h = a + I.m * X.r;
  out.m = I.m;
  const double alpha = 2 * dot(X.r, a) + I.m * dot(X.r, X.r);
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) {
    // column k: E^T Ibar E e_k + alpha e_k - a r_k - r h_A,k
    out.Ibar[k] =
        rotate_back(X, mul(I.Ibar, X.col[k])) + alpha * kUnit[k] - a * X.r[k] - X.r * out.h[k];
  }
  return out;
}

/// dI/dt = (v x*) I - I (v x) of a rigid-body inertia I moving with v = [w; u], both about the
/// same fixed origin: an inertia-shaped quantity with m' = 0, h' = w x h + m u and
/// Ibar' = [w] Ibar - Ibar [w] - [u][h] - [h][u]; column k of the last two is
/// -u h_k - h u_k + 2 (u . h) e_k.
ELDYN_PACKED Inertia inertia_rate(const Inertia& I, const Motion& v) {
  Inertia out;
  out.h = cross(v.w, I.h) + I.m * v.v;
  const double uh = 2 * dot(v.v, I.h);
  for (int k = 0; k < 3; ++k)
    out.Ibar[k] = cross(v.w, I.Ibar[k]) - mul(I.Ibar, cross(v.w, kUnit[k])) - v.v * I.h[k] -
                  I.h * v.v[k] + uh * kUnit[k];
  return out;
}

// --- articulated-body inertias ---

/// A rigid-body inertia as a 6x6 matrix: columns I [e_k; 0] and I [0; e_k].
ELDYN_PACKED ArticulatedInertia as_articulated(const Inertia& I) {
  ArticulatedInertia out;
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) {
    out.col[k] = I * Motion{kUnit[k], Vec{}};
    out.col[k + 3] = I * Motion{Vec{}, kUnit[k]};
  }
  return out;
}
/// IA x = sum_k column k times x_k.
ELDYN_PACKED Force operator*(const ArticulatedInertia& IA, const Motion& x) {
  Force f = IA.col[0] * x.w[0];
  f += IA.col[1] * x.w[1];
  f += IA.col[2] * x.w[2];
  f += IA.col[3] * x.v[0];
  f += IA.col[4] * x.v[1];
  f += IA.col[5] * x.v[2];
  return f;
}
ELDYN_PACKED ArticulatedInertia& operator+=(ArticulatedInertia& a, const ArticulatedInertia& b) {
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) a.col[k] += b.col[k];
  return a;
}
/// IA - U U^T / d for a spatial force U.
ELDYN_PACKED void subtract_outer(ArticulatedInertia& IA, const Force& U, double inv_d) {
  const Force Ud = U * inv_d;
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) {
    IA.col[k] -= Ud * U.n[k];
    IA.col[k + 3] -= Ud * U.f[k];
  }
}
/// X^T IA X. With X = plx(E, r) = R T, R = diag(E, E), T = [1 0; -[r] 1]: first rotate,
/// M = R^T IA R, then shift, T^T M T (RBDA Sec. 2.13): the angular columns j of M T are
/// M e_j - sum_k (r x e_j)_k M e_(k+3), and T^T [n; f] = [n + r x f; f]. IA and M are symmetric,
/// [A B; B^T D]: M's block B is the transpose of the force halves of its angular columns, so the
/// moment halves of its linear columns are not computed (and IA's are never read).
ELDYN_PACKED ArticulatedInertia transformed_back(const ArticulatedInertia& IA, const Transform& X) {
  // IA R: column j = sum_k E_kj IA e_k, and the force half of column j + 3 from IA e_(k+3)
  ArticulatedInertia M;
#pragma GCC unroll 3
  for (int j = 0; j < 3; ++j) {
    const Vec& Ej = X.col[j];
    M.col[j] = IA.col[0] * Ej[0] + IA.col[1] * Ej[1] + IA.col[2] * Ej[2];
    M.col[j + 3].f = IA.col[3].f * Ej[0] + IA.col[4].f * Ej[1] + IA.col[5].f * Ej[2];
  }
  // R^T (IA R): those halves rotated back
#pragma GCC unroll 3
  for (int j = 0; j < 3; ++j) {
    M.col[j] = {rotate_back(X, M.col[j].n), rotate_back(X, M.col[j].f)};
    M.col[j + 3].f = rotate_back(X, M.col[j + 3].f);
  }
  // B e_j = [(B^T e_0)_j, (B^T e_1)_j, (B^T e_2)_j], B^T e_k the force half of column k
#pragma GCC unroll 3
  for (int j = 0; j < 3; ++j)
    M.col[j + 3].n = Vec{M.col[0].f[j], M.col[1].f[j], M.col[2].f[j], 0.0};
  // M T: r x e_0 = [0, r_z, -r_y], r x e_1 = [-r_z, 0, r_x], r x e_2 = [r_y, -r_x, 0]
  const Vec& r = X.r;
  M.col[0] += M.col[5] * r[1] - M.col[4] * r[2];
  M.col[1] += M.col[3] * r[2] - M.col[5] * r[0];
  M.col[2] += M.col[4] * r[0] - M.col[3] * r[1];
  // T^T (M T)
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) M.col[k].n += cross(r, M.col[k].f);
  return M;
}

// --- inverse inertias ---

/// The unit force e_k: a moment about axis k (k < 3) or a force along axis k - 3.
ELDYN_PACKED Force unit_force(int k) {
  return k < 3 ? Force{kUnit[k], Vec{}} : Force{Vec{}, kUnit[k - 3]};
}
/// Omega f = sum_k column k times f_k.
ELDYN_PACKED Motion operator*(const InverseInertia& Om, const Force& f) {
  Motion m = Om.col[0] * f.n[0];
  m += Om.col[1] * f.n[1];
  m += Om.col[2] * f.n[2];
  m += Om.col[3] * f.f[0];
  m += Om.col[4] * f.f[1];
  m += Om.col[5] * f.f[2];
  return m;
}
/// X Omega X^T for X = BXA: an inverse inertia in A expressed in B (column k: X Omega AX*B e_k).
ELDYN_PACKED InverseInertia transformed(const InverseInertia& Om, const Transform& X) {
  InverseInertia out;
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) out.col[k] = apply(X, Om * apply_transpose(X, unit_force(k)));
  return out;
}
}  // namespace ELDYN_ISA
}  // namespace eldyn::packed
