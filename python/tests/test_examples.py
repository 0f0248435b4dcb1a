"""The examples of examples/python run and print what they say (small sizes)."""
import os
import subprocess
import sys

from conftest import SOURCE

EXAMPLES = os.path.join(SOURCE, "examples", "python")


def run(name, *args, cwd=None):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], cwd=cwd,
                          capture_output=True, text=True, check=True, timeout=120).stdout


def test_panda_mcg():
    out = run("panda_mcg.py")
    assert "M(q) =" in out and "g(q) =" in out
    assert float(out.rsplit("max |difference|:", 1)[1]) < 1e-12


def test_plot_gravity(tmp_path):
    out = run("plot_gravity.py", "--out", str(tmp_path / "g.png"))
    assert (tmp_path / "g.png").stat().st_size > 10_000 and "wrote" in out


def test_batch_sweep():
    out = run("batch_sweep.py", "--states", "20000")
    assert "equal to single calls on the first 1000: True" in out


def test_dask_sweep():
    out = run("dask_sweep.py", "--states", "40000", "--chunk", "10000")
    assert "40000 states in 4 chunks" in out
