// The hot path allocates nothing: a replaced global operator new counts heap allocations
// while an algorithm runs on a Data built beforehand.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <eldyn/eldyn.hpp>
#include <new>

#include "random_robot.hpp"

namespace {
std::atomic<long> g_allocations{0};
thread_local bool g_counting = false;
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  if (g_counting) ++g_allocations;
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return operator new(size, align);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace {

// Heap allocations made by f().
template <class F>
long allocations_in(F f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

TEST(Allocations, NoAlgorithmAllocatesAfterDataIsBuilt) {
  namespace lagrange = eldyn::lagrange;
  std::mt19937_64 rng(7);
  eldyn::testing::RandomRobotOptions opt;
  opt.min_joints = 12;
  opt.max_joints = 30;  // large enough that Eigen would use its heap-blocked products
  for (int r = 0; r < 5; ++r) {
    const eldyn::Model model = eldyn::testing::random_robot(rng, opt);
    eldyn::Data data(model);
    const auto x = eldyn::testing::random_state(model, rng);
    eldyn::Matrix6X J(6, model.n());
    Eigen::VectorXd out(model.n());
    const eldyn::ExternalWrench w{model.n() - 1, {0.1, 0, 0}, {1, 2, 3}, {0.1, 0.2, 0.3}};
    EXPECT_EQ(allocations_in([&] { eldyn::forward_kinematics(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::com_jacobians(model, data); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::frame_jacobian(model, data, x.q, model.n() - 1, J); }),
              0);
    EXPECT_EQ(allocations_in([&] {
                eldyn::point_jacobian_dot(model, data, model.n() - 1, data.com_world.back(), x.qd,
                                          J);
              }),
              0);
    EXPECT_EQ(allocations_in([&] { eldyn::friction_torque(model, x.qd, out); }), 0);
    EXPECT_EQ(allocations_in([&] { lagrange::mass_matrix(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { lagrange::gravity(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { lagrange::coriolis_matrix(model, data, x.q, x.qd); }), 0);
    EXPECT_EQ(allocations_in([&] { lagrange::mass_matrix_dot(model, data, x.q, x.qd); }), 0);
    EXPECT_EQ(allocations_in([&] { lagrange::compute_all(model, data, x.q, x.qd); }), 0);
    EXPECT_EQ(allocations_in([&] { (void)lagrange::kinetic_energy(model, data, x.q, x.qd); }), 0);
    EXPECT_EQ(allocations_in([&] { (void)lagrange::potential_energy(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] {
                lagrange::inverse_dynamics(model, data, x.q, x.qd, x.qdd, {&w, 1});
              }),
              0);
    EXPECT_EQ(allocations_in([&] {
                lagrange::forward_dynamics(model, data, x.q, x.qd, data.tau, {&w, 1});
              }),
              0);
    // the recursive path
    EXPECT_EQ(allocations_in([&] { eldyn::rnea(model, data, x.q, x.qd, x.qdd); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::rnea(model, data, x.q, x.qd, x.qdd, {&w, 1}); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::gravity(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::coriolis_forces(model, data, x.q, x.qd); }),
              0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::bias_forces(model, data, x.q, x.qd); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::crba(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::aba(model, data, x.q, x.qd, x.qdd, {&w, 1}); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::mass_matrix_inverse(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::jacobians(model, data, x.q); }), 0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::coriolis_matrix(model, data, x.q, x.qd); }),
              0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::mass_matrix_dot(model, data, x.q, x.qd); }),
              0);
    EXPECT_EQ(allocations_in([&] { eldyn::recursive::christoffel(model, data, x.q); }), 0);
  }
}

TEST(Allocations, TheCounterSeesAnAllocation) {
  EXPECT_GT(allocations_in([] {
              std::vector<double> v(100);
              (void)v;
            }),
            0);
}

}  // namespace
