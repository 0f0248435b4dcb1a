# eldyn.symbolic (when eldyn.has_symbolic): the closed form on GiNaC; expressions as text.
from typing import Any, Dict, List, Optional

from . import ArrayLike, Model, NDArray

class Derivation:
    n: int
    M: List[List[str]]
    g: List[str]
    christoffel: List[List[List[str]]]  # [i][j][k] = c_ijk
    C: List[List[str]]
    tau: List[str]
    K: str
    P: str
    def evaluate(self, q: ArrayLike, qd: Optional[ArrayLike] = ..., qdd: Optional[ArrayLike] = ...) -> Dict[str, NDArray]: ...
    def report(self, format: str = ..., max_terms: int = ...) -> str: ...
def derive(model: Model, symbolic_parameters: bool = ..., closed_form_dynamics: bool = ...) -> Derivation: ...
def codegen(model: Model, name: str, source: str = ..., symbolic_parameters: bool = ...,
            regressor: bool = ..., derivatives: bool = ...) -> Dict[str, Any]: ...
