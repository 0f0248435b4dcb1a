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
  std::string name;  ///< "NAME_mass_matrix", ...
  OperationCount ops;
};

/// The two files of a generated model.
struct GeneratedCode {
  std::string name;  ///< NAME: the prefix of every symbol, the files' stem
  int n = 0;
  std::string header, source;  ///< NAME.h, NAME.cpp
  /// mass_matrix, coriolis_matrix, gravity, inverse_dynamics, christoffel
  std::vector<GeneratedFunction> functions;
};

/// True when s is a C identifier ([A-Za-z_][A-Za-z0-9_]*).
ELDYN_API bool is_c_identifier(const std::string& s);

/// s made a C identifier: every other character becomes '_', a leading digit gets a '_'
/// before it, an empty name becomes "robot".
ELDYN_API std::string c_identifier(const std::string& s);

/// Where the generated M and tau come from (C, g and the Christoffel symbols: the closed form).
enum class Source {
  cheaper,      ///< whichever of the two below takes fewer operations, per function
  closed_form,  ///< the derivation's M and tau, nested and hash-consed like C and g
  recursive,    ///< the composite-rigid-body (M) and Newton-Euler (tau) algorithms on symbols
};

/// The C++ code of `d` = derive(model) (numeric parameters) under the prefix `name` (a C
/// identifier), M and tau from `source`. Throws ArgumentError for a bad name or symbolic
/// parameters.
ELDYN_API GeneratedCode generate_cpp(const Model& model, const Derivation& d,
                                     const std::string& name, Source source = Source::cheaper);

}  // namespace eldyn::symbolic
