// All link Jacobians from the root-frame motion axes of the joints.
#include <eldyn/error.hpp>
#include <eldyn/jacobians.hpp>
#include <eldyn/joint.hpp>

#include "transforms.hpp"

namespace eldyn {

void jacobians(const Model& model, Data& data, const VectorRef& q) {
  check_vector("q", q, model.n());
  const Tree& t = model.tree();
  detail::joint_transforms(model, data, q);
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    const int p = t.parent[s];
    // iX_0 = Xup_i pX_0
    data.X0[s] = p < 0 ? data.Xup[s] : data.X0[static_cast<size_t>(p)].then(data.Xup[s]);
    // J_i = 0X_i S_i
    const spatial::Motion S = data.X0[s].apply_inverse(joint::S_times(t.type[s], 1.0));
    data.J.col(i) << S.w, S.v;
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
