"""Type stubs of the compiled module (see robot_statics/__init__.py for the conventions)."""

import os
from typing import Any, Literal, Mapping, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.ArrayLike, Sequence[float], Sequence[Sequence[float]]]
Frame = Literal["world", "tool"]
Errors = Literal["raise", "nan"]
# A tool load: a load file's path, or its bodies (name, mass, com, optional at).
Load = Union[str, "os.PathLike[str]", Sequence[Mapping[str, Any]]]
PerJoint = Union[Sequence[Optional[float]], Mapping[Union[str, int], Optional[float]]]

__version__: str

class StaticsError(ValueError):
    """A question statics cannot answer: the library's message, as the CLI's `error:` line."""

class StaticsWarning(UserWarning):
    """Something an answer rests on that the caller should know."""

def builtin_names() -> list[str]:
    """The names of the built-in robots."""

class MassEstimate:
    """A weighing's result: the same numbers as `statics estimate-mass`."""

    mass: float
    mass_std_error: Optional[float]
    residual_std_error: Optional[float]
    com: Optional[list[float]]
    wrenches: npt.NDArray[np.float64]

class Face:
    """A face of a force polytope: the joint limit that bounds it."""

    joint: int
    bound: Literal["upper", "lower"]
    normal: npt.NDArray[np.float64]
    offset: float
    vertices: list[int]

class ForcePolytope:
    """Every wrench of `components` the tool can exert within the joints' effort limits."""

    components: list[str]
    vertices: npt.NDArray[np.float64]
    faces: list[Face]
    inscribed_radius: Optional[float]
    area: Optional[float]
    volume: Optional[float]

class Compliance:
    """The tool's compliance about a reference point, in one frame's axes."""

    matrix: npt.NDArray[np.float64]
    stiffness: Optional[npt.NDArray[np.float64]]
    centre_of_compliance: Optional[npt.NDArray[np.float64]]
    no_centre: Optional[str]
    coupling_at_centre: Optional[npt.NDArray[np.float64]]
    device: bool

