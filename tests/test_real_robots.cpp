// The sixteen published robot files of tests/data/real, as their authors wrote them: each loads
// with no options, or with exactly the fix its one message names (--allow-nonphysical for a
// real inertia violation, the --lock of each joint that moves no inertia); q has one
// coordinate per independent joint; the identities hold on both paths.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "random_robot.hpp"

namespace {

const std::string real = std::string(ELDYN_TEST_DATA_DIR) + "/real/";

struct RealFile {
  const char* file;
  bool nonphysical;  // has a real inertia violation: needs --allow-nonphysical
  bool locks;        // has joints that move no inertia: needs the locks its message names
};

const RealFile kFiles[] = {
    {"erd_anymal_b.urdf", false, false},      {"erd_baxter.urdf", false, false},
    {"erd_bravo7_gripper.urdf", false, true}, {"erd_double_pendulum.urdf", false, false},
    {"erd_go2.urdf", false, false},           {"erd_hyq_no_sensors.urdf", false, false},
    {"erd_icub_reduced.urdf", false, false},  {"erd_kinova.urdf", false, false},
    {"erd_panda.urdf", false, false},         {"erd_pr2.urdf", true, false},
    {"erd_romeo.urdf", true, true},           {"erd_solo12.urdf", false, false},
    {"erd_ur5_robot.urdf", false, false},     {"erd_z1.urdf", false, false},
    {"kortex_gen3_2f85.urdf", false, false},  {"kortex_gen3_lite.urdf", false, false},
};

void PrintTo(const RealFile& f, std::ostream* os) {
  *os << f.file;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The movable joints of the file that are not mimic joints, by its own text (not by the loader).
std::vector<std::string> independent_joints(const std::string& xml) {
  std::vector<std::string> names;
  const std::regex joint(
      R"re(<joint\s[^>]*?name="([^"]+)"[^>]*?type="(revolute|continuous|prismatic)"[^>]*>([\s\S]*?)</joint>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), joint); it != std::sregex_iterator();
       ++it)
    if ((*it)[3].str().find("<mimic") == std::string::npos) names.push_back((*it)[1].str());
  return names;
}

// The message of the ModelError that loading throws ("" when it loads).
std::string load_error(const std::string& path, const eldyn::UrdfOptions& o) {
  try {
    eldyn::load_urdf(path, o);
  } catch (const eldyn::ModelError& e) {
    return e.what();
  }
  return "";
}

// The locks "--lock NAME=VALUE" a message names.
std::map<std::string, double> locks_named(const std::string& msg) {
  std::map<std::string, double> locks;
  const std::regex lock(R"re(--lock ([^=\s]+)=([-0-9.e+]+))re");
  for (auto it = std::sregex_iterator(msg.begin(), msg.end(), lock); it != std::sregex_iterator();
       ++it)
    locks[(*it)[1].str()] = std::stod((*it)[2].str());
  return locks;
}

eldyn::UrdfOptions cli_options() {
  eldyn::UrdfOptions o;
  o.build.vocabulary = eldyn::Vocabulary::command_line;
  return o;
}

// The file loaded with the fix its message names.
eldyn::Model load_fixed(const RealFile& f, std::map<std::string, double>* locks = nullptr) {
  eldyn::UrdfOptions o = cli_options();
  o.build.allow_nonphysical_inertia = f.nonphysical;
  const std::map<std::string, double> named = locks_named(load_error(real + f.file, o));
  if (locks) *locks = named;
  o.locked_joints = named;
  return eldyn::load_urdf(real + f.file, o);
}

class RealRobot : public ::testing::TestWithParam<RealFile> {};

TEST_P(RealRobot, LoadsWithNoOptionsOrExactlyTheNamedFix) {
  const RealFile& f = GetParam();
  const std::string msg = load_error(real + f.file, cli_options());
  if (!f.nonphysical && !f.locks) {
    EXPECT_EQ(msg, "");
    return;
  }
  // every line of the message is one of the two fixable problems, and each kind is there
  ASSERT_FALSE(msg.empty());
  std::istringstream lines(msg);
  bool saw_inertia = false, saw_lock = false;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.rfind(real + f.file + ": ", 0), 0u) << line;
    const bool inertia = line.find("(to accept it knowingly: --allow-nonphysical)") != line.npos;
    const bool lock = line.find("so M(q) is singular; lock") != line.npos;
    EXPECT_TRUE(inertia || lock) << line;
    saw_inertia |= inertia;
    saw_lock |= lock;
  }
  EXPECT_EQ(saw_inertia, f.nonphysical) << msg;
  EXPECT_EQ(saw_lock, f.locks) << msg;
  // the fix alone is not enough without the other half
  if (f.nonphysical && f.locks) {
    eldyn::UrdfOptions o = cli_options();
    o.build.allow_nonphysical_inertia = true;
    EXPECT_NE(load_error(real + f.file, o).find("--lock"), std::string::npos);
  }
  EXPECT_NO_THROW(load_fixed(f));
}

