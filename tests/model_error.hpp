// The message of a ModelError, for the tests of bad input.
#pragma once

#include <gtest/gtest.h>

#include <eldyn/error.hpp>
#include <functional>
#include <string>

namespace eldyn::testing {

/// The message of the ModelError that f throws; a test failure and "" when it throws none.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const eldyn::ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError thrown";
  return "";
}

}  // namespace eldyn::testing
