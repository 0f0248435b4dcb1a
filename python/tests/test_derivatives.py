"""The derivatives of the dynamics: eldyn.rnea_derivatives and eldyn.aba_derivatives against
central differences of rnea and aba (with wrenches), dtau/dqd = 2 C + diag(b), M and Minv;
eldyn.batch versions equal to the single calls state by state; the usual refusals."""
import numpy as np
import pytest

import eldyn
from conftest import path


@pytest.fixture(scope="module")
def panda():
    return eldyn.load(path("models/panda.urdf"))


def state(model, seed):
    rng = np.random.default_rng(seed)
    n = model.n
    return rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-2, 2, n)


def differences(f, x, h=1e-6):
    """(n, n) central differences of f at x, column k along x_k."""
    cols = []
    for k in range(len(x)):
        e = np.zeros(len(x))
        e[k] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.column_stack(cols)


def close(a, b, tol):
    return np.linalg.norm(a - b) <= tol * max(np.linalg.norm(b), 1e-3)


def test_rnea_derivatives_are_the_differences(panda):
    q, qd, qdd = state(panda, 1)
    w = [eldyn.ExternalWrench(body=5, point=[0.1, 0, 0.05], force=[3, -2, 1], moment=[0, 1, 0])]
    dq, dqd, M = eldyn.rnea_derivatives(panda, q, qd, qdd, wrenches=w)
    assert dq.shape == dqd.shape == M.shape == (7, 7)
    assert close(dq, differences(lambda x: eldyn.rnea(panda, x, qd, qdd, wrenches=w), q), 1e-7)
    assert close(dqd, differences(lambda x: eldyn.rnea(panda, q, x, qdd, wrenches=w), qd), 1e-7)
    assert close(M, eldyn.crba(panda, q), 1e-12)
    b = np.asarray(panda.viscous_friction)
    assert close(dqd, 2 * eldyn.coriolis_matrix(panda, q, qd) + np.diag(b), 1e-12)


def test_aba_derivatives_are_the_differences(panda):
    q, qd, tau = state(panda, 2)
    dq, dqd, Minv = eldyn.aba_derivatives(panda, q, qd, tau)
    assert close(dq, differences(lambda x: eldyn.aba(panda, x, qd, tau), q), 1e-6)
    assert close(dqd, differences(lambda x: eldyn.aba(panda, q, x, tau), qd), 1e-6)
    assert close(Minv, np.linalg.inv(eldyn.crba(panda, q)), 1e-10)


def test_batch_equals_the_single_calls(panda):
    N = 5
    rng = np.random.default_rng(3)
    Q, QD, U = (rng.uniform(-1, 1, (N, 7)) for _ in range(3))
    dq, dqd = eldyn.batch.rnea_derivatives(panda, Q, QD, U, threads=2)
    fq, fqd = eldyn.batch.aba_derivatives(panda, Q, QD, U)
    assert dq.shape == (N, 7, 7) and fqd.shape == (N, 7, 7)
    for s in range(N):
        a, b, _ = eldyn.rnea_derivatives(panda, Q[s], QD[s], U[s])
        c, d, _ = eldyn.aba_derivatives(panda, Q[s], QD[s], U[s])
        assert np.array_equal(dq[s], a) and np.array_equal(dqd[s], b)
        assert np.array_equal(fq[s], c) and np.array_equal(fqd[s], d)
    out = np.empty((N, 2, 7, 7))
    again = eldyn.batch.rnea_derivatives(panda, Q, QD, U, out=out)
    assert np.array_equal(again[0], dq) and np.array_equal(out[:, 1], dqd)


def test_bad_arguments_are_named(panda):
    q, qd, qdd = state(panda, 4)
    with pytest.raises(eldyn.ArgumentError, match="qdd"):
        eldyn.rnea_derivatives(panda, q, qd, qdd[:6])
    with pytest.raises(eldyn.ArgumentError, match=r"states\[1\]"):
        Q = np.zeros((3, 7))
        Q[1, 2] = np.nan
        eldyn.batch.aba_derivatives(panda, Q, Q * 0, Q * 0)
