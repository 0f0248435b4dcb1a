// `eldyn identify`, run as a process: --method physical with --out writes a URDF that loads with
// the parameters it printed and is physically consistent; --out refuses an inconsistent ols fit
// with one line that names --method physical, and a model that is not a URDF; --plot draws.
#include <gtest/gtest.h>

#include <cstdio>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "expect.hpp"

namespace {

using namespace eldyn::testing::cli;
namespace fs = std::filesystem;

// a log of N random states of `model` at 1 kHz (t, q_, qd_, qdd_, tau_ of every joint), the
// torques its inverse dynamics times `sign`, plus noise of std sigma
std::string write_log(const eldyn::Model& model, const std::string& name, int N, std::uint64_t seed,
                      double sigma, double sign = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  const auto joints = model.joint_names();
  const std::string path = scratch_path(name);
  std::ofstream f(path);
  f.precision(17);
  f << "t";
  for (const char* prefix : {"q_", "qd_", "qdd_", "tau_"})
    for (const std::string& j : joints) f << "," << prefix << j;
  f << "\n";
  eldyn::Data data(model);
  for (int k = 0; k < N; ++k) {
    const auto x = eldyn::testing::random_state(model, rng);
    eldyn::recursive::inverse_dynamics(model, data, x.q, x.qd, x.qdd);
    f << 0.001 * k;
    for (const Eigen::VectorXd* v : {&x.q, &x.qd, &x.qdd})
      for (Eigen::Index j = 0; j < v->size(); ++j) f << "," << (*v)[j];
    for (Eigen::Index j = 0; j < model.n(); ++j) f << "," << sign * data.tau[j] + noise(rng);
    f << "\n";
  }
  return path;
}

class IdentifyCli : public CliTest {};

TEST_F(IdentifyCli, PhysicalWritesAConsistentUrdfWithTheParametersPrinted) {
  const std::string file = model("panda.urdf");
  const eldyn::Model panda = eldyn::load_urdf(file);
  const std::string log = write_log(panda, "panda_train.csv", 400, 7101, 0.05);
  const std::string out = scratch_path("panda_ident.urdf"), png = scratch_path("panda_ident.png");
  std::vector<std::string> args{"identify", file,       "--data",     log,
                                "--method", "physical", "--friction", "coulomb-viscous",
                                "--rotor",  "--out",    out,          "--json"};
  const bool plot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (plot) args.insert(args.end(), {"--plot", png});
  const Outcome r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["physical"].get<bool>());
  EXPECT_EQ(j["out"], out);
  const std::vector<double> printed = j["pi"];
  const Eigen::VectorXd pi = Eigen::Map<const Eigen::VectorXd>(printed.data(), printed.size());
  const eldyn::Model ident = eldyn::load_urdf(out);
  EXPECT_TRUE(eldyn::testing::agree("panda_ident.urdf", "pi", eldyn::parameters(ident), pi,
                                    pi.norm(), 1e-12));
  for (int i = 0; i < ident.num_bodies(); ++i)
    EXPECT_EQ(eldyn::inertial_consistency_problem(pi.data() + eldyn::inertial_index(i)), "");
  // the noise is 0.05 N m: the fit explains the log to about that
  for (const auto& [joint, rms] : j["training"]["rms_per_joint"].items())
    EXPECT_LT(rms.get<double>(), 0.1) << joint;
  if (plot) {
    EXPECT_GT(fs::file_size(png), 10000u);
  }
}

