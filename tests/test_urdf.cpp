// The URDF loader: structure of real robots, lumping of fixed joints, root/tip selection,
// locked joints, and one test per kind of bad input with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <functional>
#include <initializer_list>
#include <string>

#include "model_error.hpp"

namespace {

const std::string models = ELDYN_MODELS_DIR;
const std::string urdfs = std::string(ELDYN_TEST_DATA_DIR) + "/urdf";
const std::string bad = std::string(ELDYN_TEST_DATA_DIR) + "/bad";

double total_mass(const eldyn::Model& model) {
  double m = 0;
  for (const eldyn::Body& b : model.bodies()) m += b.inertia.mass;
  return m;
}

using eldyn::testing::error_of;

void expect_contains(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

// --- small robots written inline ---

std::string inertial(const std::string& mass, const std::string& tensor,
                     const std::string& origin = "0.1 0 0") {
  return "<inertial><origin xyz=\"" + origin + "\"/><mass value=\"" + mass + "\"/><inertia " +
         tensor + "/></inertial>";
}

const std::string unit_tensor = R"(ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01")";

std::string link(const std::string& name, const std::string& body = inertial("1", unit_tensor)) {
  return "<link name=\"" + name + "\">" + body + "</link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "<axis xyz=\"0 0 1\"/>") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + extra + "</joint>";
}

std::string robot(const std::string& body) {
  return "<robot name=\"r\">" + body + "</robot>";
}

// a -j(continuous)-> b with b given
std::string one_joint(const std::string& b_body, const std::string& extra = "<axis xyz=\"0 0 1\"/>",
                      const std::string& type = "continuous") {
  return robot(link("a", "") + joint("j", type, "a", "b", extra) + link("b", b_body));
}

eldyn::Model load(const std::string& xml, const eldyn::UrdfOptions& options = {}) {
  return eldyn::load_urdf_string(xml, options, "test.urdf");
}

// --- real robots ---

