// Potential energy P = -sum_i m_i g0^T p_c,i and kinetic energy 1/2 qd^T M qd (Spong 2006,
// Secs. 7.2-7.3).
#include <eldyn/error.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {

using eldyn::detail::Q, eldyn::detail::Qd;

double potential_energy(const Model& model, Data& data, const VectorRef& q) {
  // P = -sum_i m_i g0^T p_c,i
  return eldyn::detail::run(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        eldyn::detail::forward_kinematics(m, d, q);
        double P = 0;
        for (int i = 0; i < m.num_bodies(); ++i)
          P -= m.body(i).inertia.mass * m.gravity().dot(d.com_world[static_cast<size_t>(i)]);
        return P;
      },
      Q{q});
}

double kinetic_energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // K = 1/2 qd^T M qd, M qd into a Data buffer: no heap temporary
  return eldyn::detail::run(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        detail::kinematics(m, d, q);
        detail::assemble_mass_matrix(m, d);
        d.tmp_n.noalias() = d.M * qd;
        return 0.5 * qd.dot(d.tmp_n);
      },
      Q{q}, Qd{qd});
}

}  // namespace eldyn::lagrange
