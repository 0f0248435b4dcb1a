// eldyn derive MODEL: the Euler-Lagrange derivation of the model's equations of motion in
// closed form, as a report (docs/derive.md), on the symbolic engine (libeldyn_symbolic).
#include <eldyn/symbolic/derivation.hpp>
#include <eldyn/symbolic/report.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "common.hpp"

namespace eldyn::cli {

void add_derive(CLI::App& app, int& status) {
  struct Options {
    ModelOptions model;
    std::string format = "markdown";
    std::string out;
    bool symbolic_params = false;
    bool full = false;
    std::size_t max_terms = 40;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "derive", "derive the equations of motion in closed form: the lecture's steps as a report");
  add_model_options(*sub, opts->model);
  const CLI::Validator format(
      [](std::string& f) -> std::string {
        if (f == "markdown" || f == "latex") return "";
        return "unknown format '" + f + "' (valid: markdown, latex)";
      },
      "{markdown,latex}");
  sub->add_option("--format", opts->format,
                  "markdown (LaTeX math, renders on GitHub) or latex (a standalone .tex)")
      ->type_name("F")
      ->check(format)
      ->capture_default_str();
  sub->add_flag("--symbolic-params", opts->symbolic_params,
                "parameters as symbols (m_i, a_i, d_i, r_ci, I_i, g_0, ...) instead of numbers");
  sub->add_option("--out", opts->out, "write the report to FILE instead of stdout")
      ->type_name("FILE");
  sub->add_flag("--full", opts->full, "print every entry, however long");
  sub->add_option("--max-terms", opts->max_terms,
                  "entries of more terms are not printed, only their size (default 40)")
      ->type_name("N")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  sub->callback([opts, &status] {
    const Model model = load(opts->model);
    // an unwritable --out is an error before the work
    std::ofstream file;
    if (!opts->out.empty()) {
      file.open(opts->out);
      if (!file) throw std::invalid_argument("--out: cannot write '" + opts->out + "'");
    }
    symbolic::DerivationOptions d_opts;
    d_opts.symbolic_parameters = opts->symbolic_params;
    const symbolic::Derivation d = symbolic::derive(model, d_opts);
    symbolic::ReportOptions r;
    r.format =
        opts->format == "latex" ? symbolic::ReportFormat::latex : symbolic::ReportFormat::markdown;
    r.max_terms = opts->full ? 0 : opts->max_terms;
    r.full_command = "eldyn derive " + opts->model.path + " --full" +
                     (opts->symbolic_params ? " --symbolic-params" : "");
    const std::string text = symbolic::report(model, d, r);
    if (opts->out.empty()) {
      std::cout << text;
    } else {
      file << text;
      if (!file.flush()) throw std::invalid_argument("--out: cannot write '" + opts->out + "'");
    }
    status = 0;
  });
}

}  // namespace eldyn::cli