TEST_F(IdentifyCli, OutOfAXacroModelIsTheUrdfItExpandsToWithTheIdentifiedParameters) {
  // the xacro text has macros where the URDF has links: --out writes the expanded URDF
  const std::string file =
      std::string(ELDYN_TEST_DATA_DIR) + "/xacro/ur_2019/ur_description/urdf/ur5_robot.urdf.xacro";
  const eldyn::Model ur5 = eldyn::load_model(file);
  const std::string log = write_log(ur5, "ur5_xacro_train.csv", 300, 7301, 0.02);
  const std::string out = scratch_path("ur5_xacro_ident.urdf");
  const Outcome r =
      run({"identify", file, "--data", log, "--method", "physical", "--out", out, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string written = slurp(out);
  EXPECT_EQ(written.find("xacro:"), std::string::npos);
  const std::vector<double> printed = nlohmann::json::parse(r.out)["pi"];
  const Eigen::VectorXd pi = Eigen::Map<const Eigen::VectorXd>(printed.data(), printed.size());
  const eldyn::Model ident = eldyn::load_urdf(out);
  EXPECT_EQ(ident.joint_names(), ur5.joint_names());
  EXPECT_TRUE(eldyn::testing::agree("ur5_xacro_ident.urdf", "pi", eldyn::parameters(ident), pi,
                                    pi.norm(), 1e-12));
}

TEST_F(IdentifyCli, OutRefusesAnInconsistentFitAndAModelThatIsNotAUrdf) {
  // torques of the arm with every parameter negated: ols fits them, with negative masses
  const std::string file = model("two_link.urdf");
  const eldyn::Model arm = eldyn::load_urdf(file);
  const std::string log = write_log(arm, "negated.csv", 200, 7201, 0, -1);
  const std::string out = scratch_path("negated.urdf");
  Outcome r = run({"identify", file, "--data", log, "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--out " + out + ": the identified parameters are not a physical model"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("identify with --method physical"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // physical fits them with a physical model (worse: the data cannot be explained by one)
  r = run({"identify", file, "--data", log, "--out", out, "--method", "physical", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["physical"].get<bool>());
  EXPECT_NO_THROW((void)eldyn::load_urdf(out));
  // a DH table has no URDF to write into: refused before the log is read
  r = run({"identify", model("puma560.yaml"), "--data", "missing.csv", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out: " + model("puma560.yaml") + " is a "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("DH model; --out writes the identified URDF of a URDF model"),
            std::string::npos)
      << r.err;
}

// a log of the two-link arm following q_j(t) = quartics, without qd_ and qdd_ columns (identify
// derives them), its torques from the exact rates and accelerations
std::string write_quartic_log(const eldyn::Model& arm, const std::string& name) {
  const std::string path = scratch_path(name);
  std::ofstream f(path);
  f.precision(17);
  f << "t,q_joint1,q_joint2,tau_joint1,tau_joint2\n";
  eldyn::Data data(arm);
  const double c[2][5] = {{0.3, 1.1, -1.6, 0.4, 0.11}, {-0.5, -0.7, 1.9, -0.9, 0.13}};
  for (int k = 0; k < 600; ++k) {
    const double t = 0.005 * k;
    Eigen::Vector2d q, qd, qdd;
    for (int j = 0; j < 2; ++j) {
      const double* a = c[j];
      q[j] = a[0] + t * (a[1] + t * (a[2] + t * (a[3] + t * a[4])));
      qd[j] = a[1] + t * (2 * a[2] + t * (3 * a[3] + t * 4 * a[4]));
      qdd[j] = 2 * a[2] + t * (6 * a[3] + t * 12 * a[4]);
    }
    eldyn::recursive::inverse_dynamics(arm, data, q, qd, qdd);
    f << t << "," << q[0] << "," << q[1] << "," << data.tau[0] << "," << data.tau[1] << "\n";
  }
  return path;
}

TEST_F(IdentifyCli, HalfWindowAndDegreeChooseTheFilterOfTheMissingDerivatives) {
  const std::string file = model("two_link.urdf");
  const eldyn::Model arm = eldyn::load_urdf(file);
  ASSERT_EQ(arm.joint_names(), (std::vector<std::string>{"joint1", "joint2"}));
  const std::string log = write_quartic_log(arm, "quartic.csv");
  // the training error of the fit with the filter's options
  auto error = [&](std::vector<std::string> filter) {
    std::vector<std::string> args{"identify", file, "--data", log, "--json"};
    args.insert(args.end(), filter.begin(), filter.end());
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? nlohmann::json::parse(r.out)["training"]["relative_error"].get<double>()
                       : 1.0;
  };
  // the default cubic misses the quartic's fourth-order term; a narrower window misses less
  const double cubic = error({}), narrow = error({"--half-window", "3"});
  EXPECT_GT(cubic, 1e-7);
  EXPECT_LT(narrow, cubic / 5);
  // a quartic is exact on a quartic: only rounding is left
  EXPECT_LT(error({"--degree", "4"}), 1e-9);
  EXPECT_LT(error({"--degree", "4", "--half-window", "30"}), 1e-9);
  const Outcome bad = run({"identify", file, "--data", log, "--degree", "1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("--degree"), std::string::npos) << bad.err;
}

}  // namespace
