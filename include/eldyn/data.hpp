// The workspace: every result of the algorithms, and (privately) every buffer they need, sized
// once from a Model.
//
// Algorithms are free functions f(const Model&, Data&, inputs...) that allocate nothing and
// write their results here. One Data per thread; a Model can be shared by many Data. A Data
// serves the model it was made for and that model's copies; any other model is refused
// (ArgumentError). n = model.n() (the coordinates), nb = model.num_bodies() (the moving bodies;
// nb = n unless the model has mimic joints). World quantities are in the root frame.
//
// One member per quantity, whichever path computes it: data.M is M(q) from crba or from
// lagrange::mass_matrix alike. Each member says which functions write it.
#pragma once

#include <Eigen/Cholesky>
#include <eldyn/error.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>
#include <memory>
#include <vector>

namespace eldyn {

class Data;
namespace detail {
struct Workspace;  // the recursive algorithms' buffers (private: src/recursive/workspace.hpp)
/// The recursive algorithms' buffers of `data` (the library's own functions only).
Workspace& workspace(Data& data);
struct MimicWork;  // a model with mimic joints: the full model's Data (private: src/mimic.hpp)
/// The full model's workspace of `data` (the library's own functions only; models with mimic
/// joints).
MimicWork& mimic_work(Data& data);
}  // namespace detail

class ELDYN_API Data {
 public:
  explicit Data(const Model& model);
  // Out of line (data.cpp): the buffers are made and freed by the library's own Eigen, even
  // when the caller is compiled with other SIMD flags.
  ~Data();
  Data(const Data&);
  Data(Data&&) noexcept;
  Data& operator=(const Data&);
  Data& operator=(Data&&) noexcept;

  int n;  ///< number of coordinates (joints, unless some mimic others)

  // --- the equations of motion M qdd + C qd + g + tau_f = tau (both paths) ---
  Eigen::MatrixXd M;     ///< M(q), rotor inertia included (n x n): crba, lagrange::mass_matrix
  Eigen::MatrixXd C;     ///< C(q, qd), C_kj = sum_i c_ijk qd_i (n x n): coriolis_matrix
  Eigen::MatrixXd Mdot;  ///< dM/dt = C + C^T (n x n): mass_matrix_dot
  /// christoffel[k](i, j) = c_ijk, Christoffel symbols of the first kind (n x n x n):
  /// recursive::christoffel, lagrange::christoffel. Empty until the first call that fills it
  /// (or reserve_christoffel): n^3 doubles, 8 GB for 1000 joints.
  std::vector<Eigen::MatrixXd> christoffel;
  Eigen::VectorXd g;      ///< g(q) = dP/dq, the torque that holds the arm still (n): gravity
  Eigen::VectorXd tau_f;  ///< friction torque tau_f(qd) (n): compute_all, lagrange dynamics
  Eigen::VectorXd tau;    ///< inverse dynamics (n): rnea, lagrange::inverse_dynamics
  Eigen::VectorXd qdd;    ///< forward dynamics (n): aba, lagrange::forward_dynamics
  /// p = M(q) qd = dK/dqd, the generalized momentum (n): generalized_momentum
  Eigen::VectorXd p;

  // --- recursive path only ---
  Eigen::VectorXd Cqd;   ///< C(q, qd) qd (n): recursive::coriolis_forces
  Eigen::VectorXd b;     ///< C(q, qd) qd + g(q) (n): recursive::bias_forces
  Eigen::VectorXd CTqd;  ///< C(q, qd)^T qd (n): recursive::coriolis_transpose_forces
  /// beta = g(q) - C(q, qd)^T qd, the momentum observer's term (De Luca & Mattone) (n):
  /// recursive::observer_terms
  Eigen::VectorXd beta;
  Eigen::MatrixXd Minv;  ///< M(q)^-1, rotor inertia included (n x n): mass_matrix_inverse
  /// Joint motion axes in the root frame (6 x n), column j = [v_j; w_j]: w_j the angular
  /// velocity and v_j the velocity of the point at the root origin for unit qd_j; link i's
  /// velocity is the sum of the columns of the joints that support it times qd:
  /// recursive::jacobians. With mimic joints, column i is the sum of the bodies' columns times
  /// G: J = J_bodies G.
  Matrix6X J;

  // --- the derivatives of the dynamics (recursive/derivatives.hpp), n x n each ---
  Eigen::MatrixXd dtau_dq;   ///< dtau/dq of inverse dynamics: inverse_dynamics_derivatives
  Eigen::MatrixXd dtau_dqd;  ///< dtau/dqd (= 2 C + dtau_f/dqd): inverse_dynamics_derivatives
  Eigen::MatrixXd dqdd_dq;   ///< dqdd/dq of forward dynamics: forward_dynamics_derivatives
  Eigen::MatrixXd dqdd_dqd;  ///< dqdd/dqd: forward_dynamics_derivatives (dqdd/dtau = Minv)

