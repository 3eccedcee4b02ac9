r"""Velocities and lifted actions on SE(2) in ``(x, y, theta)`` coordinates (paper Sections 2.7-2.10).

A velocity at a pose ``g`` is written in coordinates as ``g_dot = (x_dot, y_dot, theta_dot)``
(the "world velocity" of the paper). The lifted actions are the Jacobians of the left and
right actions in these coordinates:

* ``TgLh(g, h) = d(h g)/dg`` (paper eqs. (24), (50)-(51)) carries ``g_dot`` at ``g`` to the
  velocity of ``h g``; it preserves the body velocity ``g^-1 g_dot``.
* ``TgRh(g, h) = d(g h)/dg`` (paper eqs. (25), (83)-(84)) carries ``g_dot`` at ``g`` to the
  velocity of ``g h``; it preserves the spatial velocity ``g_dot g^-1``.

From them: ``TeLg(g)`` (body velocity to ``g_dot``, paper eq. (66)), ``TgLginv(g)`` (its
inverse, eq. (65)), ``TeRg(g)`` (spatial velocity to ``g_dot``, eq. (81)), ``TgRginv(g)``
(its inverse, eq. (80)), and ``Ad_g = TgRginv(g) @ TeLg(g)`` (paper eq. (87)).

Every function takes ``SE2`` arguments (any batch shape) and returns arrays of shape
``(..., 3, 3)``; velocities have shape ``(..., 3)``.

The same module holds the velocity field of a moving rigid body and its instantaneous
centre of rotation, and the transport of a moving body by ``L_h`` or ``R_h``:

A rigid body at pose ``g = (x, y, theta)`` moving with body velocity
``xi_b = (v_x, v_y, omega)`` (paper eqs. (31), (37)) moves every one of its points. The body
point that is at the world position ``p`` at this instant has the world velocity

.. math::

    v(p) = \omega\, J (p - o) + R(\theta)\,(v_x, v_y)^\mathsf{T},
    \qquad J = \begin{bmatrix} 0 & -1 \\ 1 & 0 \end{bmatrix},

where ``o = (x, y)`` is the body frame's origin and ``J q`` is ``q`` turned by +90 degrees
(the planar cross product ``omega x q``). Written with the spatial velocity
``xi_s = Ad_g xi_b = (v^s_x, v^s_y, omega)`` (paper eqs. (87), (92)-(95)) the same field is

.. math::

    v(p) = \omega\, J p + (v^s_x, v^s_y)^\mathsf{T},
    \qquad \text{i.e.} \qquad
    \begin{bmatrix} v(p) \\ 0 \end{bmatrix} = \hat\xi_s \begin{bmatrix} p \\ 1 \end{bmatrix},

so ``(v^s_x, v^s_y) = v(0)`` is the velocity of the (imaginary) body point passing through
the world origin (the paper's definition of the spatial velocity, Sections 2.9-2.10). Where
``omega != 0`` the field vanishes at exactly one point, the **instantaneous centre of
rotation** ``c = J (v^s_x, v^s_y) / omega = o + J R(theta) (v_x, v_y) / omega``, and the body
turns about it: ``v(p) = omega J (p - c)``. A pure translation (``omega = 0``) has no centre
(it is "at infinity").

Every function broadcasts over batches like numpy, validates its input, and is tested in
``tests/test_rigid_velocity.py`` against finite differences of ``g exp(t xi_b)`` acting on
body points and against the sympy derivation of :mod:`geomech.symbolic.adjoint`.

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

from geomech._validate import as_array, broadcast_batch
from geomech.se2 import SE2

__all__ = [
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
    "transport",
    "velocity_field",
    "body_point_velocity",
    "origin_point_velocity",
    "instantaneous_centre",
]


def _need_se2(g, name: str, where: str) -> SE2:
    if not isinstance(g, SE2):
        raise TypeError(f"{where}: argument {name!r} must be an SE2, got {type(g).__name__}")
    return g


def _rotation_block(c: np.ndarray, s: np.ndarray) -> np.ndarray:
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
    _need_se2(g, "g", "TgLh")
    _need_se2(h, "h", "TgLh")
    shape = broadcast_batch({"g": g.batch_shape, "h": h.batch_shape}, where="TgLh")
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

    Args:
        g: the pose the velocity is attached to (batch ``B1``).
        h: the acting element (batch ``B2``); batches broadcast.

    Returns:
        shape ``broadcast(B1, B2) + (3, 3)``.
    """
    _need_se2(g, "g", "TgRh")
    _need_se2(h, "h", "TgRh")
    broadcast_batch({"g": g.batch_shape, "h": h.batch_shape}, where="TgRh")
    c, s = g.parameters[..., 0], g.parameters[..., 1]
    u, v = h.parameters[..., 2], h.parameters[..., 3]
    return _shear_block(-(u * s + v * c), u * c - v * s)


