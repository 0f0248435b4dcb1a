// Recursive Newton-Euler algorithm (Featherstone, RBDA 2008, Table 5.1), and gravity, C qd
// and C qd + g as special cases of it.
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/joint.hpp>
#include <eldyn/rnea.hpp>

#include "external.hpp"
#include "transforms.hpp"

namespace eldyn {
namespace {

using spatial::Force;
using spatial::Motion;

// Forward pass of RNEA: velocities (if kVelocity), accelerations qdd (if kAcceleration),
// gravity (if kGravity), and the body forces f_i.
template <bool kVelocity, bool kAcceleration, bool kGravity>
void forward_pass(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                  const VectorRef& qdd) {
  const Tree& t = model.tree();
  detail::joint_transforms(model, data, q);
  // a_0 = -a_g: gravity as a fictitious upward acceleration of the base
  const Motion a0{Eigen::Vector3d::Zero(),
                  kGravity ? Eigen::Vector3d(-model.gravity()) : Eigen::Vector3d::Zero()};
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const JointType type = t.type[s];
    const spatial::Transform& X = data.Xup[s];
    // a_i = Xup a_p + S qdd_i + v_i x S qd_i
    data.a[s] = X.apply(p < 0 ? a0 : data.a[static_cast<size_t>(p)]);
    if constexpr (kAcceleration) data.a[s] += joint::S_times(type, qdd[i]);
    if constexpr (kVelocity) {
      // v_i = Xup v_p + S qd_i
      data.v[s] = joint::S_times(type, qd[i]);
      if (p >= 0) data.v[s] += X.apply(data.v[static_cast<size_t>(p)]);
      data.a[s] += joint::cross_S(type, data.v[s], qd[i]);
      // f_i = I_i a_i + v_i x* I_i v_i
      data.f[s] = t.I[s] * data.a[s] + spatial::cross(data.v[s], t.I[s] * data.v[s]);
    } else {
      data.f[s] = t.I[s] * data.a[s];
    }
  }
}

// Backward pass of RNEA: out_i = S_i^T f_i, f_p += Xup_i^T f_i.
void backward_pass(const Model& model, Data& data, Eigen::VectorXd& out) {
  const Tree& t = model.tree();
  for (int i = model.n() - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    out[i] = joint::S_transpose(t.type[s], data.f[s]);
    if (t.parent[s] >= 0)
      data.f[static_cast<size_t>(t.parent[s])] += data.Xup[s].apply_transpose(data.f[s]);
  }
}

}  // namespace

void rnea(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
          const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  check_vector("qdd", qdd, model.n());
  forward_pass<true, true, true>(model, data, q, qd, qdd);
  // f_i -= iX*_0 f_ext,i
  if (detail::external_body_forces(model, data, wrenches))
    for (size_t s = 0; s < static_cast<size_t>(model.n()); ++s) data.f[s] -= data.f_ext[s];
  backward_pass(model, data, data.tau);
  // tau_i += rotor inertia qdd_i + tau_f(qd_i)
  const Tree& t = model.tree();
  if (!t.has_joint_terms) return;
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    data.tau[i] += t.rotor_inertia[s] * qdd[i] + friction_torque(t.friction[s], qd[i]);
  }
}

void gravity(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  forward_pass<false, false, true>(model, data, q, q, q);
  backward_pass(model, data, data.g);
}

void coriolis_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  forward_pass<true, false, false>(model, data, q, qd, qd);
  backward_pass(model, data, data.Cqd);
}

void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  check_vector("q", q, model.n());
  check_vector("qd", qd, model.n());
  forward_pass<true, false, true>(model, data, q, qd, qd);
  backward_pass(model, data, data.b);
}

}  // namespace eldyn
