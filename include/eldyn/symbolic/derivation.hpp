// The Euler-Lagrange equations of motion of a model in closed form, on GiNaC (library
// eldyn_symbolic, docs/derive.md): the textbook path of eldyn::lagrange run on symbols.
//
// Representation: a revolute joint's angle q_i enters only through two plain symbols s_i =
// sin q_i and c_i = cos q_i, differentiated by the chain rule (ds_i/dq_i = c_i, dc_i/dq_i =
// -s_i), not through GiNaC's sin and cos; a prismatic joint's q_i is a polynomial variable. Every
// stage is expanded and reduced with s_i^2 -> 1 - c_i^2, so that each quantity is a polynomial
// in a canonical form: two expressions are equal exactly when their difference expands to 0.
// The parameters are exact rationals (the model's doubles, rounded to 12 significant digits)
// or, with DerivationOptions::symbolic_parameters, symbols named as a textbook names them.
//
// Joint-sum sines and cosines (s12 = sin(q1 + q2), c23, c234, ...) of consecutive joints with
// parallel axes are a presentation only (pretty()): the canonical form has none of them.
//
// Indices: 0-based in code, 1-based in every symbol's name ("s1" is sin q of joint 0).
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <map>
#include <string>
#include <vector>

namespace eldyn::symbolic {

/// A 3-vector of expressions.
using Vec3 = std::array<GiNaC::ex, 3>;
/// A 3 x 3 matrix of expressions, row-major: R[r][c].
using Mat3 = std::array<Vec3, 3>;
/// A matrix of expressions, rows of columns: M[i][j].
using ExMatrix = std::vector<std::vector<GiNaC::ex>>;

/// A model parameter that is a symbol (DerivationOptions::symbolic_parameters).
struct Parameter {
  GiNaC::symbol symbol;
  double value = 0;     ///< its value in the model
  std::string meaning;  ///< "mass of body 2", ...
};

/// sin and cos of the sum q_first + ... + q_last of consecutive joints with parallel axes.
struct AngleSum {
  int first = 0, last = 0;  ///< joints (0-based), last > first
  GiNaC::symbol s, c;
};

/// Coulomb friction as it enters tau: sgn(qd_k) when symmetric (c+ = -c-), else the two
/// indicators [qd_k > 0], [qd_k < 0].
struct CoulombSymbols {
  bool symmetric = true;
  GiNaC::symbol sign, positive, negative;
};

struct DerivationOptions {
  /// Parameters as symbols (m_i, r_{ci,x}, I_{i,xx}, a_i, d_i or p_{i,x}, I_{r,i}, b_i, f_{c,i},
  /// g_0) instead of the model's numbers.
  bool symbolic_parameters = false;
  /// false: stop after the kinematics, M, K, P, g and tau_f; dM, christoffel, C, Mdot and tau
  /// stay empty. For code generation from the recursive algorithms alone (codegen of long
  /// chains: their closed-form c_ijk and C take minutes and GBs).
  bool closed_form_dynamics = true;
};

/// Everything the derivation computes, in canonical form (expanded, s^2 reduced) but C, Mdot,
/// tau.
struct ELDYN_API Derivation {
  int n = 0;
  bool symbolic_parameters = false;
  std::vector<JointType> types;
  // the coordinates: s_i, c_i (revolute), q_i (every joint; a polynomial variable for prismatic
  // joints, for display only for revolute ones), qd_i, qdd_i
  std::vector<GiNaC::symbol> s, c, q, qd, qdd;
  std::vector<AngleSum> sums;           ///< the joint sums pretty() writes
  std::vector<CoulombSymbols> coulomb;  ///< per joint
  std::vector<Parameter> parameters;    ///< empty without symbolic_parameters
  // the model as entered into the expressions (numbers or parameter symbols), per body
  std::vector<Mat3> placement_R;         ///< placement rotation in the parent frame
  std::vector<Vec3> placement_p;         ///< placement translation in the parent frame
  std::vector<Vec3> axis;                ///< joint axis in the body frame
  std::vector<GiNaC::ex> mass;           ///< m_i
  std::vector<Vec3> com;                 ///< centre of mass in the body frame
  std::vector<Mat3> inertia;             ///< about the centre of mass, body axes
  std::vector<GiNaC::ex> rotor_inertia;  ///< added to M_ii
  std::vector<GiNaC::ex> viscous, coulomb_pos, coulomb_neg, friction_offset;
  Vec3 gravity;  ///< g0 in the root frame
  // the transforms: body i in its parent's frame at q_i (R_tree R_J(q_i), p_tree + a_i q_i)
  std::vector<Mat3> R_local;
  std::vector<Vec3> p_local;
  // kinematics, root frame
  std::vector<Mat3> R;    ///< body rotation R_i
  std::vector<Vec3> o;    ///< body origin o_i
  std::vector<Vec3> z;    ///< joint axis z_i = R_i a_i
  std::vector<Vec3> p_c;  ///< centre of mass p_c,i
  /// Jv[i][r][k]: J_v,i (3 x n), zero columns for joints that do not support body i.
  std::vector<ExMatrix> Jv, Jw;
  // the dynamics
  ExMatrix M;                ///< n x n, rotor inertia included
  GiNaC::ex K, P;            ///< 1/2 qd^T M qd, -sum m_i g0^T p_c,i
  std::vector<GiNaC::ex> g;  ///< dP/dq
  std::vector<ExMatrix> dM;  ///< dM[k] = dM/dq_k
  /// christoffel[i][j][k] = c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k)
  std::vector<ExMatrix> christoffel;
  // C, Mdot and tau are sums of the canonical expressions above times velocities and
  // accelerations, not expanded: they share those expressions' memory (a 10-joint chain's
  // would need GBs expanded); reduce() gives their canonical form, size() their size
  ExMatrix C;                    ///< C_kj = sum_i c_ijk qd_i
  ExMatrix Mdot;                 ///< sum_k dM/dq_k qd_k
  std::vector<GiNaC::ex> tau_f;  ///< b qd + Coulomb + offset
  std::vector<GiNaC::ex> tau;    ///< M qdd + C qd + g + tau_f

