"""The textbook derivatives of the dynamics, eldyn.lagrange.inverse_dynamics_derivatives and
forward_dynamics_derivatives, equal the recursive ones (1e-10) on the bundled models, random
trees and a model with mimic joints, with wrenches; dtau/dqd = 2 C + diag(b) for the textbook C;
a Data is reused; the usual refusals."""
import numpy as np
import pytest

import eldyn
from conftest import CASES, path, states

TOL = 1e-10


def close(a, b, tol=TOL):
    return np.linalg.norm(a - b) <= tol * max(np.linalg.norm(b), 1e-3)


def wrenches(model, seed):
    rng = np.random.default_rng(seed)
    return [eldyn.ExternalWrench(body=int(rng.integers(model.num_bodies)),
                                 point=rng.uniform(-0.3, 0.3, 3), force=rng.uniform(-5, 5, 3),
                                 moment=rng.uniform(-2, 2, 3)) for _ in range(2)]


def models(random_models):
    cases = dict(CASES)
    cases.update(random_models)
    for name, (file, options) in sorted(cases.items()):
        yield name, eldyn.load(path(file), **options)


def expect_paths_agree(name, model, q, qd, qdd, w):
    """The textbook inverse and forward derivatives against the recursive ones at one state."""
    got = eldyn.lagrange.inverse_dynamics_derivatives(model, q, qd, qdd, wrenches=w)
    want = eldyn.recursive.inverse_dynamics_derivatives(model, q, qd, qdd, wrenches=w)
    for key, a, b in zip(("dtau_dq", "dtau_dqd", "M"), got, want):
        assert a.shape == (model.n, model.n), (name, key)
        assert close(a, b), (name, key, np.abs(a - b).max())
    tau = eldyn.recursive.inverse_dynamics(model, q, qd, qdd, wrenches=w)
    got = eldyn.lagrange.forward_dynamics_derivatives(model, q, qd, tau, wrenches=w)
    want = eldyn.recursive.forward_dynamics_derivatives(model, q, qd, tau, wrenches=w)
    for key, a, b in zip(("dqdd_dq", "dqdd_dqd", "Minv"), got, want):
        assert close(a, b), (name, key, np.abs(a - b).max())


def test_the_textbook_derivatives_equal_the_recursive(random_models):
    for name, model in models(random_models):
        for k, (q, qd, qdd, _) in enumerate(states(model.n, count=2, seed=5)):
            expect_paths_agree(name, model, q, qd, qdd, [])
            expect_paths_agree(name, model, q, qd, qdd, wrenches(model, k))


def test_dtau_dqd_is_twice_the_christoffel_c_plus_the_viscous_friction():
    model = eldyn.load(path("models/panda.urdf"))
    (q, qd, qdd, _), = states(model.n, count=1, seed=6)
    _, dqd, _ = eldyn.lagrange.inverse_dynamics_derivatives(model, q, qd, qdd)
    b = np.asarray(model.viscous_friction)
    assert np.any(b > 0)
    assert close(dqd, 2 * eldyn.lagrange.coriolis_matrix(model, q, qd) + np.diag(b), 1e-12)


def test_a_data_is_reused():
    model = eldyn.load(path("models/ur5.urdf"))
    data = eldyn.Data(model)
    for q, qd, qdd, tau in states(model.n, count=2, seed=7):
        with_data = eldyn.lagrange.forward_dynamics_derivatives(model, q, qd, tau, data=data)
        without = eldyn.lagrange.forward_dynamics_derivatives(model, q, qd, tau)
        for a, b in zip(with_data, without):
            assert np.array_equal(a, b)


def test_bad_arguments_are_refused():
    model = eldyn.load(path("models/two_link.urdf"))
    with pytest.raises(eldyn.ArgumentError, match="qd"):
        eldyn.lagrange.inverse_dynamics_derivatives(model, [0, 0], [0, 0, 0], [0, 0])
    with pytest.raises(eldyn.ArgumentError, match="tau"):
        eldyn.lagrange.forward_dynamics_derivatives(model, [0, 0], [0, 0], [0, np.nan])
