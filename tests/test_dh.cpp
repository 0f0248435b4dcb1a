// The DH / modified-DH YAML loader (io/dh.hpp): frame conventions, the bundled PUMA 560 and
// Stanford tables against the Robotics Toolbox check values (tests/data/puma560_checks.yaml)
// and against their URDF twins (tests/data/urdf/), friction conversion, and bad input.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/dh.hpp>
#include <eldyn/io/urdf.hpp>
#include <functional>
#include <numbers>
#include <random>

namespace {

using Eigen::Isometry3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

const std::string models_dir = ELDYN_MODELS_DIR;
const std::string data_dir = ELDYN_TEST_DATA_DIR;

Isometry3d Rx(double a) {
  return Isometry3d(Eigen::AngleAxisd(a, Vector3d::UnitX()));
}
Isometry3d Rz(double a) {
  return Isometry3d(Eigen::AngleAxisd(a, Vector3d::UnitZ()));
}
Isometry3d Tx(double a) {
  return Isometry3d(Eigen::Translation3d(a, 0, 0));
}
Isometry3d Tz(double d) {
  return Isometry3d(Eigen::Translation3d(0, 0, d));
}

double pose_error(const Isometry3d& A, const Isometry3d& B) {
  return (A.matrix() - B.matrix()).cwiseAbs().maxCoeff();
}

Eigen::Isometry3d pose_of(const eldyn::Model& model, eldyn::Data& data, const VectorXd& q,
                          const std::string& frame) {
  return eldyn::frame_pose(model, data, q, model.frame_index(frame));
}

// ---------------------------------------------------------------------------------------------
// frame conventions on a small table with offsets, a prismatic joint, base and tool

const char* const three_links = R"(
convention: CONVENTION
name: three
base: {xyz: [0.1, -0.2, 0.3], rpy: [0.2, -0.3, 0.4]}
tool: {xyz: [0.0, 0.05, 0.1], rpy: [0.0, 0.5, 0.0]}
links:
  - {type: revolute, a: 0.3, alpha: 0.7, d: 0.2, theta_offset: 0.4, mass: 1.0,
     com: [0.1, 0.0, 0.0], inertia: {xx: 0.1, yy: 0.1, zz: 0.1}}
  - {type: prismatic, a: 0.25, alpha: -1.1, theta: 0.6, d_offset: 0.15, mass: 2.0,
     com: [0.0, 0.1, 0.0], inertia: {xx: 0.1, yy: 0.1, zz: 0.1}}
  - {type: revolute, a: -0.2, alpha: 1.3, d: -0.1, theta_offset: -0.5, mass: 1.5,
     com: [0.0, 0.0, 0.1], inertia: {xx: 0.1, yy: 0.1, zz: 0.1}}
)";

std::string with(std::string text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
  return text;
}

TEST(DhFrames, StandardDhFramesAreRzTzTxRx) {
  const eldyn::Model model =
      eldyn::load_dh_yaml_string(with(three_links, "CONVENTION", "standard_dh"), {}, "three.yaml");
  EXPECT_EQ(model.convention(), "standard DH");
  EXPECT_EQ(model.source(), "three.yaml");
  EXPECT_EQ(model.root_name(), "base");
  eldyn::Data data(model);
  const VectorXd q = (VectorXd(3) << 0.3, 0.2, -0.8).finished();
  const Isometry3d base =
      Eigen::Translation3d(0.1, -0.2, 0.3) * Eigen::AngleAxisd(0.4, Vector3d::UnitZ()) *
      Eigen::AngleAxisd(-0.3, Vector3d::UnitY()) * Eigen::AngleAxisd(0.2, Vector3d::UnitX());
  // T_{i-1,i} = Rz(theta) Tz(d) Tx(a) Rx(alpha) with theta = q + offset (revolute), d = q + offset
  const Isometry3d T1 = base * Rz(q[0] + 0.4) * Tz(0.2) * Tx(0.3) * Rx(0.7);
  const Isometry3d T2 = T1 * Rz(0.6) * Tz(q[1] + 0.15) * Tx(0.25) * Rx(-1.1);
  const Isometry3d T3 = T2 * Rz(q[2] - 0.5) * Tz(-0.1) * Tx(-0.2) * Rx(1.3);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link0"), base), 1e-14);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link1"), T1), 1e-14);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link2"), T2), 1e-14);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link3"), T3), 1e-14);
  EXPECT_LT(
      pose_error(pose_of(model, data, q, "tool"), T3 * Eigen::Translation3d(0, 0.05, 0.1) *
                                                      Eigen::AngleAxisd(0.5, Vector3d::UnitY())),
      1e-14);
  // body i is DH frame i-1 turned by the joint: Rz(theta) (revolute), Rz(theta) Tz(d) (prismatic)
  EXPECT_EQ(model.body(1).name, "link2_joint");
  EXPECT_EQ(model.body(1).joint_type, eldyn::JointType::prismatic);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link2_joint"), T1 * Rz(0.6) * Tz(q[1] + 0.15)),
            1e-14);
  // COM given in DH frame i
  EXPECT_LT((data.com_world[1] - T2 * Vector3d(0, 0.1, 0)).norm(), 1e-14);
}

