// eldyn.lagrange: the textbook path (Spong, Hutchinson & Vidyasagar 2006, Ch. 7) as functions
// of the model and arrays (a Data optional) returning NumPy arrays (dynamics.hpp).
#include "dynamics.hpp"

namespace eldyn::python {

namespace {

using namespace dynamics;

// M(q) from the COM Jacobians, dM/dq, the Christoffel symbols, Mdot and g(q)
void bind_lagrange_inertia(py::module_& m) {
  namespace lag = lagrange;
  def_q(
      m, "mass_matrix", [](const Model& mo, Data& d, VRef q) { lag::mass_matrix(mo, d, q); }, M,
      "M(q) = sum_i m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i + diag(rotor) (n, n). O(n^3).");
  def_q(
      m, "mass_matrix_derivatives",
      [](const Model& mo, Data& d, VRef q) { lag::mass_matrix_derivatives(mo, d, q); },
      [](const Data& d) { return tensor_to_numpy(d.dM); },
      "dM[k, i, j] = dM_ij/dq_k (n, n, n), analytic. O(n^4).");
  def_q(
      m, "christoffel", [](const Model& mo, Data& d, VRef q) { lag::christoffel(mo, d, q); }, c,
      "c[i, j, k] = c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) (n, n, n). O(n^4).");
  def_q_qd(
      m, "mass_matrix_dot",
      [](const Model& mo, Data& d, VRef q, VRef qd) { lag::mass_matrix_dot(mo, d, q, qd); }, Mdot,
      "Mdot = sum_k dM/dq_k qd_k (n, n).");
  def_q(
      m, "gravity", [](const Model& mo, Data& d, VRef q) { lag::gravity(mo, d, q); }, g,
      "g(q) = dP/dq (n,), N m. O(n^2).");
  def_q_qd(
      m, "generalized_momentum",
      [](const Model& mo, Data& d, VRef q, VRef qd) { lag::generalized_momentum(mo, d, q, qd); },
      [](const Data& d) { return to_numpy(d.p); },
      "p = dK/dqd = M(q) qd (n,), kg m^2/s or kg m/s, from the textbook M. O(n^2).");
}

// C(q, qd) in both factorizations, and the energies
void bind_lagrange_coriolis(py::module_& m) {
  namespace lag = lagrange;
  m.def(
      "coriolis_matrix",
      [](PyModel& p, const py::object& q, const py::object& qd, const std::string& factorization,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Data& d = workspace(p, data);
        lag::coriolis_matrix(p.model, d, qa.map, qda.map, lag::parse_factorization(factorization));
        return C(d);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("factorization") = "christoffel",
      kData,
      "C(q, qd) (n, n) from the Christoffel symbols (factorization='christoffel', Mdot - 2C "
      "skew) or C' = Mdot - A ('alternative'). O(n^4).");
  def_q_qd(
      m, "alternative_coriolis_matrix",
      [](const Model& mo, Data& d, VRef q, VRef qd) {
        lag::alternative_coriolis_matrix(mo, d, q, qd);
      },
      C, "C'(q, qd) (n, n): C' qd = C qd, Mdot - 2C' not skew-symmetric.");
  m.def(
      "kinetic_energy",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        return lag::kinetic_energy(p.model, workspace(p, data), qa.map, qda.map);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), kData, "K = 1/2 qd^T M qd, J.");
  m.def(
      "potential_energy",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        return lag::potential_energy(p.model, workspace(p, data), qa.map);
      },
      py::arg("model"), py::arg("q"), kData, "P = -sum_i m_i g0^T p_c,i, J.");
}

// the dynamics, the generalized forces of wrenches, and every quantity at once
void bind_lagrange_dynamics(py::module_& m) {
  namespace lag = lagrange;
  def_dynamics(
      m, "inverse_dynamics", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a, std::span<const ExternalWrench> w) {
        lag::inverse_dynamics(mo, d, q, qd, a, w);
      },
      tau, "tau = M qdd + C qd + g + tau_f(qd) - sum J^T F (n,), N m. O(n^4).");
  def_dynamics(
      m, "forward_dynamics", "tau",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef t, std::span<const ExternalWrench> w) {
        lag::forward_dynamics(mo, d, q, qd, t, w);
      },
      qdd,
      "qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)) (n,) by Cholesky of M; NumericalError "
      "when M(q) is not positive definite.");
  m.def(
      "generalized_forces",
      [](PyModel& p, const py::object& q, const py::object& w, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        const std::vector<ExternalWrench> ws = wrenches(w);
        Eigen::VectorXd out(p.model.n());
        lag::generalized_forces(p.model, workspace(p, data), qa.map, ws, out);
        return to_numpy(out);
      },
      py::arg("model"), py::arg("q"), py::arg("wrenches"), kData,
      "sum_w J_w^T [f_w; n_w] (n,), N m: the generalized forces of external wrenches.");
  def_q_qd(
      m, "compute_all",
      [](const Model& mo, Data& d, VRef q, VRef qd) { lag::compute_all(mo, d, q, qd); },
      [](const Data& d) { return all_members(d, true); },
      "dict of M, dM (n, n, n), christoffel, C, Mdot, g, tau_f, kinematics computed once.");
}

