// URDF -> KDL, after ROS kdl_parser (kdl_parser.cpp: toKdl), shared by the KDL cross-check
// (tests/kdl/test_kdl.cpp) and the KDL benchmark (bench/kdl_convert.hpp). kdl_parser is not
// packaged by Debian, so its element conversions are re-written here.
#pragma once

#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <kdl/tree.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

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

/// A KDL chain of a URDF and what eldyn needs to compare with it.
struct KdlModel {
  KDL::Chain chain;
  std::vector<std::string> joint_names;  // movable joints, chain order
  std::vector<double> lower, upper;      // sampling range of each joint
  std::vector<std::string> lumped;       // "child -> path link" for every welded off-path link
};

/// The KDL chain root..tip of a URDF, cut out of kdl_parser's tree, each path link carrying the
/// links welded to it off the path (fixed joints only), as eldyn's UrdfOptions::tips lumps them;
/// the sampling range of each joint. `path` names the file in the messages.
inline KdlModel build_kdl_chain(const urdf::ModelInterface& model, const std::string& root,
                                const std::string& tip, const std::string& path) {
  const urdf::ModelInterface* urdf = &model;
  if (!urdf->getLink(tip)) throw std::runtime_error(path + ": no link '" + tip + "'");

  // The links on the path root..tip.
  std::set<std::string> on_path;
  for (urdf::LinkConstSharedPtr l = urdf->getLink(tip); l; l = l->getParent()) {
    on_path.insert(l->name);
    if (l->name == root) break;
  }
  if (!on_path.count(root)) throw std::runtime_error(path + ": '" + root + "' is not above tip");

  KdlModel out;
  // Everything welded (fixed joints only) below `link`, in link's frame, skipping path links.
  std::function<KDL::RigidBodyInertia(const urdf::Link&, const std::string&)> welded =
      [&](const urdf::Link& link, const std::string& into) {
        KDL::RigidBodyInertia sum = KDL::RigidBodyInertia::Zero();
        for (const urdf::LinkSharedPtr& child : link.child_links) {
          const urdf::Joint& joint = *child->parent_joint;
          if (on_path.count(child->name) || joint.type != urdf::Joint::FIXED) continue;
          out.lumped.push_back(child->name + " -> " + into);
          sum = sum + to_kdl(joint.parent_to_joint_origin_transform) *
                          (link_inertia(*child) + welded(*child, into));
        }
        return sum;
      };

  // kdl_parser's tree: one segment per link below the root, its frame = the link frame,
  // its inertia the link's; path links carry their welded off-path links too.
  KDL::Tree tree(urdf->getRoot()->name);
  std::function<void(const urdf::Link&)> add_children = [&](const urdf::Link& link) {
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      const urdf::Joint& joint = *child->parent_joint;
      KDL::RigidBodyInertia I = link_inertia(*child);
      if (on_path.count(child->name)) I = I + welded(*child, child->name);
      if (!tree.addSegment(KDL::Segment(child->name, to_kdl(joint),
                                        to_kdl(joint.parent_to_joint_origin_transform), I),
                           link.name))
        throw std::runtime_error(path + ": KDL::Tree::addSegment failed for " + child->name);
      add_children(*child);
    }
  };
  add_children(*urdf->getRoot());
  if (!tree.getChain(root, tip, out.chain))
    throw std::runtime_error(path + ": KDL::Tree::getChain(" + root + ", " + tip + ") failed");

  for (const KDL::Segment& seg : out.chain.segments) {
    if (seg.getJoint().getType() == KDL::Joint::None) continue;
    const std::string& name = seg.getJoint().getName();
    const urdf::JointConstSharedPtr joint = urdf->getJoint(name);
    out.joint_names.push_back(name);
    const bool limited = joint->type != urdf::Joint::CONTINUOUS && joint->limits &&
                         joint->limits->lower < joint->limits->upper;
    out.lower.push_back(limited ? joint->limits->lower : -3.14159265358979323846);
    out.upper.push_back(limited ? joint->limits->upper : 3.14159265358979323846);
  }
  return out;
}

}  // namespace eldyn_kdl
