// The articulated-body algorithm, by its name: recursive::forward_dynamics and aba
// (forward_dynamics.hpp).
#pragma once

#include <eldyn/recursive/forward_dynamics.hpp>
