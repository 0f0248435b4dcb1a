// The workspace: every buffer the algorithms need, sized once from a Model.
//
// Algorithms are free functions f(const Model&, Data&, inputs...) that allocate nothing and
// write their results here. One Data per thread; a Model can be shared by many Data.
// n = model.n(). All world quantities are in the root frame.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <eldyn/model.hpp>
#include <eldyn/spatial.hpp>
#include <vector>

namespace eldyn {

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct Data {
  explicit Data(const Model& model);
  // Out of line (data.cpp), so that the buffers are allocated and freed by the library's own
  // Eigen even when the caller is compiled with other SIMD flags (see CMakeLists.txt).
  ~Data();
  Data(const Data&);
  Data(Data&&) noexcept;
  Data& operator=(const Data&);
  Data& operator=(Data&&) noexcept;

  int n;  ///< number of joints

  // --- kinematics (forward_kinematics) ---
  std::vector<Eigen::Isometry3d> X_world;   ///< pose of body frame i in the root frame (n)
  std::vector<Eigen::Vector3d> axis_world;  ///< joint axis z_i in the root frame (n x 3)
  std::vector<Eigen::Vector3d> com_world;   ///< centre of mass p_c,i in the root frame (n x 3)
  std::vector<Eigen::Matrix3d> I_world;     ///< R_i I_i R_i^T, inertia about p_c,i (n x 3 x 3)

  // --- centre-of-mass Jacobians (com_jacobians) ---
  std::vector<Matrix3X> Jv;  ///< J_v,i: v_c,i = J_v,i qd (n x 3 x n)
  std::vector<Matrix3X> Jw;  ///< J_w,i: w_i = J_w,i qd (n x 3 x n)

  // --- the Euler-Lagrange model (lagrange.hpp) ---
  Eigen::MatrixXd M;                         ///< inertia matrix M(q), with rotor inertia (n x n)
  std::vector<Eigen::MatrixXd> dM;           ///< dM[k] = dM/dq_k (n x n x n)
  std::vector<Eigen::MatrixXd> christoffel;  ///< christoffel[k](i, j) = c_ijk (n x n x n)
  Eigen::MatrixXd C;                         ///< Coriolis matrix, C_kj = sum_i c_ijk qd_i (n x n)
  Eigen::MatrixXd Mdot;                      ///< dM/dt = sum_k dM[k] qd_k (n x n)
  Eigen::VectorXd g;                         ///< gravity vector dP/dq (n)
  Eigen::VectorXd tau_f;                     ///< friction torque tau_f(qd) (n)
  Eigen::VectorXd tau;                       ///< inverse dynamics result (n)
  Eigen::VectorXd qdd;                       ///< forward dynamics result (n)
  Eigen::LLT<Eigen::MatrixXd> llt;           ///< Cholesky factor of M (forward dynamics)

  // --- the recursive algorithms; spatial quantities are in the aligned joint frames of
  //     Model::tree(). RNEA, g, C qd, CRBA, ABA and the Jacobians work on the packed copies in
  //     `hot`, and so does M^-1; the Coriolis matrix, the Christoffel symbols and external
  //     wrenches use the spatial.hpp types here. ---
  Eigen::VectorXd sin_q, cos_q;         ///< sin q_i, cos q_i of the last joint transforms (n)
  std::vector<spatial::Transform> Xup;  ///< iX_parent(i) (n)
  std::vector<spatial::Transform> X0;   ///< iX_0 (n)
  std::vector<spatial::Force> f_ext;    ///< external wrenches in body coordinates (n x 6)
  std::vector<spatial::Motion> v;       ///< body spatial velocities, C^T qd (n x 6)
  Eigen::VectorXd d;                    ///< S^T IA S + rotor inertia of ABA and M^-1 (n)
  Eigen::VectorXd d_inv;                ///< 1 / d of ABA (n)
  Eigen::VectorXd u;                    ///< tau - tau_f - S^T pA of ABA (n)
  Eigen::VectorXd Cqd;                  ///< coriolis_forces: C(q, qd) qd (n)
  Eigen::VectorXd b;                    ///< bias_forces: C(q, qd) qd + g(q) (n)

  /// Packed quantities (packed.hpp) of RNEA, g, C qd, CRBA, ABA, M^-1 and the Jacobians, in the
  /// aligned joint frames unless said otherwise.
  struct Hot {
    std::vector<packed::Transform> Xup;     ///< iX_parent(i) (n)
    std::vector<packed::Motion> v;          ///< body spatial velocities (n)
    std::vector<packed::Motion> a;          ///< body spatial accelerations, gravity included (n)
    std::vector<packed::Force> f;           ///< body forces of RNEA (n)
    std::vector<packed::BackTransform> X0;  ///< iX_0, its back part (n)
    std::vector<packed::Motion> S0;         ///< joint motion axes 0X_i S_i in the root frame (n)
    std::vector<packed::Inertia> IC;        ///< composite rigid-body inertias of CRBA (n)
    std::vector<packed::Motion> c;          ///< velocity-product accelerations v x S qd of ABA (n)
    std::vector<packed::ArticulatedInertia> IA;  ///< articulated-body inertias of ABA (n)
    std::vector<packed::Force> pA;               ///< articulated bias forces of ABA (n)
    /// M^-1: articulated forces of body i per unit torque at joint j, F[i n + j] (n x n)
    std::vector<packed::Force> F;
    /// M^-1: accelerations of body i per unit torque at joint j, P[i n + j] (n x n)
    std::vector<packed::Motion> P;
  } hot;

  // --- M^-1 (minv.hpp) and the link Jacobians (jacobians.hpp) ---
  Eigen::MatrixXd Minv;  ///< M(q)^-1, rotor inertia included (n x n)
  Matrix6X J;            ///< joint motion axes in the root frame, column j = S_j as [w; v]
                         ///< at the root origin; link i's spatial Jacobian is the columns
                         ///< of the joints that support it (6 x n)

  // --- Coriolis matrix and Christoffel symbols (coriolis.hpp, christoffel.hpp); spatial
  //     quantities in the root frame, about its origin, unless said otherwise ---
  std::vector<spatial::Motion> S_world;     ///< motion subspace S_i of joint i (n x 6)
  std::vector<spatial::Motion> Sdot_world;  ///< dS_i/dt = v_i x S_i (n x 6)
  std::vector<spatial::Motion> v_world;     ///< body spatial velocities v_i (n x 6)
  std::vector<spatial::Inertia> IC_world;   ///< composite inertia IC_i of the subtree of i (n)
  std::vector<spatial::Inertia>
      ICdot_world;                       ///< dIC_i/dt = sum (v_k x* I_k - I_k v_k x), m = 0 (n)
  std::vector<spatial::Force> hC_world;  ///< subtree momentum hC_i = sum I_k v_k (n x 6)
  std::vector<spatial::Force> hC;        ///< subtree momentum in the aligned joint frames (n x 6)
  Eigen::VectorXd CTqd;                  ///< coriolis_transpose_forces: C(q, qd)^T qd (n)
  Eigen::Matrix<double, 18, Eigen::Dynamic> chr_U;  ///< per ancestor of one body [T; G; P] (18 x n)
  Eigen::Matrix<double, 18, Eigen::Dynamic> chr_V;  ///< per ancestor of one body [G; T; S] (18 x n)
  std::vector<int> chr_chain;                       ///< ancestors of one body, root first (n)

  // --- scratch ---
  Matrix6X J6;            ///< one geometric Jacobian, or its derivative (6 x n)
  Eigen::VectorXd tmp_n;  ///< (n)
};

}  // namespace eldyn
