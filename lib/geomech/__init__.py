"""geomech: geometric mechanics of robotic locomotion.

The numeric core (``SE2``, ``hat``, ``vee``, ``bracket``, ``ad``, the lifted actions, and the
kinematic snake: ``KinematicSnake``, the gaits, the Lie-group integrator) needs only numpy and
is imported eagerly. Modules that need sympy or matplotlib (``geomech.symbolic``,
``geomech.snake_symbolic``, ``geomech.errata``, ``geomech.plotting``, ``geomech.widgets``)
are imported on first access, so ``import geomech`` stays fast.
"""

from __future__ import annotations

from ._lazy import submodule_getattr

from .lifted import (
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
from .se2 import SE2, ad, bracket, compiled_kernels, get_num_threads, hat, set_compiled_kernels, set_num_threads, vee
from .gaits import EllipseGait, FourierGait, FunctionGait, Gait, paper_gait
from .snake import KinematicSnake, Trajectory
from . import gaits, lie_integrators, snake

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
