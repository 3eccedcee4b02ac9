"""Snake explorers: drive the controls programmatically and check the figure's data against the model."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import SE2, KinematicSnake
from geomech_book.demos import snake_geometry
from geomech_book.explorers.snake_connection import NEAR_SINGULAR, SnakeVelocityExplorer
from geomech_book.explorers.snake_frames import SnakeFramesExplorer

ATOL = 1e-12


def _xy(line):
    x, y = line.get_data()
    return np.column_stack([x, y])


def _drawn_origins(ex):
    return {name: _xy(a["origin"])[0] for name, a in ex.artist.frames.items()}


# ---------------------------------------------------------------------- SnakeFramesExplorer
def test_frames_explorer_draws_the_model_at_defaults():
    ex = SnakeFramesExplorer()
    m = ex.model()
    snake = KinematicSnake.paper()
    fr = snake.frames([0.6, -0.5])
    for name, o in _drawn_origins(ex).items():
        np.testing.assert_allclose(o, fr[name].translation(), atol=ATOL)
        np.testing.assert_allclose(o, m["frames"][name].translation(), atol=ATOL)
    for k, line in enumerate(ex.artist.axles):
        ends = _xy(line)
        np.testing.assert_allclose(ends.mean(axis=0), m["axle_points"][k], atol=1e-9)


def test_moving_alpha1_moves_only_link_1():
    ex = SnakeFramesExplorer()
    before = _drawn_origins(ex)
    ex.controls["alpha1"].value = -0.9  # as a user dragging the slider
    after = _drawn_origins(ex)
    fr = KinematicSnake.paper().frames([-0.9, -0.5])
    for name in after:
        np.testing.assert_allclose(after[name], fr[name].translation(), atol=ATOL)
        if name in ("g1", "h1"):
            assert not np.allclose(after[name], before[name])
        else:
            np.testing.assert_allclose(after[name], before[name], atol=ATOL)  # f1 is the joint: fixed
    # the relative pose at joint 1 is the rotation by alpha_1 (paper eq. (A18))
    m = ex.model()["frames"]
    np.testing.assert_allclose((m["h2"].inverse() @ m["f1"]).xy_theta(), [0, 0, -0.9], atol=1e-12)


def test_body_pose_moves_the_snake_rigidly():
    ex = SnakeFramesExplorer()
    body0 = {n: p for n, p in ex.model()["frames"].items()}
    ex.set(x=0.5, y=-0.25, theta=1.2)
    g = SE2.from_xy_theta(0.5, -0.25, 1.2)
    for name, o in _drawn_origins(ex).items():
        np.testing.assert_allclose(o, (g @ body0[name]).translation(), atol=ATOL)
    for k, line in enumerate(ex.artist.axles):
        ends = _xy(line)
        d = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
        w = KinematicSnake.paper().wheels[k]
        np.testing.assert_allclose(d, ex.model()["frames"][f"g{w}"].as_matrix()[:2, 1], atol=1e-12)


def test_frames_explorer_clamps_with_a_visible_message():
    ex = SnakeFramesExplorer()
    applied = ex.set(alpha1=5.0)
    assert applied["alpha1"] == 2.6 and ex.controls["alpha1"].value == 2.6
    assert "clamped to 2.6" in ex.status.value
    np.testing.assert_allclose(_drawn_origins(ex)["h1"], KinematicSnake.paper().frames([2.6, -0.5])["h1"].translation(),
                               atol=ATOL)
    ex.set(alpha1=0.0)
    assert ex.status.value == ""
    with pytest.raises(TypeError, match="unknown parameter 'beta'"):
        ex.set(beta=1.0)
    with pytest.raises(TypeError, match="'snake'"):
        SnakeFramesExplorer(snake="snake")
    with pytest.raises(ValueError, match="'snake'"):
        SnakeFramesExplorer(snake=KinematicSnake([1, 1, 1, 1]))
    assert len(ex.output.outputs) == 1


# ---------------------------------------------------------------------- SnakeVelocityExplorer
def _quiver(ex):
    return np.asarray(ex.quiver.get_offsets()), np.column_stack([ex.quiver.U, ex.quiver.V])


def test_velocity_explorer_draws_the_wheel_velocities_of_the_connection():
    ex = SnakeVelocityExplorer()
    snake = KinematicSnake.paper()
    alpha, alpha_dot = np.array([0.6, -0.4]), np.array([0.5, 0.3])
    xi = snake.connection(alpha) @ alpha_dot  # paper eq. (119)
    np.testing.assert_allclose(ex.model()["xi"], xi, atol=ATOL)
    offsets, uv = _quiver(ex)
    fr = snake.frames(alpha)
    vel = snake.link_velocities(alpha, xi, alpha_dot)  # J_i [xi; alpha_dot], eqs. (108)-(117)
    for k, i in enumerate(snake.wheels):
        np.testing.assert_allclose(offsets[k], fr[f"g{i}"].translation(), atol=ATOL)
        R = fr[f"g{i}"].as_matrix()[:2, :2]
        np.testing.assert_allclose(uv[k], ex.ARROW_TIME * R @ vel[i - 1, :2], atol=1e-12)
        # along the link: no lateral slip (paper eq. (118))
        assert abs(R[0, 0] * uv[k][1] - R[1, 0] * uv[k][0]) < 1e-12
    assert "lateral wheel speeds: 0" in ex.readout.get_text()
    assert ex.warning.value == "" and ex.alert.get_text() == ""


def test_changing_the_shape_velocity_scales_the_arrows_linearly():
    ex = SnakeVelocityExplorer()
    _, uv1 = _quiver(ex)
    ex.set(alpha1_dot=1.0, alpha2_dot=0.6)  # twice the defaults
    _, uv2 = _quiver(ex)
    np.testing.assert_allclose(uv2, 2 * uv1, atol=1e-12)


def test_warning_near_and_on_the_singular_set():
    ex = SnakeVelocityExplorer()
    ex.set(alpha1=0.33, alpha2=0.3)
    m = ex.model()
    assert 0 < abs(m["D"]) < NEAR_SINGULAR
    assert "near the singular set" in ex.warning.value and "near the singular set" in ex.alert.get_text()
    ex.set(alpha1=0.3, alpha2=0.3)
    m = ex.model()
    assert m["singular"] and np.all(np.isnan(m["xi"]))
    assert "on the singular set" in ex.warning.value
    _, uv = _quiver(ex)
    np.testing.assert_allclose(uv, 0.0)  # no arrows: the velocity is not determined
    pts = np.array(list(m["intersections"].values()))
    np.testing.assert_allclose(pts, np.tile(pts[0], (3, 1)), atol=1e-9)  # the axles meet in one point
    ex.set(alpha1=1.2)
    assert ex.warning.value == ""


def test_velocity_explorer_clamps_with_a_visible_message():
    ex = SnakeVelocityExplorer()
    applied = ex.set(alpha2_dot=-3.0)
    assert applied["alpha2_dot"] == -1.0
    assert "clamped to -1" in ex.status.value
    snake = KinematicSnake.paper()
    np.testing.assert_allclose(ex.model()["xi"], snake.body_velocity([0.6, -0.4], [0.5, -1.0]), atol=ATOL)
    with pytest.raises(ValueError, match="'alpha1' must be a finite real number"):
        ex.set(alpha1=float("inf"))
    with pytest.raises(ValueError, match="'snake'"):
        SnakeVelocityExplorer(snake=KinematicSnake([1, 1, 1, 1]))


def test_meeting_points_drawn_are_the_axle_intersections():
    ex = SnakeVelocityExplorer(alpha1=1.0, alpha2=0.5)
    drawn = _xy(ex.meeting)
    expected = np.array(list(snake_geometry.axle_intersections(KinematicSnake.paper(), [1.0, 0.5]).values()))
    np.testing.assert_allclose(drawn, expected, atol=ATOL)
