// Articulated-body algorithm (Featherstone, RBDA 2008, Table 7.1), with rotor inertia on the
// joint (d_i = S^T IA S + rotor inertia) and friction on the joint force (u_i); on packed
// vectors (data.hot).
#include <eldyn/aba.hpp>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/joint.hpp>

#include "external.hpp"
#include "transforms.hpp"

namespace eldyn {

using packed::Force;
using packed::Motion;

void aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
         const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  check_vector("tau", tau, model.n());
  const Tree& t = model.tree();
  Data::Hot& h = data.hot;
  const int n = model.n();
  detail::packed_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const JointType type = t.type[s];
    // v_i = Xup v_p + S qd_i;  c_i = v_i x S qd_i
    Motion v = p < 0 ? Motion{} : h.Xup[s].apply(h.v[static_cast<size_t>(p)]);
    joint::add_S_times(type, qd[i], v);
    h.v[s] = v;
    h.c[s] = joint::cross_S(type, v, qd[i]);
    // IA_i = I_i;  pA_i = v_i x* I_i v_i
    h.IA[s] = t.I_articulated[s];
    h.pA[s] = packed::cross(v, t.I_packed[s] * v);
  }
  // pA_i -= iX*_0 f_ext,i
  if (!wrenches.empty()) {
    detail::spatial_from_packed_transforms(model, data);
    detail::external_body_forces(model, data, wrenches);
    for (size_t s = 0; s < static_cast<size_t>(n); ++s) h.pA[s] -= packed::load(data.f_ext[s]);
  }
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    const JointType type = t.type[s];
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor;  u_i = tau_i - tau_f,i - S_i^T pA_i
    const Force& U = joint::I_S(type, h.IA[s]);
    data.d[i] = joint::S_transpose(type, U) + t.rotor_inertia[s];
    data.d_inv[i] = 1.0 / data.d[i];  // one division per joint, off the later chains
    data.u[i] = tau[i] - joint::S_transpose(type, h.pA[s]);
    if (t.has_joint_terms) data.u[i] -= friction_torque(t.friction[s], qd[i]);
    const int p = t.parent[s];
    if (p < 0) continue;
    // Ia = IA_i - U_i U_i^T / d_i;  pa = pA_i + Ia c_i + U_i u_i / d_i
    packed::ArticulatedInertia Ia = h.IA[s];
    Ia.subtract_outer(U, data.d_inv[i]);
    const Force pa = h.pA[s] + Ia * h.c[s] + U * (data.u[i] * data.d_inv[i]);
    // IA_p += Xup^T Ia Xup;  pA_p += Xup^T pa
    h.IA[static_cast<size_t>(p)] += packed::transformed_back(Ia, h.Xup[s]);
    h.pA[static_cast<size_t>(p)] += h.Xup[s].apply_transpose(pa);
  }
  // a_0 = -a_g
  const Motion a0{packed::Vec{}, -packed::load(model.gravity())};
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const JointType type = t.type[s];
    // a'_i = Xup a_p + c_i;  qdd_i = (u_i - U_i^T a'_i) / d_i;  a_i = a'_i + S qdd_i
    Motion a = h.Xup[s].apply(p < 0 ? a0 : h.a[static_cast<size_t>(p)]) + h.c[s];
    data.qdd[i] = (data.u[i] - packed::dot(a, joint::I_S(type, h.IA[s]))) * data.d_inv[i];
    joint::add_S_times(type, data.qdd[i], a);
    h.a[s] = a;
  }
}

}  // namespace eldyn
