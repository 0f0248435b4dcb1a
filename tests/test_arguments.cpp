// Every recursive algorithm rejects a vector of the wrong size, or with an inf or a NaN, with
// a std::invalid_argument naming the argument and the entry, before computing anything.
#include <gtest/gtest.h>

#include <eldyn/aba.hpp>
#include <eldyn/christoffel.hpp>
#include <eldyn/coriolis.hpp>
#include <eldyn/crba.hpp>
#include <eldyn/jacobians.hpp>
#include <eldyn/minv.hpp>
#include <eldyn/rnea.hpp>
#include <functional>
#include <limits>

#include "random_robot.hpp"

namespace {

using namespace eldyn;

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Arguments, BadVectorsAreNamed) {
  std::mt19937_64 rng(5);
  const Model model = eldyn::testing::random_robot(rng, {.min_joints = 6, .max_joints = 6});
  Data data(model);
  const int n = model.n();
  const Eigen::VectorXd ok = Eigen::VectorXd::Constant(n, 0.3);
  Eigen::VectorXd nan = ok, inf = ok, huge = ok;
  nan[4] = std::numeric_limits<double>::quiet_NaN();
  inf[1] = -std::numeric_limits<double>::infinity();
  huge[2] = 1e300;  // finite: accepted
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(n - 1);
  using Call = std::function<void(const Eigen::VectorXd&)>;
  const std::vector<std::pair<std::string, Call>> on_q = {
      {"rnea", [&](const Eigen::VectorXd& q) { rnea(model, data, q, ok, ok); }},
      {"gravity", [&](const Eigen::VectorXd& q) { gravity(model, data, q); }},
      {"coriolis_forces", [&](const Eigen::VectorXd& q) { coriolis_forces(model, data, q, ok); }},
      {"bias_forces", [&](const Eigen::VectorXd& q) { bias_forces(model, data, q, ok); }},
      {"crba", [&](const Eigen::VectorXd& q) { crba(model, data, q); }},
      {"aba", [&](const Eigen::VectorXd& q) { aba(model, data, q, ok, ok); }},
      {"mass_matrix_inverse",
       [&](const Eigen::VectorXd& q) { mass_matrix_inverse(model, data, q); }},
      {"jacobians", [&](const Eigen::VectorXd& q) { jacobians(model, data, q); }},
      {"coriolis_matrix", [&](const Eigen::VectorXd& q) { coriolis_matrix(model, data, q, ok); }},
      {"christoffel", [&](const Eigen::VectorXd& q) { christoffel(model, data, q); }},
  };
  for (const auto& [name, call] : on_q) {
    EXPECT_EQ(message_of([&] { call(nan); }), "q[4] is not a finite number (nan)") << name;
    EXPECT_EQ(message_of([&] { call(inf); }), "q[1] is not a finite number (-inf)") << name;
    EXPECT_EQ(message_of([&] { call(short_q); }),
              "q: expected " + std::to_string(n) + " values, got " + std::to_string(n - 1))
        << name;
    EXPECT_EQ(message_of([&] { call(huge); }), "(no exception)") << name;
  }
  // the other arguments are named too
  EXPECT_EQ(message_of([&] { rnea(model, data, ok, ok, nan); }),
            "qdd[4] is not a finite number (nan)");
  EXPECT_EQ(message_of([&] { aba(model, data, ok, inf, ok); }),
            "qd[1] is not a finite number (-inf)");
  EXPECT_EQ(message_of([&] { aba(model, data, ok, ok, nan); }),
            "tau[4] is not a finite number (nan)");
}

}  // namespace
