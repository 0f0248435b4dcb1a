// The task-space controllers' common part: the task checked, the task error e, ed and the
// frame's J, Jdot qd; the reference read at r.t (control/task_controllers.hpp).
#include <cmath>
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/error.hpp>
#include <eldyn/kinematics.hpp>
#include <string>

namespace eldyn::control {
namespace {

// a frame of the model that a joint moves, root axes at its origin, damping >= 0
void check_task(const Model& model, const TaskFrame& task) {
  const int frames = static_cast<int>(model.frames().size());
  if (task.frame < 0 || task.frame >= frames)
    throw ArgumentError("task.frame: expected a frame index in [0, " + std::to_string(frames) +
                        "), got " + std::to_string(task.frame));
  const Frame& f = model.frames()[static_cast<size_t>(task.frame)];
  if (f.body < 0)
    throw ArgumentError("task.frame " + f.name + ": fixed to the root, no joint moves it");
  if (task.reference != ReferenceFrame::local_world_aligned)
    throw ArgumentError(
        "task.reference: the task-space controllers use local_world_aligned (the frame's origin, "
        "root axes)");
  if (!(task.damping >= 0) || !std::isfinite(task.damping))
    throw ArgumentError("task.damping = " + std::to_string(task.damping) + ": must be >= 0");
}

}  // namespace

TaskController::TaskController(const Model& model, const TaskFrame& task, const TaskGains& gains)
    : model_(model), data_(model_), task_(task), gains_(gains) {
  check_task(model_, task_);
  m_ = task_dimension(task_.rows);
  row0_ = task_.rows == TaskRows::orientation ? 3 : 0;
  const int n = model_.n();
  J_.resize(m_, n);
  J6_.resize(6, n);
  Jdot6_.resize(6, n);
  e_ = ed_ = Jdqd_ = xm_ = tmp_m_ = Eigen::VectorXd::Zero(m_);
}

TaskController::~TaskController() = default;

void TaskController::set_trajectory(std::shared_ptr<const TaskTrajectory> trajectory) {
  trajectory_ = std::move(trajectory);
}

void TaskController::task_errors(const TaskReference& x, const Reference& posture,
                                 const VectorRef& q, const VectorRef& qd) {
  const int n = model_.n();
  check_vector("q", q, n);
  check_vector("qd", qd, n);
  check_vector("q_d", posture.q, n);
  check_vector("qd_d", posture.qd, n);
  // the frame's J (its forward kinematics give the pose: X_world of its body, then the frame's
  // pose on it; the task's frame moves, check_task), Jdot qd at (q, qd), the task's rows
  frame_jacobian(model_, data_, q, task_.frame, J6_);
  const Frame& frame = model_.frames()[static_cast<size_t>(task_.frame)];
  pose_ = data_.X_world[static_cast<size_t>(frame.body)] * frame.pose;
  frame_jacobian_dot(model_, data_, q, qd, task_.frame, Jdot6_);
  J_ = J6_.middleRows(row0_, m_);
  Jdqd_.noalias() = Jdot6_.middleRows(row0_, m_) * qd;
  // e = [p_d - p; log(R_d R^T)],  ed = x_d' - J qd
  Vector6 e6;
  e6 << x.p - pose_.translation(), orientation_error(x.R, pose_.linear());
  e_ = e6.segment(row0_, m_);
  ed_ = x.v.segment(row0_, m_);
  ed_.noalias() -= J_ * qd;
}

void TaskController::torque(const Reference& r, const VectorRef& q, const VectorRef& qd,
                            Eigen::Ref<Eigen::VectorXd> tau) {
  if (!trajectory_)
    throw ArgumentError(std::string(name()) + ": no task trajectory (set_trajectory)");
  trajectory_->evaluate(r.t, x_);
  task_torque(x_, r, q, qd, tau);
}

double TaskController::lyapunov(const Reference& r, const VectorRef& q, const VectorRef& qd) {
  if (!trajectory_)
    throw ArgumentError(std::string(name()) + ": no task trajectory (set_trajectory)");
  trajectory_->evaluate(r.t, x_);
  return task_lyapunov(x_, r, q, qd);
}

}  // namespace eldyn::control
