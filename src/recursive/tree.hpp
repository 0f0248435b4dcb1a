// The model as the recursive algorithms see it (Featherstone's model structure), private to the
// library: each joint frame is rotated about its origin by R_align so that the joint axis is
// its z axis, and the constant spatial quantities are stored packed (packed.hpp) for the hot
// loops. Built once by ModelBuilder (build_tree), shared by every copy of the Model, read by
// every kernel variant (its layout does not depend on the instruction set).
// Arrays of n, in q order (parent(i) < i).
#pragma once

#include <eldyn/model.hpp>
#include <vector>

#include "../algebra/packed.hpp"

namespace eldyn::detail {

struct Tree {
  int n = 0;                          ///< number of joints
  std::vector<int> parent;            ///< parent body, -1 for the root (n)
  std::vector<int> subtree_end;       ///< body i's subtree is the bodies [i, subtree_end) (n)
  std::vector<JointType> type;        ///< joint type (n)
  std::vector<double> rotor_inertia;  ///< reflected rotor inertia G^2 Jm (n)
  std::vector<Friction> friction;     ///< joint friction (n)
  bool has_joint_terms = false;       ///< some joint has rotor inertia or friction
  bool single_chain = true;           ///< parent(i) = i - 1 for every i
  std::vector<packed::Transform>
      X_tree;                      ///< parent aligned frame -> aligned joint frame, q = 0 (n)
  std::vector<packed::Inertia> I;  ///< spatial inertia in the aligned joint frame (n)
  /// I as a 6-column articulated inertia, where ABA and M^-1 start (n)
  std::vector<packed::ArticulatedInertia> I_articulated_start;
  /// body frame -> aligned joint frame: the rotation R_align^T, r = 0 (n)
  std::vector<packed::Transform> X_align;
};

/// The tree of these bodies (depth-first order).
Tree build_tree(const std::vector<Body>& bodies);

}  // namespace eldyn::detail
