// The body-axes algebra and the two recursions the symbolic engine runs on two scalar types:
// the composite inertias and the composite-rigid-body algorithm for M (docs/theory.md), written
// once over a Ring. derivation.cpp runs them on GiNaC expressions (ExRing: each entry reduced
// to the canonical form), recursions.cpp on the nodes of a generated function's graph (Graph:
// constants folded and zeros dropped as nodes are built).
//
// A Ring has a type Scalar and zero(), sum(a, b), difference(a, b), product(a, b), scale(a, c)
// (c a small integer or, on the graph, a double) and fold(a), the canonical form of a, applied
// to every entry an operation below returns.
#pragma once

#include <array>
#include <eldyn/model.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <vector>

namespace eldyn::symbolic {

/// GiNaC expressions as a Ring: sums and products built as they are, every entry of a result
/// reduced to the derivation's canonical form (Derivation::reduce).
struct ExRing {
  using Scalar = GiNaC::ex;
  const Derivation& d;
  GiNaC::ex zero() const { return 0; }
  GiNaC::ex sum(const GiNaC::ex& a, const GiNaC::ex& b) const { return a + b; }
  GiNaC::ex difference(const GiNaC::ex& a, const GiNaC::ex& b) const { return a - b; }
  GiNaC::ex product(const GiNaC::ex& a, const GiNaC::ex& b) const { return a * b; }
  GiNaC::ex scale(const GiNaC::ex& a, int c) const { return c * a; }
  GiNaC::ex fold(const GiNaC::ex& a) const { return d.reduce(a); }
};

/// 3-vectors and 3 x 3 matrices (row-major) of a Ring's scalars.
template <class Ring>
struct Algebra {
  using S = typename Ring::Scalar;
  using V = std::array<S, 3>;
  using R3 = std::array<V, 3>;
  Ring& g;

  // a + b
  V vadd(const V& a, const V& b) const {
    return V{g.fold(g.sum(a[0], b[0])), g.fold(g.sum(a[1], b[1])), g.fold(g.sum(a[2], b[2]))};
  }
  // a - b
  V minus(const V& a, const V& b) const {
    return V{g.fold(g.difference(a[0], b[0])), g.fold(g.difference(a[1], b[1])),
             g.fold(g.difference(a[2], b[2]))};
  }
  // a x b
  V cross(const V& a, const V& b) const {
    return V{g.fold(g.difference(g.product(a[1], b[2]), g.product(a[2], b[1]))),
             g.fold(g.difference(g.product(a[2], b[0]), g.product(a[0], b[2]))),
             g.fold(g.difference(g.product(a[0], b[1]), g.product(a[1], b[0])))};
  }
  // a . b
  S dot(const V& a, const V& b) const {
    return g.fold(
        g.sum(g.sum(g.product(a[0], b[0]), g.product(a[1], b[1])), g.product(a[2], b[2])));
  }
  // R v
  V mat(const R3& R, const V& v) const {
    V out;
    for (int r = 0; r < 3; ++r) out[r] = dot(R[r], v);
    return out;
  }
  // R^T v
  V mat_t(const R3& R, const V& v) const {
    V out;
    for (int c = 0; c < 3; ++c) out[c] = dot(V{R[0][c], R[1][c], R[2][c]}, v);
    return out;
  }
  // a x, x a scalar
  V scaled(const V& a, const S& x) const {
    return V{g.fold(g.product(a[0], x)), g.fold(g.product(a[1], x)), g.fold(g.product(a[2], x))};
  }
};

/// A body's inertia about its frame's origin, in its axes: mass m, first moment h = m c and
/// rotational inertia I; also the shape of its time derivative (m = 0, recursions.cpp).
template <class S>
struct BodyInertia {
  S m;
  std::array<S, 3> h;
  std::array<std::array<S, 3>, 3> I;
};

/// The derivation's local transforms (R_i, P_i: frame i in its parent's), joint axes and each
/// body's own inertia about its origin, as scalars of a Ring.
template <class S>
struct Bodies {
  std::vector<std::array<std::array<S, 3>, 3>> R;
  std::vector<std::array<S, 3>> P, axis;
  std::vector<BodyInertia<S>> I;
};

/// The bodies of `d` as scalars: lift(e) of every expression e (a canonical polynomial),
/// lift_axis(a) of the joint axes' numbers; body by body, entry by entry.
template <class S, class Lift, class LiftAxis>
Bodies<S> make_bodies(const Derivation& d, Lift lift, LiftAxis lift_axis) {
  const size_t n = static_cast<size_t>(d.n);
  Bodies<S> b{std::vector<std::array<std::array<S, 3>, 3>>(n), std::vector<std::array<S, 3>>(n),
              std::vector<std::array<S, 3>>(n), std::vector<BodyInertia<S>>(n)};
  for (size_t i = 0; i < n; ++i) {
    const Vec3& c = d.com[i];
    const GiNaC::ex& m = d.mass[i];
    const GiNaC::ex cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    b.I[i].m = lift(m);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        b.R[i][r][k] = lift(d.R_local[i][r][k]);
        // about the body's origin: I_O = I_c + m (|c|^2 E - c c^T)
        b.I[i].I[r][k] =
            lift(d.inertia[i][r][k] + m * ((r == k ? cc : GiNaC::ex(0)) - c[r] * c[k]));
      }
      b.P[i][r] = lift(d.p_local[i][r]);
      b.axis[i][r] = lift_axis(d.axis[i][r]);
      // h = m c
      b.I[i].h[r] = lift(m * c[r]);
    }
  }
  return b;
}

