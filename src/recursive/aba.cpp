// Articulated-body algorithm (Featherstone, RBDA 2008, Table 7.1), with rotor inertia on the
// joint (d_i = S^T IA S + rotor inertia) and friction on the joint force (u_i).
#include <eldyn/aba.hpp>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/joint.hpp>

#include "external.hpp"
#include "transforms.hpp"

namespace eldyn {

using spatial::Force;
using spatial::Motion;

void aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
         const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  check_vector("tau", tau, model.n());
  const Tree& t = model.tree();
  const int n = model.n();
  detail::joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const JointType type = t.type[s];
    // v_i = Xup v_p + S qd_i;  c_i = v_i x S qd_i
    data.v[s] = joint::S_times(type, qd[i]);
    if (p >= 0) data.v[s] += data.Xup[s].apply(data.v[static_cast<size_t>(p)]);
    data.c[s] = joint::cross_S(type, data.v[s], qd[i]);
    // IA_i = I_i;  pA_i = v_i x* I_i v_i
    data.IA[s] = spatial::ArticulatedInertia::from(t.I[s]);
    data.pA[s] = spatial::cross(data.v[s], t.I[s] * data.v[s]);
  }
  // pA_i -= iX*_0 f_ext,i
  if (detail::external_body_forces(model, data, wrenches))
    for (size_t s = 0; s < static_cast<size_t>(n); ++s) data.pA[s] -= data.f_ext[s];
  for (int i = n - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    const JointType type = t.type[s];
    // U_i = IA_i S_i;  d_i = S_i^T U_i + rotor;  u_i = tau_i - tau_f,i - S_i^T pA_i
    data.U[s] = joint::I_S(type, data.IA[s]);
    data.d[i] = joint::S_transpose(type, data.U[s]) + t.rotor_inertia[s];
    data.u[i] = tau[i] - friction_torque(t.friction[s], qd[i]) -
                joint::S_transpose(type, data.pA[s]);
    const int p = t.parent[s];
    if (p < 0) continue;
    // Ia = IA_i - U_i U_i^T / d_i;  pa = pA_i + Ia c_i + U_i u_i / d_i
    spatial::ArticulatedInertia Ia = data.IA[s];
    Ia.subtract_outer(data.U[s], 1.0 / data.d[i]);
    const Force pa = data.pA[s] + Ia * data.c[s] + data.U[s] * (data.u[i] / data.d[i]);
    // IA_p += Xup^T Ia Xup;  pA_p += Xup^T pa
    data.IA[static_cast<size_t>(p)] += Ia.transformed_back(data.Xup[s]);
    data.pA[static_cast<size_t>(p)] += data.Xup[s].apply_transpose(pa);
  }
  // a_0 = -a_g
  const Motion a0{Eigen::Vector3d::Zero(), -model.gravity()};
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    // a'_i = Xup a_p + c_i;  qdd_i = (u_i - U_i^T a'_i) / d_i;  a_i = a'_i + S qdd_i
    const Motion a1 = data.Xup[s].apply(p < 0 ? a0 : data.a[static_cast<size_t>(p)]) + data.c[s];
    data.qdd[i] = (data.u[i] - a1.dot_force(data.U[s])) / data.d[i];
    data.a[s] = a1 + joint::S_times(t.type[s], data.qdd[i]);
  }
}

}  // namespace eldyn
