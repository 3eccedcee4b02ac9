r"""Hatton and Choset's ``sysplotter``: its kinematic snake and demonstration gait, in both conventions.

``sysplotter`` (the MATLAB GeometricSystemPlotter of Hatton's lab) is the field's own tool
for the geometry of locomotion. This module sets up its three-link kinematic snake and its
demonstration circle gait with ``geomech``, and computes the connection, the height
functions, the Stokes estimates and the exact net displacement per cycle **in both
conventions**, the book's and ``sysplotter``'s, with the mapping between them explicit.

What ``sysplotter`` does, read from its source (repository
``OSU-LRAM/GeometricSystemPlotter``, commit ``6a54e1ec02f80a4e58b9d3dcd2d4eb2413e2d19b``
of 2023-12-08, the newest; the two user files last changed in commit ``cd19ae5a`` of
2020-05-06):

* ``UserFiles/GenericUser/Systems/sysf_three_link_kinematic.m``: the system.
  ``s.geometry.type = 'n-link chain'``, ``linklengths = [1 1 1]``, ``length = 1`` (so three
  links of length 1/3: ``N_link_chain`` scales them to total length 1),
  ``baseframe = 'center'``, and one constraint per link,
  ``constraint_list = struct('link_number', {1; 2; 3}, 'constraint_direction', {[0 1 0]; ...})``:
  no velocity along the link's own ``y`` axis (a wheel at the link's centre). The connection
  is ``s.A_num``/``s.A_den`` from ``Nonholonomic_connection_discrete(s.geometry, [a1, a2], ...)``.
  (Until commit ``e2ff74e4`` of 2018-09-09 the same file typed the connection in directly:
  ``A_num = R [R + L cos a2, R + L cos a1; 0, 0; sin a2, sin a1]``,
  ``A_den = R (sin a1 - sin a2) + L sin(a1 - a2)`` with ``R = L = 1/6``.)
* ``ProgramFiles/Geometry/NLinkChain/N_link_chain.m``: the chain. Link 1 is the **tail**
  ("lowest-numbered link"), the chain is laid out along ``+x`` from it, link ``k + 1``'s
  centre is link ``k``'s centre times ``T(l_k/2) R(a_k) T(l_{k+1}/2)`` (so joint ``k`` is the
  heading of link ``k + 1`` relative to link ``k``), and the link Jacobians map joint rates to
  body velocities with ``Adjinv`` (``Ad`` of the inverse, ``TgLginv * TeRg``).
* ``ProgramFiles/Geometry/NLinkChain/N_link_conversion_factors.m`` and
  ``N_link_conversion.m``: ``'center'`` (same as ``'centered'``) for an odd number of links
  is the centre frame of the middle link, ``x`` along it; ``J_full{i} = [Adjinv(h_i), J_i]``
  maps (body velocity of that frame, joint rates) to link ``i``'s body velocity.
* ``ProgramFiles/Physics/Nonholonomic/Nonholonomic_connection_discrete.m``: the Pfaffian
  ``omega(i, :) = constraint_direction * J_full{link_number}``, ``omega = [omega_g omega_alpha]``,
  ``A = omega_g \ omega_alpha`` (as adjugate over determinant), and "``g_b = -A * alphadot``
  ... (Note the negative sign ...)".
* ``ProgramFiles/sys_calcsystem_fcns/merge_connection.m``: "make ``Avec`` the *negative* of
  the local connection": the vector field ``sysplotter`` draws is ``-A``.
  ``calc_constraint_curvature.m``: the height function is the curl of ``Avec``,
  ``dA = d Avec_2 / d a1 - d Avec_1 / d a2``, and ``DA = dA + [Avec_1, Avec_2]``
  (``se2_local_lie_bracket``, the matrix commutator). ``sys_calcpath_fcns/integrate_cBVI.m``:
  the estimate is ``polysign * iint DA`` (``polysign``: +1 for a counter-clockwise loop).
  ``sys_calcpath_fcns/se2_integrator.m``: the motion is ``xi = -A * dshape``, turned into
  the world frame by ``R(theta)``.
* ``UserFiles/GenericUser/Shape_Changes/shchf_kinsnake_demo_circle.m``: the gait,
  ``stroke = (Rot * [-a cos t; -a sin t])' + pi/4 [1, -1]``, ``Rot = sqrt(2)/2 [1 1; -1 1]``,
  ``a = pi/8``, ``t`` in ``[0, 2 pi]``: a circle of radius ``pi/8`` about ``(pi/4, -pi/4)``,
  counter-clockwise, starting at the point nearest the origin (:func:`hatton_circle_gait`).

The two conventions (:mod:`geomech.locomotion.hatton`): the book numbers links from the
front and writes ``xi = +A alpha_dot``; ``sysplotter`` numbers them from the tail and writes
``xi = -A_h alpha_dot_h``. Both measure a joint as the front link's heading relative to the
rear one's, and both put the body frame at the middle link's centre with ``x`` towards the
book's link 1 (``sysplotter``'s link 3), so

* ``alpha_h = (alpha_2, alpha_1)`` (the order reversed), ``A_h(alpha_h) = -A(alpha)[:, ::-1]``;
* ``xi``, the motion ``g(t)`` and the net displacement ``(x, y, theta)`` are the same numbers;
* the reversal is a reflection of the plane of shapes about its diagonal: it turns a
  counter-clockwise loop into a clockwise one (:func:`reverse_joint_order`), and the height
  function ``sysplotter`` draws is ``dA_h(alpha_h) = -dA(alpha)`` (:func:`hatton_height_functions`).

Example:
    >>> import numpy as np
    >>> gait_h = hatton_circle_gait()
    >>> np.round(reverse_joint_order(gait_h).center / np.pi, 12)      # the book's centre, in units of pi
    array([-0.25,  0.25])
    >>> reverse_joint_order(gait_h).clockwise
    True
"""

