r"""Manifolds by charts: atlases, transition maps, the torus and sphere embeddings, tangent vectors.

Paper Sections 2, 2.1, 2.2, 2.5, 2.6 (the chapter "Configuration spaces and manifolds",
whose own demonstrations are :mod:`geomech_book.demos.manifolds`). Everything is vectorised
over leading batch dimensions and validates its input (bad input raises an exception naming
the argument).

Charts and atlases (paper eqs. (1)-(3), Figure 1)
    A chart ``(U, phi)`` of an n-manifold ``M`` is a homeomorphism ``phi: U -> phi(U)`` from
    an open set ``U`` of ``M`` onto an open set of ``R^n``; here ``M`` is embedded in
    ``R^k`` and a :class:`Chart` maps points ``p`` (shape ``(..., k)``) to coordinates
    ``x = phi(p)`` (shape ``(..., n)``) and back. Two charts are *smoothly compatible* if
    the **transition map** ``phi_b o phi_a^{-1}`` (:func:`transition_map`) is smooth on
    ``phi_a(U_a ∩ U_b)`` (:func:`overlap`); its Jacobian (:func:`transition_jacobian`)
    changes the components of tangent vectors from one chart to the other. Charts provided:

    * :class:`StereographicChart` (projection of ``S^2`` from its north or south pole): two
      of them form an atlas of the sphere (:func:`sphere_atlas`), with transition map
      ``w -> w / |w|^2``;
    * :class:`SphericalChart` (latitude and longitude about any axis);
    * :class:`TorusAngleChart` (the two angles of the torus ``T^2``, on a window of width
      ``2 pi`` around any centre): four of them form an atlas (:func:`torus_atlas`), with
      transition maps that shift the angles by multiples of ``2 pi``.

The torus ``T^2 = S^1 x S^1`` (paper Section 2.2, Figure 3)
    :func:`torus_point` embeds it in ``R^3``, with derivative :func:`torus_jacobian`, unit
    normal :func:`torus_normal` and inverse :func:`torus_angles`; :func:`wrap_angle` reduces
    angles to a window of ``S^1``.

Curves, tangent vectors and the tangent bundle (Sections 2.5-2.6)
    A curve ``t -> x(t)`` in a chart has the velocity ``x'(t)`` (the components of the
    tangent vector in the basis ``d/dx^i``); pushed forward by the derivative of the
    embedding it is the ordinary velocity ``d/dt p(t)`` in ``R^k``
    (:func:`pushforward`). A point of the tangent bundle ``TQ`` is a
    :class:`TangentVector`, with natural coordinates ``(x^1..x^n, v^1..v^n)`` and the
    projection ``pi(x, v) = x`` (:func:`bundle_projection`).

Example:
    >>> import numpy as np
    >>> from geomech_book import manifolds
    >>> north, south = manifolds.StereographicChart("north"), manifolds.StereographicChart("south")
    >>> p = np.array([0.6, 0.0, 0.8])
    >>> north.coordinates(p), south.coordinates(p)
    (array([3., 0.]), array([0.33333333, 0.        ]))
    >>> manifolds.transition_map(north, south, [3.0, 0.0])      # w / |w|^2
    array([0.33333333, 0.        ])
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array, broadcast_batch, positive_integer, positive_number, require_instance

__all__ = [
    "Chart", "StereographicChart", "SphericalChart", "TorusAngleChart", "sphere_atlas", "torus_atlas",
    "overlap", "transition_map", "transition_jacobian",
    "wrap_angle", "torus_point", "torus_jacobian", "torus_normal", "torus_angles",
    "pushforward", "TangentVector", "bundle_projection", "SPHERE_ATOL",
]

#: Tolerance of the test ``| |p| - 1 | <= SPHERE_ATOL`` (and its analogue on the torus) that
#: decides whether a point lies on the manifold.
SPHERE_ATOL = 1e-9
#: Points closer than this (in angle, or in distance on the unit sphere) to the cut of a
#: :class:`SphericalChart` or :class:`TorusAngleChart` are treated as outside its open
#: domain: a point computed to lie *on* the cut is, after rounding, on either side of it.
_CUT_ATOL = 1e-12


def _require_all(ok: np.ndarray, where: str, name: str, failing: str) -> None:
    """Raise ``ValueError`` saying how many entries of argument ``name`` are ``failing`` (where ``ok`` is False)."""
    if not np.all(ok):
        bad = int(np.size(ok) - np.count_nonzero(ok))
        raise ValueError(f"{where}: argument {name!r} has {bad} point(s) {failing}")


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


# ============================================================================ charts
class Chart:
    r"""A chart ``(U, phi)`` of an n-manifold embedded in ``R^k`` (paper eqs. (1)-(3)).

    The public methods validate their input and call the subclass's array implementations:
    ``_on_manifold(p)`` and ``_contains(p)`` (masks: ``p`` on the manifold, ``p`` in ``U``),
    ``_in_image(x)`` (``x`` in ``phi(U)``), ``_coordinates(p)`` (``phi``), ``_point(x)``
    (``phi^{-1}``), ``_point_jacobian(x)`` and ``_coordinates_jacobian(p)``. Defining
    identities (tested in ``tests/geomech/test_manifolds.py``)::

        chart.coordinates(chart.point(x)) == x             for x in phi(U)
        chart.point(chart.coordinates(p)) == p             for p in U
        chart.coordinates_jacobian(p) @ chart.point_jacobian(x) == I_n     (p = phi^{-1}(x))

    Attributes:
        name: a short label, e.g. ``"sigma_N"``.
        dim: ``n``, the dimension of the manifold.
        ambient_dim: ``k``, the dimension of the space it is embedded in.
        manifold_name, domain_text: the manifold and the domain ``U`` in words, for messages.
    """

    name: str = "phi"
    dim: int = 0
    ambient_dim: int = 0
    manifold_name: str = "the manifold"
    domain_text: str = "U"

    def _check_points(self, p, where: str, *, in_domain: bool = False) -> np.ndarray:
        arr = as_array(p, "p", (self.ambient_dim,), where=where)
        on = self._on_manifold(arr)
        _require_all(on, where, "p", f"that do not lie on {self.manifold_name} (tolerance {SPHERE_ATOL:g})")
        if in_domain:
            _require_all(self._contains(arr), where, "p", f"outside the domain U of chart {self.name!r} ({self.domain_text})")
        return arr

    def _check_coords(self, x, where: str) -> np.ndarray:
        arr = as_array(x, "x", (self.dim,), where=where)
        inside = self._in_image(arr)
        _require_all(inside, where, "x", f"outside the image phi(U) of chart {self.name!r}")
        return arr

    def _where(self, method: str) -> str:
        return f"{type(self).__name__}.{method}"

    def contains(self, p) -> np.ndarray:
        """Whether each point ``p`` (shape ``(..., k)``, on the manifold) lies in ``U``."""
        return self._contains(self._check_points(p, self._where("contains")))

    def in_image(self, x) -> np.ndarray:
        """Whether each coordinate tuple ``x`` (shape ``(..., n)``) lies in ``phi(U)``."""
        return self._in_image(as_array(x, "x", (self.dim,), where=self._where("in_image")))

    def coordinates(self, p) -> np.ndarray:
        """The coordinates ``x = phi(p)``, shape ``(..., n)``, of points ``p`` of ``U`` (paper eq. (3)).

        Raises:
            ValueError: if a point (shape ``(..., k)``) is not on the manifold or not in ``U``.
        """
        return self._coordinates(self._check_points(p, self._where("coordinates"), in_domain=True))

    def point(self, x) -> np.ndarray:
        """The point ``p = phi^{-1}(x)``, shape ``(..., k)``, with coordinates ``x`` (shape ``(..., n)``).

        Raises:
            ValueError: if a coordinate tuple is outside ``phi(U)``.
        """
        return self._point(self._check_coords(x, self._where("point")))

    def point_jacobian(self, x) -> np.ndarray:
        """``D(phi^{-1})(x)``, shape ``(..., k, n)``: column ``i`` is the coordinate vector
        ``d/dx^i`` at ``phi^{-1}(x)``, drawn in ``R^k`` (a basis of the tangent space)."""
        return self._point_jacobian(self._check_coords(x, self._where("point_jacobian")))

    def coordinates_jacobian(self, p) -> np.ndarray:
        """``D phi(p)``, shape ``(..., n, k)``, of the chart's smooth extension to a
        neighbourhood of ``U`` in ``R^k`` (only its action on tangent vectors matters)."""
        arr = self._check_points(p, self._where("coordinates_jacobian"), in_domain=True)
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
        return ~((np.abs(q[..., 1]) <= _CUT_ATOL) & (q[..., 0] <= _CUT_ATOL))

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
    R = positive_number(major, "major", where=where)
    r = positive_number(minor, "minor", where=where)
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


def _angles_on_torus(p: np.ndarray, R: float) -> np.ndarray:
    rho = np.hypot(p[..., 0], p[..., 1])
    return np.stack([np.arctan2(p[..., 1], p[..., 0]), np.arctan2(p[..., 2], rho - R)], axis=-1)


def torus_angles(p, major: float = 2.0, minor: float = 1.0) -> np.ndarray:
    """The angles ``(theta_1, theta_2)`` in ``[-pi, pi]`` of points ``p`` of the torus.

    The inverse of :func:`torus_point` up to multiples of ``2 pi``.

    Raises:
        ValueError: if a point is not on the torus.
    """
    where = "torus_angles"
    R, r = _check_radii(major, minor, where)
    a = as_array(p, "p", (3,), where=where)
    _require_all(_on_torus(a, R, r), where, "p", f"that do not lie on the torus (major={R:g}, minor={r:g})")
    return _angles_on_torus(a, R)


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

    def _coordinates(self, p):
        return wrap_angle(_angles_on_torus(p, self.major), self.centre)

    def _contains(self, p):
        x = self._coordinates(p)  # in [c - pi, c + pi)
        return np.all((x > self.centre - np.pi + _CUT_ATOL) & (x < self.centre + np.pi - _CUT_ATOL), axis=-1)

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
def _check_pair(chart_a, chart_b, where: str):
    require_instance(chart_a, Chart, "chart_a", where=where)
    require_instance(chart_b, Chart, "chart_b", where=where)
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
    _require_all(inside, where, "x", f"outside the overlap phi_a(U_a ∩ U_b) of charts {chart_a.name!r} and {chart_b.name!r}")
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
    dim = positive_integer(dim, "dim", where="bundle_projection")
    a = as_array(w, "w", (2 * dim,), where="bundle_projection")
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
        self.chart = require_instance(chart, Chart, "chart", where=where)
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
