#include "transforms.hpp"

#include <eldyn/joint.hpp>
#include <eldyn/sincos.hpp>

namespace eldyn::detail {

void joint_transforms(const Model& model, Data& data, const VectorRef& q) {
  const Tree& t = model.tree();
  math::sincos(q.data(), data.sin_q.data(), data.cos_q.data(), model.n());
  // Xup_i = XJ(q_i) Xtree_i
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    joint::transform(t.type[s], q[i], data.sin_q[i], data.cos_q[i], t.X_tree[s], data.Xup[s]);
  }
}

void packed_joint_transforms(const Model& model, Data& data, const VectorRef& q) {
  const Tree& t = model.tree();
  math::sincos(q.data(), data.sin_q.data(), data.cos_q.data(), model.n());
  // Xup_i = XJ(q_i) Xtree_i
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    joint::transform(t.type[s], q[i], data.sin_q[i], data.cos_q[i], t.X_tree_packed[s],
                     data.hot.Xup[s]);
  }
}

void spatial_from_packed_transforms(const Model& model, Data& data) {
  for (size_t s = 0; s < static_cast<size_t>(model.n()); ++s) {
    const packed::Transform& P = data.hot.Xup[s];
    for (int k = 0; k < 3; ++k) data.Xup[s].E.row(k) = packed::to_eigen(P.row[k]).transpose();
    data.Xup[s].r = packed::to_eigen(P.r);
  }
}

}  // namespace eldyn::detail
