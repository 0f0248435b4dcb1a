// Controllers and trajectories by name (control/factory.hpp): the defaults of the gains, the
// gains given, the names and the messages; and pd_gravity_offset (control/pd_gravity.hpp)
// against Kp^-1 (g^ - g) computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <functional>
#include <string>

namespace eldyn {
namespace {

Model panda() {
  return load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
}

// the middle of the Panda's limits
Eigen::VectorXd middle(const Model& m) {
  Eigen::VectorXd q(m.n());
  for (int i = 0; i < m.n(); ++i) {
    const JointLimits& l = m.body(i).limits;
    q[i] = 0.5 * (l.lower + l.upper);
  }
  return q;
}

// the message of the ArgumentError that f throws; a test failure and "" when it throws none
std::string argument_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ArgumentError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ArgumentError thrown";
  return "";
}

// the torques of two controllers at one state and reference
void expect_same_torque(control::Controller& a, control::Controller& b, const Eigen::VectorXd& q) {
  control::Reference r(static_cast<int>(q.size()));
  r.q = q + Eigen::VectorXd::Constant(q.size(), 0.1);
  r.qd.setConstant(0.2);
  r.qdd.setConstant(-0.3);
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(q.size(), -0.5, 0.5);
  Eigen::VectorXd ta(q.size()), tb(q.size());
  a.torque(r, q, qd, ta);
  b.torque(r, q, qd, tb);
  EXPECT_EQ(ta, tb);
}

TEST(ControlFactory, NamesInTheCommandLinesOrder) {
  EXPECT_EQ(
      control::controller_names(),
      (std::vector<std::string>{"none", "pd-gravity", "computed-torque", "slotine-li",
                                "adaptive-slotine-li", "osc", "impedance", "task-passivity"}));
  EXPECT_EQ(control::trajectory_names(),
            (std::vector<std::string>{"setpoint", "quintic", "sine", "file", "none"}));
}

TEST(ControlFactory, DefaultGainsAreInertiaScaledOrAccelerations) {
  const Model m = panda();
  const int n = m.n();
  const Eigen::VectorXd q = middle(m);
  Eigen::VectorXd kp(n), kd(n);
  control::inertia_scaled_gains(m, q, 7, kp, kd);
  control::ControllerOptions o;
  o.omega = 7;
  o.q = q;
  // PD + gravity: omega^2 M_ii(q), 2 omega M_ii(q)
  const auto pd = control::make_controller("pd-gravity", m, o);
  const auto* p = dynamic_cast<const control::PdGravity*>(pd.get());
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->kp(), kp);
  EXPECT_EQ(p->kd(), kd);
  control::PdGravity by_hand(m, kp, kd);
  expect_same_torque(*pd, by_hand, q);
  // computed torque: omega^2, 2 omega
  const auto ct = control::make_controller("computed-torque", m, o);
  const auto* c = dynamic_cast<const control::ComputedTorque*>(ct.get());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->kp(), Eigen::VectorXd(Eigen::VectorXd::Constant(n, 49)));
  EXPECT_EQ(c->kd(), Eigen::VectorXd(Eigen::VectorXd::Constant(n, 14)));
  // Slotine-Li: lambda = omega, kd = 2 omega M_ii(q), with the factorization asked for
  o.factorization = lagrange::Factorization::alternative;
  const auto sl = control::make_controller("slotine-li", m, o);
  const auto* s = dynamic_cast<const control::SlotineLi*>(sl.get());
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->lambda(), Eigen::VectorXd(Eigen::VectorXd::Constant(n, 7)));
  EXPECT_EQ(s->kd(), kd);
  EXPECT_EQ(s->factorization(), lagrange::Factorization::alternative);
  // no q: the inertia at q = 0
  control::inertia_scaled_gains(m, Eigen::VectorXd::Zero(n), 10, kp, kd);
  const auto at_zero = control::make_controller("pd-gravity", m);
  EXPECT_EQ(dynamic_cast<const control::PdGravity&>(*at_zero).kp(), kp);
}

