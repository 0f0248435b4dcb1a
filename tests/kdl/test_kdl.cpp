// Cross-check of eldyn against Orocos KDL 1.5.1 on real robot URDFs.
//
// The KDL side does not use eldyn's URDF loader: each file is parsed with urdfdom and turned
// into a KDL::Tree the way ROS kdl_parser does it (kdl_parser is not packaged by Debian, so
// its conversion is re-written below), and the chain root..tip is cut out of the tree with
// KDL::Tree::getChain. KDL's chain holds only the links on the path root..tip; eldyn's loader
// (UrdfOptions::tips) keeps the joints on that path movable and lumps into each kept link
// whatever hangs from it through fixed joints only (side branches, and links below the tip).
// To compare the same rigid bodies, the converter lumps those welded off-path links into the
// inertia of the path link they hang from (KDL::RigidBodyInertia transformation and addition),
// as the generator of the reference data did ("fixed side branches lumped into their parent").
// Sub-trees behind another movable joint are dropped by both.
//
// Compared, at 100 random states per model (q within the joint limits, [-pi, pi] for
// continuous joints, qd and qdd in [-2, 2]):
// clang-format off
//   M(q)               KDL::ChainDynParam::JntToMass      vs eldyn::lagrange::mass_matrix
//   C(q, qd) qd        KDL::ChainDynParam::JntToCoriolis  vs data.C qd (lagrange::coriolis_matrix)
//   g(q)               KDL::ChainDynParam::JntToGravity   vs lagrange::gravity
//   tau = M qdd + C qd + g
//                      KDL::ChainIdSolver_RNE             vs lagrange::inverse_dynamics, the
//                      file's friction dropped (BuildOptions::ignore_friction: KDL has none)
//   tip pose           KDL::ChainFkSolverPos_recursive    vs eldyn::frame_pose
//   tip Jacobian       KDL::ChainJntToJacSolver           vs eldyn::frame_jacobian
//                      (both: reference point at the tip origin, root-frame axes, rows [v; w])
//   tip Jacobian rate  KDL::ChainJntToJacDotSolver,       vs eldyn::point_jacobian_dot at the
//                      HYBRID (root axes, tip origin)        tip origin
//   lumped bodies      sum of KDL segment inertias welded to each joint, in the root frame,
//                      vs eldyn's body mass, data.com_world, data.I_world
// clang-format on
// Gravity (0, 0, -9.81) in the root frame for both.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <kdl/tree.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "urdf_to_kdl.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kStates = 100;

// Tolerances (relative, see rel_err; FK absolute in m and for the rotation matrix entries).
constexpr double kTolDynamics = 1e-9;     // M, C qd, g, tau
constexpr double kTolKinematics = 1e-10;  // tip pose, J, Jdot
constexpr double kTolInertia = 1e-10;     // lumped body mass, com, inertia

// ||a - b|| / max(||b||, 1e-12 scale): relative to the KDL value b, with a floor for b ~ 0.
double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale = 1.0) {
  return (a - b).norm() / std::max(b.norm(), 1e-12 * scale);
}

