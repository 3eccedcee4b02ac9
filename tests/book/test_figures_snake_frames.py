"""The snake figures are computed from the model: check the geometry they draw."""

from __future__ import annotations

import doctest

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import sympy as sp

from geomech import SE2, KinematicSnake
from geomech_book.demos import snake_geometry
from geomech.symbolic import snake as snake_symbolic
from geomech_book.figures import snake_connection
from geomech_book.figures import snake_frames

ATOL = 1e-12


def _xy(line):
    x, y = line.get_data()
    return np.column_stack([x, y])


def _check_artist_matches_frames(art, snake, alpha, g):
    fr = snake.frames(alpha, g)
    for i in range(1, snake.n_links + 1):
        np.testing.assert_allclose(_xy(art.links[i - 1]), [fr[f"f{i}"].translation(), fr[f"h{i}"].translation()],
                                   atol=ATOL)
    for name, a in art.frames.items():
        pose = fr[name]
        np.testing.assert_allclose(_xy(a["origin"])[0], pose.translation(), atol=ATOL)
        np.testing.assert_allclose(_xy(a["x_axis"])[1], pose @ np.array([art.frame_length, 0.0]), atol=ATOL)
        np.testing.assert_allclose(_xy(a["y_axis"])[1], pose @ np.array([0.0, art.frame_length]), atol=ATOL)
    for k, w in enumerate(snake.wheels):
        g_w = fr[f"g{w}"]
        np.testing.assert_allclose(np.asarray(art.wheels[k].get_xy())[:4].mean(axis=0), g_w.translation(), atol=1e-12)
        if art.axles:
            ends = _xy(art.axles[k])
            # the axle line passes through the wheel centre along the link's y axis
            np.testing.assert_allclose(ends.mean(axis=0), g_w.translation(), atol=1e-9)
            d = ends[1] - ends[0]
            np.testing.assert_allclose(d / np.linalg.norm(d), g_w.as_matrix()[:2, 1], atol=1e-12)
    joints = _xy(art.joints)
    np.testing.assert_allclose(joints, [fr[f"f{i}"].translation() for i in range(1, snake.n_links)], atol=ATOL)
    # at each joint f_i and h_{i+1} share their origin and differ by R(alpha_i)
    for i in range(1, snake.n_links):
        rel = fr[f"h{i + 1}"].inverse() @ fr[f"f{i}"]
        np.testing.assert_allclose(rel.xy_theta(), [0.0, 0.0, alpha[i - 1]], atol=1e-12)


def test_figure6_draws_the_model():
    alpha, pose = (0.7, -0.3), (0.5, -0.4, 1.0)
    fig = snake_frames.figure6(alpha, pose)
    g = SE2.from_xy_theta(pose)
    assert fig.g_body.allclose(g)
    np.testing.assert_allclose(fig.alpha, alpha)
    _check_artist_matches_frames(fig.artist, fig.snake, np.array(alpha), g)
    # the angle arcs start on the rear link's direction and sweep alpha_i
    for i in (1, 2):
        joint, start, sweep = fig.angles[f"alpha{i}"]
        np.testing.assert_allclose(joint, fig.frames[f"f{i}"].translation(), atol=ATOL)
        np.testing.assert_allclose(start, fig.frames[f"g{i + 1}"].rotation_angle(), atol=ATOL)
        np.testing.assert_allclose(sweep, alpha[i - 1], atol=1e-12)


def test_figure7_frames_are_the_paper_chain():
    fig = snake_frames.figure7((0.4, 0.9))
    _check_artist_matches_frames(fig.artist, fig.snake, np.array([0.4, 0.9]), SE2.identity())
    assert set(fig.frames) == {f"{k}{i}" for k in "hgf" for i in (1, 2, 3)}
    assert fig.frames["g2"].allclose(SE2.identity())
    # the same matrices as the sympy derivation (paper eqs. (100)-(107), (A17)-(A30))
    subs = {snake_symbolic.alpha1: 0.4, snake_symbolic.alpha2: 0.9, snake_symbolic.L: 1.0}
    for name, m in snake_symbolic.frames(world=False).items():
        np.testing.assert_allclose(np.array(m.subs(subs), dtype=float), fig.frames[name].as_matrix(), atol=1e-12)


