// The recursive algorithms on a generated function's graph (recursions.hpp): CRBA (spatial.hpp),
// the Coriolis-matrix and Christoffel recursions of Echeandia & Wensing, g from the composite
// inertias and the Newton-Euler algorithm. The order in which each builds its nodes is the
// order of the generated code's temporaries.
#include "recursions.hpp"

#include <array>
#include <eldyn/symbolic/codegen.hpp>

#include "spatial.hpp"

namespace eldyn::symbolic {

using GiNaC::ex;

namespace {

using GA = Algebra<Graph>;
using V = GA::V;
using R3 = GA::R3;
using Inertia = BodyInertia<int>;

// a number of the derivation as a double
double value(const ex& e) {
  return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double();
}

// the bodies as graph nodes: numbers fold into constants, symbolic parameters are variables
Bodies<int> graph_bodies(FunctionBuilder& fb, const Derivation& d) {
  Graph& g = fb.graph();
  return make_bodies<int>(
      d, [&](const ex& e) { return fb.horner(d.reduce(e)); },
      [&](const ex& e) { return g.constant(value(e)); });
}

// a / 2
V half(Graph& g, const V& a) {
  return V{g.scale(a[0], 0.5), g.scale(a[1], 0.5), g.scale(a[2], 0.5)};
}

// Spatial motion (w, u: angular velocity, velocity of the frame's origin) and force (n: moment
// about the origin, f) vectors of graph nodes, in one body's axes.
struct Motion3 {
  V w, u;
};
struct Force3 {
  V n, f;
};

// Spatial algebra on them, in one body's axes.
struct Spatial {
  const GA& A;
  // I v = (I w + h x u, w x h + m u)
  Force3 apply(const Inertia& I, const Motion3& v) const {
    return {A.vadd(A.mat(I.I, v.w), A.cross(I.h, v.u)),
            A.vadd(A.cross(v.w, I.h), A.scaled(v.u, I.m))};
  }
  // a x b
  Motion3 cross(const Motion3& a, const Motion3& b) const {
    return {A.cross(a.w, b.w), A.vadd(A.cross(a.w, b.u), A.cross(a.u, b.w))};
  }
  // a x* f = (w x n + u x f, w x f)
  Force3 cross(const Motion3& a, const Force3& f) const {
    return {A.vadd(A.cross(a.w, f.n), A.cross(a.u, f.f)), A.cross(a.w, f.f)};
  }
  // a + b
  Force3 sum(const Force3& a, const Force3& b) const {
    return {A.vadd(a.n, b.n), A.vadd(a.f, b.f)};
  }
  // m . f = w . n + u . f
  int dot(const Motion3& m, const Force3& f) const {
    return A.g.sum(A.dot(m.w, f.n), A.dot(m.u, f.f));
  }
  // a child's force in its parent's axes (R, p: the child's frame there): (R n + p x R f, R f)
  Force3 up(const Force3& F, const R3& R, const V& p) const {
    const V f = A.mat(R, F.f);
    return {A.vadd(A.mat(R, F.n), A.cross(p, f)), f};
  }
  // a parent's motion in its child's axes: (R^T w, R^T (u + w x p))
  Motion3 down(const Motion3& m, const R3& R, const V& p) const {
    return {A.mat_t(R, m.w), A.mat_t(R, A.vadd(m.u, A.cross(m.w, p)))};
  }
};

// S_i: the joint's unit motion in its body's axes, revolute (a, 0), prismatic (0, a)
Motion3 joint_motion(const Derivation& d, const Bodies<int>& B, size_t i, const V& O) {
  return d.types[i] == JointType::revolute ? Motion3{B.axis[i], O} : Motion3{O, B.axis[i]};
}

// dI/dt of I moving with v: m' = 0, h' = w x h + m u, I' = [w] I - I [w] - [u][h] - [h][u]
// = X + X^T - u h^T - h u^T + 2 (u . h) E with X = [w] I (column k: w x I e_k; I symmetric)
Inertia rate(const GA& A, const Inertia& I, const Motion3& v) {
  Graph& g = A.g;
  Inertia out{g.zero(), A.vadd(A.cross(v.w, I.h), A.scaled(v.u, I.m)), {}};
  // X = [w] I column by column, then I' entry by entry (upper triangle, mirrored)
  const int uh2 = g.scale(A.dot(v.u, I.h), 2);
  R3 X;
  for (int k = 0; k < 3; ++k) {
    const V c = A.cross(v.w, V{I.I[0][k], I.I[1][k], I.I[2][k]});
    for (int r = 0; r < 3; ++r) X[r][k] = c[static_cast<size_t>(r)];
  }
  for (int r = 0; r < 3; ++r)
    for (int k = r; k < 3; ++k) {
      int t = g.difference(g.sum(X[r][k], X[k][r]),
                           g.sum(g.product(v.u[r], I.h[k]), g.product(I.h[r], v.u[k])));
      if (r == k) t = g.sum(t, uh2);
      out.I[r][k] = out.I[k][r] = t;
    }
  return out;
}

// What Algorithm 1 carries from the root to the leaves, per body: v_i, Sdot_i = v_i x S_i, and
// the body's dI/dt and I v (summed into the composites on the way back).
struct CoriolisForward {
  std::vector<Motion3> v, Sdot;
  std::vector<Inertia> ICdot;
  std::vector<Force3> hC;
};

// root to leaves: v_i = X_i v_p + S_i qd_i, Sdot_i = v_i x S_i, each body's dI/dt and I v
void coriolis_forward(FunctionBuilder& fb, const GA& A, const Model& model, const Derivation& d,
                      const Bodies<int>& B, const V& O, CoriolisForward& s) {
  const Spatial X{A};
  for (size_t i = 0; i < s.v.size(); ++i) {
    const int parent = model.parent(static_cast<int>(i));
    const bool revolute = d.types[i] == JointType::revolute;
    Motion3 vi =
        parent < 0 ? Motion3{O, O} : X.down(s.v[static_cast<size_t>(parent)], B.R[i], B.P[i]);
    const V aqd = A.scaled(B.axis[i], fb.horner(d.qd[i]));
    (revolute ? vi.w : vi.u) = A.vadd(revolute ? vi.w : vi.u, aqd);
    s.v[i] = vi;
    s.Sdot[i] = X.cross(vi, joint_motion(d, B, i, O));
    s.ICdot[i] = rate(A, B.I[i], vi);
    s.hC[i] = X.apply(B.I[i], vi);
  }
}

}  // namespace

NodeMatrix crba_mass_matrix(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  // the composite inertias, then M_ab = S_a^T X_ab^* IC_b S_b (spatial.hpp)
  Graph& g = fb.graph();
  const GA A{g};
  const Bodies<int> B = graph_bodies(fb, d);
  const std::vector<Inertia> Ic = composite_inertias(A, model, B);
  return crba(A, model, d.types, B, Ic, [&](size_t b) { return fb.horner(d.rotor_inertia[b]); });
}

// Leaves to root the composites IC_j, dIC_j/dt and hC_j = sum I_k v_k, and F1 = IC_j Sdot_j +
// BC_j S_j, F2 = IC_j S_j, F3 = BC_j^T S_j (BC_j S_j, BC_j^T S_j = 1/2 dIC_j/dt S_j +- 1/2 S_j
// x* hC_j), carried to every ancestor i: C_ij = S_i . F1, C_ji = Sdot_i . F2 + S_i . F3.
NodeMatrix coriolis_matrix_recursive(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  Graph& g = fb.graph();
  const GA A{g};
  const size_t n = static_cast<size_t>(d.n);
  const Bodies<int> B = graph_bodies(fb, d);
  const int zero = g.constant(0);
  const V O{zero, zero, zero};
  const Spatial X{A};
  const std::vector<Inertia> IC = composite_inertias(A, model, B);
  CoriolisForward s{std::vector<Motion3>(n), std::vector<Motion3>(n), std::vector<Inertia>(n),
                    std::vector<Force3>(n)};
  coriolis_forward(fb, A, model, d, B, O, s);
  // leaves to root: body j's forces F1, F2, F3, carried to its ancestors
  NodeMatrix C(n, std::vector<int>(n, zero));
  for (size_t j = n; j-- > 0;) {
    const Motion3 Sj = joint_motion(d, B, j, O);
    // a = 1/2 dIC_j/dt S_j, b = 1/2 S_j x* hC_j = 1/2 (a_w x n + a_u x f, a_w x f)
    const Force3 Ah = X.apply(s.ICdot[j], Sj), Bh = X.cross(Sj, s.hC[j]);
    const Force3 a{half(g, Ah.n), half(g, Ah.f)}, b{half(g, Bh.n), half(g, Bh.f)};
    Force3 F1 = X.sum(X.sum(X.apply(IC[j], s.Sdot[j]), a), b), F2 = X.apply(IC[j], Sj),
           F3{A.minus(a.n, b.n), A.minus(a.f, b.f)};
    C[j][j] = X.dot(Sj, F1);
    // F1, F2, F3 up to each ancestor i: C_ij and C_ji
    for (int c = static_cast<int>(j); model.parent(c) >= 0; c = model.parent(c)) {
      const size_t cu = static_cast<size_t>(c), i = static_cast<size_t>(model.parent(c));
      F1 = X.up(F1, B.R[cu], B.P[cu]);
      F2 = X.up(F2, B.R[cu], B.P[cu]);
      F3 = X.up(F3, B.R[cu], B.P[cu]);
      C[i][j] = X.dot(joint_motion(d, B, i, O), F1);
      C[j][i] = g.sum(X.dot(s.Sdot[i], F2), X.dot(joint_motion(d, B, i, O), F3));
    }
    // dIC_p/dt += dIC_j/dt, hC_p += hC_j (IC: composite_inertias)
    const int parent = model.parent(static_cast<int>(j));
    if (parent < 0) continue;
    const size_t p = static_cast<size_t>(parent);
    add_to_parent(A, s.ICdot[p], s.ICdot[j], B.R[j], B.P[j]);
    s.hC[p] = X.sum(s.hC[p], X.up(s.hC[j], B.R[j], B.P[j]));
  }
  return C;
}

namespace {

// What the derivative recursion adds to Algorithm 1's forward pass, per body: the spatial
// acceleration a_i = X_i a_p + S_i qdd_i + v_i x S_i qd_i (a_0 = (0, -g0)), alpha_i = S_i x
// X_i a_p + Sdot_i x X_i v_p (psi_i = S_i x X_i v_p = -Sdot_i) and the body's net force F_i =
// I_i a_i + v_i x* I_i v_i (summed into the subtree's on the way back).
struct DerivativeForward {
  std::vector<Motion3> a, alpha;
  std::vector<Force3> F;
};

void derivative_forward(FunctionBuilder& fb, const GA& A, const Model& model, const Derivation& d,
                        const Bodies<int>& B, const V& O, const CoriolisForward& c,
                        DerivativeForward& s) {
  const Spatial X{A};
  Motion3 base{O, O};
  for (int r = 0; r < 3; ++r) base.u[static_cast<size_t>(r)] = fb.horner(-d.gravity[r]);
  for (size_t i = 0; i < s.a.size(); ++i) {
    const int parent = model.parent(static_cast<int>(i));
    const size_t p = static_cast<size_t>(parent);
    const Motion3 ap = X.down(parent < 0 ? base : s.a[p], B.R[i], B.P[i]);
    const Motion3 vp = parent < 0 ? Motion3{O, O} : X.down(c.v[p], B.R[i], B.P[i]);
    const Motion3 Si = joint_motion(d, B, i, O);
    // alpha = S x a_p + Sdot x v_p; a = a_p + S qdd + Sdot qd
    const Motion3 t = X.cross(Si, ap), u = X.cross(c.Sdot[i], vp);
    s.alpha[i] = {A.vadd(t.w, u.w), A.vadd(t.u, u.u)};
    const int qdd = fb.horner(d.qdd[i]), qd = fb.horner(d.qd[i]);
    s.a[i] = {A.vadd(ap.w, A.vadd(A.scaled(Si.w, qdd), A.scaled(c.Sdot[i].w, qd))),
              A.vadd(ap.u, A.vadd(A.scaled(Si.u, qdd), A.scaled(c.Sdot[i].u, qd)))};
    s.F[i] = X.sum(X.apply(B.I[i], s.a[i]), X.cross(c.v[i], c.hC[i]));
  }
}

// -x
Force3 negated(const GA& A, const Force3& f) {
  const V O{A.g.zero(), A.g.zero(), A.g.zero()};
  return {A.minus(O, f.n), A.minus(O, f.f)};
}

// The leaves-to-root pass of the derivative recursion over the two forward passes' quantities
// (s, t; their composites summed into the parents' as it goes), filling D.
struct DerivativeBackward {
  FunctionBuilder& fb;
  const GA& A;
  const Model& model;
  const Derivation& d;
  const Bodies<int>& B;
  const V& O;
  const std::vector<Inertia>& IC;
  CoriolisForward& s;
  DerivativeForward& t;
  std::vector<Motion3> Sdot2;  // 2 Sdot_i
  TauDerivatives& D;

