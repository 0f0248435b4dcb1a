// The kinematics of eldyn._eldyn: frame, body and COM poses, COM, frame and point Jacobians and
// their derivatives (frames given by index or name, bodies by index or link name), and the
// friction torque.
#include "common.hpp"

namespace eldyn::python {

namespace {

const auto kData = py::arg("data") = py::none();

// the index of a body given by index or link name (the library looks frames and joints up by
// name, bodies not)
int body_arg(const Model& m, const py::handle& body) {
  if (py::isinstance<py::str>(body)) {
    const std::string name = body.cast<std::string>();
    for (int b = 0; b < m.num_bodies(); ++b)
      if (m.body(b).name == name) return b;
    throw ArgumentError("body: no moving body named '" + name + "'");
  }
  const int b = body.cast<int>();
  check_index("body", b, m.num_bodies());
  return b;
}

// the poses at q: one frame, every frame, every body, every centre of mass
void bind_poses(py::module_& m) {
  m.def(
      "frame_pose",
      [](PyModel& p, const py::object& q, const py::object& frame, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        return pose_to_numpy(
            frame_pose(p.model, workspace(p, data), qa.map, frame_arg(p.model, frame)));
      },
      py::arg("model"), py::arg("q"), py::arg("frame"), kData,
      "(4, 4) pose of a frame (index or name) in the root frame at q (n,); m.");
  m.def(
      "frame_poses",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        const py::ssize_t nf = static_cast<py::ssize_t>(p.model.frames().size());
        py::array_t<double> out({nf, py::ssize_t{4}, py::ssize_t{4}});
        using M4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
        forward_kinematics(p.model, d, qa.map);
        for (py::ssize_t f = 0; f < nf; ++f)
          Eigen::Map<M4>(out.mutable_data() + 16 * f) =
              frame_pose(p.model, d, qa.map, static_cast<int>(f)).matrix();
        return out;
      },
      py::arg("model"), py::arg("q"), kData,
      "(F, 4, 4) poses of every frame (model.frame_names order) at q (n,).");
  m.def(
      "body_poses",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        forward_kinematics(p.model, d, qa.map);
        const py::ssize_t nb = p.model.num_bodies();
        py::array_t<double> out({nb, py::ssize_t{4}, py::ssize_t{4}});
        using M4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
        for (py::ssize_t b = 0; b < nb; ++b)
          Eigen::Map<M4>(out.mutable_data() + 16 * b) = d.X_world[static_cast<size_t>(b)].matrix();
        return out;
      },
      py::arg("model"), py::arg("q"), kData,
      "(num_bodies, 4, 4) pose of every body (joint) frame in the root frame at q (n,).");
  m.def(
      "com_positions",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        forward_kinematics(p.model, d, qa.map);
        const py::ssize_t nb = p.model.num_bodies();
        py::array_t<double> out({nb, py::ssize_t{3}});
        for (py::ssize_t b = 0; b < nb; ++b)
          Eigen::Map<Eigen::Vector3d>(out.mutable_data() + 3 * b) =
              d.com_world[static_cast<size_t>(b)];
        return out;
      },
      py::arg("model"), py::arg("q"), kData,
      "(num_bodies, 3) centre of mass p_c,i of every body in the root frame at q (n,); m.");
}

// the Jacobians of the centres of mass and of frames, and a frame Jacobian's time derivative
void bind_frame_jacobians(py::module_& m) {
  m.def(
      "com_jacobians",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        com_jacobians(p.model, d, qa.map);
        const py::ssize_t nb = p.model.num_bodies(), n = p.model.n();
        py::array_t<double> jv({nb, py::ssize_t{3}, n}), jw({nb, py::ssize_t{3}, n});
        using RowMajor = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
        for (py::ssize_t b = 0; b < nb; ++b) {
          Eigen::Map<RowMajor>(jv.mutable_data() + 3 * n * b, 3, n) = d.Jv[static_cast<size_t>(b)];
          Eigen::Map<RowMajor>(jw.mutable_data() + 3 * n * b, 3, n) = d.Jw[static_cast<size_t>(b)];
        }
        return py::make_tuple(jv, jw);
      },
      py::arg("model"), py::arg("q"), kData,
      "(Jv, Jw), each (num_bodies, 3, n): v_c,i = Jv[i] qd (m/s), w_i = Jw[i] qd (rad/s) at q "
      "(n,).");
  m.def(
      "frame_jacobian",
      [](PyModel& p, const py::object& q, const py::object& frame, const std::string& reference,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        frame_jacobian(p.model, workspace(p, data), qa.map, frame_arg(p.model, frame), J,
                       reference_arg(reference));
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("frame"),
      py::arg("reference") = "local_world_aligned", kData,
      "(6, n) geometric Jacobian [J_v; J_w] of a frame (index or name) at q (n,): "
      "reference 'local_world_aligned' (origin velocity, root axes), 'local' (frame axes) or "
      "'world' (spatial velocity at the root origin).");
  m.def(
      "frame_jacobian_dot",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& frame,
         const std::string& reference, const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Matrix6X Jdot(6, p.model.n());
        frame_jacobian_dot(p.model, workspace(p, data), qa.map, qda.map, frame_arg(p.model, frame),
                           Jdot, reference_arg(reference));
        return to_numpy_matrix(Jdot);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("frame"),
      py::arg("reference") = "local_world_aligned", kData,
      "(6, n) time derivative of frame_jacobian in `reference` at q, qd (n,).");
}

// the Jacobians of points fixed to bodies (textbook path), dJ/dq_k and dJ/dt
void bind_point_jacobians(py::module_& m) {
  m.def(
      "point_jacobian",
      [](PyModel& p, const py::object& q, const py::object& body, const py::object& point,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        point_jacobian(p.model, workspace(p, data), qa.map, body_arg(p.model, body),
                       vector3("point", point), J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("point"), kData,
      "(6, n) geometric Jacobian of the point `point` (3,) (m, root frame, at q) fixed to "
      "`body` (index or link name), textbook path.");
  m.def(
      "point_jacobian_derivative",
      [](PyModel& p, const py::object& q, const py::object& body, const py::object& point, int k,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        point_jacobian_derivative(p.model, workspace(p, data), qa.map, body_arg(p.model, body),
                                  vector3("point", point), k, J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("point"), py::arg("k"), kData,
      "(6, n) dJ/dq_k of point_jacobian, analytically.");
  m.def(
      "point_jacobian_dot",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& body,
         const py::object& point, const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Matrix6X J(6, p.model.n());
        point_jacobian_dot(p.model, workspace(p, data), qa.map, qda.map, body_arg(p.model, body),
                           vector3("point", point), J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("body"), py::arg("point"), kData,
      "(6, n) Jdot = sum_k dJ/dq_k qd_k of point_jacobian at q, qd (n,).");
}

}  // namespace

// the kinematics functions of eldyn, and the friction torque
void bind_kinematics(py::module_& m) {
  bind_poses(m);
  bind_frame_jacobians(m);
  bind_point_jacobians(m);
  // the friction torque of the model's joints (include/eldyn/friction.hpp)
  m.def(
      "friction_torque",
      [](PyModel& p, const py::object& qd) {
        const VectorArg qda("qd", qd, p.model.n());
        Eigen::VectorXd tau_f(p.model.n());
        friction_torque(p.model, qda.map, tau_f);
        return to_numpy(tau_f);
      },
      py::arg("model"), py::arg("qd"),
      "(n,) friction torque tau_f(qd) = b qd + coulomb(qd) + offset, N m (N).");
}

}  // namespace eldyn::python
