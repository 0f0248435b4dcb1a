// Mimic joints: the reduced model (coordinates = the independent joints) against the full model
// with the mimic relation q_bodies = G q + b applied by hand in the test, on both paths; the
// identities of the reduced model; the loader's mimic handling and its messages.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <functional>
#include <random>
#include <string>

#include "model_error.hpp"
#include "random_robot.hpp"

namespace {

using eldyn::Data;
using eldyn::Model;
using eldyn::testing::relative_error;

// A random tree with random mimic joints, built twice: with the mimic relations (the reduced
// model) and without (the full model), with the G and b the test derives by hand.
struct MimicRobot {
  Model reduced, full;
  Eigen::MatrixXd G;  // nb x n
  Eigen::VectorXd b;  // nb
};

MimicRobot random_mimic_robot(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const int nb = 3 + static_cast<int>(U(rng) * 6);
  std::vector<eldyn::LinkSpec> links;
  // master[j]: the joint j mimics (-1: independent), multiplier, offset
  std::vector<int> master(static_cast<size_t>(nb), -1);
  std::vector<double> mult(static_cast<size_t>(nb), 1), off(static_cast<size_t>(nb), 0);
  for (int j = 0; j < nb; ++j) {
    eldyn::LinkSpec l;
    l.name = eldyn::testing::numbered("l", j);
    l.parent = j == 0 ? "world" : links[static_cast<size_t>(U(rng) * j)].name;
    l.joint.name = eldyn::testing::numbered("j", j);
    l.joint.type = U(rng) < 0.25 ? eldyn::JointKind::prismatic : eldyn::JointKind::revolute;
    l.joint.placement = eldyn::testing::random_pose(rng);
    l.joint.axis = eldyn::testing::random_vector(rng, 1).normalized();
    l.joint.rotor_inertia = 0.1 * U(rng);
    l.joint.friction = {U(rng), 0.3 * U(rng), -0.3 * U(rng), 0};
    l.inertia = eldyn::testing::random_inertia(rng);
    // a mimic of any other joint (after the first), chains allowed, no cycles: masters come
    // from the joints before (earlier in the file) or after with a lower index in this draw
    if (j > 0 && U(rng) < 0.4) {
      master[static_cast<size_t>(j)] = static_cast<int>(U(rng) * j);
      mult[static_cast<size_t>(j)] = 2 * U(rng) - 1 + (U(rng) < 0.5 ? 1 : -1);
      off[static_cast<size_t>(j)] = U(rng) - 0.5;
    }
    links.push_back(l);
  }
  eldyn::ModelBuilder full("full", "world"), reduced("reduced", "world");
  const Eigen::Vector3d g0 = eldyn::testing::random_vector(rng, 10);
  full.set_gravity(g0);
  reduced.set_gravity(g0);
  for (int j = 0; j < nb; ++j) {
    full.add_link(links[static_cast<size_t>(j)]);
    eldyn::LinkSpec l = links[static_cast<size_t>(j)];
    if (master[static_cast<size_t>(j)] >= 0) {
      l.joint.mimic = eldyn::testing::numbered("j", master[static_cast<size_t>(j)]);
      l.joint.mimic_multiplier = mult[static_cast<size_t>(j)];
      l.joint.mimic_offset = off[static_cast<size_t>(j)];
    }
    reduced.add_link(l);
  }
  MimicRobot r{reduced.build(), full.build(), {}, {}};
  // G and b by hand: coordinates are the independent joints in body order (the builder keeps
  // the link order here: every parent comes before its child); chains resolved in index order
  const std::vector<std::string> body_joints = [&] {
    std::vector<std::string> v;
    for (const eldyn::Body& body : r.full.bodies()) v.push_back(body.joint_name);
    return v;
  }();
  auto body_of = [&](int j) {
    return static_cast<int>(
        std::find(body_joints.begin(), body_joints.end(), eldyn::testing::numbered("j", j)) -
        body_joints.begin());
  };
  std::vector<int> coordinate(static_cast<size_t>(nb), -1);
  int n = 0;
  for (int a = 0; a < nb; ++a) {  // body order
    const int j = std::stoi(body_joints[static_cast<size_t>(a)].substr(1));
    if (master[static_cast<size_t>(j)] < 0) coordinate[static_cast<size_t>(j)] = n++;
  }
  r.G = Eigen::MatrixXd::Zero(nb, n);
  r.b = Eigen::VectorXd::Zero(nb);
  // q_j = mult q_master + off, the master's row already known (index order)
  std::vector<Eigen::RowVectorXd> row(static_cast<size_t>(nb));
  std::vector<double> offset(static_cast<size_t>(nb), 0);
  for (int j = 0; j < nb; ++j) {
    const size_t s = static_cast<size_t>(j);
    row[s] = Eigen::RowVectorXd::Zero(n);
    if (master[s] < 0) {
      row[s][coordinate[s]] = 1;
    } else {
      row[s] = mult[s] * row[static_cast<size_t>(master[s])];
      offset[s] = mult[s] * offset[static_cast<size_t>(master[s])] + off[s];
    }
    r.G.row(body_of(j)) = row[s];
    r.b[body_of(j)] = offset[s];
  }
  return r;
}

// c_red[k](i, j) = sum G_ai G_bj G_ck c_full[c](a, b)
std::vector<Eigen::MatrixXd> reduce_tensor(const std::vector<Eigen::MatrixXd>& T,
                                           const Eigen::MatrixXd& G) {
  const Eigen::Index n = G.cols();
  std::vector<Eigen::MatrixXd> out(static_cast<size_t>(n), Eigen::MatrixXd::Zero(n, n));
  for (Eigen::Index k = 0; k < n; ++k)
    for (size_t c = 0; c < T.size(); ++c)
      out[static_cast<size_t>(k)] += G(static_cast<Eigen::Index>(c), k) * G.transpose() * T[c] * G;
  return out;
}

constexpr double kTol = 1e-12;

class MimicRandom : public ::testing::TestWithParam<int> {};

TEST_P(MimicRandom, ReducedModelEqualsTheFullModelWithGAppliedByHand) {
  const MimicRobot r = random_mimic_robot(static_cast<std::uint64_t>(GetParam()));
  const Model& m = r.reduced;
  ASSERT_EQ(m.num_bodies(), r.full.n());
  ASSERT_EQ(m.n(), r.G.cols());
  EXPECT_EQ(m.has_mimic_joints(), m.n() < m.num_bodies());
  EXPECT_LT(relative_error(m.coordinate_map(), r.G), 1e-15);
  EXPECT_LT(relative_error(m.coordinate_offset(), r.b), 1e-15);
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()) + 1000);
  Data d(m), df(r.full);
  const Eigen::MatrixXd& G = r.G;
  for (int sample = 0; sample < 3; ++sample) {
    const eldyn::testing::State s = eldyn::testing::random_state(m, rng);
    const Eigen::VectorXd qf = G * s.q + r.b, qdf = G * s.qd, qddf = G * s.qdd;
    // the full model's quantities at the expanded state
    eldyn::recursive::inverse_dynamics(r.full, df, qf, qdf, qddf);
    const Eigen::VectorXd tau_full = df.tau;
    eldyn::lagrange::compute_all(r.full, df, qf, qdf);
    const Eigen::MatrixXd M_red = G.transpose() * df.M * G, C_red = G.transpose() * df.C * G;
    const Eigen::VectorXd g_red = G.transpose() * df.g, tauf_red = G.transpose() * df.tau_f;
    const std::vector<Eigen::MatrixXd> c_red = reduce_tensor(df.christoffel, G);
    const std::vector<Eigen::MatrixXd> dM_red = reduce_tensor(df.dM, G);
    // recursive path
    eldyn::recursive::inverse_dynamics(m, d, s.q, s.qd, s.qdd);
    EXPECT_LT(relative_error(d.tau, G.transpose() * tau_full), kTol);
    eldyn::recursive::mass_matrix(m, d, s.q);
    EXPECT_LT(relative_error(d.M, M_red), kTol);
    eldyn::recursive::gravity(m, d, s.q);
    EXPECT_LT(relative_error(d.g, g_red), kTol);
    eldyn::recursive::coriolis_matrix(m, d, s.q, s.qd);
    EXPECT_LT(relative_error(d.C, C_red), kTol);
    eldyn::recursive::coriolis_forces(m, d, s.q, s.qd);
    EXPECT_LT(relative_error(d.Cqd, C_red * s.qd), kTol);
    eldyn::recursive::coriolis_transpose_forces(m, d, s.q, s.qd);
    EXPECT_LT(relative_error(d.CTqd, C_red.transpose() * s.qd), kTol);
    eldyn::recursive::christoffel(m, d, s.q);
    for (int k = 0; k < m.n(); ++k)
      EXPECT_LT(relative_error(d.christoffel[static_cast<size_t>(k)], c_red[static_cast<size_t>(k)],
                               1e-9),
                kTol);
    // forward dynamics and M^-1: solves with the reduced M
    eldyn::recursive::inverse_dynamics(m, d, s.q, s.qd, s.qdd);
    const Eigen::VectorXd tau = d.tau;
    eldyn::recursive::forward_dynamics(m, d, s.q, s.qd, tau);
    EXPECT_LT(relative_error(d.qdd, s.qdd), 1e-10);
    eldyn::recursive::mass_matrix_inverse(m, d, s.q);
    EXPECT_LT(relative_error(d.Minv * M_red, Eigen::MatrixXd::Identity(m.n(), m.n())), 1e-10);
    // textbook path
    eldyn::lagrange::compute_all(m, d, s.q, s.qd);
    EXPECT_LT(relative_error(d.M, M_red), kTol);
    EXPECT_LT(relative_error(d.C, C_red), kTol);
    EXPECT_LT(relative_error(d.g, g_red), kTol);
    EXPECT_LT(relative_error(d.tau_f, tauf_red), kTol);
    EXPECT_LT(relative_error(d.Mdot, G.transpose() * df.Mdot * G), kTol);
    for (int k = 0; k < m.n(); ++k) {
      EXPECT_LT(relative_error(d.dM[static_cast<size_t>(k)], dM_red[static_cast<size_t>(k)], 1e-9),
                kTol);
      EXPECT_LT(relative_error(d.christoffel[static_cast<size_t>(k)], c_red[static_cast<size_t>(k)],
                               1e-9),
                kTol);
    }
    eldyn::lagrange::inverse_dynamics(m, d, s.q, s.qd, s.qdd);
    EXPECT_LT(relative_error(d.tau, M_red * s.qdd + C_red * s.qd + g_red + tauf_red), kTol);
    const Eigen::VectorXd tau_l = d.tau;
    eldyn::lagrange::forward_dynamics(m, d, s.q, s.qd, tau_l);
    EXPECT_LT(relative_error(d.qdd, s.qdd), 1e-10);
    // energies: the full model's at the expanded state
    EXPECT_NEAR(eldyn::lagrange::kinetic_energy(m, d, s.q, s.qd),
                eldyn::lagrange::kinetic_energy(r.full, df, qf, qdf), 1e-12);
    EXPECT_NEAR(eldyn::lagrange::potential_energy(m, d, s.q),
                eldyn::lagrange::potential_energy(r.full, df, qf), 1e-12);
    // Jacobians: J = J_full G, on every frame; the recursive link Jacobians
    eldyn::Matrix6X J(6, m.n()), Jf(6, r.full.n()), Jd(6, m.n()), Jdf(6, r.full.n());
    for (int f = 1; f < static_cast<int>(m.frames().size()); ++f) {
      eldyn::frame_jacobian(m, d, s.q, f, J);
      eldyn::frame_jacobian(r.full, df, qf, f, Jf);
      EXPECT_LT(relative_error(J, Jf * G), kTol) << "frame " << f;
    }
    const int last = m.num_bodies() - 1;
    const Eigen::Vector3d p(0.1, -0.2, 0.3);
    eldyn::point_jacobian_dot(m, d, s.q, s.qd, last, p, Jd);
    eldyn::point_jacobian_dot(r.full, df, qf, qdf, last, p, Jdf);
    EXPECT_LT(relative_error(Jd, Jdf * G), kTol);
    // dJ/dq_k against Jdot = sum_k dJ/dq_k qd_k
    eldyn::Matrix6X sum = eldyn::Matrix6X::Zero(6, m.n()), dJ(6, m.n());
    for (int k = 0; k < m.n(); ++k) {
      eldyn::point_jacobian_derivative(m, d, s.q, last, p, k, dJ);
      sum += dJ * s.qd[k];
    }
    EXPECT_LT(relative_error(sum, Jd), kTol);
    eldyn::recursive::point_jacobian(m, d, s.q, last, p, J);
    eldyn::point_jacobian(r.full, df, qf, last, p, Jf);
    EXPECT_LT(relative_error(J, Jf * G), kTol);
    // friction: each joint at its own rate
    Eigen::VectorXd tf(m.n()), tff(r.full.n());
    eldyn::friction_torque(m, s.qd, tf);
    eldyn::friction_torque(r.full, qdf, tff);
    EXPECT_LT(relative_error(tf, G.transpose() * tff), kTol);
  }
}

