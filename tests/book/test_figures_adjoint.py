"""The chapter's figures are computed from the model: check the geometry they draw."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import SE2
from geomech_book.figures.adjoint import (
    DEFAULT_POSE,
    DEFAULT_TWIST,
    spatial_velocity_sweep,
    velocity_field_figure,
)
from geomech.velocities import instantaneous_centre, velocity_field
from geomech_book.plotting import grid


def test_velocity_field_figure_data_is_the_model():
    g = SE2.from_xy_theta(0.5, -1.0, 2.0)
    xi_b = np.array([0.3, -0.8, -0.9])
    fig = velocity_field_figure(g, xi_b, n=7)
    d = fig.field
    assert d["g"].allclose(g)
    np.testing.assert_allclose(d["points"], grid((-3.0, 3.0, -3.0, 3.0), 7))
    np.testing.assert_allclose(d["velocities"], velocity_field(g, xi_b, d["points"]), atol=1e-12)
    np.testing.assert_allclose(d["xi_s"], g.adjoint() @ xi_b, atol=1e-12)
    np.testing.assert_allclose(d["origin_velocity"], d["xi_s"][:2], atol=1e-12)
    np.testing.assert_allclose(d["centre"], instantaneous_centre(g, xi_b), atol=1e-12)
    np.testing.assert_allclose(velocity_field(g, xi_b, d["centre"]), 0.0, atol=1e-12)
    # what is drawn is that data
    a = fig.panel.artists
    np.testing.assert_allclose(a["field"].U, d["velocities"][:, 0], atol=1e-12)
    np.testing.assert_allclose(a["field"].V, d["velocities"][:, 1], atol=1e-12)
    cx, cy = a["centre"].get_data()
    np.testing.assert_allclose([cx[0], cy[0]], d["centre"], atol=1e-12)
    # the dotted circle about the centre passes through the world origin
    xs, ys = a["centre_circle"].get_data()
    np.testing.assert_allclose(np.hypot(xs - d["centre"][0], ys - d["centre"][1]), np.hypot(*d["centre"]))
    assert fig.axes[0].get_legend() is not None


def test_velocity_field_figure_defaults_and_translation():
    fig = velocity_field_figure()
    assert fig.field["g"].allclose(SE2.from_xy_theta(*DEFAULT_POSE))
    np.testing.assert_allclose(fig.field["xi_b"], DEFAULT_TWIST)
    fig = velocity_field_figure(SE2.identity(), [1.0, 0.0, 0.0])
    assert fig.field["centre"] is None
    np.testing.assert_allclose(fig.field["velocities"], np.tile([1.0, 0.0], (13 * 13, 1)))


def test_velocity_field_figure_rejects_bad_input():
    with pytest.raises(TypeError, match="'g' must be a single SE2"):
        velocity_field_figure(SE2.identity((2,)))
    with pytest.raises(ValueError, match="'xi_b'"):
        velocity_field_figure(SE2.identity(), [1.0, 0.0])
    with pytest.raises(ValueError, match="'xi_b' must have shape \\(3,\\)"):
        velocity_field_figure(SE2.identity(), np.zeros((2, 3)))


def test_sweep_keeps_the_body_velocity_and_changes_the_spatial_velocity():
    import matplotlib.pyplot as plt

    xi_b = np.array([1.0, 0.2, 0.6])
    anim = spatial_velocity_sweep(xi_b, frames=8)
    s = anim.sweep
    assert anim.poses.allclose(SE2.from_xy_theta(2.0 * np.cos(s), 1.5 * np.sin(s), s))
    np.testing.assert_allclose(anim.spatial_velocities, np.einsum("kij,j->ki", anim.poses.adjoint(), xi_b), atol=1e-12)
    np.testing.assert_allclose(anim.spatial_velocities[:, 2], xi_b[2])      # omega is frame-independent
    assert np.ptp(anim.spatial_velocities[:, 0]) > 0.5                      # the linear part is not
    # drawing frame k puts the panel in the state (g_k, xi_b)
    anim._func(5)
    assert anim.panel.data["g"].allclose(anim.poses[5])
    np.testing.assert_allclose(anim.panel.data["xi_s"], anim.spatial_velocities[5], atol=1e-12)
    anim._draw_was_started = True  # silence matplotlib's "deleted without rendering" warning
    plt.close("all")
    with pytest.raises(ValueError, match="'frames'"):
        spatial_velocity_sweep(frames=1)