from __future__ import annotations

import math

import numpy as np

from geomech.validation import as_array, positive_integer, require_instance
from geomech.integrators import integrate_body_velocity
from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import EllipseGait, Gait
from geomech.locomotion.hatton import shape_from_hatton
from geomech.locomotion.snake import KinematicSnake

__all__ = [
    "SYSPLOTTER_REPOSITORY",
    "SYSPLOTTER_COMMIT",
    "SYSPLOTTER_FILES",
    "CIRCLE_RADIUS",
    "CIRCLE_CENTER_HATTON",
    "CIRCLE_START_ANGLE_HATTON",
    "sysplotter_snake",
    "hatton_circle_gait",
    "reverse_joint_order",
    "book_circle_gait",
    "hatton_connection",
    "hatton_field",
    "hatton_height_functions",
    "hatton_total_lie_bracket",
    "hatton_body_velocity",
    "hatton_motion",
    "net_displacements",
    "hatton_stokes",
    "stokes_table",
]

#: The repository read.
SYSPLOTTER_REPOSITORY = "OSU-LRAM/GeometricSystemPlotter"
#: The commit of that repository that was read.
SYSPLOTTER_COMMIT = "6a54e1ec02f80a4e58b9d3dcd2d4eb2413e2d19b"
#: The files read, by role (paths in the repository).
SYSPLOTTER_FILES = {
    "system": "UserFiles/GenericUser/Systems/sysf_three_link_kinematic.m",
    "gait": "UserFiles/GenericUser/Shape_Changes/shchf_kinsnake_demo_circle.m",
    "chain": "ProgramFiles/Geometry/NLinkChain/N_link_chain.m",
    "base frame": "ProgramFiles/Geometry/NLinkChain/N_link_conversion_factors.m",
    "frame change": "ProgramFiles/Geometry/NLinkChain/N_link_conversion.m",
    "connection": "ProgramFiles/Physics/Nonholonomic/Nonholonomic_connection_discrete.m",
    "drawn field": "ProgramFiles/sys_calcsystem_fcns/merge_connection.m",
    "height functions": "ProgramFiles/sys_calcsystem_fcns/calc_constraint_curvature.m",
    "area estimate": "ProgramFiles/sys_calcpath_fcns/integrate_cBVI.m",
    "motion": "ProgramFiles/sys_calcpath_fcns/se2_integrator.m",
}

#: The demonstration circle's radius, centre and starting angle, in sysplotter's joint angles.
CIRCLE_RADIUS = math.pi / 8
#: The circle's centre in sysplotter's joint angles ``(alpha_h1, alpha_h2)``.
CIRCLE_CENTER_HATTON = (math.pi / 4, -math.pi / 4)
#: ``Rot [-a cos t; -a sin t] = a (cos(t + 3 pi/4), sin(t + 3 pi/4))``: the start, at ``t = 0``,
#: is at the angle ``3 pi / 4`` seen from the centre (the point of the circle nearest the origin).
CIRCLE_START_ANGLE_HATTON = 3 * math.pi / 4


