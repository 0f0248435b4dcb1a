// The dynamic parameters and the regressors (parameters.hpp, recursive/regressor.hpp,
// lagrange/regressor.hpp): Y pi against inverse dynamics, the Slotine-Li form against
// M qdd_r + C qd_r + g with the Christoffel C, the momentum and energy regressors against M qd
// and K + P, on both paths, on the bundled models, random trees (prismatic joints, rotors,
// friction) and a model with mimic joints; the columns against the finite differences of tau
// in pi; the parameters' round trip, names and refusals.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <string>

#include "expect.hpp"

namespace {

using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

// reference rates for the Slotine-Li form: some other vectors than the state's
Eigen::VectorXd other(const Eigen::VectorXd& v, double shift) {
  return (v.array() * 0.7 + shift).sin().matrix();
}

void expect_regressors_agree(TestRobot& robot, const State& x, const std::string& at) {
  const eldyn::Model& model = robot.model;
  const Eigen::VectorXd pi = eldyn::parameters(model);
  eldyn::Data data(model), ref(model);
  // inverse dynamics: Y pi = tau on both paths, and the paths agree column by column
  eldyn::recursive::inverse_dynamics(model, ref, x.q, x.qd, x.qdd);
  const double scale = ref.tau.norm() + 1e-3;
  eldyn::recursive::inverse_dynamics_regressor(model, data, x.q, x.qd, x.qdd);
  EXPECT_TRUE(agree(at, "Y pi (recursive) against tau", data.Y * pi, ref.tau, scale, kExact));
  const Eigen::MatrixXd Y_recursive = data.Y;
  eldyn::lagrange::inverse_dynamics_regressor(model, data, x.q, x.qd, x.qdd);
  EXPECT_TRUE(agree(at, "Y pi (lagrange) against tau", data.Y * pi, ref.tau, scale, kExact));
  EXPECT_TRUE(agree(at, "Y (lagrange) against Y (recursive)", data.Y, Y_recursive,
                    Y_recursive.norm(), kExact));
  // Slotine-Li: Y pi = M qdd_r + C(q, qd) qd_r + g + b qd_r + coulomb(qd) + offset
  const Eigen::VectorXd qd_r = other(x.qd, 0.3), qdd_r = other(x.qdd, -0.2);
  eldyn::recursive::coriolis_matrix(model, ref, x.q, x.qd);
  eldyn::crba(model, ref, x.q);
  eldyn::recursive::gravity(model, ref, x.q);
  Eigen::VectorXd expected = ref.M * qdd_r + ref.C * qd_r + ref.g;
  for (int j = 0; j < model.n(); ++j) {
    // the coordinate's friction (models with mimic joints: test_mimic covers their friction)
    if (model.has_mimic_joints()) {
      break;
    }
    const eldyn::Friction& f = model.body(j).friction;
    expected[j] += f.viscous * qd_r[j] + (x.qd[j] > 0 ? f.coulomb_pos : 0.0) +
                   (x.qd[j] < 0 ? f.coulomb_neg : 0.0) + f.offset;
  }
  const double sl_scale = expected.norm() + 1e-3;
  eldyn::recursive::slotine_li_regressor(model, data, x.q, x.qd, qd_r, qdd_r);
  if (!model.has_mimic_joints()) {
    EXPECT_TRUE(agree(at, "Slotine-Li Y pi (recursive)", data.Y * pi, expected, sl_scale, kExact));
  }
  const Eigen::MatrixXd Ysl = data.Y;
  eldyn::lagrange::slotine_li_regressor(model, data, x.q, x.qd, qd_r, qdd_r);
  EXPECT_TRUE(
      agree(at, "Slotine-Li Y (lagrange) against Y (recursive)", data.Y, Ysl, Ysl.norm(), kExact));
  // momentum and energy
  eldyn::recursive::momentum_regressor(model, data, x.q, x.qd);
  const Eigen::VectorXd Mqd = ref.M * x.qd;
  EXPECT_TRUE(
      agree(at, "Y_p pi (recursive) against M qd", data.Y_p * pi, Mqd, Mqd.norm() + 1e-3, kExact));
  const Eigen::MatrixXd Yp = data.Y_p;
  eldyn::lagrange::momentum_regressor(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "Y_p (lagrange) against Y_p (recursive)", data.Y_p, Yp, Yp.norm(), kExact));
  const double E = eldyn::lagrange::kinetic_energy(model, ref, x.q, x.qd) +
                   eldyn::lagrange::potential_energy(model, ref, x.q);
  eldyn::recursive::energy_regressor(model, data, x.q, x.qd);
  const Eigen::VectorXd yE = data.y_E;
  EXPECT_NEAR(yE.dot(pi), E, kExact * (std::abs(E) + yE.cwiseAbs().dot(pi.cwiseAbs())))
      << at << ": y_E pi (recursive) against K + P";
  eldyn::lagrange::energy_regressor(model, data, x.q, x.qd);
  EXPECT_TRUE(agree(at, "y_E (lagrange) against y_E (recursive)", data.y_E, yE, yE.norm(), kExact));
}