/// B += the child's inertia-shaped quantity C seen from its parent (R, P: the child's frame in
/// the parent's): m' = m, h' = R h + m P,
/// I' = R I R^T + m(|P|^2 E - P P^T) + 2 (P . Rh) E - Rh P^T - P Rh^T.
template <class Ring, class S = typename Ring::Scalar>
void add_to_parent(const Algebra<Ring>& A, BodyInertia<S>& B, const BodyInertia<S>& C,
                   const typename Algebra<Ring>::R3& R, const typename Algebra<Ring>::V& P) {
  using V = typename Algebra<Ring>::V;
  Ring& g = A.g;
  const V Rh = A.mat(R, C.h);
  typename Algebra<Ring>::R3 IRt;  // I R^T: column k = I (row k of R)
  for (int k = 0; k < 3; ++k) {
    const V col = A.mat(C.I, R[k]);
    for (int r = 0; r < 3; ++r) IRt[r][k] = col[r];
  }
  const S pp = A.dot(P, P), pRh = A.dot(P, Rh);
  for (int r = 0; r < 3; ++r) {
    // h' = R h + m P
    B.h[r] = g.fold(g.sum(B.h[r], g.sum(Rh[r], g.product(C.m, P[r]))));
    for (int k = r; k < 3; ++k) {  // symmetric: the upper triangle, mirrored
      const S RIRt = A.dot(R[r], V{IRt[0][k], IRt[1][k], IRt[2][k]});
      S t = g.difference(r == k ? pp : g.zero(), g.product(P[r], P[k]));
      t = g.sum(RIRt, g.product(C.m, t));
      if (r == k) t = g.sum(t, g.scale(pRh, 2));
      t = g.difference(t, g.sum(g.product(Rh[r], P[k]), g.product(P[r], Rh[k])));
      B.I[r][k] = B.I[k][r] = g.fold(g.sum(B.I[r][k], t));
    }
  }
  B.m = g.fold(g.sum(B.m, C.m));
}

/// The composite inertias IC_i (body i and everything below it, about its origin, in its
/// axes): children into parents, a child's index larger than its parent's.
template <class Ring, class S = typename Ring::Scalar>
std::vector<BodyInertia<S>> composite_inertias(const Algebra<Ring>& A, const Model& model,
                                               const Bodies<S>& B) {
  std::vector<BodyInertia<S>> IC = B.I;
  for (size_t i = IC.size(); i-- > 0;) {
    const int parent = model.parent(static_cast<int>(i));
    if (parent >= 0) add_to_parent(A, IC[static_cast<size_t>(parent)], IC[i], B.R[i], B.P[i]);
  }
  return IC;
}

/// M by the composite-rigid-body algorithm: M_ab = S_a^T X_ab^* IC_b S_b with the composite
/// inertias IC_b about each body's origin in its axes, so that no product of two long
/// Jacobian columns is ever formed; rotor(b) is joint b's reflected rotor inertia (added to
/// M_bb), asked for when M_bb is formed. Returns M[a][b].
template <class Ring, class Rotor, class S = typename Ring::Scalar>
std::vector<std::vector<S>> crba(const Algebra<Ring>& A, const Model& model,
                                 const std::vector<JointType>& types, const Bodies<S>& B,
                                 const std::vector<BodyInertia<S>>& Ic, Rotor rotor) {
  using V = typename Algebra<Ring>::V;
  Ring& g = A.g;
  const size_t n = types.size();
  std::vector<std::vector<S>> M(n, std::vector<S>(n, g.zero()));
  // S_j . F: the joint's unit motion in its own axes, revolute (a, 0), prismatic (0, a)
  const auto project = [&](size_t j, const V& f, const V& nm) {
    return A.dot(B.axis[j], types[j] == JointType::revolute ? nm : f);
  };
  for (size_t b = 0; b < n; ++b) {
    // F = IC_b S_b: the force f = m v + w x h and the moment n = I_O w + h x v
    V f, nm;
    if (types[b] == JointType::revolute) {
      f = A.cross(B.axis[b], Ic[b].h);
      nm = A.mat(Ic[b].I, B.axis[b]);
    } else {
      f = A.scaled(B.axis[b], Ic[b].m);
      nm = A.cross(Ic[b].h, B.axis[b]);
    }
    M[b][b] = g.fold(g.sum(project(b, f, nm), rotor(b)));
    // up the tree, F in each ancestor's axes: f' = R f, n' = R n + P x f'
    for (int j = static_cast<int>(b); model.parent(j) >= 0; j = model.parent(j)) {
      const size_t u = static_cast<size_t>(j);
      f = A.mat(B.R[u], f);
      nm = A.vadd(A.mat(B.R[u], nm), A.cross(B.P[u], f));
      const size_t pa = static_cast<size_t>(model.parent(j));
      M[pa][b] = M[b][pa] = project(pa, f, nm);
    }
  }
  return M;
}

}  // namespace eldyn::symbolic
