#include <cmath>
#include <eldyn/data.hpp>
#include <eldyn/error.hpp>
#include <eldyn/model.hpp>

namespace eldyn::detail {

void throw_bad_vector(const char* name, const VectorRef& v, Eigen::Index expected) {
  if (v.size() != expected) {
    throw ArgumentError(std::string(name) + ": expected " + std::to_string(expected) +
                        " values, got " + std::to_string(v.size()));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw ArgumentError(std::string(name) + "[" + std::to_string(i) +
                          "] is not a finite number (" + std::to_string(v[i]) + ")");
    }
  }
  throw std::logic_error("throw_bad_vector: the vector is valid");
}

void throw_bad_index(const char* name, long index, long size) {
  throw ArgumentError(std::string(name) + ": expected an index in [0, " + std::to_string(size) +
                      "), got " + std::to_string(index));
}

void throw_bad_data(const Model& model, const Data& data) {
  throw ArgumentError("data: made for another model (" + std::to_string(data.n) +
                      " joints), not for '" + model.name() + "' (" + std::to_string(model.n()) +
                      " joints): make a Data from this model");
}

}  // namespace eldyn::detail
