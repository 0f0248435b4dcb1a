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
/// out = dJdot/dq_k = sum_i qd_i d^2 J/dq_i dq_k (6 x n) of the point Jacobian [Jv; Jw] of a
/// point fixed to `body`, from J and its rate Jdot along qd (second_derivatives.cpp).
void point_jacobian_dot_derivative(const Model& model, int body, int k, const Matrix3X& Jv,
                                   const Matrix3X& Jw, const Matrix6X& Jdot,
                                   Eigen::Ref<Matrix6X> out);
/// out += d(C qd)/dq + d^2 P/dq^2 (n x n) from the centre-of-mass Jacobians and their
/// derivatives, at fixed qd. @pre kinematics.
void add_coriolis_and_gravity_derivatives(const Model& model, Data& data, const VectorRef& qd,
                                          Eigen::MatrixXd& out);
/// data.dtau_dq, dtau_dqd from M, dM, C at (q, qd) and the kinematics (derivatives.cpp).
/// @pre all_terms.
void assemble_inverse_dynamics_derivatives(const Model& model, Data& data, const VectorRef& qd,
                                           const VectorRef& qdd,
                                           std::span<const ExternalWrench> wrenches);
/// all_terms and data.qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f), data.llt M's Cholesky
/// factor; NumericalError when M is not positive definite (checks nothing else).
void forward_dynamics_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& tau, std::span<const ExternalWrench> wrenches);
/// forward_kinematics + com_jacobians (checks nothing).
void kinematics(const Model& model, Data& data, const VectorRef& q);
/// kinematics, data.M and data.dM (checks nothing).
void mass_matrix_and_derivatives(const Model& model, Data& data, const VectorRef& q);
/// M, dM, c_ijk, C, Mdot, g, tau_f at (q, qd), the kinematics computed once (checks nothing).
void all_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
/// all_terms and data.tau = M qdd + C qd + g + tau_f - sum J^T F (checks nothing).
void inverse_dynamics_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, std::span<const ExternalWrench> wrenches);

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
using dtau_dq = eldyn::detail::Matrix<&Data::dtau_dq>;
using dtau_dqd = eldyn::detail::Matrix<&Data::dtau_dqd>;

}  // namespace eldyn::lagrange::detail
