r"""Velocities on SE(2): lifted actions, body and spatial velocity, transport, rigid velocity fields.

Poses are :class:`~geomech.se2.SE2` elements ``g = (x, y, theta)`` (any batch shape); a velocity
at ``g`` is written in coordinates as ``g_dot = (x_dot, y_dot, theta_dot)`` (paper Sections
2.7-2.10). Matrices have shape ``(..., 3, 3)``, velocities ``(..., 3)``, points ``(..., 2)``;
batches broadcast like numpy, and bad input raises an exception naming the argument.

Lifted actions (paper eqs. (24)-(25), (50)-(51), (83)-(84))
    ``TgLh(g, h) = d(h g)/dg`` carries ``g_dot`` at ``g`` to the velocity of ``h g`` and
    preserves the body velocity ``g^-1 g_dot``; ``TgRh(g, h) = d(g h)/dg`` carries it to the
    velocity of ``g h`` and preserves the spatial velocity ``g_dot g^-1``. From them:
    ``TeLg(g)`` (body velocity to ``g_dot``, eq. (66)), ``TgLginv(g)`` (its inverse, eq.
    (65)), ``TeRg(g)`` (spatial velocity to ``g_dot``, eq. (81)), ``TgRginv(g)`` (its
    inverse, eq. (80)), and ``Ad_g = TgRginv(g) @ TeLg(g)`` (eq. (87)).
    :func:`transport` moves a body and its velocity by ``L_h`` or ``R_h``.

The velocity field of a moving rigid body (paper eqs. (31), (37), (87), (92)-(95))
    A body at pose ``g`` with body velocity ``xi_b = (v_x, v_y, omega)`` moves the body
    point at the world position ``p`` with the world velocity

    .. math::

        v(p) = \omega\, J (p - o) + R(\theta)\,(v_x, v_y)^\mathsf{T}
             = \omega\, J p + (v^s_x, v^s_y)^\mathsf{T},
        \qquad J = \begin{bmatrix} 0 & -1 \\ 1 & 0 \end{bmatrix},

    where ``o = (x, y)`` and ``xi_s = Ad_g xi_b = (v^s_x, v^s_y, omega)`` is the spatial
    velocity: ``(v^s_x, v^s_y) = v(0)`` is the velocity of the body point passing through the
    world origin. Where ``omega != 0`` the field vanishes at one point, the **instantaneous
    centre of rotation** ``c = J (v^s_x, v^s_y) / omega``, and ``v(p) = omega J (p - c)``; a
    pure translation has no centre.

Tested against finite differences of curves ``g exp(t xi_b)`` and against the sympy
derivations of :mod:`geomech.symbolic`.

Example:
    >>> import numpy as np
    >>> from geomech import SE2
    >>> from geomech.velocities import velocity_field, instantaneous_centre
    >>> g = SE2.from_xy_theta(1.0, 0.0, np.pi / 2)
    >>> xi_b = np.array([1.0, 0.0, 1.0])         # forward at speed 1 while turning left
    >>> np.round(velocity_field(g, xi_b, [[1.0, 0.0], [0.0, 0.0]]), 12)
    array([[0., 1.],
           [0., 0.]])
    >>> np.round(instantaneous_centre(g, xi_b), 12)   # the world origin is the centre
    array([0., 0.])
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array, broadcast_batch, require_se2, tolerance
from geomech.se2 import SE2

__all__ = [
    "TgLh", "TgRh", "TeLg", "TgLginv", "TeRg", "TgRginv", "adjoint_from_lifted_actions",
    "body_velocity", "spatial_velocity", "g_dot_from_body", "g_dot_from_spatial", "SIDES", "transport",
    "velocity_field", "body_point_velocity", "origin_point_velocity", "instantaneous_centre",
]

#: The two ways :func:`transport` moves a velocity: by the left or by the right action.
SIDES = ("left", "right")


def _rotation_block(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """``[[c, -s, 0], [s, c, 0], [0, 0, 1]]``."""
    m = np.zeros(np.shape(c) + (3, 3))
    m[..., 0, 0] = c
    m[..., 0, 1] = -s
    m[..., 1, 0] = s
    m[..., 1, 1] = c
    m[..., 2, 2] = 1.0
    return m


def _shear_block(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``[[1, 0, a], [0, 1, b], [0, 0, 1]]``."""
    m = np.zeros(np.shape(a) + (3, 3))
    m[..., 0, 0] = 1.0
    m[..., 1, 1] = 1.0
    m[..., 2, 2] = 1.0
    m[..., 0, 2] = a
    m[..., 1, 2] = b
    return m


