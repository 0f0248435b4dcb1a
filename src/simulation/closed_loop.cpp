// The closed-loop dynamics x' = f(t, x) (closed_loop.hpp).
#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/lagrange/dynamics.hpp>
#include <eldyn/recursive/aba.hpp>
#include <sstream>
#include <string>

namespace eldyn::simulation::detail {
namespace {

// The plant without its friction, which the simulation applies with its own law.
Model frictionless(const Model& plant) {
  std::vector<Body> bodies = plant.bodies();
  for (Body& b : bodies) b.friction = Friction{};
  return plant.with_bodies(std::move(bodies));
}

}  // namespace

ClosedLoop::ClosedLoop(const Model& plant, const Options& options, control::Controller* controller,
                       const control::Trajectory* trajectory)
    : n_(plant.n()),
      m_(controller ? controller->state_size() : 0),
      plant_(frictionless(plant)),
      data_(plant_),
      options_(options),
      controller_(controller),
      trajectory_(trajectory),
      reference_(plant.n()),
      tau_(Eigen::VectorXd::Zero(n_)),
      tau_f_(Eigen::VectorXd::Zero(n_)),
      net_(Eigen::VectorXd::Zero(n_)),
      external_(Eigen::VectorXd::Zero(n_)),
      saturated_(static_cast<size_t>(n_), 0),
      saturation_counts_(static_cast<size_t>(n_), 0) {
  check_wrenches(plant, options.wrenches);
  for (size_t k = 0; k < options.timed_wrenches.size(); ++k) {
    const TimedWrench& w = options.timed_wrenches[k];
    check_wrenches(plant, {&w.wrench, 1});
    if (!(w.t0 <= w.t1) || std::isnan(w.t0))
      throw ArgumentError("timed_wrenches[" + std::to_string(k) +
                          "]: t0 = " + std::to_string(w.t0) +
                          " s must not be after t1 = " + std::to_string(w.t1) + " s");
  }
  active_.reserve(options.wrenches.size() + options.timed_wrenches.size());
  effort_.resize(n_);
  for (int i = 0; i < n_; ++i) effort_[i] = plant.coordinate_joint(i).limits.effort;
  // each body's joint friction, at its rate gain qd_coordinate (mimic joints: G's entries)
  for (int j = 0; j < plant.num_bodies(); ++j) {
    const Coupling* c = plant.coupling();
    const size_t s = static_cast<size_t>(j);
    friction_.push_back({options.friction ? plant.body(j).friction : Friction{},
                         c ? c->coordinate[s] : j, c ? c->gain[s] : 1.0});
  }
}

void ClosedLoop::derivative(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
  forces(t, x);
  // qdd = ABA(q, qd, tau - tau_f);  W' = qd^T (tau - tau_f)
  const auto q = x.head(n_);
  const auto qd = x.segment(n_, n_);
  recursive::forward_dynamics(plant_, data_, q, qd, net_, active_);
  xdot.head(n_) = qd;
  xdot.segment(n_, n_) = data_.qdd;
  xdot[2 * n_] = qd.dot(net_) + qd.dot(external_);
  // z' of the controller's law, at the state forces() gave it
  if (m_) controller_->state_derivative(xdot.tail(m_));
}

void ClosedLoop::forces(double t, const Eigen::VectorXd& x, bool count) {
  if (count) ++evaluations_;
  // a stage that is not finite: the step diverged (named here, not as the controller's q)
  if (!x.allFinite()) [[unlikely]] {
    std::ostringstream s;
    s << "simulation: the state is not finite at t = " << t
      << " s (the step is too large for these dynamics or gains)";
    throw NumericalError(s.str());
  }
  const auto q = x.head(n_);
  const auto qd = x.segment(n_, n_);
  // the reference at t (without a trajectory: the state itself, at rest)
  if (trajectory_) {
    trajectory_->evaluate(t, reference_);
  } else {
    reference_.q = q;
    reference_.qd = qd;
    reference_.qdd.setZero();
  }
  reference_.t = t;
  // tau = controller(ref, q, qd) at its state z, clipped to |tau_i| <= effort_i
  if (controller_) {
    if (m_) controller_->set_state(x.tail(m_));
    controller_->torque(reference_, q, qd, tau_);
  } else
    tau_.setZero();
  for (int i = 0; i < n_; ++i) {
    const bool clip = options_.saturate_torque && std::abs(tau_[i]) > effort_[i];
    saturated_[static_cast<size_t>(i)] = clip;
    if (count) saturation_counts_[static_cast<size_t>(i)] += clip;
    if (clip) tau_[i] = std::copysign(effort_[i], tau_[i]);
  }
  // tau_f(qd) with the regularized Coulomb term: tau_f,i = sum_j G_ji f_j(G_ji qd_i)
  tau_f_.setZero();
  for (const JointFriction& f : friction_)
    tau_f_[f.coordinate] +=
        f.gain * friction_torque(f.law, f.gain * qd[f.coordinate], options_.coulomb);
  net_ = tau_ - tau_f_;
  // the wrenches acting at t, and their J^T F (for the work and the symplectic Euler step)
  active_.assign(options_.wrenches.begin(), options_.wrenches.end());
  for (const TimedWrench& w : options_.timed_wrenches)
    if (w.t0 <= t && t < w.t1) active_.push_back(w.wrench);
  if (active_.empty())
    external_.setZero();
  else
    lagrange::generalized_forces(plant_, data_, q, active_, external_);
}

void ClosedLoop::reset_counts() {
  evaluations_ = 0;
  std::fill(saturation_counts_.begin(), saturation_counts_.end(), 0);
}

FixedStepBuffers::FixedStepBuffers(int n, int size)
    : k1(Eigen::VectorXd::Zero(size)),
      k2(k1),
      k3(k1),
      k4(k1),
      x_stage(k1),
      p(Eigen::VectorXd::Zero(n)),
      force(p),
      v(p),
      v_next(p),
      rhs(p),
      llt(n) {}

}  // namespace eldyn::simulation::detail