TEST(UrdfPanda, SevenJointsInOrderWithLimitsAndDamping) {
  const eldyn::Model model = eldyn::load_urdf(models + "/panda.urdf");
  ASSERT_EQ(model.n(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model.body(i).joint_name, "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(model.body(i).name, "panda_link" + std::to_string(i + 1));
    EXPECT_EQ(model.body(i).joint_type, eldyn::JointType::revolute);
    EXPECT_EQ(model.parent(i), i - 1);
    // <dynamics damping="0.003" friction="0.0"/>
    EXPECT_DOUBLE_EQ(model.body(i).friction.viscous, 0.003);
    EXPECT_DOUBLE_EQ(model.body(i).friction.coulomb_pos, 0.0);
  }
  const eldyn::JointLimits& l4 = model.body(3).limits;
  EXPECT_TRUE(l4.has_position);
  EXPECT_DOUBLE_EQ(l4.lower, -3.0718);
  EXPECT_DOUBLE_EQ(l4.upper, -0.0698);
  EXPECT_DOUBLE_EQ(l4.velocity, 2.175);
  EXPECT_DOUBLE_EQ(l4.effort, 87.0);
  EXPECT_EQ(model.name(), "panda_arm");
  EXPECT_EQ(model.source(), models + "/panda.urdf");
  EXPECT_EQ(model.convention(), "URDF");
  EXPECT_EQ(model.root_name(), "panda_link0");
  EXPECT_TRUE(model.warnings().empty());
  // the massless flange is a frame on link 7
  EXPECT_EQ(model.frames()[static_cast<size_t>(model.frame_index("panda_link8"))].body, 6);
}

TEST(UrdfPr2, PrismaticTorsoLumpedUpperArmContinuousForearm) {
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/pr2_arm.urdf");
  ASSERT_EQ(model.n(), 8);
  EXPECT_EQ(model.body(0).joint_name, "torso_lift_joint");
  EXPECT_EQ(model.body(0).joint_type, eldyn::JointType::prismatic);
  EXPECT_DOUBLE_EQ(model.body(0).limits.upper, 0.31);
  EXPECT_DOUBLE_EQ(model.body(0).friction.viscous, 20000.0);
  // fixed r_upper_arm_joint: the 6 kg upper arm rides on the 0.1 kg roll link
  const int roll = model.joint_index("r_upper_arm_roll_joint");
  EXPECT_EQ(model.frames()[static_cast<size_t>(model.frame_index("r_upper_arm_link"))].body, roll);
  EXPECT_NEAR(model.body(roll).inertia.mass, 0.1 + 6.01769, 1e-12);
  // every link below base_link (192.803978 kg in the file, 116 kg of it the base)
  EXPECT_NEAR(total_mass(model), 192.803978 - 116.0, 1e-9);
  // continuous: velocity and effort kept, no position limits
  const eldyn::JointLimits& fr = model.body(model.joint_index("r_forearm_roll_joint")).limits;
  EXPECT_FALSE(fr.has_position);
  EXPECT_TRUE(std::isinf(fr.lower) && std::isinf(fr.upper));
  EXPECT_DOUBLE_EQ(fr.velocity, 3.6);
  EXPECT_DOUBLE_EQ(fr.effort, 30.0);
}

TEST(UrdfPandaHand, FingersLockedGiveSevenJointsWithTheHandMass) {
  eldyn::UrdfOptions opt;
  opt.locked_joints = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf", opt);
  ASSERT_EQ(model.n(), 7);
  // link 7 + flange (0) + hand 0.73 + tcp (0) + two fingers 0.015
  EXPECT_NEAR(model.body(6).inertia.mass, 0.735522 + 0.73 + 2 * 0.015, 1e-12);
  EXPECT_NEAR(total_mass(model), 17.451901 - 0.629769, 1e-9);
}

TEST(UrdfPandaHand, LockedJointIsFixedAtItsValue) {
  eldyn::UrdfOptions opt;
  opt.locked_joints = {{"panda_finger_joint2", 0.03}};
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf", opt);
  ASSERT_EQ(model.n(), 8);
  EXPECT_EQ(model.body(7).joint_name, "panda_finger_joint1");
  EXPECT_EQ(model.body(7).joint_type, eldyn::JointType::prismatic);
  // right finger: origin xyz (0, 0, 0.0584) in the hand, moved 0.03 along its axis (0, -1, 0)
  const auto& hand = model.frames()[static_cast<size_t>(model.frame_index("panda_hand"))];
  const auto& right = model.frames()[static_cast<size_t>(model.frame_index("panda_rightfinger"))];
  const Eigen::Vector3d p = (hand.pose.inverse() * right.pose).translation();
  EXPECT_LT((p - Eigen::Vector3d(0, -0.03, 0.0584)).norm(), 1e-12);
}

TEST(UrdfPandaHand, MimicFingerFollowsTheFirst) {
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/panda_with_hand.urdf");
  EXPECT_EQ(model.n(), 8);
  EXPECT_EQ(model.joint_names().back(), "panda_finger_joint1");
  ASSERT_EQ(model.mimic_joints().size(), 1u);
  EXPECT_EQ(model.mimic_joints()[0].joint, "panda_finger_joint2");
}

TEST(UrdfSawyer, TreeHasEightJointsWithHeadPanSecond) {
  eldyn::UrdfOptions opt;
  opt.build.allow_nonphysical_inertia = true;  // rank-1 1e-8 tensors of dummy links
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/sawyer.urdf", opt);
  const std::vector<std::string> names = {"right_j0", "head_pan", "right_j1", "right_j2",
                                          "right_j3", "right_j4", "right_j5", "right_j6"};
  EXPECT_EQ(model.joint_names(), names);
  EXPECT_EQ(model.parent(1), 0);  // head_pan hangs from right_l0
  EXPECT_EQ(model.parent(2), 0);
  EXPECT_FALSE(model.warnings().empty());
}

TEST(UrdfSawyer, ItsPlaceholderTensorsAreNegligibleAndLoadWithoutAFlag) {
  // right_hand: 1e-8 kg, all six entries 1e-8 (principal moments 0, 0, 3e-8): the triangle
  // inequality fails by 3e-8 kg m^2, beside right_l1's 5.3 kg: accepted with a warning
  const eldyn::Model plain = eldyn::load_urdf(urdfs + "/sawyer.urdf");
  eldyn::UrdfOptions opt;
  opt.build.allow_nonphysical_inertia = true;
  const eldyn::Model allowed = eldyn::load_urdf(urdfs + "/sawyer.urdf", opt);
  std::string all;
  for (const std::string& w : plain.warnings()) all += w + "\n";
  expect_contains(all, {"link 'right_hand': inertia tensor violates the triangle inequality",
                        "kg m^2, negligible beside the model's inertia (", "kg m^2): accepted"});
  eldyn::Data a(plain), b(allowed);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(plain.n(), -1, 1);
  eldyn::recursive::mass_matrix(plain, a, q);
  eldyn::recursive::mass_matrix(allowed, b, q);
  EXPECT_EQ(a.M, b.M);
}

TEST(UrdfSawyer, RootAndTipSelectTheSevenJointArm) {
  eldyn::UrdfOptions opt;
  opt.root = "right_arm_base_link";
  opt.tips = {"right_l6"};
  opt.build.allow_nonphysical_inertia = true;
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/sawyer.urdf", opt);
  const std::vector<std::string> names = {"right_j0", "right_j1", "right_j2", "right_j3",
                                          "right_j4", "right_j5", "right_j6"};
  EXPECT_EQ(model.joint_names(), names);
  EXPECT_EQ(model.root_name(), "right_arm_base_link");
  // the head is dropped (movable head_pan off the path), the torso is above the root
  EXPECT_THROW(model.frame_index("head"), std::invalid_argument);
  EXPECT_THROW(model.frame_index("torso"), std::invalid_argument);
  // fixed children of the tip are lumped into it (as in KDL's chain)
  EXPECT_EQ(model.frames()[static_cast<size_t>(model.frame_index("right_hand"))].body, 6);
}

TEST(UrdfTips, TwoTipsKeepBothBranches) {
  eldyn::UrdfOptions opt;
  opt.tips = {"head", "right_l2"};
  opt.build.allow_nonphysical_inertia = true;
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/sawyer.urdf", opt);
  const std::vector<std::string> names = {"right_j0", "head_pan", "right_j1", "right_j2"};
  EXPECT_EQ(model.joint_names(), names);
}

TEST(UrdfTips, FixedLinksBelowTheTipAreLumpedIntoIt) {
  eldyn::UrdfOptions opt;
  opt.tips = {"r_wrist_roll_link"};
  const eldyn::Model model = eldyn::load_urdf(urdfs + "/pr2_arm.urdf", opt);
  ASSERT_EQ(model.n(), 8);
  // wrist roll link 0.1 + palm 0.58007 + accelerometer 0.001
  EXPECT_NEAR(model.body(7).inertia.mass, 0.1 + 0.58007 + 0.001, 1e-12);
}

TEST(UrdfOrder, ChildrenInFileOrderNotAlphabetical) {
  // urdfdom sorts joints by name; q follows the file: zeta before alpha
  const eldyn::Model model =
      load(robot(link("a", "") + joint("zeta", "continuous", "a", "z") + link("z") +
                 joint("alpha", "continuous", "a", "b") + link("b")));
  EXPECT_EQ(model.joint_names(), (std::vector<std::string>{"zeta", "alpha"}));
}

TEST(UrdfAxis, DefaultsToX) {
  const eldyn::Model model = load(one_joint(inertial("1", unit_tensor, "0 0.1 0"), ""));
  EXPECT_EQ(model.body(0).axis, Eigen::Vector3d::UnitX());
}

// --- lumping: a fixed child equals the same robot with the inertia lumped by hand ---

TEST(UrdfLumping, FixedChildEqualsPreLumpedLink) {
  const std::string head = R"(<robot name="r"><link name="a"/>
    <joint name="j1" type="continuous"><parent link="a"/><child link="b"/>
      <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/></joint>)";
  const std::string tail = R"(<link name="d"><inertial><origin xyz="0.1 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial></link>
    </robot>)";
  // b (2 kg) with c (1 kg, inertia axes rolled by 0.3) welded at (0.3, 0, 0), turned 90 deg
  const std::string with_fixed = head + R"(
    <link name="b"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
    <joint name="jf" type="fixed"><parent link="b"/><child link="c"/>
      <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/></joint>
    <link name="c"><inertial><origin xyz="0.05 0 0" rpy="0.3 0 0"/><mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/></inertial></link>
    <joint name="j2" type="continuous"><parent link="c"/><child link="d"/>
      <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/></joint>)" +
                                 tail;
  // composite of b and c, by hand (parallel-axis theorem, 17 digits)
  const std::string lumped = head + R"(
    <link name="b"><inertial><origin xyz="0.16666666666666666 0.016666666666666666 0"/>
      <mass value="3"/><inertia ixx="0.026753998859211828" ixy="-0.0066666666666666671"
      ixz="0.00028232123669751758" iyy="0.06066666666666666" iyz="0"
      izz="0.074246001140788165"/></inertial></link>
    <joint name="j2" type="continuous"><parent link="b"/><child link="d"/>
      <origin xyz="0.3 0.2 0" rpy="0 0 1.5707963267948966"/><axis xyz="0 1 0"/></joint>)" +
                             tail;
  const eldyn::Model m1 = load(with_fixed), m2 = load(lumped);
  ASSERT_EQ(m1.n(), 2);
  ASSERT_EQ(m2.n(), 2);
  EXPECT_NEAR(m1.body(0).inertia.mass, 3.0, 1e-15);
  EXPECT_LT((m1.body(0).inertia.com - m2.body(0).inertia.com).norm(), 1e-15);
  EXPECT_LT((m1.body(0).inertia.inertia - m2.body(0).inertia.inertia).norm(), 1e-15);
  eldyn::Data d1(m1), d2(m2);
  const Eigen::Vector2d q(0.4, -1.1), qd(0.7, 0.3), qdd(-0.2, 1.5);
  eldyn::lagrange::inverse_dynamics(m1, d1, q, qd, qdd);
  eldyn::lagrange::inverse_dynamics(m2, d2, q, qd, qdd);
  EXPECT_LT((d1.M - d2.M).norm(), 1e-14 * d2.M.norm());
  EXPECT_LT((d1.tau - d2.tau).norm(), 1e-14 * d2.tau.norm());
}

