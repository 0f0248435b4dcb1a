// URDF -> KDL, after ROS kdl_parser (kdl_parser.cpp: toKdl), shared by the KDL cross-check
// (tests/kdl/test_kdl.cpp) and the KDL benchmark (bench/kdl_convert.hpp). kdl_parser is not
// packaged by Debian, so its element conversions are re-written here.
#pragma once

#include <urdf_parser/urdf_parser.h>

#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <stdexcept>
#include <string>

namespace eldyn_kdl {

inline KDL::Vector to_kdl(const urdf::Vector3& v) {
  return KDL::Vector(v.x, v.y, v.z);
}

// urdfdom stores <origin rpy> as a unit quaternion (set from fixed-axis roll-pitch-yaw,
// R = Rz(yaw) Ry(pitch) Rx(roll) = KDL::Rotation::RPY); kdl_parser converts that quaternion,
// which avoids going back through getRPY (ill-conditioned at pitch = +-pi/2, Sawyer right_j1).
inline KDL::Rotation to_kdl(const urdf::Rotation& r) {
  return KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w);
}

inline KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(to_kdl(p.rotation), to_kdl(p.position));
}

// The joint sits at the child link frame's origin (joint origin = child link frame in the parent
// link frame); its axis is given in the child frame, KDL wants it in the parent frame.
inline KDL::Joint to_kdl(const urdf::Joint& joint) {
  const KDL::Frame F_parent_joint = to_kdl(joint.parent_to_joint_origin_transform);
  // a mimic joint is an ordinary joint for KDL (as in kdl_parser); the cases cut chains that
  // leave the mimic fingers out
  switch (joint.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(joint.name, KDL::Joint::None);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, F_parent_joint.p, F_parent_joint.M * to_kdl(joint.axis),
                        KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, F_parent_joint.p, F_parent_joint.M * to_kdl(joint.axis),
                        KDL::Joint::TransAxis);
    default:
      throw std::runtime_error("joint '" + joint.name + "': type not supported by the converter");
  }
}

// <inertial>: mass, COM = origin xyz and the tensor about the COM in the axes rotated by the
// origin rpy. KDL::RigidBodyInertia(m, c, Ic) takes Ic about the COM in the link axes (and
// stores it about the link origin), so rotate the tensor first (rotating a zero-mass body).
inline KDL::RigidBodyInertia to_kdl(const urdf::Inertial& in) {
  const KDL::Frame origin = to_kdl(in.origin);
  const KDL::RotationalInertia I_inertial_axes(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  const KDL::RigidBodyInertia rotated =
      origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), I_inertial_axes);
  return KDL::RigidBodyInertia(in.mass, origin.p, rotated.getRotationalInertia());
}

inline KDL::RigidBodyInertia link_inertia(const urdf::Link& link) {
  return link.inertial ? to_kdl(*link.inertial) : KDL::RigidBodyInertia::Zero();
}

}  // namespace eldyn_kdl
