// The recursive algorithms run on symbols (src/symbolic/codegen.cpp, Source::recursive): on
// the graph of one generated function, with the derivation's transforms, parameters and
// friction, constants folded and zeros dropped as they arise. Each returns graph nodes, the
// roots of the function's outputs.
#pragma once

#include <eldyn/model.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <vector>

#include "emitter.hpp"

namespace eldyn::symbolic {

/// Graph nodes of a matrix, rows of columns.
using NodeMatrix = std::vector<std::vector<int>>;

/// M by the composite-rigid-body algorithm (spatial.hpp's crba, as derivation.cpp runs it on
/// GiNaC): the nodes M[a][b].
NodeMatrix crba_mass_matrix(FunctionBuilder& fb, const Model& model, const Derivation& d);

/// C by Echeandia & Wensing's Algorithm 1 (the numeric one is src/recursive/coriolis.cpp) in
/// body coordinates: the nodes C[k][j].
NodeMatrix coriolis_matrix_recursive(FunctionBuilder& fb, const Model& model, const Derivation& d);

/// dtau/dq and dtau/dqd as nodes dq[i][j] = dtau_i/dq_j, dqd[i][j] = dtau_i/dqd_j, and tau.
struct TauDerivatives {
  NodeMatrix dq, dqd;
  std::vector<int> tau;
};

/// dtau/dq and dtau/dqd of rnea_tau's tau by the derivative recursion
/// (include/eldyn/recursive/derivatives.hpp's equations) in body axes, on Algorithm 1's
/// quantities (dtau/dqd = 2 C + dtau_f/dqd), and tau itself from the spatial forces there;
/// rotor inertia and friction as rnea_tau's.
TauDerivatives rnea_derivatives_recursive(FunctionBuilder& fb, const Model& model,
                                          const Derivation& d);

/// The Christoffel symbols by Echeandia & Wensing's Algorithm 2 (the numeric one is
/// src/recursive/christoffel.cpp): the nodes c[i][j][k] = c_ijk.
std::vector<NodeMatrix> christoffel_recursive(FunctionBuilder& fb, const Model& model,
                                              const Derivation& d);

/// g by the composite inertias (the Newton-Euler algorithm at rest): the n nodes g_j.
std::vector<int> gravity_recursive(FunctionBuilder& fb, const Model& model, const Derivation& d);

/// tau by the recursive Newton-Euler algorithm (Craig's form: body axes, moments about the
/// body origin), rotor inertia and friction included: the n nodes tau_j.
std::vector<int> rnea_tau(FunctionBuilder& fb, const Model& model, const Derivation& d);

}  // namespace eldyn::symbolic
