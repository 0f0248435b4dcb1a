// Shared by every benchmark executable (eldyn, KDL, MuJoCo, DART); header-only so that each
// executable compiles it with its own flags (never mix -march=native Eigen code with the
// Debian libraries' objects).
//
// Protocol:
// - bench_eldyn generates, per robot, 64 seeded random states (q uniform within the joint
//   limits, [-pi, pi] for continuous joints; qd, qdd, tau uniform in [-1, 1]) and writes them,
//   with eldyn's results at state 0 and the joint names in eldyn's order, to
//   <out>/reference/<robot>.json. The peers read that file: same states, and a sanity check of
//   their own results at state 0 against eldyn's (joints mapped by name), written to
//   <out>/checks_<library>.json and printed.
// - Timing: Google Benchmark, one benchmark "<robot>/<op>" per operation; each iteration is
//   one call at the next of the 64 states (cycling), through a std::function (same overhead,
//   ~1-2 ns, for every library).
// - --callgrind K1 K2: no Google Benchmark; for every op, one warm-up call, then K1 calls and
//   K2 calls, each loop bracketed by CALLGRIND_ZERO_STATS / CALLGRIND_DUMP_STATS_AT(
//   "<library> <robot> <op> <K>"). Instructions per call = (I(K2) - I(K1)) / (K2 - K1):
//   set-up and the loop's fixed cost cancel.
#pragma once

#include <benchmark/benchmark.h>
#include <valgrind/callgrind.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef ELDYN_BENCH_MODELS_DIR
#error "ELDYN_BENCH_MODELS_DIR must be defined (bench/models)"
#endif

