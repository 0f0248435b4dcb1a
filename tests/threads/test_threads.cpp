// One Model shared by several threads, each with its own Data: every algorithm of both paths
// gives, in every thread, the same bits as one thread alone (the Model is immutable, the kernel
// table is chosen once, no algorithm keeps state outside its Data).
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <eldyn/io/dh.hpp>
#include <eldyn/io/urdf.hpp>
#include <string>
#include <thread>
#include <vector>

#include "random_robot.hpp"  // tests/

namespace {

// Everything one state gives, on both paths.
struct Results {
  std::vector<Eigen::MatrixXd> values;
};

Results compute(const eldyn::Model& model, eldyn::Data& data,
                const std::vector<eldyn::testing::State>& states) {
  Results r;
  auto keep = [&r](const auto& x) { r.values.push_back(x); };
  for (const auto& x : states) {
    // the recursive path
    eldyn::rnea(model, data, x.q, x.qd, x.qdd);
    keep(data.tau);
    eldyn::aba(model, data, x.q, x.qd, x.qdd);
    keep(data.qdd);
    eldyn::recursive::forward_dynamics(model, data, x.q, x.qd, x.qdd);
    keep(data.qdd);
    eldyn::recursive::gravity(model, data, x.q);
    keep(data.g);
    eldyn::recursive::coriolis_forces(model, data, x.q, x.qd);
    keep(data.Cqd);
    eldyn::recursive::bias_forces(model, data, x.q, x.qd);
    keep(data.b);
    eldyn::recursive::coriolis_transpose_forces(model, data, x.q, x.qd);
    keep(data.CTqd);
    eldyn::recursive::compute_all(model, data, x.q, x.qd);
    keep(data.M);
    keep(data.C);
    for (const auto& c : data.christoffel) keep(c);
    eldyn::recursive::mass_matrix_dot(model, data, x.q, x.qd);
    keep(data.Mdot);
    eldyn::recursive::mass_matrix_inverse(model, data, x.q);
    keep(data.Minv);
    eldyn::recursive::jacobians(model, data, x.q);
    for (const auto& J : data.Jv) keep(J);
    for (const auto& J : data.Jw) keep(J);
    // the textbook path
    eldyn::lagrange::compute_all(model, data, x.q, x.qd);
    keep(data.M);
    for (const auto& d : data.dM) keep(d);
    for (const auto& c : data.christoffel) keep(c);
    keep(data.C);
    keep(data.Mdot);
    keep(data.g);
    keep(data.tau_f);
    eldyn::lagrange::inverse_dynamics(model, data, x.q, x.qd, x.qdd);
    keep(data.tau);
    const Eigen::VectorXd tau = data.tau;
    eldyn::lagrange::forward_dynamics(model, data, x.q, x.qd, tau);
    keep(data.qdd);
    eldyn::lagrange::alternative_coriolis_matrix(model, data, x.q, x.qd);
    keep(data.C);
    keep(Eigen::Vector2d(eldyn::lagrange::kinetic_energy(model, data, x.q, x.qd),
                         eldyn::lagrange::potential_energy(model, data, x.q)));
    eldyn::com_jacobians(model, data, x.q);
    for (const auto& J : data.Jv) keep(J);
    for (const auto& J : data.Jw) keep(J);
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

TEST(Threads, LoadersInParallelGiveTheSameModels) {
  // urdfdom's console handler is global (the loaders serialize their parses): four threads load
  // a URDF and a DH file at once, and every copy gives the same M as one loaded alone
  const std::string urdf = std::string(ELDYN_MODELS_DIR) + "/panda.urdf";
  const std::string dh = std::string(ELDYN_MODELS_DIR) + "/puma560.yaml";
  auto mass_matrices = [&] {
    const eldyn::Model a = eldyn::load_urdf(urdf), b = eldyn::load_dh_yaml(dh);
    eldyn::Data da(a), db(b);
    eldyn::recursive::mass_matrix(a, da, Eigen::VectorXd::Constant(a.n(), 0.4));
    eldyn::recursive::mass_matrix(b, db, Eigen::VectorXd::Constant(b.n(), 0.4));
    return std::vector<Eigen::MatrixXd>{da.M, db.M};
  };
  constexpr int kThreads = 4;
  std::vector<std::vector<Eigen::MatrixXd>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) results[static_cast<size_t>(t)] = mass_matrices();
    });
  for (std::thread& th : threads) th.join();
  const std::vector<Eigen::MatrixXd> reference = mass_matrices();
  for (int t = 0; t < kThreads; ++t)
    for (size_t k = 0; k < reference.size(); ++k)
      EXPECT_TRUE(results[static_cast<size_t>(t)][k] == reference[k])
          << "thread " << t << ", model " << k;
}

}  // namespace
