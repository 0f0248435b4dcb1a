// `eldyn check`: the identities of eldyn/identities.hpp at random states; sampling and the
// report are in check.cpp. random_state is also the states of `eldyn speed`.
#pragma once

#include <eldyn/eldyn.hpp>
#include <random>

namespace eldyn::cli {

/// One state of the robot.
using State = identities::State;

/// A random state: q uniform in the joint limits ([-pi, pi] rad or [-0.5, 0.5] m where a joint
/// has none), qd and qdd uniform in [-2, 2] (prismatic: [-s, s], s = min(2, travel)).
State random_state(const Model& model, std::mt19937_64& rng);

}  // namespace eldyn::cli
