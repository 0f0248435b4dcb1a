#!/usr/bin/env python3
"""iLQR on the Panda: from a start to a goal configuration, at rest, in 1 s with minimal torque.

State x = (q, qd), control u = tau, N steps of dt by semi-implicit Euler (qd+ = qd + dt qdd,
q+ = q + dt qd+), cost sum_k 1/2 (r |u_k|^2 + w |qd_k|^2) + 1/2 (x_N - x_goal)' Q_f (x_N - x_goal)
(w small: without it the minimal-torque motion lets the arm fall and whip through the goal). The
Jacobians of the steps come from eldyn's analytical derivatives of forward dynamics
(eldyn.batch.aba_derivatives and eldyn.batch.minv, one call each per iteration over the N states
of the trajectory), or from central differences of eldyn.batch.aba (h = 1e-6, one call on the
6 n N perturbed states). The same algorithm as examples/ilqr/ilqr.cpp (docs/derivatives.md).
"""
import argparse
import json
import os
import sys
import time

import numpy as np

import eldyn

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
START = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]  # the Panda's "ready" pose, rad
GOAL = [0.8, -0.2, -0.5, -1.6, 0.4, 1.9, -0.3]         # rad, reached at rest

MU_MIN, MU_MAX, MU_FACTOR = 1e-6, 1e10, 2.0             # Levenberg-Marquardt schedule
ALPHAS = 0.5 ** np.arange(10)                           # line search: 1, 1/2, ..., 1/512


class Problem:
    """The model, the horizon, the weights and the start and goal states."""

    def __init__(self, model, start, goal, horizon=1.0, steps=100, r=1e-3, qf_position=1e6,
                 qf_velocity=1e5, w_velocity=3e-2, h=1e-6, threads=1):
        n = model.n
        self.model, self.n, self.N, self.dt = model, n, steps, horizon / steps
        self.r, self.h, self.threads = r, h, threads
        self.x0 = np.concatenate([start, np.zeros(n)])
        self.xg = np.concatenate([goal, np.zeros(n)])
        self.qf = np.concatenate([np.full(n, qf_position), np.full(n, qf_velocity)])
        self.w = np.concatenate([np.zeros(n), np.full(n, w_velocity)])  # running: on qd only


def step(p, x, u):
    """x+ = f(x, u): one semi-implicit Euler step of the forward dynamics (eldyn.aba)."""
    q, qd = x[:p.n], x[p.n:]
    qd_next = qd + p.dt * eldyn.aba(p.model, q, qd, u)
    return np.concatenate([q + p.dt * qd_next, qd_next])


def cost(p, X, U):
    """sum_k 1/2 (r |u_k|^2 + w |qd_k|^2) + 1/2 (x_N - x_goal)' Q_f (x_N - x_goal)."""
    E = X - p.xg
    return 0.5 * (p.r * np.sum(U * U) + np.sum(E[:-1] ** 2 * p.w) + E[-1] @ (p.qf * E[-1]))


def rollout(p, X, U, K, k, alpha):
    """The closed-loop forward pass u = U + alpha k + K (x - X): the new states and controls, or
    None when the step diverges (a state that is not finite or an M that is not positive
    definite)."""
    Xn, Un = np.empty_like(X), np.empty_like(U)
    Xn[0] = p.x0
    for i in range(p.N):
        Un[i] = U[i] + alpha * k[i] + K[i] @ (Xn[i] - X[i])
        if not np.all(np.isfinite(Un[i])):
            return None
        try:
            Xn[i + 1] = step(p, Xn[i], Un[i])
        except (eldyn.ArgumentError, eldyn.NumericalError):
            return None
    return Xn, Un


def discrete(p, DQ, DQD, MINV):
    """A = df/dx (N, 2n, 2n), B = df/du (N, 2n, n) of the Euler step from dqdd/dq, dqdd/dqd, Minv:
    dqd+/dq = dt Aq, dqd+/dqd = I + dt Av, dqd+/du = dt Minv, and dq+/d. = dt dqd+/d. (+ I on q)."""
    n, dt, N = p.n, p.dt, p.N
    A = np.zeros((N, 2 * n, 2 * n))
    A[:, n:, :n], A[:, n:, n:] = dt * DQ, np.eye(n) + dt * DQD
    A[:, :n, :] = dt * A[:, n:, :]
    A[:, :n, :n] += np.eye(n)
    B = np.concatenate([dt * dt * MINV, dt * MINV], axis=1)
    return A, B


