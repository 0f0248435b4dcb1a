// Steps of the Euler-Lagrange derivation that assume forward_kinematics and com_jacobians
// have been computed for the current q (private to src/lagrange).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
#include <span>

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
/// out = sum of J^T [f; n] over the wrenches (checked), at the current kinematics.
void assemble_generalized_forces(const Model& model, Data& data,
                                 std::span<const ExternalWrench> wrenches,
                                 Eigen::Ref<Eigen::VectorXd> out);
/// forward_kinematics + com_jacobians (and the Data's model checked).
void kinematics(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::lagrange::detail
