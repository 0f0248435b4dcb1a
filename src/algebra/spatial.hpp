// Spatial vector algebra (Featherstone, "Rigid Body Dynamics Algorithms", 2008, Ch. 2),
// written for speed: no 6x6 matrices, every operation on its 3x3 / 3-vector blocks.
//
// Motion vectors m = [w; v] (angular; linear at the frame origin), force vectors
// f = [n; f] (moment about the origin; force). A Plucker transform BXA = plx(E, r) maps
// motion from frame A to frame B: E rotates A coordinates into B coordinates, r is B's origin
// in A coordinates (RBDA eq. 2.24):  w_B = E w_A,  v_B = E (v_A - r x w_A).
// Its dual maps forces (BX*A), and its transpose maps forces from B back to A.
#pragma once

#include <Eigen/Core>

namespace eldyn::spatial {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Spatial motion vector [w; v].
struct Motion {
  Vector3d w = Vector3d::Zero();  ///< angular part
  Vector3d v = Vector3d::Zero();  ///< linear part, at the frame origin

  Motion operator+(const Motion& o) const { return {w + o.w, v + o.v}; }
  Motion operator-(const Motion& o) const { return {w - o.w, v - o.v}; }
  Motion operator*(double s) const { return {w * s, v * s}; }
  Motion& operator+=(const Motion& o) {
    w += o.w;
    v += o.v;
    return *this;
  }
  double dot_force(const struct Force& f) const;
};

/// Spatial force vector [n; f].
struct Force {
  Vector3d n = Vector3d::Zero();  ///< moment about the frame origin
  Vector3d f = Vector3d::Zero();  ///< force

  Force operator+(const Force& o) const { return {n + o.n, f + o.f}; }
  Force operator-(const Force& o) const { return {n - o.n, f - o.f}; }
  Force operator*(double s) const { return {n * s, f * s}; }
  Force& operator+=(const Force& o) {
    n += o.n;
    f += o.f;
    return *this;
  }
  Force& operator-=(const Force& o) {
    n -= o.n;
    f -= o.f;
    return *this;
  }
};

inline double Motion::dot_force(const Force& f) const {
  return w.dot(f.n) + v.dot(f.f);
}

/// m1 x m2 (crm, RBDA eq. 2.31): [w1 x w2; w1 x v2 + v1 x w2].
inline Motion cross(const Motion& a, const Motion& b) {
  return {a.w.cross(b.w), a.w.cross(b.v) + a.v.cross(b.w)};
}

/// m x* f (crf, RBDA eq. 2.32): [w x n + v x f; w x f].
inline Force cross(const Motion& a, const Force& b) {
  return {a.w.cross(b.n) + a.v.cross(b.f), a.w.cross(b.f)};
}

/// Plucker transform BXA = plx(E, r) (RBDA eq. 2.24).
struct Transform {
  Matrix3d E = Matrix3d::Identity();  ///< rotation, A coordinates -> B coordinates
  Vector3d r = Vector3d::Zero();      ///< origin of B in A coordinates

  /// BXA m: [E w; E (v - r x w)].
  Motion apply(const Motion& m) const { return {E * m.w, E * (m.v - r.cross(m.w))}; }
  /// BX*A f: [E (n - r x f); E f].
  Force apply(const Force& f) const { return {E * (f.n - r.cross(f.f)), E * f.f}; }
  /// BXA^T f = AX*B f: force in B back to A: [E^T n + r x E^T f; E^T f].
  Force apply_transpose(const Force& f) const {
    const Vector3d fa = E.transpose() * f.f;
    return {E.transpose() * f.n + r.cross(fa), fa};
  }
  /// AXB m: motion in B back to A: [E^T w; E^T v + r x E^T w].
  Motion apply_inverse(const Motion& m) const {
    const Vector3d wa = E.transpose() * m.w;
    return {wa, E.transpose() * m.v + r.cross(wa)};
  }
  /// CXA = (CXB)(BXA): this = BXA, left = CXB.
  Transform then(const Transform& left) const { return {left.E * E, r + E.transpose() * left.r}; }
};

/// [x]: the cross-product matrix, [x] y = x x y.
inline Matrix3d skew(const Vector3d& x) {
  Matrix3d S;
  S << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return S;
}

/// Rigid-body spatial inertia about the frame origin (RBDA eq. 2.63): mass m, first moment
/// h = m c, rotational inertia Ibar = I_c + m [c][c]^T about the origin.
struct Inertia {
  double m = 0;
  Vector3d h = Vector3d::Zero();
  Matrix3d Ibar = Matrix3d::Zero();

  /// From mass, centre of mass c and inertia I_c about it.
  static Inertia from_com(double mass, const Vector3d& c, const Matrix3d& I_c) {
    return {mass, mass * c,
            I_c + mass * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose())};
  }
  /// I m = [Ibar w + h x v; m v - h x w].
  Force operator*(const Motion& x) const {
    return {Ibar * x.w + h.cross(x.v), m * x.v - h.cross(x.w)};
  }
  Inertia operator+(const Inertia& o) const { return {m + o.m, h + o.h, Ibar + o.Ibar}; }
  Inertia& operator+=(const Inertia& o) {
    m += o.m;
    h += o.h;
    Ibar += o.Ibar;
    return *this;
  }
  /// X^T I X: this inertia, expressed in B, expressed in A (RBDA eq. 2.66):
  /// h_A = E^T h + m r,  Ibar_A = E^T Ibar E - [r][E^T h] - [h_A][r].
  Inertia transformed_back(const Transform& X) const {
    const Vector3d Eh = X.E.transpose() * h;
    const Vector3d hA = Eh + m * X.r;
    const Matrix3d R = skew(X.r);
    return {m, hA, X.E.transpose() * Ibar * X.E - R * skew(Eh) - skew(hA) * R};
  }
};

/// A general symmetric spatial inertia (articulated-body inertia), by blocks:
/// IA [w; v] = [A w + B v; B^T w + D v], A and D symmetric.
struct ArticulatedInertia {
  Matrix3d A = Matrix3d::Zero(), B = Matrix3d::Zero(), D = Matrix3d::Zero();

  static ArticulatedInertia from(const Inertia& I) {
    return {I.Ibar, skew(I.h), I.m * Matrix3d::Identity()};
  }
  Force operator*(const Motion& x) const {
    return {A * x.w + B * x.v, B.transpose() * x.w + D * x.v};
  }
  /// X^T IA X, the inertia in A (see docs: rotate by E, then shift by r).
  ArticulatedInertia transformed_back(const Transform& X) const {
    const Matrix3d Et = X.E.transpose();
    const Matrix3d A1 = Et * A * X.E, B1 = Et * B * X.E, D1 = Et * D * X.E;
    const Matrix3d R = skew(X.r);
    const Matrix3d RBt = R * B1.transpose();
    return {A1 + RBt + RBt.transpose() - R * D1 * R, B1 + R * D1, D1};
  }
  ArticulatedInertia& operator+=(const ArticulatedInertia& o) {
    A += o.A;
    B += o.B;
    D += o.D;
    return *this;
  }
  /// IA - U U^T / d for a spatial force U.
  void subtract_outer(const Force& U, double inv_d) {
    A.noalias() -= (inv_d * U.n) * U.n.transpose();
    B.noalias() -= (inv_d * U.n) * U.f.transpose();
    D.noalias() -= (inv_d * U.f) * U.f.transpose();
  }
};

}  // namespace eldyn::spatial
