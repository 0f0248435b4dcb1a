// eldyn check MODEL [--samples N] [--seed S] [--method M] [--factorization F]: verifies the
// identities of eldyn/identities.hpp at N random states and prints one line per property with
// the worst error found; exit 1 if one fails. A property the factorization breaks on purpose
// (N' = Mdot - 2C' skew-symmetric for the alternative one) is shown as failing as expected and
// does not count.
#include "check.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>

#include "common.hpp"

namespace eldyn::cli {
namespace {

using identities::Property;

struct CheckOptions {
  ModelOptions model;
  int samples = 20;
  std::uint64_t seed = 0;
  std::string method = "recursive";
  std::string factorization = "christoffel";
  lagrange::Factorization f = lagrange::Factorization::christoffel;  ///< from factorization
  bool no_friction = false;                                          ///< --no-friction
};

/// The worst measurement of one property over the samples: the lowest value for a lower bound,
/// else the largest error / tolerance, with the tolerance at that sample.
struct Worst {
  double value = 0, tolerance = 0, ratio = 0;
  int sample = -1;
  bool finite = true;
};

// the error and tolerance of every property of `props` at state s, on the path `method` names
std::vector<identities::Measurement> measurements(const Model& model, Data& data, const State& s,
                                                  const std::string& method,
                                                  const std::vector<Property>& props) {
  const identities::Path path =
      method == "recursive" ? identities::Path::recursive : identities::Path::lagrange;
  return identities::measure(props, model, data, s, path);
}

// error / tolerance: how close a measurement is to failing (0 for an infinite tolerance)
double ratio(const identities::Measurement& m) {
  if (std::isinf(m.tolerance)) return 0;
  return m.error / std::max(m.tolerance, std::numeric_limits<double>::min());
}

// folds the measurements of one sample into the worst values so far; true where a property's
// worst moved to this sample
std::vector<bool> update(std::vector<Worst>& worst, const std::vector<identities::Measurement>& m,
                         int sample, const std::vector<Property>& props) {
  std::vector<bool> moved(m.size(), false);
  for (size_t p = 0; p < m.size(); ++p) {
    Worst& w = worst[p];
    const bool lower = props[p].lower_bound;
    if ((!std::isfinite(m[p].error) && !(lower && m[p].error < 0)) || std::isnan(m[p].tolerance)) {
      if (w.finite) w = {0, m[p].tolerance, 0, sample, false}, moved[p] = true;
      continue;
    }
    const double r = lower ? 0 : ratio(m[p]);
    const bool worse = w.sample < 0 || (lower ? m[p].error < w.value : r > w.ratio);
    if (w.finite && worse) w = {m[p].error, m[p].tolerance, r, sample, true}, moved[p] = true;
  }
  return moved;
}

// whether a worst value passes its property's tolerance
bool passes(const Property& p, const Worst& w) {
  return w.finite && identities::passes(p, identities::Measurement{w.value, w.tolerance});
}

// the legend of the path comparison rows, and M's eigenvalues where qdd came closest to failing
std::string path_legend(const Model& model, const std::vector<Property>& props,
                        const std::vector<Worst>& worst, const identities::PathScales& at_qdd) {
  int qdd = -1;
  for (size_t p = 0; p < props.size(); ++p)
    if (props[p].compares == identities::PathQuantity::qdd) qdd = static_cast<int>(p);
  if (qdd < 0) return "";
  // the derivatives' rows (the Christoffel factorization's) and their scales
  const bool derivatives = std::any_of(props.begin(), props.end(), [](const Property& p) {
    return p.measure.find("S_dq") != std::string::npos;
  });
  const double eps = std::numeric_limits<double>::epsilon();
  const double tol =
      identities::path_tolerance_factor * (model.n() + identities::path_tolerance_offset) * eps;
  std::ostringstream os;
  os << "recursive = textbook: d = recursive - textbook, max over the entries; a row shows the "
        "sample of its largest error / tolerance\n"
     << "  tol = " << identities::path_tolerance_factor << " (n + "
     << identities::path_tolerance_offset << ") eps = " << fmt(tol, 3) << " (eps = " << fmt(eps, 3)
     << "): the rounding error bound, relative to the size of the terms summed\n"
     << "  S_M = max|M| + m rho^2, S_c = S_M + max|c_ijk|, S_g = max|g| + |g0| m rho, "
        "S_tau = S_M |qdd|_1 + S_c |qd|_1^2 + S_g + max|tau_f|\n"
     << (derivatives ? "  S_dq = S_c (|qdd|_1 + |qd|_1^2) + S_g, S_dqd = S_c |qd|_1 + max b (b: "
                       "the viscous friction): the sizes of the terms of dtau/dq, dtau/dqd\n"
                     : "")
     << "  (m = " << fmt(at_qdd.mass, 4)
     << " kg, the moving mass; rho = the farthest body origin or centre of mass from the root "
        "origin at the state)\n"
     << "  qdd, a solve with M, at sample " << worst[static_cast<size_t>(qdd)].sample
     << ": lambda_min(M) = " << fmt(at_qdd.lambda_min, 3)
     << ", cond(M) = " << fmt(at_qdd.lambda_max / at_qdd.lambda_min, 3)
     << ", S_M / lambda_min = " << fmt(at_qdd.M / at_qdd.lambda_min, 3) << "\n";
  return os.str();
}

// the report; returns the number of failed properties through `failed`
std::string report(const Model& model, const CheckOptions& o, const std::vector<Worst>& worst,
                   const identities::PathScales& at_qdd, int& failed) {
  Table t({"property", "worst", "at sample", "tolerance", "result", "error measure"},
          {false, true, true, true, false, false});
  failed = 0;
  int checks = 0;
  std::string expected;  // a line per property that fails as the factorization says it must
  const auto& props = identities::properties(o.f);
  for (size_t p = 0; p < props.size(); ++p) {
    const bool ok = passes(props[p], worst[p]);
    const std::string value = !worst[p].finite             ? "not finite"
                              : std::isinf(worst[p].value) ? "Cholesky failed"
                                                           : fmt(worst[p].value, 3);
    // a property the factorization breaks is shown, not counted
    std::string result = ok ? "PASS" : "FAIL";
    if (props[p].expected_to_fail) {
      result = ok ? "PASS (not counted)" : "FAIL (expected)";
      if (!ok)
        expected += props[p].name.substr(0, props[p].name.find(" skew")) +
                    " is not skew-symmetric (expected for the " + lagrange::to_string(o.f) +
                    " factorization): " + props[p].measure.substr(0, props[p].measure.find(',')) +
                    " = " + value + " at sample " + std::to_string(worst[p].sample) +
                    "; qd^T N' qd = 0 still holds (x^T N' x = 0 for x = qd only), and with it the "
                    "energy balance\n";
    } else {
      ++checks;
      failed += ok ? 0 : 1;
    }
    const std::string formula =
        props[p].tolerance_formula.empty() ? "" : "; tol = " + props[p].tolerance_formula;
    t.add_row({props[p].name, value, std::to_string(worst[p].sample),
               (props[p].lower_bound ? "> " : "<= ") + fmt(worst[p].tolerance, 3), result,
               props[p].measure + formula});
  }
  const int not_counted = static_cast<int>(props.size()) - checks;
  std::ostringstream os;
  os << "eldyn check: " << model.name() << " (n = " << model.n() << "), " << o.samples
     << " random states, seed " << o.seed << ", method " << o.method << ", factorization "
     << lagrange::to_string(o.f) << (o.no_friction ? ", friction dropped (--no-friction)" : "")
     << "\n"
     << "tolerances are relative; FD = 4th-order 5-point central difference, step 1e-4/max(1, "
        "max|qd|) for M along qd, 1e-3/max(1, max|qd|, max|qdd|) for E along q(t), 1e-3 for tau "
        "and qdd along each q_k (then 1.25e-4 and 1.56e-5 where the difference has not "
        "converged: a near-singular M)\n\n"
     << t.str("") << "\n"
     << path_legend(model, props, worst, at_qdd) << expected
     << (failed ? std::to_string(failed) + " of " + std::to_string(checks) + " checks FAILED"
                : "all " + std::to_string(checks) + " checks passed")
     << (not_counted ? " (not counted: " + std::to_string(not_counted) +
                           " property expected to fail for the " + lagrange::to_string(o.f) +
                           " factorization)"
                     : "")
     << "\n";
  return os.str();
}

}  // namespace

void add_check(CLI::App& app, int& status) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand("check", "verify the dynamics identities at random states");
  add_model_options(*sub, o->model);
  sub->add_option("--samples", o->samples, "number of random states")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the std::mt19937_64 generator")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            // a whole number in [0, 2^64 - 1]: nothing clamped or wrapped
            std::uint64_t x = 0;
            const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
            if (v.empty() || ec != std::errc() || end != v.data() + v.size())
              return "must be a whole number from 0 to 18446744073709551615, got " + v;
            return "";
          },
          "UINT"))
      ->capture_default_str();
  add_method_option(*sub, o->method,
                    "path whose identities are checked: recursive (default) or lagrange; both are "
                    "always compared");
  add_factorization_option(*sub, o->factorization,
                           "how C is factored out of C qd: christoffel (default) or alternative "
                           "(C' = Mdot - A, whose Mdot - 2C' is not skew-symmetric; textbook path "
                           "only, implies --method lagrange)");
  add_no_friction_option(*sub, o->no_friction);
  sub->callback([o, sub, &status] {
    o->f = resolve_factorization(*sub, o->method, o->factorization);
    const Model loaded = load(o->model);
    const Model model = o->no_friction ? without_friction(loaded) : loaded;
    Data data(model);
    std::mt19937_64 rng(o->seed);
    const auto& props = identities::properties(o->f);
    std::vector<Worst> worst(props.size());
    State qdd_state;  // the state where qdd came closest to its tolerance
    // every sample: a random state, the error and tolerance of each property
    for (int k = 0; k < o->samples; ++k) {
      const State s = random_state(model, rng);
      const std::vector<bool> moved =
          update(worst, measurements(model, data, s, o->method, props), k, props);
      for (size_t p = 0; p < props.size(); ++p)
        if (moved[p] && props[p].compares == identities::PathQuantity::qdd) qdd_state = s;
    }
    const identities::PathScales at_qdd = identities::path_scales(
        model, data, qdd_state, identities::recursive_quantities(model, data, qdd_state));
    int failed = 0;
    std::cout << report(model, *o, worst, at_qdd, failed);
    status = failed ? 1 : 0;
  });
}

}  // namespace eldyn::cli
