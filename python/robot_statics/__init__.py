"""The statics of serial robot arms from Python: joint torques, tool wrenches and payload
mass, batched over numpy arrays on every core.

Conventions: radians and SI units everywhere; a wrench is the one the tool exerts on its
environment (forces, then moments about the tool point), in world or tool axes;
tau = J(q)^T F + G(q). A function given q of shape (dof,) returns one answer; given
(N, dof) it returns the answers with a leading N axis.
"""

from ._robot_statics import (
    Compliance,
    Face,
    ForcePolytope,
    MassEstimate,
    Robot,
    StaticsError,
    StaticsWarning,
    __version__,
    builtin_names,
)

__all__ = [
    "Compliance",
    "Face",
    "ForcePolytope",
    "MassEstimate",
    "Robot",
    "StaticsError",
    "StaticsWarning",
    "__version__",
    "builtin_names",
]
