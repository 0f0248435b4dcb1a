// The task-space controllers (control/task_controllers.hpp) and their references
// (control/task_trajectory.hpp): the orientation error is the rotation vector and d/dt 1/2 |e_o|^2
// = e_o^T (w_d - w); the references' rates are their derivatives; operational-space control
// decouples the task exactly (J qdd + Jdot qd = x*, the posture in the null space) and, on a
// simulated Panda, reaches a Cartesian goal and tracks a circle; the impedance settles on its
// goal with V never rising; the task-space passivity law tracks a circle on the redundant arm
// with V = 1/2 s^T M s never rising; the refusals.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <eldyn/control/factory.hpp>
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace eldyn;
using control::TaskReference;

Model frictionless_panda() {
  const Model m = load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  std::vector<Body> bodies = m.bodies();
  for (Body& b : bodies) b.friction = Friction{};
  return m.with_bodies(std::move(bodies));
}

const Eigen::VectorXd kQ0{{0.1, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6}};

Eigen::Matrix3d rotation(const Eigen::Vector3d& phi) {
  return phi.norm() == 0 ? Eigen::Matrix3d::Identity()
                         : Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
}

// the frame's pose at q
Pose pose_at(const Model& model, const Eigen::VectorXd& q, int frame) {
  Data data(model);
  return frame_pose(model, data, q, frame);
}