TEST(DhFrames, ModifiedDhFramesAreRxTxRzTz) {
  const eldyn::Model model =
      eldyn::load_dh_yaml_string(with(three_links, "CONVENTION", "modified_dh"), {}, "three.yaml");
  EXPECT_EQ(model.convention(), "modified DH");
  eldyn::Data data(model);
  const VectorXd q = (VectorXd(3) << -0.4, 0.35, 1.1).finished();
  const Isometry3d base = pose_of(model, data, q, "link0");
  // T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
  const Isometry3d T1 = base * Rx(0.7) * Tx(0.3) * Rz(q[0] + 0.4) * Tz(0.2);
  const Isometry3d T2 = T1 * Rx(-1.1) * Tx(0.25) * Rz(0.6) * Tz(q[1] + 0.15);
  const Isometry3d T3 = T2 * Rx(1.3) * Tx(-0.2) * Rz(q[2] - 0.5) * Tz(-0.1);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link1"), T1), 1e-14);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link2"), T2), 1e-14);
  EXPECT_LT(pose_error(pose_of(model, data, q, "link3"), T3), 1e-14);
  // the body frame is the DH frame itself
  EXPECT_EQ(model.body(2).name, "link3");
  EXPECT_LT((data.com_world[2] - T3 * Vector3d(0, 0, 0.1)).norm(), 1e-14);
}

// ---------------------------------------------------------------------------------------------
// PUMA 560 consensus set against the Robotics Toolbox check values

VectorXd to_vector(const YAML::Node& node) {
  VectorXd v(static_cast<Eigen::Index>(node.size()));
  for (size_t i = 0; i < node.size(); ++i) v[static_cast<Eigen::Index>(i)] = node[i].as<double>();
  return v;
}