def _matvec(matrix: np.ndarray, vector: np.ndarray) -> np.ndarray:
    return np.einsum("...ij,...j->...i", matrix, vector)


def _checked(where: str, g, arrays: dict, **poses) -> list:
    """Check the pose ``g``, the arrays (``name: (value, trailing shape)``) and further ``poses``.

    Returns the arrays as float arrays, in order, after checking that all batches broadcast.
    """
    batches = {"g": require_se2(g, "g", where=where).batch_shape}
    for name, pose in poses.items():
        require_se2(pose, name, where=where)
    out = []
    for name, (value, shape) in arrays.items():
        out.append(as_array(value, name, shape, where=where))
        batches[name] = out[-1].shape[: out[-1].ndim - len(shape)]
    batches.update((name, pose.batch_shape) for name, pose in poses.items())
    broadcast_batch(batches, where=where)
    return out


# ------------------------------------------------------------------ the lifted actions
def TgLh(g: SE2, h: SE2) -> np.ndarray:
    r"""The left-lifted action ``T_g L_h = d(h g)/dg`` in ``(x, y, theta)`` coordinates.

    With ``h = (u, v, beta)`` it is the rotation by ``beta`` of the linear velocity (paper
    eqs. (50)-(51), (63)), independent of ``g``::

        [[cos beta, -sin beta, 0],
         [sin beta,  cos beta, 0],
         [0,         0,        1]]

    Defining identity: if ``g(t)`` has coordinate velocity ``g_dot``, then ``h @ g(t)`` has
    coordinate velocity ``TgLh(g, h) @ g_dot``, and both have the same body velocity.

    Args:
        g: the pose the velocity is attached to (batch ``B1``).
        h: the acting element (batch ``B2``); batches broadcast.

    Returns:
        shape ``broadcast(B1, B2) + (3, 3)``.
    """
    _checked("TgLh", g, {}, h=h)
    shape = np.broadcast_shapes(g.batch_shape, h.batch_shape)
    c = np.broadcast_to(h.parameters[..., 0], shape)
    s = np.broadcast_to(h.parameters[..., 1], shape)
    return _rotation_block(c, s)


def TgRh(g: SE2, h: SE2) -> np.ndarray:
    r"""The right-lifted action ``T_g R_h = d(g h)/dg`` in ``(x, y, theta)`` coordinates.

    With ``g = (x, y, theta)`` and ``h = (u, v, beta)`` (paper eqs. (83)-(84))::

        [[1, 0, -(u sin theta + v cos theta)],
         [0, 1,   u cos theta - v sin theta ],
         [0, 0,   1                         ]]

    Defining identity: if ``g(t)`` has coordinate velocity ``g_dot``, then ``g(t) @ h`` has
    coordinate velocity ``TgRh(g, h) @ g_dot``, and both have the same spatial velocity.
    Arguments and shapes as in :func:`TgLh`.
    """
    _checked("TgRh", g, {}, h=h)
    c, s = g.parameters[..., 0], g.parameters[..., 1]
    u, v = h.parameters[..., 2], h.parameters[..., 3]
    return _shear_block(-(u * s + v * c), u * c - v * s)


def TeLg(g: SE2) -> np.ndarray:
    """``T_e L_g``: maps the body velocity ``xi_b`` to ``g_dot`` (paper eq. (66)).

    Equals ``TgLh(SE2.identity(), g)``: the rotation by ``theta`` of the linear part.
    """
    require_se2(g, "g", where="TeLg")
    return _rotation_block(g.parameters[..., 0], g.parameters[..., 1])


def TgLginv(g: SE2) -> np.ndarray:
    """``T_g L_{g^-1}``: maps ``g_dot`` to the body velocity ``xi_b`` (paper eq. (65)).

    Equals ``TgLh(g, g.inverse())`` and ``inv(TeLg(g))``.
    """
    require_se2(g, "g", where="TgLginv")
    return _rotation_block(g.parameters[..., 0], -g.parameters[..., 1])


