// eldyn's benchmark executable, linked against the library as the README builds it
// (bench_eldyn: the kernel variant the dispatch chooses, or the one ELDYN_ISA forces) or
// against the same library with its kernels built for this machine only (bench_eldyn_native,
// -march=native). Generates the shared random states and writes the reference results
// (bench/common.hpp), checks itself against the textbook (Euler-Lagrange) path, then times:
//   rnea             eldyn::rnea(q, qd, qdd)          -> data.tau
//   crba             eldyn::crba(q)                   -> data.M (full, symmetric)
//   gravity          eldyn::recursive::gravity(q)                -> data.g
//   coriolis_forces  eldyn::recursive::coriolis_forces(q, qd)    -> data.Cqd = C(q, qd) qd
//   coriolis_matrix  eldyn::recursive::coriolis_matrix(q, qd)    -> data.C (n x n)
//   christoffel      eldyn::recursive::christoffel(q)            -> data.christoffel (n x n x n)
//   aba              eldyn::aba(q, qd, tau)           -> data.qdd
//   minv             eldyn::recursive::mass_matrix_inverse(q)    -> data.Minv (full)
//   jacobians        eldyn::recursive::jacobians(q)              -> data.J: the 6 x n joint axes in
//                    the root frame, from which every link's Jacobian is a column selection
//   regressor        eldyn::recursive::inverse_dynamics_regressor(q, qd, qdd) -> data.Y (n x 15 n:
//                    10 inertial columns per body, then rotor and friction)
//   slotine_li_regressor  the Slotine-Li regressor at qd_r = qd, qdd_r = qdd -> data.Y
//   rnea_derivatives eldyn::recursive::inverse_dynamics_derivatives(q, qd, qdd) -> data.dtau_dq,
//                    dtau_dqd, M, tau
//   aba_derivatives  eldyn::recursive::forward_dynamics_derivatives(q, qd, tau) -> data.dqdd_dq,
//                    dqdd_dqd, Minv, qdd
//   rnea_derivatives_fd, aba_derivatives_fd  the user's alternative: dtau/dq, dtau/dqd (dqdd/...)
//                    by central differences of eldyn's RNEA (ABA), 4 n calls, h = 1e-6
//   task_space_inertia   eldyn::task_space_inertia(q, first tip frame, 6 rows) -> data.Lambda
//   task_space_dynamics  eldyn::task_space_dynamics(q, qd, the same task) -> Lambda, mu, Jbar,
//                    N, Jbar^T g, ...
//   coriolis_transpose_forces  eldyn::recursive::coriolis_transpose_forces(q, qd) -> C^T qd
//   momentum_observer    control::MomentumObserver::update(q, qd, tau, 1 ms): one period of
//                    the observer (p = M qd, C^T qd, g, friction, the integral)
//   rk4_step         simulation::Simulator::step from (q, qd): one classic RK4 step of 1 ms of
//                    the unactuated arm (4 ABA), no friction, no limits, no saturation
//   rk4_ct_step      the same step with computed-torque control (kp = 100, kd = 20) tracking a
//                    quintic (4 RNEA + 4 ABA + 4 trajectory evaluations): a 1 kHz control loop's
//                    simulated plant and controller
#include <cstdint>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/urdf.hpp>
#include <memory>
#include <random>

#include "common.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// The simulation ops' options: 1 ms steps of RK4 on the bare dynamics.
eldyn::simulation::Options rk4_options() {
  eldyn::simulation::Options o;
  o.integrator = eldyn::simulation::Integrator::rk4;
  o.dt = 1e-3;
  o.friction = false;
  o.saturate_torque = false;
  return o;
}

struct Ctx {
  bench::RobotSpec spec;
  eldyn::Model model;
  eldyn::Data data;
  bench::Reference ref;
  std::unique_ptr<eldyn::simulation::Simulator> free_fall, controlled;
  std::unique_ptr<eldyn::control::ComputedTorque> controller;
  std::unique_ptr<eldyn::control::Quintic> path;
  Eigen::VectorXd q, qd;    // the simulation ops' state
  Eigen::MatrixXd Dq, Dqd;  // the finite-difference ops' outputs
  eldyn::TaskFrame task;    // the task-space ops' task: the first tip frame, 6 rows
  std::unique_ptr<eldyn::control::MomentumObserver> observer;  // the observer op's
  Ctx(const bench::RobotSpec& s, eldyn::Model m) : spec(s), model(std::move(m)), data(model) {}
};

