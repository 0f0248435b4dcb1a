"""The dynamic parameters and the regressors: Y @ pi against the inverse dynamics, the
Slotine-Li form against M qdd_r + C qd_r + g + friction, the momentum and energy regressors
against M qd and K + P, on both paths and in batches; the parameters' names, selections,
round trip through Model.with_parameters and its refusals."""
import pickle

import numpy as np
import pytest

import eldyn
from conftest import path

CASES = {
    "panda": ("models/panda.urdf", {}),
    "ur5": ("models/ur5.urdf", {}),
    "iiwa14": ("models/iiwa14.urdf", {}),
    "two_link": ("models/two_link.urdf", {}),
    "tree20": ("bench/models/tree20.urdf", {}),
    "panda_mimic": ("tests/data/real/erd_panda.urdf", {}),
}
TOL = 1e-12


@pytest.fixture(scope="module", params=sorted(CASES))
def model(request):
    file, options = CASES[request.param]
    return eldyn.load(path(file), **options)


@pytest.fixture(scope="module")
def panda():
    return eldyn.load(path("models/panda.urdf"))


def random_states(n, count=3, seed=7):
    rng = np.random.default_rng(seed)
    return [tuple(rng.uniform(-1, 1, n) for _ in range(5)) for _ in range(count)]


def assert_rel(got, want, name, tol=TOL):
    """|got - want| <= tol (max |want| + 1e-3) entrywise, and the same shape."""
    got, want = np.asarray(got), np.asarray(want)
    assert got.shape == want.shape, "%s: shape %s, want %s" % (name, got.shape, want.shape)
    scale = float(np.max(np.abs(want))) + 1e-3
    err = float(np.max(np.abs(got - want)))
    assert err <= tol * scale, "%s: error %.3g relative to %.3g" % (name, err / scale, scale)


def with_joint_terms(model, seed=5):
    """The model with positive rotor inertias and friction of every kind on every joint."""
    rng = np.random.default_rng(seed)
    pi = eldyn.parameters(model)
    nb = model.num_bodies
    pi[10 * nb:11 * nb] = rng.uniform(0.01, 0.5, nb)
    f = pi[11 * nb:].reshape(nb, 4)
    f[:, 0] = rng.uniform(0, 2, nb)
    f[:, 1] = rng.uniform(0, 1, nb)
    f[:, 2] = -rng.uniform(0, 1, nb)
    f[:, 3] = rng.uniform(-0.5, 0.5, nb)
    return model.with_parameters(pi)


def test_the_parameters_and_their_names(model):
    P = eldyn.num_parameters(model)
    nb = model.num_bodies
    assert P == 15 * nb
    pi = eldyn.parameters(model)
    assert pi.shape == (P,) and pi.dtype == np.float64
    np.testing.assert_array_equal(pi[0:10 * nb:10], model.masses)
    names = eldyn.parameter_names(model)
    assert len(names) == P
    link, joint = model.link_names[0], model.bodies[0].joint_name
    assert names[:10] == [k + "_" + link for k in
                          ("m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz")]
    assert names[10 * nb] == "Ia_" + joint
    assert names[11 * nb:11 * nb + 4] == ["fv_" + joint, "fcp_" + joint, "fcn_" + joint,
                                          "fo_" + joint]


def test_inverse_dynamics_regressor_times_pi_is_tau(model):
    for m in (model, with_joint_terms(model)):
        pi = eldyn.parameters(m)
        for q, qd, qdd, _, _ in random_states(m.n):
            Y = eldyn.recursive.inverse_dynamics_regressor(m, q, qd, qdd)
            assert Y.shape == (m.n, eldyn.num_parameters(m))
            tau = eldyn.recursive.inverse_dynamics(m, q, qd, qdd)
            assert_rel(Y @ pi, tau, "Y pi (recursive)")
            Y_lag = eldyn.lagrange.inverse_dynamics_regressor(m, q, qd, qdd)
            assert_rel(Y_lag, Y, "Y (lagrange) against Y (recursive)")
            assert_rel(Y_lag @ pi, tau, "Y pi (lagrange)")