TEST_P(MimicRandom, IdentitiesHoldOnBothPaths) {
  const MimicRobot r = random_mimic_robot(static_cast<std::uint64_t>(GetParam()));
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()) + 2000);
  Data d(r.reduced);
  for (int sample = 0; sample < 3; ++sample) {
    const eldyn::testing::State s = eldyn::testing::random_state(r.reduced, rng);
    const auto& props = eldyn::identities::properties();
    for (auto path : {eldyn::identities::Path::recursive, eldyn::identities::Path::lagrange}) {
      const std::vector<eldyn::identities::Measurement> mm =
          eldyn::identities::measure(props, r.reduced, d, s, path);
      for (size_t i = 0; i < props.size(); ++i)
        EXPECT_TRUE(eldyn::identities::passes(props[i], mm[i]))
            << props[i].name << " on the " << eldyn::identities::to_string(path)
            << " path: " << mm[i].error << " > " << mm[i].tolerance << " (seed " << GetParam()
            << ", sample " << sample << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, MimicRandom, ::testing::Range(1, 13));

// --- the loader ---

const std::string urdfs = std::string(ELDYN_TEST_DATA_DIR) + "/urdf";

// A three-link chain j1, j2 with a gripper: finger_a (prismatic, actuated) and finger_b, which
// mimics it; `mimic` is finger_b's <mimic> element (or anything else in its place).
std::string gripper_urdf(const std::string& mimic, const std::string& extra = "") {
  const std::string inertial =
      R"(<inertial><mass value="0.5"/><origin xyz="0.01 0.02 0.03"/>)"
      R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/></inertial>)";
  return R"(<robot name="gripper"><link name="base"/>)"
         R"(<link name="a">)" +
         inertial + R"(</link><link name="b">)" + inertial + R"(</link><link name="fa">)" +
         inertial + R"(</link><link name="fb">)" + inertial +
         R"(</link>)"
         R"(<joint name="j1" type="revolute"><parent link="base"/><child link="a"/>)"
         R"(<axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>)"
         R"(<joint name="j2" type="revolute"><parent link="a"/><child link="b"/>)"
         R"(<origin xyz="0.3 0 0" rpy="1.5708 0 0"/><axis xyz="0 0 1"/>)"
         R"(<limit lower="-2" upper="2" effort="10" velocity="1"/></joint>)"
         R"(<joint name="finger_a" type="prismatic"><parent link="b"/><child link="fa"/>)"
         R"(<origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>)"
         R"(<limit lower="0" upper="0.04" effort="10" velocity="1"/>)"
         R"(<dynamics damping="0.2" friction="0.1"/></joint>)"
         R"(<joint name="finger_b" type="prismatic"><parent link="b"/><child link="fb"/>)"
         R"(<origin xyz="0.1 0 0"/><axis xyz="0 -1 0"/>)"
         R"(<limit lower="0" upper="0.04" effort="10" velocity="1"/>)"
         R"(<dynamics damping="0.2" friction="0.1"/>)" +
         mimic + R"(</joint>)" + extra + R"(</robot>)";
}

