#!/usr/bin/env python3
"""The Python module's speed (docs/performance.md, "Python"): not a test.

1. Call overhead on the Panda: eldyn.rnea and eldyn.aba from Python, one state per call, beside
   the C++ time of the same algorithm on the same states (eldyn.batch with one thread: a C++
   loop over the states, the per-call cost of one Python call spread over all of them).
2. Batch throughput of RNEA on 10^6 Panda states: eldyn.batch.rnea on 1 thread and on every
   core (default), against one core's C++ throughput (the 1-thread batch); each with a new
   result array per call and with out= a reused one (no fresh pages to fault in).
3. Dask: eldyn.dask.rnea on a LocalCluster of 2 worker processes (1 thread each) on the same
   10^6 states held on the cluster, and the per-chunk overhead (many chunks of 10 states).
4. Debian's Python peers on the same states: PyKDL (python3-pykdl, ChainIdSolver_RNE on a chain
   built from the same model) and dartpy (python3-dartpy, computeInverseDynamics and
   computeForwardDynamics on the same URDF), one Python call per state, as ratios eldyn/peer.

The model is bench/models/panda.urdf (no friction: every library computes the same tau; the
results are cross-checked to 1e-9 relative before timing). Every figure is the median of
--repeats runs. Usage: bench/bench_python.py [--states N] [--repeats R] [--json FILE]
Run with the module built (PYTHONPATH=build/python) or installed."""
import argparse
import json
import os
import statistics
import sys
import time

import numpy as np

import eldyn

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "models", "panda.urdf")


def run_times(f, repeats):
    """Wall times of f() over `repeats` runs, s."""
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return times


def median_time(f, repeats):
    """Median wall time of f() over `repeats` runs, s."""
    return statistics.median(run_times(f, repeats))


def _same(block):
    """The block itself: a task that gives a persisted array new keys without copying it."""
    return block


_fresh_count = [0]


def fresh(arrays):
    """The persisted dask arrays under new names, so that a computation on them is not the
    cached result of the same computation before (dask keys are deterministic)."""
    _fresh_count[0] += 1
    return [a.map_blocks(_same, dtype=float, name="fresh-%d-%d" % (_fresh_count[0], i))
            for i, a in enumerate(arrays)]


def per_call_loop(call, rows, repeats):
    """Median time per call of call(*row) over the rows, s."""
    def run():
        for r in rows:
            call(*r)
    return median_time(run, repeats) / len(rows)


def states(model, N, seed=0):
    rng = np.random.default_rng(seed)
    Q = rng.uniform(model.lower_limits, model.upper_limits, (N, model.n))
    QD, X = rng.uniform(-1, 1, (2, N, model.n))
    return Q, QD, X


def kdl_chain(model):
    """The model as a PyKDL chain: segment i = joint i about its axis through the body origin,
    tip = the body frame, inertia about the COM in the body frame."""
    import PyKDL as kdl
    chain = kdl.Chain()
    for b in model.bodies:
        P = b.placement
        R = kdl.Rotation(*P[:3, :3].ravel())
        origin = kdl.Vector(*P[:3, 3])
        axis = kdl.Vector(*(P[:3, :3] @ b.axis))
        joint = kdl.Joint(b.joint_name, origin, axis, kdl.Joint.RotAxis)
        I = b.inertia.inertia
        inertia = kdl.RigidBodyInertia(b.inertia.mass, kdl.Vector(*b.inertia.com),
                                       kdl.RotationalInertia(I[0, 0], I[1, 1], I[2, 2],
                                                             I[0, 1], I[0, 2], I[1, 2]))
        chain.addSegment(kdl.Segment(b.name, joint, kdl.Frame(R, origin), inertia))
    return chain


def kdl_rnea(model):
    """f(q, qd, qdd) -> tau by PyKDL's ChainIdSolver_RNE, arrays converted to JntArrays."""
    import PyKDL as kdl
    chain = kdl_chain(model)
    solver = kdl.ChainIdSolver_RNE(chain, kdl.Vector(*model.gravity))
    n = model.n
    jq, jqd, jqdd, jtau = (kdl.JntArray(n) for _ in range(4))
    wrenches = [kdl.Wrench() for _ in range(chain.getNrOfSegments())]

    def call(q, qd, qdd, chain=chain):  # the solver keeps a reference to the chain: keep it alive
        for i in range(n):
            jq[i], jqd[i], jqdd[i] = q[i], qd[i], qdd[i]
        solver.CartToJnt(jq, jqd, jqdd, wrenches, jtau)
        return jtau
    return call


