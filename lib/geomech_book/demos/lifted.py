r"""Transporting a moving body and its velocity by ``L_h`` or ``R_h`` (paper Sections 2.7, 2.9).

Helpers of the chapter "Lifted actions", built on :mod:`geomech.velocities`:

* :func:`geomech.velocities.transport` moves a body ``g`` with coordinate velocity ``g_dot`` by the left action
  (to ``h g`` with velocity ``T_gL_h g_dot``, paper eqs. (22), (24), (64)) or by the right
  action (to ``g h`` with velocity ``T_gR_h g_dot``, paper eqs. (23), (25), (79));
* :func:`velocities_before_after` tabulates the coordinate, body and spatial velocities
  before and after, and says which of the two is preserved (the body velocity by ``L_h``,
  paper eqs. (52)-(54); the spatial velocity by ``R_h``, eqs. (67)-(69)).

The velocity field of a rigid motion and its instantaneous centre are in
:mod:`geomech.velocities`. Conventions are those of :mod:`geomech.se2`: poses
``(x, y, theta)``, coordinate velocities ``g_dot = (x_dot, y_dot, theta_dot)``.

Example:
    >>> import numpy as np
    >>> from geomech import SE2
    >>> g, h = SE2.from_xy_theta(1.0, 0.0, 0.0), SE2.from_xy_theta(0.0, 0.0, np.pi / 2)
    >>> g_dot = np.array([1.0, 0.0, 0.0])               # sliding along world +x
    >>> pose, vel = transport(g, g_dot, h, "left")       # rotate the whole motion by 90 deg
    >>> np.round(pose.xy_theta(), 12), np.round(vel, 12)
    (array([0.        , 1.        , 1.57079633]), array([0., 1., 0.]))
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array, broadcast_batch
from geomech.velocities import SIDES, body_velocity, spatial_velocity, transport
from geomech.se2 import SE2

__all__ = ["velocities_before_after"]



def velocities_before_after(g: SE2, g_dot, h: SE2, side: str = "left") -> dict:
    r"""The velocities of a body before and after transport by ``L_h`` or ``R_h``.

    Args:
        g: the pose of the body (a single ``SE2`` or a batch).
        g_dot: its coordinate velocity, shape ``(..., 3)``.
        h: the acting element.
        side: ``"left"`` (``h g``, velocity ``T_gL_h g_dot``) or ``"right"`` (``g h``,
            velocity ``T_gR_h g_dot``).

    Returns:
        ``{"before": {...}, "after": {...}, "preserved": name}``, where each of ``before`` and
        ``after`` holds ``"pose"`` (an ``SE2``), ``"g_dot"``, ``"body"`` (``xi_b``, paper eqs.
        (52), (65)) and ``"spatial"`` (``xi_s``, eqs. (67), (80)), arrays of shape
        ``(..., 3)``; ``preserved`` is ``"body"`` for ``side="left"`` and ``"spatial"`` for
        ``side="right"``.

    Example:
        >>> g, h = SE2.from_xy_theta(1.0, 0.0, 0.0), SE2.from_xy_theta(0.0, 0.0, np.pi / 2)
        >>> table = velocities_before_after(g, [0.0, 0.0, 1.0], h, "right")
        >>> table["preserved"], np.round(table["after"]["spatial"] - table["before"]["spatial"], 12)
        ('spatial', array([0., 0., 0.]))
    """
    pose, velocity = transport(g, g_dot, h, side)
    rate = np.broadcast_to(as_array(g_dot, "g_dot", (3,), where="velocities_before_after"),
                           velocity.shape)

    def row(p, r):
        return {"pose": p, "g_dot": np.array(r), "body": body_velocity(p, r),
                "spatial": spatial_velocity(p, r)}

    return {
        "before": row(g, rate),
        "after": row(pose, velocity),
        "preserved": "body" if side == "left" else "spatial",
    }