using eldyn::testing::error_of;

TEST(MimicUrdf, GripperHasThreeCoordinatesAndFollowsTheMultiplier) {
  const Model m = eldyn::load_urdf_string(
      gripper_urdf(R"(<mimic joint="finger_a" multiplier="0.5" offset="0.01"/>)"), {}, "g.urdf");
  ASSERT_EQ(m.n(), 3);
  ASSERT_EQ(m.num_bodies(), 4);
  EXPECT_EQ(m.joint_names(), (std::vector<std::string>{"j1", "j2", "finger_a"}));
  ASSERT_EQ(m.mimic_joints().size(), 1u);
  const eldyn::Mimic& mm = m.mimic_joints()[0];
  EXPECT_EQ(mm.joint, "finger_b");
  EXPECT_EQ(mm.master, "finger_a");
  EXPECT_EQ(mm.multiplier, 0.5);
  EXPECT_EQ(mm.offset, 0.01);
  EXPECT_EQ(mm.coordinate, 2);
  // the finger's frame moves by 0.5 q + 0.01 along -y of its joint frame
  Data d(m);
  const Eigen::Vector3d q(0.3, -0.4, 0.02);
  const eldyn::Pose X = eldyn::frame_pose(m, d, q, m.frame_index("fb"));
  const eldyn::Pose Xa = eldyn::frame_pose(m, d, q, m.frame_index("fa"));
  // both fingers start at the same origin: they are 0.02 + (0.5 0.02 + 0.01) apart along y_b
  EXPECT_NEAR((X.translation() - Xa.translation()).norm(), 0.02 + 0.02, 1e-15);
  EXPECT_THROW(m.joint_index("finger_b"), eldyn::ArgumentError);
  EXPECT_EQ(m.joint_index("finger_a"), 2);
}

