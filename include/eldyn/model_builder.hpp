// Building a Model in code: links joined by revolute, prismatic or fixed joints.
//
//   eldyn::ModelBuilder b("two_link", "base");
//   b.set_gravity({0, -9.81, 0});
//   b.add_link({.name = "link1", .parent = "base",
//               .joint = {.name = "joint1", .type = eldyn::JointKind::revolute},
//               .inertia = {2.0, {0.5, 0, 0}, Eigen::Matrix3d::Identity() * 0.2}});
//   b.add_link({.name = "link2", .parent = "link1",
//               .joint = {.name = "joint2", .type = eldyn::JointKind::revolute,
//                         .placement = eldyn::Pose(Eigen::Translation3d(1, 0, 0))},
//               .inertia = {1.0, {0.4, 0, 0}, Eigen::Matrix3d::Identity() * 0.1}});
//   eldyn::Model model = b.build();
//
// (a planar arm in the x-y plane, both joints about z; tests/test_model_builder_example.cpp
// compiles this code. The members a designated initializer leaves out keep their defaults, on
// which g++ -Wextra warns: -Wno-missing-field-initializers.)
//
// Links welded by a fixed joint are merged into their parent body: mass, centre of mass and
// inertia are lumped (parallel-axis theorem) and the link stays reachable as a Frame.
// build() validates everything and throws one ModelError listing every problem, one line each,
// naming the link or joint at fault: non-finite numbers, zero axes, unknown or repeated names,
// mass < 0, an inertia that is not symmetric, not positive semi-definite or violates the
// triangle inequality (I_xx + I_yy >= I_zz and permutations, on the principal moments), mimic
// joints that cannot be resolved, joints that move no inertia (M singular). Non-physical
// inertia can be accepted knowingly (BuildOptions or LinkSpec::allow_nonphysical_inertia): it
// then becomes a warning in Model::warnings().
//
// Rounding is not a violation: a principal-moment condition (l_min >= 0, l_a + l_b >= l_c) that
// fails by less than kInertiaTolerance * max(l_1 + l_2 + l_3, m L^2) holds, with L the model's
// length scale (the largest distance between a joint and its parent or a centre of mass and
// its joint). A link of 2 kg written as ixx = izz = 0, iyy = 4e-18 is a rod, not an error.
//
// Mimic joints: JointSpec::mimic names the master; chains are multiplied out (q_a = m_a q_b +
// o_a, q_b = m_b q_c + o_b: q_a = m_a m_b q_c + m_a o_b + o_a). The coordinates are the
// independent joints (Model::n()); model.hpp says how every quantity is reduced.
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <map>
#include <string>
#include <vector>

namespace eldyn {

enum class JointKind { revolute, prismatic, fixed };

/// The joint that attaches a link to its parent link.
struct JointSpec {
  std::string name;
  JointKind type = JointKind::fixed;
  Pose placement = Pose::Identity();                ///< child frame in parent, q=0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< in the child frame; normalised by build()
  double rotor_inertia = 0;                         ///< reflected G^2 Jm, kg m^2
  Friction friction;
  JointLimits limits;
  /// The joint this one mimics, q = mimic_multiplier q_master + mimic_offset (URDF <mimic>);
  /// empty: an independent joint, a coordinate.
  std::string mimic;
  double mimic_multiplier = 1;
  double mimic_offset = 0;  ///< rad or m
};

/// One link and the joint to its parent.
struct LinkSpec {
  std::string name;
  std::string parent;  ///< an earlier link, or the root
  JointSpec joint;
  RigidInertia inertia;                    ///< in this link's frame
  bool allow_nonphysical_inertia = false;  ///< accept this link's inertia with a warning
  std::string element;  ///< how to name it in messages (default: "link '<name>'")
};

/// The relative tolerance on the inertia conditions (see above): violations smaller than this
/// are rounding.
inline constexpr double kInertiaTolerance = 1e-9;

/// How messages name the options that fix a problem.
enum class Vocabulary {
  library,       ///< "BuildOptions::allow_nonphysical_inertia", "UrdfOptions::locked_joints"
  command_line,  ///< "--allow-nonphysical", "--lock JOINT=VALUE" (the eldyn tool)
};

struct BuildOptions {
  /// Accept every non-physical inertia (negative eigenvalue, triangle inequality, mass 0 with
  /// inertia) with a warning instead of an error. Non-finite numbers and mass < 0 stay errors.
  bool allow_nonphysical_inertia = false;
  /// Drop the joints' friction (damping and Coulomb friction of the file): tau_f = 0.
  bool ignore_friction = false;
  /// How messages name the options.
  Vocabulary vocabulary = Vocabulary::library;
};

/// How `vocabulary` names the option that accepts non-physical inertia, and the one that locks
/// joints (with "JOINT=VALUE" for the command line).
ELDYN_API std::string allow_nonphysical_option(Vocabulary vocabulary);
ELDYN_API std::string lock_option(Vocabulary vocabulary, const std::vector<std::string>& joints);

class ELDYN_API ModelBuilder {
 public:
  explicit ModelBuilder(std::string model_name, std::string root_name = "world");

  /// Where the model comes from (used as the prefix of every error message) and its convention.
  ModelBuilder& set_source(std::string source, std::string convention);
  ModelBuilder& set_gravity(const Eigen::Vector3d& g0);
  /// Mass properties of the root link, in its frame (reported only: the root is fixed).
  ModelBuilder& set_root_inertia(const RigidInertia& inertia);
  ModelBuilder& add_link(LinkSpec link);
  /// A massless frame welded to `parent`.
  ModelBuilder& add_frame(const std::string& name, const std::string& parent, const Pose& pose);
  /// A warning the model carries (Model::warnings()), e.g. a loader's: something of the
  /// source the model does not represent (a joint spring), a sub-tree the tips drop.
  ModelBuilder& add_warning(std::string warning);

  /// Validates and builds; throws ModelError.
  Model build(const BuildOptions& options = {}) const;

 private:
  // the steps of build()
  void check_root(Model& model, double length) const;
  std::vector<std::vector<int>> check_links(const BuildOptions& options, double length,
                                            std::vector<std::string>& warnings,
                                            std::vector<std::string>& problems,
                                            size_t& nonphysical) const;
  std::map<std::string, int> link_index(std::vector<std::string>& problems) const;
  void check_link(const LinkSpec& link, const BuildOptions& options, double length,
                  std::vector<std::string>& warnings, std::vector<std::string>& problems,
                  size_t& nonphysical) const;
  void place_links(const std::vector<std::vector<int>>& children, const BuildOptions& options,
                   Model& model, std::vector<std::string>& problems) const;
  bool is_parent_known(const LinkSpec& link) const;
  void resolve_mimics(Model& model, std::vector<std::string>& problems) const;
  void check_nonsingular(const Model& model, const BuildOptions& options,
                         std::vector<std::string>& problems) const;
  double length_scale() const;

  std::string name_, root_, source_ = "<code>", convention_ = "code";
  Eigen::Vector3d gravity_{0, 0, -9.81};
  RigidInertia root_inertia_;
  std::vector<LinkSpec> links_;
  std::vector<std::string> warnings_;
};

}  // namespace eldyn
