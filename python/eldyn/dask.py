"""The batch functions on dask arrays, past one machine (dask.distributed).

    from dask.distributed import Client, LocalCluster
    import dask.array as da, eldyn, eldyn.dask
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))   # or Client("tcp://host:8786")
    Q = da.from_array(Q_numpy, chunks=(100_000, model.n))              # chunked by states
    TAU = eldyn.dask.rnea(model, Q, QD, QDD)                           # lazy (N, n) dask array
    tau = TAU.compute()                                                # on the client's workers
    tau = eldyn.dask.rnea(model, Q, QD, QDD, client=client)            # the same, as NumPy

Each chunk of states is one task (map_blocks) that runs eldyn.batch on the worker with
`threads` threads (default 1: the workers' own threads and processes are the parallelism).
The Model is one task of the graph, sent to each worker once (by pickle: its source text and
loader options) and rebuilt once per worker process (eldyn._rebuild caches it). Inputs may be NumPy arrays (chunked here by
`chunk` states) or dask arrays chunked along the states only.
"""
import hashlib as _hashlib

import dask as _dask
import dask.array as _da
import numpy as _np

from . import batch as _batch

_DEFAULT_CHUNK = 100_000


def _as_states(x, n, chunk, arg):
    """x as a dask array of float64 states (N, n), chunked along the states only."""
    lazy = isinstance(x, _da.Array)
    if not lazy:
        x = _np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[1] != n:
        raise ValueError("%s: expected shape (N, %d), got %s" % (arg, n, x.shape))
    return x.astype(float).rechunk({1: n}) if lazy else _da.from_array(x, chunks=(chunk, n))


def _apply(name, model, args, threads, client, chunk):
    """eldyn.batch.<name> over the chunks of args: a lazy dask array, or NumPy with a client."""
    inputs, tail = _batch.FUNCTIONS[name]
    n = model.n
    xs = [_as_states(x, n, chunk, a) for x, a in zip(args, inputs)]
    if len(xs) > 1:
        xs = _da.core.unify_chunks(*[v for x in xs for v in (x, "ij")])[1]
    sizes = {"n": n, "P": 15 * model.num_bodies}
    shape = tuple(sizes.get(t, t) for t in tail)
    # the model as one task of the graph, its result shared by every chunk: it travels to each
    # worker once, not with every task
    token = _hashlib.sha1(repr(model._state()).encode()).hexdigest()
    model = _dask.delayed(model, name="eldyn-model-" + token, pure=True)
    new_axis = list(range(2, 1 + len(shape))) if len(shape) > 1 else None
    chunks = (xs[0].chunks[0],) + tuple((s,) for s in shape)
    out = _da.map_blocks(_BLOCKS[name], *xs, dtype=float, chunks=chunks, new_axis=new_axis,
                         meta=_np.empty((0,) * (1 + len(shape))), model=model, threads=threads)
    if client is not None:
        return client.compute(out).result()
    return out


def _make_block(name):
    """The task of one chunk of states: eldyn.batch.<name> on a worker (module-level by name,
    so that it pickles by reference)."""
    def block(*blocks, model, threads):
        return getattr(_batch, name)(model, *blocks, threads=threads)
    block.__name__ = block.__qualname__ = "_block_" + name
    return block


_BLOCKS = {name: _make_block(name) for name in _batch.FUNCTIONS}
for _name, _f in _BLOCKS.items():
    globals()[_f.__name__] = _f


def _public(name):
    """eldyn.dask.<name>: eldyn.batch.<name> on dask arrays."""
    inputs, tail = _batch.FUNCTIONS[name]

    def f(model, *args, threads=1, client=None, chunk=_DEFAULT_CHUNK):
        if len(args) != len(inputs):
            raise TypeError("%s() takes the model and %d arrays (%s), got %d" %
                            (name, len(inputs), ", ".join(inputs), len(args)))
        return _apply(name, model, args, threads, client, chunk)

    f.__name__ = f.__qualname__ = name
    shape = ", ".join(["N"] + [str(t) for t in tail])
    f.__doc__ = ("eldyn.batch.%s on dask arrays: %s, each (N, n) and chunked by states, give "
                 "(%s). threads: per task; client: compute there and return NumPy; chunk: "
                 "states per chunk for NumPy inputs." % (name, ", ".join(inputs), shape))
    return f


for _name in _batch.FUNCTIONS:
    globals()[_name] = _public(_name)

__all__ = list(_batch.FUNCTIONS)
