// Reference motions of a frame in task space, for the task-space controllers
// (control/task_controllers.hpp): the pose x_d(t) = (p_d, R_d) with the twist [v_d; w_d] and its
// rate, in the root frame's axes (the rows of frame_jacobian's local_world_aligned J), and the
// orientation error the controllers use,
//
//   e_o = log(R_d R^T)   (the rotation vector, from the quaternion: 2 atan2(|u|, w) u / |u|)
//
// with which d/dt (1/2 |e_o|^2) = e_o^T (w_d - w) exactly (e_o is an eigenvector of the log's
// Jacobian), so an isotropic orientation stiffness is the gradient of 1/2 k |e_o|^2.
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/types.hpp>

namespace eldyn::control {

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// The desired pose of a frame and its rates at one instant, root axes.
struct TaskReference {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< p_d, m: the frame origin's position
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< R_d: the frame's orientation
  Vector6 v = Vector6::Zero();  ///< [v_d; w_d]: origin velocity m/s, angular velocity rad/s
  Vector6 a = Vector6::Zero();  ///< [vdot_d; wdot_d], m/s^2, rad/s^2
};

/// e_o = log(R_d R^T) (3), rad: the rotation that takes R to R_d, as a rotation vector in root
/// axes, |e_o| <= pi (the shorter way round).
ELDYN_API Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R);

class ELDYN_API TaskTrajectory {
 public:
  TaskTrajectory() = default;
  TaskTrajectory(const TaskTrajectory&) = delete;
  TaskTrajectory& operator=(const TaskTrajectory&) = delete;
  virtual ~TaskTrajectory();
  /// x = the reference at time t >= 0, s. Allocates nothing.
  virtual void evaluate(double t, TaskReference& x) const = 0;
};

/// Holds the pose `goal`: v_d = a_d = 0.
class ELDYN_API TaskSetpoint final : public TaskTrajectory {
 public:
  explicit TaskSetpoint(const Pose& goal);
  ~TaskSetpoint() override;
  void evaluate(double t, TaskReference& x) const override;

 private:
  Eigen::Vector3d p_;
  Eigen::Matrix3d R_;
};

/// A straight line from `start` to `goal` in tf s, at rest at both ends, then holds `goal`:
///   p_d = p0 + (p1 - p0) s(u),  R_d = exp(s(u) phi) R0,  phi = log(R1 R0^T),
///   s(u) = 10 u^3 - 15 u^4 + 6 u^5,  u = min(t / tf, 1).
class ELDYN_API TaskLine final : public TaskTrajectory {
 public:
  /// tf > 0, s.
  TaskLine(const Pose& start, const Pose& goal, double tf);
  ~TaskLine() override;
  void evaluate(double t, TaskReference& x) const override;

 private:
  Eigen::Vector3d p0_, dp_, phi_;
  Eigen::Matrix3d R0_;
  double tf_;
};

/// A circle of radius r through `start`'s position, in the plane of the root's x and y axes,
/// its centre at p0 - r e_x, the orientation held at start's: p_d = c + r [cos th; sin th; 0],
/// th(t) = w (t - tau (1 - exp(-t / tau))), w = 2 pi / period, tau = period / 4: the angular
/// rate rises smoothly from 0 (the start at rest) to w, one turn per period after a few tau.
class ELDYN_API TaskCircle final : public TaskTrajectory {
 public:
  /// radius > 0, m; period > 0, s.
  TaskCircle(const Pose& start, double radius, double period);
  ~TaskCircle() override;
  void evaluate(double t, TaskReference& x) const override;

 private:
  Eigen::Vector3d centre_;
  Eigen::Matrix3d R_;
  double radius_, omega_, tau_;
};

}  // namespace eldyn::control
