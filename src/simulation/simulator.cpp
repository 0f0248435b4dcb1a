// The simulation loop: steps, samples, limits (simulation/simulator.hpp).
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/simulation/simulator.hpp>
#include <sstream>

#include "closed_loop.hpp"

namespace eldyn::simulation {

const char* to_string(Integrator integrator) {
  switch (integrator) {
    case Integrator::rk4:
      return "rk4";
    case Integrator::semi_implicit_euler:
      return "euler";
    case Integrator::rk45:
      return "rk45";
  }
  return "?";
}

Integrator parse_integrator(const std::string& name) {
  for (Integrator i : {Integrator::rk4, Integrator::semi_implicit_euler, Integrator::rk45})
    if (name == to_string(i)) return i;
  throw ArgumentError("integrator: unknown integrator '" + name + "' (valid: rk4, euler, rk45)");
}

const char* to_string(LimitMode mode) {
  switch (mode) {
    case LimitMode::ignore:
      return "ignore";
    case LimitMode::clamp:
      return "clamp";
    case LimitMode::stop:
      return "stop";
  }
  return "?";
}

LimitMode parse_limit_mode(const std::string& name) {
  for (LimitMode m : {LimitMode::ignore, LimitMode::clamp, LimitMode::stop})
    if (name == to_string(m)) return m;
  throw ArgumentError("limits: unknown mode '" + name + "' (valid: ignore, clamp, stop)");
}

namespace {

// Throws ArgumentError unless value is finite and > 0 (or >= 0).
void check_positive(const char* name, double value, bool zero_allowed = false) {
  if (std::isfinite(value) && (value > 0 || (zero_allowed && value == 0))) return;
  std::ostringstream s;
  s << name << " = " << value << ": must be a finite number " << (zero_allowed ? ">= 0" : "> 0");
  throw ArgumentError(s.str());
}

void check_options(const Options& o) {
  check_positive("duration", o.duration, true);
  check_positive("dt", o.dt);
  check_positive("rtol", o.rtol);
  check_positive("atol", o.atol);
  if (!(o.max_step > 0)) throw ArgumentError("max_step: must be > 0");
  check_positive("friction velocity scale", o.coulomb.velocity_scale);
  check_positive("Stribeck velocity", o.coulomb.stribeck_velocity);
  check_positive("Stribeck ratio", o.coulomb.stribeck_ratio);
}

}  // namespace

struct Simulator::Impl {
  Impl(const Model& plant, const Options& o, control::Controller* c, const control::Trajectory* tr)
      : options(o),
        loop(plant, o, c, tr),
        fixed(loop.n(), loop.size()),
        rk45(loop.size(), o.rtol, o.atol),
        x(Eigen::VectorXd::Zero(loop.size())),
        x_sample(x),
        xdot(x) {
    const int n = loop.n();
    for (Eigen::VectorXd* v : {&sample.q, &sample.qd, &sample.tau, &sample.tau_f, &sample.tau_ext})
      v->setZero(n);
    sample.reference = control::Reference(n);
  }

  Report run(const VectorRef& q0, const VectorRef& qd0, const Observer& observer);
  void run_fixed_step(Report& report, const Observer& observer);
  void run_adaptive(Report& report, const Observer& observer);
  // the sample at (t, xs): reference, tau, tau_f, energies, V
  void emit(double t, const Eigen::VectorXd& xs, Report& report, const Observer& observer);
  // after a step to (t, x): clamp or stop at the position limits; true when it must stop
  bool enforce_limits(double t, Eigen::VectorXd& xs, Report& report, bool count);
  void check_finite(double t, const Eigen::VectorXd& xs) const;
  // z, the tail of x, from the controller, and back into it
  void load_controller_state(Eigen::VectorXd& xs) const {
    if (const int m = loop.controller_states()) loop.controller()->get_state(xs.tail(m));
  }
  void store_controller_state(const Eigen::VectorXd& xs) {
    if (const int m = loop.controller_states()) loop.controller()->set_state(xs.tail(m));
  }

