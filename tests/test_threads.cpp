// One Model shared by several threads, each with its own Data: every algorithm of both paths
// gives, in every thread, the same bits as one thread alone (the Model is immutable, the kernel
// table is chosen once, no algorithm keeps state outside its Data).
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <string>
#include <thread>
#include <vector>

#include "random_robot.hpp"

namespace {

// Everything one state gives, on both paths.
struct Results {
  std::vector<Eigen::MatrixXd> values;
};

Results compute(const eldyn::Model& model, eldyn::Data& data,
                const std::vector<eldyn::testing::State>& states) {
  Results r;
  for (const auto& x : states) {
    eldyn::rnea(model, data, x.q, x.qd, x.qdd);
    r.values.push_back(data.tau);
    eldyn::aba(model, data, x.q, x.qd, x.qdd);
    r.values.push_back(data.qdd);
    eldyn::recursive::compute_all(model, data, x.q, x.qd);
    r.values.push_back(data.M);
    r.values.push_back(data.C);
    for (const auto& c : data.christoffel) r.values.push_back(c);
    eldyn::recursive::mass_matrix_inverse(model, data, x.q);
    r.values.push_back(data.Minv);
    eldyn::lagrange::inverse_dynamics(model, data, x.q, x.qd, x.qdd);
    r.values.push_back(data.tau);
    r.values.push_back(data.Mdot);
  }
  return r;
}

// Four threads at once, each with its own Data, against one thread alone afterwards.
void expect_same_bits_in_every_thread(const eldyn::Model& model, std::mt19937_64& rng,
                                      const std::string& name) {
  std::vector<eldyn::testing::State> states;
  for (int s = 0; s < 20; ++s) states.push_back(eldyn::testing::random_state(model, rng));
  constexpr int kThreads = 4;
  std::vector<Results> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      eldyn::Data data(model);
      results[static_cast<size_t>(t)] = compute(model, data, states);
    });
  for (std::thread& th : threads) th.join();
  eldyn::Data alone(model);
  const Results reference = compute(model, alone, states);
  for (int t = 0; t < kThreads; ++t) {
    const Results& r = results[static_cast<size_t>(t)];
    ASSERT_EQ(r.values.size(), reference.values.size());
    for (size_t k = 0; k < r.values.size(); ++k)
      EXPECT_TRUE(r.values[k] == reference.values[k])
          << name << ", thread " << t << ", result " << k;
  }
}

TEST(Threads, SharedModelOwnDataSameBitsAsOneThread) {
  std::mt19937_64 rng(21);
  const eldyn::Model model = eldyn::testing::random_robot(rng, {.min_joints = 8, .max_joints = 8});
  expect_same_bits_in_every_thread(model, rng, "random robot, seed 21");
}

TEST(Threads, SharedMimicModelOwnDataSameBitsAsOneThread) {
  // the full model inside is shared too; each Data has its own full-model Data
  std::mt19937_64 rng(22);
  const eldyn::Model model =
      eldyn::load_urdf(std::string(ELDYN_TEST_DATA_DIR) + "/real/kortex_gen3_2f85.urdf");
  ASSERT_TRUE(model.has_mimic_joints());
  expect_same_bits_in_every_thread(model, rng, "kortex_gen3_2f85.urdf, seed 22");
}

}  // namespace
