"""eldyn.identify: the base parameters from arrays and from a CSV file (noise-free: beta to 1e-8),
the physically consistent fit (a consistent Model and its URDF, which loads with the same pi),
the validation figures, and the refusals of bad logs."""
import numpy as np
import pytest

import eldyn
from conftest import path


@pytest.fixture(scope="module")
def panda():
    return eldyn.load(path("models/panda.urdf"))


def random_log(model, N=300, seed=3, sigma=0.0, sign=1.0):
    """N random states within the limits and their torques (times sign, plus noise)."""
    rng = np.random.default_rng(seed)
    n = model.n
    lo, hi = np.asarray(model.lower_limits), np.asarray(model.upper_limits)
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    q = rng.uniform(lo, hi, (N, n))
    qd, qdd = rng.uniform(-2, 2, (N, n)), rng.uniform(-2, 2, (N, n))
    tau = sign * eldyn.batch.rnea(model, q, qd, qdd) + sigma * rng.standard_normal((N, n))
    return {"t": 0.001 * np.arange(N), "q": q, "qd": qd, "qdd": qdd, "tau": tau}


def off(model, factor=1.2):
    """The model with every body's inertial parameters scaled (still physical)."""
    pi = eldyn.parameters(model)
    pi[:10 * model.num_bodies] *= factor
    return model.with_parameters(pi)


def test_noise_free_arrays_give_the_base_parameters(panda):
    log = random_log(panda)
    for method in ("ols", "wls", "physical"):
        r = eldyn.identify(off(panda), log, method=method)
        beta_true = r["K"] @ eldyn.parameters(panda)
        assert r["beta"].shape == (len(r["base_parameters"]),)
        err = np.linalg.norm(r["beta"] - beta_true) / np.linalg.norm(beta_true)
        assert err < 1e-8, (method, err)
        assert r["training"]["relative_error"] < 1e-8
        assert r["training"]["rms_per_joint"].shape == (panda.n,)
        assert r["condition_number"] > 1
        assert r["validation"] is None
    assert r["method"] == "physical" and r["physical"] and r["solver"]


def test_physical_gives_a_consistent_model_and_its_urdf(panda):
    log = random_log(panda, N=120, seed=5, sigma=0.5)
    r = eldyn.identify(panda, log, method="physical", friction="coulomb-viscous", rotor=True)
    assert r["physical"] and r["inconsistency"] == ""
    pi = r["pi"]
    nb = panda.num_bodies
    for i in range(nb):
        assert eldyn.inertial_consistency_problem(pi[10 * i:10 * i + 10]) == ""
    assert np.all(pi[10 * nb:11 * nb] >= 0)           # rotor inertias
    f = pi[11 * nb:].reshape(nb, 4)
    assert np.all(f[:, 0] >= 0) and np.all(f[:, 1] >= 0) and np.all(f[:, 2] <= 0)
    np.testing.assert_allclose(eldyn.parameters(r["model"]), pi, rtol=0, atol=1e-12)
    back = eldyn.load_string(r["urdf"], "urdf")
    scale = np.max(np.abs(pi))
    assert np.max(np.abs(eldyn.parameters(back) - pi)) <= 1e-12 * scale


def test_an_inconsistent_fit_has_no_model():
    arm = eldyn.load(path("models/two_link.urdf"))
    r = eldyn.identify(arm, random_log(arm, sign=-1.0))  # every parameter negated
    assert not r["physical"] and r["inconsistency"]
    assert r["model"] is None and r["urdf"] is None


def test_csv_path_and_validation(panda, tmp_path):
    joints = panda.joint_names
    header = ["t"] + ["q_" + j for j in joints] + ["tau_" + j for j in joints]
    for name, seed in (("train.csv", 7), ("val.csv", 8)):
        # smooth motion: the rates and accelerations come from the filter
        t = np.arange(0, 2, 0.002)
        q = 0.5 * np.sin(np.outer(t, 0.7 + 0.3 * np.arange(panda.n)) + seed)
        w = 0.7 + 0.3 * np.arange(panda.n)
        qd = 0.5 * w * np.cos(np.outer(t, w) + seed)
        qdd = -0.5 * w * w * np.sin(np.outer(t, w) + seed)
        tau = eldyn.batch.rnea(panda, q, qd, qdd)
        np.savetxt(tmp_path / name, np.column_stack([t, q, tau]), delimiter=",",
                   header=",".join(header), comments="")
    r = eldyn.identify(panda, tmp_path / "train.csv", validate=str(tmp_path / "val.csv"))
    assert r["training"]["relative_error"] < 1e-4
    assert r["validation"]["relative_error"] < 1e-2
    assert r["validation"]["rms_per_joint"].shape == (panda.n,)
    # the filter's options reach both logs: a narrower window differentiates the sines better
    narrow = eldyn.identify(panda, tmp_path / "train.csv", validate=str(tmp_path / "val.csv"),
                            half_window=4)
    assert narrow["training"]["relative_error"] < r["training"]["relative_error"] / 5
    assert narrow["validation"]["relative_error"] < r["validation"]["relative_error"] / 5
    with pytest.raises(eldyn.ArgumentError, match="degree >= 2"):
        eldyn.identify(panda, tmp_path / "train.csv", degree=1)


def test_bad_logs_are_named(panda):
    log = random_log(panda, N=50)
    with pytest.raises(eldyn.ArgumentError, match=r"data\['q'\]: expected shape \(50, 7\)"):
        eldyn.identify(panda, dict(log, q=log["q"][:, :6]))
    with pytest.raises(eldyn.ArgumentError, match="no 'tau'"):
        eldyn.identify(panda, {"t": log["t"], "q": log["q"]})
    with pytest.raises(eldyn.ArgumentError, match="does not increase"):
        eldyn.identify(panda, dict(log, t=np.zeros(50)))
    with pytest.raises(eldyn.ArgumentError, match="unknown method 'lsq'"):
        eldyn.identify(panda, log, method="lsq")
    with pytest.raises(eldyn.ModelError, match="cannot open the log"):
        eldyn.identify(panda, "/nonexistent/log.csv")
    with pytest.raises(TypeError):
        eldyn.identify(panda, 42)