def test_snake_figure_draws_five_unequal_links():
    snake = KinematicSnake([1.0, 0.8, 1.2, 0.7, 0.9])
    alpha = np.array([0.6, -0.5, 0.5, -0.6])
    g = SE2.from_xy_theta(0.2, 0.1, -0.3)
    fig = snake_frames.snake_figure(snake, alpha, g)
    assert len(fig.artist.links) == 5 and len(fig.artist.frames) == 15 and len(fig.artist.axles) == 5
    _check_artist_matches_frames(fig.artist, snake, alpha, g)
    for i, L in enumerate(snake.link_lengths, start=1):
        np.testing.assert_allclose(np.linalg.norm(fig.frames[f"h{i}"].translation() - fig.frames[f"f{i}"].translation()),
                                   L, rtol=1e-12)


def test_snake_artist_updates_in_place_and_rejects_bad_input():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    snake = KinematicSnake.paper()
    art = snake_frames.SnakeArtist(ax, snake)
    n_lines = len(ax.lines)
    for alpha in ([0.1, 0.2], [-1.0, 2.0]):
        art.update(alpha, SE2.from_xy_theta(1.0, 0.0, 0.5))
        _check_artist_matches_frames(art, snake, np.array(alpha), SE2.from_xy_theta(1.0, 0.0, 0.5))
    assert len(ax.lines) == n_lines  # redrawn, not added
    with pytest.raises(ValueError, match="'alpha'"):
        art.update([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="'frames'"):
        snake_frames.SnakeArtist(ax, snake, frames=("q",))
    with pytest.raises(TypeError, match="'snake'"):
        snake_frames.SnakeArtist(ax, "snake")
    with pytest.raises(ValueError, match="'g_body'"):
        snake_frames.figure6(g_body=(1.0, 2.0))
    plt.close(fig)


# ---------------------------------------------------------------------- chapter 2 figures
def test_axle_figure_regular_and_singular():
    fig = snake_connection.axle_figure()
    reg, sing = fig.data["regular"], fig.data["singular"]
    snake = fig.snake
    pts = np.array(list(reg["intersections"].values()))
    assert min(np.linalg.norm(pts[i] - pts[j]) for i in range(3) for j in range(i)) > 0.3
    np.testing.assert_allclose(reg["D"], 2 * snake.constraint_determinant(reg["alpha"]), rtol=1e-12)
    assert abs(sing["D"]) < 1e-12
    for p in sing["intersections"].values():
        np.testing.assert_allclose(p, sing["arc_centre"], atol=1e-9)
    np.testing.assert_allclose(sing["centre_of_rotation"], sing["arc_centre"], atol=1e-9)
    np.testing.assert_allclose(snake.pfaffian(sing["alpha"])[:, :3] @ sing["xi"], 0.0, atol=1e-12)
    # the drawn arrows are the wheel velocities of the rotation, along the links
    q = [c for c in fig.axes[1].collections if c.__class__.__name__ == "Quiver"][0]
    np.testing.assert_allclose(q.get_offsets(), sing["wheel_velocities"]["points"], atol=ATOL)
    np.testing.assert_allclose(np.column_stack([q.U, q.V]), 0.6 * sing["wheel_velocities"]["world"], atol=1e-12)
    np.testing.assert_allclose(sing["wheel_velocities"]["lateral"], 0.0, atol=1e-12)


def test_determinant_map_is_the_paper_D_and_masks_the_diagonal():
    fig = snake_connection.determinant_map(n=41)
    grid = fig.grid
    a1, a2 = np.meshgrid(grid, grid)
    # the paper's D of eq. (120): det(omega_xi) = (L/2) D
    D_paper = sp.simplify(2 * snake_symbolic.constraint_determinant() / snake_symbolic.L)
    D_sym = sp.lambdify((snake_symbolic.alpha1, snake_symbolic.alpha2), D_paper, "numpy")(a1, a2)
    finite = np.isfinite(fig.D)
    np.testing.assert_allclose(fig.D[finite], D_sym[finite], atol=1e-12)
    assert np.array_equal(~finite, np.eye(41, dtype=bool))  # NaN exactly on the diagonal
    times, shapes = fig.crossings
    assert len(times) == 2
    np.testing.assert_allclose(shapes[:, 0], shapes[:, 1], atol=1e-9)
    with pytest.raises(ValueError, match="'extent'"):
        snake_connection.determinant_map(extent=4.0)
    with pytest.raises(ValueError, match="'n'"):
        snake_connection.determinant_map(n=3)


def test_crossing_figure_numerator_vanishes_with_D():
    fig = snake_connection.crossing_figure(steps_per_period=256)
    assert len(fig.crossings) == 2
    np.testing.assert_allclose(fig.rate_sums, 0.0, atol=1e-9)
    snake = fig.snake
    from geomech import paper_gait

    gait = paper_gait("25deg")
    for tc in fig.crossings:
        num, det = snake.connection_parts(gait.alpha(tc))
        assert abs(det) < 1e-9
        np.testing.assert_allclose(num @ gait.alpha_dot(tc), 0.0, atol=1e-9)
    assert np.all(np.isfinite(fig.xi)) and np.abs(fig.xi).max() < 1.0
    np.testing.assert_allclose(fig.xi[:, 1], 0.0, atol=1e-12)


def test_doctests_of_figure_modules():
    for module in (snake_frames, snake_connection):
        failures, _ = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert failures == 0, module.__name__


@pytest.mark.parametrize("alpha, alpha_dot", [(snake_frames.PUSH_ALPHA, snake_frames.PUSH_ALPHA_DOT),
                                              ((0.3, -0.2), (-0.4, 1.1)), ((-0.9, 0.2), (0.7, 0.3))])
def test_wheel_push_figure_draws_wheel_velocities_the_constraints_allow(alpha, alpha_dot):
    snake = KinematicSnake.paper()
    d = snake_frames.wheel_push_figure(snake, alpha, alpha_dot).data
    np.testing.assert_allclose(d["xi"], snake.body_velocity(alpha, alpha_dot), atol=1e-12)
    along, across = d["along"], d["across"]
    np.testing.assert_allclose(np.einsum("wi,wi->w", along, across), 0.0, atol=1e-12)
    moving, held = d["drawn"]["moving"], d["drawn"]["held"]
    np.testing.assert_allclose(moving, d["moving"]["world"], atol=1e-12)
    np.testing.assert_allclose(held, d["held"]["world"], atol=1e-12)
    # drawn wheel velocities have zero lateral component in their link frame (paper eq. (118)) ...
    np.testing.assert_allclose(np.einsum("wi,wi->w", moving, across), 0.0, atol=1e-12)
    # ... while bending with the body held still would make the outer wheels slide sideways
    assert np.abs(np.einsum("wi,wi->w", held, across)[[0, 2]]).min() > 1e-3
    # the difference is the rigid motion xi of the body frame (here the world frame) at each wheel
    p, xi = d["moving"]["points"], d["xi"]
    rigid = np.column_stack([xi[0] - xi[2] * p[:, 1], xi[1] + xi[2] * p[:, 0]])
    np.testing.assert_allclose(moving - held, rigid, atol=1e-12)


def test_wheel_push_figure_pushes_the_paper_snake_forward_and_checks_its_arguments():
    xi = snake_frames.wheel_push_figure().data["xi"]
    assert xi[0] > 0.5 and abs(xi[1]) < 1e-12
    with pytest.raises(TypeError, match="'snake'"):
        snake_frames.wheel_push_figure("snake")
    with pytest.raises(ValueError, match="'alpha_dot'"):
        snake_frames.wheel_push_figure(None, (0.3, -0.2), (1.0, 2.0, 3.0))
