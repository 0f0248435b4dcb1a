// M(q) = sum_i m_i J_v,i^T J_v,i + J_w,i^T R_i I_i R_i^T J_w,i + diag(rotor)
// (Spong 2006, Sec. 7.2)
// and its analytic partial derivatives dM/dq_k.
#include <eldyn/error.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>

#include "../kinematics_detail.hpp"
#include "detail.hpp"

namespace eldyn::lagrange {
namespace detail {

void kinematics(const Model& model, Data& data, const VectorRef& q) {
  eldyn::detail::forward_kinematics(model, data, q);
  eldyn::detail::com_jacobians(model, data);
}

void assemble_mass_matrix(const Model& model, Data& data) {
  data.M.setZero();
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const double m = model.body(i).inertia.mass;
    const Matrix3X& Jv = data.Jv[s];
    const Matrix3X& Jw = data.Jw[s];
    // M_ab += m J_v,a . J_v,b + J_w,a . (I_w J_w,b) over joints a, b supporting body i
    for (int b = i; b >= 0; b = model.parent(b)) {
      const Eigen::Vector3d IJb = data.I_world[s] * Jw.col(b);
      for (int a = b; a >= 0; a = model.parent(a)) {
        const double x = m * Jv.col(a).dot(Jv.col(b)) + Jw.col(a).dot(IJb);
        data.M(a, b) += x;
        if (a != b) data.M(b, a) += x;
      }
    }
  }
  for (int i = 0; i < model.n(); ++i) data.M(i, i) += model.body(i).rotor_inertia;
}

void assemble_mass_matrix_derivatives(const Model& model, Data& data) {
  data.reserve_mass_matrix_derivatives();
  for (auto& D : data.dM) D.setZero();
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const double m = model.body(i).inertia.mass;
    const Matrix3X& Jv = data.Jv[s];
    const Matrix3X& Jw = data.Jw[s];
    const Eigen::Matrix3d& Iw = data.I_world[s];
    for (int k = i; k >= 0; k = model.parent(k)) {
      Eigen::MatrixXd& D = data.dM[static_cast<size_t>(k)];
      // dJ_v,i/dq_k and dJ_w,i/dq_k
      eldyn::detail::point_jacobian_derivative(model, data, i, data.com_world[s], k, data.J6);
      // w_k: joint k's angular velocity per unit rate (its Jacobian's angular column; 0 for a
      // prismatic joint, whose motion does not turn the world inertia)
      const Eigen::Vector3d w_k = Jw.col(k);
      for (int b = i; b >= 0; b = model.parent(b)) {
        const Eigen::Vector3d IJb = Iw * Jw.col(b);
        const Eigen::Vector3d IdJb = Iw * data.J6.col(b).tail<3>();
        // d(I_w)/dq_k J_w,b = w_k x (I_w J_w,b) - I_w (w_k x J_w,b)
        const Eigen::Vector3d dIJb = w_k.cross(IJb) - Iw * w_k.cross(Jw.col(b));
        for (int a = i; a >= 0; a = model.parent(a)) {
          // dM_ab/dq_k = m (dJv_a.Jv_b + Jv_a.dJv_b) + dJw_a.I Jw_b + Jw_a.I dJw_b + Jw_a.dI Jw_b
          D(a, b) += m * (data.J6.col(a).head<3>().dot(Jv.col(b)) +
                          Jv.col(a).dot(data.J6.col(b).head<3>())) +
                     data.J6.col(a).tail<3>().dot(IJb) + Jw.col(a).dot(IdJb) + Jw.col(a).dot(dIJb);
        }
      }
    }
  }
}

void mass_matrix_and_derivatives(const Model& model, Data& data, const VectorRef& q) {
  kinematics(model, data, q);
  assemble_mass_matrix(model, data);
  assemble_mass_matrix_derivatives(model, data);
}

}  // namespace detail

using eldyn::detail::Q;

void mass_matrix(const Model& model, Data& data, const VectorRef& q) {
  // M = sum_i m_i J_v,i^T J_v,i + J_w,i^T I_w,i J_w,i
  eldyn::detail::run<detail::M>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        detail::kinematics(m, d, q);
        detail::assemble_mass_matrix(m, d);
      },
      Q{q});
}

void mass_matrix_derivatives(const Model& model, Data& data, const VectorRef& q) {
  // dM/dq_k from the analytic dJ/dq_k, and M
  eldyn::detail::run<detail::M, detail::dM>(
      model, data,
      [](const Model& m, Data& d, const auto& q) { detail::mass_matrix_and_derivatives(m, d, q); },
      Q{q});
}

}  // namespace eldyn::lagrange
