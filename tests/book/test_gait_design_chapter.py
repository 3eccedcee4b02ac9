"""The gait-design chapter's figures and explorer draw what the library computes.

The designs are small (orders 1 and 2, coarse samples, few iterations): the figures and the
explorer only draw them, so their quality does not matter here.
"""

from __future__ import annotations

import ast
import io
import math
import pathlib

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from PIL import Image

import geomech
from geomech.locomotion import connection_fields
from geomech.locomotion.gait_design import OBJECTIVES, design_gait, first_order_objective
from geomech_book.explorers.gait_design import GaitDesignExplorer
from geomech_book.drawing import link_segments
from geomech_book.figures import gait_design as figures
from geomech_book.plotting import jshtml

SNAKE = geomech.KinematicSnake.paper()
LIMIT, MARGIN = math.radians(figures.LIMIT_DEG), math.radians(figures.MARGIN_DEG)


@pytest.fixture(scope="module")
def designs():
    return {(objective, order): design_gait(SNAKE, objective, order, samples=48, iterations=8, refine=2)
            for objective in OBJECTIVES for order in (1, 2)}


@pytest.fixture(scope="module")
def explorer(designs):
    return GaitDesignExplorer(designs)


def _degrees_curve(gait):
    return np.degrees(connection_fields.gait_curve(gait, 256)[1])


def test_design_space_shows_the_height_function_margin_and_limits():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    data = figures.draw_design_space(ax, SNAKE, n=31)
    np.testing.assert_allclose(data["height"], connection_fields.height_functions(SNAKE, data["grid"])[..., 0])
    assert list(data["margin"].levels) == [figures.MARGIN_DEG]
    square = data["limits"].get_xydata()
    assert np.abs(square).max() == figures.LIMIT_DEG and len(square) == 5
    plt.close(fig)


def test_progress_figure_draws_each_iterate(designs):
    d = designs["displacement", 2]
    fig = figures.progress_figure({"d": d})
    history, estimates, feasible = fig.data["d"]
    np.testing.assert_array_equal(history, d.history)
    ax = fig.axes[0]
    line, dots, crosses = ax.lines[:3]
    np.testing.assert_array_equal(line.get_ydata(), d.estimates)
    np.testing.assert_array_equal(dots.get_ydata(), d.history[d.feasible])
    assert len(crosses.get_ydata()) == int((~d.feasible).sum())


def test_gaits_figure_draws_the_gaits_in_degrees(designs):
    gaits = {"paper's gait": geomech.paper_gait(), "efficiency optimum": designs["efficiency", 1].gait}
    fig = figures.gaits_figure(gaits, SNAKE)
    for label, gait in gaits.items():
        np.testing.assert_allclose(np.column_stack(fig.data["gaits"][label]["line"].get_data()), _degrees_curve(gait))
    assert fig.data["gaits"]["paper's gait"]["line"].get_color() == figures.COLORS["paper"]


def test_triangle_bound_bounds_the_first_order_displacement_of_a_simple_loop(designs):
    bound = figures.triangle_bound(SNAKE, LIMIT, MARGIN)
    assert bound == pytest.approx(figures.triangle_bound(SNAKE, LIMIT, MARGIN, n=401), rel=1e-2)
    for order in (1, 2):
        gait = designs["displacement", order].gait
        assert connection_fields.winding_numbers(gait, connection_fields.shape_grid(LIMIT, 41)).min() >= -1
        assert first_order_objective(SNAKE, gait)[0] < bound


def test_orders_figure_reports_the_values_by_order(designs):
    fig = figures.orders_figure(designs, SNAKE)
    assert fig.data["orders"] == [1, 2]
    for objective in OBJECTIVES:
        assert fig.data["values"][objective] == [designs[objective, o].value for o in (1, 2)]