  // row j against i = j or an ancestor of j; column j against a strict ancestor i
  void entries(size_t j, size_t i, const Force3& F1, const Force3& F2, const Force3& w) {
    Graph& g = A.g;
    const Spatial X{A};
    const Motion3 Si = joint_motion(d, B, i, O);
    D.dq[j][i] = g.difference(X.dot(s.Sdot[i], w), X.dot(t.alpha[i], F2));
    D.dqd[j][i] = g.sum(X.dot(Sdot2[i], F2), X.dot(Si, w));
    if (i != j) D.dqd[i][j] = X.dot(Si, F1);
  }

  // body j: F1 = IC 2 Sdot + Ah + Bh, F2 = IC S, w = Ah - Bh (Ah = dIC/dt S, Bh = S x* hC)
  // and G, carried to every ancestor; tau_j = S_j . F_j + I_r qdd_j + tau_f; the composites
  // dIC/dt, hC and F into the parent's
  void body(size_t j) {
    Graph& g = A.g;
    const Spatial X{A};
    const Motion3 Sj = joint_motion(d, B, j, O);
    const Force3 Ah = X.apply(s.ICdot[j], Sj), Bh = X.cross(Sj, s.hC[j]);
    Force3 F1 = X.sum(X.apply(IC[j], Sdot2[j]), X.sum(Ah, Bh)), F2 = X.apply(IC[j], Sj),
           w{A.minus(Ah.n, Bh.n), A.minus(Ah.f, Bh.f)};
    Force3 G = X.sum(X.sum(X.cross(Sj, t.F[j]), negated(A, X.apply(IC[j], t.alpha[j]))),
                     X.sum(X.apply(s.ICdot[j], s.Sdot[j]), X.cross(s.Sdot[j], s.hC[j])));
    entries(j, j, F1, F2, w);
    D.tau[j] = g.sum(X.dot(Sj, t.F[j]),
                     g.product(fb.horner(d.reduce(d.rotor_inertia[j])), fb.horner(d.qdd[j])));
    if (!d.tau_f[j].is_zero()) D.tau[j] = g.sum(D.tau[j], fb.horner(d.tau_f[j]));
    for (int c = static_cast<int>(j); model.parent(c) >= 0; c = model.parent(c)) {
      const size_t cu = static_cast<size_t>(c), i = static_cast<size_t>(model.parent(c));
      F1 = X.up(F1, B.R[cu], B.P[cu]);
      F2 = X.up(F2, B.R[cu], B.P[cu]);
      w = X.up(w, B.R[cu], B.P[cu]);
      G = X.up(G, B.R[cu], B.P[cu]);
      entries(j, i, F1, F2, w);
      D.dq[i][j] = X.dot(joint_motion(d, B, i, O), G);
    }
    const int parent = model.parent(static_cast<int>(j));
    if (parent < 0) return;
    const size_t p = static_cast<size_t>(parent);
    add_to_parent(A, s.ICdot[p], s.ICdot[j], B.R[j], B.P[j]);
    s.hC[p] = X.sum(s.hC[p], X.up(s.hC[j], B.R[j], B.P[j]));
    t.F[p] = X.sum(t.F[p], X.up(t.F[j], B.R[j], B.P[j]));
  }
};

}  // namespace

// Root to leaves Algorithm 1's v_i, Sdot_i, dI_i/dt, h_i and the accelerations, alpha_i and
// forces (derivative_forward); leaves to root (DerivativeBackward) F1, F2 = IC_j S_j and w_j =
// 2 F3 (Algorithm 1's) carried to every ancestor i: dtau/dqd = 2 C + dtau_f/dqd, and with the
// subtree's net force F_j, G_j = S_j x* F_j - IC_j alpha_j + ICdot_j Sdot_j + Sdot_j x* hC_j
// carried too: dtau_j/dq_i = Sdot_i . w - alpha_i . F2 (i = j or an ancestor), dtau_i/dq_j =
// S_i . G (i a strict ancestor).
TauDerivatives rnea_derivatives_recursive(FunctionBuilder& fb, const Model& model,
                                          const Derivation& d) {
  Graph& g = fb.graph();
  const GA A{g};
  const size_t n = static_cast<size_t>(d.n);
  const Bodies<int> B = graph_bodies(fb, d);
  const int zero = g.constant(0);
  const V O{zero, zero, zero};
  const std::vector<Inertia> IC = composite_inertias(A, model, B);
  CoriolisForward s{std::vector<Motion3>(n), std::vector<Motion3>(n), std::vector<Inertia>(n),
                    std::vector<Force3>(n)};
  coriolis_forward(fb, A, model, d, B, O, s);
  DerivativeForward t{std::vector<Motion3>(n), std::vector<Motion3>(n), std::vector<Force3>(n)};
  derivative_forward(fb, A, model, d, B, O, s, t);
  TauDerivatives D{NodeMatrix(n, std::vector<int>(n, zero)),
                   NodeMatrix(n, std::vector<int>(n, zero)), std::vector<int>(n, zero)};
  DerivativeBackward back{fb, A, model, d, B, O, IC, s, t, std::vector<Motion3>(n), D};
  for (size_t i = 0; i < n; ++i)
    back.Sdot2[i] = {A.scaled(s.Sdot[i].w, g.constant(2)), A.scaled(s.Sdot[i].u, g.constant(2))};
  for (size_t j = n; j-- > 0;) back.body(j);
  // the friction's dtau_f/dqd
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < n; ++k) {
      const ex df = d.reduce(d.tau_f[i].diff(d.qd[k]));
      if (!df.is_zero()) D.dqd[i][k] = g.sum(D.dqd[i][k], fb.horner(df));
    }
  return D;
}

