// C++ code from the symbolic engine's expressions (include/eldyn/symbolic/codegen.hpp): the
// driver. Each function is specified by its outputs' closed forms and, where there is one, the
// recursive algorithm on symbols that gives the same outputs (recursions.hpp); the emitter
// (emitter.hpp) nests and hash-conses either into a graph and writes it, and the cheaper of the
// two is kept.
#include <cctype>
#include <cstdio>
#include <eldyn/error.hpp>
#include <eldyn/symbolic/codegen.hpp>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "codegen_steps.hpp"
#include "emitter.hpp"
#include "recursions.hpp"

namespace eldyn::symbolic {

using GiNaC::ex;

bool is_c_identifier(const std::string& s) {
  // [A-Za-z_][A-Za-z0-9_]*
  if (s.empty()) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    const bool alpha = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
    const bool digit = ch >= '0' && ch <= '9';
    if (!(alpha || (i > 0 && digit))) return false;
  }
  return true;
}

std::string c_identifier(const std::string& s) {
  // every other character a '_', a leading digit after a '_'
  std::string out;
  for (const char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    const bool ok = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9');
    out += ok ? ch : '_';
  }
  if (out.empty()) return "robot";
  if (out[0] >= '0' && out[0] <= '9') out.insert(out.begin(), '_');
  return out;
}

namespace {

std::string idx(size_t i) {
  return std::to_string(i);
}

Variables variables(const Derivation& d) {
  // joint by joint: qdd, qd, the Coulomb indicators, the sine and cosine or the prismatic q
  std::vector<Variable> qdd, qd, coulomb, joints;
  for (size_t i = 0; i < static_cast<size_t>(d.n); ++i) {
    const std::string k = idx(i + 1), q = "q[" + idx(i) + "]", v = "qd[" + idx(i) + "]";
    qdd.push_back({d.qdd[i], "qdd[" + idx(i) + "]", "", false});
    qd.push_back({d.qd[i], v, "", false});
    coulomb.push_back({d.coulomb[i].sign, "sgn" + k,
                       "const double sgn" + k + " = (" + v + " > 0) - (" + v + " < 0);", false});
    coulomb.push_back({d.coulomb[i].positive, "pos" + k,
                       "const double pos" + k + " = " + v + " > 0 ? 1.0 : 0.0;", false});
    coulomb.push_back({d.coulomb[i].negative, "neg" + k,
                       "const double neg" + k + " = " + v + " < 0 ? 1.0 : 0.0;", false});
    if (d.types[i] == JointType::revolute) {
      joints.push_back({d.c[i], "c" + k, "const double c" + k + " = std::cos(" + q + ");", true});
      joints.push_back({d.s[i], "s" + k, "const double s" + k + " = std::sin(" + q + ");", true});
    } else {
      joints.push_back({d.q[i], q, "", false});
    }
  }
  // the lists, concatenated in nesting order
  const auto concat = [](std::initializer_list<const std::vector<Variable>*> parts) {
    std::vector<Variable> out;
    for (const auto* p : parts) out.insert(out.end(), p->begin(), p->end());
    return out;
  };
  Variables v;
  for (size_t k = 0; k < d.parameters.size(); ++k)
    v.params.push_back({d.parameters[k].symbol, "p[" + idx(k) + "]", "", false});
  v.q = concat({&joints, &v.params});
  v.qd = concat({&qd, &joints, &v.params});
  v.all = concat({&qdd, &qd, &coulomb, &joints, &v.params});
  return v;
}

// The outputs and recursions of the functions (`closed`: the derivation has the closed-form
// dynamics; without, C, tau and c_ijk come from the recursions alone and their outputs have
// no closed form).
class Specs {
 public:
  Specs(const Model& model, const Derivation& d)
      : model_(model), d_(d), n_(static_cast<size_t>(d.n)), closed_(!d.christoffel.empty()) {}

