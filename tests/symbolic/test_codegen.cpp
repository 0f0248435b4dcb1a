// Generated code (eldyn::symbolic::generate_cpp, `eldyn codegen`): the generator's output for
// the bundled arms and random robots, compiled with g++ -O2 into a shared object, loaded with
// dlopen and compared with the numeric textbook path (eldyn::lagrange) at 1000 random states,
// the derivatives (--derivatives) with eldyn::recursive's; the CLI writes the header with the
// five extern "C" functions of the issue and the combined mass_coriolis_gravity, and rejects
// bad options.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <eldyn/symbolic/codegen.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "expect.hpp"

namespace {

using namespace eldyn::testing::cli;

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using Fq = void (*)(const double*, double*);
using Fqqd = void (*)(const double*, const double*, double*);
using Fqqdqdd = void (*)(const double*, const double*, const double*, double*);
using Fmcg = void (*)(const double*, const double*, double*, double*, double*);
using Fid = void (*)(const double*, const double*, const double*, double*, double*);
using Ffd = void (*)(const double*, const double*, const double*, double*, double*, double*);

// the generated functions of one model, compiled and loaded
struct Library {
  void* handle = nullptr;
  Fq mass_matrix = nullptr, gravity = nullptr, christoffel = nullptr;
  Fqqd coriolis_matrix = nullptr;
  Fqqdqdd inverse_dynamics = nullptr;
  Fmcg mass_coriolis_gravity = nullptr;
  Fid inverse_dynamics_derivatives = nullptr;  // with derivatives only
  Ffd forward_dynamics_derivatives = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

// writes the code into its own directory, compiles it with g++ -O2 -Wall -Wextra (and `flags`)
// into a shared object (no warning) and loads it; null on failure (the times are printed, not
// asserted: they belong in the benchmark)
void* compile_and_load(const eldyn::symbolic::GeneratedCode& code, double generate,
                       const std::string& flags = "") {
  const std::string& name = code.name;
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  std::ofstream(dir / (name + ".h")) << code.header;
  std::ofstream(dir / (name + ".cpp")) << code.source;
  const fs::path so = dir / ("lib" + name + ".so"), log = dir / "gxx.log";
  const std::string cmd = "g++ -O2 -std=c++17 -shared -fPIC -Wall -Wextra " + flags + " -o " +
                          quote(so.string()) + " " + quote((dir / (name + ".cpp")).string()) +
                          " >" + quote(log.string()) + " 2>&1";
  const auto t1 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  const double compile = seconds_since(t1);
  std::cout << "[codegen] " << name << " (n = " << code.n << "): generated in " << generate
            << " s, g++ -O2 " << flags << (flags.empty() ? "" : " ") << compile << " s;";
  for (const auto& f : code.functions)
    std::cout << " " << f.name.substr(name.size() + 1) << " " << f.ops.adds << "+/" << f.ops.muls
              << "*";
  std::cout << std::endl;
  EXPECT_EQ(rc, 0) << name << ":\n" << slurp(log);
  if (rc != 0) return nullptr;
  EXPECT_TRUE(slurp(log).empty()) << name << ": warnings of g++ -Wall -Wextra:\n" << slurp(log);
  void* handle = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  EXPECT_NE(handle, nullptr) << dlerror();
  return handle;
}

// generates `name` for the model (with `derivatives`, the two derivative functions too),
// compiles it with g++ -O2 (and `flags`) and loads it
bool build(const eldyn::Model& model, const std::string& name, Library& lib,
           eldyn::symbolic::Source source = eldyn::symbolic::Source::cheaper,
           bool closed_form_dynamics = true, const std::string& flags = "",
           bool derivatives = false) {
  const auto t0 = std::chrono::steady_clock::now();
  eldyn::symbolic::DerivationOptions opt;
  opt.closed_form_dynamics = closed_form_dynamics;
  const eldyn::symbolic::Derivation d = eldyn::symbolic::derive(model, opt);
  const eldyn::symbolic::GeneratedCode code =
      eldyn::symbolic::generate_cpp(model, d, name, source, false, derivatives);
  lib.handle = compile_and_load(code, seconds_since(t0), flags);
  if (!lib.handle) return false;
  const auto sym = [&](const char* what) {
    void* p = dlsym(lib.handle, (name + "_" + what).c_str());
    EXPECT_NE(p, nullptr) << name << "_" << what;
    return p;
  };
  lib.mass_matrix = reinterpret_cast<Fq>(sym("mass_matrix"));
  lib.gravity = reinterpret_cast<Fq>(sym("gravity"));
  lib.christoffel = reinterpret_cast<Fq>(sym("christoffel"));
  lib.coriolis_matrix = reinterpret_cast<Fqqd>(sym("coriolis_matrix"));
  lib.inverse_dynamics = reinterpret_cast<Fqqdqdd>(sym("inverse_dynamics"));
  lib.mass_coriolis_gravity = reinterpret_cast<Fmcg>(sym("mass_coriolis_gravity"));
  if (derivatives) {
    lib.inverse_dynamics_derivatives = reinterpret_cast<Fid>(sym("inverse_dynamics_derivatives"));
    lib.forward_dynamics_derivatives = reinterpret_cast<Ffd>(sym("forward_dynamics_derivatives"));
    if (!lib.inverse_dynamics_derivatives || !lib.forward_dynamics_derivatives) return false;
  }
  return lib.mass_matrix && lib.gravity && lib.christoffel && lib.coriolis_matrix &&
         lib.inverse_dynamics && lib.mass_coriolis_gravity;
}

// ||a - b|| / max(||b||, floor)
double rel(const std::vector<double>& a, const std::vector<double>& b, double floor) {
  double num = 0, den = 0;
  for (size_t i = 0; i < a.size(); ++i) num += (a[i] - b[i]) * (a[i] - b[i]), den += b[i] * b[i];
  return std::sqrt(num) / std::max(std::sqrt(den), floor);
}

// the textbook path's M, C, g, tau (row-major) and c[(i n + j) n + k] = c_ijk, as the
// generated code writes them
void flatten(const eldyn::Data& data, std::vector<double>& M, std::vector<double>& C,
             std::vector<double>& g, std::vector<double>& tau, std::vector<double>& c) {
  const int n = static_cast<int>(data.g.size());
  for (int a = 0; a < n; ++a) {
    g[static_cast<size_t>(a)] = data.g[a];
    tau[static_cast<size_t>(a)] = data.tau[a];
    for (int b = 0; b < n; ++b) {
      M[static_cast<size_t>(a * n + b)] = data.M(a, b);
      C[static_cast<size_t>(a * n + b)] = data.C(a, b);
      for (int k = 0; k < n; ++k)
        c[static_cast<size_t>((a * n + b) * n + k)] = data.christoffel[k](a, b);
    }
  }
}

// X (Eigen, column-major) row-major, as the generated code writes matrices
std::vector<double> row_major(const Eigen::MatrixXd& X) {
  std::vector<double> out;
  for (int i = 0; i < X.rows(); ++i)
    for (int j = 0; j < X.cols(); ++j) out.push_back(X(i, j));
  return out;
}

// The generated derivatives against recursive:: at (q, qd, qdd) and at tau = tau(q, qd, qdd):
// the relative errors of dtau/dq, dtau/dqd, dqdd/dq, dqdd/dqd and M^-1 into e[0 .. 4].
void derivative_errors(const eldyn::Model& model, eldyn::Data& data, const Library& lib,
                       const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& qdd, double* e) {
  const size_t N = static_cast<size_t>(model.n());
  std::vector<double> A(N * N), B(N * N), Mi(N * N);
  lib.inverse_dynamics_derivatives(q.data(), qd.data(), qdd.data(), A.data(), B.data());
  eldyn::recursive::inverse_dynamics_derivatives(model, data, q, qd, qdd);
  const double m = data.M.norm();
  e[0] = rel(A, row_major(data.dtau_dq), m);
  e[1] = rel(B, row_major(data.dtau_dqd), m);
  const Eigen::VectorXd tau = data.tau;
  lib.forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), A.data(), B.data(), Mi.data());
  eldyn::recursive::forward_dynamics_derivatives(model, data, q, qd, tau);
  e[2] = rel(A, row_major(data.dqdd_dq), 1);
  e[3] = rel(B, row_major(data.dqdd_dqd), 1);
  e[4] = rel(Mi, row_major(data.Minv), 1 / m);
}