TEST(DhPuma560, MatchesRoboticsToolboxGravloadAndInertia) {
  const eldyn::Model model = eldyn::load_dh_yaml(models_dir + "/puma560.yaml");
  eldyn::Data data(model);
  const YAML::Node checks = YAML::LoadFile(data_dir + "/puma560_checks.yaml")["puma560_checks"];
  for (const char* state : {"q_1to6", "qn", "qr"}) {
    SCOPED_TRACE(state);
    const YAML::Node c = checks[state];
    const VectorXd q = to_vector(c["q"]);
    MatrixXd M_ref(6, 6);
    for (int i = 0; i < 6; ++i) M_ref.row(i) = to_vector(c["M_with_motor_inertia"][i]).transpose();
    // printed to 6 decimals
    eldyn::lagrange::gravity(model, data, q);
    EXPECT_LT((data.g - to_vector(c["gravload"])).cwiseAbs().maxCoeff(), 1e-6);
    eldyn::lagrange::mass_matrix(model, data, q);
    EXPECT_LT((data.M - M_ref).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(DhPuma560, MotorFrictionIsConvertedLikeTheToolbox) {
  const eldyn::Model model = eldyn::load_dh_yaml(models_dir + "/puma560.yaml");
  // joint 1: Jm 200e-6, G -62.6111, B 1.48e-3, Tc_pos 0.395, Tc_neg -0.435
  const eldyn::Body& b = model.body(0);
  const double G = -62.6111;
  EXPECT_NEAR(b.rotor_inertia, G * G * 200.0e-6, 1e-15);
  EXPECT_NEAR(b.friction.viscous, 1.48e-3 * G * G, 1e-15);
  EXPECT_NEAR(b.friction.coulomb_pos, std::abs(G) * 0.395, 1e-13);
  EXPECT_NEAR(b.friction.coulomb_neg, std::abs(G) * -0.435, 1e-13);
  EXPECT_LT(b.friction.coulomb_neg, 0);
  EXPECT_EQ(b.friction.offset, 0);
  // limits given in degrees
  EXPECT_TRUE(b.limits.has_position);
  EXPECT_NEAR(b.limits.upper, 160 * std::numbers::pi / 180, 1e-15);
  // exactly the published non-physical tensors are accepted, with a warning each
  EXPECT_EQ(model.warnings().size(), 2u);
  // options drop the drive
  eldyn::DhOptions rigid;
  rigid.include_rotor_inertia = rigid.include_friction = false;
  const eldyn::Model r = eldyn::load_dh_yaml(models_dir + "/puma560.yaml", rigid);
  EXPECT_EQ(r.body(0).rotor_inertia, 0);
  EXPECT_TRUE(r.body(0).friction.is_zero());
}

// Without the per-link flags the builder rejects exactly the flagged links.
TEST(DhModels, OnlyTheFlaggedLinksNeedAllowNonphysical) {
  struct Case {
    const char* file;
    std::vector<int> flagged;
  };
  for (const Case& c :
       {Case{"puma560.yaml", {1, 3}}, Case{"puma560_akb.yaml", {1}}, Case{"stanford.yaml", {5}}}) {
    SCOPED_TRACE(c.file);
    const YAML::Node doc = YAML::LoadFile(models_dir + "/" + c.file);
    std::vector<int> flagged;
    for (size_t i = 0; i < doc["links"].size(); ++i)
      if (doc["links"][i]["allow_nonphysical_inertia"]) flagged.push_back(static_cast<int>(i) + 1);
    EXPECT_EQ(flagged, c.flagged);
    // each flagged link alone, unflagged, is an error naming it
    for (int i : flagged) {
      YAML::Node copy = YAML::Clone(doc);
      copy["links"][static_cast<size_t>(i - 1)].remove("allow_nonphysical_inertia");
      YAML::Emitter out;
      out << copy;
      try {
        eldyn::load_dh_yaml_string(out.c_str(), {}, c.file);
        ADD_FAILURE() << "link " << i << " accepted without the flag";
      } catch (const eldyn::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("link " + std::to_string(i) + " ('link"),
                  std::string::npos)
            << e.what();
      }
    }
    EXPECT_EQ(eldyn::load_dh_yaml(models_dir + "/" + c.file).warnings().size(), c.flagged.size());
  }
}

// ---------------------------------------------------------------------------------------------
// the DH tables against their URDF twins (rigid-body part: no rotor inertia, no friction)

struct Twin {
  eldyn::Model dh, urdf;
};

Twin load_twin(const std::string& yaml, const std::string& urdf) {
  eldyn::DhOptions d;
  d.include_rotor_inertia = d.include_friction = false;
  eldyn::UrdfOptions u;
  u.root = "base_link";
  u.tips = {"link6"};
  u.build.allow_nonphysical_inertia = true;  // PUMA link 1, PUMA link 3, Stanford link 5
  return {eldyn::load_dh_yaml(models_dir + "/" + yaml, d),
          eldyn::load_urdf(data_dir + "/urdf/" + urdf, u)};
}

// Random states; q3 of the Stanford arm inside its prismatic range.
std::vector<std::array<VectorXd, 3>> random_states(const eldyn::Model& model, int count) {
  std::mt19937 rng(560);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<VectorXd, 3>> states;
  for (int s = 0; s < count; ++s) {
    std::array<VectorXd, 3> x{VectorXd(model.n()), VectorXd(model.n()), VectorXd(model.n())};
    for (int i = 0; i < model.n(); ++i) {
      const eldyn::JointLimits& L = model.body(i).limits;
      const double t = 0.5 * (u(rng) + 1);
      x[0][i] = model.body(i).joint_type == eldyn::JointType::prismatic
                    ? L.lower + t * (L.upper - L.lower)
                    : std::numbers::pi * u(rng);
      x[1][i] = 2 * u(rng);
      x[2][i] = 3 * u(rng);
    }
    states.push_back(x);
  }
  return states;
}

double relative(const MatrixXd& A, const MatrixXd& B) {
  return (A - B).norm() / std::max(1.0, B.norm());
}

void expect_same_dynamics(const Twin& t) {
  ASSERT_EQ(t.dh.n(), t.urdf.n());
  eldyn::Data a(t.dh), b(t.urdf);
  for (const auto& [q, qd, qdd] : random_states(t.dh, 20)) {
    eldyn::lagrange::inverse_dynamics(t.dh, a, q, qd, qdd);
    eldyn::lagrange::inverse_dynamics(t.urdf, b, q, qd, qdd);
    EXPECT_LT(relative(a.M, b.M), 1e-9);
    EXPECT_LT(relative(a.C, b.C), 1e-9);
    EXPECT_LT(relative(a.g, b.g), 1e-9);
    EXPECT_LT(relative(a.tau, b.tau), 1e-9);
  }
}

// URDF link i is DH frame i-1 moved by q_i, so DH frame i = URDF link i+1 moved back by q_{i+1},
// and DH frame n = the URDF's flange. `theta` holds the constant theta of prismatic joints,
// which the URDF twins keep out of the joint origin.
void expect_standard_frames(const Twin& t) {
  eldyn::Data a(t.dh), b(t.urdf);
  const int n = t.dh.n();
  for (const auto& [q, qd, qdd] : random_states(t.dh, 5)) {
    for (int i = 1; i <= n; ++i) {
      SCOPED_TRACE("DH frame " + std::to_string(i));
      const Isometry3d dh = pose_of(t.dh, a, q, "link" + std::to_string(i));
      Isometry3d urdf;
      if (i == n) {
        urdf = pose_of(t.urdf, b, q, "flange");
      } else {
        const bool prismatic = t.urdf.body(i).joint_type == eldyn::JointType::prismatic;
        urdf = pose_of(t.urdf, b, q, "link" + std::to_string(i + 1)) *
               (prismatic ? Tz(-q[i]) : Rz(-q[i]));
      }
      EXPECT_LT(pose_error(dh, urdf), 1e-12);
    }
  }
}

TEST(DhUrdfTwins, Puma560StandardSet) {
  const Twin t = load_twin("puma560.yaml", "puma560.urdf");
  expect_same_dynamics(t);
  expect_standard_frames(t);
  // the DH model's body frames are the URDF link frames
  eldyn::Data a(t.dh), b(t.urdf);
  const VectorXd q = VectorXd::LinSpaced(6, 0.3, -1.2);
  for (int i = 1; i <= 6; ++i)
    EXPECT_LT(pose_error(pose_of(t.dh, a, q, "link" + std::to_string(i) + "_joint"),
                         pose_of(t.urdf, b, q, "link" + std::to_string(i))),
              1e-12);
}

TEST(DhUrdfTwins, Puma560AkbModifiedSet) {
  const Twin t = load_twin("puma560_akb.yaml", "puma560_akb.urdf");
  expect_same_dynamics(t);
  // modified DH: DH frame i = URDF link i
  eldyn::Data a(t.dh), b(t.urdf);
  for (const auto& [q, qd, qdd] : random_states(t.dh, 5))
    for (int i = 1; i <= 6; ++i)
      EXPECT_LT(pose_error(pose_of(t.dh, a, q, "link" + std::to_string(i)),
                           pose_of(t.urdf, b, q, "link" + std::to_string(i))),
                1e-12);
}

TEST(DhUrdfTwins, StanfordArm) {
  const Twin t = load_twin("stanford.yaml", "stanford.urdf");
  expect_same_dynamics(t);
  expect_standard_frames(t);
  // body frames are the URDF link frames, except that the URDF keeps the constant theta_3 = -pi/2
  // of the prismatic joint out of joint3's origin (it is in joint4's origin and link3's inertial)
  eldyn::Data a(t.dh), b(t.urdf);
  const VectorXd q = (VectorXd(6) << 0.3, -0.7, 0.5, 0.2, 0.4, -0.1).finished();
  for (int i = 1; i <= 6; ++i)
    EXPECT_LT(pose_error(pose_of(t.dh, a, q, "link" + std::to_string(i) + "_joint"),
                         pose_of(t.urdf, b, q, "link" + std::to_string(i)) *
                             Rz(i == 3 ? -std::numbers::pi / 2 : 0.0)),
              1e-12);
}

TEST(DhStanford, JointThreeIsPrismatic) {
  const eldyn::Model model = eldyn::load_dh_yaml(models_dir + "/stanford.yaml");
  ASSERT_EQ(model.n(), 6);
  EXPECT_EQ(model.body(2).joint_type, eldyn::JointType::prismatic);
  EXPECT_TRUE(model.body(2).limits.has_position);
  EXPECT_EQ(model.body(2).limits.lower, 0.3048);
  eldyn::Data data(model);
  VectorXd q = (VectorXd(6) << 0.3, -0.7, 0.5, 0.2, 0.4, -0.1).finished();
  // q3 slides DH frame 3 along z of DH frame 2, without turning it
  const Isometry3d frame2 = pose_of(model, data, q, "link2");
  const Isometry3d before = pose_of(model, data, q, "link3");
  q[2] += 0.25;
  const Isometry3d after = pose_of(model, data, q, "link3");
  EXPECT_LT((after.translation() - before.translation() - 0.25 * frame2.linear().col(2)).norm(),
            1e-14);
  EXPECT_LT((after.linear() - before.linear()).norm(), 1e-14);
  // the tool sits 0.263 m along z of DH frame 6
  const Isometry3d tool = pose_of(model, data, q, "tool");
  const Isometry3d flange = pose_of(model, data, q, "link6");
  EXPECT_LT(pose_error(flange.inverse() * tool, Isometry3d(Tz(0.263))), 1e-14);
}

// ---------------------------------------------------------------------------------------------
// bad input: one clear line naming the file, the line or link, and what is wrong

const char* const good = R"(convention: standard_dh
name: two
links:
  - name: upper
    type: revolute
    a: 1.0
    alpha: 0.0
    d: 0.0
    mass: 1.0
    com: [-0.5, 0.0, 0.0]
    inertia: {xx: 0.01, yy: 0.1, zz: 0.1}
  - type: revolute
    a: 1.0
    alpha: 0.0
    d: 0.0
    mass: MASS
    com: [-0.5, 0.0, 0.0]
    inertia: INERTIA
)";

std::string table(const std::string& mass = "1.0",
                  const std::string& inertia = "{xx: 0.01, yy: 0.1, zz: 0.1}") {
  return with(with(good, "MASS", mass), "INERTIA", inertia);
}

// `from` -> `to` in the second link of the table.
std::string in_link2(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from, text.find("  - type: revolute")), from.size(), to);
  return text;
}

