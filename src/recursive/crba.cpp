// Composite-rigid-body algorithm (Featherstone, RBDA 2008, Table 6.2), on packed vectors.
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
  // Xup_i = XJ(q_i) Xtree_i;  IC_i = I_i
  detail::packed_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) h.IC[static_cast<size_t>(i)] = t.I_packed[static_cast<size_t>(i)];
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    // IC_p += Xup_i^T IC_i Xup_i
    if (p >= 0) h.IC[static_cast<size_t>(p)] += packed::transformed_back(h.IC[s], h.Xup[s]);
    // F = IC_i S_i;  H_ii = S_i^T F + rotor inertia
    packed::Force F = joint::I_S(t.type[s], h.IC[s]);
    data.M(i, i) = joint::S_transpose(t.type[s], F) + t.rotor_inertia[s];
    // walk to the root: F = Xup_j^T F, j = parent(j), H_ij = H_ji = S_j^T F
    for (int j = i; t.parent[static_cast<size_t>(j)] >= 0;) {
      F = h.Xup[static_cast<size_t>(j)].apply_transpose(F);
      j = t.parent[static_cast<size_t>(j)];
      data.M(i, j) = data.M(j, i) = joint::S_transpose(t.type[static_cast<size_t>(j)], F);
    }
  }
  // entries of joints on different branches are zero: H_ij for i after j's subtree
  for (int j = 0; j < n; ++j)
    for (int i = t.subtree_end[static_cast<size_t>(j)]; i < n; ++i) data.M(i, j) = data.M(j, i) = 0;
}

}  // namespace eldyn
