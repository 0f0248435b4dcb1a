// The joint transforms of every joint, shared by the recursive algorithms (private to
// src/recursive).
#pragma once

#include <eldyn/data.hpp>
#include <eldyn/rnea.hpp>

namespace eldyn::detail {

/// data.Xup[i] = XJ(q_i) Xtree_i for every joint, the sines and cosines in one vectorized pass
/// (data.sin_q, data.cos_q).
void joint_transforms(const Model& model, Data& data, const VectorRef& q);

/// data.hot.Xup[i] = XJ(q_i) Xtree_i for every joint, packed (and data.sin_q, data.cos_q).
void packed_joint_transforms(const Model& model, Data& data, const VectorRef& q);

}  // namespace eldyn::detail
