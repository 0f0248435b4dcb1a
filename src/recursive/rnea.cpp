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

using packed::Force;
using packed::Motion;

// Forward pass of RNEA: velocities (if kVelocity), accelerations qdd (if kAcceleration),
// gravity (if kGravity), and the body forces f_i; on packed vectors (data.hot).
template <bool kVelocity, bool kAcceleration, bool kGravity>
void forward_pass(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                  const VectorRef& qdd) {
  const Tree& t = model.tree();
  Data::Hot& h = data.hot;
  detail::packed_joint_transforms(model, data, q);
  // a_0 = -a_g: gravity as a fictitious upward acceleration of the base
  const Motion a0{packed::Vec{}, kGravity ? -packed::load(model.gravity()) : packed::Vec{}};
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    const JointType type = t.type[s];
    const packed::Transform& X = h.Xup[s];
    const packed::Inertia& I = t.I_packed[s];
    // a_i = Xup a_p + S qdd_i + v_i x S qd_i
    Motion a = X.apply(p < 0 ? a0 : h.a[static_cast<size_t>(p)]);
    if constexpr (kAcceleration) joint::add_S_times(type, qdd[i], a);
    if constexpr (kVelocity) {
      // v_i = Xup v_p + S qd_i
      Motion v = p < 0 ? Motion{} : X.apply(h.v[static_cast<size_t>(p)]);
      joint::add_S_times(type, qd[i], v);
      a += joint::cross_S(type, v, qd[i]);
      // f_i = I_i a_i + v_i x* I_i v_i
      h.f[s] = I * a + packed::cross(v, I * v);
      h.v[s] = v;
    } else {
      h.f[s] = I * a;
    }
    h.a[s] = a;
  }
}

// Backward pass of RNEA: out_i = S_i^T f_i, f_p += Xup_i^T f_i.
void backward_pass(const Model& model, Data& data, Eigen::VectorXd& out) {
  const Tree& t = model.tree();
  Data::Hot& h = data.hot;
  for (int i = model.n() - 1; i >= 0; --i) {
    const size_t s = static_cast<size_t>(i);
    out[i] = joint::S_transpose(t.type[s], h.f[s]);
    if (t.parent[s] >= 0) h.f[static_cast<size_t>(t.parent[s])] += h.Xup[s].apply_transpose(h.f[s]);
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
  if (!wrenches.empty()) {
    detail::spatial_from_packed_transforms(model, data);
    detail::external_body_forces(model, data, wrenches);
    for (size_t s = 0; s < static_cast<size_t>(model.n()); ++s)
      data.hot.f[s] -= packed::load(data.f_ext[s]);
  }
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
