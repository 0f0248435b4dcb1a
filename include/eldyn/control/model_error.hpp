// A model with parameter error: what a controller believes when the plant is `model`.
#pragma once

#include <cstdint>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>

namespace eldyn::control {

/// A copy of `model` in which every body's mass, inertia tensor (as a whole, so it stays
/// physical) and each centre-of-mass coordinate is multiplied by its own factor 1 + (p/100) u,
/// u uniform in [-1, 1] drawn from `seed` (the same seed gives the same model everywhere).
/// Kinematics, rotor inertia, friction and gravity are kept. 0 <= percent < 100, else
/// ArgumentError.
ELDYN_API Model with_parameter_error(const Model& model, double percent, std::uint64_t seed);

}  // namespace eldyn::control
