"""Wheel-axle geometry of the kinematic snake (``geomech_book.demos.snake_geometry``) against the model."""

from __future__ import annotations

import doctest

import numpy as np
import pytest

from geomech import SE2, KinematicSnake
from geomech_book.demos import snake_geometry

RTOL = ATOL = 1e-10


def _random_shapes(rng, n_joints, n=20, bound=2.5):
    return rng.uniform(-bound, bound, size=(n, n_joints))


SNAKES = {
    "paper": KinematicSnake.paper(),
    "paper_L2": KinematicSnake.paper(2.0),
    "unequal3": KinematicSnake([1.3, 0.8, 1.1]),
    "five_links_three_wheels": KinematicSnake([1.0, 0.8, 1.2, 0.7, 0.9], wheels=(1, 3, 5)),
}


@pytest.mark.parametrize("name", sorted(SNAKES))
def test_axle_line_determinant_is_the_constraint_determinant(name, rng):
    snake = SNAKES[name]
    alpha = _random_shapes(rng, snake.n_joints)
    np.testing.assert_allclose(snake_geometry.axle_line_determinant(snake, alpha), snake.constraint_determinant(alpha),
                               rtol=RTOL, atol=ATOL)


def test_axles_meet_in_one_point_exactly_on_the_diagonal(rng):
    snake = KinematicSnake.paper()
    for a in rng.uniform(-2.5, 2.5, 10):
        pts = snake_geometry.axle_intersections(snake, [a, a])
        if abs(a) < 1e-6:
            continue
        np.testing.assert_allclose(pts[(1, 2)], pts[(1, 3)], atol=1e-9)
        np.testing.assert_allclose(pts[(1, 2)], pts[(2, 3)], atol=1e-9)
        # ... which is the centre of the circular arc through the joints and the tips
        fr = snake.frames([a, a])
        centre = snake_geometry.circumcentre(fr["h1"].translation(), fr["f1"].translation(), fr["f2"].translation())
        np.testing.assert_allclose(pts[(1, 2)], centre, atol=1e-9)
        np.testing.assert_allclose(np.linalg.norm(fr["f3"].translation() - centre),
                                   np.linalg.norm(fr["h1"].translation() - centre), rtol=1e-10)
    # off the diagonal the three points differ
    pts = snake_geometry.axle_intersections(snake, [1.0, 0.5])
    assert np.linalg.norm(pts[(1, 2)] - pts[(2, 3)]) > 0.5


def test_straight_snake_has_parallel_axles():
    pts = snake_geometry.axle_intersections(KinematicSnake.paper(), [0.0, 0.0])
    assert all(np.all(np.isnan(p)) for p in pts.values())
    xi = snake_geometry.frozen_shape_motion(KinematicSnake.paper(), [0.0, 0.0])
    np.testing.assert_allclose(xi, [1.0, 0.0, 0.0], atol=1e-12)  # a translation along the snake


def test_axle_lines_in_world_coordinates(rng):
    snake = KinematicSnake.paper()
    g = SE2.from_xy_theta(0.4, -1.1, 0.7)
    alpha = rng.uniform(-2, 2, 2)
    p_w, d_w = snake_geometry.axle_lines(snake, alpha, g)
    p_b, d_b = snake_geometry.axle_lines(snake, alpha)
    np.testing.assert_allclose(p_w, g @ p_b, atol=ATOL)
    R = g.as_matrix()[:2, :2]
    np.testing.assert_allclose(d_w, d_b @ R.T, atol=ATOL)
    fr = snake.frames(alpha, g)
    for k, i in enumerate(snake.wheels):
        np.testing.assert_allclose(p_w[k], fr[f"g{i}"].translation(), atol=ATOL)
        np.testing.assert_allclose(d_w[k], fr[f"g{i}"].as_matrix()[:2, 1], atol=ATOL)


@pytest.mark.parametrize("a", [0.3, 0.75, -1.4, 2.2])
def test_frozen_shape_motion_is_a_rotation_about_the_meeting_point(a):
    snake = KinematicSnake.paper()
    xi = snake_geometry.frozen_shape_motion(snake, [a, a])
    np.testing.assert_allclose(snake.pfaffian([a, a])[:, :3] @ xi, 0.0, atol=1e-12)
    assert abs(np.linalg.norm(xi) - 1) < 1e-12 and xi[2] > 0
    np.testing.assert_allclose(snake_geometry.frozen_shape_centre(snake, [a, a]),
                               snake_geometry.axle_intersections(snake, [a, a])[(1, 3)], atol=1e-9)
    v = snake_geometry.wheel_velocities(snake, [a, a], xi, [0.0, 0.0])
    np.testing.assert_allclose(v["lateral"], 0.0, atol=1e-12)


def test_frozen_shape_motion_refuses_regular_shapes():
    with pytest.raises(ValueError, match="'alpha'.*not on the singular set"):
        snake_geometry.frozen_shape_motion(KinematicSnake.paper(), [0.5, -0.2])
    with pytest.raises(ValueError, match="exactly three wheels"):
        snake_geometry.frozen_shape_motion(KinematicSnake([1, 1, 1, 1]), [0.1, 0.1, 0.1])


