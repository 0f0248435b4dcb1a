#include "workspace.hpp"

#include <cstddef>

namespace eldyn::detail {

Workspace::Workspace(int n) {
  const std::size_t s = static_cast<std::size_t>(n);
  sin_q.resize(s);
  cos_q.resize(s, 1.0);
  Xup.resize(s);
  X0.resize(s);
  v.resize(s);
  a.resize(s);
  c.resize(s);
  f.resize(s);
  f_ext.resize(s);
  IC.resize(s);
  IA.resize(s);
  pA.resize(s);
  d.resize(s);
  d_inv.resize(s);
  u.resize(s);
  S0.resize(s);
  Sdot0.resize(s);
  v0.resize(s);
  ICdot.resize(s);
  hC.resize(s);
  chr_T.resize(s);
  chr_G.resize(s);
  chr_P.resize(s);
  chr_chain.resize(s);
  path.resize(s);
  christoffel_k.resize(s);
  v_r.resize(s);
  A.resize(s);
  XB0.resize(s);
  a0.resize(s);
  psi0.resize(s);
  alpha0.resize(s);
  F0.resize(s);
  I0.resize(s);
  wrench_sums.resize(s);
}

}  // namespace eldyn::detail