TEST(Regressor, ReproducesTheDynamicsOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(2101);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 5, expect_regressors_agree);
}

TEST(Regressor, ReproducesTheDynamicsOnRandomTrees) {
  auto robots = eldyn::testing::random_robots(4401, 40);
  eldyn::testing::for_each_state(robots, 3, expect_regressors_agree);
}

TEST(Regressor, ReproducesTheDynamicsWithMimicJoints) {
  // the Panda with its hand: Y = G^T Y_b, Y pi = G^T tau_b = tau
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 4501, std::mt19937_64(4501)});
  ASSERT_TRUE(robots[0].model.has_mimic_joints());
  eldyn::testing::for_each_state(robots, 10, expect_regressors_agree);
}

TEST(Regressor, ColumnsAreTheDerivativesOfTauInPi) {
  // tau is linear in pi: the central difference along each parameter is exact up to rounding
  auto robots = eldyn::testing::random_robots(4601, 6);
  for (TestRobot& robot : robots) {
    const eldyn::Model& model = robot.model;
    const State x = eldyn::testing::random_state(model, robot.rng);
    eldyn::Data data(model);
    eldyn::recursive::inverse_dynamics_regressor(model, data, x.q, x.qd, x.qdd);
    const Eigen::MatrixXd Y = data.Y;
    const Eigen::VectorXd pi = eldyn::parameters(model);
    for (int p = 0; p < eldyn::num_parameters(model); ++p) {
      // a step that keeps every body physical: 1e-4 of the body's own scale
      const double h = 1e-4 * (std::abs(pi[p]) + 1e-2);
      Eigen::VectorXd up = pi, down = pi;
      up[p] += h;
      down[p] -= h;
      if (p >= eldyn::friction_index(model, 0)) {  // the friction signs stay right
        const int k = (p - eldyn::friction_index(model, 0)) % eldyn::kFrictionParameters;
        if (k == 1) down[p] = std::max(down[p], 0.0), up[p] = down[p] + 2 * h;
        if (k == 2) up[p] = std::min(up[p], 0.0), down[p] = up[p] - 2 * h;
        if (k == 0) down[p] = std::max(down[p], 0.0), up[p] = down[p] + 2 * h;
      }
      if (p >= eldyn::rotor_index(model, 0) && p < eldyn::friction_index(model, 0))
        down[p] = std::max(down[p], 0.0), up[p] = down[p] + 2 * h;
      const eldyn::Model m_up = model.with_parameters(up), m_down = model.with_parameters(down);
      eldyn::Data d_up(m_up), d_down(m_down);
      eldyn::recursive::inverse_dynamics(m_up, d_up, x.q, x.qd, x.qdd);
      eldyn::recursive::inverse_dynamics(m_down, d_down, x.q, x.qd, x.qdd);
      const Eigen::VectorXd fd = (d_up.tau - d_down.tau) / (up[p] - down[p]);
      EXPECT_TRUE(agree(robot.at(0), "column " + eldyn::parameter_names(model)[p], Y.col(p), fd,
                        Y.col(p).norm() + 1.0, 1e-7));
    }
  }
}

