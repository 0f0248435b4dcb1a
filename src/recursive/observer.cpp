// The momentum observer's terms p = M(q) qd and beta = g(q) - C(q, qd)^T qd in one pass over
// the tree (include/eldyn/recursive/momentum.hpp); a kernel (kernels.hpp). One joint_transforms
// serves the momentum (momentum.cpp), C^T qd (coriolis.cpp) and gravity (rnea.cpp): gravity as
// RNEA carries it, the base's upward acceleration, here linear only, and the force that holds
// each body against it summed over its subtree. Summing instead each subtree's mass and first
// moment m c and taking g_i = S^T [m c x a_i; m a_i] costs the same (measured: within 1 %, 0.5 %
// more instructions).
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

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
    // a_i = E_i a_p (Xup of a motion without angular part);  f_i = I_i [0; a_i] = [h x a; m a],
    // the force that holds the body against gravity (its own first)
    const Vec a = w.a[i].v = rotate(X, parent < 0 ? a0 : w.a[parent].v);
    w.f[i] = Force{cross(I.h, a), I.m * a};
  }
  const ObserverStep s = step ? *step : ObserverStep{};  // a local copy: no reload per joint
  for (int i = t.n - 1; i >= 0; --i) {
    const Force& h = w.hC[i];
    const Force& fg = w.f[i];
    // p_i = S^T hC_i;  beta_i = g_i - (C^T qd)_i = S^T (f_i + v_i x* hC_i), f_i the force that
    // holds the subtree against gravity
    double p_i = joint::S_transpose(t.type[i], h);
    if (t.has_joint_terms) p_i += t.rotor_inertia[i] * qd[i];  // p_i += rotor inertia qd_i
    const double beta_i = joint::S_transpose(t.type[i], fg + cross(w.v[i], h));
    p[i] = p_i;
    beta[i] = beta_i;
    // the observer's period of joint i (observer_step.hpp), while the pass goes on
    if (step) advance(s, i, p_i, beta_i);
    // hC_p += Xup_i^T hC_i;  f_p += Xup_i^T f_i
    const int parent = t.parent[i];
    if (parent < 0) continue;
    const Transform& X = w.Xup[i];
    w.hC[parent] += apply_transpose(X, h);
    w.f[parent] += apply_transpose(X, fg);
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
