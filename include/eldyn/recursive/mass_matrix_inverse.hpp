// The inverse of the joint-space inertia matrix without forming M, by the articulated-body
// recursions run on unit joint torques (Carpentier, "Analytical inverse of the joint space
// inertia matrix", 2018; Featherstone, RBDA 2008, Table 7.1 with v = 0, g = 0).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.Minv = M(q)^-1, full and symmetric, rotor inertia included. O(n^2). NumericalError
/// when M(q) is not positive definite at q, naming the joint (as forward_dynamics).
ELDYN_API void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::recursive
