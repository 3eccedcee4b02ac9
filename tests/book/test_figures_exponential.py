"""Figures of the chapter on velocities and the exponential map, checked against the model."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import body_velocity, spatial_velocity
from geomech_book.demos import exponential as exponential_demos
from geomech_book.figures import exponential as exponential_figures
from geomech_book.plotting import BODY_OUTLINE


def test_figure5_maps_the_line_t_xi_onto_the_curve_exp_t_xi():
    xi = np.array([1.2, -0.3, 1.4])
    fig = exponential_figures.figure5(xi)
    t = fig.t
    np.testing.assert_allclose(fig.line, t[:, None] * xi)
    g = exponential_demos.one_parameter_subgroup(xi, t)
    np.testing.assert_allclose(fig.curve[:, :2], g.translation())
    np.testing.assert_allclose(fig.curve[:, 2], xi[2] * t)
    # both start at e; the curve leaves e tangent to the line, with velocity xi
    np.testing.assert_allclose(fig.curve[0], 0.0, atol=1e-15)
    np.testing.assert_allclose((fig.curve[1] - fig.curve[0]) / (t[1] - t[0]), xi, atol=0.05)
    np.testing.assert_allclose(fig.tangent, xi)
    # the drawn plane contains the line
    normal = np.cross(fig.plane[1] - fig.plane[0], fig.plane[3] - fig.plane[0])
    np.testing.assert_allclose(fig.line @ normal, 0.0, atol=1e-12)
    # the 3-D curve drawn is the computed one, and panel (b) draws the computed poses
    ax3d = fig.axes[0]
    drawn = [np.array(line.get_data_3d()).T for line in ax3d.lines]
    assert any(d.shape == fig.curve.shape and np.allclose(d, fig.curve) for d in drawn)
    assert any(d.shape == fig.line.shape and np.allclose(d, fig.line) for d in drawn)
    bodies = [np.asarray(p.get_xy())[:5] for p in fig.axes[1].patches]
    for pose in fig.poses:
        assert any(np.allclose(b, pose @ (0.35 * BODY_OUTLINE)) for b in bodies)


def test_figure5_handles_a_straight_line():
    fig = exponential_figures.figure5([1.0, 0.5, 0.0])
    np.testing.assert_allclose(fig.curve, fig.line, atol=1e-15)


def test_sampled_velocities_figure_compares_estimates_with_the_closed_forms():
    fig = exponential_figures.sampled_velocities_figure(dt=0.1, t_end=2.0)
    d = fig.data
    g, rates = exponential_demos.wavy_trajectory(d["t_body_fd"])
    np.testing.assert_allclose(d["body_fd"], body_velocity(g, rates), atol=0.02)
    g, rates = exponential_demos.wavy_trajectory(d["t_spatial_fd"])
    np.testing.assert_allclose(d["spatial_fd"], spatial_velocity(g, rates), atol=0.05)
    g, rates = exponential_demos.wavy_trajectory(d["t"])
    np.testing.assert_allclose(d["body"], body_velocity(g, rates))
    # the lines drawn in panel (b) are the closed forms, the markers the estimates
    lines = fig.axes[1].lines
    np.testing.assert_allclose(lines[0].get_ydata(), d["body"][:, 0])
    np.testing.assert_allclose(lines[1].get_ydata(), d["body_fd"][:, 0])
    assert d["max_error"]["body"] == pytest.approx(np.abs(d["body_fd"] - body_velocity(*exponential_demos.wavy_trajectory(d["t_body_fd"]))).max())


def test_difference_quotient_errors_have_their_orders():
    fig = exponential_figures.difference_quotient_figure(dts=[1e-2, 1e-3])
    e = fig.errors
    assert e["forward"][0] / e["forward"][1] == pytest.approx(10, rel=0.1)
    assert e["central"][0] / e["central"][1] == pytest.approx(100, rel=0.1)
    np.testing.assert_allclose(fig.axes[0].lines[0].get_ydata(), np.maximum(e["forward"], exponential_figures.ERROR_FLOOR))


def test_series_convergence_figure_draws_the_library_errors():
    twists = np.array([[1.0, 0.0, 1.0], [2.0, 1.0, -3.0]])
    fig = exponential_figures.series_convergence_figure(twists, n_max=20)
    np.testing.assert_allclose(fig.errors, exponential_demos.exp_series_errors(twists, 20))
    np.testing.assert_allclose(fig.axes[0].lines[1].get_ydata(), np.maximum(fig.errors[1], exponential_figures.ERROR_FLOOR))


def test_small_omega_figure_shows_cancellation_of_the_printed_form_only():
    fig = exponential_figures.small_omega_figure(np.array([1e-12, 1e-9, 1e-6, 1e-2]))
    e = fig.errors
    np.testing.assert_array_equal(e["printed"][:2], 1.0)
    assert e["printed"][2] > 1e-6
    assert np.all(e["SE2.exp"] < 1e-15)
    np.testing.assert_allclose(e["reference_y"], exponential_demos.exp_reference(np.column_stack(
        [np.ones(4), np.zeros(4), fig.omegas]))[:, 1])


def test_series_animation_frames_are_the_partial_sums():
    from geomech_book.plotting import jshtml

    xi = np.array([1.0, 0.2, 1.5])
    anim = exponential_figures.series_animation(xi, n_max=4, interval=100)
    for n in range(1, 5):
        np.testing.assert_allclose(anim.outlines[n - 1], exponential_demos.apply_matrix(exponential_demos.exp_series(xi, n), BODY_OUTLINE))
    html = jshtml(anim, alt="the series body converging")
    assert "font-awesome" not in html.lower() and 'alt="the series body converging"' in html
