// Joint friction torque tau_f(qd) (see Friction in model.hpp for the law and its signs), and
// the regularised law a simulation integrates.
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <string>

namespace eldyn {

/// The friction torque of one joint: b qd + coulomb(sign qd) + offset.
inline double friction_torque(const Friction& f, double qd) {
  const double coulomb = qd > 0 ? f.coulomb_pos : (qd < 0 ? f.coulomb_neg : 0.0);
  return f.viscous * qd + coulomb + f.offset;
}

/// dtau_f/dqd of one joint: b (the Coulomb step's derivative is zero away from qd = 0, and
/// taken as zero at it; the offset is constant).
inline double friction_torque_derivative(const Friction& f, double /*qd*/) {
  return f.viscous;
}

/// tau_f_i = b_i qd_i + coulomb_i(qd_i) + offset_i for every joint. @param[out] tau_f n.
ELDYN_API void friction_torque(const Model& model, const VectorRef& qd,
                               Eigen::Ref<Eigen::VectorXd> tau_f);

/// How the discontinuous Coulomb term is written for an integrator. The step of sign(qd) at
/// qd = 0 makes explicit integrators chatter (and adaptive ones crawl); the smooth laws replace
/// it by a continuous one of slope F_c / v_s at rest (docs/simulate.md):
///   sign:     F_c sign(qd)                                      (the model's own law)
///   tanh:     F_c tanh(qd / v_s)
///   stribeck: F_c [1 + (r - 1) exp(-(qd / v_b)^2)] tanh(qd / v_s)
/// with F_c = coulomb_pos for qd > 0 and -coulomb_neg for qd < 0 (the torque's magnitude), r the
/// breakaway (static) torque over F_c and v_b the Stribeck velocity.
enum class CoulombLaw { sign, tanh, stribeck };

/// "sign", "tanh" or "stribeck".
ELDYN_API const char* to_string(CoulombLaw law);
/// The law named "sign", "tanh" or "stribeck"; ArgumentError naming the choices otherwise.
ELDYN_API CoulombLaw parse_coulomb_law(const std::string& name);

struct FrictionRegularization {
  CoulombLaw law = CoulombLaw::tanh;
  double velocity_scale = 0.01;    ///< v_s, rad/s (m/s): tanh(qd / v_s) is 0.76 at qd = v_s
  double stribeck_ratio = 1.5;     ///< r = F_s / F_c, breakaway over Coulomb torque
  double stribeck_velocity = 0.1;  ///< v_b, rad/s (m/s)
};

/// The friction torque of one joint with the Coulomb term written by `reg`.
ELDYN_API double friction_torque(const Friction& f, double qd, const FrictionRegularization& reg);

/// Its derivative dtau_f/dqd (for the tanh and Stribeck laws smooth except at qd = 0, where the
/// slopes from either side, coulomb_pos / v_s and -coulomb_neg / v_s, differ when the levels do:
/// their mean there).
ELDYN_API double friction_torque_derivative(const Friction& f, double qd,
                                            const FrictionRegularization& reg);

}  // namespace eldyn
