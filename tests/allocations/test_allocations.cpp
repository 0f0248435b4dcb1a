// The hot path allocates nothing: every algorithm of both paths, run on a Data built
// beforehand, makes no heap allocation. Its own executable, because it replaces the global
// allocation functions: malloc and its family (Eigen allocates with malloc, not with operator
// new), forwarded to glibc's own, and every form of operator new and delete (plain, array,
// nothrow, aligned, sized), all on malloc / aligned_alloc and free, so that the sanitizers see
// no alloc-dealloc mismatch. Under AddressSanitizer, which owns malloc, only operator new is
// counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <eldyn/eldyn.hpp>
#include <functional>
#include <new>
#include <string>
#include <vector>

#include "expect.hpp"

// AddressSanitizer's macro: g++ defines __SANITIZE_ADDRESS__, clang has the feature test
#if defined(__SANITIZE_ADDRESS__)
#define ELDYN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ELDYN_ASAN 1
#endif
#endif

namespace {

#if defined(ELDYN_ASAN)
constexpr bool kCountsMalloc = false;
#else
constexpr bool kCountsMalloc = true;
#endif

std::atomic<long> g_allocations{0};
thread_local bool g_counting = false;

// one more allocation, while counting
void count() {
  if (g_counting) ++g_allocations;
}

}  // namespace

#if !defined(ELDYN_ASAN)
// --- malloc and its family: counted, then glibc's allocator ---
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) noexcept {
  count();
  return __libc_memalign(align, size);
}
void* memalign(std::size_t align, std::size_t size) noexcept {
  count();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) noexcept {
  count();
  void* p = __libc_memalign(align, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept {
  __libc_free(p);
}
}  // extern "C"
#endif

namespace {

// malloc of at least one byte, counted here unless malloc counts it; nullptr when out of memory
void* allocate(std::size_t size) {
  if (!kCountsMalloc) count();
  return std::malloc(std::max<std::size_t>(size, 1));
}

// aligned_alloc of at least one byte, the size rounded up to the alignment, counted here unless
// aligned_alloc counts it; nullptr when out of memory
void* allocate(std::size_t size, std::align_val_t align) {
  if (!kCountsMalloc) count();
  const std::size_t a = static_cast<std::size_t>(align);
  return std::aligned_alloc(a, (std::max<std::size_t>(size, 1) + a - 1) / a * a);
}

// p, or std::bad_alloc when it is null
void* or_throw(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace

// --- every replaceable allocation function: plain, array, nothrow, aligned (out of line: g++
// would see operator new's pointer reach free() after inlining, -Wmismatched-new-delete) ---
[[gnu::noinline]] void* operator new(std::size_t size) {
  return or_throw(allocate(size));
}
[[gnu::noinline]] void* operator new[](std::size_t size) {
  return or_throw(allocate(size));
}
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size);
}
[[gnu::noinline]] void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size);
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t align) {
  return or_throw(allocate(size, align));
}
[[gnu::noinline]] void* operator new[](std::size_t size, std::align_val_t align) {
  return or_throw(allocate(size, align));
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t align,
                                     const std::nothrow_t&) noexcept {
  return allocate(size, align);
}
[[gnu::noinline]] void* operator new[](std::size_t size, std::align_val_t align,
                                       const std::nothrow_t&) noexcept {
  return allocate(size, align);
}

