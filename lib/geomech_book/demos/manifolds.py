r"""Chapter-only demonstrations for "Configuration spaces and manifolds" (paper Section 2).

The reusable mathematics (charts, atlases, transition maps, the torus and sphere
embeddings, tangent vectors) is :mod:`geomech_book.manifolds`; this module holds what only the
chapter, its figures and its explorers show:

* the configuration blocks of Section 2.2 (Figures 2-3): ``S^1`` (:func:`circle_point`, a
  revolute joint), the cylinder ``R^1 x S^1`` (:func:`cylinder_point`), the sphere ``S^2``
  as the direction of a rod on a ball joint (:func:`spherical_pendulum_tip`) and a
  pan-tilt head that is *not* a chart of it (:func:`pan_tilt_direction`);
* the torus ``T^2`` as the configuration space of :class:`TwoLinkArm`, the closed curves
  :class:`TorusLine` with their tangent vectors (Sections 2.5-2.6), and
  :func:`wrap_polyline` to draw such a curve in the flat square of an angle chart.

Example:
    >>> import numpy as np
    >>> from geomech_book.demos import manifolds as manifold_demos
    >>> np.round(manifold_demos.TwoLinkArm(1.0, 0.5).tip([np.pi / 2, -np.pi / 2]), 12)
    array([0.5, 1. ])
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array, positive_number
from geomech_book.manifolds import (
    SPHERE_ATOL,
    TangentVector,
    TorusAngleChart,
    pushforward,
    torus_jacobian,
    torus_point,
    wrap_angle,
)
from geomech.se2 import SE2

__all__ = [
    "circle_point",
    "cylinder_point",
    "pan_tilt_direction",
    "spherical_pendulum_tip",
    "TorusLine",
    "TwoLinkArm",
    "wrap_polyline",
]


def circle_point(theta, radius: float = 1.0) -> np.ndarray:
    """The point ``radius (cos theta, sin theta)`` of the circle ``S^1``, shape ``(..., 2)``.

    The configuration space of a revolute joint that turns all the way round (paper
    Section 2.2, Figure 2(b)).
    """
    where = "circle_point"
    r = positive_number(radius, "radius", where=where)
    th = as_array(theta, "theta", where=where)
    return r * np.stack([np.cos(th), np.sin(th)], axis=-1)


def cylinder_point(q, radius: float = 1.0) -> np.ndarray:
    """The point ``(radius cos theta, radius sin theta, s)`` of the cylinder ``R^1 x S^1``.

    Args:
        q: ``(s, theta)`` (a prismatic and a revolute joint), shape ``(..., 2)``.
        radius: the cylinder's radius.

    Returns:
        shape ``(..., 3)``.
    """
    where = "cylinder_point"
    r = positive_number(radius, "radius", where=where)
    a = as_array(q, "q", (2,), where=where)
    s, th = a[..., 0], a[..., 1]
    return np.stack([r * np.cos(th), r * np.sin(th), s], axis=-1)


def pan_tilt_direction(q) -> np.ndarray:
    r"""The unit vector of a pan-tilt head: pan ``theta_1`` about ``z``, then tilt ``theta_2``.

    ``(cos theta_2 cos theta_1, cos theta_2 sin theta_1, sin theta_2)``: a map from the
    torus of the two joint angles **onto** ``S^2`` that is not a chart: every point of
    ``S^2`` is reached twice (``(theta_1, theta_2)`` and ``(theta_1 + pi, pi - theta_2)``)
    and at the poles, ``theta_2 = ±pi/2``, its Jacobian drops rank (gimbal lock).

    Args:
        q: ``(theta_1, theta_2)``, shape ``(..., 2)``.

    Returns:
        shape ``(..., 3)``.
    """
    a = as_array(q, "q", (2,), where="pan_tilt_direction")
    t1, t2 = a[..., 0], a[..., 1]
    return np.stack([np.cos(t2) * np.cos(t1), np.cos(t2) * np.sin(t1), np.sin(t2)], axis=-1)


def spherical_pendulum_tip(direction, length: float = 1.0) -> np.ndarray:
    """The tip ``length * u`` of a rod on a ball joint at the origin pointing along ``u in S^2``.

    The direction of an axisymmetric rod on a ball joint is a point of ``S^2`` (paper
    Figure 3(b)); the full orientation of a rigid body on a ball joint is in ``SO(3)``, a
    3-manifold.

    Args:
        direction: unit vectors, shape ``(..., 3)``.
        length: the rod's length.

    Raises:
        ValueError: if a direction is not a unit vector.
    """
    where = "spherical_pendulum_tip"
    L = positive_number(length, "length", where=where)
    u = as_array(direction, "direction", (3,), where=where)
    off = np.abs(np.linalg.norm(u, axis=-1) - 1.0) > SPHERE_ATOL
    if np.any(off):
        raise ValueError(f"{where}: argument 'direction' has {int(np.count_nonzero(off))} vector(s) that are not "
                         f"unit vectors (tolerance {SPHERE_ATOL:g})")
    return L * u


class TorusLine:
    r"""The closed curve ``x(t) = x_0 + t (p, q)`` of ``T^2``, ``t in [0, 2 pi]``, with winding numbers ``(p, q)``.

    In the angle chart it is a straight line of slope ``q / p``; on the embedded torus it
    winds ``p`` times around the central axis and ``q`` times around the tube (a torus knot
    when ``p`` and ``q`` are coprime). Its tangent vector at ``t`` has the constant chart
    components ``(p, q)`` and is drawn in ``R^3`` as ``DE(x(t)) (p, q)``
    (:func:`geomech_book.manifolds.pushforward`). Non-integer ``p, q`` are allowed: the curve is then not closed
    on ``[0, 2 pi]``.

    Args:
        winding: ``(p, q)``.
        start: ``x_0``.
        major, minor: radii of the embedded torus.

    Example:
        >>> line = TorusLine((1, 2))
        >>> line.coordinates(np.pi / 2)
        array([1.57079633, 3.14159265])
        >>> np.round(line.tangent(0.0), 12)      # DE(0, 0) (1, 2)
        array([0., 3., 2.])
    """

    def __init__(self, winding=(1.0, 1.0), start=(0.0, 0.0), major: float = 2.0, minor: float = 1.0):
        where = "TorusLine"
        self.winding = as_array(winding, "winding", (2,), where=where).copy()
        self.start = as_array(start, "start", (2,), where=where).copy()
        if self.winding.shape != (2,) or self.start.shape != (2,):
            raise ValueError(f"{where}: arguments 'winding' and 'start' must have shape (2,)")
        self.major = positive_number(major, "major", where=where)
        self.minor = positive_number(minor, "minor", where=where)
        if not self.minor < self.major:
            raise ValueError(f"{where}: the torus needs minor < major, got major={major:g}, minor={minor:g}")

    def coordinates(self, t) -> np.ndarray:
        """``x(t)`` (not wrapped), shape ``(..., 2)`` for ``t`` of shape ``(...)``."""
        tt = as_array(t, "t", where="TorusLine.coordinates")
        return self.start + tt[..., None] * self.winding

    def velocity(self, t) -> np.ndarray:
        """``x'(t) = (p, q)``: the tangent vector's components in the basis ``d/dtheta_i``."""
        tt = as_array(t, "t", where="TorusLine.velocity")
        return np.broadcast_to(self.winding, tt.shape + (2,)).copy()

    def point(self, t) -> np.ndarray:
        """``E(x(t))`` in ``R^3``."""
        return torus_point(self.coordinates(t), self.major, self.minor)

    def tangent(self, t) -> np.ndarray:
        """``d/dt E(x(t)) = DE(x(t)) x'(t)`` in ``R^3``, tangent to the torus."""
        return pushforward(torus_jacobian(self.coordinates(t), self.major, self.minor), self.velocity(t))

    def tangent_vector(self, t, chart: TorusAngleChart | None = None) -> TangentVector:
        """The point ``(x(t), x'(t))`` of ``TT^2`` in an angle chart (default: centred at ``x(t)``)."""
        x = self.coordinates(t)
        if chart is None:
            if x.ndim != 1:
                raise ValueError("TorusLine.tangent_vector: give a chart for a batch of times")
            chart = TorusAngleChart(x, self.major, self.minor)
        return TangentVector(chart, wrap_angle(x, chart.centre), self.velocity(t))


