"""Longer snakes (issue 14, point 3): serpenoid gaits on four- and five-link snakes with three wheels.

The connection's constraints for unequal four- and five-link snakes, the check of the
determinant against the axle lines and the singular sets are tested in test_snake_connection.py
and test_gait_check.py; here: the serpenoid, the equal and palindromic snakes' connections,
which serpenoids a snake with three wheels can follow (a symmetric wheeled span makes every
meeting with D = 0 removable), and the motion against an independent solve_ivp simulation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import geomech
from geomech.locomotion.gaits import serpenoid_gait
from geomech.locomotion.reconstruction import check_gait

EQUAL4 = {w: geomech.KinematicSnake([1.0] * 4, wheels=w) for w in [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]}
EQUAL5 = {w: geomech.KinematicSnake([1.0] * 5, wheels=w) for w in [(1, 2, 3), (1, 3, 5), (2, 3, 4), (1, 2, 4), (1, 4, 5)]}
PALINDROMIC5 = geomech.KinematicSnake([0.8, 1.1, 1.2, 1.1, 0.8], wheels=(1, 3, 5))
TAPERED4 = geomech.KinematicSnake([1.15, 1.05, 0.95, 0.85], wheels=(1, 2, 4))
TAPERED5 = geomech.KinematicSnake([1.2, 1.1, 1.0, 0.9, 0.8], wheels=(1, 3, 5))


# ---------------------------------------------------------------------- the serpenoid
def test_serpenoid_formula_and_attributes():
    g = serpenoid_gait(4, 0.5, 0.7, offset=[0.1, -0.2, 0.0, 0.3], period=3.0)
    t = np.linspace(-2.0, 5.0, 13)
    i = np.arange(4)
    expected = np.array([0.1, -0.2, 0.0, 0.3]) + 0.5 * np.sin(2 * np.pi / 3.0 * t[:, None] - i * 0.7)
    np.testing.assert_allclose(g.alpha(t), expected, atol=1e-15)
    assert isinstance(g, geomech.FourierGait) and g.n_shape == 4 and g.n_harmonics == 1 and g.period == 3.0
    assert (g.amplitude, g.phase_lag) == (0.5, 0.7) and g.offset.tolist() == [0.1, -0.2, 0.0, 0.3]
    np.testing.assert_allclose(serpenoid_gait(3, 0.5, 0.7, offset=0.2).alpha(t) - 0.2,
                               serpenoid_gait(3, 0.5, 0.7).alpha(t), atol=1e-15)


@pytest.mark.parametrize("n, a, zeta, offset", [(2, 0.7, 2.7, 0.0), (3, 0.5, 1.0, 0.3), (4, -0.4, -0.9, [0.2, 0.1, 0.0, -0.5])])
def test_serpenoid_is_closed_and_its_rate_is_the_derivative(n, a, zeta, offset, rng):
    g = serpenoid_gait(n, a, zeta, offset=offset, period=2.5)
    t = rng.uniform(-4.0, 4.0, size=(3, 5))
    h = 1e-5
    np.testing.assert_allclose(g.alpha_dot(t), (g.alpha(t + h) - g.alpha(t - h)) / (2 * h), atol=1e-9)
    np.testing.assert_allclose(g.alpha(t + g.period), g.alpha(t), atol=1e-13)
    # the phase lag: each joint repeats the one in front of it zeta / omega later
    w = 2 * np.pi / g.period
    centred = g.alpha(t) - g.offset
    np.testing.assert_allclose(centred[..., 1:], (g.alpha(t - zeta / w) - g.offset)[..., :-1], atol=1e-13)
    if np.all(g.offset == 0):  # zero mean: alpha(t + T/2) = -alpha(t)
        np.testing.assert_allclose(g.alpha(t + g.period / 2), -g.alpha(t), atol=1e-13)


def test_the_papers_gait_is_a_serpenoid():
    """-A sin(t + phi) = A sin(t - (pi - phi)): phase lag pi - 25 degrees."""
    t = np.linspace(0.0, 7.0, 29)
    np.testing.assert_allclose(serpenoid_gait(2, math.radians(40), math.pi - math.radians(25)).alpha(t),
                               geomech.paper_gait("25deg").alpha(t), atol=1e-15)


@pytest.mark.parametrize(
    "kwargs, exc, pattern",
    [
        (dict(n_joints=0), ValueError, r"'n_joints' must be an integer >= 1"),
        (dict(n_joints=2.0), TypeError, r"'n_joints' must be an integer"),
        (dict(n_joints=True), TypeError, r"'n_joints' must be an integer"),
        (dict(amplitude=float("nan")), ValueError, r"'amplitude' must be finite"),
        (dict(amplitude="0.5"), TypeError, r"'amplitude' must be a real number"),
        (dict(phase_lag=1j), TypeError, r"'phase_lag' must be a real number"),
        (dict(offset=[0.1, 0.2]), ValueError, r"'offset' must be a scalar or have shape \(3,\)"),
        (dict(offset=[np.inf, 0, 0]), ValueError, r"'offset' contains 1 non-finite"),
        (dict(offset="a"), TypeError, r"'offset' must be numeric"),
        (dict(period=0.0), ValueError, r"'period' must be a positive number"),
        (dict(period=-1.0), ValueError, r"'period' must be a positive number"),
        (dict(period=None), ValueError, r"'period' must be a positive number"),
    ],
)
def test_serpenoid_bad_input(kwargs, exc, pattern):
    args = dict(n_joints=3, amplitude=0.5, phase_lag=1.0) | kwargs
    with pytest.raises(exc, match=r"serpenoid_gait: argument " + pattern):
        serpenoid_gait(**args)


# ---------------------------------------------------------------------- connections of the chapter's snakes
CONNECTED = {f"N4-equal-{w}": s for w, s in EQUAL4.items()} | {f"N5-equal-{w}": s for w, s in EQUAL5.items()} | {
    "N5-palindromic": PALINDROMIC5, "N4-tapered": TAPERED4, "N5-tapered": TAPERED5}


@pytest.mark.parametrize("name", CONNECTED)
def test_connection_satisfies_the_pfaffian_constraints(name, rng):
    snake = CONNECTED[name]
    a = rng.uniform(-1.5, 1.5, size=(30, snake.n_joints))
    ad = rng.normal(size=a.shape)
    xi = np.einsum("kij,kj->ki", snake.connection(a), ad)
    resid = np.einsum("kij,kj->ki", snake.pfaffian(a), np.concatenate([xi, ad], axis=-1))
    np.testing.assert_allclose(resid / (1.0 + np.abs(xi).max(axis=-1, keepdims=True)), 0.0, atol=1e-11)


# ---------------------------------------------------------------------- which serpenoids a snake can follow
SYMMETRIC_SPANS = {"N3-equal": geomech.KinematicSnake.paper(), "N3-palindromic": geomech.KinematicSnake([0.7, 1.2, 0.7]),
                   **{f"N4-equal-{w}": EQUAL4[w] for w in [(1, 2, 3), (2, 3, 4)]},
                   **{f"N5-equal-{w}": EQUAL5[w] for w in [(1, 2, 3), (1, 3, 5), (2, 3, 4)]},
                   "N5-palindromic": PALINDROMIC5,
                   "N4-span-palindromic": geomech.KinematicSnake([1.3, 0.8, 1.3, 0.5], wheels=(1, 2, 3))}
ASYMMETRIC_SPANS = {"N3-unequal": geomech.KinematicSnake([0.7, 1.2, 0.4]),
                    **{f"N4-equal-{w}": EQUAL4[w] for w in [(1, 2, 4), (1, 3, 4)]},
                    **{f"N5-equal-{w}": EQUAL5[w] for w in [(1, 2, 4), (1, 4, 5)]},
                    "N4-tapered": TAPERED4, "N5-tapered": TAPERED5}
SERPENOIDS = [(0.3, 0.5, 0.0), (0.6, 1.2, 0.0), (0.9, 2.3, 0.0), (0.5, 1.0, 0.15), (0.5, -0.8, -0.3)]


@pytest.mark.parametrize("name", SYMMETRIC_SPANS)
def test_a_symmetric_wheeled_span_meets_d_zero_only_removably(name):
    """Mirror-symmetric (palindromic) shapes of a span that reads the same from both ends are singular, and there
    the serpenoid's rate is anti-palindromic: the reflection forbids a pole. Also with a turning offset."""
    snake = SYMMETRIC_SPANS[name]
    first, last = snake.wheels[0], snake.wheels[-1]
    span = slice(first - 1, last - 1)  # the joints between the first and the last wheeled link
    for a, zeta, turn in SERPENOIDS:
        gait = serpenoid_gait(snake.n_joints, a, zeta, offset=turn)
        report = check_gait(snake, gait, samples=256)
        assert report.ok and report.removable.all() and len(report.crossings) >= 2
        assert np.all(np.isfinite(report.limits))
        shapes, rates = report.alpha_at_crossings[:, span], gait.alpha_dot(report.crossings)[:, span]
        np.testing.assert_allclose(shapes, shapes[:, ::-1], atol=1e-9)
        np.testing.assert_allclose(rates, -rates[:, ::-1], atol=1e-8)


