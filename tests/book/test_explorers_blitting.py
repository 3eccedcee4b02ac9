"""Blitted redraws: the PNG of a control change has the pixels of a full draw of the figure.

An explorer that lists :meth:`~geomech_book.explorers.base.Explorer.dynamic_artists` draws
only those (and what a full draw paints after them) over a kept background; these tests
drive every control and dropdown and compare the PNG's pixels with a full draw of the same
figure at the same resolution: equal in 2-D; with a 3-D axes, up to ``THREE_D_PIXELS`` differ
(where two blitted curves cross, the depth order of a full draw is not kept). Every explorer of
:func:`geomech_book.explorers.all_explorers` that lists dynamic artists takes part.
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from geomech_book.explorers import all_explorers
from geomech_book.explorers.app import SnakeApp
from geomech_book.explorers.base import Explorer, axes_content, redrawn_artists
from geomech_book.explorers.lifted import LiftedActionsExplorer
from geomech_book.explorers.snake_gaits import SnakeGaitExplorer

#: Every explorer that lists its dynamic artists (a new one joins by itself).
BLITTED = tuple(cls for cls in all_explorers().values() if cls.dynamic_artists is not Explorer.dynamic_artists)
#: Pixels that may differ in a figure with a 3-D axes (depth order where blitted curves cross).
THREE_D_PIXELS = 40


def _png_pixels(ex) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(ex.render_png())).convert("RGB"))


def _full_draw_pixels(ex) -> np.ndarray:
    fig = ex.figure
    dpi, fig.dpi = fig.dpi, ex.PNG_DPI
    try:
        fig.canvas.draw()
        return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    finally:
        fig.dpi = dpi


def _changes(ex):
    """Each slider to three values (the middle twice: a change that moves nothing), then each dropdown."""
    for name, (_, lo, hi, _, _) in ex.PARAMETERS.items():
        for f in (0.15, 0.5, 0.5, 0.95):
            yield {name: lo + (hi - lo) * f}
    for name, (_, options, default) in getattr(ex, "CHOICES", {}).items():
        for _, value in options:
            yield {name: value}
        yield {name: default}
    if isinstance(ex, LiftedActionsExplorer):
        yield from ({"action": "right"}, {"beta": 0.4}, {"action": "left"})


@pytest.mark.parametrize("cls", BLITTED, ids=lambda c: c.__name__)
def test_every_change_draws_the_pixels_of_a_full_draw(cls):
    ex = cls()
    assert ex.dynamic_artists(), "this explorer is expected to blit"
    # A 3-D axes sorts its artists by depth as it draws; blitted, they are drawn in the listed
    # order, so where two blitted curves cross, the one in front may differ: a few pixels.
    allowed = THREE_D_PIXELS if any(getattr(ax, "name", "") == "3d" for ax in ex.figure.axes) else 0
    try:
        for values in _changes(ex):
            ex.set(**values)
            got, full = _png_pixels(ex), _full_draw_pixels(ex)
            assert got.shape == full.shape
            differ = np.any(got != full, axis=-1)
            assert differ.sum() <= allowed, f"{cls.__name__}.set({values}): {int(differ.sum())} pixels differ"
    finally:
        plt.close(ex.figure)


def test_a_gait_explorer_redraws_the_field_only_when_its_component_changes():
    ex = SnakeGaitExplorer()
    key = ex.static_key()
    ex.set(amplitude=30.0)
    assert ex.static_key() == key
    ex.set(component="theta")
    assert ex.static_key() != key
    plt.close(ex.figure)


def test_the_app_redraws_only_the_snake_while_the_motion_stays():
    app = SnakeApp()
    app.set(time=40.0)
    snake = set(app.snake_end.links)
    redrawn = redrawn_artists(app.figure, app.dynamic_artists())
    assert snake <= set(redrawn) and app.axes[1] not in redrawn and app.quiver not in redrawn
    app.set(amplitude=30.0)  # a new gait: the motion panel is redrawn whole
    assert app.axes[1] in redrawn_artists(app.figure, app.dynamic_artists())
    plt.close(app.figure)


def test_redrawn_artists_add_what_a_full_draw_paints_after_the_listed_ones():
    fig, (ax, bx) = plt.subplots(1, 2)
    (low,) = ax.plot([0, 1], [0, 1], zorder=1)
    (moving,) = ax.plot([0, 1], [1, 0], zorder=2, label="moving")
    (high,) = ax.plot([0, 1], [0.5, 0.5], zorder=3)
    legend = ax.legend()
    out = redrawn_artists(fig, [moving])
    # the axis (zorder 1.5) and the first line are under the moving line: kept; the rest is redrawn
    assert out[0] is moving and high in out and legend in out
    assert low not in out and ax.xaxis not in out
    # the axes drawn after the first one are redrawn whole
    assert bx in out
    # a listed axes is redrawn whole, and nothing of the axes before it
    assert redrawn_artists(fig, [bx]) == [bx]
    plt.close(fig)


def test_axes_content_leaves_out_ticks_spines_title_and_legend():
    fig, ax = plt.subplots()
    (line,) = ax.plot([0, 1], [0, 1], label="a")
    text = ax.text(0.5, 0.5, "t")
    ax.set_title("title")
    ax.legend()
    content = axes_content(ax)
    assert line in content and text in content
    assert ax.title not in content and ax.get_legend() not in content and ax.xaxis not in content
    plt.close(fig)


def test_the_default_explorer_draws_the_whole_figure():
    assert Explorer.dynamic_artists(None) == [] and Explorer.static_key(None) is None
