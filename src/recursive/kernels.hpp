// The recursive algorithms' kernels (private to the library), compiled once per instruction set
// (cmake/eldyn_library.cmake, ELDYN_KERNEL_SOURCES) into the namespace eldyn::kernels::<ISA>,
// and the table through which the public functions (api.cpp) reach the variant chosen for this
// CPU (dispatch.cpp).
//
// A kernel takes the tree, the workspace, raw input arrays of n doubles and raw output arrays:
// vectors of n, matrices n x n column-major (Eigen's layout), the 6 x n Jacobian column-major.
// It checks nothing: the front door (front_door.hpp) has checked every argument before.
#pragma once

#include <eldyn/wrench.hpp>
#include <span>

#include "../algebra/isa.hpp"
#include "observer_step.hpp"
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
// momentum.cpp: p = M(q) qd
void generalized_momentum(const detail::Tree&, detail::Workspace&, const double* q,
                          const double* qd, double* p);
// observer.cpp: p = M(q) qd and beta = g(q) - C(q, qd)^T qd (the momentum observer's terms),
// and, unless `step` is null, the observer's period in the same pass (observer_step.hpp)
void observer_terms(const detail::Tree&, detail::Workspace&, const double* g0, const double* q,
                    const double* qd, double* p, double* beta, const ObserverStep* step);
// observer.cpp: the observer's period alone, p and beta (n) at its end given
void observer_advance(const ObserverStep& step, int n, const double* p, const double* beta);
// aba.cpp: qdd = ABA(q, qd, tau + sum J^T F)
void forward_dynamics(const detail::Tree&, detail::Workspace&, const double* g0, const double* q,
                      const double* qd, const double* tau, Wrenches, double* qdd);
// minv.cpp: M(q)^-1; false, Minv unset, when M(q) is not positive definite
bool mass_matrix_inverse(const detail::Tree&, detail::Workspace&, const double* q, double* Minv);
// coriolis.cpp: C(q, qd);  C(q, qd)^T qd
void coriolis_matrix(const detail::Tree&, detail::Workspace&, const double* q, const double* qd,
                     double* C);
void coriolis_transpose_forces(const detail::Tree&, detail::Workspace&, const double* q,
                               const double* qd, double* CTqd);
// christoffel.cpp: c[k][i + j n] = c_ijk (the pointers in Workspace::christoffel_k)
void christoffel(const detail::Tree&, detail::Workspace&, const double* q);
// jacobians.cpp: J, 6 x n, column j = [v_j; w_j], the joint's motion axis in the root frame
void jacobians(const detail::Tree&, detail::Workspace&, const double* q, double* J);

// regressor.cpp: Y (n x 15 n) of tau, of the Slotine-Li form, of p = M qd; y_E (15 n) of K + P
void inverse_dynamics_regressor(const detail::Tree&, detail::Workspace&, const double* g0,
                                const double* q, const double* qd, const double* qdd, double* Y);
void slotine_li_regressor(const detail::Tree&, detail::Workspace&, const double* g0,
                          const double* q, const double* qd, const double* qd_r,
                          const double* qdd_r, double* Y);
void momentum_regressor(const detail::Tree&, detail::Workspace&, const double* q, const double* qd,
                        double* Y);
void energy_regressor(const detail::Tree&, detail::Workspace&, const double* g0, const double* q,
                      const double* qd, double* y);

// derivatives.cpp: tau, dtau/dq, dtau/dqd and M of inverse dynamics (wrenches included)
void inverse_dynamics_derivatives(const detail::Tree&, detail::Workspace&, const double* g0,
                                  const double* q, const double* qd, const double* qdd, Wrenches,
                                  double* tau, double* dtau_dq, double* dtau_dqd, double* M);
// ... and of forward dynamics, given M^-1: qdd, tau (= the input), dtau/dq, dtau/dqd and M at
// that qdd, dqdd/dq, dqdd/dqd
// derivatives.cpp, forward: M^-1 too (dense.hpp, from the M of the first pass); false, after M,
// when M is not positive definite
bool forward_dynamics_derivatives(const detail::Tree&, detail::Workspace&, const double* g0,
                                  const double* q, const double* qd, const double* tau, Wrenches,
                                  double* Minv, double* qdd, double* tau_out, double* dtau_dq,
                                  double* dtau_dqd, double* M, double* dqdd_dq, double* dqdd_dqd);

// task_space.cpp: J M^-1 J^T (6 x 6, rows [v; w], root axes) of the point `offset` (body frame)
// of a body; pose: the body's rotation in the root frame (3 x 3) and the point (3)
void task_space_inertia_inverse(const detail::Tree&, detail::Workspace&, const double* q, int body,
                                const double* offset, double* Lambda_inv, double* pose);

}  // namespace ELDYN_ISA

// Every kernel, once: the table's members and its initializer (table.cpp) are both made from
// this list, so an entry cannot name another kernel than its member (a new kernel: its
// declaration above and its name here).
#define ELDYN_KERNEL_LIST(X)                                                                 \
  X(inverse_dynamics)                                                                        \
  X(gravity)                                                                                 \
  X(coriolis_forces)                                                                         \
  X(bias_forces)                                                                             \
  X(mass_matrix)                                                                             \
  X(observer_terms)                                                                          \
  X(observer_advance)                                                                        \
  X(generalized_momentum)                                                                    \
  X(forward_dynamics) X(mass_matrix_inverse) X(coriolis_matrix) X(coriolis_transpose_forces) \
      X(christoffel) X(jacobians) X(inverse_dynamics_regressor) X(slotine_li_regressor)      \
          X(momentum_regressor) X(energy_regressor) X(inverse_dynamics_derivatives)          \
              X(forward_dynamics_derivatives) X(task_space_inertia_inverse)

/// One variant's kernels, a member per kernel of the same name.
struct Table {
  const char* name;  ///< the variant: "x86-64", "x86-64-v3", "x86-64-v4", "native", ...
#define ELDYN_TABLE_MEMBER(kernel) decltype(&kernels::kernel) kernel;
  ELDYN_KERNEL_LIST(ELDYN_TABLE_MEMBER)
#undef ELDYN_TABLE_MEMBER
};

inline namespace ELDYN_ISA {
/// This variant's table (table.cpp).
extern const Table table;
}  // namespace ELDYN_ISA

/// The variant this process uses: the best one the CPU runs, or the one named by the
/// environment variable ELDYN_ISA (dispatch.cpp). Chosen once.
const Table& active();

}  // namespace eldyn::kernels
