// The physical identities `eldyn check` verifies, one error measure per property and state
// (check_properties.cpp); sampling and the report are in check.cpp.
#pragma once

#include <Eigen/Core>
#include <eldyn/eldyn.hpp>
#include <random>
#include <string>
#include <vector>

namespace eldyn::cli {

/// One state of the robot.
struct State {
  Eigen::VectorXd q, qd, qdd;
};

/// A random state: q uniform in the joint limits ([-pi, pi] rad or [-0.5, 0.5] m where a joint
/// has none), qd and qdd uniform in [-2, 2] (prismatic: [-s, s], s = min(2, travel)).
State random_state(const Model& model, std::mt19937_64& rng);

/// A property: its name, how its error is measured and the tolerance of a pass.
struct Property {
  std::string name;
  std::string measure;
  double tolerance;
  /// false: the error must stay <= tolerance; true: the value must stay > tolerance
  /// (M positive definite: the smallest eigenvalue, worst = lowest)
  bool lower_bound = false;
};

/// Every property, in the order property_errors returns them.
const std::vector<Property>& properties();

/// The error measure of every property at state s (NaN when a quantity is not finite).
/// On the recursive path (recursive = true) or the textbook path; the last property compares
/// the two whatever the choice.
std::vector<double> property_errors(const Model& model, Data& data, const State& s, bool recursive);

}  // namespace eldyn::cli
