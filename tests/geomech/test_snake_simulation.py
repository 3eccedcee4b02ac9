"""Kinematic snake: gaits (eqs. (121)-(122)), RKMK4 reconstruction, singular crossings, net motion."""

from __future__ import annotations

import math

import numpy as np
import pytest

import geomech
from geomech import SE2
from geomech.integrators import integrate_body_velocity

PAPER = geomech.KinematicSnake.paper(1.0)


def _slope(steps, errors):
    return -np.polyfit(np.log(steps), np.log(errors), 1)[0]


# ---------------------------------------------------------------------- gaits
def test_paper_gait_units_and_phases():
    g = geomech.paper_gait("25deg")
    assert g.n_shape == 2 and g.period == pytest.approx(2 * np.pi)
    t = np.array([0.0, 0.7, np.pi / 2])
    a = np.radians(40.0)
    np.testing.assert_allclose(g.alpha(t)[:, 0], a * np.sin(t), atol=1e-15)
    np.testing.assert_allclose(g.alpha(t)[:, 1], -a * np.sin(t + np.radians(25)), atol=1e-15)
    np.testing.assert_allclose(g.alpha_dot(t)[:, 1], -a * np.cos(t + np.radians(25)), atol=1e-15)
    r = geomech.paper_gait("25rad")
    np.testing.assert_allclose(r.alpha(t)[:, 1], -a * np.sin(t + 25.0), atol=1e-15)
    assert r.phase == 25.0 and g.phase == pytest.approx(np.radians(25))
    with pytest.raises(TypeError, match=r"'phase' must be a string"):
        geomech.paper_gait(25)
    with pytest.raises(ValueError, match=r"'phase' must look like"):
        geomech.paper_gait("25")


GAITS = {
    "paper-deg": lambda: geomech.paper_gait("25deg"),
    "fourier": lambda: geomech.FourierGait([[0.1, 0.3, -0.2, 0.05, 0.1], [-0.2, 0.0, 0.4, 0.1, 0.0]], period=3.0),
    "ellipse": lambda: geomech.EllipseGait([0.1, -0.3], [0.5, 0.2], tilt=0.4, period=4.0),
    "ellipse-cw": lambda: geomech.EllipseGait([0.1, -0.3], [0.5, 0.2], tilt=0.4, period=4.0, clockwise=True),
}


@pytest.mark.parametrize("name", GAITS)
def test_gait_derivative_is_exact_and_periodic(name, rng):
    g = GAITS[name]()
    t = rng.uniform(-5, 5, size=(3, 4))
    h = 1e-5
    fd = (g.alpha(t + h) - g.alpha(t - h)) / (2 * h)
    np.testing.assert_allclose(g.alpha_dot(t), fd, atol=1e-9)
    assert g.alpha(t).shape == (3, 4, 2)
    np.testing.assert_allclose(g.alpha(t + g.period), g.alpha(t), atol=1e-13)


def test_ellipse_orientation():
    ccw = geomech.EllipseGait([0.0, 0.0], [0.5, 0.2], period=1.0)
    cw = geomech.EllipseGait([0.0, 0.0], [0.5, 0.2], period=1.0, clockwise=True)
    # signed area (shoelace) of the loop: positive counter-clockwise
    t = np.linspace(0, 1, 2001)[:-1]
    for g, sign in ((ccw, 1), (cw, -1)):
        a = g.alpha(t)
        area = 0.5 * np.sum(a[:, 0] * np.roll(a[:, 1], -1) - np.roll(a[:, 0], -1) * a[:, 1])
        assert area == pytest.approx(sign * np.pi * 0.5 * 0.2, rel=1e-5)


# ---------------------------------------------------------------------- integrator
def test_rkmk4_order_on_an_exact_solution():
    """g(t) = exp(t eta) exp(t zeta) has body velocity Ad_{exp(-t zeta)} eta + zeta."""
    eta, zeta = np.array([1.0, -0.5, 2.0]), np.array([0.3, 0.8, -1.3])

    def xi(t):
        return SE2.exp(-t[:, None] * zeta).adjoint() @ eta + zeta

    exact = SE2.exp(3 * eta) @ SE2.exp(3 * zeta)
    steps = np.array([10, 20, 40, 80])
    errs = []
    for m in steps:
        _, g, _ = integrate_body_velocity(xi, 0.0, 3.0, int(m))
        errs.append(np.abs(g[-1].as_matrix() - exact.as_matrix()).max())
    assert 3.8 < _slope(steps, errs) < 4.2


