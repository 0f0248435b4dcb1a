// The derivatives of the dynamics, recursive path (include/eldyn/recursive/derivatives.hpp):
// inverse dynamics through the front door and its kernel; forward dynamics from M^-1, the
// bias torques and those derivatives at the qdd they give.
#include <eldyn/recursive/derivatives.hpp>
#include <eldyn/recursive/inverse_dynamics.hpp>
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
  // M^-1, then qdd = M^-1 (tau - b) with b = RNEA(q, qd, 0) (friction and wrenches included):
  // cheaper than ABA beside M^-1; then dtau/dq and dtau/dqd at that qdd
  mass_matrix_inverse(model, data, q);
  data.qdd.setZero();
  inverse_dynamics(model, data, q, qd, data.qdd, wrenches);
  data.tmp_n = tau - data.tau;
  data.qdd.noalias() = data.Minv * data.tmp_n;
  inverse_dynamics_derivatives(model, data, q, qd, data.qdd, wrenches);
  // dqdd/dq = -M^-1 dtau/dq, dqdd/dqd = -M^-1 dtau/dqd: coefficient by coefficient for small
  // n (Eigen's blocked product costs more than the arithmetic below about 16 x 16)
  if (model.n() <= 16) {
    data.dqdd_dq.noalias() = -data.Minv.lazyProduct(data.dtau_dq);
    data.dqdd_dqd.noalias() = -data.Minv.lazyProduct(data.dtau_dqd);
  } else {
    data.dqdd_dq.noalias() = -data.Minv * data.dtau_dq;
    data.dqdd_dqd.noalias() = -data.Minv * data.dtau_dqd;
  }
}

}  // namespace eldyn::recursive
