// Packed spatial algebra for the hot loops of RNEA, CRBA and ABA: the same quantities as
// spatial.hpp, each 3-vector held in one 4-lane SIMD register [x, y, z, 0] (GCC/Clang vector
// extensions: AVX on x86-64-v3 and later, two SSE2 halves on plain x86-64). A 3x3 product is
// then three broadcasts and three multiply-adds, a cross product three shuffles and two
// multiplies, instead of nine and six scalar operations with their loads.
//
// The lane 3 of every vector is 0 and stays 0 under every operation below.
// Featherstone's symbols as in spatial.hpp: motion [w; v], force [n; f], BXA = plx(E, r).
#pragma once

#include <Eigen/Core>
#include <eldyn/spatial.hpp>

// Every function is always inlined, so that no out-of-line copy with a 32-byte vector in its
// signature exists: code compiled with and without AVX can then be mixed (-Wpsabi, which
// warns of such copies, is off for eldyn's targets for this reason).
#define ELDYN_PACKED inline __attribute__((always_inline))

namespace eldyn::packed {

/// A 3-vector [x, y, z, 0] in one register.
using Vec = double __attribute__((vector_size(32)));

/// The unit vectors e_0, e_1, e_2 (constants: writing one lane of a vector in memory and
/// reading the vector back stalls the store-to-load forwarding).
inline constexpr Vec kUnit[3] = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}};

ELDYN_PACKED Vec load(const Eigen::Vector3d& x) {
  return Vec{x.x(), x.y(), x.z(), 0.0};
}
ELDYN_PACKED Eigen::Vector3d to_eigen(const Vec& x) {
  return {x[0], x[1], x[2]};
}