def analytical(p, X, U):
    """The continuous derivatives at the N states, one batch call each: dqdd/dq, dqdd/dqd, Minv."""
    Q, QD = X[:-1, :p.n], X[:-1, p.n:]
    DQ, DQD = eldyn.batch.aba_derivatives(p.model, Q, QD, U, threads=p.threads)
    return DQ, DQD, eldyn.batch.minv(p.model, Q, threads=p.threads)


def differences(p, X, U):
    """The same by central differences of eldyn.batch.aba: the 6 n perturbed states of each of the
    N states (q, qd, tau +- h e_j) in one call."""
    n, N, h = p.n, p.N, p.h
    base = np.concatenate([X[:-1], U], axis=1)                # (N, 3n): q, qd, tau
    delta = np.concatenate([h * np.eye(3 * n), -h * np.eye(3 * n)])   # (6n, 3n)
    Z = (base[:, None, :] + delta[None]).reshape(-1, 3 * n)
    qdd = eldyn.batch.aba(p.model, Z[:, :n], Z[:, n:2 * n], Z[:, 2 * n:], threads=p.threads)
    qdd = qdd.reshape(N, 2, 3 * n, n)
    J = ((qdd[:, 0] - qdd[:, 1]) / (2 * h)).transpose(0, 2, 1)  # (N, n, 3n): dqdd/d(q, qd, tau)
    return J[:, :, :n], J[:, :, n:2 * n], J[:, :, 2 * n:]


def backward(p, X, U, A, B, mu):
    """The backward pass with mu on Q_uu: gains K, k and the expected decrease (d1, d2), or None
    when a Q_uu + mu I is not positive definite."""
    n, m = 2 * p.n, p.n
    K, k = np.empty((p.N, m, n)), np.empty((p.N, m))
    Vx = p.qf * (X[-1] - p.xg)
    Vxx = np.diag(p.qf)
    d1 = d2 = 0.0
    for i in reversed(range(p.N)):
        # the Q-function's expansion about (x_i, u_i)
        VA, VB = Vxx @ A[i], Vxx @ B[i]
        Qx, Qu = p.w * (X[i] - p.xg) + A[i].T @ Vx, p.r * U[i] + B[i].T @ Vx
        Qxx, Quu, Qux = np.diag(p.w) + A[i].T @ VA, p.r * np.eye(m) + B[i].T @ VB, B[i].T @ VA
        # the gains from the regularised Q_uu
        try:
            L = np.linalg.cholesky(Quu + mu * np.eye(m))
        except np.linalg.LinAlgError:
            return None
        G = np.linalg.solve(L.T, np.linalg.solve(L, np.column_stack([Qu, Qux])))
        k[i], K[i] = -G[:, 0], -G[:, 1:]
        # the value function at step i
        d1, d2 = d1 + k[i] @ Qu, d2 + 0.5 * k[i] @ Quu @ k[i]
        Vx = Qx + K[i].T @ Quu @ k[i] + K[i].T @ Qu + Qux.T @ k[i]
        Vxx = Qxx + K[i].T @ Quu @ K[i] + K[i].T @ Qux + Qux.T @ K[i]
        Vxx = 0.5 * (Vxx + Vxx.T)
    return K, k, d1, d2


def line_search(p, X, U, J, K, k, d1, d2):
    """The first alpha of ALPHAS whose cost decrease is at least 1e-4 of the expected one:
    (alpha, X, U, J), alpha = 0 when none is."""
    for alpha in ALPHAS:
        new = rollout(p, X, U, K, k, alpha)
        if new is None:
            continue
        Xn, Un = new
        Jn = cost(p, Xn, Un)
        expected = -(alpha * d1 + alpha * alpha * d2)
        if Jn < J and (J - Jn) >= 1e-4 * expected:
            return alpha, Xn, Un, Jn
    return 0.0, X, U, J


