// The physical identities of the Euler-Lagrange model (Spong, Hutchinson & Vidyasagar 2006,
// Ch. 7), each as an error measure at one state: what `eldyn check` reports and what the test
// suite asserts, from this one implementation.
//
//   M symmetric, M positive definite, N = Mdot - 2C skew-symmetric, Mdot = C + C^T = dM/dt,
//   C(q, 0) = 0, c_ijk = c_jik, dE/dt = qd^T (tau - tau_f), recursive path = textbook path.
//
// Every measure computes what it needs at the state on the chosen path (Path::recursive: rnea,
// crba, recursive::compute_all; Path::lagrange: the lagrange:: functions), writing into `data`,
// and returns a relative error that must stay <= the property's tolerance (M positive definite:
// the smallest eigenvalue, which must stay > 0). A measure is NaN when the quantities it is made
// of are not finite. The measures allocate: they are for checking, not for control loops.
//
// The Coriolis matrix may be factored two ways (lagrange::Factorization, factorization.hpp). The
// measures that take a Factorization check the C of that factorization; without one, and for
// Factorization::christoffel, they are the measures of the Christoffel C. The alternative C' is
// on the textbook path only (ArgumentError with Path::recursive). With it N' = Mdot - 2C' is not
// skew-symmetric, and neither is Mdot = C' + C'^T: properties(Factorization::alternative) lists
// that property as expected to fail, and checks C' qd = C qd and qd^T N' qd = 0 instead.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/model.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace eldyn::identities {

/// The path whose quantities a measure checks: recursive:: or lagrange:: (the textbook path).
enum class Path { recursive, lagrange };

/// "recursive" or "lagrange".
ELDYN_API const char* to_string(Path path);

/// One state of the robot.
struct State {
  Eigen::VectorXd q, qd, qdd;
};

/// The error measure of a property at state s on `path`.
using Measure = double (*)(const Model& model, Data& data, const State& s, Path path);

/// A property: its name, what its error measure is, its tolerance and the measure itself.
struct Property {
  std::string name;
  std::string measure;  ///< what error() returns, in words
  double tolerance;
  /// false: error() must stay <= tolerance; true: error() must stay > tolerance (M positive
  /// definite: the smallest eigenvalue, worst = lowest)
  bool lower_bound;
  Measure error;
  /// true: a property that does not hold for the factorization and is not required to (N' =
  /// Mdot - 2C' skew-symmetric for the alternative factorization); shown with its error, its
  /// failure expected, never counted as a failed check
  bool expected_to_fail = false;
};

/// Every property of the Christoffel factorization, in the order `eldyn check` prints them.
ELDYN_API const std::vector<Property>& properties();

/// Every property of factorization f, in the order `eldyn check --factorization` prints them:
/// christoffel, properties(); alternative, the same properties of C' (Mdot = dM/dt without
/// C' + C'^T), N' skew-symmetric expected to fail, and C' qd = C qd, qd^T N' qd = 0. The measures
/// of the alternative list need Path::lagrange.
ELDYN_API const std::vector<Property>& properties(lagrange::Factorization f);

/// True when `value` is finite and within p's tolerance.
ELDYN_API bool passes(const Property& p, double value);

/// M symmetric: max|M - M^T| / max|M|.
ELDYN_API double mass_matrix_asymmetry(const Model& model, Data& data, const State& s, Path path);

/// M positive definite: the smallest eigenvalue of M, -inf when its Cholesky factorization fails.
ELDYN_API double mass_matrix_smallest_eigenvalue(const Model& model, Data& data, const State& s,
                                                 Path path);

/// N = Mdot - 2C skew-symmetric: max|N + N^T| / S, S = max|Mdot| + max|C| + max|M| max|qd|.
ELDYN_API double skew_symmetry_error(const Model& model, Data& data, const State& s, Path path);
/// The same for the C of factorization f: max|N + N^T| / S, N = Mdot - 2C. Large (not ~eps) for
/// the alternative factorization, where N' + N'^T = 2 (A + A^T - Mdot).
ELDYN_API double skew_symmetry_error(const Model& model, Data& data, const State& s, Path path,
                                     lagrange::Factorization f);