// c.Dq, c.Dqd: the derivatives of RNEA(q, qd, u) (or ABA(q, qd, u)) by central differences,
// h = 1e-6, as a user without analytical derivatives computes them
void central_differences(Ctx& c, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& u, bool forward) {
  const double h = 1e-6;
  const Eigen::VectorXd& out = forward ? c.data.qdd : c.data.tau;
  const auto f = [&](const Eigen::VectorXd& qx, const Eigen::VectorXd& qdx) {
    if (forward) {
      eldyn::aba(c.model, c.data, qx, qdx, u);
    } else {
      eldyn::rnea(c.model, c.data, qx, qdx, u);
    }
  };
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    c.q = q;
    c.qd = qd;
    c.q[k] += h;
    f(c.q, qd);
    c.Dq.col(k) = out;
    c.q[k] -= 2 * h;
    f(c.q, qd);
    c.Dq.col(k) = (c.Dq.col(k) - out) / (2 * h);
    c.qd[k] += h;
    f(q, c.qd);
    c.Dqd.col(k) = out;
    c.qd[k] -= 2 * h;
    f(q, c.qd);
    c.Dqd.col(k) = (c.Dqd.col(k) - out) / (2 * h);
  }
}

// Uniform in [a, b) from the top 53 bits: the same numbers on every platform.
double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::vector<bench::State> make_states(const eldyn::Model& model, const std::string& robot) {
  std::uint64_t seed = 1469598103934665603ull;  // FNV-1a of the robot name: fixed seeds
  for (char ch : robot) seed = (seed ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  std::mt19937_64 rng(seed);
  const int n = model.n();
  std::vector<bench::State> states;
  for (int s = 0; s < bench::kStates; ++s) {
    bench::State st{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (int i = 0; i < n; ++i) {
      const eldyn::JointLimits& L = model.body(i).limits;
      const bool limited = L.has_position && std::isfinite(L.lower) && std::isfinite(L.upper);
      st.q(i) = limited ? uniform(rng, L.lower, L.upper) : uniform(rng, -kPi, kPi);
    }
    for (int i = 0; i < n; ++i) st.qd(i) = uniform(rng, -1, 1);
    for (int i = 0; i < n; ++i) st.qdd(i) = uniform(rng, -1, 1);
    for (int i = 0; i < n; ++i) st.tau(i) = uniform(rng, -1, 1);
    states.push_back(std::move(st));
  }
  return states;
}

Eigen::MatrixXd christoffel_flat(const std::vector<Eigen::MatrixXd>& c) {
  const Eigen::Index n = static_cast<Eigen::Index>(c.size());
  Eigen::MatrixXd out(n * n, n);
  for (Eigen::Index k = 0; k < n; ++k) out.col(k) = c[k].reshaped();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Options opt = bench::parse_options(argc, argv);
  bench::Checker check(opt.library);
  std::vector<std::unique_ptr<Ctx>> ctxs;
  for (const bench::RobotSpec& spec : bench::robots()) {
    eldyn::UrdfOptions uo;
    uo.root = spec.root;
    if (!spec.tip.empty()) uo.tips = {spec.tip};
    uo.gravity = Eigen::Vector3d(0, 0, -9.81);
    auto ctx = std::make_unique<Ctx>(spec, eldyn::load_urdf(bench::model_path(spec), uo));
    const eldyn::Model& model = ctx->model;
    eldyn::Data& data = ctx->data;
    for (const eldyn::Body& b : model.bodies())
      if (!b.friction.is_zero() || b.rotor_inertia != 0)
        throw std::runtime_error(spec.name + ": body " + b.name + " has friction or rotor inertia");

    bench::Reference& ref = ctx->ref;
    ref.robot = spec.name;
    ref.joints = model.joint_names();
    ref.states = make_states(model, spec.name);

    // Reference results at state 0 (recursive path), checked against the textbook path.
    const bench::State& s = ref.states[0];
    eldyn::Data lag(model);
    eldyn::rnea(model, data, s.q, s.qd, s.qdd);
    ref.values["rnea"] = data.tau;
    eldyn::lagrange::inverse_dynamics(model, lag, s.q, s.qd, s.qdd);
    check.add(spec.name, "rnea", data.tau, lag.tau, "vs lagrange::inverse_dynamics");
    eldyn::recursive::inverse_dynamics_regressor(model, data, s.q, s.qd, s.qdd);
    check.add(spec.name, "regressor", data.Y * eldyn::parameters(model), lag.tau,
              "Y pi vs lagrange::inverse_dynamics");
    eldyn::crba(model, data, s.q);
    ref.values["crba"] = data.M;
    check.add(spec.name, "crba", data.M, lag.M, "vs lagrange M");
    eldyn::recursive::gravity(model, data, s.q);
    ref.values["gravity"] = data.g;
    check.add(spec.name, "gravity", data.g, lag.g, "vs lagrange g");
    eldyn::recursive::coriolis_forces(model, data, s.q, s.qd);
    ref.values["coriolis_forces"] = data.Cqd;
    check.add(spec.name, "coriolis_forces", data.Cqd, lag.C * s.qd, "vs lagrange C qd");
    eldyn::recursive::coriolis_matrix(model, data, s.q, s.qd);
    ref.values["coriolis_matrix"] = data.C;
    check.add(spec.name, "coriolis_matrix", data.C, lag.C, "vs lagrange C");
    eldyn::recursive::christoffel(model, data, s.q);
    check.add(spec.name, "christoffel", christoffel_flat(data.christoffel),
              christoffel_flat(lag.christoffel), "vs lagrange c_ijk");
    eldyn::aba(model, data, s.q, s.qd, s.tau);
    ref.values["aba"] = data.qdd;
    eldyn::lagrange::forward_dynamics(model, lag, s.q, s.qd, s.tau);
    check.add(spec.name, "aba", data.qdd, lag.qdd, "vs lagrange::forward_dynamics");
    eldyn::recursive::mass_matrix_inverse(model, data, s.q);
    ref.values["minv"] = data.Minv;
    check.add(spec.name, "minv", data.Minv, Eigen::MatrixXd(lag.M.inverse()),
              "vs inverse of lagrange M");
    // The derivatives: dtau/dqd = 2 C, and the analytical against the differences (h = 1e-6)
    eldyn::recursive::inverse_dynamics_derivatives(model, data, s.q, s.qd, s.qdd);
    check.add(spec.name, "rnea_derivatives", data.dtau_dqd, Eigen::MatrixXd(2 * lag.C),
              "dtau/dqd vs 2 lagrange C");
    ctx->Dq.resize(model.n(), model.n());
    ctx->Dqd.resize(model.n(), model.n());
    ctx->q.resize(model.n());
    ctx->qd.resize(model.n());
    central_differences(*ctx, s.q, s.qd, s.qdd, false);
    check.add(spec.name, "rnea_derivatives_fd", ctx->Dq, data.dtau_dq,
              "central differences vs analytical dtau/dq");
    eldyn::recursive::forward_dynamics_derivatives(model, data, s.q, s.qd, s.tau);
    const Eigen::MatrixXd dqdd_dq = data.dqdd_dq;
    central_differences(*ctx, s.q, s.qd, s.tau, true);
    check.add(spec.name, "aba_derivatives", dqdd_dq, ctx->Dq,
              "analytical dqdd/dq vs central differences");
    // The task space of the first tip frame: Lambda against (J M^-1 J^T)^-1 formed explicitly
    ctx->task.frame = eldyn::tip_frames(model)[0];
    eldyn::task_space_inertia(model, data, s.q, ctx->task);
    {
      eldyn::Matrix6X Jt(6, model.n());
      eldyn::frame_jacobian(model, data, s.q, ctx->task.frame, Jt);
      const Eigen::MatrixXd Lambda = (Jt * lag.M.inverse() * Jt.transpose()).inverse();
      check.add(spec.name, "task_space_inertia", data.Lambda, Lambda, "vs (J M^-1 J^T)^-1");
    }
    // The momentum observer, started at state 0 (its update: p, C^T qd, g, friction)
    ctx->observer = std::make_unique<eldyn::control::MomentumObserver>(
        model, Eigen::VectorXd::Constant(model.n(), 50.0));
    ctx->observer->reset(s.q, s.qd);
    // Link Jacobians [v; w] at each body origin (root axes) from data.J, and the tip frame's.
    eldyn::Matrix6X J(6, model.n()), Jk(6, model.n());
    double worst = 0, scale = 1e-12;
    for (int b = 0; b < model.n(); ++b) {
      eldyn::forward_kinematics(model, data, s.q);
      const Eigen::Vector3d origin = data.X_world[b].translation();
      eldyn::recursive::point_jacobian(model, data, s.q, b, origin, J);
      eldyn::frame_jacobian(model, data, s.q, model.frame_index(model.body(b).name), Jk);
      worst = std::max(worst, (J - Jk).cwiseAbs().maxCoeff());
      scale = std::max(scale, Jk.cwiseAbs().maxCoeff());
      ref.jac[model.body(b).name] = J;
    }
    if (!spec.tip.empty() && !ref.jac.count(spec.tip)) {
      eldyn::frame_jacobian(model, data, s.q, model.frame_index(spec.tip), Jk);
      ref.jac[spec.tip] = Jk;
    }
    check.add_rel(
        spec.name, "jacobians", worst / scale,
        "recursive::point_jacobian vs frame_jacobian, every body (max abs diff / max |J|)");
    // One RK4 step of 1 ms from state 0: (q, qd) after it, checked against 4 ABA by hand.
    const int n = model.n();
    ctx->free_fall = std::make_unique<eldyn::simulation::Simulator>(model, rk4_options());
    ctx->controller = std::make_unique<eldyn::control::ComputedTorque>(
        model, Eigen::VectorXd::Constant(n, 100), Eigen::VectorXd::Constant(n, 20));
    ctx->path = std::make_unique<eldyn::control::Quintic>(
        s.q, s.q + Eigen::VectorXd::Constant(n, 0.5), 2.0);
    ctx->controlled = std::make_unique<eldyn::simulation::Simulator>(
        model, rk4_options(), ctx->controller.get(), ctx->path.get());
    ctx->q = s.q;
    ctx->qd = s.qd;
    ctx->free_fall->step(0, ctx->q, ctx->qd);
    Eigen::VectorXd x_step(2 * n);
    x_step << ctx->q, ctx->qd;
    ref.values["rk4_step"] = x_step;
    {
      const double h = 1e-3;
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      auto f = [&](const Eigen::VectorXd& x) {
        eldyn::aba(model, lag, x.head(n), x.tail(n), zero);
        Eigen::VectorXd dx(2 * n);
        dx << x.tail(n), lag.qdd;
        return dx;
      };
      Eigen::VectorXd x0(2 * n);
      x0 << s.q, s.qd;
      const Eigen::VectorXd k1 = f(x0), k2 = f(x0 + h / 2 * k1), k3 = f(x0 + h / 2 * k2),
                            k4 = f(x0 + h * k3);
      const Eigen::VectorXd by_hand = x0 + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      check.add(spec.name, "rk4_step", x_step, by_hand, "vs RK4 written out on aba");
    }
    bench::write_reference(opt.out, ref);
    ctxs.push_back(std::move(ctx));
  }
  check.write(opt.out);

  std::vector<bench::Op> ops;
  for (const auto& up : ctxs) {
    Ctx* c = up.get();
    const std::string& r = c->spec.name;
    const auto& S = c->ref.states;
    ops.push_back(
        {r, "rnea", [c, &S](int i) { eldyn::rnea(c->model, c->data, S[i].q, S[i].qd, S[i].qdd); }});
    ops.push_back({r, "crba", [c, &S](int i) { eldyn::crba(c->model, c->data, S[i].q); }});
    ops.push_back(
        {r, "gravity", [c, &S](int i) { eldyn::recursive::gravity(c->model, c->data, S[i].q); }});
    ops.push_back({r, "coriolis_forces", [c, &S](int i) {
                     eldyn::recursive::coriolis_forces(c->model, c->data, S[i].q, S[i].qd);
                   }});
    ops.push_back({r, "coriolis_matrix", [c, &S](int i) {
                     eldyn::recursive::coriolis_matrix(c->model, c->data, S[i].q, S[i].qd);
                   }});
    ops.push_back({r, "christoffel",
                   [c, &S](int i) { eldyn::recursive::christoffel(c->model, c->data, S[i].q); }});
    ops.push_back(
        {r, "aba", [c, &S](int i) { eldyn::aba(c->model, c->data, S[i].q, S[i].qd, S[i].tau); }});
    ops.push_back({r, "minv", [c, &S](int i) {
                     eldyn::recursive::mass_matrix_inverse(c->model, c->data, S[i].q);
                   }});
    ops.push_back({r, "jacobians",
                   [c, &S](int i) { eldyn::recursive::jacobians(c->model, c->data, S[i].q); }});
    ops.push_back({r, "regressor", [c, &S](int i) {
                     eldyn::recursive::inverse_dynamics_regressor(c->model, c->data, S[i].q,
                                                                  S[i].qd, S[i].qdd);
                   }});
    ops.push_back({r, "slotine_li_regressor", [c, &S](int i) {
                     eldyn::recursive::slotine_li_regressor(c->model, c->data, S[i].q, S[i].qd,
                                                            S[i].qd, S[i].qdd);
                   }});
    ops.push_back({r, "rnea_derivatives", [c, &S](int i) {
                     eldyn::recursive::inverse_dynamics_derivatives(c->model, c->data, S[i].q,
                                                                    S[i].qd, S[i].qdd);
                   }});
    ops.push_back({r, "aba_derivatives", [c, &S](int i) {
                     eldyn::recursive::forward_dynamics_derivatives(c->model, c->data, S[i].q,
                                                                    S[i].qd, S[i].tau);
                   }});
    ops.push_back({r, "rnea_derivatives_fd",
                   [c, &S](int i) { central_differences(*c, S[i].q, S[i].qd, S[i].qdd, false); }});
    ops.push_back({r, "aba_derivatives_fd",
                   [c, &S](int i) { central_differences(*c, S[i].q, S[i].qd, S[i].tau, true); }});
    ops.push_back({r, "task_space_inertia", [c, &S](int i) {
                     eldyn::task_space_inertia(c->model, c->data, S[i].q, c->task);
                   }});
    ops.push_back({r, "task_space_dynamics", [c, &S](int i) {
                     eldyn::task_space_dynamics(c->model, c->data, S[i].q, S[i].qd, c->task);
                   }});
    ops.push_back({r, "coriolis_transpose_forces", [c, &S](int i) {
                     eldyn::recursive::coriolis_transpose_forces(c->model, c->data, S[i].q,
                                                                 S[i].qd);
                   }});
    ops.push_back({r, "momentum_observer", [c, &S](int i) {
                     c->observer->update(S[i].q, S[i].qd, S[i].tau, 1e-3);
                   }});
    ops.push_back({r, "rk4_step", [c, &S](int i) {
                     c->q = S[i].q;
                     c->qd = S[i].qd;
                     c->free_fall->step(0, c->q, c->qd);
                   }});
    ops.push_back({r, "rk4_ct_step", [c, &S](int i) {
                     c->q = S[i].q;
                     c->qd = S[i].qd;
                     c->controlled->step(0.5, c->q, c->qd);
                   }});
  }
  benchmark::AddCustomContext("kernel_variant", eldyn::kernel_variant());
  return bench::run(argc, argv, opt, opt.library, ops);
}