class Schedule:
    """Levenberg-Marquardt regularisation (Tassa, Erez & Todorov 2012): mu grows by a growing
    factor after a failure, shrinks after a success, 0 below MU_MIN."""

    def __init__(self):
        self.mu, self.delta = 0.0, 1.0

    def increase(self):
        self.delta = max(MU_FACTOR, self.delta * MU_FACTOR)
        self.mu = max(MU_MIN, self.mu * self.delta)

    def decrease(self):
        self.delta = min(1 / MU_FACTOR, self.delta / MU_FACTOR)
        self.mu = self.mu * self.delta if self.mu * self.delta > MU_MIN else 0.0


def initial_guess(p):
    """Gravity compensation at the start, u_k = g(q_0), and its rollout."""
    U = np.tile(eldyn.gravity(p.model, p.x0[:p.n]), (p.N, 1))
    X = np.empty((p.N + 1, 2 * p.n))
    X[0] = p.x0
    for i in range(p.N):
        X[i + 1] = step(p, X[i], U[i])
    return X, U


def regularised_backward(p, X, U, A, B, reg):
    """The backward pass, with mu raised until every Q_uu + mu I is positive definite: (mu,
    gains), or (mu, None) when mu passed MU_MAX."""
    while True:
        gains = backward(p, X, U, A, B, reg.mu)
        if gains is not None:
            return reg.mu, gains
        reg.increase()
        if reg.mu > MU_MAX:
            return reg.mu, None


def measure(p, X, U, res):
    """The figures of the trajectory: goal errors, peaks against the limits, the trajectory."""
    n = p.n
    res.update(goal_error_position=float(np.abs(X[-1, :n] - p.xg[:n]).max()),
               goal_error_velocity=float(np.abs(X[-1, n:]).max()),
               peak_velocity_ratio=float((np.abs(X[:, n:]) / p.model.velocity_limits).max()),
               peak_torque_ratio=float((np.abs(U) / p.model.effort_limits).max()),
               final_cost=res["cost"][-1], X=X, U=U)
    it = max(res["iterations"], 1)
    res.update(time_per_iteration_s=res["time_s"] / it,
               derivatives_time_per_iteration_s=res["derivatives_time_s"] / it)
    return res


def ilqr(p, derivatives="analytical", iterations=100, tolerance=1e-6, log=None):
    """iLQR from gravity compensation until the relative cost decrease is below `tolerance` or
    `iterations` iterations: a dict of the figures and the trajectory (X, U). `log` prints the
    table of the iterations (print, or None for none)."""
    linearize = analytical if derivatives == "analytical" else differences
    log = log or (lambda *args: None)
    X, U = initial_guess(p)
    J, reg, stale = cost(p, X, U), Schedule(), True
    res = {"derivatives": derivatives, "iterations": 0, "converged": False, "cost": [J],
           "alpha": [], "regularization": [], "time_s": 0.0, "derivatives_time_s": 0.0}
    log("%5s %16s %8s %10s\n%5d %16.10g %8s %10s" % ("iter", "cost", "alpha", "mu", 0, J, "-", "-"))
    while res["iterations"] < iterations and not res["converged"]:
        t0 = time.perf_counter()
        # the Jacobians along the trajectory (again only when it changed)
        if stale:
            A, B = discrete(p, *linearize(p, X, U))
            res["derivatives_time_s"] += time.perf_counter() - t0
        # the backward pass, then the forward pass; a failed line search raises mu
        mu, gains = regularised_backward(p, X, U, A, B, reg)
        if gains is None:
            break
        J0 = J
        alpha, X, U, J = line_search(p, X, U, J, *gains)
        stale = alpha > 0
        reg.decrease() if stale else reg.increase()
        res["time_s"] += time.perf_counter() - t0
        res["converged"] = bool(stale and J0 - J < tolerance * J0)
        res["iterations"] += 1
        res["cost"].append(J), res["alpha"].append(alpha), res["regularization"].append(mu)
        log("%5d %16.10g %8.4g %10.3g" % (res["iterations"], J, alpha, mu))
        if reg.mu > MU_MAX:
            break
    return measure(p, X, U, res)


def fastest(p, derivatives, a, log):
    """The run, with the times of the fastest of a.repeat runs (the same iterations each)."""
    res = ilqr(p, derivatives, a.iterations, a.tolerance, log)
    for _ in range(a.repeat - 1):
        again = ilqr(p, derivatives, a.iterations, a.tolerance)
        for key in ("time_s", "derivatives_time_s", "time_per_iteration_s",
                    "derivatives_time_per_iteration_s"):
            res[key] = min(res[key], again[key])
    return res