// --- bad input: every message names the file, the element and what is wrong ---

TEST(UrdfErrors, MissingFile) {
  const std::string path = bad + "/no_such_file.urdf";
  expect_contains(error_of([&] { eldyn::load_urdf(path); }), {path.c_str(), ": no such file"});
}

TEST(UrdfErrors, MalformedXml) {
  const std::string msg = error_of([] { eldyn::load_urdf(bad + "/malformed.urdf"); });
  expect_contains(msg, {"malformed.urdf: not a valid URDF: ", "end tag"});
}

TEST(UrdfErrors, EmptyRobot) {
  expect_contains(error_of([] { load("<robot name=\"r\"/>"); }),
                  {"test.urdf: not a valid URDF: ", "No link elements"});
}

TEST(UrdfErrors, NoMovableJoint) {
  expect_contains(
      error_of([] { load(robot(link("a") + joint("j", "fixed", "a", "b") + link("b"))); }),
      {"test.urdf: ", "no moving joint"});
}

TEST(UrdfErrors, UnknownJointType) {
  expect_contains(error_of([] { load(one_joint(inertial("1", unit_tensor), "", "ball")); }),
                  {"test.urdf: not a valid URDF: ", "Joint [j] has no known type [ball]"});
}

TEST(UrdfErrors, FloatingJoint) {
  expect_contains(error_of([] { eldyn::load_urdf(bad + "/floating.urdf"); }),
                  {"floating.urdf: joint 'base_joint': type 'floating' (a free-flying base): "
                   "eldyn models fixed-base robots; to load the tree below it with its root "
                   "fixed, make its child '"});
}

