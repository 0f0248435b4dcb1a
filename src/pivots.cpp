// M(q) positive definite: the message, and the L^T D L pivots of a dense M (pivots.hpp).
#include "pivots.hpp"

#include <eldyn/error.hpp>
#include <iomanip>
#include <sstream>

namespace eldyn::detail {

void throw_not_positive_definite(const char* what, const Model& model, int i, double d) {
  std::ostringstream s;
  s << what << ": M(q) is not positive definite at this q (the articulated inertia about joint '"
    << model.coordinate_joint(i).joint_name << "' is " << std::setprecision(3) << d << ")";
  throw NumericalError(s.str());
}

// The first pivot of M = L^T D L, tip first, that is not > 0: d_k = A_kk after the joints
// k+1..n-1 are eliminated, A_ij -= A_ik A_kj / d_k (the error path only: it copies M).
void throw_first_bad_pivot(const char* what, const Model& model, const Eigen::MatrixXd& M) {
  Eigen::MatrixXd A = M;
  for (Eigen::Index k = A.rows() - 1; k >= 0; --k) {
    const double d = A(k, k);
    if (!(d > 0)) throw_not_positive_definite(what, model, static_cast<int>(k), d);
    A.topLeftCorner(k, k).noalias() -= A.topRows(k).col(k) * A.row(k).head(k) / d;
  }
  // every pivot > 0 but Cholesky failed: rounding at the edge of definiteness
  throw NumericalError(std::string(what) + ": M(q) is not positive definite at this q");
}

void factor_mass_matrix(const char* what, const Model& model, Data& data) {
  data.llt.compute(data.M);
  if (data.llt.info() != Eigen::Success) [[unlikely]]
    throw_first_bad_pivot(what, model, data.M);
}

}  // namespace eldyn::detail
