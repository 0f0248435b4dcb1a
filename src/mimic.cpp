// Models with mimic joints: the algorithms on the full model, reduced to the coordinates
// (mimic.hpp says how).
#include "mimic.hpp"

#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/dynamics.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>
#include <eldyn/recursive/aba.hpp>
#include <eldyn/recursive/christoffel.hpp>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/recursive/jacobians.hpp>
#include <eldyn/recursive/minv.hpp>
#include <eldyn/recursive/rnea.hpp>

namespace eldyn::detail {

MimicWork::MimicWork(const Model& model)
    : full(model.full_model()),
      q(Eigen::VectorXd::Zero(model.num_bodies())),
      qd(Eigen::VectorXd::Zero(model.num_bodies())),
      qdd(Eigen::VectorXd::Zero(model.num_bodies())),
      v(Eigen::VectorXd::Zero(model.num_bodies())),
      J(Matrix6X::Zero(6, model.num_bodies())),
      dJ(Matrix6X::Zero(6, model.num_bodies())) {}

}  // namespace eldyn::detail

namespace eldyn::mimic {
namespace {

using detail::MimicWork;

// The coupling's columns and gains, as indices and factors.
struct Map {
  const Coupling& c;
  int col(Eigen::Index j) const { return c.coordinate[static_cast<size_t>(j)]; }
  double gain(Eigen::Index j) const { return c.gain[static_cast<size_t>(j)]; }
};

Map map_of(const Model& model) {
  return {*model.coupling()};
}

// q_bodies = G q + b
void expand_position(const Model& model, const VectorRef& q, Eigen::VectorXd& out) {
  const Map G = map_of(model);
  for (Eigen::Index j = 0; j < out.size(); ++j)
    out[j] = G.gain(j) * q[G.col(j)] + G.c.offset[static_cast<size_t>(j)];
}

// v_bodies = G v
void expand_rate(const Model& model, const VectorRef& v, Eigen::VectorXd& out) {
  const Map G = map_of(model);
  for (Eigen::Index j = 0; j < out.size(); ++j) out[j] = G.gain(j) * v[G.col(j)];
}

// out = G^T v_bodies
void reduce(const Model& model, const Eigen::VectorXd& v, Eigen::Ref<Eigen::VectorXd> out) {
  const Map G = map_of(model);
  out.setZero();
  for (Eigen::Index j = 0; j < v.size(); ++j) out[G.col(j)] += G.gain(j) * v[j];
}

// out = G^T X_bodies G
void reduce(const Model& model, const Eigen::MatrixXd& X, Eigen::MatrixXd& out) {
  const Map G = map_of(model);
  out.setZero();
  for (Eigen::Index b = 0; b < X.cols(); ++b)
    for (Eigen::Index a = 0; a < X.rows(); ++a)
      out(G.col(a), G.col(b)) += G.gain(a) * G.gain(b) * X(a, b);
}

// out += s J_bodies G (J with any number of rows)
template <class In, class Out>
void reduce_columns(const Model& model, const In& J, Out& out, double s = 1) {
  const Map G = map_of(model);
  for (Eigen::Index j = 0; j < J.cols(); ++j) out.col(G.col(j)) += (s * G.gain(j)) * J.col(j);
}

// T[k](i, j) = sum G_ai G_bj G_ck T_bodies[c](a, b)
void reduce(const Model& model, const std::vector<Eigen::MatrixXd>& T,
            std::vector<Eigen::MatrixXd>& out) {
  const Map G = map_of(model);
  for (Eigen::MatrixXd& t : out) t.setZero();
  for (size_t c = 0; c < T.size(); ++c) {
    Eigen::MatrixXd& o = out[static_cast<size_t>(G.col(static_cast<Eigen::Index>(c)))];
    const double gc = G.gain(static_cast<Eigen::Index>(c));
    for (Eigen::Index b = 0; b < T[c].cols(); ++b)
      for (Eigen::Index a = 0; a < T[c].rows(); ++a)
        o(G.col(a), G.col(b)) += gc * G.gain(a) * G.gain(b) * T[c](a, b);
  }
}

// the kinematics arrays, per body: copied
void copy_kinematics(const Data& full, Data& data) {
  data.X_world = full.X_world;
  data.axis_world = full.axis_world;
  data.com_world = full.com_world;
  data.I_world = full.I_world;
}

MimicWork& work(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = detail::mimic_work(data);
  expand_position(model, q, w.q);
  return w;
}

MimicWork& work(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  MimicWork& w = work(model, data, q);
  expand_rate(model, qd, w.qd);
  return w;
}

// M (reduced) into data.M, Cholesky-factored into data.llt
void factor_mass_matrix(Data& data, const char* what) {
  data.llt.compute(data.M);
  if (data.llt.info() != Eigen::Success)
    throw NumericalError(std::string(what) + ": M(q) is not positive definite at this q");
}

}  // namespace

namespace recursive {

void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  MimicWork& w = work(model, data, q, qd);
  expand_rate(model, qdd, w.qdd);
  eldyn::recursive::inverse_dynamics(model.full_model(), w.full, w.q, w.qd, w.qdd, wrenches);
  reduce(model, w.full.tau, data.tau);
}

void gravity(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = work(model, data, q);
  eldyn::recursive::gravity(model.full_model(), w.full, w.q);
  reduce(model, w.full.g, data.g);
}

void coriolis_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  MimicWork& w = work(model, data, q, qd);
  eldyn::recursive::coriolis_forces(model.full_model(), w.full, w.q, w.qd);
  reduce(model, w.full.Cqd, data.Cqd);
}

