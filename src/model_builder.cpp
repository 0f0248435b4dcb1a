// ModelBuilder: validation, fixed-joint lumping and depth-first ordering of the tree.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <eldyn/data.hpp>
#include <eldyn/error.hpp>
#include <eldyn/model_builder.hpp>
#include <eldyn/recursive/mass_matrix.hpp>
#include <functional>
#include <map>
#include <sstream>

#include "recursive/tree.hpp"

namespace eldyn {
namespace {

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string element_of(const LinkSpec& link) {
  return link.element.empty() ? "link '" + link.name + "'" : link.element;
}

std::string joint_element(const LinkSpec& link) {
  return "joint '" + link.joint.name + "'";
}

bool finite(const Pose& X) {
  return X.matrix().allFinite();
}

// The verdict on a link's inertia: `fatal` for non-finite numbers and mass < 0 (never
// accepted), `nonphysical` for a tensor that violates the physical conditions by more than
// rounding (accepted on request); both empty when physical. `length`: the model's length scale.
struct InertiaVerdict {
  std::string fatal, nonphysical;
  double violation = 0;  ///< by how much (kg m^2) the failed condition fails
};

InertiaVerdict check_inertia(const RigidInertia& I, double length) {
  if (!std::isfinite(I.mass) || !I.com.allFinite() || !I.inertia.allFinite())
    return {"inertial contains a non-finite number", ""};
  if (I.mass < 0) return {"mass is negative (" + fmt(I.mass) + " kg)", ""};
  const double scale = I.inertia.cwiseAbs().maxCoeff();
  if ((I.inertia - I.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    return {"", "inertia tensor is not symmetric"};
  // principal moments l0 <= l1 <= l2; rounding: kInertiaTolerance max(sum l, m L^2)
  const Eigen::Vector3d l =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I.inertia, Eigen::EigenvaluesOnly)
          .eigenvalues();
  const double tol =
      kInertiaTolerance * std::max(l.cwiseAbs().sum(), I.mass * length * length) + 1e-300;
  if (l[0] < -tol)
    return {"",
            "inertia tensor is not positive semi-definite (principal moments " + fmt(l[0]) + ", " +
                fmt(l[1]) + ", " + fmt(l[2]) + ")",
            -l[0]};
  if (l[0] + l[1] < l[2] - tol)
    return {"",
            "inertia tensor violates the triangle inequality (principal moments " + fmt(l[0]) +
                " + " + fmt(l[1]) + " < " + fmt(l[2]) + ")",
            l[2] - l[0] - l[1]};
  if (I.mass == 0 && scale > 0) return {"", "mass is 0 but the inertia tensor is not", l[2]};
  return {};
}

// A violation smaller than this times the model's largest link inertia is negligible: no
// computation can see it (a 1e-8 placeholder tensor on a dummy link of a 20 kg arm). It is
// accepted with a warning, without allow_nonphysical_inertia (docs/formats.md, "Inertia").
constexpr double kNegligibleInertia = 1e-6;

// The model's largest link inertia: max over the links of max(l_1 + l_2 + l_3, m L^2).
double largest_link_inertia(const std::vector<LinkSpec>& links, double length) {
  double S = 0;
  for (const LinkSpec& link : links) {
    const RigidInertia& I = link.inertia;
    const double s = std::max(I.inertia.trace(), I.mass * length * length);
    if (std::isfinite(s)) S = std::max(S, s);
  }
  return S;
}

void check_joint(const std::string& where, const JointSpec& j) {
  if (!finite(j.placement)) throw ModelError(where + ": origin contains a non-finite number");
  const Eigen::Matrix3d& R = j.placement.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9)
    throw ModelError(where + ": origin rotation is not orthonormal");
  if (j.type == JointKind::fixed) return;
  if (!j.axis.allFinite()) throw ModelError(where + ": axis contains a non-finite number");
  if (j.axis.stableNorm() < 1e-12) throw ModelError(where + ": axis is the zero vector");
  if (!std::isfinite(j.rotor_inertia) || j.rotor_inertia < 0)
    throw ModelError(where + ": rotor inertia must be a finite number >= 0, got " +
                     fmt(j.rotor_inertia));
  const Friction& f = j.friction;
  if (!std::isfinite(f.viscous) || !std::isfinite(f.coulomb_pos) || !std::isfinite(f.coulomb_neg) ||
      !std::isfinite(f.offset))
    throw ModelError(where + ": friction contains a non-finite number");
  if (f.viscous < 0)
    throw ModelError(where + ": viscous friction is negative (" + fmt(f.viscous) + ")");
  const JointLimits& L = j.limits;
  if (std::isnan(L.lower) || std::isnan(L.upper) || std::isnan(L.velocity) || std::isnan(L.effort))
    throw ModelError(where + ": limits contain NaN");
  if (L.has_position && L.lower > L.upper)
    throw ModelError(where + ": lower limit " + fmt(L.lower) + " exceeds upper limit " +
                     fmt(L.upper));
}

// The joints j whose Cholesky pivot of M vanishes: each moves no inertia that the joints
// before it do not. A vanishing pivot drops its joint and the factorization goes on, so every
// such joint is found at once. Empty when M is positive definite.
std::vector<int> singular_joints(const Eigen::MatrixXd& M_raw) {
  const Eigen::Index n = M_raw.rows();
  // on M / max|M_ii|: the squares of the factorization cannot overflow, whatever the units
  const double scale = std::max(M_raw.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::MatrixXd M = M_raw / scale;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> singular;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = M(j, j) - L.row(j).head(j).squaredNorm();
    if (!(d > 1e-12)) {
      singular.push_back(static_cast<int>(j));
      continue;  // column j of L stays 0: joint j dropped
    }
    L(j, j) = std::sqrt(d);
    for (Eigen::Index i = j + 1; i < n; ++i)
      L(i, j) = (M(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) / L(j, j);
  }
  return singular;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& x : names) s += (s.empty() ? "'" : ", '") + x + "'";
  return s;
}

// The body that a link on a moving joint becomes, its frame at X in the parent body's frame.
Body body_of(const LinkSpec& link, int parent, const Pose& X, const BuildOptions& options) {
  Body b;
  b.name = link.name;
  b.joint_name = link.joint.name;
  b.parent = parent;
  b.joint_type =
      link.joint.type == JointKind::revolute ? JointType::revolute : JointType::prismatic;
  b.placement = X;
  b.axis = link.joint.axis.stableNormalized();  // no overflow for an axis of 1e200
  b.inertia = link.inertia;
  b.rotor_inertia = link.joint.rotor_inertia;
  b.friction = options.ignore_friction ? Friction{} : link.joint.friction;
  b.limits = link.joint.limits;
  return b;
}

// The problems as one message, one line each.
std::string lines(const std::vector<std::string>& problems) {
  std::string s;
  for (const std::string& p : problems) s += (s.empty() ? "" : "\n") + p;
  return s;
}

}  // namespace

std::string allow_nonphysical_option(Vocabulary vocabulary) {
  return vocabulary == Vocabulary::command_line ? "--allow-nonphysical"
                                                : "BuildOptions::allow_nonphysical_inertia";
}

std::string lock_option(Vocabulary vocabulary, const std::vector<std::string>& joints) {
  if (vocabulary == Vocabulary::library) return "UrdfOptions::locked_joints";
  std::string s;
  for (const std::string& j : joints) s += (s.empty() ? "--lock " : " --lock ") + j + "=VALUE";
  return s;
}

ModelBuilder::ModelBuilder(std::string model_name, std::string root_name)
    : name_(std::move(model_name)), root_(std::move(root_name)) {}

ModelBuilder& ModelBuilder::set_source(std::string source, std::string convention) {
  source_ = std::move(source);
  convention_ = std::move(convention);
  return *this;
}

ModelBuilder& ModelBuilder::set_gravity(const Eigen::Vector3d& g0) {
  gravity_ = g0;
  return *this;
}

ModelBuilder& ModelBuilder::set_root_inertia(const RigidInertia& inertia) {
  root_inertia_ = inertia;
  return *this;
}

ModelBuilder& ModelBuilder::add_link(LinkSpec link) {
  links_.push_back(std::move(link));
  return *this;
}

ModelBuilder& ModelBuilder::add_frame(const std::string& name, const std::string& parent,
                                      const Pose& pose) {
  LinkSpec link;
  link.name = name;
  link.parent = parent;
  link.joint.name = name + "_fixed";
  link.joint.type = JointKind::fixed;
  link.joint.placement = pose;
  return add_link(std::move(link));
}

ModelBuilder& ModelBuilder::add_warning(std::string warning) {
  warnings_.push_back(std::move(warning));
  return *this;
}

double ModelBuilder::length_scale() const {
  // the largest joint offset or centre-of-mass distance (finite ones)
  double L = 0;
  for (const LinkSpec& link : links_) {
    const double d = link.joint.placement.translation().norm(), c = link.inertia.com.norm();
    if (std::isfinite(d)) L = std::max(L, d);
    if (std::isfinite(c)) L = std::max(L, c);
  }
  return L;
}

Model ModelBuilder::build(const BuildOptions& options) const {
  Model model;
  model.name_ = name_;
  model.source_ = source_;
  model.convention_ = convention_;
  model.root_name_ = root_;
  model.root_inertia_ = root_inertia_;
  model.warnings_ = warnings_;
  const double length = length_scale();
  check_root(model, length);
  if (!gravity_.allFinite()) throw ModelError(source_ + ": gravity is not a finite vector");
  model.gravity_ = gravity_;
  // every problem of the links at once; then those of the mimic joints and of M
  std::vector<std::string> problems;
  size_t nonphysical = 0;  // of the problems: a non-physical inertia (finite) still lets M be
                           // checked, so its problems come with M's
  const std::vector<std::vector<int>> children =
      check_links(options, length, model.warnings_, problems, nonphysical);
  place_links(children, options, model, problems);
  if (problems.size() > nonphysical) throw ModelError(lines(problems));
  if (model.num_bodies() == 0)
    throw ModelError(source_ + ": the model has no moving joint: " +
                     (links_.empty() ? std::string("it has no joint")
                                     : "its " + std::to_string(links_.size()) +
                                           " joint(s) are fixed or locked") +
                     ", so nothing moves relative to the root '" + root_ +
                     "' (a rigid body: eldyn computes the dynamics of a robot's joints)");
  const int nb = model.num_bodies();
  model.tree_ = std::make_shared<const detail::Tree>(detail::build_tree(model.bodies_));
  // support: k supports i when k is i or an ancestor of i
  model.support_.assign(static_cast<size_t>(nb * nb), 0);
  for (int i = 0; i < nb; ++i)
    for (int k = i; k >= 0; k = model.parent(k))
      model.support_[static_cast<size_t>(i * nb + k)] = 1;
  // a kinematics-only file: no M to check, the dynamics refused by the front door
  model.has_mass_data_ = model.bodies_carry_mass();
  resolve_mimics(model, problems);
  if (problems.size() > nonphysical) throw ModelError(lines(problems));
  if (model.has_mass_data_) check_nonsingular(model, options, problems);
  if (!problems.empty()) throw ModelError(lines(problems));
  return model;
}

void ModelBuilder::check_root(Model& model, double length) const {
  // the root is fixed: its inertia is only reported, so a bad one is a note, not an error
  const InertiaVerdict v = check_inertia(root_inertia_, length);
  const std::string& problem = v.fatal.empty() ? v.nonphysical : v.fatal;
  if (!problem.empty())
    model.root_note_ = "root link '" + root_ + "': " + problem + " (ignored: the root is fixed)";
}

std::vector<std::vector<int>> ModelBuilder::check_links(const BuildOptions& options, double length,
                                                        std::vector<std::string>& warnings,
                                                        std::vector<std::string>& problems,
                                                        size_t& nonphysical) const {
  const std::string src = source_ + ": ";
  const std::map<std::string, int> index = link_index(problems);
  // children lists in insertion order (last entry: the root); a link whose parent is unknown
  // is left out of them (and so not reported again as disconnected)
  std::map<std::string, int> joint_names;
  std::vector<std::vector<int>> children(links_.size() + 1);
  for (size_t l = 0; l < links_.size(); ++l) {
    const LinkSpec& link = links_[l];
    if (!joint_names.emplace(link.joint.name, 0).second)
      problems.push_back(src + joint_element(link) + ": joint name is used twice");
    int p = static_cast<int>(links_.size());
    if (link.parent != root_) {
      const auto it = index.find(link.parent);
      if (it == index.end())
        problems.push_back(src + joint_element(link) + ": parent link '" + link.parent +
                           "' does not exist");
      p = it == index.end() ? -1 : it->second;
    }
    if (p >= 0) children[static_cast<size_t>(p)].push_back(static_cast<int>(l));
    check_link(link, options, length, warnings, problems, nonphysical);
  }
  return children;
}

std::map<std::string, int> ModelBuilder::link_index(std::vector<std::string>& problems) const {
  // every link name non-empty and unique: the first link of a name is the one indexed
  const std::string src = source_ + ": ";
  std::map<std::string, int> index;
  for (size_t l = 0; l < links_.size(); ++l) {
    const LinkSpec& link = links_[l];
    if (link.name.empty())
      problems.push_back(src + "a link has an empty name");
    else if (link.name == root_ || !index.emplace(link.name, static_cast<int>(l)).second)
      problems.push_back(src + element_of(link) + ": link name is used twice");
  }
  return index;
}

void ModelBuilder::check_link(const LinkSpec& link, const BuildOptions& options, double length,
                              std::vector<std::string>& warnings,
                              std::vector<std::string>& problems, size_t& nonphysical) const {
  // the joint's and the inertia's problems, collected
  const std::string src = source_ + ": ";
  try {
    check_joint(src + joint_element(link), link.joint);
  } catch (const ModelError& e) {
    problems.push_back(e.what());
  }
  const InertiaVerdict v = check_inertia(link.inertia, length);
  if (!v.fatal.empty()) problems.push_back(src + element_of(link) + ": " + v.fatal);
  if (v.nonphysical.empty()) return;
  const std::string msg = src + element_of(link) + ": " + v.nonphysical;
  // a violation that no computation can see beside the model's inertia (a placeholder tensor of
  // 1e-8 on a dummy link of a 20 kg arm): accepted, said once
  const double model_inertia = largest_link_inertia(links_, length);
  if (v.violation < kNegligibleInertia * model_inertia) {
    warnings.push_back(msg + " by " + fmt(v.violation) + " kg m^2, negligible beside the model's " +
                       "inertia (" + fmt(model_inertia) + " kg m^2): accepted");
    return;
  }
  if (!(options.allow_nonphysical_inertia || link.allow_nonphysical_inertia)) {
    problems.push_back(
        msg + " (to accept it knowingly: " + allow_nonphysical_option(options.vocabulary) + ")");
    ++nonphysical;
  } else {
    warnings.push_back(msg + "; accepted as published");
  }
}

void ModelBuilder::place_links(const std::vector<std::vector<int>>& children,
                               const BuildOptions& options, Model& model,
                               std::vector<std::string>& problems) const {
  // depth-first walk from the root: a moving joint starts a new body, a fixed joint welds the
  // link to the body of its parent (owner), lumping its inertia there
  struct Placed {
    int body;
    Pose X_body_link;
  };
  std::vector<Placed> placed(links_.size() + 1, {-1, Pose::Identity()});
  std::vector<char> visited(links_.size(), 0);
  model.frames_.push_back({root_, -1, Pose::Identity()});
  std::function<void(int)> visit = [&](int p) {
    for (int l : children[static_cast<size_t>(p)]) {
      const LinkSpec& link = links_[static_cast<size_t>(l)];
      visited[static_cast<size_t>(l)] = 1;
      const Placed& up = placed[static_cast<size_t>(p)];
      const Pose X = up.X_body_link * link.joint.placement;
      if (link.joint.type == JointKind::fixed) {
        placed[static_cast<size_t>(l)] = {up.body, X};
        RigidInertia& I = up.body >= 0 ? model.bodies_[static_cast<size_t>(up.body)].inertia
                                       : model.root_inertia_;
        I = I.lumped_with(link.inertia.transformed(X));
      } else {
        model.bodies_.push_back(body_of(link, up.body, X, options));
        placed[static_cast<size_t>(l)] = {model.num_bodies() - 1, Pose::Identity()};
      }
      const Placed& me = placed[static_cast<size_t>(l)];
      model.frames_.push_back({link.name, me.body, me.X_body_link});
      visit(l);
    }
  };
  visit(static_cast<int>(links_.size()));
  // a link the walk did not reach (below an unknown parent: reported already)
  for (size_t l = 0; l < links_.size(); ++l)
    if (!visited[l] && is_parent_known(links_[l]))
      problems.push_back(source_ + ": " + element_of(links_[l]) + ": not connected to the root '" +
                         root_ + "' (a loop or a second root)");
}

bool ModelBuilder::is_parent_known(const LinkSpec& link) const {
  // up the chain of parents by name: the root reached, or a loop (reported as such) is known;
  // a name no link has is not (that link's problem is reported already)
  const LinkSpec* at = &link;
  for (size_t step = 0; step <= links_.size(); ++step) {
    if (at->parent == root_) return true;
    const auto it = std::find_if(links_.begin(), links_.end(),
                                 [&](const LinkSpec& l) { return l.name == at->parent; });
    if (it == links_.end()) return false;
    at = &*it;
  }
  return true;
}

namespace {

// From the mimic joint `at` up its chain of masters to the independent joint it ends on (left
// in `at`), multiplying out q = gain q_master + offset; what is wrong with the chain, or "".
std::string follow_mimics(const std::map<std::string, const JointSpec*>& spec,
                          const std::map<std::string, int>& body, const JointSpec*& at,
                          double& gain, double& offset) {
  const std::string first_master = at->mimic;
  std::vector<std::string> chain;
  while (!at->mimic.empty()) {
    chain.push_back(at->name);
    offset += gain * at->mimic_offset;
    gain *= at->mimic_multiplier;
    const auto next = spec.find(at->mimic);
    if (std::find(chain.begin(), chain.end(), at->mimic) != chain.end())
      return "mimics '" + first_master + "', and the chain of mimic joints " + quoted_list(chain) +
             " closes on itself: none of them is a coordinate";
    if (next == spec.end())
      return "mimics '" + at->mimic +
             "', which is not a joint of the model (missing, or dropped by the root or the tips)";
    if (!body.count(at->mimic)) return "mimics '" + at->mimic + "', which is a fixed joint";
    if (!std::isfinite(next->second->mimic_multiplier) ||
        !std::isfinite(next->second->mimic_offset))
      return "mimics '" + at->mimic + "', whose multiplier or offset is not finite";
    at = next->second;
  }
  return "";
}

}  // namespace

void ModelBuilder::resolve_mimics(Model& model, std::vector<std::string>& problems) const {
  // the joint specs by name, the moving bodies by joint name
  std::map<std::string, const JointSpec*> spec;
  for (const LinkSpec& link : links_) spec[link.joint.name] = &link.joint;
  std::map<std::string, int> body;
  for (int j = 0; j < model.num_bodies(); ++j)
    body[model.bodies_[static_cast<size_t>(j)].joint_name] = j;
  const int nb = model.num_bodies();
  auto c = std::make_shared<Coupling>();
  c->coordinate.assign(static_cast<size_t>(nb), -1);
  c->gain.assign(static_cast<size_t>(nb), 1.0);
  c->offset.assign(static_cast<size_t>(nb), 0.0);
  for (int j = 0; j < nb; ++j)
    if (spec.at(model.bodies_[static_cast<size_t>(j)].joint_name)->mimic.empty()) {
      c->coordinate[static_cast<size_t>(j)] = static_cast<int>(c->coordinate_body.size());
      c->coordinate_body.push_back(j);
    }
  if (static_cast<int>(c->coordinate_body.size()) == nb) return;  // no mimic joint
  const std::string src = source_ + ": joint '";
  const size_t before = problems.size();
  for (int j = 0; j < nb; ++j) {
    const JointSpec& s = *spec.at(model.bodies_[static_cast<size_t>(j)].joint_name);
    if (s.mimic.empty()) continue;
    Mimic m{j, s.name, s.mimic, s.mimic_multiplier, s.mimic_offset};
    if (!std::isfinite(m.multiplier) || !std::isfinite(m.offset)) {
      problems.push_back(src + s.name + "': mimic multiplier or offset is not a finite number");
      continue;
    }
    // q_j = gain q_k + offset: follow the chain of masters to an independent joint
    double gain = 1, offset = 0;
    const JointSpec* at = &s;
    const std::string problem = follow_mimics(spec, body, at, gain, offset);
    if (!problem.empty()) {
      problems.push_back(src + s.name + "': " + problem);
      continue;
    }
    const int master = body.at(at->name);
    m.coordinate = c->coordinate[static_cast<size_t>(master)];
    m.gain = gain;
    m.total_offset = offset;
    c->coordinate[static_cast<size_t>(j)] = m.coordinate;
    c->gain[static_cast<size_t>(j)] = gain;
    c->offset[static_cast<size_t>(j)] = offset;
    c->mimics.push_back(std::move(m));
  }
  if (problems.size() == before) model.set_coupling(std::move(c));
}

void ModelBuilder::check_nonsingular(const Model& model, const BuildOptions& options,
                                     std::vector<std::string>& problems) const {
  // M must be non-singular: every joint must move some inertia. Checked at one q inside the
  // limits whose joint angles are not multiples of one another, where no two axes align by
  // accident.
  const int n = model.n();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& L = model.coordinate_joint(i).limits;
    q[i] =
        std::clamp(0.3 + 0.17 * i, L.has_position ? L.lower : -1e9, L.has_position ? L.upper : 1e9);
  }
  // M(q) by the recursive path's public front door (with mimic joints: G^T M_b G)
  Data data(model);
  recursive::mass_matrix(model, data, q);
  const Eigen::MatrixXd& M = data.M;
  if (!M.allFinite()) {
    problems.push_back(source_ +
                       ": M(q) overflows double precision: a mass, an inertia or a "
                       "distance of the model is too large (M(q) is not finite)");
    return;
  }
  const std::vector<int> singular = singular_joints(M);
  if (singular.empty()) return;
  // one line: the joints, and how to lock them (at 0, or the limit nearest to it)
  std::vector<std::string> names, locks;
  for (int j : singular) {
    const Body& b = model.coordinate_joint(j);
    names.push_back(b.joint_name);
    const double at = b.limits.has_position ? std::clamp(0.0, b.limits.lower, b.limits.upper) : 0;
    locks.push_back("--lock " + b.joint_name + "=" + fmt(at));
  }
  std::string fix = "lock ";
  if (options.vocabulary == Vocabulary::command_line) {
    fix += singular.size() == 1 ? "it: " : "them: ";
    for (size_t k = 0; k < locks.size(); ++k) fix += (k ? " " : "") + locks[k];
  } else {
    fix += (singular.size() == 1 ? "it" : "them") + std::string(" with ") +
           lock_option(options.vocabulary, names);
  }
  const bool one = singular.size() == 1;
  problems.push_back(source_ + ": joint" + (one ? " " : "s ") + quoted_list(names) +
                     (one ? ": moves" : ": move") + " no mass or inertia that the joints before " +
                     (one ? "it" : "them") + " do not, so M(q) is singular; " + fix);
}

}  // namespace eldyn