TEST(Parameters, RoundTripThroughTheModel) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  const Eigen::VectorXd pi = eldyn::parameters(model);
  ASSERT_EQ(pi.size(), 15 * 7);
  const std::vector<std::string> names = eldyn::parameter_names(model);
  EXPECT_EQ(names[0], "m_" + model.body(0).name);
  EXPECT_EQ(names[4], "Ixx_" + model.body(0).name);
  EXPECT_EQ(names[eldyn::rotor_index(model, 2)], "Ia_" + model.body(2).joint_name);
  EXPECT_EQ(names[eldyn::friction_index(model, 3) + 2], "fcn_" + model.body(3).joint_name);
  EXPECT_DOUBLE_EQ(pi[eldyn::inertial_index(3)], model.body(3).inertia.mass);
  Eigen::VectorXd changed = pi;
  changed *= 1.2;  // scaling every parameter keeps every body physical
  const eldyn::Model scaled = model.with_parameters(changed);
  EXPECT_TRUE(agree("panda", "parameters(with_parameters(pi))", eldyn::parameters(scaled), changed,
                    changed.norm(), kExact));
  EXPECT_NEAR(scaled.body(3).inertia.mass, 1.2 * model.body(3).inertia.mass, 1e-12);
  // the selection picks columns
  const auto sel =
      eldyn::selected_parameters(model, {true, true, eldyn::FrictionParameters::coulomb_viscous});
  EXPECT_EQ(sel.size(), 105u);
  EXPECT_EQ(
      eldyn::selected_parameters(model, {true, false, eldyn::FrictionParameters::viscous}).size(),
      77u);
}

TEST(Parameters, WithParametersRefusesAnInconsistentLink) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  Eigen::VectorXd pi = eldyn::parameters(model);
  Eigen::VectorXd bad = pi;
  bad[eldyn::inertial_index(2) + 4] = -1;  // Ixx < 0
  try {
    (void)model.with_parameters(bad);
    ADD_FAILURE() << "a negative moment of inertia was accepted";
  } catch (const eldyn::ArgumentError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("link '" + model.body(2).name + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("pseudo-inertia"), std::string::npos) << what;
  }
  bad = pi;
  bad[eldyn::inertial_index(0)] = -2;
  EXPECT_THROW((void)model.with_parameters(bad), eldyn::ArgumentError);
  bad = pi;
  bad[eldyn::friction_index(model, 1)] = -0.1;  // a viscous friction that gives energy
  try {
    (void)model.with_parameters(bad);
    ADD_FAILURE() << "a negative viscous friction was accepted";
  } catch (const eldyn::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("joint '" + model.body(1).joint_name + "'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)model.with_parameters(pi.head(10)), eldyn::ArgumentError);
  EXPECT_EQ(eldyn::parse_friction_parameters("coulomb-viscous"),
            eldyn::FrictionParameters::coulomb_viscous);
  EXPECT_THROW(eldyn::parse_friction_parameters("stiction"), eldyn::ArgumentError);
}

TEST(Parameters, WithParametersKeepsWhatTheModelAcceptedInconsistent) {
  // the PUMA 560's published table (allow_nonphysical_inertia): link 1 massless with an inertia
  const eldyn::Model puma = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/puma560.yaml");
  const Eigen::VectorXd pi = eldyn::parameters(puma);
  const eldyn::Model same = puma.with_parameters(pi);
  EXPECT_TRUE(agree("puma560", "pi round trip", eldyn::parameters(same), pi, pi.norm(), kExact));
  eldyn::Data a(puma), b(same);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -1, 1), qd = q.reverse();
  eldyn::rnea(puma, a, q, qd, q);
  eldyn::rnea(same, b, q, qd, q);
  EXPECT_TRUE(agree("puma560", "tau", b.tau, a.tau, a.tau.norm(), kExact));
  // the massless link still cannot get a first moment; a consistent link stays held to it
  Eigen::VectorXd bad = pi;
  bad[eldyn::inertial_index(0) + 1] = 0.1;
  EXPECT_THROW((void)puma.with_parameters(bad), eldyn::ArgumentError);
  int consistent = -1;
  for (int i = 0; i < puma.num_bodies() && consistent < 0; ++i)
    if (eldyn::inertial_consistency_problem(pi.data() + eldyn::inertial_index(i)).empty())
      consistent = i;
  ASSERT_GE(consistent, 0);
  bad = pi;
  bad[eldyn::inertial_index(consistent) + 4] = -1;
  EXPECT_THROW((void)puma.with_parameters(bad), eldyn::ArgumentError);
}

}  // namespace
