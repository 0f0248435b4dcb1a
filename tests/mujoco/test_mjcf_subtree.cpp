// MJCF's root, tips and locked joints (MjcfOptions, --root / --tip / --lock), on the Menagerie
// Panda against MuJoCo: the sub-tree below a root is the lower-right block of M and the rows of
// g and tau of the whole arm with the joints above held at 0; tips drop the fingers as MuJoCo
// without them; a locked master holds its mimic finger; the iiwa 14 cut as its URDF is cut
// gives the same model; free joints are refused naming the root or the tips that load the
// file; and the command-line tool takes the three flags.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <eldyn/eldyn.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "menagerie_by_hand.hpp"
#include "model_error.hpp"
#include "mujoco_oracle.hpp"

namespace {

using eldyn::MjcfOptions;
using eldyn::Model;
using eldyn::testing::agree;
using eldyn::testing::by_hand;
using eldyn::testing::error_of;
using eldyn::testing::expect_same_dynamics;
using eldyn::testing::MuJoCo;
using eldyn::testing::State;

const std::string data = ELDYN_TEST_DATA_DIR;
const std::string panda = data + "/mjcf/menagerie/franka_emika_panda/panda.xml";

MjcfOptions cut(const std::string& root, const std::vector<std::string>& tips,
                const std::map<std::string, double>& locks = {}) {
  MjcfOptions o;
  o.root = root;
  o.tips = tips;
  o.locked_joints = locks;
  return o;
}

bool has_warning(const Model& m, const std::string& w) {
  for (const std::string& x : m.warnings())
    if (x == w) return true;
  return false;
}

// --- the root ---

TEST(MjcfRoot, TheSubTreeIsTheLowerBlockOfTheWholeArm) {
  const Model whole = eldyn::load_mjcf(panda);
  const Model below = eldyn::load_mjcf(panda, cut("link4", {}));
  EXPECT_EQ(below.root_name(), "link4");
  ASSERT_EQ(below.n(), 4);  // joint5 .. joint7, finger_joint2 (finger_joint1 its mimic)
  EXPECT_EQ(below.joint_names(),
            (std::vector<std::string>{"joint5", "joint6", "joint7", "finger_joint2"}));
  EXPECT_TRUE(has_warning(
      below, panda + ": gravity is taken in the frame of the root body 'link4' "
                     "as it is with its joints and those above it ('joint1', "
                     "'joint2', 'joint3', 'joint4') at 0 (lock one to choose its position)"));
  eldyn::Data dw(whole), db(below);
  std::mt19937_64 rng(31);
  for (int k = 0; k < 10; ++k) {
    const State s = eldyn::testing::random_state(whole, rng);
    const std::string at = "state " + std::to_string(k);
    // M of the sub-tree: the block, whatever q1..q4
    eldyn::recursive::mass_matrix(whole, dw, s.q);
    eldyn::recursive::mass_matrix(below, db, s.q.tail(4));
    EXPECT_TRUE(agree(at, "M", db.M, dw.M.bottomRightCorner(4, 4), 1e-9, 1e-13));
    // g and tau: the rows, with joints 1 to 4 at rest at 0
    State upper_still = s;
    upper_still.q.head(4).setZero();
    upper_still.qd.head(4).setZero();
    upper_still.qdd.head(4).setZero();
    eldyn::recursive::gravity(whole, dw, upper_still.q);
    eldyn::recursive::gravity(below, db, s.q.tail(4));
    EXPECT_TRUE(agree(at, "g", db.g, dw.g.tail(4), 1e-9, 1e-13));
    eldyn::recursive::inverse_dynamics(whole, dw, upper_still.q, upper_still.qd, upper_still.qdd);
    eldyn::recursive::inverse_dynamics(below, db, s.q.tail(4), s.qd.tail(4), s.qdd.tail(4));
    EXPECT_TRUE(agree(at, "tau", db.tau, dw.tau.tail(4), 1e-9, 1e-13));
  }
}

TEST(MjcfRoot, LockedJointsAboveTheRootPoseItForGravity) {
  const Model whole = eldyn::load_mjcf(panda);
  const Model below = eldyn::load_mjcf(panda, cut("link3", {}, {{"joint2", 0.7}}));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  q[1] = 0.7;
  q.tail(5) << 0.1, -0.2, 0.3, 0.4, 0.02;
  eldyn::Data dw(whole), db(below);
  eldyn::recursive::gravity(whole, dw, q);
  eldyn::recursive::gravity(below, db, q.tail(5));
  EXPECT_TRUE(agree("joint2 locked", "g", db.g, dw.g.tail(5), 1e-9, 1e-13));
  EXPECT_TRUE(has_warning(below, panda + ": gravity is taken in the frame of the root body 'link3' "
                                         "as it is with its joints and those above it ('joint1', "
                                         "'joint3') at 0 (lock one to choose its position)"));
}

// --- tips ---

TEST(MjcfTips, TheFingersOffThePathAreDroppedAsMuJoCoWithoutThem) {
  const Model arm = eldyn::load_mjcf(panda, cut("", {"hand"}));
  ASSERT_EQ(arm.n(), 7);
  EXPECT_TRUE(arm.mimic_joints().empty());
  EXPECT_TRUE(has_warning(arm, panda + ": the tips drop the sub-tree below joint 'finger_joint1' "
                                       "(body 'left_finger', 0.015 kg)"));
  EXPECT_TRUE(has_warning(arm, panda + ": the tips drop the sub-tree below joint 'finger_joint2' "
                                       "(body 'right_finger', 0.015 kg)"));
  // the tendon that couples the fingers goes with them: no warning about it
  for (const std::string& w : arm.warnings()) EXPECT_EQ(w.find("tendon"), std::string::npos) << w;
  EXPECT_TRUE(has_warning(eldyn::load_mjcf(panda, cut("", {"left_finger"})),
                          panda + ": 1 tendon(s) not modelled by eldyn; ignored"));
  // the hand, welded to link7, rides on joint7
  EXPECT_NEAR(arm.body(6).inertia.mass, 0.735522 + 0.73, 1e-15);
  MuJoCo mj = MuJoCo::from_text(by_hand(panda, {}, {"tendon", "equality", "actuator", "keyframe"},
                                        {"left_finger", "right_finger"}));
  expect_same_dynamics(arm, mj, "panda, tip hand", 1e-12);
}

TEST(MjcfTips, AMimicFingerWhoseMasterIsDroppedMovesOnItsOwn) {
  const Model m = eldyn::load_mjcf(panda, cut("", {"left_finger"}));
  EXPECT_EQ(m.n(), 8);
  EXPECT_TRUE(m.mimic_joints().empty());
  EXPECT_TRUE(has_warning(m, panda + ": joint 'finger_joint1' of body 'left_finger' follows joint "
                                     "'finger_joint2' (an equality), which the selection drops: "
                                     "it moves on its own"));
}

TEST(MjcfTips, RootAndTipTogether) {
  const Model m = eldyn::load_mjcf(panda, cut("link2", {"link5"}));
  EXPECT_EQ(m.joint_names(), (std::vector<std::string>{"joint3", "joint4", "joint5"}));
  // link6 and below hang from link5 through joint6: dropped, 0.73 kg of hand among them
  EXPECT_TRUE(has_warning(m, panda + ": the tips drop the sub-tree below joint 'joint6' (bodies "
                                     "'link6', 'link7', 'hand', 'left_finger', 'right_finger', "
                                     "3.162 kg)"));
}

// --- locks ---

TEST(MjcfLocks, LockingTheMasterHoldsItsMimicAsMuJoCoAtThatPosition) {
  const Model arm = eldyn::load_mjcf(panda, cut("", {}, {{"finger_joint2", 0.02}}));
  ASSERT_EQ(arm.n(), 7);
  EXPECT_TRUE(arm.mimic_joints().empty());
  MuJoCo mj = MuJoCo::from_text(by_hand(panda, {}));
  eldyn::Data data(arm);
  std::mt19937_64 rng(8);
  for (int k = 0; k < 5; ++k) {
    const State s = eldyn::testing::random_state(arm, rng);
    State full{Eigen::VectorXd::Constant(9, 0.02), Eigen::VectorXd::Zero(9),
               Eigen::VectorXd::Zero(9)};
    full.q.head(7) = s.q;
    full.qd.head(7) = s.qd;
    full.qdd.head(7) = s.qdd;
    eldyn::recursive::mass_matrix(arm, data, s.q);
    EXPECT_TRUE(agree("M", "M", data.M, mj.mass_matrix(full.q).topLeftCorner(7, 7), 1e-9, 1e-12));
    eldyn::recursive::inverse_dynamics(arm, data, s.q, s.qd, s.qdd);
    EXPECT_TRUE(agree("tau", "tau", data.tau, mj.inverse_dynamics(full).head(7), 1e-9, 1e-12));
  }
}

// --- the same arm cut as its URDF is cut ---

TEST(MjcfCutAsUrdf, TheIiwaBelowLink2ToLink6LockedAsItsUrdf) {
  const MjcfOptions o = cut("iiwa_link_2", {"iiwa_link_6"}, {{"iiwa_joint_4", 0.4}});
  const Model mjcf = eldyn::load_mjcf(data + "/mjcf/iiwa14.xml", o);
  eldyn::UrdfOptions u;
  u.root = o.root;
  u.tips = o.tips;
  u.locked_joints = o.locked_joints;
  u.gravity = mjcf.gravity();  // the URDF's is given in the root frame
  const Model urdf = eldyn::load_urdf(std::string(ELDYN_MODELS_DIR) + "/iiwa14.urdf", u);
  ASSERT_EQ(mjcf.joint_names(), urdf.joint_names());
  EXPECT_EQ(mjcf.joint_names(),
            (std::vector<std::string>{"iiwa_joint_3", "iiwa_joint_5", "iiwa_joint_6"}));
  for (int i = 0; i < mjcf.n(); ++i) {
    EXPECT_EQ(mjcf.body(i).name, urdf.body(i).name);
    EXPECT_LT((mjcf.body(i).placement.matrix() - urdf.body(i).placement.matrix()).norm(), 1e-15);
    EXPECT_NEAR(mjcf.body(i).inertia.mass, urdf.body(i).inertia.mass, 1e-14);
  }
  eldyn::Data a(mjcf), b(urdf);
  std::mt19937_64 rng(12);
  for (int k = 0; k < 10; ++k) {
    const State s = eldyn::testing::random_state(urdf, rng);
    eldyn::recursive::inverse_dynamics(mjcf, a, s.q, s.qd, s.qdd);
    eldyn::recursive::inverse_dynamics(urdf, b, s.q, s.qd, s.qdd);
    EXPECT_TRUE(agree("iiwa", "tau", a.tau, b.tau, 1e-9, 1e-12));
    eldyn::recursive::mass_matrix(mjcf, a, s.q);
    eldyn::recursive::mass_matrix(urdf, b, s.q);
    EXPECT_TRUE(agree("iiwa", "M", a.M, b.M, 1e-9, 1e-12));
  }
}

// --- what is refused ---

TEST(MjcfCutErrors, UnknownNamesAndATipNotBelowTheRoot) {
  EXPECT_EQ(error_of([] { eldyn::load_mjcf(panda, cut("link9", {})); }),
            panda + ": root body 'link9' does not exist");
  EXPECT_EQ(error_of([] { eldyn::load_mjcf(panda, cut("", {"palm"})); }),
            panda + ": tip body 'palm' does not exist");
  EXPECT_EQ(error_of([] { eldyn::load_mjcf(panda, cut("link5", {"link3"})); }),
            panda + ": tip body 'link3' is not below the root body 'link5'");
}

// A floating base: two legs on a free torso.
const char* kFloating = R"(<mujoco model="biped"><worldbody>
  <body name="torso" pos="0 0 1"><freejoint name="float"/>
    <geom type="box" size="0.1 0.1 0.2" mass="10"/>
    <body name="left" pos="0 0.1 -0.2"><joint name="hip_l" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.04" mass="2"/></body>
    <body name="right" pos="0 -0.1 -0.2"><joint name="hip_r" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.04" mass="2"/></body>
  </body></worldbody></mujoco>)";

