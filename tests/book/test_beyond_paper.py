"""The chapter "Beyond the paper": sysplotter's snake and gait in both conventions (demo and figures).

The cross-check of ``geomech`` against ``sysplotter``'s own construction is in
``tests/geomech/test_hatton_crosscheck.py``; here the mapping between the conventions is
checked for consistency, and the figures against the model.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech.locomotion import connection_fields
from geomech.locomotion.hatton import shape_from_hatton
from geomech_book.demos import sysplotter
from geomech_book.drawing import link_segments
from geomech_book.figures import beyond_paper

SNAKE = sysplotter.sysplotter_snake()
GAIT_H = sysplotter.hatton_circle_gait()
GAIT_B = sysplotter.book_circle_gait()


def strokedef(t):
    """``strokedef`` of sysplotter's ``shchf_kinsnake_demo_circle.m``, transcribed: ``(K, 2)``."""
    t = np.asarray(t, float).ravel()
    Rot = np.sqrt(2) / 2 * np.array([[1.0, 1.0], [-1.0, 1.0]])
    a = np.pi / 8
    return (Rot @ np.array([-a * np.cos(t), -a * np.sin(t)])).T + np.pi / 4 * np.column_stack(
        [np.ones(t.size), -np.ones(t.size)])


# ---------------------------------------------------------------------- the gait
def test_the_gait_is_sysplotters_stroke():
    t = np.linspace(0.0, 2 * np.pi, 97)
    np.testing.assert_allclose(GAIT_H.alpha(t), strokedef(t), atol=1e-15)
    h = 1e-6
    np.testing.assert_allclose(GAIT_H.alpha_dot(t), (strokedef(t + h) - strokedef(t - h)) / (2 * h), atol=1e-9)
    assert GAIT_H.period == pytest.approx(2 * np.pi)


def test_the_gait_is_closed_and_counter_clockwise_in_sysplotters_angles():
    np.testing.assert_allclose(GAIT_H.alpha(GAIT_H.period), GAIT_H.alpha(0.0), atol=1e-15)
    area = connection_fields.signed_area(GAIT_H)
    assert area == pytest.approx(np.pi * (np.pi / 8) ** 2, rel=1e-12)       # positive: counter-clockwise
    assert connection_fields.winding_numbers(GAIT_H, [np.pi / 4, -np.pi / 4]) == 1
    # the start is the point of the circle nearest the origin
    start = GAIT_H.alpha(0.0)
    d = np.linalg.norm(GAIT_H.alpha(np.linspace(0, 2 * np.pi, 721)), axis=-1)
    assert np.linalg.norm(start) == pytest.approx(d.min(), abs=1e-12)


def test_the_book_sees_the_same_circle_swapped_and_clockwise():
    np.testing.assert_allclose(GAIT_B.center, [-np.pi / 4, np.pi / 4], atol=1e-15)
    assert GAIT_B.clockwise
    assert connection_fields.signed_area(GAIT_B) == pytest.approx(-connection_fields.signed_area(GAIT_H), rel=1e-12)
    assert connection_fields.winding_numbers(GAIT_B, [-np.pi / 4, np.pi / 4]) == -1
    t = np.linspace(0.0, 2 * np.pi, 50)
    np.testing.assert_allclose(GAIT_B.alpha(t), shape_from_hatton(GAIT_H.alpha(t)), atol=1e-15)


@pytest.mark.parametrize("center, axes, tilt, clockwise", [((0.3, -0.5), (0.4, 0.1), 0.0, False),
                                                          ((0.2, 0.6), (0.25, 0.05), 1.1, True),
                                                          ((-0.4, 0.1), (0.3, 0.3), -2.0, False)])
def test_reverse_joint_order_swaps_the_angles_of_any_ellipse(center, axes, tilt, clockwise):
    g = geomech.EllipseGait(center, axes, tilt=tilt, clockwise=clockwise, period=3.0)
    r = sysplotter.reverse_joint_order(g)
    t = np.linspace(-1.0, 4.0, 41)
    np.testing.assert_allclose(r.alpha(t), g.alpha(t)[:, ::-1], atol=1e-14)
    np.testing.assert_allclose(r.alpha_dot(t), g.alpha_dot(t)[:, ::-1], atol=1e-14)
    assert r.clockwise is not g.clockwise
    back = sysplotter.reverse_joint_order(r)                                   # its own inverse
    np.testing.assert_allclose(back.alpha(t), g.alpha(t), atol=1e-14)


