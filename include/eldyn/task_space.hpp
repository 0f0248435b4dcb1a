// The task space of one frame (Khatib 1987): with x the frame's velocity rows [v; w] of
// frame_jacobian (kinematics.hpp), xd = J qd, the joint-space model M qdd + C qd + g = tau seen
// through F = Jbar^T tau is
//   Lambda xdd + mu xd + Jbar^T g = F,   Lambda = (J M^-1 J^T)^-1,   Jbar = M^-1 J^T Lambda,
//   mu = (Jbar^T C - Lambda Jdot) Jbar,
// exact when qd = Jbar xd (no null-space motion; mu_qd = (Jbar^T C - Lambda Jdot) qd is the
// Coriolis force for any qd). With the Christoffel C (Mdot = C + C^T), Lambdadot - 2 mu is
// skew-symmetric, also for a redundant arm (n > m): Lambdadot - 2 mu = Jbar^T (C^T - C) Jbar
// + Lambda Jdot Jbar - (Lambda Jdot Jbar)^T. N = 1 - Jbar J projects joint velocities onto the
// task's null space (N^T torques); Jbar is a generalized inverse of J (J Jbar = 1) and N is
// idempotent. docs/interaction.md derives each step.
//
// Near a singularity J M^-1 J^T loses rank: the damped Lambda = (J M^-1 J^T + lambda^2 1)^-1
// stays bounded, and smallest_singular_value says how close the arm is (sigma_min of J M^-1/2).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn {

/// Which rows of the frame's [v; w] the task controls.
enum class TaskRows {
  all,          ///< [v; w], m = 6
  position,     ///< v, m = 3
  orientation,  ///< w, m = 3
};

/// The task: a frame, its rows, the axes of frame_jacobian and a damping lambda >= 0.
struct TaskFrame {
  int frame = -1;
  TaskRows rows = TaskRows::all;
  ReferenceFrame reference = ReferenceFrame::local_world_aligned;
  double damping = 0;  ///< lambda: Lambda = (J M^-1 J^T + lambda^2 1)^-1
};

/// m: 6 for all rows, 3 for position or orientation.
ELDYN_API int task_dimension(TaskRows rows);

/// "all", "position", "orientation"; and back (ArgumentError naming the word).
ELDYN_API const char* to_string(TaskRows rows);
ELDYN_API TaskRows task_rows_from_string(const std::string& word);

/// data.Lambda_inv = J M^-1 J^T and data.Lambda at q, without forming M: the articulated-body
/// inertias and the inverse inertias of the bodies from the root to the frame (O(n); a model
/// with mimic joints: from M^-1 and J). Throws NumericalError when J M^-1 J^T is singular and
/// the damping is 0 (the frame on the root, or the task at a singularity).
ELDYN_API void task_space_inertia(const Model& model, Data& data, const VectorRef& q,
                                  const TaskFrame& task);

/// Everything of the header comment at (q, qd): data.Lambda, Lambda_inv, mu, mu_qd,
/// task_gravity, Jbar, N, task_J, task_Jdot, smallest_singular_value. O(n^2) (M^-1, C).
ELDYN_API void task_space_dynamics(const Model& model, Data& data, const VectorRef& q,
                                   const VectorRef& qd, const TaskFrame& task);

}  // namespace eldyn
