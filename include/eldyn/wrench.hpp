// External wrenches: forces and moments applied to the robot's links.
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/types.hpp>
#include <span>

namespace eldyn {

/// A wrench applied at a point of a body: force f and moment n, in the root frame, acting at
/// the point `point` given in the body frame. Its generalized force is J^T [f; n] with J the
/// point's geometric Jacobian.
struct ExternalWrench {
  int body = 0;                                      ///< body index, 0 <= body < n
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< m, in body frame
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, root frame
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< N m, root frame
};

class Model;

/// Throws ArgumentError naming the first bad wrench: "wrenches[2].body: expected an index in
/// [0, 7), got 9", "wrenches[0].force: not a finite vector".
ELDYN_API void check_wrenches(const Model& model, std::span<const ExternalWrench> wrenches);

}  // namespace eldyn