// every generated function against lagrange:: at `states` random states: q in the limits (or
// [-pi, pi]), qd and qdd in [-1, 1]; 1e-10 relative
void expect_agrees(const eldyn::Model& model, const Library& lib, int states, std::uint64_t seed,
                   const std::string& what) {
  const int n = model.n();
  const size_t N = static_cast<size_t>(n);
  eldyn::Data data(model);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> M(N * N), C(N * N), g(N), tau(N), c(N * N * N);
  std::vector<double> Mn(N * N), Cn(N * N), gn(N), taun(N), cn(N * N * N);
  std::vector<double> M3(N * N), C3(N * N), g3(N);  // from mass_coriolis_gravity
  double worst[13] = {};
  for (int s = 0; s < states; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      const eldyn::JointLimits& L = model.body(i).limits;
      const double lo = L.has_position ? L.lower : -M_PI, hi = L.has_position ? L.upper : M_PI;
      q[i] = lo + (hi - lo) * 0.5 * (U(rng) + 1);
      qd[i] = U(rng);
      qdd[i] = U(rng);
    }
    eldyn::lagrange::inverse_dynamics(model, data, q, qd, qdd);  // M, christoffel, C, g, tau
    lib.mass_matrix(q.data(), M.data());
    lib.coriolis_matrix(q.data(), qd.data(), C.data());
    lib.gravity(q.data(), g.data());
    lib.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    lib.christoffel(q.data(), c.data());
    lib.mass_coriolis_gravity(q.data(), qd.data(), M3.data(), C3.data(), g3.data());
    flatten(data, Mn, Cn, gn, taun, cn);
    const double m = data.M.norm(), v = qd.norm();
    const double e[8] = {rel(M, Mn, m),
                         rel(C, Cn, m * (1 + v)),
                         rel(g, gn, m),
                         rel(tau, taun, m * (1 + v * v) + data.g.norm()),
                         rel(c, cn, m),
                         rel(M3, Mn, m),
                         rel(C3, Cn, m * (1 + v)),
                         rel(g3, gn, m)};
    for (int i = 0; i < 8; ++i) worst[i] = std::max(worst[i], e[i]);
    // the derivatives, where they are generated
    double de[5] = {};
    if (lib.inverse_dynamics_derivatives) derivative_errors(model, data, lib, q, qd, qdd, de);
    for (int i = 0; i < 5; ++i) worst[8 + i] = std::max(worst[8 + i], de[i]);
  }
  const char* names[13] = {"M",
                           "C",
                           "g",
                           "tau",
                           "c_ijk",
                           "M of mass_coriolis_gravity",
                           "C of mass_coriolis_gravity",
                           "g of mass_coriolis_gravity",
                           "dtau/dq",
                           "dtau/dqd",
                           "dqdd/dq",
                           "dqdd/dqd",
                           "M^-1 of forward_dynamics_derivatives"};
  for (int i = 0; i < 13; ++i)
    EXPECT_LT(worst[i], 1e-10) << what << ": " << names[i] << ", worst of " << states << " states";
}