TEST(UrdfErrors, PlanarJoint) {
  expect_contains(error_of([] { load(one_joint(inertial("1", unit_tensor), "", "planar")); }),
                  {"test.urdf: joint 'j': type 'planar' is not supported (revolute, continuous, "
                   "prismatic and fixed joints are)"});
}

TEST(UrdfErrors, MimicJoint) {
  const std::string xml =
      robot(link("a", "") + joint("j1", "continuous", "a", "b") + link("b") +
            joint("j2", "continuous", "b", "c", "<axis xyz=\"1 0 0\"/><mimic joint=\"j1\"/>") +
            link("c"));
  // one coordinate, two bodies; locking the mimic joint leaves one body
  const eldyn::Model m = load(xml);
  EXPECT_EQ(m.n(), 1);
  EXPECT_EQ(m.num_bodies(), 2);
  eldyn::UrdfOptions opt;
  opt.locked_joints = {{"j2", 0.5}};
  EXPECT_EQ(load(xml, opt).num_bodies(), 1);
}

TEST(UrdfErrors, NegativeMass) {
  expect_contains(error_of([] { load(one_joint(inertial("-1", unit_tensor))); }),
                  {"test.urdf: link 'b': mass is negative"});
}

TEST(UrdfErrors, NanInOrigin) {
  // urdfdom refuses "nan" and names the joint
  expect_contains(error_of([] { eldyn::load_urdf(bad + "/nan_origin.urdf"); }),
                  {"nan_origin.urdf: not a valid URDF: ", "[nan]", "joint [j]"});
}

