#include "transforms.hpp"

#include "../algebra/joint.hpp"
#include "../math/sincos.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

using namespace packed;

void joint_transforms(const detail::Tree& t, detail::Workspace& w, const double* q) {
  math::sincos(q, w.sin_q.data(), w.cos_q.data(), t.n);
  // Xup_i = XJ(q_i) Xtree_i
  for (int i = 0; i < t.n; ++i)
    joint::transform(t.type[i], q[i], w.sin_q[i], w.cos_q[i], t.X_tree[i], w.Xup[i]);
}

void root_transforms(const detail::Tree& t, detail::Workspace& w) {
  // iX_0 = Xup_i pX_0
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    w.X0[i] = p < 0 ? back(w.Xup[i]) : compose(w.Xup[i], w.X0[p]);
  }
}

void external_body_forces(const detail::Tree& t, detail::Workspace& w, Wrenches wrenches) {
  root_transforms(t, w);
  for (int i = 0; i < t.n; ++i) w.f_ext[i] = Force{};
  for (const ExternalWrench& e : wrenches) {
    const int i = e.body;
    const BackTransform& X = w.X0[i];
    // point of application in the root frame: p = r + E^T R_align^T point
    const Vec p = X.r + rotate_back(X, rotate(t.X_align[i], load(e.point.data())));
    // the wrench about the root origin, then in body coordinates: iX*_0 [n + p x f; f] =
    // [E (n0 - r x f); E f], E x = [row_k . x]
    const Vec f = load(e.force.data());
    const Vec n = load(e.moment.data()) + cross(p, f) - cross(X.r, f);
    const auto E = [&X](const Vec& x) {
      return Vec{dot(X.row[0], x), dot(X.row[1], x), dot(X.row[2], x), 0.0};
    };
    w.f_ext[i] += Force{E(n), E(f)};
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
