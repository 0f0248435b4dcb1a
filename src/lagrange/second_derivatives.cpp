// The second derivatives of the centre-of-mass Jacobians, contracted with qd, and what the
// derivatives of the dynamics take from them (lagrange/derivatives.hpp): d(C qd)/dq and the
// Hessian of the potential energy, body by body.
//
// For joint k supporting joint j (k = j or an ancestor), turning q_k turns column j rigidly:
// d col_j/dq_k = a_k x col_j, a_k = z_k (revolute) or 0 (prismatic); for j a strict ancestor of
// k, only the point moves: d lin_j/dq_k = a_j x lin_k, d ang_j/dq_k = 0. The same rules applied
// to those products give the second derivatives; the contraction with qd on one derivative is
// the rate of d col_j/dq_k along qd, from J and Jdot.
//
// Body i (mass m, inertia I about its centre of mass, both in the root frame) moves with
// u = [v; w] = J qd; M's part is J^T diag(m, I) J. With Mdot qd = sum_i J^T r + Jdot^T h,
// h = [m v; I w], r = [m Jdot_v qd; I Jdot_w qd + w x I w]:
//   A_lk = d(Mdot qd)_l/dq_k,                       (sum_ij d^2 m_lj/dq_i dq_k qd_i qd_j)
//   B_lk = d^2 (u^T diag(m, I) u)/dq_l dq_k,         (qd^T d^2 M/dq_l dq_k qd)
//   d(C qd)_l/dq_k = A_lk - B_lk / 2.
// The derivatives of u: du/dq_l = [Jdot_v col l; Jdot_w col l + a_l x w] (lin_l = dp/dq_l, so
// d lin_j/dq_l = d lin_l/dq_j; and d ang_j/dq_l - d ang_l/dq_j = a_l x a_j), and their q_k
// derivatives those of Jdot, a_l and w. dI/dq_k x = a_k x (I x) - I (a_k x x).
#include "../kinematics_detail.hpp"
#include "detail.hpp"

