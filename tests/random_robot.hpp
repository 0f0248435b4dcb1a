// Seeded generator of random kinematic trees for property tests: random axes, placements and
// physical inertias; revolute, prismatic and fixed joints; chains and branches; rotor inertia
// and friction.
#pragma once

#include <eldyn/identities.hpp>
#include <eldyn/model_builder.hpp>
#include <random>
#include <string>

namespace eldyn::testing {

struct RandomRobotOptions {
  int min_joints = 1, max_joints = 10;
  double branch_probability = 0.3;  ///< chance a link's parent is not the previous link
  double prismatic_probability = 0.25;
  double fixed_probability = 0.2;  ///< chance of an extra fixed link after each moving one
  bool rotor_and_friction = true;
};

inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> N(0, 1);
  // drawn in a fixed order (z, y, x, w: the order g++ evaluated the arguments of Q(w, x, y, z)
  // in): the order of a call's arguments is unspecified, and clang's differs
  const double z = N(rng), y = N(rng), x = N(rng), w = N(rng);
  Eigen::Quaterniond Q(w, x, y, z);
  return Q.normalized().toRotationMatrix();
}

inline Eigen::Vector3d random_vector(std::mt19937_64& rng, double half_range) {
  std::uniform_real_distribution<double> U(-half_range, half_range);
  return {U(rng), U(rng), U(rng)};
}

/// A physical inertia: principal moments satisfying the triangle inequality, random axes.
inline RigidInertia random_inertia(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  const double a = 0.01 + 0.5 * U(rng), b = 0.01 + 0.5 * U(rng);
  const double c = std::abs(a - b) + U(rng) * (a + b - std::abs(a - b));
  const Eigen::Matrix3d R = random_rotation(rng);
  return {0.1 + 5 * U(rng), random_vector(rng, 0.3),
          R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose()};
}

inline Eigen::Isometry3d random_pose(std::mt19937_64& rng) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = random_rotation(rng);
  X.translation() = random_vector(rng, 0.5);
  return X;
}

// prefix + number; written with += because g++ 12 -O3 warns falsely (-Wrestrict, GCC bug 105651)
// on "literal" + std::string
inline std::string numbered(const char* prefix, int i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

inline Model random_robot(std::mt19937_64& rng, const RandomRobotOptions& opt = {}) {
  std::uniform_real_distribution<double> U(0, 1);
  std::uniform_int_distribution<int> count(opt.min_joints, opt.max_joints);
  const int n = count(rng);
  ModelBuilder b("random", "world");
  b.set_gravity(random_vector(rng, 10));
  std::vector<std::string> links;  // every link so far (moving and fixed)
  int fixed = 0;
  for (int i = 0; i < n; ++i) {
    std::string parent = "world";
    if (!links.empty()) {
      const bool branch = U(rng) < opt.branch_probability;
      parent = branch ? links[static_cast<size_t>(U(rng) * static_cast<double>(links.size()))]
                      : links.back();
    }
    LinkSpec link;
    link.name = numbered("l", i);
    link.parent = parent;
    link.joint.name = numbered("j", i);
    link.joint.type =
        U(rng) < opt.prismatic_probability ? JointKind::prismatic : JointKind::revolute;
    link.joint.placement = random_pose(rng);
    link.joint.axis = random_vector(rng, 1).normalized();
    if (opt.rotor_and_friction) {
      link.joint.rotor_inertia = U(rng) < 0.5 ? 0.2 * U(rng) : 0.0;
      link.joint.friction = {U(rng), 0.5 * U(rng), -0.5 * U(rng), 0.1 * (U(rng) - 0.5)};
    }
    link.inertia = random_inertia(rng);
    links.push_back(link.name);
    b.add_link(link);
    if (U(rng) < opt.fixed_probability) {
      LinkSpec weld;
      weld.name = numbered("f", fixed);
      weld.parent = links.back();
      weld.joint.name = numbered("fj", fixed++);
      weld.joint.type = JointKind::fixed;
      weld.joint.placement = random_pose(rng);
      weld.inertia = random_inertia(rng);
      links.push_back(weld.name);
      b.add_link(weld);
    }
  }
  return b.build();
}

/// A state of the robot (the states the identities are measured at).
using State = identities::State;

/// A random state: the library's one sampler (identities::random_state).
inline State random_state(const Model& model, std::mt19937_64& rng) {
  return identities::random_state(model, rng);
}

/// ||a - b|| / max(||b||, floor): a relative error that does not blow up at zero.
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                             double floor = 1e-12) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

}  // namespace eldyn::testing
