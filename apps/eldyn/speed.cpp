// eldyn speed MODEL [--json] [--seconds S]: times every algorithm of both paths on this model,
// with the library as installed, at 64 random states in the joint limits (like MuJoCo's
// testspeed). Prints the median ns per call over 7 repetitions and the calls per second.
#include <algorithm>
#include <cstdint>
#include <ctime>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "check.hpp"
#include "common.hpp"

namespace eldyn::cli {
namespace {

constexpr int kStates = 64;
constexpr int kRepetitions = 7;

struct SpeedOptions {
  ModelOptions model;
  bool json = false;
  double seconds = 2.0;
};

/// One timed operation: call(s) runs it once at state s.
struct Op {
  std::string name;
  std::function<void(const State&)> call;
  int max_n = 1 << 30;  ///< larger models skip it: its cost grows too fast (n^3, n^4)
};

// the sizes above which the textbook path's O(n^4) and the O(n^3) ops are not timed
constexpr int kMaxNForN4 = 60, kMaxNForN3 = 300;

// every algorithm, named as scripts/bench names it; the textbook path's with "lagrange_"
std::vector<Op> operations(const Model& model, Data& data) {
  const Model* pm = &model;
  Data* pd = &data;
  return {
      {"rnea", [pm, pd](const State& s) { rnea(*pm, *pd, s.q, s.qd, s.qdd); }},
      {"crba", [pm, pd](const State& s) { crba(*pm, *pd, s.q); }},
      {"gravity", [pm, pd](const State& s) { recursive::gravity(*pm, *pd, s.q); }},
      {"coriolis_forces",
       [pm, pd](const State& s) { recursive::coriolis_forces(*pm, *pd, s.q, s.qd); }},
      {"coriolis_matrix",
       [pm, pd](const State& s) { recursive::coriolis_matrix(*pm, *pd, s.q, s.qd); }},
      {"christoffel", [pm, pd](const State& s) { recursive::christoffel(*pm, *pd, s.q); },
       kMaxNForN3},
      {"aba", [pm, pd](const State& s) { aba(*pm, *pd, s.q, s.qd, s.qdd); }},
      {"minv", [pm, pd](const State& s) { recursive::mass_matrix_inverse(*pm, *pd, s.q); }},
      {"jacobians", [pm, pd](const State& s) { recursive::jacobians(*pm, *pd, s.q); }},
      {"lagrange_mass_matrix", [pm, pd](const State& s) { lagrange::mass_matrix(*pm, *pd, s.q); },
       kMaxNForN3},
      {"lagrange_gravity", [pm, pd](const State& s) { lagrange::gravity(*pm, *pd, s.q); }},
      {"lagrange_coriolis_matrix",
       [pm, pd](const State& s) { lagrange::coriolis_matrix(*pm, *pd, s.q, s.qd); }, kMaxNForN4},
      {"lagrange_christoffel", [pm, pd](const State& s) { lagrange::christoffel(*pm, *pd, s.q); },
       kMaxNForN4},
      {"lagrange_inverse_dynamics",
       [pm, pd](const State& s) { lagrange::inverse_dynamics(*pm, *pd, s.q, s.qd, s.qdd); },
       kMaxNForN4},
      {"lagrange_forward_dynamics",
       [pm, pd](const State& s) { lagrange::forward_dynamics(*pm, *pd, s.q, s.qd, s.qdd); },
       kMaxNForN4},
  };
}

// this thread's CPU time in ns (as Google Benchmark's "cpu time": time the thread was not
// running, on a shared machine, does not count)
double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// CPU ns per call of `calls` calls, cycling through the states
double time_calls(const Op& op, const std::vector<State>& states, std::int64_t calls) {
  const double t0 = thread_cpu_ns();
  for (std::int64_t k = 0; k < calls; ++k) op.call(states[static_cast<size_t>(k % kStates)]);
  return (thread_cpu_ns() - t0) / static_cast<double>(calls);
}

// median ns per call of kRepetitions repetitions that together take about `budget` seconds
double median_ns(const Op& op, const std::vector<State>& states, double budget) {
  // calls per repetition: doubled from one state cycle until a repetition takes its share
  const double per_rep_ns = 1e9 * budget / kRepetitions;
  std::int64_t calls = kStates;
  double ns = time_calls(op, states, calls);  // also the warm-up
  while (ns * static_cast<double>(calls) < 0.5 * per_rep_ns && calls < (std::int64_t{1} << 40)) {
    calls *= 2;
    ns = time_calls(op, states, calls);
  }
  calls = std::max<std::int64_t>(1, static_cast<std::int64_t>(per_rep_ns / ns));
  std::vector<double> reps;
  for (int r = 0; r < kRepetitions; ++r) reps.push_back(time_calls(op, states, calls));
  std::nth_element(reps.begin(), reps.begin() + kRepetitions / 2, reps.end());
  return reps[kRepetitions / 2];
}

// "1,234" for large numbers, "12.3" for small ones
std::string ns_text(double ns) {
  if (ns < 100) return fmt(ns, 3);
  std::string digits = std::to_string(static_cast<long long>(ns + 0.5)), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ",";
    out += digits[i];
  }
  return out;
}

void run(const SpeedOptions& o) {
  const Model model = load(o.model);
  Data data(model);
  std::mt19937_64 rng(1);
  std::vector<State> states;
  for (int s = 0; s < kStates; ++s) states.push_back(random_state(model, rng));
  const std::vector<Op> ops = operations(model, data);
  const double budget = o.seconds / (1.2 * static_cast<double>(ops.size()));  // per op
  // warm-up, untimed: the CPU's clock, the caches and the lazy initialisation settle
  for (const Op& op : ops)
    if (model.n() <= op.max_n) (void)median_ns(op, states, 0.2 * budget);
  nlohmann::json records = nlohmann::json::array();
  Table t({"op", "ns per call", "calls per second"}, {false, true, true});
  std::string skipped;
  for (const Op& op : ops) {
    if (model.n() > op.max_n) {
      skipped += (skipped.empty() ? "" : ", ") + op.name;
      continue;
    }
    const double ns = median_ns(op, states, budget);
    records.push_back({{"op", op.name},
                       {"ns_per_call", ns},
                       {"calls_per_second", 1e9 / ns},
                       {"model", model.name()},
                       {"n", model.n()},
                       {"kernel_variant", kernel_variant()}});
    t.add_row({op.name, ns_text(ns), ns_text(1e9 / ns)});
  }
  if (o.json) {
    std::cout << records.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return;
  }
  std::cout << "eldyn speed: " << model.name() << " (n = " << model.n() << "), kernel variant "
            << kernel_variant() << ", " << kStates << " random states in the joint limits\n"
            << "CPU time per call, median of " << kRepetitions << " repetitions, one thread, "
            << std::thread::hardware_concurrency() << " hardware threads\n\n"
            << t.str("") << "\n"
            << (skipped.empty() ? ""
                                : "not timed for n = " + std::to_string(model.n()) +
                                      " (their cost "
                                      "grows as n^3 or n^4): " +
                                      skipped + "\n")
            << "rnea: inverse dynamics; crba: M; aba: forward dynamics; minv: M^-1; lagrange_*: "
               "the textbook path\n";
}

}  // namespace

void add_speed(CLI::App& app, int& status) {
  auto o = std::make_shared<SpeedOptions>();
  CLI::App* sub =
      app.add_subcommand("speed", "time every algorithm on this model, as the library is built");
  add_model_options(*sub, o->model);
  sub->add_flag("--json", o->json, "print a JSON list of {op, ns_per_call, calls_per_second}");
  sub->add_option("--seconds", o->seconds, "about how long the whole run takes")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  sub->callback([o, &status] {
    run(*o);
    status = 0;
  });
}

}  // namespace eldyn::cli
