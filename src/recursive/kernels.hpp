// The recursive algorithms' kernels (private to the library), compiled once per instruction set
// (CMakeLists.txt, ELDYN_ISA_VARIANTS) into the namespace eldyn::kernels::<ISA>, and the table
// through which the public functions (dispatch.cpp) reach the variant chosen for this CPU.
//
// A kernel takes the tree, the workspace, raw input arrays of n doubles and raw output arrays:
// vectors of n, matrices n x n column-major (Eigen's layout), the 6 x n Jacobian column-major.
// It checks nothing: dispatch.cpp has checked every argument before.
#pragma once

#include <eldyn/wrench.hpp>
#include <span>

#include "../algebra/isa.hpp"
#include "tree.hpp"
#include "workspace.hpp"

namespace eldyn::kernels {

using Wrenches = std::span<const ExternalWrench>;

inline namespace ELDYN_ISA {

// rnea.cpp: tau = RNEA(q, qd, qdd) - sum J^T F;  g(q);  C(q, qd) qd;  C qd + g
void inverse_dynamics(const detail::Tree&, detail::Workspace&, const double* g0, const double* q,
                      const double* qd, const double* qdd, Wrenches, double* tau);
void gravity(const detail::Tree&, detail::Workspace&, const double* g0, const double* q, double* g);
void coriolis_forces(const detail::Tree&, detail::Workspace&, const double* q, const double* qd,
                     double* Cqd);
void bias_forces(const detail::Tree&, detail::Workspace&, const double* g0, const double* q,
                 const double* qd, double* b);
// crba.cpp: M(q)
void mass_matrix(const detail::Tree&, detail::Workspace&, const double* q, double* M);
// aba.cpp: qdd = ABA(q, qd, tau + sum J^T F)
void forward_dynamics(const detail::Tree&, detail::Workspace&, const double* g0, const double* q,
                      const double* qd, const double* tau, Wrenches, double* qdd);
// minv.cpp: M(q)^-1
void mass_matrix_inverse(const detail::Tree&, detail::Workspace&, const double* q, double* Minv);
// coriolis.cpp: C(q, qd);  C(q, qd)^T qd
void coriolis_matrix(const detail::Tree&, detail::Workspace&, const double* q, const double* qd,
                     double* C);
void coriolis_transpose_forces(const detail::Tree&, detail::Workspace&, const double* q,
                               const double* qd, double* CTqd);
// christoffel.cpp: c[k][i + j n] = c_ijk (the pointers in Workspace::christoffel_k)
void christoffel(const detail::Tree&, detail::Workspace&, const double* q);
// jacobians.cpp: J, 6 x n, column j = [v_j; w_j], the joint's motion axis in the root frame
void jacobians(const detail::Tree&, detail::Workspace&, const double* q, double* J);

}  // namespace ELDYN_ISA

/// One variant's kernels.
struct Table {
  const char* name;  ///< the variant: "x86-64", "x86-64-v3", "x86-64-v4", "native", ...
  decltype(&kernels::inverse_dynamics) inverse_dynamics;
  decltype(&kernels::gravity) gravity;
  decltype(&kernels::coriolis_forces) coriolis_forces;
  decltype(&kernels::bias_forces) bias_forces;
  decltype(&kernels::mass_matrix) mass_matrix;
  decltype(&kernels::forward_dynamics) forward_dynamics;
  decltype(&kernels::mass_matrix_inverse) mass_matrix_inverse;
  decltype(&kernels::coriolis_matrix) coriolis_matrix;
  decltype(&kernels::coriolis_transpose_forces) coriolis_transpose_forces;
  decltype(&kernels::christoffel) christoffel;
  decltype(&kernels::jacobians) jacobians;
};

inline namespace ELDYN_ISA {
/// This variant's table (table.cpp).
extern const Table table;
}  // namespace ELDYN_ISA

/// The variant this process uses: the best one the CPU runs, or the one named by the
/// environment variable ELDYN_ISA (dispatch.cpp). Chosen once.
const Table& active();

}  // namespace eldyn::kernels
