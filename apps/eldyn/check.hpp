// `eldyn check`: the identities of eldyn/identities.hpp at random states; sampling and the
// report are in check.cpp. random_state (the library's) also draws the states of `eldyn speed`.
#pragma once

#include <eldyn/eldyn.hpp>
#include <random>

namespace eldyn::cli {

/// One state of the robot.
using State = identities::State;

/// A random state: the library's one sampler (identities::random_state).
using identities::random_state;

}  // namespace eldyn::cli
