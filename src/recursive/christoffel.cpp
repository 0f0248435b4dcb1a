// The Christoffel symbols of the first kind (Echeandia & Wensing 2021, Algorithm 2); the
// equations are in christoffel.hpp.
#include <algorithm>
#include <eldyn/christoffel.hpp>
#include <eldyn/error.hpp>
#include <eldyn/joint.hpp>

#include "transforms.hpp"

namespace eldyn {

using spatial::Force;
using spatial::Inertia;
using spatial::Motion;

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  const Tree& t = model.tree();
  const int n = model.n();
  bool single_chain = true;
  detail::joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    single_chain = single_chain && p == i - 1;
    // iX_0 = Xup_i pX_0;  S_i = 0X_i S;  IC_i = iX_0^T I_i iX_0
    data.X0[s] = p < 0 ? data.Xup[s] : data.X0[static_cast<size_t>(p)].then(data.Xup[s]);
    data.S_world[s] = joint::S_transformed_back(t.type[s], data.X0[s]);
    data.IC_world[s] = t.I[s].transformed_back(data.X0[s]);
  }
  // IC_p += IC_i
  for (int i = n - 1; i >= 0; --i) {
    const int p = t.parent[static_cast<size_t>(i)];
    if (p >= 0) data.IC_world[static_cast<size_t>(p)] += data.IC_world[static_cast<size_t>(i)];
  }
  // symbols of joints on different branches are zero; a chain writes every entry below
  if (!single_chain)
    for (Eigen::MatrixXd& c : data.christoffel) c.setZero();

  auto& U = data.chr_U;
  auto& V = data.chr_V;
  std::vector<int>& chain = data.chr_chain;
  for (int d = 0; d < n; ++d) {
    // chain[0..L) = the ancestors of d, root first, and d last
    int L = 0;
    for (int m = d; m >= 0; m = t.parent[static_cast<size_t>(m)])
      chain[static_cast<size_t>(L++)] = m;
    std::reverse(chain.begin(), chain.begin() + L);
    const Motion& Sd = data.S_world[static_cast<size_t>(d)];
    const Inertia& IC = data.IC_world[static_cast<size_t>(d)];
    // F = IC_d S_d
    const Force F = IC * Sd;
    for (int a = 0; a < L; ++a) {
      const Motion& Sm = data.S_world[static_cast<size_t>(chain[static_cast<size_t>(a)])];
      // G_m = IC_d S_m,  T_m = S_m x S_d,  P_m = S_m x* F;  U_m = [T; G; P],  V_m = [G; T; S]
      const Force G = IC * Sm;
      const Motion T = spatial::cross(Sm, Sd);
      const Force P = spatial::cross(Sm, F);
      auto u = U.col(a);
      auto w = V.col(a);
      u.segment<3>(0) = T.w;
      u.segment<3>(3) = T.v;
      u.segment<3>(6) = G.n;
      u.segment<3>(9) = G.f;
      u.segment<3>(12) = P.n;
      u.segment<3>(15) = P.f;
      w.segment<3>(0) = G.n;
      w.segment<3>(3) = G.f;
      w.segment<3>(6) = T.w;
      w.segment<3>(9) = T.v;
      w.segment<3>(12) = Sm.w;
      w.segment<3>(15) = Sm.v;
    }
    Eigen::MatrixXd& cd = data.christoffel[static_cast<size_t>(d)];
    for (int b = 0; b < L; ++b) {
      const int j = chain[static_cast<size_t>(b)];
      const auto vb = V.col(b);
      for (int a = 0; a <= b; ++a) {
        const int i = chain[static_cast<size_t>(a)];
        const auto ua = U.col(a);
        // Y_ab = T_a^T G_b + G_a^T T_b = Y_ba,  Q_ab = P_a^T S_b = -Q_ba;  R = Y + Q
        const double Y = ua.head<12>().dot(vb.head<12>());
        const double Q = ua.tail<6>().dot(vb.tail<6>());
        // c_ijd = c_jid = -1/2 R_ij
        cd(i, j) = cd(j, i) = -0.5 * (Y + Q);
        // c_idj = c_dij = 1/2 R_ij, j a proper ancestor of d
        if (b + 1 < L) {
          Eigen::MatrixXd& cj = data.christoffel[static_cast<size_t>(j)];
          cj(i, d) = cj(d, i) = 0.5 * (Y + Q);
        }
        // c_jdi = c_dji = 1/2 R_ji = 1/2 (Y - Q), i a proper ancestor of d
        if (a < b) {
          Eigen::MatrixXd& ci = data.christoffel[static_cast<size_t>(i)];
          ci(j, d) = ci(d, j) = 0.5 * (Y - Q);
        }
      }
    }
  }
}

}  // namespace eldyn
