"""The figures of the chapter "Lifted actions" draw what the model computes."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geomech
from geomech import SE2
from geomech_book.figures.lifted import (
    beta_sweep_animation,
    equivalent_velocities_figure,
    lifted_velocities_figure,
)
from geomech_book.plotting import BODY_OUTLINE
from geomech.velocities import velocity_field

ATOL = 1e-12


def _bodies(ax):
    return [np.asarray(p.get_xy())[:5] for p in ax.patches if len(p.get_xy()) >= 5]


def _quivers(ax):
    from matplotlib.quiver import Quiver

    return [c for c in ax.collections if isinstance(c, Quiver)]


def test_lifted_velocities_figure_draws_the_two_transports():
    g = SE2.from_xy_theta(0.4, -0.8, 1.1)
    g_dot = np.array([0.3, -0.6, 0.9])
    h = SE2.from_xy_theta(-0.7, 1.2, -0.5)
    fig = lifted_velocities_figure(g, g_dot, h)
    d = fig.data
    assert d["left"]["after"]["pose"].allclose(h @ g)
    assert d["right"]["after"]["pose"].allclose(g @ h)
    np.testing.assert_allclose(d["left"]["after"]["g_dot"], geomech.TgLh(g, h) @ g_dot, atol=ATOL)
    np.testing.assert_allclose(d["right"]["after"]["g_dot"], geomech.TgRh(g, h) @ g_dot, atol=ATOL)
    # the fields: the right transport has the same field (same spatial velocity), the left not
    field = velocity_field(g, geomech.body_velocity(g, g_dot), d["grid"])
    np.testing.assert_allclose(d["field"], field, atol=ATOL)
    np.testing.assert_allclose(d["right"]["field"], field, atol=1e-10)
    assert not np.allclose(d["left"]["field"], field)
    # the left field is the original one moved by h: v'(h p) = R(beta) v(p)
    moved_pts = h @ d["grid"]
    v_moved = velocity_field(h @ g, d["left"]["after"]["body"], moved_pts)
    np.testing.assert_allclose(v_moved, field @ h.rotation_matrix().T, atol=1e-10)
    # centres: the same for R_h, carried by h for L_h
    np.testing.assert_allclose(d["right"]["centre"], d["centre"], atol=1e-10)
    np.testing.assert_allclose(d["left"]["centre"], h @ d["centre"], atol=1e-10)
    for ax, side in zip(fig.axes, ("left", "right")):
        q_orig, q_moved = _quivers(ax)
        np.testing.assert_allclose(q_orig.get_offsets(), d["grid"], atol=ATOL)
        np.testing.assert_allclose(np.column_stack([q_orig.U, q_orig.V]), d["field"], atol=ATOL)
        np.testing.assert_allclose(np.column_stack([q_moved.U, q_moved.V]), d[side]["field"], atol=ATOL)
        drawn = _bodies(ax)
        for pose in (g, d[side]["after"]["pose"]):
            assert any(np.allclose(b, pose @ BODY_OUTLINE, atol=ATOL) for b in drawn)
        # the velocity arrow of the transported body ends at its origin + (x_dot, y_dot)
        moved = d[side]["after"]
        tip = moved["pose"].translation() + moved["g_dot"][:2]
        heads = [np.asarray(p.get_xy())[0] for p in ax.patches if len(p.get_xy()) in (3, 4)]
        assert any(np.allclose(hd, tip, atol=ATOL) for hd in heads)
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_lifted_velocities_figure_defaults_and_bad_input():
    import matplotlib.pyplot as plt

    fig = lifted_velocities_figure()
    assert fig.data["g"].allclose(SE2.from_xy_theta(1.5, 0.5, np.pi / 6))
    plt.close(fig)
    with pytest.raises(TypeError, match="argument 'h' must be an SE2"):
        lifted_velocities_figure(h=(1, 2, 3))
    with pytest.raises(ValueError, match="argument 'g_dot' must have shape"):
        lifted_velocities_figure(g_dot=[1.0, 2.0])
    with pytest.raises(ValueError, match="argument 'g' must be a single SE2"):
        lifted_velocities_figure(g=SE2.identity((2,)))


def test_equivalent_velocities_figure_puts_body_and_spatial_velocity_at_e():
    import matplotlib.pyplot as plt

    g = SE2.from_xy_theta(1.2, 0.7, -0.4)
    g_dot = np.array([0.5, 0.2, -0.8])
    fig = equivalent_velocities_figure(g, g_dot)
    d = fig.data
    e = SE2.identity()
    assert d["left"].allclose(e) and d["right"].allclose(e)
    np.testing.assert_allclose(d["left_dot"], geomech.body_velocity(g, g_dot), atol=1e-12)
    np.testing.assert_allclose(d["right_dot"], geomech.spatial_velocity(g, g_dot), atol=1e-12)
    np.testing.assert_allclose(geomech.TeLg(g) @ d["xi_b"], g_dot, atol=1e-12)   # eq. (66)
    np.testing.assert_allclose(geomech.TeRg(g) @ d["xi_s"], g_dot, atol=1e-12)   # eqs. (81), (86)
    ax = fig.axes[0]
    heads = [np.asarray(p.get_xy())[0] for p in ax.patches if len(p.get_xy()) in (3, 4)]
    for tip in (g.translation() + g_dot[:2], d["xi_b"][:2], d["xi_s"][:2]):
        assert any(np.allclose(hd, tip, atol=1e-12) for hd in heads)
    plt.close(fig)


def test_beta_sweep_right_velocity_is_constant_left_rotates():
    import matplotlib.pyplot as plt

    g = SE2.from_xy_theta(0.5, 1.0, 0.3)
    g_dot = np.array([0.4, 0.1, 0.7])
    anim = beta_sweep_animation(g, g_dot, u=0.8, v=-0.3, frames=6)
    s = anim.sweep
    betas = s["betas"]
    np.testing.assert_allclose(betas, np.arange(6) * 2 * np.pi / 6)
    right = s["right"]["velocities"]
    np.testing.assert_allclose(right, np.broadcast_to(right[0], right.shape), atol=1e-12)
    for i, b in enumerate(betas):
        h = SE2.from_xy_theta(0.8, -0.3, b)
        assert s["left"]["poses"][i].allclose(h @ g)
        assert s["right"]["poses"][i].allclose(g @ h)
        np.testing.assert_allclose(s["left"]["velocities"][i], geomech.TgLh(g, h) @ g_dot, atol=1e-12)
        np.testing.assert_allclose(right[i], geomech.TgRh(g, h) @ g_dot, atol=1e-12)
    # a frame drawn by the animation shows the transported body of that frame
    anim._func(3)
    drawn = _bodies(anim._fig.axes[0])
    assert any(np.allclose(b, s["left"]["poses"][3] @ BODY_OUTLINE, atol=1e-12) for b in drawn)
    anim._draw_was_started = True  # silence "deleted without rendering"
    plt.close(anim._fig)
    with pytest.raises(ValueError, match="argument 'frames' must be an integer >= 2"):
        beta_sweep_animation(frames=1)
