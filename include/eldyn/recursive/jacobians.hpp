// All link Jacobians at once: the motion axis of every joint in the root frame (Featherstone,
// RBDA 2008, Sec. 3.1, the columns 0X_i S_i of the body Jacobians).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.J (6 x n): column j = [v_j; w_j], joint j's motion axis in the root frame, v_j the
/// velocity of the point at the root origin. O(n).
ELDYN_API void jacobians(const Model& model, Data& data, const VectorRef& q);

/// The geometric Jacobian [J_v; J_w] (6 x n) of the point p_world (root frame) fixed to
/// `body`, at q: column j = [v_j + w_j x p; w_j] for the joints j that support the body, 0
/// for the others. Computes data.J. O(n).
ELDYN_API void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                              const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J);

}  // namespace eldyn::recursive
