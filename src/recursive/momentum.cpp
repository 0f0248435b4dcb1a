// The generalized momentum p = M(q) qd = dK/dqd in O(n), without forming M (Featherstone, RBDA
// 2008, Sec. 5.3: the subtree momenta of CRBA applied to the velocities); a kernel (kernels.hpp).
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

void generalized_momentum(const detail::Tree& t, detail::Workspace& w, const double* q,
                          const double* qd, double* p) {
  joint_transforms(t, w, q);
  // v_i = Xup v_parent + S_i qd_i,  h_i = I_i v_i (the body's own momentum)
  for (int i = 0; i < t.n; ++i) {
    Motion v = t.parent[i] < 0 ? Motion{} : apply(w.Xup[i], w.v[t.parent[i]]);
    joint::add_S_times(t.type[i], qd[i], v);
    w.v[i] = v;
    w.f[i] = t.I[i] * v;
  }
  // p_i = S_i^T h_i with h_i the subtree's momentum, h_parent += Xup_i^T h_i
  for (int i = t.n - 1; i >= 0; --i) {
    p[i] = joint::S_transpose(t.type[i], w.f[i]);
    if (t.parent[i] >= 0) w.f[t.parent[i]] += apply_transpose(w.Xup[i], w.f[i]);
  }
  // p_i += rotor inertia qd_i
  if (!t.has_joint_terms) return;
  for (int i = 0; i < t.n; ++i) p[i] += t.rotor_inertia[i] * qd[i];
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
