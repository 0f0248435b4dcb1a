// The derivatives of the dynamics on the textbook path (lagrange/derivatives.hpp): dtau/dq from
// dM/dq qdd, the second derivatives of M contracted with qd and the Hessian of P
// (second_derivatives.cpp), and the moving points of the wrenches; dtau/dqd = 2 C + b; those of
// the forward dynamics by solves with M.
#include <eldyn/friction.hpp>
#include <eldyn/lagrange/derivatives.hpp>
#include <eldyn/lagrange/forward_dynamics.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void assemble_inverse_dynamics_derivatives(const Model& model, Data& data, const VectorRef& qd,
                                           const VectorRef& qdd,
                                           std::span<const ExternalWrench> wrenches) {
  // dtau/dq_k = dM/dq_k qdd + d(C qd)/dq_k + dg/dq_k
  for (int k = 0; k < model.n(); ++k)
    data.dtau_dq.col(k).noalias() = data.dM[static_cast<size_t>(k)] * qdd;
  add_coriolis_and_gravity_derivatives(model, data, qd, data.dtau_dq);
  // - d(J^T [f; n])/dq_k = -(dJ/dq_k)^T [f; n]: the point of application moves with its body
  for (const ExternalWrench& w : wrenches) {
    const Eigen::Vector3d p = data.X_world[static_cast<size_t>(w.body)] * w.point;
    for (int k = w.body; k >= 0; k = model.parent(k)) {
      eldyn::detail::point_jacobian_derivative(model, data, w.body, p, k, data.J6);
      data.dtau_dq.col(k).noalias() -= data.J6.topRows<3>().transpose() * w.force;
      data.dtau_dq.col(k).noalias() -= data.J6.bottomRows<3>().transpose() * w.moment;
    }
  }
  // dtau/dqd = 2 C + dtau_f/dqd: the Christoffel symbols are symmetric in their first two indices
  data.dtau_dqd = 2 * data.C;
  for (int i = 0; i < model.n(); ++i)
    data.dtau_dqd(i, i) += friction_torque_derivative(model.body(i).friction, qd[i]);
}

}  // namespace detail

using eldyn::detail::Q, eldyn::detail::Qd, eldyn::detail::Qdd, eldyn::detail::Wrenches;

void inverse_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd,
                                  std::span<const ExternalWrench> wrenches) {
  // every term of inverse dynamics, then its derivatives; mimic joints: G^T X_b G
  eldyn::detail::run<detail::dtau_dq, detail::dtau_dqd, detail::M, detail::tau, detail::dM,
                     detail::Christoffel, detail::C, detail::Mdot, detail::g, detail::tau_f>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& qdd, auto w) {
        detail::inverse_dynamics_terms(m, d, q, qd, qdd, w);
        detail::assemble_inverse_dynamics_derivatives(m, d, qd, qdd, w);
      },
      Q{q}, Qd{qd}, Qdd{qdd}, Wrenches{wrenches});
}

void forward_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& tau,
                                  std::span<const ExternalWrench> wrenches) {
  // qdd and M's Cholesky factor, then tau and its derivatives at that qdd; coupled joints:
  // lagrange::forward_dynamics's mimic form (of G^T M_b G), then the reduced derivatives
  eldyn::detail::run_or(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& tau, auto w) {
        detail::forward_dynamics_terms(m, d, q, qd, tau, w);
        d.tau.noalias() = d.M * d.qdd;
        d.tau.noalias() += d.C * qd;
        d.tau += d.g + d.tau_f - d.tmp_n;
        detail::assemble_inverse_dynamics_derivatives(m, d, qd, d.qdd, w);
      },
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& tau, auto w) {
        forward_dynamics(m, d, q, qd, tau, w);
        inverse_dynamics_derivatives(m, d, q, qd, d.qdd, w);
      },
      Q{q}, Qd{qd}, eldyn::detail::Checked{"tau", tau}, Wrenches{wrenches});
  // M^-1, M dqdd/dq = -dtau/dq and M dqdd/dqd = -dtau/dqd, by M's Cholesky factor
  data.Minv.setIdentity();
  data.llt.solveInPlace(data.Minv);
  data.dqdd_dq = -data.dtau_dq;
  data.llt.solveInPlace(data.dqdd_dq);
  data.dqdd_dqd = -data.dtau_dqd;
  data.llt.solveInPlace(data.dqdd_dqd);
}

}  // namespace eldyn::lagrange
