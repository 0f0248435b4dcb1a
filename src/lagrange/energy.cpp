// Potential energy P = -sum_i m_i g0^T p_c,i, gravity g = dP/dq, kinetic energy 1/2 qd^T M qd
// (Spong 2006, Secs. 7.2-7.3).
#include <eldyn/error.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>

#include "../mimic.hpp"
#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void assemble_gravity(const Model& model, Data& data) {
  // g_k = dP/dq_k = -sum_i m_i g0^T J_v,i col k
  data.g.setZero();
  for (int i = 0; i < model.n(); ++i)
    data.g.noalias() -= model.body(i).inertia.mass *
                        (data.Jv[static_cast<size_t>(i)].transpose() * model.gravity());
}

}  // namespace detail

void gravity(const Model& model, Data& data, const VectorRef& q) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    return mimic::lagrange::gravity(model, data, q);
  }
  detail::kinematics(model, data, q);
  detail::assemble_gravity(model, data);
}

double potential_energy(const Model& model, Data& data, const VectorRef& q) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    return mimic::lagrange::potential_energy(model, data, q);
  }
  check_data(model, data);
  forward_kinematics(model, data, q);
  double P = 0;
  for (int i = 0; i < model.n(); ++i)
    P -= model.body(i).inertia.mass * model.gravity().dot(data.com_world[static_cast<size_t>(i)]);
  return P;
}

double kinetic_energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    check_vector("qd", qd, model.n());
    return mimic::lagrange::kinetic_energy(model, data, q, qd);
  }
  check_vector("qd", qd, model.n());
  mass_matrix(model, data, q);
  // M qd into a Data buffer: no heap temporary
  data.tmp_n.noalias() = data.M * qd;
  return 0.5 * qd.dot(data.tmp_n);
}

}  // namespace eldyn::lagrange