TEST(MjcfFreeJoints, AFloatingBaseNamesTheRootThatLoadsIt) {
  MjcfOptions cli;
  cli.build.vocabulary = eldyn::Vocabulary::command_line;
  EXPECT_EQ(error_of([&] { eldyn::load_mjcf_string(kFloating, cli, "biped.xml"); }),
            "biped.xml: joint 'float' of body 'torso' is a free joint (a free-flying base): eldyn "
            "models fixed-base robots; to load the tree below it with its body fixed, make "
            "'torso' the root (--root torso)");
  cli.root = "torso";
  const Model m = eldyn::load_mjcf_string(kFloating, cli, "biped.xml");
  EXPECT_EQ(m.joint_names(), (std::vector<std::string>{"hip_l", "hip_r"}));
  EXPECT_NEAR(m.root_inertia().mass, 10.0, 1e-12);
  EXPECT_LT((m.gravity() - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-15);
  EXPECT_TRUE(m.warnings().empty());  // the free joint is where the file places it
}

TEST(MjcfFreeJoints, AFreeBodyBesideTheRobotNamesTheTipsThatLeaveItOut) {
  const std::string scene = R"(<mujoco><worldbody>
    <body name="arm"><joint name="j1"/><geom size="0.1" mass="1" pos="0.2 0 0"/>
      <body name="a" pos="0.4 0 0"><joint name="j2"/><geom size="0.1" mass="1"/></body>
      <body name="b" pos="0 0.4 0"><joint name="j3"/><geom size="0.1" mass="1"/></body></body>
    <body name="cube" pos="1 0 0"><freejoint/><geom type="box" size="0.02 0.02 0.02"/></body>
  </worldbody></mujoco>)";
  MjcfOptions cli;
  cli.build.vocabulary = eldyn::Vocabulary::command_line;
  EXPECT_EQ(error_of([&] { eldyn::load_mjcf_string(scene, cli, "scene.xml"); }),
            "scene.xml: joint 3 (unnamed) of body 'cube' is a free joint (a free-flying body "
            "beside the robot): eldyn models fixed-base robots; to leave it out, keep the robot "
            "from its root to its tips (--tip a --tip b)");
  cli.tips = {"a", "b"};
  const Model m = eldyn::load_mjcf_string(scene, cli, "scene.xml");
  EXPECT_EQ(m.n(), 3);
  EXPECT_EQ(m.warnings()[0],
            "scene.xml: the tips drop the sub-tree below joint 'joint3' (body "
            "'cube', 0.064 kg)");
}

