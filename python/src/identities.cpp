// eldyn.identities: the physical identities as error measures at one state (what `eldyn check`
// reports), on either path.
#include "common.hpp"

namespace eldyn::python {

namespace {

// "recursive" or "lagrange" (the CLI's `--method` names, parsed in apps/eldyn/check.cpp)
identities::Path path_arg(const std::string& path) {
  if (path == "recursive") return identities::Path::recursive;
  if (path == "lagrange") return identities::Path::lagrange;
  throw ArgumentError("path: expected 'recursive' or 'lagrange', got '" + path + "'");
}

// every identity measured at the state: a list of dicts, one per property
py::list check(PyModel& p, const py::object& q, const py::object& qd, const py::object& qdd,
               const std::string& path, const std::string& factorization) {
  const long n = p.model.n();
  identities::State st{vec("q", q, n), vec("qd", qd, n),
                       qdd.is_none() ? Eigen::VectorXd::Zero(n) : vec("qdd", qdd, n)};
  const identities::Path pa = path_arg(path);
  const auto& props = identities::properties(lagrange::parse_factorization(factorization));
  Data data(p.model);
  const std::vector<identities::Measurement> ms = identities::measure(props, p.model, data, st, pa);
  // each property with its measurement and verdict
  py::list out;
  for (size_t i = 0; i < props.size(); ++i) {
    py::dict r;
    r["name"] = props[i].name, r["measure"] = props[i].measure;
    r["error"] = ms[i].error, r["tolerance"] = ms[i].tolerance;
    r["lower_bound"] = props[i].lower_bound, r["expected_to_fail"] = props[i].expected_to_fail;
    r["passes"] = identities::passes(props[i], ms[i]);
    out.append(r);
  }
  return out;
}

}  // namespace

// eldyn.identities: the submodule and check()
void bind_identities(py::module_& parent) {
  py::module_ m = parent.def_submodule("identities", "The physical identities as error measures.");
  m.def("check", &check, py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("qdd") = py::none(),
        py::arg("path") = "recursive", py::arg("factorization") = "christoffel",
        "Every identity of `eldyn check` at the state q, qd, qdd (n,) on `path` ('recursive' or "
        "'lagrange'): a list of dicts name, measure, error, tolerance, lower_bound, "
        "expected_to_fail, passes. M symmetric and positive definite, Mdot - 2C skew, Mdot = C + "
        "C^T = dM/dt, C(q, 0) = 0, c_ijk = c_jik, the power balance, dtau/dqd = 2C + diag(b), "
        "dtau/dq and dqdd/dq against differences, recursive = textbook path (and its "
        "derivatives).");
}

}  // namespace eldyn::python
