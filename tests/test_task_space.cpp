// The task space of a frame (task_space.hpp): the recursion's J M^-1 J^T and Lambda against
// (J M^-1 J^T)^-1 formed from the textbook path's M and frame_jacobian (1e-12 / 1e-10), for
// every row choice and reference frame, on random trees (prismatic joints, branches, rotors),
// the bundled arms and a model with mimic joints; Jdot against differences of J; Jbar a
// generalized inverse, N idempotent; the operational-space equation Lambda xdd + mu_qd + Jbar^T g
// = Jbar^T (tau - tau_f) along forward dynamics; Lambdadot - 2 mu skew-symmetric against
// differences of Lambda, on the 6-joint UR5 (J square) and the redundant Panda; the damped
// inertia at a singularity, and the errors.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <eldyn/eldyn.hpp>
#include <random>
#include <string>
#include <vector>

#include "differences.hpp"
#include "expect.hpp"

namespace {

using eldyn::ReferenceFrame;
using eldyn::TaskFrame;
using eldyn::TaskRows;
using eldyn::testing::agree;
using eldyn::testing::kExact;
using eldyn::testing::kExactSolve;
using eldyn::testing::State;
using eldyn::testing::TestRobot;

constexpr ReferenceFrame kFrames[] = {ReferenceFrame::local_world_aligned, ReferenceFrame::local,
                                      ReferenceFrame::world};
constexpr TaskRows kRows[] = {TaskRows::all, TaskRows::position, TaskRows::orientation};

eldyn::Model bundled(const std::string& file) {
  return eldyn::load_model(std::string(ELDYN_MODELS_DIR) + "/" + file);
}

// the task's rows of frame_jacobian in rf
Eigen::MatrixXd task_jacobian(const eldyn::Model& model, const Eigen::VectorXd& q,
                              const TaskFrame& task) {
  eldyn::Data data(model);
  eldyn::Matrix6X J(6, model.n());
  eldyn::frame_jacobian(model, data, q, task.frame, J, task.reference);
  const int m = eldyn::task_dimension(task.rows);
  return J.middleRows(task.rows == TaskRows::orientation ? 3 : 0, m);
}

// J M^-1 J^T with M of the textbook path, inverted explicitly
Eigen::MatrixXd explicit_inverse_inertia(const eldyn::Model& model, const Eigen::VectorXd& q,
                                         const TaskFrame& task) {
  eldyn::Data data(model);
  eldyn::lagrange::mass_matrix(model, data, q);
  const Eigen::MatrixXd J = task_jacobian(model, q, task);
  return J * data.M.inverse() * J.transpose();
}

std::string where(const std::string& at, const TaskFrame& task) {
  return at + ", frame " + std::to_string(task.frame) + ", rows " + eldyn::to_string(task.rows) +
         ", reference " + std::to_string(static_cast<int>(task.reference));
}

// the recursion's Lambda^-1 at every tip, row choice and reference frame; Lambda where the
// task has full rank
void expect_inverse_inertia(const eldyn::Model& model, const State& x, const std::string& at,
                            bool invertible) {
  eldyn::Data data(model);
  for (int frame : eldyn::tip_frames(model))
    for (TaskRows rows : kRows)
      for (ReferenceFrame rf : kFrames) {
        const TaskFrame task{frame, rows, rf, invertible ? 0.0 : 1.0};
        const Eigen::MatrixXd L = explicit_inverse_inertia(model, x.q, task);
        eldyn::task_space_inertia(model, data, x.q, task);
        // floor: a task that no joint moves (orientation rows of prismatic joints) has L = 0
        EXPECT_TRUE(
            agree(where(at, task), "J M^-1 J^T", data.Lambda_inv, L, L.norm() + 1e-6, kExact));
        const int m = eldyn::task_dimension(rows);
        const Eigen::MatrixXd damped =
            L + task.damping * task.damping * Eigen::MatrixXd::Identity(m, m);
        const Eigen::MatrixXd Lambda = damped.inverse();
        EXPECT_TRUE(
            agree(where(at, task), "Lambda", data.Lambda, Lambda, Lambda.norm(), kExactSolve));
      }
}

TEST(TaskSpace, InertiaAgreesWithTheExplicitInverseOnRandomTrees) {
  // prismatic joints, branches, rotors: J M^-1 J^T by the recursion; damped Lambda (a random
  // tree's path may have fewer joints than task rows)
  auto robots = eldyn::testing::random_robots(8101, 12);
  eldyn::testing::for_each_state(robots, 2,
                                 [](TestRobot& robot, const State& x, const std::string& at) {
                                   expect_inverse_inertia(robot.model, x, at, false);
                                 });
}

TEST(TaskSpace, InertiaAgreesWithTheExplicitInverseOnTheArms) {
  std::vector<TestRobot> robots;
  for (const char* file : {"panda.urdf", "ur5.urdf", "iiwa14.urdf"})
    robots.push_back({bundled(file), file, 8201, std::mt19937_64(8201)});
  eldyn::testing::for_each_state(robots, 3,
                                 [](TestRobot& robot, const State& x, const std::string& at) {
                                   expect_inverse_inertia(robot.model, x, at, true);
                                 });
}

TEST(TaskSpace, InertiaAgreesWithTheExplicitInverseWithMimicJoints) {
  // the Panda with its hand: M and J in the coordinates
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 8301, std::mt19937_64(8301)});
  ASSERT_TRUE(robots[0].model.has_mimic_joints());
  eldyn::testing::for_each_state(robots, 3,
                                 [](TestRobot& robot, const State& x, const std::string& at) {
                                   expect_inverse_inertia(robot.model, x, at, true);
                                 });
}