std::string error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const eldyn::ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string error_of_text(const std::string& yaml) {
  return error_of([&] { eldyn::load_dh_yaml_string(yaml, {}, "bad.yaml"); });
}

#define EXPECT_MESSAGE(message, part) \
  EXPECT_NE(std::string(message).find(part), std::string::npos) << "message: " << (message)

TEST(DhBadInput, TheGoodTableLoads) {
  const eldyn::Model model = eldyn::load_dh_yaml_string(table(), {}, "good.yaml");
  EXPECT_EQ(model.n(), 2);
  EXPECT_EQ(model.body(0).name, "upper_joint");
  EXPECT_EQ(model.body(1).joint_name, "joint2");
  EXPECT_NO_THROW(model.frame_index("link2"));
  EXPECT_EQ(model.gravity(), Vector3d(0, 0, -9.81));
  EXPECT_TRUE(model.warnings().empty());
}

TEST(DhBadInput, MissingConvention) {
  const std::string e = error_of_text(with(table(), "convention: standard_dh\n", ""));
  EXPECT_MESSAGE(
      e, "bad.yaml: line 1: missing required key 'convention' (standard_dh or modified_dh)");
}

TEST(DhBadInput, UnknownConvention) {
  const std::string e = error_of_text(with(table(), "standard_dh", "dh"));
  EXPECT_MESSAGE(e,
                 "bad.yaml: line 1: convention 'dh' is not allowed; expected standard_dh or "
                 "modified_dh");
}

