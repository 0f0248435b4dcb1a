// The front door's checks of output arguments (front_door.hpp).
#include "front_door.hpp"

#include <string>

namespace eldyn::detail {

void check(const Model& m, const JacobianOut& x) {
  if (x.value.cols() != m.n())
    throw ArgumentError(std::string(x.name) + ": expected 6 x " + std::to_string(m.n()) +
                        ", got 6 x " + std::to_string(x.value.cols()));
}

void check(const Model& m, const VectorOut& x) {
  if (x.value.size() != m.n())
    throw ArgumentError(std::string(x.name) + ": expected " + std::to_string(m.n()) +
                        " values, got " + std::to_string(x.value.size()));
}

}  // namespace eldyn::detail
