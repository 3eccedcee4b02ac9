r"""Configuration spaces as manifolds: charts, transition maps, embeddings, tangent vectors.

The chapter "Configuration spaces and manifolds" (paper Sections 2, 2.1, 2.2, 2.5, 2.6) is
computed by this module. Everything is vectorised over leading batch dimensions and
validates its input (bad input raises an exception naming the argument).

Charts and atlases (paper eqs. (1)-(3), Figure 1)
    A chart ``(U, phi)`` of an n-manifold ``M`` is a homeomorphism ``phi: U -> phi(U)`` from
    an open set ``U`` of ``M`` onto an open set of ``R^n``; here ``M`` is embedded in
    ``R^k`` and a :class:`Chart` maps points ``p`` (shape ``(..., k)``) to coordinates
    ``x = phi(p)`` (shape ``(..., n)``) and back. Two charts are *smoothly compatible* if
    the **transition map** ``phi_b o phi_a^{-1}`` (:func:`transition_map`) is smooth on
    ``phi_a(U_a ∩ U_b)``; its Jacobian (:func:`transition_jacobian`) changes the
    components of tangent vectors from one chart to the other. Charts provided:

    * :class:`StereographicChart` (projection of ``S^2`` from its north or south pole): two
      of them form an atlas of the sphere, with transition map ``w -> w / |w|^2``;
    * :class:`SphericalChart` (latitude and longitude about any axis);
    * :class:`TorusAngleChart` (the two angles of the torus ``T^2``, on a window of width
      ``2 pi`` around any centre): four of them form an atlas, with transition maps that
      shift the angles by multiples of ``2 pi``.

The configuration blocks of Section 2.2 (Figures 2-3)
    ``R^1`` (a prismatic joint), ``S^1`` (:func:`circle_point`, a revolute joint), the
    cylinder ``R^1 x S^1`` (:func:`cylinder_point`, a prismatic and a revolute joint), the
    torus ``T^2 = S^1 x S^1`` (:func:`torus_point`, two revolute joints, e.g.
    :class:`TwoLinkArm`) and the sphere ``S^2`` (:func:`spherical_pendulum_tip`, the
    direction of a rod on a ball joint).

Curves, tangent vectors and the tangent bundle (Sections 2.5-2.6)
    A curve ``t -> x(t)`` in a chart has the velocity ``x'(t)`` (the components of the
    tangent vector in the basis ``d/dx^i``); pushed forward by the derivative of the
    embedding it is the ordinary velocity ``d/dt p(t)`` in ``R^k``
    (:func:`pushforward`, :class:`TorusLine`). A point of the tangent bundle ``TQ`` is a
    :class:`TangentVector`, with natural coordinates ``(x^1..x^n, v^1..v^n)`` and the
    projection ``pi(x, v) = x`` (:func:`bundle_projection`).

Example:
    >>> import numpy as np
    >>> from geomech import manifolds
    >>> north, south = manifolds.StereographicChart("north"), manifolds.StereographicChart("south")
    >>> p = np.array([0.6, 0.0, 0.8])
    >>> north.coordinates(p), south.coordinates(p)
    (array([3., 0.]), array([0.33333333, 0.        ]))
    >>> manifolds.transition_map(north, south, [3.0, 0.0])      # w / |w|^2
    array([0.33333333, 0.        ])
"""

from __future__ import annotations

import math

import numpy as np

from geomech._validate import as_array, broadcast_batch, is_real_number
from geomech.se2 import SE2

__all__ = [
    "Chart",
    "StereographicChart",
    "SphericalChart",
    "TorusAngleChart",
    "sphere_atlas",
    "torus_atlas",
    "transition_map",
    "transition_jacobian",
    "overlap",
    "wrap_angle",
    "wrap_polyline",
    "circle_point",
    "cylinder_point",
    "torus_point",
    "torus_jacobian",
    "torus_normal",
    "torus_angles",
    "spherical_pendulum_tip",
    "pan_tilt_direction",
    "pushforward",
    "TangentVector",
    "bundle_projection",
    "TorusLine",
    "TwoLinkArm",
    "SPHERE_ATOL",
    "CUT_ATOL",
]

#: Tolerance of the test ``| |p| - 1 | <= SPHERE_ATOL`` (and its analogue on the torus) that
#: decides whether a point lies on the manifold.
SPHERE_ATOL = 1e-9
#: Points closer than this (in angle, or in distance on the unit sphere) to the cut of a
#: :class:`SphericalChart` or :class:`TorusAngleChart` are treated as outside its open
#: domain: a point computed to lie *on* the cut is, after rounding, on either side of it.
CUT_ATOL = 1e-12


def _positive(value, name: str, where: str) -> float:
    if not is_real_number(value) or not math.isfinite(value) or value <= 0:
        raise ValueError(f"{where}: argument {name!r} must be a positive finite number, got {value!r}")
    return float(value)