/// [y, z, x, 0]
ELDYN_PACKED Vec yzx(const Vec& a) {
  return __builtin_shufflevector(a, a, 1, 2, 0, 3);
}
/// [a_k, a_k, a_k, a_k]
template <int k>
ELDYN_PACKED Vec broadcast(const Vec& a) {
  return __builtin_shufflevector(a, a, k, k, k, k);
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

/// Spatial motion vector [w; v].
struct Motion {
  Vec w{}, v{};
  __attribute__((always_inline)) Motion operator+(const Motion& o) const {
    return {w + o.w, v + o.v};
  }
  __attribute__((always_inline)) Motion& operator+=(const Motion& o) {
    w += o.w;
    v += o.v;
    return *this;
  }
};

/// Spatial force vector [n; f].
struct Force {
  Vec n{}, f{};
  __attribute__((always_inline)) Force operator+(const Force& o) const {
    return {n + o.n, f + o.f};
  }
  __attribute__((always_inline)) Force operator-(const Force& o) const {
    return {n - o.n, f - o.f};
  }
  __attribute__((always_inline)) Force operator*(double s) const { return {n * s, f * s}; }
  __attribute__((always_inline)) Force& operator+=(const Force& o) {
    n += o.n;
    f += o.f;
    return *this;
  }
  __attribute__((always_inline)) Force& operator-=(const Force& o) {
    n -= o.n;
    f -= o.f;
    return *this;
  }
};

ELDYN_PACKED Motion load(const spatial::Motion& m) {
  return {load(m.w), load(m.v)};
}
ELDYN_PACKED Force load(const spatial::Force& f) {
  return {load(f.n), load(f.f)};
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

/// Plucker transform BXA = plx(E, r), E held by columns (for E x) and by rows (for E^T x).
struct Transform {
  Vec col[3]{};  ///< columns of E
  Vec row[3]{};  ///< rows of E = columns of E^T
  Vec r{};       ///< origin of B in A coordinates

  __attribute__((always_inline)) static Transform from(const spatial::Transform& X) {
    Transform P;
    for (int k = 0; k < 3; ++k) {
      P.col[k] = load(Eigen::Vector3d(X.E.col(k)));
      P.row[k] = load(Eigen::Vector3d(X.E.row(k).transpose()));
    }
    P.r = load(X.r);
    return P;
  }
  /// E x
  __attribute__((always_inline)) Vec rotate(const Vec& x) const { return mul(col, x); }
  /// E^T x
  __attribute__((always_inline)) Vec rotate_back(const Vec& x) const { return mul(row, x); }
  /// BXA m: [E w; E (v - r x w)].
  __attribute__((always_inline)) Motion apply(const Motion& m) const {
    return {rotate(m.w), rotate(m.v - cross(r, m.w))};
  }
  /// AXB m: motion in B back to A: [E^T w; E^T v + r x E^T w].
  __attribute__((always_inline)) Motion apply_inverse(const Motion& m) const {
    const Vec wa = rotate_back(m.w);
    return {wa, rotate_back(m.v) + cross(r, wa)};
  }
  /// CXA = (CXB)(BXA) for this = BXA, left = CXB: E = E_left E, r = r + E^T r_left.
  __attribute__((always_inline)) Transform then(const Transform& left) const {
    Transform out;
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
      out.col[k] = left.rotate(col[k]);       // E_left (E e_k)
      out.row[k] = rotate_back(left.row[k]);  // (E_left E)^T e_k = E^T (E_left^T e_k)
    }
    out.r = r + rotate_back(left.r);
    return out;
  }
  /// BXA^T f = AX*B f: [E^T n + r x E^T f; E^T f].
  __attribute__((always_inline)) Force apply_transpose(const Force& f) const {
    const Vec fa = rotate_back(f.f);
    return {rotate_back(f.n) + cross(r, fa), fa};
  }
};

/// The part of BXA = plx(E, r) that maps back from B to A: E by rows (= E^T by columns) and
/// r. Enough for B's forces and motions expressed in A, at half the cost of composing a full
/// Transform; used for iX_0 (B = body i, A = the root).
struct BackTransform {
  Vec row[3]{};  ///< rows of E
  Vec r{};       ///< origin of B in A coordinates

  /// E^T x
  __attribute__((always_inline)) Vec rotate_back(const Vec& x) const { return mul(row, x); }
  /// The back part of (CXB)(BXA) for this = BXA, left = CXB: rows of E_left E are
  /// E^T (rows of E_left), and r = r + E^T r_left.
  __attribute__((always_inline)) BackTransform then(const Transform& left) const {
    return {{rotate_back(left.row[0]), rotate_back(left.row[1]), rotate_back(left.row[2])},
            r + rotate_back(left.r)};
  }
  /// BXA^T f = AX*B f: [E^T n + r x E^T f; E^T f].
  __attribute__((always_inline)) Force apply_transpose(const Force& f) const {
    const Vec fa = rotate_back(f.f);
    return {rotate_back(f.n) + cross(r, fa), fa};
  }
  /// AXB m: [E^T w; E^T v + r x E^T w].
  __attribute__((always_inline)) Motion apply_inverse(const Motion& m) const {
    const Vec wa = rotate_back(m.w);
    return {wa, rotate_back(m.v) + cross(r, wa)};
  }
};

/// The back part of a transform.
ELDYN_PACKED BackTransform back(const Transform& X) {
  return {{X.row[0], X.row[1], X.row[2]}, X.r};
}

/// Rigid-body spatial inertia about the frame origin: m, h = m c, Ibar (symmetric: its
/// columns are its rows).
struct Inertia {
  Vec Ibar[3]{};
  Vec h{};
  double m = 0;

  __attribute__((always_inline)) static Inertia from(const spatial::Inertia& I) {
    Inertia P;
    for (int k = 0; k < 3; ++k) P.Ibar[k] = load(Eigen::Vector3d(I.Ibar.col(k)));
    P.h = load(I.h);
    P.m = I.m;
    return P;
  }
  /// I x = [Ibar w + h x v; m v - h x w].
  __attribute__((always_inline)) Force operator*(const Motion& x) const {
    return {mul(Ibar, x.w) + cross(h, x.v), m * x.v - cross(h, x.w)};
  }
};

/// X^T I X: the inertia I, expressed in B, expressed in A (RBDA eq. 2.66). With a = E^T h:
/// h_A = a + m r and Ibar_A = E^T Ibar E - [r][a] - [h_A][r]
///                          = E^T Ibar E + (2 r.a + m r.r) 1 - a r^T - r h_A^T.
ELDYN_PACKED Inertia transformed_back(const Inertia& I, const Transform& X) {
  Inertia out;
  const Vec a = X.rotate_back(I.h);
  out.h = a + I.m * X.r;
  out.m = I.m;
  const double alpha = 2 * dot(X.r, a) + I.m * dot(X.r, X.r);
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) {
    // column k: E^T Ibar E e_k + alpha e_k - a r_k - r h_A,k
    out.Ibar[k] =
        X.rotate_back(mul(I.Ibar, X.col[k])) + alpha * kUnit[k] - a * X.r[k] - X.r * out.h[k];
  }
  return out;
}