TEST(DhBadInput, UnknownKeyNamesTheKeyAndTheLink) {
  const std::string e = error_of_text(in_link2(table(), "    mass:", "    mas:"));
  EXPECT_MESSAGE(e,
                 "bad.yaml: line 16: link 2 ('link2'): unknown key 'mas' in the link (allowed: ");
}

TEST(DhBadInput, JointVariableIsNotAKey) {
  const std::string e = error_of_text(in_link2(table(), "    d: 0.0", "    theta: 0.1"));
  EXPECT_MESSAGE(e, "link 2 ('link2'): 'theta' is the joint variable of a revolute joint");
}

TEST(DhBadInput, StringInsteadOfNumber) {
  EXPECT_MESSAGE(error_of_text(table("heavy")),
                 "bad.yaml: line 16: link 2 ('link2'): 'mass' must be a number, got 'heavy'");
  EXPECT_MESSAGE(error_of_text(table("\"1.0\"")), "'mass' must be a number, got the quoted string");
}

TEST(DhBadInput, NaNAndInfinity) {
  EXPECT_MESSAGE(
      error_of_text(table(".nan")),
      "bad.yaml: line 16: link 2 ('link2'): 'mass' is .nan; only finite numbers are allowed");
  EXPECT_MESSAGE(error_of_text(table("1.0", "{xx: 0.01, yy: .inf, zz: 0.1}")),
                 "link 2 ('link2'): 'inertia.yy' is .inf; only finite numbers are allowed");
  EXPECT_MESSAGE(error_of_text(table("nan")), "'mass' is nan; only finite numbers are allowed");
}