TEST_P(RealRobot, OneCoordinatePerIndependentJoint) {
  const RealFile& f = GetParam();
  std::map<std::string, double> locks;
  const eldyn::Model m = load_fixed(f, &locks);
  std::vector<std::string> expected;
  for (const std::string& j : independent_joints(slurp(real + f.file)))
    if (!locks.count(j)) expected.push_back(j);
  std::vector<std::string> got = m.joint_names();
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  EXPECT_EQ(m.n() + static_cast<int>(m.mimic_joints().size()), m.num_bodies());
}

TEST_P(RealRobot, IdentitiesHoldOnBothPaths) {
  const RealFile& f = GetParam();
  const eldyn::Model m = load_fixed(f);
  eldyn::Data d(m);
  std::mt19937_64 rng(7);
  for (int sample = 0; sample < 3; ++sample) {
    const eldyn::testing::State s = eldyn::testing::random_state(m, rng);
    const auto& props = eldyn::identities::properties();
    for (auto path : {eldyn::identities::Path::recursive, eldyn::identities::Path::lagrange}) {
      const std::vector<eldyn::identities::Measurement> mm =
          eldyn::identities::measure(props, m, d, s, path);
      for (size_t i = 0; i < props.size(); ++i)
        EXPECT_TRUE(eldyn::identities::passes(props[i], mm[i]))
            << f.file << ": " << props[i].name << " on the " << eldyn::identities::to_string(path)
            << " path: " << mm[i].error << " > " << mm[i].tolerance << " (sample " << sample << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Files, RealRobot, ::testing::ValuesIn(kFiles),
                         [](const ::testing::TestParamInfo<RealFile>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// --- what the loader says about them ---

TEST(RealRobotMessages, RoundingLevelInertiaIsAPointMassNotAnError) {
  // erd_icub_reduced: r_upper_leg, 2.175 kg, ixx = izz = 0, iyy = 4.07592e-18
  const eldyn::Model m = eldyn::load_urdf(real + "erd_icub_reduced.urdf");
  EXPECT_TRUE(m.warnings().empty());
  const eldyn::Frame& leg = m.frames()[static_cast<size_t>(m.frame_index("r_upper_leg"))];
  EXPECT_GE(leg.body, 0);
}

TEST(RealRobotMessages, RealViolationsKeepTheErrorInTheLibrarysVocabulary) {
  const std::string msg = load_error(real + "erd_pr2.urdf", {});
  EXPECT_EQ(msg, real +
                     "erd_pr2.urdf: link 'sensor_mount_link': inertia tensor violates the "
                     "triangle inequality (principal moments 0.001 + 0.001 < 0.01) (to accept "
                     "it knowingly: BuildOptions::allow_nonphysical_inertia)\n" +
                     real +
                     "erd_pr2.urdf: link 'double_stereo_link': inertia tensor violates the "
                     "triangle inequality (principal moments 0.001 + 0.001 < 0.01) (to accept "
                     "it knowingly: BuildOptions::allow_nonphysical_inertia)");
}

TEST(RealRobotMessages, MasslessFingersAreNamedWithTheirLocks) {
  EXPECT_EQ(load_error(real + "erd_bravo7_gripper.urdf", cli_options()),
            real +
                "erd_bravo7_gripper.urdf: joints 'bravo_finger1_joint', 'bravo_finger2_joint': "
                "move no mass or inertia that the joints before them do not, so M(q) is "
                "singular; lock them: --lock bravo_finger1_joint=0 --lock bravo_finger2_joint=0");
  EXPECT_EQ(load_error(real + "erd_bravo7_gripper.urdf", {}),
            real +
                "erd_bravo7_gripper.urdf: joints 'bravo_finger1_joint', 'bravo_finger2_joint': "
                "move no mass or inertia that the joints before them do not, so M(q) is "
                "singular; lock them with UrdfOptions::locked_joints");
}

TEST(RealRobotMessages, AllProblemsOfAFileComeAtOnce) {
  // erd_romeo: two non-physical inertias and two massless hands, in one message
  const std::string msg = load_error(real + "erd_romeo.urdf", cli_options());
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 2) << msg;
  EXPECT_NE(msg.find("link 'RShoulderYawLink'"), std::string::npos);
  EXPECT_NE(msg.find("link 'RElbowYawLink'"), std::string::npos);
  EXPECT_NE(msg.find("joints 'LHand', 'RHand': move no mass"), std::string::npos);
  EXPECT_NE(msg.find("lock them: --lock LHand=0 --lock RHand=0"), std::string::npos);
}

TEST(RealRobotMessages, ABadRootInertiaIsANoteNotAWarning) {
  // erd_anymal_b's base: a rank-one tensor; the root is fixed, so it does not matter
  const eldyn::Model m = eldyn::load_urdf(real + "erd_anymal_b.urdf");
  EXPECT_TRUE(m.warnings().empty());
  EXPECT_EQ(m.root_note().rfind("root link 'base': inertia tensor violates the triangle", 0), 0u)
      << m.root_note();
  EXPECT_NE(m.root_note().find("(ignored: the root is fixed)"), std::string::npos);
}

TEST(RealRobotMessages, MimicFingersOfTheGen3LiteFollowTheirMaster) {
  const eldyn::Model m = eldyn::load_urdf(real + "kortex_gen3_lite.urdf");
  EXPECT_EQ(m.n(), 7);
  ASSERT_EQ(m.mimic_joints().size(), 3u);
  for (const eldyn::Mimic& mm : m.mimic_joints())
    EXPECT_EQ(m.coordinate_joint(mm.coordinate).joint_name, "right_finger_bottom_joint")
        << mm.joint;
}

TEST(RealRobotMessages, TipFramesOfAMimicModelIncludeTheMimicFingers) {
  // the leaf bodies of a model with mimic joints are counted over every body, not over q
  const eldyn::Model m = eldyn::load_urdf(real + "kortex_gen3_lite.urdf");
  std::vector<std::string> tips;
  for (int f : eldyn::tip_frames(m)) tips.push_back(m.frames()[static_cast<size_t>(f)].name);
  EXPECT_NE(std::find(tips.begin(), tips.end(), "left_finger_dist_link"), tips.end());
  EXPECT_NE(std::find(tips.begin(), tips.end(), "right_finger_dist_link"), tips.end());
}

TEST(RealRobotMessages, TheTipsDropASubTreeWithAWarning) {
  eldyn::UrdfOptions o;
  o.tips = {"panda_link7"};
  const eldyn::Model m = eldyn::load_urdf(real + "erd_panda.urdf", o);
  EXPECT_EQ(m.n(), 7);
  ASSERT_EQ(m.warnings().size(), 2u);
  EXPECT_EQ(m.warnings()[0].rfind(real + "erd_panda.urdf: the tips drop the sub-tree below joint "
                                         "'panda_finger_joint1' (link 'panda_leftfinger', ",
                                  0),
            0u)
      << m.warnings()[0];
  EXPECT_NE(m.warnings()[0].find(" kg)"), std::string::npos);
}

}  // namespace
