"""Widget tests of the chapter "Configuration spaces and manifolds".

The controls are driven programmatically (as a user would, through ``controls[name].value``,
and through ``set``), and the figure's artist data are compared with what the model
(``geomech_book.manifolds``) says.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech_book import manifolds
from geomech_book.demos import manifolds as manifold_demos
from geomech_book.explorers.manifolds import ArmTorusExplorer, TorusCurveExplorer, arrow_polyline
from geomech_book.figures.manifolds import MAJOR, MINOR


def _xy(line):
    x, y = line.get_data()
    return np.column_stack([np.asarray(x, float), np.asarray(y, float)])


def _xyz(line):
    return np.column_stack([np.asarray(a, float) for a in line.get_data_3d()])


def _merge(front, back):
    """Front and back parts of a split polyline, recombined (each sample is in one of them)."""
    return np.where(np.isnan(front), back, front)


# ------------------------------------------------------------------ the arm and the torus
def _check_arm_explorer(ex, q):
    arm = manifold_demos.TwoLinkArm(1.0, 0.7)
    j = arm.joint_positions(q)
    a = ex._artists
    np.testing.assert_allclose(_xy(a["link1"]), j[0:2], atol=1e-12)
    np.testing.assert_allclose(_xy(a["link2"]), j[1:3], atol=1e-12)
    np.testing.assert_allclose(_xy(a["tip"]), j[2:3], atol=1e-12)
    np.testing.assert_allclose(_xy(a["sq_point"]), [q], atol=1e-12)
    np.testing.assert_allclose(a["sq_h"].get_ydata(), [q[1], q[1]])
    np.testing.assert_allclose(a["sq_v"].get_xdata(), [q[0], q[0]])
    np.testing.assert_allclose(_xyz(a["torus_point"]), [manifolds.torus_point(q, MAJOR, MINOR)], atol=1e-12)
    s = np.linspace(-np.pi, np.pi, ex.N_CIRCLE)
    c1 = manifolds.torus_point(np.column_stack([s, np.full_like(s, q[1])]), MAJOR, MINOR)
    c2 = manifolds.torus_point(np.column_stack([np.full_like(s, q[0]), s]), MAJOR, MINOR)
    np.testing.assert_allclose(_merge(_xyz(a["circle1_front"]), _xyz(a["circle1_back"])), c1, atol=1e-12)
    np.testing.assert_allclose(_merge(_xyz(a["circle2_front"]), _xyz(a["circle2_back"])), c2, atol=1e-12)


def test_arm_torus_explorer_draws_the_model_at_defaults():
    ex = ArmTorusExplorer()
    m = ex.model()
    _check_arm_explorer(ex, m["q"])
    np.testing.assert_allclose(m["q"], [0.6, 1.2])
    np.testing.assert_allclose(m["torus_point"], manifolds.torus_point(m["joints"][0] * 0 + m["q"], MAJOR, MINOR))


def test_moving_a_joint_slider_moves_the_arm_and_the_point_on_the_torus():
    ex = ArmTorusExplorer()
    before = _xyz(ex._artists["torus_point"]).copy()
    ex.controls["theta1"].value = -2.0  # as a user dragging the slider would
    _check_arm_explorer(ex, np.array([-2.0, 1.2]))
    assert not np.allclose(_xyz(ex._artists["torus_point"]), before)
    ex.set(theta2=-0.5)
    _check_arm_explorer(ex, np.array([-2.0, -0.5]))
    # the elbow does not move when only joint 2 turns
    elbow = _xy(ex._artists["link1"])[1].copy()
    ex.set(theta2=2.5)
    np.testing.assert_allclose(_xy(ex._artists["link1"])[1], elbow, atol=1e-12)


def test_opposite_edges_of_the_chart_are_the_same_configuration():
    ex = ArmTorusExplorer(theta1=-np.pi, theta2=0.3)
    a = _xyz(ex._artists["torus_point"]).copy()
    joints = _xy(ex._artists["link2"]).copy()
    ex.set(theta1=np.pi)
    np.testing.assert_allclose(_xyz(ex._artists["torus_point"]), a, atol=1e-12)
    np.testing.assert_allclose(_xy(ex._artists["link2"]), joints, atol=1e-12)


def test_hidden_points_are_drawn_hollow():
    ex = ArmTorusExplorer(theta1=-1.0, theta2=0.0)  # outer equator, on the viewer's side
    assert ex.model()["point_visible"]
    assert ex._artists["torus_point"].get_markerfacecolor() != "white"
    ex.set(theta1=-1.0 + np.pi)  # the far side of the torus
    assert not ex.model()["point_visible"]
    assert ex._artists["torus_point"].get_markerfacecolor() == "white"


def test_arm_explorer_clamps_out_of_range_values_with_a_visible_message():
    ex = ArmTorusExplorer()
    applied = ex.set(theta1=7.0)
    assert applied["theta1"] == pytest.approx(np.pi)
    assert "clamped to 3.14159" in ex.status.value
    _check_arm_explorer(ex, np.array([np.pi, 1.2]))
    ex.set(theta1=0.0)
    assert ex.status.value == ""
    with pytest.raises(ValueError, match="'theta2' must be a finite real number"):
        ex.set(theta2=float("inf"))
    with pytest.raises(TypeError, match="unknown parameter"):
        ArmTorusExplorer(theta3=1.0)


# ------------------------------------------------------------------ the curve and its tangent
def _check_curve_explorer(ex, t, p, q):
    line = manifold_demos.TorusLine((p, q), major=MAJOR, minor=MINOR)
    a = ex._artists
    x = manifolds.wrap_angle(line.coordinates(t))
    np.testing.assert_allclose(_xy(a["sq_point"]), [x], atol=1e-12)
    np.testing.assert_allclose(a["sq_arrow"].get_offsets(), [x], atol=1e-12)
    k = ex.ARROW_SCALE
    np.testing.assert_allclose([a["sq_arrow"].U[0], a["sq_arrow"].V[0]], [k * p, k * q], atol=1e-12)
    P, T = line.point(t), line.tangent(t)
    np.testing.assert_allclose(_xyz(a["point"]), [P], atol=1e-12)
    arrow = _xyz(a["arrow"])
    np.testing.assert_allclose(arrow[0], P, atol=1e-12)
    np.testing.assert_allclose(arrow[1], P + k * T, atol=1e-12)       # the tip: DE x'(t)
    ts = np.linspace(0, 2 * np.pi, ex.N_SAMPLES)
    np.testing.assert_allclose(_merge(_xyz(a["curve_front"]), _xyz(a["curve_back"])), line.point(ts), atol=1e-12)
    chart_curve = _xy(a["sq_curve"])
    finite = chart_curve[np.all(np.isfinite(chart_curve), axis=1)]
    np.testing.assert_allclose(finite, manifolds.wrap_angle(line.coordinates(ts)), atol=1e-12)


def test_curve_explorer_draws_the_model_at_defaults():
    ex = TorusCurveExplorer()
    v = ex.values
    _check_curve_explorer(ex, v["t"], v["p"], v["q"])
    m = ex.model()
    # the tangent vector drawn on the torus is the finite-difference velocity of the curve
    h = 1e-6
    fd = (m["line"].point(v["t"] + h) - m["line"].point(v["t"] - h)) / (2 * h)
    np.testing.assert_allclose(m["tangent"], fd, atol=1e-8)
    np.testing.assert_allclose(np.dot(m["tangent"], manifolds.torus_normal(m["coordinates"], MAJOR, MINOR)), 0.0, atol=1e-12)


def test_moving_t_and_the_winding_numbers_redraws_curve_and_tangent():
    ex = TorusCurveExplorer()
    ex.controls["t"].value = 2.0
    _check_curve_explorer(ex, 2.0, 1.0, 2.0)
    ex.set(p=-3.0, q=1.0)
    _check_curve_explorer(ex, 2.0, -3.0, 1.0)
    assert "x′(t) = (-3, 1)" in ex.axes["chart"].get_title()
    ex.set(p=0.0, q=0.0)  # a constant curve: the tangent vector is zero
    _check_curve_explorer(ex, 2.0, 0.0, 0.0)
    np.testing.assert_allclose(ex.model()["tangent"], 0.0)


def test_curve_explorer_clamps_out_of_range_values_with_a_visible_message():
    ex = TorusCurveExplorer()
    applied = ex.set(q=5.0, t=-1.0)
    assert applied == {"q": 3.0, "t": 0.0}
    assert "q = 5 is outside [-3, 3]; clamped to 3" in ex.status.value
    assert "t = -1 is outside" in ex.status.value
    _check_curve_explorer(ex, 0.0, 1.0, 3.0)
    assert len(ex.output.outputs) == 1


def test_arrow_polyline_lies_in_the_plane_orthogonal_to_the_normal():
    P, V, n = np.array([1.0, 2.0, 3.0]), np.array([0.5, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    A = arrow_polyline(P, V, n)
    np.testing.assert_allclose(A[1], P + V)
    strokes = A[[4, 7]]
    np.testing.assert_allclose((strokes - P) @ n, 0.0, atol=1e-15)
    assert np.all(np.isnan(arrow_polyline(P, 0 * V, n)[2:]))


def test_frame_redraws_the_figure_for_animations_without_touching_the_output():
    ex = ArmTorusExplorer()
    outputs = ex.output.outputs
    fig = ex.frame(theta1=-1.5, theta2=2.0)
    assert fig is ex.figure
    _check_arm_explorer(ex, np.array([-1.5, 2.0]))
    assert ex.output.outputs is outputs  # the Output widget was not re-rendered
    with pytest.raises(TypeError, match="unknown parameter 'theta3'"):
        ex.frame(theta3=0.0)
    with pytest.raises(ValueError, match="'theta1' = 4.0 is outside"):
        ex.frame(theta1=4.0)
