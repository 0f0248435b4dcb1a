// Exceptions thrown by eldyn, and the argument checks every public function uses.
//
// ModelError: a model could not be built (bad file, bad element). Its message names the
// source (file), the element (link or joint) and what is wrong.
// std::invalid_argument: a call got a vector of the wrong size or a non-finite value; the
// message says which argument, the expected and the actual size, or the bad entry.
#pragma once

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace eldyn {

/// A model could not be built: "<source>: <element>: <what is wrong>".
class ModelError : public std::runtime_error {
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
/// Throws the std::invalid_argument that check_vector describes.
[[noreturn]] void throw_bad_vector(const char* name, const Eigen::Ref<const Eigen::VectorXd>& v,
                                   Eigen::Index expected);
}  // namespace detail

/// Throws std::invalid_argument unless v has `expected` entries, all finite.
/// `name` is the argument's name as the user knows it ("q", "qd", "tau").
inline void check_vector(const char* name, const Eigen::Ref<const Eigen::VectorXd>& v,
                         Eigen::Index expected) {
  if (v.size() == expected && detail::all_finite(v.data(), v.size())) [[likely]]
    return;
  detail::throw_bad_vector(name, v, expected);
}

}  // namespace eldyn
