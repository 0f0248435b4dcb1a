// eldyn eval MODEL --q ... --qd ... --qdd ...: M, C, g, tau, Mdot, p, K, P at one state, as text or
// JSON, computed on the recursive path (default) or the textbook Euler-Lagrange path, with C
// factored the Christoffel way (default) or the alternative way (--factorization, textbook path).
#include <algorithm>
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common.hpp"

namespace eldyn::cli {
namespace {

struct EvalOptions {
  ModelOptions model;
  std::string q, qd, qdd;  ///< comma-separated vectors; omitted: zero
  CLI::Option *q_opt = nullptr, *qd_opt = nullptr, *qdd_opt = nullptr;
  std::string method = "recursive";
  std::string factorization = "christoffel";
  lagrange::Factorization f = lagrange::Factorization::christoffel;  ///< from factorization
  bool json = false, christoffel = false, friction = false, no_friction = false;
};

/// Everything eval prints.
struct Result {
  std::vector<std::string> joints;
  Eigen::VectorXd q, qd, qdd, g, tau, tau_f;
  Eigen::VectorXd p;  ///< the generalized momentum M(q) qd (n)
  Eigen::MatrixXd M, C, Mdot;
  std::vector<Eigen::MatrixXd> christoffel;  ///< christoffel[k](i, j) = c_ijk
  double K = 0, P = 0;
  bool has_friction = false;  ///< some joint has friction (after --no-friction: none)
};

// parses the state (omitted vectors are zero) and computes every quantity
Result compute(const Model& model, const EvalOptions& o) {
  Result r;
  r.joints = model.joint_names();
  r.has_friction = has_friction(model);
  r.q = parse_vector("--q", o.q, model.n(), o.q_opt->count() == 0);
  r.qd = parse_vector("--qd", o.qd, model.n(), o.qd_opt->count() == 0);
  r.qdd = parse_vector("--qdd", o.qdd, model.n(), o.qdd_opt->count() == 0);
  Data data(model);
  // M, C, Mdot, g, c_ijk and tau_f at (q, qd), and tau = M qdd + C qd + g + tau_f, on one path
  if (o.method == "lagrange") {
    lagrange::inverse_dynamics(model, data, r.q, r.qd, r.qdd);
    if (o.f == lagrange::Factorization::alternative) {
      // C = C', and tau = M qdd + C' qd + g + tau_f with it
      lagrange::alternative_coriolis_matrix(model, data, r.q, r.qd);
      data.tau = data.M * r.qdd + data.C * r.qd + data.g + data.tau_f;
    }
    lagrange::generalized_momentum(model, data, r.q, r.qd);
  } else {
    // recursive::compute_all without the n^3 tensor unless it is asked for (8 GB at n = 1000)
    recursive::mass_matrix(model, data, r.q);
    recursive::gravity(model, data, r.q);
    recursive::mass_matrix_dot(model, data, r.q, r.qd);
    friction_torque(model, r.qd, data.tau_f);
    if (o.christoffel) recursive::christoffel(model, data, r.q);
    rnea(model, data, r.q, r.qd, r.qdd);
    recursive::generalized_momentum(model, data, r.q, r.qd);
  }
  r.M = data.M;
  r.C = data.C;
  r.Mdot = data.Mdot;
  r.g = data.g;
  r.christoffel = data.christoffel;
  r.tau_f = data.tau_f;
  r.tau = data.tau;
  r.p = data.p;
  r.K = 0.5 * r.qd.dot(r.M * r.qd);
  r.P = lagrange::potential_energy(model, data, r.q);
  return r;
}

// throws NumericalError if any printed number is not finite
void check_finite(const Result& r) {
  require_finite("M", r.M);
  require_finite("C", r.C);
  require_finite("Mdot", r.Mdot);
  require_finite("g", r.g);
  require_finite("tau", r.tau);
  require_finite("tau_f", r.tau_f);
  require_finite("p", r.p);
  for (const auto& c : r.christoffel) require_finite("christoffel", c);
  require_finite("kinetic energy", Eigen::MatrixXd::Constant(1, 1, r.K));
  require_finite("potential energy", Eigen::MatrixXd::Constant(1, 1, r.P));
}

// christoffel[i][j][k] = c_ijk (eldyn stores it as christoffel[k](i, j))
nlohmann::ordered_json christoffel_json(const std::vector<Eigen::MatrixXd>& c) {
  const size_t n = c.size();
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (size_t i = 0; i < n; ++i) {
    nlohmann::ordered_json ji = nlohmann::ordered_json::array();
    for (size_t jj = 0; jj < n; ++jj) {
      std::vector<double> k_row(n);
      for (size_t k = 0; k < n; ++k) k_row[k] = c[k](Eigen::Index(i), Eigen::Index(jj));
      ji.push_back(k_row);
    }
    j.push_back(ji);
  }
  return j;
}

// the JSON document (keys in the documented set)
std::string json_report(const Result& r, const EvalOptions& o) {
  nlohmann::ordered_json j;
  j["joints"] = r.joints;
  j["q"] = json_list(r.q), j["qd"] = json_list(r.qd), j["qdd"] = json_list(r.qdd);
  j["M"] = json_rows(r.M), j["C"] = json_rows(r.C);
  j["factorization"] = lagrange::to_string(o.f);
  j["g"] = json_list(r.g);
  j["tau"] = json_list(r.tau), j["Mdot"] = json_rows(r.Mdot);
  j["p"] = json_list(r.p);
  j["kinetic_energy"] = r.K, j["potential_energy"] = r.P;
  if (o.friction || r.has_friction) j["tau_f"] = json_list(r.tau_f);
  if (o.christoffel) j["christoffel"] = christoffel_json(r.christoffel);
  // names that are not valid UTF-8 (a file may hold any bytes) are printed with U+FFFD
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// the readable report: matrices aligned, joint names as row labels
std::string text_report(const Model& model, const Result& r, const EvalOptions& o) {
  const auto& L = r.joints;
  const auto I = index_labels(static_cast<int>(L.size()));
  Eigen::MatrixXd state(r.q.size(), 3);
  state << r.q, r.qd, r.qdd;
  std::ostringstream os;
  os << "model " << model.name() << " (n = " << model.n() << "), method " << o.method
     << ", factorization " << lagrange::to_string(o.f) << ", gravity " << fmt(model.gravity().x())
     << " " << fmt(model.gravity().y()) << " " << fmt(model.gravity().z()) << " m/s^2"
     << (o.no_friction ? ", friction dropped (--no-friction)" : "") << "\n\n"
     << "state:\n"
     << format_matrix(state, L, {"q", "qd", "qdd"}) << "\n"
     << "M(q):\n"
     << format_matrix(r.M, L, I) << "\n"
     << (o.f == lagrange::Factorization::alternative
             ? "C(q, qd), alternative factorization C'_kj = sum_i (dm_kj/dq_i - 1/2 dm_ij/dq_k) "
               "qd_i (C' qd = C qd; Mdot - 2C' is not skew-symmetric):\n"
             : "C(q, qd), Christoffel factorization C_kj = sum_i c_ijk qd_i:\n")
     << format_matrix(r.C, L, I) << "\n"
     << "g(q):\n"
     << format_matrix(r.g, L) << "\n";
  if (o.friction) os << "tau_f(qd):\n" << format_matrix(r.tau_f, L) << "\n";
  os << "tau = M qdd + C qd + g + tau_f:\n"
     << format_matrix(r.tau, L) << "\n"
     << "Mdot:\n"
     << format_matrix(r.Mdot, L, I) << "\n"
     << "p = M qd, the generalized momentum:\n"
     << format_matrix(r.p, L) << "\n";
  for (size_t k = 0; o.christoffel && k < r.christoffel.size(); ++k)
    os << "christoffel c_ijk, k = " << k << " (" << L[k] << "), rows i, columns j:\n"
       << format_matrix(r.christoffel[k], L, I) << "\n";
  os << "kinetic energy K = " << fmt(r.K) << " J\n"
     << "potential energy P = " << fmt(r.P) << " J\n";
  return os.str();
}

}  // namespace

void add_eval(CLI::App& app, int& status) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* sub =
      app.add_subcommand("eval", "evaluate M, C, g, tau, Mdot, p, K and P at one state");
  add_model_options(*sub, o->model);
  o->q_opt =
      sub->add_option("--q", o->q, "joint positions, rad or m (default 0)")->type_name("V1,V2,...");
  o->qd_opt =
      sub->add_option("--qd", o->qd, "joint velocities (default 0)")->type_name("V1,V2,...");
  o->qdd_opt =
      sub->add_option("--qdd", o->qdd, "joint accelerations (default 0)")->type_name("V1,V2,...");
  add_method_option(*sub, o->method,
                    "algorithm: recursive (spatial algebra, default) or lagrange (the textbook "
                    "path)");
  add_factorization_option(*sub, o->factorization,
                           "how C is factored out of C qd: christoffel (default) or alternative "
                           "(C' = Mdot - A, textbook path only; implies --method lagrange)");
  sub->add_flag("--json", o->json, "print JSON instead of text");
  sub->add_flag("--christoffel", o->christoffel, "also print the Christoffel symbols c_ijk");
  sub->add_flag("--friction", o->friction,
                "also print the friction torque tau_f (JSON: always when the model has friction)");
  add_no_friction_option(*sub, o->no_friction);
  sub->callback([o, sub, &status] {
    o->f = resolve_factorization(*sub, o->method, o->factorization);
    const Model loaded = load(o->model);
    const Model model = o->no_friction ? without_friction(loaded) : loaded;
    const Result r = compute(model, *o);
    check_finite(r);
    std::cout << (o->json ? json_report(r, *o) : text_report(model, r, *o));
    status = 0;
  });
}

}  // namespace eldyn::cli