// --- every replaceable deallocation function: plain, array, sized, nothrow, aligned ---
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t,
                                         const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace {

using eldyn::testing::State;
using eldyn::testing::TestRobot;
namespace lagrange = eldyn::lagrange;
namespace recursive = eldyn::recursive;

// Heap allocations made by f().
template <class F>
long allocations_in(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

/// One algorithm call, named for the failure message.
struct Op {
  std::string name;
  std::function<void()> call;
};

/// What the calls work on: the model, its Data, a state, a wrench and output buffers, all
/// made before any call is counted.
struct Bench {
  const eldyn::Model& model;
  eldyn::Data data;
  State x;
  eldyn::ExternalWrench w;
  eldyn::Matrix6X J;
  Eigen::VectorXd out, tau;
  int last;               // the last body
  Eigen::Vector3d point;  // a point of it, root frame

  Bench(const eldyn::Model& m, State s)
      : model(m),
        data(m),
        x(std::move(s)),
        w{m.n() - 1, {0.1, 0, 0}, {1, 2, 3}, {0.1, 0.2, 0.3}},
        J(6, m.n()),
        out(m.n()),
        tau(Eigen::VectorXd::Ones(m.n())),
        last(m.n() - 1),
        point(0.1, -0.2, 0.3) {
    data.reserve_all();  // the buffers made at first use (the n^3 tensors, M^-1's)
  }
};

// every algorithm of the kinematics and of the textbook path
std::vector<Op> textbook_ops(Bench& b) {
  const eldyn::Model& m = b.model;
  eldyn::Data& d = b.data;
  const State& x = b.x;
  const int frame = static_cast<int>(m.frames().size()) - 1;
  return {
      {"forward_kinematics", [&] { eldyn::forward_kinematics(m, d, x.q); }},
      {"frame_pose", [&, frame] { (void)eldyn::frame_pose(m, d, x.q, frame); }},
      {"com_jacobians", [&] { eldyn::com_jacobians(m, d, x.q); }},
      {"point_jacobian", [&] { eldyn::point_jacobian(m, d, x.q, b.last, b.point, b.J); }},
      {"frame_jacobian", [&, frame] { eldyn::frame_jacobian(m, d, x.q, frame, b.J); }},
      {"frame_jacobian local",
       [&, frame] { eldyn::frame_jacobian(m, d, x.q, frame, b.J, eldyn::ReferenceFrame::local); }},
      {"frame_jacobian world",
       [&, frame] { eldyn::frame_jacobian(m, d, x.q, frame, b.J, eldyn::ReferenceFrame::world); }},
      {"point_jacobian_derivative",
       [&] { eldyn::point_jacobian_derivative(m, d, x.q, b.last, b.point, 0, b.J); }},
      {"point_jacobian_dot",
       [&] { eldyn::point_jacobian_dot(m, d, x.q, x.qd, b.last, b.point, b.J); }},
      {"frame_jacobian_dot",
       [&, frame] { eldyn::frame_jacobian_dot(m, d, x.q, x.qd, frame, b.J); }},
      {"frame_jacobian_dot local",
       [&, frame] {
         eldyn::frame_jacobian_dot(m, d, x.q, x.qd, frame, b.J, eldyn::ReferenceFrame::local);
       }},
      {"frame_jacobian_dot world",
       [&, frame] {
         eldyn::frame_jacobian_dot(m, d, x.q, x.qd, frame, b.J, eldyn::ReferenceFrame::world);
       }},
      {"friction_torque", [&] { eldyn::friction_torque(m, x.qd, b.out); }},
      {"lagrange::mass_matrix", [&] { lagrange::mass_matrix(m, d, x.q); }},
      {"lagrange::mass_matrix_derivatives", [&] { lagrange::mass_matrix_derivatives(m, d, x.q); }},
      {"lagrange::christoffel", [&] { lagrange::christoffel(m, d, x.q); }},
      {"lagrange::coriolis_matrix", [&] { lagrange::coriolis_matrix(m, d, x.q, x.qd); }},
      {"lagrange::mass_matrix_dot", [&] { lagrange::mass_matrix_dot(m, d, x.q, x.qd); }},
      {"lagrange::alternative_coriolis_matrix",
       [&] { lagrange::alternative_coriolis_matrix(m, d, x.q, x.qd); }},
      {"lagrange::coriolis_matrix alternative",
       [&] { lagrange::coriolis_matrix(m, d, x.q, x.qd, lagrange::Factorization::alternative); }},
      {"lagrange::coriolis_matrix christoffel",
       [&] { lagrange::coriolis_matrix(m, d, x.q, x.qd, lagrange::Factorization::christoffel); }},
      {"lagrange::gravity", [&] { lagrange::gravity(m, d, x.q); }},
      {"lagrange::kinetic_energy", [&] { (void)lagrange::kinetic_energy(m, d, x.q, x.qd); }},
      {"lagrange::potential_energy", [&] { (void)lagrange::potential_energy(m, d, x.q); }},
      {"lagrange::generalized_forces",
       [&] {
         lagrange::generalized_forces(m, d, x.q, {&b.w, 1}, b.out);
       }},
      {"lagrange::inverse_dynamics", [&] { lagrange::inverse_dynamics(m, d, x.q, x.qd, x.qdd); }},
      {"lagrange::inverse_dynamics with a wrench",
       [&] {
         lagrange::inverse_dynamics(m, d, x.q, x.qd, x.qdd, {&b.w, 1});
       }},
      {"lagrange::forward_dynamics", [&] { lagrange::forward_dynamics(m, d, x.q, x.qd, b.tau); }},
      {"lagrange::forward_dynamics with a wrench",
       [&] {
         lagrange::forward_dynamics(m, d, x.q, x.qd, b.tau, {&b.w, 1});
       }},
      {"lagrange::compute_all", [&] { lagrange::compute_all(m, d, x.q, x.qd); }},
      {"lagrange::inverse_dynamics_derivatives",
       [&] { lagrange::inverse_dynamics_derivatives(m, d, x.q, x.qd, x.qdd); }},
      {"lagrange::inverse_dynamics_derivatives with a wrench",
       [&] {
         lagrange::inverse_dynamics_derivatives(m, d, x.q, x.qd, x.qdd, {&b.w, 1});
       }},
      {"lagrange::forward_dynamics_derivatives",
       [&] { lagrange::forward_dynamics_derivatives(m, d, x.q, x.qd, b.tau); }},
      {"lagrange::forward_dynamics_derivatives with a wrench",
       [&] {
         lagrange::forward_dynamics_derivatives(m, d, x.q, x.qd, b.tau, {&b.w, 1});
       }},
  };
}

// every algorithm of the recursive path
std::vector<Op> recursive_ops(Bench& b) {
  const eldyn::Model& m = b.model;
  eldyn::Data& d = b.data;
  const State& x = b.x;
  const Eigen::Vector3d p(0.1, 0.2, 0.3);
  return {
      {"rnea", [&] { eldyn::rnea(m, d, x.q, x.qd, x.qdd); }},
      {"rnea with a wrench",
       [&] {
         eldyn::rnea(m, d, x.q, x.qd, x.qdd, {&b.w, 1});
       }},
      {"crba", [&] { eldyn::crba(m, d, x.q); }},
      {"aba", [&] { eldyn::aba(m, d, x.q, x.qd, b.tau); }},
      {"aba with a wrench",
       [&] {
         eldyn::aba(m, d, x.q, x.qd, b.tau, {&b.w, 1});
       }},
      {"recursive::gravity", [&] { recursive::gravity(m, d, x.q); }},
      {"recursive::coriolis_forces", [&] { recursive::coriolis_forces(m, d, x.q, x.qd); }},
      {"recursive::bias_forces", [&] { recursive::bias_forces(m, d, x.q, x.qd); }},
      {"recursive::coriolis_matrix", [&] { recursive::coriolis_matrix(m, d, x.q, x.qd); }},
      {"recursive::mass_matrix_dot", [&] { recursive::mass_matrix_dot(m, d, x.q, x.qd); }},
      {"recursive::coriolis_transpose_forces",
       [&] { recursive::coriolis_transpose_forces(m, d, x.q, x.qd); }},
      {"recursive::generalized_momentum",
       [&] { recursive::generalized_momentum(m, d, x.q, x.qd); }},
      {"recursive::observer_terms", [&] { recursive::observer_terms(m, d, x.q, x.qd); }},
      {"recursive::christoffel", [&] { recursive::christoffel(m, d, x.q); }},
      {"recursive::mass_matrix_inverse", [&] { recursive::mass_matrix_inverse(m, d, x.q); }},
      {"recursive::jacobians", [&] { recursive::jacobians(m, d, x.q); }},
      {"recursive::point_jacobian",
       [&, p] { recursive::point_jacobian(m, d, x.q, b.last, p, b.J); }},
      {"recursive::compute_all", [&] { recursive::compute_all(m, d, x.q, x.qd); }},
      {"recursive::inverse_dynamics_derivatives",
       [&] { recursive::inverse_dynamics_derivatives(m, d, x.q, x.qd, x.qdd); }},
      {"recursive::inverse_dynamics_derivatives with a wrench",
       [&] {
         recursive::inverse_dynamics_derivatives(m, d, x.q, x.qd, x.qdd, {&b.w, 1});
       }},
      {"recursive::forward_dynamics_derivatives",
       [&] { recursive::forward_dynamics_derivatives(m, d, x.q, x.qd, b.tau); }},
      {"recursive::forward_dynamics_derivatives with a wrench",
       [&] {
         recursive::forward_dynamics_derivatives(m, d, x.q, x.qd, b.tau, {&b.w, 1});
       }},
  };
}

// every algorithm of both paths at one state of `robot` makes no heap allocation
void expect_no_allocation(TestRobot& robot, const State& x, const std::string& at) {
  Bench b(robot.model, x);
  // the textbook kinematics first: point_jacobian and the derivatives read them
  eldyn::forward_kinematics(b.model, b.data, b.x.q);
  for (const auto& ops : {textbook_ops(b), recursive_ops(b)})
    for (const Op& op : ops) EXPECT_EQ(allocations_in(op.call), 0) << at << ": " << op.name;
}

TEST(Allocations, TheTaskSpaceAndTheObserverAllocateNothingAfterTheirFirstCall) {
  // the task's members are sized by the first call of each task dimension; the observer's
  // buffers by its constructor
  std::vector<TestRobot> robots = eldyn::testing::bundled_robots(61);
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 62, std::mt19937_64(62)});
  eldyn::testing::for_each_state(
      robots, 1, [](TestRobot& robot, const State& x, const std::string& at) {
        const eldyn::Model& m = robot.model;
        eldyn::Data d(m);
        d.reserve_all();
        for (eldyn::TaskRows rows : {eldyn::TaskRows::all, eldyn::TaskRows::position}) {
          const eldyn::TaskFrame task{eldyn::tip_frames(m)[0], rows,
                                      eldyn::ReferenceFrame::local_world_aligned, 0.1};
          eldyn::task_space_inertia(m, d, x.q, task);
          EXPECT_EQ(allocations_in([&] { eldyn::task_space_inertia(m, d, x.q, task); }), 0) << at;
          eldyn::task_space_dynamics(m, d, x.q, x.qd, task);
          EXPECT_EQ(allocations_in([&] { eldyn::task_space_dynamics(m, d, x.q, x.qd, task); }), 0)
              << at;
        }
        eldyn::control::MomentumObserver obs(m, Eigen::VectorXd::Constant(m.n(), 10.0));
        obs.reset(x.q, x.qd);
        EXPECT_EQ(allocations_in([&] { obs.update(x.q, x.qd, x.qdd, 1e-3); }), 0) << at;
      });
}

