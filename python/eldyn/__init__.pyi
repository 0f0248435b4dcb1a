# Type stubs of eldyn (the C++ core eldyn._eldyn and the Python wrappers). n = model.n,
# nb = model.num_bodies, F = len(model.frames), P = 15 nb (the dynamic parameters). Every array
# argument is any float64-convertible array-like; every result is a new float64 ndarray of the
# shape given.
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import batch as batch
from . import dask as dask              # loaded on first use (imports dask then)
from . import identities as identities
from . import control as control
from . import lagrange as lagrange
from . import recursive as recursive

ArrayLike = npt.ArrayLike
NDArray = npt.NDArray[np.float64]
FrameRef = Union[int, str]
BodyRef = Union[int, str]

__version__: str
has_symbolic: bool

class ModelError(ValueError): ...      # '<source>: <element>: <what is wrong>'
class ArgumentError(ValueError): ...   # '<argument>: expected ..., got ...'
class NumericalError(ArithmeticError): ...
class ResourceError(MemoryError): ...

class JointLimits:
    has_position: bool
    lower: float      # rad or m
    upper: float      # rad or m
    velocity: float   # rad/s or m/s
    effort: float     # N m or N

class Friction:
    viscous: float
    coulomb_pos: float
    coulomb_neg: float
    offset: float

class RigidInertia:
    mass: float            # kg
    com: NDArray           # (3,) m
    inertia: NDArray       # (3, 3) kg m^2 about the COM

class Body:
    name: str
    joint_name: str
    parent: int
    joint_type: str        # 'revolute' | 'prismatic'
    placement: NDArray     # (4, 4)
    axis: NDArray          # (3,)
    inertia: RigidInertia
    rotor_inertia: float
    friction: Friction
    limits: JointLimits

class Frame:
    name: str
    body: int              # -1: the root
    pose: NDArray          # (4, 4) in the body frame

class ExternalWrench:
    def __init__(self, body: int, point: ArrayLike = ..., force: ArrayLike = ...,
                 moment: ArrayLike = ...) -> None: ...
    body: int
    point: NDArray         # (3,) m, body frame
    force: NDArray         # (3,) N, root frame
    moment: NDArray        # (3,) N m, root frame

class Model:
    n: int
    num_bodies: int
    name: str
    source: str
    convention: str
    format: str
    options: Dict[str, Any]
    text: bytes
    gravity: NDArray               # (3,) m/s^2
    root_name: str
    joint_names: List[str]         # n
    link_names: List[str]          # nb
    frame_names: List[str]         # F
    joint_types: List[str]         # n
    bodies: List[Body]
    frames: List[Frame]
    parents: List[int]
    lower_limits: NDArray          # (n,)
    upper_limits: NDArray          # (n,)
    velocity_limits: NDArray       # (n,)
    effort_limits: NDArray         # (n,)
    viscous_friction: NDArray      # (n,)
    coulomb_friction_pos: NDArray  # (n,)
    coulomb_friction_neg: NDArray  # (n,)
    friction_offset: NDArray       # (n,)
    rotor_inertia: NDArray         # (n,)
    masses: NDArray                # (nb,)
    warnings: List[str]
    has_mimic_joints: bool
    tip_frames: List[str]
    def frame_index(self, name: str) -> int: ...
    def joint_index(self, name: str) -> int: ...
    def with_gravity(self, gravity: ArrayLike) -> Model: ...
    def with_parameters(self, pi: ArrayLike) -> Model: ...  # pi (P,); not picklable

class Data:
    def __init__(self, model: Model) -> None: ...
    n: int
    def reserve_all(self) -> None: ...

def load(path: Union[str, os.PathLike], *, root: Optional[str] = ..., tips: Optional[Sequence[str]] = ...,
         locked_joints: Optional[Dict[str, float]] = ..., gravity: Optional[ArrayLike] = ...,
         allow_nonphysical_inertia: Optional[bool] = ..., ignore_friction: Optional[bool] = ...,
         include_rotor_inertia: Optional[bool] = ..., include_friction: Optional[bool] = ...,
         packages: Optional[Dict[str, Union[str, os.PathLike]]] = ...,
         xacro_args: Optional[Dict[str, str]] = ...) -> Model: ...