def sysplotter_snake() -> KinematicSnake:
    """The snake of ``sysf_three_link_kinematic.m``: three links of length 1/3, body link 2, three wheels.

    Example:
        >>> float(sysplotter_snake().link_lengths.sum())
        1.0
    """
    return KinematicSnake([1.0 / 3.0] * 3)


def hatton_circle_gait() -> EllipseGait:
    r"""``shchf_kinsnake_demo_circle.m`` in ``sysplotter``'s joint angles ``alpha_h``.

    ``alpha_h(t) = (pi/4, -pi/4) + (pi/8) (cos(t + 3 pi/4), sin(t + 3 pi/4))``, period ``2 pi``,
    counter-clockwise: an :class:`~geomech.locomotion.gaits.EllipseGait` with equal semi-axes
    and ``tilt = 3 pi / 4`` (the tilt of a circle is the angle of its starting point).
    """
    return EllipseGait(CIRCLE_CENTER_HATTON, (CIRCLE_RADIUS, CIRCLE_RADIUS), tilt=CIRCLE_START_ANGLE_HATTON)


def reverse_joint_order(gait: EllipseGait) -> EllipseGait:
    r"""The same ellipse with its two joint angles swapped: the other convention's gait.

    Swapping ``(alpha_1, alpha_2)`` reflects the plane about its diagonal. The reflection
    maps the centre ``(c_1, c_2)`` to ``(c_2, c_1)``, a direction at angle ``tilt`` to one at
    ``pi/2 - tilt``, and reverses the sense of travel (a reflection reverses orientation);
    the semi-axes and the period stay. So, point by point in time,
    ``reverse_joint_order(g).alpha(t) == g.alpha(t)[::-1]``; the map is its own inverse.

    Args:
        gait: an :class:`~geomech.locomotion.gaits.EllipseGait`.

    Returns:
        an :class:`~geomech.locomotion.gaits.EllipseGait`.
    """
    require_instance(gait, EllipseGait, "gait", where="reverse_joint_order")
    return EllipseGait(gait.center[::-1], gait.semi_axes, tilt=math.pi / 2 - gait.tilt, period=gait.period,
                       clockwise=not gait.clockwise)


def book_circle_gait() -> EllipseGait:
    """The demonstration circle in the book's joint angles: about ``(-pi/4, pi/4)``, clockwise."""
    return reverse_joint_order(hatton_circle_gait())


def _shapes_h(alpha_h, where: str) -> np.ndarray:
    return as_array(alpha_h, "alpha_h", (2,), where=where)


def _snake(snake, where: str) -> KinematicSnake:
    snake = sysplotter_snake() if snake is None else snake
    require_instance(snake, KinematicSnake, "snake", where=where)
    if snake.n_joints != 2:
        raise ValueError(f"{where}: argument 'snake' must have three links (two joints), got {snake.n_links}")
    return snake


def hatton_connection(alpha_h, snake: KinematicSnake | None = None) -> np.ndarray:
    r"""``sysplotter``'s connection ``A_h(alpha_h)``, with ``xi = -A_h alpha_dot_h``.

    ``A_h(alpha_h) = -A(alpha)[:, ::-1]`` at ``alpha = alpha_h[::-1]``: the library's
    ``snake.connection(alpha_h, singular="nan", convention="hatton")``; NaN on the singular set.

    Args:
        alpha_h: shapes ``(..., 2)`` in ``sysplotter``'s joint angles.
        snake: a three-link snake (default :func:`sysplotter_snake`).

    Returns:
        ``(..., 3, 2)``.
    """
    where = "hatton_connection"
    snake = _snake(snake, where)
    return snake.connection(_shapes_h(alpha_h, where), singular="nan", convention="hatton")


def hatton_field(alpha_h, component, snake: KinematicSnake | None = None) -> np.ndarray:
    r"""The connection vector field ``sysplotter`` draws for one component: row ``k`` of ``-A_h``.

    ``merge_connection.m`` stores ``Avec = -A_h``, the field with ``xi_k = Avec^k . alpha_dot_h``.
    It is the book's field reflected: ``Avec^k(alpha_h) = reversed(A^k(alpha))``.

    Args:
        alpha_h: shapes ``(..., 2)``.
        component: ``"x"``, ``"y"`` or ``"theta"``.
        snake: a three-link snake (default :func:`sysplotter_snake`).

    Returns:
        ``(..., 2)``.
    """
    k = connection_fields.component_index(component)
    return -hatton_connection(alpha_h, snake)[..., k, :]