@pytest.fixture(scope="module")
def references():
    return {ph: PAPER.simulate(geomech.paper_gait(ph), steps_per_period=8192) for ph in ("25deg", "25rad")}


@pytest.mark.parametrize("phase", ["25deg", "25rad"])
def test_order_of_convergence_and_default_accuracy(phase, references):
    ref = references[phase]
    gait = geomech.paper_gait(phase)
    steps = np.array([16, 32, 64, 128])
    errs = []
    for m in steps:
        tr = PAPER.simulate(gait, steps_per_period=int(m))
        idx = np.arange(m + 1) * (8192 // m)
        errs.append(np.abs(tr.g.as_matrix() - ref.g[idx].as_matrix()).max())
    assert 5.7 < _slope(steps, errs) < 6.3  # the sixth-order Magnus method
    tr = PAPER.simulate(gait)  # default settings
    m = tr.steps_per_period
    idx = np.arange(m + 1) * (8192 // m)
    assert np.abs(tr.g.as_matrix() - ref.g[idx].as_matrix()).max() < 1e-9


def test_trajectory_accessors():
    tr = PAPER.simulate(geomech.paper_gait(), steps_per_period=64, g0=SE2.from_xy_theta(1.0, 2.0, 0.5))
    assert tr.t.shape == (65,) and len(tr) == 65
    assert tr.g.batch_shape == (65,)
    assert tr.alpha.shape == (65, 2) and tr.alpha_dot.shape == (65, 2) and tr.xi.shape == (65, 3)
    assert tr.link_poses.batch_shape == (65, 3)
    np.testing.assert_allclose([tr.x[0], tr.y[0], tr.theta[0]], [1.0, 2.0, 0.5])
    np.testing.assert_allclose(tr.link_poses[:, 1].as_matrix(), tr.g.as_matrix(), atol=1e-15)
    np.testing.assert_allclose(np.angle(np.exp(1j * (tr.theta - tr.g.rotation_angle()))), 0.0, atol=1e-12)
    np.testing.assert_array_equal(tr.xi[:, 1], 0.0 * tr.xi[:, 1])  # the body link has a wheel
    assert "Trajectory" in repr(tr)


@pytest.mark.parametrize(
    "snake, gait",
    [
        (PAPER, geomech.paper_gait("25deg")),
        (geomech.KinematicSnake([0.5, 1.0, 0.8, 0.3], wheels=(1, 2, 4)),
         geomech.FourierGait([[0.9, 0.0, 0.3], [-0.6, 0.3, 0.0], [0.0, -0.2, -0.3]], period=2.0)),
        (geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], wheels=(1, 3, 5)),
         geomech.FourierGait([[0.1, 0.0, 0.3], [0.8, 0.3, 0.0], [-0.9, -0.2, 0.2], [0.0, 0.0, -0.3]], period=5.0)),
    ],
    ids=["paper", "N4", "N5"],
)
def test_gnT_is_gT_power_n(snake, gait):
    tr = snake.simulate(gait, periods=3, steps_per_period=256)
    m = 256
    gT = tr.g[m]
    assert tr.g[2 * m].allclose(gT @ gT, atol=1e-10)
    assert tr.g[3 * m].allclose(gT @ gT @ gT, atol=1e-10)
    d = tr.cycle_displacements()
    assert d.shape == (3, 3)
    np.testing.assert_allclose(d, np.broadcast_to(d[0], d.shape), atol=1e-10)
    np.testing.assert_allclose(tr.net_displacement(), d[0])


def _five_point_derivative(f, h):
    return (f[:-4] - 8 * f[1:-3] + 8 * f[3:-1] - f[4:]) / (12 * h)