TEST(ControlFactory, GivenGainsAreTakenAndNoneIsNoController) {
  const Model m = panda();
  const int n = m.n();
  control::ControllerOptions o;
  o.kp = Eigen::VectorXd::Constant(n, 100);
  o.kd = Eigen::VectorXd::LinSpaced(n, 1, 7);
  const auto pd = control::make_controller("pd-gravity", m, o);
  EXPECT_EQ(dynamic_cast<const control::PdGravity&>(*pd).kp(), o.kp);
  EXPECT_EQ(dynamic_cast<const control::PdGravity&>(*pd).kd(), o.kd);
  o.kp.resize(0);
  o.lambda = Eigen::VectorXd::Constant(n, 3);
  const auto sl = control::make_controller("slotine-li", m, o);
  EXPECT_EQ(dynamic_cast<const control::SlotineLi&>(*sl).lambda(), o.lambda);
  EXPECT_EQ(dynamic_cast<const control::SlotineLi&>(*sl).kd(), o.kd);
  EXPECT_EQ(control::make_controller("none", m), nullptr);
}

TEST(ControlFactory, ControllerMessagesNameTheBadValueAndTheValidNames) {
  const Model m = panda();
  const int n = m.n();
  EXPECT_EQ(argument_error([&] { control::make_controller("pid", m); }),
            "unknown controller 'pid' (valid: none, pd-gravity, computed-torque, slotine-li, "
            "adaptive-slotine-li, osc, impedance, task-passivity)");
  control::ControllerOptions o;
  o.kp = Eigen::VectorXd::Ones(n);
  EXPECT_EQ(argument_error([&] { control::make_controller("slotine-li", m, o); }),
            "kp: not used by controller slotine-li (its gains are lambda and kd)");
  EXPECT_EQ(argument_error([&] { control::make_controller("none", m, o); }),
            "kp: not used by controller none");
  o = {};
  o.lambda = Eigen::VectorXd::Ones(n);
  EXPECT_EQ(argument_error([&] { control::make_controller("pd-gravity", m, o); }),
            "lambda: not used by controller pd-gravity (only slotine-li, adaptive-slotine-li and "
            "task-passivity have a lambda)");
  o = {};
  o.factorization = lagrange::Factorization::alternative;
  EXPECT_EQ(argument_error([&] { control::make_controller("computed-torque", m, o); }),
            "factorization alternative: not used by controller computed-torque (only "
            "slotine-li uses a factorization of C)");
  // bad values: the controllers' and inertia_scaled_gains' own checks
  o = {};
  o.omega = 0;
  EXPECT_THROW(control::make_controller("pd-gravity", m, o), ArgumentError);
  EXPECT_THROW(control::make_controller("computed-torque", m, o), ArgumentError);
  o = {};
  o.kd = -Eigen::VectorXd::Ones(n);
  EXPECT_THROW(control::make_controller("computed-torque", m, o), ArgumentError);
  o = {};
  o.q = Eigen::VectorXd::Zero(n - 1);
  EXPECT_THROW(control::make_controller("slotine-li", m, o), ArgumentError);
}

TEST(ControlFactory, TrajectoriesAreTheClassesTheyName) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::LinSpaced(3, -1, 1),
                        goal = Eigen::VectorXd::LinSpaced(3, 0.5, 2),
                        amplitude = Eigen::VectorXd::Constant(3, 0.2),
                        frequency = Eigen::VectorXd::LinSpaced(3, 0, 1);
  control::TrajectoryOptions o;
  o.q_goal = goal;
  const auto setpoint = control::make_trajectory("setpoint", o);
  o.q0 = q0;
  o.tf = 1.5;
  const auto quintic = control::make_trajectory("quintic", o);
  control::TrajectoryOptions s;
  s.q0 = q0, s.amplitude = amplitude, s.frequency = frequency;
  const auto sine = control::make_trajectory("sine", s);
  const control::Setpoint setpoint_by_hand(goal);
  const control::Quintic quintic_by_hand(q0, goal, 1.5);
  const control::Sinusoid sine_by_hand(q0, amplitude, frequency);
  const std::pair<const control::Trajectory*, const control::Trajectory*> pairs[] = {
      {setpoint.get(), &setpoint_by_hand},
      {quintic.get(), &quintic_by_hand},
      {sine.get(), &sine_by_hand}};
  for (const auto& [made, by_hand] : pairs) {
    ASSERT_NE(made, nullptr);
    control::Reference a(3), b(3);
    for (double t : {0.0, 0.4, 1.1, 2.0}) {
      made->evaluate(t, a);
      by_hand->evaluate(t, b);
      EXPECT_EQ(a.q, b.q);
      EXPECT_EQ(a.qd, b.qd);
      EXPECT_EQ(a.qdd, b.qdd);
    }
  }
  EXPECT_EQ(control::make_trajectory("none", {}), nullptr);
}