def test_slotine_li_regressor(model):
    m = with_joint_terms(model)
    pi = eldyn.parameters(m)
    for q, qd, qdd, qd_r, qdd_r in random_states(m.n):
        Y = eldyn.recursive.slotine_li_regressor(m, q, qd, qd_r, qdd_r)
        assert_rel(eldyn.lagrange.slotine_li_regressor(m, q, qd, qd_r, qdd_r), Y,
                   "Slotine-Li Y (lagrange) against (recursive)")
        # qd_r = qd, qdd_r = qdd: the inverse-dynamics regressor
        assert_rel(eldyn.recursive.slotine_li_regressor(m, q, qd, qd, qdd),
                   eldyn.recursive.inverse_dynamics_regressor(m, q, qd, qdd),
                   "Slotine-Li Y at the state's rates")
        if m.has_mimic_joints:
            continue  # a mimic joint's friction acts at its own rate (the C++ tests cover it)
        want = (eldyn.crba(m, q) @ qdd_r + eldyn.coriolis_matrix(m, q, qd) @ qd_r +
                eldyn.gravity(m, q) + m.viscous_friction * qd_r +
                np.where(qd > 0, m.coulomb_friction_pos, 0.0) +
                np.where(qd < 0, m.coulomb_friction_neg, 0.0) + m.friction_offset)
        assert_rel(Y @ pi, want, "Slotine-Li Y pi")


def test_momentum_and_energy_regressors(model):
    m = with_joint_terms(model)
    pi = eldyn.parameters(m)
    P = eldyn.num_parameters(m)
    for q, qd, _, _, _ in random_states(m.n):
        Mqd = eldyn.crba(m, q) @ qd
        for path_ in (eldyn.recursive, eldyn.lagrange):
            Y_p = path_.momentum_regressor(m, q, qd)
            assert Y_p.shape == (m.n, P)
            assert_rel(Y_p @ pi, Mqd, "Y_p pi (%s)" % path_.__name__)
            y_E = path_.energy_regressor(m, q, qd)
            assert y_E.shape == (P,)
            E = eldyn.lagrange.kinetic_energy(m, q, qd) + eldyn.lagrange.potential_energy(m, q)
            assert_rel(y_E @ pi, E, "y_E pi (%s)" % path_.__name__)
            assert not np.any(y_E[11 * m.num_bodies:]), "friction columns of y_E"
        assert_rel(eldyn.momentum_regressor(m, q, qd) @ pi, eldyn.generalized_momentum(m, q, qd),
                   "Y_p pi against generalized_momentum")


def test_top_level_names_are_the_recursive_ones():
    for name in ("inverse_dynamics_regressor", "slotine_li_regressor", "momentum_regressor",
                 "energy_regressor"):
        assert getattr(eldyn, name) is getattr(eldyn.recursive, name)


def test_a_data_of_ones_own(panda):
    q, qd, qdd, _, _ = random_states(panda.n)[0]
    data = eldyn.Data(panda)
    np.testing.assert_array_equal(
        eldyn.inverse_dynamics_regressor(panda, q, qd, qdd, data=data),
        eldyn.inverse_dynamics_regressor(panda, q, qd, qdd))
    np.testing.assert_array_equal(eldyn.lagrange.energy_regressor(panda, q, qd, data=data),
                                  eldyn.lagrange.energy_regressor(panda, q, qd))


def test_with_parameters_round_trip(model):
    pi = eldyn.parameters(model)
    scaled = model.with_parameters(1.2 * pi)
    assert_rel(eldyn.parameters(scaled), 1.2 * pi, "parameters(with_parameters(1.2 pi))")
    assert scaled.n == model.n and scaled.link_names == model.link_names
    np.testing.assert_allclose(scaled.masses, 1.2 * model.masses, rtol=1e-14)
    q, qd, qdd, _, _ = random_states(model.n)[0]
    # the dynamics are linear in pi
    assert_rel(eldyn.rnea(scaled, q, qd, qdd), 1.2 * eldyn.rnea(model, q, qd, qdd),
               "rnea(1.2 pi)")
    assert_rel(eldyn.parameters(model.with_parameters(pi.tolist())), pi, "pi as a list")