TEST(MimicUrdf, LockingTheMasterLocksTheMimic) {
  eldyn::UrdfOptions o;
  o.locked_joints = {{"finger_a", 0.02}};
  const Model m = eldyn::load_urdf_string(
      gripper_urdf(R"(<mimic joint="finger_a" multiplier="2" offset="0"/>)"), o, "g.urdf");
  EXPECT_EQ(m.n(), 2);
  EXPECT_FALSE(m.has_mimic_joints());
  Data d(m);
  const Eigen::Vector2d q(0.3, -0.4);
  const Eigen::Vector3d gap = eldyn::frame_pose(m, d, q, m.frame_index("fb")).translation() -
                              eldyn::frame_pose(m, d, q, m.frame_index("fa")).translation();
  EXPECT_NEAR(gap.norm(), 0.02 + 0.04, 1e-15);
}

TEST(MimicUrdf, ChainsOfMimicsAreMultipliedOut) {
  // finger_b mimics finger_a, a third finger mimics finger_b: q_c = 3 (0.5 q + 0.01) - 0.02
  const std::string third =
      R"(<link name="fc"><inertial><mass value="0.2"/>)"
      R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)"
      R"(<joint name="finger_c" type="prismatic"><parent link="b"/><child link="fc"/>)"
      R"(<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>)"
      R"(<mimic joint="finger_b" multiplier="3" offset="-0.02"/></joint>)";
  const Model m = eldyn::load_urdf_string(
      gripper_urdf(R"(<mimic joint="finger_a" multiplier="0.5" offset="0.01"/>)", third), {},
      "g.urdf");
  ASSERT_EQ(m.n(), 3);
  ASSERT_EQ(m.mimic_joints().size(), 2u);
  const eldyn::Mimic& c = m.mimic_joints()[1];
  EXPECT_EQ(c.joint, "finger_c");
  EXPECT_EQ(c.master, "finger_b");
  EXPECT_EQ(c.coordinate, 2);
  EXPECT_DOUBLE_EQ(c.gain, 1.5);
  EXPECT_DOUBLE_EQ(c.total_offset, 3 * 0.01 - 0.02);
}

