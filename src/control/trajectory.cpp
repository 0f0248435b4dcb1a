// Reference trajectories (control/trajectory.hpp).
#include <algorithm>
#include <cmath>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/error.hpp>
#include <numbers>
#include <string>

namespace eldyn::control {
namespace {

// The reference's vectors have the trajectory's size.
void check_reference(const Reference& r, int n) {
  if (r.q.size() != n || r.qd.size() != n || r.qdd.size() != n)
    throw ArgumentError("reference: its vectors must have " + std::to_string(n) + " entries");
}

}  // namespace

Setpoint::Setpoint(const Eigen::VectorXd& q_goal) : q_goal_(q_goal) {
  check_vector("q_goal", q_goal_, q_goal_.size());
}

void Setpoint::evaluate(double, Reference& r) const {
  check_reference(r, n());
  r.q = q_goal_;
  r.qd.setZero();
  r.qdd.setZero();
}

Quintic::Quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q_goal, double tf)
    : q0_(q0), tf_(tf) {
  check_vector("q0", q0_, q0_.size());
  check_vector("q_goal", q_goal, q0_.size());
  if (!(tf > 0) || !std::isfinite(tf))
    throw ArgumentError("tf = " + std::to_string(tf) + ": the duration must be > 0 s");
  dq_ = q_goal - q0_;
}

void Quintic::evaluate(double t, Reference& r) const {
  check_reference(r, n());
  // u = min(t / tf, 1); s(u) = 10 u^3 - 15 u^4 + 6 u^5 and its derivatives by t
  const double u = std::clamp(t / tf_, 0.0, 1.0);
  const double s = u * u * u * (10 + u * (-15 + 6 * u));
  const double ds = u * u * (30 + u * (-60 + 30 * u)) / tf_;
  const double dds = u * (60 + u * (-180 + 120 * u)) / (tf_ * tf_);
  // q_d = q0 + dq s,  qd_d = dq s',  qdd_d = dq s''
  r.q = q0_ + dq_ * s;
  r.qd = dq_ * ds;
  r.qdd = dq_ * dds;
}

Sinusoid::Sinusoid(const Eigen::VectorXd& centre, const Eigen::VectorXd& amplitude,
                   const Eigen::VectorXd& frequency)
    : centre_(centre), amplitude_(amplitude) {
  check_vector("centre", centre_, centre_.size());
  check_vector("amplitude", amplitude_, centre_.size());
  check_vector("frequency", frequency, centre_.size());
  if ((frequency.array() < 0).any()) throw ArgumentError("frequency: must be >= 0 Hz");
  omega_ = 2 * std::numbers::pi * frequency;
}

void Sinusoid::evaluate(double t, Reference& r) const {
  check_reference(r, n());
  // q_d = q_c + A sin(w t),  qd_d = A w cos(w t),  qdd_d = -A w^2 sin(w t)
  for (int i = 0; i < n(); ++i) {
    const double s = std::sin(omega_[i] * t), c = std::cos(omega_[i] * t);
    r.q[i] = centre_[i] + amplitude_[i] * s;
    r.qd[i] = amplitude_[i] * omega_[i] * c;
    r.qdd[i] = -amplitude_[i] * omega_[i] * omega_[i] * s;
  }
}

Setpoint::~Setpoint() = default;
Quintic::~Quintic() = default;
Sinusoid::~Sinusoid() = default;

}  // namespace eldyn::control
