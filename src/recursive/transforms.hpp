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

/// data.Xup from data.hot.Xup: the same transforms in the spatial.hpp layout, for the code
/// that runs on it (external wrenches) after a packed algorithm computed them.
void spatial_from_packed_transforms(const Model& model, Data& data);

}  // namespace eldyn::detail
