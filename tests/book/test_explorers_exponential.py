"""Widgets of the chapter on velocities and the exponential map: the drawn data is the model's.

Controls are driven programmatically, both as a user would (``controls[name].value = ...``) and
through ``set(...)``; the artists' data must equal what :mod:`geomech_book.demos.exponential` computes,
and out-of-range values must be clamped with a visible message.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import SE2
from geomech_book.demos import exponential as exponential_demos
from geomech_book.plotting import BODY_OUTLINE
from geomech_book.explorers.exponential import ExpSeriesExplorer, SubgroupExplorer


def _xy(line):
    x, y = line.get_data()
    return np.column_stack([x, y])


def _body(artists):
    return np.asarray(artists.body.get_xy())[: len(BODY_OUTLINE)]


# ----------------------------------------------------------------------------- series
def test_series_explorer_draws_the_series_and_the_exact_pose():
    ex = ExpSeriesExplorer()
    m = ex.model()
    xi = np.array([ex.values[k] for k in ("vx", "vy", "omega")])
    n = int(ex.values["n_terms"])
    np.testing.assert_allclose(m["series"], exponential_demos.exp_series(xi, n))
    np.testing.assert_allclose(_body(ex._series), exponential_demos.apply_matrix(exponential_demos.exp_series(xi, n), BODY_OUTLINE), atol=1e-12)
    np.testing.assert_allclose(_body(ex._exact), SE2.exp(xi) @ BODY_OUTLINE, atol=1e-12)
    np.testing.assert_allclose(ex._err_line.get_ydata(),
                               np.maximum(exponential_demos.exp_series_errors(xi, ex.N_MAX), ex.ERROR_FLOOR))
    mark = _xy(ex._err_mark)[0]
    assert mark[0] == n and mark[1] == pytest.approx(max(m["error"], ex.ERROR_FLOOR))
    np.testing.assert_allclose(_xy(ex._path), exponential_demos.one_parameter_subgroup(xi, np.linspace(0, 1, 61)).translation())


def test_more_terms_move_the_series_body_onto_the_exact_one():
    ex = ExpSeriesExplorer()
    ex.controls["n_terms"].value = 2  # as a user dragging the slider
    xi = ex.model()["xi"]
    np.testing.assert_allclose(_body(ex._series), exponential_demos.apply_matrix(np.eye(3) + exponential_demos.hat(xi), BODY_OUTLINE), atol=1e-12)
    far = np.abs(_body(ex._series) - _body(ex._exact)).max()
    ex.set(n_terms=25)
    near = np.abs(_body(ex._series) - _body(ex._exact)).max()
    assert near < 1e-12 < far
    assert ex.model()["n_terms"] == 25 and ex._err_title.get_text().startswith("N = 25")


def test_changing_the_twist_changes_both_panels():
    ex = ExpSeriesExplorer()
    ex.set(vx=0.5, vy=-1.0, omega=-2.0, n_terms=5)
    xi = np.array([0.5, -1.0, -2.0])
    np.testing.assert_allclose(_body(ex._exact), SE2.exp(xi) @ BODY_OUTLINE, atol=1e-12)
    np.testing.assert_allclose(_body(ex._series), exponential_demos.apply_matrix(exponential_demos.exp_series(xi, 5), BODY_OUTLINE), atol=1e-12)
    assert ex.controls["n_terms"].readout_format == ".0f"


def test_series_explorer_clamps_out_of_range_values_visibly():
    ex = ExpSeriesExplorer()
    applied = ex.set(n_terms=100, omega=-9.0)
    assert applied == {"n_terms": 25.0, "omega": -4.0}
    assert "n_terms = 100 is outside [1, 25]; clamped to 25" in ex.status.value
    assert "clamped to -4" in ex.status.value
    assert ex.model()["n_terms"] == 25
    ex.set(n_terms=3)
    assert ex.status.value == ""
    with pytest.raises(TypeError, match="unknown parameter"):
        ex.set(N=3)


# ----------------------------------------------------------------------------- subgroup
def test_subgroup_explorer_draws_the_subgroup_and_its_circle():
    ex = SubgroupExplorer()
    m = ex.model()
    xi = np.array([ex.values[k] for k in ("vx", "vy", "omega")])
    np.testing.assert_allclose(_xy(ex._path), exponential_demos.one_parameter_subgroup(xi, np.linspace(0, 1, 101)).translation())
    circle = exponential_demos.subgroup_circle(xi)
    np.testing.assert_allclose(_xy(ex._centre)[0], circle.centre)
    np.testing.assert_allclose(np.linalg.norm(_xy(ex._circle) - circle.centre, axis=1), circle.radius)
    # the drawn path lies on the drawn circle, and the radius segment ends at e
    np.testing.assert_allclose(np.linalg.norm(_xy(ex._path) - circle.centre, axis=1), circle.radius, rtol=1e-12)
    np.testing.assert_allclose(_xy(ex._radius), [circle.centre, [0.0, 0.0]])
    for art, t in zip(ex._bodies, m["t"]):
        np.testing.assert_allclose(_body(art), SE2.exp(t * xi) @ (0.6 * BODY_OUTLINE), atol=1e-12)
    assert f"radius {circle.radius:.2f}" in ex._info.get_text()


def test_moving_omega_moves_the_centre_as_the_formula_says():
    ex = SubgroupExplorer()
    ex.controls["omega"].value = -0.5
    vx, vy = ex.values["vx"], ex.values["vy"]
    np.testing.assert_allclose(_xy(ex._centre)[0], [-vy / -0.5, vx / -0.5])
    ex.set(vx=0.0, vy=1.0, omega=2.0)
    np.testing.assert_allclose(_xy(ex._centre)[0], [-0.5, 0.0])
    assert ex.model()["circle"].radius == pytest.approx(0.5)


def test_omega_zero_draws_a_straight_line_and_no_circle():
    ex = SubgroupExplorer()
    ex.set(vx=1.0, vy=0.5, omega=0.0)
    assert ex.model()["circle"] is None
    assert len(ex._circle.get_xdata()) == 0 and len(ex._centre.get_xdata()) == 0
    np.testing.assert_allclose(_xy(ex._path), np.outer(np.linspace(0, 1, 101), [1.0, 0.5]), atol=1e-15)
    assert "straight line" in ex._info.get_text()


def test_subgroup_explorer_clamps_out_of_range_values_visibly():
    ex = SubgroupExplorer()
    applied = ex.set(omega=100.0)
    assert applied["omega"] == 6.0 and ex.controls["omega"].value == 6.0
    assert "omega = 100 is outside [-6, 6]; clamped to 6" in ex.status.value
    with pytest.raises(ValueError, match="'vx' must be a finite real number"):
        ex.set(vx=float("nan"))
    with pytest.raises(TypeError, match="unknown parameter"):
        SubgroupExplorer(speed=1.0)


def test_each_update_replaces_the_displayed_figure():
    for ex in (ExpSeriesExplorer(), SubgroupExplorer()):
        assert len(ex.output.outputs) == 1
        ex.set(vx=0.25)
        assert len(ex.output.outputs) == 1
