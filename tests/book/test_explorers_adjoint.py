"""The spatial-velocity explorer: drive its controls and check that the figure shows the model.

The drawn arrows, body, centre and text must be what ``geomech.velocities`` and
``SE2.adjoint`` compute for the slider values (not merely "a callback ran"); out-of-range
values are clamped with a visible message.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import SE2
from geomech_book.figures.adjoint import OUTLINE
from geomech.velocities import instantaneous_centre, velocity_field
from geomech_book.explorers.adjoint import SpatialVelocityExplorer


def _state(ex):
    v = ex.values
    return SE2.from_xy_theta(v["x"], v["y"], v["theta"]), np.array([v["vx"], v["vy"], v["omega"]])


def _assert_drawn_equals_model(ex):
    g, xi_b = _state(ex)
    a = ex.panel.artists
    q = a["field"]
    pts = np.asarray(q.get_offsets())
    v = velocity_field(g, xi_b, pts)
    np.testing.assert_allclose(q.U, v[:, 0], atol=1e-12)
    np.testing.assert_allclose(q.V, v[:, 1], atol=1e-12)
    np.testing.assert_allclose(np.ravel(q.get_array()), np.hypot(v[:, 0], v[:, 1]), atol=1e-12)
    # the origin arrow starts at the world origin and is the linear part of Ad_g xi_b
    xi_s = g.adjoint() @ xi_b
    np.testing.assert_allclose(np.asarray(a["origin_arrow"].get_offsets())[0], [0.0, 0.0])
    np.testing.assert_allclose([a["origin_arrow"].U[0], a["origin_arrow"].V[0]], xi_s[:2], atol=1e-12)
    # the body-origin arrow starts at o and is R(theta) (v_x, v_y)
    np.testing.assert_allclose(np.asarray(a["body_arrow"].get_offsets())[0], g.translation(), atol=1e-12)
    np.testing.assert_allclose([a["body_arrow"].U[0], a["body_arrow"].V[0]],
                               g.rotation_matrix() @ xi_b[:2], atol=1e-12)
    np.testing.assert_allclose(np.asarray(a["body"].get_xy())[: len(OUTLINE)], g @ OUTLINE, atol=1e-12)
    c = instantaneous_centre(g, xi_b)
    cx, cy = a["centre"].get_data()
    if c is None:
        assert len(cx) == 0 and len(cy) == 0
        assert "none" in a["text"].get_text()
    else:
        np.testing.assert_allclose([cx[0], cy[0]], c, atol=1e-12)
        assert f"c = ({c[0]:+.2f}, {c[1]:+.2f})" in a["text"].get_text()
    assert f"({xi_s[0]:+.2f}, {xi_s[1]:+.2f}, {xi_s[2]:+.2f})" in a["text"].get_text()
    m = ex.model()
    np.testing.assert_allclose(m["xi_s"], xi_s, atol=1e-12)


def test_defaults_draw_the_model():
    ex = SpatialVelocityExplorer()
    _assert_drawn_equals_model(ex)
    assert len(ex.output.outputs) == 1


@pytest.mark.parametrize("name, value", [("x", -1.0), ("y", 2.0), ("theta", 2.5), ("vx", -0.7), ("vy", 1.3), ("omega", -1.2)])
def test_moving_each_slider_redraws_as_the_model_says(name, value):
    ex = SpatialVelocityExplorer()
    q = ex.panel.artists["field"]
    before = np.concatenate([q.U, q.V])
    ex.controls[name].value = value  # as a user dragging the slider would
    assert ex.values[name] == pytest.approx(value)
    _assert_drawn_equals_model(ex)
    assert not np.allclose(np.concatenate([q.U, q.V]), before)
    assert len(ex.output.outputs) == 1  # replaced, not appended


def test_set_several_values_at_once_and_the_spatial_velocity():
    ex = SpatialVelocityExplorer()
    # a body turning on the spot at (2, 0): the origin point moves along -y at 2 omega
    ex.set(x=2.0, y=0.0, theta=0.4, vx=0.0, vy=0.0, omega=1.0)
    _assert_drawn_equals_model(ex)
    a = ex.panel.artists
    np.testing.assert_allclose([a["origin_arrow"].U[0], a["origin_arrow"].V[0]], [0.0, -2.0], atol=1e-12)
    cx, cy = a["centre"].get_data()
    np.testing.assert_allclose([cx[0], cy[0]], [2.0, 0.0], atol=1e-12)


def test_pure_translation_has_no_centre_and_a_uniform_field():
    ex = SpatialVelocityExplorer()
    ex.set(omega=0.0, vx=1.0, vy=0.5, theta=np.pi / 2)
    _assert_drawn_equals_model(ex)
    q = ex.panel.artists["field"]
    np.testing.assert_allclose(q.U, -0.5, atol=1e-12)  # R(pi/2) (1, 0.5) = (-0.5, 1)
    np.testing.assert_allclose(q.V, 1.0, atol=1e-12)
    assert ex.model()["centre"] is None
    assert len(ex.panel.artists["centre_circle"].get_data()[0]) == 0
    ex.set(omega=0.5)
    assert len(ex.panel.artists["centre"].get_data()[0]) == 1


def test_out_of_range_values_are_clamped_with_a_visible_message():
    ex = SpatialVelocityExplorer()
    applied = ex.set(omega=5.0, x=-9.0)
    assert applied == {"omega": 1.5, "x": -2.5}
    assert ex.controls["omega"].value == 1.5 and ex.controls["x"].value == -2.5
    assert "omega = 5 is outside [-1.5, 1.5]; clamped to 1.5" in ex.status.value
    assert "clamped to -2.5" in ex.status.value
    _assert_drawn_equals_model(ex)
    ex.set(omega=0.2)
    assert ex.status.value == ""
    with pytest.raises(ValueError, match="'vx' must be a finite real number"):
        ex.set(vx=float("inf"))
    with pytest.raises(TypeError, match="unknown parameter 'z'"):
        ex.set(z=1.0)
    with pytest.raises(TypeError, match="unknown parameter"):
        SpatialVelocityExplorer(speed=1.0)
