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


# ---------------------------------------------------------------------- minimum perturbation coordinates
from numpy.polynomial import legendre  # noqa: E402

from geomech.locomotion import connection_fields  # noqa: E402
from geomech.locomotion.body_frames import PolynomialFrame, frame_velocity, minimum_perturbation_frame  # noqa: E402

CENTER, HALF_WIDTH = np.array([0.8, -0.8]), 0.6  # the square [0.2, 1.4] x [-1.4, -0.2], clear of D = 0


@pytest.fixture(scope="module")
def paper_frames():
    snake = KinematicSnake.paper()
    return snake, {
        "middle link": lambda a: SE2.identity(a.shape[:-1]),
        "centroid": lambda a: centroid_frame(snake, a),
        "minimum perturbation": minimum_perturbation_frame(snake, CENTER, HALF_WIDTH, degree=6),
    }


def _square_quadrature(n=20):
    u, w = legendre.leggauss(n)
    return CENTER + HALF_WIDTH * np.stack(np.meshgrid(u, u), axis=-1), HALF_WIDTH**2 * np.outer(w, w)


def _random_polynomial_frame(rng, degree=3, size=0.3):
    return PolynomialFrame(CENTER, HALF_WIDTH, size * rng.standard_normal((3, degree + 1, degree + 1)))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_transformed_connection_satisfies_the_wheel_constraints_mapped_back(seed):
    """xi_new = A_new alpha_dot seen from the body link, Ad_beta (xi_new - J_beta alpha_dot), has no lateral slip."""
    snake, rng = KinematicSnake.paper(), np.random.default_rng(seed)
    beta = _random_polynomial_frame(rng)
    alpha = CENTER + rng.uniform(-0.5, 0.5, (5, 2))
    alpha_dot = rng.standard_normal((5, 2))
    xi_new = np.einsum("kij,kj->ki", connection_in_frame(snake, alpha, beta), alpha_dot)
    J_times_rate = frame_velocity(np.zeros((5, 3)), alpha, alpha_dot, beta)
    xi_body = np.einsum("kij,kj->ki", beta(alpha).adjoint(), xi_new - J_times_rate)
    residual = np.einsum("kwj,kj->kw", snake.pfaffian(alpha), np.concatenate([xi_body, alpha_dot], axis=-1))
    np.testing.assert_allclose(residual, 0.0, atol=1e-8)
    np.testing.assert_allclose(frame_velocity(snake.body_velocity(alpha, alpha_dot), alpha, alpha_dot, beta),
                               xi_new, atol=1e-9)


@pytest.mark.parametrize("seed", [0, 1])
def test_the_connection_of_a_translated_then_rotated_frame_has_the_closed_form_the_solver_minimises(seed):
    """beta = T(r) R(theta): A_new = (R(theta)^T (A_xy + grad r + A_theta J r), A_theta + grad theta)."""
    snake, rng = KinematicSnake.paper(), np.random.default_rng(seed)
    beta = _random_polynomial_frame(rng)
    alpha = CENTER + rng.uniform(-0.5, 0.5, (4, 2))
    h = 1e-5
    grad = np.stack([(beta(alpha + e).xy_theta() - beta(alpha - e).xy_theta()) / (2 * h)
                     for e in h * np.eye(2)], axis=-1)  # (4, 3, 2): d(x, y, theta) / d alpha_j
    r, theta = beta(alpha).translation(), beta(alpha).rotation_angle()
    A = snake.connection(alpha)
    xy = A[:, :2] + grad[:, :2] + A[:, 2:] * np.stack([-r[:, 1], r[:, 0]], axis=-1)[..., None]
    c, s = np.cos(theta)[:, None], np.sin(theta)[:, None]
    expected = np.stack([c * xy[:, 0] + s * xy[:, 1], -s * xy[:, 0] + c * xy[:, 1], A[:, 2] + grad[:, 2]], axis=1)
    np.testing.assert_allclose(connection_in_frame(snake, alpha, beta), expected, atol=1e-8)