TEST(Codegen, GeneratedCodeAgreesWithTheTextbookPathOnEveryBundledModel) {
  // the two-link arm, the PUMA 560 (both tables), the Stanford arm, the Panda, the iiwa, the
  // UR5; the DH tables accept their published non-physical inertias in the file itself. The
  // two-link arm, the Panda and the UR5 with the derivatives (against recursive::)
  std::uint64_t seed = 5100;
  for (const std::string& file : eldyn::testing::bundled_model_files()) {
    const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
    const std::string name = eldyn::symbolic::c_identifier(fs::path(file).stem().string());
    const bool derivatives = file == "two_link.urdf" || file == "panda.urdf" || file == "ur5.urdf";
    Library lib;
    ASSERT_TRUE(build(model, name, lib, eldyn::symbolic::Source::cheaper, true, "", derivatives))
        << file;
    EXPECT_EQ(lib.inverse_dynamics_derivatives != nullptr, derivatives) << file;
    expect_agrees(model, lib, 1000, seed++, file);
  }
}

// With g++ on x86-64 every function is cloned per instruction set (x86-64-v4, -v3, plain) and
// bound by the loader (an ifunc symbol); -DELDYN_CODEGEN_NO_CLONES and -march=native build one
// function each. All three agree with the textbook path.
TEST(Codegen, InstructionSetClonesAndSingleBuildsAgree) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/puma560.yaml");
  const auto ifuncs = [](const std::string& name) {
    const fs::path so = scratch() / name / ("lib" + name + ".so"), out = scratch() / "nm.txt";
    const std::string cmd =
        "nm -D --defined-only " + quote(so.string()) + " >" + quote(out.string()) + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(out);
    std::istringstream lines(slurp(out));
    int count = 0;
    for (std::string address, type, symbol; lines >> address >> type >> symbol;)
      count += type == "i" && symbol.rfind(name + "_", 0) == 0;
    return count;
  };
  const std::pair<const char*, const char*> builds[] = {{"puma_clones", ""},
                                                        {"puma_one", "-DELDYN_CODEGEN_NO_CLONES"},
                                                        {"puma_native", "-march=native"}};
  for (const auto& [name, flags] : builds) {
    Library lib;
    ASSERT_TRUE(build(model, name, lib, eldyn::symbolic::Source::cheaper, true, flags)) << name;
    expect_agrees(model, lib, 200, 5300, name);
  }
