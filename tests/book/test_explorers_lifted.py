"""The lifted-actions explorer: drive its controls and check the drawn data against the model.

The transported body must be drawn at ``h g`` (toggle "left") or ``g h`` ("right"), its
velocity arrow must be ``T_gL_h g_dot`` or ``T_gR_h g_dot``, and the table under the plot
must show the body and spatial velocities before and after, with the preserved one marked
(paper Section 2.9, eqs. (52)-(54) and (67)-(69)).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech import SE2
from geomech_book.plotting import BODY_OUTLINE
from geomech_book.explorers.lifted import LiftedActionsExplorer

ATOL = 1e-12


def _state(ex):
    v = ex.values
    g = SE2.from_xy_theta(v["x"], v["y"], v["theta"])
    h = SE2.from_xy_theta(v["u"], v["v"], v["beta"])
    g_dot = np.array([v["x_dot"], v["y_dot"], v["theta_dot"]])
    return g, g_dot, h


def _body(ex, name):
    return np.asarray(ex._artists[name]["body"].get_xy())[: len(BODY_OUTLINE)]


def _shaft(ex, name, which="velocity"):
    x, y = ex._artists[name][which].shaft.get_data()
    return np.array([x[0], y[0]])


def _tip(ex, name, which="velocity"):
    return np.asarray(ex._artists[name][which].head.get_xy())[0]


def _table(ex):
    return {(r, c): ex.table[(r, c)].get_text() for r in range(4) for c in range(4)}


def _fmt(vec):
    return "(" + ", ".join(f"{float(c):+.2f}" for c in vec) + ")"


def _check_drawing(ex):
    """Everything drawn equals what the library computes from the control values."""
    g, g_dot, h = _state(ex)
    if ex.action == "left":
        moved, moved_dot = h @ g, geomech.TgLh(g, h) @ g_dot
    else:
        moved, moved_dot = g @ h, geomech.TgRh(g, h) @ g_dot
    np.testing.assert_allclose(_body(ex, "g"), g @ BODY_OUTLINE, atol=ATOL)
    np.testing.assert_allclose(_body(ex, "moved"), moved @ BODY_OUTLINE, atol=ATOL)
    # velocity arrows start at the frames' origins and end at origin + (x_dot, y_dot)
    np.testing.assert_allclose(_shaft(ex, "g"), g.translation(), atol=ATOL)
    np.testing.assert_allclose(_tip(ex, "g"), g.translation() + g_dot[:2], atol=ATOL)
    np.testing.assert_allclose(_shaft(ex, "moved"), moved.translation(), atol=ATOL)
    np.testing.assert_allclose(_tip(ex, "moved"), moved.translation() + moved_dot[:2], atol=ATOL)
    # spatial velocities drawn at the world origin
    np.testing.assert_allclose(_tip(ex, "g", "spatial"), geomech.spatial_velocity(g, g_dot)[:2], atol=ATOL)
    np.testing.assert_allclose(_tip(ex, "moved", "spatial"),
                               geomech.spatial_velocity(moved, moved_dot)[:2], atol=ATOL)
    # the angular-velocity arc of the moved body ends at its heading + theta_dot (1 s)
    glyph = ex._artists["moved"]["velocity"]
    if abs(moved_dot[2]) > 0.05:
        end = moved.rotation_angle() + moved_dot[2]
        expected = moved.translation() + glyph.arc_radius * np.array([np.cos(end), np.sin(end)])
        np.testing.assert_allclose(glyph.arc_end, expected, atol=ATOL)
        np.testing.assert_allclose(np.asarray(glyph.arc_head.get_xy())[0], expected, atol=ATOL)
    # the readout table
    t = _table(ex)
    rows = {"g_dot": (g_dot, moved_dot),
            "body": (geomech.body_velocity(g, g_dot), geomech.body_velocity(moved, moved_dot)),
            "spatial": (geomech.spatial_velocity(g, g_dot), geomech.spatial_velocity(moved, moved_dot))}
    for r, key in enumerate(("g_dot", "body", "spatial"), start=1):
        before, after = rows[key]
        assert t[(r, 1)] == _fmt(before)
        assert t[(r, 2)] == _fmt(after)
        assert t[(r, 3)] == ("yes" if np.allclose(before, after, atol=1e-9) else "no")
    return moved, moved_dot


def test_defaults_draw_the_left_transport():
    ex = LiftedActionsExplorer()
    assert ex.action == "left"
    _check_drawing(ex)
    t = _table(ex)
    assert t[(2, 3)] == "yes" and t[(3, 3)] == "no"  # body velocity kept, spatial not
    assert abs(ex._band.get_y() + 0.12 - ex.table[(2, 0)].get_position()[1]) < 1e-12
    assert "body velocity is kept" in ex.title.get_text()


def test_toggle_to_right_draws_gh_and_keeps_the_spatial_velocity():
    ex = LiftedActionsExplorer()
    left_body = _body(ex, "moved").copy()
    ex.action_control.value = "right"  # as a user clicking the toggle would
    moved, _ = _check_drawing(ex)
    g, _, h = _state(ex)
    assert moved.allclose(g @ h)
    assert not np.allclose(_body(ex, "moved"), left_body)
    t = _table(ex)
    assert t[(3, 3)] == "yes" and t[(2, 3)] == "no"
    assert abs(ex._band.get_y() + 0.12 - ex.table[(3, 0)].get_position()[1]) < 1e-12
    assert ex._artists["moved"]["label"].get_text() == "gh"
    assert ex._arm.get_visible() and not ex._artists["h"]["x_axis"].get_visible()


@pytest.mark.parametrize("action", ["left", "right"])
def test_sliders_move_the_drawing_as_the_model_says(action):
    ex = LiftedActionsExplorer(action=action)
    ex.controls["beta"].value = -1.2
    _check_drawing(ex)
    ex.controls["theta_dot"].value = -1.5
    ex.controls["x"].value = -2.0
    _check_drawing(ex)
    applied = ex.set(u=-0.5, v=2.0, theta=2.5, y_dot=-0.7)
    assert applied == {"u": -0.5, "v": 2.0, "theta": 2.5, "y_dot": -0.7}
    _check_drawing(ex)


def test_set_changes_action_and_sliders_in_one_redraw():
    ex = LiftedActionsExplorer()
    calls = []
    original = ex._redraw
    ex._redraw = lambda: (calls.append(1), original())
    applied = ex.set(action="right", beta=0.4, theta_dot=1.0)
    assert applied == {"beta": 0.4, "theta_dot": 1.0, "action": "right"}
    assert len(calls) == 1 and ex.action == "right"
    _check_drawing(ex)


def test_right_transport_velocity_does_not_depend_on_beta():
    """T_gR_h depends on theta, u, v only (paper eq. (84)): turning h leaves the arrow fixed."""
    ex = LiftedActionsExplorer(action="right")
    tip = _tip(ex, "moved").copy()
    ex.set(beta=-2.0)
    np.testing.assert_allclose(_tip(ex, "moved"), tip, atol=ATOL)
    ex.set(action="left")
    assert not np.allclose(_tip(ex, "moved"), tip)


def test_zero_angular_velocity_hides_the_arcs():
    ex = LiftedActionsExplorer(theta_dot=0.0)
    for name in ("g", "moved"):
        assert not ex._artists[name]["velocity"].arc.get_visible()
    ex.set(theta_dot=1.0)
    assert ex._artists["moved"]["velocity"].arc.get_visible()


def test_out_of_range_values_are_clamped_with_a_visible_message():
    ex = LiftedActionsExplorer()
    applied = ex.set(theta_dot=5.0, u=-10.0)
    assert applied == {"theta_dot": 2.0, "u": -3.0}
    assert ex.controls["theta_dot"].value == 2.0
    assert "clamped to 2" in ex.status.value and "clamped to -3" in ex.status.value
    _check_drawing(ex)
    ex.set(theta_dot=0.5)
    assert ex.status.value == ""


def test_bad_input_is_rejected_with_the_parameter_named():
    ex = LiftedActionsExplorer()
    with pytest.raises(ValueError, match="'action' must be 'left' or 'right'"):
        ex.set(action="both")
    with pytest.raises(ValueError, match="'action' must be 'left' or 'right'"):
        LiftedActionsExplorer(action="up")
    with pytest.raises(ValueError, match="'beta' must be a finite real number"):
        ex.set(beta=float("nan"))
    with pytest.raises(TypeError, match="unknown parameter 'w'"):
        ex.set(action="right", w=1.0)
    assert ex.action == "left"  # the failed call changed nothing
    with pytest.raises(TypeError, match="unknown parameter"):
        LiftedActionsExplorer(omega=1.0)


def test_update_replaces_the_output_instead_of_appending():
    ex = LiftedActionsExplorer()
    assert len(ex.output.outputs) == 1
    ex.set(action="right")
    ex.controls["v"].value = 1.0
    assert len(ex.output.outputs) == 1
