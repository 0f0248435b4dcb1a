"""eldyn.dask loads on first use: `import eldyn; eldyn.dask.rnea(...)` works as the README
writes it, and `import eldyn` alone does not import dask. Each case runs in a fresh interpreter
(this process may have imported eldyn.dask already)."""
import os
import subprocess
import sys

import pytest

import eldyn

pytest.importorskip("dask.array")

# the eldyn this suite tests, first on the child's path
PACKAGE_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(eldyn.__file__)))


def run(code):
    """Runs `code` in a new interpreter that imports the eldyn under test; its stdout."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([PACKAGE_PARENT] + [p for p in
                                         env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          check=True).stdout


def test_import_eldyn_does_not_import_dask():
    out = run("import sys, eldyn\n"
              "print('dask' in sys.modules, 'eldyn.dask' in sys.modules)")
    assert out.split() == ["False", "False"]


def test_eldyn_dask_loads_on_first_use():
    out = run("import sys, eldyn\n"
              "f = eldyn.dask.rnea\n"
              "print(f.__name__, 'eldyn.dask' in sys.modules, eldyn.dask is sys.modules['eldyn.dask'])")
    assert out.split() == ["rnea", "True", "True"]


def test_eldyn_dask_rnea_as_the_readme_writes_it():
    out = run("import numpy as np, dask.array as da, eldyn\n"
              "model = eldyn.load(%r)\n"
              "Q = np.random.default_rng(3).uniform(-1, 1, (40, model.n))\n"
              "dQ = da.from_array(Q, chunks=(16, model.n))\n"
              "TAU = eldyn.dask.rnea(model, dQ, dQ, dQ)\n"
              "print(isinstance(TAU, da.Array), np.array_equal(TAU.compute(scheduler='sync'),\n"
              "      eldyn.batch.rnea(model, Q, Q, Q)))"
              % os.path.join(os.environ.get("ELDYN_SOURCE_DIR", os.path.dirname(os.path.dirname(
                  os.path.dirname(os.path.abspath(__file__))))), "models", "panda.urdf"))
    assert out.split() == ["True", "True"]


def test_other_missing_attributes_still_raise_attribute_error():
    with pytest.raises(AttributeError, match="has no attribute 'no_such_name'"):
        eldyn.no_such_name  # noqa: B018
    assert "dask" in dir(eldyn)
