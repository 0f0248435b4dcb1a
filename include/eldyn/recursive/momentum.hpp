// The generalized momentum p = dK/dqd = M(q) qd (Featherstone, RBDA 2008, Sec. 5.3), the
// quantity a momentum observer integrates, and the observer's other term beta.
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::recursive {

/// data.p = M(q) qd, rotor inertia included, without forming M: the subtree momenta of the
/// body velocities projected on the joint axes. O(n).
ELDYN_API void generalized_momentum(const Model& model, Data& data, const VectorRef& q,
                                    const VectorRef& qd);

/// data.p = M(q) qd (as generalized_momentum) and data.beta = g(q) - C(q, qd)^T qd (De Luca &
/// Mattone's beta: pdot = tau - tau_f + tau_ext - beta; C the Christoffel one, as
/// coriolis_transpose_forces) in one pass over the tree: forward the velocities v_i and, for
/// gravity, the base's upward acceleration a_i rotated into each joint frame; backward the
/// subtree momenta hC_i and the subtree forces fC_i that hold the bodies against gravity
/// (f_i = I_i [0; a_i]): p_i = S_i^T hC_i (+ rotor inertia qd_i), beta_i = S_i^T (fC_i +
/// v_i x* hC_i). data.g and data.CTqd are not written; friction is not in beta. O(n), about the
/// cost of coriolis_transpose_forces alone (control::MomentumObserver::update runs the same pass
/// with its period in one kernel).
ELDYN_API void observer_terms(const Model& model, Data& data, const VectorRef& q,
                              const VectorRef& qd);

}  // namespace eldyn::recursive
