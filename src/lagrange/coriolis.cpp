// The Coriolis matrix C_kj = sum_i c_ijk qd_i and Mdot = sum_k dM/dq_k qd_k (Spong 2006,
// Sec. 7.3).
#include <eldyn/lagrange/coriolis.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void assemble_coriolis(const Model& model, Data& data, const VectorRef& qd) {
  // C_kj = sum_i c_ijk qd_i
  for (int k = 0; k < model.n(); ++k)
    data.C.row(k).noalias() = qd.transpose() * data.christoffel[static_cast<size_t>(k)];
}

void assemble_mass_matrix_dot(const Model& model, Data& data, const VectorRef& qd) {
  // Mdot = sum_k dM/dq_k qd_k
  data.Mdot.setZero();
  for (int k = 0; k < model.n(); ++k) data.Mdot += data.dM[static_cast<size_t>(k)] * qd[k];
}

}  // namespace detail

using eldyn::detail::Q, eldyn::detail::Qd;

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // C_kj = sum_i c_ijk qd_i
  eldyn::detail::run<detail::M, detail::dM, detail::Christoffel, detail::C>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        detail::mass_matrix_and_derivatives(m, d, q);
        detail::assemble_christoffel(m, d);
        detail::assemble_coriolis(m, d, qd);
      },
      Q{q}, Qd{qd});
}

void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // Mdot = sum_k dM/dq_k qd_k
  eldyn::detail::run<detail::M, detail::dM, detail::Mdot>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        detail::mass_matrix_and_derivatives(m, d, q);
        detail::assemble_mass_matrix_dot(m, d, qd);
      },
      Q{q}, Qd{qd});
}

}  // namespace eldyn::lagrange