  /// The expression in canonical form: expanded, every s_i^2 replaced by 1 - c_i^2.
  GiNaC::ex reduce(const GiNaC::ex& e) const;
  /// d e / d q_k by the chain rule (e canonical; the result canonical).
  GiNaC::ex diff_q(const GiNaC::ex& e, int k) const;
  /// The expression as a textbook prints it: joint sums s12, c23 ... substituted, terms
  /// collected over the sines and cosines, their coefficients factored where cheap.
  GiNaC::ex pretty(const GiNaC::ex& e) const;
  /// The canonical form of a pretty() expression (joint sums expanded again).
  GiNaC::ex canonical(const GiNaC::ex& e) const;
  /// The number of terms of e, an expanded expression (1 for a monomial, 0 for 0).
  static size_t terms(const GiNaC::ex& e);
  /// The number of terms e would have expanded, before like terms are collected (an upper
  /// bound; terms(e) for an expanded e).
  static size_t size(const GiNaC::ex& e);
};

/// Derives everything above for `model`. Throws ArgumentError for a model it cannot handle.
ELDYN_API Derivation derive(const Model& model, const DerivationOptions& options = {});

/// Values of the symbols of a derivation at one state, to evaluate its expressions with.
class ELDYN_API Evaluator {
 public:
  /// q, qd, qdd of n values (qd and qdd may be empty: zeros); the symbolic parameters at
  /// `parameters` (one per d.parameters, in order), or at the model's values when it is empty.
  Evaluator(const Derivation& d, const std::vector<double>& q, const std::vector<double>& qd = {},
            const std::vector<double>& qdd = {}, const std::vector<double>& parameters = {});
  /// The value of e (a polynomial in the derivation's symbols, or a pretty() form).
  double operator()(const GiNaC::ex& e) const;

 private:
  std::map<GiNaC::ex, double, GiNaC::ex_is_less> values_;
};

/// A double as an exact rational: its shortest decimal, rounded to 12 significant digits
/// (0.06800000000000001 -> 17/250, 6.1e-17 stays 6.1e-17: callers snap tiny values).
ELDYN_API GiNaC::numeric exact(double x);

}  // namespace eldyn::symbolic