void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  MimicWork& w = work(model, data, q, qd);
  eldyn::recursive::bias_forces(model.full_model(), w.full, w.q, w.qd);
  reduce(model, w.full.b, data.b);
}

void mass_matrix(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = work(model, data, q);
  eldyn::recursive::mass_matrix(model.full_model(), w.full, w.q);
  reduce(model, w.full.M, data.M);
}

void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  // M qdd = tau - G^T (C qd + g - J^T F)_bodies, the bias from RNEA at qdd = 0
  MimicWork& w = work(model, data, q, qd);
  w.qdd.setZero();
  eldyn::recursive::inverse_dynamics(model.full_model(), w.full, w.q, w.qd, w.qdd, wrenches);
  reduce(model, w.full.tau, data.qdd);
  data.qdd = tau - data.qdd;
  eldyn::recursive::mass_matrix(model.full_model(), w.full, w.q);
  reduce(model, w.full.M, data.M);
  factor_mass_matrix(data, "forward dynamics");
  data.llt.solveInPlace(data.qdd);
}

void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q) {
  // M^-1 = (G^T M_bodies G)^-1 by Cholesky
  mass_matrix(model, data, q);
  factor_mass_matrix(data, "M^-1");
  data.Minv.setIdentity();
  data.llt.solveInPlace(data.Minv);
}

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  MimicWork& w = work(model, data, q, qd);
  eldyn::recursive::coriolis_matrix(model.full_model(), w.full, w.q, w.qd);
  reduce(model, w.full.C, data.C);
}

void coriolis_transpose_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd) {
  MimicWork& w = work(model, data, q, qd);
  eldyn::recursive::coriolis_transpose_forces(model.full_model(), w.full, w.q, w.qd);
  reduce(model, w.full.CTqd, data.CTqd);
}

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  data.reserve_christoffel();
  MimicWork& w = work(model, data, q);
  eldyn::recursive::christoffel(model.full_model(), w.full, w.q);
  reduce(model, w.full.christoffel, data.christoffel);
}

void jacobians(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = work(model, data, q);
  eldyn::recursive::jacobians(model.full_model(), w.full, w.q);
  data.J.setZero();
  reduce_columns(model, w.full.J, data.J);
}

void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                    const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J) {
  MimicWork& w = work(model, data, q);
  eldyn::recursive::point_jacobian(model.full_model(), w.full, w.q, body, p_world, w.J);
  J.setZero();
  reduce_columns(model, w.J, J);
}

}  // namespace recursive

