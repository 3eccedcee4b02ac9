"""Tools that check the reconstructed motion: Lie-Euler, convergence, lateral velocities, cycles."""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech import SE2
from geomech_book.demos import motion as motion_demos

PAPER = geomech.KinematicSnake.paper()


def test_lie_euler_steps_are_exponentials_of_the_body_velocity():
    g0 = SE2.from_xy_theta(0.5, -1.0, 0.3)
    gait = geomech.paper_gait()
    tr = PAPER.simulate(gait, steps_per_period=32, g0=g0)
    xi_fun = lambda t: geomech.locomotion.reconstruction.body_velocity_along(PAPER, gait, t)  # noqa: E731
    t, poses, theta = geomech.integrators.lie_euler(xi_fun, 0.0, gait.period, 32, g0=g0)
    h = tr.t[1] - tr.t[0]
    np.testing.assert_allclose(t, tr.t, rtol=0, atol=1e-14)
    np.testing.assert_allclose(theta[1:] - theta[:-1], h * tr.xi[:-1, 2], atol=1e-14)
    assert poses.batch_shape == (33,)
    assert poses[0].allclose(g0)
    for n in (0, 7, 31):
        assert poses[n + 1].allclose(poses[n] @ SE2.exp(h * tr.xi[n]), atol=1e-12)


def test_convergence_orders():
    st = motion_demos.convergence_study(PAPER, geomech.paper_gait("25rad"), steps=(16, 32, 64, 128), reference_steps=4096)
    assert st["steps"].tolist() == [16, 32, 64, 128]
    assert 3.8 < st["order"]["RKMK4"] < 4.2
    assert 0.95 < st["order"]["Lie-Euler"] < 1.05
    assert np.all(st["errors"]["RKMK4"] < st["errors"]["Lie-Euler"])


def test_five_point_derivative_is_exact_for_quartics():
    t = np.linspace(0, 1, 21)
    h = t[1] - t[0]
    f = 3 * t**4 - t**3 + 2 * t
    np.testing.assert_allclose(motion_demos.five_point_derivative(f, h), (12 * t**3 - 3 * t**2 + 2)[2:-2], atol=1e-11)
    with pytest.raises(ValueError, match="at least 5 samples"):
        motion_demos.five_point_derivative([1.0, 2.0], 0.1)
    with pytest.raises(ValueError, match="'h' must be a positive number"):
        motion_demos.five_point_derivative(f, 0.0)


@pytest.mark.parametrize("phase", ["25deg", "25rad"])
def test_wheels_do_not_slide_but_the_link_ends_do(phase):
    tr = PAPER.simulate(geomech.paper_gait(phase), steps_per_period=2048)
    t, lat = motion_demos.lateral_velocities(tr, PAPER.frame_names)
    assert t.shape == (len(tr) - 4,)
    for name, v in lat.items():
        if name.startswith("g"):
            assert np.abs(v).max() < 1e-10, name
        else:
            assert np.abs(v).max() > 0.05, name
    # the algebraic check: the link velocities' y components vanish to rounding
    v = PAPER.link_velocities(tr.alpha, tr.xi, tr.alpha_dot)
    assert np.abs(v[..., 1]).max() < 1e-13


def test_cycle_poses():
    tr = PAPER.simulate(geomech.paper_gait(), periods=4, steps_per_period=64)
    gk = motion_demos.cycle_poses(tr)
    assert gk.batch_shape == (5,)
    assert gk[0].allclose(SE2.identity())
    assert gk[4].allclose(gk[1] @ gk[1] @ gk[1] @ gk[1], atol=1e-10)
    with pytest.raises(ValueError, match="whole number"):
        motion_demos.cycle_poses(PAPER.simulate(geomech.paper_gait(), periods=1.5, steps_per_period=64))
    with pytest.raises(TypeError, match="'trajectory' must be a Trajectory"):
        motion_demos.cycle_poses(None)


def test_comparison_table():
    c = geomech.locomotion.connection_fields.stokes_comparison(PAPER, geomech.paper_gait("25deg"))
    text = motion_demos.comparison_table({"25 deg": c}, digits=3)
    assert "| 25 deg | line integral" in text
    assert "undefined" in text and "0.616" in text and "0.641" in text
    with pytest.raises(TypeError, match="'comparisons' must be a dict"):
        motion_demos.comparison_table([c])
    with pytest.raises(TypeError, match="'comparisons' must be a dict"):
        motion_demos.comparison_table({"a": 1})
