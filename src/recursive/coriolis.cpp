// The Coriolis matrix C(q, qd) (Echeandia & Wensing 2021, Algorithm 1) and C^T qd; the
// equations are in include/eldyn/recursive/coriolis.hpp. A kernel (kernels.hpp).
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;

// Root to leaves, in the root frame: S_i = 0X_i S, v_i = v_p + S_i qd_i, Sdot_i = v_i x S_i,
// and each body's own inertia I_i, its rate and momentum, where the composites start.
void body_pass(const detail::Tree& t, detail::Workspace& w, const double* qd) {
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const Motion S = w.S0[i] = joint::S_transformed_back(t.type[i], w.X0[i]);
    const Motion v = w.v0[i] = p < 0 ? S * qd[i] : w.v0[p] + S * qd[i];
    w.Sdot0[i] = cross(v, S);
    // IC_i = I_i, dIC_i/dt = dI_i/dt, hC_i = I_i v_i (own body first)
    const Inertia I = transformed_back(t.I[i], full(w.X0[i]));
    w.IC[i] = I;
    w.ICdot[i] = inertia_rate(I, v);
    w.hC[i] = I * v;
  }
}

}  // namespace

void coriolis_matrix(const detail::Tree& t, detail::Workspace& w, const double* q, const double* qd,
                     double* C) {
  const int n = t.n;
  const auto Cij = [C, n](int i, int j) -> double& { return C[i + j * n]; };
  joint_transforms(t, w, q);
  root_transforms(t, w);
  body_pass(t, w, qd);
  for (int e = 0; e < n * n; ++e) C[e] = 0.0;  // entries of joints on different branches
  for (int j = n - 1; j >= 0; --j) {
    const Motion& Sj = w.S0[j];
    const Inertia& IC = w.IC[j];
    // BC_j S_j = A + B, BC_j^T S_j = A - B:  A = 1/2 dIC_j/dt S_j,  B = 1/2 S_j x* hC_j
    const Force A = (w.ICdot[j] * Sj) * 0.5;
    const Force B = cross(Sj, w.hC[j]) * 0.5;
    // F1 = IC_j Sdot_j + BC_j S_j,  F2 = IC_j S_j,  F3 = BC_j^T S_j
    const Force F1 = IC * w.Sdot0[j] + A + B;
    const Force F2 = IC * Sj;
    const Force F3 = A - B;
    // C_jj = S_j^T F1;  i = ancestors of j:  C_ij = S_i^T F1,  C_ji = Sdot_i^T F2 + S_i^T F3
    Cij(j, j) = dot(Sj, F1);
    for (int i = t.parent[j]; i >= 0; i = t.parent[i]) {
      Cij(i, j) = dot(w.S0[i], F1);
      Cij(j, i) = dot(w.Sdot0[i], F2) + dot(w.S0[i], F3);
    }
    // IC_p += IC_j;  dIC_p/dt += dIC_j/dt;  hC_p += hC_j
    const int p = t.parent[j];
    if (p < 0) continue;
    w.IC[p] += IC;
    w.ICdot[p] += w.ICdot[j];
    w.hC[p] += w.hC[j];
  }
}

void coriolis_transpose_forces(const detail::Tree& t, detail::Workspace& w, const double* q,
                               const double* qd, double* CTqd) {
  joint_transforms(t, w, q);
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    // v_i = Xup_i v_p + S qd_i;  hC_i = I_i v_i
    Motion v = p < 0 ? Motion{} : apply(w.Xup[i], w.v[p]);
    joint::add_S_times(t.type[i], qd[i], v);
    w.v[i] = v;
    w.hC[i] = t.I[i] * v;
  }
  for (int i = t.n - 1; i >= 0; --i) {
    // (C^T qd)_i = Sdot_i^T hC_i = -S^T (v_i x* hC_i);  hC_p += Xup_i^T hC_i
    CTqd[i] = -joint::S_transpose(t.type[i], cross(w.v[i], w.hC[i]));
    const int p = t.parent[i];
    if (p >= 0) w.hC[p] += apply_transpose(w.Xup[i], w.hC[i]);
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
