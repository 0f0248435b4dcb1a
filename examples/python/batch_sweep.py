#!/usr/bin/env python3
"""A batch sweep: RNEA of the Panda at N random states on every core (eldyn.batch), checked
against a loop of single calls on the first states, with the throughput."""
import argparse
import os
import time

import numpy as np

import eldyn

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--states", type=int, default=1_000_000)
parser.add_argument("--threads", type=int, default=None, help="default: every core")
args = parser.parse_args()

model = eldyn.load(os.path.join(ROOT, "models", "panda.urdf"))
rng = np.random.default_rng(0)
lo, hi = model.lower_limits, model.upper_limits
Q = rng.uniform(lo, hi, (args.states, model.n))
QD, QDD = rng.uniform(-1, 1, (2, args.states, model.n))

start = time.perf_counter()
TAU = eldyn.batch.rnea(model, Q, QD, QDD, threads=args.threads)   # (N, 7) N m
seconds = time.perf_counter() - start
threads = args.threads or eldyn.batch.default_threads()
print("%d states on %d threads: %.3f s, %.2f M states/s" % (args.states, threads, seconds,
                                                          args.states / seconds / 1e6))
loop = np.array([eldyn.rnea(model, q, qd, qdd) for q, qd, qdd in zip(Q[:1000], QD, QDD)])
print("equal to single calls on the first 1000:", np.array_equal(loop, TAU[:1000]))
print("largest |tau| per joint (N m):", np.abs(TAU).max(axis=0).round(1))