// the regressors from the linearity of the Lagrangian in pi: the same as eldyn.recursive's
void bind_lagrange_regressors(py::module_& m) {
  namespace lag = lagrange;
  def_q_qd_x(
      m, "inverse_dynamics_regressor", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a) {
        lag::inverse_dynamics_regressor(mo, d, q, qd, a);
      },
      Y,
      "Y(q, qd, qdd) (n, P), P = 15 nb: Y @ parameters(model) = M qdd + C qd + g + tau_f(qd), "
      "column p the equation of motion of parameter p's Lagrangian alone. O(n^3).");
  def_reference(
      m, "slotine_li_regressor",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef v, VRef a) {
        lag::slotine_li_regressor(mo, d, q, qd, v, a);
      },
      Y,
      "Y(q, qd, qd_r, qdd_r) (n, P): Y @ pi = M qdd_r + C(q, qd) qd_r + g + b qd_r + "
      "coulomb(qd) + offset, C from the Christoffel symbols of each M_p. O(n^3).");
  def_q_qd(
      m, "momentum_regressor",
      [](const Model& mo, Data& d, VRef q, VRef qd) { lag::momentum_regressor(mo, d, q, qd); }, Y_p,
      "Y_p(q, qd) (n, P): Y_p @ pi = p = M(q) qd. O(n^3).");
  def_q_qd(
      m, "energy_regressor",
      [](const Model& mo, Data& d, VRef q, VRef qd) { lag::energy_regressor(mo, d, q, qd); }, y_E,
      "y_E(q, qd) (P,): y_E @ pi = K + P, J (friction columns 0).");
}

// the derivatives of the dynamics from the Lagrangian (lagrange/derivatives.hpp): tuples of
// three (n, n) arrays, as eldyn.recursive's
void bind_lagrange_derivatives(py::module_& m) {
  namespace lag = lagrange;
  def_dynamics(
      m, "inverse_dynamics_derivatives", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a, std::span<const ExternalWrench> w) {
        lag::inverse_dynamics_derivatives(mo, d, q, qd, a, w);
      },
      [](const Data& d) {
        return py::make_tuple(to_numpy_matrix(d.dtau_dq), to_numpy_matrix(d.dtau_dqd), M(d));
      },
      "(dtau_dq, dtau_dqd, M), each (n, n): the derivatives of inverse dynamics at (q, qd, qdd) "
      "with the wrenches, from the Lagrangian: dtau/dq_k = dM/dq_k qdd + d(C qd)/dq_k + the "
      "Hessian of P - (dJ/dq_k)^T F, dtau_dqd = 2 C + diag(b). O(n^3).");
  def_dynamics(
      m, "forward_dynamics_derivatives", "tau",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef t, std::span<const ExternalWrench> w) {
        lag::forward_dynamics_derivatives(mo, d, q, qd, t, w);
      },
      [](const Data& d) {
        return py::make_tuple(to_numpy_matrix(d.dqdd_dq), to_numpy_matrix(d.dqdd_dqd),
                              to_numpy_matrix(d.Minv));
      },
      "(dqdd_dq, dqdd_dqd, Minv), each (n, n): the derivatives of forward dynamics at "
      "(q, qd, tau) with the wrenches, -M^-1 dtau at the qdd found; dqdd/dtau = Minv. "
      "NumericalError when M(q) is not positive definite.");
}

}  // namespace

// eldyn.lagrange: the submodule and its functions
void bind_lagrange(py::module_& parent) {
  py::module_ m = parent.def_submodule("lagrange",
                                       "The textbook Euler-Lagrange path: M from the "
                                       "COM Jacobians, dM/dq, Christoffel symbols, regressors.");
  bind_lagrange_inertia(m);
  bind_lagrange_coriolis(m);
  bind_lagrange_dynamics(m);
  bind_lagrange_regressors(m);
  bind_lagrange_derivatives(m);
}

}  // namespace eldyn::python