#if defined(__x86_64__)
  EXPECT_EQ(ifuncs("puma_clones"), 6);  // the six functions, each bound by the loader
#endif
  (void)ifuncs;
}

TEST(Codegen, GeneratedCodeAgreesWithTheTextbookPathOnRandomRobots) {
  // random axes and placements, branches, prismatic joints, fixed links, rotor inertia,
  // viscous, asymmetric Coulomb and offset friction
  eldyn::testing::RandomRobotOptions opt;
  opt.max_joints = 4;
  opt.min_joints = 2;
  int prismatic = 0, coulomb = 0, rotor = 0;
  for (eldyn::testing::TestRobot& robot : eldyn::testing::random_robots(5200, 3, opt)) {
    for (int i = 0; i < robot.model.n(); ++i) {
      const eldyn::Body& b = robot.model.body(i);
      prismatic += b.joint_type == eldyn::JointType::prismatic;
      coulomb += b.friction.coulomb_pos != 0 && b.friction.coulomb_pos != -b.friction.coulomb_neg;
      rotor += b.rotor_inertia != 0;
    }
    // M and tau both ways: from the closed form and from CRBA and RNEA on symbols; the
    // derivatives from the derivative recursion on symbols (the closed form's, tau
    // differentiated on the graph, on the two-link arm and the mimic chain)
    for (const auto source :
         {eldyn::symbolic::Source::closed_form, eldyn::symbolic::Source::recursive}) {
      const bool recursive = source == eldyn::symbolic::Source::recursive;
      const std::string name = "random" + std::to_string(robot.seed) + (recursive ? "r" : "c");
      Library lib;
      ASSERT_TRUE(build(robot.model, name, lib, source, true, "", recursive)) << robot.at(0);
      expect_agrees(robot.model, lib, 1000, robot.seed, robot.at(0) + ", " + name);
    }
  }
  // the robots have what the code must handle: a prismatic q, asymmetric Coulomb friction
  // (the indicators [qd > 0], [qd < 0]) and rotor inertia
  EXPECT_GT(prismatic, 0);
  EXPECT_GT(coulomb, 0);
  EXPECT_GT(rotor, 0);
}

TEST(Codegen, ALongChainComesFromTheRecursionsAlone) {
  // the 10-joint chain of docs/derive.md without the closed-form c_ijk, C and tau (which take
  // minutes and GBs there): M and g compared with their closed forms, C, tau and c_ijk from the
  // recursions alone
  const eldyn::Model model =
      eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/symbolic/random_chain10.urdf");
  ASSERT_EQ(model.n(), 10);
  Library lib;
  ASSERT_TRUE(build(model, "chain10", lib, eldyn::symbolic::Source::cheaper, false));
  expect_agrees(model, lib, 200, 5500, "random_chain10.urdf");
  // nothing to choose from: asking for the closed form is an error
  eldyn::symbolic::DerivationOptions opt;
  opt.closed_form_dynamics = false;
  const eldyn::Model two = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  EXPECT_THROW(eldyn::symbolic::generate_cpp(two, eldyn::symbolic::derive(two, opt), "x",
                                             eldyn::symbolic::Source::closed_form),
               eldyn::ArgumentError);
}

