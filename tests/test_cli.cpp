// The command-line tool `eldyn`, run as a process: outputs, exit codes, one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using namespace eldyn::testing::cli;

namespace fs = std::filesystem;

using Cli = CliTest;

const std::vector<std::string> kS2{
    "--q", "0.7853981633974483,1.0471975511965976", "--qd", "1,-0.5", "--qdd", "0.5,2"};

// a vector of a JSON document against expected values
void expect_near(const nlohmann::json& j, const std::vector<double>& expected, double tol) {
  ASSERT_EQ(j.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(j[i].get<double>(), expected[i], tol) << i;
}

TEST_F(Cli, EvalJsonMomentumIsTwoLinkMTimesQdOnBothPaths) {
  // M(q2 = pi/3) = [3.14 0.64; 0.64 0.34], qd = (1, -0.5): p = M qd = (2.82, 0.47)
  for (const char* method : {"recursive", "lagrange"}) {
    std::vector<std::string> args{"eval", model("two_link.urdf"), "--json", "--method", method};
    args.insert(args.end(), kS2.begin(), kS2.end());
    const Outcome r = run(args);
    ASSERT_EQ(r.code, 0) << r.err;
    expect_near(nlohmann::json::parse(r.out)["p"], {2.82, 0.47}, 1e-9);
  }
}

TEST_F(Cli, EvalJsonMatchesTwoLinkClosedFormAtS2) {
  std::vector<std::string> args{"eval", model("two_link.urdf"), "--json"};
  args.insert(args.end(), kS2.begin(), kS2.end());
  const Outcome r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // exactly the documented keys
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"C", "M", "Mdot", "factorization", "g", "joints",
                                            "kinetic_energy", "p", "potential_energy", "q", "qd",
                                            "qdd", "tau"}));
  EXPECT_EQ(j["joints"], (std::vector<std::string>{"joint1", "joint2"}));
  expect_near(j["q"], {0.7853981633974483, 1.0471975511965976}, 0);
  expect_near(j["M"][0], {3.14, 0.64}, 1e-9);
  expect_near(j["M"][1], {0.64, 0.34}, 1e-9);
  expect_near(j["C"][0], {0.2598076211, -0.2598076211}, 1e-9);
  expect_near(j["C"][1], {0.5196152423, 0}, 1e-9);
  expect_near(j["g"], {15.8183849091, -1.5234088995}, 1e-9);
  expect_near(j["tau"], {19.0580963408, -0.0037936572}, 1e-9);
  // Mdot = C + C^T, K = 1/2 qd^T M qd
  expect_near(j["Mdot"][0], {2 * 0.2598076211353316, 0.2598076211353316}, 1e-9);
  EXPECT_NEAR(j["kinetic_energy"].get<double>(), 0.5 * (3.14 - 0.64 + 0.34 * 0.25), 1e-12);
}

TEST_F(Cli, EvalRecursiveAndLagrangeGiveTheSameNumbers) {
  std::vector<std::string> args{
      "eval",  model("panda.urdf"),           "--json", "--christoffel",
      "--q",   "0.1,-0.4,0.2,-2,0.3,1.6,0.5", "--qd",   "0.5,-0.3,0.2,0.4,-0.6,0.1,0.8",
      "--qdd", "1,0.5,-0.5,0.2,0,-1,0.3"};
  const Outcome rec = run(args);
  args.insert(args.end(), {"--method", "lagrange"});
  const Outcome lag = run(args);
  ASSERT_EQ(rec.code, 0) << rec.err;
  ASSERT_EQ(lag.code, 0) << lag.err;
  const auto a = nlohmann::json::parse(rec.out), b = nlohmann::json::parse(lag.out);
  for (const char* key : {"tau", "g"})
    expect_near(a[key], b[key].get<std::vector<double>>(), 1e-10);
  for (const char* key : {"M", "C", "Mdot"})
    for (size_t i = 0; i < 7; ++i)
      expect_near(a[key][i], b[key][i].get<std::vector<double>>(), 1e-10);
  for (size_t i = 0; i < 7; ++i)
    for (size_t j = 0; j < 7; ++j)
      expect_near(a["christoffel"][i][j], b["christoffel"][i][j].get<std::vector<double>>(), 1e-10);
  EXPECT_NEAR(a["kinetic_energy"].get<double>(), b["kinetic_energy"].get<double>(), 1e-10);
}

