r"""The local connection in another body frame (Hatton and Choset's coordinate choice).

The connection ``A`` of :class:`~geomech.locomotion.snake.KinematicSnake` gives the body
velocity of the body link's frame ``g_b``. Any other frame rigidly fixed to the snake for
each shape, ``g_new = g_b beta(alpha)`` with ``beta(alpha)`` its pose relative to ``g_b``, is
as good a position for the snake; it moves with

    g_new^-1 g_new_dot = beta^-1 (g_b^-1 g_b_dot) beta + beta^-1 d beta/dt,

    xi_new = Ad_{beta^-1} xi + sum_i vee(beta^-1 d beta/d alpha_i) alpha_dot_i,

so its connection (``xi_new = A_new alpha_dot``) is

    A_new(alpha) = Ad_{beta(alpha)^-1} A(alpha) + J_beta(alpha),

where column ``i`` of ``J_beta`` is ``vee(beta^-1 d beta/d alpha_i)``, the body-frame
derivative of ``beta``. The world motion is the same (only the point that is tracked
changes); the height functions and the Stokes estimate of the net motion are not, which is
why the choice matters (Hatton and Choset 2011). :func:`centroid_frame` is the frame at the
links' centre of mass (links of uniform density) with their mean heading;
:func:`minimum_perturbation_frame` the frame that makes ``A_new`` as small as possible over a
square of shapes (Hatton and Choset's minimum perturbation coordinates).
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.polynomial import legendre

from geomech.validation import (as_array, callback_result, positive_integer, positive_number, require_callable,
                               require_instance, step_size)
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2

__all__ = ["centroid_frame", "connection_in_frame", "frame_velocity", "PolynomialFrame",
           "minimum_perturbation_frame"]


def centroid_frame(snake: KinematicSnake, alpha) -> SE2:
    r"""The centre-of-mass, mean-heading frame ``beta(alpha)``, relative to the body frame.

    Position ``sum_i L_i p_i / sum_i L_i`` and heading ``sum_i L_i theta_i / sum_i L_i`` of the
    link centres ``(p_i, theta_i)`` = :meth:`~geomech.locomotion.snake.KinematicSnake.relative_link_poses` (links of
    uniform density). For the paper's snake the heading is ``(alpha_1 - alpha_2) / 3``.

    Args:
        snake: the snake.
        alpha: joint angles, shape ``(..., N - 1)``.

    Returns:
        ``SE2`` of batch shape ``(...)``.

    Example:
        >>> beta = centroid_frame(KinematicSnake.paper(), [0.3, -0.3])
        >>> np.round(beta.xy_theta(), 12) + 0.0          # centred here; heading (0.3 + 0.3) / 3
        array([0. , 0. , 0.2])
    """
    require_instance(snake, KinematicSnake, "snake", where="centroid_frame")
    links = snake.relative_link_poses(alpha)
    weights = snake.link_lengths / snake.link_lengths.sum()
    xy = np.einsum("...ij,i->...j", links.translation(), weights)
    theta = np.unwrap(links.rotation_angle(), axis=-1) @ weights
    return SE2.from_xy_theta(xy[..., 0], xy[..., 1], theta)


def _frame_and_jacobian(beta, a, h, where):
    """``beta(a)`` (checked) and ``J_beta(a)`` ``(..., 3, n)`` by central differences of step ``h``."""
    def frame(shape):
        value = beta(shape)
        require_instance(value, SE2, "the value returned by callback 'beta'", where=where)
        callback_result(value.parameters, "beta", (4,), where=where)
        if value.batch_shape != shape.shape[:-1]:
            raise ValueError(f"{where}: callback 'beta' must return an SE2 of batch shape "
                             f"{shape.shape[:-1]}, got {value.batch_shape}")
        return value

    b = frame(a)
    steps = h * np.eye(a.shape[-1])
    columns = [(b.between(frame(a + e)).log() - b.between(frame(a - e)).log()) / (2 * h) for e in steps]
    return b, np.stack(columns, axis=-1)


def connection_in_frame(snake: KinematicSnake, alpha, beta, step: float = 1e-6, singular: str = "raise") -> np.ndarray:
    r"""The connection ``A_new = Ad_{beta^-1} A + J_beta`` of the frame ``g_b beta(alpha)``.

    ``J_beta`` (see the module docstring) by central differences of ``log(beta(alpha)^-1
    beta(alpha +- step e_i)) / (2 step)``, an error of order ``step^2``.

    Args:
        snake: a snake with a connection.
        alpha: joint angles, shape ``(..., N - 1)``.
        beta: ``beta(alpha) -> SE2`` of batch shape ``alpha.shape[:-1]``, the new frame in the
            body frame (e.g. ``lambda a: centroid_frame(snake, a)``).
        step: the finite-difference step, radians.
        singular: ``"raise"`` or ``"nan"`` on the singular set (as ``KinematicSnake.connection``).

    Returns:
        ``(..., 3, N - 1)``, the connection of the new frame.

    Example:
        >>> snake = KinematicSnake.paper()
        >>> A_new = connection_in_frame(snake, [0.5, 0.1], lambda a: centroid_frame(snake, a))
        >>> A_new.shape
        (3, 2)
    """
    where = "connection_in_frame"
    require_instance(snake, KinematicSnake, "snake", where=where)
    require_callable(beta, "beta", where=where)
    a = as_array(alpha, "alpha", (snake.n_joints,), where=where)
    b, J = _frame_and_jacobian(beta, a, step_size(step, "step", scale=a, where=where), where)
    return b.inverse().adjoint() @ snake.connection(a, singular=singular) + J


def frame_velocity(xi, alpha, alpha_dot, beta, step: float = 1e-6) -> np.ndarray:
    r"""The body velocity ``Ad_{beta^-1} xi + J_beta alpha_dot`` of the frame ``g_b beta(alpha)``.

    The change of frame of :func:`connection_in_frame` applied to body-link velocities ``xi``
    (e.g. ``Trajectory.xi``, whose removable singularities on ``D = 0`` are resolved).

    Args:
        xi: body velocities of the body link ``(..., 3)``.
        alpha, alpha_dot: shapes and their rates ``(..., N - 1)``.
        beta: the frame, as in :func:`connection_in_frame`.
        step: the finite-difference step of ``J_beta``.

    Returns:
        ``(..., 3)``.

    Example:
        >>> offset = lambda a: SE2.from_xy_theta(np.ones(a.shape[:-1]), 0.0, 0.0)   # 1 ahead
        >>> np.round(frame_velocity([1.0, 0.0, 0.5], [0.0, 0.0], [0.0, 0.0], offset), 12)
        array([1. , 0.5, 0.5])
    """
    where = "frame_velocity"
    require_callable(beta, "beta", where=where)
    a = as_array(alpha, "alpha", where=where)
    if a.ndim == 0:
        raise ValueError(f"{where}: argument 'alpha' must have shape (..., N - 1), got a number")
    ad = as_array(alpha_dot, "alpha_dot", a.shape[-1:], where=where)
    v = as_array(xi, "xi", (3,), where=where)
    b, J = _frame_and_jacobian(beta, a, step_size(step, "step", scale=a, where=where), where)
    return np.einsum("...ij,...j->...i", b.inverse().adjoint(), v) + np.einsum("...ij,...j->...i", J, ad)


@dataclasses.dataclass(frozen=True)
class PolynomialFrame:
    r"""A body frame ``beta(alpha) = T(x, y) R(theta)`` with polynomial coordinates on a square of shapes.

    Each of ``x, y, theta`` is a tensor Legendre series ``sum_ij c_ij P_i(u_1) P_j(u_2)`` in
    ``u = (alpha - center) / half_width`` (``[-1, 1]^2`` on the square), and ``frame(alpha)``
    is ``SE2.from_xy_theta(x, y, theta)`` (translate, then rotate) of batch shape
    ``alpha.shape[:-1]``; meant for shapes in the square (outside, the series extrapolate).

    Attributes:
        center: ``(2,)``; half_width: radians; coefficients: ``(3, d + 1, d + 1)``, for ``x, y, theta``.
    """

    center: np.ndarray
    half_width: float
    coefficients: np.ndarray

    def __call__(self, alpha) -> SE2:
        u = (as_array(alpha, "alpha", (2,), where="PolynomialFrame") - self.center) / self.half_width
        return SE2.from_xy_theta(*(legendre.legval2d(u[..., 0], u[..., 1], c) for c in self.coefficients))


def minimum_perturbation_frame(snake: KinematicSnake, center, half_width: float, degree: int = 8) -> PolynomialFrame:
    r"""Hatton and Choset's minimum perturbation coordinates on the square ``center + [-h, h]^2``.

    For ``beta = T(r) R(theta)`` the new connection is ``A_new = (R(theta)^T (A_xy + grad r +
    A_theta J r), A_theta + grad theta)`` (``J`` the rotation by ``pi / 2``; ``grad r`` the
    ``2 x 2`` Jacobian), so ``iint |A_new|^2`` splits into a rotation and a translation part,
    minimised one after the other as ``sysplotter``'s ``optimize_coordinate_choice.m`` does
    (``helmholtz.m``, then ``ref_point_optimizer.m`` with the cross term):

    1. ``theta`` minimises ``iint |A_theta + grad theta|^2``: the Poisson problem
       ``Laplacian theta = -div A_theta``, natural (Neumann) boundary condition
       ``n . (grad theta + A_theta) = 0``, free constant fixed by ``theta(center) = 0``;
    2. ``r`` minimises ``iint |A_xy + grad r + A_theta J r|^2`` (no free constant unless ``A_theta = 0``).

    Discretisation (Ritz): ``x, y, theta`` are tensor Legendre polynomials of ``degree`` in each
    variable (:class:`PolynomialFrame`), the integrals Gauss-Legendre sums on the
    ``(2 degree + 4)^2`` nodes of the square, each step one weighted linear least-squares
    problem (``numpy.linalg.lstsq``). No boundary condition is imposed: Neumann's is the
    natural one of the minimisation. Unweighted, so the square must avoid the singular set
    (``sysplotter`` instead down-weights the shapes near it).

    Args:
        snake: a three-link snake.
        center: the square's centre ``(2,)``.
        half_width: its half-width ``h``, radians.
        degree: the polynomial degree ``>= 1`` in each variable.

    Returns:
        a :class:`PolynomialFrame` (a ``beta`` for :func:`connection_in_frame`).

    Raises:
        ValueError: if the square reaches the singular set ``D = 0``.

    Example:
        >>> frame = minimum_perturbation_frame(KinematicSnake.paper(), [0.7, -0.7], 0.5, degree=4)
        >>> round(float(frame([0.7, -0.7]).rotation_angle()), 12) + 0.0
        0.0
    """
    where = "minimum_perturbation_frame"
    require_instance(snake, KinematicSnake, "snake", where=where)
    c = as_array(center, "center", (2,), where=where).reshape(2)
    h = positive_number(half_width, "half_width", where=where)
    d = positive_integer(degree, "degree", minimum=1, where=where)
    edge = c + h * np.stack(np.meshgrid(*2 * [np.linspace(-1.0, 1.0, 4 * d + 9)]), axis=-1)
    det = snake.constraint_determinant(edge) if snake.n_joints == 2 else np.zeros(1)
    if not (np.all(det > 0) or np.all(det < 0)):
        raise ValueError(f"{where}: the square {c.tolist()} +- {h!r} must hold shapes of a three-link snake "
                         "on one side of the singular set D = 0")
    u, w = legendre.leggauss(2 * d + 4)
    u1, u2 = (x.ravel() for x in np.meshgrid(u, u))
    A = snake.connection(c + h * np.stack([u1, u2], axis=-1))  # (Q, 3, 2)
    V = legendre.legvander2d(u1, u2, [d, d])  # (Q, (d + 1)^2), column i (d + 1) + j: P_i(u_1) P_j(u_2)
    D = np.stack([np.r_[legendre.legder(e), 0.0] for e in np.eye(d + 1)], axis=1)  # P_k' = sum_m D[m, k] P_m
    G1, G2 = V @ np.kron(D, np.eye(d + 1)) / h, V @ np.kron(np.eye(d + 1), D) / h
    At1, At2 = A[:, 2, :1] * V, A[:, 2, 1:] * V

    def least_squares(M, rows):  # minimise sum_q w_q |M c + b|^2
        sw = np.tile(np.sqrt(np.outer(w, w)).ravel(), M.shape[0] // V.shape[0])
        return np.linalg.lstsq(M * sw[:, None], -np.concatenate(rows) * sw, rcond=None)[0]

    theta = np.r_[0.0, least_squares(np.concatenate([G1, G2])[:, 1:], [A[:, 2, 0], A[:, 2, 1]])]
    theta[0] = -legendre.legval2d(0.0, 0.0, theta.reshape(d + 1, d + 1))
    r = least_squares(np.block([[G1, -At1], [G2, -At2], [At1, G1], [At2, G2]]),
                      [A[:, 0, 0], A[:, 0, 1], A[:, 1, 0], A[:, 1, 1]])
    return PolynomialFrame(c, h, np.stack([r[:V.shape[1]], r[V.shape[1]:], theta]).reshape(3, d + 1, d + 1))