  // M's upper triangle, each entry stored twice
  std::vector<Output> M() const {
    std::vector<Output> out;
    for (size_t i = 0; i < n_; ++i)
      for (size_t j = i; j < n_; ++j) {
        Output o{{at("M", i, j)}, d_.M[i][j]};
        if (j != i) o.targets.push_back(at("M", j, i));
        out.push_back(o);
      }
    return out;
  }
  // C, row by row
  std::vector<Output> C() const {
    std::vector<Output> out;
    for (size_t k = 0; k < n_; ++k)
      for (size_t j = 0; j < n_; ++j)
        out.push_back({{at("C", k, j)}, closed_ ? d_.reduce(d_.C[k][j]) : ex(0)});
    return out;
  }
  // g, closed form always
  std::vector<Output> g() const {
    std::vector<Output> out;
    for (size_t k = 0; k < n_; ++k) out.push_back({{"g[" + idx(k) + "]"}, d_.g[k]});
    return out;
  }
  // tau (friction included)
  std::vector<Output> tau() const {
    std::vector<Output> out;
    for (size_t k = 0; k < n_; ++k)
      out.push_back({{"tau[" + idx(k) + "]"}, closed_ ? d_.reduce(d_.tau[k]) : ex(0)});
    return out;
  }
  // c_ijk for i <= j, each stored twice (c_jik = c_ijk)
  std::vector<Output> christoffel() const {
    std::vector<Output> out;
    for (size_t i = 0; i < n_; ++i)
      for (size_t j = i; j < n_; ++j)
        for (size_t k = 0; k < n_; ++k) {
          Output o{{"c[" + idx((i * n_ + j) * n_ + k) + "]"},
                   closed_ ? d_.christoffel[i][j][k] : ex(0)};
          if (j != i) o.targets.push_back("c[" + idx((j * n_ + i) * n_ + k) + "]");
          out.push_back(o);
        }
    return out;
  }

  // the recursions' roots, in the outputs' order
  std::vector<int> M(FunctionBuilder& b) const { return upper(crba_mass_matrix(b, model_, d_)); }
  std::vector<int> C(FunctionBuilder& b) const {
    return full(coriolis_matrix_recursive(b, model_, d_));
  }
  std::vector<int> g(FunctionBuilder& b) const { return gravity_recursive(b, model_, d_); }
  std::vector<int> tau(FunctionBuilder& b) const { return rnea_tau(b, model_, d_); }
  std::vector<int> christoffel(FunctionBuilder& b) const {
    const auto c = christoffel_recursive(b, model_, d_);
    std::vector<int> roots;
    for (size_t i = 0; i < n_; ++i)
      for (size_t j = i; j < n_; ++j)
        for (size_t k = 0; k < n_; ++k) roots.push_back(c[i][j][k]);
    return roots;
  }

 private:
  // "M[i n + j]": entry (i, j) of a row-major n x n array
  std::string at(const char* a, size_t i, size_t j) const {
    return std::string(a) + "[" + idx(i * n_ + j) + "]";
  }
  // the roots of X's upper triangle, row by row; of all of X
  std::vector<int> upper(const NodeMatrix& X) const {
    std::vector<int> r;
    for (size_t i = 0; i < n_; ++i)
      for (size_t j = i; j < n_; ++j) r.push_back(X[i][j]);
    return r;
  }
  std::vector<int> full(const NodeMatrix& X) const {
    std::vector<int> r;
    for (size_t k = 0; k < n_; ++k)
      for (size_t j = 0; j < n_; ++j) r.push_back(X[k][j]);
    return r;
  }

