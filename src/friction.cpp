#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>

namespace eldyn {

void friction_torque(const Model& model, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau_f) {
  check_vector("qd", qd, model.n());
  for (int i = 0; i < model.n(); ++i) {
    tau_f[i] = friction_torque(model.body(i).friction, qd[i]);
  }
}

}  // namespace eldyn
