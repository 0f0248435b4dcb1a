// The steps of kinematics.cpp at the kinematics already in Data (private to the library: the
// textbook path runs them after one forward_kinematics). They check nothing.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::detail {

/// data.X_world, axis_world, com_world, I_world of every body at q.
void forward_kinematics(const Model& model, Data& data, const VectorRef& q);
/// data.Jv, data.Jw of every body. @pre forward_kinematics.
void com_jacobians(const Model& model, Data& data);
/// The geometric Jacobian of p_world fixed to `body` (6 x n). @pre forward_kinematics.
void point_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_world,
                    Eigen::Ref<Matrix6X> J);
/// The geometric Jacobian of a frame's origin in the reference frame rf (6 x n).
/// @pre forward_kinematics.
void frame_jacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> J,
                    ReferenceFrame rf);
/// dJ/dq_k of that Jacobian. @pre forward_kinematics.
void point_jacobian_derivative(const Model& model, const Data& data, int body,
                               const Eigen::Vector3d& p_world, int k, Eigen::Ref<Matrix6X> dJ);
/// dJ/dt of that Jacobian along qd. @pre forward_kinematics.
void point_jacobian_dot(const Model& model, const Data& data, int body,
                        const Eigen::Vector3d& p_world, const VectorRef& qd,
                        Eigen::Ref<Matrix6X> Jdot);
/// dJ/dt of a frame's Jacobian in rf along qd (uses data.J6). @pre forward_kinematics.
void frame_jacobian_dot(const Model& model, Data& data, int frame, const VectorRef& qd,
                        Eigen::Ref<Matrix6X> Jdot, ReferenceFrame rf);

}  // namespace eldyn::detail
