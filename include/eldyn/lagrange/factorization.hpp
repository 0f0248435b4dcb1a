// How the Coriolis matrix C(q, qd) is factored out of the Coriolis and centrifugal torques
// C qd of the Euler-Lagrange equations (docs/theory.md, Secs. 9-10):
//
//   (C qd)_k = sum_ij (dm_kj/dq_i - 1/2 dm_ij/dq_k) qd_i qd_j
//
// fixes C qd, not C. The Christoffel factorization (lagrange::coriolis_matrix, coriolis.hpp)
// C_kj = sum_i c_ijk qd_i is the one with N = Mdot - 2C skew-symmetric; the alternative one
// reads C' off the unsymmetrized sum,
//
//   C'_kj = sum_i dm_kj/dq_i qd_i - 1/2 sum_i dm_ij/dq_k qd_i,   i.e.  C' = Mdot - A,
//   A_kj = 1/2 (dM/dq_k qd)_j,
//
// with C' qd = C qd and qd^T (Mdot - 2C') qd = 0, but Mdot - 2C' = 2A - Mdot not skew-symmetric
// (x^T (Mdot - 2C') x = 0 only for x = qd). Both are on the textbook path only.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <string>

namespace eldyn::lagrange {

/// How C(q, qd) is factored out of the Coriolis and centrifugal torques C qd.
enum class Factorization { christoffel, alternative };

/// "christoffel" / "alternative".
ELDYN_API const char* to_string(Factorization f);

/// The factorization named `name` ("christoffel" or "alternative"); throws ArgumentError
/// "factorization: unknown factorization '<name>' (valid: christoffel, alternative)".
ELDYN_API Factorization parse_factorization(const std::string& name);

/// data.C = C'(q, qd), C'_kj = sum_i dm_kj/dq_i qd_i - 1/2 sum_i dm_ij/dq_k qd_i: the same
/// C' qd as the Christoffel C, but Mdot - 2C' is not skew-symmetric. Sets data.dM, data.M.
/// O(n^4) with dM (as lagrange::coriolis_matrix); C' from dM is O(n^3).
ELDYN_API void alternative_coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                                           const VectorRef& qd);

/// data.C from the chosen factorization (christoffel: lagrange::coriolis_matrix, which also sets
/// data.christoffel; alternative: alternative_coriolis_matrix). Throws ArgumentError for a value
/// that is not a Factorization.
ELDYN_API void coriolis_matrix(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd, Factorization f);

}  // namespace eldyn::lagrange