def TeRg(g: SE2) -> np.ndarray:
    """``T_e R_g``: maps the spatial velocity ``xi_s`` to ``g_dot`` (paper eqs. (81), (86)).

    Equals ``TgRh(SE2.identity(), g)`` = ``[[1, 0, -y], [0, 1, x], [0, 0, 1]]``.
    """
    require_se2(g, "g", where="TeRg")
    return _shear_block(-g.parameters[..., 3], g.parameters[..., 2])


def TgRginv(g: SE2) -> np.ndarray:
    """``T_g R_{g^-1}``: maps ``g_dot`` to the spatial velocity ``xi_s`` (paper eqs. (80), (85)).

    Equals ``TgRh(g, g.inverse())`` = ``[[1, 0, y], [0, 1, -x], [0, 0, 1]]`` (the left factor
    of paper eq. (95)).
    """
    require_se2(g, "g", where="TgRginv")
    return _shear_block(g.parameters[..., 3], -g.parameters[..., 2])


def adjoint_from_lifted_actions(g: SE2) -> np.ndarray:
    """``Ad_g`` assembled as ``TgRginv(g) @ TeLg(g)`` (paper eq. (87)).

    Equal to :meth:`geomech.se2.SE2.adjoint`; kept separate so the book and the tests can show the
    factorisation of paper eq. (87) with the library's own lifted actions.
    """
    require_se2(g, "g", where="adjoint_from_lifted_actions")
    return TgRginv(g) @ TeLg(g)


# ------------------------------------------------- body, spatial and coordinate velocity
def body_velocity(g: SE2, g_dot) -> np.ndarray:
    r"""The body (local) velocity ``xi_b = vee(g^-1 g_dot) = TgLginv(g) g_dot`` (paper eqs. (31), (37), (65)).

    Args:
        g: the pose ``(x, y, theta)``.
        g_dot: its coordinate velocity ``(x_dot, y_dot, theta_dot)``, shape ``(..., 3)``.

    Returns:
        ``(v_x, v_y, omega)`` in the body frame, shape ``(..., 3)``.

    Example:
        >>> g = SE2.from_xy_theta(0.0, 0.0, np.pi / 2)
        >>> np.round(body_velocity(g, [0.0, 1.0, 0.0]), 12)   # moving along +y = body +x
        array([1., 0., 0.])
    """
    (rate,) = _checked("body_velocity", g, {"g_dot": (g_dot, (3,))})
    return _matvec(TgLginv(g), rate)


def spatial_velocity(g: SE2, g_dot) -> np.ndarray:
    r"""The spatial velocity ``xi_s = vee(g_dot g^-1) = TgRginv(g) g_dot`` (paper eqs. (33), (36), (80)).

    It is the velocity of the body point that passes through the world origin at this
    instant, expressed in world axes.

    Args:
        g: the pose ``(x, y, theta)``.
        g_dot: its coordinate velocity ``(x_dot, y_dot, theta_dot)``, shape ``(..., 3)``.

    Returns:
        shape ``(..., 3)``.

    Example:
        >>> g = SE2.from_xy_theta(0.0, -1.0, 0.0)
        >>> np.round(spatial_velocity(g, [0.0, 0.0, 1.0]), 12)   # turning about (0, -1)
        array([-1.,  0.,  1.])
    """
    (rate,) = _checked("spatial_velocity", g, {"g_dot": (g_dot, (3,))})
    return _matvec(TgRginv(g), rate)


def g_dot_from_body(g: SE2, xi_b) -> np.ndarray:
    """The coordinate velocity ``g_dot = TeLg(g) @ xi_b`` (paper eq. (66)); inverse of :func:`body_velocity`."""
    (xi_b,) = _checked("g_dot_from_body", g, {"xi_b": (xi_b, (3,))})
    return _matvec(TeLg(g), xi_b)


def g_dot_from_spatial(g: SE2, xi_s) -> np.ndarray:
    """The coordinate velocity ``g_dot = TeRg(g) @ xi_s`` (paper eqs. (81), (86)); inverse of :func:`spatial_velocity`."""
    (xi_s,) = _checked("g_dot_from_spatial", g, {"xi_s": (xi_s, (3,))})
    return _matvec(TeRg(g), xi_s)


