"""eldyn.batch: equal to a Python loop of single calls; the same bits on 1 and 2 threads;
shapes and errors."""
import numpy as np
import pytest

import eldyn
from conftest import path

SINGLE = {"rnea": eldyn.rnea, "aba": eldyn.aba, "crba": eldyn.crba, "gravity": eldyn.gravity,
          "minv": eldyn.minv, "jacobians": eldyn.jacobians, "christoffel": eldyn.christoffel,
          "coriolis_forces": eldyn.coriolis_forces, "bias_forces": eldyn.bias_forces,
          "coriolis_matrix": eldyn.coriolis_matrix, "mass_matrix_dot": eldyn.mass_matrix_dot,
          "inverse_dynamics_regressor": eldyn.inverse_dynamics_regressor,
          "slotine_li_regressor": eldyn.slotine_li_regressor}


@pytest.fixture(scope="module", params=["models/panda.urdf", "bench/models/tree20.urdf"])
def model(request):
    return eldyn.load(path(request.param))


def inputs(model, N, seed=3):
    rng = np.random.default_rng(seed)
    return [rng.uniform(-1, 1, (N, model.n)) for _ in range(4)]


@pytest.mark.parametrize("name", sorted(eldyn.batch.FUNCTIONS))
def test_batch_equals_a_loop_of_single_calls(model, name):
    args, _ = eldyn.batch.FUNCTIONS[name]
    X = inputs(model, 150)[:len(args)]
    got = getattr(eldyn.batch, name)(model, *X)
    want = np.array([SINGLE[name](model, *row) for row in zip(*X)])
    assert got.shape == want.shape and np.array_equal(got, want)


@pytest.mark.parametrize("name", ["rnea", "aba", "crba", "coriolis_matrix"])
def test_thread_pool_gives_the_bits_of_one_thread(model, name):
    args, _ = eldyn.batch.FUNCTIONS[name]
    X = inputs(model, 3000)[:len(args)]
    f = getattr(eldyn.batch, name)
    one = f(model, *X, threads=1)
    assert np.array_equal(f(model, *X, threads=2), one)
    assert np.array_equal(f(model, *X, threads=3), one)
    assert np.array_equal(f(model, *X), one)


def test_array_likes_and_empty_batches(model):
    Q, QD, QDD, _ = inputs(model, 4)
    want = eldyn.batch.rnea(model, Q, QD, QDD)
    assert np.array_equal(eldyn.batch.rnea(model, Q.tolist(), np.asfortranarray(QD), QDD), want)
    assert eldyn.batch.rnea(model, Q[:0], QD[:0], QDD[:0]).shape == (0, model.n)
    assert eldyn.batch.christoffel(model, Q).shape == (4, model.n, model.n, model.n)
    assert eldyn.batch.jacobians(model, Q).shape == (4, 6, model.n)


def test_batch_errors(model):
    n = model.n
    Q, QD, QDD, _ = inputs(model, 10)
    with pytest.raises(eldyn.ArgumentError, match=r"^Q: expected shape \(N, %d\), got \(10, %d\)$" % (n, n - 1)):
        eldyn.batch.rnea(model, Q[:, 1:], QD, QDD)
    with pytest.raises(eldyn.ArgumentError, match=r"^QD: expected shape \(10, %d\), got \(9, %d\)$" % (n, n)):
        eldyn.batch.rnea(model, Q, QD[1:], QDD)
    with pytest.raises(eldyn.ArgumentError, match=r"^Q: expected shape \(N, %d\), got \(%d,\)$" % (n, n)):
        eldyn.batch.crba(model, Q[0])
    Q[7, 2] = np.inf
    Q[9, 0] = np.nan
    with pytest.raises(eldyn.ArgumentError, match=r"^states\[7\]: q\[2\] is not a finite number"):
        eldyn.batch.rnea(model, Q, QD, QDD, threads=2)
    with pytest.raises(eldyn.ArgumentError, match="^threads: expected at least 1, got 0"):
        eldyn.batch.gravity(model, Q, threads=0)


def test_default_threads():
    import os
    assert eldyn.batch.default_threads() == os.cpu_count()


def _child_batch(path_, conn):
    model = eldyn.load(path_)
    Q, QD, QDD, _ = inputs(model, 500)
    conn.send(eldyn.batch.rnea(model, Q, QD, QDD, threads=2))


def test_batch_in_a_forked_child():
    """A process forked after batch calls (multiprocessing's default on Linux) has none of the
    pool's threads: its batch calls start a pool of their own instead of waiting forever."""
    import multiprocessing
    f = path("models/panda.urdf")
    model = eldyn.load(f)
    Q, QD, QDD, _ = inputs(model, 500)
    want = eldyn.batch.rnea(model, Q, QD, QDD, threads=2)
    ctx = multiprocessing.get_context("fork")
    parent, child = ctx.Pipe()
    p = ctx.Process(target=_child_batch, args=(f, child))
    p.start()
    assert parent.poll(60), "the forked child's batch call did not return"
    assert np.array_equal(parent.recv(), want)
    p.join(10)


def test_out_arrays_are_filled_in_place(model):
    Q, QD, QDD, _ = inputs(model, 300)
    want = eldyn.batch.rnea(model, Q, QD, QDD)
    out = np.full((300, model.n), np.nan)
    got = eldyn.batch.rnea(model, Q, QD, QDD, out=out, threads=2)
    assert got is out and np.array_equal(out, want)
    M = np.empty((300, model.n, model.n))
    assert eldyn.batch.crba(model, Q, out=M) is M and np.array_equal(M, eldyn.batch.crba(model, Q))
    with pytest.raises(eldyn.ArgumentError, match=r"^out: expected a writable C-contiguous float64 "
                                                  r"array of shape \(300, %d\), got shape \(300, %d\)$"
                                                  % (model.n, model.n + 1)):
        eldyn.batch.rnea(model, Q, QD, QDD, out=np.empty((300, model.n + 1)))
    with pytest.raises(eldyn.ArgumentError, match="^out: expected"):
        eldyn.batch.gravity(model, Q, out=np.empty((300, model.n), dtype=np.float32))
    ro = np.empty((300, model.n))
    ro.flags.writeable = False
    with pytest.raises(eldyn.ArgumentError, match="got a read-only array$"):
        eldyn.batch.gravity(model, Q, out=ro)
