// The derivatives of inverse dynamics, dtau/dq and dtau/dqd, with M and tau, in O(n^2)
// (include/eldyn/recursive/derivatives.hpp gives the equations); a kernel (kernels.hpp).
//
// In the root frame, about its origin: S_k the joint axes, v_i, a_i the body velocities and
// accelerations (gravity as the base's upward acceleration), f_i = I_i a_i + v_i x* I_i v_i.
// Turning joint k moves its whole subtree rigidly, except for the motion of k's parent:
//   dv_i/dq_k = S_k x v_i - psi_k,   da_i/dq_k = S_k x a_i - alpha_k - psi_k x v_i,
//   psi_k = S_k x v_p(k),            alpha_k = S_k x a_p(k) - psi_k x v_p(k),
// so that df_i/dq_k = S_k x* f_i - I_i alpha_k - D_i psi_k and df_i/dqd_k = D_i S_k - 2 I_i psi_k
// with D_i x = Idot_i x + x x* h_i (Idot_i = dI_i/dt, h_i = I_i v_i). Summed over a subtree,
// IC, ICdot, hC and the subtree force F (Carpentier & Mansard 2018 find the same terms).
#include <cstring>
#include <eldyn/friction.hpp>

#include "../algebra/joint.hpp"
#include "dense.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;
using detail::WrenchSums;

// Root to leaves: S_k, v_i, a_i, psi_k, alpha_k, and each body's own I_i, dI_i/dt, h_i, f_i,
// where the subtree sums start.
void body_pass(const detail::Tree& t, detail::Workspace& w, const double* g0, const double* qd,
               const double* qdd) {
  const Motion a_base{Vec{}, -load(g0)};
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const Motion S = w.S0[i] = joint::S_transformed_back(t.type[i], w.X0[i]);
    const Motion vp = p < 0 ? Motion{} : w.v0[p];
    const Motion ap = p < 0 ? a_base : w.a0[p];
    // psi = S x v_p,  alpha = S x a_p - psi x v_p
    const Motion psi = w.psi0[i] = cross(S, vp);
    w.alpha0[i] = cross(S, ap) - cross(psi, vp);
    // v = v_p + S qd,  a = a_p + S qdd + v x S qd (qdd null: zero)
    const Motion v = w.v0[i] = vp + S * qd[i];
    Motion a = ap + cross(v, S) * qd[i];
    if (qdd) a += S * qdd[i];
    w.a0[i] = a;
    // IC = I, ICdot = dI/dt, hC = I v, F = I a + v x* I v
    const Inertia I = transformed_back(t.I[i], full(w.X0[i]));
    const Force h = I * v;
    w.I0[i] = w.IC[i] = I;
    w.ICdot[i] = inertia_rate(I, v);
    w.hC[i] = h;
    w.F0[i] = I * a + cross(v, h);
  }
}

// F_i -= the external wrenches about the root origin, [n + p x f; f], and their sums
// (WrenchSums) for the derivative of the points of application.
void subtract_wrenches(const detail::Tree& t, detail::Workspace& w, Wrenches wrenches) {
  for (int i = 0; i < t.n; ++i) w.wrench_sums[i] = WrenchSums{};
  for (const ExternalWrench& e : wrenches) {
    const int i = e.body;
    const BackTransform& X = w.X0[i];
    const Vec p = X.r + rotate_back(X, rotate(t.X_align[i], load(e.point.data())));
    const Vec f = load(e.force.data()), n = load(e.moment.data());
    w.F0[i] -= Force{n + cross(p, f), f};
    WrenchSums& s = w.wrench_sums[i];
    for (int k = 0; k < 3; ++k) s.Phi[k] += f * p[k];
    s.N += n;
    s.f += f;
    s.s += dot(p, f);
  }
}

// The subtree's wrenches turned by the rotation a about the root origin, held at their points:
// E(a) = [a x N + s a - Phi a; a x f]; returns the linear form e with S^T E(a) = e . a.
Vec wrench_form(const WrenchSums& s, const Motion& S) {
  const Vec PhiT_Sw = Vec{dot(s.Phi[0], S.w), dot(s.Phi[1], S.w), dot(s.Phi[2], S.w), 0.0};
  return cross(s.N, S.w) + s.s * S.w - PhiT_Sw + cross(s.f, S.v);
}

