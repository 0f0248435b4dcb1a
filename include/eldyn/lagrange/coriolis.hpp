// The Coriolis matrix and Mdot from the Christoffel symbols and dM/dq (Spong, Hutchinson &
// Vidyasagar 2006, Sec. 7.3):
//
//   C_kj = sum_i c_ijk qd_i,   Mdot = sum_k dM/dq_k qd_k = C + C^T
//
// The other factorization of C: factorization.hpp.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.C = C(q, qd) from the Christoffel symbols (and data.christoffel, data.dM, data.M).
/// O(n^4).
ELDYN_API void coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

/// data.Mdot = sum_k dM/dq_k qd_k (and data.dM, data.M). O(n^4).
ELDYN_API void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

}  // namespace eldyn::lagrange
