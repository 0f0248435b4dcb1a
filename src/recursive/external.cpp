#include "external.hpp"

#include <stdexcept>
#include <string>

namespace eldyn::detail {

bool external_body_forces(const Model& model, Data& data,
                          std::span<const ExternalWrench> wrenches) {
  if (wrenches.empty()) return false;
  const Tree& t = model.tree();
  // iX_0 = iX_parent parentX_0
  for (int i = 0; i < model.n(); ++i) {
    const size_t s = static_cast<size_t>(i);
    data.X0[s] =
        t.parent[s] < 0 ? data.Xup[s] : data.X0[static_cast<size_t>(t.parent[s])].then(data.Xup[s]);
    data.f_ext[s] = spatial::Force{};
  }
  for (const ExternalWrench& w : wrenches) {
    if (w.body < 0 || w.body >= model.n())
      throw std::invalid_argument("external wrench: body " + std::to_string(w.body) +
                                  " out of range [0, " + std::to_string(model.n()) + ")");
    if (!w.point.allFinite() || !w.force.allFinite() || !w.moment.allFinite())
      throw std::invalid_argument("external wrench: not a finite vector");
    const size_t s = static_cast<size_t>(w.body);
    const spatial::Transform& X = data.X0[s];
    // point of application in the root frame: p = r + E^T R_align^T point
    const Eigen::Vector3d p = X.r + X.E.transpose() * (t.R_align[s].transpose() * w.point);
    // the wrench about the root origin, then in body coordinates: iX*_0 [n + p x f; f]
    data.f_ext[s] += X.apply(spatial::Force{w.moment + p.cross(w.force), w.force});
  }
  return true;
}

}  // namespace eldyn::detail
