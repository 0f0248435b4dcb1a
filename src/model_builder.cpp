// ModelBuilder: validation, fixed-joint lumping and depth-first ordering of the tree.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/model_builder.hpp>
#include <functional>
#include <map>
#include <sstream>

#include "recursive/kernels.hpp"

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

// Throws on non-finite numbers and impossible values; returns a description of a
// non-physical inertia (empty when physical).
std::string check_inertia(const std::string& where, const RigidInertia& I) {
  if (!std::isfinite(I.mass) || !I.com.allFinite() || !I.inertia.allFinite())
    throw ModelError(where + ": inertial contains a non-finite number");
  if (I.mass < 0) throw ModelError(where + ": mass is negative (" + fmt(I.mass) + " kg)");
  const double scale = I.inertia.cwiseAbs().maxCoeff();
  if ((I.inertia - I.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw ModelError(where + ": inertia tensor is not symmetric");
  // principal moments l0 <= l1 <= l2
  const Eigen::Vector3d l =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I.inertia, Eigen::EigenvaluesOnly)
          .eigenvalues();
  const double tol = 1e-9 * l.cwiseAbs().sum() + 1e-18;
  if (l[0] < -tol)
    return "inertia tensor is not positive semi-definite (principal moments " + fmt(l[0]) + ", " +
           fmt(l[1]) + ", " + fmt(l[2]) + ")";
  if (l[0] + l[1] < l[2] - tol)
    return "inertia tensor violates the triangle inequality (principal moments " + fmt(l[0]) +
           " + " + fmt(l[1]) + " < " + fmt(l[2]) + ")";
  if (I.mass == 0 && scale > 0) return "mass is 0 but the inertia tensor is not";
  return {};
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

// Index j of the first joint whose Cholesky pivot of M vanishes, or -1 when M is positive
// definite.
int singular_joint(const Eigen::MatrixXd& M_raw) {
  const Eigen::Index n = M_raw.rows();
  // on M / max|M_ii|: the squares of the factorization cannot overflow, whatever the units
  const double scale = std::max(M_raw.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::MatrixXd M = M_raw / scale;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = M(j, j) - L.row(j).head(j).squaredNorm();
    if (!(d > 1e-12)) return static_cast<int>(j);
    L(j, j) = std::sqrt(d);
    for (Eigen::Index i = j + 1; i < n; ++i)
      L(i, j) = (M(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) / L(j, j);
  }
  return -1;
}

// The body that a link on a moving joint becomes, its frame at X in the parent body's frame.
Body body_of(const LinkSpec& link, int parent, const Pose& X) {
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
  b.friction = link.joint.friction;
  b.limits = link.joint.limits;
  return b;
}

}  // namespace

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

Model ModelBuilder::build(const BuildOptions& options) const {
  Model model;
  model.warnings_ = warnings_;
  model.name_ = name_;
  model.source_ = source_;
  model.convention_ = convention_;
  model.root_name_ = root_;
  model.root_inertia_ = root_inertia_;
  check_root(model);
  if (!gravity_.allFinite()) throw ModelError(source_ + ": gravity is not a finite vector");
  model.gravity_ = gravity_;
  const std::vector<std::vector<int>> children = check_links(options, model.warnings_);
  place_links(children, model);
  if (model.n() == 0) throw ModelError(source_ + ": the model has no moving joint");
  const int n = model.n();
  model.tree_ = std::make_shared<const detail::Tree>(detail::build_tree(model.bodies_));
  // support: k supports i when k is i or an ancestor of i
  model.support_.assign(static_cast<size_t>(n * n), 0);
  for (int i = 0; i < n; ++i)
    for (int k = i; k >= 0; k = model.parent(k)) model.support_[static_cast<size_t>(i * n + k)] = 1;
  check_nonsingular(model);
  return model;
}

void ModelBuilder::check_root(Model& model) const {
  // the root is fixed: its inertia is only reported, so a bad one is a warning, not an error
  const std::string where = source_ + ": root link '" + root_ + "'";
  try {
    const std::string problem = check_inertia(where, root_inertia_);
    if (!problem.empty())
      model.warnings_.push_back(where + ": " + problem + " (ignored: the root is fixed)");
  } catch (const ModelError& e) {
    model.warnings_.push_back(std::string(e.what()) + " (ignored: the root is fixed)");
  }
}

std::vector<std::vector<int>> ModelBuilder::check_links(const BuildOptions& options,
                                                        std::vector<std::string>& warnings) const {
  const std::string src = source_ + ": ";
  // names are unique, parents exist: children lists in insertion order (last entry: the root)
  std::map<std::string, int> index;
  for (size_t l = 0; l < links_.size(); ++l) {
    const LinkSpec& link = links_[l];
    if (link.name.empty()) throw ModelError(src + "a link has an empty name");
    if (link.name == root_ || !index.emplace(link.name, static_cast<int>(l)).second)
      throw ModelError(src + element_of(link) + ": link name is used twice");
  }
  std::map<std::string, int> joint_names;
  std::vector<std::vector<int>> children(links_.size() + 1);
  for (size_t l = 0; l < links_.size(); ++l) {
    const LinkSpec& link = links_[l];
    if (!joint_names.emplace(link.joint.name, 0).second)
      throw ModelError(src + joint_element(link) + ": joint name is used twice");
    int p = static_cast<int>(links_.size());
    if (link.parent != root_) {
      auto it = index.find(link.parent);
      if (it == index.end())
        throw ModelError(src + joint_element(link) + ": parent link '" + link.parent +
                         "' does not exist");
      p = it->second;
    }
    children[static_cast<size_t>(p)].push_back(static_cast<int>(l));
    check_joint(src + joint_element(link), link.joint);
    const std::string problem = check_inertia(src + element_of(link), link.inertia);
    if (problem.empty()) continue;
    const std::string msg = src + element_of(link) + ": " + problem;
    if (!(options.allow_nonphysical_inertia || link.allow_nonphysical_inertia))
      throw ModelError(
          msg + " (to accept it knowingly: --allow-nonphysical, or allow_nonphysical_inertia)");
    warnings.push_back(msg + "; accepted as published");
  }
  return children;
}

void ModelBuilder::place_links(const std::vector<std::vector<int>>& children, Model& model) const {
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
        model.bodies_.push_back(body_of(link, up.body, X));
        placed[static_cast<size_t>(l)] = {model.n() - 1, Pose::Identity()};
      }
      const Placed& me = placed[static_cast<size_t>(l)];
      model.frames_.push_back({link.name, me.body, me.X_body_link});
      visit(l);
    }
  };
  visit(static_cast<int>(links_.size()));
  for (size_t l = 0; l < links_.size(); ++l)
    if (!visited[l])
      throw ModelError(source_ + ": " + element_of(links_[l]) + ": not connected to the root '" +
                       root_ + "' (a loop or a second root)");
}

void ModelBuilder::check_nonsingular(const Model& model) const {
  // M must be non-singular: every joint must move some inertia. Checked at one q inside the
  // limits whose joint angles are not multiples of one another, where no two axes align by
  // accident.
  const int n = model.n();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& L = model.bodies_[static_cast<size_t>(i)].limits;
    q[i] =
        std::clamp(0.3 + 0.17 * i, L.has_position ? L.lower : -1e9, L.has_position ? L.upper : 1e9);
  }
  detail::Workspace w(n);
  Eigen::MatrixXd M(n, n);
  kernels::active().mass_matrix(model.tree(), w, q.data(), M.data());
  if (!M.allFinite())
    throw ModelError(source_ +
                     ": M(q) overflows double precision: a mass, an inertia or a "
                     "distance of the model is too large (M(q) is not finite)");
  const int j = singular_joint(M);
  if (j >= 0)
    throw ModelError(source_ + ": joint '" + model.bodies_[static_cast<size_t>(j)].joint_name +
                     "': moves no mass or inertia that the joints before it do not, so M(q) is "
                     "singular");
}

}  // namespace eldyn