  // --- the task space of one frame (task_space.hpp), m = 6 or 3 task rows; sized by the call
  //     (a later call with the same m allocates nothing) ---
  Eigen::MatrixXd Lambda;        ///< Lambda = (J M^-1 J^T + lambda^2 1)^-1 (m x m)
  Eigen::MatrixXd Lambda_inv;    ///< J M^-1 J^T, without damping (m x m)
  Eigen::MatrixXd mu;            ///< task Coriolis matrix (Jbar^T C - Lambda Jdot) Jbar (m x m)
  Eigen::VectorXd mu_qd;         ///< task Coriolis force (Jbar^T C - Lambda Jdot) qd (m)
  Eigen::VectorXd task_gravity;  ///< Jbar^T g (m)
  Eigen::MatrixXd Jbar;          ///< dynamically consistent inverse M^-1 J^T Lambda (n x m)
  Eigen::MatrixXd N;             ///< null-space projector 1 - Jbar J; of torques: N^T (n x n)
  Eigen::MatrixXd task_J;        ///< the task's rows of the frame Jacobian (m x n)
  Eigen::MatrixXd task_Jdot;     ///< their time derivative (m x n)
  /// smallest singular value of J M^-1/2, the square root of J M^-1 J^T's smallest eigenvalue
  /// (0 at a singularity of the task)
  double smallest_singular_value = 0;
  Eigen::MatrixXd task_nm, task_mn;  ///< scratch (n x m, m x n)

  // --- textbook path only: kinematics (forward_kinematics, com_jacobians), per body ---
  std::vector<Pose> X_world;                ///< pose of body frame i in the root frame (nb)
  std::vector<Eigen::Vector3d> axis_world;  ///< joint axis z_i in the root frame (nb x 3)
  std::vector<Eigen::Vector3d> com_world;   ///< centre of mass p_c,i in the root frame (nb x 3)
  std::vector<Eigen::Matrix3d> I_world;     ///< R_i I_i R_i^T, inertia about p_c,i (nb x 3 x 3)
  std::vector<Matrix3X> Jv;                 ///< J_v,i: v_c,i = J_v,i qd (nb x 3 x n)
  std::vector<Matrix3X> Jw;                 ///< J_w,i: w_i = J_w,i qd (nb x 3 x n)
  // --- textbook path only: the derivation ---
  /// dM[k] = dM/dq_k (n x n x n): lagrange::mass_matrix_derivatives and everything of the
  /// textbook path built on it (C, Mdot, tau, qdd). Empty until the first call that fills it.
  std::vector<Eigen::MatrixXd> dM;
  Eigen::LLT<Eigen::MatrixXd> llt;  ///< Cholesky factor of M: lagrange::forward_dynamics
  Matrix6X J6;                      ///< scratch: one geometric Jacobian (6 x n)
  Eigen::VectorXd tmp_n;            ///< scratch (n)
  /// scratch: the Jacobians of lagrange::inverse_dynamics_derivatives (4 x 6 x n)
  std::vector<Matrix6X> J6_derivatives;

  // --- the regressors of both paths (parameters.hpp, recursive/regressor.hpp): P = 15 nb
  //     columns, one per parameter; empty until the first call that fills them ---
  Eigen::MatrixXd Y;    ///< Y pi = tau (n x P): inverse_dynamics_regressor, slotine_li_regressor
  Eigen::MatrixXd Y_p;  ///< Y_p pi = p = M qd (n x P): momentum_regressor
  Eigen::VectorXd y_E;  ///< y_E . pi = K + P (P): energy_regressor
  std::vector<Matrix6X> J6_regressor;  ///< scratch: the textbook regressors' Jacobians (7 x 6 x n)

  // --- buffers made at their first use (the n^3 tensors, M^-1's n^2 workspace): every later
  //     call allocates nothing. Each throws ResourceError, naming the size, when the memory
  //     the machine has available cannot hold it, before allocating. ---
  void reserve_christoffel();              ///< christoffel, n^3 doubles
  void reserve_mass_matrix_derivatives();  ///< dM, n^3 doubles
  void reserve_mass_matrix_inverse();      ///< recursive::mass_matrix_inverse's, 128 n^2 bytes
  void reserve_regressors();               ///< Y, Y_p, y_E and their scratch, 16 n P bytes
  /// All of the above: after it no algorithm allocates (real-time loops).
  void reserve_all();

  /// The identity of the model structure this Data was made for (Model::structure_id).
  const void* structure_id() const { return structure_.get(); }

 private:
  friend detail::Workspace& detail::workspace(Data& data);
  friend detail::MimicWork& detail::mimic_work(Data& data);
  std::shared_ptr<const void> structure_;  // the model's structure, kept alive
  int num_bodies_ = 0;                     // nb: the regressors have 15 nb columns
  std::unique_ptr<detail::Workspace> work_;
  std::unique_ptr<detail::MimicWork> mimic_;  // models with mimic joints only
};

/// Throws ArgumentError unless `data` was made for `model` (or a copy of it).
inline void check_data(const Model& model, const Data& data) {
  if (model.structure_id() == data.structure_id()) [[likely]]
    return;
  detail::throw_bad_data(model, data);
}

}  // namespace eldyn