TEST(MjcfFreeJoints, BesideAFloatingRobotTheTipsLeaveOutItsBaseAndTheRootIsTheOtherWay) {
  // honi_robot's scene: a fixed arm, a mobile base on a free joint, loose items; the tips named
  // are the fixed arm's only (tips below the free base would not be below the world's root)
  const std::string scene = R"(<mujoco><worldbody>
    <body name="item" pos="1 0 0"><freejoint/><geom type="box" size="0.02 0.02 0.02"/></body>
    <body name="arm"><joint name="j1"/><geom size="0.1" mass="1" pos="0.2 0 0"/>
      <body name="hand" pos="0.4 0 0"><joint name="j2"/><geom size="0.1" mass="1"/></body></body>
    <body name="base" pos="0 2 0.2"><freejoint/><geom size="0.1" mass="5"/>
      <body name="wheel" pos="0.2 0 0"><joint name="w"/><geom size="0.1" mass="1"/></body></body>
  </worldbody></mujoco>)";
  MjcfOptions cli;
  cli.build.vocabulary = eldyn::Vocabulary::command_line;
  EXPECT_EQ(error_of([&] { eldyn::load_mjcf_string(scene, cli, "scene.xml"); }),
            "scene.xml: joint 0 (unnamed) of body 'item' is a free joint (a free-flying body "
            "beside the robot): eldyn models fixed-base robots; to leave it out, keep the robot "
            "from its root to its tips (--tip hand); or load the free-flying robot with its base "
            "'base' fixed (--root base)");
  cli.tips = {"hand"};
  EXPECT_EQ(eldyn::load_mjcf_string(scene, cli, "scene.xml").joint_names(),
            (std::vector<std::string>{"j1", "j2"}));
  cli.tips.clear();
  cli.root = "base";
  EXPECT_EQ(eldyn::load_mjcf_string(scene, cli, "scene.xml").joint_names(),
            (std::vector<std::string>{"w"}));
}