// For every body k, in k's axes: its ancestors' axes S_m (carried down the tree, S_m in k =
// X_k S_m in k's parent), F = IC_k S_k and per ancestor G_m = IC_k S_m, T_m = S_m x S_k, P_m =
// S_m x* F; for ancestors i = chain[a], j = chain[b], a <= b: Y = T_a . G_b + T_b . G_a, Q =
// S_j . P_a and c_ijk = c_jik = -(Y + Q)/2, c_ikj = c_kij = (Y + Q)/2 (j != k), c_jki = c_kji =
// (Y - Q)/2 (a < b).
std::vector<NodeMatrix> christoffel_recursive(FunctionBuilder& fb, const Model& model,
                                              const Derivation& d) {
  Graph& g = fb.graph();
  const GA A{g};
  const size_t n = static_cast<size_t>(d.n);
  const Bodies<int> B = graph_bodies(fb, d);
  const std::vector<Inertia> IC = composite_inertias(A, model, B);
  const int zero = g.constant(0);
  const V O{zero, zero, zero};
  const Spatial X{A};
  // S[k]: the axes of k's ancestors, root first, k last, in k's axes
  std::vector<std::vector<Motion3>> S(n);
  std::vector<std::vector<size_t>> chain(n);
  for (size_t i = 0; i < n; ++i) {
    const int parent = model.parent(static_cast<int>(i));
    if (parent >= 0) {
      const size_t p = static_cast<size_t>(parent);
      chain[i] = chain[p];
      for (const Motion3& m : S[p]) S[i].push_back(X.down(m, B.R[i], B.P[i]));
    }
    chain[i].push_back(i);
    S[i].push_back(joint_motion(d, B, i, O));
  }
  // body by body, the symbols c_..k and those of k with its ancestors
  std::vector<NodeMatrix> c(n, NodeMatrix(n, std::vector<int>(n, zero)));
  for (size_t k = 0; k < n; ++k) {
    // F, and G, T, P per ancestor
    const std::vector<Motion3>& Sk = S[k];
    const size_t L = Sk.size();
    const Force3 F = X.apply(IC[k], Sk[L - 1]);
    std::vector<Force3> G(L), P(L);
    std::vector<Motion3> T(L);
    for (size_t a = 0; a < L; ++a) {
      G[a] = X.apply(IC[k], Sk[a]);
      T[a] = X.cross(Sk[a], Sk[L - 1]);
      P[a] = X.cross(Sk[a], F);
    }
    // the symbols of each pair of ancestors
    for (size_t b = 0; b < L; ++b)
      for (size_t a = 0; a <= b; ++a) {
        const size_t i = chain[k][a], j = chain[k][b];
        const int Y = g.sum(X.dot(T[a], G[b]), X.dot(T[b], G[a])), Q = X.dot(Sk[b], P[a]);
        const int R = g.sum(Y, Q);
        c[i][j][k] = c[j][i][k] = g.scale(R, -0.5);
        if (b + 1 < L) c[i][k][j] = c[k][i][j] = g.scale(R, 0.5);
        if (a < b) c[j][k][i] = c[k][j][i] = g.scale(g.difference(Y, Q), 0.5);
      }
  }
  return c;
}

