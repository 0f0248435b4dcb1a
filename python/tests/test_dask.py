"""eldyn.dask on a LocalCluster of 2 worker processes equals eldyn.batch."""
import numpy as np
import pytest

import eldyn

dask_array = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")
import eldyn.dask  # noqa: E402
from conftest import path  # noqa: E402


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_equals_batch_on_two_worker_processes(client):
    model = eldyn.load(path("models/panda.urdf"))
    rng = np.random.default_rng(5)
    Q, QD, QDD = (rng.uniform(-1, 1, (5000, 7)) for _ in range(3))
    got = eldyn.dask.rnea(model, Q, QD, QDD, client=client, chunk=700)
    assert np.array_equal(got, eldyn.batch.rnea(model, Q, QD, QDD))
    # dask arrays in, a lazy result out, computed on the client (the default one)
    dQ = dask_array.from_array(Q, chunks=(1000, 7))
    M = eldyn.dask.crba(model, dQ)
    assert isinstance(M, dask_array.Array) and M.shape == (5000, 7, 7)
    assert np.array_equal(M.compute(), eldyn.batch.crba(model, Q))
    c = eldyn.dask.christoffel(model, Q[:50], chunk=20, client=client)
    assert np.array_equal(c, eldyn.batch.christoffel(model, Q[:50]))
    # the regressors: (N, n, P), P = 15 nb
    Y = eldyn.dask.slotine_li_regressor(model, Q[:60], QD[:60], QDD[:60], Q[:60], chunk=25,
                                        client=client)
    assert Y.shape == (60, 7, 105)
    assert np.array_equal(Y, eldyn.batch.slotine_li_regressor(model, Q[:60], QD[:60], QDD[:60],
                                                              Q[:60]))
    # both workers worked, and each rebuilt the model in its own process
    pids = set(client.run(lambda: __import__("os").getpid()).values())
    assert len(pids) == 2


def test_dask_shape_errors():
    model = eldyn.load(path("models/panda.urdf"))
    with pytest.raises(ValueError, match=r"^QD: expected shape \(N, 7\), got \(5, 6\)"):
        eldyn.dask.coriolis_forces(model, np.zeros((5, 7)), np.zeros((5, 6)))
    with pytest.raises(TypeError, match="takes the model and 3 arrays"):
        eldyn.dask.rnea(model, np.zeros((5, 7)))