@pytest.mark.parametrize("name", ASYMMETRIC_SPANS)
def test_an_asymmetric_wheeled_span_meets_poles(name):
    snake = ASYMMETRIC_SPANS[name]
    for a, zeta, turn in SERPENOIDS[:3]:
        report = check_gait(snake, serpenoid_gait(snake.n_joints, a, zeta, offset=turn), samples=256)
        assert len(report.crossings) >= 2 and not report.removable.any() and not report.ok


def test_an_isolated_exception_wheels_124_at_120_degrees():
    """zeta = 120 degrees makes wheels 1, 2, 4 of four equal links parallel exactly when D = 0: removable."""
    snake = EQUAL4[(1, 2, 4)]
    gait = serpenoid_gait(3, 0.5, 2 * np.pi / 3)
    report = check_gait(snake, gait)
    assert report.ok and report.removable.all()
    a = report.alpha_at_crossings
    np.testing.assert_allclose(a[:, 0], 0.0, atol=1e-12)
    np.testing.assert_allclose(a[:, 1] + a[:, 2], 0.0, atol=1e-12)
    assert not check_gait(snake, serpenoid_gait(3, 0.5, 2 * np.pi / 3 + 0.05)).ok


def test_an_offset_serpenoid_avoids_d_zero_on_asymmetric_snakes():
    for snake, pattern in ((EQUAL4[(1, 2, 4)], [1, 1, -1]), (TAPERED4, [1, 1, -1]), (TAPERED5, [1, 1, -1, -1])):
        gait = serpenoid_gait(snake.n_joints, math.radians(20), -math.radians(60), offset=math.radians(60) * np.array(pattern))
        report = check_gait(snake, gait)
        assert report.ok and report.crossings.shape == (0,) and report.closest_distance > 0.1
        net = snake.simulate(gait, steps_per_period=256).net_displacement()
        assert net[0] > 0 and abs(net[2]) > 0.1  # forward, but turning: the offset breaks the mirror symmetry


