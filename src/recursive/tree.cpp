// The recursive algorithms' form of a model (tree.hpp).
#include "tree.hpp"

#include <algorithm>

#include "../algebra/packed_convert.hpp"
#include "../algebra/spatial.hpp"

namespace eldyn::detail {
namespace {

// A rotation R with R e_z = axis; exact for coordinate axes.
Eigen::Matrix3d aligning_rotation(const Eigen::Vector3d& axis) {
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(least);
  const Eigen::Vector3d x = (e - e.dot(axis) * axis).normalized();
  Eigen::Matrix3d R;
  R << x, axis.cross(x), axis;
  return R;
}

// body i's subtree is [i, subtree_end[i]) in depth-first order
std::vector<int> subtree_ends(const std::vector<int>& parent) {
  std::vector<int> end(parent.size());
  for (size_t i = parent.size(); i-- > 0;) {
    end[i] = std::max(end[i], static_cast<int>(i) + 1);
    if (parent[i] >= 0)
      end[static_cast<size_t>(parent[i])] = std::max(end[static_cast<size_t>(parent[i])], end[i]);
  }
  return end;
}

}  // namespace

Tree build_tree(const std::vector<Body>& bodies) {
  Tree t;
  t.n = static_cast<int>(bodies.size());
  std::vector<Eigen::Matrix3d> R_align;  // aligned frame in body frame: R_align e_z = axis
  for (const Body& b : bodies) {
    const Eigen::Matrix3d Rc = aligning_rotation(b.axis);
    const Eigen::Matrix3d Rp =
        b.parent < 0 ? Eigen::Matrix3d::Identity() : R_align[static_cast<size_t>(b.parent)];
    R_align.push_back(Rc);
    // pose of the aligned joint frame in the parent's aligned frame: Rp^T placement Rc
    spatial::Transform X;
    X.E = (Rp.transpose() * b.placement.linear() * Rc).transpose();
    X.r = Rp.transpose() * b.placement.translation();
    const spatial::Inertia I = spatial::Inertia::from_com(
        b.inertia.mass, Rc.transpose() * b.inertia.com, Rc.transpose() * b.inertia.inertia * Rc);
    t.parent.push_back(b.parent);
    t.type.push_back(b.joint_type);
    t.rotor_inertia.push_back(b.rotor_inertia);
    t.friction.push_back(b.friction);
    t.has_joint_terms = t.has_joint_terms || b.rotor_inertia != 0 || !b.friction.is_zero();
    t.single_chain = t.single_chain && b.parent == static_cast<int>(t.parent.size()) - 2;
    t.X_tree.push_back(packed::load(X));
    t.I.push_back(packed::load(I));
    t.I_articulated_start.push_back(packed::as_articulated(t.I.back()));
    t.X_align.push_back(packed::load(spatial::Transform{Rc.transpose(), Eigen::Vector3d::Zero()}));
  }
  t.subtree_end = subtree_ends(t.parent);
  return t;
}

}  // namespace eldyn::detail
