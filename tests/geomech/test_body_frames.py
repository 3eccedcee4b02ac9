"""The connection in another body frame: A_new = Ad_{beta^-1} A + J_beta (geomech.locomotion.body_frames)."""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech import SE2, KinematicSnake
from geomech.locomotion.body_frames import centroid_frame, connection_in_frame

SNAKES = {
    "paper": ([1.0, 1.0, 1.0], (1, 2, 3)),
    "four links": ([0.3, 0.25, 0.25, 0.2], (1, 3, 4)),
    "five links": ([0.2, 0.3, 0.25, 0.15, 0.1], (1, 3, 5)),
}


def _regular_shapes(snake, rng, n=6):
    shapes = []
    while len(shapes) < n:
        a = rng.uniform(-1.0, 1.0, snake.n_joints)
        if abs(snake.constraint_determinant(a)) > 0.05 * snake.length_scale:
            shapes.append(a)
    return np.array(shapes)


@pytest.mark.parametrize("name", SNAKES)
def test_a_link_frame_gives_the_connection_of_the_snake_with_that_body_link(name):
    """Re-derived directly: the same snake with another body link has its connection from its own constraints."""
    lengths, wheels = SNAKES[name]
    snake = KinematicSnake(lengths, wheels=wheels)
    shapes = _regular_shapes(snake, np.random.default_rng(3))
    for link in range(1, snake.n_links + 1):
        other = KinematicSnake(lengths, wheels=wheels, body_link=link)
        A_new = connection_in_frame(snake, shapes, lambda a: snake.relative_link_poses(a)[..., link - 1])
        np.testing.assert_allclose(A_new, other.connection(shapes), atol=1e-8)


def test_the_centroid_frame_of_the_paper_snake():
    snake = KinematicSnake.paper()
    alpha = np.array([[0.6, -0.2], [0.3, 0.3], [-0.5, 0.1]])
    beta = centroid_frame(snake, alpha)
    np.testing.assert_allclose(beta.rotation_angle(), (alpha[:, 0] - alpha[:, 1]) / 3, atol=1e-15)
    np.testing.assert_allclose(beta.translation(), snake.relative_link_poses(alpha).translation().mean(axis=-2),
                               atol=1e-15)


def test_the_new_frame_moves_with_the_transformed_connection_and_the_world_motion_is_the_same():
    """Along a simulated motion, g_new(t) = g(t) beta(alpha(t)) has body velocity A_new alpha_dot."""
    snake = KinematicSnake.paper()
    gait = geomech.EllipseGait([0.5, -0.5], [0.3, 0.2], tilt=np.pi / 4, clockwise=True)
    trajectory = snake.simulate(gait, steps_per_period=2048)
    g_new = trajectory.g @ centroid_frame(snake, trajectory.alpha)
    k, dt = np.arange(200, 1800, 97), trajectory.t[1] - trajectory.t[0]
    xi_new = (g_new[k].between(g_new[k + 1]).log() - g_new[k].between(g_new[k - 1]).log()) / (2 * dt)
    A_new = connection_in_frame(snake, trajectory.alpha[k], lambda a: centroid_frame(snake, a))
    np.testing.assert_allclose(xi_new, np.einsum("kij,kj->ki", A_new, trajectory.alpha_dot[k]), atol=1e-6)
    # the frame is fixed to the snake: the middle link seen from it is beta^-1, whatever the motion
    np.testing.assert_allclose((g_new.inverse() @ trajectory.g).xy_theta(),
                               centroid_frame(snake, trajectory.alpha).inverse().xy_theta(), atol=1e-12)


@pytest.mark.parametrize("beta, error, match", [
    ("not callable", TypeError, "'beta' must be callable"),
    (lambda a: np.zeros(3), TypeError, "callback 'beta'"),
    (lambda a: SE2.identity(), ValueError, "batch shape"),
    (lambda a: SE2.from_xy_theta(np.nan, 0.0, 0.0), ValueError, "NaN"),
])
def test_a_bad_frame_callback_is_refused_naming_it(beta, error, match):
    snake = KinematicSnake.paper()
    with pytest.raises(error, match=match):
        connection_in_frame(snake, [[0.5, 0.1]], beta)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"step": 0.0}, ValueError, "'step'"),
    ({"alpha": [0.1, 0.2, 0.3]}, ValueError, "'alpha'"),
    ({"snake": "snake"}, TypeError, "'snake'"),
])
def test_bad_arguments_are_refused_naming_them(kwargs, error, match):
    snake = KinematicSnake.paper()
    args = {"snake": snake, "alpha": [0.5, 0.1], "beta": lambda a: centroid_frame(snake, a), **kwargs}
    with pytest.raises(error, match=match):
        connection_in_frame(**args)