TEST(MimicUrdf, EveryUnresolvableMimicIsNamedAtOnce) {
  const std::string more =
      R"(<link name="x"><inertial><mass value="0.2"/>)"
      R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)"
      R"(<joint name="weld" type="fixed"><parent link="b"/><child link="x"/></joint>)"
      R"(<link name="y"><inertial><mass value="0.2"/>)"
      R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)"
      R"(<joint name="finger_c" type="prismatic"><parent link="x"/><child link="y"/>)"
      R"(<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>)"
      R"(<mimic joint="weld"/></joint>)";
  const std::string msg = error_of([&] {
    eldyn::load_urdf_string(gripper_urdf(R"(<mimic joint="nowhere"/>)", more), {}, "g.urdf");
  });
  EXPECT_EQ(msg,
            "g.urdf: joint 'finger_b': mimics 'nowhere', which is not a joint of the model "
            "(missing, or dropped by the root or the tips)\n"
            "g.urdf: joint 'finger_c': mimics 'weld', which is a fixed joint");
}

TEST(MimicUrdf, ACycleOfMimicsIsAnError) {
  const std::string msg = error_of([&] {
    std::string xml = gripper_urdf(R"(<mimic joint="finger_a"/>)");
    // finger_a mimics finger_b back
    xml.replace(xml.find(R"(<dynamics damping="0.2" friction="0.1"/></joint>)"),
                std::string(R"(<dynamics damping="0.2" friction="0.1"/></joint>)").size(),
                R"(<dynamics damping="0.2" friction="0.1"/><mimic joint="finger_b"/></joint>)");
    eldyn::load_urdf_string(xml, {}, "g.urdf");
  });
  EXPECT_NE(msg.find("g.urdf: joint 'finger_a': mimics 'finger_b', and the chain of mimic joints "
                     "'finger_a', 'finger_b' closes on itself: none of them is a coordinate"),
            std::string::npos)
      << msg;
}

