// Christoffel symbols of the first kind from dM/dq (Spong 2006, Sec. 7.3).
#include <eldyn/error.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>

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

}  // namespace detail

using eldyn::detail::Q;

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  // c_ijk from dM/dq
  eldyn::detail::run<detail::M, detail::dM, detail::Christoffel>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        detail::mass_matrix_and_derivatives(m, d, q);
        detail::assemble_christoffel(m, d);
      },
      Q{q});
}

}  // namespace eldyn::lagrange
