"""The task-space controllers in Python: eldyn.control.OperationalSpace decouples the task
(J qdd + Jdot qd = x*, along eldyn.aba), make_controller's osc, impedance and task-passivity
reach a Cartesian goal or track a circle in eldyn.simulate, the references' rates, the
orientation error; a timed wrench in eldyn.simulate and the momentum observer on it."""
import numpy as np
import pytest

import eldyn
from conftest import path

Q0 = np.array([0.1, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6])


@pytest.fixture(scope="module")
def panda():
    # without friction (pi's last 4 n): the controllers compensate their model's, the plant
    # has none
    model = eldyn.load(path("models/panda.urdf"))
    pi = eldyn.parameters(model)
    pi[11 * model.n:] = 0
    return model.with_parameters(pi)


def rotation(phi):
    # Rodrigues: exp([phi]x)
    a = np.linalg.norm(phi)
    if a == 0:
        return np.eye(3)
    k = np.asarray(phi) / a
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def test_orientation_error_is_the_rotation_vector():
    R = rotation([0.3, -1.1, 0.4])
    phi = np.array([0.5, -0.2, 0.7])
    np.testing.assert_allclose(eldyn.control.orientation_error(rotation(phi) @ R, R), phi,
                               rtol=1e-12, atol=1e-14)


def test_operational_space_decouples_the_task(panda):
    n = panda.n
    qd = np.linspace(-0.6, 0.8, n)
    kp, kd = np.linspace(50, 80, 6), np.linspace(9, 14, 6)
    osc = eldyn.control.OperationalSpace(panda, "panda_link8", kp, kd, np.full(n, 16.0),
                                         np.full(n, 5.0))
    X = eldyn.frame_pose(panda, Q0, "panda_link8")
    p, R = X[:3, 3] + [0.05, -0.02, 0.03], rotation([0.1, 0.2, -0.1]) @ X[:3, :3]
    v, a = np.array([0.1, -0.2, 0.05, 0.3, -0.1, 0.2]), np.array([1.0, 0.5, -0.7, 0.2, 0.9, -0.4])
    tau = osc.task_torque(Q0, qd, p, R, v, a, q_posture=Q0 + 0.2)
    qdd = eldyn.aba(panda, Q0, qd, tau)
    J = eldyn.frame_jacobian(panda, Q0, "panda_link8")
    Jdot = eldyn.frame_jacobian_dot(panda, Q0, qd, "panda_link8")
    target = a + kd * osc.error_rate + kp * osc.error
    np.testing.assert_allclose(J @ qdd + Jdot @ qd, target, rtol=1e-10,
                               atol=1e-10 * np.abs(target).max())
    assert osc.m == 6 and osc.name == "osc"


@pytest.mark.parametrize("name,trajectory", [("osc", "line"), ("impedance", "setpoint"),
                                             ("task-passivity", "circle")])
def test_task_controllers_reach_their_goal(panda, name, trajectory):
    start = eldyn.frame_pose(panda, Q0, "panda_link8")
    goal = start.copy()
    goal[:3, 3] += [0.05, -0.04, 0.03]
    path_ = {"line": eldyn.control.TaskLine(start, goal, 1.0),
             "setpoint": eldyn.control.TaskSetpoint(goal),
             "circle": eldyn.control.TaskCircle(start, 0.05, 2.0)}[trajectory]
    c = eldyn.control.make_controller(name, panda, frame="panda_link8", q=Q0,
                                      task_trajectory=path_)
    assert isinstance(c, eldyn.control.TaskController)
    run = eldyn.simulate(panda, Q0, controller=c, trajectory=eldyn.control.Setpoint(Q0),
                         duration=4.0, friction=False, saturate_torque=False)
    x = path_.evaluate(run["t"][-1])
    reached = eldyn.frame_pose(panda, run["q"][-1], "panda_link8")
    assert np.linalg.norm(reached[:3, 3] - x["p"]) < (1e-3 if name == "impedance" else 1e-6)
    # V never rises (osc: from 0 it stays ~0; impedance and task-passivity: their proofs)
    V = run["lyapunov"]
    assert np.all(np.diff(V) <= 1e-9 * max(V[0], 1e-12))


def test_the_references_rates_are_their_derivatives():
    start = np.eye(4)
    start[:3, 3] = [0.4, 0.1, 0.5]
    circle = eldyn.control.TaskCircle(start, 0.1, 2.0)
    h, t = 1e-6, 0.7
    a, b, x = circle.evaluate(t - h), circle.evaluate(t + h), circle.evaluate(t)
    np.testing.assert_allclose(x["v"][:3], (b["p"] - a["p"]) / (2 * h), atol=1e-7)
    np.testing.assert_allclose(x["a"], (b["v"] - a["v"]) / (2 * h), atol=1e-6)


def test_the_observer_sees_a_timed_wrench(panda):
    # computed torque holds Q0 while 15 N push the flange from 0.3 s to 0.8 s
    n = panda.n
    body = panda.frame_index("panda_link8")
    w = eldyn.ExternalWrench(body=6, point=[0, 0, 0.107], force=[0, 15, -10], moment=[0, 0, 0])
    ct = eldyn.control.ComputedTorque(panda, np.full(n, 400.0), np.full(n, 40.0))
    run = eldyn.simulate(panda, Q0, controller=ct, trajectory=eldyn.control.Setpoint(Q0),
                         duration=1.2, friction=False, saturate_torque=False,
                         timed_wrenches=[(w, 0.3, 0.8)])
    t, tau_ext = run["t"], run["tau_ext"]
    assert np.all(tau_ext[t < 0.3] == 0) and np.abs(tau_ext[(t >= 0.3) & (t < 0.8)]).max() > 1
    K = 100.0
    obs = eldyn.control.MomentumObserver(panda, np.full(n, K))
    obs.reset(run["q"][0], run["qd"][0])
    worst = 0.0
    for k in range(1, len(t)):
        r = obs.update(run["q"][k], run["qd"][k], 0.5 * (run["tau"][k - 1] + run["tau"][k]), 1e-3)
        if 0.3 + 5 / K <= t[k] < 0.8:
            worst = max(worst, np.linalg.norm(r - tau_ext[k]) / np.linalg.norm(tau_ext[k]))
    assert worst < 0.01
    assert body >= 0
