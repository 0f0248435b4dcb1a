// `eldyn simulate`, run as a process: the CSV's columns and rows, tracking, energy conservation,
// the Lyapunov functions of Slotine-Li with both factorizations, the plot, the summary, limit
// stops and bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "csv_reader.hpp"

namespace {

using namespace eldyn::testing::cli;

namespace fs = std::filesystem;

// runs `eldyn simulate args...`
Outcome simulate(std::vector<std::string> args) {
  args.insert(args.begin(), "simulate");
  return run(args);
}

using eldyn::testing::Csv;
using eldyn::testing::read_csv;

const std::vector<std::string> kPandaJoints{"panda_joint1", "panda_joint2", "panda_joint3",
                                            "panda_joint4", "panda_joint5", "panda_joint6",
                                            "panda_joint7"};

// the documented header for the Panda, with or without the lyapunov column
std::vector<std::string> panda_header(bool lyapunov) {
  std::vector<std::string> h{"t"};
  for (const char* prefix : {"q_", "qd_", "qdes_", "tau_"})
    for (const std::string& j : kPandaJoints) h.push_back(prefix + j);
  h.insert(h.end(), {"kinetic_energy", "potential_energy", "energy"});
  if (lyapunov) h.emplace_back("lyapunov");
  h.emplace_back("work");
  return h;
}

// max over the run of |E(t) - E(0)| / max(|E(0)|, max K)
double relative_energy_drift(const Csv& csv) {
  const size_t E = csv.column("energy"), K = csv.column("kinetic_energy");
  const double E0 = csv.rows.at(0)[E];
  double drift = 0, K_max = 0;
  for (const auto& row : csv.rows) {
    drift = std::max(drift, std::abs(row[E] - E0));
    K_max = std::max(K_max, row[K]);
  }
  return drift / std::max(std::abs(E0), K_max);
}

// the largest rise of V above its running minimum (0 when V never increases), and V(0)
double lyapunov_rise(const Csv& csv, double* V0 = nullptr) {
  const size_t V = csv.column("lyapunov");
  double V_min = csv.rows.at(0)[V], rise = 0;
  if (V0) *V0 = V_min;
  for (const auto& row : csv.rows) {
    V_min = std::min(V_min, row[V]);
    rise = std::max(rise, row[V] - V_min);
  }
  return rise;
}

// gnuplot is on PATH
bool have_gnuplot() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

using CliSimulate = CliTest;

TEST_F(CliSimulate, CsvHasTheDocumentedColumnsAndARowPerSample) {
  for (const std::string controller : {"computed-torque", "pd-gravity", "slotine-li", "none"}) {
    const std::string csv_path = scratch_path("columns.csv");
    const Outcome r = simulate(
        {model("panda.urdf"), "--controller", controller, "--duration", "0.01", "--out", csv_path});
    ASSERT_EQ(r.code, 0) << controller << ": " << r.err;
    const Csv csv = read_csv(csv_path);
    // lyapunov only for the controllers that have one
    const bool lyapunov = controller == "pd-gravity" || controller == "slotine-li";
    EXPECT_EQ(csv.header, panda_header(lyapunov)) << controller;
    // t = 0, dt, ..., 10 dt
    ASSERT_EQ(csv.rows.size(), 11u) << controller;
    for (size_t k = 0; k < csv.rows.size(); ++k) {
      ASSERT_EQ(csv.rows[k].size(), csv.header.size()) << controller << " row " << k;
      EXPECT_NEAR(csv.rows[k][0], 1e-3 * static_cast<double>(k), 1e-15) << controller;
    }
    EXPECT_EQ(csv.rows[0][0], 0);
  }
}

TEST_F(CliSimulate, ComputedTorqueTracksTheQuinticOnThePanda) {
  // the defaults: from the middle of the limits to 0.5 rad further in tf = 2 s, 3 s in all
  const std::string csv_path = scratch_path("ct.csv");
  const Outcome r = simulate(
      {model("panda.urdf"), "--controller", "computed-torque", "--out", csv_path, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress bar when stderr is not a terminal
  const Csv csv = read_csv(csv_path);
  ASSERT_EQ(csv.rows.size(), 3001u);
  const auto& last = csv.rows.back();
  EXPECT_DOUBLE_EQ(last[0], 3);
  double worst = 0;
  for (const std::string& j : kPandaJoints)
    worst = std::max(worst, std::abs(last[csv.column("q_" + j)] - last[csv.column("qdes_" + j)]));
  EXPECT_LT(worst, 1e-6);
  // the goal: q0 + 0.5 rad, q0 the middle of the limits (panda_joint4: [-3.0718, -0.0698])
  EXPECT_NEAR(last[csv.column("qdes_panda_joint1")], 0.5, 1e-12);
  EXPECT_NEAR(last[csv.column("qdes_panda_joint4")], -1.5708 + 0.5, 1e-12);
  EXPECT_NEAR(csv.rows[0][csv.column("q_panda_joint6")], 0.5 * (-0.0175 + 3.7525), 1e-12);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j.at("final_tracking_error").get<double>(), 1e-6);
  EXPECT_EQ(j.at("steps").get<long>(), 3000);
  EXPECT_EQ(j.at("samples").get<long>(), 3001);
  EXPECT_EQ(j.at("kp"), std::vector<double>(7, 100));  // omega^2, omega = 10
  EXPECT_EQ(j.at("kd"), std::vector<double>(7, 20));
  EXPECT_LT(j.at("energy_balance_error").get<double>(), 1e-9);
}

TEST_F(CliSimulate, UnactuatedFrictionlessRk45ConservesEnergy) {
  const std::string csv_path = scratch_path("free.csv");
  const Outcome r = simulate({model("panda.urdf"), "--friction", "none", "--integrator", "rk45",
                              "--rtol", "1e-10", "--duration", "2", "--out", csv_path});
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv csv = read_csv(csv_path);
  ASSERT_EQ(csv.rows.size(), 2001u);
  // the arm really moves: it falls from the middle of its limits
  double K_max = 0;
  for (const auto& row : csv.rows) K_max = std::max(K_max, row[csv.column("kinetic_energy")]);
  EXPECT_GT(K_max, 1);
  EXPECT_LT(relative_energy_drift(csv), 1e-8);
  // no controller: no torque, no work
  EXPECT_EQ(csv.rows.back()[csv.column("tau_panda_joint2")], 0);
  EXPECT_EQ(csv.rows.back()[csv.column("work")], 0);
}

TEST_F(CliSimulate, SlotineLiLyapunovFunctionNeedsTheChristoffelFactorization) {
  // the demo of docs/simulate.md, shortened: a fast sine, a low bandwidth, a start at rest (s(0)
  // != 0). V never rises with the Christoffel C; with C' it rises by several J near t = 0.45 s.
  const std::vector<std::string> args{model("panda.urdf"),
                                      "--controller",
                                      "slotine-li",
                                      "--trajectory",
                                      "sine",
                                      "--amplitude",
                                      "0.5",
                                      "--frequency",
                                      "1",
                                      "--omega",
                                      "1",
                                      "--friction",
                                      "none",
                                      "--no-saturation",
                                      "--duration",
                                      "1"};
  double rise[2], V0[2];
  for (int k = 0; k < 2; ++k) {
    std::vector<std::string> a = args;
    const std::string csv_path = scratch_path("slotine.csv");
    a.insert(a.end(), {"--factorization", k ? "alternative" : "christoffel", "--out", csv_path});
    const Outcome r = simulate(a);
    ASSERT_EQ(r.code, 0) << r.err;
    rise[k] = lyapunov_rise(read_csv(csv_path), &V0[k]);
  }
  EXPECT_NEAR(V0[0], V0[1], 1e-12 * V0[0]);
  EXPECT_LT(rise[0], 1e-9 * V0[0]) << "christoffel";
  EXPECT_GT(rise[1], 0.1 * V0[1]) << "alternative";
}

TEST_F(CliSimulate, PdGravityWithModelErrorSettlesAtThePredictedOffset) {
  const Outcome r =
      simulate({model("two_link.urdf"), "--controller", "pd-gravity", "--trajectory", "setpoint",
                "--model-error", "10", "--seed", "3", "--duration", "5", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto e = j.at("final_error").get<std::vector<double>>();
  const auto predicted = j.at("predicted_offset").get<std::vector<double>>();
  ASSERT_EQ(e.size(), 2u);
  ASSERT_EQ(predicted.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_GT(std::abs(e[i]), 1e-4) << i;  // a real offset
    EXPECT_NEAR(e[i], predicted[i], 0.1 * std::abs(predicted[i])) << i;
  }
}

TEST_F(CliSimulate, VectorOptionsTakeOneValueOrOnePerJoint) {
  const std::string csv_path = scratch_path("vectors.csv");
  const Outcome one = simulate({model("two_link.urdf"), "--q0", "0.25", "--qd0", "-1", "--duration",
                                "0", "--out", csv_path});
  ASSERT_EQ(one.code, 0) << one.err;
  Csv csv = read_csv(csv_path);
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(csv.rows[0][csv.column("q_joint1")], 0.25);
  EXPECT_EQ(csv.rows[0][csv.column("q_joint2")], 0.25);
  EXPECT_EQ(csv.rows[0][csv.column("qd_joint2")], -1);
  const Outcome two =
      simulate({model("two_link.urdf"), "--q0", "0.25,-0.5", "--duration", "0", "--out", csv_path});
  ASSERT_EQ(two.code, 0) << two.err;
  csv = read_csv(csv_path);
  EXPECT_EQ(csv.rows[0][csv.column("q_joint2")], -0.5);
}

TEST_F(CliSimulate, PlotWritesAPng) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not on PATH";
  const std::string png = scratch_path("run.png");
  const Outcome r = simulate(
      {model("panda.urdf"), "--controller", "slotine-li", "--duration", "0.2", "--plot", png});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(r.out.find(png), std::string::npos) << r.out;
}

TEST_F(CliSimulate, LimitStopEndsTheRunWithExitCode1NamingTheJoint) {
  // the unactuated Panda thrown at 3 rad/s on every joint runs into a limit within 0.3 s
  const std::string csv_path = scratch_path("stop.csv");
  const Outcome r = simulate(
      {model("panda.urdf"), "--qd0", "3", "--limits", "stop", "--out", csv_path, "--json"});
  EXPECT_EQ(r.code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("stopped").get<bool>());
  const std::string message = j.at("message").get<std::string>();
  EXPECT_NE(message.find("joint 'panda_joint"), std::string::npos) << message;
  EXPECT_NE(message.find("position limit"), std::string::npos) << message;
  // what ran is written, up to the stop
  const Csv csv = read_csv(csv_path);
  ASSERT_GT(csv.rows.size(), 10u);
  EXPECT_LT(csv.rows.back()[0], 1);
  EXPECT_EQ(csv.rows.back()[0], j.at("t_end").get<double>());
  // the text summary says it too
  const Outcome text = simulate({model("panda.urdf"), "--qd0", "3", "--limits", "stop"});
  EXPECT_EQ(text.code, 1);
  EXPECT_NE(text.out.find("stopped"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(message), std::string::npos) << text.out;
}

TEST_F(CliSimulate, BadOptionsGiveOneLineAndExitCode2) {
  const std::string panda = model("panda.urdf");
  struct Bad {
    std::vector<std::string> args;
    std::vector<std::string> words;  ///< each must be in the message
  };
  const std::vector<Bad> cases{
      {{panda, "--dt", "-1"}, {"--dt = -1", "> 0"}},
      {{panda, "--dt", "0"}, {"--dt = 0"}},
      {{panda, "--dt", "nan"}, {"--dt", "not finite"}},
      {{panda, "--controller", "foo"}, {"--controller", "foo", "pd-gravity", "slotine-li"}},
      {{panda, "--q0", "1,2,3"}, {"--q0", "expected 1 or 7 values, got 3"}},
      {{panda, "--controller", "pd-gravity", "--model-error", "150"},
       {"--model-error = 150", "< 100"}},
      {{panda, "--integrator", "leapfrog"}, {"--integrator", "leapfrog", "rk45"}},
      {{panda, "--trajectory", "zigzag"}, {"--trajectory", "zigzag", "quintic"}},
      {{panda, "--controller", "pd-gravity", "--kp", "1,-2,3,4,5,6,7"}, {"--kp", "value 2"}},
      {{panda, "--controller", "pd-gravity", "--tf", "inf"}, {"--tf", "not finite"}},
      {{panda, "--duration", "-3"}, {"--duration = -3"}},
      {{panda, "--rtol", "1e-6"}, {"--rtol", "rk45"}},
      {{panda, "--kp", "10"}, {"--kp", "--controller none"}},
      {{panda, "--controller", "pd-gravity", "--factorization", "alternative"},
       {"--factorization", "slotine-li"}},
      {{panda, "--friction", "coulomb"}, {"--friction", "coulomb", "stribeck"}},
      {{panda, "--out", "/nonexistent/dir/run.csv"}, {"--out", "/nonexistent/dir/run.csv"}},
      {{"/nonexistent/robot.urdf"}, {"/nonexistent/robot.urdf"}},
  };
  for (const Bad& c : cases) {
    std::string cmd;
    for (const std::string& a : c.args) cmd += a + " ";
    const Outcome r = simulate(c.args);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << cmd << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << "\n" << r.out;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << cmd << "\n" << r.err;
    for (const std::string& w : c.words)
      EXPECT_NE(r.err.find(w), std::string::npos) << cmd << ": " << w << "\n" << r.err;
  }
}

TEST_F(CliSimulate, PlotWithoutGnuplotIsRefusedBeforeTheRun) {
  // PATH without gnuplot: refused at once, nothing written
  const std::string csv_path = scratch_path("nognuplot.csv");
  const std::string cmd = "PATH=/nonexistent " + quote(ELDYN_CLI) + " simulate " +
                          quote(model("two_link.urdf")) + " --out " + quote(csv_path) + " --plot " +
                          quote(scratch_path("no.png")) + " >" + quote(scratch_path("stdout")) +
                          " 2>" + quote(scratch_path("stderr"));
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = slurp(scratch_path("stderr"));
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("--plot needs gnuplot (apt-get install gnuplot-nox)"), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(csv_path));
}

}  // namespace
