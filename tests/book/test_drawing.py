"""geomech_book.drawing draws what the model computes: snakes of any length, connection fields, gaits.

The references are computed here from the library's lower-level results (the link poses of
``KinematicSnake.link_poses``, the connection at single shapes, the body velocity), not
from the drawing module's own helpers.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import geomech
from geomech import SE2, KinematicSnake
from geomech.locomotion import connection_fields
from geomech_book import drawing

ATOL = 1e-12

SNAKES = {
    3: KinematicSnake([1.0, 0.8, 1.2]),
    4: KinematicSnake([0.3, 0.25, 0.25, 0.2], wheels=(1, 3, 4)),
    5: KinematicSnake([1.0, 0.8, 1.2, 0.7, 0.9], wheels=(1, 3, 5)),
}
ALL_WHEELS = KinematicSnake([1.0, 0.8, 1.2, 0.7])  # a wheel on every link (no connection)


@pytest.fixture
def ax():
    fig, ax = plt.subplots()
    yield ax
    plt.close(fig)


def _xy(line):
    x, y = line.get_data()
    return np.column_stack([x, y])


def _reference(snake, alpha, g_body):
    """Centres, unit axes and ends of the links from ``snake.link_poses`` alone."""
    poses = snake.link_poses(np.asarray(alpha, dtype=float), g_body)
    xyt = poses.xy_theta()
    centre, theta = xyt[:, :2], xyt[:, 2]
    along = np.column_stack([np.cos(theta), np.sin(theta)])
    across = np.column_stack([-np.sin(theta), np.cos(theta)])
    half = 0.5 * snake.link_lengths[:, None]
    return centre, along, across, centre - half * along, centre + half * along


def _check_snake(art, snake, alpha, g_body):
    centre, along, across, rear, front = _reference(snake, alpha, g_body)
    assert len(art.links) == snake.n_links
    for i, line in enumerate(art.links):
        np.testing.assert_allclose(_xy(line), [rear[i], front[i]], atol=ATOL)
    # joint i: the rear end of link i is the front end of link i + 1
    np.testing.assert_allclose(_xy(art.joints), rear[:-1], atol=ATOL)
    np.testing.assert_allclose(_xy(art.joints), front[1:], atol=ATOL)
    # one wheel per wheeled link, at its centre, rolling along the link
    assert len(art.wheels) == len(snake.wheels)
    for patch, w in zip(art.wheels, snake.wheels):
        corners = np.asarray(patch.get_xy())[:4]
        np.testing.assert_allclose(corners.mean(axis=0), centre[w - 1], atol=ATOL)
        long_side = corners[1] - corners[0]
        np.testing.assert_allclose(long_side / np.linalg.norm(long_side), along[w - 1], atol=ATOL)
    for line, w in zip(art.axles, snake.wheels):
        ends = _xy(line)
        np.testing.assert_allclose(ends.mean(axis=0), centre[w - 1], atol=1e-9)
        d = ends[1] - ends[0]
        np.testing.assert_allclose(d / np.linalg.norm(d), across[w - 1], atol=ATOL)
    for name, frame in art.frames.items():
        i = int(name[1:]) - 1
        origin = {"h": front, "g": centre, "f": rear}[name[0]][i]
        np.testing.assert_allclose(_xy(frame["origin"])[0], origin, atol=ATOL)
        np.testing.assert_allclose(_xy(frame["x_axis"])[1], origin + art.frame_length * along[i], atol=ATOL)
        np.testing.assert_allclose(_xy(frame["y_axis"])[1], origin + art.frame_length * across[i], atol=ATOL)


# ---------------------------------------------------------------------- snakes
@pytest.mark.parametrize("n_links", [3, 4, 5])
def test_draw_snake_draws_the_link_poses_and_update_moves_them(ax, n_links):
    snake = SNAKES[n_links]
    rng = np.random.default_rng(n_links)
    alpha = rng.uniform(-1.2, 1.2, snake.n_joints)
    g = SE2.from_xy_theta(*rng.uniform(-2.0, 2.0, 3))
    art = drawing.draw_snake(ax, snake, alpha, g, frames=("h", "g", "f"), axles=True)
    assert isinstance(art, drawing.SnakeArtist)
    _check_snake(art, snake, alpha, g)
    assert len(art.frames) == 3 * n_links and len(art.axles) == len(snake.wheels)
    np.testing.assert_allclose(art.data["links"][:, 1], _reference(snake, alpha, g)[4], atol=ATOL)
    counts = (len(ax.lines), len(ax.patches), len(ax.texts))
    before = _xy(art.links[0])
    alpha2 = rng.uniform(-1.2, 1.2, snake.n_joints)
    xyt2 = rng.uniform(-2.0, 2.0, 3)
    art.update(alpha2, xyt2)  # a pose as (x, y, theta) too
    _check_snake(art, snake, alpha2, SE2.from_xy_theta(xyt2))
    assert not np.allclose(_xy(art.links[0]), before)
    assert (len(ax.lines), len(ax.patches), len(ax.texts)) == counts  # redrawn in place, nothing added


def test_the_defaults_draw_the_plain_snake_at_the_identity(ax):
    snake = SNAKES[4]
    art = drawing.draw_snake(ax, snake, [0.2, -0.4, 0.3])
    assert art.frames == {} and art.axles == []
    _check_snake(art, snake, [0.2, -0.4, 0.3], SE2.identity())
    assert set(art.artists()) == {*art.links, *art.wheels, art.joints}
    art.set_visible(False)
    assert not any(a.get_visible() for a in art.artists())


@pytest.mark.parametrize("snake", [SNAKES[4], SNAKES[5], ALL_WHEELS], ids=["wheels134", "wheels135", "all"])
def test_wheels_are_drawn_on_the_wheeled_links_only(ax, snake):
    alpha = np.linspace(0.5, -0.5, snake.n_joints)
    art = drawing.draw_snake(ax, snake, alpha, axles=True)
    centre = _reference(snake, alpha, None)[0]
    wheel_centres = np.array([np.asarray(p.get_xy())[:4].mean(axis=0) for p in art.wheels])
    assert len(art.wheels) == len(art.axles) == len(snake.wheels)
    for i in range(1, snake.n_links + 1):
        on_link = np.isclose(np.linalg.norm(wheel_centres - centre[i - 1], axis=1), 0.0, atol=1e-9)
        assert on_link.sum() == (1 if i in snake.wheels else 0), f"link {i}"


def test_drawing_touches_only_the_axes_it_is_given():
    fig1, ax1 = plt.subplots()
    fig2, ax2 = plt.subplots()  # the current figure and axes
    try:
        drawing.draw_snake(ax1, SNAKES[3], [0.1, 0.2], frames=("g",))
        drawing.draw_connection_field(ax1, KinematicSnake.paper(), "x", n=5)
        drawing.draw_gait(ax1, geomech.paper_gait("25deg"))
        assert plt.gcf() is fig2 and plt.gca() is ax2
        assert not ax2.lines and not ax2.patches and not ax2.collections and not ax2.texts
        assert ax1.lines and ax1.patches and ax1.collections
    finally:
        plt.close(fig1)
        plt.close(fig2)


def test_the_chapters_draw_with_the_drawing_module():
    from geomech_book.explorers.snake_gaits import SnakeGaitExplorer
    from geomech_book.figures import snake_frames, snake_gaits

    assert snake_frames.SnakeArtist is drawing.SnakeArtist and snake_frames.link_segments is drawing.link_segments
    assert snake_gaits.draw_gait is drawing.draw_gait
    assert isinstance(snake_frames.figure7().artist, drawing.SnakeArtist)
    ex = SnakeGaitExplorer()
    try:
        assert isinstance(ex.field, drawing.ConnectionFieldArtist) and ex.quiver is ex.field.quiver
        assert isinstance(ex.snake_end, drawing.SnakeArtist)
    finally:
        plt.close(ex.figure)


# ---------------------------------------------------------------------- connection fields
@pytest.mark.parametrize("component", ["x", "y", "theta"])
def test_the_arrows_are_connection_field_at_the_grid(ax, component):
    snake = KinematicSnake.paper()
    limit, n = np.radians(70.0), 9
    art = drawing.draw_connection_field(ax, snake, component, limit, n)
    grid = connection_fields.shape_grid(limit, n)
    field = connection_fields.connection_field(snake, grid, component)
    np.testing.assert_array_equal(np.isnan(art.data["field"]), np.isnan(field))
    np.testing.assert_allclose(art.data["field"], field, atol=ATOL, equal_nan=True)
    arrows = connection_fields.field_arrows(field, 140.0 / (n - 1))
    np.testing.assert_allclose(np.asarray(art.quiver.U).reshape(n, n), arrows[..., 0], atol=ATOL)
    np.testing.assert_allclose(np.asarray(art.quiver.V).reshape(n, n), arrows[..., 1], atol=ATOL)
    np.testing.assert_allclose(art.quiver.X.reshape(n, n), np.degrees(grid[..., 0]), atol=ATOL)
    np.testing.assert_allclose(art.quiver.Y.reshape(n, n), np.degrees(grid[..., 1]), atol=ATOL)
    # the singular set of the paper's snake: the diagonal across the square, one segment
    (line,) = art.singular
    np.testing.assert_allclose(_xy(line), [[-70.0, -70.0], [70.0, 70.0]], atol=1e-9)
    assert ax.get_xlim() == pytest.approx((-70.0, 70.0)) and ax.get_ylabel() == r"$\alpha_2$ (deg)"


def test_update_switches_the_component_in_place(ax):
    snake = KinematicSnake.paper()
    art = drawing.draw_connection_field(ax, snake, "x", n=7, degrees=False, singular=False)
    assert art.singular == [] and ax.get_xlabel() == r"$\alpha_1$ (rad)"
    quiver = art.quiver
    d = art.update("theta")
    assert art.quiver is quiver and len(ax.collections) == 1
    grid = connection_fields.shape_grid(np.radians(80.0), 7)
    arrows = connection_fields.field_arrows(connection_fields.connection_field(snake, grid, "theta"),
                                            2 * np.radians(80.0) / 6)
    np.testing.assert_allclose(np.asarray(quiver.U).reshape(7, 7), arrows[..., 0], atol=ATOL)
    assert d["component"] == "theta" and art.update(0)["component"] == "x"


@pytest.mark.parametrize("n_links, joints, at", [(4, (1, 3), [0.2, -0.3, 0.1]), (5, (4, 2), [0.3, 0.1, -0.2, 0.4])])
def test_a_slice_of_a_longer_snake_is_the_connection_with_the_other_joints_fixed(ax, n_links, joints, at):
    snake = SNAKES[n_links]
    limit, n = 0.6, 5
    art = drawing.draw_connection_field(ax, snake, "theta", limit, n, joints=joints, at=at)
    i, j = joints[0] - 1, joints[1] - 1
    rng = np.random.default_rng(0)
    for r, c in [(0, 0), (n - 1, 1), (2, 3), (4, 4)]:
        shape = np.array(at, dtype=float)
        shape[i] = at[i] + np.linspace(-limit, limit, n)[c]   # across: columns
        shape[j] = at[j] + np.linspace(-limit, limit, n)[r]   # up: rows
        np.testing.assert_allclose(art.shapes[r, c], shape, atol=ATOL)
        np.testing.assert_allclose(art.data["field"][r, c], snake.connection(shape)[2, [i, j]], atol=ATOL)
        # xi_theta of a motion of the two plotted joints only = the arrow . alpha_dot
        rates = np.zeros(snake.n_joints)
        rates[[i, j]] = rng.normal(size=2)
        np.testing.assert_allclose(art.data["field"][r, c] @ rates[[i, j]], snake.body_velocity(shape, rates)[2],
                                   atol=1e-10)
    assert ax.get_xlabel() == rf"$\alpha_{joints[0]}$ (deg)"


@pytest.mark.parametrize("case", ["paper", "unequal", "four links"])
def test_the_singular_curves_are_where_D_vanishes(case):
    snake, kw = {
        "paper": (KinematicSnake.paper(), {}),
        "unequal": (SNAKES[3], {}),
        "four links": (SNAKES[4], {"at": [0.0, 0.0, 0.3]}),
    }[case]
    limit = 1.2
    curves = drawing.singular_curves(snake, limit, **kw)
    assert curves
    base = np.asarray(kw.get("at", np.zeros(snake.n_joints)), dtype=float)
    scale = np.abs(snake.constraint_determinant(
        drawing._slice_shapes(connection_fields.shape_grid(limit, 21), (0, 1), base))).max()
    for c in curves:
        shapes = np.broadcast_to(base, c.shape[:-1] + base.shape).copy()
        shapes[:, :2] = c
        assert np.abs(snake.constraint_determinant(shapes)).max() < 1e-4 * scale
        assert np.all(np.abs(c) <= limit + 1e-12)
    if case == "paper":
        assert len(curves) == 1
        np.testing.assert_allclose(curves[0], [[-limit, -limit], [limit, limit]], atol=1e-12)


# ---------------------------------------------------------------------- gaits
def test_draw_gait_draws_the_loop_and_its_points(ax):
    gait = geomech.paper_gait("25rad")
    d = drawing.draw_gait(ax, gait, label="gait")
    t, a = connection_fields.gait_curve(gait, 256)
    np.testing.assert_allclose(_xy(d["line"]), np.degrees(gait.alpha(t)), atol=ATOL)
    np.testing.assert_allclose(_xy(d["points"]), np.degrees(gait.alpha(np.arange(4) * np.pi / 2)), atol=ATOL)
    assert len(d["arrows"]) == 3 and [lab.get_text() for lab in d["labels"]] == ["1, 5", "2", "3", "4"]


def test_a_gait_of_three_joints_is_drawn_projected(ax):
    gait = geomech.FourierGait([[0.0, 0.4, 0.0], [0.1, 0.0, 0.5], [-0.2, 0.3, 0.0]], period=2.0)
    d = drawing.draw_gait(ax, gait, joints=(3, 1), degrees=False, points=False)
    t = connection_fields.gait_curve(gait, 256)[0]
    np.testing.assert_allclose(_xy(d["line"]), gait.alpha(t)[:, [2, 0]], atol=ATOL)
    assert d["points"] is None and d["alpha"].shape == (257, 3)


# ---------------------------------------------------------------------- bad input
def test_bad_input_is_refused_with_a_clear_message(ax):
    snake = SNAKES[3]
    art = drawing.draw_snake(ax, snake, [0.1, 0.2])
    with pytest.raises(TypeError, match="draw_snake: argument 'ax' must be an Axes, got str"):
        drawing.draw_snake("axes", snake, [0.1, 0.2])
    with pytest.raises(TypeError, match="SnakeArtist: argument 'ax' must be an Axes"):
        drawing.SnakeArtist(plt.figure, snake)
    with pytest.raises(TypeError, match="draw_snake: argument 'snake' must be a KinematicSnake"):
        drawing.draw_snake(ax, "snake", [0.1, 0.2])
    with pytest.raises(ValueError, match=r"draw_snake: argument 'alpha' must have shape \(2,\)"):
        drawing.draw_snake(ax, snake, [0.1, 0.2, 0.3])
    for bad in ([0.1, 0.2, 0.3], [[0.1, 0.2]], 0.1):
        with pytest.raises(ValueError, match=r"'alpha' must have shape \(2,\)"):
            art.update(bad)
    with pytest.raises(ValueError, match="'alpha' contains 1 non-finite"):
        art.update([0.1, np.nan])
    with pytest.raises(TypeError, match="'alpha' must be numeric"):
        art.update("0.1")
    with pytest.raises(ValueError, match="'g_body' must be a single pose"):
        art.update([0.1, 0.2], SE2.identity((2,)))
    with pytest.raises(ValueError, match="'g_body' must be an SE2 or"):
        art.update([0.1, 0.2], (1.0, 2.0))
    with pytest.raises(ValueError, match="'frames' must be a subset"):
        drawing.draw_snake(ax, snake, [0.1, 0.2], frames=("x",))


def test_bad_field_and_gait_input_is_refused(ax):
    paper = KinematicSnake.paper()
    with pytest.raises(TypeError, match="draw_connection_field: argument 'ax' must be an Axes"):
        drawing.draw_connection_field(None, paper, "x")
    with pytest.raises(TypeError, match="'snake' must be a KinematicSnake"):
        drawing.draw_connection_field(ax, object(), "x")
    with pytest.raises(ValueError, match="needs exactly three wheeled links"):
        drawing.draw_connection_field(ax, ALL_WHEELS, "x")
    with pytest.raises(ValueError, match="'component' must be one of"):
        drawing.draw_connection_field(ax, paper, "z")
    for joints in ((1, 1), (1, 3), (0, 1), (1,), (1.0, 2.0), "12"):
        with pytest.raises(ValueError, match="'joints' must be two distinct joint numbers in 1..2"):
            drawing.draw_connection_field(ax, paper, "x", joints=joints)
    with pytest.raises(ValueError, match=r"'at' must be one shape \(3,\)"):
        drawing.draw_connection_field(ax, SNAKES[4], "x", at=[0.0, 0.0])
    with pytest.raises(ValueError, match="'limit'"):
        drawing.draw_connection_field(ax, paper, "x", limit=3.5)
    with pytest.raises(ValueError, match="'n'"):
        drawing.draw_connection_field(ax, paper, "x", n=1)
    with pytest.raises(TypeError, match="draw_gait: argument 'gait' must be a Gait"):
        drawing.draw_gait(ax, [0.1, 0.2])
    with pytest.raises(ValueError, match="'joints' must be two distinct joint numbers in 1..2"):
        drawing.draw_gait(ax, geomech.paper_gait("25deg"), joints=(1, 3))
