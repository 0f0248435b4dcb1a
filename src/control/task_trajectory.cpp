// Task-space reference motions and the orientation error (control/task_trajectory.hpp).
#include <Eigen/Geometry>
#include <cmath>
#include <eldyn/control/task_trajectory.hpp>
#include <eldyn/error.hpp>
#include <numbers>
#include <string>

namespace eldyn::control {
namespace {

// the pose's parts, checked finite
void check_pose(const char* name, const Pose& pose) {
  if (!pose.matrix().allFinite()) throw ArgumentError(std::string(name) + ": not a finite pose");
}

// > 0 and finite, else ArgumentError naming it
void check_positive(const char* name, double x) {
  if (!(x > 0) || !std::isfinite(x))
    throw ArgumentError(std::string(name) + " = " + std::to_string(x) + ": must be > 0");
}

// exp([phi]x): the rotation by |phi| about phi / |phi|
Eigen::Matrix3d rotation(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

}  // namespace

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R) {
  // q = R_d R^T as a unit quaternion (w, u) with w >= 0; e_o = 2 atan2(|u|, w) u / |u|
  Eigen::Quaterniond q(R_d * R.transpose());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d u = q.vec();
  const double s = u.norm();
  // near 0: atan2(s, w) / s -> 1 / w (to the rounding)
  if (s < 1e-12) return 2 * u / q.w();
  return 2 * std::atan2(s, q.w()) / s * u;
}

TaskTrajectory::~TaskTrajectory() = default;

TaskSetpoint::TaskSetpoint(const Pose& goal) : p_(goal.translation()), R_(goal.linear()) {
  check_pose("goal", goal);
}

TaskSetpoint::~TaskSetpoint() = default;

void TaskSetpoint::evaluate(double, TaskReference& x) const {
  x.p = p_;
  x.R = R_;
  x.v.setZero();
  x.a.setZero();
}

TaskLine::TaskLine(const Pose& start, const Pose& goal, double tf)
    : p0_(start.translation()),
      dp_(goal.translation() - start.translation()),
      R0_(start.linear()),
      tf_(tf) {
  check_pose("start", start);
  check_pose("goal", goal);
  check_positive("tf", tf);
  phi_ = orientation_error(goal.linear(), R0_);
}

TaskLine::~TaskLine() = default;

void TaskLine::evaluate(double t, TaskReference& x) const {
  // s(u) = 10 u^3 - 15 u^4 + 6 u^5 and its rates in t
  const double u = std::min(std::max(t, 0.0) / tf_, 1.0);
  const double s = u * u * u * (10 + u * (-15 + 6 * u));
  const double sd = u < 1 ? 30 * u * u * (1 - u) * (1 - u) / tf_ : 0;
  const double sdd = u < 1 ? 60 * u * (1 - u) * (1 - 2 * u) / (tf_ * tf_) : 0;
  // p_d = p0 + dp s;  R_d = exp(s phi) R0, w_d = sd phi (phi's axis is fixed in root axes)
  x.p = p0_ + s * dp_;
  x.R = rotation(s * phi_) * R0_;
  x.v << sd * dp_, sd * phi_;
  x.a << sdd * dp_, sdd * phi_;
}

TaskCircle::TaskCircle(const Pose& start, double radius, double period)
    : centre_(start.translation() - radius * Eigen::Vector3d::UnitX()),
      R_(start.linear()),
      radius_(radius),
      omega_(2 * std::numbers::pi / period),
      tau_(period / 4) {
  check_pose("start", start);
  check_positive("radius", radius);
  check_positive("period", period);
}

TaskCircle::~TaskCircle() = default;

void TaskCircle::evaluate(double t, TaskReference& x) const {
  // th = w (t - tau (1 - exp(-t / tau))),  thd = w (1 - exp(-t / tau)),  thdd = w exp(-t/tau)/tau
  const double decay = std::exp(-std::max(t, 0.0) / tau_);
  const double th = omega_ * (t - tau_ * (1 - decay)), thd = omega_ * (1 - decay);
  const double thdd = omega_ * decay / tau_;
  const double c = std::cos(th), s = std::sin(th), r = radius_;
  // p_d = c + r [cos th; sin th; 0] and its two derivatives; the orientation held
  x.p = centre_ + r * Eigen::Vector3d(c, s, 0);
  x.R = R_;
  x.v << r * thd * Eigen::Vector3d(-s, c, 0), Eigen::Vector3d::Zero();
  x.a << r * thdd * Eigen::Vector3d(-s, c, 0) - r * thd * thd * Eigen::Vector3d(c, s, 0),
      Eigen::Vector3d::Zero();
}

}  // namespace eldyn::control
