"""The snake explorer app (``make app``): controls drive the figure as the model says."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import EllipseGait, KinematicSnake
from geomech_book.explorers.app import SnakeApp


def _snake_xy(app):
    return np.concatenate([ln.get_xydata() for ln in app.snake_end.links])


def test_ellipse_gait_is_simulated_and_drawn():
    app = SnakeApp(family="ellipse", c1=30.0, c2=-30.0, a=20.0, b=12.0, tilt=45.0)
    m = app.model()
    assert isinstance(m["gait"], EllipseGait)
    expected = KinematicSnake.paper().simulate(m["gait"], steps_per_period=SnakeApp.STEPS_PER_PERIOD)
    np.testing.assert_allclose(m["net"], expected.net_displacement(), atol=1e-12)
    t, curve = m["curve"]
    np.testing.assert_allclose(np.column_stack(app.gait_line.get_data()), np.degrees(curve), atol=1e-12)


def test_time_slider_moves_the_snake_along_its_cycle():
    app = SnakeApp()
    app.set(time=100.0)
    at_end = _snake_xy(app).copy()
    app.controls["time"].value = 50.0
    m = app.model()
    tr, k = m["trajectory"], m["time_index"]
    assert k == round(0.5 * (len(tr) - 1))
    assert not np.allclose(_snake_xy(app), at_end)
    # the body link drawn is the simulated pose of the middle link at sample k
    from geomech_book.figures.snake_frames import link_segments

    body = np.asarray(app.snake_end.links[1].get_xydata())
    np.testing.assert_allclose(body, link_segments(app.snake, tr.alpha[k], tr.g[k])[1], atol=1e-12)


def test_switching_family_changes_the_gait_and_the_displacement():
    app = SnakeApp()
    paper_net = app.model()["net"].copy()
    app.set(family="ellipse")
    assert app.model()["family"] == "ellipse"
    assert not np.allclose(app.model()["net"], paper_net)


def test_out_of_range_and_bad_choices():
    app = SnakeApp()
    app.set(a=100.0)
    assert app.controls["a"].value == 45.0 and "clamped to 45" in app.status.value
    with pytest.raises((ValueError, TypeError)):
        app.set(family="spiral")
