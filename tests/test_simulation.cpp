// Forward simulation (simulation/simulator.hpp): the integrators against a closed form and
// their orders, energy conservation and the power balance on real arms, limits, saturation and
// the regularized friction.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/control/pd_gravity.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/eldyn.hpp>
#include <eldyn/simulation/simulator.hpp>
#include <iostream>

#include "expect.hpp"

namespace eldyn {
namespace {

using simulation::Integrator;
using simulation::Options;
using simulation::Sample;
using simulation::Simulator;

Model load(const std::string& file) {
  return load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
}

// A 1-DoF prismatic slider of mass m without gravity: under PD control to 0 it is the
// mass-spring-damper m x'' + kd x' + kp x = 0.
Model slider(double m) {
  ModelBuilder b("slider", "base");
  b.set_gravity({0, 0, 0});
  b.add_link({.name = "cart",
              .parent = "base",
              .joint = {.name = "x", .type = JointKind::prismatic, .axis = {1, 0, 0}},
              .inertia = {m, {0, 0, 0}, Eigen::Matrix3d::Identity() * 0.01}});
  return b.build();
}

// x(t) of m x'' + c x' + k x = 0 with x(0) = x0, x'(0) = v0 (underdamped).
double oscillator(double m, double c, double k, double x0, double v0, double t) {
  const double a = c / (2 * m), w = std::sqrt(k / m - a * a);
  return std::exp(-a * t) * (x0 * std::cos(w * t) + (v0 + a * x0) / w * std::sin(w * t));
}

// The largest |x(t) - closed form| over the samples of a run of the slider.
double slider_error(Integrator integrator, double dt, double rtol = 1e-8) {
  const double m = 2, kp = 50, kd = 1;
  const Model model = slider(m);
  control::PdGravity pd(model, Eigen::VectorXd::Constant(1, kp), Eigen::VectorXd::Constant(1, kd));
  control::Setpoint zero(Eigen::VectorXd::Zero(1));
  Options o;
  o.integrator = integrator;
  o.dt = dt;
  o.duration = 2;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;
  Simulator sim(model, o, &pd, &zero);
  double worst = 0;
  sim.run(Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Constant(1, -0.5),
          [&](const Sample& s) {
            worst = std::max(worst, std::abs(s.q[0] - oscillator(m, kd, kp, 0.3, -0.5, s.t)));
          });
  return worst;
}

TEST(Integrators, Rk4IsFourthOrderOnTheMassSpringDamper) {
  const double e1 = slider_error(Integrator::rk4, 2e-3), e2 = slider_error(Integrator::rk4, 1e-3);
  EXPECT_LT(e2, 1e-9);
  EXPECT_NEAR(std::log2(e1 / e2), 4, 0.2) << e1 << " " << e2;
}

TEST(Integrators, SemiImplicitEulerIsFirstOrder) {
  const double e1 = slider_error(Integrator::semi_implicit_euler, 2e-4),
               e2 = slider_error(Integrator::semi_implicit_euler, 1e-4);
  EXPECT_LT(e2, 1e-3);
  EXPECT_NEAR(std::log2(e1 / e2), 1, 0.1) << e1 << " " << e2;
}

TEST(Integrators, Rk45DenseOutputMeetsItsTolerance) {
  // samples every 1 ms, interpolated inside steps that are much longer
  for (double rtol : {1e-6, 1e-9, 1e-12}) {
    const double e = slider_error(Integrator::rk45, 1e-3, rtol);
    EXPECT_LT(e, 50 * rtol) << "rtol " << rtol;
  }
}

TEST(Integrators, Rk45TakesFewStepsAndSamplesOnTheGrid) {
  const Model model = slider(1);
  Options o;
  o.integrator = Integrator::rk45;
  o.dt = 0.01;
  o.duration = 1.005;  // not a multiple of dt: the last sample is at T
  std::vector<double> times;
  Simulator sim(model, o);
  const auto report = sim.run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1),
                              [&](const Sample& s) { times.push_back(s.t); });
  ASSERT_EQ(times.size(), 102u);
  EXPECT_EQ(times[0], 0);
  EXPECT_NEAR(times[57], 0.57, 1e-15);
  EXPECT_EQ(times.back(), 1.005);
  EXPECT_EQ(report.t_end, 1.005);
  EXPECT_LT(report.steps, 10);  // free motion at constant velocity: a few growing steps
}

