"""The reproduced Figures 1-3 and the tangent-bundle figure are computed from the model."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from geomech_book import manifolds
from geomech_book.demos import manifolds as manifold_demos
from geomech_book.figures.manifolds import MAJOR, MINOR, figure1, figure2, figure3, tangent_bundle_circle


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_figure1_marks_the_coordinates_of_p_in_both_stereographic_charts():
    P = np.array([0.3, 0.7, -0.2])
    fig = figure1(point=P, z_cut=0.4)
    P = P / np.linalg.norm(P)
    north, south = manifolds.sphere_atlas()
    np.testing.assert_allclose(fig.point, P)
    np.testing.assert_allclose(fig.coordinates["sigma_N"], north.coordinates(P))
    np.testing.assert_allclose(fig.coordinates["sigma_S"], south.coordinates(P))
    # the transition map carries one to the other: w -> w / |w|^2
    w = fig.coordinates["sigma_N"]
    np.testing.assert_allclose(fig.transition, w / np.dot(w, w), rtol=1e-12)
    np.testing.assert_allclose(fig.transition, fig.coordinates["sigma_S"], rtol=1e-12)
    for name in ("sigma_N", "sigma_S"):
        x, y = fig.coordinate_markers[name].get_data()
        np.testing.assert_allclose([x[0], y[0]], fig.coordinates[name])
    assert fig.disc_radius == pytest.approx(np.sqrt(1.4 / 0.6))
    # the drawn point lies in the overlap: its images lie in the annulus 1/r < |w| < r
    for name in ("sigma_N", "sigma_S"):
        r = np.linalg.norm(fig.coordinates[name])
        assert 1 / fig.disc_radius < r < fig.disc_radius


def test_figure1_refuses_a_point_outside_the_overlap():
    with pytest.raises(ValueError, match="'point' must lie in the overlap"):
        figure1(point=(0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="'z_cut' must be a number in"):
        figure1(z_cut=1.5)


def test_figure2_draws_the_configuration_on_the_line_and_on_the_circle():
    fig = figure2(s=-0.7, theta=2.2, link_length=1.2)
    assert fig.configurations == {"prismatic": -0.7, "revolute": 2.2}
    np.testing.assert_allclose(fig.block_centre, [-0.7, 0.0])
    np.testing.assert_allclose(fig.link_tip, 1.2 * np.array([np.cos(2.2), np.sin(2.2)]))
    np.testing.assert_allclose(fig.points["S1"], manifold_demos.circle_point(2.2))
    x, y = fig.markers["R1"].get_data()
    assert (x[0], y[0]) == (-0.7, 0)
    x, y = fig.markers["S1"].get_data()
    np.testing.assert_allclose([x[0], y[0]], manifold_demos.circle_point(2.2))
    # theta + 2 pi is the same point of S^1
    np.testing.assert_allclose(figure2(theta=2.2 + 2 * np.pi).points["S1"], fig.points["S1"], atol=1e-12)
    with pytest.raises(ValueError, match="'s' must lie in"):
        figure2(s=5.0)


def test_figure3_marks_the_embedded_configurations():
    fig = figure3(cylinder=(-0.4, 2.0), torus=(1.0, -2.0), sphere_latlon=(0.2, 0.3))
    np.testing.assert_allclose(fig.points["cylinder"], manifold_demos.cylinder_point([-0.4, 2.0]))
    np.testing.assert_allclose(fig.points["torus"], manifolds.torus_point([1.0, -2.0], MAJOR, MINOR))
    u = manifolds.SphericalChart().point([0.2, 0.3])
    np.testing.assert_allclose(fig.points["sphere"], u)
    np.testing.assert_allclose(fig.mechanisms["arm"], manifold_demos.TwoLinkArm(1.0, 0.7).joint_positions([1.0, -2.0]))
    np.testing.assert_allclose(fig.mechanisms["pendulum_tip"], u)
    pin, tip = fig.mechanisms["slider_revolute"]
    np.testing.assert_allclose(pin, [-0.4, 0.0])
    np.testing.assert_allclose(tip - pin, 0.8 * np.array([np.cos(2.0), np.sin(2.0)]))
    # the marker on the torus is at the computed point
    (ax_torus,) = [ax for ax in fig.axes if "torus" in ax.get_title()]
    pts = [np.column_stack(l.get_data_3d()) for l in ax_torus.lines if len(l.get_data_3d()[0]) == 1]
    assert any(np.allclose(p[0], fig.points["torus"]) for p in pts)
    with pytest.raises(ValueError, match="cylinder\\[0\\] must lie in"):
        figure3(cylinder=(3.0, 0.0))


def test_tangent_bundle_figure_projects_w_to_its_base_point():
    fig = tangent_bundle_circle(n_fibres=8, vector=(1.0, -0.5))
    assert len(fig.fibre_angles) == 8
    np.testing.assert_allclose(fig.W, [1.0, -0.5])
    np.testing.assert_allclose(fig.projection, [1.0])
    # the vector drawn in the plane is v d/dtheta, tangent to the circle at theta
    np.testing.assert_allclose(fig.ambient_vector, -0.5 * np.array([-np.sin(1.0), np.cos(1.0)]))
    assert abs(np.dot(fig.ambient_vector, manifold_demos.circle_point(1.0))) < 1e-15
    with pytest.raises(ValueError, match="'n_fibres' must be a positive integer"):
        tangent_bundle_circle(n_fibres=0)


def _pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


@pytest.mark.parametrize("shade", [True, False])
def test_sort_facets_fast_draws_the_pixels_of_mplot3ds_depth_sort_and_follows_the_view(shade):
    from geomech_book.plotting3d import add_3d_axes, sort_facets_fast, torus_mesh

    figs = []
    for fast in (False, True):
        fig = plt.figure(figsize=(3, 3), dpi=60)
        ax = add_3d_axes(fig, 1, 1, 1)
        surface = ax.plot_surface(*torus_mesh(24, 12), color="0.7", linewidth=0, antialiased=False, shade=shade)
        if fast:
            assert sort_facets_fast(surface) is surface and sort_facets_fast(surface) is surface
        figs.append((fig, ax))
    for elev, azim in ((38.0, -60.0), (38.0, -60.0), (-20.0, 75.0), (70.0, 10.0)):  # a repeated view: cached
        pictures = []
        for fig, ax in figs:
            ax.view_init(elev=elev, azim=azim)
            pictures.append(_pixels(fig))
        np.testing.assert_array_equal(pictures[1], pictures[0])
    for fig, ax in figs:  # new colours at the same view: sorted again
        ax.collections[0].set_facecolor("tab:orange")
    np.testing.assert_array_equal(_pixels(figs[1][0]), _pixels(figs[0][0]))


def test_sort_facets_fast_refuses_what_is_not_a_3d_polygon_collection():
    from geomech_book.plotting3d import sort_facets_fast

    fig, ax = plt.subplots()
    with pytest.raises(TypeError, match="surface"):
        sort_facets_fast(ax.plot([0, 1])[0])
