// ModelBuilder: validation, fixed-joint lumping and depth-first ordering of the tree.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <eldyn/data.hpp>
#include <eldyn/error.hpp>
#include <eldyn/lagrange.hpp>
#include <eldyn/model_builder.hpp>
#include <functional>
#include <map>
#include <sstream>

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

bool finite(const Eigen::Isometry3d& X) {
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
  if (j.axis.norm() < 1e-12) throw ModelError(where + ": axis is the zero vector");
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
int singular_joint(const Eigen::MatrixXd& M) {
  const Eigen::Index n = M.rows();
  const double scale = std::max(M.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = M(j, j) - L.row(j).head(j).squaredNorm();
    if (!(d > 1e-12 * scale)) return static_cast<int>(j);
    L(j, j) = std::sqrt(d);
    for (Eigen::Index i = j + 1; i < n; ++i)
      L(i, j) = (M(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) / L(j, j);
  }
  return -1;
}

// A rotation R with R e_z = axis; exact for coordinate axes.
Eigen::Matrix3d aligning_rotation(const Eigen::Vector3d& axis) {
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(least);
  const Eigen::Vector3d x = (e - e.dot(axis) * axis).normalized();
  Eigen::Matrix3d R;
  R << x, axis.cross(x), axis;
  return R;
}

// The aligned tree of the recursive algorithms (see Model::Tree).
Tree aligned_tree(const std::vector<Body>& bodies) {
  Tree t;
  for (const Body& b : bodies) {
    const Eigen::Matrix3d Rc = aligning_rotation(b.axis);
    const Eigen::Matrix3d Rp =
        b.parent < 0 ? Eigen::Matrix3d::Identity() : t.R_align[static_cast<size_t>(b.parent)];
    // pose of the aligned joint frame in the parent's aligned frame: Rp^T placement Rc
    spatial::Transform X;
    X.E = (Rp.transpose() * b.placement.linear() * Rc).transpose();
    X.r = Rp.transpose() * b.placement.translation();
    t.parent.push_back(b.parent);
    t.type.push_back(b.joint_type);
    t.X_tree.push_back(X);
    t.I.push_back(spatial::Inertia::from_com(b.inertia.mass, Rc.transpose() * b.inertia.com,
                                             Rc.transpose() * b.inertia.inertia * Rc));
    t.rotor_inertia.push_back(b.rotor_inertia);
    t.friction.push_back(b.friction);
    t.has_joint_terms = t.has_joint_terms || b.rotor_inertia != 0 || !b.friction.is_zero();
    t.R_align.push_back(Rc);
    t.X_tree_packed.push_back(packed::Transform::from(t.X_tree.back()));
    t.I_packed.push_back(packed::Inertia::from(t.I.back()));
    t.I_articulated.push_back(packed::ArticulatedInertia::from(t.I_packed.back()));
  }
  // depth-first order: a subtree is contiguous, and ends where its last descendant does
  t.subtree_end.resize(bodies.size());
  for (size_t i = bodies.size(); i-- > 0;) {
    t.subtree_end[i] = std::max(t.subtree_end[i], static_cast<int>(i) + 1);
    if (t.parent[i] >= 0)
      t.subtree_end[static_cast<size_t>(t.parent[i])] =
          std::max(t.subtree_end[static_cast<size_t>(t.parent[i])], t.subtree_end[i]);
  }
  return t;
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
                                      const Eigen::Isometry3d& pose) {
  LinkSpec link;
  link.name = name;
  link.parent = parent;
  link.joint.name = name + "_fixed";
  link.joint.type = JointKind::fixed;
  link.joint.placement = pose;
  return add_link(std::move(link));
}

Model ModelBuilder::build(const BuildOptions& options) const {
  const std::string src = source_ + ": ";
  Model model;
  model.name_ = name_;
  model.source_ = source_;
  model.convention_ = convention_;
  model.root_name_ = root_;
  // the root is fixed: its inertia is only reported, so a bad one is a warning, not an error
  try {
    const std::string problem = check_inertia(src + "root link '" + root_ + "'", root_inertia_);
    if (!problem.empty())
      model.warnings_.push_back(src + "root link '" + root_ + "': " + problem +
                                " (ignored: the root is fixed)");
  } catch (const ModelError& e) {
    model.warnings_.push_back(std::string(e.what()) + " (ignored: the root is fixed)");
  }
  model.root_inertia_ = root_inertia_;
  if (!gravity_.allFinite()) throw ModelError(src + "gravity is not a finite vector");
  model.gravity_ = gravity_;

  // names are unique, parents exist: children lists in insertion order
  std::map<std::string, int> index;
  for (size_t l = 0; l < links_.size(); ++l) {
    const LinkSpec& link = links_[l];
    if (link.name.empty()) throw ModelError(src + "a link has an empty name");
    if (link.name == root_ || !index.emplace(link.name, static_cast<int>(l)).second)
      throw ModelError(src + element_of(link) + ": link name is used twice");
  }
  std::map<std::string, int> joint_names;
  std::vector<std::vector<int>> children(links_.size() + 1);  // last entry: the root
  const int root_slot = static_cast<int>(links_.size());
  for (size_t l = 0; l < links_.size(); ++l) {
    const LinkSpec& link = links_[l];
    if (!joint_names.emplace(link.joint.name, 0).second)
      throw ModelError(src + joint_element(link) + ": joint name is used twice");
    int p = root_slot;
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
    if (!problem.empty()) {
      const std::string msg = src + element_of(link) + ": " + problem;
      if (!(options.allow_nonphysical_inertia || link.allow_nonphysical_inertia))
        throw ModelError(
            msg + " (to accept it knowingly: --allow-nonphysical, or allow_nonphysical_inertia)");
      model.warnings_.push_back(msg + "; accepted as published");
    }
  }

  // depth-first walk from the root: a moving joint starts a new body, a fixed joint welds the
  // link to the body of its parent (owner), lumping its inertia there
  struct Placed {
    int body;
    Eigen::Isometry3d X_body_link;
  };
  std::vector<Placed> placed(links_.size() + 1, {-1, Eigen::Isometry3d::Identity()});
  std::vector<char> visited(links_.size(), 0);
  model.frames_.push_back({root_, -1, Eigen::Isometry3d::Identity()});
  std::function<void(int)> visit = [&](int p) {
    for (int l : children[static_cast<size_t>(p)]) {
      const LinkSpec& link = links_[static_cast<size_t>(l)];
      visited[static_cast<size_t>(l)] = 1;
      const Placed& up = placed[static_cast<size_t>(p)];
      const Eigen::Isometry3d X = up.X_body_link * link.joint.placement;
      if (link.joint.type == JointKind::fixed) {
        placed[static_cast<size_t>(l)] = {up.body, X};
        RigidInertia& I = up.body >= 0 ? model.bodies_[static_cast<size_t>(up.body)].inertia
                                       : model.root_inertia_;
        I = I.lumped_with(link.inertia.transformed(X));
      } else {
        Body b;
        b.name = link.name;
        b.joint_name = link.joint.name;
        b.parent = up.body;
        b.joint_type =
            link.joint.type == JointKind::revolute ? JointType::revolute : JointType::prismatic;
        b.placement = X;
        b.axis = link.joint.axis.normalized();
        b.inertia = link.inertia;
        b.rotor_inertia = link.joint.rotor_inertia;
        b.friction = link.joint.friction;
        b.limits = link.joint.limits;
        model.bodies_.push_back(b);
        placed[static_cast<size_t>(l)] = {model.n() - 1, Eigen::Isometry3d::Identity()};
      }
      const Placed& me = placed[static_cast<size_t>(l)];
      model.frames_.push_back({link.name, me.body, me.X_body_link});
      visit(l);
    }
  };
  visit(root_slot);
  for (size_t l = 0; l < links_.size(); ++l)
    if (!visited[l])
      throw ModelError(src + element_of(links_[l]) + ": not connected to the root '" + root_ +
                       "' (a loop or a second root)");
  if (model.n() == 0) throw ModelError(src + "the model has no moving joint");

  model.tree_ = aligned_tree(model.bodies_);

  // support: k supports i when k is i or an ancestor of i
  const int n = model.n();
  model.support_.assign(static_cast<size_t>(n * n), 0);
  for (int i = 0; i < n; ++i)
    for (int k = i; k >= 0; k = model.parent(k)) model.support_[static_cast<size_t>(i * n + k)] = 1;

  // M must be non-singular: every joint must move some inertia (checked at a generic q)
  Data data(model);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& L = model.bodies_[static_cast<size_t>(i)].limits;
    q[i] =
        std::clamp(0.3 + 0.17 * i, L.has_position ? L.lower : -1e9, L.has_position ? L.upper : 1e9);
  }
  lagrange::mass_matrix(model, data, q);
  const int j = singular_joint(data.M);
  if (j >= 0)
    throw ModelError(src + "joint '" + model.bodies_[static_cast<size_t>(j)].joint_name +
                     "': moves no mass or inertia that the joints before it do not, so M(q) is "
                     "singular");
  return model;
}

}  // namespace eldyn