std::string find_model(const std::string& file) {
  const std::string dirs[] = {std::string(ELDYN_MODELS_DIR),
                              std::string(ELDYN_TEST_DATA_DIR) + "/urdf",
                              std::string(ELDYN_TEST_DATA_DIR) + "/real"};
  for (const std::string& dir : dirs) {
    const std::string path = dir + "/" + file;
    if (std::filesystem::exists(path)) return path;
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// URDF -> KDL, after ROS kdl_parser (kdl_parser.cpp: toKdl, addChildrenToTree).

using eldyn_kdl::KdlModel;

KdlModel build_kdl(const std::string& path, const std::string& root, const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  if (!urdf) throw std::runtime_error(path + ": urdfdom could not parse it");
  return eldyn_kdl::build_kdl_chain(*urdf, root, tip, path);
}

// ---------------------------------------------------------------------------------------------

struct Case {
  const char* name;  // test name
  const char* file;
  const char* root;
  const char* tip;
};

const Case kCases[] = {
    {"panda", "panda.urdf", "panda_link0", "panda_link8"},
    {"ur5", "ur5.urdf", "world", "wrist_3_link"},
    {"ur10", "ur10.urdf", "world", "wrist_3_link"},
    {"iiwa14", "iiwa14.urdf", "base", "iiwa_link_7"},
    {"gen3", "gen3.urdf", "base_link", "bracelet_link"},
    {"sawyer_arm", "sawyer_arm.urdf", "base", "right_l6"},
    {"pr2_arm", "pr2_arm.urdf", "base_link", "r_wrist_roll_link"},
    {"puma560", "puma560.urdf", "base_link", "link6"},
    {"puma560_akb", "puma560_akb.urdf", "base_link", "link6"},
    {"stanford", "stanford.urdf", "base_link", "link6"},
    {"two_link", "two_link.urdf", "world", "tip"},
    // published files as their authors wrote them (tests/data/real), the arm of each
    {"erd_panda", "erd_panda.urdf", "panda_link0", "panda_link7"},
    {"erd_ur5", "erd_ur5_robot.urdf", "base_link", "wrist_3_link"},
    {"erd_kinova", "erd_kinova.urdf", "j2s6s200_link_base", "j2s6s200_link_6"},
    {"erd_z1", "erd_z1.urdf", "link00", "link06"},
    {"kortex_gen3_lite", "kortex_gen3_lite.urdf", "base_link", "end_effector_link"},
    {"kortex_gen3_2f85", "kortex_gen3_2f85.urdf", "gen3_base_link", "gen3_bracelet_link"},
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file << " " << c.root << ".." << c.tip;
}

Eigen::Vector3d to_eigen(const KDL::Vector& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Matrix3d to_eigen(const KDL::Rotation& R) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = R(i, j);
  return out;
}

template <class T>
std::string to_string(const T& printable) {
  std::ostringstream out;
  out << printable;
  return out.str();
}

Eigen::Matrix3d to_eigen(const KDL::RotationalInertia& I) {
  Eigen::Matrix3d out;
  for (int j = 0; j < 3; ++j) {
    KDL::Vector e = KDL::Vector::Zero();
    e(j) = 1;
    out.col(j) = to_eigen(I * e);
  }
  return out;
}

class KdlCrossCheck : public ::testing::TestWithParam<Case> {};

TEST_P(KdlCrossCheck, DynamicsAndKinematicsAgree) {
  const Case& c = GetParam();
  const std::string path = find_model(c.file);
  ASSERT_FALSE(path.empty()) << c.file << " found neither in " ELDYN_MODELS_DIR " nor in "
                             << ELDYN_TEST_DATA_DIR "/urdf";

  // --- KDL, independently of eldyn's loader ---
  const KdlModel kdl = build_kdl(path, c.root, c.tip);
  const KDL::Chain& chain = kdl.chain;
  const int n = static_cast<int>(chain.getNrOfJoints());
  const KDL::Vector gravity(0, 0, -9.81);
  KDL::ChainDynParam dyn(chain, gravity);
  KDL::ChainIdSolver_RNE rne(chain, gravity);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::ChainJntToJacDotSolver jacdot(chain);
  jacdot.setHybridRepresentation();  // ref frame: base, ref point: end effector (tip origin)

  // --- eldyn ---
  eldyn::UrdfOptions options;
  options.root = c.root;
  options.tips = {c.tip};
  options.build.allow_nonphysical_inertia = true;
  options.build.ignore_friction = true;  // KDL has no friction: tau_f must then be 0
  const eldyn::Model model = eldyn::load_urdf(path, options);
  eldyn::Data data(model);
  ASSERT_EQ(model.n(), n) << "eldyn and the KDL chain have different numbers of joints";
  EXPECT_EQ(model.joint_names(), kdl.joint_names) << "q order differs from the chain order";
  // eldyn's index of KDL's joint i (by name; the orders should agree, but don't rely on it).
  std::vector<int> perm(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    perm[static_cast<size_t>(i)] = model.joint_index(kdl.joint_names[static_cast<size_t>(i)]);
  const int tip_frame = model.frame_index(c.tip);
  const int tip_body = model.frames()[static_cast<size_t>(tip_frame)].body;

  // KDL segment -> eldyn body it is welded to (-1: welded to the root), for the lumping check.
  std::vector<int> seg_body;
  {
    int body = -1, joint = 0;
    for (const KDL::Segment& seg : chain.segments) {
      if (seg.getJoint().getType() != KDL::Joint::None) body = perm[static_cast<size_t>(joint++)];
      seg_body.push_back(body);
    }
  }

  std::mt19937 rng(20240601u + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> unit(0.0, 1.0), vel(-2.0, 2.0);

  KDL::JntArray q(n), qd(n), qdd(n), cor(n), grav(n), tau(n);
  KDL::JntSpaceInertiaMatrix H(n);
  KDL::Jacobian J(n), Jd(n);
  KDL::Frame F;
  const KDL::Wrenches no_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  Eigen::VectorXd qe(n), qde(n), qdde(n);
  eldyn::Matrix6X Je(6, n), Jde(6, n);

  struct Worst {
    double M = 0, Cqd = 0, g = 0, tau = 0, fk = 0, J = 0, Jdot = 0, body = 0, oracle = 0;
  } worst;

  for (int s = 0; s < kStates; ++s) {
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<size_t>(i);
      q(static_cast<unsigned>(i)) = kdl.lower[k] + (kdl.upper[k] - kdl.lower[k]) * unit(rng);
      qd(static_cast<unsigned>(i)) = vel(rng);
      qdd(static_cast<unsigned>(i)) = vel(rng);
    }
    for (int i = 0; i < n; ++i) {
      qe(perm[static_cast<size_t>(i)]) = q(static_cast<unsigned>(i));
      qde(perm[static_cast<size_t>(i)]) = qd(static_cast<unsigned>(i));
      qdde(perm[static_cast<size_t>(i)]) = qdd(static_cast<unsigned>(i));
    }
    // eldyn's quantities, re-ordered to KDL's joint order.
    auto vec = [&](const Eigen::VectorXd& v) {
      Eigen::VectorXd out(n);
      for (int i = 0; i < n; ++i) out(i) = v(perm[static_cast<size_t>(i)]);
      return out;
    };
    auto cols = [&](const Eigen::MatrixXd& m) {
      Eigen::MatrixXd out(m.rows(), n);
      for (int i = 0; i < n; ++i) out.col(i) = m.col(perm[static_cast<size_t>(i)]);
      return out;
    };

    // --- KDL ---
    ASSERT_GE(dyn.JntToMass(q, H), 0);
    ASSERT_GE(dyn.JntToCoriolis(q, qd, cor), 0);
    ASSERT_GE(dyn.JntToGravity(q, grav), 0);
    ASSERT_GE(rne.CartToJnt(q, qd, qdd, no_wrenches, tau), 0);
    ASSERT_GE(fk.JntToCart(q, F), 0);
    ASSERT_GE(jac.JntToJac(q, J), 0);
    ASSERT_GE(jacdot.JntToJacDot(KDL::JntArrayVel(q, qd), Jd), 0);
    // KDL against itself: RNE tau = M qdd + C qd + g (guards the oracle).
    worst.oracle =
        std::max(worst.oracle, rel_err(H.data * qdd.data + cor.data + grav.data, tau.data));

    // --- eldyn: dynamics ---
    eldyn::lagrange::mass_matrix(model, data, qe);
    Eigen::MatrixXd Me = cols(data.M);
    Eigen::MatrixXd Mk(n, n);
    for (int i = 0; i < n; ++i) Mk.row(i) = Me.row(perm[static_cast<size_t>(i)]);
    worst.M = std::max(worst.M, rel_err(Mk, H.data));

    eldyn::lagrange::coriolis_matrix(model, data, qe, qde);
    worst.Cqd = std::max(worst.Cqd, rel_err(vec(data.C * qde), cor.data));

    eldyn::lagrange::gravity(model, data, qe);
    worst.g = std::max(worst.g, rel_err(vec(data.g), grav.data));

    // URDF <dynamics damping/friction> is friction in eldyn (tau_f); KDL has no friction.
    eldyn::lagrange::inverse_dynamics(model, data, qe, qde, qdde);
    EXPECT_EQ(data.tau_f.norm(), 0.0) << "friction not dropped by BuildOptions::ignore_friction";
    worst.tau = std::max(worst.tau, rel_err(vec(data.tau), tau.data));

    // --- eldyn: kinematics of the tip ---
    const Eigen::Isometry3d X_tip = eldyn::frame_pose(model, data, qe, tip_frame);
    worst.fk = std::max({worst.fk, (X_tip.translation() - to_eigen(F.p)).norm(),
                         (X_tip.linear() - to_eigen(F.M)).norm()});
    eldyn::frame_jacobian(model, data, qe, tip_frame, Je);
    worst.J = std::max(worst.J, rel_err(cols(Je), J.data));
    eldyn::point_jacobian_dot(model, data, qe, qde, tip_body, X_tip.translation(), Jde);
    worst.Jdot = std::max(worst.Jdot, rel_err(cols(Jde), Jd.data));

    // --- the rigid bodies: KDL segments welded to each eldyn body, in the root frame ---
    std::vector<KDL::RigidBodyInertia> lumped(static_cast<size_t>(n),
                                              KDL::RigidBodyInertia::Zero());
    for (unsigned k = 0; k < chain.getNrOfSegments(); ++k) {
      if (seg_body[k] < 0) continue;
      KDL::Frame X_seg;
      ASSERT_GE(fk.JntToCart(q, X_seg, static_cast<int>(k) + 1), 0);
      lumped[static_cast<size_t>(seg_body[k])] =
          lumped[static_cast<size_t>(seg_body[k])] + X_seg * chain.getSegment(k).getInertia();
    }
    for (int b = 0; b < n; ++b) {
      KDL::RigidBodyInertia& Ik = lumped[static_cast<size_t>(b)];
      const auto k = static_cast<size_t>(b);
      const double m = Ik.getMass();
      const double me = model.body(b).inertia.mass;
      // massless body: only the rotational inertia (about the root origin = about anything)
      const KDL::Vector com = m > 0 ? Ik.getCOG() : KDL::Vector::Zero();
      const Eigen::Matrix3d Ic = to_eigen(Ik.RefPoint(com).getRotationalInertia());
      const double err = std::max({std::abs(me - m) / std::max(m, 1e-12),
                                   m > 0 ? (data.com_world[k] - to_eigen(com)).norm() : 0.0,
                                   rel_err(data.I_world[k], Ic)});
      if (err > kTolInertia && worst.body <= kTolInertia) {  // say which body, once
        const Eigen::IOFormat row(6, 0, " ", "; ", "", "", "[", "]");
        std::printf(
            "[ KDL      ] %s body %s: eldyn m %.9g com %s I %s\n"
            "[ KDL      ] %*s     KDL m %.9g com %s I %s\n",
            c.name, model.body(b).name.c_str(), me,
            to_string(data.com_world[k].transpose().format(row)).c_str(),
            to_string(data.I_world[k].format(row)).c_str(),
            static_cast<int>(std::strlen(c.name) + model.body(b).name.size() + 6), "", m,
            to_string(to_eigen(com).transpose().format(row)).c_str(),
            to_string(Ic.format(row)).c_str());
      }
      worst.body = std::max(worst.body, err);
    }
  }

  std::printf(
      "[ KDL      ] %-12s n=%d  M %.1e  Cqd %.1e  g %.1e  tau %.1e  | fk %.1e  J %.1e  Jdot %.1e"
      "  | bodies %.1e  | KDL self %.1e\n",
      c.name, n, worst.M, worst.Cqd, worst.g, worst.tau, worst.fk, worst.J, worst.Jdot, worst.body,
      worst.oracle);
  for (const std::string& l : kdl.lumped) std::printf("[ KDL      ]   lumped %s\n", l.c_str());

  EXPECT_LE(worst.oracle, 1e-10) << "KDL's RNE and ChainDynParam disagree";
  EXPECT_LE(worst.body, kTolInertia) << "eldyn and KDL do not carry the same rigid bodies";
  EXPECT_LE(worst.M, kTolDynamics);
  EXPECT_LE(worst.Cqd, kTolDynamics);
  EXPECT_LE(worst.g, kTolDynamics);
  EXPECT_LE(worst.tau, kTolDynamics);
  EXPECT_LE(worst.fk, kTolKinematics);
  EXPECT_LE(worst.J, kTolKinematics);
  EXPECT_LE(worst.Jdot, kTolKinematics);
}

// The oracle itself: this converter + KDL reproduce tests/data/reference_kdl.json, computed with
// KDL's Python bindings on chains built by another converter (the reference generator's).
TEST_P(KdlCrossCheck, OracleReproducesReferenceData) {
  const Case& c = GetParam();
  const std::string path = find_model(c.file);
  ASSERT_FALSE(path.empty()) << c.file << " not found";
  const std::string json_path = std::string(ELDYN_TEST_DATA_DIR) + "/reference_kdl.json";
  std::ifstream file(json_path);
  if (!file) GTEST_SKIP() << json_path << " is absent";
  const nlohmann::json all = nlohmann::json::parse(file);
  if (!all["models"].contains(c.file)) GTEST_SKIP() << c.file << " has no reference data";
  const nlohmann::json& ref = all["models"][c.file];
  ASSERT_EQ(ref["root"].get<std::string>(), c.root);
  ASSERT_EQ(ref["tip"].get<std::string>(), c.tip);

  const KdlModel kdl = build_kdl(path, c.root, c.tip);
  const int n = static_cast<int>(kdl.chain.getNrOfJoints());
  const std::vector<std::string> names = ref["joints"].get<std::vector<std::string>>();
  ASSERT_EQ(names, kdl.joint_names);
  const auto g0 = ref["gravity"].get<std::vector<double>>();
  const KDL::Vector gravity(g0.at(0), g0.at(1), g0.at(2));
  KDL::ChainDynParam dyn(kdl.chain, gravity);
  KDL::ChainIdSolver_RNE rne(kdl.chain, gravity);
  const KDL::Wrenches no_wrenches(kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());

  auto vec = [&](const nlohmann::json& j) {
    const auto v = j.get<std::vector<double>>();
    EXPECT_EQ(static_cast<int>(v.size()), n);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), n));
  };
  double worst_M = 0, worst_Cqd = 0, worst_g = 0, worst_tau = 0;
  for (const auto& [state, s] : ref["states"].items()) {
    KDL::JntArray q(n), qd(n), qdd(n), cor(n), grav(n), tau(n);
    KDL::JntSpaceInertiaMatrix H(n);
    q.data = vec(s["q"]);
    qd.data = vec(s["qd"]);
    qdd.data = vec(s["qdd"]);
    Eigen::MatrixXd M_ref(n, n);
    for (int i = 0; i < n; ++i) M_ref.row(i) = vec(s["M"][static_cast<size_t>(i)]).transpose();
    ASSERT_GE(dyn.JntToMass(q, H), 0);
    ASSERT_GE(dyn.JntToCoriolis(q, qd, cor), 0);
    ASSERT_GE(dyn.JntToGravity(q, grav), 0);
    ASSERT_GE(rne.CartToJnt(q, qd, qdd, no_wrenches, tau), 0);
    worst_M = std::max(worst_M, rel_err(H.data, M_ref));
    worst_Cqd = std::max(worst_Cqd, rel_err(cor.data, vec(s["Cqd"])));
    worst_g = std::max(worst_g, rel_err(grav.data, vec(s["g"])));
    worst_tau = std::max(worst_tau, rel_err(tau.data, vec(s["tau"])));
  }
  std::printf(
      "[ KDL      ] %-12s this KDL chain vs reference_kdl.json: M %.1e  Cqd %.1e  g %.1e"
      "  tau %.1e\n",
      c.name, worst_M, worst_Cqd, worst_g, worst_tau);
  EXPECT_LE(worst_M, kTolDynamics);
  EXPECT_LE(worst_Cqd, kTolDynamics);
  EXPECT_LE(worst_g, kTolDynamics);
  EXPECT_LE(worst_tau, kTolDynamics);
}

INSTANTIATE_TEST_SUITE_P(Robots, KdlCrossCheck, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