  Options options;
  detail::ClosedLoop loop;
  detail::FixedStepBuffers fixed;
  detail::DormandPrince rk45;
  Eigen::VectorXd x, x_sample, xdot;
  Sample sample;
  Report step_report;  // step()'s: whether a limit stopped it
};

Simulator::Simulator(const Model& plant, const Options& options, control::Controller* controller,
                     const control::Trajectory* trajectory)
    : options_(options) {
  check_options(options);
  if (controller && controller->n() != plant.n())
    throw ArgumentError("controller: drives " + std::to_string(controller->n()) +
                        " joints, the plant has " + std::to_string(plant.n()));
  if (trajectory && trajectory->n() != plant.n())
    throw ArgumentError("trajectory: has " + std::to_string(trajectory->n()) +
                        " joints, the plant has " + std::to_string(plant.n()));
  impl_ = std::make_unique<Impl>(plant, options, controller, trajectory);
}

Simulator::~Simulator() = default;

Report Simulator::run(const VectorRef& q0, const VectorRef& qd0, const Observer& observer) {
  return impl_->run(q0, qd0, observer);
}

bool Simulator::step(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd) {
  Impl& s = *impl_;
  const int n = s.loop.n();
  if (options_.integrator == Integrator::rk45)
    throw ArgumentError("step: rk45 chooses its own steps (use run, or rk4 / euler)");
  check_vector("q", q, n);
  check_vector("qd", qd, n);
  // x = (q, qd, 0, z), one step, limits; back into q, qd and the controller's z
  s.x.head(n) = q;
  s.x.segment(n, n) = qd;
  s.x[2 * n] = 0;
  s.load_controller_state(s.x);
  if (options_.integrator == Integrator::rk4)
    detail::rk4_step(s.loop, t, options_.dt, s.x, s.fixed);
  else
    detail::semi_implicit_euler_step(s.loop, t, options_.dt, s.x, s.fixed);
  s.check_finite(t + options_.dt, s.x);
  s.step_report.stopped = false;
  s.enforce_limits(t + options_.dt, s.x, s.step_report, false);
  q = s.x.head(n);
  qd = s.x.segment(n, n);
  s.store_controller_state(s.x);
  return !s.step_report.stopped;
}

Report Simulator::Impl::run(const VectorRef& q0, const VectorRef& qd0, const Observer& observer) {
  const int n = loop.n();
  check_vector("q0", q0, n);
  check_vector("qd0", qd0, n);
  Report report;
  report.saturated.assign(static_cast<size_t>(n), 0);
  report.limit_hits.assign(static_cast<size_t>(n), 0);
  // x = (q0, qd0, W = 0, z = the controller's state now)
  x.head(n) = q0;
  x.segment(n, n) = qd0;
  x[2 * n] = 0;
  load_controller_state(x);
  loop.reset_counts();
  if (options.integrator == Integrator::rk45)
    run_adaptive(report, observer);
  else
    run_fixed_step(report, observer);
  // the controller keeps the state of the run's end
  store_controller_state(x);
  report.evaluations = loop.evaluations();
  for (int i = 0; i < n; ++i)
    report.saturated[static_cast<size_t>(i)] = loop.saturation_counts()[static_cast<size_t>(i)];
  return report;
}

void Simulator::Impl::check_finite(double t, const Eigen::VectorXd& xs) const {
  if (xs.allFinite()) return;
  std::ostringstream s;
  s << "simulation: the state is not finite at t = " << t
    << " s (the step is too large for these dynamics, or the torques too)";
  throw NumericalError(s.str());
}

void Simulator::Impl::emit(double t, const Eigen::VectorXd& xs, Report& report,
                           const Observer& observer) {
  ++report.samples;
  if (!observer) return;
  const int n = loop.n();
  // tau, tau_f and the reference at (t, xs) (not an evaluation of the dynamics)
  loop.forces(t, xs, false);
  sample.t = t;
  sample.q = xs.head(n);
  sample.qd = xs.segment(n, n);
  sample.reference.q = loop.reference().q;
  sample.reference.qd = loop.reference().qd;
  sample.reference.qdd = loop.reference().qdd;
  sample.reference.t = t;
  sample.tau = loop.tau();
  sample.tau_f = loop.tau_f();
  sample.tau_ext = loop.external();
  // K = 1/2 qd^T M qd, P(q), E = K + P, W
  Data& data = loop.data();
  recursive::mass_matrix(loop.plant(), data, sample.q);
  data.tmp_n.noalias() = data.M * sample.qd;
  sample.kinetic_energy = 0.5 * sample.qd.dot(data.tmp_n);
  sample.potential_energy = lagrange::potential_energy(loop.plant(), data, sample.q);
  sample.energy = sample.kinetic_energy + sample.potential_energy;
  sample.work = xs[2 * n];
  sample.lyapunov = loop.controller()
                        ? loop.controller()->lyapunov(sample.reference, sample.q, sample.qd)
                        : std::numeric_limits<double>::quiet_NaN();
  observer(sample);
}

bool Simulator::Impl::enforce_limits(double t, Eigen::VectorXd& xs, Report& report, bool count) {
  if (options.position_limits == LimitMode::ignore) return false;
  const int n = loop.n();
  bool hit = false;
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = loop.plant().coordinate_joint(i).limits;
    if (!lim.has_position) continue;
    double& q = xs[i];
    double& qd = xs[n + i];
    const bool below = q<lim.lower, above = q> lim.upper;
    if (!below && !above) continue;
    if (options.position_limits == LimitMode::stop) {
      std::ostringstream s;
      s << "joint '" << loop.plant().coordinate_joint(i).joint_name << "' reached its "
        << (below ? "lower" : "upper") << " position limit " << (below ? lim.lower : lim.upper)
        << " at t = " << t << " s (q = " << q << ")";
      report.stopped = true;
      report.message = s.str();
      return true;
    }
    // clamp: q to the limit, the velocity into it to zero (a perfectly inelastic stop)
    q = below ? lim.lower : lim.upper;
    if ((below && qd < 0) || (above && qd > 0)) qd = 0;
    if (count) ++report.limit_hits[static_cast<size_t>(i)];
    hit = true;
  }
  return hit;
}

