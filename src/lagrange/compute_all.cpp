// Every term of the Euler-Lagrange equations at one state, the kinematics computed once.
#include <eldyn/friction.hpp>
#include <eldyn/lagrange/compute_all.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void all_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  kinematics(model, data, q);
  assemble_mass_matrix(model, data);
  assemble_mass_matrix_derivatives(model, data);
  assemble_christoffel(model, data);
  assemble_coriolis(model, data, qd);
  assemble_mass_matrix_dot(model, data, qd);
  assemble_gravity(model, data);
  // tau_f,i = tau_f(qd_i), joint by joint (the full model's own joints on mimic models)
  for (int i = 0; i < model.n(); ++i)
    data.tau_f[i] = friction_torque(model.body(i).friction, qd[i]);
}

}  // namespace detail

void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // every term of the equations of motion at (q, qd)
  eldyn::detail::run<detail::M, detail::dM, detail::Christoffel, detail::C, detail::Mdot, detail::g,
                     detail::tau_f>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        detail::all_terms(m, d, q, qd);
      },
      eldyn::detail::Q{q}, eldyn::detail::Qd{qd});
}

}  // namespace eldyn::lagrange
