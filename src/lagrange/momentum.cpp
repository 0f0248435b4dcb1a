// The generalized momentum p = dK/dqd = M(q) qd (Spong 2006, Sec. 7.1).
#include <eldyn/lagrange/momentum.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {

void generalized_momentum(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // p = M(q) qd, M from the centre-of-mass Jacobians
  eldyn::detail::run<detail::M, detail::p>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        detail::kinematics(m, d, q);
        detail::assemble_mass_matrix(m, d);
        d.p.noalias() = d.M * qd;
      },
      eldyn::detail::Q{q}, eldyn::detail::Qd{qd});
}

}  // namespace eldyn::lagrange