def test_a_model_loaded_with_nonphysical_inertia():
    """The regressors hold for any parameters; with_parameters takes the model's own back (its
    inconsistent links were accepted when it was loaded), but no first moment on a massless link."""
    puma = eldyn.load(path("models/puma560.yaml"), allow_nonphysical_inertia=True)
    pi = eldyn.parameters(puma)
    for q, qd, qdd, _, _ in random_states(puma.n):
        assert_rel(eldyn.inverse_dynamics_regressor(puma, q, qd, qdd) @ pi,
                   eldyn.rnea(puma, q, qd, qdd), "Y pi (puma560)")
    same = puma.with_parameters(pi)
    assert_rel(eldyn.parameters(same), pi, "pi round trip (puma560)")
    bad = pi.copy()
    bad[1] = 0.1  # link 1 is massless in the published table
    assert pi[0] == 0
    with pytest.raises(eldyn.ArgumentError, match="^model 'puma560': with_parameters: link '"):
        puma.with_parameters(bad)


def test_with_parameters_refuses_inconsistent_links(panda):
    pi = eldyn.parameters(panda)
    link = panda.link_names[3]
    bad = pi.copy()
    bad[10 * 3 + 4] = -abs(bad[10 * 3 + 4]) - 1.0  # a negative Ixx
    with pytest.raises(eldyn.ArgumentError, match="link '%s'" % link):
        panda.with_parameters(bad)
    bad = pi.copy()
    bad[10 * 2] = -1.0  # a negative mass
    with pytest.raises(eldyn.ArgumentError, match="link '%s'" % panda.link_names[2]):
        panda.with_parameters(bad)
    nb = panda.num_bodies
    bad = pi.copy()
    bad[11 * nb + 4 * 1] = -0.1  # a negative viscous friction
    with pytest.raises(eldyn.ArgumentError, match="joint '%s'" % panda.bodies[1].joint_name):
        panda.with_parameters(bad)
    bad = pi.copy()
    bad[10 * nb] = -0.1  # a negative rotor inertia
    with pytest.raises(eldyn.ArgumentError, match="rotor inertia"):
        panda.with_parameters(bad)
    with pytest.raises(eldyn.ArgumentError, match=r"^pi: expected 105 values, got 104"):
        panda.with_parameters(pi[1:])
    bad = pi.copy()
    bad[5] = np.nan
    with pytest.raises(eldyn.ArgumentError, match=r"pi\[5\] is not a finite number"):
        panda.with_parameters(bad)
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(panda.with_parameters(pi))


def test_inertial_consistency(panda):
    pi = eldyn.parameters(panda)
    for i in range(panda.num_bodies):
        assert eldyn.inertial_consistency_problem(pi[10 * i:10 * i + 10]) == ""
        assert eldyn.pseudo_inertia_min_eigenvalue(pi[10 * i:10 * i + 10]) >= 0
    bad = pi[:10].copy()
    bad[0] = -1.0
    assert eldyn.inertial_consistency_problem(bad) != ""
    bad = pi[:10].copy()
    bad[4] = -1.0
    assert eldyn.inertial_consistency_problem(bad) != ""
    assert eldyn.pseudo_inertia_min_eigenvalue(bad) < 0
    assert eldyn.inertial_consistency_problem(np.zeros(10)) == ""  # the massless body
    with pytest.raises(eldyn.ArgumentError, match="^pi: expected 10 values, got 9"):
        eldyn.inertial_consistency_problem(pi[:9])


def test_selected_parameters(panda):
    P = eldyn.num_parameters(panda)
    assert P == 105
    assert eldyn.selected_parameters(panda) == list(range(70))
    assert len(eldyn.selected_parameters(panda, inertial=True, rotor=True,
                                         friction="coulomb-viscous")) == 105
    sel = eldyn.selected_parameters(panda, inertial=True, friction="viscous")
    assert len(sel) == 77 and sel == sorted(sel)
    names = eldyn.parameter_names(panda)
    assert all(names[i].startswith("fv_") for i in sel[70:])
    assert eldyn.selected_parameters(panda, inertial=False, rotor=True) == list(range(70, 77))
    assert eldyn.selected_parameters(panda, inertial=False) == []
    with pytest.raises(eldyn.ArgumentError, match="coulomb-viscous"):
        eldyn.selected_parameters(panda, friction="coulomb")
    with pytest.raises(ValueError):
        eldyn.selected_parameters(panda, friction="")


