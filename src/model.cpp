#include <eldyn/error.hpp>
#include <eldyn/model.hpp>
#include <stdexcept>

namespace eldyn {

const char* to_string(JointType type) {
  return type == JointType::revolute ? "revolute" : "prismatic";
}

RigidInertia RigidInertia::transformed(const Pose& X_PF) const {
  const Eigen::Matrix3d& R = X_PF.linear();
  return {mass, X_PF * com, R * inertia * R.transpose()};
}

// Composite body: m = m1 + m2, c = (m1 c1 + m2 c2) / m,
// I = sum_k I_k + m_k (|d_k|^2 E - d_k d_k^T) with d_k = c_k - c (parallel-axis theorem).
RigidInertia RigidInertia::lumped_with(const RigidInertia& other) const {
  RigidInertia sum;
  sum.mass = mass + other.mass;
  sum.com = sum.mass > 0 ? Eigen::Vector3d((mass * com + other.mass * other.com) / sum.mass)
                         : Eigen::Vector3d::Zero();
  auto shifted = [&](const RigidInertia& b) {
    const Eigen::Vector3d d = b.com - sum.com;
    return Eigen::Matrix3d(
        b.inertia + b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  sum.inertia = shifted(*this) + shifted(other);
  return sum;
}

int Model::frame_index(const std::string& name) const {
  for (size_t f = 0; f < frames_.size(); ++f)
    if (frames_[f].name == name) return static_cast<int>(f);
  throw ArgumentError("model '" + name_ + "' has no frame or link named '" + name + "'");
}

int Model::joint_index(const std::string& joint_name) const {
  for (int i = 0; i < n(); ++i)
    if (bodies_[static_cast<size_t>(i)].joint_name == joint_name) return i;
  throw ArgumentError("model '" + name_ + "' has no moving joint named '" + joint_name + "'");
}

std::vector<std::string> Model::joint_names() const {
  std::vector<std::string> names;
  for (const Body& b : bodies_) names.push_back(b.joint_name);
  return names;
}

Model Model::with_gravity(const Eigen::Vector3d& g0) const {
  if (!g0.allFinite()) throw ArgumentError("gravity: not a finite vector");
  Model copy = *this;
  copy.gravity_ = g0;
  return copy;
}

}  // namespace eldyn
