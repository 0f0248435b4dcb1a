// The Christoffel symbols of the first kind (Echeandia & Wensing 2021, Algorithm 2); the
// equations are in include/eldyn/recursive/christoffel.hpp. A kernel (kernels.hpp).
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;

// S_i = 0X_i S and the composite inertias IC_i of every subtree, in the root frame.
void composite_pass(const detail::Tree& t, detail::Workspace& w) {
  for (int i = 0; i < t.n; ++i) {
    w.S0[i] = joint::S_transformed_back(t.type[i], w.X0[i]);
    w.IC[i] = transformed_back(t.I[i], full(w.X0[i]));
  }
  // IC_p += IC_i
  for (int i = t.n - 1; i >= 0; --i)
    if (t.parent[i] >= 0) w.IC[t.parent[i]] += w.IC[i];
}

// Every symbol whose deepest index is d: chain = the ancestors of d, root first, d last.
void symbols_of(const detail::Tree& t, detail::Workspace& w, int d) {
  const int n = t.n;
  int L = 0;
  for (int m = d; m >= 0; m = t.parent[m]) ++L;
  int* chain = w.chr_chain.data();
  for (int m = d, a = L - 1; m >= 0; m = t.parent[m], --a) chain[a] = m;
  const Motion& Sd = w.S0[d];
  const Inertia& IC = w.IC[d];
  // F = IC_d S_d;  per ancestor m: G_m = IC_d S_m,  T_m = S_m x S_d,  P_m = S_m x* F
  const Force F = IC * Sd;
  for (int a = 0; a < L; ++a) {
    const Motion& Sm = w.S0[chain[a]];
    w.chr_G[a] = IC * Sm;
    w.chr_T[a] = cross(Sm, Sd);
    w.chr_P[a] = cross(Sm, F);
  }
  double* cd = w.christoffel_k[d];
  for (int b = 0; b < L; ++b) {
    const int j = chain[b];
    for (int a = 0; a <= b; ++a) {
      const int i = chain[a];
      // Y_ab = T_a^T G_b + G_a^T T_b = Y_ba,  Q_ab = P_a^T S_b = -Q_ba;  R = Y + Q
      const double Y = dot(w.chr_T[a], w.chr_G[b]) + dot(w.chr_T[b], w.chr_G[a]);
      const double Q = dot(w.S0[j], w.chr_P[a]);
      // c_ijd = c_jid = -1/2 R_ij
      cd[i + j * n] = cd[j + i * n] = -0.5 * (Y + Q);
      // c_idj = c_dij = 1/2 R_ij, j a proper ancestor of d
      if (b + 1 < L) {
        double* cj = w.christoffel_k[j];
        cj[i + d * n] = cj[d + i * n] = 0.5 * (Y + Q);
      }
      // c_jdi = c_dji = 1/2 R_ji = 1/2 (Y - Q), i a proper ancestor of d
      if (a < b) {
        double* ci = w.christoffel_k[i];
        ci[j + d * n] = ci[d + j * n] = 0.5 * (Y - Q);
      }
    }
  }
}

}  // namespace

void christoffel(const detail::Tree& t, detail::Workspace& w, const double* q) {
  joint_transforms(t, w, q);
  root_transforms(t, w);
  composite_pass(t, w);
  // symbols of joints on different branches are zero; a chain writes every entry
  if (!t.single_chain)
    for (int k = 0; k < t.n; ++k)
      for (int e = 0; e < t.n * t.n; ++e) w.christoffel_k[k][e] = 0.0;
  for (int d = 0; d < t.n; ++d) symbols_of(t, w, d);
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