// E(a) itself
Force turned_wrenches(const WrenchSums& s, const Vec& a) {
  return {cross(a, s.N) + s.s * a - mul(s.Phi, a), cross(a, s.f)};
}

// The entries of joint j's subtree, once its sums are complete: row j against every ancestor k
// of j (and j), column j against every strict ancestor.
template <bool kWrenches>
void subtree_entries(const detail::Tree& t, detail::Workspace& w, int j, double* dq, double* dqd,
                     double* M) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  const auto at = [n](double* X, int r, int c) -> double& {
    return X[static_cast<std::size_t>(r) + static_cast<std::size_t>(c) * n];
  };
  const Motion& Sj = w.S0[j];
  const Inertia& IC = w.IC[j];
  const Inertia& ICdot = w.ICdot[j];
  const Force& hC = w.hC[j];
  // u = IC S_j, wj = D^T S_j = ICdot S_j - S_j x* hC (IC and ICdot symmetric)
  const Force u = IC * Sj;
  const Force wj = ICdot * Sj - cross(Sj, hC);
  Vec e{};
  if constexpr (kWrenches) e = wrench_form(w.wrench_sums[j], Sj);
  for (int k = j; k >= 0; k = t.parent[k]) {
    // k an ancestor of j or j: dtau_j/dq_k = -(u . alpha_k + wj . psi_k) [+ e . S_k,w],
    // dtau_j/dqd_k = wj . S_k - 2 u . psi_k, M_jk = u . S_k
    const Motion& Sk = w.S0[k];
    double dtau = -(dot(w.alpha0[k], u) + dot(w.psi0[k], wj));
    if constexpr (kWrenches) dtau += dot(e, Sk.w);
    at(dq, j, k) = dtau;
    at(dqd, j, k) = dot(Sk, wj) - 2 * dot(w.psi0[k], u);
    at(M, j, k) = at(M, k, j) = dot(Sk, u);
  }

  // G = S_j x* F - IC alpha_j - D psi_j [+ E(S_j,w)],  H = D S_j - 2 IC psi_j,  D x = ICdot x + x
  // x* hC
  const Motion& psi = w.psi0[j];
  Force G = cross(Sj, w.F0[j]) - IC * w.alpha0[j] - ICdot * psi - cross(psi, hC);
  if constexpr (kWrenches) G += turned_wrenches(w.wrench_sums[j], Sj.w);
  const Force H = ICdot * Sj + cross(Sj, hC) - (IC * psi) * 2.0;
  for (int k = t.parent[j]; k >= 0; k = t.parent[k]) {
    // k a strict ancestor of j: dtau_k/dq_j = S_k . G, dtau_k/dqd_j = S_k . H
    at(dq, k, j) = dot(w.S0[k], G);
    at(dqd, k, j) = dot(w.S0[k], H);
  }
}

// Leaves to root: the subtree sums and the entries of each joint, tau_j = S_j . F_j
template <bool kWrenches>
void backward_pass(const detail::Tree& t, detail::Workspace& w, double* tau, double* dq,
                   double* dqd, double* M) {
  for (int j = t.n - 1; j >= 0; --j) {
    subtree_entries<kWrenches>(t, w, j, dq, dqd, M);
    tau[j] = dot(w.S0[j], w.F0[j]);
    const int p = t.parent[j];
    if (p < 0) continue;
    w.IC[p] += w.IC[j];
    w.ICdot[p] += w.ICdot[j];
    w.hC[p] += w.hC[j];
    w.F0[p] += w.F0[j];
    if constexpr (kWrenches) {
      WrenchSums& s = w.wrench_sums[p];
      const WrenchSums& c = w.wrench_sums[j];
      for (int k = 0; k < 3; ++k) s.Phi[k] += c.Phi[k];
      s.N += c.N;
      s.f += c.f;
      s.s += c.s;
    }
  }
}