def test_frozen_shape_centre_is_the_instantaneous_centre_at_the_body_pose():
    snake = KinematicSnake.paper()
    g = SE2.from_xy_theta(1.0, 2.0, 0.3)
    c_body = snake_geometry.frozen_shape_centre(snake, [0.7, 0.7])
    np.testing.assert_allclose(snake_geometry.frozen_shape_centre(snake, [0.7, 0.7], g), g @ c_body, atol=ATOL)
    xi = snake_geometry.frozen_shape_motion(snake, [0.7, 0.7])
    # the body point at the centre does not move: (vx - w p_y, vy + w p_x) = 0
    np.testing.assert_allclose([xi[0] - xi[2] * c_body[1], xi[1] + xi[2] * c_body[0]], 0.0, atol=1e-12)
    assert snake_geometry.frozen_shape_centre(snake, [0.0, 0.0]) is None   # straight: a translation
    with pytest.raises(TypeError, match="'g_body'"):
        snake_geometry.frozen_shape_centre(snake, [0.7, 0.7], (1, 2, 3))


@pytest.mark.parametrize("name", sorted(SNAKES))
def test_wheel_velocities_lie_along_the_links_and_match_finite_differences(name, rng):
    snake = SNAKES[name]
    alpha = rng.uniform(-1.5, 1.5, snake.n_joints)
    while abs(snake.constraint_determinant(alpha)) < 0.05:
        alpha = rng.uniform(-1.5, 1.5, snake.n_joints)
    alpha_dot = rng.normal(size=snake.n_joints)
    xi = snake.body_velocity(alpha, alpha_dot)
    g = SE2.from_xy_theta(0.3, -0.2, 1.1)
    v = snake_geometry.wheel_velocities(snake, alpha, xi, alpha_dot, g)
    np.testing.assert_allclose(v["lateral"], 0.0, atol=1e-10)
    fr = snake.frames(alpha, g)
    for k, i in enumerate(snake.wheels):
        x_axis = fr[f"g{i}"].as_matrix()[:2, 0]
        np.testing.assert_allclose(v["world"][k], v["longitudinal"][k] * x_axis, atol=1e-10)
    # finite differences of the wheel centres along the motion g(t) = g exp(t xi), alpha + t alpha_dot
    eps = 1e-6
    ahead = snake.link_poses(alpha + eps * alpha_dot, g @ SE2.exp(eps * xi)).translation()
    behind = snake.link_poses(alpha - eps * alpha_dot, g @ SE2.exp(-eps * xi)).translation()
    fd = (ahead - behind)[[w - 1 for w in snake.wheels]] / (2 * eps)
    np.testing.assert_allclose(v["world"], fd, atol=1e-8)


@pytest.mark.parametrize("name", sorted(SNAKES) + ["five_links_all_wheels", "body_link_1"])
def test_jacobians_equal_finite_differences_of_link_poses(name, rng):
    snake = SNAKES.get(name) or (
        KinematicSnake([1.0, 0.8, 1.2, 0.7, 0.9]) if name == "five_links_all_wheels"
        else KinematicSnake([1.0, 0.6, 1.4, 0.9], body_link=1)
    )
    for alpha in _random_shapes(rng, snake.n_joints, n=4):
        np.testing.assert_allclose(snake_geometry.body_jacobians_by_finite_differences(snake, alpha),
                                   snake.body_jacobians(alpha), atol=1e-8)


def test_bad_input_names_the_argument():
    snake = KinematicSnake.paper()
    with pytest.raises(TypeError, match="'snake'"):
        snake_geometry.axle_lines("snake", [0, 0])
    with pytest.raises(ValueError, match="'alpha'"):
        snake_geometry.axle_lines(snake, [0.0, 0.0, 0.0])
    with pytest.raises(TypeError, match="'g_body'"):
        snake_geometry.axle_lines(snake, [0, 0], g_body=(1, 2, 3))
    with pytest.raises(ValueError, match="'d1' and 'd2'"):
        snake_geometry.line_intersection([0, 0], [0, 0], [1, 1], [0, 1])
    with pytest.raises(ValueError, match="'p3'"):
        snake_geometry.circumcentre([0, 0], [1, 0], [1, 2, 3])
    with pytest.raises(ValueError, match="'eps'"):
        snake_geometry.body_jacobians_by_finite_differences(snake, [0, 0], eps=0)
    with pytest.raises(ValueError, match="'alpha'"):
        snake_geometry.body_jacobians_by_finite_differences(snake, [[0, 0]])
    with pytest.raises(ValueError, match="exactly three wheels"):
        snake_geometry.axle_line_determinant(KinematicSnake([1, 1, 1, 1]), [0, 0, 0])


def test_parallel_lines_and_collinear_points_give_nan():
    assert np.all(np.isnan(snake_geometry.line_intersection([0, 0], [1, 1], [0, 1], [2, 2])))
    assert np.all(np.isnan(snake_geometry.circumcentre([0, 0], [1, 1], [2, 2])))


def test_doctests():
    failures, _ = doctest.testmod(snake_geometry, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0