TEST(UrdfErrors, NonFiniteInertialIsNotSilentlyDropped) {
  // urdfdom logs the bad <inertial> and keeps the link massless; the loader refuses the file
  expect_contains(error_of([] { load(one_joint(inertial("nan", unit_tensor))); }),
                  {"test.urdf: not a valid URDF: ", "mass [nan]", "Link [b]"});
  expect_contains(
      error_of([] {
        load(one_joint(inertial("1", R"(ixx="inf" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")")));
      }),
      {"test.urdf: not a valid URDF: ", "Link [b]"});
}

TEST(UrdfErrors, NonPositiveSemiDefiniteInertia) {
  const std::string tensor = R"(ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01")";
  expect_contains(error_of([&] { load(one_joint(inertial("1", tensor))); }),
                  {"test.urdf: link 'b': inertia tensor is not positive semi-definite"});
}

TEST(UrdfErrors, TriangleInequalityUnlessAllowed) {
  const std::string xml =
      one_joint(inertial("1", R"(ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.03")"));
  expect_contains(error_of([&] { load(xml); }),
                  {"test.urdf: link 'b': inertia tensor violates the triangle inequality"});
  eldyn::UrdfOptions opt;
  opt.build.allow_nonphysical_inertia = true;
  const eldyn::Model model = load(xml, opt);
  ASSERT_EQ(model.warnings().size(), 1u);
  expect_contains(model.warnings()[0], {"link 'b'", "triangle inequality"});
}

TEST(UrdfErrors, ZeroAxis) {
  expect_contains(
      error_of([] { load(one_joint(inertial("1", unit_tensor), "<axis xyz=\"0 0 0\"/>")); }),
      {"test.urdf: joint 'j': axis is the zero vector"});
}

TEST(UrdfErrors, TwoRoots) {
  expect_contains(error_of([] { eldyn::load_urdf(bad + "/two_roots.urdf"); }),
                  {"two_roots.urdf: not a valid URDF: ", "Two root links found: [a] and [c]"});
}

TEST(UrdfErrors, ClosedLoopsAreNamed) {
  // reachable from the root: walked without end before
  expect_contains(error_of([] { eldyn::load_urdf(bad + "/loop.urdf"); }),
                  {"loop.urdf: link 'b' is the child of 2 joints ('j1', 'j3'): a closed kinematic "
                   "loop"});
  expect_contains(error_of([] { eldyn::load_urdf(bad + "/self_loop.urdf"); }),
                  {"self_loop.urdf: joint 'j2': its parent and its child are the same link 'b'"});
  // not reachable from the root: dropped without a word before
  expect_contains(error_of([] { eldyn::load_urdf(bad + "/detached_loop.urdf"); }),
                  {"detached_loop.urdf: links 'c', 'd' not connected to the root link 'a'"});
}

// A parent link that is not in the file: `world` is the fixed world (Drake, ROS), with a
// warning; any other is named with the way out, --root at the joint's child
TEST(UrdfMissingParent, WorldIsTheFixedWorld) {
  const std::string arm = link("a", "") + joint("j", "continuous", "a", "b") + link("b");
  const eldyn::Model implicit = load(robot(joint("mount", "fixed", "world", "a", "") + arm));
  const eldyn::Model explicit_world =
      load(robot(link("world", "") + joint("mount", "fixed", "world", "a", "") + arm));
  ASSERT_EQ(implicit.n(), 1);
  std::string warnings;
  for (const std::string& w : implicit.warnings()) warnings += w + "\n";
  expect_contains(warnings, {"test.urdf: link 'world' is not in the file", "the fixed world"});
  EXPECT_TRUE(explicit_world.warnings().empty());
  eldyn::Data d1(implicit), d2(explicit_world);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.3);
  eldyn::crba(implicit, d1, q);
  eldyn::crba(explicit_world, d2, q);
  EXPECT_EQ(d1.M(0, 0), d2.M(0, 0));
  EXPECT_GT(d1.M(0, 0), 0);
}

TEST(UrdfMissingParent, AnotherIsNamedAndTheRootCanStartBelowIt) {
  // a gripper file whose parent is the arm's hand
  const std::string xml = robot(joint("mount", "fixed", "left_hand", "a", "") + link("a", "") +
                                joint("j", "continuous", "a", "b") + link("b"));
  expect_contains(error_of([&] { load(xml); }),
                  {"test.urdf: joint 'mount': its parent link 'left_hand' is not in the file; to "
                   "load the tree below it, make its child 'a' the root (UrdfOptions::root)"});
  eldyn::UrdfOptions options;
  options.root = "a";
  const eldyn::Model model = load(xml, options);
  EXPECT_EQ(model.n(), 1);
  EXPECT_EQ(model.body(0).joint_name, "j");
}

TEST(UrdfMissingParent, ARigidPartIsNotSentToARootWhereNothingMoves) {
  // baxter's null gripper, a pedestal: no joint below the missing parent moves, so --root
  // would only lead to "the model has no moving joint"
  const std::string xml = robot(joint("mount", "fixed", "left_hand", "a", "") + link("a", "") +
                                joint("tip", "fixed", "a", "b", "") + link("b"));
  const std::string e = error_of([&] { load(xml); });
  expect_contains(e, {"test.urdf: joint 'mount': its parent link 'left_hand' is not in the file, "
                      "and no joint below it moves: the file is a rigid part, with no joint "
                      "dynamics to compute"});
  EXPECT_EQ(e.find("root"), std::string::npos) << e;
}

// What urdfdom refuses although it protects nothing: read, with one warning each, as the file
// written cleanly
std::string warnings_of(const eldyn::Model& m) {
  std::string all;
  for (const std::string& w : m.warnings()) all += w + "\n";
  return all;
}

// M(q) of both models at one q, equal
void expect_same_mass_matrix(const eldyn::Model& a, const eldyn::Model& b) {
  ASSERT_EQ(a.n(), b.n());
  eldyn::Data da(a), db(b);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(a.n(), 0.2, 0.7);
  eldyn::crba(a, da, q);
  eldyn::crba(b, db, q);
  EXPECT_EQ(da.M, db.M);
}

const char* const kLenientArm = R"(<robot name="arm"><link name="base"/>
  <link name="l1"><visual><geometry><box size="0.1 0.1 0.1"/></geometry>
    <material name="red"><color rgba="1 0 0 1"/></material></visual>
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0.1 0.1"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(UrdfLenient, AMaterialWithoutANameIsRemoved) {
  const eldyn::Model clean = load(kLenientArm);
  const eldyn::Model m = load(replaced(kLenientArm, "<material name=\"red\">", "<material>"));
  expect_contains(warnings_of(m), {"test.urdf: a <material> without a name, which urdfdom refuses: "
                                   "<material> of link 'l1' (line 3); removed"});
  EXPECT_TRUE(clean.warnings().empty());
  expect_same_mass_matrix(m, clean);
}

