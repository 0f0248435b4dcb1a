// Composite-rigid-body algorithm (Featherstone, RBDA 2008, Table 6.2), on packed vectors. The
// off-diagonal entries H_ij = S_j^T jX_i^* F_i are formed in the root frame,
// H_ij = (0X_j S_j) . (0X_i^* F_i), so that each is one independent dot product instead of a
// step of a sequential walk to the root.
#include <eldyn/crba.hpp>
#include <eldyn/error.hpp>
#include <eldyn/joint.hpp>

#include "transforms.hpp"

namespace eldyn {

void crba(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  const Tree& t = model.tree();
  Data::Hot& h = data.hot;
  const int n = model.n();
  // Xup_i = XJ(q_i) Xtree_i;  iX_0 = Xup_i pX_0;  S0_i = 0X_i S_i;  IC_i = I_i
  detail::packed_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    h.X0[s] = p < 0 ? packed::back(h.Xup[s]) : h.X0[static_cast<size_t>(p)].then(h.Xup[s]);
    h.S0[s] = joint::S_transformed_back(t.type[s], h.X0[s]);
    h.IC[s] = t.I_packed[s];
  }
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    // IC_p += Xup_i^T IC_i Xup_i
    if (p >= 0) h.IC[static_cast<size_t>(p)] += packed::transformed_back(h.IC[s], h.Xup[s]);
    // F = IC_i S_i;  H_ii = S_i^T F + rotor inertia
    const packed::Force F = joint::I_S(t.type[s], h.IC[s]);
    data.M(i, i) = joint::S_transpose(t.type[s], F) + t.rotor_inertia[s];
    // H_ij = H_ji = S0_j . F0 for the ancestors j, F0 = 0X_i^* F
    const packed::Force F0 = h.X0[s].apply_transpose(F);
    for (int j = p; j >= 0; j = t.parent[static_cast<size_t>(j)])
      data.M(i, j) = data.M(j, i) = packed::dot(h.S0[static_cast<size_t>(j)], F0);
  }
  // entries of joints on different branches are zero: H_ij for i after j's subtree
  for (int j = 0; j < n; ++j)
    for (int i = t.subtree_end[static_cast<size_t>(j)]; i < n; ++i) data.M(i, j) = data.M(j, i) = 0;
}

}  // namespace eldyn
