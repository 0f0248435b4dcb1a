// Model-based control on the simulated Panda (control/*.hpp): PD + gravity to a set point,
// computed torque and Slotine-Li along a quintic, Slotine-Li's Lyapunov function with the
// Christoffel C and with the alternative factorization, robustness to parameter error; the
// trajectories and the perturbed model.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/control/computed_torque.hpp>
#include <eldyn/control/model_error.hpp>
#include <eldyn/control/pd_gravity.hpp>
#include <eldyn/control/slotine_li.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/eldyn.hpp>
#include <eldyn/simulation/simulator.hpp>
#include <iostream>

#include "expect.hpp"

namespace eldyn {
namespace {

using control::Reference;
using simulation::Options;
using simulation::Sample;
using simulation::Simulator;

Model panda() {
  return load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
}

// A start and a goal well inside the Panda's limits.
Eigen::VectorXd start(const Model& m) {
  Eigen::VectorXd q(m.n());
  for (int i = 0; i < m.n(); ++i) {
    const JointLimits& l = m.body(i).limits;
    q[i] = 0.5 * (l.lower + l.upper) + 0.2 * std::sin(1.3 * i);
  }
  return q;
}
Eigen::VectorXd goal(const Model& m) {
  return start(m) + 0.4 * Eigen::VectorXd::LinSpaced(m.n(), 1, -1);
}

struct Outcome {
  double final_error = 0;        // max |q - q_d| at the last sample
  double max_error = 0;          // max |q - q_d| over the run
  double max_lyapunov_rise = 0;  // max over samples of V(t_k+1) - V(t_k)
  double lyapunov_start = 0;
  Eigen::VectorXd q_final;
  double max_abs_q = 0;
};

Outcome simulate(const Model& plant, control::Controller& c, const control::Trajectory& r,
                 const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, double duration,
                 double dt = 1e-3) {
  Options o;
  o.duration = duration;
  o.dt = dt;
  o.saturate_torque = false;  // the proofs assume the torque the law asks for
  Simulator sim(plant, o, &c, &r);
  Outcome run;
  double V_last = std::nan("");
  sim.run(q0, qd0, [&](const Sample& s) {
    const double e = (s.q - s.reference.q).lpNorm<Eigen::Infinity>();
    run.final_error = e;
    run.max_error = std::max(run.max_error, e);
    run.max_abs_q = std::max(run.max_abs_q, s.q.lpNorm<Eigen::Infinity>());
    if (s.t == 0) run.lyapunov_start = s.lyapunov;
    if (std::isfinite(V_last))
      run.max_lyapunov_rise = std::max(run.max_lyapunov_rise, s.lyapunov - V_last);
    V_last = s.lyapunov;
    run.q_final = s.q;
  });
  return run;
}

TEST(Control, PdGravityReachesTheSetPoint) {
  const Model model = panda();
  const int n = model.n();
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(model, goal(model), 10, kp, kd);
  control::PdGravity pd(model, kp, kd);
  control::Setpoint target(goal(model));
  const Outcome run = simulate(model, pd, target, start(model), Eigen::VectorXd::Zero(n), 5);
  std::cout << "PD + gravity, Panda, 5 s: set-point error " << run.final_error << " rad\n";
  EXPECT_LT(run.final_error, 1e-3);
  // V = 1/2 qd^T M qd + 1/2 e^T Kp e is non-increasing at a set point
  EXPECT_LE(run.max_lyapunov_rise, 1e-9 * run.lyapunov_start);
}

TEST(Control, ComputedTorqueTracksAQuintic) {
  const Model model = panda();
  const int n = model.n();
  control::ComputedTorque ct(model, Eigen::VectorXd::Constant(n, 100),
                             Eigen::VectorXd::Constant(n, 20));
  control::Quintic path(start(model), goal(model), 2);
  const Outcome run = simulate(model, ct, path, start(model), Eigen::VectorXd::Zero(n), 3);
  std::cout << "computed torque, Panda, quintic in 2 s: max tracking error " << run.max_error
            << " rad, final " << run.final_error << " rad\n";
  EXPECT_LT(run.final_error, 1e-6);
  EXPECT_LT(run.max_error, 1e-6);
}

TEST(Control, SlotineLiTracksAQuinticAndItsLyapunovFunctionNeverRises) {
  const Model model = panda();
  const int n = model.n();
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(model, goal(model), 10, kp, kd);
  control::SlotineLi sl(model, Eigen::VectorXd::Constant(n, 10), kd);
  control::Quintic path(start(model), goal(model), 2);
  // from a start 0.05 rad off the path, so that V starts > 0
  const Outcome run = simulate(model, sl, path, start(model) + Eigen::VectorXd::Constant(n, 0.05),
                               Eigen::VectorXd::Zero(n), 4);
  std::cout << "Slotine-Li, Panda, quintic in 2 s from 0.05 rad off: final error "
            << run.final_error << " rad, V(0) = " << run.lyapunov_start
            << ", largest rise of V between samples " << run.max_lyapunov_rise << "\n";
  EXPECT_LT(run.final_error, 1e-6);
  EXPECT_GT(run.lyapunov_start, 0);
  EXPECT_LE(run.max_lyapunov_rise, 1e-10 * run.lyapunov_start);
}

TEST(Control, SlotineLiWithTheAlternativeFactorizationLosesTheProof) {
  // the same law with C' (C' qd = C qd, Mdot - 2C' not skew): V rises where the proof used
  // s^T (Mdot - 2C) s = 0
  const Model model = panda();
  const int n = model.n();
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(model, goal(model), 2, kp, kd);
  control::Sinusoid fast(start(model), Eigen::VectorXd::Constant(n, 0.8),
                         Eigen::VectorXd::Constant(n, 1.0));
  Outcome runs[2];
  for (auto f : {lagrange::Factorization::christoffel, lagrange::Factorization::alternative}) {
    control::SlotineLi sl(model, Eigen::VectorXd::Constant(n, 2), kd, f);
    runs[static_cast<int>(f)] =
        simulate(model, sl, fast, start(model) + Eigen::VectorXd::Constant(n, 0.3),
                 Eigen::VectorXd::Zero(n), 3);
    std::cout << "Slotine-Li with " << lagrange::to_string(f)
              << " C: V(0) = " << runs[static_cast<int>(f)].lyapunov_start
              << ", largest rise of V between samples "
              << runs[static_cast<int>(f)].max_lyapunov_rise << "\n";
  }
  EXPECT_LE(runs[0].max_lyapunov_rise, 1e-10 * runs[0].lyapunov_start);
  EXPECT_GT(runs[1].max_lyapunov_rise, 1e-4 * runs[1].lyapunov_start);
}

// g(q) of a model, by RNEA.
Eigen::VectorXd gravity_of(const Model& m, const Eigen::VectorXd& q) {
  Data d(m);
  recursive::gravity(m, d, q);
  return d.g;
}

TEST(Control, PdGravityWithParameterErrorSettlesWhereTheorySays) {
  // the controller's model has 10 % error: Kp (q_d - q) = g(q) - g^(q) at the rest point,
  // e = q_d - q ~ Kp^-1 (g - g^)(q_d)
  const Model plant = panda();
  const int n = plant.n();
  const Model believed = control::with_parameter_error(plant, 10, 7);
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(plant, goal(plant), 10, kp, kd);
  kp *= 20;  // stiff enough that the error is small
  kd *= std::sqrt(20.0);
  control::PdGravity pd(believed, kp, kd);
  control::Setpoint target(goal(plant));
  const Outcome run =
      simulate(plant, pd, target, start(plant), Eigen::VectorXd::Zero(n), 5, 2.5e-4);
  const Eigen::VectorXd e = goal(plant) - run.q_final;
  const Eigen::VectorXd at_rest =
      (gravity_of(plant, run.q_final) - gravity_of(believed, run.q_final)).cwiseQuotient(kp);
  const Eigen::VectorXd at_goal =
      (gravity_of(plant, goal(plant)) - gravity_of(believed, goal(plant))).cwiseQuotient(kp);
  std::cout << "PD + gravity with 10 % model error: |e| = " << e.norm()
            << " rad, |Kp^-1 (g - g^)(q_d)| = " << at_goal.norm() << " rad, difference "
            << (e - at_goal).norm() << " rad\n";
  EXPECT_GT(e.norm(), 1e-3);                                // the error is real
  EXPECT_LT((e - at_rest).norm(), 1e-6 * e.norm() + 1e-9);  // the rest point's equation
  EXPECT_LT((e - at_goal).norm(), 0.1 * e.norm());          // and its first-order estimate
}

TEST(Control, TrackingStaysBoundedWithParameterError) {
  const Model plant = panda();
  const int n = plant.n();
  const Model believed = control::with_parameter_error(plant, 10, 3);
  control::Quintic path(start(plant), goal(plant), 2);
  control::ComputedTorque ct(believed, Eigen::VectorXd::Constant(n, 100),
                             Eigen::VectorXd::Constant(n, 20));
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(believed, goal(plant), 10, kp, kd);
  control::SlotineLi sl(believed, Eigen::VectorXd::Constant(n, 10), kd);
  for (control::Controller* c : std::initializer_list<control::Controller*>{&ct, &sl}) {
    const Outcome run = simulate(plant, *c, path, start(plant), Eigen::VectorXd::Zero(n), 3);
    std::cout << c->name() << " with 10 % model error, quintic in 2 s: max tracking error "
              << run.max_error << " rad, final " << run.final_error << " rad\n";
    EXPECT_LT(run.max_error, 0.1) << c->name();
    EXPECT_LT(run.final_error, 0.1) << c->name();
  }
}

TEST(Trajectories, QuinticStartsAndEndsAtRestAndItsDerivativesAgree) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::LinSpaced(3, -1, 1),
                        q1 = Eigen::VectorXd::LinSpaced(3, 2, 0);
  control::Quintic path(q0, q1, 1.5);
  Reference r(3), a(3), b(3);
  path.evaluate(0, r);
  EXPECT_EQ(r.q, q0);
  EXPECT_EQ(r.qd.norm(), 0);
  EXPECT_EQ(r.qdd.norm(), 0);
  path.evaluate(1.5, r);
  EXPECT_LT((r.q - q1).norm(), 1e-15);
  EXPECT_LT(r.qd.norm(), 1e-14);
  EXPECT_LT(r.qdd.norm(), 1e-13);
  path.evaluate(7, r);  // holds
  EXPECT_EQ(r.q, q1);
  // midway: half the way at the peak velocity 15/8 dq / tf
  path.evaluate(0.75, r);
  EXPECT_LT((r.q - 0.5 * (q0 + q1)).norm(), 1e-15);
  EXPECT_LT((r.qd - 1.875 * (q1 - q0) / 1.5).norm(), 1e-14);
  // central differences of q and qd
  for (double t : {0.2, 0.9, 1.3}) {
    const double h = 1e-5;
    path.evaluate(t, r);
    path.evaluate(t + h, a);
    path.evaluate(t - h, b);
    EXPECT_LT(((a.q - b.q) / (2 * h) - r.qd).norm(), 1e-8);
    EXPECT_LT(((a.qd - b.qd) / (2 * h) - r.qdd).norm(), 1e-7);
  }
}

TEST(Trajectories, SinusoidAndSetpoint) {
  control::Sinusoid sine(Eigen::Vector2d(0.5, -0.5), Eigen::Vector2d(0.2, 0.1),
                         Eigen::Vector2d(0.5, 2));
  Reference r(2), a(2), b(2);
  sine.evaluate(0, r);
  EXPECT_EQ(r.q, Eigen::Vector2d(0.5, -0.5));
  EXPECT_NEAR(r.qd[1], 0.1 * 2 * 2 * M_PI, 1e-15);
  for (double t : {0.1, 0.77}) {
    const double h = 1e-5;
    sine.evaluate(t, r);
    sine.evaluate(t + h, a);
    sine.evaluate(t - h, b);
    EXPECT_LT(((a.q - b.q) / (2 * h) - r.qd).norm(), 1e-8);
    EXPECT_LT(((a.qd - b.qd) / (2 * h) - r.qdd).norm(), 1e-6);
  }
  control::Setpoint hold(Eigen::Vector2d(1, 2));
  hold.evaluate(3, r);
  EXPECT_EQ(r.q, Eigen::Vector2d(1, 2));
  EXPECT_EQ(r.qd.norm() + r.qdd.norm(), 0);
  Reference wrong(3);
  EXPECT_THROW(hold.evaluate(0, wrong), ArgumentError);
  EXPECT_THROW(control::Quintic(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), 0), ArgumentError);
}

