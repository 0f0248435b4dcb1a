// The momentum observer (control/momentum_observer.hpp) on a simulated Panda that tracks a
// quintic under computed-torque control while a constant wrench pushes its last link: after
// 5 / K_O the residual r is within 1 % of the true J^T F at every sample, the wrench estimated
// at the frame where it acts is the applied one (1 %), the collision flag rises; the observer
// built on the alternative factorization C' is off by far more while the arm moves (Mdot = C' +
// C'^T fails); at rest the residual settles on J^T F exactly; the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <string>
#include <vector>

namespace {

using eldyn::control::MomentumObserver;
using eldyn::lagrange::Factorization;

eldyn::Model frictionless_panda() {
  const eldyn::Model m = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  std::vector<eldyn::Body> bodies = m.bodies();
  for (eldyn::Body& b : bodies) b.friction = eldyn::Friction{};
  return m.with_bodies(std::move(bodies));
}

// J^T [f; n] of the wrench at q
Eigen::VectorXd joint_torque(const eldyn::Model& model, const Eigen::VectorXd& q,
                             const eldyn::ExternalWrench& w) {
  eldyn::Data data(model);
  eldyn::forward_kinematics(model, data, q);
  const Eigen::Vector3d p = data.X_world[static_cast<size_t>(w.body)] * w.point;
  eldyn::Matrix6X J(6, model.n());
  eldyn::point_jacobian(model, data, q, w.body, p, J);
  Eigen::Matrix<double, 6, 1> F;
  F << w.force, w.moment;
  return J.transpose() * F;
}

struct Observed {
  double worst_after_settling = 0;  // max over t >= 5 / K of |r - J^T F| / |J^T F|
  double worst_against_lag = 0;     // the same of |r - r_lag|, r_lag' = K (J^T F - r_lag)
  double worst_wrench = 0;          // the same of the wrench estimated at the frame
  double first_collision = -1;      // the first t at which collision() held
};

// the observer fed by every sample of a tracking run with the wrench on
Observed observe(Factorization f, double K) {
  const eldyn::Model model = frictionless_panda();
  const int n = model.n(), frame = model.frame_index("panda_link8");
  eldyn::ExternalWrench w;
  w.body = model.frames()[static_cast<size_t>(frame)].body;
  w.point = model.frames()[static_cast<size_t>(frame)].pose.translation();
  w.force = Eigen::Vector3d(12, -6, 9);
  w.moment = Eigen::Vector3d(0.8, 0.3, -0.5);
  eldyn::simulation::Options opt;
  opt.duration = 1.5;
  opt.friction = false;
  opt.saturate_torque = false;
  opt.wrenches = {w};
  const Eigen::VectorXd q0{{0.0, -0.5, 0.0, -2.0, 0.0, 1.6, 0.8}};
  const Eigen::VectorXd q1 = q0 + Eigen::VectorXd::Constant(n, 0.6);
  eldyn::control::ComputedTorque ct(model, Eigen::VectorXd::Constant(n, 400),
                                    Eigen::VectorXd::Constant(n, 40));
  eldyn::control::Quintic path(q0, q1, 1.5);
  eldyn::simulation::Simulator sim(model, opt, &ct, &path);
  MomentumObserver obs(model, Eigen::VectorXd::Constant(n, K), f);
  Eigen::Matrix<double, 6, 1> F;
  F << w.force, w.moment;
  Observed out;
  Eigen::VectorXd tau_prev, r_lag = Eigen::VectorXd::Zero(n);
  sim.run(q0, Eigen::VectorXd::Zero(n), [&](const eldyn::simulation::Sample& s) {
    if (s.t == 0) {
      obs.reset(s.q, s.qd);
      tau_prev = s.tau;
      return;
    }
    // the torque over the period: the mean of its ends (the simulation's tau is continuous)
    const Eigen::VectorXd& r = obs.update(s.q, s.qd, 0.5 * (tau_prev + s.tau), opt.dt);
    tau_prev = s.tau;
    if (out.first_collision < 0 && obs.collision(Eigen::VectorXd::Constant(n, 1.0)))
      out.first_collision = s.t;
    // the observer's own dynamics r' = K (tau_ext - r), integrated exactly over the period
    const Eigen::VectorXd tau_ext = joint_torque(model, s.q, w);
    r_lag += (1 - std::exp(-K * opt.dt)) * (tau_ext - r_lag);
    if (s.t < 5 / K) return;
    out.worst_against_lag = std::max(out.worst_against_lag, (r - r_lag).norm() / tau_ext.norm());
    out.worst_after_settling =
        std::max(out.worst_after_settling, (r - tau_ext).norm() / tau_ext.norm());
    out.worst_wrench = std::max(out.worst_wrench, (obs.wrench(s.q, frame) - F).norm() / F.norm());
  });
  return out;
}

TEST(MomentumObserver, ConvergesToTheExternalTorqueWithTheChristoffelC) {
  // r follows J^T F through the lag 1 / K: within 1 % of it after 5 / K while the arm moves (at
  // K = 200; at K = 50 the lag of a J^T F that turns with the arm is 2-3 %), and equal to the
  // lag's own solution
  const Observed run = observe(Factorization::christoffel, 200);
  std::cout << "[observer] K = 200: |r - J^T F| / |J^T F| <= " << run.worst_after_settling
            << " after 5 / K, wrench " << run.worst_wrench << ", against the lag "
            << run.worst_against_lag << ", collision at t = " << run.first_collision << " s\n";
  EXPECT_LT(run.worst_after_settling, 0.01);
  EXPECT_LT(run.worst_wrench, 0.01);
  EXPECT_LT(run.worst_against_lag, 2e-3);
  // |J^T F| is several N m: the flag (threshold 1 N m) rises within a few milliseconds
  EXPECT_GT(run.first_collision, 0);
  EXPECT_LT(run.first_collision, 0.02);
}

TEST(MomentumObserver, IsWrongWithTheAlternativeFactorization) {
  // C' qd = C qd but C'^T qd != C^T qd: the residual carries (C' - C)^T qd while the arm moves
  const Observed right = observe(Factorization::christoffel, 50);
  const Observed wrong = observe(Factorization::alternative, 50);
  std::cout << "[observer] K = 50, against the lag: Christoffel C " << right.worst_against_lag
            << ", alternative C' " << wrong.worst_against_lag
            << "; against J^T F: " << right.worst_after_settling << ", "
            << wrong.worst_after_settling << "\n";
  EXPECT_LT(right.worst_against_lag, 2e-3);
  EXPECT_GT(wrong.worst_against_lag, 0.05);
  EXPECT_GT(wrong.worst_after_settling, 3 * right.worst_after_settling);
}

TEST(MomentumObserver, FollowsAScheduledWrenchAndItsCollisionFlagRisesAndFalls) {
  // a push from T0 = 0.3 s to T1 = 0.8 s on a Panda holding a posture (computed torque, set
  // point): the samples' tau_ext is J^T F inside the window and 0 outside; r within 1 % of it
  // from T0 + 5 / K to T1 and below 1 % of its size from T1 + 5 / K; the flag (1 N m) up within
  // 5 ms of T0 and down within 40 ms of T1
  const eldyn::Model model = frictionless_panda();
  const int n = model.n(), frame = model.frame_index("panda_link8");
  eldyn::simulation::TimedWrench push;
  push.wrench.body = model.frames()[static_cast<size_t>(frame)].body;
  push.wrench.force = Eigen::Vector3d(0, 15, -10);
  push.t0 = 0.3;
  push.t1 = 0.8;
  eldyn::simulation::Options opt;
  opt.duration = 1.2;
  opt.friction = false;
  opt.saturate_torque = false;
  opt.timed_wrenches = {push};
  const Eigen::VectorXd q0{{0.0, -0.5, 0.0, -2.0, 0.0, 1.6, 0.8}};
  eldyn::control::ComputedTorque ct(model, Eigen::VectorXd::Constant(n, 400),
                                    Eigen::VectorXd::Constant(n, 40));
  eldyn::control::Setpoint hold(q0);
  eldyn::simulation::Simulator sim(model, opt, &ct, &hold);
  const double K = 100;
  MomentumObserver obs(model, Eigen::VectorXd::Constant(n, K));
  const Eigen::VectorXd threshold = Eigen::VectorXd::Constant(n, 1.0);
  double rise = -1, fall = -1, worst_inside = 0, worst_after = 0, size = 0;
  Eigen::VectorXd tau_prev;
  sim.run(q0, Eigen::VectorXd::Zero(n), [&](const eldyn::simulation::Sample& s) {
    const bool inside = s.t >= push.t0 && s.t < push.t1;
    const Eigen::VectorXd expected =
        inside ? joint_torque(model, s.q, push.wrench) : Eigen::VectorXd::Zero(n);
    EXPECT_LT((s.tau_ext - expected).norm(), 1e-12 * (1 + expected.norm())) << s.t;
    if (s.t == 0) {
      obs.reset(s.q, s.qd);
      tau_prev = s.tau;
      return;
    }
    const Eigen::VectorXd& r = obs.update(s.q, s.qd, 0.5 * (tau_prev + s.tau), opt.dt);
    tau_prev = s.tau;
    const bool flag = obs.collision(threshold);
    if (flag && rise < 0) rise = s.t;
    if (!flag && rise >= 0 && fall < 0 && s.t >= push.t1) fall = s.t;
    if (inside) size = std::max(size, expected.norm());
    if (inside && s.t >= push.t0 + 5 / K)
      worst_inside = std::max(worst_inside, (r - expected).norm() / expected.norm());
    if (s.t >= push.t1 + 5 / K) worst_after = std::max(worst_after, r.norm());
  });
  std::cout << "[observer] scheduled push, K = " << K << ": inside " << worst_inside << ", after "
            << worst_after / size << " of |J^T F|, flag up " << rise - push.t0
            << " s after T0, down " << fall - push.t1 << " s after T1\n";
  EXPECT_LT(worst_inside, 0.01);
  EXPECT_LT(worst_after, 0.01 * size);
  EXPECT_GE(rise, push.t0);
  EXPECT_LT(rise, push.t0 + 0.005);
  EXPECT_GT(fall, push.t1);
  EXPECT_LT(fall, push.t1 + 0.04);
}

TEST(MomentumObserver, SettlesOnTheExternalTorqueAtRest) {
  // at rest with tau = g - J^T F held: r -> J^T F, exactly in the limit (Tustin's fixed point)
  const eldyn::Model model = frictionless_panda();
  const int n = model.n();
  eldyn::Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.4, 0.9), qd = Eigen::VectorXd::Zero(n);
  eldyn::recursive::gravity(model, data, q);
  const Eigen::VectorXd tau_ext = Eigen::VectorXd::LinSpaced(n, 3, -2);
  MomentumObserver obs(model, Eigen::VectorXd::Constant(n, 20));
  obs.reset(q, qd);
  for (int k = 0; k < 2000; ++k) obs.update(q, qd, data.g - tau_ext, 1e-3);
  EXPECT_LT((obs.residual() - tau_ext).norm(), 1e-12 * tau_ext.norm());
  EXPECT_FALSE(obs.collision(Eigen::VectorXd::Constant(n, 3.5)));
  EXPECT_TRUE(obs.collision(Eigen::VectorXd::Constant(n, 2.5)));
}

TEST(MomentumObserver, Refuses) {
  const eldyn::Model model = frictionless_panda();
  const int n = model.n();
  EXPECT_THROW(MomentumObserver(model, Eigen::VectorXd::Constant(n, 0.0)), eldyn::ArgumentError);
  EXPECT_THROW(MomentumObserver(model, Eigen::VectorXd::Constant(n - 1, 1.0)),
               eldyn::ArgumentError);
  MomentumObserver obs(model, Eigen::VectorXd::Constant(n, 1.0));
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  obs.reset(z, z);
  EXPECT_THROW(obs.update(z, z, z, 0.0), eldyn::ArgumentError);
  EXPECT_THROW(obs.update(z, z, Eigen::VectorXd::Zero(n + 1), 1e-3), eldyn::ArgumentError);
}

}  // namespace
