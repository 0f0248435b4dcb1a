"""eldyn: the Euler-Lagrange dynamics of robot manipulators, from NumPy.

    import eldyn
    model = eldyn.load("models/panda.urdf")        # URDF, MJCF or DH YAML; immutable
    tau = eldyn.rnea(model, q, qd, qdd)            # (n,) N m
    M = eldyn.crba(model, q)                       # (n, n)
    c = eldyn.lagrange.christoffel(model, q)       # (n, n, n), c[i, j, k] = c_ijk
    pi = eldyn.parameters(model)                   # (P,), P = 15 nb: inertial, rotor, friction
    r = eldyn.identify(model, "log.csv", method="physical")   # beta, pi, the model, the errors
    Y = eldyn.inverse_dynamics_regressor(model, q, qd, qdd)   # (n, P), Y @ pi = tau
    TAU = eldyn.batch.rnea(model, Q, QD, QDD)      # (N, n), every core
    TAU = eldyn.dask.rnea(model, dQ, dQD, dQDD)    # dask arrays (eldyn.dask loads on first use)

Shapes: n = model.n; q, qd, qdd, tau are (n,) in rad, rad/s, rad/s^2, N m (m, m/s, N for
prismatic joints). Every function takes any float64-convertible array-like and returns new
NumPy arrays; `data=eldyn.Data(model)` passes a workspace of your own. Bad files raise
eldyn.ModelError, bad arguments eldyn.ArgumentError (both ValueError). docs/python.md.
"""
import os as _os
import sys as _sys

from . import _eldyn
from ._eldyn import (ArgumentError, Body, Data, ExternalWrench, Frame, Friction, JointLimits,
                     Model, ModelError, NumericalError, ResourceError, RigidInertia,
                     body_poses, com_jacobians, com_positions, control, frame_jacobian,
                     frame_jacobian_dot, frame_pose, frame_poses, friction_torque,
                     has_symbolic, inertial_consistency_problem, kernel_variant,
                     kernel_variants, lagrange, mjcf_supported, model_format, num_parameters,
                     parameter_names, parameters, point_jacobian, point_jacobian_derivative,
                     point_jacobian_dot, pseudo_inertia_min_eigenvalue, recursive,
                     selected_parameters, simulate, task_space, task_space_inertia, ModelBuilder)
from ._eldyn import batch as _batch_core
from ._eldyn import identities

# the C++ submodules importable by name (import eldyn.lagrange)
for _name in ("lagrange", "recursive", "control", "identities"):
    _sys.modules[__name__ + "." + _name] = getattr(_eldyn, _name)
if has_symbolic:
    from ._eldyn import symbolic
    _sys.modules[__name__ + ".symbolic"] = symbolic
    from ._eldyn.symbolic import codegen, derive

from . import batch  # noqa: E402  (after the C++ core)
from .view import View, view  # noqa: E402

__version__ = "0.1.0"


def __getattr__(name):
    """eldyn.dask on first use (PEP 562): `import eldyn` does not import dask, and
    `eldyn.dask.rnea` works without `import eldyn.dask`."""
    if name == "dask":
        import importlib
        return importlib.import_module(__name__ + ".dask")  # also sets eldyn.dask
    raise AttributeError("module %r has no attribute %r" % (__name__, name))


def __dir__():
    return sorted(set(globals()) | {"dask"})

# the recursive path under the field's names (Pinocchio's where they exist)
rnea = recursive.inverse_dynamics
crba = recursive.mass_matrix
aba = recursive.forward_dynamics
minv = recursive.mass_matrix_inverse
gravity = recursive.gravity
coriolis_forces = recursive.coriolis_forces
bias_forces = recursive.bias_forces
coriolis_matrix = recursive.coriolis_matrix
mass_matrix_dot = recursive.mass_matrix_dot
christoffel = recursive.christoffel
jacobians = recursive.jacobians
compute_all = recursive.compute_all
generalized_momentum = recursive.generalized_momentum
inverse_dynamics_regressor = recursive.inverse_dynamics_regressor
slotine_li_regressor = recursive.slotine_li_regressor
momentum_regressor = recursive.momentum_regressor
energy_regressor = recursive.energy_regressor
rnea_derivatives = recursive.inverse_dynamics_derivatives
aba_derivatives = recursive.forward_dynamics_derivatives

_LOAD_KEYS = ("root", "tips", "locked_joints", "gravity", "allow_nonphysical_inertia",
              "ignore_friction", "include_rotor_inertia", "include_friction", "packages",
              "xacro_args")


def _strings(name, d):
    """A {str: str} dict of packages or xacro arguments (a path is a str)."""
    if not isinstance(d, dict):
        raise TypeError("%s: expected a dict {name: value}, got %s" % (name, type(d).__name__))
    return {str(k): _os.fspath(v) if isinstance(v, _os.PathLike) else str(v)
            for k, v in d.items()}


def _options(root, tips, locked_joints, gravity, allow_nonphysical_inertia, ignore_friction,
             include_rotor_inertia, include_friction, packages=None, xacro_args=None):
    """The loader options that were given, as plain Python values (what pickling sends)."""
    given = dict(root=root, tips=None if tips is None else [str(t) for t in tips],
                 locked_joints=None if locked_joints is None else
                 {str(k): float(v) for k, v in dict(locked_joints).items()},
                 gravity=None if gravity is None else [float(x) for x in gravity],
                 allow_nonphysical_inertia=allow_nonphysical_inertia,
                 ignore_friction=ignore_friction, include_rotor_inertia=include_rotor_inertia,
                 include_friction=include_friction,
                 packages=None if packages is None else _strings("packages", packages),
                 xacro_args=None if xacro_args is None else _strings("xacro_args", xacro_args))
    return {k: v for k, v in given.items() if v is not None}


