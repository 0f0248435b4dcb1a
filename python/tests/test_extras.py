"""Control, simulation and (when built) the closed form from Python."""
import numpy as np
import pytest

import eldyn
from conftest import path


@pytest.fixture(scope="module")
def panda():
    return eldyn.load(path("models/panda.urdf"))


def test_computed_torque_is_rnea_of_the_commanded_acceleration(panda):
    n = panda.n
    q, qd = np.linspace(-0.5, 0.5, n), np.linspace(0.2, -0.2, n)
    q_d, qd_d, qdd_d = q + 0.1, qd * 0, np.full(n, 0.3)
    kp, kd = np.full(n, 100.0), np.full(n, 20.0)
    ctrl = eldyn.control.ComputedTorque(panda, kp, kd)
    a = qdd_d + kd * (qd_d - qd) + kp * (q_d - q)
    np.testing.assert_allclose(ctrl.torque(q, qd, q_d, qd_d, qdd_d), eldyn.rnea(panda, q, qd, a),
                               rtol=1e-14, atol=1e-12)
    pd = eldyn.control.PdGravity(panda, kp, kd)
    np.testing.assert_allclose(pd.torque(q, qd, q_d), kp * 0.1 - kd * qd + eldyn.gravity(panda, q),
                               rtol=1e-14, atol=1e-12)
    assert pd.name == "pd-gravity" and ctrl.n == n


def test_trajectories(panda):
    q0, q1 = np.zeros(7), np.ones(7)
    tr = eldyn.control.Quintic(q0, q1, 2.0)
    q, qd, qdd = tr.evaluate(1.0)
    np.testing.assert_allclose(q, 0.5 * q1, rtol=1e-15)
    assert np.array_equal(eldyn.control.Setpoint(q1).evaluate(3.0)[0], q1)
    s = eldyn.control.Sinusoid(q0, q1, np.full(7, 0.25))
    np.testing.assert_allclose(s.evaluate(1.0)[0], q1, rtol=1e-15)


def test_simulate_tracks_and_balances_energy(panda):
    q0 = np.array([0.1, -0.4, 0.2, -2.0, 0.3, 1.6, 0.5])
    kp, kd = np.full(7, 400.0), np.full(7, 40.0)
    ctrl = eldyn.control.ComputedTorque(panda, kp, kd)
    traj = eldyn.control.Quintic(q0, q0 + 0.2, 0.5)
    run = eldyn.simulate(panda, q0, controller=ctrl, trajectory=traj, duration=1.0, dt=1e-3)
    assert run["t"].shape == (1001,) and run["q"].shape == (1001, 7)
    assert np.abs(run["q"][-1] - (q0 + 0.2)).max() < 1e-6
    # E(t) - E(0) = W(t) to the integrator's accuracy
    assert np.abs(run["energy"] - run["energy"][0] - run["work"]).max() < 1e-6
    assert run["report"]["steps"] == 1000 and not run["report"]["stopped"]
    free = eldyn.simulate(panda, q0, integrator="rk45", duration=0.2, friction=False)
    assert np.abs(free["energy"] - free["energy"][0]).max() < 1e-6
    with pytest.raises(eldyn.ArgumentError, match="integrator"):
        eldyn.simulate(panda, q0, integrator="leapfrog")


@pytest.mark.skipif(not eldyn.has_symbolic, reason="built without GiNaC")
def test_derive_and_codegen_two_link():
    model = eldyn.load(path("models/two_link.urdf"))
    d = eldyn.derive(model)
    q, qd, qdd = np.array([0.3, -0.7]), np.array([0.5, 0.2]), np.array([1.0, -1.0])
    v = d.evaluate(q, qd, qdd)
    # the closed form has the model's numbers rounded to 12 digits
    np.testing.assert_allclose(v["M"], eldyn.crba(model, q), rtol=1e-10)
    np.testing.assert_allclose(v["tau"], eldyn.rnea(model, q, qd, qdd), rtol=1e-10)
    np.testing.assert_allclose(v["christoffel"], eldyn.christoffel(model, q), rtol=1e-10, atol=1e-12)
    assert len(d.M) == 2 and "c2" in d.M[0][0]
    assert "\\begin{document}" in d.report("latex")
    code = eldyn.codegen(model, "two_link")
    assert "two_link_mass_matrix" in code["header"] and code["n"] == 2
    assert {f["name"] for f in code["functions"]} >= {"two_link_mass_matrix", "two_link_gravity"}
    assert code["parameters"] == [] and all(f["from"] for f in code["functions"])
    sym = eldyn.codegen(model, "two_link_p", source="recursive", symbolic_parameters=True)
    assert len(sym["parameters"]) > 0 and "const double* p" in sym["header"]
    short = eldyn.derive(model, closed_form_dynamics=False)
    assert short.tau == [] and set(short.evaluate(q)) == {"M", "g"}
    np.testing.assert_allclose(short.evaluate(q)["M"], v["M"], rtol=1e-15)


def test_identities_hold_on_both_paths_and_the_alternative_c_fails_skew(panda):
    q = np.array([0.1, -0.4, 0.2, -2.0, 0.3, 1.6, 0.5])
    qd, qdd = np.linspace(-1, 1, 7), np.full(7, 0.3)
    for path_ in ("recursive", "lagrange"):
        results = eldyn.identities.check(panda, q, qd, qdd, path=path_)
        assert len(results) >= 7 and all(r["passes"] for r in results), results
    alt = eldyn.identities.check(panda, q, qd, qdd, path="lagrange", factorization="alternative")
    assert any(r["expected_to_fail"] and not r["passes"] for r in alt)