TEST(MjcfFreeJoints, ARigidBodyAloneIsNotSentToARoot) {
  // bitcraze_crazyflie_2, skydio_x2: a drone, one free body without joints
  const std::string drone = R"(<mujoco><worldbody>
    <body name="x2" pos="0 0 0.3"><freejoint/><geom size="0.1" mass="1"/></body>
  </worldbody></mujoco>)";
  MjcfOptions cli;
  cli.build.vocabulary = eldyn::Vocabulary::command_line;
  EXPECT_EQ(error_of([&] { eldyn::load_mjcf_string(drone, cli, "x2.xml"); }),
            "x2.xml: joint 0 (unnamed) of body 'x2' is a free joint (a free-flying body), and no "
            "body of the file has a hinge or a slide joint: a rigid body, with no joint "
            "dynamics to compute");
}

TEST(MjcfFreeJoints, AFreeJointCannotBeLocked) {
  MjcfOptions o;
  o.root = "torso";
  o.locked_joints = {{"float", 0.0}};
  EXPECT_EQ(error_of([&] { eldyn::load_mjcf_string(kFloating, o, "biped.xml"); }),
            "biped.xml: locked joint 'float' is a free joint: only hinge and slide joints can be "
            "locked");
}

// --- the command-line tool ---

class MjcfCutCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(ELDYN_CLI).empty()) GTEST_SKIP() << "the eldyn tool is not built";
  }
};

TEST_F(MjcfCutCli, InfoAndCheckOnTheMenageriePandaWithRootTipAndLock) {
  using eldyn::testing::cli::run;
  const auto info = run({"info", panda});
  EXPECT_EQ(info.code, 0) << info.err;
  const auto check = run({"check", panda, "--samples", "5"});
  EXPECT_EQ(check.code, 0) << check.out << check.err;
  const auto sub = run({"info", panda, "--root", "link3", "--tip", "hand", "--lock", "joint5=0.3"});
  EXPECT_EQ(sub.code, 0) << sub.err;
  EXPECT_NE(sub.out.find("root:        link3"), std::string::npos) << sub.out;
  EXPECT_NE(sub.out.find("n:           3\n"), std::string::npos) << sub.out;
  const auto checked = run({"check", panda, "--root", "link3", "--tip", "hand", "--samples", "5"});
  EXPECT_EQ(checked.code, 0) << checked.out << checked.err;
  // a wrong name: one line, a non-zero exit
  const auto wrong = run({"info", panda, "--tip", "palm"});
  EXPECT_NE(wrong.code, 0);
  EXPECT_EQ(wrong.err, "error: " + panda + ": tip body 'palm' does not exist\n");
}

}  // namespace