TEST(UrdfLenient, ALineBreakInsideANumberListIsASpace) {
  const eldyn::Model clean = load(kLenientArm);
  const eldyn::Model m = load(replaced(kLenientArm, "xyz=\"0 0.1 0.1\"", "xyz=\"0 0.1\n  0.1\""));
  expect_contains(warnings_of(m), {"test.urdf: a line break or tab inside an attribute value",
                                   "attribute 'xyz' of <origin> of joint 'j1' (line 7); read as a "
                                   "space"});
  expect_same_mass_matrix(m, clean);
  EXPECT_EQ(m.body(0).placement.translation(), clean.body(0).placement.translation());
  // a single number followed by a line break (Unitree's Dex2-5 hand: ixz="-3.261e-11\n")
  const eldyn::Model one = load(replaced(kLenientArm, "ixy=\"0\"", "ixy=\"0\n\""));
  expect_contains(warnings_of(one), {"attribute 'ixy' of <inertia> of link 'l1'"});
  expect_same_mass_matrix(one, clean);
}

TEST(UrdfLenient, ARobotWithoutANameIsNamedAfterTheFile) {
  const eldyn::Model m = eldyn::load_urdf_string(
      replaced(kLenientArm, "<robot name=\"arm\">", "<robot>"), {}, "/some/dir/my_arm.urdf");
  EXPECT_EQ(m.name(), "my_arm");
  expect_contains(warnings_of(m), {"my_arm.urdf: <robot> has no name: named 'my_arm'"});
  expect_same_mass_matrix(m, load(kLenientArm));
}

