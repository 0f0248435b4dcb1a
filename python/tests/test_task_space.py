"""The task space in Python: eldyn.task_space against (J M^-1 J^T)^-1 formed with NumPy from
eldyn.crba and eldyn.frame_jacobian, Jbar a generalized inverse, N idempotent, the operational-
space equation along eldyn.aba; frames by name or index, rows and references; eldyn.batch.
task_space_inertia equal to the single calls state by state; frame_jacobian_dot in every
reference against differences of frame_jacobian; the refusals."""
import numpy as np
import pytest

import eldyn
from conftest import path


@pytest.fixture(scope="module")
def panda():
    return eldyn.load(path("models/panda.urdf"))


def state(model, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, model.n), rng.uniform(-1, 1, model.n)


@pytest.mark.parametrize("rows,reference", [("all", "local_world_aligned"), ("position", "local"),
                                            ("orientation", "world")])
def test_task_space_is_the_operational_space_model(panda, rows, reference):
    q, qd = state(panda, 3)
    t = eldyn.task_space(panda, q, qd, "panda_link8", rows=rows, reference=reference)
    J6 = eldyn.frame_jacobian(panda, q, "panda_link8", reference)
    J = J6[3:] if rows == "orientation" else (J6[:3] if rows == "position" else J6)
    m = J.shape[0]
    Minv = np.linalg.inv(eldyn.crba(panda, q))
    Lambda = np.linalg.inv(J @ Minv @ J.T)
    assert t["Lambda"].shape == (m, m)
    np.testing.assert_allclose(t["Lambda"], Lambda, rtol=1e-10, atol=1e-10 * np.abs(Lambda).max())
    np.testing.assert_allclose(t["J"], J, rtol=0, atol=1e-15)
    np.testing.assert_allclose(J @ t["Jbar"], np.eye(m), atol=1e-10)
    np.testing.assert_allclose(t["N"] @ t["N"], t["N"], atol=1e-10)
    # Lambda xdd + mu_qd + Jbar^T g = Jbar^T (tau - tau_f) along forward dynamics
    tau = np.linspace(-2, 3, panda.n)
    qdd = eldyn.aba(panda, q, qd, tau)
    xdd = J @ qdd + t["Jdot"] @ qd
    F = t["Jbar"].T @ (tau - eldyn.friction_torque(panda, qd))
    np.testing.assert_allclose(t["Lambda"] @ xdd + t["mu_qd"] + t["gravity"], F, rtol=1e-9,
                               atol=1e-9 * np.abs(F).max())
    # the recursion alone, by index
    L = eldyn.task_space_inertia(panda, q, panda.frame_index("panda_link8"), rows=rows,
                                 reference=reference)
    np.testing.assert_allclose(L, t["Lambda"], rtol=1e-10, atol=1e-10 * np.abs(L).max())
    assert t["smallest_singular_value"] > 0


def test_batch_task_space_inertia_is_the_single_call(panda):
    rng = np.random.default_rng(5)
    Q = rng.uniform(-1, 1, (9, panda.n))
    L = eldyn.batch.task_space_inertia(panda, Q, "panda_link8", rows="position", threads=2)
    assert L.shape == (9, 3, 3)
    for i in range(9):
        np.testing.assert_array_equal(
            L[i], eldyn.task_space_inertia(panda, Q[i], "panda_link8", rows="position"))


@pytest.mark.parametrize("reference", ["local_world_aligned", "local", "world"])
def test_frame_jacobian_dot_is_the_derivative(panda, reference):
    q, qd = state(panda, 7)
    h = 1e-6
    D = (eldyn.frame_jacobian(panda, q + h * qd, "panda_link8", reference) -
         eldyn.frame_jacobian(panda, q - h * qd, "panda_link8", reference)) / (2 * h)
    Jdot = eldyn.frame_jacobian_dot(panda, q, qd, "panda_link8", reference)
    np.testing.assert_allclose(Jdot, D, atol=1e-7 * np.abs(D).max())


def test_refusals(panda):
    q, qd = state(panda, 1)
    with pytest.raises(eldyn.ArgumentError, match="rows"):
        eldyn.task_space(panda, q, qd, "panda_link8", rows="rotation")
    with pytest.raises(eldyn.ArgumentError, match="damping"):
        eldyn.task_space_inertia(panda, q, "panda_link8", damping=-1)
    with pytest.raises(eldyn.ArgumentError, match="fixed root"):
        eldyn.task_space_inertia(panda, q, panda.frame_index(panda.root_name))
    ur5 = eldyn.load(path("models/ur5.urdf"))
    with pytest.raises(eldyn.NumericalError, match="singular"):
        eldyn.task_space_inertia(ur5, np.zeros(6), "ee_link")
    assert np.isfinite(eldyn.task_space_inertia(ur5, np.zeros(6), "ee_link", damping=0.1)).all()


def test_momentum_observer_settles_on_the_external_torque(panda):
    # at rest with tau = g - tau_ext held: r -> tau_ext (Tustin's fixed point)
    q, qd = np.linspace(-0.4, 0.9, panda.n), np.zeros(panda.n)
    tau_ext = np.linspace(3, -2, panda.n)
    obs = eldyn.control.MomentumObserver(panda, np.full(panda.n, 20.0))
    obs.reset(q, qd)
    tau = eldyn.gravity(panda, q) - tau_ext + eldyn.friction_torque(panda, qd)
    for _ in range(2000):
        r = obs.update(q, qd, tau, 1e-3)
    np.testing.assert_allclose(r, tau_ext, rtol=1e-10, atol=1e-10)
    assert obs.collision(np.full(panda.n, 2.5)) and not obs.collision(np.full(panda.n, 3.5))
    F = obs.wrench(q, panda.frame_index("panda_link8"))
    J = eldyn.frame_jacobian(panda, q, "panda_link8")
    np.testing.assert_allclose(F, np.linalg.lstsq(J.T, tau_ext, rcond=None)[0], rtol=1e-8,
                               atol=1e-8)
    with pytest.raises(eldyn.ArgumentError, match="gains"):
        eldyn.control.MomentumObserver(panda, np.zeros(panda.n))
