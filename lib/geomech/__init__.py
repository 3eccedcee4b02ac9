"""geomech: geometric mechanics of planar robotic locomotion, in numpy.

The package reads like the mathematics it implements, one concept a module:

* :mod:`geomech.se2`: the group SE(2) (``SE2``), its Lie algebra (``hat``, ``vee``, ``ad``,
  ``bracket``);
* :mod:`geomech.velocities`: lifted actions, body and spatial velocities, the transport of a
  moving body by the left and right actions, the velocity field of a rigid motion and its
  instantaneous centre;
* :mod:`geomech.integrators`: Lie-group integrators (Lie-Euler, RKMK4) for ``g_dot = g xi``;
* :mod:`geomech.manifolds`: charts and atlases of the circle, the sphere and the torus;
* :mod:`geomech.locomotion`: the kinematic snake (frames, Jacobians, Pfaffian constraints,
  the local connection), gaits, the reconstruction of motion, connection vector fields and
  height functions, and the Hatton-Choset convention converters;
* :mod:`geomech.symbolic`: the sympy mirror of the algebra and of the snake's derivation
  (needs sympy, imported on first access).

``import geomech`` needs numpy only.
"""

from __future__ import annotations

from geomech._lazy import submodule_getattr
from geomech.se2 import (
    SE2,
    ad,
    bracket,
    compiled_kernels,
    get_num_threads,
    hat,
    set_compiled_kernels,
    set_num_threads,
    vee,
)
from geomech.velocities import (
    TeLg,
    TeRg,
    TgLginv,
    TgLh,
    TgRginv,
    TgRh,
    adjoint_from_lifted_actions,
    body_velocity,
    g_dot_from_body,
    g_dot_from_spatial,
    spatial_velocity,
)
from geomech.locomotion import (
    EllipseGait,
    FourierGait,
    FunctionGait,
    Gait,
    KinematicSnake,
    Trajectory,
    paper_gait,
)
from geomech import integrators, locomotion, velocities

__version__ = "0.1.0"

__all__ = [
    "SE2",
    "hat",
    "vee",
    "bracket",
    "ad",
    "set_num_threads",
    "get_num_threads",
    "compiled_kernels",
    "set_compiled_kernels",
    "TgLh",
    "TgRh",
    "TeLg",
    "TgLginv",
    "TeRg",
    "TgRginv",
    "adjoint_from_lifted_actions",
    "body_velocity",
    "spatial_velocity",
    "g_dot_from_body",
    "g_dot_from_spatial",
    "KinematicSnake",
    "Trajectory",
    "Gait",
    "FourierGait",
    "EllipseGait",
    "FunctionGait",
    "paper_gait",
]

__getattr__ = submodule_getattr(__name__, globals())