# ---------------------------------------------------------------------- connection and velocities
def _shapes(n=40, seed=3):
    rng = np.random.default_rng(seed)
    a = rng.uniform(-1.5, 1.5, (4 * n, 2))
    return a[np.abs(a[:, 0] - a[:, 1]) > 0.3][:n]


def test_sysplotters_connection_and_field_are_the_books_mapped():
    alpha_h = _shapes()
    A = SNAKE.connection(shape_from_hatton(alpha_h))
    np.testing.assert_array_equal(sysplotter.hatton_connection(alpha_h), -A[..., ::-1])
    for k, name in enumerate(connection_fields.COMPONENTS):
        # the field sysplotter draws, -A_h, is the book's field with its two entries swapped
        np.testing.assert_array_equal(sysplotter.hatton_field(alpha_h, name),
                                      connection_fields.connection_field(SNAKE, shape_from_hatton(alpha_h), name)[..., ::-1])
    assert np.isnan(sysplotter.hatton_connection([0.3, 0.3])).all()            # the singular set: NaN


def test_the_body_velocity_is_the_same_in_both_conventions():
    t = np.linspace(0.0, 2 * np.pi, 33)
    xi_h = sysplotter.hatton_body_velocity(GAIT_H, t)
    xi_b = np.einsum("...ij,...j->...i", SNAKE.connection(GAIT_B.alpha(t)), GAIT_B.alpha_dot(t))
    np.testing.assert_allclose(xi_h, xi_b, atol=1e-14)
    assert np.all(xi_h[:, 1] == 0.0)


def _curl(field, alpha, h=1e-3):
    """Fourth-order central-difference curl ``dF_2/da_1 - dF_1/da_2`` of a field ``(..., 3, 2)``."""
    e1, e2 = np.array([h, 0.0]), np.array([0.0, h])

    def d(e, col):
        return (-field(alpha + 2 * e)[..., col] + 8 * field(alpha + e)[..., col] - 8 * field(alpha - e)[..., col]
                + field(alpha - 2 * e)[..., col]) / (12 * h)

    return d(e1, 1) - d(e2, 0)


def test_sysplotters_height_functions_are_the_curl_of_its_drawn_field():
    """Computed independently of the mapping: the curl of -A_h in sysplotter's plane."""
    alpha_h = _shapes()
    reference = _curl(lambda a: -sysplotter.hatton_connection(a), alpha_h)
    np.testing.assert_allclose(sysplotter.hatton_height_functions(alpha_h), reference, rtol=1e-7, atol=1e-8)


