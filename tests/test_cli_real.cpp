// The command-line tool on published robot files (tests/data/real): mimic joints in `info`, every
// problem of a file on its own "error:" line with the flags that fix it, exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace {

using namespace eldyn::testing::cli;
using CliReal = CliTest;

const std::string real = std::string(ELDYN_TEST_DATA_DIR) + "/real/";

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST_F(CliReal, InfoListsEachMimicJointWithItsMasterMultiplierAndOffset) {
  const Outcome r = run({"info", real + "kortex_gen3_lite.urdf"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("n:           7 coordinates (10 moving joints, 3 of them mimic joints)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("mimic joints (not coordinates: q_joint = multiplier q_master + offset):"),
            std::string::npos);
  EXPECT_NE(r.out.find("right_finger_tip_joint    right_finger_bottom_joint      -0.676   0.149"),
            std::string::npos)
      << r.out;
  const Outcome j = run({"info", real + "kortex_gen3_lite.urdf", "--json"});
  ASSERT_EQ(j.code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  ASSERT_EQ(doc.at("mimic_joints").size(), 3u);
  EXPECT_EQ(doc["mimic_joints"][0].at("joint"), "right_finger_tip_joint");
  EXPECT_EQ(doc["mimic_joints"][0].at("master"), "right_finger_bottom_joint");
  EXPECT_EQ(doc["mimic_joints"][0].at("coordinate"), 6);
  EXPECT_EQ(doc.at("joints").size(), 7u);
  EXPECT_EQ(doc.at("bodies").size(), 10u);
}

TEST_F(CliReal, InfoSaysTheRootIsFixedAndNotesItsInertiaOnce) {
  const Outcome r = run({"info", real + "erd_anymal_b.urdf"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("root:        base (fixed; it and the links welded to it hold 16.84350876 "
                       "kg, which does not enter the dynamics; a floating-base robot (legged, "
                       "humanoid) is loaded this way, its base held fixed)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("note: root link 'base': inertia tensor violates the triangle inequality"),
            std::string::npos);
  EXPECT_EQ(r.err, "");  // no warning on stderr
  const Outcome e = run({"eval", real + "erd_anymal_b.urdf"});
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.err, "");  // the root's inertia is not repeated by every command
}

TEST_F(CliReal, InfoOnAFixedBaseArmDoesNotTalkOfAFloatingBase) {
  // the UR5's base holds 4 kg, one chain hangs from it: an arm bolted down
  const Outcome r = run({"info", real + "erd_ur5_robot.urdf"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("which does not enter the dynamics)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("floating"), std::string::npos) << r.out;
}

TEST_F(CliReal, EachWarningOnceAndNoneWithQuiet) {
  // info lists the warnings in its report (not again on stderr); eval prints them once on
  // stderr; --quiet none
  const std::string sawyer = std::string(ELDYN_TEST_DATA_DIR) + "/urdf/sawyer.urdf";
  const Outcome info = run({"info", sawyer, "--allow-nonphysical"});
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(info.err, "");
  const auto count = [](const std::string& text, const std::string& part) {
    size_t k = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++k;
    return k;
  };
  const std::string hand = "link 'right_hand': inertia tensor violates";
  EXPECT_EQ(count(info.out, hand), 1u);
  const Outcome eval = run({"eval", sawyer, "--allow-nonphysical"});
  ASSERT_EQ(eval.code, 0) << eval.err;
  EXPECT_EQ(count(eval.err, hand), 1u) << eval.err;
  const Outcome quiet = run({"eval", sawyer, "--allow-nonphysical", "--quiet"});
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(quiet.out, eval.out);
}

TEST_F(CliReal, AKinematicsOnlyFileGivesItsKinematicsAndRefusesItsDynamics) {
  const std::string file = std::string(ELDYN_TEST_DATA_DIR) + "/urdf/kinematics_only.urdf";
  const Outcome info = run({"info", file});
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_NE(info.out.find("total mass of moving bodies: 0 kg (the file has no mass data: "
                          "kinematics only"),
            std::string::npos)
      << info.out;
  // the tool 0.5 m out along x of link_2, turned by joint_2 about y: z falls by 0.5 sin(q2)
  const Outcome fk = run({"fk", file, "--q", "0,0.5", "--frame", "tool0", "--json"});
  ASSERT_EQ(fk.code, 0) << fk.err;
  const auto p = nlohmann::json::parse(fk.out)["frames"][0]["position"];
  EXPECT_NEAR(p[0].get<double>(), 0.1 + 0.5 * std::cos(0.5), 1e-15);
  EXPECT_NEAR(p[2].get<double>(), 0.6 - 0.5 * std::sin(0.5), 1e-15);
  ASSERT_EQ(run({"jacobian", file, "--q", "0,0.5"}).code, 0);
  for (const char* dynamics : {"eval", "check", "simulate"}) {
    const Outcome r = run({dynamics, file});
    EXPECT_EQ(r.code, 2) << dynamics;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("kinematics_only.urdf: the file has no mass data"), std::string::npos)
        << dynamics << ": " << r.err;
  }
}

TEST_F(CliReal, EveryProblemOfAFileOnItsOwnLineWithTheFlagsThatFixIt) {
  const Outcome r = run({"info", real + "erd_romeo.urdf"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  const std::vector<std::string> l = lines_of(r.err);
  ASSERT_EQ(l.size(), 3u) << r.err;
  EXPECT_EQ(l[0], "error: " + real +
                      "erd_romeo.urdf: link 'RShoulderYawLink': inertia tensor violates the "
                      "triangle inequality (principal moments 0.000661782 + 0.000679363 < "
                      "0.00656531) (to accept it knowingly: --allow-nonphysical)");
  EXPECT_EQ(l[1].rfind("error: " + real + "erd_romeo.urdf: link 'RElbowYawLink': ", 0), 0u);
  EXPECT_EQ(l[2], "error: " + real +
                      "erd_romeo.urdf: joints 'LHand', 'RHand': move no mass or inertia that the "
                      "joints before them do not, so M(q) is singular; lock them: --lock LHand=0 "
                      "--lock RHand=0");
  // exactly those fixes load it; check passes
  const Outcome c = run({"check", real + "erd_romeo.urdf", "--allow-nonphysical", "--lock",
                         "LHand=0", "--lock", "RHand=0", "--samples", "3"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
}

TEST_F(CliReal, CheckPassesOnANearlySingularMassMatrix) {
  // iCub: fingers of 1e-5 kg m^2 beside its arms, lambda_min(M) / S_M ~ 1e-5 at some states;
  // at seed 3, sample 0, the difference of qdd with step 1e-3 was off by 8e-4 of the scale
  // (truncation), though the derivative was right (recursive = textbook to 4e-14)
  const Outcome r = run({"check", real + "erd_icub_reduced.urdf", "--seed", "3", "--quiet"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("all 19 checks passed"), std::string::npos) << r.out;
  const size_t row = r.out.find("dqdd/dq against qdd (5-point FD)");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_NE(line.find("PASS"), std::string::npos) << line;
}

TEST_F(CliReal, FloatingJointSaysHowToLoadTheRobotWithItsRootFixed) {
  const Outcome r = run({"info", std::string(ELDYN_TEST_DATA_DIR) + "/bad/floating.urdf"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: " + std::string(ELDYN_TEST_DATA_DIR) +
                       "/bad/floating.urdf: joint 'base_joint': type 'floating' (a free-flying "
                       "base): eldyn models fixed-base robots; to load the tree below it with its "
                       "root fixed, make its child 'base' the root (--root base)\n");
  const Outcome ok =
      run({"info", std::string(ELDYN_TEST_DATA_DIR) + "/bad/floating.urdf", "--root", "base"});
  // the floating joint is above the new root: base alone has no moving joint
  EXPECT_EQ(ok.code, 2);
  EXPECT_NE(ok.err.find("the model has no moving joint: "), std::string::npos) << ok.err;
  EXPECT_NE(ok.err.find("nothing moves relative to the root 'base' (a rigid body: eldyn computes "
                        "the dynamics of a robot's joints)"),
            std::string::npos)
      << ok.err;
  EXPECT_EQ(lines(ok.err), 1) << ok.err;
}

}  // namespace
