# eldyn.recursive: the spatial-algebra path. Shapes in comments; n = model.n, P = 15 nb.
from typing import Dict, Optional, Sequence, Tuple

from . import ArrayLike, Data, ExternalWrench, Model, NDArray

def inverse_dynamics(model: Model, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                     wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def forward_dynamics(model: Model, q: ArrayLike, qd: ArrayLike, tau: ArrayLike,
                     wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def mass_matrix(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def gravity(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def coriolis_forces(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def bias_forces(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def coriolis_transpose_forces(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,)
def generalized_momentum(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n,) p = M(q) qd
def observer_terms(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> Tuple[NDArray, NDArray]: ...  # (p, beta): M(q) qd and g - C^T qd, (n,) each
def coriolis_matrix(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def mass_matrix_dot(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def christoffel(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n, n)
def mass_matrix_inverse(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, n)
def jacobians(model: Model, q: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def point_jacobian(model: Model, q: ArrayLike, body: int, point: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (6, n)
def compute_all(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> Dict[str, NDArray]: ...
def inverse_dynamics_regressor(model: Model, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                               data: Optional[Data] = ...) -> NDArray: ...  # (n, P) Y @ pi = tau
def slotine_li_regressor(model: Model, q: ArrayLike, qd: ArrayLike, qd_r: ArrayLike, qdd_r: ArrayLike,
                         data: Optional[Data] = ...) -> NDArray: ...  # (n, P)
def momentum_regressor(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (n, P) Y_p @ pi = M qd
def energy_regressor(model: Model, q: ArrayLike, qd: ArrayLike, data: Optional[Data] = ...) -> NDArray: ...  # (P,) y_E @ pi = K + P
def inverse_dynamics_derivatives(model: Model, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                                 wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> Tuple[NDArray, NDArray, NDArray]: ...  # (dtau_dq, dtau_dqd, M), (n, n) each
def forward_dynamics_derivatives(model: Model, q: ArrayLike, qd: ArrayLike, tau: ArrayLike,
                                 wrenches: Optional[Sequence[ExternalWrench]] = ..., data: Optional[Data] = ...) -> Tuple[NDArray, NDArray, NDArray]: ...  # (dqdd_dq, dqdd_dqd, Minv), (n, n) each