def test_extra_links_outside_a_consecutive_span_are_dragged_along():
    """Wheels on links 1-3 (or 2-4) of equal links: the body frame moves as the three-link snake's."""
    gait3 = serpenoid_gait(2, 0.5, 1.0)
    ref = geomech.KinematicSnake.paper().simulate(gait3, steps_per_period=256)
    tr = EQUAL4[(1, 2, 3)].simulate(serpenoid_gait(3, 0.5, 1.0), steps_per_period=256)  # span = links 1-3, body link 2
    np.testing.assert_allclose(tr.g.xy_theta(), ref.g.xy_theta(), atol=1e-12)
    # wheels 2-4 of five links, body link 3: the sub-gait (alpha_2, alpha_3) is the serpenoid delayed by zeta
    tr = EQUAL5[(2, 3, 4)].simulate(serpenoid_gait(4, 0.5, 1.0), steps_per_period=256)
    np.testing.assert_allclose(np.hypot(*tr.net_displacement()[:2]), np.hypot(*ref.net_displacement()[:2]), atol=1e-9)


@pytest.mark.parametrize("snake", [geomech.KinematicSnake.paper(), EQUAL5[(1, 3, 5)], PALINDROMIC5], ids=["N3", "N5", "N5-pal"])
def test_zero_mean_serpenoid_on_a_symmetric_snake_does_not_turn(snake):
    tr = snake.simulate(serpenoid_gait(snake.n_joints, math.radians(30), math.radians(60)), steps_per_period=256)
    assert abs(tr.net_displacement()[2]) < 1e-12


