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

}  // namespace eldyn