def test_controllers_and_trajectories_by_name_are_the_librarys():
    """eldyn.control.make_controller / make_trajectory: the names and defaults of
    `eldyn simulate` (control/factory.hpp), the classes they make, and their messages."""
    model = eldyn.load(path("models/panda.urdf"))
    n = model.n
    assert eldyn.control.controller_names() == ["none", "pd-gravity", "computed-torque",
                                                "slotine-li", "adaptive-slotine-li", "osc",
                                                "impedance", "task-passivity"]
    assert "quintic" in eldyn.control.trajectory_names()
    assert "file" in eldyn.control.trajectory_names()
    adaptive = eldyn.control.make_controller("adaptive-slotine-li", model, gamma=2,
                                             true_parameters=eldyn.parameters(model))
    assert isinstance(adaptive, eldyn.control.AdaptiveSlotineLi)
    assert adaptive.gamma == 2 and adaptive.state_size == 11 * n
    np.testing.assert_array_equal(adaptive.state,
                                  eldyn.parameters(model)[adaptive.estimated_parameters])
    assert adaptive.lyapunov(np.full(n, 0.2), np.zeros(n), np.full(n, 0.2)) == 0
    q = np.full(n, 0.2)
    pd = eldyn.control.make_controller("pd-gravity", model, omega=5, q=q)
    assert isinstance(pd, eldyn.control.PdGravity)
    kp, kd = eldyn.control.inertia_scaled_gains(model, q, 5)
    same = eldyn.control.PdGravity(model, kp, kd)
    x, v = np.full(n, 0.1), np.full(n, -0.3)
    np.testing.assert_array_equal(pd.torque(x, v, q), same.torque(x, v, q))
    assert eldyn.control.make_controller("none", model) is None
    with pytest.raises(eldyn.ArgumentError, match=r"unknown controller 'pid' \(valid: none, "):
        eldyn.control.make_controller("pid", model)
    quintic = eldyn.control.make_trajectory("quintic", q0=np.zeros(n), q_goal=q, tf=1.5)
    assert isinstance(quintic, eldyn.control.Quintic)
    np.testing.assert_allclose(quintic.evaluate(1.5)[0], q, rtol=0, atol=1e-15)
    with pytest.raises(eldyn.ArgumentError, match="q_goal: needed by trajectory quintic"):
        eldyn.control.make_trajectory("quintic", q0=np.zeros(n))
    # PD + gravity on a model 10 % off settles at Kp^-1 (g^ - g)(q) from the set point
    wrong = eldyn.control.with_parameter_error(model, 10, 1)
    offset = eldyn.control.pd_gravity_offset(model, wrong, kp, q)
    np.testing.assert_allclose(offset, (eldyn.gravity(wrong, q) - eldyn.gravity(model, q)) / kp,
                               rtol=1e-12, atol=0)


@pytest.mark.skipif(not eldyn.has_symbolic, reason="built without GiNaC")
def test_codegen_regressor_and_derivatives_compile_and_agree(tmp_path):
    """eldyn.codegen(..., regressor=True, derivatives=True): the generated C, compiled and called
    through ctypes, against eldyn's inverse_dynamics_regressor and rnea_derivatives / aba_derivatives
    on the two-link arm (the numbers folded in are rounded to 12 digits)."""
    import ctypes
    import shutil
    import subprocess
    compiler = shutil.which("g++") or shutil.which("c++")
    if compiler is None:
        pytest.skip("no C++ compiler")
    model = eldyn.load(path("models/two_link.urdf"))
    code = eldyn.codegen(model, "tl", regressor=True, derivatives=True)
    names = {f["name"] for f in code["functions"]}
    assert names >= {"tl_regressor", "tl_base_regressor", "tl_inverse_dynamics_derivatives",
                     "tl_forward_dynamics_derivatives"}
    assert len(code["base_parameters"]) == 13
    (tmp_path / "tl.h").write_text(code["header"])
    (tmp_path / "tl.cpp").write_text(code["source"])
    lib = tmp_path / "libtl.so"
    subprocess.run([compiler, "-O1", "-shared", "-fPIC", "-o", str(lib), str(tmp_path / "tl.cpp")],
                   check=True, cwd=tmp_path)
    c = ctypes.CDLL(str(lib))
    n, P = 2, 30

    def call(fn, inputs, shapes):
        outs = [np.zeros(s) for s in shapes]
        args = [np.ascontiguousarray(x, dtype=float).ctypes.data_as(ctypes.c_void_p) for x in inputs]
        args += [o.ctypes.data_as(ctypes.c_void_p) for o in outs]
        getattr(c, fn)(*args)
        return outs

    q, qd, qdd = np.array([0.3, -0.7]), np.array([0.5, 0.2]), np.array([1.0, -1.0])
    (Y,) = call("tl_regressor", [q, qd, qdd], [(P * n,)])
    np.testing.assert_allclose(Y.reshape(P, n).T, eldyn.inverse_dynamics_regressor(model, q, qd, qdd),
                               rtol=1e-10, atol=1e-10)
    dq, dqd = call("tl_inverse_dynamics_derivatives", [q, qd, qdd], [(n, n), (n, n)])
    want_dq, want_dqd, _ = eldyn.rnea_derivatives(model, q, qd, qdd)
    np.testing.assert_allclose(dq, want_dq, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(dqd, want_dqd, rtol=1e-10, atol=1e-10)
    tau = eldyn.rnea(model, q, qd, qdd)
    fq, fqd, Minv = call("tl_forward_dynamics_derivatives", [q, qd, tau], [(n, n), (n, n), (n, n)])
    want_fq, want_fqd, want_Minv = eldyn.aba_derivatives(model, q, qd, tau)
    np.testing.assert_allclose(fq, want_fq, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(fqd, want_fqd, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(Minv, want_Minv, rtol=1e-10, atol=1e-10)