TEST(DhBadInput, MissingRequiredField) {
  const std::string e = error_of_text(
      with(table(), "    alpha: 0.0\n    d: 0.0\n    mass: 1.0\n", "    d: 0.0\n    mass: 1.0\n"));
  EXPECT_MESSAGE(e, "bad.yaml: line 4: link 1 ('upper'): missing required key 'alpha'");
}

TEST(DhBadInput, MissingFile) {
  const std::string e = error_of([] { eldyn::load_dh_yaml("/nonexistent/robot.yaml"); });
  EXPECT_EQ(e, "/nonexistent/robot.yaml: no such file");
}

TEST(DhBadInput, MalformedYaml) {
  const std::string e = error_of_text(with(table(), "com: [-0.5, 0.0, 0.0]", "com: [-0.5, 0.0"));
  EXPECT_MESSAGE(e, "bad.yaml: line ");
  EXPECT_MESSAGE(e, ": malformed YAML: ");
}

TEST(DhBadInput, DeepNestingIsNamed) {
  // yaml-cpp stops at its depth limit (500 in Debian's 0.7) with the message "bad file": the
  // depth is named instead
  const std::string flow = error_of_text("links: " + std::string(100000, '['));
  EXPECT_MESSAGE(flow, "bad.yaml: line 1: YAML nested ");
  EXPECT_MESSAGE(flow, " levels deep, the parser's limit: not a DH table");
  std::string block = "links:\n";
  for (int i = 0; i < 3000; ++i) block += std::string(2 * i, ' ') + "- a:\n";
  EXPECT_MESSAGE(error_of_text(block), " levels deep, the parser's limit: not a DH table");
}

TEST(DhBadInput, EmptyLinks) {
  const std::string e = error_of_text("convention: modified_dh\nname: none\nlinks: []\n");
  EXPECT_MESSAGE(e, "bad.yaml: line 3: 'links' is empty; a DH table needs at least one link");
}

TEST(DhBadInput, NegativeMass) {
  EXPECT_MESSAGE(error_of_text(table("-2.5")),
                 "bad.yaml: line 16: link 2 ('link2'): mass must be >= 0, got -2.5");
}

TEST(DhBadInput, TriangleInequalityIsAnErrorUnlessAllowed) {
  const std::string tensor = "{xx: 0.01, yy: 0.01, zz: 0.1}";
  const std::string e = error_of_text(table("1.0", tensor));
  EXPECT_MESSAGE(e, "bad.yaml: link 2 ('link2'): inertia tensor violates the triangle inequality");
  const std::string allowed = table("1.0", tensor + "\n    allow_nonphysical_inertia: true");
  const eldyn::Model model = eldyn::load_dh_yaml_string(allowed, {}, "bad.yaml");
  ASSERT_EQ(model.warnings().size(), 1u);
  EXPECT_MESSAGE(model.warnings()[0], "link 2 ('link2'): inertia tensor violates the triangle");
}

TEST(DhBadInput, FrictionGivenTwice) {
  const std::string e =
      error_of_text(table("1.0",
                          "{xx: 0.01, yy: 0.1, zz: 0.1}\n    motor: {G: 10, B: 0.1}\n"
                          "    friction: {viscous: 1.0}"));
  EXPECT_MESSAGE(e, "link 2 ('link2'): give friction either joint side ('friction') or motor side");
}

}  // namespace