// A non-trivial state of a bundled arm: q in the middle of its limits plus a bit, qd ~ 1 rad/s.
void start_state(const Model& model, Eigen::VectorXd& q0, Eigen::VectorXd& qd0) {
  q0.resize(model.n());
  qd0.resize(model.n());
  for (int i = 0; i < model.n(); ++i) {
    const JointLimits& l = model.body(i).limits;
    const double mid = l.has_position ? 0.5 * (l.lower + l.upper) : 0;
    q0[i] = mid + 0.3 * std::sin(1.7 * i + 0.4);
    qd0[i] = std::cos(2.3 * i + 0.1);
  }
}

struct Drift {
  double relative = 0;  // max |E(t) - E(0)| / max(|E(0)|, max K)
  double last_half_over_first = 0;
};

Drift energy_drift(const Model& model, Integrator integrator, double dt, double rtol,
                   double duration = 10) {
  Options o;
  o.integrator = integrator;
  o.dt = dt;
  o.duration = duration;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;
  o.friction = false;
  Eigen::VectorXd q0, qd0;
  start_state(model, q0, qd0);
  Simulator sim(model, o);
  double E0 = 0, K_max = 0, first = 0, second = 0;
  sim.run(q0, qd0, [&](const Sample& s) {
    if (s.t == 0) E0 = s.energy;
    K_max = std::max(K_max, s.kinetic_energy);
    (s.t < duration / 2 ? first : second) =
        std::max(s.t < duration / 2 ? first : second, std::abs(s.energy - E0));
  });
  const double scale = std::max(std::abs(E0), K_max);
  return {std::max(first, second) / scale, second / std::max(first, 1e-300)};
}

TEST(Energy, ConservedByRk45OnPandaAndPuma) {
  for (const char* file : {"panda.urdf", "puma560.yaml"}) {
    const Model model = load(file);
    const Drift d = energy_drift(model, Integrator::rk45, 0.01, 1e-10);
    std::cout << file << ": rk45 rtol 1e-10, 10 s: relative energy drift " << d.relative << "\n";
    EXPECT_LT(d.relative, 1e-8) << file;
  }
}

TEST(Energy, Rk4SmallAndSemiImplicitEulerBoundedAtOneMillisecond) {
  for (const char* file : {"panda.urdf", "puma560.yaml"}) {
    const Model model = load(file);
    const Drift rk4 = energy_drift(model, Integrator::rk4, 1e-3, 1e-8);
    const Drift euler = energy_drift(model, Integrator::semi_implicit_euler, 1e-3, 1e-8);
    std::cout << file << ", dt = 1 ms, 10 s: relative energy drift rk4 " << rk4.relative
              << ", semi-implicit Euler " << euler.relative << " (second half / first half "
              << euler.last_half_over_first << ")\n";
    EXPECT_LT(rk4.relative, 1e-6) << file;
    EXPECT_LT(euler.relative, 5e-2) << file;
    // bounded: the error of the second five seconds is not much larger than the first's
    EXPECT_LT(euler.last_half_over_first, 3) << file;
  }
}

TEST(Energy, PowerBalanceWithFrictionAndTorques) {
  // PUMA 560 with its viscous and Coulomb friction (tanh), driven by PD + gravity along a sine
  const Model model = load("puma560.yaml");
  const int n = model.n();
  Eigen::VectorXd q0, qd0;
  start_state(model, q0, qd0);
  control::PdGravity pd(model, Eigen::VectorXd::Constant(n, 40), Eigen::VectorXd::Constant(n, 4));
  control::Sinusoid sine(q0, Eigen::VectorXd::Constant(n, 0.4), Eigen::VectorXd::Constant(n, 0.5));
  Options o;
  o.integrator = Integrator::rk45;
  o.duration = 4;
  o.dt = 0.01;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  Simulator sim(model, o, &pd, &sine);
  double E0 = 0, dE = 0, W = 0, friction_work = 0;
  sim.run(q0, qd0, [&](const Sample& s) {
    if (s.t == 0) E0 = s.energy;
    dE = s.energy - E0;
    W = s.work;
    friction_work += 0.01 * std::abs(s.qd.dot(s.tau_f));
  });
  std::cout << "PUMA 560, 4 s: E(T) - E(0) = " << dE << " J, int qd^T (tau - tau_f) dt = " << W
            << " J, relative difference " << std::abs(dE - W) / std::abs(W) << "\n";
  EXPECT_GT(friction_work, 1e-2 * std::abs(W));  // friction really takes part
  EXPECT_LT(std::abs(dE - W), 1e-6 * std::abs(W));
}