def hatton_height_functions(alpha_h, snake: KinematicSnake | None = None) -> np.ndarray:
    r"""``sysplotter``'s height functions: the curl of its drawn field ``-A_h``, ``-dA(alpha)``.

    ``dA_h = d(-A_h)_2 / d alpha_h1 - d(-A_h)_1 / d alpha_h2`` (``calc_constraint_curvature.m``).
    With ``(-A_h)_1(alpha_h) = A_2(alpha)``, ``(-A_h)_2(alpha_h) = A_1(alpha)`` and
    ``d / d alpha_h1 = d / d alpha_2``, ``d / d alpha_h2 = d / d alpha_1``, this is
    ``dA_1 / d alpha_2 - dA_2 / d alpha_1 = -dA(alpha)``: the book's height function
    (:func:`geomech.locomotion.connection_fields.height_functions`) with the opposite sign,
    at the reflected shape.

    Args:
        alpha_h: shapes ``(..., 2)``.
        snake: a three-link snake (default :func:`sysplotter_snake`).

    Returns:
        ``(..., 3)`` (NaN near the singular set).
    """
    where = "hatton_height_functions"
    snake = _snake(snake, where)
    return -connection_fields.height_functions(snake, shape_from_hatton(_shapes_h(alpha_h, where)))


def hatton_total_lie_bracket(alpha_h, snake: KinematicSnake | None = None) -> np.ndarray:
    r"""``sysplotter``'s ``DA = dA_h + [Avec_1, Avec_2]`` with ``Avec = -A_h``: ``-DA(alpha)``.

    The bracket of the swapped columns is ``[A_2, A_1] = -[A_1, A_2]``, so the whole total Lie
    bracket changes sign, like the height function
    (:func:`geomech.locomotion.connection_fields.total_lie_bracket`).

    Args:
        alpha_h: shapes ``(..., 2)``.
        snake: a three-link snake (default :func:`sysplotter_snake`).

    Returns:
        ``(..., 3)``.
    """
    where = "hatton_total_lie_bracket"
    snake = _snake(snake, where)
    return -connection_fields.total_lie_bracket(snake, shape_from_hatton(_shapes_h(alpha_h, where)))


def hatton_body_velocity(gait_h: Gait, t, snake: KinematicSnake | None = None) -> np.ndarray:
    r"""``xi(t) = -A_h(alpha_h(t)) alpha_dot_h(t)`` along a gait given in ``sysplotter``'s angles.

    Args:
        gait_h: a two-joint gait in ``sysplotter``'s joint angles (not crossing ``D = 0``).
        t: times ``(...)``.
        snake: a three-link snake (default :func:`sysplotter_snake`).

    Returns:
        ``(..., 3)``.
    """
    require_instance(gait_h, Gait, "gait_h", where="hatton_body_velocity")
    A_h = hatton_connection(gait_h.alpha(t), snake)
    return -np.einsum("...ij,...j->...i", A_h, gait_h.alpha_dot(t))


def hatton_motion(gait_h: Gait, snake: KinematicSnake | None = None, steps: int = 512):
    r"""One cycle of the motion computed in ``sysplotter``'s convention.

    ``g_dot = g hat(xi)`` with ``xi = -A_h alpha_dot_h`` (as ``se2_integrator.m``), solved on
    ``[0, T]`` with the integrator of :meth:`~geomech.locomotion.snake.KinematicSnake.simulate`, the
    sixth-order Magnus method (:func:`geomech.integrators.integrate_body_velocity`), so that the
    two conventions are compared on the same grid with the same method.

    Args:
        gait_h: a periodic two-joint gait in ``sysplotter``'s joint angles.
        snake: a three-link snake (default :func:`sysplotter_snake`).
        steps: integrator steps.

    Returns:
        ``(t, g, theta)`` as :func:`~geomech.integrators.integrate_body_velocity` returns them.
    """
    where = "hatton_motion"
    require_instance(gait_h, Gait, "gait_h", where=where)
    if gait_h.period is None:
        raise ValueError(f"{where}: argument 'gait_h' must be periodic")
    steps = positive_integer(steps, "steps", minimum=8, where=where)
    snake = _snake(snake, where)
    return integrate_body_velocity(lambda t: hatton_body_velocity(gait_h, t, snake), 0.0, gait_h.period, steps,
                                   method="magnus6")


