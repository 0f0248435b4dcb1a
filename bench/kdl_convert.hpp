// URDF -> KDL, after ROS kdl_parser (kdl_parser is not packaged by Debian), with the element
// conversions of tests/kdl/urdf_to_kdl.hpp (shared with the KDL cross-check). Each file is
// parsed with urdfdom and turned into a KDL::Tree, one segment per link, its frame the link
// frame. With a tip, the links welded (fixed joints only) to a link on the path root..tip but
// not on it (side branches, links below the tip) are lumped into the inertia of that path link
// (KDL::RigidBodyInertia transformation and addition), as eldyn's loader does with
// UrdfOptions::tips; the chain root..tip is then cut out with KDL::Tree::getChain. Without a tip
// the whole tree is kept as it is.
#pragma once

#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <kdl/tree.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "../tests/kdl/urdf_to_kdl.hpp"

namespace bench_kdl {

using eldyn_kdl::link_inertia;
using eldyn_kdl::to_kdl;

struct KdlModel {
  KDL::Tree tree;
  KDL::Chain chain;                      // root..tip (empty without a tip)
  std::vector<std::string> joint_names;  // movable joints: chain order, or tree q_nr order
};

inline KdlModel build_kdl(const std::string& path, const std::string& root,
                          const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  if (!urdf) throw std::runtime_error(path + ": urdfdom could not parse it");
  std::set<std::string> on_path;
  if (!tip.empty()) {
    if (!urdf->getLink(tip)) throw std::runtime_error(path + ": no link '" + tip + "'");
    for (urdf::LinkConstSharedPtr l = urdf->getLink(tip); l; l = l->getParent()) {
      on_path.insert(l->name);
      if (l->name == root) break;
    }
    if (!on_path.count(root)) throw std::runtime_error(path + ": '" + root + "' is not above tip");
  }
  const bool lump = !tip.empty();

  std::function<KDL::RigidBodyInertia(const urdf::Link&)> welded = [&](const urdf::Link& link) {
    KDL::RigidBodyInertia sum = KDL::RigidBodyInertia::Zero();
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      const urdf::Joint& joint = *child->parent_joint;
      if (on_path.count(child->name) || joint.type != urdf::Joint::FIXED) continue;
      sum = sum + to_kdl(joint.parent_to_joint_origin_transform) *
                      (link_inertia(*child) + welded(*child));
    }
    return sum;
  };

  KdlModel out{KDL::Tree(urdf->getRoot()->name), KDL::Chain(), {}};
  std::function<void(const urdf::Link&)> add_children = [&](const urdf::Link& link) {
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      const urdf::Joint& joint = *child->parent_joint;
      KDL::RigidBodyInertia I = link_inertia(*child);
      if (lump && on_path.count(child->name)) I = I + welded(*child);
      if (!out.tree.addSegment(KDL::Segment(child->name, to_kdl(joint),
                                            to_kdl(joint.parent_to_joint_origin_transform), I),
                               link.name))
        throw std::runtime_error(path + ": KDL::Tree::addSegment failed for " + child->name);
      add_children(*child);
    }
  };
  add_children(*urdf->getRoot());

  if (lump) {
    if (!out.tree.getChain(root, tip, out.chain))
      throw std::runtime_error(path + ": KDL::Tree::getChain(" + root + ", " + tip + ") failed");
    for (const KDL::Segment& seg : out.chain.segments)
      if (seg.getJoint().getType() != KDL::Joint::None)
        out.joint_names.push_back(seg.getJoint().getName());
  } else {
    out.joint_names.assign(out.tree.getNrOfJoints(), "");
    for (const auto& [name, element] : out.tree.getSegments()) {
      const KDL::Segment& seg = GetTreeElementSegment(element);
      if (seg.getJoint().getType() == KDL::Joint::None) continue;
      out.joint_names.at(GetTreeElementQNr(element)) = seg.getJoint().getName();
    }
  }
  return out;
}

}  // namespace bench_kdl