TEST(Codegen, AModelWithMimicJointsComesFromTheReducedClosedForms) {
  // the Panda with its hand: 9 bodies, 8 coordinates (the second finger follows the first); the
  // recursions run on the bodies and are not offered
  const eldyn::Model model =
      eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf");
  ASSERT_TRUE(model.has_mimic_joints());
  Library lib;
  ASSERT_TRUE(build(model, "panda_hand", lib));
  expect_agrees(model, lib, 300, 5600, "panda_with_hand.urdf");
  const eldyn::symbolic::Derivation d = eldyn::symbolic::derive(model);
  EXPECT_THROW(eldyn::symbolic::generate_cpp(model, d, "x", eldyn::symbolic::Source::recursive),
               eldyn::ArgumentError);
}

// A chain j1, j2 (revolute) with j3 following j2 (gain -1, offset 0.3) and two fingers, fb
// following fa (prismatic, gain 0.5); viscous and Coulomb friction on every joint.
std::string mimic_chain() {
  const std::string inertial =
      R"(<inertial><mass value="0.5"/><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/>)"
      R"(<inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0.002" izz="0.015"/></inertial>)";
  const std::string rest = R"(<limit lower="-2" upper="2" effort="10" velocity="1"/>)"
                           R"(<dynamics damping="0.2" friction="0.1"/>)";
  // a link and the joint that moves it
  const auto body = [&](const char* name, const char* type, const char* parent, const char* at,
                        const char* axis, const char* mimic) {
    return std::string("<link name=\"") + name + "\">" + inertial + "</link><joint name=\"" + name +
           "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + name +
           "\"/><origin " + at + "/><axis xyz=\"" + axis + "\"/>" + rest + mimic + "</joint>";
  };
  return R"(<robot name="mimic"><link name="base"/>)" +
         body("a", "revolute", "base", R"(xyz="0 0 0")", "0 0 1", "") +
         body("b", "revolute", "a", R"(xyz="0.3 0 0" rpy="1.5708 0 0")", "0 0 1", "") +
         body("c", "revolute", "b", R"(xyz="0.25 0 0")", "0 0 1",
              R"(<mimic joint="b" multiplier="-1" offset="0.3"/>)") +
         body("fa", "prismatic", "c", R"(xyz="0.1 0 0")", "0 1 0", "") +
         body("fb", "prismatic", "c", R"(xyz="0.1 0 0")", "0 -1 0",
              R"(<mimic joint="fa" multiplier="0.5" offset="0.01"/>)") +
         "</robot>";
}

TEST(Codegen, DerivativesOfAModelWithMimicJointsAreInItsCoordinates) {
  // 5 bodies, 3 coordinates: the closed form's tau differentiated with respect to q, against
  // recursive:: (G^T (d/dq_b) G)
  const eldyn::Model model = eldyn::load_urdf_string(mimic_chain());
  ASSERT_TRUE(model.has_mimic_joints());
  ASSERT_EQ(model.n(), 3);
  Library lib;
  ASSERT_TRUE(build(model, "mimic_chain", lib, eldyn::symbolic::Source::cheaper, true, "", true));
  expect_agrees(model, lib, 300, 5700, "mimic chain");
}

// The code generated with symbolic parameters: every function takes p after the state.
struct ParametricLibrary {
  void* handle = nullptr;
  void (*mass_matrix)(const double*, const double*, double*) = nullptr;
  void (*coriolis_matrix)(const double*, const double*, const double*, double*) = nullptr;
  void (*gravity)(const double*, const double*, double*) = nullptr;
  void (*inverse_dynamics)(const double*, const double*, const double*, const double*,
                           double*) = nullptr;
  void (*christoffel)(const double*, const double*, double*) = nullptr;
  void (*mass_coriolis_gravity)(const double*, const double*, const double*, double*, double*,
                                double*) = nullptr;
  const double* values = nullptr;
  const char* const* names = nullptr;
  ~ParametricLibrary() {
    if (handle) dlclose(handle);
  }
};

