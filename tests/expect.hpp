// The robots the tests run on and how a failure names what failed: the robot (a bundled model
// file, or a random robot and the seed it is drawn from), the state, the quantity, and its
// relative error against the tolerance.
//
// Every robot draws its states from its own generator: a random robot from the seed it was
// built from (std::mt19937_64 rng(seed); random_robot(rng, options); then random_state(model,
// rng) per state), a bundled model from the seed of its series. "seed 31007, state 2" is thus
// enough to rebuild a failing case with the test's RandomRobotOptions.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <eldyn/eldyn.hpp>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "random_robot.hpp"

namespace eldyn::testing {

/// The relative tolerance where the maths of two computations is exact: the recursive and the
/// textbook path agree to ~5e-15 relative (tau, M, g, C, Mdot, c_ijk, Jacobians), a failure of
/// this is a bug, not rounding.
inline constexpr double kExact = 1e-12;
/// The same for results of a solve with M (qdd, M^-1), whose rounding error grows with the
/// condition number of M: ~6e-13 relative on random robots.
inline constexpr double kExactSolve = 1e-10;

/// A robot under test, its name in failure messages and the generator of its states.
struct TestRobot {
  Model model;
  std::string name;        ///< the model file ("panda.urdf") or "random robot"
  std::uint64_t seed = 0;  ///< the seed of rng (and of the model, for a random robot)
  std::mt19937_64 rng;     ///< draws its states, in order

  /// "<name> (n = 7), seed 31007, state 2": where a failure at that state happened.
  std::string at(int state) const {
    std::ostringstream os;
    os << name << " (n = " << model.n() << "), seed " << seed << ", state " << state;
    return os.str();
  }
};

/// `count` random robots, robot i drawn from seed base_seed + i alone.
inline std::vector<TestRobot> random_robots(std::uint64_t base_seed, int count,
                                            const RandomRobotOptions& options = {}) {
  std::vector<TestRobot> robots;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = base_seed + static_cast<std::uint64_t>(i);
    std::mt19937_64 rng(seed);
    Model model = random_robot(rng, options);
    robots.push_back({std::move(model), "random robot", seed, rng});
  }
  return robots;
}

/// The file names of the bundled models (models/*.urdf, models/*.yaml), sorted.
inline std::vector<std::string> bundled_model_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(ELDYN_MODELS_DIR)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".urdf" || ext == ".yaml") files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every bundled model, each drawing its states from `seed`. The DH tables of the PUMA 560 and
/// the Stanford arm accept their published non-physical inertias in the file itself
/// (allow_nonphysical_inertia).
inline std::vector<TestRobot> bundled_robots(std::uint64_t seed) {
  std::vector<TestRobot> robots;
  for (const std::string& file : bundled_model_files())
    robots.push_back({load_model(std::string(ELDYN_MODELS_DIR) + "/" + file), file, seed,
                      std::mt19937_64(seed)});
  return robots;
}

// True in a build under AddressSanitizer (scripts/sanitize address, clang or g++).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

/// `count` states in a plain build, a quarter of them (at least one) under AddressSanitizer: the
/// long sweeps of the textbook path's O(n^4) terms run 100-200x slower there, and the code they
/// run is the same at every state (CI must stay under 45 minutes).
inline int states_for_this_build(int count) {
  return kUnderAddressSanitizer ? std::max(1, count / 4) : count;
}

/// f(robot, state, where) at `count` random states of every robot, where = robot.at(k).
template <class F>
void for_each_state(std::vector<TestRobot>& robots, int count, F f) {
  for (TestRobot& robot : robots)
    for (int k = 0; k < count; ++k) {
      const State x = random_state(robot.model, robot.rng);
      f(robot, x, robot.at(k));
    }
}

/// The tensor c_ijk as one n x n^2 matrix [c_..0, c_..1, ...], for agree().
inline Eigen::MatrixXd stacked(const std::vector<Eigen::MatrixXd>& tensor) {
  if (tensor.empty()) return {};
  Eigen::MatrixXd out(tensor[0].rows(),
                      tensor[0].cols() * static_cast<Eigen::Index>(tensor.size()));
  for (size_t k = 0; k < tensor.size(); ++k)
    out.middleCols(static_cast<Eigen::Index>(k) * tensor[0].cols(), tensor[0].cols()) = tensor[k];
  return out;
}

/// Success when ||actual - expected|| / max(||expected||, floor) <= tolerance; the failure says
/// where, the quantity, that relative error and the tolerance. `floor` is the quantity's natural
/// size at the state, so that a quantity that vanishes there is not compared with 0.
inline ::testing::AssertionResult agree(const std::string& where, const std::string& quantity,
                                        const Eigen::MatrixXd& actual,
                                        const Eigen::MatrixXd& expected, double floor,
                                        double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure()
           << where << ": " << quantity << ": " << actual.rows() << " x " << actual.cols()
           << ", expected " << expected.rows() << " x " << expected.cols();
  const double error = relative_error(actual, expected, floor);
  if (error <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(3);
  os << where << ": " << quantity << ": relative error " << error << " > tolerance " << tolerance
     << " (||actual - expected|| / max(||expected|| = " << expected.norm() << ", floor " << floor
     << "))";
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace eldyn::testing
