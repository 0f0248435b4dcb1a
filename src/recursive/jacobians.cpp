// All link Jacobians from the root-frame motion axes of the joints.
#include <eldyn/error.hpp>
#include <eldyn/jacobians.hpp>
#include <eldyn/joint.hpp>

#include "transforms.hpp"

namespace eldyn {

void jacobians(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  const Tree& t = model.tree();
  Data::Hot& h = data.hot;
  detail::packed_joint_transforms(model, data, q);
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    // iX_0 = Xup_i pX_0;  J_i = 0X_i S_i
    h.X0[s] = p < 0 ? packed::back(h.Xup[s]) : h.X0[static_cast<size_t>(p)].then(h.Xup[s]);
    const packed::Motion S = joint::S_transformed_back(t.type[s], h.X0[s]);
    data.J.col(i) << S.w[0], S.w[1], S.w[2], S.v[0], S.v[1], S.v[2];
  }
}

void link_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_world,
                   Eigen::Ref<Matrix6X> J) {
  J.setZero();
  // velocity of the point p: v_0 + w x p, for each supporting joint
  for (int j = body; j >= 0; j = model.parent(j)) {
    const Eigen::Vector3d w = data.J.col(j).head<3>();
    J.col(j).head<3>() = data.J.col(j).tail<3>() + w.cross(p_world);
    J.col(j).tail<3>() = w;
  }
}

}  // namespace eldyn