// the pose moved by dp and turned by phi (root axes)
Pose moved(const Pose& x, const Eigen::Vector3d& dp, const Eigen::Vector3d& phi) {
  Pose y = x;
  y.translation() += dp;
  y.linear() = rotation(phi) * x.linear();
  return y;
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// What a simulated run gave: the largest position and orientation errors from t_from on, V's
// largest rise between samples (relative to V(0)) and V at the end.
struct Outcome {
  double position = 0, orientation = 0, V0 = 0, V_rise = 0, V_end = 0;
};

Outcome simulate(const Model& model, control::TaskController& c, double duration, double t_from,
                 const Eigen::VectorXd& qd0 = Eigen::VectorXd()) {
  simulation::Options opt;
  opt.duration = duration;
  opt.friction = false;
  opt.saturate_torque = false;
  control::Setpoint posture(kQ0);
  simulation::Simulator sim(model, opt, &c, &posture);
  Outcome run;
  double V_prev = NAN;
  TaskReference x;
  Data data(model);
  const Eigen::VectorXd v0 = qd0.size() ? qd0 : Eigen::VectorXd::Zero(model.n());
  sim.run(kQ0, v0, [&](const simulation::Sample& s) {
    if (s.t == 0) run.V0 = s.lyapunov;
    if (!std::isnan(V_prev)) run.V_rise = std::max(run.V_rise, (s.lyapunov - V_prev) / run.V0);
    V_prev = run.V_end = s.lyapunov;
    if (s.t < t_from) return;
    c.trajectory()->evaluate(s.t, x);
    const Pose p = frame_pose(model, data, s.q, c.task().frame);
    run.position = std::max(run.position, (x.p - p.translation()).norm());
    run.orientation = std::max(run.orientation, control::orientation_error(x.R, p.linear()).norm());
  });
  return run;
}

TEST(TaskTrajectory, TheOrientationErrorIsTheRotationVectorAndItsSquareHasTheTwistRate) {
  const Eigen::Matrix3d R = rotation(Eigen::Vector3d(0.3, -1.1, 0.4));
  for (const double angle : {0.0, 1e-9, 0.7, 2.5, 3.1}) {
    const Eigen::Vector3d phi = angle * Eigen::Vector3d(1, 2, -2).normalized();
    EXPECT_LT((control::orientation_error(rotation(phi) * R, R) - phi).norm(), 1e-12 * (1 + angle))
        << angle;
  }
  // R(t) = exp(w t) R, R_d(t) = exp(w_d t) R_d:  d/dt 1/2 |e|^2 = e^T (w_d - w)
  const Eigen::Matrix3d Rd = rotation(Eigen::Vector3d(1.0, 0.5, -0.2)) * R;
  const Eigen::Vector3d w(0.4, -0.3, 0.9), wd(-0.2, 0.6, 0.1);
  const auto half_square = [&](double t) {
    return 0.5 *
           control::orientation_error(rotation(wd * t) * Rd, rotation(w * t) * R).squaredNorm();
  };
  const double h = 1e-5, rate = (half_square(h) - half_square(-h)) / (2 * h);
  const Eigen::Vector3d e = control::orientation_error(Rd, R);
  EXPECT_NEAR(rate, e.dot(wd - w), 1e-8 * e.norm());
}

TEST(TaskTrajectory, TheRatesOfTheLineAndTheCircleAreTheirDerivatives) {
  const Pose start = moved(Pose::Identity(), {0.4, 0.1, 0.5}, {0.2, 0.1, -0.3});
  const Pose goal = moved(start, {-0.1, 0.2, 0.05}, {0.3, -0.5, 0.2});
  const control::TaskLine line(start, goal, 1.5);
  const control::TaskCircle circle(start, 0.1, 2.0);
  for (const control::TaskTrajectory* path :
       std::vector<const control::TaskTrajectory*>{&line, &circle}) {
    for (const double t : {0.2, 0.7, 1.3, 2.9}) {
      TaskReference a, b, x;
      const double h = 1e-6;
      path->evaluate(t - h, a);
      path->evaluate(t + h, b);
      path->evaluate(t, x);
      // v = p', a = v', w = the rotation rate of R
      EXPECT_LT((x.v.head<3>() - (b.p - a.p) / (2 * h)).norm(), 1e-7) << t;
      EXPECT_LT((x.a - (b.v - a.v) / (2 * h)).norm(), 1e-6) << t;
      const Eigen::Vector3d w = control::orientation_error(b.R, a.R) / (2 * h);
      EXPECT_LT((x.v.tail<3>() - w).norm(), 1e-7) << t;
    }
  }
  // the line's ends, at rest; the circle's radius about its centre
  TaskReference x;
  line.evaluate(0, x);
  EXPECT_LT((x.p - start.translation()).norm(), 1e-15);
  line.evaluate(1.5, x);
  EXPECT_LT((x.p - goal.translation()).norm(), 1e-15);
  EXPECT_LT(control::orientation_error(goal.linear(), x.R).norm(), 1e-14);
  EXPECT_EQ(x.v.norm(), 0);
  circle.evaluate(0.83, x);
  EXPECT_NEAR((x.p - (start.translation() - Eigen::Vector3d(0.1, 0, 0))).norm(), 0.1, 1e-15);
}

TEST(OperationalSpace, DecouplesTheTaskAndPutsThePostureInTheNullSpace) {
  // qdd = ABA(q, qd, tau): J qdd + Jdot qd = a_d + kd ed + kp e, and N (qdd - a_0) = 0
  const Model model = frictionless_panda();
  const int n = model.n(), frame = model.frame_index("panda_link8");
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(n, -0.6, 0.8);
  for (const TaskRows rows : {TaskRows::all, TaskRows::position, TaskRows::orientation}) {
    const int m = task_dimension(rows), row0 = rows == TaskRows::orientation ? 3 : 0;
    control::TaskGains g;
    g.kp = Eigen::VectorXd::LinSpaced(m, 50, 80), g.kd = Eigen::VectorXd::LinSpaced(m, 9, 14);
    g.kp_null = Eigen::VectorXd::Constant(n, 16), g.kd_null = Eigen::VectorXd::Constant(n, 5);
    control::OperationalSpace osc(model, {frame, rows}, g);
    TaskReference x;
    const Pose now = pose_at(model, kQ0, frame);
    x.p = now.translation() + Eigen::Vector3d(0.05, -0.02, 0.03);
    x.R = rotation(Eigen::Vector3d(0.1, 0.2, -0.1)) * now.linear();
    x.v << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2;
    x.a << 1.0, 0.5, -0.7, 0.2, 0.9, -0.4;
    control::Reference posture(n);
    posture.q = kQ0 + Eigen::VectorXd::Constant(n, 0.2);
    Eigen::VectorXd tau(n);
    osc.task_torque(x, posture, kQ0, qd, tau);
    Data data(model);
    recursive::forward_dynamics(model, data, kQ0, qd, tau);
    const Eigen::VectorXd qdd = data.qdd;
    Matrix6X J(6, n), Jdot(6, n);
    frame_jacobian(model, data, kQ0, frame, J);
    frame_jacobian_dot(model, data, kQ0, qd, frame, Jdot);
    const Eigen::VectorXd xdd = (J * qdd + Jdot * qd).segment(row0, m);
    const Eigen::VectorXd target =
        x.a.segment(row0, m) + g.kd.cwiseProduct(osc.error_rate()) + g.kp.cwiseProduct(osc.error());
    EXPECT_LT(relative(xdd, target), 1e-10) << to_string(rows);
    const Eigen::VectorXd a0 = g.kp_null.cwiseProduct(posture.q - kQ0) - g.kd_null.cwiseProduct(qd);
    task_space_dynamics(model, data, kQ0, qd, {frame, rows});
    EXPECT_LT((data.N * (qdd - a0)).norm(), 1e-10 * qdd.norm()) << to_string(rows);
  }
}

TEST(OperationalSpace, ReachesACartesianGoalAndTracksACircle) {
  const Model model = frictionless_panda();
  const int frame = model.frame_index("panda_link8");
  const Pose start = pose_at(model, kQ0, frame);
  control::ControllerOptions o;
  o.task = {frame, TaskRows::all};
  o.q = kQ0;
  // a line to a goal 12 cm and 0.3 rad away in 1 s, then held
  o.task_trajectory = std::make_shared<control::TaskLine>(
      start, moved(start, {0.08, -0.06, 0.06}, {0.2, -0.1, 0.2}), 1.0);
  auto c = control::make_controller("osc", model, o);
  auto& osc = dynamic_cast<control::TaskController&>(*c);
  const Outcome line = simulate(model, osc, 2.0, 0.0);
  // a circle of 5 cm radius, one turn in 2 s
  osc.set_trajectory(std::make_shared<control::TaskCircle>(start, 0.05, 2.0));
  const Outcome circle = simulate(model, osc, 4.0, 0.0);
  std::cout << "[osc] line: max position error " << line.position << " m, orientation "
            << line.orientation << " rad; circle: " << circle.position << " m, "
            << circle.orientation << " rad\n";
  // the exact model: the task error obeys ed' + kd ed + kp e = 0 from e = ed = 0, so it stays 0
  // up to the integration's error
  EXPECT_LT(line.position, 1e-6);
  EXPECT_LT(line.orientation, 1e-6);
  EXPECT_LT(circle.position, 1e-6);
  EXPECT_LT(circle.orientation, 1e-6);
}

TEST(OperationalSpace, ItsLyapunovFunctionNeverRisesOnTheWayToAGoal) {
  // from an error of 10 cm and 0.3 rad (equal orientation gains): V' = -ed^T kd ed
  const Model model = frictionless_panda();
  const int frame = model.frame_index("panda_link8");
  control::ControllerOptions o;
  o.task = {frame, TaskRows::all};
  o.omega = 6;
  o.task_trajectory = std::make_shared<control::TaskSetpoint>(
      moved(pose_at(model, kQ0, frame), {0.06, 0.08, 0.0}, {0.0, 0.3, 0.0}));
  auto c = control::make_controller("osc", model, o);
  const Outcome r = simulate(model, dynamic_cast<control::TaskController&>(*c), 3.0, 2.5);
  std::cout << "[osc] setpoint: V(0) = " << r.V0 << ", largest rise " << r.V_rise
            << " of V(0), V(3 s) = " << r.V_end << ", error after 2.5 s " << r.position << " m\n";
  EXPECT_GT(r.V0, 0.01);
  EXPECT_LT(r.V_rise, 1e-9);
  EXPECT_LT(r.V_end, 1e-6 * r.V0);
  EXPECT_LT(r.position, 1e-3);
}

TEST(CartesianImpedance, SettlesOnItsGoalAndItsLyapunovFunctionNeverRises) {
  // V = 1/2 qd^T M qd + 1/2 e^T K e with V' = -xd^T D xd - qd^T D_n qd <= 0 (Christoffel C)
  const Model model = frictionless_panda();
  const int frame = model.frame_index("panda_link8");
  control::ControllerOptions o;
  o.task = {frame, TaskRows::all};
  o.q = kQ0;
  o.task_trajectory = std::make_shared<control::TaskSetpoint>(
      moved(pose_at(model, kQ0, frame), {0.05, -0.04, 0.03}, {0.15, 0.0, -0.15}));
  auto c = control::make_controller("impedance", model, o);
  const Outcome r = simulate(model, dynamic_cast<control::TaskController&>(*c), 5.0, 4.5);
  std::cout << "[impedance] V(0) = " << r.V0 << ", largest rise " << r.V_rise
            << " of V(0), error after 4.5 s " << r.position << " m, " << r.orientation << " rad\n";
  EXPECT_GT(r.V0, 0.01);
  EXPECT_LT(r.V_rise, 1e-9);
  EXPECT_LT(r.position, 1e-3);
  EXPECT_LT(r.orientation, 1e-2);
}

TEST(TaskPassivity, TracksACircleOnTheRedundantArmWithVNeverRising) {
  // V = 1/2 s^T M s, V' = -s^T Kd s: exact with the state z = qd_r, also for n > m
  const Model model = frictionless_panda();
  const int n = model.n(), frame = model.frame_index("panda_link8");
  control::ControllerOptions o;
  o.task = {frame, TaskRows::all};
  o.q = kQ0;
  o.task_trajectory = std::make_shared<control::TaskCircle>(pose_at(model, kQ0, frame), 0.05, 2.0);
  auto c = control::make_controller("task-passivity", model, o);
  const Eigen::VectorXd qd0 = Eigen::VectorXd::LinSpaced(n, 0.3, -0.3);
  const Outcome r = simulate(model, dynamic_cast<control::TaskController&>(*c), 4.0, 2.0, qd0);
  std::cout << "[task-passivity] circle from qd0 != 0: V(0) = " << r.V0 << ", largest rise "
            << r.V_rise << " of V(0), V(4 s) = " << r.V_end << "; error after 2 s " << r.position
            << " m, " << r.orientation << " rad\n";
  EXPECT_GT(r.V0, 0.01);
  EXPECT_LT(r.V_rise, 1e-9);
  EXPECT_LT(r.V_end, 1e-8 * r.V0);
  EXPECT_LT(r.position, 1e-4);
  EXPECT_LT(r.orientation, 1e-3);
}

TEST(TaskControllers, RefuseWhatTheyCannotDo) {
  const Model model = frictionless_panda();
  const int n = model.n(), frame = model.frame_index("panda_link8");
  control::TaskGains g;
  g.kp = g.kd = Eigen::VectorXd::Ones(6);
  g.kp_null = g.kd_null = Eigen::VectorXd::Ones(n);
  EXPECT_THROW(control::OperationalSpace(model, {model.frame_index("panda_link0")}, g),
               ArgumentError);
  EXPECT_THROW(control::OperationalSpace(model, {frame, TaskRows::all, ReferenceFrame::local}, g),
               ArgumentError);
  EXPECT_THROW(control::OperationalSpace(
                   model, {frame, TaskRows::all, ReferenceFrame::local_world_aligned, -1}, g),
               ArgumentError);
  EXPECT_THROW(control::OperationalSpace(model, {frame, TaskRows::position}, g), ArgumentError);
  control::OperationalSpace osc(model, {frame}, g);
  control::Reference r(n);
  Eigen::VectorXd tau(n);
  EXPECT_THROW(osc.torque(r, kQ0, Eigen::VectorXd::Zero(n), tau), ArgumentError);
  // the factory: a task controller needs a task; a joint controller takes none
  control::ControllerOptions o;
  EXPECT_THROW(control::make_controller("osc", model, o), ArgumentError);
  o.task = {frame};
  EXPECT_THROW(control::make_controller("pd-gravity", model, o), ArgumentError);
  control::ControllerOptions p;
  p.kp_null = Eigen::VectorXd::Ones(n);
  EXPECT_THROW(control::make_controller("computed-torque", model, p), ArgumentError);
  EXPECT_TRUE(control::is_task_controller("impedance"));
  EXPECT_FALSE(control::is_task_controller("slotine-li"));
}

}  // namespace
