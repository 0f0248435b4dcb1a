// The pieces of the page's data (private to viewer/cpp): JSON of the bodies, the poses and the
// curves, each in its own file.
#pragma once

#include <nlohmann/json.hpp>

#include "view.hpp"

namespace eldyn::view::detail {

using Json = nlohmann::ordered_json;

/// [x, y, z, qx, qy, qz, qw] of a pose, appended to `out` (the page's pose layout, 7 numbers).
template <class T>
void append_pose(std::vector<T>& out, const Pose& X) {
  const Eigen::Quaterniond Q(X.rotation());
  for (double v :
       {X.translation().x(), X.translation().y(), X.translation().z(), Q.x(), Q.y(), Q.z(), Q.w()})
    out.push_back(static_cast<T>(v));
}

/// A pose as a JSON list of 7 numbers.
Json pose_json(const Pose& X);

/// The bodies: name, joint, type, parent, axis (body frame), mass, centre of mass, the
/// principal axes' pose at the centre of mass, the equivalent-inertia box's half-sides and
/// ellipsoid's semi-axes along them (page_bodies.cpp).
Json bodies_json(const Model& model);

/// The joint sliders' grid (page_poses.cpp): each coordinate's range in `steps` values and, for
/// each body, its joint transform X_parent,body (eldyn's forward kinematics) at each value of its
/// coordinate, float32 (nb x steps x 7) in base64.
Json sliders_json(const Model& model, int steps);

/// The run's samples (page_poses.cpp): t and the CSV's q exactly (float64), every body's world
/// pose by eldyn's forward kinematics at each sample (float32, samples x nb x 7), and the curves
/// (page_curves.cpp).
Json run_json(const Model& model, const Run& run);

/// The columns of the run as curves (float32 each, base64) and their charts: positions against
/// their references, velocities, torques, energies, the Lyapunov function, the rest
/// (page_curves.cpp).
void add_curves(Json& j, const Model& model, const Run& run);

}  // namespace eldyn::view::detail
