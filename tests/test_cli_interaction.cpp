// `eldyn simulate` with interaction, run as a process: a scheduled wrench and the momentum
// observer (its CSV columns; r within 1 % of the true J^T F 5/K_O after each change, the flag up
// and down at the wrench's ends; with the alternative C' far off); the task-space controllers
// (osc reaches its goal and tracks a circle, impedance settles with V never rising,
// task-passivity tracks the circle on the redundant Panda); the plot; one-line refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "csv_reader.hpp"

namespace {

using namespace eldyn::testing::cli;
using eldyn::testing::Csv;
using eldyn::testing::read_csv;

class InteractionCli : public CliTest {};

Outcome simulate(std::vector<std::string> args) {
  args.insert(args.begin(), "simulate");
  return run(args);
}

const std::vector<std::string> kPandaJoints{"panda_joint1", "panda_joint2", "panda_joint3",
                                            "panda_joint4", "panda_joint5", "panda_joint6",
                                            "panda_joint7"};

// What the CSV of an observed run shows: max over the rows 5/K after each change of
// max_i |r_i - tau_ext_i| over max |tau_ext|, and when the flag first rose and last fell.
struct Observed {
  double error = 0, rise = -1, fall = -1;
};

Observed observed(const Csv& csv, double K, double t0, double t1) {
  Observed o;
  double size = 0, worst = 0;
  const size_t t = csv.column("t"), flag = csv.column("collision");
  bool up = false;
  for (const auto& row : csv.rows) {
    double err = 0;
    for (const std::string& j : kPandaJoints) {
      size = std::max(size, std::abs(row[csv.column("tau_ext_" + j)]));
      err = std::max(err, std::abs(row[csv.column("r_" + j)] - row[csv.column("tau_ext_" + j)]));
    }
    const double s = row[t];
    const bool settled = s >= 5 / K && !(s >= t0 && s < t0 + 5 / K) && !(s >= t1 && s < t1 + 5 / K);
    if (settled) worst = std::max(worst, err);
    if (row[flag] == 1 && !up && o.rise < 0) o.rise = s;
    if (row[flag] == 0 && up) o.fall = s;
    up = row[flag] == 1;
  }
  o.error = worst / size;
  return o;
}

TEST_F(InteractionCli, TheObserverFindsTheScheduledWrenchAndCPrimeDoesNot) {
  // a push on the Panda's flange from 0.5 s to 1.5 s while it follows a sine under computed
  // torque; K_O = 200 1/s
  const std::string csv_right = scratch_path("observer_right.csv");
  const std::string csv_wrong = scratch_path("observer_wrong.csv");
  const std::vector<std::string> args{model("panda.urdf"),
                                      "--controller",
                                      "computed-torque",
                                      "--trajectory",
                                      "sine",
                                      "--friction",
                                      "none",
                                      "--wrench",
                                      "panda_link8:0.5:1.5:0,15,-10",
                                      "--observer",
                                      "200",
                                      "--duration",
                                      "2",
                                      "--json"};
  std::vector<std::string> right = args, wrong = args;
  right.insert(right.end(), {"--out", csv_right});
  wrong.insert(wrong.end(), {"--out", csv_wrong, "--observer-factorization", "alternative"});
  const Outcome a = simulate(right), b = simulate(wrong);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const Observed r = observed(read_csv(csv_right), 200, 0.5, 1.5);
  const Observed w = observed(read_csv(csv_wrong), 200, 0.5, 1.5);
  std::cout << "[simulate --observer] Christoffel: " << r.error << " of max|J^T F|, flag up "
            << r.rise - 0.5 << " s after T0, down " << r.fall - 1.5
            << " s after T1; C': " << w.error << "\n";
  EXPECT_LT(r.error, 0.01);
  EXPECT_GE(r.rise, 0.5);
  EXPECT_LT(r.rise, 0.505);
  EXPECT_GT(r.fall, 1.5);
  EXPECT_LT(r.fall, 1.54);
  EXPECT_GT(w.error, 0.05);
  // the summary says the same
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_NEAR(j["observer"]["error_relative"].get<double>(), r.error, 1e-6);
  EXPECT_EQ(j["observer"]["factorization"], "christoffel");
  EXPECT_EQ(j["wrenches"].size(), 1u);
  EXPECT_EQ(j["wrenches"][0]["t1"].get<double>(), 1.5);
  EXPECT_NEAR(j["observer"]["collision_first"].get<double>(), r.rise, 1e-12);
  const auto jw = nlohmann::json::parse(b.out);
  EXPECT_GT(jw["observer"]["error_relative"].get<double>(), 0.05);
}

TEST_F(InteractionCli, TheTaskSpaceControllersReachTheirGoalsAndTrackACircle) {
  const std::string panda = model("panda.urdf");
  const std::vector<std::string> base{panda,        "--frame", "panda_link8",
                                      "--friction", "none",    "--json"};
  const auto run_task = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome o = simulate(args);
    EXPECT_EQ(o.code, 0) << o.err;
    return o.code == 0 ? nlohmann::json::parse(o.out) : nlohmann::json();
  };
  // osc: a line 0.1 m along x in 2 s (the defaults), then a circle; exact with the exact model
  const std::string csv_path = scratch_path("osc_circle.csv");
  const auto line = run_task({"--controller", "osc"});
  const auto circle = run_task({"--controller", "osc", "--trajectory", "circle", "--radius", "0.05",
                                "--period", "2", "--duration", "3", "--out", csv_path});
  // impedance: to the default goal from rest, V never rising; task-passivity on the circle
  const auto impedance =
      run_task({"--controller", "impedance", "--trajectory", "setpoint", "--duration", "4"});
  const auto passivity =
      run_task({"--controller", "task-passivity", "--trajectory", "circle", "--duration", "4"});
  ASSERT_FALSE(line.is_null() || circle.is_null() || impedance.is_null() || passivity.is_null());
  std::cout << "[simulate --controller] osc line " << line["task"]["position_error_max"]
            << " m, circle " << circle["task"]["position_error_max"] << " m; impedance at T "
            << impedance["task"]["position_error_final"] << " m; task-passivity circle at T "
            << passivity["task"]["position_error_final"] << " m\n";
  EXPECT_LT(line["task"]["position_error_max"].get<double>(), 1e-6);
  EXPECT_LT(line["task"]["orientation_error_max"].get<double>(), 1e-6);
  EXPECT_LT(circle["task"]["position_error_max"].get<double>(), 1e-6);
  EXPECT_LT(impedance["task"]["position_error_final"].get<double>(), 1e-3);
  EXPECT_GT(impedance["task"]["position_error_max"].get<double>(), 0.09);
  EXPECT_LE(impedance["lyapunov_max_rise"].get<double>(),
            1e-9 * impedance["lyapunov_initial"].get<double>());
  EXPECT_LT(passivity["task"]["position_error_final"].get<double>(), 1e-4);
  EXPECT_EQ(line["task"]["frame"], "panda_link8");
  EXPECT_EQ(line["kp"].size(), 6u);
  // the CSV: the frame's position on the circle's radius about its centre
  const Csv csv = read_csv(csv_path);
  const size_t x = csv.column("x_d"), y = csv.column("y_d"), e = csv.column("position_error");
  const double cx = csv.rows[0][x] - 0.05, cy = csv.rows[0][y];
  for (const auto& row : csv.rows) {
    EXPECT_NEAR(std::hypot(row[x] - cx, row[y] - cy), 0.05, 1e-12);
    EXPECT_LT(row[e], 1e-6);
  }
}

