#!/usr/bin/env python3
"""A Dask sweep: RNEA of the Panda at N random states, chunked by states, on a LocalCluster of
this machine's cores, or on a running cluster given by its scheduler's address:

    python3 dask_sweep.py --states 4000000
    dask scheduler &  dask worker tcp://HOST:8786 --nworkers 2 --nthreads 1 &   # on each machine
    python3 dask_sweep.py --scheduler tcp://HOST:8786

eldyn must be importable on every worker (bash scripts/demo, or pip install, there too). The
states are made on the workers (dask.array.random), so only the results travel back."""
import argparse
import os
import time

import dask.array as da
import numpy as np
from dask.distributed import Client, LocalCluster

import eldyn
import eldyn.dask

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--states", type=int, default=2_000_000)
    parser.add_argument("--chunk", type=int, default=250_000, help="states per task")
    parser.add_argument("--scheduler", default=None, help="address of a running scheduler")
    args = parser.parse_args()
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=os.cpu_count(), threads_per_worker=1,
                                     dashboard_address=None))
    model = eldyn.load(os.path.join(ROOT, "models", "panda.urdf"))
    shape, chunks = (args.states, model.n), (args.chunk, model.n)
    rs = da.random.RandomState(0)
    Q = rs.uniform(-1, 1, shape, chunks=chunks)
    QD = rs.uniform(-1, 1, shape, chunks=chunks)
    QDD = rs.uniform(-1, 1, shape, chunks=chunks)
    TAU = eldyn.dask.rnea(model, Q, QD, QDD)                 # lazy (N, 7)
    start = time.perf_counter()
    peak = client.compute(da.abs(TAU).max(axis=0)).result()  # reduced on the workers
    seconds = time.perf_counter() - start
    print("%d states in %d chunks on %d workers: %.2f s, %.2f M states/s" % (
        args.states, TAU.numblocks[0], len(client.scheduler_info()["workers"]), seconds,
        args.states / seconds / 1e6))
    print("largest |tau| per joint (N m):", np.round(peak, 1))
    client.close()


if __name__ == "__main__":
    main()
