"""Every binding against the C++ values (oracle.cpp) to 1e-15 relative, on the bundled robots,
the bench's chain and tree, URDF options, MJCF, and random robots."""
import numpy as np
import pytest

import eldyn
from conftest import CASES, assert_close, oracle, path, states


def check_model(file, options):
    model = eldyn.load(file, **options)
    sts = states(model.n)
    for (q, qd, qdd, tau), want in zip(sts, oracle(file, options, sts)):
        rec, lag = eldyn.recursive, eldyn.lagrange
        got = {
            "rnea": eldyn.rnea(model, q, qd, qdd), "crba": eldyn.crba(model, q),
            "aba": eldyn.aba(model, q, qd, tau), "gravity": rec.gravity(model, q),
            "coriolis_forces": rec.coriolis_forces(model, q, qd),
            "bias_forces": rec.bias_forces(model, q, qd),
            "coriolis_transpose_forces": rec.coriolis_transpose_forces(model, q, qd),
            "coriolis_matrix": rec.coriolis_matrix(model, q, qd),
            "mass_matrix_dot": rec.mass_matrix_dot(model, q, qd),
            "christoffel": rec.christoffel(model, q), "minv": eldyn.minv(model, q),
            "jacobians": rec.jacobians(model, q),
            "M": lag.mass_matrix(model, q), "dM": lag.mass_matrix_derivatives(model, q),
            "c": lag.christoffel(model, q), "C": lag.coriolis_matrix(model, q, qd),
            "C_alt": lag.coriolis_matrix(model, q, qd, factorization="alternative"),
            "Mdot": lag.mass_matrix_dot(model, q, qd), "g": lag.gravity(model, q),
            "K": lag.kinetic_energy(model, q, qd), "P": lag.potential_energy(model, q),
            "tau": lag.inverse_dynamics(model, q, qd, qdd),
            "qdd": lag.forward_dynamics(model, q, qd, tau),
            "frame_poses": eldyn.frame_poses(model, q),
            "frame_jacobians": [eldyn.frame_jacobian(model, q, f) for f in range(len(model.frames))],
            "frame_jacobians_local": [eldyn.frame_jacobian(model, q, f, reference="local")
                                      for f in range(len(model.frames))],
            "frame_jacobians_world": [eldyn.frame_jacobian(model, q, f, "world")
                                      for f in range(len(model.frames))],
            "frame_jacobians_dot": [eldyn.frame_jacobian_dot(model, q, qd, f)
                                    for f in range(len(model.frames))],
            "com_positions": eldyn.com_positions(model, q),
        }
        got["Jv"], got["Jw"] = eldyn.com_jacobians(model, q)
        assert set(got) == set(want)
        for key in want:
            assert_close(got[key], want[key], "%s %s" % (file, key))
        # the same through a Data of one's own, and the single-frame pose
        data = eldyn.Data(model)
        assert_close(eldyn.rnea(model, q, qd, qdd, data=data), want["rnea"], "rnea data")
        assert_close(eldyn.frame_pose(model, q, model.frame_names[-1]), want["frame_poses"][-1])


@pytest.mark.parametrize("case", sorted(CASES))
def test_bundled_and_real_robots_match_cpp(case):
    file, options = CASES[case]
    check_model(path(file), options)


def test_random_robots_match_cpp(random_models):
    for file, options in random_models.values():
        check_model(file, options)


def test_compute_all_equals_the_single_functions():
    model = eldyn.load(path("models/ur5.urdf"))
    q, qd, _, _ = states(model.n)[0]
    for mod in (eldyn.recursive, eldyn.lagrange):
        r = mod.compute_all(model, q, qd)
        assert_close(r["M"], mod.mass_matrix(model, q))
        assert_close(r["C"], mod.coriolis_matrix(model, q, qd))
        assert_close(r["g"], mod.gravity(model, q))
        assert_close(r["christoffel"], mod.christoffel(model, q))
        assert_close(r["tau_f"], eldyn.friction_torque(model, qd))
    assert "dM" in eldyn.lagrange.compute_all(model, q, qd)