// symbolic parameters: at the model's values the code agrees with lagrange:: (1e-10); at
// perturbed values (every p_k times 1 + U(-0.2, 0.2)) with the derivation's closed forms
// evaluated at them (symbolic::Evaluator), M and tau from CRBA and RNEA on symbols
void expect_parametric_agrees(const eldyn::Model& model, const std::string& name, int states,
                              std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  eldyn::symbolic::DerivationOptions opt;
  opt.symbolic_parameters = true;
  const eldyn::symbolic::Derivation d = eldyn::symbolic::derive(model, opt);
  const eldyn::symbolic::GeneratedCode code = eldyn::symbolic::generate_cpp(model, d, name);
  ASSERT_EQ(code.parameters.size(), d.parameters.size());
  ASSERT_FALSE(code.parameters.empty());
  ParametricLibrary lib;
  lib.handle = compile_and_load(code, seconds_since(t0));
  ASSERT_NE(lib.handle, nullptr);
  const auto sym = [&](const char* what) { return dlsym(lib.handle, (name + "_" + what).c_str()); };
  lib.mass_matrix = reinterpret_cast<decltype(lib.mass_matrix)>(sym("mass_matrix"));
  lib.coriolis_matrix = reinterpret_cast<decltype(lib.coriolis_matrix)>(sym("coriolis_matrix"));
  lib.gravity = reinterpret_cast<decltype(lib.gravity)>(sym("gravity"));
  lib.inverse_dynamics = reinterpret_cast<decltype(lib.inverse_dynamics)>(sym("inverse_dynamics"));
  lib.christoffel = reinterpret_cast<decltype(lib.christoffel)>(sym("christoffel"));
  lib.mass_coriolis_gravity =
      reinterpret_cast<decltype(lib.mass_coriolis_gravity)>(sym("mass_coriolis_gravity"));
  lib.values = static_cast<const double*>(sym("parameter_values"));
  lib.names = static_cast<const char* const*>(sym("parameter_names"));
  ASSERT_TRUE(lib.mass_matrix && lib.coriolis_matrix && lib.gravity && lib.inverse_dynamics &&
              lib.christoffel && lib.mass_coriolis_gravity && lib.values && lib.names);
  const size_t P = d.parameters.size();
  for (size_t k = 0; k < P; ++k) {
    EXPECT_EQ(lib.values[k], d.parameters[k].value) << name << " p[" << k << "]";
    EXPECT_EQ(std::string(lib.names[k]), d.parameters[k].symbol.get_name());
  }
  const int n = model.n();
  const size_t N = static_cast<size_t>(n);
  eldyn::Data data(model);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> M(N * N), C(N * N), g(N), tau(N), c(N * N * N);
  std::vector<double> M3(N * N), C3(N * N), g3(N);
  double worst_model = 0, worst_perturbed = 0;
  for (int s = 0; s < states; ++s) {
    std::vector<double> q(N), qd(N), qdd(N), p(lib.values, lib.values + P);
    for (size_t i = 0; i < N; ++i) {
      q[i] = M_PI * U(rng);
      qd[i] = U(rng);
      qdd[i] = U(rng);
    }
    const bool perturbed = s % 2 == 1;
    if (perturbed)
      for (double& x : p) x *= 1 + 0.2 * U(rng);
    lib.mass_matrix(q.data(), p.data(), M.data());
    lib.coriolis_matrix(q.data(), qd.data(), p.data(), C.data());
    lib.gravity(q.data(), p.data(), g.data());
    lib.inverse_dynamics(q.data(), qd.data(), qdd.data(), p.data(), tau.data());
    lib.christoffel(q.data(), p.data(), c.data());
    lib.mass_coriolis_gravity(q.data(), qd.data(), p.data(), M3.data(), C3.data(), g3.data());
    std::vector<double> Mr(N * N), Cr(N * N), gr(N), taur(N), cr(N * N * N);
    if (!perturbed) {  // the numeric textbook path
      const Eigen::Map<const Eigen::VectorXd> qv(q.data(), n), qdv(qd.data(), n),
          qddv(qdd.data(), n);
      eldyn::lagrange::inverse_dynamics(model, data, qv, qdv, qddv);
      flatten(data, Mr, Cr, gr, taur, cr);
    } else {  // the closed forms at the perturbed parameters
      const eldyn::symbolic::Evaluator at(d, q, qd, qdd, p);
      for (size_t a = 0; a < N; ++a) {
        gr[a] = at(d.g[a]);
        taur[a] = at(d.tau[a]);
        for (size_t b = 0; b < N; ++b) {
          Mr[a * N + b] = at(d.M[a][b]);
          Cr[a * N + b] = at(d.C[a][b]);
          for (size_t k = 0; k < N; ++k) cr[(a * N + b) * N + k] = at(d.christoffel[a][b][k]);
        }
      }
    }
    double m = 0;
    for (const double x : Mr) m = std::max(m, std::abs(x));
    const double e = std::max({rel(M, Mr, m), rel(C, Cr, m), rel(g, gr, m), rel(tau, taur, m),
                               rel(c, cr, m), rel(M3, Mr, m), rel(C3, Cr, m), rel(g3, gr, m)});
    double& worst = perturbed ? worst_perturbed : worst_model;
    worst = std::max(worst, e);
  }
  EXPECT_LT(worst_model, 1e-10) << name << ": at the model's parameters";
  EXPECT_LT(worst_perturbed, 1e-10) << name << ": at perturbed parameters";
}