// The part of dtau/dq that qdd adds, d(M qdd)/dq: the terms above with v = 0 and no gravity,
// a_i = a_p + S_i qdd_i, alpha_k = S_k x a_p(k), f_i = I_i a_i; IC holds the composites.
void add_acceleration_terms(const detail::Tree& t, detail::Workspace& w, const double* qdd,
                            double* dq) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const Motion ap = p < 0 ? Motion{} : w.a0[p];
    w.alpha0[i] = cross(w.S0[i], ap);
    w.a0[i] = ap + w.S0[i] * qdd[i];
    w.F0[i] = w.I0[i] * w.a0[i];
  }
  for (int j = t.n - 1; j >= 0; --j) {
    const Motion& Sj = w.S0[j];
    const Force u = w.IC[j] * Sj;
    const Force G = cross(Sj, w.F0[j]) - w.IC[j] * w.alpha0[j];
    const std::size_t J = static_cast<std::size_t>(j);
    // k an ancestor of j (or j): -u . alpha_k;  k a strict ancestor: S_k . G (one walk)
    for_each_ancestor(t, j, [&](int k) {
      dq[J + static_cast<std::size_t>(k) * n] -= dot(w.alpha0[k], u);
      if (k != j) dq[static_cast<std::size_t>(k) + J * n] += dot(w.S0[k], G);
    });
    if (t.parent[j] >= 0) w.F0[t.parent[j]] += w.F0[j];
  }
}

}  // namespace

void inverse_dynamics_derivatives(const detail::Tree& t, detail::Workspace& w, const double* g0,
                                  const double* q, const double* qd, const double* qdd,
                                  Wrenches wrenches, double* tau, double* dtau_dq, double* dtau_dqd,
                                  double* M) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  // entries of joints on different branches are zero
  for (double* X : {dtau_dq, dtau_dqd, M}) std::memset(X, 0, sizeof(double) * n * n);
  joint_transforms(t, w, q);
  root_transforms(t, w);
  body_pass(t, w, g0, qd, qdd);
  if (wrenches.empty()) {
    backward_pass<false>(t, w, tau, dtau_dq, dtau_dqd, M);
  } else {
    subtract_wrenches(t, w, wrenches);
    backward_pass<true>(t, w, tau, dtau_dq, dtau_dqd, M);
  }
  // the joint terms: rotor inertia qdd_i (M_ii), friction tau_f(qd_i) (dtau_f/dqd: viscous)
  if (!t.has_joint_terms) return;
  for (std::size_t i = 0; i < n; ++i) {
    tau[i] += (qdd ? t.rotor_inertia[i] * qdd[i] : 0.0) + friction_torque(t.friction[i], qd[i]);
    M[i * n + i] += t.rotor_inertia[i];
    dtau_dqd[i * n + i] += t.friction[i].viscous;
  }
}

bool forward_dynamics_derivatives(const detail::Tree& t, detail::Workspace& w, const double* g0,
                                  const double* q, const double* qd, const double* tau,
                                  Wrenches wrenches, double* Minv, double* qdd, double* tau_out,
                                  double* dtau_dq, double* dtau_dqd, double* M, double* dqdd_dq,
                                  double* dqdd_dqd) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  // the bias b = tau(q, qd, 0) and the derivatives at qdd = 0 (dtau/dqd does not depend on qdd)
  inverse_dynamics_derivatives(t, w, g0, q, qd, nullptr, wrenches, tau_out, dtau_dq, dtau_dqd, M);
  if (!spd_inverse(n, M, Minv, w.dense.data())) return false;
  // qdd = M^-1 (tau - b)
  for (std::size_t i = 0; i < n; ++i) qdd[i] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = tau[k] - tau_out[k];
    for (std::size_t i = 0; i < n; ++i) qdd[i] += Minv[i + k * n] * r;
  }
  // dtau/dq at qdd, tau itself; dqdd/dq = -M^-1 dtau/dq, dqdd/dqd = -M^-1 dtau/dqd
  add_acceleration_terms(t, w, qdd, dtau_dq);
  for (std::size_t i = 0; i < n; ++i) tau_out[i] = tau[i];
  minus_product(n, Minv, dtau_dq, dqdd_dq);
  minus_product(n, Minv, dtau_dqd, dqdd_dqd);
  return true;
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
