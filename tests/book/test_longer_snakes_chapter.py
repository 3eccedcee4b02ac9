"""The chapter "Longer snakes": its figures and its explorer draw what the library computes."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech.locomotion.gaits import serpenoid_gait
from geomech.locomotion.reconstruction import check_gait
from geomech_book.drawing import link_segments
from geomech_book.explorers.base import redrawn_artists
from geomech_book.explorers.longer_snakes import LongerSnakeExplorer
from geomech_book.figures import longer_snakes as figures


# ---------------------------------------------------------------------- the chapter's snakes and gaits
def test_snakes_and_symmetry_of_their_spans():
    assert {name: figures.span_is_symmetric(figures.make_snake(name)) for name in figures.SNAKES} == {
        "N3 equal 123": True, "N4 equal 123": True, "N4 equal 124": False, "N4 tapered 124": False,
        "N5 equal 135": True, "N5 equal 234": True, "N5 palindromic 135": True, "N5 tapered 135": False}
    assert figures.span_is_symmetric(geomech.KinematicSnake([1.3, 0.8, 1.3, 0.5], wheels=(1, 2, 3)))
    assert not figures.span_is_symmetric(geomech.KinematicSnake([1.0] * 5, wheels=(1, 2, 5)))
    with pytest.raises(ValueError, match=r"make_snake: argument 'name' must be one of"):
        figures.make_snake("N6")


def test_gait_for_picks_the_gait_the_snake_can_follow():
    for name in figures.SNAKES:
        snake = figures.make_snake(name)
        gait = figures.gait_for(snake)
        assert check_gait(snake, gait, samples=256).ok
        assert (gait.offset == 0).all() == figures.span_is_symmetric(snake)


def test_comparison_rows_are_the_simulations():
    rows = figures.comparison()
    assert len(rows) == len(figures.SNAKES)
    for row in rows:
        snake = figures.make_snake(row["name"])
        assert row["removable"] == row["symmetric"] and row["crossings"] == 2
        gait = figures.zero_mean_gait(snake) if row["gait"] == "zero-mean" else figures.offset_gait(snake)
        np.testing.assert_allclose(row["net"], snake.simulate(gait, steps_per_period=256).net_displacement(), atol=1e-12)
        assert row["per_length"] == pytest.approx(row["distance"] / snake.link_lengths.sum())
    table = figures.comparison_table(rows)
    assert table.count("\n") == len(rows) + 1 and "| N5 equal 135 | 1, 3, 5 | yes | 2 times, removable |" in table


# ---------------------------------------------------------------------- figures
def test_serpenoid_figure():
    fig = figures.serpenoid_figure()
    d = fig.data
    np.testing.assert_allclose(d["alpha"], d["gait"].alpha(d["t"]), atol=0)
    snake = figures.make_snake("N5 equal 135")
    for tk, seg in zip(d["instants"], d["segments"]):
        np.testing.assert_allclose(seg, link_segments(snake, d["gait"].alpha(tk)), atol=1e-15)


def test_slices_pass_through_the_first_meeting_with_d_zero():
    fig = figures.slices_figure()
    removable = {}
    for name, d in fig.data.items():
        snake = figures.make_snake(name)
        assert abs(snake.constraint_determinant(d["at"])) < 1e-9
        np.testing.assert_allclose(d["at"], check_gait(snake, figures.zero_mean_gait(snake), samples=512).alpha_at_crossings[0])
        removable[name] = bool(d["report"].removable[0])
    assert removable == {"N3 equal 123": True, "N4 equal 124": False, "N5 equal 135": True, "N5 tapered 135": False}


def test_stacked_slices_lie_on_the_singular_set():
    fig = figures.singular_stack_figure()
    for name, levels in fig.data.items():
        snake = figures.make_snake(name)
        for c, curves in levels.items():
            assert curves
            for curve in curves:
                shapes = np.zeros((len(curve), snake.n_joints))
                shapes[:, :2], shapes[:, 2:] = curve, math.radians(c)
                # the traced level set, to the grid's resolution (1/60 of 80 degrees)
                assert np.abs(snake.constraint_determinant(shapes)).max() < 2e-2 * snake.length_scale


def test_determinant_figure_removable_versus_poles():
    fig = figures.determinant_figure()
    for name, d in fig.data.items():
        snake = figures.make_snake(name)
        gait = figures.zero_mean_gait(snake)
        np.testing.assert_allclose(d["D"], snake.constraint_determinant(gait.alpha(d["t"])) / snake.length_scale)
        small = d["s"] < 1e-6  # closest to t*, where the pole term dominates
        slope = np.polyfit(np.log(d["s"][small]), np.log(d["speed"][small]), 1)[0]
        if d["removable"].all():
            assert abs(slope) < 1e-2 and np.ptp(d["speed"][small]) < 1e-3
        else:
            assert slope == pytest.approx(-1.0, abs=0.05)


def test_motion_figure_trajectories_are_the_simulations():
    fig = figures.motion_figure()
    for (name, kind), tr in fig.data.items():
        snake = figures.make_snake(name)
        ref = snake.simulate(tr.gait, periods=tr.periods, steps_per_period=256)
        np.testing.assert_allclose(tr.g.xy_theta(), ref.g.xy_theta(), atol=1e-13)
        if kind == "zero-mean":
            assert abs(tr.net_displacement()[2]) < 1e-12 and abs(tr.net_displacement()[1]) < 1e-12
        else:
            assert abs(tr.net_displacement()[2]) > 0.1


def test_speed_figure_values():
    fig = figures.speed_figure(lags_deg=(30, 60, 150))
    snake5 = figures.make_snake("N5 equal 135")
    net = snake5.simulate(serpenoid_gait(4, figures.AMPLITUDE, math.radians(60)), steps_per_period=256).net_displacement()
    assert fig.data["N5 equal 135"][1] == pytest.approx(math.hypot(net[0], net[1]), abs=1e-12)
    assert fig.data["N5 equal 135"][1] == pytest.approx(5.0124, abs=1e-4)
    assert fig.data["N3 equal 123"][2] < fig.data["N5 equal 135"][2]  # at 150 degrees the longer snake goes further


# ---------------------------------------------------------------------- the explorer
# ---------------------------------------------------------------------- curvature and gait design
def test_curvature_figure_draws_the_library_curvature():
    fig = figures.curvature_figure(n=11)
    d, snake = fig.data, figures.make_snake("N5 equal 135")
    assert d["F"].shape == (11, 11, 3, 4, 4)
    np.testing.assert_array_equal(d["grid"][..., 2:], np.broadcast_to(d["at"][2:], (11, 11, 2)))
    np.testing.assert_array_equal(d["F"], geomech.locomotion.connection_fields.curvature(snake, d["grid"]))
    mesh = fig.axes[1].collections[0]  # F^x_23
    np.testing.assert_array_equal(np.ma.filled(mesh.get_array(), np.nan).ravel(), d["F"][..., 0, 1, 2].ravel())


@pytest.fixture(scope="module")
def designs():
    return figures.designed_gaits()


def test_designed_gaits_are_better_than_their_start_and_simulated(designs):
    assert [r["name"] for r in designs] == list(figures.DESIGNS)
    for r in designs:
        d, snake = r["design"], r["snake"]
        assert d.value >= d.start_values.max() and d.limit_margin >= 0 and d.singular_margin >= -0.01
        np.testing.assert_allclose(r["net_optimum"], snake.simulate(d.gait, steps_per_period=256).net_displacement(),
                                   atol=1e-12)
        assert r["efficiency_optimum"] == pytest.approx(r["net_optimum"][0] / geomech.path_length(d.gait))
        assert check_gait(snake, r["serpenoid"]).ok
    four = designs[0]
    assert four["net_optimum"][0] > 5 * four["net_serpenoid"][0]  # the offset serpenoid is slow
    table = figures.design_table(designs)
    assert table.count("\n") == 2 * len(designs) + 1 and "| N4 equal 124 | offset serpenoid |" in table
    # optimizer results (and the serpenoids beside them) to 3 significant digits, tiny values as 0.00
    assert "| N5 equal 135 | zero-mean serpenoid | (5.01, 0.00, 0.00) | 1.08 |" in table
    x = designs[0]["net_optimum"][0]
    assert f"| N4 equal 124 | optimum (order 1) | ({figures._significant(x)}, " in table
    assert figures._significant(7.30043) == "7.30" and figures._significant(0.011679) == "0.0117"


def test_design_figure_draws_the_optimum_and_its_motion(designs):
    fig = figures.design_figure(designs[0], periods=2, steps_per_period=64)
    d = fig.data
    np.testing.assert_array_equal(d["optimum"], designs[0]["design"].gait.alpha(d["t"]))
    np.testing.assert_array_equal(d["serpenoid"], designs[0]["serpenoid"].alpha(d["t"]))
    tr = designs[0]["snake"].simulate(designs[0]["design"].gait, periods=2, steps_per_period=64)
    np.testing.assert_allclose(d["trajectory"].x, tr.x, atol=1e-12)
    path = fig.axes[1].lines[-1].get_xydata()
    np.testing.assert_allclose(path, np.column_stack([tr.x, tr.y]), atol=1e-12)


@pytest.fixture(scope="module")
def explorer():
    return LongerSnakeExplorer()


def test_explorer_defaults_draw_the_simulated_motion(explorer):
    ex = explorer
    ex.set(snake="N5 equal 135", amplitude=30.0, phase_lag=60.0, bend=0.0, turn=0.0, cycles=2.0)
    m = ex.model()
    snake = figures.make_snake("N5 equal 135")
    ref = snake.simulate(figures.zero_mean_gait(snake), periods=2, steps_per_period=ex.STEPS_PER_PERIOD)
    np.testing.assert_allclose(np.column_stack(ex.path_line.get_data()), np.column_stack([ref.x, ref.y]), atol=1e-13)
    np.testing.assert_allclose(m["net"], ref.net_displacement(), atol=1e-13)
    assert "5.0124" in ex.text.get_text() and "removably" in ex.text.get_text()
    end = np.asarray(ex.end_snakes["N5 equal 135"].links[2].get_xydata())
    fr = snake.frames(ref.alpha[-1], ref.g[-1])
    np.testing.assert_allclose(end, [fr["f3"].translation(), fr["h3"].translation()], atol=1e-12)
    visible = {n: art.links[0].get_visible() for n, art in ex.end_snakes.items()}
    assert [n for n, v in visible.items() if v] == ["N5 equal 135"]
    t, d = ex.d_line.get_data()
    np.testing.assert_allclose(d, snake.constraint_determinant(m["gait"].alpha(t)) / snake.length_scale, atol=1e-14)
    assert len(ex.removable_marks.get_data()[0]) == 3 and len(ex.pole_marks.get_data()[0]) == 0


def test_explorer_reports_a_pole_and_draws_no_motion(explorer):
    ex = explorer
    ex.set(snake="N4 equal 124")
    m = ex.model()
    assert m["trajectory"] is None and m["net"] is None and "pole" in m["error"]
    assert "cannot follow" in ex.text.get_text()
    assert len(ex.path_line.get_data()[0]) == 0 and len(ex.pole_marks.get_data()[0]) >= 2
    assert not any(art.links[0].get_visible() for art in ex.end_snakes.values())
    ex.set(phase_lag=120.0)  # the isolated exception
    assert ex.model()["trajectory"] is not None and ex.end_snakes["N4 equal 124"].links[0].get_visible()


def test_explorer_bend_turn_and_cache(explorer):
    ex = explorer
    ex.set(snake="N4 tapered 124", amplitude=20.0, phase_lag=-60.0, bend=60.0, turn=0.0, cycles=3.0)
    snake = figures.make_snake("N4 tapered 124")
    tr = ex.model()["trajectory"]
    ref = snake.simulate(figures.offset_gait(snake), periods=3, steps_per_period=ex.STEPS_PER_PERIOD)
    np.testing.assert_allclose(tr.g.xy_theta(), ref.g.xy_theta(), atol=1e-13)
    assert ex.model()["trajectory"] is tr  # cached
    ex.set(turn=4.0)
    np.testing.assert_allclose(ex.model()["gait"].offset, np.radians(60.0) * np.array([1, 1, -1]) + np.radians(4.0))
    ex.set(snake="N5 equal 135", amplitude=30.0, phase_lag=60.0, bend=0.0, turn=0.0, cycles=2.0)


def test_explorer_clamps_and_refuses(explorer):
    ex = explorer
    assert ex.set(cycles=10.0)["cycles"] == 6.0 and "clamped to 6" in ex.status.value
    ex.set(cycles=2.0)
    assert ex.status.value == ""
    with pytest.raises(ValueError, match=r"argument 'snake' must be one of"):
        ex.set(snake="N7")
    with pytest.raises(ValueError, match=r"LongerSnakeExplorer.set: parameter 'amplitude' must be a finite real number"):
        ex.set(amplitude=float("nan"))
    with pytest.raises(TypeError, match=r"LongerSnakeExplorer: unknown parameter"):
        LongerSnakeExplorer(speed=3.0)


def test_every_control_changes_the_picture(explorer):
    ex = explorer
    ex.set(snake="N5 equal 135", amplitude=30.0, phase_lag=60.0, bend=0.0, turn=0.0, cycles=2.0)
    before = ex.render_png()
    for name, value in (("amplitude", 25.0), ("phase_lag", 70.0), ("bend", 10.0), ("turn", 2.0), ("cycles", 3.0)):
        ex.set(**{name: value})
        after = ex.render_png()
        assert after != before, name
        before = after
    ex.set(snake="N5 equal 135", amplitude=30.0, phase_lag=60.0, bend=0.0, turn=0.0, cycles=2.0)


def test_explorer_blits_while_the_limits_stay(explorer):
    ex = explorer
    ex.set(snake="N5 equal 135", amplitude=30.0, phase_lag=60.0, bend=0.0, turn=0.0, cycles=2.0)
    key = ex.static_key()
    ex.set(amplitude=31.0)
    assert ex.static_key() == key  # a small change keeps the axes: only the curves, snakes and texts are drawn
    redrawn = redrawn_artists(ex.figure, ex.dynamic_artists())
    assert ex.path_line in redrawn and ex.d_line in redrawn and ex.text in redrawn
    assert not {ex.axes, ex.d_axes, ex.axes.xaxis, ex.axes.yaxis, ex.d_axes.yaxis, ex.d_axes.xaxis} & set(redrawn)
    ex.set(cycles=6.0)  # a longer path: the limits move to hold it
    assert ex.static_key() != key
    (x_lo, x_hi), (y_lo, y_hi) = ex.axes.get_xlim(), ex.axes.get_ylim()
    x, y = ex.path_line.get_data()
    assert x_lo < x.min() and x.max() < x_hi and y_lo < y.min() and y.max() < y_hi
    assert x_hi - x_lo == pytest.approx(y_hi - y_lo)  # square, so the equal-aspect box keeps its place
    ex.set(snake="N5 equal 135", amplitude=30.0, phase_lag=60.0, bend=0.0, turn=0.0, cycles=2.0)
