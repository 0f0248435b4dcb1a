// eldyn.symbolic, when the library was built with GiNaC: the closed form (derive, a Derivation
// with its expressions as text, evaluated and written out) and the generated C++ (codegen);
// eldyn.has_symbolic says whether it is there.
#include "common.hpp"
#ifdef ELDYN_HAVE_SYMBOLIC
#include <eldyn/symbolic/codegen.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <eldyn/symbolic/report.hpp>
#include <sstream>
#endif

namespace eldyn::python {

#ifdef ELDYN_HAVE_SYMBOLIC
namespace {

// A derivation and the model it was derived from (the report reads both).
struct PyDerivation {
  std::shared_ptr<PyModel> model;
  symbolic::Derivation d;
};

// an expression as text
std::string text(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

// a vector of expressions as a list of text
std::vector<std::string> texts(const std::vector<GiNaC::ex>& v) {
  std::vector<std::string> r;
  for (const auto& e : v) r.push_back(text(e));
  return r;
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

// element i of a nested vector of expressions
template <typename V>
const auto& at(const V& v, long i) {
  return v[static_cast<size_t>(i)];
}

// M (n, n) and g (n,) of a derivation at q
void evaluate_statics(const PyDerivation& p, const symbolic::Evaluator& ev, py::dict& r) {
  const long n = p.d.n;
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd g(n);
  for (long i = 0; i < n; ++i) {
    g[i] = ev(at(p.d.g, i));
    for (long j = 0; j < n; ++j) M(i, j) = ev(at(at(p.d.M, i), j));
  }
  r["M"] = to_numpy_matrix(M), r["g"] = to_numpy(g);
}

// C (n, n), tau (n,) and c (n, n, n) of a derivation at q, qd, qdd
void evaluate_dynamics(const PyDerivation& p, const symbolic::Evaluator& ev, py::dict& r) {
  const long n = p.d.n;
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
}

// Derivation.evaluate: the expressions at q, qd, qdd (None: not given)
py::dict evaluate(const PyDerivation& p, const py::object& q, const py::object& qd,
                  const py::object& qdd) {
  const long n = p.d.n;
  const auto std_vec = [n](const char* name, const py::object& o) {
    if (o.is_none()) return std::vector<double>();
    const Eigen::VectorXd v = vec(name, o, n);
    return std::vector<double>(v.data(), v.data() + n);
  };
  const symbolic::Evaluator ev(p.d, std_vec("q", q), std_vec("qd", qd), std_vec("qdd", qdd));
  py::dict r;
  evaluate_statics(p, ev, r);
  if (!p.d.tau.empty()) evaluate_dynamics(p, ev, r);  // empty: without closed_form_dynamics
  return r;
}

// Derivation.report: the derivation written out as Markdown or LaTeX
std::string report(const PyDerivation& p, const std::string& format, std::size_t max_terms) {
  symbolic::ReportOptions o;
  if (format == "latex")
    o.format = symbolic::ReportFormat::latex;
  else if (format != "markdown")
    throw ArgumentError("format: expected 'markdown' or 'latex', got '" + format + "'");
  o.max_terms = max_terms;
  o.full_command = "Derivation.report(max_terms=0)";
  return symbolic::report(p.model->model, p.d, o);
}

// Derivation: its expressions as text, evaluate and report
void bind_derivation(py::module_& m) {
  py::class_<PyDerivation, std::shared_ptr<PyDerivation>>(
      m, "Derivation",
      "The closed-form equations of motion of a model (expressions as text; evaluate() for "
      "numbers).")
      .def_property_readonly("n", [](const PyDerivation& p) { return p.d.n; })
      .def_property_readonly(
          "M", [](const PyDerivation& p) { return texts(p.d.M); }, "n x n text")
      .def_property_readonly(
          "g", [](const PyDerivation& p) { return texts(p.d.g); }, "n text")
      .def_property_readonly(
          "christoffel",
          [](const PyDerivation& p) {
            std::vector<std::vector<std::vector<std::string>>> r;
            for (const auto& ci : p.d.christoffel) r.push_back(texts(ci));
            return r;
          },
          "christoffel[i][j][k] = c_ijk as text")
      .def_property_readonly("C", [](const PyDerivation& p) { return texts(p.d.C); })
      .def_property_readonly("tau", [](const PyDerivation& p) { return texts(p.d.tau); })
      .def_property_readonly("K", [](const PyDerivation& p) { return text(p.d.K); })
      .def_property_readonly("P", [](const PyDerivation& p) { return text(p.d.P); })
      .def("evaluate", &evaluate, py::arg("q"), py::arg("qd") = py::none(),
           py::arg("qdd") = py::none(),
           "dict of M, C (n, n), g, tau (n,), christoffel (n, n, n) evaluated at q, qd, qdd (n,) "
           "(M and g only for a derivation without closed_form_dynamics).")
      .def("report", &report, py::arg("format") = "markdown", py::arg("max_terms") = 40,
           "The derivation written out (Markdown with LaTeX math, or a LaTeX document).");
}

// eldyn.symbolic.derive: the derivation, the GIL released
std::shared_ptr<PyDerivation> derive(std::shared_ptr<PyModel> p, bool symbolic_parameters,
                                     bool closed_form_dynamics) {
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
}

// 'cheaper', 'closed_form' or 'recursive': where codegen takes each function from (the CLI
// parses its own spelling, 'closed-form', in apps/eldyn/codegen.cpp)
symbolic::Source source_arg(const std::string& source) {
  if (source == "cheaper") return symbolic::Source::cheaper;
  if (source == "closed_form") return symbolic::Source::closed_form;
  if (source == "recursive") return symbolic::Source::recursive;
  throw ArgumentError("source: expected 'cheaper', 'closed_form' or 'recursive', got '" + source +
                      "'");
}

// Whether codegen derives the closed forms of c_ijk, C and tau, as `eldyn codegen` decides
// (apps/eldyn/codegen.cpp, the same rule and the same 8 joints): those of chains longer than 8
// joints take minutes and GBs and are never the cheaper ones (docs/derive.md).
bool closed_form_dynamics(const Model& model, symbolic::Source s) {
  return s == symbolic::Source::closed_form || model.has_mimic_joints() ||
         (s == symbolic::Source::cheaper && model.n() <= 8);
}

// an operation count as a dict
py::dict counts(const symbolic::OperationCount& c) {
  py::dict d;
  d["adds"] = c.adds, d["muls"] = c.muls, d["trig"] = c.trig;
  d["temporaries"] = c.temporaries;
  return d;
}

// the generated code as a dict: name, n, header, source, parameters, functions
py::dict code_dict(const symbolic::GeneratedCode& code) {
  py::dict r;
  r["name"] = code.name, r["n"] = code.n, r["header"] = code.header, r["source"] = code.source,
  r["parameters"] = code.parameters;
  py::list fs;
  for (const auto& f : code.functions) {
    py::dict fd = counts(f.ops);
    fd["name"] = f.name, fd["from"] = f.source;
    fd["closed_form"] = counts(f.closed_form), fd["recursive"] = counts(f.recursive);
    fs.append(fd);
  }
  r["functions"] = fs;
  return r;
}

// eldyn.symbolic.codegen: the derivation and the C++ of a model, the GIL released
py::dict codegen(std::shared_ptr<PyModel> p, const std::string& name, const std::string& source,
                 bool symbolic_parameters, bool regressor, bool derivatives) {
  const symbolic::Source s = source_arg(source);
  symbolic::DerivationOptions o;
  o.symbolic_parameters = symbolic_parameters;
  o.closed_form_dynamics = closed_form_dynamics(p->model, s);
  symbolic::GeneratedCode code;
  {
    py::gil_scoped_release release;
    const symbolic::Derivation d = symbolic::derive(p->model, o);
    code = symbolic::generate_cpp(p->model, d, name, s, regressor, derivatives);
  }
  py::dict r = code_dict(code);
  r["base_parameters"] = code.base_parameters;
  return r;
}

// derive and codegen
void bind_closed_form(py::module_& m) {
  m.def("derive", &derive, py::arg("model"), py::arg("symbolic_parameters") = false,
        py::arg("closed_form_dynamics") = true,
        "The closed-form derivation of a model (GiNaC): M, g, c_ijk, C, tau, K, P "
        "(closed_form_dynamics=False: M, g, K, P only; christoffel, C and tau empty).");
  m.def("codegen", &codegen, py::arg("model"), py::arg("name"), py::arg("source") = "cheaper",
        py::arg("symbolic_parameters") = false, py::arg("regressor") = false,
        py::arg("derivatives") = false,
        "Plain C++ of M, C, g, tau and c_ijk (as `eldyn codegen`): source 'cheaper', "
        "'closed_form' or 'recursive'; symbolic_parameters: the parameters as `const double* p` "
        "instead of folded in; regressor: also NAME_regressor and NAME_base_regressor (as "
        "--regressor); derivatives: also NAME_inverse_dynamics_derivatives and "
        "NAME_forward_dynamics_derivatives (as --derivatives). A dict of name, n, header "
        "(NAME.h), source (NAME.cpp), parameters (the names of p[i]), base_parameters (with "
        "the regressor: each beta_k as a combination of named parameters), functions (name, "
        "from, adds, muls, trig, temporaries of the emitted code, and the closed_form and "
        "recursive counts).");
}

}  // namespace
#endif

// eldyn.symbolic when built with GiNaC, and eldyn.has_symbolic either way
void bind_symbolic(py::module_& parent) {
#ifdef ELDYN_HAVE_SYMBOLIC
  py::module_ m = parent.def_submodule("symbolic", "The closed form on GiNaC: derive, codegen.");
  bind_derivation(m);
  bind_closed_form(m);
  parent.attr("has_symbolic") = true;
#else
  parent.attr("has_symbolic") = false;
#endif
}

}  // namespace eldyn::python