class Robot:
    """A serial arm with the library's engine behind it."""

    @staticmethod
    def builtin(name: str) -> Robot:
        """A built-in robot by name (see builtin_names())."""
    @staticmethod
    def load(
        path: Union[str, "os.PathLike[str]"], tip: Optional[str] = None, root: Optional[str] = None
    ) -> Robot:
        """A robot from a YAML, URDF or MJCF file (told from its content) or a built-in name."""
    @staticmethod
    def from_yaml(
        text: str, base_dir: Optional[str] = None, *, tip: Optional[str] = None, root: Optional[str] = None
    ) -> Robot:
        """A robot from a YAML description's text, checked as a file is."""
    @staticmethod
    def from_dh(
        rows: Sequence[Mapping[str, Any]],
        convention: Literal["dh", "mdh", "planar"] = "dh",
        *,
        name: str = "robot",
        description: Optional[str] = None,
        gravity: Optional[Sequence[float]] = None,
        base: Optional[Mapping[str, Sequence[float]]] = None,
        tool: Optional[Mapping[str, Sequence[float]]] = None,
        task_space: Optional[Sequence[str]] = None,
        home: Optional[Sequence[float]] = None,
        sensor: Optional[Mapping[str, Any]] = None,
        rcc: Optional[Mapping[str, Any]] = None,
    ) -> Robot:
        """A robot from its joint table (the YAML keys, radians and metres)."""
    def with_(
        self,
        *,
        gravity: Optional[Sequence[float]] = None,
        base: Optional[Union[ArrayLike, Mapping[str, Sequence[float]]]] = None,
        tool: Optional[Union[ArrayLike, Mapping[str, Sequence[float]]]] = None,
        payload: Optional[float] = None,
        payload_com: Optional[Sequence[float]] = None,
        tau_max: Optional[PerJoint] = None,
        tau_min: Optional[PerJoint] = None,
        limits: Optional[Union[Sequence[Optional[tuple[float, float]]], Mapping[Union[str, int], Optional[tuple[float, float]]]]] = None,
        stiffness: Optional[PerJoint] = None,
        a: Optional[PerJoint] = None,
        d: Optional[PerJoint] = None,
    ) -> Robot:
        """A changed copy: gravity, base, tool, payload, per-joint limits and stiffness, DH link lengths."""
    @property
    def gravity(self) -> npt.NDArray[np.float64]:
        """Gravity, m/s^2 in world axes."""
    @property
    def base(self) -> npt.NDArray[np.float64]:
        """The base's world pose, 4x4."""
    @property
    def tool(self) -> npt.NDArray[np.float64]:
        """The tool point's pose in the last joint's own frame (on its axis), 4x4: for a DH
        arm, the last link's a, d, alpha and the file's tool together."""
    @property
    def tip(self) -> Optional[str]:
        """The link or body ending a URDF or MJCF chain (None for DH and planar files)."""
    @property
    def root(self) -> Optional[str]:
        """The link or body a URDF or MJCF chain starts from."""
    @property
    def links(self) -> list[dict[str, Any]]:
        """Each joint's link: name, mass (kg), com (m, joint frame), as statics check prints."""
    @property
    def stiffness(self) -> npt.NDArray[np.float64]:
        """Each joint's stiffness (N m/rad or N/m), NaN where none is given."""
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def components(self) -> list[str]: ...
    @property
    def tau_max(self) -> npt.NDArray[np.float64]: ...
    @property
    def tau_min(self) -> npt.NDArray[np.float64]:
        """Each joint's lower effort limit: tau_min, else -tau_max; NaN without a limit."""
    @property
    def limits(self) -> list[tuple[Optional[float], Optional[float]]]:
        """Each joint's range (rad or m), (None, None) where a joint has none."""
    @property
    def pose_components(self) -> list[str]:
        """The components of an `ik` pose, in order: x, y, z, roll, pitch, yaw (spatial), x, y, z, yaw (task space [x, y, z, rz], a SCARA) or x, y, phi (planar)."""
    def torques(
        self,
        q: ArrayLike,
        wrench: Optional[ArrayLike] = None,
        *,
        frame: Frame = "world",
        gravity: bool = True,
        payload: float = 0.0,
        payload_com: Optional[Sequence[float]] = None,
        load: Optional[Load] = None,
        errors: Errors = "raise",
    ) -> npt.NDArray[np.float64]:
        """tau = J(q)^T F + G(q), N m or N: (dof,) or (N, dof)."""
    def gravity_torques(
        self,
        q: ArrayLike,
        *,
        payload: float = 0.0,
        payload_com: Optional[Sequence[float]] = None,
        load: Optional[Load] = None,
        errors: Errors = "raise",
    ) -> npt.NDArray[np.float64]:
        """G(q), N m or N: (dof,) or (N, dof)."""
    def jacobian(
        self, q: ArrayLike, *, frame: Frame = "world", errors: Errors = "raise"
    ) -> npt.NDArray[np.float64]:
        """The task Jacobian, rows in `components` order: (m, dof) or (N, m, dof)."""
    def fk(self, q: ArrayLike, *, errors: Errors = "raise") -> npt.NDArray[np.float64]:
        """The tool pose, 4x4 homogeneous: (4, 4) or (N, 4, 4)."""
    def wrench(
        self,
        q: ArrayLike,
        tau: ArrayLike,
        *,
        frame: Frame = "world",
        gravity: bool = True,
        pinv: bool = False,
        errors: Errors = "raise",
    ) -> npt.NDArray[np.float64]:
        """F = J^-T (tau - G): (m,) or (N, m)."""
    def estimate_mass(
        self, q: ArrayLike, tau: ArrayLike, *, com: bool = False, pinv: bool = False
    ) -> MassEstimate:
        """The mass of a held object from K measurements of q and tau, (K, dof) each."""
    @overload
    def capacity(
        self,
        q: Sequence[float],
        direction: ArrayLike,
        *,
        frame: Frame = "world",
        payload: float = 0.0,
        payload_com: Optional[Sequence[float]] = None,
        load: Optional[Load] = None,
        errors: Errors = "raise",
    ) -> tuple[float, int]: ...
    @overload
    def capacity(
        self,
        q: ArrayLike,
        direction: ArrayLike,
        *,
        frame: Frame = "world",
        payload: float = 0.0,
        payload_com: Optional[Sequence[float]] = None,
        load: Optional[Load] = None,
        errors: Errors = "raise",
    ) -> tuple[Any, Any]: ...
    def pose(self, q: ArrayLike, *, errors: Errors = "raise") -> npt.NDArray[np.float64]:
        """The tool pose as the numbers ik takes (pose_components order, m and rad, world
        axes): (m,) or (N, m), so that ik(pose(q)) holds q."""
    @overload
    def ik(
        self,
        pose: ArrayLike,
        *,
        seed: Optional[ArrayLike] = None,
        all: Literal[False] = False,
        errors: Errors = "raise",
    ) -> npt.NDArray[np.float64]:
        """One pose (pose_components order, m and rad, world axes): every solution found, the
        one torques and the CLI would use first, (k, dof). Poses (N, m): a path, each pose's
        chosen solution continuing from the one before as a pose sweep does, (N, dof)."""
    @overload
    def ik(
        self,
        pose: ArrayLike,
        *,
        seed: Optional[ArrayLike] = None,
        all: Literal[True],
        errors: Errors = "raise",
    ) -> Union[npt.NDArray[np.float64], list[npt.NDArray[np.float64]]]:
        """Poses (N, m): every solution of each pose, a list of N (k, dof) arrays."""
    def force_polytope(
        self,
        q: ArrayLike,
        components: Optional[Sequence[str]] = None,
        *,
        frame: Frame = "world",
        gravity: bool = True,
        payload: float = 0.0,
        payload_com: Optional[Sequence[float]] = None,
        load: Optional[Load] = None,
    ) -> Any:
        """The force polytope at q (a ForcePolytope), or a list of them for q of shape (N, dof)."""
    def compliance(
        self, q: ArrayLike, *, frame: Frame = "world", at: Optional[ArrayLike] = None
    ) -> Any:
        """C (joint springs and a compliant device in series) about `at` (from the tool point,
        tool axes, m), in `frame` axes, with the centre of compliance; a list for q (N, dof)."""