TEST(Allocations, TheTensorsAreMadeAtTheirFirstUseOnly) {
  std::mt19937_64 rng(8);
  const eldyn::Model model = eldyn::testing::random_robot(rng);
  const auto x = eldyn::testing::random_state(model, rng);
  eldyn::Data data(model);
  // a fresh Data holds no n^3 tensor; the first call makes its own, the second makes nothing
  EXPECT_TRUE(data.christoffel.empty() && data.dM.empty());
  EXPECT_GT(allocations_in([&] { eldyn::recursive::christoffel(model, data, x.q); }), 0);
  EXPECT_EQ(data.christoffel.size(), static_cast<size_t>(model.n()));
  EXPECT_TRUE(data.dM.empty());
  EXPECT_EQ(allocations_in([&] { eldyn::recursive::christoffel(model, data, x.q); }), 0);
  EXPECT_GT(allocations_in([&] { eldyn::lagrange::mass_matrix_derivatives(model, data, x.q); }), 0);
  EXPECT_EQ(data.dM.size(), static_cast<size_t>(model.n()));
  EXPECT_EQ(allocations_in([&] { eldyn::lagrange::compute_all(model, data, x.q, x.qd); }), 0);
  EXPECT_GT(allocations_in([&] { eldyn::recursive::mass_matrix_inverse(model, data, x.q); }), 0);
  EXPECT_EQ(allocations_in([&] { eldyn::recursive::mass_matrix_inverse(model, data, x.q); }), 0);
  // C' makes dM at its first use, nothing after
  eldyn::Data fresh(model);
  EXPECT_GT(allocations_in(
                [&] { eldyn::lagrange::alternative_coriolis_matrix(model, fresh, x.q, x.qd); }),
            0);
  EXPECT_EQ(fresh.dM.size(), static_cast<size_t>(model.n()));
  EXPECT_EQ(allocations_in(
                [&] { eldyn::lagrange::alternative_coriolis_matrix(model, fresh, x.q, x.qd); }),
            0);
}

