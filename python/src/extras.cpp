// What is built on the dynamics: the controllers and trajectories (eldyn.control), forward
// simulation (eldyn.simulate), and, when the library was built with GiNaC, the closed form
// (eldyn.symbolic: derive, codegen).
#include <sstream>

#include "common.hpp"
#ifdef ELDYN_HAVE_SYMBOLIC
#include <eldyn/symbolic/codegen.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <eldyn/symbolic/report.hpp>
#endif

namespace eldyn::python {

namespace {

// an (n,) vector argument, copied
Eigen::VectorXd vec(const char* name, const py::object& obj, long n) {
  const VectorArg a(name, obj, n);
  check_vector(name, a.map, n);
  return a.map;
}

// a reference (q_d, qd_d, qdd_d) from Python values (None: zeros)
control::Reference reference(const py::object& q, const py::object& qd, const py::object& qdd,
                             long n) {
  control::Reference r(static_cast<int>(n));
  if (!q.is_none()) r.q = vec("q_d", q, n);
  if (!qd.is_none()) r.qd = vec("qd_d", qd, n);
  if (!qdd.is_none()) r.qdd = vec("qdd_d", qdd, n);
  return r;
}

// eldyn.control: the controllers and trajectories of include/eldyn/control
void bind_control(py::module_& m) {
  py::class_<control::Controller, std::shared_ptr<control::Controller>>(
      m, "Controller", "A joint controller: tau = law(q, qd, reference).")
      .def_property_readonly("name",
                             [](const control::Controller& c) { return std::string(c.name()); })
      .def_property_readonly("n", &control::Controller::n)
      .def(
          "torque",
          [](control::Controller& c, const py::object& q, const py::object& qd,
             const py::object& q_d, const py::object& qd_d, const py::object& qdd_d) {
            const long n = c.n();
            const control::Reference r = reference(q_d, qd_d, qdd_d, n);
            Eigen::VectorXd tau(n);
            c.torque(r, vec("q", q, n), vec("qd", qd, n), tau);
            return to_numpy(tau);
          },
          py::arg("q"), py::arg("qd"), py::arg("q_d") = py::none(), py::arg("qd_d") = py::none(),
          py::arg("qdd_d") = py::none(),
          "(n,) torque, N m, at the state q, qd (n,) for the reference q_d, qd_d, qdd_d (n,; "
          "None: zeros).")
      .def(
          "lyapunov",
          [](control::Controller& c, const py::object& q, const py::object& qd,
             const py::object& q_d, const py::object& qd_d, const py::object& qdd_d) {
            const long n = c.n();
            return c.lyapunov(reference(q_d, qd_d, qdd_d, n), vec("q", q, n), vec("qd", qd, n));
          },
          py::arg("q"), py::arg("qd"), py::arg("q_d") = py::none(), py::arg("qd_d") = py::none(),
          py::arg("qdd_d") = py::none(), "The closed loop's Lyapunov function (J), NaN if none.");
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

// a (4, 4) homogeneous matrix as a Pose (its rotation and translation)
Pose pose_arg(const char* name, const py::object& obj) {
  const Array a = to_array(name, obj);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw ArgumentError(std::string(name) + ": expected shape (4, 4), got " + shape_string(a));
  const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> m(a.data());
  Pose X = Pose::Identity();
  X.linear() = m.topLeftCorner<3, 3>();
  X.translation() = m.topRightCorner<3, 1>();
  return X;
}

// "revolute", "prismatic" or "fixed"
JointKind joint_kind(const std::string& type) {
  if (type == "revolute") return JointKind::revolute;
  if (type == "prismatic") return JointKind::prismatic;
  if (type == "fixed") return JointKind::fixed;
  throw ArgumentError("joint_type: expected 'revolute', 'prismatic' or 'fixed', got '" + type +
                      "'");
}

// eldyn.ModelBuilder: a model made in code (include/eldyn/model_builder.hpp)
void bind_builder(py::module_& m) {
  py::class_<ModelBuilder>(m, "ModelBuilder",
                           "Builds a Model in code: add_link for each link (its joint and inertia, "
                           "in the link frame), then build(). Such models do not pickle.")
      .def(py::init<std::string, std::string>(), py::arg("name"), py::arg("root") = "world")
      .def(
          "set_gravity",
          [](ModelBuilder& b, const py::object& g) -> ModelBuilder& {
            return b.set_gravity(vector3("gravity", g));
          },
          py::arg("gravity"), py::return_value_policy::reference_internal,
          "g0 (3,) m/s^2 in the root frame.")
      .def(
          "add_link",
          [](ModelBuilder& b, const std::string& name, const std::string& parent,
             const std::string& joint_type, const std::string& joint_name,
             const py::object& placement, const py::object& axis, double mass,
             const py::object& com, const py::object& inertia, double rotor_inertia, double viscous,
             double coulomb_pos, double coulomb_neg, double friction_offset, double lower,
             double upper, double velocity, double effort, const std::string& mimic,
             double mimic_multiplier, double mimic_offset,
             bool allow_nonphysical_inertia) -> ModelBuilder& {
            LinkSpec l;
            l.name = name;
            l.parent = parent;
            l.joint.name = joint_name.empty() ? name + "_joint" : joint_name;
            l.joint.type = joint_kind(joint_type);
            if (!placement.is_none()) l.joint.placement = pose_arg("placement", placement);
            l.joint.axis = vector3("axis", axis);
            l.joint.rotor_inertia = rotor_inertia;
            l.joint.friction = {viscous, coulomb_pos, coulomb_neg, friction_offset};
            l.joint.limits.has_position = std::isfinite(lower) || std::isfinite(upper);
            l.joint.limits.lower = lower, l.joint.limits.upper = upper;
            l.joint.limits.velocity = velocity, l.joint.limits.effort = effort;
            l.joint.mimic = mimic;
            l.joint.mimic_multiplier = mimic_multiplier, l.joint.mimic_offset = mimic_offset;
            l.inertia.mass = mass;
            l.inertia.com = vector3("com", com);
            if (!inertia.is_none()) {
              const Array I = to_array("inertia", inertia);
              if (I.ndim() != 2 || I.shape(0) != 3 || I.shape(1) != 3)
                throw ArgumentError("inertia: expected shape (3, 3), got " + shape_string(I));
              l.inertia.inertia =
                  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(I.data());
            }
            l.allow_nonphysical_inertia = allow_nonphysical_inertia;
            return b.add_link(std::move(l));
          },
          py::arg("name"), py::arg("parent"), py::arg("joint_type") = "revolute",
          py::arg("joint_name") = "", py::arg("placement") = py::none(),
          py::arg("axis") = py::make_tuple(0, 0, 1), py::arg("mass") = 0.0,
          py::arg("com") = py::make_tuple(0, 0, 0), py::arg("inertia") = py::none(),
          py::arg("rotor_inertia") = 0.0, py::arg("viscous") = 0.0, py::arg("coulomb_pos") = 0.0,
          py::arg("coulomb_neg") = 0.0, py::arg("friction_offset") = 0.0,
          py::arg("lower") = -std::numeric_limits<double>::infinity(),
          py::arg("upper") = std::numeric_limits<double>::infinity(),
          py::arg("velocity") = std::numeric_limits<double>::infinity(),
          py::arg("effort") = std::numeric_limits<double>::infinity(), py::arg("mimic") = "",
          py::arg("mimic_multiplier") = 1.0, py::arg("mimic_offset") = 0.0,
          py::arg("allow_nonphysical_inertia") = false, py::return_value_policy::reference_internal,
          "A link hanging from `parent` (an earlier link or the root) by a joint: joint_type "
          "'revolute', 'prismatic' or 'fixed', placement (4, 4) of the link frame in the parent's "
          "at q = 0 (default identity), axis (3,) in the link frame; mass kg, com (3,) m and "
          "inertia (3, 3) kg m^2 about the com, in the link frame; limits, friction, rotor "
          "inertia and mimic as in URDF.")
      .def(
          "add_frame",
          [](ModelBuilder& b, const std::string& name, const std::string& parent,
             const py::object& pose) -> ModelBuilder& {
            return b.add_frame(name, parent, pose_arg("pose", pose));
          },
          py::arg("name"), py::arg("parent"), py::arg("pose"),
          py::return_value_policy::reference_internal,
          "A massless frame welded to `parent`, pose (4, 4) in its frame.")
      .def(
          "build",
          [](const ModelBuilder& b, bool allow_nonphysical_inertia, bool ignore_friction) {
            BuildOptions o;
            o.allow_nonphysical_inertia = allow_nonphysical_inertia;
            o.ignore_friction = ignore_friction;
            return std::make_shared<PyModel>(b.build(o), "", "", py::dict());
          },
          py::arg("allow_nonphysical_inertia") = false, py::arg("ignore_friction") = false,
          "Validates and builds the Model (ModelError naming the link on a problem).");
}

// eldyn.identities: the physical identities as error measures (what `eldyn check` reports)
void bind_identities(py::module_& m) {
  m.def(
      "check",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& qdd,
         const std::string& path, const std::string& factorization) {
        const long n = p.model.n();
        identities::State st{vec("q", q, n), vec("qd", qd, n),
                             qdd.is_none() ? Eigen::VectorXd::Zero(n) : vec("qdd", qdd, n)};
        identities::Path pa = identities::Path::recursive;
        if (path == "lagrange")
          pa = identities::Path::lagrange;
        else if (path != "recursive")
          throw ArgumentError("path: expected 'recursive' or 'lagrange', got '" + path + "'");
        const auto& props = identities::properties(lagrange::parse_factorization(factorization));
        Data data(p.model);
        const std::vector<identities::Measurement> ms =
            identities::measure(props, p.model, data, st, pa);
        py::list out;
        for (size_t i = 0; i < props.size(); ++i) {
          py::dict r;
          r["name"] = props[i].name, r["measure"] = props[i].measure;
          r["error"] = ms[i].error, r["tolerance"] = ms[i].tolerance;
          r["lower_bound"] = props[i].lower_bound,
          r["expected_to_fail"] = props[i].expected_to_fail;
          r["passes"] = identities::passes(props[i], ms[i]);
          out.append(r);
        }
        return out;
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("qdd") = py::none(),
      py::arg("path") = "recursive", py::arg("factorization") = "christoffel",
      "Every identity of `eldyn check` at the state q, qd, qdd (n,) on `path` ('recursive' or "
      "'lagrange'): a list of dicts name, measure, error, tolerance, lower_bound, "
      "expected_to_fail, passes. M symmetric and positive definite, Mdot - 2C skew, Mdot = C + "
      "C^T = dM/dt, C(q, 0) = 0, c_ijk = c_jik, the power balance, recursive = textbook path.");
}

// the samples of a run as arrays: t (S,), q, qd, q_d, qd_d, qdd_d, tau, tau_f (S, n), energies (S,)
struct Recorder {
  std::vector<double> t, K, P, E, W, V;
  std::vector<double> q, qd, q_d, qd_d, qdd_d, tau, tau_f;
  void operator()(const simulation::Sample& s) {
    t.push_back(s.t);
    K.push_back(s.kinetic_energy);
    P.push_back(s.potential_energy);
    E.push_back(s.energy);
    W.push_back(s.work);
    V.push_back(s.lyapunov);
    const auto add = [](std::vector<double>& v, const Eigen::VectorXd& x) {
      v.insert(v.end(), x.data(), x.data() + x.size());
    };
    add(q, s.q), add(qd, s.qd), add(q_d, s.reference.q), add(qd_d, s.reference.qd);
    add(qdd_d, s.reference.qdd), add(tau, s.tau), add(tau_f, s.tau_f);
  }
  static py::array_t<double> array(const std::vector<double>& v, long cols) {
    const py::ssize_t rows = cols ? static_cast<py::ssize_t>(v.size()) / cols : 0;
    py::array_t<double> a = cols == 0 ? py::array_t<double>(v.size())
                                      : py::array_t<double>({rows, static_cast<py::ssize_t>(cols)});
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  }
};

// eldyn.simulate: the closed loop on ABA (include/eldyn/simulation/simulator.hpp)
void bind_simulation(py::module_& m) {
  m.def(
      "simulate",
      [](PyModel& p, const py::object& q0, const py::object& qd0,
         std::shared_ptr<control::Controller> controller,
         std::shared_ptr<control::Trajectory> trajectory, const std::string& integrator,
         double duration, double dt, double rtol, double atol, double max_step,
         const std::string& position_limits, bool saturate_torque, bool friction,
         const std::string& coulomb, double velocity_scale, const py::object& w) {
        const long n = p.model.n();
        simulation::Options o;
        o.integrator = simulation::parse_integrator(integrator);
        o.duration = duration, o.dt = dt, o.rtol = rtol, o.atol = atol, o.max_step = max_step;
        o.position_limits = simulation::parse_limit_mode(position_limits);
        o.saturate_torque = saturate_torque, o.friction = friction;
        o.coulomb.law = parse_coulomb_law(coulomb);
        o.coulomb.velocity_scale = velocity_scale;
        o.wrenches = wrenches(w);
        const Eigen::VectorXd q = vec("q0", q0, n);
        const Eigen::VectorXd qd = qd0.is_none() ? Eigen::VectorXd::Zero(n) : vec("qd0", qd0, n);
        simulation::Simulator sim(p.model, o, controller.get(), trajectory.get());
        Recorder rec;
        simulation::Report r;
        {
          py::gil_scoped_release release;
          r = sim.run(q, qd, [&rec](const simulation::Sample& s) { rec(s); });
        }
        py::dict out;
        out["t"] = Recorder::array(rec.t, 0);
        out["q"] = Recorder::array(rec.q, n), out["qd"] = Recorder::array(rec.qd, n);
        out["q_d"] = Recorder::array(rec.q_d, n), out["qd_d"] = Recorder::array(rec.qd_d, n);
        out["qdd_d"] = Recorder::array(rec.qdd_d, n);
        out["tau"] = Recorder::array(rec.tau, n), out["tau_f"] = Recorder::array(rec.tau_f, n);
        out["kinetic_energy"] = Recorder::array(rec.K, 0);
        out["potential_energy"] = Recorder::array(rec.P, 0);
        out["energy"] = Recorder::array(rec.E, 0), out["work"] = Recorder::array(rec.W, 0);
        out["lyapunov"] = Recorder::array(rec.V, 0);
        py::dict report;
        report["t_end"] = r.t_end, report["steps"] = r.steps,
        report["rejected_steps"] = r.rejected_steps;
        report["evaluations"] = r.evaluations, report["samples"] = r.samples;
        report["saturated"] = r.saturated, report["limit_hits"] = r.limit_hits;
        report["stopped"] = r.stopped, report["message"] = r.message;
        out["report"] = report;
        return out;
      },
      py::arg("model"), py::arg("q0"), py::arg("qd0") = py::none(), py::arg("controller") = nullptr,
      py::arg("trajectory") = nullptr, py::arg("integrator") = "rk4", py::arg("duration") = 1.0,
      py::arg("dt") = 1e-3, py::arg("rtol") = 1e-8, py::arg("atol") = 1e-10,
      py::arg("max_step") = std::numeric_limits<double>::infinity(),
      py::arg("position_limits") = "ignore", py::arg("saturate_torque") = true,
      py::arg("friction") = true, py::arg("coulomb") = "tanh", py::arg("velocity_scale") = 0.01,
      py::arg("wrenches") = py::none(),
      "Simulates M qdd + C qd + g + tau_f = sat(tau) + J^T F from q0, qd0 (n,) for `duration` s "
      "(integrator 'rk4', 'euler' or 'rk45'; samples every dt s). Returns a dict: t (S,), q, qd, "
      "q_d, qd_d, qdd_d, tau, tau_f (S, n), kinetic_energy, potential_energy, energy, work, "
      "lyapunov (S,) in J, and report (steps, evaluations, saturated, limit_hits, stopped, "
      "message).");
}

#ifdef ELDYN_HAVE_SYMBOLIC
// an expression as text
std::string text(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

// a matrix of expressions as nested lists of text
std::vector<std::vector<std::string>> texts(const symbolic::ExMatrix& m) {
  std::vector<std::vector<std::string>> r;
  for (const auto& row : m) {
    r.emplace_back();
    for (const auto& e : row) r.back().push_back(text(e));
  }
  return r;
}

// eldyn.symbolic: the closed form on GiNaC
void bind_symbolic(py::module_& m) {
  struct PyDerivation {
    std::shared_ptr<PyModel> model;
    symbolic::Derivation d;
  };
  py::class_<PyDerivation, std::shared_ptr<PyDerivation>>(
      m, "Derivation",
      "The closed-form equations of motion of a model (expressions as text; evaluate() for "
      "numbers).")
      .def_property_readonly("n", [](const PyDerivation& p) { return p.d.n; })
      .def_property_readonly(
          "M", [](const PyDerivation& p) { return texts(p.d.M); }, "n x n text")
      .def_property_readonly(
          "g",
          [](const PyDerivation& p) {
            std::vector<std::string> r;
            for (const auto& e : p.d.g) r.push_back(text(e));
            return r;
          },
          "n text")
      .def_property_readonly(
          "christoffel",
          [](const PyDerivation& p) {
            std::vector<std::vector<std::vector<std::string>>> r;
            for (const auto& ci : p.d.christoffel) r.push_back(texts(ci));
            return r;
          },
          "christoffel[i][j][k] = c_ijk as text")
      .def_property_readonly("C", [](const PyDerivation& p) { return texts(p.d.C); })
      .def_property_readonly("tau",
                             [](const PyDerivation& p) {
                               std::vector<std::string> r;
                               for (const auto& e : p.d.tau) r.push_back(text(e));
                               return r;
                             })
      .def_property_readonly("K", [](const PyDerivation& p) { return text(p.d.K); })
      .def_property_readonly("P", [](const PyDerivation& p) { return text(p.d.P); })
      .def(
          "evaluate",
          [](const PyDerivation& p, const py::object& q, const py::object& qd,
             const py::object& qdd) {
            const long n = p.d.n;
            const auto std_vec = [n](const char* name, const py::object& o) {
              if (o.is_none()) return std::vector<double>();
              const Eigen::VectorXd v = vec(name, o, n);
              return std::vector<double>(v.data(), v.data() + n);
            };
            const symbolic::Evaluator ev(p.d, std_vec("q", q), std_vec("qd", qd),
                                         std_vec("qdd", qdd));
            const auto at = [](const auto& v, long i) -> const auto& {
              return v[static_cast<size_t>(i)];
            };
            Eigen::MatrixXd M(n, n);
            Eigen::VectorXd g(n);
            for (long i = 0; i < n; ++i) {
              g[i] = ev(at(p.d.g, i));
              for (long j = 0; j < n; ++j) M(i, j) = ev(at(at(p.d.M, i), j));
            }
            py::dict r;
            r["M"] = to_numpy_matrix(M), r["g"] = to_numpy(g);
            if (p.d.tau.empty()) return r;  // derived without closed_form_dynamics
            Eigen::MatrixXd C(n, n);
            Eigen::VectorXd tau(n);
            py::array_t<double> c({n, n, n});
            for (long i = 0; i < n; ++i) {
              tau[i] = ev(at(p.d.tau, i));
              for (long j = 0; j < n; ++j) {
                C(i, j) = ev(at(at(p.d.C, i), j));
                for (long k = 0; k < n; ++k)
                  c.mutable_data()[(i * n + j) * n + k] = ev(at(at(at(p.d.christoffel, i), j), k));
              }
            }
            r["C"] = to_numpy_matrix(C), r["tau"] = to_numpy(tau), r["christoffel"] = c;
            return r;
          },
          py::arg("q"), py::arg("qd") = py::none(), py::arg("qdd") = py::none(),
          "dict of M, C (n, n), g, tau (n,), christoffel (n, n, n) evaluated at q, qd, qdd (n,) "
          "(M and g only for a derivation without closed_form_dynamics).")
      .def(
          "report",
          [](const PyDerivation& p, const std::string& format, std::size_t max_terms) {
            symbolic::ReportOptions o;
            if (format == "latex")
              o.format = symbolic::ReportFormat::latex;
            else if (format != "markdown")
              throw ArgumentError("format: expected 'markdown' or 'latex', got '" + format + "'");
            o.max_terms = max_terms;
            o.full_command = "Derivation.report(max_terms=0)";
            return symbolic::report(p.model->model, p.d, o);
          },
          py::arg("format") = "markdown", py::arg("max_terms") = 40,
          "The derivation written out (Markdown with LaTeX math, or a LaTeX document).");
  m.def(
      "derive",
      [](std::shared_ptr<PyModel> p, bool symbolic_parameters, bool closed_form_dynamics) {
        symbolic::DerivationOptions o;
        o.symbolic_parameters = symbolic_parameters;
        o.closed_form_dynamics = closed_form_dynamics;
        auto r = std::make_shared<PyDerivation>();
        r->model = p;
        {
          py::gil_scoped_release release;
          r->d = symbolic::derive(p->model, o);
        }
        return r;
      },
      py::arg("model"), py::arg("symbolic_parameters") = false,
      py::arg("closed_form_dynamics") = true,
      "The closed-form derivation of a model (GiNaC): M, g, c_ijk, C, tau, K, P "
      "(closed_form_dynamics=False: M, g, K, P only; christoffel, C and tau empty).");
  m.def(
      "codegen",
      [](std::shared_ptr<PyModel> p, const std::string& name, const std::string& source,
         bool symbolic_parameters) {
        symbolic::Source s = symbolic::Source::cheaper;
        if (source == "closed_form")
          s = symbolic::Source::closed_form;
        else if (source == "recursive")
          s = symbolic::Source::recursive;
        else if (source != "cheaper")
          throw ArgumentError("source: expected 'cheaper', 'closed_form' or 'recursive', got '" +
                              source + "'");
        symbolic::DerivationOptions o;
        o.symbolic_parameters = symbolic_parameters;
        // as `eldyn codegen`: the closed forms of c_ijk, C and tau of chains longer than 8
        // joints take minutes and GBs and are never the cheaper ones (docs/derive.md)
        o.closed_form_dynamics = s == symbolic::Source::closed_form ||
                                 p->model.has_mimic_joints() ||
                                 (s == symbolic::Source::cheaper && p->model.n() <= 8);
        symbolic::GeneratedCode code;
        {
          py::gil_scoped_release release;
          const symbolic::Derivation d = symbolic::derive(p->model, o);
          code = symbolic::generate_cpp(p->model, d, name, s);
        }
        const auto counts = [](const symbolic::OperationCount& c) {
          py::dict d;
          d["adds"] = c.adds, d["muls"] = c.muls, d["trig"] = c.trig;
          d["temporaries"] = c.temporaries;
          return d;
        };
        py::dict r;
        r["name"] = code.name, r["n"] = code.n, r["header"] = code.header,
        r["source"] = code.source, r["parameters"] = code.parameters;
        py::list fs;
        for (const auto& f : code.functions) {
          py::dict fd = counts(f.ops);
          fd["name"] = f.name, fd["from"] = f.source;
          fd["closed_form"] = counts(f.closed_form), fd["recursive"] = counts(f.recursive);
          fs.append(fd);
        }
        r["functions"] = fs;
        return r;
      },
      py::arg("model"), py::arg("name"), py::arg("source") = "cheaper",
      py::arg("symbolic_parameters") = false,
      "Plain C++ of M, C, g, tau and c_ijk (as `eldyn codegen`): source 'cheaper', "
      "'closed_form' or 'recursive'; symbolic_parameters: the parameters as `const double* p` "
      "instead of folded in. A dict of name, n, header (NAME.h), source (NAME.cpp), parameters "
      "(the names of p[i]), functions (name, from, adds, muls, trig, temporaries of the emitted "
      "code, and the closed_form and recursive counts).");
}
#endif

}  // namespace

void bind_extras(py::module_& m) {
  py::module_ c = m.def_submodule("control", "Model-based controllers and reference trajectories.");
  bind_control(c);
  bind_simulation(m);
  bind_builder(m);
  py::module_ id = m.def_submodule("identities", "The physical identities as error measures.");
  bind_identities(id);
#ifdef ELDYN_HAVE_SYMBOLIC
  py::module_ s = m.def_submodule("symbolic", "The closed form on GiNaC: derive, codegen.");
  bind_symbolic(s);
  m.attr("has_symbolic") = true;
#else
  m.attr("has_symbolic") = false;
#endif
}

}  // namespace eldyn::python
