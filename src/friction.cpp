#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>

#include "front_door.hpp"

namespace eldyn {

void friction_torque(const Model& model, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau_f) {
  // tau_f,i = tau_f(qd_i), joint by joint; coupled joints: mimic.hpp
  detail::run_without_data_or(
      model,
      [](const Model& m, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau_f) {
        for (int i = 0; i < m.n(); ++i) tau_f[i] = friction_torque(m.body(i).friction, qd[i]);
      },
      mimic::friction_torque, detail::Qd{qd}, detail::VectorOut{"tau_f", tau_f});
}

const char* to_string(CoulombLaw law) {
  switch (law) {
    case CoulombLaw::sign:
      return "sign";
    case CoulombLaw::tanh:
      return "tanh";
    case CoulombLaw::stribeck:
      return "stribeck";
  }
  return "?";
}

CoulombLaw parse_coulomb_law(const std::string& name) {
  for (CoulombLaw law : {CoulombLaw::sign, CoulombLaw::tanh, CoulombLaw::stribeck})
    if (name == to_string(law)) return law;
  throw ArgumentError("friction law: unknown law '" + name + "' (valid: sign, tanh, stribeck)");
}

double friction_torque(const Friction& f, double qd, const FrictionRegularization& reg) {
  if (reg.law == CoulombLaw::sign) return friction_torque(f, qd);
  // s = tanh(qd / v_s) in (-1, 1); the Coulomb torque is (coulomb_pos or coulomb_neg) |s|
  const double s = std::tanh(qd / reg.velocity_scale);
  double coulomb = (s > 0 ? f.coulomb_pos : f.coulomb_neg) * std::abs(s);
  // Stribeck: the breakaway bump [1 + (r - 1) exp(-(qd / v_b)^2)]
  if (reg.law == CoulombLaw::stribeck) {
    const double x = qd / reg.stribeck_velocity;
    coulomb *= 1 + (reg.stribeck_ratio - 1) * std::exp(-x * x);
  }
  return f.viscous * qd + coulomb + f.offset;
}

double friction_torque_derivative(const Friction& f, double qd, const FrictionRegularization& reg) {
  if (reg.law == CoulombLaw::sign) return friction_torque_derivative(f, qd);
  // coulomb = K s B(qd): K = coulomb_pos (s > 0) or -coulomb_neg (s < 0), their mean at 0
  const double s = std::tanh(qd / reg.velocity_scale);
  const double K =
      s > 0 ? f.coulomb_pos : (s < 0 ? -f.coulomb_neg : 0.5 * (f.coulomb_pos - f.coulomb_neg));
  // d/dqd (s B) = s' B + s B',  s' = (1 - s^2) / v_s,  B' = -2 (r - 1) x exp(-x^2) / v_b
  double B = 1, dB = 0;
  if (reg.law == CoulombLaw::stribeck) {
    const double x = qd / reg.stribeck_velocity, e = std::exp(-x * x);
    B = 1 + (reg.stribeck_ratio - 1) * e;
    dB = -2 * (reg.stribeck_ratio - 1) * x * e / reg.stribeck_velocity;
  }
  return f.viscous + K * ((1 - s * s) / reg.velocity_scale * B + s * dB);
}

}  // namespace eldyn