TEST(Energy, PowerBalanceWithAnExternalWrench) {
  // the unactuated Panda pushed at its flange by a constant force and moment: the work of J^T F
  // is the energy gained, with both rk45 and (to first order) symplectic Euler
  const Model model = load("panda.urdf");
  Eigen::VectorXd q0, qd0;
  start_state(model, q0, qd0);
  ExternalWrench push;
  push.body = model.n() - 1;
  push.point = {0, 0.05, 0.1};
  push.force = {5, -3, 2};
  push.moment = {0.1, 0.2, -0.1};
  Options o;
  o.integrator = Integrator::rk45;
  o.duration = 2;
  o.dt = 0.01;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.friction = false;
  o.wrenches = {push};
  Simulator sim(model, o);
  double E0 = 0, dE = 0, W = 0;
  sim.run(q0, qd0, [&](const Sample& s) {
    if (s.t == 0) E0 = s.energy;
    dE = s.energy - E0;
    W = s.work;
  });
  std::cout << "Panda pushed, 2 s: E(T) - E(0) = " << dE << " J, int qd^T J^T F dt = " << W
            << " J\n";
  EXPECT_GT(std::abs(W), 0.1);
  EXPECT_LT(std::abs(dE - W), 1e-6 * std::abs(W));
  // the wrench changes the motion: without it the arm ends elsewhere
  o.wrenches.clear();
  Simulator free_fall(model, o);
  Eigen::VectorXd q_free, q_pushed;
  free_fall.run(q0, qd0, [&](const Sample& s) { q_free = s.q; });
  o.wrenches = {push};
  Simulator pushed(model, o);
  pushed.run(q0, qd0, [&](const Sample& s) { q_pushed = s.q; });
  EXPECT_GT((q_free - q_pushed).norm(), 1e-3);
  ExternalWrench bad = push;
  bad.body = 9;
  o.wrenches = {bad};
  EXPECT_THROW(Simulator(model, o), ArgumentError);
}

TEST(Limits, ClampStopsTheJointAtItsLimit) {
  // the Panda falls under gravity, unactuated: joints run into their limits and stay inside
  const Model model = load("panda.urdf");
  for (Integrator integrator : {Integrator::rk4, Integrator::rk45}) {
    Options o;
    o.integrator = integrator;
    o.duration = 2;
    o.position_limits = simulation::LimitMode::clamp;
    Eigen::VectorXd q0, qd0;
    start_state(model, q0, qd0);
    qd0 *= 3;
    Simulator sim(model, o);
    double worst = 0;
    const auto report = sim.run(q0, qd0, [&](const Sample& s) {
      for (int i = 0; i < model.n(); ++i) {
        const JointLimits& l = model.body(i).limits;
        worst = std::max({worst, s.q[i] - l.upper, l.lower - s.q[i]});
      }
    });
    long hits = 0;
    for (long h : report.limit_hits) hits += h;
    EXPECT_GT(hits, 0) << to_string(integrator);
    EXPECT_LE(worst, 0) << to_string(integrator);
    EXPECT_FALSE(report.stopped);
  }
}

TEST(Limits, StopNamesTheJointAndTheTime) {
  const Model model = load("panda.urdf");
  Options o;
  o.duration = 5;
  o.position_limits = simulation::LimitMode::stop;
  Eigen::VectorXd q0, qd0;
  start_state(model, q0, qd0);
  qd0 *= 3;
  Simulator sim(model, o);
  double last = -1;
  const auto report = sim.run(q0, qd0, [&](const Sample& s) { last = s.t; });
  ASSERT_TRUE(report.stopped);
  EXPECT_LT(report.t_end, 5);
  EXPECT_EQ(last, report.t_end);
  EXPECT_NE(report.message.find("joint 'panda_joint"), std::string::npos) << report.message;
  EXPECT_NE(report.message.find("position limit"), std::string::npos) << report.message;
}

TEST(Torque, SaturatesAtTheEffortLimit) {
  // PD with huge gains towards a far set point: the Panda's 87 / 12 N m limits clip
  const Model model = load("panda.urdf");
  const int n = model.n();
  Eigen::VectorXd q0, qd0;
  start_state(model, q0, qd0);
  qd0.setZero();
  control::PdGravity pd(model, Eigen::VectorXd::Constant(n, 1e4),
                        Eigen::VectorXd::Constant(n, 1e2));
  control::Setpoint goal(q0 + Eigen::VectorXd::Constant(n, 0.5));
  Options o;
  o.duration = 0.2;
  o.dt = 1e-4;
  Simulator sim(model, o, &pd, &goal);
  double worst = 0;
  const auto report = sim.run(q0, qd0, [&](const Sample& s) {
    for (int i = 0; i < n; ++i)
      worst = std::max(worst, std::abs(s.tau[i]) - model.body(i).limits.effort);
  });
  EXPECT_LE(worst, 0);
  for (int i = 0; i < n; ++i) EXPECT_GT(report.saturated[static_cast<size_t>(i)], 0) << i;
}

