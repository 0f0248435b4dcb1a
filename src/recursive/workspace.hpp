// The recursive algorithms' scratch buffers (private to the library): owned by Data, sized once
// from the model, laid out alike for every kernel variant. Spatial quantities are in the aligned
// joint frames (tree.hpp) unless their name ends in 0: those are in the root frame, about its
// origin.
#pragma once

#include <vector>

#include "../algebra/packed.hpp"

namespace eldyn::detail {

/// One body's regressor block A_i (f_i = A_i pi_i, 6 x 10) by rows: row k (the force
/// components n_x, n_y, n_z, f_x, f_y, f_z) holds the 10 parameters' coefficients in 12 lanes,
/// [m, mcx, mcy, mcz | Ixx, Ixy, Ixz, Iyy | Iyz, Izz, 0, 0] (parameters.hpp).
struct RegressorBlock {
  alignas(32) double row[6][12]{};
};

/// The external wrenches on one body's subtree, for their derivatives in q (derivatives.cpp):
/// with p_b the point of application and n_b, f_b the moment and force (root frame),
/// Phi = sum f_b p_b^T by columns, s = sum p_b . f_b, N = sum n_b, f = sum f_b.
struct WrenchSums {
  packed::Vec Phi[3]{};
  packed::Vec N{}, f{};
  double s = 0;
};

struct Workspace {
  explicit Workspace(int n);

  std::vector<double> sin_q, cos_q;       ///< sin q_i, cos q_i (n)
  std::vector<packed::Transform> Xup;     ///< iX_parent(i) (n)
  std::vector<packed::BackTransform> X0;  ///< iX_0, its back part (n)
  std::vector<packed::Motion> v;          ///< body velocities (n)
  std::vector<packed::Motion> a;          ///< body accelerations, gravity included (n)
  std::vector<packed::Motion> c;          ///< velocity-product accelerations v_i x S_i qd_i (n)
  std::vector<packed::Force> f;           ///< RNEA body forces (n)
  std::vector<packed::Force> f_ext;       ///< external wrenches, body coordinates (n)
  std::vector<packed::Inertia> IC;        ///< composite inertias (CRBA, C, c_ijk: root frame) (n)
  std::vector<packed::ArticulatedInertia> IA;  ///< articulated-body inertias (n)
  std::vector<packed::Force> pA;               ///< articulated bias forces (n)
  std::vector<double> d, d_inv, u;             ///< ABA: S^T IA S + rotor, its inverse, u_i (n)

  std::vector<packed::Motion> S0;      ///< joint motion axes 0X_i S_i (n)
  std::vector<packed::Motion> Sdot0;   ///< their rates v_i x S_i, root frame (n)
  std::vector<packed::Motion> v0;      ///< body velocities, root frame (n)
  std::vector<packed::Inertia> ICdot;  ///< composite inertia rates dIC_i/dt, root frame (n)
  std::vector<packed::Force> hC;       ///< subtree momenta sum I_k v_k (C: root; C^T qd: aligned)

  /// M^-1 beyond kDenseJoints (minv.cpp): articulated forces of body i per unit torque at joint
  /// j, F[i n + j] (n x n; empty until Data::reserve_mass_matrix_inverse)
  std::vector<packed::Force> F;
  /// M^-1: accelerations of body i per unit torque at joint j, P[i n + j] (n x n)
  std::vector<packed::Motion> P;
  /// M^-1 from M (dense.hpp): the factors Lu D, Lu and Lu^-T, padded(n) x padded(n) each, and
  /// the pivots (spd_inverse_scratch(n); empty until Data::reserve_mass_matrix_inverse)
  std::vector<double> dense;

  /// Christoffel symbols, per ancestor m of one body d: T_m = S_m x S_d, G_m = IC_d S_m,
  /// P_m = S_m x* IC_d S_d, and the ancestors themselves, root first (n each)
  std::vector<packed::Motion> chr_T;
  std::vector<packed::Force> chr_G, chr_P;
  std::vector<int> chr_chain;
  std::vector<packed::Motion> v_r;      ///< regressors: reference velocities v_r,i (n)
  std::vector<RegressorBlock> A;        ///< regressors: A_i in body frame i (n)
  std::vector<packed::Transform> XB0;   ///< regressors: root -> body frame i (not aligned) (n)
  std::vector<packed::Motion> a0;       ///< derivatives: body accelerations, root frame (n)
  std::vector<packed::Motion> psi0;     ///< derivatives: psi_k = S_k x v_parent(k), root frame (n)
  std::vector<packed::Motion> alpha0;   ///< derivatives: S_k x a_parent - psi_k x v_parent (n)
  std::vector<packed::Force> F0;        ///< derivatives: subtree forces sum f_i, root frame (n)
  std::vector<packed::Inertia> I0;      ///< derivatives: each body's own inertia, root frame (n)
  std::vector<WrenchSums> wrench_sums;  ///< derivatives: the subtree's external wrenches (n)
  std::vector<int> path;                ///< task space: the bodies from the root to one body (n)
  /// pointers to the n matrices of Data::christoffel, set before each call (n)
  std::vector<double*> christoffel_k;
};

}  // namespace eldyn::detail