@pytest.mark.parametrize(
    "snake, gait",
    [
        (PAPER, geomech.paper_gait("25deg")),
        (PAPER, geomech.paper_gait("25rad")),
        (geomech.KinematicSnake([0.7, 1.2, 0.4]), geomech.EllipseGait([0.3, -0.4], [0.6, 0.3], tilt=0.2)),
        (geomech.KinematicSnake([0.5, 1.0, 0.8, 0.3], wheels=(1, 2, 4)),
         geomech.FourierGait([[0.9, 0.0, 0.3], [-0.6, 0.3, 0.0], [0.0, -0.2, -0.3]], period=2 * np.pi)),
        (geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], wheels=(1, 3, 5)),
         geomech.FourierGait([[0.1, 0.0, 0.3], [0.8, 0.3, 0.0], [-0.9, -0.2, 0.2], [0.0, 0.0, -0.3]], period=2 * np.pi)),
    ],
    ids=["paper-deg", "paper-rad", "N3-unequal", "N4", "N5"],
)
def test_wheels_do_not_slip_in_the_world_frame(snake, gait):
    """Finite differences of the simulated link centres: no velocity along any wheel axle."""
    m = 4096
    tr = snake.simulate(gait, steps_per_period=m)
    h = tr.t[1] - tr.t[0]
    poses = tr.link_poses  # (T, N)
    p = poses.translation()  # (T, N, 2)
    v = _five_point_derivative(p, h)  # (T-4, N, 2)
    axle = poses.rotation_matrix()[2:-2, :, :, 1]  # link y axes in the world frame
    lateral = np.einsum("tni,tni->tn", v, axle)
    speed = np.abs(v).max()
    w = [i - 1 for i in snake.wheels]
    assert np.abs(lateral[:, w]).max() < 1e-8 * max(1.0, speed)
    if len(w) < snake.n_links:  # the unwheeled links do slip
        others = [i for i in range(snake.n_links) if i not in w]
        assert np.abs(lateral[:, others]).max() > 1e-3


# ---------------------------------------------------------------------- the paper's gait
def test_paper_gait_crosses_the_singular_set_removably():
    """alpha1 = alpha2 at t = k pi - phi/2, where alpha_dot_1 + alpha_dot_2 = 0 too: xi is finite."""
    for phase in ("25deg", "25rad"):
        gait = geomech.paper_gait(phase)
        tr = PAPER.simulate(gait, steps_per_period=512)
        expected = np.sort(np.mod(np.array([0.0, np.pi]) - gait.phase / 2, 2 * np.pi))
        np.testing.assert_allclose(np.sort(tr.singular_crossings), expected, atol=1e-12)
        a = gait.alpha(tr.singular_crossings)
        np.testing.assert_allclose(a[:, 0], a[:, 1], atol=1e-12)
        np.testing.assert_allclose(gait.alpha_dot(tr.singular_crossings).sum(axis=-1), 0.0, atol=1e-12)
        assert np.all(np.isfinite(tr.xi)) and np.abs(tr.xi).max() < 10


def test_grid_hitting_the_crossing_exactly():
    """phi = 25 deg puts the crossing t* = 67 pi / 72 on a node for 144 steps and on a half step for 72."""
    gait = geomech.paper_gait("25deg")
    tstar = np.pi - gait.phase / 2
    tr = PAPER.simulate(gait, steps_per_period=144)
    k = int(round(tstar / (tr.t[1] - tr.t[0])))
    assert abs(tr.t[k] - tstar) < 1e-13
    assert PAPER.is_singular(gait.alpha(tr.t[k]), tol=1e-12)
    # the value there is the limit along the gait, (dn/dt) / (dD/dt) by l'Hopital
    d = 1e-4
    num_p, D_p = PAPER.connection_parts(gait.alpha(tstar + d))
    num_m, D_m = PAPER.connection_parts(gait.alpha(tstar - d))
    n_p, n_m = num_p @ gait.alpha_dot(tstar + d), num_m @ gait.alpha_dot(tstar - d)
    np.testing.assert_allclose(tr.xi[k], (n_p - n_m) / (D_p - D_m), atol=1e-7)
    ref = PAPER.simulate(gait, steps_per_period=144 * 32)
    for m in (72, 144):
        tr = PAPER.simulate(gait, steps_per_period=m)
        assert tr.g[-1].allclose(ref.g[-1], atol=1e-8)


