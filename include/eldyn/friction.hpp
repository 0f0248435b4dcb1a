// Joint friction torque tau_f(qd) (see Friction in model.hpp for the law and its signs).
#pragma once

#include <eldyn/export.hpp>
#include <eldyn/model.hpp>

namespace eldyn {

/// The friction torque of one joint: b qd + coulomb(sign qd) + offset.
inline double friction_torque(const Friction& f, double qd) {
  const double coulomb = qd > 0 ? f.coulomb_pos : (qd < 0 ? f.coulomb_neg : 0.0);
  return f.viscous * qd + coulomb + f.offset;
}

/// tau_f_i = b_i qd_i + coulomb_i(qd_i) + offset_i for every joint. @param[out] tau_f n.
ELDYN_API void friction_torque(const Model& model, const VectorRef& qd,
                               Eigen::Ref<Eigen::VectorXd> tau_f);

}  // namespace eldyn
