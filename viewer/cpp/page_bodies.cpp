// The bodies as the page's toggles show them, from eldyn's lumped mass properties: the centre
// of mass c, and along the principal axes of I (about c) the box and the ellipsoid of the same
// mass and inertia. With principal moments I_1, I_2, I_3:
//   box half-sides     a_1 = sqrt(3 (I_2 + I_3 - I_1) / (2 m))   (I_1 = m (a_2^2 + a_3^2) / 3)
//   ellipsoid semi-axes a_1 = sqrt(5 (I_2 + I_3 - I_1) / (2 m))  (I_1 = m (a_2^2 + a_3^2) / 5)
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "page_detail.hpp"

namespace eldyn::view::detail {
namespace {

// the semi-axes of the shape whose I_k = m (a_i^2 + a_j^2) / factor
std::vector<double> semi_axes(const Eigen::Vector3d& I, double m, double factor) {
  std::vector<double> a;
  for (int k = 0; k < 3; ++k) {
    const double s = I.sum() - 2 * I[k];
    a.push_back(m > 0 ? std::sqrt(std::max(0.0, factor * s / (2 * m))) : 0);
  }
  return a;
}

// one body's record
Json body_json(const Body& b) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.inertia.inertia);
  Pose principal = Pose::Identity();
  principal.linear() = eig.eigenvectors();
  if (principal.linear().determinant() < 0) principal.linear().col(2) *= -1;
  principal.translation() = b.inertia.com;
  const Eigen::Vector3d I = eig.eigenvalues();
  Json j;
  j["name"] = b.name, j["joint"] = b.joint_name, j["type"] = to_string(b.joint_type);
  j["parent"] = b.parent, j["axis"] = {b.axis.x(), b.axis.y(), b.axis.z()};
  j["mass"] = b.inertia.mass;
  j["com"] = {b.inertia.com.x(), b.inertia.com.y(), b.inertia.com.z()};
  j["principal"] = pose_json(principal);
  j["box"] = semi_axes(I, b.inertia.mass, 3);
  j["ellipsoid"] = semi_axes(I, b.inertia.mass, 5);
  return j;
}

}  // namespace

Json pose_json(const Pose& X) {
  std::vector<double> p;
  append_pose(p, X);
  return p;
}

Json bodies_json(const Model& model) {
  Json j = Json::array();
  for (const Body& b : model.bodies()) j.push_back(body_json(b));
  return j;
}

}  // namespace eldyn::view::detail
