r"""Connection vector fields, height functions and the geometry of gaits (paper Section 3.3).

For a three-link kinematic snake the local connection ``xi = A(alpha) alpha_dot`` (paper
eq. (119); :meth:`~geomech.locomotion.snake.KinematicSnake.connection`) is a ``3 x 2`` matrix field over the
two-dimensional shape space ``alpha = (alpha_1, alpha_2)``. Each of its rows is a vector
field on shape space, the **connection vector field** of one body-velocity component
(Hatton & Choset 2011; the paper's Figures 10-12):

    A^k(alpha) = (A_k1(alpha), A_k2(alpha)),      xi_k = A^k(alpha) . alpha_dot,    k in {x, y, theta}

so the body velocity component ``xi_k`` at an instant is the *dot product* of the arrow at
the current shape with the gait's velocity ``alpha_dot``.

Conventions are those of :mod:`geomech.locomotion.snake` (links numbered from the front,
``alpha_i = theta_i - theta_{i+1}``, body frame on the middle link, ``xi = +A alpha_dot``;
Hatton's ``sysplotter`` writes ``xi = -A_h alpha_dot`` with the joint order reversed, see
:func:`geomech.locomotion.hatton.connection_to_hatton`). With the plus sign used here:

* the **height function** (constraint curvature, "curl") of row ``k`` is
  ``dA^k = dA_k2/d alpha_1 - dA_k1/d alpha_2`` (:func:`height_functions`);
* the **Lie bracket term** is ``[A_1, A_2]``, the se(2) bracket of the two columns
  (:func:`lie_bracket_term`), and the **total Lie bracket** is
  ``DA = dA + [A_1, A_2]`` (:func:`total_lie_bracket`);
* for ``n`` joints (a snake with three wheels and ``N = n + 1`` links) the curvature 2-form
  ``F^k_ij = dA_kj/d alpha_i - dA_ki/d alpha_j`` and the brackets ``[A_i, A_j]`` of all pairs
  of columns (:func:`curvature`): the three functions above are its ``(1, 2)`` component;
* for a gait ``phi`` running counter-clockwise around a region ``Omega`` on which ``A`` is
  smooth, Stokes' theorem gives ``oint_phi A dalpha = iint_Omega dA`` exactly, and the net
  displacement ``log(g(0)^-1 g(T))`` equals ``iint_Omega DA`` up to terms of third order in
  the size of the loop (a clockwise loop changes the signs; in general the region is
  weighted by the gait's winding number, :func:`enclosed_integral`).

The line integral ``oint A dalpha = int_0^T xi dt`` is the first term of the Magnus expansion
of the reconstruction ``g_dot = g hat(xi)``; :func:`magnus_second_order` adds the second,
``1/2 int_0^T [int_0^t xi, xi(t)] dt``, which works along any gait, including one that crosses
the singular set ``D = 0`` (where the height functions are not integrable and Stokes' theorem
does not apply). :func:`stokes_comparison` puts the estimates side by side with the exact
net displacement of :meth:`~geomech.locomotion.snake.KinematicSnake.simulate`.

The fields, height functions, Lie bracket terms and estimates are those of the body link's
frame, or, given ``frame=beta``, of the frame ``g_b beta(alpha)``
(:func:`~geomech.locomotion.body_frames.connection_in_frame`): one code path, the body link
being ``beta = identity``.

Example:
    >>> import numpy as np
    >>> import geomech
    >>> snake = geomech.KinematicSnake.paper()
    >>> F = connection_field(snake, [[0.3, -0.2], [0.1, 0.1]], "x")   # second shape: D = 0
    >>> np.round(F[0], 6), bool(np.isnan(F[1]).all())
    (array([1.016863, 1.004163]), True)
    >>> float(np.abs(connection_field(snake, [0.3, -0.2], "y")).max())   # the y field is zero
    0.0
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from geomech.validation import (as_array, is_real_number, positive_integer, positive_number, require_callable,
                               require_gait, require_snake)
from geomech.locomotion.body_frames import connection_in_frame, frame_velocity
from geomech.locomotion.gaits import Gait
from geomech.se2 import bracket
from geomech.locomotion.reconstruction import Trajectory
from geomech.locomotion.snake import KinematicSnake

__all__ = [
    "COMPONENTS", "component_index", "shape_grid", "connection_field", "connection_jacobian", "curvature",
    "height_functions", "lie_bracket_term", "total_lie_bracket", "field_arrows", "gait_points", "gait_curve",
    "signed_area", "winding_numbers", "enclosed_integral", "distance_to_singular_set", "field_alignment",
    "velocity_zeros", "line_integrals", "magnus_second_order", "excised_height_integrals", "StokesComparison",
    "stokes_comparison",
]

#: The body-velocity components, in the order of the rows of ``A``.
COMPONENTS = ("x", "y", "theta")

#: Default finite-difference step (radians) of :func:`connection_jacobian`.
DEFAULT_STEP = 1e-3


# ---------------------------------------------------------------------- validation
def component_index(component) -> int:
    """The row of ``A`` for a component name ``"x"``, ``"y"``, ``"theta"`` (or an index 0-2).

    Example:
        >>> component_index("theta")
        2
    """
    if isinstance(component, str):
        key = component.strip().lower()
        if key in ("θ", "th"):
            key = "theta"
        if key in COMPONENTS:
            return COMPONENTS.index(key)
    elif isinstance(component, (int, np.integer)) and not isinstance(component, bool) and 0 <= component <= 2:
        return int(component)
    raise ValueError(
        f"argument 'component' must be one of {COMPONENTS} (or 0, 1, 2), got {component!r}"
    )


def _difference_step(step, where: str, smallest: float) -> float:
    """A finite-difference step: below ``smallest`` rounding (``~1e-16 / step``) would swamp the result."""
    if not is_real_number(step) or not smallest <= step <= 0.1:
        raise ValueError(
            f"{where}: argument 'step' must be a number between {smallest:g} and 0.1 radians (the rounding "
            f"error of the differences grows like 1e-16 / step), got {step!r}"
        )
    return float(step)


def _shapes(alpha, where: str, n: int = 2) -> np.ndarray:
    return as_array(alpha, "alpha", (n,), where=where)


def _connection(snake, a, frame, where: str) -> np.ndarray:
    """``A`` (NaN on ``D = 0``) of the body link (``frame`` None) or of the frame ``g_b frame(alpha)``."""
    if frame is None:
        return snake.connection(a, singular="nan")
    return connection_in_frame(snake, a, require_callable(frame, "frame", where=where), singular="nan")


# ---------------------------------------------------------------------- fields
def shape_grid(limit=math.radians(80.0), n: int = 25, center=(0.0, 0.0)) -> np.ndarray:
    r"""A square grid of shapes ``center + [-limit, limit]^2`` with ``n`` points per side.

    Args:
        limit: half-width in radians (positive, below ``pi``: ``|alpha_i| < pi`` is the
            snake's valid range, and the grid must stay in it when ``center = 0``).
        n: points per side (``>= 2``).
        center: the grid's centre ``(2,)``.

    Returns:
        shapes of shape ``(n, n, 2)``: ``grid[i, j] = (alpha_1[j], alpha_2[i])`` (``alpha_1``
        along the columns, as ``numpy.meshgrid``'s default ``"xy"`` indexing and
        ``matplotlib.quiver`` expect).

    Example:
        >>> g = shape_grid(1.0, 3)
        >>> g[0, 2], g[2, 0]
        (array([ 1., -1.]), array([-1.,  1.]))
    """
    where = "shape_grid"
    limit = positive_number(limit, "limit", where=where)
    n = positive_integer(n, "n", minimum=2, where=where)
    c = as_array(center, "center", (2,), where=where).reshape(2)
    if float(np.abs(c).max()) + limit >= math.pi:
        raise ValueError(
            f"{where}: argument 'limit' = {limit!r} around center {c.tolist()} reaches |alpha_i| >= pi, "
            "outside the valid range of joint angles; use a smaller limit"
        )
    a1 = c[0] + np.linspace(-limit, limit, n)
    a2 = c[1] + np.linspace(-limit, limit, n)
    A1, A2 = np.meshgrid(a1, a2)
    return np.stack([A1, A2], axis=-1)


def connection_field(snake: KinematicSnake, alpha, component, frame=None) -> np.ndarray:
    r"""The connection vector field of one body-velocity component: row ``k`` of ``A(alpha)``.

    ``xi_k = connection_field(snake, alpha, k) . alpha_dot`` (paper eq. (119)). Computed for a
    whole grid at once by :meth:`~geomech.locomotion.snake.KinematicSnake.connection` with ``singular="nan"``: the
    field is NaN on the singular set ``D = 0``, where it is infinite.

    Args:
        snake: a :class:`~geomech.locomotion.snake.KinematicSnake` with three wheels (``n`` joints).
        alpha: shapes ``(..., n)`` in radians.
        component: ``"x"``, ``"y"`` or ``"theta"``.
        frame: ``beta(alpha) -> SE2``, the body frame relative to the body link (default the link).

    Returns:
        ``(..., n)``: ``(A_k1, ..., A_kn)`` at every shape.
    """
    where = "connection_field"
    require_snake(snake, where=where)
    k = component_index(component)
    return _connection(snake, _shapes(alpha, where, snake.n_joints), frame, where)[..., k, :]


def connection_jacobian(snake: KinematicSnake, alpha, step: float = DEFAULT_STEP, frame=None) -> np.ndarray:
    r"""Shape derivatives of the connection, ``dA[..., k, i, j] = d A_ki / d alpha_j``.

    Fourth-order central differences of :meth:`~geomech.locomotion.snake.KinematicSnake.connection` with step ``step``
    (truncation error ``~ step^4``, rounding error ``~ 1e-16 / step``: about ``1e-11``
    relative for the default step away from the singular set). Shapes within ``4 step`` of
    the singular set (to first order, :func:`distance_to_singular_set`) give NaN: there the
    stencil straddles or nearly touches the pole of ``A``.

    Args:
        snake: a snake with three wheels and ``n`` joints.
        alpha: shapes ``(..., n)``.
        step: the difference step in radians, in ``[1e-5, 0.1]``.
        frame: the body frame, as in :func:`connection_field`.

    Returns:
        ``(..., 3, n, n)``.
    """
    where = "connection_jacobian"
    require_snake(snake, where=where)
    return _jacobian(snake, _shapes(alpha, where, snake.n_joints), _difference_step(step, where, 1e-5), frame, where)


def _jacobian(snake, a, h, frame, where):
    n = a.shape[-1]
    out = np.empty(a.shape[:-1] + (3, n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = h
        A = [_connection(snake, a + s * e, frame, where) for s in (2, 1, -1, -2)]
        out[..., j] = (-A[0] + 8.0 * A[1] - 8.0 * A[2] + A[3]) / (12.0 * h)
    out[distance_to_singular_set(snake, a) < 4.0 * h] = np.nan
    return out


def curvature(snake: KinematicSnake, alpha, step: float = DEFAULT_STEP, frame=None, total: bool = False) -> np.ndarray:
    r"""The curvature 2-form of the connection for ``n`` joints: ``F[..., k, i, j]``, antisymmetric in ``i, j``.

    Row ``k`` of ``A`` is the 1-form ``A^k = sum_j A_kj dalpha_j``; its exterior derivative is

        dA^k = sum_{i<j} F^k_ij dalpha_i ^ dalpha_j,     F^k_ij = d A_kj / d alpha_i - d A_ki / d alpha_j

    (from ``d(f dalpha_j) = sum_i d_i f dalpha_i ^ dalpha_j`` and ``dalpha_j ^ dalpha_i =
    -dalpha_i ^ dalpha_j``). By Stokes' theorem a small loop of signed area ``s`` in the
    plane of joints ``i, j`` gives ``oint A^k dalpha = F^k_ij s + O(s^{3/2})``. With
    ``total=True`` the Lie bracket term ``[A_i, A_j]`` of the columns is added (the total Lie
    bracket, whose integral is the net displacement of a small loop to second order). For two
    joints the ``(0, 1)`` component is :func:`height_functions` (:func:`total_lie_bracket`).

    Args:
        snake: a snake with three wheels and ``n`` joints.
        alpha: shapes ``(..., n)``.
        step: finite-difference step (see :func:`connection_jacobian`).
        frame: the body frame, as in :func:`connection_field`.
        total: add ``[A_i, A_j]``.

    Returns:
        ``(..., 3, n, n)`` (NaN near the singular set).

    Example:
        >>> import geomech
        >>> snake = geomech.KinematicSnake([1.0] * 5, wheels=(1, 3, 5))
        >>> F = curvature(snake, [0.6, 0.4, -0.3, -0.5])
        >>> F.shape, bool(np.allclose(F, -np.swapaxes(F, -1, -2)))
        ((3, 4, 4), True)
    """
    if not isinstance(total, (bool, np.bool_)):
        raise TypeError(f"curvature: argument 'total' must be True or False, got {total!r}")
    return _curvature(snake, alpha, step, frame, "curvature", True, bool(total))


def _curvature(snake, alpha, step, frame, where, exterior: bool, lie_bracket: bool):
    """``dA`` (if ``exterior``) plus ``[A_i, A_j]`` (if ``lie_bracket``), ``(..., 3, n, n)``."""
    require_snake(snake, where=where)
    a = _shapes(alpha, where, snake.n_joints)
    out = 0.0
    if exterior:
        dA = _jacobian(snake, a, _difference_step(step, where, 1e-5), frame, where)
        out = np.swapaxes(dA, -1, -2) - dA
    if lie_bracket:
        A = _connection(snake, a, frame, where)
        bad = ~np.all(np.isfinite(A), axis=(-2, -1))
        cols = np.swapaxes(np.where(bad[..., None, None], 0.0, A), -1, -2)  # (..., n, 3): the columns A_i
        br = np.moveaxis(bracket(cols[..., :, None, :], cols[..., None, :, :]), -1, -3)
        br[bad] = np.nan
        out = out + br
    return out


def height_functions(snake: KinematicSnake, alpha, step: float = DEFAULT_STEP, frame=None) -> np.ndarray:
    r"""The height functions (constraint curvature) of the three rows: the curl of each field.

    ::

        dA^k = d A_k2 / d alpha_1 - d A_k1 / d alpha_2          (k = x, y, theta)

    the exterior derivative of the row ``A^k dalpha`` (Hatton & Choset 2011, for ``xi = +A
    alpha_dot``): the ``(1, 2)`` component of :func:`curvature`. By Stokes' theorem its
    integral over a region bounded by a counter-clockwise gait equals the line integral of
    the row along the gait, provided ``A`` is smooth on the region.

    Args:
        snake: a three-link snake.
        alpha: shapes ``(..., 2)``.
        step: finite-difference step (see :func:`connection_jacobian`).
        frame: the body frame, as in :func:`connection_field`.

    Returns:
        ``(..., 3)`` (NaN near the singular set).
    """
    return _plane_component(snake, alpha, step, frame, "height_functions", True, False)


def _plane_component(snake, alpha, step, frame, where, exterior, lie_bracket):
    require_snake(snake, n_joints=2, where=where)
    return _curvature(snake, alpha, step, frame, where, exterior, lie_bracket)[..., :, 0, 1]


def lie_bracket_term(snake: KinematicSnake, alpha, frame=None) -> np.ndarray:
    r"""The Lie bracket of the columns of ``A``: ``[A_1, A_2]`` (se(2) bracket, ``geomech.bracket``).

    It is the part of the net displacement of a small loop that comes from the
    non-commutativity of SE(2): moving along ``A_1``, then ``A_2``, then back along both
    does not return the body. For the paper's snake only its ``y`` entry is non-zero:
    ``[A_1, A_2] = (0, A_theta1 A_x2 - A_theta2 A_x1, 0)`` because the ``y`` row of ``A``
    vanishes (in the body link's frame). The ``(1, 2)`` component of the bracket part of
    :func:`curvature`.

    Args:
        snake: a three-link snake.
        alpha: shapes ``(..., 2)``.
        frame: the body frame, as in :func:`connection_field`.

    Returns:
        ``(..., 3)`` (NaN on the singular set).
    """
    return _plane_component(snake, alpha, DEFAULT_STEP, frame, "lie_bracket_term", False, True)


def total_lie_bracket(snake: KinematicSnake, alpha, step: float = DEFAULT_STEP, frame=None) -> np.ndarray:
    r"""``DA = dA + [A_1, A_2]``: the height functions plus the Lie bracket term.

    For a small counter-clockwise gait around a region ``Omega`` on which ``A`` is smooth,
    ``log(g(0)^-1 g(T)) = iint_Omega DA + O(size^3)`` (Hatton & Choset's total Lie bracket,
    here for ``xi = +A alpha_dot``; their ``xi = -A_h alpha_dot`` flips the sign of the
    ``dA`` term). The ``(1, 2)`` component of ``curvature(..., total=True)``.

    Args:
        snake: a three-link snake.
        alpha: shapes ``(..., 2)``.
        step: finite-difference step of the height functions.
        frame: the body frame, as in :func:`connection_field`.

    Returns:
        ``(..., 3)``.
    """
    return _plane_component(snake, alpha, step, frame, "total_lie_bracket", True, True)


def field_arrows(field, spacing: float, saturation: float | None = None) -> np.ndarray:
    r"""Arrows for drawing a field that has poles: lengths compressed, directions kept.

    Each vector ``v`` becomes ``v / (1 + |v| / s)`` (``s = saturation``, default the median
    length of the finite vectors): short arrows keep their relative lengths, long ones
    saturate at ``s``. The result is scaled so that a saturated arrow is ``0.9 spacing``
    long, for ``quiver(..., angles="xy", scale_units="xy", scale=1)``. NaN (the singular
    set) becomes a zero arrow.

    Args:
        field: vectors ``(..., 2)``.
        spacing: grid spacing in the units of the plot.
        saturation: the length ``s`` at which arrows saturate (positive), or None.

    Returns:
        ``(..., 2)``.

    Example:
        >>> np.round(field_arrows([[1.0, 0.0], [0.0, 3.0], [np.nan, np.nan]], 1.0, 1.0), 3)
        array([[0.45 , 0.   ],
               [0.   , 0.675],
               [0.   , 0.   ]])
    """
    where = "field_arrows"
    f = np.asarray(field)
    if f.dtype.kind not in "fiub":
        raise TypeError(f"{where}: argument 'field' must be a real array (NaN allowed), got dtype {f.dtype}")
    f = f.astype(float)
    if f.ndim < 1 or f.shape[-1] != 2:
        raise ValueError(f"{where}: argument 'field' must have shape (..., 2), got {f.shape}")
    spacing = positive_number(spacing, "spacing", where=where)
    f = np.where(np.isfinite(f), f, 0.0)
    length = np.hypot(f[..., 0], f[..., 1])
    if saturation is None:
        nonzero = length[length > 0]
        s = float(np.median(nonzero)) if nonzero.size else 1.0
    else:
        s = positive_number(saturation, "saturation", where=where)
    return f / (1.0 + length / s)[..., None] * (0.9 * spacing / s)


# ---------------------------------------------------------------------- gait geometry
def gait_points(gait: Gait, n: int = 5, t0: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    r"""The book's "points 1-5": ``n`` equally spaced times of one period, both ends included.

    ``t_k = t0 + (k - 1) T / (n - 1)``, ``k = 1..n``. The paper marks "points 1, 2, 3, 4 and
    5" on its gait without defining them; the book takes ``n = 5`` and ``t0 = 0``, so that
    point 5 is point 1 one period later (the same shape, a displaced snake).

    Args:
        gait: a periodic gait.
        n: the number of points (``>= 2``).
        t0: the first time.

    Returns:
        ``(t, alpha)`` of shapes ``(n,)`` and ``(n, n_shape)``.

    Example:
        >>> import geomech
        >>> t, a = gait_points(geomech.paper_gait("25deg"))
        >>> np.round(t / np.pi, 12), bool(np.allclose(a[0], a[-1]))
        (array([0. , 0.5, 1. , 1.5, 2. ]), True)
    """
    where = "gait_points"
    require_gait(gait, periodic=True, where=where)
    n = positive_integer(n, "n", minimum=2, where=where)
    if not is_real_number(t0) or not math.isfinite(t0):
        raise ValueError(f"{where}: argument 't0' must be a finite number, got {t0!r}")
    t = t0 + gait.period * np.arange(n) / (n - 1)
    return t, gait.alpha(t)


def gait_curve(gait: Gait, samples: int = 256, t0: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """``samples + 1`` points of one period of the gait, closed (first = last shape): ``(t, alpha)``."""
    where = "gait_curve"
    require_gait(gait, periodic=True, where=where)
    if not is_real_number(t0) or not math.isfinite(t0):
        raise ValueError(f"{where}: argument 't0' must be a finite number, got {t0!r}")
    samples = positive_integer(samples, "samples", minimum=3, where=where)
    t = t0 + gait.period * np.arange(samples + 1) / samples
    return t, gait.alpha(t)


def signed_area(gait: Gait, samples: int = 2048) -> float:
    r"""The signed area ``1/2 oint (alpha_1 dalpha_2 - alpha_2 dalpha_1)`` enclosed by a gait.

    Positive for a counter-clockwise loop in the ``(alpha_1, alpha_2)`` plane; a loop that
    winds several times, or a figure eight, counts each region with its winding number.
    Periodic trapezoidal rule with the gait's exact ``alpha_dot`` (spectrally accurate).

    Example:
        >>> import geomech
        >>> g = geomech.paper_gait("25deg")           # area pi A^2 sin(phi)
        >>> bool(np.isclose(signed_area(g), np.pi * g.amplitude**2 * np.sin(g.phase)))
        True
    """
    where = "signed_area"
    require_gait(gait, n_shape=2, periodic=True, where=where)
    samples = positive_integer(samples, "samples", minimum=3, where=where)
    t = gait.period * np.arange(samples) / samples
    a, ad = gait.alpha(t), gait.alpha_dot(t)
    return float(0.5 * np.mean(a[:, 0] * ad[:, 1] - a[:, 1] * ad[:, 0]) * gait.period)


def winding_numbers(gait: Gait, points, samples: int = 2048) -> np.ndarray:
    r"""How many times the gait winds counter-clockwise around each shape in ``points``.

    Args:
        gait: a periodic two-dimensional gait.
        points: shapes ``(..., 2)`` (not on the gait).
        samples: points of the gait's polygon.

    Returns:
        integers of shape ``(...)``.

    Example:
        >>> import geomech
        >>> winding_numbers(geomech.EllipseGait([0, 0], [0.5, 0.2], clockwise=True), [[0, 0], [1, 1]])
        array([-1,  0])
    """
    where = "winding_numbers"
    require_gait(gait, n_shape=2, periodic=True, where=where)
    p = as_array(points, "points", (2,), where=where)
    samples = positive_integer(samples, "samples", minimum=3, where=where)
    t = gait.period * np.arange(samples + 1) / samples
    c = gait.alpha(t)
    flat = p.reshape(-1, 2)
    out = np.empty(flat.shape[0])
    for lo in range(0, flat.shape[0], 2048):
        q = flat[lo:lo + 2048]
        d = c[None, :, :] - q[:, None, :]
        ang = np.arctan2(d[..., 1], d[..., 0])
        dang = np.diff(ang, axis=1)
        dang = (dang + np.pi) % (2 * np.pi) - np.pi
        out[lo:lo + 2048] = dang.sum(axis=1) / (2 * np.pi)
    return np.rint(out).astype(int).reshape(p.shape[:-1])


def _cone_nodes(gait: Gait, center, n_t: int, n_r: int):
    """Quadrature nodes and weights of ``iint f w dalpha`` over the cone from ``center`` to the gait."""
    T = gait.period
    t = T * np.arange(n_t) / n_t
    x, w = np.polynomial.legendre.leggauss(n_r)
    r, wr = 0.5 * (x + 1.0), 0.5 * w
    a, ad = gait.alpha(t), gait.alpha_dot(t)
    d = a - center
    cross = d[:, 0] * ad[:, 1] - d[:, 1] * ad[:, 0]
    pts = center + r[:, None, None] * d[None, :, :]
    weights = (wr * r)[:, None] * cross[None, :] * (T / n_t)
    return pts, weights


def enclosed_integral(f, gait: Gait, center=None, n_t: int = 256, n_r: int = 32) -> np.ndarray:
    r"""``iint f(alpha) w(alpha) dalpha``: a function integrated over the region a gait encloses.

    ``w`` is the gait's winding number (+1 inside a counter-clockwise loop, -1 inside a
    clockwise one; regions of a figure eight count with opposite signs). Computed on the
    cone from ``center`` to the gait, ``alpha(r, t) = c + r (alpha(t) - c)``, whose
    Jacobian ``r (alpha(t) - c) x alpha_dot(t)`` carries the winding number automatically
    (Gauss-Legendre in ``r``, periodic trapezoid in ``t``: spectrally accurate for a smooth
    ``f``).

    Args:
        f: callable mapping shapes ``(..., 2)`` to values ``(...)`` or ``(..., m)``.
        gait: a periodic two-dimensional gait.
        center: apex of the cone (default the mean shape of the gait).
        n_t: nodes along the gait.
        n_r: Gauss-Legendre nodes along each ray.

    Returns:
        ``()`` or ``(m,)``.

    Example:
        >>> import geomech
        >>> g = geomech.EllipseGait([0.2, 0.1], [0.5, 0.3])
        >>> round(float(enclosed_integral(lambda a: np.ones(a.shape[:-1]), g)), 12)   # pi a b
        0.471238898038
    """
    where = "enclosed_integral"
    if not callable(f):
        raise TypeError(f"{where}: argument 'f' must be a callable of shapes (..., 2)")
    require_gait(gait, n_shape=2, periodic=True, where=where)
    n_t = positive_integer(n_t, "n_t", minimum=8, where=where)
    n_r = positive_integer(n_r, "n_r", minimum=2, where=where)
    if center is None:
        center = gait.alpha(gait.period * np.arange(n_t) / n_t).mean(axis=0)
    c = as_array(center, "center", (2,), where=where).reshape(2)
    pts, weights = _cone_nodes(gait, c, n_t, n_r)
    vals = as_array(f(pts), "f(alpha)", where=where)  # real and finite
    if vals.shape[:2] != pts.shape[:2]:
        raise ValueError(f"{where}: argument 'f' must return shape (..., m) for shapes (..., 2); got {vals.shape}")
    return np.tensordot(weights, vals, axes=([0, 1], [0, 1]))


def distance_to_singular_set(snake: KinematicSnake, alpha, step: float = 1e-6) -> np.ndarray:
    r"""First-order distance of each shape to the singular set: ``|D| / |grad D|``.

    For the paper's snake ``D = 0`` is the diagonal ``alpha_1 = alpha_2`` and this is close
    to the Euclidean distance ``|alpha_1 - alpha_2| / sqrt(2)`` near it. The same in any
    number of joints (``D = 0`` a hypersurface).

    Args:
        snake: a snake with three wheels and ``n`` joints.
        alpha: shapes ``(..., n)``.
        step: central-difference step of the gradient, in ``[1e-9, 0.1]``.

    Returns:
        ``(...)`` in radians.
    """
    where = "distance_to_singular_set"
    require_snake(snake, where=where)
    a = _shapes(alpha, where, snake.n_joints)
    h = _difference_step(step, where, smallest=1e-9)
    D = snake.constraint_determinant(a)
    grad = np.stack([(snake.constraint_determinant(a + e) - snake.constraint_determinant(a - e)) / (2 * h)
                     for e in np.eye(a.shape[-1]) * h], axis=-1)
    return np.abs(D) / np.maximum(np.linalg.norm(grad, axis=-1), 1e-300)


# ---------------------------------------------------------------------- along a gait
def _one_cycle(trajectory, where: str, frame=None):
    if not isinstance(trajectory, Trajectory):
        raise TypeError(f"{where}: argument 'trajectory' must be a Trajectory (KinematicSnake.simulate)")
    gait = trajectory.gait
    if gait.period is None or trajectory.steps_per_period is None:
        raise ValueError(f"{where}: argument 'trajectory' must follow a periodic gait")
    m = trajectory.steps_per_period
    p = trajectory.periods
    if p is None or p < 1 - 1e-9 or abs(p - round(p)) > 1e-9 or len(trajectory) < m + 1:
        raise ValueError(f"{where}: argument 'trajectory' must cover a whole number of periods (periods=1, 2, ...)")
    if frame is None:
        return trajectory.xi[:m], gait.period, m
    require_callable(frame, "frame", where=where)
    return frame_velocity(trajectory.xi[:m], trajectory.alpha[:m], trajectory.alpha_dot[:m], frame), gait.period, m


def field_alignment(snake: KinematicSnake, gait: Gait, t, component) -> dict:
    r"""How the arrow of a connection vector field sits relative to the gait at given instants.

    ``xi_k = A^k . alpha_dot = |A^k| |alpha_dot| cos(angle)``: the sign of the body velocity
    component is the sign of ``cos(angle)`` (arrow with or against the gait's direction of
    travel), and it vanishes when the arrow is perpendicular to the gait.

    Args:
        snake: a three-link snake.
        gait: a two-dimensional gait.
        t: times ``(...)`` (not on the singular set).
        component: ``"x"``, ``"y"`` or ``"theta"``.

    Returns:
        dict with ``"alpha"``, ``"alpha_dot"``, ``"field"`` (``(..., 2)``), ``"xi"`` (``(...)``,
        the component ``A^k . alpha_dot``) and ``"cos_angle"`` (``(...)``, NaN where the field
        is zero).
    """
    where = "field_alignment"
    require_snake(snake, n_joints=2, where=where)
    require_gait(gait, n_shape=2, where=where)
    tt = as_array(t, "t", where=where)
    a, ad = gait.alpha(tt), gait.alpha_dot(tt)
    F = connection_field(snake, a, component)
    xi = np.einsum("...i,...i->...", F, ad)
    norm = np.linalg.norm(F, axis=-1) * np.linalg.norm(ad, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos = np.where(norm > 0, xi / np.where(norm > 0, norm, 1.0), np.nan)
    return {"alpha": a, "alpha_dot": ad, "field": F, "xi": xi, "cos_angle": cos}


def velocity_zeros(trajectory: Trajectory, component) -> np.ndarray:
    r"""The instants where one body-velocity component changes sign along a simulated motion.

    Sign changes of ``xi_k`` between consecutive samples, located by linear interpolation
    (accurate to ``O(h^2)``).

    Args:
        trajectory: from :meth:`~geomech.locomotion.snake.KinematicSnake.simulate`.
        component: ``"x"``, ``"y"`` or ``"theta"``.

    Returns:
        times ``(Z,)``.
    """
    if not isinstance(trajectory, Trajectory):
        raise TypeError("velocity_zeros: argument 'trajectory' must be a Trajectory (KinematicSnake.simulate)")
    v = trajectory.xi[:, component_index(component)]
    t = trajectory.t
    i = np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]
    return t[i] - v[i] * (t[i + 1] - t[i]) / (v[i + 1] - v[i])


def line_integrals(trajectory: Trajectory, frame=None) -> np.ndarray:
    r"""``oint_phi A dalpha = int_0^T xi dt`` for each row of ``A``, over the first cycle.

    The integrand ``xi(t) = A(alpha(t)) alpha_dot(t)`` is the body velocity the simulation
    computed (with the removable singularities at ``D = 0`` resolved); it is periodic and
    analytic, so the periodic trapezoidal rule is spectrally accurate.

    The ``theta`` entry is exactly the net rotation (rotations commute); the ``x`` and ``y``
    entries are only the first-order estimate of the net translation.

    Args:
        trajectory: from :meth:`~geomech.locomotion.snake.KinematicSnake.simulate` with ``periods >= 1`` (whole).
        frame: the body frame, as in :func:`connection_field` (``xi`` by
            :func:`~geomech.locomotion.body_frames.frame_velocity`).

    Returns:
        ``(3,)``.
    """
    xi, T, m = _one_cycle(trajectory, "line_integrals", frame)
    return xi.mean(axis=0) * T


def magnus_second_order(trajectory: Trajectory, frame=None) -> np.ndarray:
    r"""The first two terms of the Magnus expansion of ``log(g(0)^-1 g(T))`` over one cycle.

    For ``g_dot = g hat(xi)`` (paper eq. (39)) the expansion is

        log(g(0)^-1 g(T)) = int_0^T xi dt + 1/2 int_0^T [Xi(t), xi(t)] dt + ...,
        Xi(t) = int_0^t xi(s) ds

    (``[., .]`` the se(2) bracket). The first term is :func:`line_integrals`; the second is
    the time-domain form of the Lie bracket term of :func:`total_lie_bracket` and needs no
    area, so it also applies to a gait crossing the singular set. Both are computed from
    the Fourier coefficients of the sampled ``xi`` (exact for a trigonometric polynomial,
    spectrally accurate for an analytic periodic ``xi``).

    Args:
        trajectory: from :meth:`~geomech.locomotion.snake.KinematicSnake.simulate` with ``periods >= 1`` (whole).
        frame: the body frame, as in :func:`line_integrals`.

    Returns:
        ``(3,)``.
    """
    xi, T, m = _one_cycle(trajectory, "magnus_second_order", frame)
    C = np.fft.fft(xi, axis=0) / m  # xi(t) = sum_k C_k exp(i k w t)
    k = np.fft.fftfreq(m, d=1.0 / m)
    if m % 2 == 0:
        C[m // 2] = 0.0  # Nyquist coefficient: negligible for a resolved xi, ambiguous otherwise
    w = 2.0 * np.pi / T
    nz = k != 0
    q = np.zeros_like(C)
    q[nz] = C[nz] / (1j * k[nz, None] * w)
    c0 = C[0].real
    # Xi(t) = c0 t + P(t),  P(t) = sum_{k != 0} q_k (exp(i k w t) - 1)
    P = (np.fft.ifft(q * m, axis=0) - q.sum(axis=0)).real
    term_periodic = bracket(P, xi).mean(axis=0) * T  # int_0^T [P, xi] dt
    # int_0^T [c0 t, xi] dt = [c0, int_0^T t xi dt],  int_0^T t exp(i k w t) dt = T / (i k w)
    t_xi = (C[0] * T * T / 2 + (C[nz] * T / (1j * k[nz, None] * w)).sum(axis=0)).real
    term_linear = bracket(c0, t_xi)
    return c0 * T + 0.5 * (term_periodic + term_linear)


def excised_height_integrals(snake: KinematicSnake, gait: Gait, bands, n_t: int = 1024, n_r: int = 64) -> np.ndarray:
    r"""Height functions integrated over the enclosed region minus a band around ``D = 0``.

    For a gait that crosses the singular set the height functions are not integrable over
    the region it encloses: near ``D = 0`` they grow like ``1 / distance^2``. This
    integrates them over the shapes at a (first-order) distance of at least ``band`` from
    the singular set; the result grows like ``1 / band`` as the band shrinks instead of
    converging. (The band's edge makes the integrand discontinuous, so the quadrature is
    only accurate to a few digits.)

    Args:
        snake: a three-link snake.
        gait: a periodic gait.
        bands: half-widths ``(B,)`` in radians.
        n_t, n_r: quadrature nodes (see :func:`enclosed_integral`).

    Returns:
        ``(B, 3)``.
    """
    where = "excised_height_integrals"
    require_snake(snake, n_joints=2, where=where)
    require_gait(gait, n_shape=2, periodic=True, where=where)
    b = as_array(bands, "bands", where=where).reshape(-1)
    if b.size == 0 or np.any(b <= 0):
        raise ValueError(f"{where}: argument 'bands' must hold positive half-widths, got {b.tolist()}")
    n_t = positive_integer(n_t, "n_t", minimum=8, where=where)
    n_r = positive_integer(n_r, "n_r", minimum=2, where=where)
    center = gait.alpha(gait.period * np.arange(n_t) / n_t).mean(axis=0)
    pts, weights = _cone_nodes(gait, center, n_t, n_r)
    H = height_functions(snake, pts)
    dist = distance_to_singular_set(snake, pts)
    out = np.empty((b.size, 3))
    for i, band in enumerate(b):
        keep = (dist >= band) & np.all(np.isfinite(H), axis=-1)
        out[i] = np.tensordot(weights * keep, np.where(keep[..., None], H, 0.0), axes=([0, 1], [0, 1]))
    return out


# ---------------------------------------------------------------------- comparison
@dataclasses.dataclass(frozen=True)
class StokesComparison:
    r"""Estimates of the net displacement of one gait cycle next to the exact value.

    All arrays are ``(x, y, theta)``, shape ``(3,)``. The exact net displacement is
    ``g(0)^-1 g(T)`` from :meth:`~geomech.locomotion.snake.KinematicSnake.simulate`; its logarithm
    ``net_log`` is what the estimates approximate (the two coincide when the net rotation is
    zero). The fields are

    * ``gait_name``: the gait's description;
    * ``signed_area``: the gait's signed area (radians squared);
    * ``crosses_singular_set``: whether the gait crosses ``D = 0`` (then the enclosed region
      contains singular shapes and the area integrals are undefined, NaN);
    * ``crossings``: the crossing times in the first cycle;
    * ``line_integral``: ``oint A dalpha`` (:func:`line_integrals`);
    * ``height_integral``: ``iint dA`` over the enclosed region (by Stokes' theorem equal to
      ``line_integral`` when defined);
    * ``total_lie_bracket_integral``: ``iint (dA + [A_1, A_2])`` (second-order estimate);
    * ``magnus2``: :func:`magnus_second_order` (second-order estimate along the gait);
    * ``net``: the exact net displacement ``(x, y, theta)`` of ``g(0)^-1 g(T)`` (in a frame
      ``g_b beta``: ``beta(alpha_0)^-1 g_b(0)^-1 g_b(T) beta(alpha_0)``, ``alpha_0`` the start shape);
    * ``net_log``: ``log(g(0)^-1 g(T))``.
    """

    gait_name: str
    signed_area: float
    crosses_singular_set: bool
    crossings: np.ndarray
    line_integral: np.ndarray
    height_integral: np.ndarray
    total_lie_bracket_integral: np.ndarray
    magnus2: np.ndarray
    net: np.ndarray
    net_log: np.ndarray


def stokes_comparison(
    snake: KinematicSnake, gait: Gait, steps_per_period: int = 512, n_t: int = 256, n_r: int = 32, frame=None
) -> StokesComparison:
    r"""Line integral, area integrals (Stokes), Magnus expansion and the exact net motion of a gait.

    Args:
        snake: a three-link snake.
        gait: a periodic gait.
        steps_per_period: steps of the simulation (and samples of the line integral).
        n_t, n_r: quadrature nodes of the area integrals (:func:`enclosed_integral`).
        frame: the body frame all of them are computed in, as in :func:`connection_field`.

    Returns:
        a :class:`StokesComparison`.

    Example:
        >>> import geomech
        >>> c = stokes_comparison(geomech.KinematicSnake.paper(), geomech.EllipseGait([0.5, -0.5], [0.2, 0.2]))
        >>> bool(np.allclose(c.line_integral, c.height_integral, atol=1e-9))     # Stokes
        True
        >>> c.crosses_singular_set
        False
    """
    where = "stokes_comparison"
    require_snake(snake, n_joints=2, where=where)
    require_gait(gait, n_shape=2, periodic=True, where=where)
    steps_per_period = positive_integer(steps_per_period, "steps_per_period", minimum=8, where=where)
    tr = snake.simulate(gait, periods=1, steps_per_period=steps_per_period)
    line, mag = line_integrals(tr, frame), magnus_second_order(tr, frame)
    d = tr.net_displacement()
    g_net = tr.g[0].inverse() @ tr.g[-1]
    if frame is not None:  # the same motion seen from the new frame (alpha(T) = alpha(0))
        b0 = frame(tr.alpha[0])
        g_net = b0.inverse() @ g_net @ b0
        d = np.r_[g_net.translation(), d[2]]
    # the enclosed region (the cone's nodes) contains singular shapes iff D changes sign there
    center = gait.alpha(gait.period * np.arange(n_t) / n_t).mean(axis=0)
    pts, _ = _cone_nodes(gait, center, n_t, n_r)
    D = snake.constraint_determinant(pts)
    crosses = bool(tr.singular_crossings.size > 0 or (np.any(D > 0) and np.any(D < 0)))
    if crosses:
        height = np.full(3, np.nan)
        tlb = np.full(3, np.nan)
    else:
        height = enclosed_integral(lambda a: height_functions(snake, a, frame=frame), gait, center, n_t, n_r)
        tlb = height + enclosed_integral(lambda a: lie_bracket_term(snake, a, frame), gait, center, n_t, n_r)
    return StokesComparison(
        gait_name=gait.name,
        signed_area=signed_area(gait),
        crosses_singular_set=crosses,
        crossings=np.asarray(tr.singular_crossings).copy(),
        line_integral=line,
        height_integral=height,
        total_lie_bracket_integral=tlb,
        magnus2=mag,
        net=d,
        net_log=g_net.log(),
    )
