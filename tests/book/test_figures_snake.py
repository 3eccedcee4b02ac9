"""The figures of the gait and motion chapters draw what the library computes."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech_book.figures import snake_frames
from geomech.locomotion import connection_fields
from geomech_book.demos import motion as motion_demos
from geomech_book.figures import snake_gaits as gait_figures
from geomech_book.figures import snake_motion as motion_figures
from geomech_book.plotting import jshtml

PAPER = geomech.KinematicSnake.paper()


def _lines(ax):
    return [np.asarray(ln.get_xydata()) for ln in ax.lines]


def _has_line(ax, xy, atol=1e-12):
    xy = np.asarray(xy)
    return any(d.shape == xy.shape and np.allclose(d, xy, atol=atol) for d in _lines(ax))


# ---------------------------------------------------------------------- Figures 8, 9
@pytest.mark.parametrize("which", ["figure8", "figure9"])
def test_time_figures(which):
    fig = getattr(gait_figures, which)()
    for ax, phase in zip(fig.axes, gait_figures.PHASES):
        gait = geomech.paper_gait(phase)
        d = fig.data[phase]
        expected = gait.alpha(d["t"]) if which == "figure8" else gait.alpha_dot(d["t"])
        np.testing.assert_allclose(d["values_deg"], np.degrees(expected), atol=1e-12)
        assert d["period"] == pytest.approx(2 * np.pi)
        assert _has_line(ax, np.column_stack([d["t"], d["values_deg"][:, 0]]))
        assert _has_line(ax, np.column_stack([d["t"], d["values_deg"][:, 1]]))
        # the shaded period is [0, 2 pi]; the paper's 6.5 s is a separate dotted line
        span = ax.patches[0].get_path().vertices if ax.patches else None
        xs = [ln.get_xdata() for ln in ax.lines if len(ln.get_xdata()) == 2 and ln.get_xdata()[0] == ln.get_xdata()[1]]
        assert any(np.allclose(x, 2 * np.pi) for x in xs) and any(np.allclose(x, 6.5) for x in xs)
        del span
        # the marked crossings: alpha_1 = alpha_2 and alpha_dot_1 + alpha_dot_2 = 0
        a = gait.alpha(d["singular_times"])
        np.testing.assert_allclose(a[:, 0], a[:, 1], atol=1e-12)
        np.testing.assert_allclose(gait.alpha_dot(d["singular_times"]).sum(-1), 0.0, atol=1e-12)
        assert len(d["singular_times"]) >= 4


# ---------------------------------------------------------------------- Figures 10-12
@pytest.mark.parametrize("component", ["x", "y", "theta"])
def test_connection_field_figures(component):
    fig = {"x": gait_figures.figure10, "y": gait_figures.figure11, "theta": gait_figures.figure12}[component]()
    d = fig.data
    grid = connection_fields.shape_grid(np.radians(80.0), 25)
    field = connection_fields.connection_field(PAPER, grid, component)
    np.testing.assert_array_equal(np.isnan(d["field"]), np.isnan(field))
    np.testing.assert_allclose(d["field"][np.isfinite(field)], field[np.isfinite(field)], atol=1e-12)
    arrows = connection_fields.field_arrows(field, 160.0 / 24)
    for q in d["quivers"]:
        np.testing.assert_allclose(np.asarray(q.U).ravel(), arrows[..., 0].ravel(), atol=1e-12)
        np.testing.assert_allclose(np.asarray(q.V).ravel(), arrows[..., 1].ravel(), atol=1e-12)
        np.testing.assert_allclose(q.X.ravel(), np.degrees(grid[..., 0]).ravel(), atol=1e-12)
    if component == "y":
        assert np.abs(arrows).max() == 0.0
    for ax, phase in zip(fig.axes, gait_figures.PHASES):
        gd = d["gaits"][phase]
        gait = geomech.paper_gait(phase)
        np.testing.assert_allclose(gd["alpha"], gait.alpha(gd["t"]), atol=1e-12)
        assert _has_line(ax, np.degrees(gd["alpha"]))
        np.testing.assert_allclose(gd["points_t"], np.arange(5) * np.pi / 2)
        assert _has_line(ax, np.degrees(gd["points_alpha"][:4]))
        assert _has_line(ax, [[-80, -80], [80, 80]])  # the singular set


def test_user_gait_with_height_background():
    g = geomech.EllipseGait([0.5, -0.5], [0.3, 0.2], tilt=0.5)
    fig = gait_figures.connection_field_figure("x", gaits={"ellipse": g}, background=True)
    H = connection_fields.height_functions(PAPER, connection_fields.shape_grid(np.radians(80.0), 161))[..., 0]
    np.testing.assert_allclose(fig.data["height"], H, equal_nan=True)
    assert np.nanmax(H) < 0  # dA^x < 0 on the whole square: a counter-clockwise loop off D = 0 moves backwards
    with pytest.raises(TypeError, match="'gaits' must be a Gait"):
        gait_figures.connection_field_figure("x", gaits=[g])
    with pytest.raises(ValueError, match="'component' must be one of"):
        gait_figures.connection_field_figure("z")


def test_shapes_at_points():
    fig = gait_figures.shapes_at_points_figure()
    for r, phase in enumerate(gait_figures.PHASES):
        d = fig.data[phase]
        gait = geomech.paper_gait(phase)
        np.testing.assert_allclose(d["alpha"], gait.alpha(np.arange(5) * np.pi / 2), atol=1e-12)
        for c in range(4):
            ax = fig.axes[4 * r + c]
            for link in snake_frames.link_segments(PAPER, d["alpha"][c]):
                assert _has_line(ax, link)
        # point 5 has the shape of point 1
        np.testing.assert_allclose(d["segments"][4], d["segments"][0], atol=1e-12)


def test_link_segments_geometry():
    g = geomech.SE2.from_xy_theta(1.0, 2.0, 0.5)
    links = snake_frames.link_segments(PAPER, [0.3, -0.4], g)
    fr = PAPER.frames([0.3, -0.4], g)
    assert links.shape == (3, 2, 2)
    np.testing.assert_allclose(links[0], [fr["f1"].translation(), fr["h1"].translation()])
    np.testing.assert_allclose(links[2, 1], fr["h3"].translation(), atol=1e-12)   # joint 2 = h3 = f2
    np.testing.assert_allclose(links[1, 0], links[2, 1], atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(links[:, 1] - links[:, 0], axis=-1), PAPER.link_lengths)
    with pytest.raises(ValueError, match="'alpha' must have shape"):
        snake_frames.link_segments(PAPER, [0.1])
    with pytest.raises(TypeError, match="'snake'"):
        snake_frames.link_segments("snake", [0.1, 0.2])


def test_height_functions_figure():
    fig = gait_figures.height_functions_figure(n=41)
    grid = connection_fields.shape_grid(np.radians(80.0), 41)
    np.testing.assert_allclose(fig.data["height"], connection_fields.height_functions(PAPER, grid), equal_nan=True)
    np.testing.assert_allclose(fig.data["panels"][2], connection_fields.lie_bracket_term(PAPER, grid)[..., 1], equal_nan=True)


# ---------------------------------------------------------------------- Figures 13, 14
def test_figure13():
    fig = motion_figures.figure13()
    for ax, phase in zip(fig.axes, gait_figures.PHASES):
        d = fig.data[phase]
        ref = PAPER.simulate(geomech.paper_gait(phase))
        np.testing.assert_allclose(d["trajectory"].net_displacement(), ref.net_displacement(), atol=1e-12)
        np.testing.assert_allclose(d["points_t"], np.arange(5) * np.pi / 2, atol=1e-12)
        idx = np.arange(5) * 128
        np.testing.assert_allclose(d["poses"].as_matrix(), ref.link_poses[idx].as_matrix(), atol=1e-12)
        for k in range(5):
            seg = d["segments"][k]
            np.testing.assert_allclose(seg, snake_frames.link_segments(PAPER, ref.alpha[idx[k]], ref.g[idx[k]]))
            shifted = seg[1] + np.array([0.0, d["row_offsets"][k]])
            assert _has_line(ax, shifted)  # the middle link, drawn in its row
        np.testing.assert_allclose(d["row_offsets"], -0.9 * np.arange(5))
        # point 5 = point 1 displaced by the net displacement (theta = 0)
        np.testing.assert_allclose(d["segments"][4] - d["segments"][0],
                                   np.broadcast_to(ref.net_displacement()[:2], (3, 2, 2)), atol=1e-9)


def test_figure14():
    fig = motion_figures.figure14()
    for phase in gait_figures.PHASES:
        tr = fig.data[phase]
        ref = PAPER.simulate(geomech.paper_gait(phase), periods=2)
        for ax, values in zip(fig.axes, (ref.x, ref.y, np.degrees(ref.theta))):
            assert _has_line(ax, np.column_stack([ref.t, values]))
        np.testing.assert_allclose(tr.y, ref.y)
    assert np.ptp(fig.data["25deg"].y) > 0.05  # not the paper's y = 0


def test_convergence_figure():
    st = motion_demos.convergence_study(PAPER, geomech.paper_gait(), steps=(16, 32, 64), reference_steps=2048)
    fig = motion_figures.convergence_figure(st)
    assert fig.data is st
    assert 3.7 < st["order"]["RKMK4"] < 4.3 and 0.9 < st["order"]["Lie-Euler"] < 1.1
    ax = fig.axes[0]
    assert _has_line(ax, np.column_stack([st["steps"], st["errors"]["RKMK4"]]))


def test_singular_crossing_figure():
    fig = motion_figures.singular_crossing_figure("25rad")
    d = fig.data
    np.testing.assert_allclose(np.sort(d["crossings"]), np.sort(np.mod([-12.5, np.pi - 12.5], 2 * np.pi)), atol=1e-10)
    np.testing.assert_allclose(d["D"], PAPER.constraint_determinant(d["trajectory"].alpha))


def test_lateral_velocity_figure():
    tr = PAPER.simulate(geomech.paper_gait(), steps_per_period=1024)
    fig = motion_figures.lateral_velocity_figure(tr)
    lat = fig.data["lateral"]
    for w in ("g1", "g2", "g3"):
        assert np.abs(lat[w]).max() < 1e-9
    for tip in ("h1", "f3"):
        assert np.abs(lat[tip]).max() > 0.1


def test_lateral_velocities_input():
    tr = PAPER.simulate(geomech.paper_gait(), steps_per_period=64)
    with pytest.raises(ValueError, match="unknown frame"):
        motion_demos.lateral_velocities(tr, ("g9",))
    with pytest.raises(TypeError, match="'trajectory' must be a Trajectory"):
        motion_demos.lateral_velocities("tr")
    with pytest.raises(ValueError, match="'steps' must be at least two increasing"):
        motion_demos.convergence_study(PAPER, geomech.paper_gait(), steps=(16,))
    with pytest.raises(ValueError, match="'reference_steps' must exceed"):
        motion_demos.convergence_study(PAPER, geomech.paper_gait(), steps=(16, 32), reference_steps=32)


def test_multi_cycle_figure_for_five_links():
    snake = geomech.KinematicSnake([1.0] * 5, wheels=(1, 3, 5))
    gait = geomech.FourierGait([[-0.3, 0.0, 0.4], [-0.2, 0.4, 0.0], [-0.2, 0.3, 0.2], [0.7, 0.2, -0.4]], period=2 * np.pi)
    fig = motion_figures.multi_cycle_figure(snake, gait, periods=2, steps_per_period=128)
    gk = fig.data["cycle_poses"]
    assert gk[2].allclose(gk[1] @ gk[1], atol=1e-10)
    ax = fig.axes[0]
    tr = fig.data["trajectory"]
    assert _has_line(ax, np.column_stack([tr.x, tr.y]))


def test_crawl_animation_is_small_and_follows_the_motion():
    anim, fig = motion_figures.crawl_animation(periods=1, frames_per_period=6, steps_per_period=60)
    d = fig.data
    np.testing.assert_array_equal(d["frame_index"], np.arange(7) * 10)
    anim._func(4)  # draw frame 4
    tr = d["trajectory"]
    i = d["frame_index"][4]
    links = snake_frames.link_segments(PAPER, tr.alpha[i], tr.g[i])
    np.testing.assert_allclose(np.asarray(d["artists"].links[1].get_xydata()), links[1], atol=1e-12)
    np.testing.assert_allclose(d["path"].get_xdata(), tr.x[: i + 1])
    html = jshtml(anim, alt="the snake crawling")
    assert len(html) < 1_000_000
