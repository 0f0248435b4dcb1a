// eldyn derivatives MODEL --q ... --qd ... (--qdd ... | --tau ...) [--json]: the derivatives of
// the dynamics at one state (recursive/derivatives.hpp, docs/derivatives.md): of inverse
// dynamics, dtau/dq, dtau/dqd and M = dtau/dqdd (with --qdd), or of forward dynamics, dqdd/dq,
// dqdd/dqd and Minv = dqdd/dtau (with --tau).
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <memory>
#include <sstream>

#include "common.hpp"

namespace eldyn::cli {
namespace {

struct DerivativesOptions {
  ModelOptions model;
  std::string q, qd, qdd, tau;  ///< comma-separated vectors; q, qd omitted: zero
  CLI::Option *q_opt = nullptr, *qd_opt = nullptr, *qdd_opt = nullptr, *tau_opt = nullptr;
  bool json = false, no_friction = false;
};

// the three matrices printed, under their JSON keys, and the vector they were taken at
struct Result {
  bool forward = false;
  Eigen::VectorXd q, qd, u, out;  ///< u: qdd or tau given; out: tau or qdd found
  Eigen::MatrixXd d_dq, d_dqd, d_du;
};

Result compute(const Model& model, const DerivativesOptions& o) {
  Result r;
  r.forward = o.tau_opt->count() > 0;
  r.q = parse_vector("--q", o.q, model.n(), o.q_opt->count() == 0);
  r.qd = parse_vector("--qd", o.qd, model.n(), o.qd_opt->count() == 0);
  r.u = parse_vector(r.forward ? "--tau" : "--qdd", r.forward ? o.tau : o.qdd, model.n(), false);
  Data data(model);
  if (r.forward) {
    recursive::forward_dynamics_derivatives(model, data, r.q, r.qd, r.u);
    r.out = data.qdd, r.d_dq = data.dqdd_dq, r.d_dqd = data.dqdd_dqd, r.d_du = data.Minv;
  } else {
    recursive::inverse_dynamics_derivatives(model, data, r.q, r.qd, r.u);
    r.out = data.tau, r.d_dq = data.dtau_dq, r.d_dqd = data.dtau_dqd, r.d_du = data.M;
  }
  require_finite(r.forward ? "dqdd/dq" : "dtau/dq", r.d_dq);
  require_finite(r.forward ? "dqdd/dqd" : "dtau/dqd", r.d_dqd);
  require_finite(r.forward ? "Minv" : "M", r.d_du);
  return r;
}

std::string json_report(const Model& model, const Result& r) {
  nlohmann::ordered_json j;
  j["joints"] = model.joint_names();
  j["q"] = json_list(r.q), j["qd"] = json_list(r.qd);
  if (r.forward) {
    j["tau"] = json_list(r.u), j["qdd"] = json_list(r.out);
    j["dqdd_dq"] = json_rows(r.d_dq), j["dqdd_dqd"] = json_rows(r.d_dqd);
    j["Minv"] = json_rows(r.d_du);
  } else {
    j["qdd"] = json_list(r.u), j["tau"] = json_list(r.out);
    j["dtau_dq"] = json_rows(r.d_dq), j["dtau_dqd"] = json_rows(r.d_dqd);
    j["M"] = json_rows(r.d_du);
  }
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// rows: the output's joints; columns: the joints differentiated by
std::string text_report(const Model& model, const Result& r, bool no_friction) {
  const auto L = model.joint_names();
  const std::string y = r.forward ? "qdd" : "tau", u = r.forward ? "tau" : "qdd";
  Eigen::MatrixXd state(r.q.size(), 4);
  state << r.q, r.qd, r.u, r.out;
  std::ostringstream os;
  os << "model " << model.name() << " (n = " << model.n() << "), derivatives of "
     << (r.forward ? "forward" : "inverse") << " dynamics (recursive path)"
     << (no_friction ? ", friction dropped (--no-friction)" : "") << "\n\n"
     << "state:\n"
     << format_matrix(state, L, {"q", "qd", u, y}) << "\n"
     << "d" << y << "/dq (row: " << y << "_i, column: q_j):\n"
     << format_matrix(r.d_dq, L, L) << "\n"
     << "d" << y << "/dqd:\n"
     << format_matrix(r.d_dqd, L, L) << "\n"
     << "d" << y << "/d" << u << (r.forward ? " = M^-1" : " = M") << ":\n"
     << format_matrix(r.d_du, L, L);
  return os.str();
}

}  // namespace

void add_derivatives(CLI::App& app, int& status) {
  auto o = std::make_shared<DerivativesOptions>();
  CLI::App* sub = app.add_subcommand(
      "derivatives",
      "the derivatives of inverse dynamics (--qdd) or forward dynamics (--tau) at one state");
  add_model_options(*sub, o->model);
  o->q_opt =
      sub->add_option("--q", o->q, "joint positions, rad or m (default 0)")->type_name("V1,V2,...");
  o->qd_opt =
      sub->add_option("--qd", o->qd, "joint velocities (default 0)")->type_name("V1,V2,...");
  o->qdd_opt = sub->add_option("--qdd", o->qdd,
                               "joint accelerations: dtau/dq, dtau/dqd and M of inverse dynamics")
                   ->type_name("V1,V2,...");
  o->tau_opt = sub->add_option("--tau", o->tau,
                               "joint torques: dqdd/dq, dqdd/dqd and Minv of forward dynamics")
                   ->type_name("V1,V2,...")
                   ->excludes(o->qdd_opt);
  sub->add_flag("--json", o->json, "print JSON instead of text");
  add_no_friction_option(*sub, o->no_friction);
  sub->callback([o, &status] {
    if (o->qdd_opt->count() == 0 && o->tau_opt->count() == 0)
      throw std::invalid_argument(
          "derivatives: give --qdd (inverse dynamics) or --tau (forward "
          "dynamics)");
    const Model loaded = load(o->model);
    const Model model = o->no_friction ? without_friction(loaded) : loaded;
    const Result r = compute(model, *o);
    std::cout << (o->json ? json_report(model, r) : text_report(model, r, o->no_friction));
    status = 0;
  });
}

}  // namespace eldyn::cli
