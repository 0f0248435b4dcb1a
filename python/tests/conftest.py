"""Shared fixtures of the pytest suite: the models (bundled, real, random), random states, and
the C++ values of the oracle program (oracle.cpp) at those states."""
import json
import math
import os
import random
import subprocess

import numpy as np
import pytest

import eldyn

SOURCE = os.environ.get("ELDYN_SOURCE_DIR",
                        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
ORACLE = os.environ.get("ELDYN_PY_ORACLE", os.path.join(SOURCE, "build", "python", "eldyn_py_oracle"))
MODELS = os.path.join(SOURCE, "models")
DATA = os.path.join(SOURCE, "tests", "data")

# (file, loader options): every bundled robot, the bench's chain and tree, MJCF, URDF options
CASES = {
    "panda": ("models/panda.urdf", {}),
    "ur5": ("models/ur5.urdf", {}),
    "iiwa14": ("models/iiwa14.urdf", {}),
    "two_link": ("models/two_link.urdf", {}),
    "puma560": ("models/puma560.yaml", {"allow_nonphysical_inertia": True}),
    "puma560_akb": ("models/puma560_akb.yaml", {"allow_nonphysical_inertia": True}),
    "stanford": ("models/stanford.yaml", {"allow_nonphysical_inertia": True}),
    "chain10": ("bench/models/chain10.urdf", {}),
    "tree20": ("bench/models/tree20.urdf", {}),
    "panda_mimic": ("tests/data/real/erd_panda.urdf", {}),
    "panda_tips_locked": ("tests/data/real/erd_panda.urdf",
                          {"root": "panda_link0", "tips": ["panda_link8"],
                           "locked_joints": {"panda_joint7": 0.3}, "gravity": [0.0, 1.0, -9.0]}),
}
if eldyn.mjcf_supported():
    CASES["panda_mjcf"] = ("tests/data/mjcf/panda.xml", {})


def path(rel):
    return os.path.join(SOURCE, rel)


def random_urdf(seed, nb=6):
    """A random tree of nb bodies: random parents, placements, axes, revolute and prismatic
    joints, physical inertias (positive principal moments obeying the triangle inequality)."""
    rng = random.Random(seed)
    r = lambda: rng.uniform(-1, 1)
    out = ['<robot name="random%d">' % seed, '<link name="l0"/>']
    for i in range(1, nb + 1):
        parent = rng.randrange(0, i) if i > 1 else 0
        a, b = rng.uniform(0.1, 1), rng.uniform(0.1, 1)
        c = rng.uniform(abs(a - b) + 0.01, a + b)
        out.append('<link name="l%d"><inertial><origin xyz="%r %r %r" rpy="%r %r %r"/>'
                   '<mass value="%r"/><inertia ixx="%r" ixy="0" ixz="0" iyy="%r" iyz="0" izz="%r"/>'
                   '</inertial></link>' % (i, r() * .2, r() * .2, r() * .2, r(), r(), r(),
                                           rng.uniform(0.2, 3), a, b, c))
        kind = "prismatic" if rng.random() < 0.25 else "revolute"
        ax = np.array([r(), r(), r()])
        ax /= np.linalg.norm(ax)
        out.append('<joint name="j%d" type="%s"><parent link="l%d"/><child link="l%d"/>'
                   '<origin xyz="%r %r %r" rpy="%r %r %r"/><axis xyz="%r %r %r"/>'
                   '<limit lower="-1" upper="1" effort="10" velocity="2"/></joint>'
                   % (i, kind, parent, i, r() * .3, r() * .3, r() * .3, r(), r(), r(), *ax))
    out.append("</robot>")
    return "\n".join(out)


@pytest.fixture(scope="session")
def random_models(tmp_path_factory):
    """Five random URDF files: {name: (path, options)}."""
    d = tmp_path_factory.mktemp("random")
    cases = {}
    for seed in range(5):
        p = d / ("random%d.urdf" % seed)
        p.write_text(random_urdf(seed, nb=3 + seed))
        cases["random%d" % seed] = (str(p), {})
    return cases


def states(n, count=3, seed=1):
    """count random states (q, qd, qdd, tau), each (n,)."""
    rng = np.random.default_rng(seed)
    return [tuple(rng.uniform(-1, 1, n) for _ in range(4)) for _ in range(count)]


def oracle(file, options, sts):
    """The C++ values at the states: a list of dicts of NumPy arrays (oracle.cpp)."""
    request = {"model": file, "options": options,
               "states": [{"q": list(q), "qd": list(qd), "qdd": list(qdd), "tau": list(t)}
                          for q, qd, qdd, t in sts]}
    out = subprocess.run([ORACLE], input=json.dumps(request), capture_output=True, text=True,
                         check=True).stdout
    return [{k: np.asarray(v, dtype=float) for k, v in r.items()} for r in json.loads(out)]


def assert_close(got, want, name=""):
    """|got - want| <= 1e-15 max(|want|) entrywise, and the same shape."""
    got, want = np.asarray(got), np.asarray(want)
    assert got.shape == want.shape, "%s: shape %s, want %s" % (name, got.shape, want.shape)
    scale = max(float(np.max(np.abs(want))) if want.size else 0.0, 1e-300)
    err = float(np.max(np.abs(got - want))) if want.size else 0.0
    assert err <= 1e-15 * scale, "%s: error %.3g relative to %.3g" % (name, err / scale, scale)
