// The dynamic parameters pi in which the equations of motion are linear, tau = Y(q, qd, qdd) pi
// (Atkeson, An & Hollerbach 1986; docs/identification.md):
//
//   per body i (nb of them, in body order)      10 inertial parameters, in body frame i:
//     m_<link>                                  the mass m, kg
//     mcx_<link>, mcy_<link>, mcz_<link>        the first moment h = m c, kg m
//     Ixx_, Ixy_, Ixz_, Iyy_, Iyz_, Izz_<link>  the inertia about the body frame's origin,
//                                               Ibar = I_c + m (c^T c 1 - c c^T), kg m^2
//   per body i, its joint's                     the reflected rotor inertia Ia_<joint>, kg m^2
//   per body i, its joint's friction            fv_<joint> (viscous), fcp_<joint> and
//                                               fcn_<joint> (the Coulomb levels for qd > 0 and
//                                               qd < 0, signed), fo_<joint> (the offset)
//
// laid out as [the 10 nb inertial | the nb rotor | the 4 nb friction], P = 15 nb numbers. On a
// model with mimic joints every body has its own parameters (a mimic joint's rotor and friction
// act at its own rate, model.hpp). The regressors (recursive/regressor.hpp,
// lagrange/regressor.hpp) have one column per parameter, always all P of them; a selection
// (which groups an identification estimates) picks columns.
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <string>
#include <vector>

namespace eldyn {

/// Number of parameters per body and per joint, and the offsets of the groups in pi.
inline constexpr int kInertialParameters = 10;
inline constexpr int kFrictionParameters = 4;
/// P = 15 nb: the length of pi and the number of regressor columns.
inline int num_parameters(const Model& model) {
  return (kInertialParameters + 1 + kFrictionParameters) * model.num_bodies();
}
/// Index in pi of body i's first inertial parameter (m_i).
inline int inertial_index(int body) {
  return kInertialParameters * body;
}
/// Index in pi of body i's rotor inertia.
inline int rotor_index(const Model& model, int body) {
  return kInertialParameters * model.num_bodies() + body;
}
/// Index in pi of body i's viscous friction; fcp, fcn and fo follow it.
inline int friction_index(const Model& model, int body) {
  return (kInertialParameters + 1) * model.num_bodies() + kFrictionParameters * body;
}

/// Which friction parameters an identification estimates: none, the viscous b only, or the
/// viscous, both Coulomb levels and the offset.
enum class FrictionParameters { none, viscous, coulomb_viscous };
/// "none", "viscous" or "coulomb-viscous".
ELDYN_API const char* to_string(FrictionParameters friction);
/// The choice named "none", "viscous" or "coulomb-viscous"; ArgumentError naming the choices.
ELDYN_API FrictionParameters parse_friction_parameters(const std::string& name);

/// The groups of parameters estimated; the others keep the model's values.
struct ParameterSelection {
  bool inertial = true;  ///< the 10 nb inertial parameters
  bool rotor = false;    ///< the nb rotor inertias
  FrictionParameters friction = FrictionParameters::none;
};

/// The indices in pi of the selected parameters, increasing.
ELDYN_API std::vector<int> selected_parameters(const Model& model,
                                               const ParameterSelection& selection);
/// The names of the P parameters (above), in pi's order.
ELDYN_API std::vector<std::string> parameter_names(const Model& model);
/// pi of this model (P). @param[out] pi P values.
ELDYN_API void parameters(const Model& model, Eigen::Ref<Eigen::VectorXd> pi);
/// pi of this model (P). (Inline: the vector is made by the caller's Eigen.)
inline Eigen::VectorXd parameters(const Model& model) {
  Eigen::VectorXd pi(num_parameters(model));
  parameters(model, pi);
  return pi;
}

/// The 10 inertial parameters of a body's mass properties (in its frame).
ELDYN_API void inertial_parameters(const RigidInertia& inertia, double* pi10);
/// The mass properties with these 10 inertial parameters; m = 0 gives a massless body with the
/// inertia Ibar (h ignored: it must be 0). Checks nothing.
ELDYN_API RigidInertia rigid_inertia(const double* pi10);

/// Why these 10 inertial parameters are not those of a rigid body, or "" when they are: m < 0,
/// m = 0 with h or Ibar nonzero, or the pseudo-inertia [[tr(Ibar)/2 1 - Ibar, h], [h^T, m]]
/// not positive semidefinite (Wensing, Kim & Slotine 2017) beyond a relative `tolerance` of its
/// trace. The pseudo-inertia is PSD exactly when m >= 0, I_c is PSD and its principal moments
/// obey the triangle inequality.
ELDYN_API std::string inertial_consistency_problem(const double* pi10, double tolerance = 1e-10);

/// The smallest eigenvalue of the pseudo-inertia of 10 inertial parameters, kg m^2.
ELDYN_API double pseudo_inertia_min_eigenvalue(const double* pi10);

}  // namespace eldyn
