// Every quantity of the Euler-Lagrange model at one state, on the recursive path: the
// counterpart of lagrange::compute_all.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.M (CRBA), data.g, data.C and data.Mdot = C + C^T (Echeandia & Wensing), data.christoffel
/// and data.tau_f at (q, qd). The same members as lagrange::compute_all fills, but for dM.
/// @warning O(N d^2): the Christoffel symbols dominate.
ELDYN_API void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

}  // namespace eldyn::recursive
