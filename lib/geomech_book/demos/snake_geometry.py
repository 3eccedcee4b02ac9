r"""Geometry of the kinematic snake's wheels: axle lines, their meeting point, wheel velocities.

The chapters "The three-link kinematic snake" and "Local velocities and the local connection"
draw and explain the snake with these functions; everything is computed from
:class:`~geomech.locomotion.snake.KinematicSnake` (its frames and its body-velocity Jacobians), never from a
closed form typed in.

Frames follow :mod:`geomech.locomotion.snake`: ``g_i`` is the centre of link ``i`` with ``x`` along the
link (front to rear numbering), and the passive wheel of a wheeled link sits at ``g_i`` and
rolls along the link. Its **axle line** is the line through ``g_i`` along ``g_i``'s ``y``
axis: the wheel can move only perpendicular to it (no lateral slip), so a rigid motion of
the link that respects the wheel is a rotation about a point of the axle line (or a
translation along the link).

* :func:`axle_lines` gives the lines; :func:`axle_line_determinant` the determinant of
  their homogeneous coordinates ``[x_i^T, x_i . p_i]``, which equals the constraint
  determinant ``det(P_xi) = (L/2) D`` of :meth:`~geomech.locomotion.snake.KinematicSnake.constraint_determinant`:
  ``D = 0`` exactly when the three axle lines meet in one point (or are all parallel).
* :func:`axle_intersections` gives the pairwise meeting points of the axle lines;
  :func:`circumcentre` the centre of the circle through three points (the arc's centre for a
  snake bent into a circular arc).
* :func:`frozen_shape_motion` gives, on the singular set, the body velocity that the wheels
  allow with the shape frozen, and :func:`frozen_shape_centre` its centre of rotation.
* :func:`wheel_velocities` gives the velocity of every wheel: along its link, with zero
  lateral component when the constraints hold.
* :func:`body_jacobians_by_finite_differences` re-derives the Jacobians of paper eqs.
  (108)-(117) numerically from the link poses alone, to check
  :meth:`~geomech.locomotion.snake.KinematicSnake.body_jacobians`.

Example:
    >>> import numpy as np
    >>> from geomech import KinematicSnake
    >>> snake = KinematicSnake.paper()
    >>> alpha = [0.6, 0.6]                             # on the diagonal: a circular arc
    >>> pts = axle_intersections(snake, alpha)
    >>> bool(np.allclose(pts[(1, 2)], pts[(2, 3)]))   # the three axles meet in one point
    True
    >>> float(np.round(axle_line_determinant(snake, alpha), 12))
    0.0
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array, require_instance, require_se2
from geomech.velocities import instantaneous_centre
from geomech.se2 import SE2
from geomech.locomotion.snake import KinematicSnake

__all__ = [
    "axle_lines",
    "axle_line_determinant",
    "line_intersection",
    "axle_intersections",
    "circumcentre",
    "frozen_shape_motion",
    "frozen_shape_centre",
    "wheel_velocities",
    "body_jacobians_by_finite_differences",
]


def _check_g_body(g_body, where: str) -> None:
    if g_body is not None:
        require_se2(g_body, "g_body", where=where)


def axle_lines(snake: KinematicSnake, alpha, g_body: SE2 | None = None) -> tuple:
    r"""The axle line of every wheel: the line through ``g_i`` along ``g_i``'s ``y`` axis.

    Args:
        snake: the snake.
        alpha: joint angles, shape ``(..., N - 1)``.
        g_body: pose of the body link (identity by default: body-frame coordinates).

    Returns:
        ``(points, directions)``, each of shape ``(..., W, 2)`` for the ``W`` wheeled links
        (in :attr:`~geomech.locomotion.snake.KinematicSnake.wheels` order): a point of each line (the wheel centre)
        and its unit direction.

    Example:
        >>> from geomech import KinematicSnake
        >>> p, d = axle_lines(KinematicSnake.paper(), [0.0, 0.0])
        >>> p.tolist(), d.tolist()                    # straight snake: parallel axles
        ([[1.0, 0.0], [0.0, 0.0], [-1.0, 0.0]], [[-0.0, 1.0], [-0.0, 1.0], [-0.0, 1.0]])
    """
    where = "axle_lines"
    require_instance(snake, KinematicSnake, "snake", where=where)
    _check_g_body(g_body, where)
    poses = snake.link_poses(alpha, g_body)
    idx = [w - 1 for w in snake.wheels]
    m = poses.as_matrix()[..., idx, :, :]
    return m[..., :2, 2].copy(), m[..., :2, 1].copy()


def axle_line_determinant(snake: KinematicSnake, alpha) -> np.ndarray:
    r"""``det [x_i^T, x_i . p_i]`` over the three axle lines, in body-frame coordinates.

    The axle line of wheel ``i`` is ``{p : x_i . p = x_i . p_i}`` (``x_i`` the link's
    direction, ``p_i`` the wheel centre), with homogeneous coordinates
    ``(x_i, -x_i . p_i)``; three lines are concurrent (or all parallel) exactly when the
    determinant of their coordinates vanishes. This determinant is computed from the link
    frames only, and equals :meth:`~geomech.locomotion.snake.KinematicSnake.constraint_determinant` (which is computed
    from the Pfaffian constraints): that is why the singular set is where the axles meet.

    Args:
        snake: a snake with exactly three wheels.
        alpha: joint angles ``(..., N - 1)``.

    Returns:
        shape ``(...)``.

    Raises:
        ValueError: if the snake does not have exactly three wheels.
    """
    where = "axle_line_determinant"
    require_instance(snake, KinematicSnake, "snake", where=where)
    if len(snake.wheels) != 3:
        raise ValueError(
            f"{where}: argument 'snake' must have exactly three wheels, got wheels on links {list(snake.wheels)}"
        )
    poses = snake.link_poses(alpha)
    m = poses.as_matrix()[..., [w - 1 for w in snake.wheels], :, :]
    xdir, p = m[..., :2, 0], m[..., :2, 2]
    rows = np.concatenate([xdir, np.einsum("...i,...i->...", xdir, p)[..., None]], axis=-1)
    return np.linalg.det(rows)


def line_intersection(p1, d1, p2, d2, *, parallel_tol: float = 1e-12) -> np.ndarray:
    r"""The meeting point of the lines ``p1 + s d1`` and ``p2 + t d2`` (NaN where parallel).

    Args:
        p1, d1, p2, d2: points and directions, shape ``(..., 2)`` (broadcast).
        parallel_tol: ``|d1 x d2| / (|d1| |d2|)`` below this counts as parallel.

    Returns:
        shape ``(..., 2)``.

    Example:
        >>> line_intersection([0, 0], [1, 0], [2, 1], [0, 1]).tolist()
        [2.0, 0.0]
    """
    where = "line_intersection"
    p1 = as_array(p1, "p1", (2,), where=where)
    d1 = as_array(d1, "d1", (2,), where=where)
    p2 = as_array(p2, "p2", (2,), where=where)
    d2 = as_array(d2, "d2", (2,), where=where)
    cross = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
    scale = np.linalg.norm(d1, axis=-1) * np.linalg.norm(d2, axis=-1)
    if np.any(scale == 0):
        raise ValueError(f"{where}: arguments 'd1' and 'd2' must be non-zero directions")
    parallel = np.abs(cross) <= parallel_tol * scale
    r = p2 - p1
    s = (r[..., 0] * d2[..., 1] - r[..., 1] * d2[..., 0]) / np.where(parallel, 1.0, cross)
    out = p1 + s[..., None] * d1
    return np.where(parallel[..., None], np.nan, out)


def axle_intersections(snake: KinematicSnake, alpha, g_body: SE2 | None = None) -> dict:
    r"""Pairwise meeting points of the wheel axle lines.

    Args:
        snake: the snake.
        alpha: joint angles ``(..., N - 1)``.
        g_body: pose of the body link (identity by default).

    Returns:
        dict ``(i, j) -> point (..., 2)`` for each pair of wheeled links ``i < j``; NaN
        where the two axles are parallel. For three wheels the three points coincide exactly
        on the singular set ``D = 0`` (e.g. the diagonal ``alpha_1 = alpha_2`` of the
        paper's snake).
    """
    points, dirs = axle_lines(snake, alpha, g_body)
    wheels = snake.wheels
    out = {}
    for a in range(len(wheels)):
        for b in range(a + 1, len(wheels)):
            out[(wheels[a], wheels[b])] = line_intersection(
                points[..., a, :], dirs[..., a, :], points[..., b, :], dirs[..., b, :]
            )
    return out


def circumcentre(p1, p2, p3) -> np.ndarray:
    r"""The centre of the circle through three points (NaN if they are collinear).

    Args:
        p1, p2, p3: points, shape ``(..., 2)``.

    Returns:
        shape ``(..., 2)``.

    Example:
        >>> circumcentre([1, 0], [0, 1], [-1, 0]).round(12).tolist()
        [0.0, 0.0]
    """
    where = "circumcentre"
    a = as_array(p1, "p1", (2,), where=where)
    b = as_array(p2, "p2", (2,), where=where)
    c = as_array(p3, "p3", (2,), where=where)
    # the perpendicular bisectors of ab and bc
    rot = np.array([[0.0, -1.0], [1.0, 0.0]])
    return line_intersection(0.5 * (a + b), (b - a) @ rot.T, 0.5 * (b + c), (c - b) @ rot.T)


def frozen_shape_motion(snake: KinematicSnake, alpha, *, tol: float = 1e-9) -> np.ndarray:
    r"""On the singular set: the body velocity the wheels allow with the shape frozen.

    With ``alpha_dot = 0`` the constraints read ``P_xi(alpha) xi = 0`` (``P_xi`` is the block of
    the first three columns of the Pfaffian matrix, paper eq. (118)). Off the singular set
    this forces ``xi = 0``; on it ``P_xi`` has a null vector, a rotation of the rigid snake
    about the point where the axle lines meet (or a translation if they are parallel, as for
    the straight snake). Returned normalised, with ``xi_theta >= 0``.

    Args:
        snake: a snake with exactly three wheels.
        alpha: one shape ``(N - 1,)``.
        tol: relative size of the smallest singular value below which the shape counts as
            singular.

    Returns:
        the unit body velocity ``(xi_x, xi_y, xi_theta)``, shape ``(3,)``.

    Raises:
        ValueError: if ``alpha`` is not on the singular set (no frozen-shape motion), or the
            snake does not have exactly three wheels.
    """
    where = "frozen_shape_motion"
    require_instance(snake, KinematicSnake, "snake", where=where)
    a = as_array(alpha, "alpha", (snake.n_joints,), where=where)
    if a.ndim != 1:
        raise ValueError(f"{where}: argument 'alpha' must be one shape of shape ({snake.n_joints},), got {a.shape}")
    if len(snake.wheels) != 3:
        raise ValueError(f"{where}: argument 'snake' must have exactly three wheels")
    om_xi = snake.pfaffian(a)[:, :3]
    _, sv, vt = np.linalg.svd(om_xi)
    if sv[-1] > tol * sv[0]:
        raise ValueError(
            f"{where}: argument 'alpha' = {a.tolist()} is not on the singular set D = 0 "
            f"(smallest singular value {sv[-1]:.3g}); with the shape frozen the wheels allow no motion"
        )
    xi = vt[-1]
    if xi[2] < 0 or (xi[2] == 0 and xi[0] < 0):
        xi = -xi
    return xi


def frozen_shape_centre(snake: KinematicSnake, alpha, g_body: SE2 | None = None):
    r"""The snake's centre of rotation with its shape frozen on the singular set.

    It is the instantaneous centre (:func:`geomech.velocities.instantaneous_centre`) of the
    body velocity the wheels allow, :func:`frozen_shape_motion`, at the body pose ``g_body``:
    the common point of the three axle lines.

    Args:
        snake: the snake (three wheels).
        alpha: one shape on the singular set ``D = 0``, shape ``(N - 1,)``.
        g_body: pose of the body link (identity by default: the centre in body coordinates).

    Returns:
        the centre in world coordinates, shape ``(2,)``; None if the allowed motion is a
        translation (the straight snake: parallel axles).

    Example:
        >>> np.round(frozen_shape_centre(KinematicSnake.paper(), [0.5, 0.5]), 6).tolist()
        [0.0, 1.958159]
    """
    g = SE2.identity() if g_body is None else require_se2(g_body, "g_body", where="frozen_shape_centre")
    return instantaneous_centre(g, frozen_shape_motion(snake, alpha))


def wheel_velocities(snake: KinematicSnake, alpha, xi, alpha_dot, g_body: SE2 | None = None) -> dict:
    r"""Velocities of the wheel centres when the body moves with ``xi`` and the joints with ``alpha_dot``.

    The body velocity of link ``i`` is ``xi_i = J_i [xi; alpha_dot]`` (paper eqs.
    (108)-(117)); the wheel at ``g_i`` moves with ``((xi_i)_x, (xi_i)_y)`` in the link's axes,
    i.e. ``R_i ((xi_i)_x, (xi_i)_y)`` in the world. The constraints (paper eq. (118)) say
    ``(xi_i)_y = 0``: each wheel moves along its link.

    Args:
        snake: the snake.
        alpha: joint angles ``(..., N - 1)``.
        xi: body velocity of the body link ``(..., 3)``.
        alpha_dot: joint rates ``(..., N - 1)``.
        g_body: pose of the body link (identity by default).

    Returns:
        dict with ``"points"`` (wheel centres, world, ``(..., W, 2)``), ``"world"``
        (their world velocities ``(..., W, 2)``), ``"longitudinal"`` and ``"lateral"``
        (the components along and across the link, ``(..., W)``).

    Example:
        >>> import numpy as np
        >>> from geomech import KinematicSnake
        >>> snake = KinematicSnake.paper()
        >>> a, ad = np.array([0.5, -0.3]), np.array([0.4, 0.2])
        >>> v = wheel_velocities(snake, a, snake.body_velocity(a, ad), ad)
        >>> bool(np.abs(v["lateral"]).max() < 1e-14)   # no lateral slip
        True
    """
    where = "wheel_velocities"
    require_instance(snake, KinematicSnake, "snake", where=where)
    _check_g_body(g_body, where)
    vel = snake.link_velocities(alpha, xi, alpha_dot)  # (..., N, 3) body velocities of link centres
    idx = [w - 1 for w in snake.wheels]
    vel = vel[..., idx, :]
    batch = vel.shape[:-2]
    a = np.broadcast_to(as_array(alpha, "alpha", (snake.n_joints,), where=where), batch + (snake.n_joints,))
    poses = snake.link_poses(a, g_body)
    m = poses.as_matrix()[..., idx, :, :]
    R = m[..., :2, :2]
    world = np.einsum("...ij,...j->...i", R, vel[..., :2])
    return {"points": m[..., :2, 2].copy(), "world": world, "longitudinal": vel[..., 0].copy(),
            "lateral": vel[..., 1].copy()}


def body_jacobians_by_finite_differences(snake: KinematicSnake, alpha, eps: float = 1e-6) -> np.ndarray:
    r"""The body-velocity Jacobians of every link centre, by central differences of link poses.

    For each velocity direction ``e_k`` of ``[xi; alpha_dot]`` the body frame is moved to
    ``g_b exp(+-eps xi)`` and the joints to ``alpha +- eps alpha_dot``; the body velocity of
    link ``i`` is ``(log(g_i^-1 g_i(+eps)) - log(g_i^-1 g_i(-eps))) / (2 eps)``. Nothing of
    the adjoint propagation of :meth:`~geomech.locomotion.snake.KinematicSnake.body_jacobians` is used, only
    :meth:`~geomech.locomotion.snake.KinematicSnake.link_poses`, ``SE2.exp`` and ``SE2.log``.

    Args:
        snake: the snake.
        alpha: one shape ``(N - 1,)``.
        eps: the step (truncation error ``O(eps^2)``, rounding ``O(1e-16 / eps)``).

    Returns:
        shape ``(N, 3, N + 2)``, like ``snake.body_jacobians(alpha)``.
    """
    where = "body_jacobians_by_finite_differences"
    require_instance(snake, KinematicSnake, "snake", where=where)
    a = as_array(alpha, "alpha", (snake.n_joints,), where=where)
    if a.ndim != 1:
        raise ValueError(f"{where}: argument 'alpha' must be one shape of shape ({snake.n_joints},), got {a.shape}")
    if not (isinstance(eps, (int, float)) and 0 < eps < 1):
        raise ValueError(f"{where}: argument 'eps' must be a number in (0, 1), got {eps!r}")
    n, m = snake.n_links, snake.n_joints
    base = snake.link_poses(a)
    J = np.zeros((n, 3, 3 + m))
    for k in range(3 + m):
        e = np.zeros(3 + m)
        e[k] = 1.0
        logs = []
        for sign in (1.0, -1.0):
            g_b = SE2.exp(sign * eps * e[:3])
            moved = snake.link_poses(a + sign * eps * e[3:], g_b)
            logs.append((base.inverse() @ moved).log())
        J[:, :, k] = (logs[0] - logs[1]) / (2 * eps)
    return J
