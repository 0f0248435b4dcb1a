// The composite-rigid-body algorithm (Featherstone, RBDA 2008, Table 6.2).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.M = M(q), full and symmetric, rotor inertia on the diagonal. O(n d), d the depth.
ELDYN_API void mass_matrix(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::recursive

namespace eldyn {

/// CRBA, the field's name for recursive::mass_matrix: data.M.
inline void crba(const Model& model, Data& data, const VectorRef& q) {
  recursive::mass_matrix(model, data, q);
}

}  // namespace eldyn