def transport(g: SE2, g_dot, h: SE2, side: str = "left"):
    r"""Move a body and its velocity by the left action ``L_h`` or the right action ``R_h``.

    * ``side="left"``: returns ``(h g, T_gL_h g_dot)`` (paper eqs. (22), (24), (64)). The
      body velocity is unchanged: ``body_velocity(h g, T_gL_h g_dot) == body_velocity(g,
      g_dot)`` (paper eqs. (52)-(54)).
    * ``side="right"``: returns ``(g h, T_gR_h g_dot)`` (paper eqs. (23), (25), (79)). The
      spatial velocity is unchanged (paper eqs. (67)-(69)).

    Defining identity: if ``g(t)`` has coordinate velocity ``g_dot`` at ``t = 0``, the curve
    ``h g(t)`` (or ``g(t) h``) passes through the returned pose with the returned coordinate
    velocity.

    Args:
        g: the pose of the body (batch ``B1``).
        g_dot: its coordinate velocity ``(x_dot, y_dot, theta_dot)``, shape ``B2 + (3,)``.
        h: the acting element (batch ``B3``).
        side: one of :data:`SIDES`, ``"left"`` or ``"right"``.

    Returns:
        ``(pose, velocity)``: an ``SE2`` and an array of shape ``broadcast(B1, B2, B3) + (3,)``.

    Raises:
        ValueError: if ``side`` is not one of :data:`SIDES`.

    Example:
        >>> g = SE2.from_xy_theta(1.0, 0.0, 0.0)
        >>> h = SE2.from_xy_theta(0.0, 0.5, 0.0)            # a point 0.5 to the body's left
        >>> _, vel = transport(g, [0.0, 0.0, 2.0], h, "right")   # g turns in place
        >>> np.round(vel, 12)                                # that point moves backwards
        array([-1.,  0.,  2.])
    """
    (rate,) = _checked("transport", g, {"g_dot": (g_dot, (3,))}, h=h)
    if side not in SIDES:
        raise ValueError(f"transport: argument 'side' must be 'left' or 'right', got {side!r}")
    if side == "left":
        return h @ g, _matvec(TgLh(g, h), rate)
    return g @ h, _matvec(TgRh(g, h), rate)


# ------------------------------------------------------- the rigid body's velocity field
def velocity_field(g: SE2, xi_b, points) -> np.ndarray:
    r"""World velocity of the body points that are at the world positions ``points``.

    ``v(p) = omega J (p - o) + R(theta) (v_x, v_y) = omega J p + (v^s_x, v^s_y)`` with
    ``xi_s = Ad_g xi_b`` (paper eqs. (87), (94)) and ``J = [[0, -1], [1, 0]]``.

    Defining identity: if ``p = g @ p_b`` for a body point ``p_b``, then ``v(p)`` is
    ``d/dt (g @ SE2.exp(t * xi_b)) @ p_b`` at ``t = 0``.

    Args:
        g: the body's pose, batch shape ``B1``.
        xi_b: its body velocity ``(v_x, v_y, omega)``, shape ``B2 + (3,)``.
        points: world positions, shape ``B3 + (2,)``.

    Returns:
        World velocities, shape ``broadcast(B1, B2, B3) + (2,)``.

    Example:
        >>> g = SE2.from_xy_theta(2.0, 0.0, 0.0)
        >>> np.round(velocity_field(g, [0.0, 0.0, 1.0], [3.0, 0.0]), 12)  # 1 ahead of o
        array([0., 1.])
    """
    xi_b, pts = _checked("velocity_field", g, {"xi_b": (xi_b, (3,)), "points": (points, (2,))})
    xi_s = _matvec(g.adjoint(), xi_b)
    w = xi_s[..., 2]
    vx = xi_s[..., 0] - w * pts[..., 1]
    vy = xi_s[..., 1] + w * pts[..., 0]
    return np.stack(np.broadcast_arrays(vx, vy), axis=-1)