TEST(Friction, RegularizedLawsTendToTheSignLawAndAreContinuousAtRest) {
  const Friction f{.viscous = 0.5, .coulomb_pos = 2, .coulomb_neg = -3, .offset = 0.1};
  for (CoulombLaw law : {CoulombLaw::tanh, CoulombLaw::stribeck}) {
    const FrictionRegularization reg{.law = law};
    EXPECT_NEAR(friction_torque(f, 5, reg), friction_torque(f, 5), 1e-12) << to_string(law);
    EXPECT_NEAR(friction_torque(f, -5, reg), friction_torque(f, -5), 1e-12) << to_string(law);
    EXPECT_NEAR(friction_torque(f, 1e-12, reg), 0.1, 1e-8);
    EXPECT_NEAR(friction_torque(f, -1e-12, reg), 0.1, 1e-8);
  }
  // tanh at qd = v_s: 0.7616 of the Coulomb torque; Stribeck: r times more near rest
  const FrictionRegularization tanh_law{.law = CoulombLaw::tanh, .velocity_scale = 0.01};
  EXPECT_NEAR(friction_torque(f, 0.01, tanh_law), 0.005 + 2 * std::tanh(1.0) + 0.1, 1e-14);
  const FrictionRegularization stribeck{.law = CoulombLaw::stribeck};
  EXPECT_NEAR(friction_torque(f, 0.05, stribeck),
              0.025 + 2 * (1 + 0.5 * std::exp(-0.25)) * std::tanh(5.0) + 0.1, 1e-14);
  EXPECT_EQ(friction_torque(f, 0.0, FrictionRegularization{.law = CoulombLaw::sign}), 0.1);
}

TEST(Options, BadOptionsAreRefusedNamingThem) {
  const Model model = slider(1);
  auto refuses = [&](Options o, const std::string& what) {
    try {
      Simulator sim(model, o);
      ADD_FAILURE() << "accepted " << what;
    } catch (const ArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  Options o;
  o.dt = -1;
  refuses(o, "dt");
  o = {};
  o.duration = std::nan("");
  refuses(o, "duration");
  o = {};
  o.rtol = 0;
  refuses(o, "rtol");
  EXPECT_THROW(simulation::parse_integrator("leapfrog"), ArgumentError);
  EXPECT_EQ(simulation::parse_integrator("euler"), Integrator::semi_implicit_euler);
  Simulator sim(model, Options{});
  EXPECT_THROW(sim.run(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(1)), ArgumentError);
  const Model panda = load("panda.urdf");
  control::PdGravity pd(panda, Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(7));
  EXPECT_THROW(Simulator(model, Options{}, &pd), ArgumentError);
}

TEST(Simulation, StepByStepIsTheRunBitForBit) {
  // the plant step of a user's own loop gives run()'s samples exactly (rk4 and euler)
  const Model model = load("panda.urdf");
  for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
    Options o;
    o.integrator = integrator;
    o.duration = 0.05;
    Eigen::VectorXd q0, qd0;
    start_state(model, q0, qd0);
    std::vector<Eigen::VectorXd> run_q;
    Simulator sim(model, o);
    sim.run(q0, qd0, [&](const Sample& s) { run_q.push_back(s.q); });
    Eigen::VectorXd q = q0, qd = qd0;
    for (size_t k = 1; k < run_q.size(); ++k) {
      EXPECT_TRUE(sim.step(static_cast<double>(k - 1) * o.dt, q, qd));
      ASSERT_EQ(q, run_q[k]) << to_string(integrator) << ", step " << k;
    }
  }
  Options o;
  o.integrator = Integrator::rk45;
  Simulator adaptive(model, o);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7), qd = q;
  EXPECT_THROW(adaptive.step(0, q, qd), ArgumentError);
}

TEST(Simulation, UnstableStepIsANumericalErrorNotANaN) {
  // a stiff PD loop with a step far beyond RK4's stability limit diverges: named, not NaN
  const Model model = slider(1);
  control::PdGravity pd(model, Eigen::VectorXd::Constant(1, 1e8), Eigen::VectorXd::Constant(1, 0));
  control::Setpoint zero(Eigen::VectorXd::Zero(1));
  Options o;
  o.dt = 0.01;
  o.duration = 100;
  Simulator sim(model, o, &pd, &zero);
  EXPECT_THROW(sim.run(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1)), NumericalError);
}

}  // namespace
}  // namespace eldyn
