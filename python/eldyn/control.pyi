# eldyn.control: controllers and trajectories (include/eldyn/control).
from typing import Dict, List, Optional, Tuple, Union

from . import ArrayLike, Model, NDArray

class Controller:
    name: str
    n: int
    def torque(self, q: ArrayLike, qd: ArrayLike, q_d: Optional[ArrayLike] = ..., qd_d: Optional[ArrayLike] = ...,
               qdd_d: Optional[ArrayLike] = ..., t: float = ...) -> NDArray: ...  # (n,) N m
    def lyapunov(self, q: ArrayLike, qd: ArrayLike, q_d: Optional[ArrayLike] = ..., qd_d: Optional[ArrayLike] = ...,
                 qdd_d: Optional[ArrayLike] = ..., t: float = ...) -> float: ...
    state_size: int
    state: NDArray  # (state_size,) settable
class PdGravity(Controller):
    def __init__(self, model: Model, kp: ArrayLike, kd: ArrayLike) -> None: ...
class ComputedTorque(Controller):
    def __init__(self, model: Model, kp: ArrayLike, kd: ArrayLike) -> None: ...
class SlotineLi(Controller):
    def __init__(self, model: Model, lambda_: ArrayLike, kd: ArrayLike, factorization: str = ...) -> None: ...
class AdaptiveSlotineLi(Controller):
    def __init__(self, model: Model, lambda_: ArrayLike, kd: ArrayLike, gamma: float = ...) -> None: ...
    gamma: float
    estimated_parameters: List[int]
    parameters: NDArray  # (P,)
    def set_true_parameters(self, pi: ArrayLike) -> None: ...
class TaskTrajectory:
    def evaluate(self, t: float) -> Dict[str, NDArray]: ...  # p (3,), R (3, 3), v, a (6,)
class TaskSetpoint(TaskTrajectory):
    def __init__(self, goal: ArrayLike) -> None: ...  # (4, 4)
class TaskLine(TaskTrajectory):
    def __init__(self, start: ArrayLike, goal: ArrayLike, tf: float) -> None: ...
class TaskCircle(TaskTrajectory):
    def __init__(self, start: ArrayLike, radius: float, period: float) -> None: ...
def orientation_error(R_d: ArrayLike, R: ArrayLike) -> NDArray: ...  # (3,) rad
class TaskController(Controller):
    m: int
    frame: int
    error: NDArray       # (m,)
    error_rate: NDArray  # (m,)
    def set_trajectory(self, trajectory: TaskTrajectory) -> None: ...
    def task_torque(self, q: ArrayLike, qd: ArrayLike, p: ArrayLike, R: ArrayLike,
                    v: Optional[ArrayLike] = ..., a: Optional[ArrayLike] = ...,
                    q_posture: ArrayLike = ..., qd_posture: Optional[ArrayLike] = ...) -> NDArray: ...
class OperationalSpace(TaskController):
    def __init__(self, model: Model, frame: Union[int, str], kp: ArrayLike, kd: ArrayLike,
                 kp_null: ArrayLike, kd_null: ArrayLike, rows: str = ..., damping: float = ...) -> None: ...
class CartesianImpedance(TaskController):
    def __init__(self, model: Model, frame: Union[int, str], kp: ArrayLike, kd: ArrayLike,
                 kp_null: ArrayLike, kd_null: ArrayLike, rows: str = ..., damping: float = ...) -> None: ...
class TaskPassivity(TaskController):
    def __init__(self, model: Model, frame: Union[int, str], lambda_: ArrayLike, kd: ArrayLike,
                 kp_null: ArrayLike, kd_null: ArrayLike, rows: str = ..., damping: float = ...) -> None: ...
class MomentumObserver:
    def __init__(self, model: Model, gains: ArrayLike, factorization: str = ...) -> None: ...
    def reset(self, q: ArrayLike, qd: ArrayLike) -> None: ...
    def update(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, dt: float) -> NDArray: ...  # r (n,)
    residual: NDArray  # (n,)
    def wrench(self, q: ArrayLike, frame: int) -> NDArray: ...  # (6,) [f; m]
    def collision(self, thresholds: ArrayLike) -> bool: ...
class Trajectory:
    n: int
    def evaluate(self, t: float) -> Tuple[NDArray, NDArray, NDArray]: ...  # q_d, qd_d, qdd_d (n,)
class Setpoint(Trajectory):
    def __init__(self, q_goal: ArrayLike) -> None: ...
class Quintic(Trajectory):
    def __init__(self, q0: ArrayLike, q_goal: ArrayLike, tf: float) -> None: ...
class Sinusoid(Trajectory):
    def __init__(self, centre: ArrayLike, amplitude: ArrayLike, frequency: ArrayLike) -> None: ...
class FileTrajectory(Trajectory):
    def __init__(self, path: str, joints: List[str]) -> None: ...
    t_end: float
def inertia_scaled_gains(model: Model, q: ArrayLike, omega: float) -> Tuple[NDArray, NDArray]: ...
def with_parameter_error(model: Model, percent: float, seed: int) -> Model: ...
def controller_names() -> List[str]: ...
def trajectory_names() -> List[str]: ...
def make_controller(name: str, model: Model, omega: float = ..., kp: Optional[ArrayLike] = ...,
                    kd: Optional[ArrayLike] = ..., lambda_: Optional[ArrayLike] = ...,
                    q: Optional[ArrayLike] = ..., factorization: str = ..., gamma: float = ...,
                    true_parameters: Optional[ArrayLike] = ..., frame: Union[int, str, None] = ...,
                    rows: str = ..., damping: float = ..., kp_null: Optional[ArrayLike] = ...,
                    kd_null: Optional[ArrayLike] = ...,
                    task_trajectory: Optional[TaskTrajectory] = ...) -> Optional[Controller]: ...
def make_trajectory(name: str, q0: Optional[ArrayLike] = ..., q_goal: Optional[ArrayLike] = ...,
                    tf: float = ..., amplitude: Optional[ArrayLike] = ...,
                    frequency: Optional[ArrayLike] = ..., path: str = ...,
                    joints: List[str] = ...) -> Optional[Trajectory]: ...
def pd_gravity_offset(plant: Model, controller_model: Model, kp: ArrayLike, q: ArrayLike) -> NDArray: ...  # (n,)