def test_chapter_numbers():
    """The values the chapter quotes (amplitude 30, phase lag 60 degrees, equal links of length 1)."""
    gait = lambda n: serpenoid_gait(n, math.radians(30), math.radians(60))  # noqa: E731
    d3 = geomech.KinematicSnake.paper().simulate(gait(2), steps_per_period=1024).net_displacement()
    d5 = EQUAL5[(1, 3, 5)].simulate(gait(4), steps_per_period=1024).net_displacement()
    np.testing.assert_allclose(d5, [5.0124, 0.0, 0.0], atol=1e-4)
    np.testing.assert_allclose(np.hypot(*d3[:2]), 5.0124, atol=1e-4)


# ---------------------------------------------------------------------- against scipy's solve_ivp
def _solve_ivp_motion(snake, gait, t_eval):
    """g_dot = g hat(xi) in (x, y, theta), xi = snake.body_velocity(alpha(t), alpha_dot(t)): an independent integrator."""
    from scipy.integrate import solve_ivp

    def rhs(t, q):
        xi = snake.body_velocity(gait.alpha(t), gait.alpha_dot(t))
        c, s = math.cos(q[2]), math.sin(q[2])
        return [c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]]

    sol = solve_ivp(rhs, (t_eval[0], t_eval[-1]), [0.0, 0.0, 0.0], method="DOP853", t_eval=t_eval, rtol=1e-10, atol=1e-12)
    assert sol.success
    return sol.y.T


@pytest.mark.parametrize(
    "snake, gait, tol",
    [
        (TAPERED4, serpenoid_gait(3, math.radians(20), -math.radians(60), offset=math.radians(60) * np.array([1, 1, -1])), 1e-8),
        (TAPERED5, serpenoid_gait(4, math.radians(20), -math.radians(60), offset=math.radians(60) * np.array([1, 1, -1, -1])), 1e-8),
        # crosses D = 0 twice, removably (t = 165 and 345 degrees): the ratio loses digits near there, not the limit
        (EQUAL5[(1, 3, 5)], serpenoid_gait(4, math.radians(30), math.radians(50)), 1e-7),
        (PALINDROMIC5, serpenoid_gait(4, math.radians(25), math.radians(100), offset=0.1), 1e-7),
    ],
    ids=["N4-tapered-offset", "N5-tapered-offset", "N5-equal-zero-mean", "N5-palindromic-turning"],
)
def test_serpenoid_motion_matches_solve_ivp(snake, gait, tol):
    tr = snake.simulate(gait, periods=1, steps_per_period=1024)
    ref = _solve_ivp_motion(snake, gait, tr.t[::64])
    ours = np.column_stack([tr.x, tr.y, tr.theta])[::64]
    scale = 1.0 + np.abs(ref).max()
    np.testing.assert_allclose(ours / scale, ref / scale, atol=tol)