def TeLg(g: SE2) -> np.ndarray:
    """``T_e L_g``: maps the body velocity ``xi_b`` to ``g_dot`` (paper eq. (66)).

    Equals ``TgLh(SE2.identity(), g)``: the rotation by ``theta`` of the linear part.
    """
    _need_se2(g, "g", "TeLg")
    return _rotation_block(g.parameters[..., 0], g.parameters[..., 1])


def TgLginv(g: SE2) -> np.ndarray:
    """``T_g L_{g^-1}``: maps ``g_dot`` to the body velocity ``xi_b`` (paper eq. (65)).

    Equals ``TgLh(g, g.inverse())`` and ``inv(TeLg(g))``.
    """
    _need_se2(g, "g", "TgLginv")
    return _rotation_block(g.parameters[..., 0], -g.parameters[..., 1])


def TeRg(g: SE2) -> np.ndarray:
    """``T_e R_g``: maps the spatial velocity ``xi_s`` to ``g_dot`` (paper eqs. (81), (86)).

    Equals ``TgRh(SE2.identity(), g)`` = ``[[1, 0, -y], [0, 1, x], [0, 0, 1]]``.
    """
    _need_se2(g, "g", "TeRg")
    return _shear_block(-g.parameters[..., 3], g.parameters[..., 2])


def TgRginv(g: SE2) -> np.ndarray:
    """``T_g R_{g^-1}``: maps ``g_dot`` to the spatial velocity ``xi_s`` (paper eqs. (80), (85)).

    Equals ``TgRh(g, g.inverse())`` = ``[[1, 0, y], [0, 1, -x], [0, 0, 1]]`` (the left factor
    of paper eq. (95)).
    """
    _need_se2(g, "g", "TgRginv")
    return _shear_block(g.parameters[..., 3], -g.parameters[..., 2])


def adjoint_from_lifted_actions(g: SE2) -> np.ndarray:
    """``Ad_g`` assembled as ``TgRginv(g) @ TeLg(g)`` (paper eq. (87)).

    Equal to :meth:`SE2.adjoint`; kept separate so the book and the tests can show the
    factorisation of paper eq. (87) with the library's own lifted actions.
    """
    _need_se2(g, "g", "adjoint_from_lifted_actions")
    return TgRginv(g) @ TeLg(g)


def _pose_and_rate(g, rate, where: str, name: str = "g_dot"):
    _need_se2(g, "g", where)
    rate = as_array(rate, name, (3,), where=where)
    broadcast_batch({"g": g.batch_shape, name: rate.shape[:-1]}, where=where)
    return rate


def body_velocity(g: SE2, g_dot) -> np.ndarray:
    r"""The body (local) velocity ``xi_b = vee(g^-1 g_dot)`` (paper eqs. (31), (37)).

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
    rate = _pose_and_rate(g, g_dot, "body_velocity")
    return np.einsum("...ij,...j->...i", TgLginv(g), rate)


def spatial_velocity(g: SE2, g_dot) -> np.ndarray:
    r"""The spatial velocity ``xi_s = vee(g_dot g^-1)`` (paper eqs. (33), (36), (80)).

    It is the velocity of the body point that passes through the world origin at this
    instant, expressed in world axes.

    Args:
        g: the pose ``(x, y, theta)``.
        g_dot: its coordinate velocity ``(x_dot, y_dot, theta_dot)``, shape ``(..., 3)``.

    Returns:
        shape ``(..., 3)``.
    """
    rate = _pose_and_rate(g, g_dot, "spatial_velocity")
    return np.einsum("...ij,...j->...i", TgRginv(g), rate)


def g_dot_from_body(g: SE2, xi_b) -> np.ndarray:
    """The coordinate velocity ``g_dot = TeLg(g) @ xi_b`` (paper eq. (66))."""
    rate = _pose_and_rate(g, xi_b, "g_dot_from_body", "xi_b")
    return np.einsum("...ij,...j->...i", TeLg(g), rate)


def g_dot_from_spatial(g: SE2, xi_s) -> np.ndarray:
    """The coordinate velocity ``g_dot = TeRg(g) @ xi_s`` (paper eqs. (81), (86))."""
    rate = _pose_and_rate(g, xi_s, "g_dot_from_spatial", "xi_s")
    return np.einsum("...ij,...j->...i", TeRg(g), rate)


#: The two ways of transporting a velocity (by the left or by the right action).
SIDES = ("left", "right")


def _rate(g: SE2, g_dot, where: str) -> np.ndarray:
    rate = as_array(g_dot, "g_dot", (3,), where=where)
    broadcast_batch({"g": g.batch_shape, "g_dot": rate.shape[:-1]}, where=where)
    return rate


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
        side: ``"left"`` or ``"right"``.

    Returns:
        ``(pose, velocity)``: an ``SE2`` and an array of shape ``broadcast(B1, B2, B3) + (3,)``.

    Raises:
        TypeError: if ``g`` or ``h`` is not an ``SE2``.
        ValueError: if ``side`` is not ``"left"`` or ``"right"``, or shapes do not broadcast.

    Example:
        >>> g = SE2.from_xy_theta(1.0, 0.0, 0.0)
        >>> h = SE2.from_xy_theta(0.0, 0.5, 0.0)            # a point 0.5 to the body's left
        >>> _, vel = transport(g, [0.0, 0.0, 2.0], h, "right")   # g turns in place
        >>> np.round(vel, 12)                                # that point moves backwards
        array([-1.,  0.,  2.])
    """
    where = "transport"
    _need_se2(g, "g", where)
    _need_se2(h, "h", where)
    if side not in SIDES:
        raise ValueError(f"{where}: argument 'side' must be 'left' or 'right', got {side!r}")
    rate = _rate(g, g_dot, where)
    broadcast_batch(
        {"g": g.batch_shape, "g_dot": rate.shape[:-1], "h": h.batch_shape}, where=where
    )
    if side == "left":
        pose, jac = h @ g, TgLh(g, h)
    else:
        pose, jac = g @ h, TgRh(g, h)
    return pose, np.einsum("...ij,...j->...i", jac, rate)