TEST(TaskSpace, JacobianDotIsTheDerivativeOfTheJacobian) {
  // Jdot = dJ/dt along q(t) = q + t qd, by differences, in every reference frame
  auto robots = eldyn::testing::random_robots(8401, 6);
  robots.push_back({bundled("panda.urdf"), "panda.urdf", 8402, std::mt19937_64(8402)});
  eldyn::testing::for_each_state(
      robots, 2, [](TestRobot& robot, const State& x, const std::string& at) {
        const eldyn::Model& model = robot.model;
        eldyn::Data data(model);
        for (int frame : eldyn::tip_frames(model))
          for (ReferenceFrame rf : kFrames) {
            const TaskFrame task{frame, TaskRows::all, rf, 0};
            eldyn::Matrix6X Jdot(6, model.n());
            eldyn::frame_jacobian_dot(model, data, x.q, x.qd, frame, Jdot, rf);
            const double h = 1e-3;
            auto J = [&](double t) { return task_jacobian(model, x.q + t * h * x.qd, task); };
            const Eigen::MatrixXd D = (8 * (J(1) - J(-1)) - (J(2) - J(-2))) / (12 * h);
            EXPECT_TRUE(agree(where(at, task), "Jdot", Jdot, D, D.norm() + 1e-3, 1e-7));
          }
      });
}