def test_the_height_functions_change_sign_under_the_reflection():
    """dA_h(alpha_h) = -dA(alpha): the reflection of the plane reverses orientation; the minus sign
    of xi = -A_h alpha_dot_h is undone by the field sysplotter draws, -A_h."""
    alpha_h = _shapes()
    book = connection_fields.height_functions(SNAKE, shape_from_hatton(alpha_h))
    np.testing.assert_allclose(sysplotter.hatton_height_functions(alpha_h), -book, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(sysplotter.hatton_total_lie_bracket(alpha_h),
                               -connection_fields.total_lie_bracket(SNAKE, shape_from_hatton(alpha_h)), atol=1e-12)
    # the curl of A_h itself (the matrix of xi = -A_h alpha_dot_h) is +dA: two sign changes
    np.testing.assert_allclose(_curl(sysplotter.hatton_connection, alpha_h), book, rtol=1e-7, atol=1e-8)
    # on sysplotter's square of shapes dA^x_h > 0 (the book's dA^x < 0): counter-clockwise loops go forward
    grid = connection_fields.shape_grid(np.radians(90.0), 61)
    H = sysplotter.hatton_height_functions(grid)[..., 0]
    assert np.nanmin(H) > 0


# ---------------------------------------------------------------------- the motion and Stokes
def test_the_net_displacement_is_the_same_in_both_conventions():
    d = sysplotter.net_displacements()
    np.testing.assert_allclose(d["hatton"], d["book"], atol=1e-12)
    assert d["book"][0] > 0.05 and d["book"][1] < 0                  # forward, drifting to the right
    assert abs(d["book"][2]) < 1e-12                                 # no net turn: the loop is symmetric
    # converged: a finer integration gives the same displacement
    np.testing.assert_allclose(sysplotter.net_displacements(steps=2048)["hatton"], d["hatton"], atol=1e-12)


def test_stokes_in_sysplotters_plane_matches_the_books():
    h = sysplotter.hatton_stokes()
    b = connection_fields.stokes_comparison(SNAKE, GAIT_B)
    assert h["signed_area"] == pytest.approx(-b.signed_area, rel=1e-12)
    for key in ("line_integral", "height_integral", "total_lie_bracket_integral", "net", "net_log"):
        np.testing.assert_allclose(h[key], getattr(b, key), atol=1e-10, err_msg=key)
    # Stokes' theorem in sysplotter's plane: the line integral is the area integral of its dA_h
    np.testing.assert_allclose(h["line_integral"], h["height_integral"], atol=1e-9)


def test_the_stokes_estimates_relation_to_the_exact_result():
    """Rotation: the area integral is exact. Translation: first order misses the sideways drift, the
    total Lie bracket gets closer, and its error falls like the cube of the circle's size."""
    h = sysplotter.hatton_stokes()
    assert h["height_integral"][2] == pytest.approx(h["net"][2], abs=1e-12)
    first = np.abs(h["height_integral"][:2] - h["net_log"][:2]).max()
    second = np.abs(h["total_lie_bracket_integral"][:2] - h["net_log"][:2]).max()
    assert second < first
    errors = []
    for r in (np.pi / 16, np.pi / 32, np.pi / 64):
        c = sysplotter.hatton_stokes(geomech.EllipseGait(sysplotter.CIRCLE_CENTER_HATTON, (r, r)))
        errors.append(np.abs(c["total_lie_bracket_integral"] - c["net_log"]).max())
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 6.0) & (ratios < 10.0)), ratios


def test_stokes_table_lists_both_conventions():
    b = connection_fields.stokes_comparison(SNAKE, GAIT_B)
    text = sysplotter.stokes_table(b, sysplotter.hatton_stokes(), digits=4)
    rows = [r for r in text.splitlines() if r.startswith("| exact")]
    assert [r.split("|")[2].strip() for r in rows] == ["book", "sysplotter"]
    assert f"{b.net[0]:.4f}" in rows[0] and f"{b.net[0]:.4f}" in rows[1]