namespace lagrange {
namespace {

// The outputs of the textbook path that a function wrote on the full model, reduced.
enum Output : unsigned {
  M = 1,
  dM = 2,
  christoffel_symbols = 4,
  C = 8,
  Mdot = 16,
  g = 32,
  tau_f = 64,
  tau = 128
};

void reduce_outputs(const Model& model, Data& data, unsigned outputs) {
  const Data& f = detail::mimic_work(data).full;
  if (outputs & M) reduce(model, f.M, data.M);
  if (outputs & dM) {
    data.reserve_mass_matrix_derivatives();
    reduce(model, f.dM, data.dM);
  }
  if (outputs & christoffel_symbols) {
    data.reserve_christoffel();
    reduce(model, f.christoffel, data.christoffel);
  }
  if (outputs & C) reduce(model, f.C, data.C);
  if (outputs & Mdot) reduce(model, f.Mdot, data.Mdot);
  if (outputs & g) reduce(model, f.g, data.g);
  if (outputs & tau_f) reduce(model, f.tau_f, data.tau_f);
  if (outputs & tau) reduce(model, f.tau, data.tau);
}

constexpr unsigned kAll = M | dM | christoffel_symbols | C | Mdot | g | tau_f;

}  // namespace

// f on the full model at q_b (and qd_b), then the outputs reduced
template <class F>
void on_full(const Model& model, Data& data, const VectorRef& q, unsigned outputs, F f) {
  MimicWork& w = work(model, data, q);
  f(model.full_model(), w.full, w.q);
  reduce_outputs(model, data, outputs);
}
template <class F>
void on_full(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
             unsigned outputs, F f) {
  MimicWork& w = work(model, data, q, qd);
  f(model.full_model(), w.full, w.q, w.qd);
  reduce_outputs(model, data, outputs);
}

void mass_matrix(const Model& model, Data& data, const VectorRef& q) {
  on_full(model, data, q, M, [](auto&... a) { eldyn::lagrange::mass_matrix(a...); });
}

void mass_matrix_derivatives(const Model& model, Data& data, const VectorRef& q) {
  on_full(model, data, q, M | dM,
          [](auto&... a) { eldyn::lagrange::mass_matrix_derivatives(a...); });
}

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  on_full(model, data, q, M | dM | christoffel_symbols,
          [](auto&... a) { eldyn::lagrange::christoffel(a...); });
}

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  on_full(model, data, q, qd, M | dM | christoffel_symbols | C,
          [](auto&... a) { eldyn::lagrange::coriolis_matrix(a...); });
}

void alternative_coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                                 const VectorRef& qd) {
  // C' is linear in dM/dq and qd: C' = G^T C'_bodies(G qd) G
  on_full(model, data, q, qd, M | dM | C,
          [](auto&... a) { eldyn::lagrange::alternative_coriolis_matrix(a...); });
}

void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  on_full(model, data, q, qd, M | dM | Mdot,
          [](auto&... a) { eldyn::lagrange::mass_matrix_dot(a...); });
}

void gravity(const Model& model, Data& data, const VectorRef& q) {
  on_full(model, data, q, g, [](auto&... a) { eldyn::lagrange::gravity(a...); });
}

double potential_energy(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = work(model, data, q);
  return eldyn::lagrange::potential_energy(model.full_model(), w.full, w.q);
}

double kinetic_energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  MimicWork& w = work(model, data, q, qd);
  return eldyn::lagrange::kinetic_energy(model.full_model(), w.full, w.q, w.qd);
}

void generalized_forces(const Model& model, Data& data, const VectorRef& q,
                        std::span<const ExternalWrench> wrenches, Eigen::Ref<Eigen::VectorXd> out) {
  MimicWork& w = work(model, data, q);
  eldyn::lagrange::generalized_forces(model.full_model(), w.full, w.q, wrenches, w.v);
  reduce(model, w.v, out);
}

void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  on_full(model, data, q, qd, kAll, [](auto&... a) { eldyn::lagrange::compute_all(a...); });
}

