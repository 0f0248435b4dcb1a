// Code generation from the symbolic engine (`eldyn codegen`, docs/derive.md): plain C++17
// functions of M(q), C(q, qd), g(q), tau(q, qd, qdd) and the Christoffel tensor, with the
// model's numbers folded in, no dependency beyond the standard library and no allocation.
//
// Each output entry (the canonical polynomial of the derivation) is nested Horner-like over
// its variables (the accelerations, the velocities, the Coulomb signs, then c_1, s_1, ...,
// c_n, s_n and the prismatic q_i), the nested trees of every output of a function are
// hash-consed into one graph, and each node used more than once becomes a `const double tK`.
// Symmetric entries (M_ji = M_ij, c_jik = c_ijk) are computed once and stored twice. M and tau
// can also come from the composite-rigid-body and the Newton-Euler algorithm run on the same
// graph (constants folded, zeros dropped as they arise): much cheaper on 6- and 7-joint arms.
#pragma once

#include <cstddef>
#include <eldyn/export.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <string>
#include <vector>

namespace eldyn::symbolic {

/// Arithmetic of one generated function, as emitted (a negation counts as an add).
struct OperationCount {
  std::size_t adds = 0, muls = 0;
  std::size_t trig = 0;         ///< calls of std::sin and std::cos
  std::size_t temporaries = 0;  ///< `const double tK` (shared subexpressions)
};

struct GeneratedFunction {
  std::string name;    ///< "NAME_mass_matrix", ...
  OperationCount ops;  ///< of the emitted code
  /// Where the emitted code comes from: "closed form", or the recursive algorithm on symbols
  /// ("the composite-rigid-body algorithm", "the Coriolis-matrix recursion (Echeandia &
  /// Wensing)", ...).
  std::string source;
  OperationCount closed_form;  ///< the closed form's count
  OperationCount recursive;    ///< the recursive algorithm's (zero where there is none or
                               ///< Source::closed_form skipped it)
};

/// The two files of a generated model.
struct GeneratedCode {
  std::string name;  ///< NAME: the prefix of every symbol, the files' stem
  int n = 0;
  std::string header, source;  ///< NAME.h, NAME.cpp
  /// mass_matrix, coriolis_matrix, gravity, inverse_dynamics, christoffel,
  /// mass_coriolis_gravity (and regressor, base_regressor; inverse_dynamics_derivatives,
  /// forward_dynamics_derivatives)
  std::vector<GeneratedFunction> functions;
  /// With symbolic parameters: the names of p[0], p[1], ... (every function takes p); empty
  /// with the model's numbers folded in.
  std::vector<std::string> parameters;
  /// With the regressor: the base parameters beta_k of NAME_base_regressor, each as a
  /// combination of named parameters with exact coefficients (symbolic/regressor.hpp).
  std::vector<std::string> base_parameters;
};

/// True when s is a C identifier ([A-Za-z_][A-Za-z0-9_]*).
ELDYN_API bool is_c_identifier(const std::string& s);

/// s made a C identifier: every other character becomes '_', a leading digit gets a '_'
/// before it, an empty name becomes "robot".
ELDYN_API std::string c_identifier(const std::string& s);

/// Where each generated function comes from.
enum class Source {
  cheaper,      ///< whichever of the two below takes fewer operations, per function
  closed_form,  ///< the derivation's expressions, nested and hash-consed
  /// the recursive algorithms on symbols: composite-rigid-body (M), Newton-Euler (tau), the
  /// Coriolis-matrix and Christoffel recursions of Echeandia & Wensing (C, c_ijk), the
  /// composite inertias (g), the derivative recursion (dtau/dq, dtau/dqd)
  recursive,
};

/// The C++ code of `d` = derive(model) under the prefix `name` (a C identifier), every
/// function from `source`. With d.symbolic_parameters, the parameters are not folded in: every
/// function takes them as `const double* p` after the state (d.parameters' order; NAME.h
/// lists them and declares NAME_parameter_names and NAME_parameter_values, the model's).
/// `regressor`: also NAME_regressor(q, qd, qdd, Y), Y the n x P inverse-dynamics regressor
/// column-major (tau = Y pi, pi's P = 15 n parameters of eldyn/parameters.hpp), and
/// NAME_base_regressor(q, qd, qdd, Yb), its n x b base columns (tau = Yb beta; beta = K pi
/// exactly, every parameter group selected, the columns in the order of
/// identification::base_parameters' `independent`, K in the comment above it); refused for a
/// model with mimic joints.
/// `derivatives`: also NAME_inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd), the
/// n x n dtau/dq and dtau/dqd of NAME_inverse_dynamics' tau (friction and rotor inertia as
/// there; the Coulomb term's derivative 0), and NAME_forward_dynamics_derivatives(q, qd, tau,
/// dqdd_dq, dqdd_dqd, Minv), dqdd/dq, dqdd/dqd and M^-1 of qdd = M^-1 (tau - b), all
/// row-major: from the derivative recursion on symbols or from tau's closed form
/// differentiated on the graph, the cheaper; with mimic joints (the closed form), with respect
/// to the coordinates q.
/// Throws ArgumentError for a bad name or a derivation of another model.
ELDYN_API GeneratedCode generate_cpp(const Model& model, const Derivation& d,
                                     const std::string& name, Source source = Source::cheaper,
                                     bool regressor = false, bool derivatives = false);

}  // namespace eldyn::symbolic
