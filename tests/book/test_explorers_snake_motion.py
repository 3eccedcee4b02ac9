"""The motion explorer: its path, cycle poses and time series are the simulated motion."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech_book.explorers.snake_motion import SnakeMotionExplorer

PAPER = geomech.KinematicSnake.paper()


@pytest.fixture(scope="module")
def explorer():
    return SnakeMotionExplorer()


def test_defaults_draw_three_cycles_of_the_paper_gait(explorer):
    ex = explorer
    ex.set(amplitude=40.0, phase=25.0, cycles=3.0, reading="deg")
    m = ex.model()
    tr = m["trajectory"]
    ref = PAPER.simulate(geomech.paper_gait("25deg"), periods=3, steps_per_period=128)
    np.testing.assert_allclose(np.column_stack(ex.path_line.get_data()), np.column_stack([ref.x, ref.y]), atol=1e-14)
    for ln, val in zip(ex.time_lines, (ref.x, ref.y, np.degrees(ref.theta))):
        np.testing.assert_allclose(ln.get_data()[1], val, atol=1e-12)
    # g(kT) markers and g(nT) = g(T)^n
    gk = ref.g[np.arange(4) * 128]
    np.testing.assert_allclose(np.column_stack(ex.cycle_markers.get_data()), gk.translation(), atol=1e-14)
    assert m["power_error"] < 1e-12
    np.testing.assert_allclose(m["net"], [0.6162416739, 0.0476119981, 0.0], atol=1e-8)
    np.testing.assert_allclose(gk[3].translation(), 3 * np.array([0.6162416739, 0.0476119981]), atol=1e-7)
    # the snakes drawn at t = kT (three visible), the last in colour at t = 3T
    visible = [s.links[0].get_visible() for s in ex.snakes]
    assert visible == [True] * 3 + [False] * (ex.MAX_CYCLES - 3)
    last = np.asarray(ex.snake_last.links[1].get_xydata())
    fr = PAPER.frames(tr.alpha[-1], tr.g[-1])
    np.testing.assert_allclose(last, [fr["f2"].translation(), fr["h2"].translation()], atol=1e-12)
    assert "0.6162" in ex.text.get_text()


def test_cycles_slider(explorer):
    ex = explorer
    ex.controls["cycles"].value = 5.0
    tr = ex.model()["trajectory"]
    assert len(tr) == 5 * 128 + 1
    assert [s.links[0].get_visible() for s in ex.snakes][:6] == [True] * 5 + [False]
    np.testing.assert_allclose(ex.cycle_markers.get_data()[0][-1], 5 * 0.6162416739, atol=1e-7)
    ex.set(cycles=3.0)


def test_reading_dropdown(explorer):
    ex = explorer
    ex.choices["reading"].value = "rad"
    m = ex.model()
    assert m["gait"].phase == 25.0
    np.testing.assert_allclose(m["net"], [-0.1847116644, 0.0042848873, 0.0], atol=1e-8)
    assert ex.cycle_markers.get_data()[0][-1] < 0  # backwards
    ex.set(reading="deg")


def test_clamping_and_bad_input(explorer):
    ex = explorer
    assert ex.set(cycles=10.0)["cycles"] == 6.0
    assert "clamped to 6" in ex.status.value
    ex.set(cycles=3.0)
    assert ex.status.value == ""
    with pytest.raises(ValueError, match="'reading' must be one of"):
        ex.set(reading="gradians")
    with pytest.raises(ValueError, match="must have three links"):
        SnakeMotionExplorer(snake=geomech.KinematicSnake([1, 1, 1, 1], wheels=(1, 2, 4)))


def test_a_gait_that_cannot_be_simulated_is_reported(explorer, monkeypatch):
    ex = explorer

    def refuse(*args, **kwargs):
        raise ValueError("KinematicSnake.simulate: argument 'gait' meets the singular set (test)")

    monkeypatch.setattr(ex.snake, "simulate", refuse)
    ex._cache.clear()
    ex.set(phase=12.0)
    assert ex.model()["trajectory"] is None and "cannot be simulated" in ex.status.value
    assert not ex.snakes[0].links[0].get_visible()
    monkeypatch.undo()
    ex._cache.clear()
    ex.set(phase=25.0)
    assert ex.snakes[0].links[0].get_visible()
