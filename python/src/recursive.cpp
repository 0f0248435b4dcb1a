// eldyn.recursive: the spatial-algebra algorithms (Featherstone; Echeandia & Wensing) as
// functions of the model and arrays (a Data optional) returning NumPy arrays (dynamics.hpp).
#include "dynamics.hpp"

namespace eldyn::python {

namespace {

using namespace dynamics;

// the dynamics: RNEA, ABA, CRBA, g(q), M^-1
void bind_recursive_dynamics(py::module_& m) {
  namespace rec = recursive;
  def_dynamics(
      m, "inverse_dynamics", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a, std::span<const ExternalWrench> w) {
        rec::inverse_dynamics(mo, d, q, qd, a, w);
      },
      tau,
      "RNEA: tau = M qdd + C qd + g + tau_f(qd) - sum J^T F (n,), N m (N). q (n,) rad or m, "
      "qd (n,) rad/s, qdd (n,) rad/s^2, wrenches: a list of ExternalWrench. O(n).");
  def_dynamics(
      m, "forward_dynamics", "tau",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef t, std::span<const ExternalWrench> w) {
        rec::forward_dynamics(mo, d, q, qd, t, w);
      },
      qdd,
      "ABA: qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)) (n,), rad/s^2. tau (n,) N m. "
      "O(n). NumericalError, naming the joint, when M(q) is not positive definite at q.");
  def_q(
      m, "mass_matrix", [](const Model& mo, Data& d, VRef q) { rec::mass_matrix(mo, d, q); }, M,
      "CRBA: M(q) (n, n), kg m^2, rotor inertia included. O(n d).");
  def_q(
      m, "gravity", [](const Model& mo, Data& d, VRef q) { rec::gravity(mo, d, q); }, g,
      "g(q) (n,), N m: the torque that holds the arm still. O(n).");
  def_q(
      m, "mass_matrix_inverse",
      [](const Model& mo, Data& d, VRef q) { rec::mass_matrix_inverse(mo, d, q); },
      [](const Data& d) { return to_numpy_matrix(d.Minv); },
      "M(q)^-1 (n, n) without forming M, rotor inertia included. O(n^2). NumericalError, naming "
      "the joint, when M(q) is not positive definite at q.");
}

// the velocity terms: C qd, C qd + g, C^T qd, C, Mdot, the Christoffel symbols
void bind_recursive_coriolis(py::module_& m) {
  namespace rec = recursive;
  def_q_qd(
      m, "coriolis_forces",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::coriolis_forces(mo, d, q, qd); },
      [](const Data& d) { return to_numpy(d.Cqd); },
      "C(q, qd) qd (n,), N m: Coriolis and centrifugal torques. O(n).");
  def_q_qd(
      m, "bias_forces",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::bias_forces(mo, d, q, qd); },
      [](const Data& d) { return to_numpy(d.b); }, "C(q, qd) qd + g(q) (n,), N m. O(n).");
  def_q_qd(
      m, "coriolis_transpose_forces",
      [](const Model& mo, Data& d, VRef q, VRef qd) {
        rec::coriolis_transpose_forces(mo, d, q, qd);
      },
      [](const Data& d) { return to_numpy(d.CTqd); }, "C(q, qd)^T qd (n,), N m. O(n).");
  def_q_qd(
      m, "generalized_momentum",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::generalized_momentum(mo, d, q, qd); },
      [](const Data& d) { return to_numpy(d.p); },
      "p = M(q) qd = dK/dqd (n,), kg m^2/s or kg m/s, rotor inertia included, without forming "
      "M. O(n).");
  def_q_qd(
      m, "observer_terms",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::observer_terms(mo, d, q, qd); },
      [](const Data& d) { return py::make_tuple(to_numpy(d.p), to_numpy(d.beta)); },
      "(p, beta): p = M(q) qd and beta = g(q) - C(q, qd)^T qd (n,) each, in one pass: the "
      "momentum observer's terms (control.MomentumObserver). O(n).");
  def_q_qd(
      m, "coriolis_matrix",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::coriolis_matrix(mo, d, q, qd); }, C,
      "C(q, qd) (n, n), N m s: C_kj = sum_i c_ijk qd_i (Mdot - 2C skew). O(N d).");
  def_q_qd(
      m, "mass_matrix_dot",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::mass_matrix_dot(mo, d, q, qd); }, Mdot,
      "dM/dt = C + C^T (n, n) at q, qd.");
  def_q(
      m, "christoffel", [](const Model& mo, Data& d, VRef q) { rec::christoffel(mo, d, q); }, c,
      "Christoffel symbols of the first kind c[i, j, k] = c_ijk (n, n, n), kg m^2: "
      "C_kj = sum_i c_ijk qd_i. O(N d^2).");
}