def net_displacements(gait_h: EllipseGait | None = None, snake: KinematicSnake | None = None,
                      steps: int = 512) -> dict:
    r"""The exact net displacement per cycle, ``(x, y, theta)`` of ``g(0)^-1 g(T)``, both ways.

    * ``"hatton"``: from :func:`hatton_motion` (``sysplotter``'s angles and ``xi = -A_h alpha_dot_h``);
    * ``"book"``: from :meth:`~geomech.locomotion.snake.KinematicSnake.simulate` with the gait in
      the book's angles (:func:`reverse_joint_order`) and ``xi = A alpha_dot``.

    The body frames coincide, so the two must agree component by component.

    Args:
        gait_h: an ellipse in ``sysplotter``'s angles (default :func:`hatton_circle_gait`).
        snake: a three-link snake (default :func:`sysplotter_snake`).
        steps: steps per cycle, for both.

    Returns:
        dict ``{"hatton": (3,), "book": (3,)}``.
    """
    gait_h = hatton_circle_gait() if gait_h is None else gait_h
    snake = _snake(snake, "net_displacements")
    _, g, theta = hatton_motion(gait_h, snake, steps)
    hatton = (g[0].inverse() @ g[-1]).xy_theta()
    hatton[2] = theta[-1] - theta[0]
    book = snake.simulate(reverse_joint_order(gait_h), steps_per_period=steps).net_displacement()
    return {"hatton": hatton, "book": book}


def hatton_stokes(gait_h: Gait | None = None, snake: KinematicSnake | None = None, steps: int = 512) -> dict:
    r"""The Stokes estimates of one cycle computed in ``sysplotter``'s convention.

    All integrals are over the region the gait encloses in ``sysplotter``'s plane of shapes,
    weighted by the gait's winding number there
    (:func:`geomech.locomotion.connection_fields.enclosed_integral`), as ``integrate_cBVI.m``
    weights ``iint DA`` by ``polysign``.

    Returns:
        dict of ``(x, y, theta)`` arrays ``"line_integral"`` (``int_0^T xi dt``),
        ``"height_integral"`` (``iint dA_h``), ``"total_lie_bracket_integral"``
        (``iint DA_h``, ``sysplotter``'s "cBVI"), ``"net"`` and ``"net_log"``
        (``log(g(0)^-1 g(T))``), and the float ``"signed_area"`` of the loop in that plane.
    """
    gait_h = hatton_circle_gait() if gait_h is None else gait_h
    snake = _snake(snake, "hatton_stokes")
    t, g, theta = hatton_motion(gait_h, snake, steps)
    xi = hatton_body_velocity(gait_h, t[:-1], snake)
    net_pose = g[0].inverse() @ g[-1]
    net = net_pose.xy_theta()
    net[2] = theta[-1] - theta[0]
    return {
        "signed_area": connection_fields.signed_area(gait_h),
        "line_integral": xi.mean(axis=0) * gait_h.period,   # periodic trapezoidal rule
        "height_integral": connection_fields.enclosed_integral(lambda a: hatton_height_functions(a, snake), gait_h),
        "total_lie_bracket_integral": connection_fields.enclosed_integral(
            lambda a: hatton_total_lie_bracket(a, snake), gait_h),
        "net": net,
        "net_log": net_pose.log(),
    }


def _cell(v, digits: int) -> str:
    r = round(float(v), digits)
    return f"{0.0 if r == 0 else r:.{digits}f}"


def stokes_table(book: connection_fields.StokesComparison, hatton: dict, digits: int = 4) -> str:
    r"""A Markdown table of the estimates in both conventions, one pair of rows per quantity.

    Args:
        book: :func:`geomech.locomotion.connection_fields.stokes_comparison` of the book's gait.
        hatton: :func:`hatton_stokes` of the same gait in ``sysplotter``'s angles.
        digits: decimals shown.

    Returns:
        Markdown text.
    """
    require_instance(book, connection_fields.StokesComparison, "book", where="stokes_table")
    rows = ["| quantity | convention | $x$ | $y$ | $\\theta$ |", "|:--|:--|--:|--:|--:|"]
    names = (
        ("line_integral", "line integral $\\int_0^T \\xi\\,dt$"),
        ("height_integral", "area integral of the height functions"),
        ("total_lie_bracket_integral", "area integral of the total Lie bracket"),
        ("net", "exact net displacement"),
    )
    for attr, text in names:
        for label, values in (("book", getattr(book, attr)), ("sysplotter", hatton[attr])):
            rows.append(f"| {text} | {label} | " + " | ".join(_cell(v, digits) for v in values) + " |")
    return "\n".join(rows)
