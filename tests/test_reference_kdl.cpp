// The URDF loader and the textbook Euler-Lagrange path against Orocos KDL 1.5.1
// (tests/data/reference_kdl.json: M, C(q,qd) qd, g and RNE tau on the chain root..tip of every
// chain robot, rigid bodies only, gravity (0, 0, -9.81) in the root link).
//
// The reference has no friction, but URDF <dynamics damping> becomes viscous friction here, so
// tau is compared as data.tau - data.tau_f (= M qdd + C qd + g), and tau_f is checked to be
// exactly the damping times qd: the model is the file as loaded, nothing is zeroed.
//
// Tip semantics: the reference chains include the links welded below the tip (PR2: the 0.58 kg
// palm under r_wrist_roll_link; Sawyer: right_hand under right_l6). Loaded with them lumped
// (UrdfOptions::tips), eldyn agrees to ~2e-15; without them PR2 is off by 1 % and Sawyer by
// 2e-8.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

namespace {

using nlohmann::json;

const json& reference() {
  static const json ref = [] {
    std::ifstream f(std::string(ELDYN_TEST_DATA_DIR) + "/reference_kdl.json");
    return f ? json::parse(f) : json::object();
  }();
  return ref;
}

std::vector<std::string> model_files() {
  std::vector<std::string> files;
  if (reference().contains("models"))
    for (const auto& [file, entry] : reference()["models"].items()) files.push_back(file);
  return files;
}

// Bundled robots are in models/, the others in tests/data/urdf/.
std::string urdf_path(const std::string& file) {
  const std::string bundled = std::string(ELDYN_MODELS_DIR) + "/" + file;
  if (std::filesystem::exists(bundled)) return bundled;
  return std::string(ELDYN_TEST_DATA_DIR) + "/urdf/" + file;
}

// Published parameter sets whose inertias are not physical (see tests/data/SOURCES.md).
const std::set<std::string> nonphysical = {"puma560.urdf", "puma560_akb.urdf", "stanford.urdf",
                                           "sawyer_arm.urdf"};

Eigen::VectorXd vec(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Eigen::MatrixXd mat(const json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j[0].size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) m.row(r) = vec(j[static_cast<size_t>(r)]).transpose();
  return m;
}

// |a - ref| / max(|ref|, 1e-12): relative error, absolute near zero.
double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-12);
}

eldyn::UrdfOptions options_for(const std::string& file, const json& entry) {
  eldyn::UrdfOptions opt;
  opt.root = entry["root"].get<std::string>();
  opt.tips = {entry["tip"].get<std::string>()};
  opt.gravity = vec(entry["gravity"]);
  opt.build.allow_nonphysical_inertia = nonphysical.count(file) > 0;
  return opt;
}

class ReferenceKdlChain : public ::testing::TestWithParam<std::string> {};

TEST(ReferenceKdlData, CoversTheChainRobots) {
  EXPECT_EQ(model_files().size(), 11u);
}

TEST_P(ReferenceKdlChain, JointNamesInOrder) {
  const json& entry = reference()["models"][GetParam()];
  const eldyn::Model model =
      eldyn::load_urdf(urdf_path(GetParam()), options_for(GetParam(), entry));
  EXPECT_EQ(model.joint_names(), entry["joints"].get<std::vector<std::string>>());
  EXPECT_EQ(model.root_name(), entry["root"].get<std::string>());
}

TEST_P(ReferenceKdlChain, NonPhysicalInertiaOnlyWhereKnown) {
  const json& entry = reference()["models"][GetParam()];
  eldyn::UrdfOptions opt = options_for(GetParam(), entry);
  if (nonphysical.count(GetParam()) == 0) {
    EXPECT_TRUE(eldyn::load_urdf(urdf_path(GetParam()), opt).warnings().empty());
    return;
  }
  EXPECT_FALSE(eldyn::load_urdf(urdf_path(GetParam()), opt).warnings().empty());
  opt.build.allow_nonphysical_inertia = false;
  if (GetParam() == "sawyer_arm.urdf") {
    // its violations are 1e-8 placeholder tensors beside 5 kg links: negligible, accepted with
    // a warning without the option
    const eldyn::Model m = eldyn::load_urdf(urdf_path(GetParam()), opt);
    ASSERT_FALSE(m.warnings().empty());
    EXPECT_NE(m.warnings()[0].find("negligible beside the model's inertia"), std::string::npos)
        << m.warnings()[0];
    return;
  }
  EXPECT_THROW(eldyn::load_urdf(urdf_path(GetParam()), opt), eldyn::ModelError);
}

TEST_P(ReferenceKdlChain, MatchesMCqdGTau) {
  const json& entry = reference()["models"][GetParam()];
  const eldyn::Model model =
      eldyn::load_urdf(urdf_path(GetParam()), options_for(GetParam(), entry));
  eldyn::Data data(model);
  for (const auto& [name, s] : entry["states"].items()) {
    SCOPED_TRACE("state " + name);
    const Eigen::VectorXd q = vec(s["q"]), qd = vec(s["qd"]), qdd = vec(s["qdd"]);
    eldyn::lagrange::inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_LT(rel_err(data.M, mat(s["M"])), 1e-9);
    EXPECT_LT(rel_err(data.C * qd, vec(s["Cqd"])), 1e-9);
    EXPECT_LT(rel_err(data.g, vec(s["g"])), 1e-9);
    // rigid-body tau: the URDF damping is the only friction, tau_f = b qd
    EXPECT_LT(rel_err(data.tau - data.tau_f, vec(s["tau"])), 1e-9);
    for (int i = 0; i < model.n(); ++i)
      EXPECT_DOUBLE_EQ(data.tau_f[i], model.body(i).friction.viscous * qd[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(ReferenceKdl, ReferenceKdlChain, ::testing::ValuesIn(model_files()),
                         [](const auto& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

}  // namespace