@pytest.mark.parametrize("phase", ["25deg", "25rad"])
def test_net_rotation_over_a_period_is_zero(phase):
    """Mirror symmetry alpha(t + pi) = -alpha(t): the second half-cycle undoes the first's rotation."""
    tr = PAPER.simulate(geomech.paper_gait(phase), periods=2)
    d = tr.net_displacement()
    assert abs(d[2]) < 1e-12
    half = tr.steps_per_period // 2
    # theta(t + pi) - theta(pi) = -(theta(t) - theta(0))
    th = tr.theta
    np.testing.assert_allclose(th[half: 2 * half + 1] - th[half], -(th[: half + 1] - th[0]), atol=1e-12)


def test_net_displacement_values():
    """The values reported for the book (L = 1, start at t = 0): x and y scale with L."""
    d25deg = PAPER.simulate(geomech.paper_gait("25deg")).net_displacement()
    d25rad = PAPER.simulate(geomech.paper_gait("25rad")).net_displacement()
    np.testing.assert_allclose(d25deg, [0.6162416739, 0.0476119981, 0.0], atol=1e-9)
    np.testing.assert_allclose(d25rad, [-0.1847116644, 0.0042848873, 0.0], atol=1e-9)
    d2 = geomech.KinematicSnake.paper(2.0).simulate(geomech.paper_gait("25deg")).net_displacement()
    np.testing.assert_allclose(d2, 2 * d25deg * np.array([1, 1, 0]), atol=1e-9)


def test_world_y_is_not_constant():
    """Section 4 claims y = 0 throughout; only the body-frame lateral velocity xi_y vanishes."""
    tr = PAPER.simulate(geomech.paper_gait("25deg"))
    assert np.abs(tr.xi[:, 1]).max() == 0.0
    assert np.ptp(tr.y) > 0.05


# ---------------------------------------------------------------------- bad input
LINEAR = geomech.FunctionGait(
    lambda t: np.stack([-0.5 + t, 0.2 + 0 * t], -1), lambda t: np.stack([1 + 0 * t, 0 * t], -1), 2, name="line"
)


@pytest.mark.parametrize(
    "kwargs",
    [dict(duration=2.0, steps=37), dict(duration=1.4, steps=2), dict(duration=2.0, steps=100)],
    ids=["between-samples", "on-a-node", "fine"],
)
def test_pole_crossing_raises(kwargs):
    """alpha1 = alpha2 = 0.2 at t = 0.7 with alpha_dot = (1, 0): incompatible, xi is infinite."""
    with pytest.raises(ValueError, match=r"argument 'gait' (crosses|meets) the singular set D = 0"):
        PAPER.simulate(LINEAR, **kwargs)


def test_bad_simulation_input():
    with pytest.raises(ValueError, match=r"leaves the valid shape range \|alpha_i\| < pi"):
        PAPER.simulate(geomech.paper_gait("25deg", amplitude_deg=185.0))
    with pytest.raises(ValueError, match=r"not periodic; pass duration"):
        PAPER.simulate(LINEAR)
    tr = PAPER.simulate(geomech.FunctionGait(
        lambda t: np.stack([0.3 * np.sin(t), -0.3 * np.cos(t)], -1),
        lambda t: np.stack([0.3 * np.cos(t), 0.3 * np.sin(t)], -1), 2), duration=1.0, steps=10)
    with pytest.raises(ValueError, match=r"Trajectory.net_displacement: the gait .* is not periodic"):
        tr.net_displacement()
    tr = PAPER.simulate(geomech.paper_gait(), periods=1.5, steps_per_period=64)
    assert len(tr) == 97
    with pytest.raises(ValueError, match=r"covers 1.5 periods; simulate a whole number"):
        tr.net_displacement()
    with pytest.raises(ValueError, match=r"has 3 shape variable\(s\), but this 3-link snake has 2 joints"):
        PAPER.simulate(geomech.FourierGait(np.zeros((3, 3)), period=1.0))
    with pytest.raises(TypeError, match=r"'gait' must be a Gait"):
        PAPER.simulate(lambda t: t)
    with pytest.raises(ValueError, match=r"'steps_per_period' must be an integer >= 1"):
        PAPER.simulate(geomech.paper_gait(), steps_per_period=0)
    with pytest.raises(ValueError, match=r"'periods' must be a positive number"):
        PAPER.simulate(geomech.paper_gait(), periods=-1)
    with pytest.raises(ValueError, match=r"'g0' must be a single SE2"):
        PAPER.simulate(geomech.paper_gait(), g0=SE2.identity((2,)))
    nan_gait = geomech.FunctionGait(lambda t: np.full(t.shape + (2,), np.nan), lambda t: np.zeros(t.shape + (2,)), 2, period=1.0)
    with pytest.raises(ValueError, match=r"'alpha' contains 4098 non-finite"):
        PAPER.simulate(nan_gait)
    along = geomech.FunctionGait(lambda t: np.stack([0.1 * t, 0.1 * t], -1), lambda t: np.full(t.shape + (2,), 0.1), 2)
    with pytest.raises(ValueError, match=r"stays on the singular set"):
        PAPER.simulate(along, duration=1.0, steps=4)