TEST(Codegen, SymbolicParametersAreAnArgumentOfEveryFunction) {
  for (const char* file : {"two_link.urdf", "puma560.yaml", "stanford.yaml"}) {
    const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
    expect_parametric_agrees(
        model, "p_" + eldyn::symbolic::c_identifier(fs::path(file).stem().string()), 100, 5300);
  }
  eldyn::testing::RandomRobotOptions opt;
  opt.max_joints = 3;
  opt.min_joints = 2;
  for (eldyn::testing::TestRobot& robot : eldyn::testing::random_robots(5400, 2, opt))
    expect_parametric_agrees(robot.model, "p_random" + std::to_string(robot.seed), 100, robot.seed);
}

TEST(Codegen, NamesAreCIdentifiers) {
  using eldyn::symbolic::c_identifier;
  using eldyn::symbolic::is_c_identifier;
  EXPECT_EQ(c_identifier("two_link_planar"), "two_link_planar");
  EXPECT_EQ(c_identifier("panda-arm 2"), "panda_arm_2");
  EXPECT_EQ(c_identifier("7dof"), "_7dof");
  EXPECT_EQ(c_identifier(""), "robot");
  EXPECT_TRUE(is_c_identifier("_a1"));
  EXPECT_FALSE(is_c_identifier("1a"));
  EXPECT_FALSE(is_c_identifier("a-b"));
  EXPECT_FALSE(is_c_identifier(""));
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  EXPECT_THROW(eldyn::symbolic::generate_cpp(model, eldyn::symbolic::derive(model), "a b"),
               eldyn::ArgumentError);
}

// --- the CLI ---

using CodegenCli = CliTest;

