// Articulated-body algorithm (Featherstone, RBDA 2008, Table 7.1), with rotor inertia on the
// joint (d_i = S^T IA S + rotor inertia) and friction on the joint force (u_i); a kernel
// (kernels.hpp).
#include <eldyn/friction.hpp>

#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;

// Pass 1: v_i, c_i = v_i x S qd_i, IA_i = I_i, pA_i = v_i x* I_i v_i - iX*_0 f_ext,i.
void velocity_pass(const detail::Tree& t, detail::Workspace& w, const double* qd,
                   Wrenches wrenches) {
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const JointType type = t.type[i];
    // v_i = Xup v_p + S qd_i;  c_i = v_i x S qd_i
    Motion v = p < 0 ? Motion{} : apply(w.Xup[i], w.v[p]);
    joint::add_S_times(type, qd[i], v);
    w.v[i] = v;
    w.c[i] = joint::cross_S(type, v, qd[i]);
    // IA_i = I_i;  pA_i = v_i x* I_i v_i
    w.IA[i] = t.I_articulated_start[i];
    w.pA[i] = cross(v, t.I[i] * v);
  }
  if (wrenches.empty()) return;
  external_body_forces(t, w, wrenches);
  for (int i = 0; i < t.n; ++i) w.pA[i] -= w.f_ext[i];
}

// Pass 2: the articulated inertias and bias forces, leaves to root.
void articulated_pass(const detail::Tree& t, detail::Workspace& w, const double* qd,
                      const double* tau) {
  for (int i = t.n - 1; i >= 0; --i) {
    const JointType type = t.type[i];
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor;  u_i = tau_i - tau_f,i - S_i^T pA_i
    const Force& U = joint::I_S(type, w.IA[i]);
    w.d[i] = joint::S_transpose(type, U) + t.rotor_inertia[i];
    w.d_inv[i] = 1.0 / w.d[i];  // one division per joint, off the later chains
    w.u[i] = tau[i] - joint::S_transpose(type, w.pA[i]);
    if (t.has_joint_terms) w.u[i] -= friction_torque(t.friction[i], qd[i]);
    const int p = t.parent[i];
    if (p < 0) continue;
    // Ia = IA_i - U_i U_i^T / d_i;  pa = pA_i + Ia c_i + U_i u_i / d_i
    ArticulatedInertia Ia = w.IA[i];
    subtract_outer(Ia, U, w.d_inv[i]);
    const Force pa = w.pA[i] + Ia * w.c[i] + U * (w.u[i] * w.d_inv[i]);
    // IA_p += Xup^T Ia Xup;  pA_p += Xup^T pa
    w.IA[p] += transformed_back(Ia, w.Xup[i]);
    w.pA[p] += apply_transpose(w.Xup[i], pa);
  }
}

// Pass 3: the accelerations, root to leaves.
void acceleration_pass(const detail::Tree& t, detail::Workspace& w, const double* g0, double* qdd) {
  // a_0 = -a_g
  const Motion a0{Vec{}, -load(g0)};
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const JointType type = t.type[i];
    // a'_i = Xup a_p + c_i;  qdd_i = (u_i - U_i^T a'_i) / d_i;  a_i = a'_i + S qdd_i
    Motion a = apply(w.Xup[i], p < 0 ? a0 : w.a[p]) + w.c[i];
    qdd[i] = (w.u[i] - dot(a, joint::I_S(type, w.IA[i]))) * w.d_inv[i];
    joint::add_S_times(type, qdd[i], a);
    w.a[i] = a;
  }
}

}  // namespace

void forward_dynamics(const detail::Tree& t, detail::Workspace& w, const double* g0,
                      const double* q, const double* qd, const double* tau, Wrenches wrenches,
                      double* qdd) {
  joint_transforms(t, w, q);
  velocity_pass(t, w, qd, wrenches);
  articulated_pass(t, w, qd, tau);
  acceleration_pass(t, w, g0, qdd);
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
