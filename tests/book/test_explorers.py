"""Widget unit tests: drive the controls programmatically and check the figure's data.

These assert that the drawn geometry is what the model says (not merely that a callback
ran), and that out-of-range values are clamped with a visible message.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import SE2
from geomech_book.plotting import BODY_OUTLINE
from geomech_book.explorers import ActionsExplorer


def _drawn_body(ex, name):
    return np.asarray(ex._artists[name]["body"].get_xy())[: len(BODY_OUTLINE)]


def test_actions_explorer_draws_the_model_at_defaults():
    ex = ActionsExplorer()
    m = ex.model()
    for name in ("g", "h", "hg", "gh"):
        np.testing.assert_allclose(_drawn_body(ex, name), m[name] @ BODY_OUTLINE, atol=1e-12)
        o = ex._artists[name]["origin"].get_data()
        np.testing.assert_allclose([o[0][0], o[1][0]], m[name].translation(), atol=1e-12)


def test_moving_a_slider_moves_hg_and_gh_as_the_group_law_says():
    ex = ActionsExplorer()
    before = {k: _drawn_body(ex, k).copy() for k in ("g", "h", "hg", "gh")}
    ex.controls["beta"].value = -1.0  # as a user dragging the slider would
    g = SE2.from_xy_theta(ex.values["x"], ex.values["y"], ex.values["theta"])
    h = SE2.from_xy_theta(ex.values["u"], ex.values["v"], -1.0)
    np.testing.assert_allclose(_drawn_body(ex, "hg"), (h @ g) @ BODY_OUTLINE, atol=1e-12)
    np.testing.assert_allclose(_drawn_body(ex, "gh"), (g @ h) @ BODY_OUTLINE, atol=1e-12)
    np.testing.assert_allclose(_drawn_body(ex, "g"), before["g"], atol=1e-12)  # g did not move
    assert not np.allclose(_drawn_body(ex, "hg"), before["hg"])


def test_translation_of_h_shifts_hg_rigidly_but_moves_gh_along_g_axes():
    ex = ActionsExplorer(theta=np.pi / 2, beta=0.0, u=0.0, v=0.0)
    hg0, gh0 = _drawn_body(ex, "hg").copy(), _drawn_body(ex, "gh").copy()
    ex.set(u=1.0)
    np.testing.assert_allclose(_drawn_body(ex, "hg") - hg0, np.tile([1.0, 0.0], (5, 1)), atol=1e-12)
    # g is rotated by pi/2, so a body-frame +x step moves gh along world +y
    np.testing.assert_allclose(_drawn_body(ex, "gh") - gh0, np.tile([0.0, 1.0], (5, 1)), atol=1e-12)


def test_out_of_range_values_are_clamped_with_a_visible_message():
    ex = ActionsExplorer()
    applied = ex.set(x=10.0)
    assert applied["x"] == 3.0
    assert ex.controls["x"].value == 3.0
    assert "clamped to 3" in ex.status.value
    ex.set(x=0.0)
    assert ex.status.value == ""
    with pytest.raises(ValueError, match="'y' must be a finite real number"):
        ex.set(y=float("nan"))
    with pytest.raises(TypeError, match="unknown parameter 'z'"):
        ex.set(z=1.0)
    with pytest.raises(TypeError, match="unknown parameter"):
        ActionsExplorer(zz=1.0)


def test_update_displays_the_figure_in_the_output_widget():
    ex = ActionsExplorer()
    assert len(ex.output.outputs) == 1
    ex.set(theta=0.0)
    assert len(ex.output.outputs) == 1  # cleared and redrawn, not appended
