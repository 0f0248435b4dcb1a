// The Eigen types of eldyn's interface.
//
// None of them is a fixed-size vectorizable Eigen type, so their layout does not depend on the
// SIMD flags a program is compiled with: a program built with -mavx2 and one built for plain
// x86-64 see the same structs as the library (which is built for several instruction sets).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace eldyn {

/// A rigid pose (rotation and translation): Eigen's Isometry3d without its alignment
/// requirement. Converts to and from Pose implicitly.
using Pose = Eigen::Transform<double, 3, Eigen::Isometry, Eigen::DontAlign>;

/// A read-only vector argument (q, qd, qdd, tau): any Eigen vector or contiguous block.
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

}  // namespace eldyn
