"""The shared drawing helpers of :mod:`geomech_book.plotting` and :mod:`geomech_book.plotting3d`
draw what the group and the embeddings say; the explorer text helpers format as documented."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech import SE2
from geomech_book import manifolds
from geomech_book import plotting, plotting3d
from geomech_book.explorers.base import check_parameter, fixed_width, wrap_lines
from geomech_book.figures import snake_gaits
from geomech_book.figures.manifolds import AZIM, ELEV, MAJOR, MINOR, draw_torus, style_torus_axes


def test_draw_frame_and_draw_body_place_the_body_outline_at_the_pose():
    plt = plotting.pyplot()
    fig, ax = plt.subplots()
    g = SE2.from_xy_theta(1.0, -2.0, 0.7)
    art = plotting.draw_frame(ax, g, label="$g$", length=0.5)
    np.testing.assert_allclose(np.column_stack(art["x_axis"].get_data())[1], g @ np.array([0.5, 0.0]), atol=1e-12)
    np.testing.assert_allclose(np.column_stack(art["y_axis"].get_data())[1], g @ np.array([0.0, 0.5]), atol=1e-12)
    patch = plotting.draw_body(ax, g)
    np.testing.assert_allclose(np.asarray(patch.get_xy())[:5], g @ plotting.BODY_OUTLINE, atol=1e-12)
    with pytest.raises(TypeError, match="'g' must be a single SE2"):
        plotting.draw_frame(ax, (1.0, 2.0, 0.0))
    plt.close(fig)


def test_decomposition_and_limits():
    h = SE2.from_xy_theta(1.5, -0.5, 2.0)
    translation, rotation = plotting.decompose_translation_rotation(h)
    assert (translation @ rotation).allclose(h)
    np.testing.assert_allclose(rotation.translation(), 0.0, atol=1e-15)
    assert abs(float(translation.rotation_angle())) < 1e-15
    lim = plotting.auto_limits([SE2.from_xy_theta(0, 0, 0), SE2.from_xy_theta(2, 1, 0)], pad=0.5)
    assert lim[1] - lim[0] == pytest.approx(lim[3] - lim[2])    # square
    assert lim[0] <= -0.5 and lim[1] >= 2.5 and lim[2] <= -0.5 and lim[3] >= 1.5


def test_view_direction_and_split_visible_follow_the_normals():
    v = plotting3d.view_direction(ELEV, AZIM)
    assert np.linalg.norm(v) == pytest.approx(1.0)
    q = np.column_stack([np.linspace(-np.pi, np.pi, 61), np.zeros(61)])
    points, normals = manifolds.torus_point(q, MAJOR, MINOR), manifolds.torus_normal(q, MAJOR, MINOR)
    front, back, visible = plotting3d.split_visible(points, normals, ELEV, AZIM)
    np.testing.assert_array_equal(visible, normals @ v > 0)
    assert visible.any() and (~visible).any()
    # every point is in one part or both (the parts overlap by one sample to join)
    assert np.all(np.isfinite(front).all(1) | np.isfinite(back).all(1))
    np.testing.assert_allclose(front[visible], points[visible])


def test_meshes_lie_on_their_surfaces_and_tint_mixes_with_white():
    X, Y, Z = plotting3d.torus_mesh(12, 8, MAJOR, MINOR)
    rho = np.hypot(X, Y)
    np.testing.assert_allclose((rho - MAJOR) ** 2 + Z ** 2, MINOR ** 2, atol=1e-12)
    X, Y, Z = plotting3d.sphere_mesh(12, 8, radius=2.0)
    np.testing.assert_allclose(X ** 2 + Y ** 2 + Z ** 2, 4.0, atol=1e-12)
    assert plotting3d.tint("#000000", 0.25) == pytest.approx((0.25, 0.25, 0.25))
    assert plotting3d.tint("#0072B2", 0.0) == pytest.approx(matplotlib.colors.to_rgb("#0072B2"))


def test_3d_axes_styles_and_the_torus_surface():
    plt = plotting.pyplot()
    fig = plt.figure()
    ax = plotting3d.add_3d_axes(fig, 1, 1, 1)
    surface = draw_torus(ax)
    style_torus_axes(ax, title="T^2")
    assert ax.elev == pytest.approx(ELEV) and ax.azim == pytest.approx(AZIM)
    assert ax.get_title() == "T^2"
    assert ax.get_xlim()[1] >= MAJOR + MINOR - 1e-12
    assert surface in ax.collections
    plt.close(fig)


def test_draw_gait_draws_the_gait_curve_in_degrees():
    plt = plotting.pyplot()
    fig, ax = plt.subplots()
    gait = snake_gaits.paper_gaits(("25deg",))["25deg"]
    d = snake_gaits.draw_gait(ax, gait, snake_gaits.GAIT_COLORS["25deg"], label=snake_gaits.PHASE_LABELS["25deg"])
    np.testing.assert_allclose(np.column_stack(d["line"].get_data()), np.degrees(d["alpha"]), atol=1e-12)
    np.testing.assert_allclose(d["alpha"], gait.alpha(d["t"]), atol=1e-12)
    plt.close(fig)


def test_explorer_text_helpers():
    assert check_parameter(np.float64(0.25), "x", "E") == 0.25
    assert fixed_width(-0.00001) == "  0.0000" and fixed_width(1.23456) == "  1.2346"
    wrapped = wrap_lines("one two three four five six", 9)
    assert all(len(line) <= 9 for line in wrapped.split("\n")) and wrapped.replace("\n", " ") == "one two three four five six"


def test_use_palette_figures_shows_figures_as_indexed_png():
    import io

    from IPython.core.interactiveshell import InteractiveShell
    from PIL import Image

    from geomech_book.plotting import pyplot, use_palette_figures

    shell = InteractiveShell.instance()
    try:
        use_palette_figures(16)
        fig, ax = pyplot().subplots(figsize=(2, 2))
        ax.plot([0, 1], [0, 1])
        data, _ = shell.display_formatter.format(fig, include={"image/png"})
        image = Image.open(io.BytesIO(data["image/png"]))
        assert image.mode == "P" and len(image.getcolors()) <= 16
        pyplot().close(fig)
    finally:
        InteractiveShell.clear_instance()


def test_use_palette_figures_refuses_a_bad_colour_count():
    from geomech_book.plotting import use_palette_figures

    with pytest.raises(ValueError, match="colors"):
        use_palette_figures(1)
