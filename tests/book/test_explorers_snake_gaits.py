"""The gait explorer: its arrows, gait curve and motion are what the library computes."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech.locomotion import connection_fields
from geomech_book.explorers.snake_gaits import SnakeGaitExplorer


@pytest.fixture(scope="module")
def explorer():
    return SnakeGaitExplorer()


def _quiver_uv(q):
    return np.asarray(q.U).reshape(-1), np.asarray(q.V).reshape(-1)


def test_defaults_are_the_paper_gait_on_the_x_field(explorer):
    ex = explorer
    ex.set(amplitude=40.0, phase=25.0, reading="deg", component="x")
    m = ex.model()
    assert m["gait"].phase == pytest.approx(np.radians(25)) and m["gait"].amplitude == pytest.approx(np.radians(40))
    grid = connection_fields.shape_grid(np.radians(ex.LIMIT_DEG), ex.GRID)
    field = connection_fields.connection_field(ex.snake, grid, "x")
    arrows = connection_fields.field_arrows(field, 2 * ex.LIMIT_DEG / (ex.GRID - 1))
    U, V = _quiver_uv(ex.quiver)
    np.testing.assert_allclose(U, arrows[..., 0].ravel(), atol=1e-12)
    np.testing.assert_allclose(V, arrows[..., 1].ravel(), atol=1e-12)
    # the drawn gait is the gait, in degrees
    t, a = connection_fields.gait_curve(geomech.paper_gait("25deg"), 256)
    np.testing.assert_allclose(np.column_stack(ex.gait_line.get_data()), np.degrees(a), atol=1e-12)
    # points 1-4 at t = 0, T/4, T/2, 3T/4
    pts = np.column_stack(ex.point_markers.get_data())
    np.testing.assert_allclose(pts, np.degrees(geomech.paper_gait("25deg").alpha(np.arange(4) * np.pi / 2)), atol=1e-12)
    # the motion: net displacement as the library says (128 steps: within 1e-9 of the default)
    np.testing.assert_allclose(m["net"], [0.6162416739, 0.0476119981, 0.0], atol=1e-8)
    tr = m["trajectory"]
    np.testing.assert_allclose(np.column_stack(ex.path_line.get_data()), np.column_stack([tr.x, tr.y]), atol=1e-15)
    assert "0.6162" in ex.text.get_text() and "0.0476" in ex.text.get_text()


def test_component_dropdown_switches_the_arrows(explorer):
    ex = explorer
    ex.choices["component"].value = "theta"  # as a user would
    field = connection_fields.connection_field(ex.snake, connection_fields.shape_grid(np.radians(ex.LIMIT_DEG), ex.GRID), "theta")
    U, V = _quiver_uv(ex.quiver)
    np.testing.assert_allclose(U, connection_fields.field_arrows(field, 2 * ex.LIMIT_DEG / (ex.GRID - 1))[..., 0].ravel(), atol=1e-12)
    ex.set(component="y")
    U, V = _quiver_uv(ex.quiver)
    assert np.abs(U).max() == 0.0 and np.abs(V).max() == 0.0  # the y field vanishes
    assert "identically zero" in ex.field_title.get_text()
    ex.set(component="x")


def test_phase_reading_changes_the_gait_and_the_motion(explorer):
    ex = explorer
    ex.set(reading="rad", phase=25.0)
    m = ex.model()
    assert m["gait"].phase == 25.0
    np.testing.assert_allclose(m["net"], [-0.1847116644, 0.0042848873, 0.0], atol=1e-8)
    t, a = connection_fields.gait_curve(geomech.paper_gait("25rad"), 256)
    np.testing.assert_allclose(np.column_stack(ex.gait_line.get_data()), np.degrees(a), atol=1e-12)
    # the drawn sense arrows follow the gait's direction (clockwise for this reading)
    U, V = _quiver_uv(ex.sense)
    idx = (np.array([0.15, 0.48, 0.82]) * 256).astype(int)
    tangent = geomech.paper_gait("25rad").alpha_dot(t[idx])
    assert np.all(U * tangent[:, 0] + V * tangent[:, 1] > 0)
    ex.set(reading="deg", phase=25.0)


def test_amplitude_slider_scales_the_gait(explorer):
    ex = explorer
    ex.controls["amplitude"].value = 20.0
    g = geomech.paper_gait("25deg", amplitude_deg=20.0)
    t, a = connection_fields.gait_curve(g, 256)
    np.testing.assert_allclose(np.column_stack(ex.gait_line.get_data()), np.degrees(a), atol=1e-12)
    net = ex.model()["net"]
    np.testing.assert_allclose(net, geomech.KinematicSnake.paper().simulate(g).net_displacement(), atol=1e-8)
    ex.set(amplitude=40.0)


def test_out_of_range_and_bad_choices(explorer):
    ex = explorer
    applied = ex.set(amplitude=200.0)
    assert applied["amplitude"] == 80.0 and "clamped to 80" in ex.status.value
    ex.set(amplitude=40.0)
    assert ex.status.value == ""
    with pytest.raises(ValueError, match="'component' must be one of"):
        ex.set(component="z")
    with pytest.raises(ValueError, match="'reading' must be one of"):
        SnakeGaitExplorer(reading="grad")
    with pytest.raises(TypeError, match="unknown parameter"):
        ex.set(speed=1.0)
    with pytest.raises(TypeError, match="'snake' must be a KinematicSnake"):
        SnakeGaitExplorer(snake="snake")


def test_a_gait_that_cannot_be_simulated_is_reported(explorer, monkeypatch):
    ex = explorer

    def refuse(*args, **kwargs):
        raise ValueError("KinematicSnake.simulate: argument 'gait' crosses the singular set D = 0 (test)")

    monkeypatch.setattr(ex.snake, "simulate", refuse)
    ex._cache.clear()
    ex.set(phase=10.0)
    assert ex.model()["trajectory"] is None
    assert "cannot be simulated" in ex.status.value and "no motion" in ex.text.get_text()
    monkeypatch.undo()
    ex._cache.clear()
    ex.set(phase=25.0)
    assert ex.model()["trajectory"] is not None


def test_update_shows_one_output(explorer):
    assert len(explorer.output.outputs) == 1
