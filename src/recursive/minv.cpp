// M^-1 by the articulated-body recursions on unit joint torques (Carpentier 2018): the ABA of
// RBDA Table 7.1 with v = 0 and g = 0, run for all n right-hand sides tau = e_j at once.
#include <eldyn/error.hpp>
#include <eldyn/joint.hpp>
#include <eldyn/minv.hpp>

#include "transforms.hpp"

namespace eldyn {

using packed::Force;
using packed::Motion;

void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  const Tree& t = model.tree();
  Data::Hot& h = data.hot;
  const int n = model.n();
  const auto at = [n](int i, int j) { return static_cast<size_t>(i * n + j); };
  // Xup_i;  IA_i = I_i;  F_i = 0 on the columns of i's subtree
  detail::packed_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    h.IA[s] = t.I_articulated[s];
    for (int j = i; j < t.subtree_end[s]; ++j) h.F[at(i, j)] = Force{};
  }
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    const JointType type = t.type[s];
    const int end = t.subtree_end[s];
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor
    const Force& U = joint::I_S(type, h.IA[s]);
    data.d[i] = joint::S_transpose(type, U) + t.rotor_inertia[s];
    const double inv_d = 1.0 / data.d[i];
    // Minv_ij = (delta_ij - S_i^T F_i,j) / d_i on the subtree, 0 on the later branches
    for (int j = i; j < end; ++j)
      data.Minv(i, j) = ((i == j ? 1.0 : 0.0) - joint::S_transpose(type, h.F[at(i, j)])) * inv_d;
    for (int j = end; j < n; ++j) data.Minv(i, j) = 0;
    const int p = t.parent[s];
    if (p < 0) continue;
    // F_p,j += Xup^T (F_i,j + U_i Minv_ij);  IA_p += Xup^T (IA_i - U_i U_i^T / d_i) Xup
    for (int j = i; j < end; ++j)
      h.F[at(p, j)] += h.Xup[s].apply_transpose(h.F[at(i, j)] + U * data.Minv(i, j));
    packed::ArticulatedInertia Ia = h.IA[s];
    Ia.subtract_outer(U, inv_d);
    h.IA[static_cast<size_t>(p)] += packed::transformed_back(Ia, h.Xup[s]);
  }
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const Force& U = joint::I_S(t.type[s], h.IA[s]);
    const double inv_d = 1.0 / data.d[i];
    for (int j = i; j < n; ++j) {
      // a = Xup P_p,j;  Minv_ij -= U_i^T a / d_i;  P_i,j = S_i Minv_ij + a
      Motion a;
      if (p >= 0) {
        a = h.Xup[s].apply(h.P[at(p, j)]);
        data.Minv(i, j) -= packed::dot(a, U) * inv_d;
      }
      joint::add_S_times(t.type[s], data.Minv(i, j), a);
      h.P[at(i, j)] = a;
    }
  }
  // the lower triangle by symmetry
  data.Minv.triangularView<Eigen::StrictlyLower>() = data.Minv.transpose();
}

}  // namespace eldyn