def load_string(text: Union[str, bytes], format: str, *, source: Optional[str] = ..., **options: Any) -> Model: ...
def model_format(path: str) -> str: ...
def mjcf_supported() -> bool: ...
def kernel_variant() -> str: ...
def kernel_variants() -> List[str]: ...

# the recursive path under the field's names
def rnea(model: Model, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
         wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def aba(model: Model, q: ArrayLike, qd: ArrayLike, tau: ArrayLike,
        wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def crba(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def minv(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def gravity(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def generalized_momentum(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,) p = M(q) qd
def coriolis_forces(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def bias_forces(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def coriolis_matrix(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def mass_matrix_dot(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def christoffel(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n, n)
def jacobians(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def compute_all(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> Dict[str, NDArray]: ...
def inverse_dynamics_regressor(model: Model, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                               data: Optional[Data] = ...) -> NDArray: ...  # (n, P) Y @ pi = tau
def slotine_li_regressor(model: Model, q: ArrayLike, qd: ArrayLike, qd_r: ArrayLike, qdd_r: ArrayLike,
                         data: Optional[Data] = ...) -> NDArray: ...  # (n, P)
def momentum_regressor(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, P) Y_p @ pi = M qd
def energy_regressor(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (P,) y_E @ pi = K + P
def rnea_derivatives(model: Model, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                      wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> Tuple[NDArray, NDArray, NDArray]: ...  # (dtau_dq, dtau_dqd, M), (n, n) each
def aba_derivatives(model: Model, q: ArrayLike, qd: ArrayLike, tau: ArrayLike,
                      wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> Tuple[NDArray, NDArray, NDArray]: ...  # (dqdd_dq, dqdd_dqd, Minv), (n, n) each

# the dynamic parameters pi, P = 15 nb: [10 nb inertial | nb rotor | 4 nb friction]
def num_parameters(model: Model) -> int: ...  # P
def parameter_names(model: Model) -> List[str]: ...  # P
def parameters(model: Model) -> NDArray: ...  # (P,)
def selected_parameters(model: Model, inertial: bool = ..., rotor: bool = ...,
                        friction: str = ...) -> List[int]: ...  # friction 'none' | 'viscous' | 'coulomb-viscous'
def inertial_consistency_problem(pi: ArrayLike, tolerance: float = ...) -> str: ...  # pi (10,); '' when consistent
def pseudo_inertia_min_eigenvalue(pi: ArrayLike) -> float: ...  # pi (10,), kg m^2

# identification (docs/identification.md)
LogLike = Union[str, os.PathLike, Dict[str, ArrayLike]]  # a CSV path or {t, q, tau[, qd, qdd]}
def identify(model: Model, data: LogLike, method: str = ..., friction: str = ...,
             rotor: bool = ..., validate: Optional[LogLike] = ..., *, weighted: bool = ...,
             regularization: float = ..., half_window: int = ...,
             degree: int = ...) -> Dict[str, Any]: ...  # method 'ols' | 'wls' | 'physical'; keys: pi, parameter_names, beta, beta_std, beta_prior, base_parameters, K, condition_number, sigma, physical, inconsistency, solver, model, urdf, training, validation

# kinematics
def frame_pose(model: Model, q: ArrayLike, frame: FrameRef, data: Optional[Data] = ...) -> NDArray: ...  # (4, 4)
def frame_poses(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (F, 4, 4)
def body_poses(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (nb, 4, 4)
def com_positions(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (nb, 3)
def com_jacobians(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> Tuple[NDArray, NDArray]: ...  # (nb, 3, n) x 2
def frame_jacobian(model: Model, q: ArrayLike, frame: FrameRef, reference: str = ...,
                   data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def frame_jacobian_dot(model: Model, q: ArrayLike, qd: ArrayLike, frame: FrameRef,
                       reference: str = ..., data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def task_space(model: Model, q: ArrayLike, qd: ArrayLike, frame: FrameRef, rows: str = ...,
               reference: str = ..., damping: float = ...,
               data: Optional[Data] = ...) -> Dict[str, Any]: ...  # Lambda (m, m), mu, gravity, Jbar, N, ...
def task_space_inertia(model: Model, q: ArrayLike, frame: FrameRef, rows: str = ...,
                       reference: str = ..., damping: float = ...,
                       data: Optional[Data] = ...) -> NDArray: ...  # (m, m)
def point_jacobian(model: Model, q: ArrayLike, body: BodyRef, point: ArrayLike,
                   data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def point_jacobian_derivative(model: Model, q: ArrayLike, body: BodyRef, point: ArrayLike, k: int,
                              data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def point_jacobian_dot(model: Model, q: ArrayLike, qd: ArrayLike, body: BodyRef, point: ArrayLike,
                       data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def friction_torque(model: Model, qd: ArrayLike) -> NDArray: ...  # (n,)

def simulate(model: Model, q0: ArrayLike, qd0: Optional[ArrayLike] = ...,
             controller: Optional[control.Controller] = ..., trajectory: Optional[control.Trajectory] = ...,
             integrator: str = ..., duration: float = ..., dt: float = ..., rtol: float = ...,
             atol: float = ..., max_step: float = ..., position_limits: str = ...,
             saturate_torque: bool = ..., friction: bool = ..., coulomb: str = ...,
             velocity_scale: float = ..., wrenches: Optional[Sequence[ExternalWrench]] = ...,
             timed_wrenches: Optional[Sequence[Tuple[ExternalWrench, float, float]]] = ...) -> Dict[str, Any]: ...

# present when has_symbolic (eldyn.symbolic)
def derive(model: Model, symbolic_parameters: bool = ..., closed_form_dynamics: bool = ...) -> Any: ...
def codegen(model: Model, name: str, source: str = ..., symbolic_parameters: bool = ...,
            regressor: bool = ..., derivatives: bool = ...) -> Dict[str, Any]: ...

class ModelBuilder:
    def __init__(self, name: str, root: str = ...) -> None: ...
    def set_gravity(self, gravity: ArrayLike) -> ModelBuilder: ...
    def add_link(self, name: str, parent: str, joint_type: str = ..., joint_name: str = ...,
                 placement: Optional[ArrayLike] = ..., axis: ArrayLike = ..., mass: float = ...,
                 com: ArrayLike = ..., inertia: Optional[ArrayLike] = ..., rotor_inertia: float = ...,
                 viscous: float = ..., coulomb_pos: float = ..., coulomb_neg: float = ...,
                 friction_offset: float = ..., lower: float = ..., upper: float = ...,
                 velocity: float = ..., effort: float = ..., mimic: str = ...,
                 mimic_multiplier: float = ..., mimic_offset: float = ...,
                 allow_nonphysical_inertia: bool = ...) -> ModelBuilder: ...
    def add_frame(self, name: str, parent: str, pose: ArrayLike) -> ModelBuilder: ...
    def build(self, allow_nonphysical_inertia: bool = ..., ignore_friction: bool = ...) -> Model: ...

# eldyn.view (python/eldyn/view.py, docs/view.md): the page of `eldyn view`
class View:
    html: str
    def __init__(self, page: str) -> None: ...
    def save(self, path: Union[str, os.PathLike]) -> Union[str, os.PathLike]: ...
    def _repr_html_(self) -> str: ...
def view(model: Model, run: Optional[Union[str, os.PathLike]] = ...,
         path: Optional[Union[str, os.PathLike]] = ..., packages: Optional[Dict[str, str]] = ...,
         meshes: bool = ...) -> Union[View, str, os.PathLike]: ...
