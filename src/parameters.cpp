// The dynamic parameters pi (parameters.hpp): from a model, back into a model, their names, and
// the physical consistency of a body's 10 (Wensing, Kim & Slotine 2017).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <eldyn/parameters.hpp>

#include "pseudo_inertia.hpp"

namespace eldyn {

Eigen::Matrix4d detail::pseudo_inertia(const double* p) {
  Eigen::Matrix3d Ibar;
  Ibar << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * Ibar.trace() * Eigen::Matrix3d::Identity() - Ibar;
  J.topRightCorner<3, 1>() << p[1], p[2], p[3];
  J.bottomLeftCorner<1, 3>() << p[1], p[2], p[3];
  J(3, 3) = p[0];
  return J;
}

namespace {

using detail::pseudo_inertia;

const char* const kInertialNames[kInertialParameters] = {"m",   "mcx", "mcy", "mcz", "Ixx",
                                                         "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
const char* const kFrictionNames[kFrictionParameters] = {"fv", "fcp", "fcn", "fo"};

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

[[noreturn]] void refuse(const Model& m, const std::string& what, const std::string& name,
                         const std::string& why) {
  throw ArgumentError("model '" + m.name() + "': with_parameters: " + what + " '" + name +
                      "': " + why);
}

// the joint terms of body i from pi, checked
void set_joint_terms(const Model& m, const VectorRef& pi, int i, Body& b) {
  const double rotor = pi[rotor_index(m, i)];
  const double* f = pi.data() + friction_index(m, i);
  if (!(rotor >= 0)) refuse(m, "joint", b.joint_name, "rotor inertia " + number(rotor) + " < 0");
  if (!(f[0] >= 0)) refuse(m, "joint", b.joint_name, "viscous friction " + number(f[0]) + " < 0");
  if (!(f[1] >= 0) || !(f[2] <= 0))
    refuse(m, "joint", b.joint_name,
           "Coulomb friction must be >= 0 for qd > 0 and <= 0 for qd < 0, got " + number(f[1]) +
               " and " + number(f[2]));
  if (!std::isfinite(f[3])) refuse(m, "joint", b.joint_name, "friction offset is not finite");
  b.rotor_inertia = rotor;
  b.friction = Friction{f[0], f[1], f[2], f[3]};
}

}  // namespace

const char* to_string(FrictionParameters friction) {
  switch (friction) {
    case FrictionParameters::none:
      return "none";
    case FrictionParameters::viscous:
      return "viscous";
    case FrictionParameters::coulomb_viscous:
      return "coulomb-viscous";
  }
  return "?";
}

FrictionParameters parse_friction_parameters(const std::string& name) {
  for (auto f :
       {FrictionParameters::none, FrictionParameters::viscous, FrictionParameters::coulomb_viscous})
    if (name == to_string(f)) return f;
  throw ArgumentError("friction: unknown choice '" + name +
                      "' (valid: none, viscous, coulomb-viscous)");
}

std::vector<int> selected_parameters(const Model& model, const ParameterSelection& selection) {
  std::vector<int> out;
  const int nb = model.num_bodies();
  if (selection.inertial)
    for (int p = 0; p < kInertialParameters * nb; ++p) out.push_back(p);
  if (selection.rotor)
    for (int i = 0; i < nb; ++i) out.push_back(rotor_index(model, i));
  if (selection.friction == FrictionParameters::none) return out;
  const int per_joint = selection.friction == FrictionParameters::viscous ? 1 : kFrictionParameters;
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < per_joint; ++k) out.push_back(friction_index(model, i) + k);
  return out;
}

std::vector<std::string> parameter_names(const Model& model) {
  std::vector<std::string> names;
  names.reserve(static_cast<size_t>(num_parameters(model)));
  for (const Body& b : model.bodies())
    for (const char* p : kInertialNames) names.push_back(std::string(p) + "_" + b.name);
  for (const Body& b : model.bodies()) names.push_back("Ia_" + b.joint_name);
  for (const Body& b : model.bodies())
    for (const char* p : kFrictionNames) names.push_back(std::string(p) + "_" + b.joint_name);
  return names;
}

void inertial_parameters(const RigidInertia& I, double* p) {
  // h = m c, Ibar = I_c + m (c^T c 1 - c c^T) (the parallel-axis theorem)
  const Eigen::Vector3d h = I.mass * I.com;
  const Eigen::Matrix3d Ibar =
      I.inertia +
      I.mass * (I.com.squaredNorm() * Eigen::Matrix3d::Identity() - I.com * I.com.transpose());
  const double out[kInertialParameters] = {I.mass,     h[0],       h[1],       h[2],
                                           Ibar(0, 0), Ibar(0, 1), Ibar(0, 2), Ibar(1, 1),
                                           Ibar(1, 2), Ibar(2, 2)};
  std::copy(out, out + kInertialParameters, p);
}

RigidInertia rigid_inertia(const double* p) {
  RigidInertia I;
  // massless: no centre of mass; what inertia there is (a published table's) about the origin
  if (p[0] == 0) {
    I.inertia << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
    return I;
  }
  I.mass = p[0];
  I.com = Eigen::Vector3d(p[1], p[2], p[3]) / p[0];
  Eigen::Matrix3d Ibar;
  Ibar << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
  I.inertia = Ibar - I.mass * (I.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                               I.com * I.com.transpose());
  return I;
}

double pseudo_inertia_min_eigenvalue(const double* p) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(pseudo_inertia(p), Eigen::EigenvaluesOnly)
      .eigenvalues()[0];
}

