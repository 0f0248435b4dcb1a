// The derivatives of the dynamics, recursive path (include/eldyn/recursive/derivatives.hpp):
// through the front door to the kernels (derivatives.cpp); forward dynamics after M^-1.
#include <eldyn/recursive/derivatives.hpp>
#include <eldyn/recursive/inverse_dynamics.hpp>
#include <eldyn/recursive/mass_matrix_inverse.hpp>

#include "../front_door.hpp"
#include "../pivots.hpp"
#include "kernels.hpp"

namespace eldyn::recursive {

void inverse_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd,
                                  std::span<const ExternalWrench> wrenches) {
  using detail::Matrix, detail::Vector;
  // dtau/dq, dtau/dqd, M and tau; mimic joints: G^T X_b G and G^T tau_b
  detail::run<Matrix<&Data::dtau_dq>, Matrix<&Data::dtau_dqd>, Matrix<&Data::M>,
              Vector<&Data::tau>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& qdd, auto f) {
        kernels::active().inverse_dynamics_derivatives(
            m.tree(), detail::workspace(d), m.gravity().data(), q.data(), qd.data(), qdd.data(), f,
            d.tau.data(), d.dtau_dq.data(), d.dtau_dqd.data(), d.M.data());
      },
      detail::Q{q}, detail::Qd{qd}, detail::Qdd{qdd}, detail::Wrenches{wrenches});
}

namespace {

// coupled joints: the derivatives in the coordinates from M^-1, the bias torques and the
// derivatives of inverse dynamics (each reduced by the front door) and two products
void forward_on_mimic(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  // qdd = M^-1 (tau - RNEA(q, qd, 0))
  mass_matrix_inverse(model, data, q);
  data.qdd.setZero();
  inverse_dynamics(model, data, q, qd, data.qdd, wrenches);
  data.tmp_n = tau - data.tau;
  data.qdd.noalias() = data.Minv * data.tmp_n;
  // dtau/dq, dtau/dqd at qdd; dqdd/dq = -M^-1 dtau/dq, dqdd/dqd = -M^-1 dtau/dqd
  inverse_dynamics_derivatives(model, data, q, qd, data.qdd, wrenches);
  data.dqdd_dq.noalias() = -data.Minv * data.dtau_dq;
  data.dqdd_dqd.noalias() = -data.Minv * data.dtau_dqd;
}

}  // namespace

void forward_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& tau,
                                  std::span<const ExternalWrench> wrenches) {
  // the kernel: the derivatives at qdd = 0 with M, M^-1, qdd = M^-1 (tau - b), the part qdd
  // adds and the two products; coupled joints: forward_on_mimic
  detail::run_or(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& tau, auto f) {
        d.reserve_mass_matrix_inverse();
        const bool positive_definite = kernels::active().forward_dynamics_derivatives(
            m.tree(), detail::workspace(d), m.gravity().data(), q.data(), qd.data(), tau.data(), f,
            d.Minv.data(), d.qdd.data(), d.tau.data(), d.dtau_dq.data(), d.dtau_dqd.data(),
            d.M.data(), d.dqdd_dq.data(), d.dqdd_dqd.data());
        if (!positive_definite) [[unlikely]]
          detail::throw_first_bad_pivot("forward dynamics derivatives", m, d.M);
      },
      forward_on_mimic, detail::Q{q}, detail::Qd{qd}, detail::Checked{"tau", tau},
      detail::Wrenches{wrenches});
}

}  // namespace eldyn::recursive
