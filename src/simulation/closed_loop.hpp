// The closed loop as an ODE x' = f(t, x) on x = (q, qd, W, z), 2n + 1 + m entries (z: the
// controller's own state, m = Controller::state_size(), 0 for a static law), and the
// integrators' steps on it (private to the library; simulation/simulator.hpp is the API).
#pragma once

#include <Eigen/Cholesky>
#include <eldyn/simulation/simulator.hpp>
#include <vector>

namespace eldyn::simulation::detail {

/// x' = (qd, qdd, qd^T (tau - tau_f + J^T F), z'), qdd from ABA on the frictionless plant at
/// tau - tau_f with the wrenches F, z' the controller's (its state set from x before its torque).
class ClosedLoop {
 public:
  ClosedLoop(const Model& plant, const Options& options, control::Controller* controller,
             const control::Trajectory* trajectory);

  int n() const { return n_; }
  /// 2n + 1 + m
  int size() const { return 2 * n_ + 1 + m_; }
  /// m: the size of the controller's state z, the tail of x
  int controller_states() const { return m_; }
  /// xdot = f(t, x); leaves the reference, tau, tau_f and saturated() of (t, x) behind.
  void derivative(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot);
  /// The non-conservative forces at (t, x): tau - tau_f into net(), J^T F into external()
  /// (and the reference, tau, tau_f, saturated() as derivative() leaves them).
  /// `count`: an evaluation of the dynamics (counted in evaluations() and saturation_counts());
  /// false for a sample's look at tau.
  void forces(double t, const Eigen::VectorXd& x, bool count = true);
  const Eigen::VectorXd& net() const { return net_; }
  const Eigen::VectorXd& external() const { return external_; }

  const Model& plant() const { return plant_; }
  Data& data() { return data_; }
  control::Controller* controller() const { return controller_; }
  const control::Reference& reference() const { return reference_; }
  const Eigen::VectorXd& tau() const { return tau_; }
  const Eigen::VectorXd& tau_f() const { return tau_f_; }
  /// per joint: the last derivative() clipped its torque (n)
  const std::vector<char>& saturated() const { return saturated_; }
  /// evaluations of the dynamics (counted forces()) since reset_counts()
  long evaluations() const { return evaluations_; }
  /// per joint: evaluations since reset_counts() that clipped its torque (n)
  const std::vector<long>& saturation_counts() const { return saturation_counts_; }
  void reset_counts();

 private:
  int n_, m_;
  Model plant_;  // the plant without friction: tau_f is applied here, with its regularization
  Data data_;
  // the plant's friction, per body: its law, the coordinate it follows and G's entry
  struct JointFriction {
    Friction law;
    int coordinate;
    double gain;
  };
  std::vector<JointFriction> friction_;  // (nb)
  Eigen::VectorXd effort_;               // |tau_i| limit, inf when none (n)
  Options options_;
  control::Controller* controller_;
  const control::Trajectory* trajectory_;
  control::Reference reference_;
  Eigen::VectorXd tau_, tau_f_, net_, external_;
  std::vector<ExternalWrench> active_;  // the wrenches acting at the last forces() (reserved)
  std::vector<char> saturated_;
  std::vector<long> saturation_counts_;
  long evaluations_ = 0;
};

/// The buffers of the fixed-step integrators: RK4's (size = 2n + 1 + m), symplectic Euler's (n).
struct FixedStepBuffers {
  FixedStepBuffers(int n, int size);
  Eigen::VectorXd k1, k2, k3, k4, x_stage;
  Eigen::VectorXd p, force, v, v_next, rhs;
  Eigen::LLT<Eigen::MatrixXd> llt;
};

/// One classic RK4 step of length h from (t, x); x is replaced by x(t + h).
void rk4_step(ClosedLoop& f, double t, double h, Eigen::VectorXd& x, FixedStepBuffers& b);

/// One step of the symplectic (semi-implicit) Euler method on the momentum p = M(q) qd
/// (Hairer, Lubich & Wanner, Geometric Numerical Integration, 2006, Thm. VI.3.3), with the
/// forces F = tau - tau_f + J^T F_ext at the old state:
///   p+ = p + h (C(q, v)^T v - g(q) + F),  v = M(q)^-1 p+   (implicit in v: fixed-point iteration)
///   q+ = q + h v,  qd+ = M(q+)^-1 p+,  W+ = W + h qd^T F,  z+ = z + h z'(old state)
/// (-C(q, v)^T v + g = dH/dq at fixed p). Throws NumericalError when the iteration does not
/// converge (h far too large).
void semi_implicit_euler_step(ClosedLoop& f, double t, double h, Eigen::VectorXd& x,
                              FixedStepBuffers& b);

/// Dormand-Prince RK5(4)7FM with error control and dense output (Dormand & Prince 1980;
/// Hairer, Norsett & Wanner, Solving ODE I, Sec. II.5-6).
class DormandPrince {
 public:
  DormandPrince(int size, double rtol, double atol);
  /// k1 = f(t, x) afresh (at the start, and after the state was changed by a limit clamp).
  void restart(ClosedLoop& f, double t, const Eigen::VectorXd& x);
  /// A first step for (t, x) (Hairer's initial-step heuristic); needs restart() first.
  double initial_step(ClosedLoop& f, double t, const Eigen::VectorXd& x, double h_max);
  /// Tries a step of h from (t, x). Accepted: returns true, x_new() holds x(t + h), the
  /// interpolant covers [t, t + h], and h_next the proposed next step. Rejected: returns false
  /// and h_next is the smaller step to retry.
  bool try_step(ClosedLoop& f, double t, double h, const Eigen::VectorXd& x, double& h_next);
  /// Accept x_new as the new state (FSAL: its derivative is the next k1).
  void advance(Eigen::VectorXd& x);
  const Eigen::VectorXd& x_new() const { return x_new_; }
  /// The 4th-order dense output at t + theta h of the last accepted step, theta in [0, 1].
  void interpolate(double theta, Eigen::VectorXd& out) const;

 private:
  double error_norm(const Eigen::VectorXd& x) const;
  double rtol_, atol_;
  bool last_rejected_ = false;
  Eigen::VectorXd k1_, k2_, k3_, k4_, k5_, k6_, k7_, x_stage_, x_new_, err_;
  Eigen::VectorXd r1_, r2_, r3_, r4_, r5_;  // the interpolant's coefficients
};

}  // namespace eldyn::simulation::detail
