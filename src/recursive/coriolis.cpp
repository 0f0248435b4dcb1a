// The Coriolis matrix C(q, qd) (Echeandia & Wensing 2021, Algorithm 1), Mdot = C + C^T, and
// C^T qd; the equations are in coriolis.hpp.
#include <eldyn/coriolis.hpp>
#include <eldyn/error.hpp>
#include <eldyn/joint.hpp>

#include "transforms.hpp"

namespace eldyn {
namespace {

using spatial::Force;
using spatial::Inertia;
using spatial::Motion;

// dI/dt = (v x*) I - I (v x) of a rigid-body inertia I moving with v = [w; u], both about the
// same fixed origin: an inertia-shaped matrix with m' = 0, h' = w x h + m u and
// Ibar' = [w] Ibar - Ibar [w] - [u][h] - [h][u].
Inertia inertia_rate(const Inertia& I, const Motion& v) {
  Eigen::Matrix3d A;  // [w] Ibar, so that [w] Ibar - Ibar [w] = A + A^T
  for (int c = 0; c < 3; ++c) A.col(c) = v.w.cross(I.Ibar.col(c));
  const Eigen::Matrix3d uh = v.v * I.h.transpose();
  Inertia out{0.0, v.w.cross(I.h) + I.m * v.v, A + A.transpose() - uh - uh.transpose()};
  out.Ibar.diagonal().array() += 2 * v.v.dot(I.h);
  return out;
}

}  // namespace

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  const Tree& t = model.tree();
  const int n = model.n();
  detail::joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const JointType type = t.type[s];
    // iX_0 = Xup_i pX_0
    data.X0[s] = p < 0 ? data.Xup[s] : data.X0[static_cast<size_t>(p)].then(data.Xup[s]);
    // S_i = 0X_i S;  v_i = v_p + S_i qd_i;  Sdot_i = v_i x S_i
    const Motion& S = data.S_world[s] = joint::S_transformed_back(type, data.X0[s]);
    Motion& v = data.v_world[s] = S * qd[i];
    if (p >= 0) v += data.v_world[static_cast<size_t>(p)];
    data.Sdot_world[s] = spatial::cross(v, S);
    // I_i = iX_0^T I_i iX_0;  IC_i = I_i, dIC_i/dt = dI_i/dt, hC_i = I_i v_i (own body first)
    const Inertia I = t.I[s].transformed_back(data.X0[s]);
    data.IC_world[s] = I;
    data.ICdot_world[s] = inertia_rate(I, v);
    data.hC_world[s] = I * v;
  }
  data.C.setZero();  // entries of joints on different branches
  for (int j = n - 1; j >= 0; --j) {
    const size_t s = static_cast<size_t>(j);
    const Motion& Sj = data.S_world[s];
    const Inertia& IC = data.IC_world[s];
    // BC_j S_j = A + B, BC_j^T S_j = A - B:  A = 1/2 dIC_j/dt S_j,  B = 1/2 S_j x* hC_j
    const Force A = data.ICdot_world[s] * Sj * 0.5;
    const Force B = spatial::cross(Sj, data.hC_world[s]) * 0.5;
    // F1 = IC_j Sdot_j + BC_j S_j,  F2 = IC_j S_j,  F3 = BC_j^T S_j
    const Force F1 = IC * data.Sdot_world[s] + A + B;
    const Force F2 = IC * Sj;
    const Force F3 = A - B;
    // C_jj = S_j^T F1
    data.C(j, j) = Sj.dot_force(F1);
    // i = ancestors of j:  C_ij = S_i^T F1,  C_ji = Sdot_i^T F2 + S_i^T F3
    for (int i = t.parent[s]; i >= 0; i = t.parent[static_cast<size_t>(i)]) {
      const size_t si = static_cast<size_t>(i);
      data.C(i, j) = data.S_world[si].dot_force(F1);
      data.C(j, i) = data.Sdot_world[si].dot_force(F2) + data.S_world[si].dot_force(F3);
    }
    // IC_p += IC_j;  dIC_p/dt += dIC_j/dt;  hC_p += hC_j
    const int p = t.parent[s];
    if (p >= 0) {
      const size_t sp = static_cast<size_t>(p);
      data.IC_world[sp] += IC;
      data.ICdot_world[sp] += data.ICdot_world[s];
      data.hC_world[sp] += data.hC_world[s];
    }
  }
}

void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  coriolis_matrix(model, data, q, qd);
  // Mdot = C + C^T
  data.Mdot.noalias() = data.C + data.C.transpose();
}

void coriolis_transpose_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  const Tree& t = model.tree();
  const int n = model.n();
  detail::joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    // v_i = Xup_i v_p + S qd_i;  hC_i = I_i v_i
    data.v[s] = joint::S_times(t.type[s], qd[i]);
    if (p >= 0) data.v[s] += data.Xup[s].apply(data.v[static_cast<size_t>(p)]);
    data.hC[s] = t.I[s] * data.v[s];
  }
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    // (C^T qd)_i = Sdot_i^T hC_i = -S^T (v_i x* hC_i);  hC_p += Xup_i^T hC_i
    data.CTqd[i] = -joint::S_transpose(t.type[s], spatial::cross(data.v[s], data.hC[s]));
    const int p = t.parent[s];
    if (p >= 0) data.hC[static_cast<size_t>(p)] += data.Xup[s].apply_transpose(data.hC[s]);
  }
}

}  // namespace eldyn
