# Type stubs of the allgrasp package (the extension allgrasp._core and the result classes).
import os
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Vector = Union[Sequence[float], npt.ArrayLike]
_Units = Mapping[str, str]
_Contact = Union[Tuple[str, _Vector, _Vector], Mapping[str, Any]]
_Coupling = Union[Tuple[str, str], Tuple[str, str, float, float], Mapping[str, Any]]
_Progress = Optional[Callable[[dict], Any]]

class Hand:
    """A robot hand: its fingers, their joints and limits (in Hand.units)."""
    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def units(self) -> dict[str, str]: ...
    @property
    def fingers(self) -> list[str]: ...
    @property
    def joints(self) -> dict[str, list[str]]: ...
    @property
    def limits(self) -> dict[str, np.ndarray]: ...
    @property
    def couplings(self) -> list[Union[tuple[str, str], tuple[str, str, float, float]]]: ...

class Grasp:
    """A precision grasp on a hand: contacts (finger, point, normal) in the object frame."""
    def __init__(
        self,
        hand: Hand,
        contacts: Sequence[_Contact],
        couplings: Sequence[_Coupling] = ...,
        object_in_world: Optional[npt.ArrayLike] = ...,
        units: Optional[_Units] = ...,
    ) -> None: ...
    @property
    def hand(self) -> Hand: ...
    @property
    def file(self) -> str: ...
    @property
    def units(self) -> dict[str, str]: ...
    @property
    def contacts(self) -> list[tuple[str, np.ndarray, np.ndarray]]: ...
    @property
    def couplings(self) -> list[Union[tuple[str, str], tuple[str, str, float, float]]]: ...
    @property
    def object_in_world(self) -> Optional[np.ndarray]: ...
    @property
    def expected_dimension(self) -> int: ...

class Configuration:
    joints: dict[str, np.ndarray]
    joint_positions: dict[str, float]
    object_pose: np.ndarray
    wrist_pose: Optional[np.ndarray]
    certified: bool
    residual: dict[str, float]
    component: int
    box: dict[str, np.ndarray]

class SampledConfiguration:
    joints: dict[str, np.ndarray]
    joint_positions: dict[str, float]
    object_pose: np.ndarray
    wrist_pose: Optional[np.ndarray]
    residual: dict[str, float]
    component: int
    solution: int

class BestConfiguration:
    objective: str
    sense: str
    unit: str
    tolerance: float
    found: bool
    certified: bool
    complete: bool
    value: Optional[float]
    bound: Optional[float]
    gap: Optional[float]
    joints: Optional[dict[str, np.ndarray]]
    joint_positions: Optional[dict[str, float]]
    object_pose: Optional[np.ndarray]
    wrist_pose: Optional[np.ndarray]
    residual: Optional[dict[str, float]]
    boxes_processed: int
    rounds: int

class CurvePath:
    joints: dict[str, np.ndarray]
    object_poses: np.ndarray
    arc_length: np.ndarray
    within_limits: np.ndarray
    at_limit: list[list[dict[str, Any]]]
    pieces: np.ndarray
    closed: bool
    branch_points: np.ndarray
    length: float
    largest_residual: float
    def __len__(self) -> int: ...

class Component:
    kind: str
    boxes: np.ndarray
    local_dimension: int
    matches_dimension: Optional[bool]
    extent: Optional[dict[str, Any]]
    path: Optional[CurvePath]

class GraspResult:
    status: str
    dimension: int
    units: dict[str, str]
    configurations: list[Configuration]
    components: list[Component]
    best: Optional[BestConfiguration]
    samples: list[SampledConfiguration]
    stats: dict[str, Any]
    json: dict[str, Any]
    @property
    def complete(self) -> bool: ...
    @property
    def paths(self) -> list[CurvePath]: ...
    def to_json(self) -> str: ...

class SystemSolution:
    box: np.ndarray
    angles: dict[str, np.ndarray]
    certified: bool
    component: int
    @property
    def midpoint(self) -> np.ndarray: ...

class SystemResult:
    status: str
    variables: list[str]
    solutions: list[SystemSolution]
    components: list[Component]
    stats: dict[str, Any]
    json: dict[str, Any]
    @property
    def complete(self) -> bool: ...
    def to_json(self) -> str: ...

def load_hand(path: Union[str, os.PathLike]) -> Hand: ...
def load_grasp(path: Union[str, os.PathLike], hand: Union[Hand, str, os.PathLike, None] = ...) -> Grasp: ...
def forward_kinematics(hand: Hand, finger: str, joints: _Vector) -> tuple[np.ndarray, np.ndarray]: ...
def keep_freed_memory_for_reuse() -> bool: ...
def solve_grasp(
    grasp: Grasp,
    sigma: Optional[float] = ...,
    threads: Optional[int] = ...,
    time_limit: Optional[float] = ...,
    progress: _Progress = ...,
    *,
    max_boxes: Optional[int] = ...,
    path_spacing: Optional[float] = ...,
    best: Optional[str] = ...,
    best_tolerance: Optional[float] = ...,
    best_max_boxes: Optional[int] = ...,
    samples: int = ...,
) -> GraspResult: ...
def solve_system(
    text_or_path: Union[str, os.PathLike],
    sigma: Optional[float] = ...,
    threads: Optional[int] = ...,
    time_limit: Optional[float] = ...,
    progress: _Progress = ...,
    *,
    max_boxes: Optional[int] = ...,
) -> SystemResult: ...