// The base's acceleration a_0 = -g0 carried into each body's axes, a_i = R_i^T a_p, and g_j =
// S_j . IC_j (0, a_j), IC_j (0, a) = (h x a, m a) with h and m of the composite.
std::vector<int> gravity_recursive(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  Graph& g = fb.graph();
  const GA A{g};
  const size_t n = static_cast<size_t>(d.n);
  const Bodies<int> B = graph_bodies(fb, d);
  const std::vector<Inertia> IC = composite_inertias(A, model, B);
  std::vector<V> a(n);
  std::vector<int> out(n);
  // a_i = R_i^T a_p from a_0 = -g0; g_i = a . (h x a) (revolute) or a . (m a) (prismatic)
  for (size_t i = 0; i < n; ++i) {
    const int parent = model.parent(static_cast<int>(i));
    V ap;
    for (int r = 0; r < 3; ++r) ap[static_cast<size_t>(r)] = fb.horner(-d.gravity[r]);
    a[i] = A.mat_t(B.R[i], parent < 0 ? ap : a[static_cast<size_t>(parent)]);
    out[i] = d.types[i] == JointType::revolute ? A.dot(B.axis[i], A.cross(IC[i].h, a[i]))
                                               : A.dot(B.axis[i], A.scaled(a[i], IC[i].m));
  }
  return out;
}

