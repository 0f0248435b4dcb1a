// eldyn.control's task-space part (control/task_controllers.hpp, control/task_trajectory.hpp):
// the references of a frame (TaskSetpoint, TaskLine, TaskCircle), the orientation error, and
// OperationalSpace, CartesianImpedance, TaskPassivity with their task_torque and errors.
#include <eldyn/control/task_controllers.hpp>

#include "common.hpp"

namespace eldyn::python {

namespace {

using control::TaskController;
using control::TaskReference;

// a task reference as a dict: p (3,), R (3, 3), v (6,), a (6,)
py::dict reference_dict(const TaskReference& x) {
  py::dict d;
  d["p"] = to_numpy(Eigen::VectorXd(x.p));
  d["R"] = to_numpy_matrix(x.R);
  d["v"] = to_numpy(Eigen::VectorXd(x.v));
  d["a"] = to_numpy(Eigen::VectorXd(x.a));
  return d;
}

// a (3, 3) matrix (ArgumentError naming `name` on another shape)
Eigen::Matrix3d matrix3_arg(const char* name, const py::object& obj) {
  const Array r = to_array(name, obj);
  if (r.ndim() != 2 || r.shape(0) != 3 || r.shape(1) != 3)
    throw ArgumentError(std::string(name) + ": expected shape (3, 3), got " + shape_string(r));
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
}

// p (3,), R (3, 3), v (6,), a (6,) as a task reference (v, a None: zeros)
TaskReference reference_arg(const py::object& p, const py::object& R, const py::object& v,
                            const py::object& a) {
  TaskReference x;
  x.p = vec("p", p, 3);
  x.R = matrix3_arg("R", R);
  if (!v.is_none()) x.v = vec("v", v, 6);
  if (!a.is_none()) x.a = vec("a", a, 6);
  return x;
}

// TaskTrajectory and its three references
void bind_task_trajectories(py::module_& m) {
  using control::TaskTrajectory;
  py::class_<TaskTrajectory, std::shared_ptr<TaskTrajectory>>(
      m, "TaskTrajectory", "A frame's reference pose with its twist and rate, root axes.")
      .def(
          "evaluate",
          [](const TaskTrajectory& tr, double t) {
            TaskReference x;
            tr.evaluate(t, x);
            return reference_dict(x);
          },
          py::arg("t"), "{'p': (3,), 'R': (3, 3), 'v': (6,) [v; w], 'a': (6,)} at t >= 0 s.");
  py::class_<control::TaskSetpoint, TaskTrajectory, std::shared_ptr<control::TaskSetpoint>>(
      m, "TaskSetpoint", "Holds the pose goal (4, 4).")
      .def(py::init([](const py::object& goal) {
             return std::make_shared<control::TaskSetpoint>(pose_arg("goal", goal));
           }),
           py::arg("goal"));
  py::class_<control::TaskLine, TaskTrajectory, std::shared_ptr<control::TaskLine>>(
      m, "TaskLine", "A straight line from start to goal (4, 4) in tf s, at rest at both ends.")
      .def(py::init([](const py::object& start, const py::object& goal, double tf) {
             return std::make_shared<control::TaskLine>(pose_arg("start", start),
                                                        pose_arg("goal", goal), tf);
           }),
           py::arg("start"), py::arg("goal"), py::arg("tf"));
  py::class_<control::TaskCircle, TaskTrajectory, std::shared_ptr<control::TaskCircle>>(
      m, "TaskCircle",
      "A circle of `radius` m through start's position in the root's x-y plane, one turn per "
      "`period` s after a smooth start, the orientation held.")
      .def(py::init([](const py::object& start, double radius, double period) {
             return std::make_shared<control::TaskCircle>(pose_arg("start", start), radius, period);
           }),
           py::arg("start"), py::arg("radius"), py::arg("period"));
  m.def(
      "orientation_error",
      [](const py::object& R_d, const py::object& R) {
        return to_numpy(Eigen::VectorXd(
            control::orientation_error(matrix3_arg("R_d", R_d), matrix3_arg("R", R))));
      },
      py::arg("R_d"), py::arg("R"), "(3,) log(R_d R^T), rad: the rotation vector from R to R_d.");
}

// the task of the arguments: frame (index or name), rows, damping; root axes
TaskFrame task_of(const Model& model, const py::object& frame, const std::string& rows,
                  double damping) {
  return {frame_arg(model, frame), task_rows_from_string(rows), ReferenceFrame::local_world_aligned,
          damping};
}

// the gains of the arguments: kp, kd, lambda_ of the sizes the law takes, the posture's (n,)
control::TaskGains gains_of(long m, long n, const py::object& kp, long kd_size,
                            const py::object& kd, const py::object& lambda,
                            const py::object& kp_null, const py::object& kd_null) {
  control::TaskGains g;
  if (!kp.is_none()) g.kp = vec("kp", kp, m);
  g.kd = vec("kd", kd, kd_size);
  if (!lambda.is_none()) g.lambda = vec("lambda_", lambda, m);
  g.kp_null = vec("kp_null", kp_null, n);
  g.kd_null = vec("kd_null", kd_null, n);
  return g;
}

// TaskController: task_torque, the errors, the trajectory
void bind_task_controller_base(py::module_& m) {
  py::class_<TaskController, control::Controller, std::shared_ptr<TaskController>>(
      m, "TaskController",
      "A task-space controller: torque(q, qd, q_d, qd_d, t=t) follows its trajectory at t with "
      "q_d, qd_d as its posture.")
      .def_property_readonly("m", &TaskController::m, "Task rows, 6 or 3.")
      .def_property_readonly("frame", [](const TaskController& c) { return c.task().frame; })
      .def(
          "set_trajectory",
          [](TaskController& c, std::shared_ptr<const control::TaskTrajectory> trajectory) {
            c.set_trajectory(std::move(trajectory));
          },
          py::arg("trajectory"), "The TaskTrajectory torque() follows.")
      .def(
          "task_torque",
          [](TaskController& c, const py::object& q, const py::object& qd, const py::object& p,
             const py::object& R, const py::object& v, const py::object& a,
             const py::object& q_posture, const py::object& qd_posture) {
            const long n = c.n();
            control::Reference posture(static_cast<int>(n));
            posture.q = vec("q_posture", q_posture, n);
            if (!qd_posture.is_none()) posture.qd = vec("qd_posture", qd_posture, n);
            Eigen::VectorXd tau(n);
            c.task_torque(reference_arg(p, R, v, a), posture, vec("q", q, n), vec("qd", qd, n),
                          tau);
            return to_numpy(tau);
          },
          py::arg("q"), py::arg("qd"), py::arg("p"), py::arg("R"), py::arg("v") = py::none(),
          py::arg("a") = py::none(), py::arg("q_posture"), py::arg("qd_posture") = py::none(),
          "(n,) torque for the task reference p (3,), R (3, 3), v, a (6,; None: 0) and the "
          "posture.")
      .def_property_readonly(
          "error", [](const TaskController& c) { return to_numpy(c.error()); },
          "(m,) e = [p_d - p; log(R_d R^T)] of the last call.")
      .def_property_readonly(
          "error_rate", [](const TaskController& c) { return to_numpy(c.error_rate()); },
          "(m,) the twist error x_d' - J qd of the last call.");
}

// OperationalSpace, CartesianImpedance, TaskPassivity from the model, the task and the gains
void bind_task_controllers(py::module_& m) {
  py::class_<control::OperationalSpace, TaskController, std::shared_ptr<control::OperationalSpace>>(
      m, "OperationalSpace", "Khatib's operational-space control with a null-space posture.")
      .def(py::init([](const PyModel& p, const py::object& frame, const py::object& kp,
                       const py::object& kd, const py::object& kp_null, const py::object& kd_null,
                       const std::string& rows, double damping) {
             const TaskFrame task = task_of(p.model, frame, rows, damping);
             const long m = task_dimension(task.rows), n = p.model.n();
             return std::make_shared<control::OperationalSpace>(
                 p.model, task, gains_of(m, n, kp, m, kd, py::none(), kp_null, kd_null));
           }),
           py::arg("model"), py::arg("frame"), py::arg("kp"), py::arg("kd"), py::arg("kp_null"),
           py::arg("kd_null"), py::arg("rows") = "all", py::arg("damping") = 0.0,
           "kp (m,) 1/s^2, kd (m,) 1/s; the posture's kp_null, kd_null (n,).");
  py::class_<control::CartesianImpedance, TaskController,
             std::shared_ptr<control::CartesianImpedance>>(
      m, "CartesianImpedance", "tau = g + tau_f + J^T (K e + D ed) - D_n qd + N^T K_n (q_p - q).")
      .def(py::init([](const PyModel& p, const py::object& frame, const py::object& kp,
                       const py::object& kd, const py::object& kp_null, const py::object& kd_null,
                       const std::string& rows, double damping) {
             const TaskFrame task = task_of(p.model, frame, rows, damping);
             const long m = task_dimension(task.rows), n = p.model.n();
             return std::make_shared<control::CartesianImpedance>(
                 p.model, task, gains_of(m, n, kp, m, kd, py::none(), kp_null, kd_null));
           }),
           py::arg("model"), py::arg("frame"), py::arg("kp"), py::arg("kd"), py::arg("kp_null"),
           py::arg("kd_null"), py::arg("rows") = "all", py::arg("damping") = 0.0,
           "stiffness kp, damping kd (m,); posture stiffness kp_null and joint damping kd_null "
           "(n,).");
  py::class_<control::TaskPassivity, TaskController, std::shared_ptr<control::TaskPassivity>>(
      m, "TaskPassivity",
      "Task-space Slotine-Li on the Christoffel C; its state is qd_r (state_size = n).")
      .def(py::init([](const PyModel& p, const py::object& frame, const py::object& lambda,
                       const py::object& kd, const py::object& kp_null, const py::object& kd_null,
                       const std::string& rows, double damping) {
             const TaskFrame task = task_of(p.model, frame, rows, damping);
             const long m = task_dimension(task.rows), n = p.model.n();
             return std::make_shared<control::TaskPassivity>(
                 p.model, task, gains_of(m, n, py::none(), n, kd, lambda, kp_null, kd_null));
           }),
           py::arg("model"), py::arg("frame"), py::arg("lambda_"), py::arg("kd"),
           py::arg("kp_null"), py::arg("kd_null"), py::arg("rows") = "all",
           py::arg("damping") = 0.0, "lambda_ (m,) 1/s, kd (n,) N m s/rad; kp_null, kd_null (n,).");
}

}  // namespace

void bind_task_control(py::module_& m) {
  bind_task_trajectories(m);
  bind_task_controller_base(m);
  bind_task_controllers(m);
}

}  // namespace eldyn::python
