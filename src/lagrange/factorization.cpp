// The alternative factorization of the Coriolis matrix, read off the unsymmetrized
// Euler-Lagrange equations (Spong 2006, Sec. 7.3; docs/theory.md, Sec. 10):
//   C'_kj = sum_i dm_kj/dq_i qd_i - 1/2 sum_i dm_ij/dq_k qd_i,   C' qd = C qd.
#include <eldyn/error.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>

#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void assemble_alternative_coriolis(const Model& model, Data& data, const VectorRef& qd) {
  // C'_kj = sum_i dm_kj/dq_i qd_i   (= Mdot_kj)
  data.C.setZero();
  for (int i = 0; i < model.n(); ++i) data.C += data.dM[static_cast<size_t>(i)] * qd[i];
  // C'_kj -= 1/2 sum_i dm_ij/dq_k qd_i,  i.e. row k of C' -= 1/2 qd^T dM/dq_k
  for (int k = 0; k < model.n(); ++k)
    data.C.row(k).noalias() -= 0.5 * (qd.transpose() * data.dM[static_cast<size_t>(k)]);
}

}  // namespace detail

const char* to_string(Factorization f) {
  switch (f) {
    case Factorization::christoffel:
      return "christoffel";
    case Factorization::alternative:
      return "alternative";
  }
  return "?";
}

Factorization parse_factorization(const std::string& name) {
  if (name == "christoffel") return Factorization::christoffel;
  if (name == "alternative") return Factorization::alternative;
  throw ArgumentError("factorization: unknown factorization '" + name +
                      "' (valid: christoffel, alternative)");
}

void alternative_coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                                 const VectorRef& qd) {
  // C' from dM/dq; it is linear in dM/dq and qd: on mimic joints C' = G^T C'_b(G qd) G
  eldyn::detail::run<detail::M, detail::dM, detail::C>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        detail::mass_matrix_and_derivatives(m, d, q);
        detail::assemble_alternative_coriolis(m, d, qd);
      },
      eldyn::detail::Q{q}, eldyn::detail::Qd{qd});
}

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                     Factorization f) {
  switch (f) {
    case Factorization::christoffel:
      return coriolis_matrix(model, data, q, qd);
    case Factorization::alternative:
      return alternative_coriolis_matrix(model, data, q, qd);
  }
  throw ArgumentError("factorization: not a Factorization (" + std::to_string(static_cast<int>(f)) +
                      ")");
}

}  // namespace eldyn::lagrange
