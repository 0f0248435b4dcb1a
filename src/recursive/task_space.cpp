// The inverse operational-space inertia Lambda^-1 = J M^-1 J^T of a point of one body, without
// forming M: the articulated-body inertias (RBDA Table 7.1), then, root to the body, the
// inverse inertia Omega_i that body i shows to a force on it alone, from rest (a_i = Omega_i f):
//   Omega_i = P_i^T (Xup_i Omega_p Xup_i^T) P_i + S_i S_i^T / d_i,   P_i = 1 - U_i S_i^T / d_i,
// Omega of the root 0 (it does not move); a force f on body i reaches the parent as
// Xup_i^T P_i f, and the parent's acceleration comes back as P_i^T Xup_i a_p (Wensing,
// Featherstone & Orin, ICRA 2012, the single-body case). Written in the root frame, where the
// transform between a parent and its child is the identity: S_i and U_i are moved there, and
// each joint costs a rank-two update. Lambda^-1 is Omega of the body moved to the point. O(n),
// no division but d_i. A kernel (kernels.hpp).
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;

// Leaves to root: IA_i, d_i = S_i^T IA_i S_i + rotor, 1 / d_i.
void articulated_pass(const detail::Tree& t, detail::Workspace& w) {
  for (int i = 0; i < t.n; ++i) w.IA[i] = t.I_articulated_start[i];
  for (int i = t.n - 1; i >= 0; --i) {
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor
    const Force& U = joint::I_S(t.type[i], w.IA[i]);
    w.d[i] = joint::S_transpose(t.type[i], U) + t.rotor_inertia[i];
    w.d_inv[i] = 1.0 / w.d[i];
    const int p = t.parent[i];
    if (p < 0) continue;
    // IA_p += Xup^T (IA_i - U_i U_i^T / d_i) Xup
    ArticulatedInertia Ia = w.IA[i];
    subtract_outer(Ia, U, w.d_inv[i]);
    w.IA[p] += transformed_back(Ia, w.Xup[i]);
  }
}

// component k of a motion [w; v]
double component(const Motion& m, int k) {
  return k < 3 ? m.w[k] : m.v[k - 3];
}

// Omega <- P^T Omega P + S S^T / d = Omega - (w S^T + S w^T) / d + (sigma / d^2 + 1 / d) S S^T,
// w = Omega U, sigma = U^T Omega U, with S and U of the joint in Omega's coordinates
void through_joint(InverseInertia& Om, const Motion& S, const Force& U, double d_inv) {
  const Motion w = Om * U;
  const double c = (dot(w, U) * d_inv + 1) * d_inv;
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) {
    const double Sk = component(S, k), wk = component(w, k);
    Om.col[k] += S * (c * Sk - d_inv * wk) - w * (d_inv * Sk);
  }
}

}  // namespace

void task_space_inertia_inverse(const detail::Tree& t, detail::Workspace& w, const double* q,
                                int body, const double* offset, double* Lambda_inv, double* pose) {
  joint_transforms(t, w, q);
  articulated_pass(t, w);
  // the path root ... body
  int len = 0;
  for (int i = body; i >= 0; i = t.parent[i]) w.path[len++] = i;
  // Omega along it in the root frame, where no transform lies between parent and child:
  // S_i and U_i moved there by iX_0
  InverseInertia Om;
  BackTransform X0;
  for (int k = len - 1; k >= 0; --k) {
    const int i = w.path[k];
    X0 = k == len - 1 ? back(w.Xup[i]) : compose(w.Xup[i], X0);
    const Motion S = joint::S_transformed_back(t.type[i], X0);
    const Force U = apply_transpose(X0, joint::I_S(t.type[i], w.IA[i]));
    through_joint(Om, S, U, w.d_inv[i]);
  }
  // the point p = r + E^T E_align offset (root frame); the body's axes E^T E_align
  const Transform& Xa = t.X_align[body];
  const Vec p = X0.r + rotate_back(X0, rotate(Xa, load(offset)));
  for (int c = 0; c < 3; ++c) {
    const Vec axis = rotate_back(X0, Xa.col[c]);
    for (int r = 0; r < 3; ++r) pose[r + 3 * c] = axis[r];
    pose[9 + c] = p[c];
  }
  // from the root origin to p, root axes: X = plx(1, p)
  Transform Xp;
  for (int k = 0; k < 3; ++k) Xp.col[k] = Xp.row[k] = kUnit[k];
  Xp.r = p;
  const InverseInertia L = transformed(Om, Xp);
  // rows and columns [v; w]: motion and force indices 3, 4, 5, 0, 1, 2
  constexpr int order[6] = {3, 4, 5, 0, 1, 2};
  for (int c = 0; c < 6; ++c)
    for (int r = 0; r < 6; ++r) Lambda_inv[r + 6 * c] = component(L.col[order[c]], order[r]);
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