@pytest.mark.parametrize("name", ["middle link", "centroid", "minimum perturbation"])
def test_every_frame_gives_the_same_world_motion_with_its_own_connection(paper_frames, name):
    snake, frames = paper_frames
    beta = frames[name]
    gait = geomech.EllipseGait(CENTER + [0.1, -0.05], [0.35, 0.2], tilt=0.4)
    trajectory = snake.simulate(gait, steps_per_period=1024)
    g_new = trajectory.g @ beta(trajectory.alpha)
    k, dt = np.arange(100, 900, 61), trajectory.t[1] - trajectory.t[0]
    xi_new = (g_new[k].between(g_new[k + 1]).log() - g_new[k].between(g_new[k - 1]).log()) / (2 * dt)
    A_new = connection_in_frame(snake, trajectory.alpha[k], beta)
    np.testing.assert_allclose(xi_new, np.einsum("kij,kj->ki", A_new, trajectory.alpha_dot[k]), atol=1e-5)
    comparison = connection_fields.stokes_comparison(snake, gait, steps_per_period=256, frame=beta)
    net = g_new[0].inverse() @ g_new[1024]
    np.testing.assert_allclose(comparison.net_log, net.log(), atol=1e-6)  # 256 vs 1024 steps


def _mean_square(snake, beta, f=None):
    alpha, w = _square_quadrature()
    values = connection_in_frame(snake, alpha, beta) if f is None else f(alpha)
    return np.tensordot(w, values**2, axes=([0, 1], [0, 1])) / w.sum()


def test_the_minimum_perturbation_frame_has_the_smallest_connection_and_lie_bracket_term(paper_frames):
    snake, frames = paper_frames
    norms = {n: _mean_square(snake, b).sum() for n, b in frames.items()}
    brackets = {n: _mean_square(snake, b, lambda a: connection_fields.lie_bracket_term(snake, a, b)).sum()
                for n, b in frames.items()}
    for other in ("middle link", "centroid"):
        assert norms["minimum perturbation"] < 0.2 * norms[other]
        assert brackets["minimum perturbation"] < 0.2 * brackets[other]


def test_the_minimum_perturbation_frame_is_a_stationary_point_and_a_minimum(paper_frames):
    """Along any change of its coefficients iint |A_new|^2 (by connection_in_frame) has zero slope, positive curvature."""
    snake, frames = paper_frames
    best = frames["minimum perturbation"]
    rng, eps = np.random.default_rng(5), 1e-3
    for _ in range(3):
        direction = rng.standard_normal(best.coefficients.shape)
        direction /= np.linalg.norm(direction)
        cost = [_mean_square(snake, PolynomialFrame(CENTER, HALF_WIDTH, best.coefficients + s * direction)).sum()
                for s in (-eps, 0.0, eps)]
        assert abs(cost[2] - cost[0]) / (2 * eps) < 1e-7
        assert (cost[2] + cost[0] - 2 * cost[1]) / eps**2 > 1.0


def test_the_rotation_solves_the_poisson_problem_with_its_natural_boundary_condition(paper_frames):
    """Weak form: iint (A_theta + grad theta) . grad phi = 0 for every phi (Laplacian theta = -div A_theta,
    n . (grad theta + A_theta) = 0 on the boundary); checked also pointwise at the interior and the edges."""
    snake, frames = paper_frames
    beta = minimum_perturbation_frame(snake, CENTER, HALF_WIDTH, degree=10)
    theta_row = lambda a: connection_in_frame(snake, a, beta, step=1e-4)[..., 2, :]  # noqa: E731
    alpha, w = _square_quadrature(24)
    u = (alpha - CENTER) / HALF_WIDTH
    u1, u2 = u[..., 0], u[..., 1]
    for grad_phi in ([np.ones_like(u1), 0 * u1], [u2, u1], [3 * u1**2, 2 * u2]):  # phi = u1, u1 u2, u1^3 + u2^2
        assert abs(np.sum(w * np.einsum("...j,...j", theta_row(alpha), np.stack(grad_phi, -1)))) < 1e-8
    assert abs(float(beta(CENTER).rotation_angle())) < 1e-14
    s = np.linspace(-0.9, 0.9, 7)
    edges = {"right": (np.stack([np.ones(7), s], -1), 0), "top": (np.stack([s, np.ones(7)], -1), 1)}
    scale = np.abs(snake.connection(CENTER + HALF_WIDTH * np.stack([s, s], -1))[..., 2, :]).max()
    for points, normal in edges.values():
        assert np.abs(theta_row(CENTER + HALF_WIDTH * points)[:, normal]).max() < 1e-2 * scale
    h = 1e-3
    div = sum((theta_row(CENTER + e)[j] - theta_row(CENTER - e)[j]) / (2 * h) for j, e in enumerate(h * np.eye(2)))
    assert abs(div) < 1e-3 * scale


