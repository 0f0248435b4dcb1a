// Christoffel symbols of the first kind, the Coriolis matrix and Mdot (Spong 2006,
// Sec. 7.3).
#include <eldyn/error.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>

#include "../mimic.hpp"
#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void assemble_christoffel(const Model& model, Data& data) {
  data.reserve_christoffel();
  const int n = model.n();
  // c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k),  stored christoffel[k](i, j)
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        data.christoffel[static_cast<size_t>(k)](i, j) =
            0.5 * (data.dM[static_cast<size_t>(i)](k, j) + data.dM[static_cast<size_t>(j)](k, i) -
                   data.dM[static_cast<size_t>(k)](i, j));
}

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

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    return mimic::lagrange::christoffel(model, data, q);
  }
  mass_matrix_derivatives(model, data, q);
  detail::assemble_christoffel(model, data);
}

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    check_vector("qd", qd, model.n());
    return mimic::lagrange::coriolis_matrix(model, data, q, qd);
  }
  check_vector("qd", qd, model.n());
  christoffel(model, data, q);
  detail::assemble_coriolis(model, data, qd);
}

void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  if (model.has_mimic_joints()) [[unlikely]] {
    check_data(model, data);
    check_vector("q", q, model.n());
    check_vector("qd", qd, model.n());
    return mimic::lagrange::mass_matrix_dot(model, data, q, qd);
  }
  check_vector("qd", qd, model.n());
  mass_matrix_derivatives(model, data, q);
  detail::assemble_mass_matrix_dot(model, data, qd);
}

}  // namespace eldyn::lagrange