def test_point_jacobians_and_their_derivatives_agree():
    model = eldyn.load(path("models/panda.urdf"))
    q, qd, _, _ = states(model.n)[0]
    body = model.n - 1
    p = eldyn.body_poses(model, q)[body][:3, 3] + [0.01, 0.02, 0.03]
    J = eldyn.point_jacobian(model, q, body, p)
    assert_close(eldyn.recursive.point_jacobian(model, q, body, p), J)
    # Jdot = sum_k dJ/dq_k qd_k, and dJ/dq_k by central differences (1e-7 relative)
    Jdot = eldyn.point_jacobian_dot(model, q, qd, model.link_names[body], p)
    dJ = sum(eldyn.point_jacobian_derivative(model, q, body, p, k) * qd[k] for k in range(model.n))
    np.testing.assert_allclose(Jdot, dJ, rtol=0, atol=1e-14 * np.abs(dJ).max())
    h = 1e-6
    for k in range(model.n):
        e = np.eye(model.n)[k] * h
        # the point moves with the body: carry it along
        Xp, Xm = eldyn.body_poses(model, q + e)[body], eldyn.body_poses(model, q - e)[body]
        X0 = eldyn.body_poses(model, q)[body]
        local = np.linalg.solve(X0, np.r_[p, 1])
        fd = (eldyn.point_jacobian(model, q + e, body, (Xp @ local)[:3]) -
              eldyn.point_jacobian(model, q - e, body, (Xm @ local)[:3])) / (2 * h)
        np.testing.assert_allclose(eldyn.point_jacobian_derivative(model, q, body, p, k), fd,
                                   rtol=0, atol=1e-7)


@pytest.mark.parametrize("file", ["models/panda.urdf", "models/puma560.yaml",
                                  "tests/data/urdf/panda_with_hand.urdf"])
def test_generalized_momentum_is_m_times_qd_on_both_paths(file):
    """p = M(q) qd: the recursive O(n) pass and the textbook M qd, against crba's M times qd
    (the Panda with its hand: a mimic finger, p = G^T M_b G qd)."""
    options = {"allow_nonphysical_inertia": True} if file.endswith(".yaml") else {}
    model = eldyn.load(path(file), **options)
    for q, qd, _, _ in states(model.n):
        want = eldyn.crba(model, q) @ qd
        scale = np.linalg.norm(eldyn.crba(model, q)) * np.linalg.norm(qd)
        for p in (eldyn.generalized_momentum(model, q, qd),
                  eldyn.lagrange.generalized_momentum(model, q, qd)):
            assert p.shape == (model.n,)
            assert np.max(np.abs(p - want)) <= 1e-13 * scale


@pytest.mark.parametrize("file", ["models/panda.urdf", "tests/data/urdf/panda_with_hand.urdf"])
def test_observer_terms_are_momentum_and_gravity_minus_coriolis_transpose(file):
    """recursive.observer_terms: (p, beta) = (M qd, g - C^T qd) in one pass, against crba, gravity
    and the Coriolis matrix (the Panda with its hand: a mimic finger)."""
    model = eldyn.load(path(file))
    rec = eldyn.recursive
    for q, qd, _, _ in states(model.n):
        p, beta = rec.observer_terms(model, q, qd)
        M, C, g = eldyn.crba(model, q), rec.coriolis_matrix(model, q, qd), rec.gravity(model, q)
        assert p.shape == beta.shape == (model.n,)
        assert np.max(np.abs(p - M @ qd)) <= 1e-13 * np.linalg.norm(M) * np.linalg.norm(qd)
        want = g - C.T @ qd
        assert np.max(np.abs(beta - want)) <= 1e-13 * (np.linalg.norm(g) + np.linalg.norm(C.T @ qd))