TEST(Allocations, NoAlgorithmAllocatesAfterDataIsBuiltOnTheBundledModels) {
  auto robots = eldyn::testing::bundled_robots(7);
  ASSERT_GE(robots.size(), 7u);
  eldyn::testing::for_each_state(robots, 1, expect_no_allocation);
}

TEST(Allocations, NoAlgorithmAllocatesAfterDataIsBuiltOnLargeRandomRobots) {
  eldyn::testing::RandomRobotOptions opt;
  opt.min_joints = 12;
  opt.max_joints = 30;  // large enough that Eigen would use its heap-blocked products
  auto robots = eldyn::testing::random_robots(7000, 5, opt);
  eldyn::testing::for_each_state(robots, 1, expect_no_allocation);
}

TEST(Allocations, NoAlgorithmAllocatesOnModelsWithMimicJoints) {
  // every algorithm of a model with mimic joints runs on the full model's Data and reduces
  std::vector<eldyn::testing::TestRobot> robots;
  for (const char* f : {"/real/kortex_gen3_lite.urdf", "/urdf/panda_with_hand.urdf"})
    robots.push_back(
        {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + f), f, 11, std::mt19937_64(11)});
  for (const auto& r : robots) ASSERT_TRUE(r.model.has_mimic_joints()) << r.name;
  eldyn::testing::for_each_state(robots, 2, expect_no_allocation);
}