  const Model& model_;
  const Derivation& d_;
  size_t n_;
  bool closed_;
};

// The six functions of the generated code, in the order of the files.
std::vector<Spec> function_specs(const Specs& S, const Variables& v) {
  // M, C, g, tau, c_ijk
  std::vector<Spec> specs;
  specs.push_back(
      {"mass_matrix", "const double* q, double* M", "M(q), row-major, rotor inertia included", &v.q,
       S.M(), [&S](FunctionBuilder& b) { return S.M(b); }, "the composite-rigid-body algorithm"});
  specs.push_back({"coriolis_matrix", "const double* q, const double* qd, double* C",
                   "C(q, qd), row-major, C_kj = sum_i c_ijk qd_i", &v.qd, S.C(),
                   [&S](FunctionBuilder& b) { return S.C(b); },
                   "the Coriolis-matrix recursion (Echeandia & Wensing)"});
  specs.push_back({"gravity", "const double* q, double* g", "g(q) = dP/dq", &v.q, S.g(),
                   [&S](FunctionBuilder& b) { return S.g(b); }, "the composite inertias"});
  specs.push_back(
      {"inverse_dynamics", "const double* q, const double* qd, const double* qdd, double* tau",
       "tau = M qdd + C qd + g + tau_f(qd), friction and rotor inertia included", &v.all, S.tau(),
       [&S](FunctionBuilder& b) { return S.tau(b); }, "the recursive Newton-Euler algorithm"});
  specs.push_back({"christoffel", "const double* q, double* c",
                   "c[(i n + j) n + k] = c_ijk = c_jik", &v.q, S.christoffel(),
                   [&S](FunctionBuilder& b) { return S.christoffel(b); },
                   "the Christoffel recursion (Echeandia & Wensing)"});
  // M, C and g in one call: one set of sines and cosines, the composite inertias shared
  Spec mcg{"mass_coriolis_gravity",
           "const double* q, const double* qd, double* M, double* C, double* g",
           "M(q), C(q, qd) and g(q) in one call (as the three functions above), sharing the sines, "
           "cosines and composite inertias",
           &v.qd, S.M()};
  for (const auto& part : {S.C(), S.g()})
    mcg.outputs.insert(mcg.outputs.end(), part.begin(), part.end());
  mcg.recursive = [&S](FunctionBuilder& b) {
    std::vector<int> roots = S.M(b);
    for (const auto& part : {S.C(b), S.g(b)}) roots.insert(roots.end(), part.begin(), part.end());
    return roots;
  };
  mcg.algorithm = "CRBA, the Coriolis-matrix recursion and the composite inertias";
  specs.push_back(mcg);
  return specs;
}

// The opening lines of NAME.h and NAME.cpp: what they are, the include guard, the target
// clones of every function.
void preambles(const std::string& name, size_t n, std::ostringstream& h, std::ostringstream& src) {
  h << "// " << name << ".h: the dynamics of a " << n
    << "-joint robot, generated by `eldyn codegen` (docs/derive.md).\n"
    << "// Plain C/C++, no allocation; matrices row-major; q, qd, qdd of " << n
    << " values (rad, m).\n"
    << "//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau\n"
    << "#ifndef " << name << "_H\n#define " << name << "_H\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  src << "// " << name << ".cpp: generated by `eldyn codegen` (docs/derive.md); plain C++17.\n"
      << "#include \"" << name << ".h\"\n\n#include <cmath>\n\n"
      << "// With GCC on x86-64 Linux, each function is built three times, for x86-64-v4 "
         "(AVX-512),\n"
      << "// x86-64-v3 (AVX2, FMA) and plain x86-64, and the loader binds the one this CPU "
         "runs\n"
      << "// (target_clones). Compiled for a CPU with AVX2 (-march=native, ...) or with "
         "-DELDYN_CODEGEN_NO_CLONES:\n"
      << "// one build only.\n"
      << "#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && "
         "defined(__GLIBC__) && \\\n"
      << "    !defined(__AVX2__) && !defined(ELDYN_CODEGEN_NO_CLONES)\n"
      << "#define " << name
      << "_CLONES __attribute__((target_clones(\"arch=x86-64-v4\", \"arch=x86-64-v3\", "
         "\"default\")))\n"
      << "#else\n#define " << name << "_CLONES\n#endif\n";
}

// The dof and, with symbolic parameters, their order, names, meanings and the model's values.
void parameter_tables(const std::string& name, const Derivation& d, std::ostringstream& h,
                      std::ostringstream& src, GeneratedCode& code) {
  const size_t n = static_cast<size_t>(d.n), P = d.parameters.size();
  if (P == 0) {
    h << "enum { " << name << "_dof = " << n << " };\n\n";
    return;
  }
  h << "enum { " << name << "_dof = " << n << ", " << name << "_num_parameters = " << P << " };\n\n"
    << "// The model's parameters p[0 .. " << P - 1
    << "], the last argument before the outputs of every function\n"
    << "// (the model's zero parameters are not among them: they are 0 in the code):\n";
  src << "\nconst char* const " << name << "_parameter_names[" << name << "_num_parameters] = {\n";
  // per parameter: its line in NAME.h, its name and its value in NAME.cpp
  std::ostringstream values;
  for (size_t k = 0; k < P; ++k) {
    const Parameter& par = d.parameters[k];
    char shown[32];
    std::snprintf(shown, sizeof shown, "%.12g", par.value);
    h << "//   p[" << k << "] = " << par.symbol.get_name() << ": " << par.meaning << " (" << shown
      << ")\n";
    src << "    \"" << par.symbol.get_name() << "\",\n";
    values << "    " << literal(par.value) << ",\n";
    code.parameters.push_back(par.symbol.get_name());
  }
  src << "};\nconst double " << name << "_parameter_values[" << name << "_num_parameters] = {\n"
      << values.str() << "};\n";
  h << "/// The names of p[k] (\"m1\", \"a2\", ...) and their values in the model.\n"
    << "extern const char* const " << name << "_parameter_names[" << name << "_num_parameters];\n"
    << "extern const double " << name << "_parameter_values[" << name << "_num_parameters];\n\n";
}

// One function emitted from its closed form or its recursion, whichever `source` asks for or
// is cheaper: its counts and source; its body and the comment on where it comes from into
// `body` and `from`.
GeneratedFunction emit_function(const Spec& s, const std::string& name, Source source, bool closed,
                                bool mimic, std::string& body, std::string& from) {
  // M and g always have their closed form; C, tau, c_ijk (and M, C, g together) only with
  // the closed-form dynamics
  const std::string suffix = s.suffix;
  const bool has_closed = closed || s.closed_form || suffix == "mass_matrix" || suffix == "gravity";
  FunctionBuilder fb(*s.vars);
  OperationCount ops;
  body = !has_closed ? ""
         : s.closed  ? fb.emit(s.outputs, s.closed(fb), ops)
                     : fb.emit(s.outputs, ops);
  from = "";
  GeneratedFunction gf{name + "_" + s.suffix, ops, has_closed ? "closed form" : "", ops, {}};
  // the recursive algorithm on symbols, when it is asked for or cheaper than the closed form
  if (s.recursive && !mimic) {
    from = "\n// from the closed form";
    // no closed form: the recursion's code; else both counted, the cheaper (or asked for) kept
    if (!has_closed) {
      FunctionBuilder rb(*s.vars);
      body = rb.emit(s.outputs, s.recursive(rb), gf.recursive);
      ops = gf.recursive;
      gf.source = s.algorithm;
      from = std::string("\n// from ") + s.algorithm + " on symbols (the closed form not formed)";
    } else if (source != Source::closed_form) {
      FunctionBuilder rb(*s.vars);
      std::string rbody = rb.emit(s.outputs, s.recursive(rb), gf.recursive);
      const OperationCount& r = gf.recursive;
      from += " (" + std::to_string(ops.adds + ops.muls) + " operations; " + s.algorithm +
              " on symbols: " + std::to_string(r.adds + r.muls) + ")";
      if (source == Source::recursive || r.adds + r.muls < ops.adds + ops.muls) {
        body = std::move(rbody);
        ops = r;
        gf.source = s.algorithm;
        from = std::string("\n// from ") + s.algorithm + " on symbols (the closed form: " +
               std::to_string(gf.closed_form.adds + gf.closed_form.muls) + " operations)";
      }
    }
  }
  gf.ops = ops;
  return gf;
}

// The function's declaration into NAME.h, its definition into NAME.cpp (`args` its parameter
// list; the state arrays it does not read are cast to void).
void write_function(const std::string& name, const Spec& s, const GeneratedFunction& gf,
                    const std::string& args, const std::string& body, const std::string& from,
                    std::ostringstream& h, std::ostringstream& src) {
  const OperationCount& ops = gf.ops;
  h << "/// " << s.what << "\n"
    << "void " << gf.name << "(" << args << ");\n";
  src << "\n// " << s.what << from << "\n// operations: " << ops.adds << " adds, " << ops.muls
      << " muls, " << ops.trig << " sin/cos, " << ops.temporaries << " temporaries\n"
      << name << "_CLONES void " << gf.name << "(" << args << ") {\n";
  // the state arrays the body does not read (a[ not preceded by a letter, digit or _, as in
  // dtau_dqd[): cast to void (no unused-parameter warning)
  const auto reads = [&body](const std::string& a) {
    for (size_t at = body.find(a + "["); at != std::string::npos; at = body.find(a + "[", at + 1))
      if (at == 0 ||
          !(std::isalnum(static_cast<unsigned char>(body[at - 1])) || body[at - 1] == '_'))
        return true;
    return false;
  };
  for (const char* a : {"qdd", "qd", "q", "p"}) {
    const std::string decl = std::string("const double* ") + a + ",";
    if (args.find(decl) != std::string::npos && !reads(a))
      src << "  (void)" << a << ";  // not needed by this model\n";
  }
  src << body << "}\n";
}

// The checks of generate_cpp's arguments.
void check(const Model& model, const Derivation& d, const std::string& name, Source source) {
  if (!is_c_identifier(name))
    throw ArgumentError("codegen: name '" + name + "' is not a C identifier");
  if (d.n != model.n() || d.R_local.size() != static_cast<size_t>(model.num_bodies()))
    throw ArgumentError("codegen: the derivation is not of this model");
  // mimic joints: the closed forms (reduced with G by the derivation); the recursive
  // algorithms on symbols run on the bodies and do not reduce with G
  if (model.has_mimic_joints() && (source == Source::recursive || d.christoffel.empty()))
    throw ArgumentError(
        "codegen: " + model.source() +
        " has mimic joints: its code comes from the closed forms only (Source::closed_form or "
        "cheaper, with the closed-form dynamics)");
  if (d.christoffel.empty() && source == Source::closed_form)
    throw ArgumentError(
        "codegen: the derivation has no closed-form dynamics (closed_form_dynamics = false)");
}

}  // namespace

