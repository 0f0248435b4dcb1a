// M(q) positive definite (private to the library): the check of the recursive path and its one
// message. M = L^T D L, tip first (the factorization ABA performs implicitly), has the pivots
// d_i = the articulated inertia about joint i with the joints after it free; M(q) is positive
// definite if and only if every d_i > 0. Otherwise qdd and M^-1 would be inf or NaN, so the
// call names the first joint whose articulated inertia vanished.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/model.hpp>

namespace eldyn::detail {

/// Throws NumericalError "<what>: M(q) is not positive definite at this q (the articulated
/// inertia about joint '<name>' is <d>)".
[[noreturn]] void throw_not_positive_definite(const char* what, const Model& model, int i,
                                              double d);

/// Throws (above) unless every pivot d[i] > 0 (d: n values, ABA's S^T IA S + rotor).
inline void check_pivots(const char* what, const Model& model, const double* d) {
  for (int i = 0; i < model.n(); ++i)
    if (!(d[i] > 0)) [[unlikely]]
      throw_not_positive_definite(what, model, i, d[i]);
}

/// Throws (above) naming the joint of the first pivot of M = L^T D L, tip first, that is not
/// > 0 (for an M whose Cholesky factorization failed; the error path only: it copies M).
[[noreturn]] void throw_first_bad_pivot(const char* what, const Model& model,
                                        const Eigen::MatrixXd& M);

/// data.llt = the Cholesky factor of data.M; when M is not positive definite, throws (above)
/// naming the joint of the first pivot of M = L^T D L, tip first, that is not > 0.
void factor_mass_matrix(const char* what, const Model& model, Data& data);

}  // namespace eldyn::detail
