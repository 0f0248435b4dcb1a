// Generated code (eldyn::symbolic::generate_cpp, `eldyn codegen`): the generator's output for
// the bundled arms and random robots, compiled with g++ -O2 into a shared object, loaded with
// dlopen and compared with the numeric textbook path (eldyn::lagrange) at 1000 random states;
// the CLI writes the header with the five extern "C" functions of the issue and the combined
// mass_coriolis_gravity, and rejects bad options.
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

// the generated functions of one model, compiled and loaded
struct Library {
  void* handle = nullptr;
  Fq mass_matrix = nullptr, gravity = nullptr, christoffel = nullptr;
  Fqqd coriolis_matrix = nullptr;
  Fqqdqdd inverse_dynamics = nullptr;
  Fmcg mass_coriolis_gravity = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

// generates `name` for the model into its own directory, compiles it with g++ -O2 and loads it
bool build(const eldyn::Model& model, const std::string& name, Library& lib,
           eldyn::symbolic::Source source = eldyn::symbolic::Source::cheaper) {
  const auto t0 = std::chrono::steady_clock::now();
  const eldyn::symbolic::Derivation d = eldyn::symbolic::derive(model);
  const eldyn::symbolic::GeneratedCode code = eldyn::symbolic::generate_cpp(model, d, name, source);
  const double generate = seconds_since(t0);
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  std::ofstream(dir / (name + ".h")) << code.header;
  std::ofstream(dir / (name + ".cpp")) << code.source;
  const fs::path so = dir / ("lib" + name + ".so"), log = dir / "gxx.log";
  const std::string cmd = "g++ -O2 -std=c++17 -shared -fPIC -Wall -Wextra -o " +
                          quote(so.string()) + " " + quote((dir / (name + ".cpp")).string()) +
                          " >" + quote(log.string()) + " 2>&1";
  const auto t1 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  const double compile = seconds_since(t1);
  std::cout << "[codegen] " << name << " (n = " << code.n << "): generated in " << generate
            << " s, g++ -O2 " << compile << " s;";
  for (const auto& f : code.functions)
    std::cout << " " << f.name.substr(name.size() + 1) << " " << f.ops.adds << "+/" << f.ops.muls
              << "*";
  std::cout << std::endl;
  EXPECT_EQ(rc, 0) << name << ":\n" << slurp(log);
  if (rc != 0) return false;
  EXPECT_LT(compile, 30.0) << name << ": g++ -O2 took " << compile << " s";
  EXPECT_TRUE(slurp(log).empty()) << name << ": warnings of g++ -Wall -Wextra:\n" << slurp(log);
  lib.handle = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  EXPECT_NE(lib.handle, nullptr) << dlerror();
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
  return lib.mass_matrix && lib.gravity && lib.christoffel && lib.coriolis_matrix &&
         lib.inverse_dynamics && lib.mass_coriolis_gravity;
}

// ||a - b|| / max(||b||, floor)
double rel(const std::vector<double>& a, const std::vector<double>& b, double floor) {
  double num = 0, den = 0;
  for (size_t i = 0; i < a.size(); ++i) num += (a[i] - b[i]) * (a[i] - b[i]), den += b[i] * b[i];
  return std::sqrt(num) / std::max(std::sqrt(den), floor);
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
  double worst[8] = {0, 0, 0, 0, 0, 0, 0, 0};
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
    for (int a = 0; a < n; ++a) {
      gn[static_cast<size_t>(a)] = data.g[a];
      taun[static_cast<size_t>(a)] = data.tau[a];
      for (int b = 0; b < n; ++b) {
        Mn[static_cast<size_t>(a * n + b)] = data.M(a, b);
        Cn[static_cast<size_t>(a * n + b)] = data.C(a, b);
        for (int k = 0; k < n; ++k)
          cn[static_cast<size_t>((a * n + b) * n + k)] = data.christoffel[k](a, b);
      }
    }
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
  }
  const char* names[8] = {"M", "C", "g", "tau", "c_ijk", "M of mass_coriolis_gravity",
                          "C of mass_coriolis_gravity", "g of mass_coriolis_gravity"};
  for (int i = 0; i < 8; ++i)
    EXPECT_LT(worst[i], 1e-10) << what << ": " << names[i] << ", worst of " << states << " states";
}

TEST(Codegen, GeneratedCodeAgreesWithTheTextbookPathOnEveryBundledModel) {
  // the two-link arm, the PUMA 560 (both tables), the Stanford arm, the Panda, the iiwa, the
  // UR5; the DH tables accept their published non-physical inertias in the file itself
  std::uint64_t seed = 5100;
  for (const std::string& file : eldyn::testing::bundled_model_files()) {
    const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
    const std::string name = eldyn::symbolic::c_identifier(fs::path(file).stem().string());
    Library lib;
    ASSERT_TRUE(build(model, name, lib)) << file;
    expect_agrees(model, lib, 1000, seed++, file);
  }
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
    // M and tau both ways: from the closed form and from CRBA and RNEA on symbols
    for (const auto source :
         {eldyn::symbolic::Source::closed_form, eldyn::symbolic::Source::recursive}) {
      const std::string name = "random" + std::to_string(robot.seed) +
                               (source == eldyn::symbolic::Source::recursive ? "r" : "c");
      Library lib;
      ASSERT_TRUE(build(robot.model, name, lib, source)) << robot.at(0);
      expect_agrees(robot.model, lib, 1000, robot.seed, robot.at(0) + ", " + name);
    }
  }
  // the robots have what the code must handle: a prismatic q, asymmetric Coulomb friction
  // (the indicators [qd > 0], [qd < 0]) and rotor inertia
  EXPECT_GT(prismatic, 0);
  EXPECT_GT(coulomb, 0);
  EXPECT_GT(rotor, 0);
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
        std::vector<std::string>{"codegen", "no/such/model.urdf", "--out", dir}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 2) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
