// The poses the page shows, all from eldyn's forward kinematics (forward_kinematics, Data's
// X_world): per sample of a run the world pose of every body; for the joint sliders each
// body's joint transform X_parent,body = X_world,parent^-1 X_world,body on a grid of its
// coordinate, which the page chains down the tree.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "page_detail.hpp"

namespace eldyn::view::detail {
namespace {

// the coordinate that body j's joint follows (itself without mimic joints)
int body_coordinate(const Model& model, int j) {
  const Coupling* c = model.coupling();
  return c ? c->coordinate[static_cast<size_t>(j)] : j;
}

// the slider range of coordinate i: its limits, else a turn (revolute) or the model's size
std::pair<double, double> range(const Model& model, int i, double L) {
  const Body& b = model.coordinate_joint(i);
  if (b.limits.has_position && std::isfinite(b.limits.lower) && std::isfinite(b.limits.upper) &&
      b.limits.upper > b.limits.lower)
    return {b.limits.lower, b.limits.upper};
  if (b.joint_type == JointType::revolute) return {-M_PI, M_PI};
  return {-L / 2, L / 2};
}

// body j's pose in its parent's frame (the root's for a body on the root)
Pose joint_transform(const Model& model, const Data& data, int j) {
  const Pose X = data.X_world[static_cast<size_t>(j)];
  const int p = model.parent(j);
  return p < 0 ? X : Pose(data.X_world[static_cast<size_t>(p)].inverse() * X);
}

}  // namespace

Json sliders_json(const Model& model, int steps) {
  const int n = model.n(), nb = model.num_bodies();
  const double L = length_scale(model);
  std::vector<double> lower, upper;
  std::vector<int> home, coordinate;
  Eigen::VectorXd q0(n);
  // each coordinate's range, and the step nearest to 0 (where the sliders start)
  for (int i = 0; i < n; ++i) {
    const auto [lo, hi] = range(model, i, L);
    lower.push_back(lo), upper.push_back(hi);
    const double s = std::round((std::clamp(0.0, lo, hi) - lo) / (hi - lo) * (steps - 1));
    home.push_back(static_cast<int>(s));
    q0[i] = lo + (hi - lo) * s / (steps - 1);
  }
  for (int j = 0; j < nb; ++j) coordinate.push_back(body_coordinate(model, j));
  // X_parent,body of every body at each step of its coordinate (nb x steps x 7)
  std::vector<float> local(static_cast<size_t>(nb * steps * 7));
  Data data(model);
  for (int i = 0; i < n; ++i)
    for (int s = 0; s < steps; ++s) {
      Eigen::VectorXd q = q0;
      q[i] = lower[i] + (upper[i] - lower[i]) * s / (steps - 1);
      forward_kinematics(model, data, q);
      for (int j = 0; j < nb; ++j) {
        if (coordinate[j] != i) continue;
        std::vector<float> p;
        append_pose(p, joint_transform(model, data, j));
        std::copy(p.begin(), p.end(), local.begin() + (j * steps + s) * 7);
      }
    }
  Json j;
  j["steps"] = steps, j["lower"] = lower, j["upper"] = upper, j["home"] = home;
  j["body_coordinate"] = coordinate;
  j["local"] = base64(local.data(), local.size() * sizeof(float));
  return j;
}

Json run_json(const Model& model, const Run& run) {
  const auto& t = run.values[static_cast<size_t>(run.t)];
  const size_t samples = t.size();
  std::vector<double> q;
  std::vector<float> poses;
  Data data(model);
  Eigen::VectorXd qk(model.n());
  // at each sample: q as the CSV gives it, and every body's world pose at that q
  for (size_t k = 0; k < samples; ++k) {
    for (int i = 0; i < model.n(); ++i)
      qk[i] = run.values[static_cast<size_t>(run.q[static_cast<size_t>(i)])][k];
    q.insert(q.end(), qk.data(), qk.data() + qk.size());
    forward_kinematics(model, data, qk);
    for (int b = 0; b < model.num_bodies(); ++b)
      append_pose(poses, Pose(data.X_world[static_cast<size_t>(b)]));
  }
  Json j;
  j["file"] = run.path, j["samples"] = samples;
  j["t"] = base64(t.data(), samples * sizeof(double));
  j["q"] = base64(q.data(), q.size() * sizeof(double));
  j["poses"] = base64(poses.data(), poses.size() * sizeof(float));
  add_curves(j, model, run);
  return j;
}

}  // namespace eldyn::view::detail
