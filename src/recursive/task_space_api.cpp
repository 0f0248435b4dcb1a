// The task space of one frame (include/eldyn/task_space.hpp): Lambda^-1 = J M^-1 J^T by the
// kernel's O(n) recursion (task_space.cpp), or from M^-1 and J on a model with mimic joints;
// the rest of the operational-space model from M^-1, C, g, J and Jdot of the front door.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/gravity.hpp>
#include <eldyn/recursive/mass_matrix_inverse.hpp>
#include <eldyn/task_space.hpp>
#include <sstream>
#include <string>

#include "../front_door.hpp"
#include "kernels.hpp"

namespace eldyn {
namespace {

// at most 6 x 6 on the stack: no allocation
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// the task's first row in [v; w]
int first_row(TaskRows rows) {
  return rows == TaskRows::orientation ? 3 : 0;
}

// x with up to 10 digits
std::string number(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

const Frame& task_frame(const Model& model, const TaskFrame& task) {
  return model.frames()[static_cast<size_t>(task.frame)];
}

// the frame index, the damping, a frame that moves
void check_task(const Model& model, const TaskFrame& task) {
  check_index("frame", task.frame, static_cast<long>(model.frames().size()));
  if (!(std::isfinite(task.damping) && task.damping >= 0))
    throw ArgumentError("damping: must be finite and >= 0, got " + number(task.damping));
  if (task_frame(model, task).body < 0)
    throw ArgumentError("frame '" + task_frame(model, task).name +
                        "': it is on the fixed root and does not move: no task space");
}

// [v; w] of the frame's origin (root axes) to rf: a congruence L <- T L T^T
void to_reference(ReferenceFrame rf, const Eigen::Matrix3d& R, const Eigen::Vector3d& o,
                  Matrix6& L) {
  Matrix6 T = Matrix6::Identity();
  if (rf == ReferenceFrame::world) {
    // v_0 = v_o - w x o = v_o + [o] w
    T.topRightCorner<3, 3>() << 0, -o.z(), o.y(), o.z(), 0, -o.x(), -o.y(), o.x(), 0;
  } else if (rf == ReferenceFrame::local) {
    // R^T v, R^T w
    T.topLeftCorner<3, 3>() = R.transpose();
    T.bottomRightCorner<3, 3>() = R.transpose();
  } else {
    return;
  }
  L = T * L * T.transpose();
}

// Lambda^-1 (6 x 6) by the kernel: O(n), no M
void inverse_by_recursion(const Model& model, Data& data, const VectorRef& q, const TaskFrame& task,
                          Matrix6& L) {
  const Frame& f = task_frame(model, task);
  const Eigen::Vector3d offset = f.pose.translation();
  double pose[12];
  kernels::active().task_space_inertia_inverse(model.tree(), detail::workspace(data), q.data(),
                                               f.body, offset.data(), L.data(), pose);
  if (task.reference == ReferenceFrame::local_world_aligned) return;
  const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix3d>(pose) * f.pose.linear();
  to_reference(task.reference, R, Eigen::Map<const Eigen::Vector3d>(pose + 9), L);
}

// Lambda^-1 = J M^-1 J^T from the front door's M^-1 and J (mimic joints)
void inverse_by_minv(const Model& model, Data& data, const VectorRef& q, const TaskFrame& task,
                     Matrix6& L) {
  recursive::mass_matrix_inverse(model, data, q);
  frame_jacobian(model, data, q, task.frame, data.J6, task.reference);
  data.task_nm.resize(model.n(), 6);
  data.task_nm.noalias() = data.Minv * data.J6.transpose();
  L.noalias() = data.J6 * data.task_nm;
}

// A^-1 of a symmetric positive-definite m x m A (column-major) by A = L D L^T (L unit lower),
// A^-1 = L^-T D^-1 L^-1: m divisions and no square root, written out for a fixed m (Eigen
// solves a 6 x 6 through its blocked products); false when a pivot D_j is not above `floor`
template <int m>
bool spd_inverse(const double* A, double floor, double* out) {
  double L[m][m] = {}, Li[m][m] = {}, D[m], D_inv[m];  // L[i][j], i > j
  for (int j = 0; j < m; ++j) {
    // D_j = A_jj - sum_k L_jk^2 D_k;  L_ij = (A_ij - sum_k L_ik L_jk D_k) / D_j
    double d = A[j + m * j];
    for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k] * D[k];
    if (!(d > floor)) return false;
    D[j] = d;
    D_inv[j] = 1 / d;
    for (int i = j + 1; i < m; ++i) {
      double x = A[i + m * j];
      for (int k = 0; k < j; ++k) x -= L[i][k] * L[j][k] * D[k];
      L[i][j] = x * D_inv[j];
    }
  }
  // L^-1, unit lower: Li_ij = -sum_{j<=k<i} L_ik Li_kj
  for (int j = 0; j < m; ++j) {
    Li[j][j] = 1;
    for (int i = j + 1; i < m; ++i) {
      double x = 0;
      for (int k = j; k < i; ++k) x -= L[i][k] * Li[k][j];
      Li[i][j] = x;
    }
  }
  // A^-1_ij = sum_{k >= max(i, j)} Li_ki D_k^-1 Li_kj
  for (int j = 0; j < m; ++j)
    for (int i = j; i < m; ++i) {
      double x = 0;
      for (int k = i; k < m; ++k) x += Li[k][i] * D_inv[k] * Li[k][j];
      out[i + m * j] = out[j + m * i] = x;
    }
  return true;
}

// data.Lambda = (Lambda^-1 + lambda^2 1)^-1 at a fixed size m
template <int m>
void invert(const Model& model, const TaskFrame& task, Data& data) {
  using Fixed = Eigen::Matrix<double, m, m>;
  Fixed A = data.Lambda_inv, Lambda;
  A.diagonal().array() += task.damping * task.damping;
  // numerically singular: a pivot below 1e-14 of the largest diagonal entry
  if (!spd_inverse<m>(A.data(), 1e-14 * A.diagonal().maxCoeff(), Lambda.data()))
    throw NumericalError("task space of frame '" + task_frame(model, task).name +
                         "': J M^-1 J^T is singular at this q (the task loses rank): give a "
                         "damping > 0");
  data.Lambda = Lambda;
}

void invert(const Model& model, const TaskFrame& task, Data& data) {
  if (task.rows == TaskRows::all) {
    invert<6>(model, task, data);
  } else {
    invert<3>(model, task, data);
  }
}

// data.Lambda_inv = the task's block of the 6 x 6 L, and Lambda
void invert_block(const Model& model, const TaskFrame& task, const Matrix6& L, Data& data) {
  const int m = task_dimension(task.rows), r0 = first_row(task.rows);
  data.Lambda_inv = L.block(r0, r0, m, m);
  invert(model, task, data);
}

}  // namespace

int task_dimension(TaskRows rows) {
  return rows == TaskRows::all ? 6 : 3;
}

const char* to_string(TaskRows rows) {
  switch (rows) {
    case TaskRows::all:
      return "all";
    case TaskRows::position:
      return "position";
    case TaskRows::orientation:
      return "orientation";
  }
  return "?";
}

TaskRows task_rows_from_string(const std::string& word) {
  for (TaskRows r : {TaskRows::all, TaskRows::position, TaskRows::orientation})
    if (word == to_string(r)) return r;
  throw ArgumentError("rows: '" + word + "' is not one of all, position, orientation");
}

void task_space_inertia(const Model& model, Data& data, const VectorRef& q, const TaskFrame& task) {
  check_task(model, task);
  // Lambda^-1 by the recursion; coupled joints: from M^-1 and J
  detail::run_or(
      model, data,
      [&task](const Model& m, Data& d, const VectorRef& q) {
        Matrix6 L;
        inverse_by_recursion(m, d, q, task, L);
        invert_block(m, task, L, d);
      },
      [&task](const Model& m, Data& d, const VectorRef& q) {
        Matrix6 L;
        inverse_by_minv(m, d, q, task, L);
        invert_block(m, task, L, d);
      },
      detail::Q{q});
}

void task_space_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                         const TaskFrame& task) {
  check_task(model, task);
  const int n = model.n(), m = task_dimension(task.rows), r0 = first_row(task.rows);
  // the task's rows of J and Jdot (the front door checks q, qd)
  frame_jacobian(model, data, q, task.frame, data.J6, task.reference);
  data.task_J = data.J6.middleRows(r0, m);
  frame_jacobian_dot(model, data, q, qd, task.frame, data.J6, task.reference);
  data.task_Jdot = data.J6.middleRows(r0, m);
  // M^-1, C (Christoffel), g
  recursive::mass_matrix_inverse(model, data, q);
  recursive::coriolis_matrix(model, data, q, qd);
  recursive::gravity(model, data, q);
  // Lambda^-1 = J M^-1 J^T;  sigma_min(J M^-1/2) = sqrt(its smallest eigenvalue);  Lambda
  data.task_nm.noalias() = data.Minv * data.task_J.transpose();
  data.Lambda_inv.noalias() = data.task_J * data.task_nm;
  const Eigen::SelfAdjointEigenSolver<Small> eig(Small(data.Lambda_inv), Eigen::EigenvaluesOnly);
  data.smallest_singular_value = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  invert(model, task, data);
  // Jbar = M^-1 J^T Lambda;  N = 1 - Jbar J;  Jbar^T g
  data.Jbar.noalias() = data.task_nm * data.Lambda;
  data.N.setIdentity(n, n);
  data.N.noalias() -= data.Jbar * data.task_J;
  data.task_gravity.noalias() = data.Jbar.transpose() * data.g;
  // mu = (Jbar^T C - Lambda Jdot) Jbar;  mu_qd = (Jbar^T C - Lambda Jdot) qd
  data.task_mn.noalias() = data.Jbar.transpose() * data.C;
  data.task_mn.noalias() -= data.Lambda * data.task_Jdot;
  data.mu.noalias() = data.task_mn * data.Jbar;
  data.mu_qd.noalias() = data.task_mn * qd;
}

}  // namespace eldyn
