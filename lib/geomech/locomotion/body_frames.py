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
links' centre of mass (links of uniform density) with their mean heading.
"""

from __future__ import annotations

import numpy as np

from geomech._validate import as_array, callback_result, require_callable, require_instance, step_size
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2

__all__ = ["centroid_frame", "connection_in_frame"]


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


def connection_in_frame(snake: KinematicSnake, alpha, beta, step: float = 1e-6) -> np.ndarray:
    r"""The connection ``A_new = Ad_{beta^-1} A + J_beta`` of the frame ``g_b beta(alpha)``.

    ``J_beta`` (see the module docstring) by central differences of ``log(beta(alpha)^-1
    beta(alpha +- step e_i)) / (2 step)``, an error of order ``step^2``.

    Args:
        snake: a snake with a connection.
        alpha: joint angles, shape ``(..., N - 1)``.
        beta: ``beta(alpha) -> SE2`` of batch shape ``alpha.shape[:-1]``, the new frame in the
            body frame (e.g. ``lambda a: centroid_frame(snake, a)``).
        step: the finite-difference step, radians.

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
    h = step_size(step, "step", scale=a, where=where)

    def frame(shape):
        value = beta(shape)
        require_instance(value, SE2, "the value returned by callback 'beta'", where=where)
        callback_result(value.parameters, "beta", (4,), where=where)
        if value.batch_shape != shape.shape[:-1]:
            raise ValueError(f"{where}: callback 'beta' must return an SE2 of batch shape "
                             f"{shape.shape[:-1]}, got {value.batch_shape}")
        return value

    b = frame(a)
    columns = []
    for i in range(snake.n_joints):
        e = h * np.eye(snake.n_joints)[i]
        columns.append((b.between(frame(a + e)).log() - b.between(frame(a - e)).log()) / (2 * h))
    return b.inverse().adjoint() @ snake.connection(a) + np.stack(columns, axis=-1)