TEST_F(CodegenCli, WritesTheHeaderWithTheExternCFunctions) {
  const fs::path dir = scratch() / "cli";
  const Outcome r =
      run({"codegen", model("two_link.urdf"), "--lang", "cpp", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  ASSERT_TRUE(fs::exists(dir / "two_link_planar.h"));
  ASSERT_TRUE(fs::exists(dir / "two_link_planar.cpp"));
  const std::string h = slurp(dir / "two_link_planar.h");
  for (const char* want :
       {"extern \"C\" {", "two_link_planar_dof = 2",
        "void two_link_planar_mass_matrix(const double* q, double* M);",
        "void two_link_planar_coriolis_matrix(const double* q, const double* qd, double* C);",
        "void two_link_planar_gravity(const double* q, double* g);",
        "void two_link_planar_inverse_dynamics(const double* q, const double* qd, const double* "
        "qdd, double* tau);",
        "void two_link_planar_christoffel(const double* q, double* c);",
        "void two_link_planar_mass_coriolis_gravity(const double* q, const double* qd, double* M, "
        "double* C, double* g);"})
    EXPECT_NE(h.find(want), std::string::npos) << want << "\n" << h;
  // the sine and cosine of each joint once; the operation counts on stdout and in the source
  const std::string cpp = slurp(dir / "two_link_planar.cpp");
  EXPECT_NE(cpp.find("const double c2 = std::cos(q[1]);"), std::string::npos) << cpp;
  EXPECT_NE(cpp.find("// operations: "), std::string::npos);
  EXPECT_NE(r.out.find("two_link_planar_inverse_dynamics"), std::string::npos) << r.out;
  // --name and --json
  const Outcome j =
      run({"codegen", model("two_link.urdf"), "--out", dir.string(), "--name", "arm2", "--json"});
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_TRUE(fs::exists(dir / "arm2.h"));
  EXPECT_NE(j.out.find("\"arm2_mass_matrix\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"recursive_operations\""), std::string::npos) << j.out;
  // --symbolic-params: p after the state, the parameters listed and declared
  const Outcome p = run({"codegen", model("two_link.urdf"), "--out", dir.string(), "--name",
                         "arm2p", "--symbolic-params", "--json"});
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(p.out.find("\"m1\""), std::string::npos) << p.out;
  const std::string hp = slurp(dir / "arm2p.h");
  for (const char* want :
       {"arm2p_num_parameters = 12", "p[4] = m1: mass of body 1 (2)",
        "extern const double arm2p_parameter_values[arm2p_num_parameters];",
        "void arm2p_gravity(const double* q, const double* p, double* g);",
        "void arm2p_inverse_dynamics(const double* q, const double* qd, const double* qdd, const "
        "double* p, double* tau);"})
    EXPECT_NE(hp.find(want), std::string::npos) << want << "\n" << hp;
}

TEST_F(CodegenCli, DerivativesWriteTheTwoFunctions) {
  // --derivatives: the two functions declared and defined, their counts printed; with
  // --symbolic-params they take p after the state
  const fs::path dir = scratch() / "cli_derivatives";
  const Outcome r = run({"codegen", model("two_link.urdf"), "--out", dir.string(), "--name", "arm",
                         "--derivatives", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h = slurp(dir / "arm.h"), cpp = slurp(dir / "arm.cpp");
  for (const char* want :
       {"void arm_inverse_dynamics_derivatives(const double* q, const double* qd, const double* "
        "qdd, double* dtau_dq, double* dtau_dqd);",
        "void arm_forward_dynamics_derivatives(const double* q, const double* qd, const double* "
        "tau, double* dqdd_dq, double* dqdd_dqd, double* Minv);",
        "dtau_dq[i n + j] = dtau_i/dq_j"})
    EXPECT_NE(h.find(want), std::string::npos) << want << "\n" << h;
  EXPECT_NE(cpp.find("arm_CLONES void arm_forward_dynamics_derivatives("), std::string::npos);
  EXPECT_NE(cpp.find("// M = L D L^T"), std::string::npos);  // M factored in the function
  EXPECT_NE(r.out.find("\"arm_inverse_dynamics_derivatives\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"arm_forward_dynamics_derivatives\""), std::string::npos) << r.out;
  // without the flag, neither
  const Outcome plain = run({"codegen", model("two_link.urdf"), "--out", dir.string()});
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(slurp(dir / "two_link_planar.h").find("derivatives"), std::string::npos);
  const Outcome p = run({"codegen", model("two_link.urdf"), "--out", dir.string(), "--name", "armp",
                         "--derivatives", "--symbolic-params"});
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(slurp(dir / "armp.h")
                .find("void armp_forward_dynamics_derivatives(const double* q, const double* qd, "
                      "const double* tau, const double* p, double* dqdd_dq, double* dqdd_dqd, "
                      "double* Minv);"),
            std::string::npos);
}

TEST_F(CodegenCli, BadInputIsOneLineAndExitCodeTwo) {
  const std::string dir = (scratch() / "bad").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"codegen", model("two_link.urdf"), "--lang", "fortran", "--out",
                                 dir},
        std::vector<std::string>{"codegen", model("two_link.urdf"), "--out", "/proc/no/such"},
        std::vector<std::string>{"codegen", model("two_link.urdf"), "--out", dir, "--name",
                                 "1bad-name"},
        std::vector<std::string>{"codegen", model("two_link.urdf")},
        std::vector<std::string>{"codegen", model("two_link.urdf"), "--out", dir, "--source",
                                 "numeric"},
        std::vector<std::string>{"codegen", "no/such/model.urdf", "--out", dir}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 2) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
