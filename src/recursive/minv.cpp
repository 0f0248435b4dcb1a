// M^-1: M by the composite-rigid-body algorithm (crba.cpp), then its dense inverse by Cholesky
// (dense.hpp), about n^3 / 2 multiply-adds on 4-lane registers; a kernel (kernels.hpp). Faster
// than the articulated-body recursions on n unit torques (Carpentier 2018, this kernel before
// 2026-12-21) on every bench robot up to 40 joints: those cost some 40 vector operations per
// pair of joints in one subtree, the dense inverse n / 8.
#include "dense.hpp"
#include "kernels.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

bool mass_matrix_inverse(const detail::Tree& t, detail::Workspace& w, const double* q,
                         double* Minv) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  // M (rotor inertia included) in place, then M^-1 over it
  mass_matrix(t, w, q, Minv);
  return spd_inverse(n, Minv, Minv, w.dense.data());
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