// the operational-space identities at one state
void expect_operational_space_model(const eldyn::Model& model, const State& x,
                                    const TaskFrame& task, const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::task_space_dynamics(model, data, x.q, x.qd, task);
  const int m = eldyn::task_dimension(task.rows), n = model.n();
  const Eigen::MatrixXd I_m = Eigen::MatrixXd::Identity(m, m);
  // the same Lambda as the recursion;  J and Jdot as frame_jacobian(_dot)
  eldyn::task_space_inertia(model, ref, x.q, task);
  EXPECT_TRUE(agree(at, "Lambda", data.Lambda, ref.Lambda, ref.Lambda.norm(), kExactSolve));
  const Eigen::MatrixXd& J = data.task_J;
  EXPECT_TRUE(agree(at, "J", J, task_jacobian(model, x.q, task), J.norm(), 0));
  // Jbar a generalized inverse: J Jbar = 1;  N idempotent, J N = 0, N Jbar = 0
  EXPECT_TRUE(agree(at, "J Jbar", J * data.Jbar, I_m, 1, kExactSolve));
  const Eigen::MatrixXd& N = data.N;
  EXPECT_TRUE(agree(at, "N N", N * N, N, std::sqrt(n), kExactSolve));
  EXPECT_TRUE(agree(at, "J N", J * N, Eigen::MatrixXd::Zero(m, n), J.norm(), kExactSolve));
  EXPECT_TRUE(agree(at, "N Jbar", N * data.Jbar, Eigen::MatrixXd::Zero(n, m), data.Jbar.norm(),
                    kExactSolve));
  // Lambda xdd + mu_qd + Jbar^T g = Jbar^T (tau - tau_f) with qdd = ABA(tau), xdd = J qdd + Jdot qd
  eldyn::aba(model, ref, x.q, x.qd, x.qdd);  // qdd drawn as a torque
  const Eigen::VectorXd xdd = J * ref.qdd + data.task_Jdot * x.qd;
  Eigen::VectorXd tau_f(n);
  eldyn::friction_torque(model, x.qd, tau_f);
  const Eigen::VectorXd F = data.Jbar.transpose() * (x.qdd - tau_f);
  const Eigen::VectorXd lhs = data.Lambda * xdd + data.mu_qd + data.task_gravity;
  EXPECT_TRUE(agree(at, "Lambda xdd + mu qd + p", lhs, F, F.norm() + 1e-3, kExactSolve));
  // mu xd = mu_qd when qd has no null-space part: qd = Jbar J qd
  const Eigen::VectorXd qd_task = data.Jbar * J * x.qd;
  eldyn::task_space_dynamics(model, ref, x.q, qd_task, task);
  EXPECT_TRUE(
      agree(at, "mu xd", ref.mu * (J * qd_task), ref.mu_qd, ref.mu_qd.norm() + 1e-6, kExactSolve));
}

TEST(TaskSpace, OperationalSpaceModelHoldsOnTheArms) {
  for (const char* file : {"panda.urdf", "ur5.urdf"}) {
    std::vector<TestRobot> robots;
    robots.push_back({bundled(file), file, 8501, std::mt19937_64(8501)});
    const int frame = eldyn::tip_frames(robots[0].model)[0];
    eldyn::testing::for_each_state(
        robots, 3, [&](TestRobot& robot, const State& x, const std::string& at) {
          for (TaskRows rows : kRows)
            for (ReferenceFrame rf : kFrames) {
              const TaskFrame task{frame, rows, rf, 0};
              expect_operational_space_model(robot.model, x, task, where(at, task));
            }
        });
  }
}

TEST(TaskSpace, OperationalSpaceModelHoldsWithMimicJoints) {
  std::vector<TestRobot> robots;
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 8601, std::mt19937_64(8601)});
  const int frame = robots[0].model.frame_index("panda_hand");
  eldyn::testing::for_each_state(
      robots, 2, [&](TestRobot& robot, const State& x, const std::string& at) {
        const TaskFrame task{frame, TaskRows::all, ReferenceFrame::local_world_aligned, 0};
        expect_operational_space_model(robot.model, x, task, at);
      });
}

// Lambdadot - 2 mu skew-symmetric, Lambdadot by differences along q(t) = q + t qd
void expect_skew(const eldyn::Model& model, const State& x, const TaskFrame& task,
                 const std::string& at) {
  eldyn::Data data(model), ref(model);
  eldyn::task_space_dynamics(model, data, x.q, x.qd, task);
  const double h = 1e-4;
  auto Lambda = [&](double t) {
    eldyn::task_space_inertia(model, ref, x.q + t * h * x.qd, task);
    return Eigen::MatrixXd(ref.Lambda);
  };
  const Eigen::MatrixXd Ldot = (8 * (Lambda(1) - Lambda(-1)) - (Lambda(2) - Lambda(-2))) / (12 * h);
  const Eigen::MatrixXd S = Ldot - 2 * data.mu;
  EXPECT_TRUE(agree(at, "Lambdadot - 2 mu + its transpose", S + S.transpose(),
                    Eigen::MatrixXd::Zero(S.rows(), S.cols()), Ldot.norm() + data.mu.norm(), 1e-7));
  // not trivially: mu is not symmetric and Lambdadot is not 0
  EXPECT_GT((data.mu - data.mu.transpose()).norm(), 1e-3 * data.mu.norm());
}

