// Forward kinematics and Jacobians of a kinematic tree.
//
// Geometric Jacobians are 6 x n, rows [linear; angular], in the root frame: for a point x
// fixed to body b, [xdot; w_b] = J qd. Column k of joint k (k supports b):
//   revolute:  [z_k x (x - o_k); z_k]        prismatic: [z_k; 0]
// with z_k the joint axis and o_k the origin of body frame k, both in the root frame; columns
// of joints that do not support b are zero (Spong, Hutchinson & Vidyasagar 2006, Sec. 4.6).
// Every query takes the state it is for: no result depends on an earlier call.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <vector>

namespace eldyn {

/// Body poses X_world, axes z_i, centres of mass p_c,i and world inertias R_i I_i R_i^T at q.
ELDYN_API void forward_kinematics(const Model& model, Data& data, const VectorRef& q);

/// Pose of a frame in the root frame at q (computes forward_kinematics).
ELDYN_API Pose frame_pose(const Model& model, Data& data, const VectorRef& q, int frame);

/// The end effectors: the frames at the tips of the kinematic tree, in frame order. A leaf body
/// (no other body hangs from it) contributes the frames welded to it, or its own frame (the
/// frame of the link its joint moves, named as the body) when nothing is welded to it; frames on
/// the fixed root never move and are never tips. The model keeps each frame's body, not which
/// welded link hangs from which, so every frame welded to a leaf body is a tip, also one that
/// another welded frame hangs from (a standard DH table's last DH frame and its `tool` frame).
/// Panda: panda_link8; UR5: ee_link and tool0; a tree: the tips of every branch.
ELDYN_API std::vector<int> tip_frames(const Model& model);

/// Centre-of-mass Jacobians J_v,i and J_w,i of every body at q into data.Jv, data.Jw (computes
/// forward_kinematics). O(n^2).
ELDYN_API void com_jacobians(const Model& model, Data& data, const VectorRef& q);

/// Geometric Jacobian of the point p_world (root frame, at q) fixed to body `body` (computes
/// forward_kinematics). @param[out] J 6 x n.
ELDYN_API void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                              const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J);

/// Where a frame's velocity [v; w] = J qd is measured and in which axes (Pinocchio's names).
enum class ReferenceFrame {
  local_world_aligned,  ///< v of the frame's origin, v and w in the root frame's axes
  local,                ///< v of the frame's origin, v and w in the frame's own axes
  world,  ///< v of the point at the root origin moving with the frame (the spatial velocity)
};

/// Geometric Jacobian [J_v; J_w] (6 x n) of a frame at q (computes forward_kinematics), in the
/// reference frame `rf`; the columns of joints that do not move the frame are zero.
/// @param[out] J 6 x n.
ELDYN_API void frame_jacobian(const Model& model, Data& data, const VectorRef& q, int frame,
                              Eigen::Ref<Matrix6X> J,
                              ReferenceFrame rf = ReferenceFrame::local_world_aligned);

/// Partial derivative dJ/dq_k of the point Jacobian above, analytically:
///   k supports j: column j turns with joint k, d col_j = z_k x col_j (revolute k), 0 (prismatic);
///   j before k:   only the point moves, d col_j = [z_j x v_k; 0] (revolute j), 0 (prismatic).
/// At q (computes forward_kinematics). @param[out] dJ 6 x n.
ELDYN_API void point_jacobian_derivative(const Model& model, Data& data, const VectorRef& q,
                                         int body, const Eigen::Vector3d& p_world, int k,
                                         Eigen::Ref<Matrix6X> dJ);

/// Time derivative Jdot = sum_k dJ/dq_k qd_k of the point Jacobian at (q, qd) (computes
/// forward_kinematics). @param[out] Jdot 6 x n. O(n^2).
ELDYN_API void point_jacobian_dot(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, int body, const Eigen::Vector3d& p_world,
                                  Eigen::Ref<Matrix6X> Jdot);

/// Time derivative dJ/dt at (q, qd) of frame_jacobian's J in the reference frame rf (computes
/// forward_kinematics): the term of the frame's acceleration xdd = J qdd + Jdot qd. O(n^2).
/// @param[out] Jdot 6 x n.
ELDYN_API void frame_jacobian_dot(const Model& model, Data& data, const VectorRef& q,
                                  const VectorRef& qd, int frame, Eigen::Ref<Matrix6X> Jdot,
                                  ReferenceFrame rf = ReferenceFrame::local_world_aligned);

}  // namespace eldyn
