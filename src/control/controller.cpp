// The controller interface's defaults and the gains' check (control/controller.hpp).
#include <eldyn/control/controller.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/error.hpp>
#include <limits>
#include <string>

namespace eldyn::control {

Controller::~Controller() = default;
Trajectory::~Trajectory() = default;

double Controller::lyapunov(const Reference&, const VectorRef&, const VectorRef&) {
  return std::numeric_limits<double>::quiet_NaN();
}

void check_gain(const char* name, const Eigen::VectorXd& gain, int n) {
  check_vector(name, gain, n);
  for (int i = 0; i < n; ++i)
    if (gain[i] < 0)
      throw ArgumentError(std::string(name) + "[" + std::to_string(i) +
                          "] = " + std::to_string(gain[i]) + ": a gain must be >= 0");
}

}  // namespace eldyn::control