class TwoLinkArm:
    r"""A planar arm of two links on revolute joints: its configuration space is ``T^2``.

    Joint 1 at the world origin turns link 1 (length ``l1``) by ``theta_1`` from the world
    ``x`` axis; joint 2 at the end of link 1 turns link 2 (length ``l2``) by ``theta_2``
    relative to link 1. With ``R(a)`` a rotation and ``T(l)`` a translation along ``x``::

        g_world_link1 = R(theta_1)
        g_world_link2 = g_world_link1 T(l1) R(theta_2)
        tip           = g_world_link2 (l2, 0)

    so ``tip = l1 (cos theta_1, sin theta_1) + l2 (cos(theta_1 + theta_2), sin(theta_1 + theta_2))``.
    Each angle and the same angle plus ``2 pi`` give the same arm, so the configurations are
    the points of ``S^1 x S^1 = T^2`` (paper Section 2.2, Figure 3(b)).

    Args:
        l1, l2: link lengths (positive).

    Example:
        >>> arm = TwoLinkArm(1.0, 0.5)
        >>> np.round(arm.tip([np.pi / 2, -np.pi / 2]), 12)
        array([0.5, 1. ])
    """

    def __init__(self, l1: float = 1.0, l2: float = 0.7):
        self.l1 = positive_number(l1, "l1", where="TwoLinkArm")
        self.l2 = positive_number(l2, "l2", where="TwoLinkArm")

    def _q(self, q, where):
        return as_array(q, "q", (2,), where=f"TwoLinkArm.{where}")

    def frames(self, q) -> dict:
        """``{"g_world_link1": SE2, "g_world_link2": SE2}`` for joint angles ``q`` (shape ``(..., 2)``)."""
        a = self._q(q, "frames")
        zero = np.zeros(a.shape[:-1])
        g1 = SE2.from_xy_theta(zero, zero, a[..., 0])
        g2 = g1 @ SE2.from_xy_theta(zero + self.l1, zero, a[..., 1])
        return {"g_world_link1": g1, "g_world_link2": g2}

    def joint_positions(self, q) -> np.ndarray:
        """The base, the elbow and the tip, shape ``(..., 3, 2)``."""
        a = self._q(q, "joint_positions")
        f = self.frames(a)
        base = f["g_world_link1"].translation()
        elbow = f["g_world_link2"].translation()
        tip = f["g_world_link2"] @ np.broadcast_to([self.l2, 0.0], a.shape[:-1] + (2,))
        return np.stack([base, elbow, tip], axis=-2)

    def tip(self, q) -> np.ndarray:
        """The tip position, shape ``(..., 2)``."""
        return self.joint_positions(q)[..., 2, :]

    def tip_jacobian(self, q) -> np.ndarray:
        """``d tip / d q``, shape ``(..., 2, 2)``; singular iff ``sin theta_2 = 0`` (arm straight or folded)."""
        a = self._q(q, "tip_jacobian")
        t1, t12 = a[..., 0], a[..., 0] + a[..., 1]
        J = np.empty(a.shape[:-1] + (2, 2))
        J[..., 0, 0] = -self.l1 * np.sin(t1) - self.l2 * np.sin(t12)
        J[..., 1, 0] = self.l1 * np.cos(t1) + self.l2 * np.cos(t12)
        J[..., 0, 1] = -self.l2 * np.sin(t12)
        J[..., 1, 1] = self.l2 * np.cos(t12)
        return J

    def __repr__(self) -> str:
        return f"TwoLinkArm(l1={self.l1:g}, l2={self.l2:g})"


def wrap_polyline(angles) -> np.ndarray:
    """A polyline of angle pairs wrapped into ``[-pi, pi)^2``, with NaN rows at the jumps.

    Drawing a curve of ``T^2`` in the flat square of its angle chart: where a coordinate
    wraps around (a crossing of the cut of the chart) the line is broken instead of being
    drawn across the square.

    Args:
        angles: shape ``(m, d)``, a sampled curve (consecutive samples closer than ``pi``).

    Returns:
        shape ``(m + j, d)``: the wrapped samples with a NaN row inserted at each of the
        ``j`` jumps.

    Example:
        >>> wrap_polyline([[3.0, 0.0], [3.3, 0.0]]).round(3)
        array([[ 3.   ,  0.   ],
               [   nan,    nan],
               [-2.983,  0.   ]])
    """
    a = as_array(angles, "angles", where="wrap_polyline")
    if a.ndim != 2:
        raise ValueError(f"wrap_polyline: argument 'angles' must have shape (m, d), got shape {a.shape}")
    w = wrap_angle(a)
    if len(w) < 2:
        return w
    jumps = np.nonzero(np.any(np.abs(np.diff(w, axis=0)) > np.pi, axis=1))[0]
    return np.insert(w, jumps + 1, np.nan, axis=0)
