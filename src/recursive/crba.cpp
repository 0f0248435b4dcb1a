// Composite-rigid-body algorithm (Featherstone, RBDA 2008, Table 6.2); a kernel (kernels.hpp).
// The off-diagonal entries H_ij = S_j^T jX_i^* F_i are formed in the root frame,
// H_ij = (0X_j S_j) . (0X_i^* F_i), so that each is one independent dot product instead of a
// step of a sequential walk to the root.
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

void mass_matrix(const detail::Tree& t, detail::Workspace& w, const double* q, double* M) {
  const int n = t.n;
  const auto H = [M, n](int i, int j) -> double& { return M[i + j * n]; };
  // Xup_i = XJ(q_i) Xtree_i;  iX_0 = Xup_i pX_0;  S0_i = 0X_i S_i;  IC_i = I_i
  joint_transforms(t, w, q);
  for (int i = 0; i < n; ++i) {
    const int p = t.parent[i];
    w.X0[i] = p < 0 ? back(w.Xup[i]) : compose(w.Xup[i], w.X0[p]);
    w.S0[i] = joint::S_transformed_back(t.type[i], w.X0[i]);
    w.IC[i] = t.I[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = t.parent[i];
    // IC_p += Xup_i^T IC_i Xup_i
    if (p >= 0) w.IC[p] += transformed_back(w.IC[i], w.Xup[i]);
    // F = IC_i S_i;  H_ii = S_i^T F + rotor inertia
    const Force F = joint::I_S(t.type[i], w.IC[i]);
    H(i, i) = joint::S_transpose(t.type[i], F) + t.rotor_inertia[i];
    // H_ij = H_ji = S0_j . F0 for the ancestors j, F0 = 0X_i^* F
    const Force F0 = apply_transpose(w.X0[i], F);
    for_each_ancestor(t, p, [&](int j) { H(i, j) = H(j, i) = dot(w.S0[j], F0); });
  }
  // entries of joints on different branches are zero: H_ij for i after j's subtree
  for (int j = 0; j < n; ++j)
    for (int i = t.subtree_end[j]; i < n; ++i) H(i, j) = H(j, i) = 0;
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