def test_the_solution_converges_with_the_degree():
    snake = KinematicSnake.paper()
    alpha = CENTER + np.random.default_rng(0).uniform(-0.6, 0.6, (20, 2))
    coarse, medium, fine = (minimum_perturbation_frame(snake, CENTER, HALF_WIDTH, degree=d)(alpha).xy_theta()
                            for d in (4, 8, 12))
    assert np.abs(coarse - fine).max() < 2e-3 and np.abs(medium - fine).max() < 0.1 * np.abs(coarse - fine).max()


@pytest.mark.parametrize("radius", [0.1, 0.3, 0.5])
def test_the_stokes_estimate_is_closest_to_the_net_motion_in_the_minimum_perturbation_frame(paper_frames, radius):
    snake, frames = paper_frames
    gait = geomech.EllipseGait(CENTER, [radius, 0.8 * radius], tilt=0.3)
    errors = {}
    for name, beta in frames.items():
        c = connection_fields.stokes_comparison(snake, gait, steps_per_period=256, n_t=128, n_r=16, frame=beta)
        np.testing.assert_allclose(c.height_integral, c.line_integral, atol=1e-8)  # Stokes, in every frame
        errors[name] = np.linalg.norm(c.height_integral - c.net_log)
    assert errors["minimum perturbation"] < 0.25 * min(errors["middle link"], errors["centroid"])


def test_the_identity_frame_is_the_body_link_frame():
    """One code path: frame = identity gives the body link's numbers."""
    snake = KinematicSnake.paper()
    gait = geomech.EllipseGait(CENTER, [0.3, 0.2])
    identity = lambda a: SE2.identity(a.shape[:-1])  # noqa: E731
    a, b = (connection_fields.stokes_comparison(snake, gait, steps_per_period=128, n_t=64, n_r=8, frame=f)
            for f in (None, identity))
    for field in ("line_integral", "height_integral", "total_lie_bracket_integral", "magnus2", "net", "net_log"):
        np.testing.assert_allclose(getattr(a, field), getattr(b, field), atol=1e-9)


def test_the_paper_gait_crosses_the_singular_set_in_every_frame(paper_frames):
    snake, frames = paper_frames
    c = connection_fields.stokes_comparison(snake, geomech.paper_gait(), steps_per_period=256, n_t=64, n_r=8,
                                            frame=frames["centroid"])
    assert c.crosses_singular_set and np.isnan(c.height_integral).all() and np.isfinite(c.magnus2).all()


@pytest.mark.parametrize("kwargs, error, match", [
    ({"center": [0.3, 0.2]}, ValueError, "singular set"),
    ({"half_width": 0.9}, ValueError, "singular set"),
    ({"half_width": -0.1}, ValueError, "'half_width'"),
    ({"degree": 0}, ValueError, "'degree'"),
    ({"degree": 2.5}, TypeError, "'degree'"),
    ({"center": [0.8]}, ValueError, "'center'"),
    ({"snake": KinematicSnake([1.0, 1.0, 1.0, 1.0], wheels=(1, 2, 4))}, ValueError, "three-link"),
    ({"snake": None}, TypeError, "'snake'"),
])
def test_bad_squares_are_refused_naming_the_argument(kwargs, error, match):
    args = {"snake": KinematicSnake.paper(), "center": CENTER, "half_width": HALF_WIDTH, "degree": 3, **kwargs}
    with pytest.raises(error, match=match):
        minimum_perturbation_frame(**args)


@pytest.mark.parametrize("call", [
    lambda s: connection_fields.height_functions(s, [0.5, -0.5], frame="centroid"),
    lambda s: connection_fields.lie_bracket_term(s, [0.5, -0.5], frame=3),
    lambda s: connection_fields.stokes_comparison(s, geomech.EllipseGait(CENTER, [0.2, 0.2]), 64, 16, 4, frame=1),
])
def test_a_frame_that_is_not_callable_is_refused_naming_it(call):
    with pytest.raises(TypeError, match="'frame' must be callable"):
        call(KinematicSnake.paper())
