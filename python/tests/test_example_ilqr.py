"""The iLQR example examples/python/ilqr_panda.py (docs/derivatives.md), on a short horizon:
its step Jacobians are those of its Euler step, it converges with the analytical derivatives
(eldyn.batch.aba_derivatives) and with central differences of eldyn.batch.aba to the same
optimum, its cost never rises, it reaches the goal at rest from the cost of gravity
compensation, and it runs from the command line. No timing is checked."""
import importlib.util
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import eldyn
from conftest import MODELS, SOURCE

EXAMPLE = os.path.join(SOURCE, "examples", "python", "ilqr_panda.py")
STEPS = 50  # 0.5 s in steps of 10 ms: 6 iterations to a goal error of 3.5e-5 rad
GOAL_POSITION, GOAL_VELOCITY = 1e-4, 3e-4  # rad, rad/s


def load_example():
    spec = importlib.util.spec_from_file_location("ilqr_panda", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ilqr = load_example()


@pytest.fixture(scope="module")
def problem():
    model = eldyn.load(os.path.join(MODELS, "panda.urdf"))
    return ilqr.Problem(model, ilqr.START, ilqr.GOAL, horizon=0.5, steps=STEPS)


@pytest.fixture(scope="module")
def runs(problem):
    return {kind: ilqr.ilqr(problem, kind, iterations=30) for kind in ("analytical", "differences")}


def test_step_jacobians_are_those_of_the_euler_step(problem):
    rng = np.random.default_rng(3)
    n, h = problem.n, 1e-6
    X = np.concatenate([rng.uniform(-1, 1, (STEPS + 1, n)), rng.uniform(-2, 2, (STEPS + 1, n))], 1)
    U = rng.uniform(-10, 10, (STEPS, n))
    A, B = ilqr.discrete(problem, *ilqr.analytical(problem, X, U))
    for i in (0, 17, STEPS - 1):
        dA = np.column_stack([(ilqr.step(problem, X[i] + h * e, U[i])
                               - ilqr.step(problem, X[i] - h * e, U[i])) / (2 * h)
                              for e in np.eye(2 * n)])
        dB = np.column_stack([(ilqr.step(problem, X[i], U[i] + h * e)
                               - ilqr.step(problem, X[i], U[i] - h * e)) / (2 * h)
                              for e in np.eye(n)])
        assert np.abs(A[i] - dA).max() < 1e-8 * np.abs(A[i]).max()
        assert np.abs(B[i] - dB).max() < 1e-8 * np.abs(B[i]).max()


def test_differences_equal_the_analytical_derivatives(problem):
    rng = np.random.default_rng(4)
    n = problem.n
    X = np.concatenate([rng.uniform(-1, 1, (STEPS + 1, n)), rng.uniform(-2, 2, (STEPS + 1, n))], 1)
    U = rng.uniform(-10, 10, (STEPS, n))
    for exact, approx in zip(ilqr.analytical(problem, X, U), ilqr.differences(problem, X, U)):
        assert exact.shape == (STEPS, n, n)
        assert np.abs(exact - approx).max() < 1e-6 * np.abs(exact).max()


@pytest.mark.parametrize("kind", ["analytical", "differences"])
def test_converges_and_the_cost_never_rises(runs, kind):
    r = runs[kind]
    assert r["converged"] and r["iterations"] == len(r["alpha"]) < 30
    cost, alpha = r["cost"], r["alpha"]
    for i, a in enumerate(alpha):
        assert cost[i + 1] < cost[i] if a > 0 else cost[i + 1] == cost[i]
    assert cost[-1] < 1e-4 * cost[0] and r["final_cost"] == cost[-1]


def test_analytical_and_differences_reach_the_same_optimum(runs):
    a, d = runs["analytical"], runs["differences"]
    assert d["final_cost"] == pytest.approx(a["final_cost"], rel=1e-8)
    assert np.abs(a["U"] - d["U"]).max() < 1e-5


@pytest.mark.parametrize("kind", ["analytical", "differences"])
def test_reaches_the_goal_at_rest_on_an_euler_rollout(problem, runs, kind):
    r, n, dt = runs[kind], problem.n, problem.dt
    X, U = r["X"], r["U"]
    assert np.abs(X[-1, :n] - ilqr.GOAL).max() == r["goal_error_position"] < GOAL_POSITION
    assert np.abs(X[-1, n:]).max() == r["goal_error_velocity"] < GOAL_VELOCITY
    # the trajectory: from the start at rest, qd+ = qd + dt aba(q, qd, tau), q+ = q + dt qd+
    assert np.array_equal(X[0], np.concatenate([ilqr.START, np.zeros(n)]))
    QDD = eldyn.batch.aba(problem.model, X[:-1, :n], X[:-1, n:], U)
    assert np.abs(X[1:, n:] - (X[:-1, n:] + dt * QDD)).max() < 1e-12
    assert np.abs(X[1:, :n] - (X[:-1, :n] + dt * X[1:, n:])).max() < 1e-12


def test_starts_from_the_cost_of_gravity_compensation(problem, runs):
    q0, qg = np.array(ilqr.START), np.array(ilqr.GOAL)
    g = eldyn.gravity(problem.model, q0)
    expected = 0.5 * (problem.r * STEPS * g @ g + problem.qf[0] * (q0 - qg) @ (q0 - qg))
    for r in runs.values():
        assert r["cost"][0] == pytest.approx(expected, rel=1e-12)


def test_command_line_json(runs):
    out = subprocess.run([sys.executable, EXAMPLE, "--horizon", "0.5", "--steps", str(STEPS),
                          "--iterations", "30", "--json"], capture_output=True, text=True,
                         check=True, timeout=120).stdout
    report = json.loads(out)
    assert [r["derivatives"] for r in report["runs"]] == ["analytical", "differences"]
    for r in report["runs"]:
        assert r["iterations"] == runs[r["derivatives"]]["iterations"]
        assert r["final_cost"] == pytest.approx(runs[r["derivatives"]]["final_cost"], rel=1e-12)
        assert len(r["tau"]) == STEPS and len(r["q"]) == STEPS + 1