TEST_F(InteractionCli, PlotsTheTaskAndTheObserver) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string png = scratch_path("interaction.png");
  const Outcome o = simulate({model("panda.urdf"), "--controller", "osc", "--frame", "panda_link8",
                              "--wrench", "panda_link8:0.2:0.6:0,0,-20", "--observer", "100",
                              "--duration", "1", "--plot", png});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_GT(fs::file_size(png), 20000u);
  EXPECT_NE(o.out.find("observer"), std::string::npos);
  EXPECT_NE(o.out.find("collision"), std::string::npos);
  EXPECT_NE(o.out.find("task"), std::string::npos);
}

TEST_F(InteractionCli, RefusesWhatDoesNotGoTogether) {
  const std::string panda = model("panda.urdf");
  const auto refused = [&](std::vector<std::string> args, const std::string& says) {
    args.insert(args.begin(), panda);
    const Outcome o = simulate(args);
    EXPECT_EQ(o.code, 2) << says;
    EXPECT_NE(o.err.find(says), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  };
  refused({"--controller", "osc"}, "--frame: needed by --controller osc");
  refused({"--controller", "pd-gravity", "--frame", "panda_link8"}, "--frame: applies to");
  refused({"--controller", "pd-gravity", "--trajectory", "circle"}, "--trajectory circle");
  refused({"--controller", "osc", "--frame", "panda_link8", "--trajectory", "quintic"},
          "follows setpoint, line or circle");
  refused({"--controller", "osc", "--frame", "panda_link8", "--xgoal", "0.1,0.2"},
          "--xgoal 0.1,0.2: expected x,y,z");
  refused({"--controller", "osc", "--frame", "panda_link8", "--radius", "0.1"},
          "--radius: not used by --trajectory line");
  refused({"--controller", "osc", "--frame", "nowhere"}, "--frame: no frame 'nowhere'");
  refused({"--controller", "osc", "--frame", "panda_link0"}, "fixed to the root");
  refused({"--wrench", "nowhere:0:1:1,2,3"}, "--wrench: no frame 'nowhere'");
  refused({"--wrench", "panda_link8:1:0.5:1,2,3"}, "needs 0 <= T0 < T1");
  refused({"--wrench", "panda_link8:0:1:1,2,3,4"}, "expected 3 force or 6 force and moment");
  refused({"--wrench", "panda_link8:0:1"}, "expected FRAME:T0:T1:fx,fy,fz");
  refused({"--threshold", "2"}, "--threshold: needs --observer");
  refused({"--observer", "0"}, "--observer: K_O must be > 0");
}

}  // namespace
