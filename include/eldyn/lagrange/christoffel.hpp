// Christoffel symbols of the first kind, the Coriolis matrix and Mdot from the analytic dM/dq
// (Spong, Hutchinson & Vidyasagar 2006, Sec. 7.3):
//
//   c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k)
//   C_kj  = sum_i c_ijk qd_i,   Mdot = sum_k dM/dq_k qd_k = C + C^T
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.christoffel[k](i, j) = c_ijk, and data.dM, data.M. O(n^4).
ELDYN_API void christoffel(const Model& model, Data& data, const VectorRef& q);

/// data.C = C(q, qd) from the Christoffel symbols (and everything christoffel sets). O(n^4).
ELDYN_API void coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

/// data.Mdot = sum_k dM/dq_k qd_k (and data.dM, data.M). O(n^4).
ELDYN_API void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);

}  // namespace eldyn::lagrange