def summary(res):
    """The figures of one run, as text."""
    return "\n".join([
        "%s derivatives: %d iterations (%s), final cost %.10g" % (
            res["derivatives"], res["iterations"],
            "converged" if res["converged"] else "not converged", res["final_cost"]),
        "  goal error %.3g rad, %.3g rad/s (max over the joints); peak |qd| %.2f and |tau| %.2f "
        "of the limits" % (res["goal_error_position"], res["goal_error_velocity"],
                           res["peak_velocity_ratio"], res["peak_torque_ratio"]),
        "  time %.3f ms, %.3f ms per iteration, of which derivatives %.3f ms" % (
            1e3 * res["time_s"], 1e3 * res["time_per_iteration_s"],
            1e3 * res["derivatives_time_per_iteration_s"])])


def vector(text):
    """A comma-separated list of numbers."""
    return [float(v) for v in text.split(",")]


def parse(argv):
    """The command line (the options of examples/ilqr/ilqr.cpp)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("model", nargs="?", default=os.path.join(ROOT, "models", "panda.urdf"))
    ap.add_argument("--start", type=vector, default=START, help="start configuration, rad")
    ap.add_argument("--goal", type=vector, default=GOAL, help="goal configuration, at rest")
    ap.add_argument("--horizon", type=float, default=1.0, help="duration T of the motion, s")
    ap.add_argument("--steps", type=int, default=100, help="time steps N (dt = T / N)")
    ap.add_argument("--iterations", type=int, default=100, help="at most this many iterations")
    ap.add_argument("--tolerance", type=float, default=1e-6,
                    help="stop when the relative cost decrease is below")
    ap.add_argument("--r", type=float, default=1e-3, help="control weight R = r I")
    ap.add_argument("--qf-position", type=float, default=1e6, help="terminal weight on q - q_goal")
    ap.add_argument("--qf-velocity", type=float, default=1e5, help="terminal weight on qd")
    ap.add_argument("--w-velocity", type=float, default=3e-2, help="running weight on qd")
    ap.add_argument("--h", type=float, default=1e-6, help="step of the central differences")
    ap.add_argument("--derivatives", choices=["analytical", "differences", "both"], default="both")
    ap.add_argument("--repeat", type=int, default=1, help="times: the fastest of this many runs")
    ap.add_argument("--threads", type=int, default=1,
                    help="threads of the batch calls (0: every core)")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    return ap.parse_args(argv)


def report(p, runs):
    """The whole report as JSON (the trajectories as q, qd, tau lists of rows)."""
    out = []
    for r in runs:
        keep = {k: v for k, v in r.items() if k not in ("X", "U")}
        keep.update(q=r["X"][:, :p.n].tolist(), qd=r["X"][:, p.n:].tolist(), tau=r["U"].tolist())
        out.append(keep)
    return json.dumps({"model": p.model.name, "n": p.n, "steps": p.N, "dt": p.dt,
                       "start": p.x0[:p.n].tolist(), "goal": p.xg[:p.n].tolist(), "runs": out},
                      indent=2)


def main(argv=None):
    a = parse(argv)
    model = eldyn.load(a.model)
    if len(a.start) != model.n or len(a.goal) != model.n:
        sys.exit("--start and --goal need %d values each" % model.n)
    p = Problem(model, a.start, a.goal, a.horizon, a.steps, a.r, a.qf_position, a.qf_velocity,
                a.w_velocity, a.h, a.threads or None)
    kinds = ["analytical", "differences"] if a.derivatives == "both" else [a.derivatives]
    log = None if a.json else print
    if log:
        print("%s: %d joints, %d steps of %g s" % (model.name, model.n, p.N, p.dt))
    runs = []
    for kind in kinds:
        if log:
            print("\n%s derivatives" % kind)
        runs.append(fastest(p, kind, a, log))
    if a.json:
        print(report(p, runs))
        return 0
    print()
    for r in runs:
        print(summary(r))
    if len(runs) == 2:
        print("per iteration: differences / analytical = %.2f (derivatives alone: %.2f)" % (
            runs[1]["time_per_iteration_s"] / runs[0]["time_per_iteration_s"],
            runs[1]["derivatives_time_per_iteration_s"]
            / runs[0]["derivatives_time_per_iteration_s"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
