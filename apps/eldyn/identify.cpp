// eldyn parameters MODEL [--base] [--friction F] [--rotor] [--json]: the dynamic parameters pi
// of the model (or its base parameters beta = K pi, each as a combination of named parameters);
// eldyn identify MODEL --data LOG.csv [--method ols|wls|physical] [--friction F] [--rotor]
// [--validate VAL.csv] [--out IDENT.urdf] [--report R.md] [--plot P.png] [--json]: the base
// parameters identified from a logged run, with their standard deviations and the torque errors
// (identification.hpp), the identified URDF (io/urdf.hpp) and the figure (identify_plot.cpp).
#include "identify.hpp"

#include <cctype>
#include <eldyn/identification.hpp>
#include <eldyn/io/urdf.hpp>
#include <eldyn/io/xacro.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "parameters_symbolic.hpp"
#include "simulate.hpp"

namespace eldyn::cli {
namespace {

struct SelectionOptions {
  std::string friction = "none";
  bool rotor = false;
};

void add_selection_options(CLI::App& sub, SelectionOptions& o) {
  sub.add_option("--friction", o.friction,
                 "friction parameters estimated: none, viscous or coulomb-viscous (viscous, "
                 "both Coulomb levels and the offset)")
      ->default_val("none");
  sub.add_flag("--rotor", o.rotor, "estimate the rotor inertias too");
}

ParameterSelection selection_of(const SelectionOptions& o) {
  return {true, o.rotor, parse_friction_parameters(o.friction)};
}

// the per-joint figures of a fit as JSON
nlohmann::json fit_json(const Model& m, const identification::Fit& f) {
  nlohmann::json rms, rel;
  const auto joints = m.joint_names();
  for (int j = 0; j < m.n(); ++j) {
    rms[joints[static_cast<size_t>(j)]] = f.rms_per_joint[j];
    rel[joints[static_cast<size_t>(j)]] = f.relative_per_joint[j];
  }
  return {{"relative_error", f.relative_error},
          {"rms_per_joint", rms},
          {"relative_error_per_joint", rel}};
}

std::string fit_table(const Model& m, const identification::Fit& f) {
  Table t({"joint", "rms", "relative"}, {false, true, true});
  const auto joints = m.joint_names();
  for (int j = 0; j < m.n(); ++j)
    t.add_row({joints[static_cast<size_t>(j)], fmt(f.rms_per_joint[j], 4),
               fmt(f.relative_per_joint[j], 4)});
  t.add_row({"all", "", fmt(f.relative_error, 4)});
  return t.str();
}

// the base-parameter table: beta_j, identified, prior, relative standard deviation
std::string beta_table(const identification::Result& r) {
  Table t({"#", "identified", "prior", "rel. std %", "beta"}, {true, true, true, true, false});
  for (size_t j = 0; j < r.base.names.size(); ++j) {
    const Eigen::Index k = static_cast<Eigen::Index>(j);
    const double rel = 100 * r.beta_std[k] / std::max(std::abs(r.beta[k]), 1e-300);
    t.add_row({std::to_string(j), fmt(r.beta[k], 6), fmt(r.beta_prior[k], 6), fmt(rel, 3),
               r.base.names[j]});
  }
  return t.str();
}

struct IdentifyOptions {
  ModelOptions model;
  SelectionOptions selection;
  std::string data, validate, report, out, plot, method = "ols";
  double regularization = 1e-8;
  identification::Differentiation differentiation;  ///< for the rates/accelerations a log lacks
  bool json = false, unweighted = false;
};

std::string identify_text(const Model& m, const identification::Result& r,
                          const identification::Fit* validation, const IdentifyOptions& o) {
  std::ostringstream os;
  os << "identified " << r.base.names.size() << " base parameters of " << m.name() << " from "
     << o.data << " (" << o.method << ", friction " << o.selection.friction << ")\n"
     << "condition number of the stacked base regressor: " << fmt(r.condition_number, 4) << "\n";
  if (o.method == "physical")
    os << "physically consistent fit (" << (o.unweighted ? "ols" : "wls")
       << " cost, Ceres, log-Cholesky; pull toward the file's values down to "
       << fmt(o.regularization, 3) << "): " << r.solver << "\n";
  os << "\n"
     << beta_table(r) << "\ntraining torque errors (" << o.data << "):\n"
     << fit_table(m, r.training);
  if (validation)
    os << "\nvalidation torque errors (" << o.validate << "):\n" << fit_table(m, *validation);
  if (!r.inconsistency.empty())
    os << "\nnote: the parameters nearest the file's with these base parameters are not a "
          "physical model: "
       << r.inconsistency << " (--method physical gives one)\n";
  if (!o.out.empty()) os << "\nwrote the identified model to " << o.out << "\n";
  return os.str();
}

// the whole text of a file, or ModelError naming it
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw ModelError(path + ": cannot read the file");
  return ss.str();
}

// --out: the identified model written into the model's URDF, when it is a physical one
void write_identified_urdf(const Model& prior, const identification::Result& r,
                           const IdentifyOptions& o) {
  if (!r.inconsistency.empty())
    throw std::invalid_argument("--out " + o.out + ": the identified parameters are not a " +
                                "physical model (" + r.inconsistency +
                                "); identify with --method physical");
  const Model identified = prior.with_parameters(r.pi);
  // a .xacro model: its parameters written into the URDF it expands to (the xacro text has
  // macros where the URDF has links)
  const std::string& path = o.model.path;
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool xacro = ext == ".xacro";
  const std::string original =
      xacro ? expand_xacro(path, parse_xacro_options(o.model.packages, o.model.xacro_args))
            : read_text(path);
  const std::string urdf = write_urdf_with_parameters(identified, original, path);
  std::ofstream out(o.out, std::ios::binary);
  out << urdf;
  if (!out) throw ModelError(o.out + ": cannot write the identified URDF");
}

// --plot: measured against predicted torques, the training log and the validation log
void plot_fit(const Model& prior, const identification::Result& r, const identification::Log& log,
              const identification::Log* val, const IdentifyOptions& o) {
  std::vector<TorqueSeries> series{
      {"training (" + o.data + ")", log.t, log.tau, identification::predict(prior, log, r.pi)}};
  if (val)
    series.push_back({"validation (" + o.validate + ")", val->t, val->tau,
                      identification::predict(prior, *val, r.pi)});
  std::vector<std::string> units;
  for (int j = 0; j < prior.n(); ++j)
    units.push_back(prior.coordinate_joint(j).joint_type == JointType::prismatic ? "N" : "N m");
  plot_torques(o.plot,
               prior.name() + ": measured (solid) and predicted (dashed) torques, " + o.method,
               prior.joint_names(), units, series);
}

nlohmann::json identify_json(const Model& prior, const identification::Result& r,
                             const identification::Fit* validation, const IdentifyOptions& o) {
  nlohmann::json j{
      {"method", o.method},
      {"condition_number", r.condition_number},
      {"base_parameters", r.base.names},
      {"beta", std::vector<double>(r.beta.data(), r.beta.data() + r.beta.size())},
      {"beta_std", std::vector<double>(r.beta_std.data(), r.beta_std.data() + r.beta_std.size())},
      {"pi", std::vector<double>(r.pi.data(), r.pi.data() + r.pi.size())},
      {"parameter_names", parameter_names(prior)},
      {"physical", r.inconsistency.empty()},
      {"training", fit_json(prior, r.training)}};
  if (validation) j["validation"] = fit_json(prior, *validation);
  if (o.method == "physical") j["solver"] = {{"report", r.solver}, {"converged", r.converged}};
  if (!o.out.empty()) j["out"] = o.out;
  return j;
}

void run_identify(const IdentifyOptions& o) {
  const Model prior = load(o.model);
  if (!o.out.empty() && prior.convention() != "URDF")
    throw std::invalid_argument("--out: " + o.model.path + " is a " + prior.convention() +
                                " model; --out writes the identified URDF of a URDF model");
  if (!o.plot.empty()) require_gnuplot();
  identification::Options opt;
  opt.method = identification::parse_method(o.method);
  opt.selection = selection_of(o.selection);
  opt.weighted = !o.unweighted;
  opt.regularization = o.regularization;
  const identification::Log log = identification::read_log(prior, o.data, o.differentiation);
  const identification::Result r = identification::identify(prior, log, opt);
  // the validation log: predicted by Y pi (pi need not be physical)
  std::optional<identification::Log> val;
  std::optional<identification::Fit> validation;
  if (!o.validate.empty()) {
    val = identification::read_log(prior, o.validate, o.differentiation);
    validation = identification::evaluate(prior, *val, r.pi);
  }
  if (!o.out.empty()) write_identified_urdf(prior, r, o);
  if (!o.plot.empty()) plot_fit(prior, r, log, val ? &*val : nullptr, o);
  const std::string text = identify_text(prior, r, validation ? &*validation : nullptr, o);
  if (!o.report.empty()) {
    std::ofstream out(o.report);
    out << "# Identification of " << prior.name() << "\n\n```\n" << text << "```\n";
    if (!o.plot.empty()) out << "\n![measured and predicted torques](" << o.plot << ")\n";
    if (!out) throw ModelError(o.report + ": cannot write the report");
  }
  std::cout << (o.json
                    ? identify_json(prior, r, validation ? &*validation : nullptr, o).dump(2) + "\n"
                    : text);
}

struct ParametersOptions {
  ModelOptions model;
  SelectionOptions selection;
  bool base = false, json = false, symbolic = false;
};

void run_parameters(const ParametersOptions& o) {
  const Model m = load(o.model);
  const Eigen::VectorXd pi = parameters(m);
  const std::vector<std::string> names = parameter_names(m);
  nlohmann::json j;
  if (!o.base) {
    Table t({"#", "parameter", "value"}, {true, false, true});
    for (int p : selected_parameters(m, {true, true, FrictionParameters::coulomb_viscous})) {
      t.add_row({std::to_string(p), names[static_cast<size_t>(p)], fmt(pi[p])});
      j[names[static_cast<size_t>(p)]] = pi[p];
    }
    std::cout << (o.json ? j.dump(2) + "\n" : t.str());
    return;
  }
  if (o.symbolic) return print_symbolic_base_parameters(m, selection_of(o.selection), o.json);
  const identification::BaseParameters b =
      identification::base_parameters(m, selection_of(o.selection));
  const Eigen::VectorXd beta = b.K * pi;
  Table t({"#", "value", "beta"}, {true, true, false});
  for (size_t k = 0; k < b.names.size(); ++k) {
    t.add_row({std::to_string(k), fmt(beta[static_cast<Eigen::Index>(k)]), b.names[k]});
    j.push_back({{"beta", b.names[k]}, {"value", beta[static_cast<Eigen::Index>(k)]}});
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << b.names.size() << " base parameters of "
            << selected_parameters(m, selection_of(o.selection)).size()
            << " (QR with column pivoting of the regressor at " << b.samples
            << " random states, tolerance " << fmt(b.tolerance, 3) << ")\n"
            << t.str();
}

}  // namespace

void add_identify(CLI::App& app, int& status) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "identify",
      "identify the base dynamic parameters from a logged run (docs/identification.md)");
  add_model_options(*sub, o->model);
  sub->add_option("--data", o->data, "the log: CSV with t, q_<joint>, tau_<joint>[, qd_, qdd_]")
      ->required();
  sub->add_option("--method", o->method,
                  "ols, wls (weighted per joint) or physical (every link physically consistent, "
                  "friction dissipative: Ceres)")
      ->default_val("ols");
  add_selection_options(*sub, o->selection);
  sub->add_flag("--unweighted", o->unweighted,
                "physical: the ols cost (default: weighted per joint as wls)");
  sub->add_option("--regularization", o->regularization,
                  "physical: the last weight of the pull toward the file's values, which picks "
                  "the parameters the log does not determine (0 < G <= 1)")
      ->default_val(1e-8)
      ->check(CLI::Range(1e-300, 1.0));
  sub->add_option("--validate", o->validate, "a second log the identified model must predict");
  sub->add_option("--half-window", o->differentiation.half_window,
                  "missing rates/accelerations: the local polynomial fits the K samples each side "
                  "of a sample (wider smooths noisy real logs more)")
      ->default_val(10)
      ->check(CLI::Range(1, 100000));
  sub->add_option("--degree", o->differentiation.degree,
                  "missing rates/accelerations: the degree of the local polynomial (2 or more)")
      ->default_val(3)
      ->check(CLI::Range(2, 12));
  sub->add_option("--out", o->out,
                  "write the identified model as a URDF (the model's file, inertials and "
                  "friction replaced)");
  sub->add_option("--report", o->report, "write the report (Markdown) to this file");
  sub->add_option("--plot", o->plot, "draw measured against predicted torques (PNG, gnuplot)");
  sub->add_flag("--json", o->json, "print the figures as JSON");
  sub->callback([o, &status] {
    run_identify(*o);
    status = 0;
  });
}

void add_parameters(CLI::App& app, int& status) {
  auto o = std::make_shared<ParametersOptions>();
  CLI::App* sub = app.add_subcommand(
      "parameters", "the dynamic parameters pi, or the base parameters beta = K pi (--base)");
  add_model_options(*sub, o->model);
  CLI::Option* base =
      sub->add_flag("--base", o->base, "the identifiable combinations (numerically, QR pivoting)");
  sub->add_flag("--symbolic", o->symbolic,
                "with --base: exactly, from the symbolic engine (docs/identification.md)")
      ->needs(base);
  add_selection_options(*sub, o->selection);
  sub->add_flag("--json", o->json, "print as JSON");
  sub->callback([o, &status] {
    run_parameters(*o);
    status = 0;
  });
}

}  // namespace eldyn::cli