TEST(UrdfLenient, AJointWithoutTheLimitsUrdfdomRequiresHasNoLimits) {
  // Drake's pr2_simplified (a prismatic joint without <limit>) and robotiq_tendons (a <limit>
  // without effort): no limit, as Drake reads them; the dynamics unchanged
  const eldyn::Model clean = load(kLenientArm);
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  for (const char* type : {"revolute", "prismatic"}) {
    std::string xml = replaced(kLenientArm, limit, "");
    xml = replaced(xml, "type=\"revolute\"", std::string("type=\"") + type + "\"");
    const eldyn::Model m = load(xml);
    expect_contains(warnings_of(m), {"test.urdf: a revolute or prismatic joint without the <limit> "
                                     "urdfdom requires: joint 'j1' (line 6); read as no limits"});
    const eldyn::JointLimits& L = m.body(0).limits;
    EXPECT_FALSE(L.has_position) << type;
    EXPECT_TRUE(std::isinf(L.lower) && L.lower < 0 && std::isinf(L.upper) && L.upper > 0);
    EXPECT_TRUE(std::isinf(L.effort) && std::isinf(L.velocity)) << type;
    if (std::string(type) == "revolute") expect_same_mass_matrix(m, clean);
  }
  const eldyn::Model m = load(replaced(kLenientArm, " effort=\"1\"", ""));
  expect_contains(warnings_of(m), {"test.urdf: a <limit> without the effort or velocity urdfdom "
                                   "requires: joint 'j1' (line 6); read as no effort or velocity "
                                   "limit"});
  const eldyn::JointLimits& L = m.body(0).limits;
  EXPECT_TRUE(L.has_position);
  EXPECT_EQ(L.lower, -1);
  EXPECT_EQ(L.upper, 1);
  EXPECT_EQ(L.velocity, 1);
  EXPECT_TRUE(std::isinf(L.effort) && L.effort > 0);
  expect_same_mass_matrix(m, clean);
}