def _count(mask: np.ndarray) -> int:
    return int(np.size(mask) - np.count_nonzero(mask))


def wrap_angle(theta, centre=0.0) -> np.ndarray:
    """Angles reduced to the window ``[centre - pi, centre + pi)`` (same point of ``S^1``).

    Args:
        theta: angles in radians, shape ``(...)``.
        centre: centre of the window, broadcast against ``theta``.

    Returns:
        ``theta - 2 pi k`` with the integer ``k`` that puts it in the window.

    Example:
        >>> float(wrap_angle(3 * np.pi / 2))
        -1.5707963267948966
    """
    th = as_array(theta, "theta", where="wrap_angle")
    c = as_array(centre, "centre", where="wrap_angle")
    return c + np.mod(th - c + np.pi, 2 * np.pi) - np.pi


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


# ============================================================================ charts
class Chart:
    r"""A chart ``(U, phi)`` of an n-manifold embedded in ``R^k`` (paper eqs. (1)-(3)).

    Subclasses implement the chart map ``phi`` (:meth:`coordinates`), its inverse
    ``phi^{-1}`` (:meth:`point`), the domain ``U`` (:meth:`contains`), the image
    ``phi(U)`` (:meth:`in_image`) and the two derivatives. Defining identities (tested in
    ``tests/test_manifolds.py``)::

        chart.coordinates(chart.point(x)) == x             for x in phi(U)
        chart.point(chart.coordinates(p)) == p             for p in U
        chart.coordinates_jacobian(p) @ chart.point_jacobian(x) == I_n     (p = phi^{-1}(x))

    Attributes:
        name: a short label, e.g. ``"sigma_N"``.
        dim: ``n``, the dimension of the manifold.
        ambient_dim: ``k``, the dimension of the space it is embedded in.
    """

    name: str = "phi"
    dim: int = 0
    ambient_dim: int = 0

    # -- to implement
    def _on_manifold(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _contains(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _in_image(self, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _coordinates(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _point(self, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _point_jacobian(self, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _coordinates_jacobian(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    manifold_name: str = "the manifold"
    domain_text: str = "U"

    # -- validated public interface
    def _check_points(self, p, where: str, name: str = "p") -> np.ndarray:
        arr = as_array(p, name, (self.ambient_dim,), where=where)
        on = self._on_manifold(arr)
        if not np.all(on):
            raise ValueError(
                f"{where}: argument {name!r} has {_count(on)} point(s) that do not lie on "
                f"{self.manifold_name} (tolerance {SPHERE_ATOL:g})"
            )
        return arr

    def _check_coords(self, x, where: str, name: str = "x") -> np.ndarray:
        arr = as_array(x, name, (self.dim,), where=where)
        inside = self._in_image(arr)
        if not np.all(inside):
            raise ValueError(
                f"{where}: argument {name!r} has {_count(inside)} point(s) outside the image "
                f"phi(U) of chart {self.name!r}"
            )
        return arr

    def contains(self, p) -> np.ndarray:
        """Whether each point ``p`` (shape ``(..., k)``, on the manifold) lies in ``U``."""
        arr = self._check_points(p, f"{type(self).__name__}.contains")
        return self._contains(arr)

    def in_image(self, x) -> np.ndarray:
        """Whether each coordinate tuple ``x`` (shape ``(..., n)``) lies in ``phi(U)``."""
        arr = as_array(x, "x", (self.dim,), where=f"{type(self).__name__}.in_image")
        return self._in_image(arr)

    def coordinates(self, p) -> np.ndarray:
        """The coordinates ``x = phi(p)`` of points of ``U`` (paper eq. (3)).

        Args:
            p: points of the manifold, shape ``(..., k)``, all in the domain ``U``.

        Returns:
            shape ``(..., n)``.

        Raises:
            ValueError: if a point is not on the manifold or not in ``U``.
        """
        where = f"{type(self).__name__}.coordinates"
        arr = self._check_points(p, where)
        inside = self._contains(arr)
        if not np.all(inside):
            raise ValueError(
                f"{where}: argument 'p' has {_count(inside)} point(s) outside the domain U of "
                f"chart {self.name!r} ({self.domain_text})"
            )
        return self._coordinates(arr)

    def point(self, x) -> np.ndarray:
        """The point ``p = phi^{-1}(x)`` with coordinates ``x`` (shape ``(..., n)``).

        Returns:
            shape ``(..., k)``.

        Raises:
            ValueError: if a coordinate tuple is outside ``phi(U)``.
        """
        return self._point(self._check_coords(x, f"{type(self).__name__}.point"))

    def point_jacobian(self, x) -> np.ndarray:
        """``D(phi^{-1})(x)``, shape ``(..., k, n)``: column ``i`` is the coordinate vector
        ``d/dx^i`` at ``phi^{-1}(x)``, drawn in ``R^k`` (a basis of the tangent space)."""
        return self._point_jacobian(self._check_coords(x, f"{type(self).__name__}.point_jacobian"))

    def coordinates_jacobian(self, p) -> np.ndarray:
        """``D phi(p)``, shape ``(..., n, k)``, of the chart's smooth extension to a
        neighbourhood of ``U`` in ``R^k`` (only its action on tangent vectors matters)."""
        where = f"{type(self).__name__}.coordinates_jacobian"
        arr = self._check_points(p, where)
        inside = self._contains(arr)
        if not np.all(inside):
            raise ValueError(
                f"{where}: argument 'p' has {_count(inside)} point(s) outside the domain U of "
                f"chart {self.name!r} ({self.domain_text})"
            )
        return self._coordinates_jacobian(arr)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"


def _unit_sphere(p: np.ndarray) -> np.ndarray:
    return np.abs(np.linalg.norm(p, axis=-1) - 1.0) <= SPHERE_ATOL


class StereographicChart(Chart):
    r"""Stereographic projection of the unit sphere ``S^2`` from its north or south pole.

    From the north pole ``N = (0, 0, 1)``, a point ``p = (X, Y, Z) != N`` is sent to the
    point where the line from ``N`` through ``p`` meets the equatorial plane:

    .. math::  \sigma_N(p) = \frac{(X, Y)}{1 - Z}, \qquad
               \sigma_N^{-1}(w) = \frac{(2 w, |w|^2 - 1)}{1 + |w|^2} ;

    from the south pole ``S = (0, 0, -1)``: ``sigma_S(p) = (X, Y) / (1 + Z)``. Each chart
    covers the sphere minus its pole, with image all of ``R^2``; together they form an atlas
    of ``S^2`` with transition map ``sigma_S o sigma_N^{-1}(w) = w / |w|^2`` on
    ``R^2 \ {0}`` (see :mod:`geomech_book.demos.manifolds_symbolic` for the derivation).

    Args:
        pole: ``"north"`` or ``"south"``.

    Example:
        >>> StereographicChart("south").coordinates([0.0, 0.0, 1.0])   # N maps to 0
        array([0., 0.])
    """

    dim, ambient_dim = 2, 3
    manifold_name = "the unit sphere S^2"

    def __init__(self, pole: str = "north"):
        if pole not in ("north", "south"):
            raise ValueError(f"StereographicChart: argument 'pole' must be 'north' or 'south', got {pole!r}")
        self.pole = pole
        self._s = 1.0 if pole == "north" else -1.0  # the pole is (0, 0, s)
        self.name = "sigma_N" if pole == "north" else "sigma_S"
        self.domain_text = f"S^2 minus the {pole} pole (0, 0, {self._s:+.0f})"

    def _on_manifold(self, p):
        return _unit_sphere(p)

    def _contains(self, p):
        return self._denominator(p) > 0.0

    def _in_image(self, x):
        return np.ones(x.shape[:-1], dtype=bool)

    def _denominator(self, p):
        """``1 - s Z``, computed without cancellation near the pole ``(0, 0, s)``.

        On the sphere ``1 - s Z = (X^2 + Y^2) / (1 + s Z)``; the right side keeps full relative
        accuracy where ``s Z`` is close to 1 (where ``1 - s Z`` would cancel).
        """
        sz = self._s * p[..., 2]
        rho2 = p[..., 0] ** 2 + p[..., 1] ** 2
        return np.where(sz > 0.0, rho2 / (1.0 + np.abs(sz)), 1.0 - sz)

    def _coordinates(self, p):
        d = self._denominator(p)
        return p[..., :2] / d[..., None]

    def _point(self, w):
        r2 = np.sum(w * w, axis=-1)
        d = 1.0 + r2
        return np.concatenate([2.0 * w / d[..., None], (self._s * (r2 - 1.0) / d)[..., None]], axis=-1)

    def _point_jacobian(self, w):
        u, v = w[..., 0], w[..., 1]
        d = 1.0 + u * u + v * v
        J = np.empty(w.shape[:-1] + (3, 2))
        J[..., 0, 0] = 2.0 * (d - 2.0 * u * u) / d**2
        J[..., 0, 1] = -4.0 * u * v / d**2
        J[..., 1, 0] = -4.0 * u * v / d**2
        J[..., 1, 1] = 2.0 * (d - 2.0 * v * v) / d**2
        J[..., 2, 0] = self._s * 4.0 * u / d**2
        J[..., 2, 1] = self._s * 4.0 * v / d**2
        return J

    def _coordinates_jacobian(self, p):
        X, Y = p[..., 0], p[..., 1]
        d = self._denominator(p)
        J = np.zeros(p.shape[:-1] + (2, 3))
        J[..., 0, 0] = 1.0 / d
        J[..., 1, 1] = 1.0 / d
        J[..., 0, 2] = self._s * X / d**2
        J[..., 1, 2] = self._s * Y / d**2
        return J


class SphericalChart(Chart):
    r"""Latitude and longitude on ``S^2`` about a chosen axis (the globe's chart).

    With a rotation matrix ``F`` whose columns are the chart's own axes (its third column
    is the polar axis, its first points at latitude 0, longitude 0), a point ``p`` with
    local coordinates ``p' = F^T p`` has

    .. math:: \text{latitude } \varphi = \arcsin p'_3 \in (-\pi/2, \pi/2), \qquad
              \text{longitude } \lambda = \operatorname{atan2}(p'_2, p'_1) \in (-\pi, \pi).

    The domain ``U`` is the sphere minus the closed half great circle from pole to pole
    through ``-F e_1`` (the "date line", which contains both poles): there the longitude
    jumps, and at the poles it is undefined. One such chart can never cover the sphere.

    Args:
        frame: the rotation matrix ``F`` (shape ``(3, 3)``); default the identity (poles
            at ``(0, 0, ±1)``, date line through ``(-1, 0, 0)``).
        name: a label for the chart.

    Example:
        >>> np.round(SphericalChart().coordinates([0.0, 1.0, 0.0]), 12)  # on the equator
        array([0.        , 1.57079633])
    """

    dim, ambient_dim = 2, 3
    manifold_name = "the unit sphere S^2"

    def __init__(self, frame=None, name: str = "latlon"):
        F = np.eye(3) if frame is None else as_array(frame, "frame", (3, 3), where="SphericalChart")
        if F.shape != (3, 3):
            raise ValueError(f"SphericalChart: argument 'frame' must have shape (3, 3), got shape {F.shape}")
        if not np.allclose(F.T @ F, np.eye(3), atol=1e-10) or np.linalg.det(F) < 0:
            raise ValueError("SphericalChart: argument 'frame' must be a rotation matrix (F^T F = I, det F = +1)")
        if not isinstance(name, str):
            raise TypeError("SphericalChart: argument 'name' must be a string")
        self.frame = F.copy()
        self.frame.setflags(write=False)
        self.name = name
        pole = F[:, 2]
        self.domain_text = (
            f"S^2 minus the half great circle from the pole ({pole[0]:+.0f}, {pole[1]:+.0f}, "
            f"{pole[2]:+.0f}) to the opposite pole through {tuple(np.round(-F[:, 0], 3))}"
        )

    def _local(self, p):
        return p @ self.frame  # = (F^T p^T)^T

    def _on_manifold(self, p):
        return _unit_sphere(p)

    def _contains(self, p):
        q = self._local(p)
        return ~((np.abs(q[..., 1]) <= CUT_ATOL) & (q[..., 0] <= CUT_ATOL))

    def _in_image(self, x):
        return (np.abs(x[..., 0]) < np.pi / 2) & (np.abs(x[..., 1]) < np.pi)

    def _coordinates(self, p):
        q = self._local(p)
        lat = np.arctan2(q[..., 2], np.hypot(q[..., 0], q[..., 1]))
        lon = np.arctan2(q[..., 1], q[..., 0])
        return np.stack([lat, lon], axis=-1)

    def _point(self, x):
        lat, lon = x[..., 0], x[..., 1]
        q = np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=-1)
        return q @ self.frame.T

    def _point_jacobian(self, x):
        lat, lon = x[..., 0], x[..., 1]
        Jl = np.zeros(x.shape[:-1] + (3, 2))
        Jl[..., 0, 0] = -np.sin(lat) * np.cos(lon)
        Jl[..., 1, 0] = -np.sin(lat) * np.sin(lon)
        Jl[..., 2, 0] = np.cos(lat)
        Jl[..., 0, 1] = -np.cos(lat) * np.sin(lon)
        Jl[..., 1, 1] = np.cos(lat) * np.cos(lon)
        return self.frame @ Jl

    def _coordinates_jacobian(self, p):
        q = self._local(p)
        a, b, c = q[..., 0], q[..., 1], q[..., 2]
        rho2 = a * a + b * b
        rho = np.sqrt(rho2)
        r2 = rho2 + c * c
        Jl = np.zeros(p.shape[:-1] + (2, 3))
        Jl[..., 0, 0] = -c * a / (rho * r2)
        Jl[..., 0, 1] = -c * b / (rho * r2)
        Jl[..., 0, 2] = rho / r2
        Jl[..., 1, 0] = -b / rho2
        Jl[..., 1, 1] = a / rho2
        return Jl @ self.frame.T


def sphere_atlas() -> tuple:
    """The two-chart atlas ``(sigma_N, sigma_S)`` of ``S^2`` by stereographic projection."""
    return StereographicChart("north"), StereographicChart("south")


# ---------------------------------------------------------------------------- the torus
def _check_radii(major, minor, where: str) -> tuple:
    R = _positive(major, "major", where)
    r = _positive(minor, "minor", where)
    if not r < R:
        raise ValueError(
            f"{where}: the torus needs minor < major (a ring torus), got major={R:g}, minor={r:g}"
        )
    return R, r


def torus_point(q, major: float = 2.0, minor: float = 1.0) -> np.ndarray:
    r"""The embedding ``E: T^2 -> R^3`` of the torus of revolution.

    .. math:: E(\theta_1, \theta_2) = \big((R + r\cos\theta_2)\cos\theta_1,\;
              (R + r\cos\theta_2)\sin\theta_1,\; r\sin\theta_2\big)

    ``theta_1`` turns around the central (``z``) axis, ``theta_2`` around the tube. ``E`` is
    ``2 pi``-periodic in each angle, so it is a map of ``T^2 = S^1 x S^1`` (paper Section
    2.2, Figure 3(b)).

    Args:
        q: angles ``(theta_1, theta_2)``, shape ``(..., 2)``.
        major: ``R``, distance from the axis to the centre of the tube.
        minor: ``r``, radius of the tube (``0 < r < R``).

    Returns:
        shape ``(..., 3)``.

    Example:
        >>> torus_point([0.0, 0.0])
        array([3., 0., 0.])
    """
    where = "torus_point"
    R, r = _check_radii(major, minor, where)
    a = as_array(q, "q", (2,), where=where)
    t1, t2 = a[..., 0], a[..., 1]
    rho = R + r * np.cos(t2)
    return np.stack([rho * np.cos(t1), rho * np.sin(t1), r * np.sin(t2)], axis=-1)


def torus_jacobian(q, major: float = 2.0, minor: float = 1.0) -> np.ndarray:
    """``DE(q)``, shape ``(..., 3, 2)``: columns ``dE/dtheta_1`` and ``dE/dtheta_2``.

    The columns span the tangent plane of the torus at ``E(q)``; they are orthogonal, of
    lengths ``R + r cos theta_2`` and ``r``.
    """
    where = "torus_jacobian"
    R, r = _check_radii(major, minor, where)
    a = as_array(q, "q", (2,), where=where)
    t1, t2 = a[..., 0], a[..., 1]
    rho = R + r * np.cos(t2)
    J = np.zeros(a.shape[:-1] + (3, 2))
    J[..., 0, 0] = -rho * np.sin(t1)
    J[..., 1, 0] = rho * np.cos(t1)
    J[..., 0, 1] = -r * np.sin(t2) * np.cos(t1)
    J[..., 1, 1] = -r * np.sin(t2) * np.sin(t1)
    J[..., 2, 1] = r * np.cos(t2)
    return J


def torus_normal(q, major: float = 2.0, minor: float = 1.0) -> np.ndarray:
    """The outward unit normal of the torus at ``E(q)``, shape ``(..., 3)``."""
    where = "torus_normal"
    _check_radii(major, minor, where)
    a = as_array(q, "q", (2,), where=where)
    t1, t2 = a[..., 0], a[..., 1]
    return np.stack([np.cos(t2) * np.cos(t1), np.cos(t2) * np.sin(t1), np.sin(t2)], axis=-1)


def _on_torus(p: np.ndarray, R: float, r: float) -> np.ndarray:
    rho = np.hypot(p[..., 0], p[..., 1])
    return (np.abs(np.hypot(rho - R, p[..., 2]) - r) <= SPHERE_ATOL * max(1.0, R)) & (rho > 0)


def torus_angles(p, major: float = 2.0, minor: float = 1.0) -> np.ndarray:
    """The angles ``(theta_1, theta_2)`` in ``[-pi, pi]`` of points ``p`` of the torus.

    The inverse of :func:`torus_point` up to multiples of ``2 pi``.

    Raises:
        ValueError: if a point is not on the torus.
    """
    where = "torus_angles"
    R, r = _check_radii(major, minor, where)
    a = as_array(p, "p", (3,), where=where)
    on = _on_torus(a, R, r)
    if not np.all(on):
        raise ValueError(f"{where}: argument 'p' has {_count(on)} point(s) that do not lie on the torus "
                         f"(major={R:g}, minor={r:g})")
    rho = np.hypot(a[..., 0], a[..., 1])
    return np.stack([np.arctan2(a[..., 1], a[..., 0]), np.arctan2(a[..., 2], rho - R)], axis=-1)


class TorusAngleChart(Chart):
    r"""The angle chart of ``T^2`` on the window ``(c_1 - pi, c_1 + pi) x (c_2 - pi, c_2 + pi)``.

    ``phi(E(theta_1, theta_2)) = (theta_1, theta_2)`` with each angle taken in its open
    window. The domain is the torus minus the two circles ``theta_i = c_i + pi``
    (the "cut" where an angle would jump by ``2 pi``). Four such charts, centred at
    ``(0, 0), (pi, 0), (0, pi), (pi, pi)``, cover the torus (:func:`torus_atlas`); their
    transition maps add constants ``2 pi k`` to the angles, so they are smooth, with
    identity Jacobian.

    Args:
        centre: ``(c_1, c_2)``.
        major, minor: radii of the embedded torus (:func:`torus_point`).
        name: a label.
    """

    dim, ambient_dim = 2, 3
    manifold_name = "the torus"

    def __init__(self, centre=(0.0, 0.0), major: float = 2.0, minor: float = 1.0, name: str | None = None):
        self.major, self.minor = _check_radii(major, minor, "TorusAngleChart")
        c = as_array(centre, "centre", (2,), where="TorusAngleChart")
        if c.shape != (2,):
            raise ValueError(f"TorusAngleChart: argument 'centre' must have shape (2,), got shape {c.shape}")
        self.centre = c.copy()
        self.centre.setflags(write=False)
        self.name = name or f"angles about ({c[0]:.3g}, {c[1]:.3g})"
        self.domain_text = f"the torus minus the circles theta_1 = {c[0] + np.pi:.4g}, theta_2 = {c[1] + np.pi:.4g} (mod 2 pi)"

    def _on_manifold(self, p):
        return _on_torus(p, self.major, self.minor)

    def _raw(self, p):
        rho = np.hypot(p[..., 0], p[..., 1])
        return np.stack([np.arctan2(p[..., 1], p[..., 0]), np.arctan2(p[..., 2], rho - self.major)], axis=-1)

    def _coordinates(self, p):
        return wrap_angle(self._raw(p), self.centre)

    def _contains(self, p):
        x = self._coordinates(p)  # in [c - pi, c + pi)
        return np.all((x > self.centre - np.pi + CUT_ATOL) & (x < self.centre + np.pi - CUT_ATOL), axis=-1)

    def _in_image(self, x):
        return np.all(np.abs(x - self.centre) < np.pi, axis=-1)

    def _point(self, x):
        return torus_point(x, self.major, self.minor)

    def _point_jacobian(self, x):
        return torus_jacobian(x, self.major, self.minor)

    def _coordinates_jacobian(self, p):
        # the angles extend to R^3 minus the z axis and the core circle; their gradients:
        X, Y, Z = p[..., 0], p[..., 1], p[..., 2]
        rho2 = X * X + Y * Y
        rho = np.sqrt(rho2)
        s = rho - self.major
        d2 = s * s + Z * Z
        J = np.zeros(p.shape[:-1] + (2, 3))
        J[..., 0, 0] = -Y / rho2
        J[..., 0, 1] = X / rho2
        J[..., 1, 0] = -Z * X / (rho * d2)
        J[..., 1, 1] = -Z * Y / (rho * d2)
        J[..., 1, 2] = s / d2
        return J


def torus_atlas(major: float = 2.0, minor: float = 1.0) -> tuple:
    """Four angle charts of ``T^2`` (centres ``(0,0), (pi,0), (0,pi), (pi,pi)``) that cover it."""
    return tuple(
        TorusAngleChart(c, major, minor, name=n)
        for c, n in (((0.0, 0.0), "A"), ((np.pi, 0.0), "B"), ((0.0, np.pi), "C"), ((np.pi, np.pi), "D"))
    )


# ---------------------------------------------------------------------- transition maps
def _check_chart(chart, name: str, where: str) -> Chart:
    if not isinstance(chart, Chart):
        raise TypeError(f"{where}: argument {name!r} must be a Chart, got {type(chart).__name__}")
    return chart


def _check_pair(chart_a, chart_b, where: str):
    _check_chart(chart_a, "chart_a", where)
    _check_chart(chart_b, "chart_b", where)
    if (chart_a.dim, chart_a.ambient_dim) != (chart_b.dim, chart_b.ambient_dim) or \
            chart_a.manifold_name != chart_b.manifold_name:
        raise ValueError(f"{where}: charts {chart_a.name!r} and {chart_b.name!r} are charts of different manifolds")


def overlap(chart_a: Chart, chart_b: Chart, x) -> np.ndarray:
    """Whether coordinates ``x`` of ``chart_a`` lie in ``phi_a(U_a ∩ U_b)``, the domain of
    the transition map to ``chart_b``."""
    where = "overlap"
    _check_pair(chart_a, chart_b, where)
    arr = as_array(x, "x", (chart_a.dim,), where=where)
    ok = chart_a._in_image(arr)
    with np.errstate(all="ignore"):
        inside = chart_b._contains(chart_a._point(arr))
    return ok & inside


def _overlap_points(chart_a, chart_b, x, where):
    arr = chart_a._check_coords(x, where)
    p = chart_a._point(arr)
    inside = chart_b._contains(p)
    if not np.all(inside):
        raise ValueError(
            f"{where}: argument 'x' has {_count(inside)} point(s) outside the overlap "
            f"phi_a(U_a ∩ U_b) of charts {chart_a.name!r} and {chart_b.name!r}"
        )
    return arr, p


def transition_map(chart_a: Chart, chart_b: Chart, x) -> np.ndarray:
    r"""The transition map ``phi_b o phi_a^{-1}``: coordinates of ``chart_a`` to those of ``chart_b``.

    Defined on ``phi_a(U_a ∩ U_b)``. The charts are *smoothly compatible* when it is smooth
    (with a smooth inverse, the transition map the other way): this is the paper's "local map
    overlays are required to be smooth enough" (Section 2.1, Figure 1).

    Args:
        chart_a: the chart the coordinates ``x`` are given in.
        chart_b: the chart to convert to.
        x: coordinates in ``chart_a``, shape ``(..., n)``.

    Returns:
        coordinates in ``chart_b``, shape ``(..., n)``.

    Raises:
        ValueError: if a point is outside the overlap.

    Example:
        >>> n, s = sphere_atlas()
        >>> transition_map(n, s, [[1.0, 1.0], [0.0, -2.0]])
        array([[ 0.5,  0.5],
               [ 0. , -0.5]])
    """
    where = "transition_map"
    _check_pair(chart_a, chart_b, where)
    _, p = _overlap_points(chart_a, chart_b, x, where)
    return chart_b._coordinates(p)


def transition_jacobian(chart_a: Chart, chart_b: Chart, x) -> np.ndarray:
    r"""The Jacobian ``D(phi_b o phi_a^{-1})(x)``, shape ``(..., n, n)``, by the chain rule.

    ``D phi_b(p) D(phi_a^{-1})(x)`` with ``p = phi_a^{-1}(x)``. It maps the components
    ``v_a`` of a tangent vector in the basis ``d/dx_a^i`` to its components
    ``v_b = J v_a`` in the basis of ``chart_b``.

    Example:
        >>> n, s = sphere_atlas()
        >>> transition_jacobian(n, s, [2.0, 0.0])     # d(w/|w|^2)/dw at (2, 0)
        array([[-0.25,  0.  ],
               [ 0.  ,  0.25]])
    """
    where = "transition_jacobian"
    _check_pair(chart_a, chart_b, where)
    arr, p = _overlap_points(chart_a, chart_b, x, where)
    return chart_b._coordinates_jacobian(p) @ chart_a._point_jacobian(arr)


# ------------------------------------------------------------------ the other blocks
def circle_point(theta, radius: float = 1.0) -> np.ndarray:
    """The point ``radius (cos theta, sin theta)`` of the circle ``S^1``, shape ``(..., 2)``.

    The configuration space of a revolute joint that turns all the way round (paper
    Section 2.2, Figure 2(b)).
    """
    where = "circle_point"
    r = _positive(radius, "radius", where)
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
    r = _positive(radius, "radius", where)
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
    L = _positive(length, "length", where)
    u = as_array(direction, "direction", (3,), where=where)
    ok = _unit_sphere(u)
    if not np.all(ok):
        raise ValueError(f"{where}: argument 'direction' has {_count(ok)} vector(s) that are not unit vectors")
    return L * u


# ------------------------------------------------------------ tangent vectors, TQ
def pushforward(jacobian, v) -> np.ndarray:
    r"""The tangent vector with chart components ``v`` drawn in ``R^k``: ``J v``.

    If ``x(t)`` is a curve in a chart and ``p(t) = phi^{-1}(x(t))`` the same curve on the
    embedded manifold, the chain rule gives ``dp/dt = D(phi^{-1})(x) dx/dt``.

    Args:
        jacobian: ``D(phi^{-1})(x)`` or ``DE(q)``, shape ``(..., k, n)``.
        v: components, shape ``(..., n)``.

    Returns:
        shape ``(..., k)``.
    """
    where = "pushforward"
    J = as_array(jacobian, "jacobian", where=where)
    if J.ndim < 2:
        raise ValueError(f"{where}: argument 'jacobian' must have shape (..., k, n), got shape {J.shape}")
    vv = as_array(v, "v", (J.shape[-1],), where=where)
    broadcast_batch({"jacobian": J.shape[:-2], "v": vv.shape[:-1]}, where=where)
    return np.einsum("...kn,...n->...k", J, vv)


def bundle_projection(w, dim: int) -> np.ndarray:
    r"""The projection ``pi: TQ -> Q`` in natural coordinates: ``(x, v) -> x`` (paper Section 2.6).

    Args:
        w: natural coordinates ``(x^1..x^n, v^1..v^n)`` of points of ``TQ``, shape ``(..., 2n)``.
        dim: ``n``.

    Returns:
        shape ``(..., n)``.

    Example:
        >>> bundle_projection([0.1, 0.2, 3.0, 4.0], 2)
        array([0.1, 0.2])
    """
    if not isinstance(dim, (int, np.integer)) or isinstance(dim, bool) or dim < 1:
        raise ValueError(f"bundle_projection: argument 'dim' must be a positive integer, got {dim!r}")
    a = as_array(w, "w", (2 * int(dim),), where="bundle_projection")
    return a[..., :dim].copy()


class TangentVector:
    r"""A point ``W = (P, v)`` of the tangent bundle ``TQ``, described in a chart.

    ``x`` are the chart coordinates of the base point ``P`` and ``v`` the components of
    ``v in T_P Q`` in the chart's basis ``d/dx^i``; ``W`` has the natural coordinates
    ``(x, v)`` (paper Section 2.6). Defining identities::

        w.base() == x == bundle_projection(w.natural_coordinates, n)       # pi(W) = P
        w.to_chart(other).ambient() == w.ambient()     # the vector itself is chart-free

    Args:
        chart: a :class:`Chart`.
        x: base point coordinates, shape ``(..., n)``, in ``phi(U)``.
        v: components, shape ``(..., n)``.

    Example:
        >>> n, s = sphere_atlas()
        >>> w = TangentVector(n, [2.0, 0.0], [1.0, 0.0])
        >>> w.to_chart(s).v          # the Jacobian of w / |w|^2 at (2, 0)
        array([-0.25,  0.  ])
    """

    def __init__(self, chart: Chart, x, v):
        where = "TangentVector"
        self.chart = _check_chart(chart, "chart", where)
        xx = chart._check_coords(x, where)
        vv = as_array(v, "v", (chart.dim,), where=where)
        shape = broadcast_batch({"x": xx.shape[:-1], "v": vv.shape[:-1]}, where=where)
        self.x = np.broadcast_to(xx, shape + (chart.dim,)).copy()
        self.v = np.broadcast_to(vv, shape + (chart.dim,)).copy()

    @property
    def natural_coordinates(self) -> np.ndarray:
        """``(x^1..x^n, v^1..v^n)``, shape ``(..., 2n)``."""
        return np.concatenate([self.x, self.v], axis=-1)

    def base(self) -> np.ndarray:
        """``pi(W)``: the coordinates of the base point ``P``."""
        return bundle_projection(self.natural_coordinates, self.chart.dim)

    def base_point(self) -> np.ndarray:
        """``P`` itself, as a point of ``R^k``."""
        return self.chart._point(self.x)

    def ambient(self) -> np.ndarray:
        """The vector drawn in ``R^k``, tangent to the manifold at ``P``: ``D(phi^{-1})(x) v``."""
        return np.einsum("...kn,...n->...k", self.chart._point_jacobian(self.x), self.v)

    def to_chart(self, other: Chart) -> "TangentVector":
        """The same vector in another chart: ``(phi_b(P), D(phi_b o phi_a^{-1})(x) v)``."""
        where = "TangentVector.to_chart"
        _check_pair(self.chart, other, where)
        J = transition_jacobian(self.chart, other, self.x)
        return TangentVector(other, transition_map(self.chart, other, self.x),
                             np.einsum("...ij,...j->...i", J, self.v))

    def __repr__(self) -> str:
        return f"TangentVector(chart={self.chart.name!r}, x={np.round(self.x, 6).tolist()}, v={np.round(self.v, 6).tolist()})"


class TorusLine:
    r"""The closed curve ``x(t) = x_0 + t (p, q)`` of ``T^2``, ``t in [0, 2 pi]``, with winding numbers ``(p, q)``.

    In the angle chart it is a straight line of slope ``q / p``; on the embedded torus it
    winds ``p`` times around the central axis and ``q`` times around the tube (a torus knot
    when ``p`` and ``q`` are coprime). Its tangent vector at ``t`` has the constant chart
    components ``(p, q)`` and is drawn in ``R^3`` as ``DE(x(t)) (p, q)``
    (:func:`pushforward`). Non-integer ``p, q`` are allowed: the curve is then not closed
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
        self.major, self.minor = _check_radii(major, minor, where)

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


# ------------------------------------------------------------------------ the arm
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
        self.l1 = _positive(l1, "l1", "TwoLinkArm")
        self.l2 = _positive(l2, "l2", "TwoLinkArm")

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