std::string inertial_consistency_problem(const double* p, double tolerance) {
  for (int k = 0; k < kInertialParameters; ++k)
    if (!std::isfinite(p[k])) return "a parameter is not a finite number";
  if (p[0] < 0) return "negative mass " + number(p[0]) + " kg";
  const Eigen::Matrix4d J = pseudo_inertia(p);
  const double scale = J.trace();
  if (p[0] == 0)
    return J.cwiseAbs().maxCoeff() == 0 ? "" : "mass 0 with a nonzero first moment or inertia";
  const double lambda = pseudo_inertia_min_eigenvalue(p);
  if (lambda < -tolerance * scale)
    return "not a rigid body: the pseudo-inertia has the negative eigenvalue " + number(lambda) +
           " kg m^2 (the inertia about the centre of mass is not positive semidefinite or "
           "breaks the triangle inequality)";
  return "";
}

void parameters(const Model& model, Eigen::Ref<Eigen::VectorXd> pi) {
  if (pi.size() != num_parameters(model))
    throw ArgumentError("parameters: pi has " + std::to_string(pi.size()) +
                        " entries, the model has " + std::to_string(num_parameters(model)) +
                        " parameters");
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    inertial_parameters(b.inertia, pi.data() + inertial_index(i));
    pi[rotor_index(model, i)] = b.rotor_inertia;
    const Friction& f = b.friction;
    pi.segment<kFrictionParameters>(friction_index(model, i)) << f.viscous, f.coulomb_pos,
        f.coulomb_neg, f.offset;
  }
}

Model Model::with_parameters(const VectorRef& pi) const {
  check_vector("pi", pi, num_parameters(*this));
  std::vector<Body> bodies = bodies_;
  for (int i = 0; i < num_bodies(); ++i) {
    Body& b = bodies[static_cast<size_t>(i)];
    const double* p = pi.data() + inertial_index(i);
    // a link the model itself accepted inconsistent (allow_nonphysical_inertia: the PUMA 560's
    // published table) may stay so; a massless link cannot have a first moment
    std::string why = inertial_consistency_problem(p);
    double own[kInertialParameters];
    inertial_parameters(b.inertia, own);
    const bool accepted = !inertial_consistency_problem(own).empty();
    if (accepted && p[0] != 0 && std::isfinite(p[0])) why.clear();
    if (accepted && p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0) why.clear();
    if (!why.empty()) refuse(*this, "link", b.name, why);
    b.inertia = rigid_inertia(p);
    set_joint_terms(*this, pi, i, b);
  }
  return with_bodies(std::move(bodies));
}

}  // namespace eldyn
