"""The Magnus integrators on Gauss-Legendre nodes: order, bracket sign, agreement with RKMK4 and scipy."""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech import SE2, integrators
from geomech.locomotion.reconstruction import body_velocity_along

PAPER = geomech.KinematicSnake.paper()
ETA, ZETA = np.array([1.0, -0.5, 2.0]), np.array([0.3, 0.8, -1.3])
GAUSS2_NODES = 0.5 + np.sqrt(3.0) / 6.0 * np.array([-1.0, 1.0])  # for the fourth-order method, written out here


def _magnus4(xi_1, xi_2, h, sign=1.0):
    """The fourth-order Magnus step on two Gauss nodes, h/2 (xi_1 + xi_2) + sqrt(3)/12 h^2 [xi_1, xi_2]
    (the sign of the bracket term is that of g_dot = g hat(xi); ``sign=-1`` gives the Y_dot = A Y form)."""
    return 0.5 * h * (xi_1 + xi_2) + sign * np.sqrt(3.0) / 12.0 * h * h * geomech.bracket(xi_1, xi_2)


def _xi_exact(t):
    """The body velocity of g(t) = exp(t eta) exp(t zeta): Ad_{exp(-t zeta)} eta + zeta."""
    return SE2.exp(-np.asarray(t)[..., None] * ZETA).adjoint() @ ETA + ZETA


def _g_exact(t):
    return SE2.exp(t * ETA) @ SE2.exp(t * ZETA)


def _magnus(order, xi_fun, t1, steps, sign=1.0):
    """g(t1) from the identity by Magnus steps; ``sign`` multiplies the bracket terms (-1: the Y_dot = A Y form)."""
    h = t1 / steps
    nodes = GAUSS2_NODES if order == 4 else integrators.GAUSS3_NODES
    xi = [xi_fun(h * (np.arange(steps) + c)) for c in nodes]
    if order == 4:
        om = _magnus4(xi[0], xi[1], h, sign)
    else:
        assert sign == 1.0
        om = integrators.magnus6_increments(*xi, h)
    return integrators.compose_increments(SE2.identity(), om)[0][-1]


def _slope(steps, errors):
    return float(-np.polyfit(np.log(steps), np.log(errors), 1)[0])


@pytest.mark.parametrize("order, steps", [(4, [10, 20, 40, 80]), (6, [5, 10, 20, 40])])
def test_order_of_convergence_on_an_exact_solution(order, steps):
    exact = _g_exact(3.0).as_matrix()
    errors = [np.abs(_magnus(order, _xi_exact, 3.0, m).as_matrix() - exact).max() for m in steps]
    assert order - 0.25 < _slope(steps, errors) < order + 0.3, errors


def test_the_bracket_sign_is_that_of_a_body_velocity():
    """With the sign of Y_dot = A Y (bracket reversed) the method drops to order 2."""
    exact = _g_exact(3.0).as_matrix()
    steps = [10, 20, 40, 80]
    right = [np.abs(_magnus(4, _xi_exact, 3.0, m).as_matrix() - exact).max() for m in steps]
    wrong = [np.abs(_magnus(4, _xi_exact, 3.0, m, sign=-1.0).as_matrix() - exact).max() for m in steps]
    assert 1.8 < _slope(steps, wrong) < 2.2
    assert right[-1] < 1e-3 * wrong[-1]


def test_one_step_matches_the_logarithm_of_the_exact_step():
    """Omega = log(g(0)^-1 g(h)) to O(h^5) (order 4) and O(h^7) (order 6): halving h divides the error by 32, 128."""
    for order, ratio in ((4, 32.0), (6, 128.0)):
        errors = []
        for h in (0.1, 0.05):
            nodes = GAUSS2_NODES if order == 4 else integrators.GAUSS3_NODES
            xi = [_xi_exact(np.array([c * h])) for c in nodes]
            om = (_magnus4 if order == 4 else integrators.magnus6_increments)(*xi, h)
            errors.append(np.abs(om[0] - _g_exact(h).log()).max())
        assert ratio / 1.5 < errors[0] / errors[1] < ratio * 1.5, (order, errors)


def test_constant_twists_and_broadcasting():
    xi = np.array([[0.4, -0.2, 1.5], [1.0, 0.0, -0.3]])
    np.testing.assert_allclose(integrators.magnus6_increments(xi, xi, xi, 0.5), 0.5 * xi, rtol=1e-15)
    np.testing.assert_allclose(integrators.magnus6_increments(xi, xi, xi, [0.5, 2.0]), [[0.5], [2.0]] * xi, rtol=1e-15)
    one = integrators.magnus6_increments(xi[0], xi, xi, 0.5)  # batch shapes () and (2,) broadcast
    assert one.shape == (2, 3)
    with pytest.raises(ValueError, match=r"magnus6_increments: batch shapes do not broadcast"):
        integrators.magnus6_increments(np.zeros((2, 3)), np.zeros((3, 3)), np.zeros((2, 3)), 0.1)


def test_magnus6_agrees_with_rkmk4_on_the_paper_gait():
    gait = geomech.paper_gait("25deg")
    xi_fun = lambda t: body_velocity_along(PAPER, gait, t)  # noqa: E731 - increasing times, crossings resolved

    rkmk4 = integrators.integrate_body_velocity(xi_fun, 0.0, gait.period, 2048)[1][-1]
    magnus = _magnus(6, xi_fun, gait.period, 128)
    np.testing.assert_allclose(magnus.xy_theta(), rkmk4.xy_theta(), rtol=0, atol=1e-13)
    np.testing.assert_allclose(PAPER.simulate(gait, steps_per_period=128).g[-1].xy_theta(), magnus.xy_theta(),
                               rtol=0, atol=1e-15)


def test_simulate_agrees_with_scipy_solve_ivp():
    integrate = pytest.importorskip("scipy.integrate")
    gait = geomech.paper_gait("25rad")

    def rhs(t, q):  # q = (x, y, theta): q_dot = (R(theta) (xi_x, xi_y), xi_theta)
        xi = body_velocity_along(PAPER, gait, [t])[0]
        c, s = np.cos(q[2]), np.sin(q[2])
        return [c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]]

    sol = integrate.solve_ivp(rhs, (0.0, gait.period), [0.0, 0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(PAPER.simulate(gait, steps_per_period=128).g[-1].xy_theta(), sol.y[:, -1],
                               rtol=0, atol=1e-10)


def test_integrate_body_velocity_with_the_magnus_method():
    exact = _g_exact(3.0).as_matrix()
    steps = [5, 10, 20, 40]
    errors = [np.abs(integrators.integrate_body_velocity(_xi_exact, 0.0, 3.0, m, method="magnus6")[1][-1].as_matrix()
                     - exact).max() for m in steps]
    assert 5.75 < _slope(steps, errors) < 6.3, errors
    t, g, theta = integrators.integrate_body_velocity(_xi_exact, 0.0, 3.0, 40, SE2.from_xy_theta(1.0, 2.0, 0.5),
                                                      method="magnus6")
    assert t.shape == (41,) and g.batch_shape == (41,) and theta[0] == 0.5
    assert g[-1].allclose(SE2.from_xy_theta(1.0, 2.0, 0.5) @ _g_exact(3.0), atol=1e-10)
    with pytest.raises(ValueError, match=r"integrate_body_velocity: argument 'method' must be 'rkmk4' or 'magnus6'"):
        integrators.integrate_body_velocity(_xi_exact, 0.0, 1.0, 4, method="rk4")