ELDYN_PACKED Inertia& operator+=(Inertia& a, const Inertia& b) {
  a.Ibar[0] += b.Ibar[0];
  a.Ibar[1] += b.Ibar[1];
  a.Ibar[2] += b.Ibar[2];
  a.h += b.h;
  a.m += b.m;
  return a;
}

/// A symmetric 6x6 spatial inertia (articulated-body inertia) by its six columns: column k is
/// the force IA e_k for the unit motion e_k (k < 3: angular, k >= 3: linear).
struct ArticulatedInertia {
  Force col[6]{};

  /// A rigid-body inertia as a 6x6 matrix: columns I [e_k; 0] and I [0; e_k].
  static ArticulatedInertia from(const Inertia& I) {
    ArticulatedInertia out;
    for (int k = 0; k < 3; ++k) {
      out.col[k] = I * Motion{kUnit[k], Vec{}};
      out.col[k + 3] = I * Motion{Vec{}, kUnit[k]};
    }
    return out;
  }
  /// IA x = sum_k column k times x_k.
  __attribute__((always_inline)) Force operator*(const Motion& x) const {
    Force f = col[0] * x.w[0];
    f += col[1] * x.w[1];
    f += col[2] * x.w[2];
    f += col[3] * x.v[0];
    f += col[4] * x.v[1];
    f += col[5] * x.v[2];
    return f;
  }
  /// IA - U U^T / d for a spatial force U.
  __attribute__((always_inline)) void subtract_outer(const Force& U, double inv_d) {
    const Force Ud = U * inv_d;
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
      col[k] -= Ud * U.n[k];
      col[k + 3] -= Ud * U.f[k];
    }
  }
  __attribute__((always_inline)) ArticulatedInertia& operator+=(const ArticulatedInertia& o) {
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) col[k] += o.col[k];
    return *this;
  }
};

/// X^T IA X. With X = plx(E, r) = R T, R = diag(E, E), T = [1 0; -[r] 1]: first rotate,
/// M = R^T IA R, then shift, T^T M T (RBDA Sec. 2.13): the angular columns j of M T are
/// M e_j - sum_k (r x e_j)_k M e_(k+3), and T^T [n; f] = [n + r x f; f].
ELDYN_PACKED ArticulatedInertia transformed_back(const ArticulatedInertia& IA, const Transform& X) {
  // IA R: column j (and j + 3) = sum_k E_kj IA e_k (and IA e_(k+3))
  ArticulatedInertia M;
#pragma GCC unroll 3
  for (int j = 0; j < 3; ++j) {
    const Vec& Ej = X.col[j];
    M.col[j] = IA.col[0] * Ej[0] + IA.col[1] * Ej[1] + IA.col[2] * Ej[2];
    M.col[j + 3] = IA.col[3] * Ej[0] + IA.col[4] * Ej[1] + IA.col[5] * Ej[2];
  }
  // R^T (IA R): both halves of every column rotated back
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) M.col[k] = {X.rotate_back(M.col[k].n), X.rotate_back(M.col[k].f)};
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

}  // namespace eldyn::packed