def test_motion_animation_simulates_each_gait(designs):
    gaits = {"paper's gait": geomech.paper_gait(), "displacement optimum": designs["displacement", 1].gait}
    anim, fig = figures.motion_animation(gaits, SNAKE, frames=4, steps_per_period=64)
    for label, gait in gaits.items():
        np.testing.assert_allclose(fig.data["trajectories"][label].net_displacement(),
                                   SNAKE.simulate(gait, steps_per_period=64).net_displacement(), atol=1e-14)
    assert fig.data["frame_index"].tolist() == [0, 16, 32, 48, 64]
    anim._func(2)  # draw frame 2
    tr = fig.data["trajectories"]["displacement optimum"]
    path, art = fig.data["artists"]["displacement optimum"]
    np.testing.assert_allclose(art.links[1].get_xydata(), link_segments(SNAKE, tr.alpha[32], tr.g[32])[1], atol=1e-12)
    np.testing.assert_allclose(path.get_xdata(), tr.x[:33])
    assert len(jshtml(anim, alt="snakes crawling")) < 300_000
    with pytest.raises(ValueError, match="motion_animation: argument 'steps_per_period'"):
        figures.motion_animation(gaits, SNAKE, frames=5, steps_per_period=64)


def test_explorer_defaults_show_the_highest_order_displacement_optimum(explorer, designs):
    ex = explorer
    ex.set(order=2, objective="displacement", time=0.0)
    d = designs["displacement", 2]
    np.testing.assert_allclose(np.column_stack(ex.gait_line.get_data()), _degrees_curve(d.gait), atol=1e-12)
    tr = ex.model()["trajectory"]
    np.testing.assert_allclose(np.column_stack(ex.path_line.get_data()), np.column_stack([tr.x, tr.y]))
    np.testing.assert_allclose(tr.net_displacement(), d.net, atol=1e-4 * np.abs(d.net).max())  # 240 vs 64 steps
    assert f"{d.value:.4f}" in ex.text.get_text()


def test_explorer_controls_switch_the_design_and_move_the_snake(explorer, designs):
    ex = explorer
    ex.choices["objective"].value = "efficiency"  # as a user would
    ex.controls["order"].value = 1.0
    d = designs["efficiency", 1]
    np.testing.assert_allclose(np.column_stack(ex.gait_line.get_data()), _degrees_curve(d.gait), atol=1e-12)
    assert ex.gait_line.get_color() == figures.COLORS["efficiency"]
    ex.set(time=0.5)
    m = ex.model()
    assert m["index"] == ex.STEPS_PER_PERIOD // 2
    np.testing.assert_allclose(np.column_stack(ex.marker.get_data())[0], np.degrees(d.gait.alpha(np.pi)), atol=1e-9)
    np.testing.assert_allclose(ex.snake_now.data["alpha"], m["alpha"])
    ex.set(order=1, objective="displacement", time=0.0)


def test_explorer_clamps_and_refuses(explorer, designs):
    ex = explorer
    assert ex.set(order=7.0)["order"] == 2.0 and "clamped to 2" in ex.status.value
    with pytest.raises(TypeError, match="GaitDesignExplorer.set: parameter 'time' must be a finite real number"):
        ex.set(time="late")
    with pytest.raises(ValueError, match="GaitDesignExplorer.set: argument 'objective' must be one of"):
        ex.set(objective="speed")
    with pytest.raises(TypeError, match="GaitDesignExplorer: argument 'designs' must be a non-empty dict"):
        GaitDesignExplorer({})
    with pytest.raises(ValueError, match=r"GaitDesignExplorer: argument 'designs' lacks \[\('efficiency', 1\)\]"):
        GaitDesignExplorer({("displacement", 1): designs["displacement", 1]})
    ex.set(order=1.0)


def _pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def test_explorer_blitted_redraw_has_the_pixels_of_a_full_draw(explorer):
    ex = explorer
    for change in ({"order": 2.0}, {"time": 0.35}, {"objective": "efficiency"}, {"order": 1.0}):
        ex.set(**change)
        blitted = _pixels(ex.render_png())
        fig = ex.figure
        dpi, fig.dpi = fig.dpi, ex.PNG_DPI
        try:
            fig.canvas.draw()
            full = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
        finally:
            fig.dpi = dpi
        assert blitted.shape == full.shape and np.array_equal(blitted, full), change
    ex.set(order=1.0, time=0.0, objective="displacement")