namespace eldyn::lagrange::detail {

void point_jacobian_dot_derivative(const Model& model, int body, int k, const Matrix3X& Jv,
                                   const Matrix3X& Jw, const Matrix6X& Jdot,
                                   Eigen::Ref<Matrix6X> out) {
  out.setZero();
  if (!model.supports(k, body)) return;
  const Eigen::Vector3d a_k = Jw.col(k), a_k_dot = Jdot.col(k).tail<3>();
  for (int j = body; j >= 0; j = model.parent(j)) {
    if (model.supports(k, j)) {
      // d/dt (a_k x col_j)
      out.col(j).head<3>() = a_k_dot.cross(Jv.col(j)) + a_k.cross(Jdot.col(j).head<3>());
      out.col(j).tail<3>() = a_k_dot.cross(Jw.col(j)) + a_k.cross(Jdot.col(j).tail<3>());
    } else {
      // d/dt (a_j x lin_k)
      out.col(j).head<3>() =
          Jdot.col(j).tail<3>().cross(Jv.col(k)) + Jw.col(j).cross(Jdot.col(k).head<3>());
    }
  }
}

namespace {

// dI/dq x for the rotation rate a of the body: a x (I x) - I (a x x)
Eigen::Vector3d turned(const Eigen::Matrix3d& I, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& x) {
  return a.cross(I * x) - I * a.cross(x);
}

// One body's motion at (q, qd): what every derivative index k shares
struct BodyMotion {
  double m;
  const Eigen::Matrix3d& I;
  const Matrix3X& Jv;
  const Matrix3X& Jw;
  const Matrix6X& Jdot;
  Matrix6X& du;                                                 ///< du/dq_l, column l
  Eigen::Vector3d v = {}, w = {}, Iw = {}, r_v = {}, r_w = {};  ///< u = [v; w], I w, r
};

// The same differentiated by q_k, and what A_lk and B_lk take from it
struct Variation {
  const Matrix6X& dJ;                                                     ///< dJ/dq_k
  const Matrix6X& dJdot;                                                  ///< dJdot/dq_k
  Eigen::Vector3d a, dv = {}, dw = {};                                    ///< a_k, du/dq_k
  Eigen::Vector3d dh_v = {}, dh_w = {}, dr_v = {}, dr_w = {}, dI_w = {};  ///< dh, dr, dI w by q_k
};

// u, I w, r and du/dq_l of body i (b's Jacobians set)
void move(const Model& model, int i, const VectorRef& qd, BodyMotion& b) {
  b.v = b.Jv * qd;
  b.w = b.Jw * qd;
  b.Iw = b.I * b.w;
  b.r_v = b.m * (b.Jdot.topRows<3>() * qd);
  b.r_w = b.I * (b.Jdot.bottomRows<3>() * qd) + b.w.cross(b.Iw);
  b.du.setZero();
  for (int l = i; l >= 0; l = model.parent(l))
    b.du.col(l) << b.Jdot.col(l).head<3>(), b.Jdot.col(l).tail<3>() + b.Jw.col(l).cross(b.w);
}

// the derivatives of h and r by q_k (x.dJ, x.dJdot, x.a set)
void vary(const BodyMotion& b, const VectorRef& qd, int k, Variation& x) {
  x.dv = b.du.col(k).head<3>();
  x.dw = b.du.col(k).tail<3>();
  const Eigen::Vector3d ddot_v = x.dJdot.topRows<3>() * qd, ddot_w = x.dJdot.bottomRows<3>() * qd;
  x.dI_w = turned(b.I, x.a, b.w);
  x.dh_v = b.m * x.dv;
  x.dh_w = x.dI_w + b.I * x.dw;
  x.dr_v = b.m * ddot_v;
  const Eigen::Vector3d wdot = b.Jdot.bottomRows<3>() * qd;
  x.dr_w = turned(b.I, x.a, wdot) + b.I * ddot_w + x.dw.cross(b.Iw) + b.w.cross(x.dh_w);
}

// A_lk - B_lk / 2 - m g0 . d lin_l/dq_k: d(C qd)_l/dq_k and the Hessian of P, body b's part
double entry(const BodyMotion& b, const Variation& x, const Eigen::Vector3d& g0, int l) {
  // A_lk = d/dq_k (Jdot col l . h + J col l . r)
  const double A = x.dJdot.col(l).head<3>().dot(b.m * b.v) + x.dJdot.col(l).tail<3>().dot(b.Iw) +
                   b.Jdot.col(l).head<3>().dot(x.dh_v) + b.Jdot.col(l).tail<3>().dot(x.dh_w) +
                   x.dJ.col(l).head<3>().dot(b.r_v) + x.dJ.col(l).tail<3>().dot(b.r_w) +
                   b.Jv.col(l).dot(x.dr_v) + b.Jw.col(l).dot(x.dr_w);
  // d^2 u/dq_k dq_l, with a_l and its q_k derivative
  const Eigen::Vector3d a_l = b.Jw.col(l), da_l = x.dJ.col(l).tail<3>();
  const Eigen::Vector3d dl_v = b.du.col(l).head<3>(), dl_w = b.du.col(l).tail<3>();
  const Eigen::Vector3d dkl_v = x.dJdot.col(l).head<3>();
  const Eigen::Vector3d dkl_w = x.dJdot.col(l).tail<3>() + da_l.cross(b.w) + a_l.cross(x.dw);
  // d^2 I/dq_k dq_l w
  const Eigen::Vector3d ddI_w = da_l.cross(b.Iw) + a_l.cross(x.dI_w) -
                                turned(b.I, x.a, a_l.cross(b.w)) - b.I * da_l.cross(b.w);
  // B_lk = d^2/dq_k dq_l (m v . v + w . I w)
  const double B = 2 * b.m * (x.dv.dot(dl_v) + b.v.dot(dkl_v)) + 2 * x.dw.dot(b.I * dl_w) +
                   2 * b.w.dot(b.I * dkl_w) + 2 * b.w.dot(turned(b.I, x.a, dl_w)) +
                   2 * x.dw.dot(turned(b.I, a_l, b.w)) + b.w.dot(ddI_w);
  return A - 0.5 * B - b.m * g0.dot(x.dJ.col(l).head<3>());
}

}  // namespace

void add_coriolis_and_gravity_derivatives(const Model& model, Data& data, const VectorRef& qd,
                                          Eigen::MatrixXd& out) {
  Matrix6X &Jdot = data.J6_derivatives[0], &du = data.J6_derivatives[1];
  Matrix6X& dJdot = data.J6_derivatives[2];
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const Eigen::Vector3d& p = data.com_world[s];
    // u, h, r and du/dq_l of body i
    eldyn::detail::point_jacobian_dot(model, data, i, p, qd, Jdot);
    BodyMotion b{model.body(i).inertia.mass, data.I_world[s], data.Jv[s], data.Jw[s], Jdot, du};
    move(model, i, qd, b);
    // column k of every joint k that supports body i, row l of every such joint l
    for (int k = i; k >= 0; k = model.parent(k)) {
      eldyn::detail::point_jacobian_derivative(model, data, i, p, k, data.J6);
      point_jacobian_dot_derivative(model, i, k, b.Jv, b.Jw, Jdot, dJdot);
      Variation x{data.J6, dJdot, b.Jw.col(k)};
      vary(b, qd, k, x);
      for (int l = i; l >= 0; l = model.parent(l)) out(l, k) += entry(b, x, model.gravity(), l);
    }
  }
}

}  // namespace eldyn::lagrange::detail