TEST(ModelError, ScalesEveryParameterWithinThePercentAndIsReproducible) {
  const Model m = panda();
  const Model a = control::with_parameter_error(m, 10, 42),
              b = control::with_parameter_error(m, 10, 42);
  const Model c = control::with_parameter_error(m, 10, 43),
              same = control::with_parameter_error(m, 0, 42);
  bool differs = false;
  for (int i = 0; i < m.n(); ++i) {
    const RigidInertia &I = m.body(i).inertia, &J = a.body(i).inertia;
    EXPECT_EQ(J.mass, b.body(i).inertia.mass);
    EXPECT_EQ(same.body(i).inertia.mass, I.mass);
    EXPECT_LE(std::abs(J.mass / I.mass - 1), 0.1 + 1e-15);
    EXPECT_LE((J.inertia - I.inertia).norm(), 0.1 * I.inertia.norm() + 1e-15);
    for (int k = 0; k < 3; ++k)
      EXPECT_LE(std::abs(J.com[k] - I.com[k]), 0.1 * std::abs(I.com[k]) + 1e-15);
    differs = differs || c.body(i).inertia.mass != J.mass;
  }
  EXPECT_TRUE(differs);
  // the perturbed model is a model: its own Data, the plant's kinematics
  Data d(a);
  recursive::mass_matrix(a, d, start(m));
  EXPECT_GT(d.M.llt().matrixL().determinant(), 0);
  EXPECT_THROW(control::with_parameter_error(m, 100, 1), ArgumentError);
  EXPECT_THROW(control::with_parameter_error(m, -1, 1), ArgumentError);
}

TEST(Controllers, RefuseBadGainsAndStates) {
  const Model m = panda();
  EXPECT_THROW(control::PdGravity(m, Eigen::VectorXd::Ones(6), Eigen::VectorXd::Ones(7)),
               ArgumentError);
  EXPECT_THROW(control::ComputedTorque(m, -Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(7)),
               ArgumentError);
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(7);
  bad[3] = std::nan("");
  EXPECT_THROW(control::SlotineLi(m, bad, Eigen::VectorXd::Ones(7)), ArgumentError);
  control::ComputedTorque ct(m, Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(7));
  Reference r(7);
  Eigen::VectorXd tau(7);
  EXPECT_THROW(ct.torque(r, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(7), tau),
               ArgumentError);
  EXPECT_NO_THROW(ct.torque(r, start(m), Eigen::VectorXd::Zero(7), tau));
  // computed torque at rest on the path is the model's gravity torque
  r.q = start(m);
  ct.torque(r, start(m), Eigen::VectorXd::Zero(7), tau);
  EXPECT_LT((tau - gravity_of(m, start(m))).norm(), 1e-12 * gravity_of(m, start(m)).norm());
}

}  // namespace
}  // namespace eldyn
