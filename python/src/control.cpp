// eldyn.control: the controllers and trajectories of include/eldyn/control, the inertia-scaled
// gains and models with parameter errors.
#include <eldyn/control/adaptive_slotine_li.hpp>
#include <eldyn/control/factory.hpp>

#include "common.hpp"

namespace eldyn::python {

namespace {

// a reference (q_d, qd_d, qdd_d) at t from Python values (None: zeros)
control::Reference reference(const py::object& q, const py::object& qd, const py::object& qdd,
                             long n, double t) {
  control::Reference r(static_cast<int>(n));
  r.t = t;
  if (!q.is_none()) r.q = vec("q_d", q, n);
  if (!qd.is_none()) r.qd = vec("qd_d", qd, n);
  if (!qdd.is_none()) r.qdd = vec("qdd_d", qdd, n);
  return r;
}

// Controller: the base class, its torque and Lyapunov function
void bind_controller_base(py::module_& m) {
  py::class_<control::Controller, std::shared_ptr<control::Controller>>(
      m, "Controller", "A joint controller: tau = law(q, qd, reference).")
      .def_property_readonly("name",
                             [](const control::Controller& c) { return std::string(c.name()); })
      .def_property_readonly("n", &control::Controller::n)
      .def(
          "torque",
          [](control::Controller& c, const py::object& q, const py::object& qd,
             const py::object& q_d, const py::object& qd_d, const py::object& qdd_d, double t) {
            const long n = c.n();
            const control::Reference r = reference(q_d, qd_d, qdd_d, n, t);
            Eigen::VectorXd tau(n);
            c.torque(r, vec("q", q, n), vec("qd", qd, n), tau);
            return to_numpy(tau);
          },
          py::arg("q"), py::arg("qd"), py::arg("q_d") = py::none(), py::arg("qd_d") = py::none(),
          py::arg("qdd_d") = py::none(), py::arg("t") = 0.0,
          "(n,) torque, N m, at the state q, qd (n,) for the reference q_d, qd_d, qdd_d (n,; "
          "None: zeros) at time t (s; a task-space controller reads its task trajectory at t "
          "and takes q_d, qd_d as its posture).")
      .def(
          "lyapunov",
          [](control::Controller& c, const py::object& q, const py::object& qd,
             const py::object& q_d, const py::object& qd_d, const py::object& qdd_d, double t) {
            const long n = c.n();
            return c.lyapunov(reference(q_d, qd_d, qdd_d, n, t), vec("q", q, n), vec("qd", qd, n));
          },
          py::arg("q"), py::arg("qd"), py::arg("q_d") = py::none(), py::arg("qd_d") = py::none(),
          py::arg("qdd_d") = py::none(), py::arg("t") = 0.0,
          "The closed loop's Lyapunov function (J), NaN if none.")
      .def_property_readonly("state_size", &control::Controller::state_size,
                             "The size of the controller's own state (0 for a static law).")
      .def_property(
          "state",
          [](const control::Controller& c) {
            Eigen::VectorXd z(c.state_size());
            c.get_state(z);
            return to_numpy(z);
          },
          [](control::Controller& c, const py::object& z) {
            c.set_state(vec("state", z, c.state_size()));
          },
          "(state_size,) the controller's state (an adaptive law's estimate); a simulation "
          "integrates it and leaves it at the run's end.");
}

// AdaptiveSlotineLi: Slotine-Li with the parameter estimate adapted on line
void bind_adaptive(py::module_& m) {
  py::class_<control::AdaptiveSlotineLi, control::Controller,
             std::shared_ptr<control::AdaptiveSlotineLi>>(
      m, "AdaptiveSlotineLi",
      "tau = Y(q, qd, qd_r, qdd_r) pi^ - Kd s, a^' = -gamma Y_a^T s (inertial and rotor "
      "parameters estimated).")
      .def(py::init(
               [](const PyModel& p, const py::object& lambda, const py::object& kd, double gamma) {
                 const long n = p.model.n();
                 return std::make_shared<control::AdaptiveSlotineLi>(
                     p.model, vec("lambda_", lambda, n), vec("kd", kd, n), gamma);
               }),
           py::arg("model"), py::arg("lambda_"), py::arg("kd"), py::arg("gamma") = 1.0,
           "lambda_ (n,) 1/s, kd (n,) N m s/rad, gamma > 0; the estimate starts at the model's "
           "pi.")
      .def_property_readonly("gamma", &control::AdaptiveSlotineLi::gamma)
      .def_property_readonly("estimated_parameters",
                             &control::AdaptiveSlotineLi::estimated_parameters,
                             "The indices in pi of the estimated parameters (the state's order).")
      .def_property_readonly(
          "parameters",
          [](const control::AdaptiveSlotineLi& c) { return to_numpy(c.parameters()); },
          "(P,) pi^: the model's pi with the current estimate in place.")
      .def(
          "set_true_parameters",
          [](control::AdaptiveSlotineLi& c, const py::object& pi) {
            c.set_true_parameters(vec("pi", pi, static_cast<long>(c.parameters().size())));
          },
          py::arg("pi"), "The plant's pi (P,), for the Lyapunov function.");
}

// PdGravity, ComputedTorque, SlotineLi: the controllers, built from the model and their gains
// (by name: bind_control_factory, the library's control/factory.hpp)
void bind_controllers(py::module_& m) {
  py::class_<control::PdGravity, control::Controller, std::shared_ptr<control::PdGravity>>(
      m, "PdGravity", "tau = Kp (q_d - q) + Kd (qd_d - qd) + g(q).")
      .def(py::init([](const PyModel& p, const py::object& kp, const py::object& kd) {
             const long n = p.model.n();
             return std::make_shared<control::PdGravity>(p.model, vec("kp", kp, n),
                                                         vec("kd", kd, n));
           }),
           py::arg("model"), py::arg("kp"), py::arg("kd"), "kp (n,) N m/rad, kd (n,) N m s/rad.");
  py::class_<control::ComputedTorque, control::Controller,
             std::shared_ptr<control::ComputedTorque>>(
      m, "ComputedTorque", "tau = M (qdd_d + Kd e' + Kp e) + C qd + g + tau_f.")
      .def(py::init([](const PyModel& p, const py::object& kp, const py::object& kd) {
             const long n = p.model.n();
             return std::make_shared<control::ComputedTorque>(p.model, vec("kp", kp, n),
                                                              vec("kd", kd, n));
           }),
           py::arg("model"), py::arg("kp"), py::arg("kd"), "kp (n,) 1/s^2, kd (n,) 1/s.");
  py::class_<control::SlotineLi, control::Controller, std::shared_ptr<control::SlotineLi>>(
      m, "SlotineLi", "tau = M qdd_r + C qd_r + g + tau_f - Kd s (passivity-based tracking).")
      .def(py::init([](const PyModel& p, const py::object& lambda, const py::object& kd,
                       const std::string& factorization) {
             const long n = p.model.n();
             return std::make_shared<control::SlotineLi>(
                 p.model, vec("lambda_", lambda, n), vec("kd", kd, n),
                 lagrange::parse_factorization(factorization));
           }),
           py::arg("model"), py::arg("lambda_"), py::arg("kd"),
           py::arg("factorization") = "christoffel",
           "lambda_ (n,) 1/s, kd (n,) N m s/rad; factorization 'christoffel' or 'alternative'.");
}

// Trajectory and Setpoint, Quintic, Sinusoid: the references, built from their vectors (by name:
// bind_control_factory)
void bind_trajectories(py::module_& m) {
  py::class_<control::Trajectory, std::shared_ptr<control::Trajectory>>(
      m, "Trajectory", "A reference q_d(t) with qd_d(t), qdd_d(t).")
      .def_property_readonly("n", &control::Trajectory::n)
      .def(
          "evaluate",
          [](const control::Trajectory& tr, double t) {
            control::Reference r(tr.n());
            tr.evaluate(t, r);
            return py::make_tuple(to_numpy(r.q), to_numpy(r.qd), to_numpy(r.qdd));
          },
          py::arg("t"), "(q_d, qd_d, qdd_d), each (n,), at time t >= 0 s.");
  py::class_<control::Setpoint, control::Trajectory, std::shared_ptr<control::Setpoint>>(
      m, "Setpoint", "A set point: q_d = q_goal (n,), qd_d = qdd_d = 0.")
      .def(py::init([](const py::object& q) {
             const Array a = to_array("q_goal", q);
             return std::make_shared<control::Setpoint>(vec("q_goal", q, a.size()));
           }),
           py::arg("q_goal"));
  py::class_<control::Quintic, control::Trajectory, std::shared_ptr<control::Quintic>>(
      m, "Quintic",
      "Point to point in tf seconds, zero velocity and acceleration at both ends, then holds.")
      .def(py::init([](const py::object& q0, const py::object& q_goal, double tf) {
             const long n = to_array("q0", q0).size();
             return std::make_shared<control::Quintic>(vec("q0", q0, n), vec("q_goal", q_goal, n),
                                                       tf);
           }),
           py::arg("q0"), py::arg("q_goal"), py::arg("tf"));
  py::class_<control::Sinusoid, control::Trajectory, std::shared_ptr<control::Sinusoid>>(
      m, "Sinusoid", "q_d = centre + amplitude sin(2 pi frequency t), per joint.")
      .def(py::init([](const py::object& c, const py::object& a, const py::object& f) {
             const long n = to_array("centre", c).size();
             return std::make_shared<control::Sinusoid>(vec("centre", c, n), vec("amplitude", a, n),
                                                        vec("frequency", f, n));
           }),
           py::arg("centre"), py::arg("amplitude"), py::arg("frequency"));
  py::class_<control::FileTrajectory, control::Trajectory,
             std::shared_ptr<control::FileTrajectory>>(
      m, "FileTrajectory",
      "A CSV of t, q_<joint>, qd_<joint>, qdd_<joint> (eldyn excite), interpolated.")
      .def(py::init<const std::string&, const std::vector<std::string>&>(), py::arg("path"),
           py::arg("joints"), "The file at `path` for the joints named `joints` (q order).")
      .def_property_readonly("t_end", &control::FileTrajectory::t_end, "The last sample's t, s.");
}

// the gains of a model at q, and a model with parameter errors (the controller's model)
void bind_control_models(py::module_& m) {
  m.def(
      "inertia_scaled_gains",
      [](const PyModel& p, const py::object& q, double omega) {
        const long n = p.model.n();
        Eigen::VectorXd kp(n), kd(n);
        control::inertia_scaled_gains(p.model, vec("q", q, n), omega, kp, kd);
        return py::make_tuple(to_numpy(kp), to_numpy(kd));
      },
      py::arg("model"), py::arg("q"), py::arg("omega"),
      "(kp, kd), each (n,): omega^2 M_ii(q) and 2 omega M_ii(q), bandwidth omega rad/s.");
  m.def(
      "with_parameter_error",
      [](const PyModel& p, double percent, std::uint64_t seed) {
        return std::make_shared<PyModel>(control::with_parameter_error(p.model, percent, seed), "",
                                         "", py::dict());
      },
      py::arg("model"), py::arg("percent"), py::arg("seed"),
      "A copy with masses, inertias and COMs off by up to percent % (seeded); not picklable.");
}

// an optional vector argument: empty when None (the factory's "take the default")
Eigen::VectorXd optional_vector(const char* name, const py::object& v, long n) {
  return v.is_none() ? Eigen::VectorXd() : vec(name, v, n);
}

// an optional vector whose size the caller sets (trajectories: the first one given)
Eigen::VectorXd optional_vector(const char* name, const py::object& v) {
  return v.is_none() ? Eigen::VectorXd() : vec(name, v, to_array(name, v).size());
}

// controllers by name and the names of both (control/factory.hpp: the names and defaults of
// `eldyn simulate`)
void bind_control_factory(py::module_& m) {
  m.def("controller_names", &control::controller_names, "The names make_controller knows.");
  m.def("trajectory_names", &control::trajectory_names, "The names make_trajectory knows.");
  m.def(
      "make_controller",
      [](const std::string& name, const PyModel& p, double omega, const py::object& kp,
         const py::object& kd, const py::object& lambda, const py::object& q,
         const std::string& factorization, double gamma, const py::object& true_parameters,
         const py::object& frame, const std::string& rows, double damping,
         const py::object& kp_null, const py::object& kd_null,
         const std::shared_ptr<const control::TaskTrajectory>& task_trajectory)
          -> std::shared_ptr<control::Controller> {
        const long n = p.model.n();
        control::ControllerOptions o;
        // a task-space controller's gains are per task row, task-passivity's kd per joint
        const bool task = control::is_task_controller(name);
        if (!frame.is_none())
          o.task = {frame_arg(p.model, frame), task_rows_from_string(rows),
                    ReferenceFrame::local_world_aligned, damping};
        const long m = task ? task_dimension(o.task.rows) : n;
        o.task_trajectory = task_trajectory;
        o.kp_null = optional_vector("kp_null", kp_null, n);
        o.kd_null = optional_vector("kd_null", kd_null, n);
        o.omega = omega;
        o.kp = optional_vector("kp", kp, m);
        o.kd = optional_vector("kd", kd, name == "task-passivity" ? n : m);
        o.lambda = optional_vector("lambda_", lambda, m), o.q = optional_vector("q", q, n);
        o.factorization = lagrange::parse_factorization(factorization);
        o.gamma = gamma;
        o.true_parameters =
            optional_vector("true_parameters", true_parameters, num_parameters(p.model));
        return control::make_controller(name, p.model, o);
      },
      py::arg("name"), py::arg("model"), py::arg("omega") = 10.0, py::arg("kp") = py::none(),
      py::arg("kd") = py::none(), py::arg("lambda_") = py::none(), py::arg("q") = py::none(),
      py::arg("factorization") = "christoffel", py::arg("gamma") = 0.0,
      py::arg("true_parameters") = py::none(), py::arg("frame") = py::none(),
      py::arg("rows") = "all", py::arg("damping") = 0.0, py::arg("kp_null") = py::none(),
      py::arg("kd_null") = py::none(), py::arg("task_trajectory") = py::none(),
      "The controller `name` (controller_names()) on `model`; gains left None take their "
      "defaults from the bandwidth omega (rad/s) and M_ii(q); None for 'none'. "
      "adaptive-slotine-li: gamma (0: the default 1), true_parameters the plant's pi (P,) for "
      "its Lyapunov function. osc, impedance, task-passivity: frame (index or name), rows, "
      "damping, the posture gains kp_null, kd_null (n,) and the TaskTrajectory to follow; kp, "
      "kd, lambda_ per task row.");
}

// trajectories by name (control/factory.hpp), and the steady-state offset of PD + gravity under
// a model error
void bind_trajectory_factory(py::module_& m) {
  m.def(
      "make_trajectory",
      [](const std::string& name, const py::object& q0, const py::object& q_goal, double tf,
         const py::object& amplitude, const py::object& frequency, const std::string& path,
         const std::vector<std::string>& joints) -> std::shared_ptr<control::Trajectory> {
        control::TrajectoryOptions o;
        o.q0 = optional_vector("q0", q0), o.q_goal = optional_vector("q_goal", q_goal);
        o.tf = tf;
        o.amplitude = optional_vector("amplitude", amplitude);
        o.frequency = optional_vector("frequency", frequency);
        o.path = path;
        o.joints = joints;
        return control::make_trajectory(name, o);
      },
      py::arg("name"), py::arg("q0") = py::none(), py::arg("q_goal") = py::none(),
      py::arg("tf") = 2.0, py::arg("amplitude") = py::none(), py::arg("frequency") = py::none(),
      py::arg("path") = "", py::arg("joints") = std::vector<std::string>(),
      "The trajectory `name` (trajectory_names()): setpoint (q_goal), quintic (q0, q_goal, tf "
      "s), sine (q0, amplitude, frequency Hz), file (path, joints: a CSV of t, q_, qd_, qdd_); "
      "None for 'none'.");
  m.def(
      "pd_gravity_offset",
      [](const PyModel& plant, const PyModel& controller_model, const py::object& kp,
         const py::object& q) {
        const long n = plant.model.n();
        Eigen::VectorXd offset(n);
        control::pd_gravity_offset(plant.model, controller_model.model, vec("kp", kp, n),
                                   vec("q", q, n), offset);
        return to_numpy(offset);
      },
      py::arg("plant"), py::arg("controller_model"), py::arg("kp"), py::arg("q"),
      "(n,) Kp^-1 (g^ - g)(q): where PD + gravity on a wrong model settles, off the set point.");
}

// MomentumObserver: r -> J^T F from q, qd and the torque
void bind_observer(py::module_& m) {
  using control::MomentumObserver;
  py::class_<MomentumObserver, std::shared_ptr<MomentumObserver>>(
      m, "MomentumObserver",
      "De Luca & Mattone's generalized-momentum observer: r -> tau_ext = J^T F (first-order lag "
      "1 / K_O).")
      .def(py::init([](const PyModel& p, const py::object& gains, const std::string& f) {
             return std::make_shared<MomentumObserver>(p.model, vec("gains", gains, p.model.n()),
                                                       lagrange::parse_factorization(f));
           }),
           py::arg("model"), py::arg("gains"), py::arg("factorization") = "christoffel",
           "gains K_O (n,) 1/s; factorization of the C^T qd term: 'christoffel' (right) or "
           "'alternative' (wrong while moving).")
      .def(
          "reset",
          [](MomentumObserver& o, const py::object& q, const py::object& qd) {
            o.reset(vec("q", q, o.n()), vec("qd", qd, o.n()));
          },
          py::arg("q"), py::arg("qd"), "Start at (q, qd): p(0) = M qd, r = 0.")
      .def(
          "update",
          [](MomentumObserver& o, const py::object& q, const py::object& qd, const py::object& tau,
             double dt) {
            return to_numpy(
                o.update(vec("q", q, o.n()), vec("qd", qd, o.n()), vec("tau", tau, o.n()), dt));
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("dt"),
          "One period of dt s ending at (q, qd), tau held over it: r (n,).")
      .def_property_readonly("residual",
                             [](const MomentumObserver& o) { return to_numpy(o.residual()); })
      .def(
          "wrench",
          [](MomentumObserver& o, const py::object& q, int frame) {
            const Eigen::Matrix<double, 6, 1> F = o.wrench(vec("q", q, o.n()), frame);
            return to_numpy(Eigen::VectorXd(F));
          },
          py::arg("q"), py::arg("frame"), "(6,) [f; m] at a frame (index) with J^T F closest to r.")
      .def(
          "collision",
          [](const MomentumObserver& o, const py::object& thresholds) {
            return o.collision(vec("thresholds", thresholds, o.n()));
          },
          py::arg("thresholds"), "True when |r_i| > thresholds_i for some joint.");
}

}  // namespace

// eldyn.control: the submodule with its controllers, trajectories and gains
void bind_control(py::module_& parent) {
  py::module_ m =
      parent.def_submodule("control", "Model-based controllers and reference trajectories.");
  bind_controller_base(m);
  bind_controllers(m);
  bind_task_control(m);
  bind_adaptive(m);
  bind_observer(m);
  bind_trajectories(m);
  bind_control_models(m);
  bind_control_factory(m);
  bind_trajectory_factory(m);
}

}  // namespace eldyn::python
