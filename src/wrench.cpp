#include <eldyn/error.hpp>
#include <eldyn/model.hpp>
#include <eldyn/wrench.hpp>
#include <string>

namespace eldyn {

void check_wrenches(const Model& model, std::span<const ExternalWrench> wrenches) {
  for (size_t k = 0; k < wrenches.size(); ++k) {
    const ExternalWrench& w = wrenches[k];
    const std::string name = "wrenches[" + std::to_string(k) + "]";
    if (w.body < 0 || w.body >= model.num_bodies())
      throw ArgumentError(name + ".body: expected an index in [0, " +
                          std::to_string(model.num_bodies()) + "), got " + std::to_string(w.body));
    if (!w.point.allFinite()) throw ArgumentError(name + ".point: not a finite vector");
    if (!w.force.allFinite()) throw ArgumentError(name + ".force: not a finite vector");
    if (!w.moment.allFinite()) throw ArgumentError(name + ".moment: not a finite vector");
  }
}

}  // namespace eldyn
