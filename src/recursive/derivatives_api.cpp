// The derivatives of the dynamics, recursive path (include/eldyn/recursive/derivatives.hpp):
// inverse dynamics through the front door and its kernel; forward dynamics from ABA, those
// derivatives at its qdd and M^-1.
#include <eldyn/recursive/aba.hpp>
#include <eldyn/recursive/derivatives.hpp>
#include <eldyn/recursive/mass_matrix_inverse.hpp>

#include "../front_door.hpp"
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

void forward_dynamics_derivatives(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& tau,
                                  std::span<const ExternalWrench> wrenches) {
  // qdd = ABA(q, qd, tau), then dtau/dq and dtau/dqd at it, and M^-1
  forward_dynamics(model, data, q, qd, tau, wrenches);
  inverse_dynamics_derivatives(model, data, q, qd, data.qdd, wrenches);
  mass_matrix_inverse(model, data, q);
  // dqdd/dq = -M^-1 dtau/dq, dqdd/dqd = -M^-1 dtau/dqd
  data.dqdd_dq.noalias() = -data.Minv * data.dtau_dq;
  data.dqdd_dqd.noalias() = -data.Minv * data.dtau_dqd;
}

}  // namespace eldyn::recursive
