// eldyn.recursive and eldyn.lagrange: every algorithm of the two paths as a function of the
// model and arrays (a Data optional) returning NumPy arrays. Shapes: n = model.n; vectors (n,),
// matrices (n, n), c[i, j, k] = c_ijk and dM[k, i, j] = dM_ij/dq_k (n, n, n).
#include "common.hpp"

namespace eldyn::python {

namespace {

using VRef = const VectorRef&;
const auto kData = py::arg("data") = py::none();

// f(model, q) -> result(data)
template <typename Compute, typename Result>
void def_q(py::module_& m, const char* name, Compute compute, Result result, const char* doc) {
  m.def(
      name,
      [compute, result](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        compute(p.model, d, qa.map);
        return result(d);
      },
      py::arg("model"), py::arg("q"), kData, doc);
}

// f(model, q, qd) -> result(data)
template <typename Compute, typename Result>
void def_q_qd(py::module_& m, const char* name, Compute compute, Result result, const char* doc) {
  m.def(
      name,
      [compute, result](PyModel& p, const py::object& q, const py::object& qd,
                        const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Data& d = workspace(p, data);
        compute(p.model, d, qa.map, qda.map);
        return result(d);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), kData, doc);
}

// f(model, q, qd, x, wrenches) -> result(data): inverse (x = qdd) and forward (x = tau) dynamics
template <typename Compute, typename Result>
void def_dynamics(py::module_& m, const char* name, const char* x, Compute compute, Result result,
                  const char* doc) {
  m.def(
      name,
      [compute, result, x](PyModel& p, const py::object& q, const py::object& qd,
                           const py::object& xv, const py::object& w, const py::object& data) {
        const long n = p.model.n();
        const VectorArg qa("q", q, n), qda("qd", qd, n), xa(x, xv, n);
        Data& d = workspace(p, data);
        if (w.is_none()) {
          compute(p.model, d, qa.map, qda.map, xa.map, std::span<const ExternalWrench>());
        } else {
          const std::vector<ExternalWrench> ws = wrenches(w);
          compute(p.model, d, qa.map, qda.map, xa.map, std::span<const ExternalWrench>(ws));
        }
        return result(d);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg(x), py::arg("wrenches") = py::none(),
      kData, doc);
}

const auto tau = [](const Data& d) { return to_numpy(d.tau); };
const auto qdd = [](const Data& d) { return to_numpy(d.qdd); };
const auto M = [](const Data& d) { return to_numpy_matrix(d.M); };
const auto C = [](const Data& d) { return to_numpy_matrix(d.C); };
const auto Mdot = [](const Data& d) { return to_numpy_matrix(d.Mdot); };
const auto g = [](const Data& d) { return to_numpy(d.g); };
const auto c = [](const Data& d) { return christoffel_to_numpy(d); };

// the members compute_all fills, by name
py::dict all_members(const Data& d, bool with_dM) {
  py::dict r;
  r["M"] = M(d);
  r["g"] = g(d);
  r["C"] = C(d);
  r["Mdot"] = Mdot(d);
  r["christoffel"] = c(d);
  r["tau_f"] = to_numpy(d.tau_f);
  if (with_dM) r["dM"] = tensor_to_numpy(d.dM);
  return r;
}

// eldyn.recursive: the spatial-algebra algorithms (Featherstone; Echeandia & Wensing)
void bind_recursive(py::module_& m) {
  namespace rec = recursive;
  def_dynamics(
      m, "inverse_dynamics", "qdd",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef a, std::span<const ExternalWrench> w) {
        rec::inverse_dynamics(mo, d, q, qd, a, w);
      },
      tau,
      "RNEA: tau = M qdd + C qd + g + tau_f(qd) - sum J^T F (n,), N m (N). q (n,) rad or m, "
      "qd (n,) rad/s, qdd (n,) rad/s^2, wrenches: a list of ExternalWrench. O(n).");
  def_q(
      m, "mass_matrix", [](const Model& mo, Data& d, VRef q) { rec::mass_matrix(mo, d, q); }, M,
      "CRBA: M(q) (n, n), kg m^2, rotor inertia included. O(n d).");
  def_dynamics(
      m, "forward_dynamics", "tau",
      [](const Model& mo, Data& d, VRef q, VRef qd, VRef t, std::span<const ExternalWrench> w) {
        rec::forward_dynamics(mo, d, q, qd, t, w);
      },
      qdd,
      "ABA: qdd = M^-1 (tau + sum J^T F - C qd - g - tau_f(qd)) (n,), rad/s^2. tau (n,) N m. "
      "O(n). NumericalError, naming the joint, when M(q) is not positive definite at q.");
  def_q(
      m, "gravity", [](const Model& mo, Data& d, VRef q) { rec::gravity(mo, d, q); }, g,
      "g(q) (n,), N m: the torque that holds the arm still. O(n).");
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
  def_q(
      m, "mass_matrix_inverse",
      [](const Model& mo, Data& d, VRef q) { rec::mass_matrix_inverse(mo, d, q); },
      [](const Data& d) { return to_numpy_matrix(d.Minv); },
      "M(q)^-1 (n, n) without forming M, rotor inertia included. O(n^2). NumericalError, naming "
      "the joint, when M(q) is not positive definite at q.");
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

// eldyn.lagrange: the textbook path (Spong, Hutchinson & Vidyasagar 2006, Ch. 7)
void bind_lagrange(py::module_& m) {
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
  def_q_qd(
      m, "mass_matrix_dot",
      [](const Model& mo, Data& d, VRef q, VRef qd) { lag::mass_matrix_dot(mo, d, q, qd); }, Mdot,
      "Mdot = sum_k dM/dq_k qd_k (n, n).");
  def_q(
      m, "gravity", [](const Model& mo, Data& d, VRef q) { lag::gravity(mo, d, q); }, g,
      "g(q) = dP/dq (n,), N m. O(n^2).");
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

}  // namespace

void bind_dynamics(py::module_& m) {
  py::module_ rec = m.def_submodule("recursive",
                                    "The recursive (spatial algebra) path: O(n) "
                                    "RNEA, CRBA, ABA, C, Christoffel, M^-1.");
  bind_recursive(rec);
  py::module_ lag = m.def_submodule("lagrange",
                                    "The textbook Euler-Lagrange path: M from the "
                                    "COM Jacobians, dM/dq, Christoffel symbols.");
  bind_lagrange(lag);
}

}  // namespace eldyn::python