void Simulator::Impl::run_fixed_step(Report& report, const Observer& observer) {
  const double h = options.dt, T = options.duration;
  // N steps of h, the last one shortened to end at T
  const long steps = static_cast<long>(std::ceil(T / h - 1e-9));
  emit(0, x, report, observer);
  double t = 0;
  for (long k = 0; k < steps; ++k) {
    // steps of exactly h at t = k h (as step() takes them), the last one to T
    const bool last = k + 1 == steps;
    const double t_next = last ? T : static_cast<double>(k + 1) * h;
    const double h_k = last ? T - t : h;
    if (options.integrator == Integrator::rk4)
      detail::rk4_step(loop, t, h_k, x, fixed);
    else
      detail::semi_implicit_euler_step(loop, t, h_k, x, fixed);
    t = t_next;
    ++report.steps;
    check_finite(t, x);
    enforce_limits(t, x, report, true);
    emit(t, x, report, observer);
    if (report.stopped) break;
  }
  report.t_end = t;
}

void Simulator::Impl::run_adaptive(Report& report, const Observer& observer) {
  const double T = options.duration, dt = options.dt;
  const long samples = static_cast<long>(std::ceil(T / dt - 1e-9));
  emit(0, x, report, observer);
  long next_sample = 1;
  double t = 0;
  rk45.restart(loop, t, x);
  double h = T > 0 ? rk45.initial_step(loop, t, x, std::min(options.max_step, T)) : 0;
  while (t < T && !report.stopped) {
    h = std::min({h, T - t, options.max_step});
    if (h <= 1e-14 * std::max(1.0, std::abs(t))) {
      std::ostringstream s;
      s << "simulation: the rk45 step fell to " << h << " s at t = " << t
        << " s (the dynamics are too stiff for rtol = " << options.rtol << ")";
      throw NumericalError(s.str());
    }
    double h_next = h;
    if (!rk45.try_step(loop, t, h, x, h_next)) {
      ++report.rejected_steps;
      h = h_next;
      continue;
    }
    const double t_new = T - t - h <= 1e-12 * T ? T : t + h;
    ++report.steps;
    // the samples in (t, t_new] from the dense output (clamped to the limits in clamp mode)
    for (; next_sample <= samples; ++next_sample) {
      const double ts = std::min(static_cast<double>(next_sample) * dt, T);
      if (ts > t_new) break;
      rk45.interpolate((ts - t) / h, x_sample);
      check_finite(ts, x_sample);
      if (enforce_limits(ts, x_sample, report, false) && report.stopped) {
        emit(ts, x_sample, report, observer);
        report.t_end = ts;
        x = x_sample;  // the state at the stop
        return;
      }
      emit(ts, x_sample, report, observer);
    }
    rk45.advance(x);
    t = t_new;
    check_finite(t, x);
    // a clamp changes the state: the next step starts from a fresh derivative
    if (enforce_limits(t, x, report, true)) {
      if (report.stopped) break;
      rk45.restart(loop, t, x);
    }
    h = h_next;
  }
  report.t_end = t;
}

}  // namespace eldyn::simulation