/// Mdot = C + C^T = dM/dt: max(max|FD - (C + C^T)|, max|FD - Mdot|) / S, FD = five_point of M
/// along q + t qd with step mass_matrix_step / max(1, max|qd|), S as skew_symmetry_error's.
ELDYN_API double mass_matrix_dot_error(const Model& model, Data& data, const State& s, Path path);
/// The same for factorization f; for the alternative one, Mdot = dM/dt only: max|FD - Mdot| / S
/// (C' + C'^T = Mdot fails with the skew symmetry of N': N' + N'^T = 2 (Mdot - C' - C'^T)).
ELDYN_API double mass_matrix_dot_error(const Model& model, Data& data, const State& s, Path path,
                                       lagrange::Factorization f);

/// C(q, 0) = 0: max|C(q, 0)| / max|c_ijk(q)|.
ELDYN_API double coriolis_at_rest(const Model& model, Data& data, const State& s, Path path);
/// The same for the C of factorization f.
ELDYN_API double coriolis_at_rest(const Model& model, Data& data, const State& s, Path path,
                                  lagrange::Factorization f);

/// c_ijk = c_jik: max|c_ijk - c_jik| / max|c_ijk|.
ELDYN_API double christoffel_asymmetry(const Model& model, Data& data, const State& s, Path path);

/// dE/dt = qd^T (tau - tau_f), E = 1/2 qd^T M qd + P along q(t) = q + qd t + qdd t^2 / 2:
/// |FD - qd^T (tau - tau_f)| / sum_i |qd_i| (|M qdd| + |C qd| + |g|)_i, FD = five_point of E
/// with step energy_step / max(1, max|qd|, max|qdd|).
ELDYN_API double power_balance_error(const Model& model, Data& data, const State& s, Path path);
/// The same with tau = M qdd + C qd + g + tau_f from the C of factorization f.
ELDYN_API double power_balance_error(const Model& model, Data& data, const State& s, Path path,
                                     lagrange::Factorization f);

/// C qd of factorization f = C qd of the Christoffel C (on the same path):
/// max|C qd - C_christoffel qd| / (S max|qd|), S as skew_symmetry_error's (with this C). 0 for
/// the Christoffel factorization itself.
ELDYN_API double factorization_product_error(const Model& model, Data& data, const State& s,
                                             Path path, lagrange::Factorization f);

/// qd^T N qd = 0, N = Mdot - 2C with the C of factorization f (for the alternative one, the part
/// of the skew symmetry that survives): |qd^T N qd| / (|qd|^2 S), S as skew_symmetry_error's.
ELDYN_API double velocity_quadratic_form_error(const Model& model, Data& data, const State& s,
                                               Path path, lagrange::Factorization f);

/// recursive = textbook path, whatever `path`: the largest of ||recursive - textbook|| / D over
/// tau (rnea), M (crba), C, Mdot, g (recursive::compute_all), D = ||M|| (1 + |qd|^2) + ||g||;
/// of ||c_ijk recursive - textbook|| / ||M|| per k; and of ||qdd (aba at the textbook tau) -
/// qdd|| / max(||qdd||, 1e-9 (1 + ||qdd||)).
ELDYN_API double paths_difference(const Model& model, Data& data, const State& s, Path path);

/// Steps of the finite differences: of M along qd (mass_matrix_dot_error) and of E along t
/// (power_balance_error), before the division by the size of the velocities.
inline constexpr double mass_matrix_step = 1e-4;
inline constexpr double energy_step = 1e-3;

/// The derivative of f at 0 by the 4th-order central difference
///   (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / (12 h),
/// truncation error O(h^4), rounding error O(eps / h). f(t) returns a double or a plain Eigen
/// matrix or vector (a value, not an expression that refers to a workspace f reuses).
template <class F>
auto five_point(F&& f, double h) {
  using Result = std::remove_cvref_t<std::invoke_result_t<F&, double>>;
  static_assert(
      std::is_floating_point_v<Result> || std::is_base_of_v<Eigen::PlainObjectBase<Result>, Result>,
      "five_point: f must return a double or a plain Eigen matrix");
  return Result(((f(-2 * h) - f(2 * h)) + 8 * (f(h) - f(-h))) / (12 * h));
}

}  // namespace eldyn::identities
