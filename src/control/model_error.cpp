// A model with parameter error (control/model_error.hpp).
#include <cmath>
#include <eldyn/control/model_error.hpp>
#include <eldyn/error.hpp>
#include <random>
#include <string>

namespace eldyn::control {

Model with_parameter_error(const Model& model, double percent, std::uint64_t seed) {
  if (!(percent >= 0 && percent < 100))
    throw ArgumentError("model error " + std::to_string(percent) +
                        " %: must be >= 0 and < 100 (a factor 1 + p/100 u, u in [-1, 1])");
  // u uniform in [-1, 1] from the 53 high bits of mt19937_64 (the same on every platform)
  std::mt19937_64 bits(seed);
  const double e = percent / 100;
  auto factor = [&] { return 1 + e * (2 * std::ldexp(double(bits() >> 11), -53) - 1); };
  std::vector<Body> bodies = model.bodies();
  for (Body& b : bodies) {
    // m (1 + e u1), I (1 + e u2), c_x,y,z (1 + e u3,4,5)
    b.inertia.mass *= factor();
    b.inertia.inertia *= factor();
    for (int k = 0; k < 3; ++k) b.inertia.com[k] *= factor();
  }
  return model.with_bodies(std::move(bodies));
}

}  // namespace eldyn::control
