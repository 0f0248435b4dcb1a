// Christoffel symbols of the first kind from the analytic dM/dq (Spong, Hutchinson &
// Vidyasagar 2006, Sec. 7.3):
//
//   c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k)
//
// C and Mdot built from them: coriolis.hpp (included here too).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/lagrange/coriolis.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// data.christoffel[k](i, j) = c_ijk, and data.dM, data.M. O(n^4).
ELDYN_API void christoffel(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::lagrange
