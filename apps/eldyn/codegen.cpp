// eldyn codegen MODEL --lang cpp --out DIR [--name NAME] [--symbolic-params] [--regressor]
// [--derivatives]: the model's M, C, g, tau and Christoffel tensor (and the regressor and base
// regressor, the derivatives of the inverse and forward dynamics) as plain C++17
// (DIR/NAME.h, DIR/NAME.cpp), from the symbolic engine (libeldyn_symbolic, docs/derive.md); prints
// the operation counts of each function.
#include <chrono>
#include <eldyn/symbolic/codegen.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common.hpp"

namespace eldyn::cli {

namespace {

// beyond this many joints `--source cheaper` forms no closed-form c_ijk, C and tau
constexpr int kClosedFormDynamicsJoints = 8;

struct CodegenOptions {
  ModelOptions model;
  std::string lang = "cpp";
  std::string out;
  std::string name;
  bool json = false;
  bool symbolic_params = false;
  bool regressor = false;
  bool derivatives = false;
  std::string source = "cheaper";
};

// the code and what it took
struct Generated {
  std::string name;
  std::filesystem::path h_path, cpp_path;
  symbolic::GeneratedCode code;
  double seconds = 0;
};

// --lang, --out, --name, --json, --source, --symbolic-params
void add_codegen_options(CLI::App& sub, CodegenOptions& opts) {
  const CLI::Validator lang(
      [](std::string& l) -> std::string {
        if (l == "cpp") return "";
        return "unknown language '" + l + "' (valid: cpp)";
      },
      "{cpp}");
  sub.add_option("--lang", opts.lang, "the language of the code: cpp (C++17)")
      ->type_name("L")
      ->check(lang)
      ->capture_default_str();
  sub.add_option("--out", opts.out, "the directory to write NAME.h and NAME.cpp into")
      ->type_name("DIR")
      ->required();
  sub.add_option("--name", opts.name,
                 "prefix of the functions and stem of the files (default: the robot's name)")
      ->type_name("NAME");
  sub.add_flag("--json", opts.json, "print the operation counts as JSON");
  sub.add_option("--source", opts.source,
                 "where each function comes from: cheaper (the closed form or the recursive "
                 "algorithm on symbols, whichever takes fewer operations; beyond 8 joints the "
                 "recursive one for C, tau and c_ijk), closed-form or recursive")
      ->type_name("S")
      ->check(CLI::IsMember({"cheaper", "closed-form", "recursive"}))
      ->capture_default_str();
  sub.add_flag("--symbolic-params", opts.symbolic_params,
               "keep the parameters (masses, lengths, inertias, friction, g0) as an argument p "
               "of every function instead of folding the model's numbers in");
  sub.add_flag("--regressor", opts.regressor,
               "also NAME_regressor (Y, tau = Y pi, n x 15 n column-major) and "
               "NAME_base_regressor (its base columns, tau = Yb beta)");
  sub.add_flag("--derivatives", opts.derivatives,
               "also NAME_inverse_dynamics_derivatives (dtau/dq, dtau/dqd) and "
               "NAME_forward_dynamics_derivatives (dqdd/dq, dqdd/dqd, M^-1), n x n row-major");
}

// the derivation and the code of the model, written into --out
Generated generate(const CodegenOptions& opts) {
  namespace fs = std::filesystem;
  if (!opts.name.empty() && !symbolic::is_c_identifier(opts.name))
    throw std::invalid_argument("--name: '" + opts.name + "' is not a C identifier");
  const Model model = load(opts.model);
  if (opts.regressor &&
      model.has_mimic_joints())  // before the derivation (the library says it too)
    throw std::invalid_argument("--regressor: " + model.source() +
                                " has mimic joints: the regressor on symbols runs on the bodies, "
                                "not on the coordinates (lock the mimic joints)");
  Generated g;
  g.name = opts.name.empty() ? symbolic::c_identifier(model.name()) : opts.name;
  // an unwritable --out is an error before the work
  const fs::path dir(opts.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  g.h_path = dir / (g.name + ".h"), g.cpp_path = dir / (g.name + ".cpp");
  std::ofstream h(g.h_path), cpp(g.cpp_path);
  if (!h || !cpp) throw std::invalid_argument("--out: cannot write into '" + opts.out + "'");
  const auto t0 = std::chrono::steady_clock::now();
  symbolic::DerivationOptions dopt;
  dopt.symbolic_parameters = opts.symbolic_params;
  const symbolic::Source source = opts.source == "recursive"     ? symbolic::Source::recursive
                                  : opts.source == "closed-form" ? symbolic::Source::closed_form
                                                                 : symbolic::Source::cheaper;
  // the closed forms of c_ijk, C and tau of long chains take minutes and GBs and are never
  // the cheaper ones there (docs/derive.md, "Figures")
  dopt.closed_form_dynamics =
      source == symbolic::Source::closed_form || model.has_mimic_joints() ||
      (source == symbolic::Source::cheaper && model.n() <= kClosedFormDynamicsJoints);
  const symbolic::Derivation d = symbolic::derive(model, dopt);
  g.code = symbolic::generate_cpp(model, d, g.name, source, opts.regressor, opts.derivatives);
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  h << g.code.header;
  cpp << g.code.source;
  if (!h.flush() || !cpp.flush())
    throw std::invalid_argument("--out: cannot write into '" + opts.out + "'");
  return g;
}

// the operation counts as JSON
std::string counts_json(const Generated& g) {
  nlohmann::json j;
  j["name"] = g.name;
  j["dof"] = g.code.n;
  j["header"] = g.h_path.string();
  j["source"] = g.cpp_path.string();
  j["seconds"] = g.seconds;
  j["parameters"] = g.code.parameters;
  if (!g.code.base_parameters.empty()) j["base_parameters"] = g.code.base_parameters;
  j["functions"] = nlohmann::json::array();
  for (const auto& f : g.code.functions) {
    nlohmann::json fj = {{"name", f.name},
                         {"adds", f.ops.adds},
                         {"muls", f.ops.muls},
                         {"trig", f.ops.trig},
                         {"temporaries", f.ops.temporaries},
                         {"source", f.source},
                         {"closed_form_operations", nullptr}};
    if (f.closed_form.adds + f.closed_form.muls > 0)
      fj["closed_form_operations"] = f.closed_form.adds + f.closed_form.muls;
    if (f.recursive.adds + f.recursive.muls > 0)
      fj["recursive_operations"] = f.recursive.adds + f.recursive.muls;
    j["functions"].push_back(fj);
  }
  return j.dump(2) + "\n";
}

// the files written and the operation counts as a table
std::string counts_text(const Generated& g) {
  std::string s = "wrote " + g.h_path.string() + " and " + g.cpp_path.string() +
                  " (n = " + std::to_string(g.code.n) + ", " + fmt(g.seconds, 3) + " s)\n";
  // the counts of both forms where there is a recursive one: the cheaper is emitted
  Table t({"function", "adds", "muls", "sin/cos", "temporaries", "closed form", "recursive"},
          {false, true, true, true, true, true, true});
  for (const auto& f : g.code.functions) {
    const size_t cf = f.closed_form.adds + f.closed_form.muls,
                 rec = f.recursive.adds + f.recursive.muls;
    const bool closed = f.source == "closed form";
    t.add_row({f.name, std::to_string(f.ops.adds), std::to_string(f.ops.muls),
               std::to_string(f.ops.trig), std::to_string(f.ops.temporaries),
               cf ? std::to_string(cf) + (closed ? " *" : "") : "-",
               rec ? std::to_string(rec) + (closed ? "" : " *") : "-"});
  }
  s += t.str();
  if (!g.code.base_parameters.empty())
    s += std::to_string(g.code.base_parameters.size()) +
         " base parameters (beta = K pi in the "
         "comment above " +
         g.name + "_base_regressor)\n";
  return s;
}

}  // namespace

void add_codegen(CLI::App& app, int& status) {
  auto opts = std::make_shared<CodegenOptions>();
  CLI::App* sub = app.add_subcommand(
      "codegen", "generate C++ code of M, C, g, tau and the Christoffel symbols (extern \"C\")");
  add_model_options(*sub, opts->model);
  add_codegen_options(*sub, *opts);
  sub->callback([opts, &status] {
    const Generated g = generate(*opts);
    std::cout << (opts->json ? counts_json(g) : counts_text(g));
    status = 0;
  });
}

}  // namespace eldyn::cli