@pytest.mark.parametrize(
    "call, exc, pattern",
    [
        (lambda: geomech.KinematicSnake([1.0, 1.0]), ValueError, r"'link_lengths' must be a 1-D sequence of at least 3"),
        (lambda: geomech.KinematicSnake([1.0, -1.0, 1.0]), ValueError, r"'link_lengths' must be positive"),
        (lambda: geomech.KinematicSnake([1.0, np.nan, 1.0]), ValueError, r"'link_lengths' contains 1 non-finite"),
        (lambda: geomech.KinematicSnake([1, 1, 1], body_link=4), ValueError, r"'body_link' must be an integer in 1..3"),
        (lambda: geomech.KinematicSnake([1, 1, 1], wheels=(1, 1, 2)), ValueError, r"'wheels' must list distinct"),
        (lambda: geomech.KinematicSnake([1, 1, 1], wheels=(0, 1, 2)), ValueError, r"'wheels' must list distinct"),
        (lambda: geomech.KinematicSnake([1, 1, 1], wheels=5), TypeError, r"'wheels' must be a sequence"),
        (lambda: geomech.KinematicSnake.paper(-1.0), ValueError, r"'L' must be a positive number"),
        (lambda: PAPER.connection([0.1, 0.2, 0.3]), ValueError, r"'alpha' must have shape \(\.\.\., 2\)"),
        (lambda: PAPER.frames([0.1, np.inf]), ValueError, r"'alpha' contains 1 non-finite"),
        (lambda: PAPER.link_poses([0.1, 0.2], np.eye(3)), TypeError, r"'g_body' must be an SE2"),
        (lambda: PAPER.link_poses(np.zeros((4, 2)), SE2.identity((3,))), ValueError, r"batch shapes do not broadcast"),
        (lambda: PAPER.body_velocity([0.1, 0.2], [1.0]), ValueError, r"'alpha_dot' must have shape"),
        (lambda: PAPER.connection([0.1, 0.2], singular="ignore"), ValueError, r"'singular' must be 'raise' or 'nan'"),
        (lambda: PAPER.is_singular([0.1, 0.2], tol=-1.0), ValueError, r"'tol' must be a non-negative"),
        (lambda: geomech.FourierGait([[0.0, 1.0]], period=1.0), ValueError, r"'coefficients' must have shape \(n_shape, 2K \+ 1\)"),
        (lambda: geomech.FourierGait([[0.0, 1.0, 0.0]], period=0.0), ValueError, r"'period' must be a positive"),
        (lambda: geomech.EllipseGait([0.0, 0.0], [-0.1, 0.2]), ValueError, r"'semi_axes' must be non-negative"),
        (lambda: geomech.FunctionGait(1, 2, 2), TypeError, r"must be callables"),
        (lambda: geomech.paper_gait().alpha("now"), TypeError, r"'t' must be numeric"),
    ],
    ids=lambda v: None,
)
def test_bad_snake_input_is_refused(call, exc, pattern):
    with pytest.raises(exc, match=pattern):
        call()


def test_period_claim_of_section_4():
    """Section 4 says a cycle lasts 6.5 s; the gait of eq. (121) has period 2 pi = 6.283 s."""
    assert geomech.paper_gait().period == pytest.approx(2 * math.pi)
    assert abs(geomech.paper_gait().period - 6.5) > 0.2
