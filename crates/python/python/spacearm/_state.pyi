from typing import Any, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

class State:
    base_position: NDArray[np.float64]
    attitude: NDArray[np.float64]
    q: NDArray[np.float64]
    base_velocity: NDArray[np.float64]
    base_angular_velocity: NDArray[np.float64]
    qd: NDArray[np.float64]
    def __init__(self, q: ArrayLike, qd: Optional[ArrayLike] = ..., *,
                 base_position: Optional[ArrayLike] = ..., base_rotation: Optional[ArrayLike] = ...,
                 base_quaternion: Optional[ArrayLike] = ..., base_velocity: Optional[ArrayLike] = ...,
                 base_angular_velocity: Optional[ArrayLike] = ...) -> None: ...
    @classmethod
    def zero(cls, model: Any, n_states: Optional[int] = ...) -> "State": ...
    @property
    def batched(self) -> bool: ...
    def __len__(self) -> int: ...
    def __getitem__(self, k: Any) -> "State": ...
    @property
    def base_quaternion(self) -> Optional[NDArray[np.float64]]: ...
    @property
    def base_rotation(self) -> NDArray[np.float64]: ...
    @property
    def nu(self) -> NDArray[np.float64]: ...