def _pose_and_twist(g, xi_b, where: str):
    if not isinstance(g, SE2):
        raise TypeError(f"{where}: argument 'g' must be an SE2, got {type(g).__name__}")
    xi_b = as_array(xi_b, "xi_b", (3,), where=where)
    return xi_b


def _spatial(g: SE2, xi_b: np.ndarray) -> np.ndarray:
    """``Ad_g xi_b`` (paper eq. (94)), batched."""
    return np.einsum("...ij,...j->...i", g.adjoint(), xi_b)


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

    Raises:
        TypeError: if ``g`` is not an ``SE2`` or an array argument is not numeric.
        ValueError: on a wrong trailing shape, non-finite values or batch shapes that do
            not broadcast (the message names the argument).

    Example:
        >>> g = SE2.from_xy_theta(2.0, 0.0, 0.0)
        >>> np.round(velocity_field(g, [0.0, 0.0, 1.0], [3.0, 0.0]), 12)  # 1 ahead of o
        array([0., 1.])
    """
    where = "velocity_field"
    xi_b = _pose_and_twist(g, xi_b, where)
    pts = as_array(points, "points", (2,), where=where)
    broadcast_batch(
        {"g": g.batch_shape, "xi_b": xi_b.shape[:-1], "points": pts.shape[:-1]}, where=where
    )
    xi_s = _spatial(g, xi_b)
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
    where = "body_point_velocity"
    xi_b = _pose_and_twist(g, xi_b, where)
    pb = as_array(points_body, "points_body", (2,), where=where)
    broadcast_batch(
        {"g": g.batch_shape, "xi_b": xi_b.shape[:-1], "points_body": pb.shape[:-1]}, where=where
    )
    w = xi_b[..., 2]
    local = np.stack(np.broadcast_arrays(xi_b[..., 0] - w * pb[..., 1], xi_b[..., 1] + w * pb[..., 0]), axis=-1)
    return np.einsum("...ij,...j->...i", g.rotation_matrix(), local)


def origin_point_velocity(g: SE2, xi_b) -> np.ndarray:
    r"""The velocity of the body point passing through the world origin: ``v(0)``.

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
    xi_b = _pose_and_twist(g, xi_b, "origin_point_velocity")
    broadcast_batch({"g": g.batch_shape, "xi_b": xi_b.shape[:-1]}, where="origin_point_velocity")
    return _spatial(g, xi_b)[..., :2]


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

    Raises:
        TypeError, ValueError: on bad input, naming the argument.

    Example:
        >>> g = SE2.identity()
        >>> np.round(instantaneous_centre(g, [1.0, 0.0, 0.5]), 12)  # 2 to the left
        array([0., 2.])
        >>> instantaneous_centre(g, [1.0, 0.0, 0.0]) is None       # pure translation
        True
    """
    where = "instantaneous_centre"
    xi_b = _pose_and_twist(g, xi_b, where)
    atol = float(as_array(atol, "atol", where=where))
    if atol < 0:
        raise ValueError(f"{where}: argument 'atol' must be >= 0, got {atol:g}")
    broadcast_batch({"g": g.batch_shape, "xi_b": xi_b.shape[:-1]}, where=where)
    xi_s = _spatial(g, xi_b)
    w = xi_s[..., 2]
    turning = np.abs(w) > atol
    w_safe = np.where(turning, w, 1.0)
    c = np.stack([-xi_s[..., 1] / w_safe, xi_s[..., 0] / w_safe], axis=-1) + 0.0  # no -0.0
    if c.ndim == 1:
        return c if bool(turning) else None
    return np.where(turning[..., None], c, np.nan)