namespace bench {

using json = nlohmann::json;

struct RobotSpec {
  std::string name, file, root, tip;  // tip empty: the whole tree
};

inline const std::vector<RobotSpec>& robots() {
  static const std::vector<RobotSpec> list = {
      {"panda", "panda.urdf", "panda_link0", "panda_link8"},
      {"ur5", "ur5.urdf", "world", "wrist_3_link"},
      {"iiwa14", "iiwa14.urdf", "base", "iiwa_link_7"},
      {"chain30", "chain30.urdf", "base", "link30"},
      {"tree20", "tree20.urdf", "base", ""},
      {"chain10", "chain10.urdf", "base", "link10"},
      {"chain20", "chain20.urdf", "base", "link20"},
      {"chain40", "chain40.urdf", "base", "link40"},
  };
  return list;
}

inline std::string model_path(const RobotSpec& r) {
  return std::string(ELDYN_BENCH_MODELS_DIR) + "/" + r.file;
}

constexpr int kStates = 64;

struct State {
  Eigen::VectorXd q, qd, qdd, tau;
};

struct Reference {
  std::string robot;
  std::vector<std::string> joints;  // eldyn's order = the order of q in the states
  std::vector<State> states;
  std::map<std::string, Eigen::MatrixXd> values;  // op -> eldyn's result at state 0
  std::map<std::string, Eigen::MatrixXd> jac;     // frame name -> 6 x n [v; w] at its origin
};

inline json to_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

inline json to_json_vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

inline Eigen::MatrixXd matrix_from_json(const json& rows) {
  const Eigen::Index r = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index c = r ? static_cast<Eigen::Index>(rows[0].size()) : 0;
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

inline Eigen::VectorXd vector_from_json(const json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = a[i].get<double>();
  return v;
}

inline std::string reference_path(const std::string& out, const std::string& robot) {
  return out + "/reference/" + robot + ".json";
}

inline void write_reference(const std::string& out, const Reference& ref) {
  std::filesystem::create_directories(out + "/reference");
  json j;
  j["robot"] = ref.robot;
  j["joints"] = ref.joints;
  j["states"] = json::array();
  for (const State& s : ref.states)
    j["states"].push_back({{"q", to_json_vec(s.q)},
                           {"qd", to_json_vec(s.qd)},
                           {"qdd", to_json_vec(s.qdd)},
                           {"tau", to_json_vec(s.tau)}});
  for (const auto& [op, m] : ref.values) j["values"][op] = to_json(m);
  for (const auto& [frame, m] : ref.jac) j["jac"][frame] = to_json(m);
  std::ofstream f(reference_path(out, ref.robot));
  f.precision(17);
  f << j.dump() << "\n";
}

inline Reference read_reference(const std::string& out, const std::string& robot) {
  const std::string path = reference_path(out, robot);
  std::ifstream f(path);
  if (!f)
    throw std::runtime_error(path + ": missing (run bench_eldyn first: it writes the states)");
  const json j = json::parse(f);
  Reference ref;
  ref.robot = robot;
  ref.joints = j.at("joints").get<std::vector<std::string>>();
  for (const json& s : j.at("states"))
    ref.states.push_back({vector_from_json(s.at("q")), vector_from_json(s.at("qd")),
                          vector_from_json(s.at("qdd")), vector_from_json(s.at("tau"))});
  for (const auto& [op, m] : j.at("values").items()) ref.values[op] = matrix_from_json(m);
  for (const auto& [frame, m] : j.at("jac").items()) ref.jac[frame] = matrix_from_json(m);
  return ref;
}

/// perm[k] = the peer's index of eldyn joint k (by name); throws naming the missing joint.
inline std::vector<int> joint_permutation(const Reference& ref,
                                          const std::vector<std::string>& peer_names) {
  if (peer_names.size() != ref.joints.size())
    throw std::runtime_error(ref.robot + ": peer has " + std::to_string(peer_names.size()) +
                             " joints, eldyn " + std::to_string(ref.joints.size()));
  std::vector<int> perm;
  for (const std::string& name : ref.joints) {
    auto it = std::find(peer_names.begin(), peer_names.end(), name);
    if (it == peer_names.end()) throw std::runtime_error(ref.robot + ": peer has no joint " + name);
    perm.push_back(static_cast<int>(it - peer_names.begin()));
  }
  return perm;
}

/// eldyn-ordered vector -> peer-ordered.
inline Eigen::VectorXd to_peer(const Eigen::VectorXd& v, const std::vector<int>& perm) {
  Eigen::VectorXd out(v.size());
  for (size_t k = 0; k < perm.size(); ++k) out(perm[k]) = v(static_cast<Eigen::Index>(k));
  return out;
}
/// peer-ordered vector -> eldyn-ordered.
inline Eigen::VectorXd from_peer(const Eigen::VectorXd& v, const std::vector<int>& perm) {
  Eigen::VectorXd out(v.size());
  for (size_t k = 0; k < perm.size(); ++k) out(static_cast<Eigen::Index>(k)) = v(perm[k]);
  return out;
}
/// peer-ordered n x n -> eldyn-ordered.
inline Eigen::MatrixXd from_peer(const Eigen::MatrixXd& m, const std::vector<int>& perm) {
  const Eigen::Index n = m.rows();
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) out(i, j) = m(perm[i], perm[j]);
  return out;
}
/// peer-ordered 6 x n (columns = joints) -> eldyn-ordered columns.
inline Eigen::MatrixXd cols_from_peer(const Eigen::MatrixXd& m, const std::vector<int>& perm) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index k = 0; k < m.cols(); ++k) out.col(k) = m.col(perm[k]);
  return out;
}

/// Sanity checks of one library against eldyn's state-0 results.
class Checker {
 public:
  explicit Checker(std::string library) : library_(std::move(library)) {}

