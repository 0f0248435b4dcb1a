// The energies (Spong, Hutchinson & Vidyasagar 2006, Secs. 7.2-7.3):
//
//   K = 1/2 qd^T M(q) qd,   P(q) = -sum_i m_i g0^T p_c,i
//
// g = dP/dq: gravity.hpp (included here too).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/export.hpp>
#include <eldyn/lagrange/gravity.hpp>
#include <eldyn/model.hpp>
#include <eldyn/types.hpp>

namespace eldyn::lagrange {

/// K = 1/2 qd^T M qd (sets data.M).
ELDYN_API double kinetic_energy(const Model& model, Data& data, const VectorRef& q,
                                const VectorRef& qd);

/// P = -sum_i m_i g0^T p_c,i.
ELDYN_API double potential_energy(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::lagrange
