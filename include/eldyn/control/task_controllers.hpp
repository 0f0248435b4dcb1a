// Task-space controllers: a frame's pose follows a TaskReference (control/task_trajectory.hpp)
// while the joints' reference r.q, r.qd is a posture for the redundant directions. The task
// error, in the rows m of the task (task_space.hpp: all, position or orientation) and root axes:
//
//   e = [p_d - p; log(R_d R^T)],   ed = [v_d - v; w_d - w] = x_d' - J qd
//
// (ed is the twist error, not the rate of e: with it d/dt 1/2 |e_o|^2 = e_o^T ed_o exactly.)
//
// OperationalSpace (Khatib 1987), gains kp (1/s^2), kd (1/s) per row, posture a_0:
//   a_0 = kp_n (q_p - q) + kd_n (qd_p - qd),   x* = a_d + kd ed + kp e
//   tau = RNEA(q, qd, a_0) + J^T Lambda (x* - Jdot qd - J a_0)
// which is tau = J^T (Lambda x* + mu qd + Jbar^T g) + N^T M a_0 + N^T (C qd + g) + tau_f written
// with one RNEA and the O(n) Lambda (N^T M = M - J^T Lambda J): J qdd = x* - Jdot qd, so
// ed' + kd ed + kp e = 0 and qdd = a_0 + Jbar (x* - Jdot qd - J a_0) (the posture in the null
// space). V = 1/2 ed^T ed + 1/2 e^T kp e, V' = -ed^T kd ed with the exact model and no damping
// (the orientation rows' stiffnesses equal).
//
// CartesianImpedance (Hogan 1985), stiffness K (N/m, N m/rad), damping D (N s/m, N m s/rad):
//   tau = g + tau_f + J^T (K e + D ed) - D_n qd + N^T K_n (q_p - q)
// For a pose at rest, V = 1/2 qd^T M qd + 1/2 e^T K e, V' = -xd^T D xd - qd^T D_n qd (Mdot - 2C
// skew: the Christoffel C; equal orientation stiffnesses) when K_n = 0; with a posture
// stiffness K_n the null space is not conservative and V is NaN.
//
// TaskPassivity (Slotine & Li 1987 in task space), lambda (1/s) per row, Kd (N m s/rad) per
// joint; its state z = qd_r (n) is integrated with the plant's (Controller's state):
//   xd_r = v_d + lambda e,  s = qd - z
//   z' = J# (xdd_r - Jdot z + lambda (xd_r - J z)) + N# (kp_n (q_p - q) - kd_n z),
//   xdd_r = a_d + lambda ed,  J# = J^T (J J^T + damping^2 1)^-1,  N# = 1 - J# J
//   tau = M z' + C(q, qd) z + g + tau_f - Kd s
// so M s' + C s + Kd s = 0 with the Christoffel C: V = 1/2 s^T M s, V' = -s^T Kd s, and J z
// follows xd_r (s -> 0: ed + lambda e -> 0). Exact also for a redundant arm, because z' is what
// the law uses as qdd_r, not a derivative taken by hand.
//
// Every law compensates the model's friction tau_f(qd). A TaskController's torque() (the
// Controller interface, as simulation::Simulator calls it) reads its TaskTrajectory at r.t;
// task_torque() takes the task reference directly, for a user's loop.
#pragma once

#include <Eigen/Cholesky>
#include <eldyn/control/controller.hpp>
#include <eldyn/control/task_trajectory.hpp>
#include <eldyn/data.hpp>
#include <eldyn/task_space.hpp>
#include <memory>

namespace eldyn::control {

/// The gains of a task-space law: per task row (m) and per joint (n) for the posture.
struct TaskGains {
  Eigen::VectorXd kp;       ///< (m) osc 1/s^2; impedance N/m, N m/rad; task-passivity unused
  Eigen::VectorXd kd;       ///< osc (m) 1/s; impedance (m) N s/m, N m s/rad; task-passivity (n)
  Eigen::VectorXd lambda;   ///< task-passivity (m) 1/s; others unused
  Eigen::VectorXd kp_null;  ///< (n) the posture's: osc, task-passivity 1/s^2; impedance N m/rad
  Eigen::VectorXd kd_null;  ///< (n) osc, task-passivity 1/s; impedance N m s/rad (joint damping)
};

class ELDYN_API TaskController : public Controller {
 public:
  ~TaskController() override;
  int n() const override { return model_.n(); }
  const TaskFrame& task() const { return task_; }
  int m() const { return m_; }  ///< task rows, 6 or 3
  const TaskGains& gains() const { return gains_; }
  /// The reference torque() follows (read at r.t); none set: ArgumentError from torque().
  void set_trajectory(std::shared_ptr<const TaskTrajectory> trajectory);
  const TaskTrajectory* trajectory() const { return trajectory_.get(); }