void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  MimicWork& w = work(model, data, q, qd);
  expand_rate(model, qdd, w.qdd);
  eldyn::lagrange::inverse_dynamics(model.full_model(), w.full, w.q, w.qd, w.qdd, wrenches);
  reduce_outputs(model, data, kAll | tau);
}

void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau_in, std::span<const ExternalWrench> wrenches) {
  // qdd = M^-1 (tau - G^T (C qd + g + tau_f - J^T F)_bodies), the bias at qdd = 0
  MimicWork& w = work(model, data, q, qd);
  w.qdd.setZero();
  eldyn::lagrange::inverse_dynamics(model.full_model(), w.full, w.q, w.qd, w.qdd, wrenches);
  reduce_outputs(model, data, kAll);
  reduce(model, w.full.tau, data.qdd);
  data.qdd = tau_in - data.qdd;
  factor_mass_matrix(data, "forward dynamics");
  data.llt.solveInPlace(data.qdd);
}

}  // namespace lagrange

void forward_kinematics(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = work(model, data, q);
  eldyn::forward_kinematics(model.full_model(), w.full, w.q);
  copy_kinematics(w.full, data);
}

void com_jacobians(const Model& model, Data& data, const VectorRef& q) {
  MimicWork& w = work(model, data, q);
  eldyn::com_jacobians(model.full_model(), w.full, w.q);
  copy_kinematics(w.full, data);
  for (size_t i = 0; i < data.Jv.size(); ++i) {
    data.Jv[i].setZero();
    data.Jw[i].setZero();
    reduce_columns(model, w.full.Jv[i], data.Jv[i]);
    reduce_columns(model, w.full.Jw[i], data.Jw[i]);
  }
}

void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                    const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J) {
  MimicWork& w = work(model, data, q);
  eldyn::point_jacobian(model.full_model(), w.full, w.q, body, p_world, w.J);
  copy_kinematics(w.full, data);
  J.setZero();
  reduce_columns(model, w.J, J);
}

void frame_jacobian(const Model& model, Data& data, const VectorRef& q, int frame,
                    Eigen::Ref<Matrix6X> J, ReferenceFrame rf) {
  MimicWork& w = work(model, data, q);
  eldyn::frame_jacobian(model.full_model(), w.full, w.q, frame, w.J, rf);
  copy_kinematics(w.full, data);
  J.setZero();
  reduce_columns(model, w.J, J);
}

void point_jacobian_derivative(const Model& model, Data& data, const VectorRef& q, int body,
                               const Eigen::Vector3d& p_world, int k, Eigen::Ref<Matrix6X> dJ) {
  // dJ/dq_k = sum over the bodies c of coordinate k of G_ck (dJ_bodies/dq_c) G
  MimicWork& w = work(model, data, q);
  const Map G = map_of(model);
  dJ.setZero();
  for (int c = 0; c < model.num_bodies(); ++c) {
    if (G.col(c) != k) continue;
    eldyn::point_jacobian_derivative(model.full_model(), w.full, w.q, body, p_world, c, w.dJ);
    reduce_columns(model, w.dJ, dJ, G.gain(c));
  }
  copy_kinematics(w.full, data);
}

void point_jacobian_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                        int body, const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> Jdot) {
  MimicWork& w = work(model, data, q, qd);
  eldyn::point_jacobian_dot(model.full_model(), w.full, w.q, w.qd, body, p_world, w.J);
  copy_kinematics(w.full, data);
  Jdot.setZero();
  reduce_columns(model, w.J, Jdot);
}

void friction_torque(const Model& model, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau_f) {
  // tau_f,i = sum over the bodies j of coordinate i of G_ji tau_f,j(G_ji qd_i)
  const Map G = map_of(model);
  tau_f.setZero();
  for (int j = 0; j < model.num_bodies(); ++j)
    tau_f[G.col(j)] +=
        G.gain(j) * eldyn::friction_torque(model.body(j).friction, G.gain(j) * qd[G.col(j)]);
}

}  // namespace eldyn::mimic
