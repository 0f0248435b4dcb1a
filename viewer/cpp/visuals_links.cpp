// The links of a model without visual geometry (a DH table, a URDF without <visual>): a
// cylinder from each body's parent frame to the body's frame (at q = 0, in the parent's frame)
// and from a body's frame to each frame welded to it (a tool), and each joint as a short, wider
// cylinder along its axis through its body frame's origin.
#include <Eigen/Geometry>
#include <algorithm>

#include "view.hpp"

namespace eldyn::view {
namespace {

// a cylinder of radius r from a to b (in the frame of `body`); none when a and b coincide
void segment(Geometry& g, int body, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
             const Eigen::Vector4d& colour) {
  const Eigen::Vector3d d = b - a;
  if (d.norm() < 1e-9) return;
  Visual v;
  v.body = body, v.type = "cylinder", v.size = {r, d.norm()}, v.color = colour;
  v.pose.translation() = (a + b) / 2;
  v.pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  g.visuals.push_back(v);
}

// a light grey link, a coloured joint
const Eigen::Vector4d kLink(0.75, 0.76, 0.78, 1), kJoint(0.25, 0.45, 0.8, 1);

}  // namespace

double length_scale(const Model& model) {
  Data data(model);
  forward_kinematics(model, data, Eigen::VectorXd::Zero(model.n()));
  double L = 0.2;
  for (const Frame& f : model.frames()) {
    const Pose X =
        f.body < 0 ? Pose(f.pose) : Pose(data.X_world[static_cast<size_t>(f.body)] * Pose(f.pose));
    L = std::max(L, X.translation().norm());
  }
  return L;
}

Geometry link_geometry(const Model& model) {
  Geometry g;
  const double r = 0.025 * length_scale(model);
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    // the link from the parent's frame to this body's frame, in the parent's frame
    segment(g, b.parent, Eigen::Vector3d::Zero(), b.placement.translation(), r, kLink);
    // the joint: along its axis, through the body frame's origin
    segment(g, i, -1.5 * r * b.axis, 1.5 * r * b.axis, 1.6 * r, kJoint);
  }
  // frames welded to a body away from its origin (tools, DH frames)
  for (const Frame& f : model.frames())
    if (f.body >= 0)
      segment(g, f.body, Eigen::Vector3d::Zero(), f.pose.translation(), 0.6 * r, kLink);
  return g;
}

}  // namespace eldyn::view
