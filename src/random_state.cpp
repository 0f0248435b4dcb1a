// The one sampler of random states (identities.hpp): `eldyn check`, the derivation report and
// the tests draw their states here.
#include <algorithm>
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/identities.hpp>
#include <numbers>

namespace eldyn::identities {
namespace {

// uniform in [lo, hi] (lo when the range is a point)
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return hi > lo ? std::uniform_real_distribution<double>(lo, hi)(rng) : lo;
}

}  // namespace

std::pair<double, double> position_range(const Body& joint) {
  // the limits where present and finite, else [-pi, pi] rad or [-0.5, 0.5] m
  const double d = joint.joint_type == JointType::prismatic ? 0.5 : std::numbers::pi;
  if (!joint.limits.has_position) return {-d, d};
  const double lo = std::isfinite(joint.limits.lower) ? joint.limits.lower : -d;
  const double hi = std::isfinite(joint.limits.upper) ? joint.limits.upper : d;
  // limits so wide that their span overflows (+-1e308) are no limits
  if (!std::isfinite(hi - lo)) return {-d, d};
  return {lo, hi};
}

void random_state(const Model& model, std::mt19937_64& rng, Eigen::Ref<Eigen::VectorXd> q,
                  Eigen::Ref<Eigen::VectorXd> qd, Eigen::Ref<Eigen::VectorXd> qdd) {
  for (const auto& [name, v] : {std::pair<const char*, const Eigen::Ref<Eigen::VectorXd>*>{"q", &q},
                                {"qd", &qd},
                                {"qdd", &qdd}})
    if (v->size() != model.n())
      throw ArgumentError(std::string(name) + ": expected " + std::to_string(model.n()) +
                          " values, got " + std::to_string(v->size()));
  for (int i = 0; i < model.n(); ++i) {
    // q_i in the position range; qd_i, qdd_i in [-v, v], v = 2 or min(2, travel)
    const Body& b = model.coordinate_joint(i);
    const auto [lo, hi] = position_range(b);
    const double v = b.joint_type == JointType::prismatic ? std::min(2.0, hi - lo) : 2.0;
    q[i] = uniform(rng, lo, hi);
    qd[i] = uniform(rng, -v, v);
    qdd[i] = uniform(rng, -v, v);
  }
}

}  // namespace eldyn::identities
