// M^-1 (a kernel, kernels.hpp) by the cheaper of two methods for the model's size:
// - up to kDenseJoints joints, M by the composite-rigid-body algorithm (crba.cpp) and its dense
//   inverse (dense.hpp): about n^3 / 2 multiply-adds on 8- or 4-lane registers;
// - beyond, the articulated-body recursions on unit joint torques (Carpentier 2018): the ABA of
//   RBDA Table 7.1 with v = 0 and g = 0, run for all n right-hand sides tau = e_j at once, some
//   40 vector operations per pair of joints in one subtree, O(n^2).
// On a chain the dense inverse is 1.8x faster at 40 joints and the two meet near 100.
#include "../algebra/joint.hpp"
#include "dense.hpp"
#include "kernels.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;

// Leaves to root: IA_i, d_i, the rows Minv_ij = (delta_ij - S_i^T F_i,j) / d_i on i's subtree.
void articulated_pass(const detail::Tree& t, detail::Workspace& w, double* Minv) {
  const int n = t.n;
  const auto F = [&w, n](int i, int j) -> Force& { return w.F[i * n + j]; };
  const auto Mi = [Minv, n](int i, int j) -> double& { return Minv[i + j * n]; };
  // IA_i = I_i;  F_i = 0 on the columns of i's subtree
  for (int i = 0; i < n; ++i) {
    w.IA[i] = t.I_articulated_start[i];
    for (int j = i; j < t.subtree_end[i]; ++j) F(i, j) = Force{};
  }
  for (int i = n - 1; i >= 0; --i) {
    const JointType type = t.type[i];
    const int end = t.subtree_end[i];
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor
    const Force& U = joint::I_S(type, w.IA[i]);
    w.d[i] = joint::S_transpose(type, U) + t.rotor_inertia[i];
    w.d_inv[i] = 1.0 / w.d[i];
    // Minv_ij = (delta_ij - S_i^T F_i,j) / d_i on the subtree, 0 on the later branches
    for (int j = i; j < end; ++j)
      Mi(i, j) = ((i == j ? 1.0 : 0.0) - joint::S_transpose(type, F(i, j))) * w.d_inv[i];
    for (int j = end; j < n; ++j) Mi(i, j) = 0;
    const int p = t.parent[i];
    if (p < 0) continue;
    // F_p,j += Xup^T (F_i,j + U_i Minv_ij);  IA_p += Xup^T (IA_i - U_i U_i^T / d_i) Xup
    for (int j = i; j < end; ++j) F(p, j) += apply_transpose(w.Xup[i], F(i, j) + U * Mi(i, j));
    ArticulatedInertia Ia = w.IA[i];
    subtract_outer(Ia, U, w.d_inv[i]);
    w.IA[p] += transformed_back(Ia, w.Xup[i]);
  }
}

// Root to leaves: Minv_ij -= U_i^T Xup P_p,j / d_i, P_i,j = S_i Minv_ij + Xup P_p,j.
void acceleration_pass(const detail::Tree& t, detail::Workspace& w, double* Minv) {
  const int n = t.n;
  const auto P = [&w, n](int i, int j) -> Motion& { return w.P[i * n + j]; };
  const auto Mi = [Minv, n](int i, int j) -> double& { return Minv[i + j * n]; };
  for (int i = 0; i < n; ++i) {
    const int p = t.parent[i];
    const Force& U = joint::I_S(t.type[i], w.IA[i]);
    for (int j = i; j < n; ++j) {
      // a = Xup P_p,j;  Minv_ij -= U_i^T a / d_i;  P_i,j = S_i Minv_ij + a
      Motion a;
      if (p >= 0) {
        a = apply(w.Xup[i], P(p, j));
        Mi(i, j) -= dot(a, U) * w.d_inv[i];
      }
      joint::add_S_times(t.type[i], Mi(i, j), a);
      P(i, j) = a;
    }
  }
  // the lower triangle by symmetry
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) Mi(i, j) = Mi(j, i);
}

}  // namespace

bool mass_matrix_inverse(const detail::Tree& t, detail::Workspace& w, const double* q,
                         double* Minv) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  if (n <= kDenseJoints) {
    // M (rotor inertia included) in place, then M^-1 over it
    mass_matrix(t, w, q, Minv);
    return spd_inverse(n, Minv, Minv, w.dense.data());
  }
  joint_transforms(t, w, q);
  articulated_pass(t, w, Minv);
  acceleration_pass(t, w, Minv);
  // the pivots d_i = S_i^T IA_i S_i + rotor are M = L^T D L's, tip first
  for (int i = 0; i < t.n; ++i)
    if (!(w.d[i] > 0)) [[unlikely]]
      return false;
  return true;
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