// p escapes to memory the compiler cannot see: the allocation that made it cannot be elided
template <class T>
T* escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
  return p;
}

// the counter sees every form of operator new, and malloc: the tests above can fail
TEST(Allocations, TheCounterSeesEveryFormOfNewAndMalloc) {
  struct alignas(64) Wide {
    double x[8];
  };
  EXPECT_EQ(allocations_in([] { delete escape(new int(1)); }), 1);
  EXPECT_EQ(allocations_in([] { delete[] escape(new int[3]); }), 1);
  EXPECT_EQ(allocations_in([] { delete escape(new (std::nothrow) int(1)); }), 1);
  EXPECT_EQ(allocations_in([] { delete[] escape(new (std::nothrow) int[3]); }), 1);
  EXPECT_EQ(allocations_in([] { delete escape(new Wide); }), 1);
  EXPECT_EQ(allocations_in([] { delete[] escape(new Wide[2]); }), 1);
  EXPECT_EQ(allocations_in([] { delete escape(new (std::nothrow) Wide); }), 1);
  EXPECT_EQ(allocations_in([] { delete[] escape(new (std::nothrow) Wide[2]); }), 1);
  if (kCountsMalloc) {
    EXPECT_EQ(allocations_in([] { std::free(escape(std::malloc(8))); }), 1);
    EXPECT_EQ(allocations_in([] {
                Eigen::VectorXd v(100);
                escape(v.data());
              }),
              1);
  }
}

}  // namespace