def load(path, *, root=None, tips=None, locked_joints=None, gravity=None,
         allow_nonphysical_inertia=None, ignore_friction=None, include_rotor_inertia=None,
         include_friction=None, packages=None, xacro_args=None):
    """Loads a robot model from a file: URDF (.urdf, .xml with <robot>), xacro (.xacro, expanded
    to URDF), MJCF (.mjcf, .xml with <mujoco>) or a standard / modified DH table (.yaml, .yml).

    root, tips (URDF, MJCF): the root link (body) and the tip links (bodies) of the chains kept.
    locked_joints (URDF, MJCF): {joint name: position (rad or m)} held fixed.
    gravity: (3,) g0 in the root frame, m/s^2 (default (0, 0, -9.81), or the MJCF's).
    allow_nonphysical_inertia: accept inertias that violate the physical conditions (a warning).
    ignore_friction: drop the joints' friction.
    include_rotor_inertia, include_friction (DH): read or ignore the motor data.
    packages (xacro): {package name: directory}, what $(find NAME) is (default: the directory
        above the file whose package.xml names it).
    xacro_args (xacro): {argument name: value}, what $(arg NAME) is, over the file's defaults.

    Returns a Model. Raises ModelError (a ValueError) naming the file and the element.
    """
    opts = _options(root, tips, locked_joints, gravity, allow_nonphysical_inertia,
                    ignore_friction, include_rotor_inertia, include_friction, packages,
                    xacro_args)
    return _eldyn._load(_os.fspath(path), opts)


def load_string(text, format, *, source=None, **options):
    """Loads a model from its text in `format` ('urdf', 'mjcf' or 'dh_yaml'); `source` names
    it in error messages. Options as load()."""
    unknown = set(options) - set(_LOAD_KEYS)
    if unknown:
        raise TypeError("load_string() got unexpected keyword arguments: " +
                        ", ".join(sorted(unknown)))
    opts = _options(**{k: options.get(k) for k in _LOAD_KEYS})
    if isinstance(text, str):
        text = text.encode()
    return _rebuild(format, text, source or "<%s string>" % format, opts)


# models rebuilt from their pickled state in this process, by state: a worker rebuilds each
# model once however many tasks send it
_CACHE = {}
_CACHE_SIZE = 64


def _key(format, text, source, options):
    return (format, text, source, repr(sorted(options.items())))


def _rebuild(format, text, source, options):
    """The model of a pickled state, cached by state."""
    key = _key(format, text, source, options)
    model = _CACHE.get(key)
    if model is None:
        if not format:
            raise ArgumentError("this model cannot be rebuilt (made in code, not loaded)")
        model = _eldyn._load_string(text, format, source, dict(options))
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = model
    return model


def _reduce_model(model):
    """Pickles a Model as its source text and loader options."""
    format, text, source, options = model._state()
    if not format:
        raise TypeError("eldyn.Model: this model cannot be pickled (not loaded from a file)")
    return (_rebuild, (format, text, source, dict(options)))


Model.__reduce__ = _reduce_model


def _log(data):
    """A log argument: a path as str, or the mapping of arrays as it is."""
    if isinstance(data, (str, bytes, _os.PathLike)):
        return _os.fsdecode(data)
    return data


def identify(model, data, method="ols", friction="none", rotor=False, validate=None, *,
             weighted=True, regularization=1e-8, half_window=10, degree=3):
    """Identifies the base parameters beta = K pi of `model`'s structure from a logged run
    (docs/identification.md).

    data, validate: a CSV log (path: columns t, q_<joint>, tau_<joint>[, qd_, qdd_], as
    `eldyn simulate --out` writes) or a mapping {"t": (N,), "q": (N, n), "tau": (N, n)[, "qd",
    "qdd"]}; missing rates and accelerations are derived by the zero-phase filter (a local
    polynomial of `degree` over the `half_window` samples each side; widen it for noisy real
    logs). validate: a second log the identified parameters must predict.
    method: "ols", "wls" (weighted per joint, Gautier) or "physical" (every link physically
    consistent, friction dissipative: the log-Cholesky fit with Ceres; `weighted` chooses its
    cost, `regularization` (0 < r <= 1) the last weight of its pull toward the model's values,
    which picks the parameters the log does not determine).
    friction: the friction parameters estimated, "none", "viscous" or "coulomb-viscous";
    rotor: estimate the rotor inertias too. The others keep the model's values.

    Returns a dict: pi (P,) and parameter_names, beta, beta_std, beta_prior (b,) and
    base_parameters (each beta_j as a combination of names), K (b, P), condition_number, sigma
    (n,), physical and inconsistency (why pi is not a physical model, ''), solver (physical:
    Ceres' summary, else None), model (the identified Model when pi is physical, else None; not
    picklable), urdf (its URDF text when the model is a URDF's, else None), training and
    validation (None without one): {relative_error, rms_per_joint (n,),
    relative_error_per_joint (n,)}. Raises ModelError for a bad log file, ArgumentError for bad
    arrays or options, NumericalError for a log that does not excite every base parameter.
    """
    return _eldyn._identify(model, _log(data), method, friction, bool(rotor),
                            None if validate is None else _log(validate), bool(weighted),
                            float(regularization), int(half_window), int(degree))