GeneratedCode generate_cpp(const Model& model, const Derivation& d, const std::string& name,
                           Source source, bool regressor, bool derivatives) {
  check(model, d, name, source);
  const Variables vars = variables(d);
  const Specs S(model, d);
  std::vector<Spec> specs = function_specs(S, vars);
  // codegen --regressor: NAME_regressor, NAME_base_regressor (codegen_regressor.cpp)
  RegressorFunctions rf;
  if (regressor) rf = regressor_functions(model, d, name, vars);
  specs.insert(specs.end(), rf.specs.begin(), rf.specs.end());
  // codegen --derivatives: NAME_inverse_dynamics_derivatives, NAME_forward_dynamics_derivatives
  // (codegen_derivatives.cpp)
  if (derivatives) {
    const std::vector<Spec> ds = derivative_functions(model, d, vars);
    specs.insert(specs.end(), ds.begin(), ds.end());
  }
  // the files' opening lines and parameter tables
  GeneratedCode code;
  code.name = name;
  code.n = d.n;
  std::ostringstream h, src;
  preambles(name, static_cast<size_t>(d.n), h, src);
  parameter_tables(name, d, h, src, code);
  // with symbolic parameters every function takes p after the state: (q, [qd, qdd,] p, out...)
  const auto signature = [symbolic = !vars.params.empty()](const std::string& args) {
    const size_t out = args.find(", double*");
    return symbolic && out != std::string::npos
               ? args.substr(0, out) + ", const double* p" + args.substr(out)
               : args;
  };
  // each function, emitted and written
  for (const Spec& s : specs) {
    std::string body, from;
    const GeneratedFunction gf = emit_function(s, name, source, !d.christoffel.empty(),
                                               model.has_mimic_joints(), body, from);
    code.functions.push_back(gf);
    write_function(name, s, gf, signature(s.args), body, from, h, src);
  }
  // the closing lines
  h << rf.header << "\n#ifdef __cplusplus\n}  // extern \"C\"\n#endif\n\n#endif  // " << name
    << "_H\n";
  code.header = h.str();
  code.source = src.str();
  code.base_parameters = rf.base_parameters;
  return code;
}

}  // namespace eldyn::symbolic
