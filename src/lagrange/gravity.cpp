// The gravity vector g = dP/dq from the centre-of-mass Jacobians (Spong 2006, Sec. 7.3).
#include <eldyn/lagrange/gravity.hpp>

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
  // g = dP/dq from the centre-of-mass Jacobians
  eldyn::detail::run<detail::g>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        detail::kinematics(m, d, q);
        detail::assemble_gravity(m, d);
      },
      eldyn::detail::Q{q});
}

}  // namespace eldyn::lagrange