TEST(MimicUrdf, PandaWithHandHasEightCoordinates) {
  const Model m = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf");
  EXPECT_EQ(m.n(), 8);
  EXPECT_EQ(m.num_bodies(), 9);
  ASSERT_EQ(m.mimic_joints().size(), 1u);
  EXPECT_EQ(m.mimic_joints()[0].joint, "panda_finger_joint2");
  EXPECT_EQ(m.mimic_joints()[0].master, "panda_finger_joint1");
  // the same robot with both fingers locked: the arm's M block at fingers closed
  eldyn::UrdfOptions o;
  o.locked_joints = {{"panda_finger_joint1", 0.0}};
  const Model arm = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf", o);
  EXPECT_EQ(arm.n(), 7);
  Data d(m), da(arm);
  Eigen::VectorXd q(8);
  q << 0.1, -0.3, 0.2, -1.8, 0.1, 1.5, 0.4, 0.0;
  eldyn::recursive::mass_matrix(m, d, q);
  eldyn::recursive::mass_matrix(arm, da, q.head(7));
  EXPECT_LT(relative_error(d.M.topLeftCorner(7, 7), da.M), 1e-14);
}

TEST(MimicUrdf, TheFullModelHasEveryJoint) {
  const Model m = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf");
  EXPECT_TRUE(m.has_mimic_joints());
  EXPECT_EQ(m.full_model().n(), 9);
  EXPECT_FALSE(m.full_model().has_mimic_joints());
}

}  // namespace

namespace {

// The energy of the unactuated, frictionless gripper arm is conserved by RK45 on the reduced
// model: the mimic finger's kinetic and potential energy are in E, its dynamics in qdd.
TEST(MimicSimulation, EnergyIsConservedOnThePandaWithItsMimicFinger) {
  const Model m = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf");
  eldyn::simulation::Options o;
  o.integrator = eldyn::simulation::Integrator::rk45;
  o.dt = 0.01;
  o.duration = 2;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.friction = false;
  o.position_limits = eldyn::simulation::LimitMode::ignore;
  eldyn::simulation::Simulator sim(m, o);
  Eigen::VectorXd q0(8), qd0(8);
  q0 << 0.1, -0.3, 0.2, -1.8, 0.1, 1.5, 0.4, 0.02;
  qd0 << 0.5, -0.4, 0.3, 0.2, -0.6, 0.4, 0.8, 0.05;
  double E0 = 0, drift = 0, scale = 0;
  sim.run(q0, qd0, [&](const eldyn::simulation::Sample& s) {
    if (s.t == 0) E0 = s.energy;
    drift = std::max(drift, std::abs(s.energy - E0));
    scale = std::max({scale, std::abs(E0), s.kinetic_energy});
  });
  EXPECT_LT(drift / scale, 1e-8);
}

}  // namespace