namespace {

// The Newton-Euler algorithm's quantities per body, in its axes: the local transform and
// axis, w, wd, the origin's acceleration vd, the force f and the moment m about the origin.
struct Rnea {
  std::vector<R3> R;
  std::vector<V> P, axis, w, wd, vd, f, m;
};

// Body i from its parent: its transform, w_i = R^T w_p + a qd, wd_i = R^T wd_p + R^T w_p x a qd
// + a qdd (revolute; prismatic: vd_i += 2 w_i x a qd + a qdd), vd_i = R^T (vd_p + wd_p x P + w_p
// x (w_p x P)), then F = m (vd + wd x c + w x (w x c)), N = I_c wd + w x I_c w, m_i = N + c x F.
void rnea_forward(FunctionBuilder& fb, const GA& A, const Model& model, const Derivation& d,
                  size_t i, int zero, Rnea& s) {
  // a parameter: a constant, or with symbolic parameters a polynomial in them
  const auto node = [&](const ex& e) { return fb.horner(d.reduce(e)); };
  // the body's transform and axis as nodes
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s.R[i][r][c] = node(d.R_local[i][r][c]);
    s.P[i][r] = node(d.p_local[i][r]);
    s.axis[i][r] = node(d.axis[i][r]);
  }
  // the parent's w, wd, vd (the base's: 0, 0, -g0), seen in body i's axes
  const int parent = model.parent(static_cast<int>(i));
  V wp{zero, zero, zero}, wdp = wp, vdp;
  for (int r = 0; r < 3; ++r) vdp[r] = node(-d.gravity[r]);
  if (parent >= 0) {
    const size_t u = static_cast<size_t>(parent);
    wp = s.w[u];
    wdp = s.wd[u];
    vdp = s.vd[u];
  }
  const V wpi = A.mat_t(s.R[i], wp), wdpi = A.mat_t(s.R[i], wdp);
  s.vd[i] =
      A.mat_t(s.R[i], A.vadd(A.vadd(vdp, A.cross(wdp, s.P[i])), A.cross(wp, A.cross(wp, s.P[i]))));
  // the joint's rates: about the axis (revolute) or along it (prismatic)
  const V aqd = A.scaled(s.axis[i], fb.horner(d.qd[i])),
          aqdd = A.scaled(s.axis[i], fb.horner(d.qdd[i]));
  if (d.types[i] == JointType::revolute) {
    s.w[i] = A.vadd(wpi, aqd);
    s.wd[i] = A.vadd(A.vadd(wdpi, A.cross(wpi, aqd)), aqdd);
  } else {
    s.w[i] = wpi;
    s.wd[i] = wdpi;
    const V cor = A.cross(s.w[i], aqd);
    s.vd[i] = A.vadd(A.vadd(s.vd[i], A.vadd(cor, cor)), aqdd);
  }
  // the body's force and moment about its origin, from its centre of mass c and inertia I_c
  V c;
  for (int r = 0; r < 3; ++r) c[r] = node(d.com[i][r]);
  R3 Ic;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) Ic[r][k] = node(d.inertia[i][r][k]);
  const int mass = node(d.mass[i]);
  const V acc = A.vadd(A.vadd(s.vd[i], A.cross(s.wd[i], c)), A.cross(s.w[i], A.cross(s.w[i], c)));
  const V F = A.scaled(acc, mass);
  const V N = A.vadd(A.mat(Ic, s.wd[i]), A.cross(s.w[i], A.mat(Ic, s.w[i])));
  s.f[i] = F;
  s.m[i] = A.vadd(N, A.cross(c, F));
}

}  // namespace