  /// tau for the task reference x and the posture (r.q, r.qd). Allocates nothing.
  virtual void task_torque(const TaskReference& x, const Reference& posture, const VectorRef& q,
                           const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) = 0;
  /// V at this state (header comment); NaN where the proof gives none.
  virtual double task_lyapunov(const TaskReference& x, const Reference& posture, const VectorRef& q,
                               const VectorRef& qd) = 0;
  void torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
              Eigen::Ref<Eigen::VectorXd> tau) override;
  double lyapunov(const Reference& r, const VectorRef& q, const VectorRef& qd) override;

  /// e and ed (m) of the last call, and the frame's pose then.
  const Eigen::VectorXd& error() const { return e_; }
  const Eigen::VectorXd& error_rate() const { return ed_; }
  const Pose& pose() const { return pose_; }

 protected:
  /// Checks the task (a frame of the model that moves, local_world_aligned axes, damping >= 0)
  /// and the gains' sizes (those the law names in `sizes`: 'm', 'n' or 0 for unused).
  TaskController(const Model& model, const TaskFrame& task, const TaskGains& gains);
  /// pose_, J_ (m x n), Jdqd_ = Jdot qd (m), e_, ed_ at (q, qd) for x. The inputs checked.
  void task_errors(const TaskReference& x, const Reference& posture, const VectorRef& q,
                   const VectorRef& qd);

  Model model_;
  Data data_;
  TaskFrame task_;
  int m_ = 6;
  int row0_ = 0;  ///< the first of the frame's six rows the task uses (3 for orientation)
  TaskGains gains_;
  Pose pose_ = Pose::Identity();
  Eigen::MatrixXd J_;                           ///< (m x n) the task's rows of J
  Matrix6X J6_, Jdot6_;                         ///< (6 x n) the frame's J and Jdot
  Eigen::VectorXd e_, ed_, Jdqd_, xm_, tmp_m_;  ///< (m)

 private:
  std::shared_ptr<const TaskTrajectory> trajectory_;
  TaskReference x_;
};

/// Operational-space control with a null-space posture (header comment). Gains kp, kd (m),
/// kp_null, kd_null (n), all >= 0.
class ELDYN_API OperationalSpace final : public TaskController {
 public:
  OperationalSpace(const Model& model, const TaskFrame& task, const TaskGains& gains);
  ~OperationalSpace() override;
  const char* name() const override { return "osc"; }
  void task_torque(const TaskReference& x, const Reference& posture, const VectorRef& q,
                   const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) override;
  double task_lyapunov(const TaskReference& x, const Reference& posture, const VectorRef& q,
                       const VectorRef& qd) override;

 private:
  Eigen::VectorXd a0_;  ///< (n) the posture acceleration
};

/// Cartesian impedance (header comment). Stiffness kp, damping kd (m); kp_null, kd_null (n).
class ELDYN_API CartesianImpedance final : public TaskController {
 public:
  CartesianImpedance(const Model& model, const TaskFrame& task, const TaskGains& gains);
  ~CartesianImpedance() override;
  const char* name() const override { return "impedance"; }
  void task_torque(const TaskReference& x, const Reference& posture, const VectorRef& q,
                   const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) override;
  double task_lyapunov(const TaskReference& x, const Reference& posture, const VectorRef& q,
                       const VectorRef& qd) override;

 private:
  Eigen::VectorXd tmp_n_;  ///< (n)
};

/// Task-space passivity-based tracking on the Christoffel C, with the state z = qd_r (header
/// comment). lambda (m), kd (n), kp_null, kd_null (n).
class ELDYN_API TaskPassivity final : public TaskController {
 public:
  TaskPassivity(const Model& model, const TaskFrame& task, const TaskGains& gains);
  ~TaskPassivity() override;
  const char* name() const override { return "task-passivity"; }
  void task_torque(const TaskReference& x, const Reference& posture, const VectorRef& q,
                   const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) override;
  double task_lyapunov(const TaskReference& x, const Reference& posture, const VectorRef& q,
                       const VectorRef& qd) override;
  int state_size() const override { return model_.n(); }
  void get_state(Eigen::Ref<Eigen::VectorXd> z) const override;
  void set_state(const VectorRef& z) override;
  void state_derivative(Eigen::Ref<Eigen::VectorXd> zdot) const override;

 private:
  Eigen::VectorXd z_, zdot_, s_, tmp_n_;  ///< (n)
  Eigen::MatrixXd JJt_;                   ///< (m x m) J J^T + damping^2 1
  Eigen::LLT<Eigen::MatrixXd> llt_;       ///< its factors (m x m, allocated once)
};

}  // namespace eldyn::control
