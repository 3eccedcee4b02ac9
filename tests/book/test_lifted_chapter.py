"""Helpers of the chapter "Lifted actions": transport by L_h / R_h and the registry records.

* :func:`geomech.velocities.transport` against finite differences of the curves
  ``h g(t)`` and ``g(t) h`` (the defining identity of the lifted actions, paper eqs. (64),
  (79)), over random elements drawn the four ways of ``conftest.py``;
* what each transport preserves (paper eqs. (52)-(54), (67)-(69)), the chain rules
  ``T_{kg}L_h T_gL_k = T_gL_{hk}`` and ``T_{gk}R_h T_gR_k = T_gR_{kh}``;
* the symbolic :func:`geomech_book.paper.lifted.lifted_action_from_velocities` against
  :mod:`geomech.symbolic`, and the verdicts of the records of :mod:`geomech_book.paper.lifted`.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from conftest import ATOL, RTOL, SAMPLERS, sample_se2

import geomech
from geomech_book import errata
from geomech_book import paper
from geomech import SE2
from geomech import symbolic
from geomech.velocities import transport
from geomech_book.demos.lifted import velocities_before_after
from geomech_book.paper.lifted import NUMBERS, lifted_action_from_velocities

samplers = pytest.mark.parametrize("kind", SAMPLERS)
EPS = 1e-6


def _unwrap(d):
    d = np.array(d)
    d[..., 2] = (d[..., 2] + np.pi) % (2 * np.pi) - np.pi
    return d


def _curve(g: SE2, g_dot: np.ndarray, t: float) -> SE2:
    """A curve through g with coordinate velocity g_dot at t = 0 (straight in coordinates)."""
    return SE2.from_xy_theta(g.xy_theta() + t * g_dot)


@samplers
@pytest.mark.parametrize("side", ["left", "right"])
def test_transport_is_the_velocity_of_the_transported_curve(kind, side, rng):
    g, h = sample_se2(kind, rng), sample_se2("uniform", rng)
    g_dot = rng.normal(size=g.batch_shape + (3,))
    pose, vel = transport(g, g_dot, h, side)

    def act(k):
        return h @ k if side == "left" else k @ h

    assert pose.allclose(act(g))
    fd = _unwrap(act(_curve(g, g_dot, EPS)).xy_theta() - act(_curve(g, g_dot, -EPS)).xy_theta()) / (2 * EPS)
    np.testing.assert_allclose(vel, fd, atol=1e-6 * (1 + np.abs(vel).max()))


@samplers
def test_left_keeps_body_right_keeps_spatial(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2("uniform", rng)
    g_dot = rng.normal(size=g.batch_shape + (3,))
    left = velocities_before_after(g, g_dot, h, "left")
    right = velocities_before_after(g, g_dot, h, "right")
    assert left["preserved"] == "body" and right["preserved"] == "spatial"
    np.testing.assert_allclose(left["after"]["body"], left["before"]["body"], rtol=RTOL, atol=1e-9)
    np.testing.assert_allclose(right["after"]["spatial"], right["before"]["spatial"], rtol=RTOL, atol=1e-9)
    np.testing.assert_allclose(left["before"]["g_dot"], g_dot, atol=0)
    # the angular rate is the same for every transport (both actions add a constant angle)
    np.testing.assert_allclose(left["after"]["g_dot"][..., 2], g_dot[..., 2], atol=ATOL)
    np.testing.assert_allclose(right["after"]["g_dot"][..., 2], g_dot[..., 2], atol=ATOL)


@samplers
def test_chain_rules_of_the_lifted_actions(kind, rng):
    """L_h L_k = L_{hk} and R_h R_k = R_{kh}, hence their lifted actions compose likewise."""
    g, h, k = sample_se2(kind, rng), sample_se2("uniform", rng), sample_se2("exp_normal", rng)
    np.testing.assert_allclose(geomech.TgLh(k @ g, h) @ geomech.TgLh(g, k), geomech.TgLh(g, h @ k), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(geomech.TgRh(g @ k, h) @ geomech.TgRh(g, k), geomech.TgRh(g, k @ h), rtol=RTOL, atol=1e-9)


def test_transport_by_inverse_reaches_identity_with_body_or_spatial_velocity(rng):
    """Paper eqs. (65), (80): L_{g^-1} and R_{g^-1} both take g to e, with xi_b or xi_s."""
    g = sample_se2("uniform", rng)
    g_dot = rng.normal(size=g.batch_shape + (3,))
    e = SE2.identity(g.batch_shape)
    for side, expected in (("left", geomech.body_velocity(g, g_dot)), ("right", geomech.spatial_velocity(g, g_dot))):
        pose, vel = transport(g, g_dot, g.inverse(), side)
        assert pose.allclose(e)
        np.testing.assert_allclose(vel, expected, rtol=RTOL, atol=1e-9)


def test_transport_batches_broadcast():
    g = SE2.from_xy_theta(np.zeros(4), np.arange(4.0), np.linspace(0, 1, 4))
    h = SE2.from_xy_theta(1.0, 2.0, 0.3)
    pose, vel = transport(g, [1.0, 0.0, 0.5], h, "right")
    assert pose.batch_shape == (4,) and vel.shape == (4, 3)


def test_transport_bad_input_names_the_argument():
    g = SE2.identity()
    with pytest.raises(TypeError, match="argument 'g' must be an SE2"):
        transport(np.zeros(3), [0, 0, 0], g)
    with pytest.raises(TypeError, match="argument 'h' must be an SE2"):
        transport(g, [0, 0, 0], "h")
    with pytest.raises(ValueError, match="argument 'side' must be 'left' or 'right'"):
        transport(g, [0, 0, 0], g, "up")
    with pytest.raises(ValueError, match="argument 'g_dot' must have shape"):
        transport(g, [0, 0], g)
    with pytest.raises(ValueError, match="'g_dot' contains 1 non-finite"):
        transport(g, [0, np.nan, 0], g)
    with pytest.raises(ValueError, match="batch shapes do not broadcast"):
        transport(SE2.identity((2,)), np.zeros((3, 3)), g)


@pytest.mark.parametrize("action, expected", [("left", symbolic.TgLh), ("right", symbolic.TgRh)])
def test_lifted_action_from_velocities_is_the_jacobian(action, expected):
    """Paper eqs. (24)-(25): the velocity map of L_h (R_h) is its differential."""
    g = symbolic.pose_symbols()
    h = symbolic.pose_symbols("h")
    rates = sp.symbols("a b c", real=True)
    got = lifted_action_from_velocities(action, g, h, rates)
    assert symbolic.simplify_matrix(got - expected(g, h)) == sp.zeros(3, 3)


def test_lifted_action_from_velocities_rejects_unknown_action():
    with pytest.raises(ValueError, match="argument 'action' must be 'left' or 'right'"):
        lifted_action_from_velocities("middle")


def test_records_are_registered_with_their_expected_verdicts():
    registered = {eq.number for eq in paper.equations()}
    assert set(NUMBERS) <= registered
    wrong = {n for n in NUMBERS if not paper.get(n).expects_match}
    assert wrong == {"(68)"}
    for n in NUMBERS:
        assert errata.check(n).matches == paper.get(n).expects_match, n