// A simulation allocates per run (its Report), never per step: a run of 200 steps allocates as
// much as a run of 20, with every integrator, every controller and an observer.
TEST(Allocations, SimulationAllocatesNothingPerStep) {
  const eldyn::Model model = eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/panda.urdf");
  const int n = model.n();
  Eigen::VectorXd q0(n), kp(n), kd(n);
  for (int i = 0; i < n; ++i)
    q0[i] = 0.5 * (model.body(i).limits.lower + model.body(i).limits.upper);
  eldyn::control::inertia_scaled_gains(model, q0, 10, kp, kd);
  eldyn::control::PdGravity pd(model, kp, kd);
  eldyn::control::ComputedTorque ct(model, Eigen::VectorXd::Constant(n, 100),
                                    Eigen::VectorXd::Constant(n, 20));
  eldyn::control::SlotineLi sl(model, Eigen::VectorXd::Constant(n, 10), kd);
  eldyn::control::SlotineLi sl_alt(model, Eigen::VectorXd::Constant(n, 10), kd,
                                   eldyn::lagrange::Factorization::alternative);
  eldyn::control::AdaptiveSlotineLi adaptive(model, Eigen::VectorXd::Constant(n, 10), kd, 1);
  adaptive.set_true_parameters(eldyn::parameters(model));
  eldyn::control::Quintic path(q0, q0 + Eigen::VectorXd::Constant(n, 0.3), 1);
  // the task-space controllers on the flange, along a line (impedance with a posture stiffness:
  // its null-space projector too)
  eldyn::control::ControllerOptions task;
  task.task = {model.frame_index("panda_link8")};
  task.q = q0;
  eldyn::Data data(model);
  const eldyn::Pose start = eldyn::frame_pose(model, data, q0, task.task.frame);
  eldyn::Pose goal = start;
  goal.translation() += Eigen::Vector3d(0.05, 0, 0.02);
  task.task_trajectory = std::make_shared<eldyn::control::TaskLine>(start, goal, 1);
  const auto osc = eldyn::control::make_controller("osc", model, task);
  const auto passivity = eldyn::control::make_controller("task-passivity", model, task);
  task.kp_null = Eigen::VectorXd::Constant(n, 5);
  const auto impedance = eldyn::control::make_controller("impedance", model, task);
  const Eigen::VectorXd qd0 = Eigen::VectorXd::Zero(n);
  double sink = 0;
  const eldyn::simulation::Observer observer = [&](const eldyn::simulation::Sample& s) {
    sink += s.energy + (std::isfinite(s.lyapunov) ? s.lyapunov : 0);
  };
  using eldyn::simulation::Integrator;
  for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler, Integrator::rk45})
    for (eldyn::control::Controller* c : std::initializer_list<eldyn::control::Controller*>{
             nullptr, &pd, &ct, &sl, &sl_alt, &adaptive, osc.get(), impedance.get(),
             passivity.get()}) {
      eldyn::simulation::Options o;
      o.integrator = integrator;
      o.dt = 1e-3;
      o.duration = 0.02;
      eldyn::simulation::Simulator sim(model, o, c, c ? &path : nullptr);
      sim.run(q0, qd0, observer);  // the first run makes what the Data make at first use
      const long few = allocations_in([&] { sim.run(q0, qd0, observer); });
      eldyn::simulation::Options longer = o;
      longer.duration = 0.2;
      eldyn::simulation::Simulator sim_long(model, longer, c, c ? &path : nullptr);
      sim_long.run(q0, qd0, observer);
      const long many = allocations_in([&] { sim_long.run(q0, qd0, observer); });
      EXPECT_EQ(many, few) << eldyn::simulation::to_string(integrator) << ", "
                           << (c ? c->name() : "no controller");
      if (integrator == Integrator::rk45) continue;
      Eigen::VectorXd q = q0, qd = qd0;
      EXPECT_EQ(allocations_in([&] {
                  for (int k = 0; k < 10; ++k) sim.step(k * o.dt, q, qd);
                }),
                0)
          << "step, " << eldyn::simulation::to_string(integrator) << ", "
          << (c ? c->name() : "no controller");
    }
  EXPECT_TRUE(std::isfinite(sink));
}