def dart_skeleton():
    import dartpy as dart
    loader = dart.utils.DartLoader()
    options = dart.utils.DartLoader.Options()
    options.mDefaultRootJointType = dart.utils.DartLoader.RootJointType.FIXED
    loader.setOptions(options)
    skel = loader.parseSkeleton(MODEL)
    skel.setGravity([0, 0, -9.81])
    return skel


def dart_rnea(skel):
    def call(q, qd, qdd):
        skel.setPositions(q)
        skel.setVelocities(qd)
        skel.setAccelerations(qdd)
        skel.computeInverseDynamics(False, False, False)
        return skel.getForces()
    return call


def dart_aba(skel):
    def call(q, qd, tau):
        skel.setPositions(q)
        skel.setVelocities(qd)
        skel.setForces(tau)
        skel.computeForwardDynamics()
        return skel.getAccelerations()
    return call


def close(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.abs(a - b).max() <= 1e-9 * max(1.0, np.abs(b).max())


def overhead(model, repeats, calls):
    """Part 1: ns per call of Python single calls and of C++ (1-thread batch)."""
    Q, QD, X = states(model, calls, seed=1)
    rows = [tuple(r) for r in zip(Q, QD, X)]
    out = {}
    for name, single, batch in (("rnea", eldyn.rnea, eldyn.batch.rnea),
                                ("aba", eldyn.aba, eldyn.batch.aba)):
        py = per_call_loop(lambda q, qd, x: single(model, q, qd, x), rows, repeats)
        cpp = median_time(lambda: batch(model, Q, QD, X, threads=1), repeats) / calls
        out[name] = {"python_ns": py * 1e9, "cpp_ns": cpp * 1e9, "overhead_ns": (py - cpp) * 1e9}
    return out, rows


def throughput(model, N, repeats):
    """Part 2: batch RNEA states per second on 1 thread and on every core, the runs of each
    thread count interleaved (the machine is shared: a burst of other work hits both); the
    median and the best run."""
    Q, QD, X = states(model, N, seed=2)
    counts = sorted({1, 2, eldyn.batch.default_threads()})
    out = np.empty((N, model.n))
    runs = [(k, reuse) for k in counts for reuse in (False, True)]
    times = {run: [] for run in runs}
    for _ in range(repeats):
        for k, reuse in runs:
            o = out if reuse else None
            times[(k, reuse)] += run_times(
                lambda: eldyn.batch.rnea(model, Q, QD, X, threads=k, out=o), 1)
    r = {}
    for k, reuse in runs:
        t, best = statistics.median(times[(k, reuse)]), min(times[(k, reuse)])
        r["threads_%d%s" % (k, "_out" if reuse else "")] = {
            "seconds": t, "states_per_s": N / t, "best_seconds": best, "best_states_per_s": N / best}
    return r


def dask_figures(model, N, repeats):
    """Part 3: Dask LocalCluster (2 worker processes) throughput and per-chunk overhead."""
    import dask.array as da
    from dask.distributed import Client, LocalCluster, wait
    import eldyn.dask  # noqa: F401
    Q, QD, X = states(model, N, seed=2)
    out = {}
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        for chunk in (N // 8, N // 2):
            arrays = [client.persist(da.from_array(a, chunks=(chunk, model.n))) for a in (Q, QD, X)]
            wait(arrays)
            TAU = eldyn.dask.rnea(model, *arrays)
            wait(client.persist(TAU))  # warm: the model rebuilt on each worker
            t = median_time(lambda: wait(client.persist(eldyn.dask.rnea(model, *fresh(arrays)))),
                            repeats)
            out["chunk_%d" % chunk] = {"chunks": N // chunk, "seconds": t, "states_per_s": N / t}
            assert np.array_equal(client.compute(TAU).result(), eldyn.batch.rnea(model, Q, QD, X))
        # per-chunk overhead: 400 chunks of 10 states, 2 workers
        small = [client.persist(da.from_array(a[:4000], chunks=(10, model.n))) for a in (Q, QD, X)]
        wait(small)
        wait(client.persist(eldyn.dask.rnea(model, *small)))
        t = median_time(lambda: wait(client.persist(eldyn.dask.rnea(model, *fresh(small)))), repeats)
        out["per_chunk_overhead_us"] = t / 400 * 2 * 1e6  # worker time per chunk, 2 workers
        out["small_chunks_seconds"] = t
    return out


def peers(model, rows, repeats):
    """Part 4: the same single calls through PyKDL and dartpy, ns per call."""
    out = {}
    q, qd, x = rows[0]
    try:
        kdl = kdl_rnea(model)
        tau = kdl(q, qd, x)
        assert close([tau[i] for i in range(model.n)], eldyn.rnea(model, q, qd, x)), "KDL differs"
        out["pykdl_rnea_ns"] = per_call_loop(kdl, rows, repeats) * 1e9
    except ImportError as e:
        out["pykdl"] = "not available: %s" % e
    try:
        skel = dart_skeleton()
        inv, fwd = dart_rnea(skel), dart_aba(skel)
        assert close(inv(q, qd, x), eldyn.rnea(model, q, qd, x)), "DART rnea differs"
        assert close(fwd(q, qd, x), eldyn.aba(model, q, qd, x)), "DART aba differs"
        out["dartpy_rnea_ns"] = per_call_loop(inv, rows, repeats) * 1e9
        out["dartpy_aba_ns"] = per_call_loop(fwd, rows, repeats) * 1e9
    except ImportError as e:
        out["dartpy"] = "not available: %s" % e
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--states", type=int, default=1_000_000)
    parser.add_argument("--calls", type=int, default=20_000, help="single calls per timing")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", default=None)
    parser.add_argument("--no-dask", action="store_true")
    args = parser.parse_args()
    model = eldyn.load(MODEL)
    r = {"model": MODEL, "kernel_variant": eldyn.kernel_variant(),
         "cores": eldyn.batch.default_threads(), "python": sys.version.split()[0]}
    r["overhead"], rows = overhead(model, args.repeats, args.calls)
    r["peers"] = peers(model, rows, args.repeats)
    r["batch"] = throughput(model, args.states, args.repeats)
    if not args.no_dask:
        r["dask"] = dask_figures(model, args.states, args.repeats)
    report(r)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r, f, indent=1)


def report(r):
    o, p, b = r["overhead"], r["peers"], r["batch"]
    print("Panda, kernels %s, %d cores, Python %s" % (r["kernel_variant"], r["cores"], r["python"]))
    print("| per call | Python (ns) | C++ (ns) | overhead (ns) |\n|---|---|---|---|")
    for k in ("rnea", "aba"):
        print("| %s | %.0f | %.0f | %.0f |" % (k, o[k]["python_ns"], o[k]["cpp_ns"], o[k]["overhead_ns"]))
    print("\n| peer, one Python call per state | ns per call | eldyn / peer |\n|---|---|---|")
    for key, ours in (("pykdl_rnea_ns", "rnea"), ("dartpy_rnea_ns", "rnea"), ("dartpy_aba_ns", "aba")):
        if key in p:
            print("| %s | %.0f | %.3f |" % (key[:-3], p[key], o[ours]["python_ns"] / p[key]))
    one = b["threads_1"]["states_per_s"]
    print("\n| batch RNEA, 10^6 states | median s | M states/s | × one core | best s | × one core (best) |\n|---|---|---|---|---|---|")
    for k, v in b.items():  # each against one thread with the same kind of result array
        base = b["threads_1_out" if k.endswith("_out") else "threads_1"]
        print("| %s | %.3f | %.2f | %.2f | %.3f | %.2f |" % (
            k, v["seconds"], v["states_per_s"] / 1e6, v["states_per_s"] / base["states_per_s"],
            v["best_seconds"], v["best_states_per_s"] / base["best_states_per_s"]))
    if "dask" in r:
        d = r["dask"]
        print("\n| Dask LocalCluster, 2 processes | chunks | s | M states/s | × one core |\n|---|---|---|---|---|")
        for k, v in d.items():
            if k.startswith("chunk_"):
                print("| %s | %d | %.3f | %.2f | %.2f |" % (k, v["chunks"], v["seconds"], v["states_per_s"] / 1e6, v["states_per_s"] / one))
        print("\nDask per-chunk overhead: %.0f µs of worker time per chunk (400 chunks of 10 states in %.3f s)"
              % (d["per_chunk_overhead_us"], d["small_chunks_seconds"]))


if __name__ == "__main__":
    main()
