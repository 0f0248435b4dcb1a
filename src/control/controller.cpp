// The controller interface's defaults and the gains' check (control/controller.hpp).
#include <cmath>
#include <eldyn/control/controller.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/data.hpp>
#include <eldyn/error.hpp>
#include <eldyn/recursive/crba.hpp>
#include <limits>
#include <string>

namespace eldyn::control {

Controller::~Controller() = default;
Trajectory::~Trajectory() = default;

double Controller::lyapunov(const Reference&, const VectorRef&, const VectorRef&) {
  return std::numeric_limits<double>::quiet_NaN();
}

void inertia_scaled_gains(const Model& model, const VectorRef& q, double omega,
                          Eigen::Ref<Eigen::VectorXd> kp, Eigen::Ref<Eigen::VectorXd> kd) {
  if (!(omega > 0) || !std::isfinite(omega))
    throw ArgumentError("omega = " + std::to_string(omega) + ": the bandwidth must be > 0 rad/s");
  if (kp.size() != model.n() || kd.size() != model.n())
    throw ArgumentError("kp, kd: must have " + std::to_string(model.n()) + " entries");
  // M_ii(q) by CRBA
  Data data(model);
  recursive::mass_matrix(model, data, q);
  kp = omega * omega * data.M.diagonal();
  kd = 2 * omega * data.M.diagonal();
}

void check_gain(const char* name, const Eigen::VectorXd& gain, int n) {
  check_vector(name, gain, n);
  for (int i = 0; i < n; ++i)
    if (gain[i] < 0)
      throw ArgumentError(std::string(name) + "[" + std::to_string(i) +
                          "] = " + std::to_string(gain[i]) + ": a gain must be >= 0");
}

}  // namespace eldyn::control
