# eldyn.identities: the physical identities of `eldyn check` as error measures at one state.
from typing import Any, Dict, List, Optional

from . import ArrayLike, Model

def check(model: Model, q: ArrayLike, qd: ArrayLike, qdd: Optional[ArrayLike] = ...,
          path: str = ..., factorization: str = ...) -> List[Dict[str, Any]]: ...
