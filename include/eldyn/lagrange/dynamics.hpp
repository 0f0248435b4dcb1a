// The Euler-Lagrange equations of motion, derived the textbook way (Spong, Hutchinson &
// Vidyasagar, "Robot Modeling and Control", 2006, Ch. 7; docs/theory.md maps each step to a
// function):
//
//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau + sum_i J_i^T F_i
//
// The reference path, O(n^3)-O(n^4): the recursive algorithms are checked against it.
// Every function takes the state, recomputes what it needs and writes into Data; none
// allocates. Arguments are checked (ArgumentError).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::lagrange {

/// out = sum_w J_w^T [f_w; n_w] at q, J_w the geometric Jacobian of wrench w's point (n).
ELDYN_API void generalized_forces(const Model& model, Data& data, const VectorRef& q,
                                  std::span<const ExternalWrench> wrenches,
                                  Eigen::Ref<Eigen::VectorXd> out);

/// data.tau = M qdd + C qd + g + tau_f(qd) - sum J^T F. Sets M, dM, christoffel, C, g, tau_f.
ELDYN_API void inverse_dynamics(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& qdd,
                                std::span<const ExternalWrench> wrenches = {});

/// data.qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)), by Cholesky of M. Throws
/// NumericalError when M(q) is not positive definite.
ELDYN_API void forward_dynamics(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& tau,
                                std::span<const ExternalWrench> wrenches = {});

/// M, dM, christoffel, C, Mdot, g and tau_f at (q, qd), kinematics computed once.
ELDYN_API void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

}  // namespace eldyn::lagrange
