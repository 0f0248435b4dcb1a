// M^-1 by the articulated-body recursions on unit joint torques (Carpentier 2018): the ABA of
// RBDA Table 7.1 with v = 0 and g = 0, run for all n right-hand sides tau = e_j at once.
#include <eldyn/error.hpp>
#include <eldyn/joint.hpp>
#include <eldyn/minv.hpp>

#include "transforms.hpp"

namespace eldyn {

using spatial::Force;
using spatial::Motion;

namespace {
Force force_col(const Matrix6X& F, int j) { return {F.col(j).head<3>(), F.col(j).tail<3>()}; }
Motion motion_col(const Matrix6X& P, int j) { return {P.col(j).head<3>(), P.col(j).tail<3>()}; }
}  // namespace

void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  const Tree& t = model.tree();
  const int n = model.n();
  // Xup_i;  IA_i = I_i;  F_i = 0 on the columns of i's subtree
  detail::joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    data.IA[s] = spatial::ArticulatedInertia::from(t.I[s]);
    data.F[s].middleCols(i, t.subtree_end[s] - i).setZero();
  }
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    const JointType type = t.type[s];
    const int end = t.subtree_end[s];
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor
    data.U[s] = joint::I_S(type, data.IA[s]);
    data.d[i] = joint::S_transpose(type, data.U[s]) + t.rotor_inertia[s];
    const double inv_d = 1.0 / data.d[i];
    // Minv_ij = (delta_ij - S_i^T F_i,j) / d_i on the subtree, 0 on the later branches
    for (int j = i; j < end; ++j)
      data.Minv(i, j) = ((i == j ? 1.0 : 0.0) - joint::S_transpose(type, force_col(data.F[s], j))) * inv_d;
    for (int j = end; j < n; ++j) data.Minv(i, j) = 0;
    const int p = t.parent[s];
    if (p < 0) continue;
    // F_p,j += Xup^T (F_i,j + U_i Minv_ij);  IA_p += Xup^T (IA_i - U_i U_i^T / d_i) Xup
    Matrix6X& Fp = data.F[static_cast<size_t>(p)];
    for (int j = i; j < end; ++j) {
      const Force fj = data.Xup[s].apply_transpose(force_col(data.F[s], j) + data.U[s] * data.Minv(i, j));
      Fp.col(j).head<3>() += fj.n;
      Fp.col(j).tail<3>() += fj.f;
    }
    spatial::ArticulatedInertia Ia = data.IA[s];
    Ia.subtract_outer(data.U[s], inv_d);
    data.IA[static_cast<size_t>(p)] += Ia.transformed_back(data.Xup[s]);
  }
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const double inv_d = 1.0 / data.d[i];
    for (int j = i; j < n; ++j) {
      // a = Xup P_p,j;  Minv_ij -= U_i^T a / d_i;  P_i,j = S_i Minv_ij + a
      Motion a;
      if (p >= 0) {
        a = data.Xup[s].apply(motion_col(data.P[static_cast<size_t>(p)], j));
        data.Minv(i, j) -= a.dot_force(data.U[s]) * inv_d;
      }
      a += joint::S_times(t.type[s], data.Minv(i, j));
      data.P[s].col(j) << a.w, a.v;
    }
  }
  // the lower triangle by symmetry
  data.Minv.triangularView<Eigen::StrictlyLower>() = data.Minv.transpose();
}

}  // namespace eldyn
