// The pieces of the code generator (codegen.cpp) that the regressor's functions
// (codegen_regressor.cpp, `eldyn codegen --regressor`) share: a generated function's
// specification, and those functions.
#pragma once

#include <eldyn/model.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <functional>
#include <string>
#include <vector>

#include "emitter.hpp"

namespace eldyn::symbolic {

// The variables of the generated functions, outermost first: of M, g and c_ijk (q), of C (qd,
// q), of tau (qdd, qd, the Coulomb indicators, q); the symbolic parameters p[k] innermost (the
// coefficients of each monomial of the state are polynomials in them).
struct Variables {
  std::vector<Variable> params, q, qd, all;
};

// A function: its outputs' closed forms and, where there is one, the recursive algorithm on
// symbols that gives the same outputs (the cheaper of the two is emitted).
struct Spec {
  const char* suffix;
  const char* args;
  std::string what;  // the comment above it (more lines each begin with "//")
  const std::vector<Variable>* vars;
  std::vector<Output> outputs;
  std::function<std::vector<int>(FunctionBuilder&)> recursive = {};
  const char* algorithm = "";
  bool closed_form = false;  // its outputs have their closed form without the closed-form
                             // dynamics of the derivation
  // the outputs' nodes from the closed forms, where they are not the outputs' values nested
  // (the derivatives: the closed form of tau differentiated on the graph)
  std::function<std::vector<int>(FunctionBuilder&)> closed = {};
};

// NAME_regressor and NAME_base_regressor (codegen --regressor): their specifications, the
// lines of NAME.h that give their column counts, and the base parameters beta_k as
// combinations of named parameters.
struct RegressorFunctions {
  std::vector<Spec> specs;
  std::string header;
  std::vector<std::string> base_parameters;
};

// The regressor functions of `model` under the prefix `name`, over the variables `all` (qdd,
// qd, the Coulomb indicators, the joints, the parameters). Throws ArgumentError for a model
// with mimic joints.
RegressorFunctions regressor_functions(const Model& model, const Derivation& d,
                                       const std::string& name, const Variables& vars);

// NAME_inverse_dynamics_derivatives and NAME_forward_dynamics_derivatives (codegen
// --derivatives, codegen_derivatives.cpp): tau of NAME_inverse_dynamics, from its closed form
// or the Newton-Euler algorithm on symbols, differentiated on the graph (forward mode), over
// the variables `all`.
std::vector<Spec> derivative_functions(const Model& model, const Derivation& d,
                                       const Variables& vars);

}  // namespace eldyn::symbolic
