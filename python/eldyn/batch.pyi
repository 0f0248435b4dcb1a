# eldyn.batch: (N, n) arrays of states on a thread pool (the GIL released).
from typing import Dict, Optional, Tuple, Union

from . import ArrayLike, Model, NDArray

FUNCTIONS: Dict[str, Tuple[Tuple[str, ...], Tuple[object, ...]]]
def default_threads() -> int: ...
def set_default_threads(threads: int) -> None: ...
def rnea(model: Model, Q: ArrayLike, QD: ArrayLike, QDD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n)
def aba(model: Model, Q: ArrayLike, QD: ArrayLike, TAU: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n)
def crba(model: Model, Q: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, n)
def gravity(model: Model, Q: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n)
def minv(model: Model, Q: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, n)
def jacobians(model: Model, Q: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, 6, n)
def christoffel(model: Model, Q: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, n, n)
def coriolis_forces(model: Model, Q: ArrayLike, QD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n)
def bias_forces(model: Model, Q: ArrayLike, QD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n)
def coriolis_matrix(model: Model, Q: ArrayLike, QD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, n)
def mass_matrix_dot(model: Model, Q: ArrayLike, QD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, n)
def inverse_dynamics_regressor(model: Model, Q: ArrayLike, QD: ArrayLike, QDD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, P)
def task_space_inertia(model: Model, Q: ArrayLike, frame: Union[int, str], rows: str = ..., reference: str = ..., damping: float = ..., threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, m, m)
def slotine_li_regressor(model: Model, Q: ArrayLike, QD: ArrayLike, QD_R: ArrayLike, QDD_R: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> NDArray: ...  # (N, n, P)
def rnea_derivatives(model: Model, Q: ArrayLike, QD: ArrayLike, QDD: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> Tuple[NDArray, NDArray]: ...  # (dtau_dq, dtau_dqd), (N, n, n) each; out (N, 2, n, n)
def aba_derivatives(model: Model, Q: ArrayLike, QD: ArrayLike, TAU: ArrayLike, threads: Optional[int] = ..., out: Optional[NDArray] = ...) -> Tuple[NDArray, NDArray]: ...  # (dqdd_dq, dqdd_dqd), (N, n, n) each; out (N, 2, n, n)
