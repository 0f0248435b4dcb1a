// The joint calculation (Featherstone, RBDA 2008, Sec. 4.4 "jcalc"): the only place in eldyn's
// algorithms that looks at the joint type, for the recursive path (spatial and packed) and for
// the textbook path (the Jacobian columns of kinematics.cpp). In the recursive algorithms every
// joint frame is chosen so that the joint axis is its z axis (src/recursive/tree.hpp), so a
// revolute joint has S = [e_z; 0] and a prismatic joint S = [0; e_z]: each costs what its one
// axis costs.
#pragma once

#include <cmath>
#include <eldyn/model.hpp>

#include "packed.hpp"
#include "spatial.hpp"

namespace eldyn::joint {

using spatial::ArticulatedInertia;
using spatial::Force;
using spatial::Inertia;
using spatial::Motion;
using spatial::Transform;

/// Xup = XJ(q) Xtree, with sin q and cos q given (revolute). Revolute: XJ = rot_z(q), so
/// E = Rz(q)^T E_tree; prismatic: XJ = xlt(q e_z), so r = r_tree + q E_tree^T e_z.
inline void transform(JointType type, double q, double sin_q, double cos_q, const Transform& X_tree,
                      Transform& Xup) {
  if (type == JointType::revolute) {
    const Eigen::Matrix3d& E = X_tree.E;
    Xup.E.row(0) = cos_q * E.row(0) + sin_q * E.row(1);
    Xup.E.row(1) = cos_q * E.row(1) - sin_q * E.row(0);
    Xup.E.row(2) = E.row(2);
    Xup.r = X_tree.r;
  } else {
    Xup.E = X_tree.E;
    Xup.r = X_tree.r + q * X_tree.E.row(2).transpose();
  }
}

/// S x: the joint's motion for joint rate x.
inline Motion S_times(JointType type, double x) {
  Motion m;
  (type == JointType::revolute ? m.w : m.v).z() = x;
  return m;
}

/// S^T f: the component of a force along the joint.
inline double S_transpose(JointType type, const Force& f) {
  return type == JointType::revolute ? f.n.z() : f.f.z();
}

/// m x (S x): the velocity product of a motion with the joint motion.
inline Motion cross_S(JointType type, const Motion& m, double x) {
  // [w; v] x [e_z; 0] x = [w x e_z; v x e_z] x;  [w; v] x [0; e_z] x = [0; w x e_z] x
  const Eigen::Vector3d wz(m.w.y() * x, -m.w.x() * x, 0.0);
  if (type == JointType::revolute) return {wz, Eigen::Vector3d(m.v.y() * x, -m.v.x() * x, 0.0)};
  return {Eigen::Vector3d::Zero(), wz};
}

/// I S: the force column of a rigid-body inertia along the joint.
inline Force I_S(JointType type, const Inertia& I) {
  // I [e_z; 0] = [Ibar e_z; -h x e_z];  I [0; e_z] = [h x e_z; m e_z]
  const Eigen::Vector3d hz(I.h.y(), -I.h.x(), 0.0);
  if (type == JointType::revolute) return {I.Ibar.col(2), -hz};
  return {hz, Eigen::Vector3d(0, 0, I.m)};
}

/// IA S: the force column of an articulated inertia along the joint.
inline Force I_S(JointType type, const ArticulatedInertia& I) {
  if (type == JointType::revolute) return {I.A.col(2), I.B.row(2).transpose()};
  return {I.B.col(2), I.D.col(2)};
}

/// S: the joint's unit motion, [e_z; 0] (revolute) or [0; e_z] (prismatic).
inline Motion S(JointType type) {
  return S_times(type, 1.0);
}

/// AXB S for X = BXA (B the joint frame): the joint's unit motion expressed in frame A, e.g. in
/// the root frame with X = iX_0. With z = E^T e_z: revolute [z; r x z], prismatic [0; z].
inline Motion S_transformed_back(JointType type, const Transform& X) {
  const Eigen::Vector3d z = X.E.row(2).transpose();
  if (type == JointType::revolute) return {z, X.r.cross(z)};
  return {Eigen::Vector3d::Zero(), z};
}

// --- the textbook path (src/kinematics.cpp): with z the joint axis and o a point on it, both
//     in the root frame ---

/// The joint's motion X_J(q) in its own frame: a rotation by q about `axis` (revolute), a
/// translation by q along it (prismatic).
inline Pose joint_motion(JointType type, const Eigen::Vector3d& axis, double q) {
  Pose X = Pose::Identity();
  if (type == JointType::revolute)
    X.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  else
    X.translation() = axis * q;
  return X;
}

/// Angular velocity per unit joint rate, the angular column of a geometric Jacobian: z
/// (revolute), 0 (prismatic).
inline Eigen::Vector3d angular_rate(JointType type, const Eigen::Vector3d& z) {
  return type == JointType::revolute ? z : Eigen::Vector3d::Zero();
}

/// Velocity of the point p per unit joint rate, the linear column of a geometric Jacobian:
/// z x (p - o) (revolute), z (prismatic).
inline Eigen::Vector3d linear_rate(JointType type, const Eigen::Vector3d& z,
                                   const Eigen::Vector3d& o, const Eigen::Vector3d& p) {
  return type == JointType::revolute ? Eigen::Vector3d(z.cross(p - o)) : z;
}

// --- the same on packed vectors (packed.hpp), for the hot loops; in the namespace of the
//     translation unit's instruction set (isa.hpp) ---
inline namespace ELDYN_ISA {

/// Xup = XJ(q) Xtree, packed. Revolute: the rows of E = Rz(q)^T E_tree are [c r0 + s r1;
/// c r1 - s r0; r2], and each column [x, y, z] of E_tree becomes [c x + s y, c y - s x, z].
ELDYN_PACKED void transform(JointType type, double q, double sin_q, double cos_q,
                            const packed::Transform& X_tree, packed::Transform& Xup) {
  if (type == JointType::revolute) {
    Xup.row[0] = cos_q * X_tree.row[0] + sin_q * X_tree.row[1];
    Xup.row[1] = cos_q * X_tree.row[1] - sin_q * X_tree.row[0];
    Xup.row[2] = X_tree.row[2];
    const packed::Vec c{cos_q, cos_q, 1.0, 0.0}, s{sin_q, -sin_q, 0.0, 0.0};
    for (int k = 0; k < 3; ++k)
      Xup.col[k] = c * X_tree.col[k] + s * packed::shuffle<1, 0, 2, 3>(X_tree.col[k]);
    Xup.r = X_tree.r;
  } else {
    Xup = X_tree;
    Xup.r = X_tree.r + q * X_tree.row[2];  // r_tree + q E_tree^T e_z
  }
}

/// m += S x, packed.
ELDYN_PACKED void add_S_times(JointType type, double x, packed::Motion& m) {
  const packed::Vec ez{0.0, 0.0, x, 0.0};
  (type == JointType::revolute ? m.w : m.v) += ez;
}

/// S^T f, packed.
ELDYN_PACKED double S_transpose(JointType type, const packed::Force& f) {
  return type == JointType::revolute ? f.n[2] : f.f[2];
}

/// m x (S x), packed: with w x e_z = [w_y, -w_x, 0].
ELDYN_PACKED packed::Motion cross_S(JointType type, const packed::Motion& m, double x) {
  const packed::Vec sx{x, -x, 0.0, 0.0};
  const packed::Vec wz = sx * packed::shuffle<1, 0, 3, 3>(m.w);
  if (type == JointType::revolute) return {wz, sx * packed::shuffle<1, 0, 3, 3>(m.v)};
  return {packed::Vec{}, wz};
}

/// AXB S for X = BXA, packed: [z; r x z] (revolute), [0; z] (prismatic), z = E^T e_z.
ELDYN_PACKED packed::Motion S_transformed_back(JointType type, const packed::BackTransform& X) {
  const packed::Vec& z = X.row[2];
  if (type == JointType::revolute) return {z, packed::cross(X.r, z)};
  return {packed::Vec{}, z};
}

/// I S, packed: [Ibar e_z; -h x e_z] (revolute), [h x e_z; m e_z] (prismatic).
ELDYN_PACKED packed::Force I_S(JointType type, const packed::Inertia& I) {
  const packed::Vec hz = packed::Vec{1.0, -1.0, 0.0, 0.0} * packed::shuffle<1, 0, 3, 3>(I.h);
  if (type == JointType::revolute) return {I.Ibar[2], -hz};
  return {hz, packed::Vec{0.0, 0.0, I.m, 0.0}};
}

/// IA S, packed: column 2 (revolute) or 5 (prismatic) of the 6x6 matrix.
ELDYN_PACKED const packed::Force& I_S(JointType type, const packed::ArticulatedInertia& IA) {
  return IA.col[type == JointType::revolute ? 2 : 5];
}

}  // namespace ELDYN_ISA

}  // namespace eldyn::joint