def test_regressor_argument_errors(panda):
    q, qd, qdd, qd_r, qdd_r = random_states(panda.n)[0]
    with pytest.raises(eldyn.ArgumentError, match="^q: expected 7 values, got 6"):
        eldyn.inverse_dynamics_regressor(panda, q[1:], qd, qdd)
    with pytest.raises(eldyn.ArgumentError, match="^qdd: expected 7 values, got 6"):
        eldyn.lagrange.inverse_dynamics_regressor(panda, q, qd, qdd[1:])
    with pytest.raises(eldyn.ArgumentError, match="^qd_r: expected 7 values, got 8"):
        eldyn.slotine_li_regressor(panda, q, qd, np.append(qd_r, 0), qdd_r)
    with pytest.raises(eldyn.ArgumentError, match=r"^qdd_r: expected a 1-D array of 7 values"):
        eldyn.lagrange.slotine_li_regressor(panda, q, qd, qd_r, qdd_r[:, None])
    bad = qd.copy()
    bad[2] = np.inf
    with pytest.raises(eldyn.ArgumentError, match=r"qd\[2\] is not a finite number"):
        eldyn.energy_regressor(panda, q, bad)
    with pytest.raises(TypeError, match="^q: expected an array of numbers"):
        eldyn.momentum_regressor(panda, "abc", qd)


@pytest.mark.parametrize("file", ["models/panda.urdf", "bench/models/tree20.urdf"])
def test_batch_regressors_equal_single_calls(file):
    model = eldyn.load(path(file))
    n, P = model.n, eldyn.num_parameters(model)
    rng = np.random.default_rng(11)
    Q, QD, QDD, QD_R, QDD_R = (rng.uniform(-1, 1, (130, n)) for _ in range(5))
    Y = eldyn.batch.inverse_dynamics_regressor(model, Q, QD, QDD, threads=2)
    assert Y.shape == (130, n, P)
    want = np.array([eldyn.inverse_dynamics_regressor(model, *row) for row in zip(Q, QD, QDD)])
    assert np.array_equal(Y, want)
    np.testing.assert_array_equal(eldyn.batch.inverse_dynamics_regressor(model, Q, QD, QDD,
                                                                          threads=1), Y)
    Ysl = eldyn.batch.slotine_li_regressor(model, Q, QD, QD_R, QDD_R)
    want = np.array([eldyn.slotine_li_regressor(model, *row)
                     for row in zip(Q, QD, QD_R, QDD_R)])
    assert np.array_equal(Ysl, want)
    out = np.empty((130, n, P))
    assert eldyn.batch.inverse_dynamics_regressor(model, Q, QD, QDD, out=out) is out
    assert np.array_equal(out, Y)
    assert eldyn.batch.inverse_dynamics_regressor(model, Q[:0], QD[:0], QDD[:0]).shape == (0, n, P)


def test_batch_regressor_errors(panda):
    rng = np.random.default_rng(2)
    Q, QD, QDD = (rng.uniform(-1, 1, (10, 7)) for _ in range(3))
    with pytest.raises(eldyn.ArgumentError, match=r"^QDD: expected shape \(10, 7\), got \(9, 7\)$"):
        eldyn.batch.inverse_dynamics_regressor(panda, Q, QD, QDD[1:])
    with pytest.raises(eldyn.ArgumentError, match=r"^out: .*shape \(10, 7, 105\), got shape \(10, 7, 7\)"):
        eldyn.batch.inverse_dynamics_regressor(panda, Q, QD, QDD, out=np.empty((10, 7, 7)))
    QD[4, 1] = np.nan
    with pytest.raises(eldyn.ArgumentError, match=r"^states\[4\]: qd\[1\] is not a finite number"):
        eldyn.batch.slotine_li_regressor(panda, Q, QD, QD, QDD)
