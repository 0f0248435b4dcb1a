// All link Jacobians at once (Featherstone, RBDA 2008, Sec. 4.x): the motion axis of every
// joint in the root frame; a kernel (kernels.hpp).
#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

void jacobians(const detail::Tree& t, detail::Workspace& w, const double* q, double* J) {
  joint_transforms(t, w, q);
  for (int i = 0; i < t.n; ++i) {
    // iX_0 = Xup_i pX_0;  column i = 0X_i S_i as [v; w], v the velocity of the point at the
    // root origin (one pass: the composition and the column together)
    const int p = t.parent[i];
    w.X0[i] = p < 0 ? back(w.Xup[i]) : compose(w.Xup[i], w.X0[p]);
    const Motion S = joint::S_transformed_back(t.type[i], w.X0[i]);
    double* col = J + 6 * i;
    for (int k = 0; k < 3; ++k) {
      col[k] = S.v[k];
      col[k + 3] = S.w[k];
    }
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