TEST(ControlFactory, TrajectoryMessagesNameTheVector) {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(argument_error([&] { control::make_trajectory("ramp", {}); }),
            "unknown trajectory 'ramp' (valid: setpoint, quintic, sine, file, none)");
  control::TrajectoryOptions o;
  o.q0 = v;
  EXPECT_EQ(argument_error([&] { control::make_trajectory("quintic", o); }),
            "q_goal: needed by trajectory quintic");
  EXPECT_EQ(argument_error([&] { control::make_trajectory("setpoint", o); }),
            "q0: not used by trajectory setpoint");
  o.q_goal = v;
  EXPECT_EQ(argument_error([&] { control::make_trajectory("sine", o); }),
            "q_goal: not used by trajectory sine");
  o.q_goal.resize(0);
  o.amplitude = v;
  EXPECT_EQ(argument_error([&] { control::make_trajectory("sine", o); }),
            "frequency: needed by trajectory sine");
  // the classes' own checks: sizes, tf, frequencies
  o.frequency = -Eigen::VectorXd::Ones(3);
  EXPECT_THROW(control::make_trajectory("sine", o), ArgumentError);
  control::TrajectoryOptions q;
  q.q0 = v, q.q_goal = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(control::make_trajectory("quintic", q), ArgumentError);
  q.q_goal = v, q.tf = 0;
  EXPECT_THROW(control::make_trajectory("quintic", q), ArgumentError);
}

TEST(PdGravityOffset, IsKpInverseTimesTheGravityError) {
  const Model plant = panda();
  const int n = plant.n();
  const Model believed = control::with_parameter_error(plant, 10, 5);
  const Eigen::VectorXd q = middle(plant);
  Eigen::VectorXd kp = Eigen::VectorXd::LinSpaced(n, 50, 350);
  kp[2] = 0;
  Eigen::VectorXd offset(n);
  control::pd_gravity_offset(plant, believed, kp, q, offset);
  // Kp^-1 (g^ - g)(q) by hand; NaN on the joint without a gain
  Data d(plant), db(believed);
  recursive::gravity(plant, d, q);
  recursive::gravity(believed, db, q);
  for (int i = 0; i < n; ++i) {
    if (i == 2) {
      EXPECT_TRUE(std::isnan(offset[i]));
      continue;
    }
    EXPECT_EQ(offset[i], (db.g[i] - d.g[i]) / kp[i]) << i;
  }
  EXPECT_GT(offset.head(2).norm(), 0);
  // the exact model settles where it is told
  control::pd_gravity_offset(plant, plant, Eigen::VectorXd::Ones(n), q, offset);
  EXPECT_EQ(offset, Eigen::VectorXd(Eigen::VectorXd::Zero(n)));
  // sizes
  Eigen::VectorXd short_offset(n - 1);
  EXPECT_THROW(control::pd_gravity_offset(plant, believed, kp, q, short_offset), ArgumentError);
  EXPECT_THROW(control::pd_gravity_offset(plant, believed, kp.head(n - 1), q, offset),
               ArgumentError);
  const Model two = load_model(std::string(ELDYN_MODELS_DIR) + "/two_link.urdf");
  EXPECT_THROW(control::pd_gravity_offset(plant, two, kp, q, offset), ArgumentError);
}

}  // namespace
}  // namespace eldyn
