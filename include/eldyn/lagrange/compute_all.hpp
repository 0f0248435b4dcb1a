// Every quantity of the Euler-Lagrange model at one state, on the textbook path: the
// counterpart of recursive::compute_all.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// M, dM, christoffel, C, Mdot, g and tau_f at (q, qd), kinematics computed once.
ELDYN_API void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

}  // namespace eldyn::lagrange
