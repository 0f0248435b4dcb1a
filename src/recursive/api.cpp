// The public functions of the recursive path (include/eldyn/recursive/): each checks its
// arguments (the Data's model, sizes, finiteness, wrenches) and calls the kernel of the
// instruction set this CPU runs (kernels.hpp, dispatch.cpp).
#include <eldyn/friction.hpp>
#include <eldyn/recursive/aba.hpp>
#include <eldyn/recursive/christoffel.hpp>
#include <eldyn/recursive/compute_all.hpp>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/recursive/jacobians.hpp>
#include <eldyn/recursive/minv.hpp>
#include <eldyn/recursive/rnea.hpp>
#include <iomanip>
#include <sstream>

#include "../mimic.hpp"
#include "kernels.hpp"

namespace eldyn::recursive {
namespace {

// The checks every function runs first: data made for model, the state vectors.
void check_state(const Model& model, const Data& data, const VectorRef& q) {
  check_data(model, data);
  check_vector("q", q, model.n());
}
void check_state(const Model& model, const Data& data, const VectorRef& q, const VectorRef& qd) {
  check_state(model, data, q);
  check_vector("qd", qd, model.n());
}

// ABA's pivots d_i = S_i^T IA_i S_i + rotor, those of the M = L^T D L it factors implicitly:
// M(q) is positive definite if and only if every d_i > 0; otherwise qdd and M^-1 would be inf
// or NaN, so the call says which joint's articulated inertia vanished instead.
[[noreturn]] void throw_not_positive_definite(const char* what, const Model& model, int i,
                                              double d) {
  std::ostringstream s;
  s << what << ": M(q) is not positive definite at this q (the articulated inertia about joint '"
    << model.coordinate_joint(i).joint_name << "' is " << std::setprecision(3) << d << ")";
  throw NumericalError(s.str());
}
void check_pivots(const char* what, const Model& model, const detail::Workspace& w) {
  for (int i = 0; i < model.n(); ++i)
    if (!(w.d[i] > 0)) [[unlikely]]
      throw_not_positive_definite(what, model, i, w.d[i]);
}

}  // namespace

void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  check_state(model, data, q, qd);
  check_vector("qdd", qdd, model.n());
  check_wrenches(model, wrenches);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::inverse_dynamics(model, data, q, qd, qdd, wrenches);
  kernels::active().inverse_dynamics(model.tree(), detail::workspace(data), model.gravity().data(),
                                     q.data(), qd.data(), qdd.data(), wrenches, data.tau.data());
}

void gravity(const Model& model, Data& data, const VectorRef& q) {
  check_state(model, data, q);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::gravity(model, data, q);
  kernels::active().gravity(model.tree(), detail::workspace(data), model.gravity().data(), q.data(),
                            data.g.data());
}

void coriolis_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  check_state(model, data, q, qd);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::coriolis_forces(model, data, q, qd);
  kernels::active().coriolis_forces(model.tree(), detail::workspace(data), q.data(), qd.data(),
                                    data.Cqd.data());
}

void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  check_state(model, data, q, qd);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::bias_forces(model, data, q, qd);
  kernels::active().bias_forces(model.tree(), detail::workspace(data), model.gravity().data(),
                                q.data(), qd.data(), data.b.data());
}

void mass_matrix(const Model& model, Data& data, const VectorRef& q) {
  check_state(model, data, q);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::mass_matrix(model, data, q);
  kernels::active().mass_matrix(model.tree(), detail::workspace(data), q.data(), data.M.data());
}

void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  check_state(model, data, q, qd);
  check_vector("tau", tau, model.n());
  check_wrenches(model, wrenches);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::forward_dynamics(model, data, q, qd, tau, wrenches);
  kernels::active().forward_dynamics(model.tree(), detail::workspace(data), model.gravity().data(),
                                     q.data(), qd.data(), tau.data(), wrenches, data.qdd.data());
  check_pivots("forward dynamics", model, detail::workspace(data));
}

void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q) {
  check_state(model, data, q);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::mass_matrix_inverse(model, data, q);
  data.reserve_mass_matrix_inverse();
  kernels::active().mass_matrix_inverse(model.tree(), detail::workspace(data), q.data(),
                                        data.Minv.data());
  check_pivots("mass matrix inverse", model, detail::workspace(data));
}

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  check_state(model, data, q, qd);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::coriolis_matrix(model, data, q, qd);
  kernels::active().coriolis_matrix(model.tree(), detail::workspace(data), q.data(), qd.data(),
                                    data.C.data());
}

void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  coriolis_matrix(model, data, q, qd);
  // Mdot = C + C^T
  data.Mdot.noalias() = data.C + data.C.transpose();
}

void coriolis_transpose_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd) {
  check_state(model, data, q, qd);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::coriolis_transpose_forces(model, data, q, qd);
  kernels::active().coriolis_transpose_forces(model.tree(), detail::workspace(data), q.data(),
                                              qd.data(), data.CTqd.data());
}

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  check_state(model, data, q);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::christoffel(model, data, q);
  data.reserve_christoffel();
  detail::Workspace& w = detail::workspace(data);
  for (int k = 0; k < model.n(); ++k) w.christoffel_k[k] = data.christoffel[k].data();
  kernels::active().christoffel(model.tree(), w, q.data());
}

void jacobians(const Model& model, Data& data, const VectorRef& q) {
  check_state(model, data, q);
  if (model.has_mimic_joints()) [[unlikely]]
    return mimic::recursive::jacobians(model, data, q);
  kernels::active().jacobians(model.tree(), detail::workspace(data), q.data(), data.J.data());
}

void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                    const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J) {
  check_index("body", body, model.num_bodies());
  if (J.cols() != model.n())
    throw ArgumentError("J: expected 6 x " + std::to_string(model.n()) + ", got 6 x " +
                        std::to_string(J.cols()));
  if (model.has_mimic_joints()) {
    check_state(model, data, q);
    return mimic::recursive::point_jacobian(model, data, q, body, p_world, J);
  }
  jacobians(model, data, q);
  J.setZero();
  // velocity of the point p: v_0 + w x p, for each supporting joint
  for (int j = body; j >= 0; j = model.parent(j)) {
    const Eigen::Vector3d w = data.J.col(j).tail<3>();
    J.col(j).head<3>() = data.J.col(j).head<3>() + w.cross(p_world);
    J.col(j).tail<3>() = w;
  }
}

void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  mass_matrix(model, data, q);
  gravity(model, data, q);
  mass_matrix_dot(model, data, q, qd);
  christoffel(model, data, q);
  friction_torque(model, qd, data.tau_f);
}

}  // namespace eldyn::recursive
