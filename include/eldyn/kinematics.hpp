// Forward kinematics and Jacobians of a kinematic tree.
//
// Geometric Jacobians are 6 x n, rows [linear; angular], in the root frame: for a point x
// fixed to body b, [xdot; w_b] = J qd. Column k of joint k (k supports b):
//   revolute:  [z_k x (x - o_k); z_k]        prismatic: [z_k; 0]
// with z_k the joint axis and o_k the origin of body frame k, both in the root frame; columns
// of joints that do not support b are zero (Spong, Hutchinson & Vidyasagar 2006, Sec. 4.6).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/model.hpp>

namespace eldyn {

/// Body poses X_world, axes z_i, centres of mass p_c,i and world inertias R_i I_i R_i^T at q.
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose of a frame in the root frame. @pre forward_kinematics.
Eigen::Isometry3d frame_pose(const Model& model, const Data& data, int frame);

/// Centre-of-mass Jacobians J_v,i and J_w,i of every body into data.Jv, data.Jw.
/// @pre forward_kinematics. O(n^2).
void com_jacobians(const Model& model, Data& data);

/// Geometric Jacobian of the point p_world (root frame) fixed to body `body`.
/// @pre forward_kinematics. @param[out] J 6 x n.
void point_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_world,
                    Eigen::Ref<Matrix6X> J);

/// Geometric Jacobian of a frame's origin (see point_jacobian). @pre forward_kinematics.
void frame_jacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> J);

/// Partial derivative dJ/dq_k of the point Jacobian above, analytically:
///   k supports j: column j turns with joint k, d col_j = z_k x col_j (revolute k), 0 (prismatic);
///   j before k:   only the point moves, d col_j = [z_j x v_k; 0] (revolute j), 0 (prismatic).
/// @pre forward_kinematics. @param[out] dJ 6 x n.
void point_jacobian_derivative(const Model& model, const Data& data, int body,
                               const Eigen::Vector3d& p_world, int k, Eigen::Ref<Matrix6X> dJ);

/// Time derivative Jdot = sum_k dJ/dq_k qd_k of the point Jacobian. @pre forward_kinematics.
/// @param[out] Jdot 6 x n. O(n^2).
void point_jacobian_dot(const Model& model, const Data& data, int body,
                        const Eigen::Vector3d& p_world, const Eigen::Ref<const Eigen::VectorXd>& qd,
                        Eigen::Ref<Matrix6X> Jdot);

}  // namespace eldyn
