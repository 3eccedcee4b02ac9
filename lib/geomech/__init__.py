"""geomech: geometric mechanics of planar robotic locomotion, in numpy.

The package reads like the mathematics it implements, one concept a module:

* :mod:`geomech.se2`: the group SE(2) (``SE2``: exp, log, compose, act, adjoint, the
  manifold operations and the cumulative product), its Lie algebra (``hat``, ``vee``, ``ad``,
  ``bracket``), the Jacobians of exp and geodesic interpolation;
* :mod:`geomech.velocities`: lifted actions, body and spatial velocities, the transport of a
  moving body by the left and right actions, the velocity field of a rigid motion and its
  instantaneous centre;
* :mod:`geomech.integrators`: Lie-group integrators (Lie-Euler, RKMK4, Magnus) for ``g_dot = g xi``;
* :mod:`geomech.locomotion`: the kinematic snake (frames, Jacobians, Pfaffian constraints,
  the local connection), gaits, the reconstruction of motion, connection vector fields and
  height functions, a gait check, and the Hatton-Choset convention converters;
* :mod:`geomech.symbolic`: the sympy mirror of the algebra and of the snake's derivation
  (needs sympy, imported on first access);
* :mod:`geomech.validation`: the argument checks every function uses (public, for code built
  on geomech).

``import geomech`` needs numpy only.
"""

from __future__ import annotations

from geomech._lazy import submodule_getattr
from geomech.se2 import (SE2, ad, bracket, hat, interpolate, left_jacobian, left_jacobian_inverse,
                         right_jacobian, right_jacobian_inverse, vee)

# The rest is imported on first use (``geomech.KinematicSnake``, ``from geomech import body_velocity``),
# so that ``import geomech`` costs little more than ``import numpy``: name -> submodule.
_LAZY_NAMES = {name: module for module, names in {
    "velocities": ["TgLh", "TgRh", "TeLg", "TgLginv", "TeRg", "TgRginv", "adjoint_from_lifted_actions",
                   "body_velocity", "spatial_velocity", "g_dot_from_body", "g_dot_from_spatial"],
    "locomotion": ["KinematicSnake", "Trajectory", "simulate", "check_gait", "GaitCheck", "Gait",
                   "FourierGait", "EllipseGait", "FunctionGait", "paper_gait", "serpenoid_gait", "shape_to_hatton",
                   "shape_from_hatton", "connection_to_hatton", "connection_from_hatton", "link_index_to_hatton",
                   "design_gait", "GaitDesign", "first_order_objective", "path_length"],
}.items() for name in names}

__version__ = "0.1.0"

__all__ = ["SE2", "hat", "vee", "bracket", "ad", "interpolate", "right_jacobian", "left_jacobian",
           "right_jacobian_inverse", "left_jacobian_inverse", *_LAZY_NAMES]

__getattr__ = submodule_getattr(__name__, globals(), _LAZY_NAMES)


def __dir__():
    return sorted(set(globals()) | set(__all__))
