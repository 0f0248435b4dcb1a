// Models with mimic joints: every algorithm computed on the full model (every joint a
// coordinate) at q_bodies = G q + b, qd_bodies = G qd, qdd_bodies = G qdd, then reduced to the
// coordinates (model.hpp):
//   vectors (tau, g, C qd, ...)   v = G^T v_bodies
//   matrices (M, C, Mdot)         X = G^T X_bodies G
//   tensors (dM/dq, c_ijk)        T[k](i, j) = sum over the bodies a, b, c of the coordinates
//                                 i, j, k of G_ai G_bj G_ck T_bodies[c](a, b)
//   Jacobians                     J = J_bodies G
// Forward dynamics solves the reduced M qdd = tau - G^T (C qd + g - J^T F)_bodies by Cholesky
// (ABA has no form for coupled joints). G has one nonzero per row (Coupling::gain at column
// Coupling::coordinate): every reduction is a scatter, O(size of the full quantity), and none
// allocates.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/wrench.hpp>
#include <span>

namespace eldyn::detail {

/// The full model's workspace and the expanded state.
struct MimicWork {
  explicit MimicWork(const Model& model);
  Data full;            ///< the full model's Data
  Eigen::VectorXd q;    ///< (nb) G q + b
  Eigen::VectorXd qd;   ///< (nb) G qd
  Eigen::VectorXd qdd;  ///< (nb) G qdd
  Eigen::VectorXd v;    ///< (nb) scratch
  Matrix6X J, dJ;       ///< (6 x nb) scratch Jacobians
};

}  // namespace eldyn::detail

namespace eldyn::mimic {

namespace recursive {
void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches);
void gravity(const Model& model, Data& data, const VectorRef& q);
void coriolis_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void mass_matrix(const Model& model, Data& data, const VectorRef& q);
void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches);
void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q);
void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void coriolis_transpose_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd);
void christoffel(const Model& model, Data& data, const VectorRef& q);
void jacobians(const Model& model, Data& data, const VectorRef& q);
void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                    const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J);
}  // namespace recursive

namespace lagrange {
void mass_matrix(const Model& model, Data& data, const VectorRef& q);
void mass_matrix_derivatives(const Model& model, Data& data, const VectorRef& q);
void christoffel(const Model& model, Data& data, const VectorRef& q);
void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void alternative_coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                                 const VectorRef& qd);
void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void gravity(const Model& model, Data& data, const VectorRef& q);
double potential_energy(const Model& model, Data& data, const VectorRef& q);
double kinetic_energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void generalized_forces(const Model& model, Data& data, const VectorRef& q,
                        std::span<const ExternalWrench> wrenches, Eigen::Ref<Eigen::VectorXd> out);
void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);
void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches);
void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches);
}  // namespace lagrange

void forward_kinematics(const Model& model, Data& data, const VectorRef& q);
void com_jacobians(const Model& model, Data& data, const VectorRef& q);
void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                    const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J);
void frame_jacobian(const Model& model, Data& data, const VectorRef& q, int frame,
                    Eigen::Ref<Matrix6X> J, ReferenceFrame rf);
void point_jacobian_derivative(const Model& model, Data& data, const VectorRef& q, int body,
                               const Eigen::Vector3d& p_world, int k, Eigen::Ref<Matrix6X> dJ);
void point_jacobian_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                        int body, const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> Jdot);
/// tau_f = G^T tau_f,bodies(G qd): each joint's friction at its own rate.
void friction_torque(const Model& model, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau_f);

}  // namespace eldyn::mimic
