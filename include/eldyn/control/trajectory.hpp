// Reference trajectories for the controllers: q_d(t) with its qd_d(t) and qdd_d(t).
#pragma once

#include <eldyn/control/controller.hpp>
#include <eldyn/export.hpp>

namespace eldyn::control {

class ELDYN_API Trajectory {
 public:
  Trajectory() = default;
  Trajectory(const Trajectory&) = delete;
  Trajectory& operator=(const Trajectory&) = delete;
  virtual ~Trajectory();
  virtual int n() const = 0;
  /// r = (q_d, qd_d, qdd_d) at time t >= 0, s. r's vectors must have n entries; allocates
  /// nothing.
  virtual void evaluate(double t, Reference& r) const = 0;
};

/// A set point: q_d = q_goal, qd_d = qdd_d = 0.
class ELDYN_API Setpoint final : public Trajectory {
 public:
  explicit Setpoint(const Eigen::VectorXd& q_goal);
  ~Setpoint() override;
  int n() const override { return static_cast<int>(q_goal_.size()); }
  void evaluate(double t, Reference& r) const override;

 private:
  Eigen::VectorXd q_goal_;
};

/// Point to point in tf seconds with zero velocity and acceleration at both ends, then holds:
///   q_d = q0 + (q_goal - q0) (10 u^3 - 15 u^4 + 6 u^5),  u = min(t / tf, 1).
class ELDYN_API Quintic final : public Trajectory {
 public:
  /// tf > 0, s.
  Quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q_goal, double tf);
  ~Quintic() override;
  int n() const override { return static_cast<int>(q0_.size()); }
  void evaluate(double t, Reference& r) const override;

 private:
  Eigen::VectorXd q0_, dq_;
  double tf_;
};

/// A sinusoid per joint about a centre: q_d = q_c + A sin(2 pi f t).
class ELDYN_API Sinusoid final : public Trajectory {
 public:
  /// amplitude A (n), rad or m; frequency f (n) >= 0, Hz.
  Sinusoid(const Eigen::VectorXd& centre, const Eigen::VectorXd& amplitude,
           const Eigen::VectorXd& frequency);
  ~Sinusoid() override;
  int n() const override { return static_cast<int>(centre_.size()); }
  void evaluate(double t, Reference& r) const override;

 private:
  Eigen::VectorXd centre_, amplitude_, omega_;
};

}  // namespace eldyn::control