# ---------------------------------------------------------------------- bad input
def test_bad_input_is_refused_clearly():
    with pytest.raises(TypeError, match="gait"):
        sysplotter.reverse_joint_order(geomech.paper_gait())
    with pytest.raises(ValueError, match="alpha_h"):
        sysplotter.hatton_connection([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="three links"):
        sysplotter.hatton_height_functions([0.1, 0.2], geomech.KinematicSnake([1.0] * 4, wheels=(1, 2, 3)))
    with pytest.raises(TypeError, match="snake"):
        sysplotter.hatton_field([0.1, 0.2], "x", snake="snake")
    with pytest.raises(TypeError, match="steps"):
        sysplotter.hatton_motion(GAIT_H, steps=100.0)


# ---------------------------------------------------------------------- figures
def test_conventions_figure_labels_each_link_with_both_numbers():
    fig = beyond_paper.conventions_figure()
    d = fig.data
    np.testing.assert_allclose(d["alpha_h"], GAIT_H.alpha(0.0))
    np.testing.assert_allclose(d["alpha"], d["alpha_h"][::-1])
    np.testing.assert_allclose(d["links"], link_segments(SNAKE, d["alpha"]))
    for i, text in enumerate(d["labels"], start=1):
        assert text.get_text() == f"book: link {i}\nsysplotter: link {4 - i}"
    # the book's link 1 (sysplotter's link 3, the head) is the one ahead, at +x
    assert d["links"][0, :, 0].min() > 0 > d["links"][2, :, 0].max()


def test_fields_figure_draws_both_conventions_as_mirror_images():
    fig = beyond_paper.fields_figure(n=9, n_height=31)
    for name in ("x", "theta"):
        d = fig.data[name]
        k = connection_fields.component_index(name)
        np.testing.assert_array_equal(d["field_sysplotter"], sysplotter.hatton_field(d["grid"], name))
        np.testing.assert_array_equal(d["field_book"], connection_fields.connection_field(SNAKE, d["grid"], name))
        np.testing.assert_array_equal(d["height_book"], connection_fields.height_functions(SNAKE, d["height_grid"])[..., k])
        # grid[i, j] = (a[j], a[i]): swapping the angles transposes the grid; the colours change sign
        hs, hb = d["height_sysplotter"], d["height_book"].T
        ok = np.isfinite(hs) & np.isfinite(hb)
        assert ok.sum() > 0.8 * ok.size
        np.testing.assert_allclose(hs[ok], -hb[ok], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(d["field_sysplotter"], d["field_book"].transpose(1, 0, 2)[..., ::-1], atol=1e-12)
    for label, gait in (("sysplotter", GAIT_H), ("book", GAIT_B)):
        line = fig.data["gaits"][label]["line"]
        np.testing.assert_allclose(line.get_xydata(), np.degrees(gait.alpha(fig.data["gaits"][label]["t"])), atol=1e-12)


def test_motion_figure_shows_the_same_motion_both_ways():
    fig = beyond_paper.motion_figure(steps=128, periods=2)
    d = fig.data
    t_h, g_h, _ = d["sysplotter"]
    np.testing.assert_allclose(t_h, d["book"].t, atol=1e-12)
    np.testing.assert_allclose(g_h.xy_theta(), d["book"].g.xy_theta(), atol=1e-12)
    np.testing.assert_allclose(d["xi_sysplotter"], d["book"].xi, atol=1e-12)
    np.testing.assert_allclose(d["crawl"].cycle_displacements(), np.tile(d["book"].net_displacement(), (2, 1)), atol=1e-6)
    ax = fig.axes[1]
    assert any(np.allclose(ln.get_xydata(), d["book"].g.translation()) for ln in ax.lines)


# ---------------------------------------------------------------------- the explorer
# (its blitting and its refusal of bad values: tests/book/test_explorers_blitting.py and
# test_explorers_bad_values.py, with the other explorers)
def test_explorer_defaults_are_sysplotters_demonstration():
    from geomech_book.explorers.beyond_paper import ConventionsExplorer

    ex = ConventionsExplorer()
    m = ex.model()
    t = np.linspace(0.0, 2 * np.pi, 25)
    np.testing.assert_allclose(m["gait_h"].alpha(t), GAIT_H.alpha(t), atol=1e-15)
    np.testing.assert_allclose(m["gait"].alpha(t), GAIT_B.alpha(t), atol=1e-15)
    reference = sysplotter.net_displacements()
    for key in ("hatton", "book"):
        np.testing.assert_allclose(m["nets"][key], reference[key], atol=1e-9)
    line = ex.panels["book"]["line"].get_xydata()
    np.testing.assert_allclose(line, np.degrees(m["curve"][1]), atol=1e-12)
    assert "agree to 1e-10: yes" in ex.text.get_text()


def test_explorer_follows_its_controls():
    from geomech_book.explorers.beyond_paper import ConventionsExplorer

    ex = ConventionsExplorer()
    ex.set(c1=60.0, c2=-20.0, radius=15.0, sense="cw")
    m = ex.model()
    np.testing.assert_allclose(np.degrees(m["gait_h"].center), [60.0, -20.0])
    assert m["gait_h"].clockwise and not m["gait"].clockwise               # the book sees the other sense
    gait = geomech.EllipseGait(np.radians([-20.0, 60.0]), np.radians([15.0, 15.0]), tilt=-np.pi / 4)
    np.testing.assert_allclose(m["nets"]["book"], SNAKE.simulate(gait, steps_per_period=256).net_displacement(),
                               atol=1e-12)
    np.testing.assert_allclose(ex.panels["sysplotter"]["line"].get_xydata(), np.degrees(m["curve_h"][1]), atol=1e-12)
    # a circle across the singular set is drawn but not simulated, and the text says why
    ex.set(c1=10.0, c2=-10.0, radius=30.0)
    assert ex.model()["nets"] is None and "singular set" in ex.text.get_text()
    # out-of-range values are clamped and reported; bad values refused, the explorer unchanged
    ex.set(radius=99.0)
    assert ex.values["radius"] == 40.0 and "clamped" in ex.status.value
    with pytest.raises(ValueError, match="finite"):
        ex.set(c1=float("nan"))
    with pytest.raises(ValueError, match="sense"):
        ex.set(sense="sideways")
    assert ex.values["c1"] == 10.0
