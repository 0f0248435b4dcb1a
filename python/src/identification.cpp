// eldyn.identify (identification.hpp, docs/identification.md): the base parameters of a model
// identified from a logged run (a CSV file or arrays), by ols, wls or the physically consistent
// fit, with the identified model, its URDF and the torque errors on the log and a validation log.
// The identification is the library's inline code compiled here (its Eigen buffers are this
// module's); the physical fit runs inside libeldyn (identification/physical.hpp).
#include <eldyn/identification.hpp>
#include <eldyn/io/urdf.hpp>

#include "common.hpp"

namespace eldyn::python {

namespace {

namespace id = identification;

// an (N, n) array argument of the log, copied
Eigen::MatrixXd log_matrix(const char* name, const py::handle& obj, Eigen::Index N,
                           Eigen::Index n) {
  const Array a = to_array(name, obj);
  if (a.ndim() != 2 || a.shape(0) != N || a.shape(1) != n)
    throw ArgumentError(std::string("data['") + name + "']: expected shape (" + std::to_string(N) +
                        ", " + std::to_string(n) + "), got " + shape_string(a));
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::MatrixXd m = Eigen::Map<const RowMajor>(a.data(), N, n);
  if (!m.allFinite())
    throw ArgumentError(std::string("data['") + name + "']: a value is not finite");
  return m;
}

// the log of a mapping {t (N,), q (N, n), tau (N, n)[, qd, qdd]}: the missing derivatives
// derived as from a file
id::Log log_of_arrays(const Model& model, const py::object& obj, const id::Differentiation& d) {
  for (const char* key : {"t", "q", "tau"})
    if (!obj.contains(key))
      throw ArgumentError(std::string("data: no '") + key +
                          "' (a log is a CSV path or a mapping with t, q, tau[, qd, qdd])");
  const Array t = to_array("t", obj["t"]);
  if (t.ndim() != 1 || t.shape(0) < 1)
    throw ArgumentError("data['t']: expected a 1-D array of the sample times, got shape " +
                        shape_string(t));
  id::Log log;
  const Eigen::Index N = t.shape(0), n = model.n();
  log.t = Eigen::Map<const Eigen::VectorXd>(t.data(), N);
  for (Eigen::Index k = 1; k < N; ++k)
    if (!(log.t[k] > log.t[k - 1]))
      throw ArgumentError("data['t']: sample " + std::to_string(k) + " does not increase");
  log.q = log_matrix("q", obj["q"], N, n);
  log.tau = log_matrix("tau", obj["tau"], N, n);
  const bool has_qd = obj.contains("qd") && !obj["qd"].is_none();
  const bool has_qdd = obj.contains("qdd") && !obj["qdd"].is_none();
  if (has_qd) log.qd = log_matrix("qd", obj["qd"], N, n);
  if (has_qdd) log.qdd = log_matrix("qdd", obj["qdd"], N, n);
  id::complete(log, has_qd, has_qdd, d);
  return log;
}

// a log argument: a path (str) to a CSV file, or a mapping of arrays
id::Log log_of(const Model& model, const py::object& obj, const id::Differentiation& d) {
  if (py::isinstance<py::str>(obj)) return id::read_log(model, obj.cast<std::string>(), d);
  if (!py::hasattr(obj, "keys"))
    throw py::type_error("a log is a path to a CSV file or a mapping with t, q, tau[, qd, qdd]");
  return log_of_arrays(model, obj, d);
}

py::dict fit_dict(const id::Fit& f) {
  py::dict d;
  d["relative_error"] = f.relative_error;
  d["rms_per_joint"] = to_numpy(f.rms_per_joint);
  d["relative_error_per_joint"] = to_numpy(f.relative_per_joint);
  return d;
}

// the identified model (physical parameters only) and its URDF (a URDF prior only)
void add_model(const PyModel& prior, const id::Result& r, py::dict& out) {
  out["model"] = py::none();
  out["urdf"] = py::none();
  if (!r.inconsistency.empty()) return;
  Model identified = prior.model.with_parameters(r.pi);
  if (prior.format == "urdf")
    out["urdf"] = write_urdf_with_parameters(identified, prior.text, prior.model.source());
  // not picklable: its parameters are not in the source text
  out["model"] = std::make_shared<PyModel>(std::move(identified), "", "", py::dict());
}

py::dict result_dict(const PyModel& prior, const id::Result& r, const id::Options& o) {
  py::dict d;
  d["method"] = to_string(o.method);
  d["pi"] = to_numpy(r.pi);
  d["parameter_names"] = parameter_names(prior.model);
  d["beta"] = to_numpy(r.beta);
  d["beta_std"] = to_numpy(r.beta_std);
  d["beta_prior"] = to_numpy(r.beta_prior);
  d["base_parameters"] = r.base.names;
  d["K"] = to_numpy_matrix(r.base.K);
  d["condition_number"] = r.condition_number;
  d["sigma"] = to_numpy(r.sigma);
  d["physical"] = r.inconsistency.empty();
  d["inconsistency"] = r.inconsistency;
  d["solver"] = o.method == id::Method::physical ? py::object(py::str(r.solver)) : py::none();
  d["training"] = fit_dict(r.training);
  add_model(prior, r, d);
  return d;
}

py::dict identify(const PyModel& prior, const py::object& data, const std::string& method,
                  const std::string& friction, bool rotor, const py::object& validate,
                  bool weighted, double regularization, int half_window, int degree) {
  id::Options o;
  o.method = id::parse_method(method);
  o.selection = {true, rotor, parse_friction_parameters(friction)};
  o.weighted = weighted;
  if (!(regularization > 0 && regularization <= 1))
    throw ArgumentError("regularization: must be in (0, 1]");
  o.regularization = regularization;
  if (half_window < 1 || degree < 2)
    throw ArgumentError("half_window: must be >= 1 and degree >= 2, got " +
                        std::to_string(half_window) + " and " + std::to_string(degree));
  const id::Differentiation filter{half_window, degree};
  const id::Log log = log_of(prior.model, data, filter);
  std::optional<id::Log> val;
  if (!validate.is_none()) val = log_of(prior.model, validate, filter);
  id::Result r;
  std::optional<id::Fit> fit;
  {
    py::gil_scoped_release release;
    r = id::identify(prior.model, log, o);
    if (val) fit = id::evaluate(prior.model, *val, r.pi);
  }
  py::dict d = result_dict(prior, r, o);
  d["validation"] = fit ? py::object(fit_dict(*fit)) : py::none();
  return d;
}

}  // namespace

void bind_identification(py::module_& m) {
  m.def("_identify", &identify, py::arg("model"), py::arg("data"), py::arg("method"),
        py::arg("friction"), py::arg("rotor"), py::arg("validate"), py::arg("weighted"),
        py::arg("regularization"), py::arg("half_window"), py::arg("degree"),
        "eldyn.identify's core (python/eldyn/__init__.py).");
}

}  // namespace eldyn::python