  /// max |got - want| / max(max |want|, 1e-12).
  void add(const std::string& robot, const std::string& op, const Eigen::MatrixXd& got,
           const Eigen::MatrixXd& want, const std::string& what = "") {
    double rel = INFINITY;
    if (got.rows() == want.rows() && got.cols() == want.cols())
      rel = (got - want).cwiseAbs().maxCoeff() / std::max(want.cwiseAbs().maxCoeff(), 1e-12);
    add_rel(robot, op, rel, what);
  }
  /// A relative difference computed by the caller.
  void add_rel(const std::string& robot, const std::string& op, double rel,
               const std::string& what = "") {
    const bool ok = rel < 1e-6;
    std::printf("check %-7s %-8s %-16s max rel diff %.2e %s%s%s\n", library_.c_str(), robot.c_str(),
                op.c_str(), rel, ok ? "ok" : "MISMATCH", what.empty() ? "" : "  ", what.c_str());
    records_.push_back({{"library", library_},
                        {"robot", robot},
                        {"op", op},
                        {"max_rel_diff", std::isfinite(rel) ? json(rel) : json(nullptr)},
                        {"ok", ok},
                        {"what", what}});
  }
  void note(const std::string& robot, const std::string& op, const std::string& what) {
    std::printf("check %-7s %-8s %-16s %s\n", library_.c_str(), robot.c_str(), op.c_str(),
                what.c_str());
    records_.push_back({{"library", library_},
                        {"robot", robot},
                        {"op", op},
                        {"max_rel_diff", nullptr},
                        {"ok", nullptr},
                        {"what", what}});
  }
  void write(const std::string& out) const {
    std::filesystem::create_directories(out);
    std::ofstream f(out + "/checks_" + library_ + ".json");
    f << records_.dump(1) << "\n";
  }

 private:
  std::string library_;
  json records_ = json::array();
};

/// One timed operation: call(i) runs it once at state i (0 <= i < kStates).
struct Op {
  std::string robot, op;
  std::function<void(int)> call;
};

struct Options {
  std::string out = "bench-results";
  std::string library = "eldyn";  ///< --library NAME: the name of the results (eldyn variants)
  bool callgrind = false;
  long k1 = 64, k2 = 192;
};

/// Removes --out DIR, --library NAME and --callgrind K1 K2 from argv (the rest goes to Google
/// Benchmark).
inline Options parse_options(int& argc, char** argv) {
  Options o;
  int w = 1;
  for (int r = 1; r < argc; ++r) {
    if (std::strcmp(argv[r], "--out") == 0 && r + 1 < argc) {
      o.out = argv[++r];
    } else if (std::strcmp(argv[r], "--library") == 0 && r + 1 < argc) {
      o.library = argv[++r];
    } else if (std::strcmp(argv[r], "--callgrind") == 0 && r + 2 < argc) {
      o.callgrind = true;
      o.k1 = std::atol(argv[++r]);
      o.k2 = std::atol(argv[++r]);
    } else {
      argv[w++] = argv[r];
    }
  }
  argc = w;
  return o;
}

/// Runs the ops: Google Benchmark, or the callgrind loops.
inline int run(int argc, char** argv, const Options& o, const std::string& library,
               const std::vector<Op>& ops) {
  if (o.callgrind) {
    for (const Op& op : ops) {
      op.call(0);  // warm-up: lazy initialisation, first-touch
      for (long K : {o.k1, o.k2}) {
        const std::string tag = library + " " + op.robot + " " + op.op + " " + std::to_string(K);
        CALLGRIND_ZERO_STATS;
        for (long k = 0; k < K; ++k) op.call(static_cast<int>(k % kStates));
        CALLGRIND_DUMP_STATS_AT(tag.c_str());
      }
    }
    std::printf("callgrind loops done: %zu ops, K1 = %ld, K2 = %ld\n", ops.size(), o.k1, o.k2);
    return 0;
  }
  for (const Op& op : ops) {
    const std::function<void(int)>* call = &op.call;
    benchmark::RegisterBenchmark((op.robot + "/" + op.op).c_str(), [call](benchmark::State& st) {
      int i = 0;
      for (auto _ : st) {
        (*call)(i);
        benchmark::ClobberMemory();
        if (++i == kStates) i = 0;
      }
    });
  }
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("library", library);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace bench