def body_point_velocity(g: SE2, xi_b, points_body) -> np.ndarray:
    r"""World velocity of body points given in **body** coordinates.

    The same as ``velocity_field(g, xi_b, g @ points_body)``: the point ``p_b`` of the body
    is at ``g p_b`` (paper eq. (19)) and moves with ``d/dt (g exp(t xi_b)) p_b`` at ``t = 0``
    ``= R(theta) (omega J p_b + (v_x, v_y))``.

    Args:
        g: the body's pose, batch shape ``B1``.
        xi_b: its body velocity, shape ``B2 + (3,)``.
        points_body: points in body coordinates, shape ``B3 + (2,)``.

    Returns:
        World velocities, shape ``broadcast(B1, B2, B3) + (2,)``.

    Example:
        >>> g = SE2.from_xy_theta(0.0, 0.0, np.pi / 2)
        >>> np.round(body_point_velocity(g, [1.0, 0.0, 0.0], [0.5, 0.0]), 12)  # along world y
        array([0., 1.])
    """
    xi_b, pb = _checked("body_point_velocity", g, {"xi_b": (xi_b, (3,)), "points_body": (points_body, (2,))})
    w = xi_b[..., 2]
    local = np.stack(np.broadcast_arrays(xi_b[..., 0] - w * pb[..., 1], xi_b[..., 1] + w * pb[..., 0]), axis=-1)
    return _matvec(g.rotation_matrix(), local)


def origin_point_velocity(g: SE2, xi_b) -> np.ndarray:
    r"""The velocity ``v(0)`` of the body point passing through the world origin.

    It is the linear part ``(v^s_x, v^s_y)`` of the spatial velocity ``xi_s = Ad_g xi_b``
    (paper eqs. (80), (85), (93)-(95)), in **world** axes.

    Args:
        g: the body's pose, batch shape ``B1``.
        xi_b: its body velocity, shape ``B2 + (3,)``.

    Returns:
        shape ``broadcast(B1, B2) + (2,)``.

    Example:
        >>> g = SE2.from_xy_theta(0.0, -1.0, 0.0)    # the origin is 1 to the body's left
        >>> np.round(origin_point_velocity(g, [0.0, 0.0, 1.0]), 12)
        array([-1.,  0.])
    """
    (xi_b,) = _checked("origin_point_velocity", g, {"xi_b": (xi_b, (3,))})
    return _matvec(g.adjoint(), xi_b)[..., :2]


def instantaneous_centre(g: SE2, xi_b, atol: float = 1e-12):
    r"""The instantaneous centre of rotation: the world point where the velocity field vanishes.

    ``c = J (v^s_x, v^s_y) / omega = o + J R(theta) (v_x, v_y) / omega``, with
    ``xi_s = Ad_g xi_b`` (paper eq. (94)); then ``velocity_field(g, xi_b, c) == 0`` and
    ``v(p) = omega J (p - c)`` for every ``p``.

    Args:
        g: the body's pose, batch shape ``B1``.
        xi_b: its body velocity, shape ``B2 + (3,)``.
        atol: ``|omega| <= atol`` counts as a pure translation, which has no centre.

    Returns:
        For a single pose and twist: the centre, shape ``(2,)``, or ``None`` if
        ``|omega| <= atol``. For a batch: an array of shape ``broadcast(B1, B2) + (2,)``
        whose rows are ``NaN`` where ``|omega| <= atol`` (test with ``np.isnan``).

    Example:
        >>> g = SE2.identity()
        >>> np.round(instantaneous_centre(g, [1.0, 0.0, 0.5]), 12)  # 2 to the left
        array([0., 2.])
        >>> instantaneous_centre(g, [1.0, 0.0, 0.0]) is None       # pure translation
        True
    """
    where = "instantaneous_centre"
    (xi_b,) = _checked(where, g, {"xi_b": (xi_b, (3,))})
    atol = tolerance(atol, "atol", where=where)
    xi_s = _matvec(g.adjoint(), xi_b)
    w = xi_s[..., 2]
    turning = np.abs(w) > atol
    w_safe = np.where(turning, w, 1.0)
    c = np.stack([-xi_s[..., 1] / w_safe, xi_s[..., 0] / w_safe], axis=-1) + 0.0  # no -0.0
    if c.ndim == 1:
        return c if bool(turning) else None
    return np.where(turning[..., None], c, np.nan)