TEST(UrdfHoldingXacro, IsRefusedWithTheAdviceToReadItAsXacroWhenItIsNotUrdfAsWritten) {
  // a xacro file named .urdf: urdfdom cannot read ${...} as a number
  const std::string xml =
      replaced(replaced(kLenientArm, "<link name=\"base\"/>",
                        "<link name=\"base\"/>\n  <xacro:property name=\"h\" value=\"0.1\"/>"),
               "xyz=\"0 0.1 0.1\"", "xyz=\"0 0.1 ${h}\"");
  const std::string e = error_of([&] { load(xml); });
  expect_contains(e, {"test.urdf: not a valid URDF: ",
                      "; the file holds xacro (<xacro:property> at line 2): name it .xacro, or "
                      "expand it (expand_xacro)"});
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(UrdfHoldingXacro, LoadsWithAWarningWhenItIsUrdfAllTheSame) {
  // published URDFs with a leftover macro call (talos: <xacro:gripper_virtual_transmission>):
  // urdfdom ignores the element, as ROS's readers do
  const eldyn::Model clean = load(kLenientArm);
  const eldyn::Model m =
      load(replaced(kLenientArm, "</robot>", "<xacro:leftover name=\"x\"/></robot>"));
  expect_contains(warnings_of(m), {"test.urdf: holds xacro elements, which a URDF reader ignores "
                                   "(the first: <xacro:leftover> at line 8); if it is a xacro "
                                   "file, name it .xacro, or expand it (expand_xacro)"});
  expect_same_mass_matrix(m, clean);
  // in a comment it is no element
  EXPECT_TRUE(load(replaced(kLenientArm, "</robot>", "<!-- <xacro:leftover/> --></robot>"))
                  .warnings()
                  .empty());
}

TEST(UrdfErrors, DeepNestingIsRefusedBeforeTheParser) {
  // 50 000 nested elements overflowed the stack of the recursive XML parser
  std::string xml = "<robot name=\"deep\">";
  for (int i = 0; i < 50000; ++i) xml += "<a>";
  for (int i = 0; i < 50000; ++i) xml += "</a>";
  xml += "</robot>";
  expect_contains(error_of([&] { eldyn::load_urdf_string(xml, {}, "deep.urdf"); }),
                  {"deep.urdf: XML elements nested deeper than 1000 levels"});
  // a real robot is far from the limit: comments and self-closing tags do not nest
  EXPECT_NO_THROW(eldyn::load_urdf(std::string(ELDYN_MODELS_DIR) + "/panda.urdf"));
}

TEST(UrdfErrors, UnknownNamesInOptions) {
  const std::string xml = one_joint(inertial("1", unit_tensor));
  eldyn::UrdfOptions tip, root, locked;
  tip.tips = {"hand"};
  root.root = "base";
  locked.locked_joints = {{"finger", 0.0}};
  expect_contains(error_of([&] { load(xml, tip); }), {"test.urdf: tip link 'hand' does not exist"});
  expect_contains(error_of([&] { load(xml, root); }),
                  {"test.urdf: root link 'base' does not exist"});
  expect_contains(error_of([&] { load(xml, locked); }),
                  {"test.urdf: locked joint 'finger' does not exist"});
}

TEST(UrdfErrors, TipNotBelowRoot) {
  eldyn::UrdfOptions opt;
  opt.root = "right_l2";
  opt.tips = {"head"};
  expect_contains(error_of([&] { eldyn::load_urdf(urdfs + "/sawyer.urdf", opt); }),
                  {"sawyer.urdf: tip link 'head' is not below the root link 'right_l2'"});
}

TEST(UrdfErrors, LockingAFixedJoint) {
  eldyn::UrdfOptions opt;
  opt.locked_joints = {{"panda_joint8", 0.0}};
  expect_contains(error_of([&] { eldyn::load_urdf(models + "/panda.urdf", opt); }),
                  {"panda.urdf: joint 'panda_joint8': is a fixed joint, it cannot be locked"});
}

TEST(UrdfErrors, NonFiniteLockedValue) {
  eldyn::UrdfOptions opt;
  opt.locked_joints = {{"j", std::nan("")}};
  expect_contains(error_of([&] { load(one_joint(inertial("1", unit_tensor)), opt); }),
                  {"test.urdf: joint 'j': origin contains a non-finite number"});
}

TEST(UrdfErrors, JointThatMovesNoMass) {
  // a point mass on the joint axis: nothing to turn, M is singular
  expect_contains(error_of([] {
                    load(one_joint(inertial(
                        "1", R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0")", "0 0 0.2")));
                  }),
                  {"test.urdf: joint 'j': moves no mass or inertia that the joints before it do "
                   "not, so M(q) is singular; lock it with UrdfOptions::locked_joints"});
}

}  // namespace