// Root to leaves each body's motion and force (rnea_forward), leaves to root tau_i = a_i .
// m_i (revolute) or a_i . f_i (prismatic) + I_r qdd + tau_f, the force and moment summed into
// the parent's: f_p += R f, m_p += R m + P x R f.
std::vector<int> rnea_tau(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  Graph& g = fb.graph();
  const size_t n = static_cast<size_t>(d.n);
  const GA A{g};
  const int zero = g.constant(0);
  Rnea s{std::vector<R3>(n), std::vector<V>(n), std::vector<V>(n), std::vector<V>(n),
         std::vector<V>(n),  std::vector<V>(n), std::vector<V>(n), std::vector<V>(n)};
  for (size_t i = 0; i < n; ++i) rnea_forward(fb, A, model, d, i, zero, s);
  // leaves to root: tau_i, then f_i and m_i into the parent's
  std::vector<int> tau(n);
  for (size_t i = n; i-- > 0;) {
    const int parent = model.parent(static_cast<int>(i));
    const bool revolute = d.types[i] == JointType::revolute;
    int t = A.dot(s.axis[i], revolute ? s.m[i] : s.f[i]);
    t = g.sum(t, g.product(fb.horner(d.reduce(d.rotor_inertia[i])), fb.horner(d.qdd[i])));
    if (!d.tau_f[i].is_zero()) t = g.sum(t, fb.horner(d.tau_f[i]));
    tau[i] = t;
    if (parent >= 0) {
      const size_t u = static_cast<size_t>(parent);
      const V Rf = A.mat(s.R[i], s.f[i]);
      s.f[u] = A.vadd(s.f[u], Rf);
      s.m[u] = A.vadd(s.m[u], A.vadd(A.mat(s.R[i], s.m[i]), A.cross(s.P[i], Rf)));
    }
  }
  return tau;
}

}  // namespace eldyn::symbolic