TEST(TaskSpace, LambdaDotMinusTwoMuIsSkewSymmetric) {
  // J square and invertible (UR5, 6 rows), and redundant (Panda, n = 7 > 6; and 3 rows)
  for (const char* file : {"ur5.urdf", "panda.urdf"}) {
    std::vector<TestRobot> robots;
    robots.push_back({bundled(file), file, 8701, std::mt19937_64(8701)});
    const int frame = eldyn::tip_frames(robots[0].model)[0];
    eldyn::testing::for_each_state(
        robots, 3, [&](TestRobot& robot, const State& x, const std::string& at) {
          for (TaskRows rows : {TaskRows::all, TaskRows::position})
            expect_skew(robot.model, x, {frame, rows, ReferenceFrame::local_world_aligned, 0}, at);
        });
  }
}

TEST(TaskSpace, DampingBoundsLambdaAtASingularity) {
  // the UR5 at q = 0: the wrist and shoulder axes aligned, J of rank < 6
  const eldyn::Model model = bundled("ur5.urdf");
  eldyn::Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.n()), qd = q;
  const int frame = eldyn::tip_frames(model)[0];
  TaskFrame task{frame, TaskRows::all, ReferenceFrame::local_world_aligned, 0};
  EXPECT_THROW(eldyn::task_space_inertia(model, data, q, task), eldyn::NumericalError);
  task.damping = 0.1;
  eldyn::task_space_dynamics(model, data, q, qd, task);
  EXPECT_LT(data.smallest_singular_value, 1e-7);
  const Eigen::MatrixXd damped =
      explicit_inverse_inertia(model, q, task) + 0.01 * Eigen::MatrixXd::Identity(6, 6);
  EXPECT_TRUE(agree("ur5 at 0", "damped Lambda", data.Lambda, damped.inverse(), data.Lambda.norm(),
                    kExactSolve));
  // away from it: sigma_min = sqrt of J M^-1 J^T's smallest eigenvalue
  const Eigen::VectorXd q1 = Eigen::VectorXd::LinSpaced(model.n(), 0.3, 1.1);
  eldyn::task_space_dynamics(model, data, q1, qd, task);
  const Eigen::VectorXd eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(explicit_inverse_inertia(model, q1, task))
          .eigenvalues();
  EXPECT_NEAR(data.smallest_singular_value, std::sqrt(eig(0)), 1e-10 * std::sqrt(eig(5)));
  EXPECT_GT(data.smallest_singular_value, 1e-3);
}

TEST(TaskSpace, RefusesBadTasks) {
  const eldyn::Model model = bundled("panda.urdf");
  eldyn::Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.n(), 0.4);
  const int frame = eldyn::tip_frames(model)[0];
  auto message = [&](const TaskFrame& task) {
    try {
      eldyn::task_space_inertia(model, data, q, task);
    } catch (const eldyn::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({99, TaskRows::all, ReferenceFrame::local, 0}).find("frame"), 0u);
  EXPECT_NE(message({frame, TaskRows::all, ReferenceFrame::local, -1}).find("damping"),
            std::string::npos);
  const int on_root = model.frame_index(model.root_name());
  EXPECT_NE(message({on_root, TaskRows::all, ReferenceFrame::local, 0}).find("fixed root"),
            std::string::npos);
  EXPECT_THROW(eldyn::task_rows_from_string("rotation"), eldyn::ArgumentError);
  EXPECT_EQ(eldyn::task_rows_from_string("position"), TaskRows::position);
}

}  // namespace
