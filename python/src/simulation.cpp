// eldyn.simulate: the closed loop on ABA (include/eldyn/simulation/simulator.hpp), the GIL
// released while it runs, its samples returned as NumPy arrays.
#include <limits>

#include "common.hpp"

namespace eldyn::python {

namespace {

// the samples of a run as arrays: t (S,), q, qd, q_d, qd_d, qdd_d, tau, tau_f, tau_ext (S, n),
// energies (S,)
struct Recorder {
  std::vector<double> t, K, P, E, W, V;
  std::vector<double> q, qd, q_d, qd_d, qdd_d, tau, tau_f, tau_ext;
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
    add(qdd_d, s.reference.qdd), add(tau, s.tau), add(tau_f, s.tau_f), add(tau_ext, s.tau_ext);
  }
  static py::array_t<double> array(const std::vector<double>& v, long cols) {
    const py::ssize_t rows = cols ? static_cast<py::ssize_t>(v.size()) / cols : 0;
    py::array_t<double> a = cols == 0 ? py::array_t<double>(v.size())
                                      : py::array_t<double>({rows, static_cast<py::ssize_t>(cols)});
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  }
  // the samples by name: t, the (S, n) signals and the (S,) energies
  py::dict samples(long n) const {
    py::dict out;
    out["t"] = array(t, 0);
    out["q"] = array(q, n), out["qd"] = array(qd, n);
    out["q_d"] = array(q_d, n), out["qd_d"] = array(qd_d, n);
    out["qdd_d"] = array(qdd_d, n);
    out["tau"] = array(tau, n), out["tau_f"] = array(tau_f, n);
    out["tau_ext"] = array(tau_ext, n);
    out["kinetic_energy"] = array(K, 0);
    out["potential_energy"] = array(P, 0);
    out["energy"] = array(E, 0), out["work"] = array(W, 0);
    out["lyapunov"] = array(V, 0);
    return out;
  }
};

// the simulator's report as a dict
py::dict report_dict(const simulation::Report& r) {
  py::dict report;
  report["t_end"] = r.t_end, report["steps"] = r.steps, report["rejected_steps"] = r.rejected_steps;
  report["evaluations"] = r.evaluations, report["samples"] = r.samples;
  report["saturated"] = r.saturated, report["limit_hits"] = r.limit_hits;
  report["stopped"] = r.stopped, report["message"] = r.message;
  return report;
}

// eldyn.simulate: the options from the arguments, the run without the GIL, its samples
py::dict simulate(PyModel& p, const py::object& q0, const py::object& qd0,
                  std::shared_ptr<control::Controller> controller,
                  std::shared_ptr<control::Trajectory> trajectory, const std::string& integrator,
                  double duration, double dt, double rtol, double atol, double max_step,
                  const std::string& position_limits, bool saturate_torque, bool friction,
                  const std::string& coulomb, double velocity_scale, const py::object& w,
                  const py::object& timed) {
  const long n = p.model.n();
  simulation::Options o;
  o.integrator = simulation::parse_integrator(integrator);
  o.duration = duration, o.dt = dt, o.rtol = rtol, o.atol = atol, o.max_step = max_step;
  o.position_limits = simulation::parse_limit_mode(position_limits);
  o.saturate_torque = saturate_torque, o.friction = friction;
  o.coulomb.law = parse_coulomb_law(coulomb);
  o.coulomb.velocity_scale = velocity_scale;
  o.wrenches = wrenches(w);
  // (wrench, t0, t1): the wrench acts for t0 <= t < t1
  if (!timed.is_none())
    for (const auto& [wrench, t0, t1] :
         timed.cast<std::vector<std::tuple<ExternalWrench, double, double>>>())
      o.timed_wrenches.push_back({wrench, t0, t1});
  const Eigen::VectorXd q = vec("q0", q0, n);
  const Eigen::VectorXd qd = qd0.is_none() ? Eigen::VectorXd::Zero(n) : vec("qd0", qd0, n);
  simulation::Simulator sim(p.model, o, controller.get(), trajectory.get());
  Recorder rec;
  simulation::Report r;
  {
    py::gil_scoped_release release;
    r = sim.run(q, qd, [&rec](const simulation::Sample& s) { rec(s); });
  }
  py::dict out = rec.samples(n);
  out["report"] = report_dict(r);
  return out;
}

}  // namespace

// eldyn.simulate and its defaults
void bind_simulation(py::module_& m) {
  m.def("simulate", &simulate, py::arg("model"), py::arg("q0"), py::arg("qd0") = py::none(),
        py::arg("controller") = nullptr, py::arg("trajectory") = nullptr,
        py::arg("integrator") = "rk4", py::arg("duration") = 1.0, py::arg("dt") = 1e-3,
        py::arg("rtol") = 1e-8, py::arg("atol") = 1e-10,
        py::arg("max_step") = std::numeric_limits<double>::infinity(),
        py::arg("position_limits") = "ignore", py::arg("saturate_torque") = true,
        py::arg("friction") = true, py::arg("coulomb") = "tanh", py::arg("velocity_scale") = 0.01,
        py::arg("wrenches") = py::none(), py::arg("timed_wrenches") = py::none(),
        "Simulates M qdd + C qd + g + tau_f = sat(tau) + J^T F from q0, qd0 (n,) for `duration` "
        "s (integrator 'rk4', 'euler' or 'rk45'; samples every dt s); wrenches act throughout, "
        "timed_wrenches [(ExternalWrench, t0, t1), ...] for t0 <= t < t1. Returns a dict: t "
        "(S,), q, qd, q_d, qd_d, qdd_d, tau, tau_f, tau_ext (S, n; tau_ext = J^T F), "
        "kinetic_energy, potential_energy, energy, "
        "work, lyapunov (S,) in J, and report (steps, evaluations, saturated, limit_hits, "
        "stopped, message).");
}

}  // namespace eldyn::python