TEST_F(Cli, EvalChristoffelIsIndexedIJK) {
  std::vector<std::string> args{"eval", model("two_link.urdf"), "--json", "--christoffel",
                                "--friction"};
  args.insert(args.end(), kS2.begin(), kS2.end());
  const Outcome r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // h = -0.6 sin q2; c_121 = c_211 = c_221 = h, c_112 = -h (1-based), all others 0
  const double h = -0.6 * std::sin(1.0471975511965976);
  const auto& c = j["christoffel"];
  EXPECT_NEAR(c[0][1][0].get<double>(), h, 1e-12);
  EXPECT_NEAR(c[1][0][0].get<double>(), h, 1e-12);
  EXPECT_NEAR(c[1][1][0].get<double>(), h, 1e-12);
  EXPECT_NEAR(c[0][0][1].get<double>(), -h, 1e-12);
  EXPECT_NEAR(c[0][0][0].get<double>(), 0, 1e-12);
  expect_near(j["tau_f"], {0, 0}, 0);
}

TEST_F(Cli, EvalTextLabelsRowsWithJointNames) {
  const Outcome r = run({"eval", model("panda.urdf"), "--q", "0,-0.5,0,-2,0,1.5,0.7"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"M(q)", "C(q, qd)", "g(q)", "tau", "Mdot", "kinetic energy",
                        "potential energy", "panda_joint1", "panda_joint7"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST_F(Cli, EvalGravityOptionReplacesTheModels) {
  const Outcome r = run({"eval", model("two_link.urdf"), "--json", "--gravity", "0,0,0"});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_near(nlohmann::json::parse(r.out)["g"], {0, 0}, 0);
}

TEST_F(Cli, InfoListsJointNames) {
  const Outcome r = run({"info", model("panda.urdf")});
  ASSERT_EQ(r.code, 0) << r.err;
  for (int i = 1; i <= 7; ++i)
    EXPECT_NE(r.out.find("panda_joint" + std::to_string(i)), std::string::npos) << i;
  for (const char* s : {"convention", "URDF", "total mass", "frames", "gravity"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  const Outcome dh = run({"info", model("puma560.yaml")});
  ASSERT_EQ(dh.code, 0) << dh.err;
  EXPECT_NE(dh.out.find("DH"), std::string::npos);
}

TEST_F(Cli, CheckPassesOnBundledModels) {
  for (const char* m : {"two_link.urdf", "panda.urdf", "ur5.urdf", "iiwa14.urdf", "puma560.yaml",
                        "puma560_akb.yaml", "stanford.yaml"}) {
    if (!fs::exists(model(m))) {
      ADD_FAILURE() << "missing bundled model " << m;
      continue;
    }
    const Outcome r = run({"check", model(m), "--samples", "10", "--seed", "7"});
    EXPECT_EQ(r.code, 0) << m << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << m << "\n" << r.out;
    // header, 7 identities, 3 of the derivatives, 7 path comparisons and 2 of the derivatives,
    // blank, the 6 lines of the path legend, summary
    EXPECT_EQ(lines(r.out.substr(r.out.find("property"))), 1 + 19 + 1 + 6 + 1) << r.out;
    EXPECT_NE(r.out.find("all 19 checks passed\n"), std::string::npos) << r.out;
    // the textbook path passes the same checks
    const Outcome l = run({"check", model(m), "--samples", "5", "--method", "lagrange"});
    EXPECT_EQ(l.code, 0) << m << "\n" << l.out << l.err;
  }
}

// a URDF chain of n continuous joints with random axes, placements and physical inertias; the
// last link of mass `last_mass` (tiny: M nearly singular) when last_mass > 0
std::string chain_urdf(int n, std::uint64_t seed, double last_mass = 0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const auto u = [&](double a, double b) { return a + (b - a) * U(rng); };
  std::ostringstream os;
  os.precision(17);
  os << "<robot name=\"chain" << n << "\"><link name=\"l0\"/>";
  for (int i = 1; i <= n; ++i) {
    // principal moments within the triangle inequality
    double a = u(0.01, 0.5), b = u(0.01, 0.5), c = u(std::abs(a - b), a + b), m = u(0.1, 5);
    double cx = u(-0.3, 0.3), cy = u(-0.3, 0.3), cz = u(-0.3, 0.3);
    if (i == n && last_mass > 0)
      m = last_mass, a = b = c = last_mass * 1e-4, cx = 1e-3, cy = cz = 0;
    os << "<link name=\"l" << i << "\"><inertial><origin xyz=\"" << cx << " " << cy << " " << cz
       << "\"/><mass value=\"" << m << "\"/><inertia ixx=\"" << a << "\" iyy=\"" << b << "\" izz=\""
       << c << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
    os << "<joint name=\"j" << i << "\" type=\"continuous\"><parent link=\"l" << i - 1
       << "\"/><child link=\"l" << i << "\"/><origin xyz=\"" << u(-0.5, 0.5) << " " << u(-0.5, 0.5)
       << " " << u(-0.5, 0.5) << "\" rpy=\"" << u(-3, 3) << " " << u(-3, 3) << " " << u(-3, 3)
       << "\"/><axis xyz=\"" << u(-1, 1) << " " << u(-1, 1) << " " << u(-1, 1) << "\"/></joint>";
  }
  return os.str() + "</robot>";
}

TEST_F(Cli, CheckComparesEachQuantityOfThePathsWithItsOwnTolerance) {
  const Outcome r = run({"check", model("panda.urdf"), "--samples", "5"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // one row per quantity, each with its measure and its tolerance formula
  for (const char* row : {"recursive = textbook: tau (rnea)", "recursive = textbook: M (crba)",
                          "recursive = textbook: C (Christoffel)", "recursive = textbook: Mdot",
                          "recursive = textbook: g", "recursive = textbook: c_ijk",
                          "recursive = textbook: qdd (ABA at the textbook tau)"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
  for (const char* text :
       {"max|d tau| / S_tau; tol = 32 (n + 4) eps\n", "max|dM| / S_M; tol = 32 (n + 4) eps\n",
        "max|dqdd| / (max|qdd| + S_tau / S_M); tol = 32 (n + 4) eps S_M / lambda_min(M)\n",
        "<= 7.82e-14  PASS",
        "recursive = textbook: d = recursive - textbook, max over the entries; "
        "a row shows the sample of its largest error / tolerance\n",
        "  tol = 32 (n + 4) eps = 7.82e-14 (eps = 2.22e-16): the rounding error bound, relative to "
        "the size of the terms summed\n",
        "  S_M = max|M| + m rho^2, S_c = S_M + max|c_ijk|, S_g = max|g| + |g0| m rho, S_tau = S_M "
        "|qdd|_1 + S_c |qd|_1^2 + S_g + max|tau_f|\n",
        "  (m = 16.06 kg, the moving mass; rho = the farthest body origin or centre of mass from "
        "the root origin at the state)\n",
        "  qdd, a solve with M, at sample "})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
}

// the line of `out` that starts with `row`, empty if none
std::string line_of(const std::string& out, const std::string& row) {
  const size_t at = out.find("\n" + row);
  if (at == std::string::npos) return "";
  return out.substr(at + 1, out.find('\n', at + 1) - at - 1);
}

TEST_F(Cli, CheckHasTheRowsOfTheDerivativesOnBothPaths) {
  const std::vector<std::string> rows{"dtau/dqd = 2C + diag(b)", "dtau/dq against tau (5-point FD)",
                                      "dqdd/dq against qdd (5-point FD)",
                                      "recursive = textbook: dtau/dq, dtau/dqd",
                                      "recursive = textbook: dqdd/dq, dqdd/dqd (at the rnea tau)"};
  for (const char* method : {"recursive", "lagrange"}) {
    const Outcome r = run({"check", model("ur5.urdf"), "--samples", "5", "--method", method});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    for (const std::string& row : rows) {
      const std::string line = line_of(r.out, row);
      EXPECT_NE(line.find("  PASS  "), std::string::npos) << row << "\n" << r.out;
    }
    // the rounding bounds and the fixed tolerance of the differences
    EXPECT_NE(line_of(r.out, rows[0]).find("<= 7.11e-14  PASS"), std::string::npos) << r.out;
    EXPECT_NE(line_of(r.out, rows[1]).find("<= 1e-07  PASS"), std::string::npos) << r.out;
    EXPECT_NE(line_of(r.out, rows[4]).find("; tol = 32 (n + 4) eps S_M / lambda_min(M)"),
              std::string::npos)
        << r.out;
    EXPECT_NE(
        r.out.find("\n  S_dq = S_c (|qdd|_1 + |qd|_1^2) + S_g, S_dqd = S_c |qd|_1 + max b "
                   "(b: the viscous friction): the sizes of the terms of dtau/dq, dtau/dqd\n"),
        std::string::npos)
        << r.out;
  }
  // the C' of the alternative factorization has none of them
  const Outcome a =
      run({"check", model("ur5.urdf"), "--samples", "2", "--factorization", "alternative"});
  for (const std::string& row : rows) EXPECT_EQ(a.out.find(row), std::string::npos) << a.out;
  EXPECT_EQ(a.out.find("S_dq"), std::string::npos) << a.out;
}

TEST_F(Cli, CheckPassesOnALargeAndAnIllConditionedChain) {
  // 50 joints: the errors grow with n, and so do the tolerances
  const Outcome big =
      run({"check", scratch_file("chain50.urdf", chain_urdf(50, 1)), "--samples", "3"});
  EXPECT_EQ(big.code, 0) << big.out << big.err;
  EXPECT_NE(big.out.find("tol = 32 (n + 4) eps = 3.84e-13"), std::string::npos) << big.out;
  // a last link of 1e-4 kg: lambda_min(M) ~ 1e-8 (iCub's hand: 1.6e-8), cond(M) ~ 1e9
  const Outcome ill = run({"check", scratch_file("tiny.urdf", chain_urdf(7, 3, 1e-4))});
  EXPECT_EQ(ill.code, 0) << ill.out << ill.err;
  EXPECT_EQ(ill.out.find("FAIL"), std::string::npos) << ill.out;
  const size_t at = ill.out.find("lambda_min(M) = ");
  ASSERT_NE(at, std::string::npos) << ill.out;
  const double lambda_min = std::stod(ill.out.substr(at + 16));
  EXPECT_GT(lambda_min, 1e-9) << ill.out;
  EXPECT_LT(lambda_min, 1e-7) << ill.out;
}

TEST_F(Cli, HelpExitsZero) {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"--help"}, {"eval", "--help"}, {"check", "-h"}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 0) << args[0];
    EXPECT_NE(r.out.find("Usage"), std::string::npos);
  }
}

TEST_F(Cli, NonFiniteResultIsAnErrorNotANaN) {
  const Outcome r =
      run({"eval", model("two_link.urdf"), "--q", "1e308,1e308", "--qd", "1e200,1e200"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("not finite"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

/// A bad input and the words its one-line error must contain.
struct BadInput {
  std::vector<std::string> args;
  std::vector<std::string> words;
};

TEST_F(Cli, EveryBadInputGivesOneLineAndExitCode2) {
  const std::string two = model("two_link.urdf");
  const std::string link =
      R"(<link name="b"><inertial><mass value="1"/>)"
      R"(<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>)";
  const std::string weird = scratch_file(
      "weird.urdf",
      R"(<robot name="x"><link name="a"/>)" + link +
          R"(<joint name="j1" type="weird"><parent link="a"/><child link="b"/></joint></robot>)");
  const std::string broken = scratch_file("broken.urdf", "<robot name=\"x\"><link name=\"a\"/");
  const std::string bad_yaml = scratch_file("broken.yaml", "links: [1, 2\n");
  const std::string nonphys = scratch_file(
      "nonphys.urdf",
      R"(<robot name="x"><link name="a"/><link name="b"><inertial><mass value="1"/>)"
      R"(<inertia ixx="1" iyy="1" izz="5" ixy="0" ixz="0" iyz="0"/></inertial></link>)"
      R"(<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)");
  const std::string device = (scratch() / "zero.urdf").string();
  fs::remove(device);
  fs::create_symlink("/dev/zero", device);  // read without limit, it would never end
  const std::string directory = (scratch() / "dir.urdf").string();
  fs::create_directories(directory);
  const std::vector<BadInput> cases{
      {{"info", device}, {"zero.urdf", "is not a regular file"}},
      {{"info", std::string(ELDYN_TEST_DATA_DIR) + "/bad/loop.urdf"},
       {"loop.urdf", "link 'b'", "'j1'", "'j3'", "closed kinematic loop"}},
      {{"info", directory}, {"dir.urdf", "is a directory"}},
      {{"eval", two, "--q", "1,2,3"}, {"--q", "expected 2 values, got 3"}},
      {{"eval", two, "--qd", "abc,1"}, {"--qd", "'abc' is not a number"}},
      {{"eval", two, "--qdd", "1.2.3,0"}, {"--qdd", "'1.2.3'", "not a number"}},
      {{"eval", two, "--q", ",1"}, {"--q", "not a number"}},
      {{"eval", two, "--q", "0,nan"}, {"--q", "value 2 is not finite"}},
      {{"eval", two, "--q", "inf,0"}, {"--q", "value 1 is not finite"}},
      {{"eval", two, "--q", "1e999,0"}, {"--q", "not finite"}},
      {{"eval", two, "--gravity", "0,-9.81"}, {"--gravity", "expected 3 values, got 2"}},
      {{"eval", two, "--method", "featherstone"}, {"--method", "recursive", "lagrange"}},
      {{"eval", two, "--lock", "joint1"}, {"--lock", "JOINT=VALUE"}},
      {{"eval", two, "--lock", "nosuchjoint=0"}, {"two_link.urdf", "nosuchjoint"}},
      {{"eval", two, "--tip", "nosuchlink"}, {"two_link.urdf", "nosuchlink"}},
      {{"eval", two, "--bogus"}, {"--bogus"}},
      {{"check", two, "--samples", "0"}, {"--samples"}},
      {{"check", two, "--seed", "-3"}, {"--seed"}},
      {{"check", two, "--method", "newton"}, {"--method", "newton", "recursive", "lagrange"}},
      {{"speed", two, "--seconds", "0"}, {"--seconds"}},
      {{"speed", two, "--seconds", "abc"}, {"--seconds"}},
      {{"speed", "/nonexistent/robot.urdf"}, {"/nonexistent/robot.urdf", "no such file"}},
      {{"eval", model("puma560.yaml"), "--root", "link1"}, {"puma560.yaml", "URDF"}},
      {{"frobnicate", two}, {"frobnicate", "info", "fk", "jacobian", "eval", "check", "speed"}},
      {{"--json"}, {"subcommand"}},  // `eldyn` alone prints the usage (test_cli_frames.cpp)
      {{"eval"}, {"MODEL"}},
      {{"info", "/nonexistent/robot.urdf"}, {"/nonexistent/robot.urdf", "no such file"}},
      {{"info", scratch_file("robot.txt", "x")}, {"robot.txt", "format"}},
      {{"info", weird}, {"weird.urdf", "j1", "weird"}},
      {{"info", broken}, {"broken.urdf"}},
      {{"info", bad_yaml}, {"broken.yaml"}},
      {{"eval", nonphys}, {"nonphys.urdf", "'b'", "--allow-nonphysical"}},
  };
  for (const BadInput& c : cases) {
    std::string cmd;
    for (const std::string& a : c.args) cmd += a + " ";
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << cmd << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << "\n" << r.out;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << cmd << "\n" << r.err;
    for (const std::string& w : c.words)
      EXPECT_NE(r.err.find(w), std::string::npos) << cmd << ": " << w << "\n" << r.err;
  }
}

// a one-joint URDF: joint attributes and body mass as given
std::string one_joint_urdf(const std::string& joint_name, const std::string& limit,
                           const std::string& axis, const std::string& mass) {
  return R"(<robot name="x"><link name="a"/><link name="b"><inertial><origin xyz="0.1 0 0"/>)"
         R"(<mass value=")" +
         mass +
         R"("/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>)"
         R"(</inertial></link><joint name=")" +
         joint_name + R"(" type="revolute"><parent link="a"/><child link="b"/><axis xyz=")" + axis +
         R"("/>)" + limit + "</joint></robot>";
}

TEST_F(Cli, ExtremeButValidInputIsHandled) {
  // limits of +-1e308: no limits to sample from, not q = inf
  const std::string wide =
      scratch_file("wide.urdf", one_joint_urdf("j",
                                               R"(<limit lower="-1e308" upper="1e308" effort="1" )"
                                               R"(velocity="1"/>)",
                                               "0 0 1", "1"));
  const Outcome c = run({"check", wide, "--samples", "20"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  // an axis of 1e200 is a direction like any other
  const std::string long_axis = scratch_file(
      "axis.urdf", one_joint_urdf("j", R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)",
                                  "0 0 1e200", "1"));
  EXPECT_EQ(run({"eval", long_axis, "--q", "0.5"}).code, 0);
  // a joint name that is not UTF-8 still gives valid JSON (the bytes replaced by U+FFFD)
  const std::string latin1 =
      scratch_file("latin1.urdf", one_joint_urdf("gel\xe9nk",
                                                 R"(<limit lower="-1" upper="1" effort="1" )"
                                                 R"(velocity="1"/>)",
                                                 "0 0 1", "1"));
  const Outcome j = run({"eval", latin1, "--json"});
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_TRUE(nlohmann::json::accept(j.out)) << j.out;
}

TEST_F(Cli, OverflowAndOutOfRangeArgumentsAreNamed) {
  // huge but finite: a mass of 1e300 kg on two joints loads (the factorization is scaled)
  const auto link = [](const std::string& name, const std::string& com) {
    return R"(<link name=")" + name + R"("><inertial><origin xyz=")" + com +
           R"("/><mass value="1e300"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" )"
           R"(ixz="0" iyz="0"/></inertial></link>)";
  };
  const auto joint = [](const std::string& name, const std::string& parent,
                        const std::string& child, const std::string& axis) {
    return R"(<joint name=")" + name + R"(" type="continuous"><parent link=")" + parent +
           R"("/><child link=")" + child + R"("/><origin xyz="0 0 0.2"/><axis xyz=")" + axis +
           R"("/></joint>)";
  };
  const auto two = [&](const std::string& com) {
    return R"(<robot name="x"><link name="a"/>)" + link("b", "0.1 0 0") + link("c", com) +
           joint("j1", "a", "b", "0 0 1") + joint("j2", "b", "c", "0 1 0") + "</robot>";
  };
  EXPECT_EQ(run({"info", scratch_file("huge.urdf", two("0.1 0 0"))}).code, 0);
  // a mass of 1e300 kg 1e10 m away overflows M: said so, not "singular"
  const std::string heavy = scratch_file("heavy.urdf", two("1e10 0 0"));
  const Outcome h = run({"info", heavy});
  EXPECT_EQ(h.code, 2) << slurp(heavy);
  EXPECT_NE(h.err.find("heavy.urdf: M(q) overflows double precision"), std::string::npos) << h.err;
  // 2^64 does not fit a 64-bit seed: refused, not clamped
  const Outcome s = run({"check", model("two_link.urdf"), "--seed", "18446744073709551616"});
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("--seed"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("18446744073709551615"), std::string::npos) << s.err;
  EXPECT_EQ(
      run({"check", model("two_link.urdf"), "--seed", "18446744073709551615", "--samples", "2"})
          .code,
      0);
}

TEST_F(Cli, SpeedJsonTimesEveryOpOfBothPaths) {
  const Outcome r = run({"speed", model("two_link.urdf"), "--json", "--seconds", "0.1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  std::vector<std::string> ops;
  for (const auto& rec : j) {
    ops.push_back(rec.at("op").get<std::string>());
    const double ns = rec.at("ns_per_call").get<double>();
    EXPECT_TRUE(std::isfinite(ns) && ns > 0) << rec.dump();
    EXPECT_NEAR(rec.at("calls_per_second").get<double>() * ns, 1e9, 1e-3) << rec.dump();
    EXPECT_EQ(rec.at("n").get<int>(), 2);
  }
  for (const char* op : {"rnea", "crba", "gravity", "coriolis_forces", "coriolis_matrix",
                         "christoffel", "aba", "minv", "jacobians", "lagrange_mass_matrix",
                         "lagrange_inverse_dynamics", "lagrange_forward_dynamics"})
    EXPECT_NE(std::find(ops.begin(), ops.end(), op), ops.end()) << op;
}

TEST_F(Cli, SpeedTextNamesTheKernelVariant) {
  const Outcome r = run({"speed", model("two_link.urdf"), "--seconds", "0.05"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("kernel variant"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rnea"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("calls per second"), std::string::npos) << r.out;
}

TEST_F(Cli, AllowNonphysicalWarnsOnStderr) {
  const std::string nonphys = scratch_file(
      "nonphys2.urdf",
      R"(<robot name="x"><link name="a"/><link name="b"><inertial><mass value="1"/>)"
      R"(<inertia ixx="1" iyy="1" izz="5" ixy="0" ixz="0" iyz="0"/></inertial></link>)"
      R"(<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)");
  const Outcome r = run({"eval", nonphys, "--allow-nonphysical", "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("warning: ", 0), 0u) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
}

TEST_F(Cli, NumbersInScientificAndNegativeFormAreAccepted) {
  const Outcome r =
      run({"eval", model("two_link.urdf"), "--json", "--q", "-0.5,1e-3", "--qd=+2,-1E+0"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  expect_near(j["q"], {-0.5, 1e-3}, 0);
  expect_near(j["qd"], {2, -1}, 0);
}

}  // namespace
