// Recursive Newton-Euler algorithm (Featherstone, RBDA 2008, Table 5.1), and gravity, C qd
// and C qd + g as special cases of it; a kernel (kernels.hpp).
#include <eldyn/friction.hpp>

#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;

// Forward pass of RNEA: velocities (if kVelocity), accelerations qdd (if kAcceleration),
// gravity g0 (if kGravity), and the body forces f_i.
template <bool kVelocity, bool kAcceleration, bool kGravity>
void forward_pass(const detail::Tree& t, detail::Workspace& w, const double* g0, const double* q,
                  const double* qd, const double* qdd) {
  joint_transforms(t, w, q);
  // a_0 = -a_g: gravity as a fictitious upward acceleration of the base
  const Motion a0{Vec{}, kGravity ? -load(g0) : Vec{}};
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const JointType type = t.type[i];
    const Transform& X = w.Xup[i];
    const Inertia& I = t.I[i];
    // a_i = Xup a_p + S qdd_i + v_i x S qd_i
    Motion a = apply(X, p < 0 ? a0 : w.a[p]);
    if constexpr (kAcceleration) joint::add_S_times(type, qdd[i], a);
    if constexpr (kVelocity) {
      // v_i = Xup v_p + S qd_i
      Motion v = p < 0 ? Motion{} : apply(X, w.v[p]);
      joint::add_S_times(type, qd[i], v);
      a += joint::cross_S(type, v, qd[i]);
      // f_i = I_i a_i + v_i x* I_i v_i
      w.f[i] = I * a + cross(v, I * v);
      w.v[i] = v;
    } else {
      w.f[i] = I * a;
    }
    w.a[i] = a;
  }
}

// Backward pass of RNEA: out_i = S_i^T f_i, f_p += Xup_i^T f_i.
void backward_pass(const detail::Tree& t, detail::Workspace& w, double* out) {
  for (int i = t.n - 1; i >= 0; --i) {
    out[i] = joint::S_transpose(t.type[i], w.f[i]);
    if (t.parent[i] >= 0) w.f[t.parent[i]] += apply_transpose(w.Xup[i], w.f[i]);
  }
}

}  // namespace

void inverse_dynamics(const detail::Tree& t, detail::Workspace& w, const double* g0,
                      const double* q, const double* qd, const double* qdd, Wrenches wrenches,
                      double* tau) {
  forward_pass<true, true, true>(t, w, g0, q, qd, qdd);
  // f_i -= iX*_0 f_ext,i
  if (!wrenches.empty()) {
    external_body_forces(t, w, wrenches);
    for (int i = 0; i < t.n; ++i) w.f[i] -= w.f_ext[i];
  }
  backward_pass(t, w, tau);
  // tau_i += rotor inertia qdd_i + tau_f(qd_i)
  if (!t.has_joint_terms) return;
  for (int i = 0; i < t.n; ++i)
    tau[i] += t.rotor_inertia[i] * qdd[i] + friction_torque(t.friction[i], qd[i]);
}

void gravity(const detail::Tree& t, detail::Workspace& w, const double* g0, const double* q,
             double* g) {
  forward_pass<false, false, true>(t, w, g0, q, q, q);
  backward_pass(t, w, g);
}

void coriolis_forces(const detail::Tree& t, detail::Workspace& w, const double* q, const double* qd,
                     double* Cqd) {
  forward_pass<true, false, false>(t, w, nullptr, q, qd, qd);
  backward_pass(t, w, Cqd);
}

void bias_forces(const detail::Tree& t, detail::Workspace& w, const double* g0, const double* q,
                 const double* qd, double* b) {
  forward_pass<true, false, true>(t, w, g0, q, qd, qd);
  backward_pass(t, w, b);
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
