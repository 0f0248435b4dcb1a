// The momentum observer's terms p = M(q) qd and beta = g(q) - C(q, qd)^T qd in one pass over
// the tree (include/eldyn/recursive/momentum.hpp); a kernel (kernels.hpp). One joint_transforms
// serves the momentum (momentum.cpp), C^T qd (coriolis.cpp) and gravity: the base's upward
// acceleration as RNEA carries it, here linear only, and each subtree's mass m and first moment
// m c summed up the tree, g_i = S^T [m c x a_i; m a_i] of its z row alone (two products). Summing
// instead the force I_i [0; a_i] that holds each body, as RNEA does (a force transform per
// joint), measured 7 more instructions per update on the Panda and 2 % more time.
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

namespace {

/// Four joints' values in one register: packed::Vec without its alignment attribute, which a
/// template argument would drop (read and written by memcpy, unaligned)
typedef double Four __attribute__((vector_size(32)));

// The period's inputs and state at joint i as a V (double, or Four: joints i..i+3)
template <class V>
ELDYN_PACKED V at(const double* x, int i) {
  V v;
  __builtin_memcpy(&v, x + i, sizeof v);
  return v;
}
template <class V>
ELDYN_PACKED void put(double* x, int i, const V& v) {
  __builtin_memcpy(x + i, &v, sizeof v);
}

// The end of the period at joint i (V = double) or joints i..i+3 (V = Four), from the state at
// its start: the residual r, the integral and b
template <class V>
struct End {
  V r, integral, b;
};

// p = M qd, beta = g - C^T qd and tau_f (if `friction`) at the period's end: b_end = beta +
// tau_f (sigma = -b); int += tau dt + (sigma_start + sigma_end) dt / 2 + (r_start + r_end) dt / 2,
// r_end solved for: r_end = K (p - p0 - int_partial) / (1 + K dt / 2) = lag (p - p0 -
// int_partial), int_partial the sum without r_end
template <bool friction, class V>
ELDYN_PACKED End<V> period_end(const ObserverStep& s, const double* p, const double* beta, int i) {
  V b_end = at<V>(beta, i);
  if constexpr (friction) b_end += at<V>(s.tau_f, i);
  const V partial = at<V>(s.integral, i) +
                    (at<V>(s.tau, i) - 0.5 * (at<V>(s.b, i) + b_end) + 0.5 * at<V>(s.r, i)) * s.dt;
  const V r = at<V>(s.lag, i) * (at<V>(p, i) - at<V>(s.p0, i) - partial);
  return {r, partial + 0.5 * r * s.dt, b_end};
}
template <class V>
ELDYN_PACKED void store(const ObserverStep& s, int i, const End<V>& e) {
  put(s.r, i, e.r);
  put(s.integral, i, e.integral);
  put(s.b, i, e.b);
}

// The period of joints 0..n-1, four at a time: the last four (ending at joint n - 1, overlapping
// the four before) computed before any store, so that both write the same values where they
// overlap; one at a time below four joints
template <bool friction>
void advance(const ObserverStep& step, int n, const double* p, const double* beta) {
  const ObserverStep s = step;  // a copy: the stores through its pointers cannot change it
  if (n < 4) {
    for (int i = 0; i < n; ++i) store(s, i, period_end<friction, double>(s, p, beta, i));
    return;
  }
  const End<Four> last = period_end<friction, Four>(s, p, beta, n - 4);
  for (int i = 0; i < n - 4; i += 4) store(s, i, period_end<friction, Four>(s, p, beta, i));
  store(s, n - 4, last);
}

}  // namespace

void observer_advance(const ObserverStep& s, int n, const double* p, const double* beta) {
  if (s.tau_f)
    advance<true>(s, n, p, beta);
  else
    advance<false>(s, n, p, beta);
}

void observer_terms(const detail::Tree& t, detail::Workspace& w, const double* g0, const double* q,
                    const double* qd, double* p, double* beta, const ObserverStep* step) {
  joint_transforms(t, w, q);
  // a_0 = -g0: gravity as an upward acceleration of the base, linear only
  const Vec a0 = -load(g0);
  for (int i = 0; i < t.n; ++i) {
    const int parent = t.parent[i];
    const Transform& X = w.Xup[i];
    const Inertia& I = t.I[i];
    // v_i = Xup_i v_p + S qd_i;  hC_i = I_i v_i (the body's own momentum first)
    Motion v = parent < 0 ? Motion{} : apply(X, w.v[parent]);
    joint::add_S_times(t.type[i], qd[i], v);
    w.v[i] = v;
    w.hC[i] = I * v;
    // a_i = E_i a_p (Xup of a motion without angular part);  the subtree's mass m and first
    // moment h = m c (IC_i's, its rotational inertia unused), the body's own first
    w.a[i].v = rotate(X, parent < 0 ? a0 : w.a[parent].v);
    w.IC[i].h = I.h;
    w.IC[i].m = I.m;
  }
  for (int i = t.n - 1; i >= 0; --i) {
    const Force& h = w.hC[i];
    const Inertia& sub = w.IC[i];
    const Vec& a = w.a[i].v;
    // g_i = S^T [h x a_i; m a_i], the force that holds the subtree against gravity, its z row
    // alone: (h x a)_z = h_x a_y - h_y a_x (revolute), m a_z (prismatic)
    const double g =
        t.type[i] == JointType::revolute ? sub.h[0] * a[1] - sub.h[1] * a[0] : sub.m * a[2];
    // p_i = S^T hC_i;  beta_i = g_i - (C^T qd)_i = g_i + S^T (v_i x* hC_i)
    p[i] = joint::S_transpose(t.type[i], h);
    beta[i] = g + joint::S_transpose(t.type[i], cross(w.v[i], h));
    // hC_p += Xup_i^T hC_i;  m_p += m_i, h_p += E_i^T h_i + m_i r_i (the subtree's first moment
    // about the parent's origin)
    const int parent = t.parent[i];
    if (parent < 0) continue;
    const Transform& X = w.Xup[i];
    w.hC[parent] += apply_transpose(X, h);
    w.IC[parent].h += rotate_back(X, sub.h) + sub.m * X.r;
    w.IC[parent].m += sub.m;
  }
  // p_i += rotor inertia qd_i
  if (t.has_joint_terms)
    for (int i = 0; i < t.n; ++i) p[i] += t.rotor_inertia[i] * qd[i];
  // the observer's period (observer_step.hpp)
  if (step) observer_advance(*step, t.n, p, beta);
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
