// Every algorithm rejects a vector of the wrong size, or with an inf or a NaN, a body or frame
// index out of range and a Data made for another model, with an ArgumentError naming the
// argument and what is wrong, before computing anything.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <fstream>
#include <functional>
#include <limits>

#include "random_robot.hpp"

namespace {

using namespace eldyn;
using namespace eldyn::recursive;

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const ArgumentError& e) {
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
  for (const auto& entry : on_q) {
    // (not a structured binding: clang 14 cannot capture one in a lambda)
    const std::string& name = entry.first;
    const Call& call = entry.second;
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

TEST(Arguments, DataOfAnotherModelIsRefused) {
  std::mt19937_64 rng(6);
  const Model small = eldyn::testing::random_robot(rng, {.min_joints = 2, .max_joints = 2});
  const Model big = eldyn::testing::random_robot(rng, {.min_joints = 7, .max_joints = 7});
  Data data(small);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  const std::string expected = "data: made for another model (2 joints), not for '" + big.name() +
                               "' (7 joints): make a Data from this model";
  EXPECT_EQ(message_of([&] { rnea(big, data, q, q, q); }), expected);
  EXPECT_EQ(message_of([&] { crba(big, data, q); }), expected);
  EXPECT_EQ(message_of([&] { aba(big, data, q, q, q); }), expected);
  EXPECT_EQ(message_of([&] { christoffel(big, data, q); }), expected);
  EXPECT_EQ(message_of([&] { lagrange::compute_all(big, data, q, q); }), expected);
  EXPECT_EQ(message_of([&] { forward_kinematics(big, data, q); }), expected);
  // a copy of the model shares its structure: the Data serves it
  const Model copy = small;
  EXPECT_EQ(message_of([&] { crba(copy, data, Eigen::VectorXd::Zero(2)); }), "(no exception)");
  const Model other_gravity = small.with_gravity({0, 0, -1.62});
  EXPECT_EQ(message_of([&] {
              rnea(other_gravity, data, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2),
                   Eigen::VectorXd::Zero(2));
            }),
            "(no exception)");
}

TEST(Arguments, IndicesAndSizesAreNamed) {
  std::mt19937_64 rng(7);
  const Model model = eldyn::testing::random_robot(rng, {.min_joints = 4, .max_joints = 4});
  Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(4, 0.2);
  Matrix6X J(6, 4), J_short(6, 3);
  const long frames = static_cast<long>(model.frames().size());
  EXPECT_EQ(message_of([&] {
              recursive::point_jacobian(model, data, q, 4, {0, 0, 0}, J);
            }),
            "body: expected an index in [0, 4), got 4");
  EXPECT_EQ(message_of([&] {
              recursive::point_jacobian(model, data, q, 1, {0, 0, 0}, J_short);
            }),
            "J: expected 6 x 4, got 6 x 3");
  EXPECT_EQ(message_of([&] { (void)frame_pose(model, data, q, -1); }),
            "frame: expected an index in [0, " + std::to_string(frames) + "), got -1");
  EXPECT_EQ(message_of([&] { frame_jacobian(model, data, q, static_cast<int>(frames), J); }),
            "frame: expected an index in [0, " + std::to_string(frames) + "), got " +
                std::to_string(frames));
  EXPECT_EQ(message_of([&] {
              eldyn::point_jacobian(model, data, q, -2, {0, 0, 0}, J);
            }),
            "body: expected an index in [0, 4), got -2");
  EXPECT_EQ(message_of([&] {
              point_jacobian_derivative(model, data, q, 1, {0, 0, 0}, 9, J);
            }),
            "k: expected an index in [0, 4), got 9");
  EXPECT_EQ(message_of([&] { (void)model.body(5); }), "body: expected an index in [0, 4), got 5");
  const ExternalWrench bad_body{7, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(message_of([&] {
              rnea(model, data, q, q, q, {&bad_body, 1});
            }),
            "wrenches[0].body: expected an index in [0, 4), got 7");
  ExternalWrench bad_force{1, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  bad_force.force.y() = std::numeric_limits<double>::quiet_NaN();
  const ExternalWrench two[2] = {{0, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}}, bad_force};
  EXPECT_EQ(message_of([&] { aba(model, data, q, q, q, two); }),
            "wrenches[1].force: not a finite vector");
  EXPECT_EQ(message_of([&] { lagrange::inverse_dynamics(model, data, q, q, q, two); }),
            "wrenches[1].force: not a finite vector");
}

// The bytes of memory this machine has (MemTotal), 0 when it cannot be told.
double total_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    double kib = 0;
    if (key == "MemTotal:" && meminfo >> kib) return kib * 1024;
    meminfo.ignore(1 << 10, '\n');
  }
  return 0;
}

TEST(Arguments, ATensorThatCannotFitIsRefusedBeforeItIsAllocated) {
  const double total = total_memory_bytes();
  if (total <= 0) GTEST_SKIP() << "no /proc/meminfo";
  // a chain whose n^3 Christoffel tensor needs twice the machine's memory
  const int n = static_cast<int>(std::ceil(std::cbrt(2 * total / 8)));
  ModelBuilder b("long_chain");
  for (int i = 0; i < n; ++i) {
    LinkSpec l;
    l.name = "link" + std::to_string(i + 1);
    l.parent = i == 0 ? "world" : "link" + std::to_string(i);
    l.joint.name = "joint" + std::to_string(i + 1);
    l.joint.type = JointKind::revolute;
    l.joint.axis = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    l.joint.placement.translation() = Eigen::Vector3d(0, 0, 0.01);
    l.inertia = {0.1, {0, 0, 0.005}, Eigen::Matrix3d::Identity() * 1e-4};
    b.add_link(l);
  }
  const Model model = b.build();
  Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.1);
  // tau, M and qdd of the long chain work; the tensor is refused with its size
  rnea(model, data, q, q, q);
  crba(model, data, q);
  aba(model, data, q, q, data.tau);
  EXPECT_LT((data.qdd - q).norm(), 1e-6 * q.norm());
  try {
    recursive::christoffel(model, data, q);
    ADD_FAILURE() << "no ResourceError";
  } catch (const ResourceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("the Christoffel symbols (n x n x n doubles): needs "), std::string::npos)
        << msg;
    EXPECT_NE(msg.find(std::to_string(n) + "-joint model, more than the"), std::string::npos)
        << msg;
  }
  EXPECT_TRUE(data.christoffel.empty());
}

}  // namespace
