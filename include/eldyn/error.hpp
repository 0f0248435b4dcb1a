// Exceptions thrown by eldyn, and the argument checks every public function runs first.
//
// ModelError: a model could not be built (bad file, bad element). Its message names the
// source (file), the element (link or joint) and what is wrong.
// ArgumentError (a std::invalid_argument): a call got a vector of the wrong size, a non-finite
// value, an index out of range, or a Data made for another model; the message names the
// argument, what was expected and what came.
// NumericalError (a std::runtime_error): the inputs were valid but the result is not (M(q) not
// positive definite at that q, a result that is not finite).
// ResourceError (a std::runtime_error): a buffer the machine's memory cannot hold (the n^3
// Christoffel tensor of a very large model), refused before it is allocated.
#pragma once

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <eldyn/export.hpp>
#include <eldyn/types.hpp>
#include <stdexcept>
#include <string>

namespace eldyn {

class Model;
class Data;

/// A model could not be built: "<source>: <element>: <what is wrong>".
class ELDYN_API ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A bad argument: "<argument>: <what is wrong>".
class ELDYN_API ArgumentError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A request that the machine's memory cannot hold, refused before allocating: "<quantity>:
/// needs <size>, more than the <size> of memory available".
class ELDYN_API ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Valid inputs without a valid result: "<quantity>: <what is wrong>".
class ELDYN_API NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// True when no x[i] is inf or NaN: an exponent field of all ones, (bits & E) == E, is the one
/// case where (bits & E) + 2^52 carries into bit 63. Integer and/add/or only: it vectorizes.
inline bool all_finite(const double* x, Eigen::Index n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ull, kCarry = 1ull << 52;
  std::uint64_t any = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    any |= (std::bit_cast<std::uint64_t>(x[i]) & kExponent) + kCarry;
  return (any >> 63) == 0;
}
/// Throws the ArgumentError that check_vector describes.
[[noreturn]] ELDYN_API void throw_bad_vector(const char* name, const VectorRef& v,
                                             Eigen::Index expected);
/// Throws the ArgumentError that check_index describes.
[[noreturn]] ELDYN_API void throw_bad_index(const char* name, long index, long size);
/// Throws the ArgumentError that check_data (data.hpp) describes.
[[noreturn]] ELDYN_API void throw_bad_data(const Model& model, const Data& data);
}  // namespace detail

/// Throws ArgumentError unless v has `expected` entries, all finite.
/// `name` is the argument's name as the user knows it ("q", "qd", "tau").
inline void check_vector(const char* name, const VectorRef& v, Eigen::Index expected) {
  if (v.size() == expected && detail::all_finite(v.data(), v.size())) [[likely]]
    return;
  detail::throw_bad_vector(name, v, expected);
}

/// Throws ArgumentError unless 0 <= index < size ("body", "frame", "joint").
inline void check_index(const char* name, long index, long size) {
  if (index >= 0 && index < size) [[likely]]
    return;
  detail::throw_bad_index(name, index, size);
}

}  // namespace eldyn