// the joint motion axes, point Jacobians, and every quantity at once
void bind_recursive_jacobians(py::module_& m) {
  namespace rec = recursive;
  def_q(
      m, "jacobians", [](const Model& mo, Data& d, VRef q) { rec::jacobians(mo, d, q); },
      [](const Data& d) { return to_numpy_matrix(d.J); },
      "(6, n) joint motion axes in the root frame, column j = [v_j; w_j] (v_j at the root "
      "origin): body i's spatial velocity is the sum of its supporting columns times qd. O(n).");
  m.def(
      "point_jacobian",
      [](PyModel& p, const py::object& q, int body, const py::object& point,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        rec::point_jacobian(p.model, workspace(p, data), qa.map, body, vector3("point", point), J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("point"), kData,
      "(6, n) geometric Jacobian of the point `point` (3,) (m, root frame) fixed to body "
      "`body`, from the joint axes. O(n).");
  def_q_qd(
      m, "compute_all",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::compute_all(mo, d, q, qd); },
      [](const Data& d) { return all_members(d, false); },
      "dict of M (n, n), g (n,), C (n, n), Mdot (n, n), christoffel (n, n, n), tau_f (n,).");
}

// the regressors: Y pi = tau, the Slotine-Li Y, Y_p pi = p, y_E . pi = K + P (parameters.hpp)
void bind_recursive_regressors(py::module_& m) {
  namespace rec = recursive;
  def_q_qd_x(
      m, "inverse_dynamics_regressor", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a) {
        rec::inverse_dynamics_regressor(mo, d, q, qd, a);
      },
      Y,
      "Y(q, qd, qdd) (n, P), P = 15 nb: Y @ parameters(model) = inverse_dynamics(q, qd, qdd) "
      "= M qdd + C qd + g + tau_f(qd), one column per parameter (parameter_names). O(n^2).");
  def_reference(
      m, "slotine_li_regressor",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef v, VRef a) {
        rec::slotine_li_regressor(mo, d, q, qd, v, a);
      },
      Y,
      "Y(q, qd, qd_r, qdd_r) (n, P): Y @ pi = M qdd_r + C(q, qd) qd_r + g + b qd_r + "
      "coulomb(qd) + offset, C the Christoffel C; qd_r = qd, qdd_r = qdd give "
      "inverse_dynamics_regressor. O(n^2).");
  def_q_qd(
      m, "momentum_regressor",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::momentum_regressor(mo, d, q, qd); }, Y_p,
      "Y_p(q, qd) (n, P): Y_p @ pi = p = M(q) qd. O(n^2).");
  def_q_qd(
      m, "energy_regressor",
      [](const Model& mo, Data& d, VRef q, VRef qd) { rec::energy_regressor(mo, d, q, qd); }, y_E,
      "y_E(q, qd) (P,): y_E @ pi = K + P, the total energy, J (friction columns 0). O(n).");
}

// the derivatives of the dynamics (recursive/derivatives.hpp): tuples of three (n, n) arrays
void bind_recursive_derivatives(py::module_& m) {
  namespace rec = recursive;
  def_dynamics(
      m, "inverse_dynamics_derivatives", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a, std::span<const ExternalWrench> w) {
        rec::inverse_dynamics_derivatives(mo, d, q, qd, a, w);
      },
      [](const Data& d) {
        return py::make_tuple(to_numpy_matrix(d.dtau_dq), to_numpy_matrix(d.dtau_dqd), M(d));
      },
      "(dtau_dq, dtau_dqd, M), each (n, n): the derivatives of inverse dynamics at (q, qd, qdd) "
      "with the wrenches; dtau_dqd = 2 C + diag(b) for the Christoffel C and viscous b. O(n^2).");
  def_dynamics(
      m, "forward_dynamics_derivatives", "tau",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef t, std::span<const ExternalWrench> w) {
        rec::forward_dynamics_derivatives(mo, d, q, qd, t, w);
      },
      [](const Data& d) {
        return py::make_tuple(to_numpy_matrix(d.dqdd_dq), to_numpy_matrix(d.dqdd_dqd),
                              to_numpy_matrix(d.Minv));
      },
      "(dqdd_dq, dqdd_dqd, Minv), each (n, n): the derivatives of forward dynamics at "
      "(q, qd, tau) with the wrenches; dqdd/dtau = Minv. NumericalError when M(q) is singular.");
}

}  // namespace

// eldyn.recursive: the submodule and its functions
void bind_recursive(py::module_& parent) {
  py::module_ m = parent.def_submodule("recursive",
                                       "The recursive (spatial algebra) path: O(n) "
                                       "RNEA, CRBA, ABA, C, Christoffel, M^-1, regressors.");
  bind_recursive_dynamics(m);
  bind_recursive_coriolis(m);
  bind_recursive_jacobians(m);
  bind_recursive_regressors(m);
  bind_recursive_derivatives(m);
}

}  // namespace eldyn::python
