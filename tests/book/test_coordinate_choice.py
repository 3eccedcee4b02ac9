"""The chapter "Choosing the body frame": its figures and its explorer against the library.

The library's frame changes and minimum perturbation coordinates are tested in
``tests/geomech/test_body_frames.py``; here the figures and the explorer are checked to show
what the model computes.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech.locomotion import body_frames, connection_fields
from geomech_book.figures import coordinate_choice as cc

SNAKE = geomech.KinematicSnake.paper()


@pytest.fixture(scope="module")
def explorer():
    from geomech_book.explorers.coordinate_choice import FrameChoiceExplorer

    return FrameChoiceExplorer()


# ---------------------------------------------------------------------- the frames and figures
def test_the_three_frames_are_the_middle_link_the_centroid_and_the_optimised_one():
    frames = cc.paper_frames()
    assert list(frames) == ["middle link", "centroid", "minimum perturbation"]
    alpha = np.array([[1.0, -0.4], [0.5, -1.2]])
    np.testing.assert_allclose(frames["middle link"](alpha).xy_theta(), 0.0, atol=0)
    centroid = body_frames.centroid_frame(SNAKE, alpha)
    np.testing.assert_allclose(frames["centroid"](alpha).xy_theta(), centroid.xy_theta())
    optimised = body_frames.minimum_perturbation_frame(SNAKE, *cc.SQUARE)
    np.testing.assert_allclose(frames["minimum perturbation"](alpha).xy_theta(), optimised(alpha).xy_theta(),
                               atol=1e-12)
    # the square lies on one side of the singular set alpha_1 = alpha_2
    (c1, c2), h = cc.SQUARE
    assert c1 - h > c2 + h


def test_the_snake_figure_draws_each_frame_where_the_model_puts_it():
    fig = cc.frames_on_snake_figure((0.9, -0.6))
    for name, beta in cc.paper_frames().items():
        pose = beta(np.array([0.9, -0.6]))
        np.testing.assert_allclose(fig.data["poses"][name], pose.xy_theta(), atol=1e-12)
        origins = [ln.get_xydata() for ln in fig.axes[0].lines if ln.get_marker() == "o"]
        assert any(np.allclose(o, [pose.translation()], atol=1e-12) for o in origins)


def test_the_height_figure_shows_each_frames_height_functions():
    fig = cc.height_functions_figure(n=15, arrows=5)
    grid = fig.data["grid"]
    for col, (name, beta) in enumerate(cc.paper_frames().items()):
        H = connection_fields.height_functions(SNAKE, grid, frame=beta)
        np.testing.assert_allclose(fig.data["height"][name], H, atol=1e-12)
        for row in range(2):
            mesh = fig.axes[3 * row + col].collections[0]
            np.testing.assert_allclose(np.asarray(mesh.get_array()).reshape(15, 15), H[..., row], atol=1e-12)
    # dA^y = 0 in the paper's frame, not in the optimised one
    np.testing.assert_allclose(fig.data["height"]["middle link"][..., 1], 0.0, atol=1e-8)
    assert np.abs(fig.data["height"]["minimum perturbation"][..., 1]).max() > 0.1


def test_the_error_figure_shows_the_optimised_frame_closest_to_the_exact_motion():
    fig = cc.stokes_error_figure(radii=(0.1, 0.4))
    errors = fig.data["errors"]
    for name in ("middle link", "centroid"):
        assert np.all(errors["minimum perturbation"]["height"] < 0.2 * errors[name]["height"])
    lines = fig.axes[0].lines
    np.testing.assert_allclose(lines[0].get_ydata(), errors["middle link"]["height"])
    c = connection_fields.stokes_comparison(SNAKE, geomech.EllipseGait(cc.SQUARE[0], (0.4, 0.4)), 256, 128, 16,
                                            frame=cc.paper_frames()["centroid"])
    expected = np.linalg.norm(c.height_integral[:2] - c.net_log[:2]) / np.linalg.norm(c.net_log[:2])
    assert errors["centroid"]["height"][1] == pytest.approx(expected, rel=1e-12)


# ---------------------------------------------------------------------- the explorer
def test_the_explorer_shows_each_frames_estimate_and_exact_motion(explorer):
    explorer.set(c1=50.0, c2=-40.0, radius=12.0)
    m = explorer.model()
    gait = m["gait"]
    np.testing.assert_allclose(np.degrees(gait.center), [50.0, -40.0])
    for name, beta in explorer.frames.items():
        c = connection_fields.stokes_comparison(SNAKE, gait, steps_per_period=256, n_t=128, n_r=16, frame=beta)
        np.testing.assert_allclose(m["exact"][name], c.net_log, atol=1e-12)
        tolerance = 1e-4 * np.abs(c.net_log).max()  # the cached grids are interpolated bilinearly
        np.testing.assert_allclose(m["estimate"][name], c.height_integral, atol=tolerance)
        link, exact, estimate = explorer.pairs[name]
        np.testing.assert_allclose(exact.get_xydata(), [m["exact"][name][:2]])
        np.testing.assert_allclose(estimate.get_xydata(), [m["estimate"][name][:2]])
    np.testing.assert_allclose(explorer.gait_line.get_xydata(), np.degrees(connection_fields.gait_curve(gait, 180)[1]))
    err = {n: np.linalg.norm(m["estimate"][n][:2] - m["exact"][n][:2]) for n in explorer.frames}
    assert err["minimum perturbation"] < 0.1 * min(err["middle link"], err["centroid"])
    assert "minimum perturbation" in explorer.text.get_text()


def test_the_explorer_follows_its_controls_and_keeps_the_gait_in_the_square(explorer):
    explorer.set(c1=45.8, c2=-45.8, radius=5.0)
    small = explorer.model()["exact"]["middle link"][:2].copy()
    explorer.set(radius=15.0)
    large = explorer.model()["exact"]["middle link"][:2]
    assert np.linalg.norm(large) > 5 * np.linalg.norm(small)                    # about the area ratio, 9
    # a circle that would leave the square is shrunk to fit, and the text says so
    explorer.set(c1=60.0, c2=-45.8, radius=30.0)
    m = explorer.model()
    (center, h) = cc.SQUARE
    assert m["radius_deg"] == pytest.approx(np.degrees(h) - (60.0 - np.degrees(center[0])))
    assert m["note"] and "radius reduced" in explorer.text.get_text()
    # the right panel follows the points
    xlim = explorer.axes[1].get_xlim()
    assert all(xlim[0] <= m["exact"][n][0] <= xlim[1] for n in explorer.frames)
    # out-of-range values are clamped and reported; bad values refused, the explorer unchanged
    explorer.set(radius=99.0)
    assert explorer.values["radius"] == 34.0 and "clamped" in explorer.status.value
    with pytest.raises(ValueError, match="finite"):
        explorer.set(c1=float("nan"))
    with pytest.raises(TypeError):
        explorer.set(c2="left")
    assert explorer.values["c1"] == 60.0


def test_the_explorer_redraws_only_what_moves(explorer):
    explorer.set(c1=45.8, c2=-45.8, radius=20.0)
    first = explorer.render_png()
    explorer.set(radius=10.0)
    assert explorer.render_png() != first
    assert explorer.axes[1] in explorer.dynamic_artists()
