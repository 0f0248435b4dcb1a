#include <cmath>
#include <eldyn/error.hpp>

namespace eldyn {

namespace detail {

void throw_bad_vector(const char* name, const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Index expected) {
  if (v.size() != expected) {
    throw std::invalid_argument(std::string(name) + ": expected " + std::to_string(expected) +
                                " values, got " + std::to_string(v.size()));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                  "] is not a finite number (" + std::to_string(v[i]) + ")");
    }
  }
  throw std::logic_error("throw_bad_vector: the vector is valid");
}

}  // namespace detail

}  // namespace eldyn
