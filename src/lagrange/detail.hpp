// Steps of the Euler-Lagrange derivation that assume forward_kinematics and com_jacobians
// have been computed for the current q (private to src/lagrange).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

#include "../front_door.hpp"
#include "../kinematics_detail.hpp"

namespace eldyn::lagrange::detail {

/// data.M from the centre-of-mass Jacobians.
void assemble_mass_matrix(const Model& model, Data& data);
/// data.dM[k] from the Jacobians and their analytic derivatives.
void assemble_mass_matrix_derivatives(const Model& model, Data& data);
/// data.christoffel from data.dM.
void assemble_christoffel(const Model& model, Data& data);
/// data.C from data.christoffel.
void assemble_coriolis(const Model& model, Data& data, const VectorRef& qd);
/// data.C = C', the alternative factorization (factorization.hpp), from data.dM.
void assemble_alternative_coriolis(const Model& model, Data& data, const VectorRef& qd);
/// data.Mdot from data.dM.
void assemble_mass_matrix_dot(const Model& model, Data& data, const VectorRef& qd);
/// data.g from the Jacobians.
void assemble_gravity(const Model& model, Data& data);
/// out = sum of J^T [f; n] over the wrenches, at the current kinematics.
void assemble_generalized_forces(const Model& model, Data& data,
                                 std::span<const ExternalWrench> wrenches,
                                 Eigen::Ref<Eigen::VectorXd> out);
/// forward_kinematics + com_jacobians (checks nothing).
void kinematics(const Model& model, Data& data, const VectorRef& q);
/// kinematics, data.M and data.dM (checks nothing).
void mass_matrix_and_derivatives(const Model& model, Data& data, const VectorRef& q);
/// M, dM, c_ijk, C, Mdot, g, tau_f at (q, qd), the kinematics computed once (checks nothing).
void all_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

// The Data members the textbook path writes, by kind (front_door.hpp)
using M = eldyn::detail::Matrix<&Data::M>;
using dM = eldyn::detail::Tensor<&Data::dM, &Data::reserve_mass_matrix_derivatives>;
using Christoffel = eldyn::detail::Tensor<&Data::christoffel, &Data::reserve_christoffel>;
using C = eldyn::detail::Matrix<&Data::C>;
using Mdot = eldyn::detail::Matrix<&Data::Mdot>;
using g = eldyn::detail::Vector<&Data::g>;
using tau_f = eldyn::detail::Vector<&Data::tau_f>;
using tau = eldyn::detail::Vector<&Data::tau>;
using p = eldyn::detail::Vector<&Data::p>;

}  // namespace eldyn::lagrange::detail