def test_without_designs_the_explorer_uses_quick_ones():
    ex = GaitDesignExplorer(order=1e9)  # as the generic explorer tests build it
    assert ex.values["order"] == 3.0 and "clamped to 3" in ex.status.value
    assert set(ex.designs) == {(o, n) for o in OBJECTIVES for n in (1, 2, 3)}
    assert ex.designs["displacement", 3].value > ex.designs["displacement", 1].value


# ---------------------------------------------------------------- the chapter's text under perturbation
# The simulated stage of design_gait ends in one of several nearby local optima of the sampled problem; which one
# depends on the last bits of the arithmetic (another CPU's sin and exp). These perturbations of the simulated
# objective in its 13th digit are known to move several of the chapter's optima (asserted below), so the chapter
# must show each optimum only to the digits that survive them: re-run it perturbed and compare what nbval compares.
CHAPTER = pathlib.Path(__file__).resolve().parents[2] / "book" / "gait_design.ipynb"
NBVAL_SKIPPED = {"image/png", "image/jpeg", "application/vnd.jupyter.widget-view+json"}  # as nbval (no nbdime)
PERTURBATIONS = {"plus 1e-13": "value + 1e-13", "times 1 - 1e-13": "value * (1 - 1e-13)"}
PROBES = [("displacement", 1), ("displacement", 2), ("efficiency", 2), ("efficiency", 3)]


def _compared(cell) -> list:
    """What nbval compares in a code cell's outputs: stream text and every data type but images and widgets."""
    if "nbval-ignore-output" in cell.metadata.get("tags", []):
        return []
    out = []
    for o in cell.outputs:
        if o.output_type == "stream" and out and out[-1][0] == o.name:  # nbval coalesces streams, as Jupyter prints
            out[-1] = (o.name, out[-1][1] + o.text)
        elif o.output_type == "stream":
            out.append((o.name, o.text))
        elif "data" in o:
            out.append(sorted((k, v) for k, v in o.data.items() if k not in NBVAL_SKIPPED))
    return out


@pytest.mark.parametrize("perturbation", sorted(PERTURBATIONS))
def test_the_chapter_shows_only_what_a_perturbation_of_the_objective_leaves_unchanged(perturbation):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    stored = nbformat.read(CHAPTER, 4)
    run = nbformat.read(CHAPTER, 4)
    patch = ("from geomech.locomotion import gait_design as _gd\n_simulated = _gd._Problem.simulated\n"
             f"_gd._Problem.simulated = lambda self, x: (lambda value: {PERTURBATIONS[perturbation]})(_simulated(self, x))")
    for cell in run.cells:  # the animation only displays (its output is ignored); skip its cost
        if cell.cell_type == "code" and "nbval-ignore-output" in cell.metadata.get("tags", []):
            cell.source = ""
    probe = f"print(repr([designs[key].value for key in {PROBES!r}]))"
    run.cells = [nbformat.v4.new_code_cell(patch)] + run.cells + [nbformat.v4.new_code_cell(probe)]
    nbclient.NotebookClient(run, timeout=600, resources={"metadata": {"path": str(CHAPTER.parent)}}).execute()
    moved = ast.literal_eval(run.cells[-1].outputs[0].text)  # the perturbed optima: at least one must differ from the plain run
    plain = [design_gait(SNAKE, objective, order, limit=LIMIT, margin=MARGIN).value for objective, order in PROBES]
    assert moved != plain, "the perturbation no longer moves any optimum: choose one that does"
    code = [c for c in stored.cells if c.cell_type == "code"]
    changed = [f"code cell {index} ({got.source[:60]!r}...):\n  stored {_compared(want)}\n  now    {_compared(got)}"
               for index, (want, got) in enumerate(zip(code, [c for c in run.cells[1:-1] if c.cell_type == "code"]))
               if _compared(got) != _compared(want)]
    assert not changed, "\n".join(changed)
