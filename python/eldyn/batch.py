"""The per-state algorithms on arrays of N states, on every core.

    TAU = eldyn.batch.rnea(model, Q, QD, QDD)          # Q, QD, QDD (N, n) -> (N, n)
    M = eldyn.batch.crba(model, Q, threads=2)          # (N, n, n)
    Y = eldyn.batch.inverse_dynamics_regressor(model, Q, QD, QDD)   # (N, n, P), P = 15 nb

Each call converts its inputs to C-contiguous float64 (N, n) arrays, releases the GIL and
spreads the states over a pool of threads (`threads`, default default_threads(): every core),
each thread with its own Data; state i's result is the same bits as the single call on row i,
for any number of threads. A bad state raises the single call's exception, prefixed with its
index ("states[12]: q[3] is not a finite number (nan)"). `out=` takes a writable C-contiguous
float64 array of the result's shape and fills it in place (returned): a sweep that reuses its
buffers allocates nothing per call.
"""
from ._eldyn import batch as _core

default_threads = _core.default_threads
set_default_threads = _core.set_default_threads
rnea = _core.rnea
aba = _core.aba
crba = _core.crba
gravity = _core.gravity
minv = _core.minv
jacobians = _core.jacobians
christoffel = _core.christoffel
coriolis_forces = _core.coriolis_forces
bias_forces = _core.bias_forces
coriolis_matrix = _core.coriolis_matrix
mass_matrix_dot = _core.mass_matrix_dot
inverse_dynamics_regressor = _core.inverse_dynamics_regressor
slotine_li_regressor = _core.slotine_li_regressor
task_space_inertia = _core.task_space_inertia


def rnea_derivatives(model, Q, QD, QDD, threads=None, out=None):
    """(dtau_dq, dtau_dqd), each (N, n, n): the derivatives of inverse dynamics of each state
    (recursive.inverse_dynamics_derivatives); out: an (N, 2, n, n) buffer, filled in place."""
    both = _core.rnea_derivatives(model, Q, QD, QDD, threads=threads, out=out)
    return both[:, 0], both[:, 1]


def aba_derivatives(model, Q, QD, TAU, threads=None, out=None):
    """(dqdd_dq, dqdd_dqd), each (N, n, n): the derivatives of forward dynamics of each state
    (recursive.forward_dynamics_derivatives); out: an (N, 2, n, n) buffer, filled in place."""
    both = _core.aba_derivatives(model, Q, QD, TAU, threads=threads, out=out)
    return both[:, 0], both[:, 1]


#: every batch function of (N, n) inputs and one result shaped in terms of n and P = 15 nb (what
#: eldyn.dask wraps): name -> (input names, result shape after N); the derivatives, a pair of
#: results, are not here
FUNCTIONS = {
    "rnea": (("Q", "QD", "QDD"), ("n",)),
    "aba": (("Q", "QD", "TAU"), ("n",)),
    "crba": (("Q",), ("n", "n")),
    "gravity": (("Q",), ("n",)),
    "minv": (("Q",), ("n", "n")),
    "jacobians": (("Q",), (6, "n")),
    "christoffel": (("Q",), ("n", "n", "n")),
    "coriolis_forces": (("Q", "QD"), ("n",)),
    "bias_forces": (("Q", "QD"), ("n",)),
    "coriolis_matrix": (("Q", "QD"), ("n", "n")),
    "mass_matrix_dot": (("Q", "QD"), ("n", "n")),
    "inverse_dynamics_regressor": (("Q", "QD", "QDD"), ("n", "P")),
    "slotine_li_regressor": (("Q", "QD", "QD_R", "QDD_R"), ("n", "P")),
}
