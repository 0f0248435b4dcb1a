// Composite-rigid-body algorithm (Featherstone, RBDA 2008, Table 6.2); a kernel (kernels.hpp).
// Everything is formed in the root frame, about its origin: the composite inertia of a subtree
// is the sum of its bodies' inertias there, IC0_i = sum_k I0_k, and H_ij = S0_j . IC0_i S0_i.
// Each I0_k depends only on its own 0X_k, so the leaves-to-root pass is a chain of additions, not
// of transforms Xup^T IC Xup each waiting for the one before; and each off-diagonal entry is one
// independent dot product instead of a step of a sequential walk to the root.
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

void mass_matrix(const detail::Tree& t, detail::Workspace& w, const double* q, double* M) {
  const int n = t.n;
  const auto H = [M, n](int i, int j) -> double& { return M[i + j * n]; };
  // Xup_i = XJ(q_i) Xtree_i;  iX_0 = Xup_i pX_0;  S0_i = 0X_i S_i;  IC0_i = I0_i = 0X_i^* I_i iX_0
  joint_transforms(t, w, q);
  for (int i = 0; i < n; ++i) {
    const int p = t.parent[i];
    w.X0[i] = p < 0 ? back(w.Xup[i]) : compose(w.Xup[i], w.X0[p]);
    w.S0[i] = joint::S_transformed_back(t.type[i], w.X0[i]);
    w.IC[i] = transformed_back(t.I[i], full(w.X0[i]));
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = t.parent[i];
    // F0 = IC0_i S0_i;  H_ii = S0_i . F0 + rotor inertia;  IC0_p += IC0_i
    const Force F0 = w.IC[i] * w.S0[i];
    H(i, i) = dot(w.S0[i], F0) + t.rotor_inertia[i];
    if (p >= 0) w.IC[p] += w.IC[i];
    // H_ij = H_ji = S0_j . F0 for the ancestors j
    for_each_ancestor(t, p, [&](int j) { H(i, j) = H(j, i) = dot(w.S0[j], F0); });
  }
  // entries of joints on different branches are zero: H_ij for i after j's subtree
  for (int j = 0; j < n; ++j)
    for (int i = t.subtree_end[j]; i < n; ++i) H(i, j) = H(j, i) = 0;
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
