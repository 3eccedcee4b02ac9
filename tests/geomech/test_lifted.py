"""Velocities and lifted actions (paper Sections 2.7-2.10) against finite differences.

The lifted actions are Jacobians of the actions in (x, y, theta) coordinates, so each is
checked against central differences of the action itself, and their defining properties
(what each preserves) are checked on moving bodies.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ATOL, RTOL, SAMPLERS, sample_se2, sample_twist

import geomech
from geomech import SE2

samplers = pytest.mark.parametrize("kind", SAMPLERS)
EPS = 1e-6
FD_TOL = 1e-7


def _unwrap(d):
    """Differences of angles, wrapped to (-pi, pi]."""
    d = np.array(d)
    d[..., 2] = (d[..., 2] + np.pi) % (2 * np.pi) - np.pi
    return d


def _fd_jacobian(f, q):
    """Central-difference Jacobian of f: (..., 3) -> (..., 3) in (x, y, theta) coordinates."""
    cols = []
    for i in range(3):
        dq = np.zeros_like(q)
        dq[..., i] = EPS
        cols.append(_unwrap(f(q + dq) - f(q - dq)) / (2 * EPS))
    return np.stack(cols, axis=-1)


@samplers
def test_TgLh_is_jacobian_of_left_action(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2("uniform", rng)
    fd = _fd_jacobian(lambda q: (h @ SE2.from_xy_theta(q)).xy_theta(), g.xy_theta())
    np.testing.assert_allclose(geomech.TgLh(g, h), fd, atol=FD_TOL)


@samplers
def test_TgRh_is_jacobian_of_right_action(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2("uniform", rng)
    fd = _fd_jacobian(lambda q: (SE2.from_xy_theta(q) @ h).xy_theta(), g.xy_theta())
    np.testing.assert_allclose(geomech.TgRh(g, h), fd, atol=1e-6)


@samplers
def test_special_lifted_actions(kind, rng):
    g = sample_se2(kind, rng)
    e = SE2.identity(g.batch_shape)
    np.testing.assert_allclose(geomech.TeLg(g), geomech.TgLh(e, g), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(geomech.TgLginv(g), geomech.TgLh(g, g.inverse()), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(geomech.TeRg(g), geomech.TgRh(e, g), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(geomech.TgRginv(g), geomech.TgRh(g, g.inverse()), rtol=RTOL, atol=ATOL)
    eye = np.broadcast_to(np.eye(3), g.batch_shape + (3, 3))
    np.testing.assert_allclose(geomech.TeLg(g) @ geomech.TgLginv(g), eye, atol=ATOL)
    np.testing.assert_allclose(geomech.TeRg(g) @ geomech.TgRginv(g), eye, atol=ATOL)


@samplers
def test_adjoint_is_composition_of_lifted_actions(kind, rng):
    """Paper eq. (87): Ad_g = T_g R_{g^-1} T_e L_g; eq. (88) for the inverse."""
    g = sample_se2(kind, rng)
    np.testing.assert_allclose(geomech.adjoint_from_lifted_actions(g), g.adjoint(), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(geomech.TgLginv(g) @ geomech.TeRg(g), g.inverse().adjoint(), rtol=RTOL, atol=1e-9)


def _trajectory(t, xi_b, g0):
    """A body moving with constant body velocity: g(t) = g0 exp(t xi_b) (paper eq. (43))."""
    return g0 @ SE2.exp(np.multiply.outer(t, xi_b))


@samplers
def test_body_and_spatial_velocity_from_sampled_trajectory(kind, rng):
    g0 = sample_se2(kind, rng, 1)[0]
    xi_b = sample_twist("exp_normal", rng, 1)[0]
    t = np.array([0.7 - EPS, 0.7, 0.7 + EPS])
    traj = _trajectory(t, xi_b, g0)
    q = traj.xy_theta()
    g_dot = _unwrap(q[2] - q[0]) / (2 * EPS)
    g = traj[1]
    np.testing.assert_allclose(geomech.body_velocity(g, g_dot), xi_b, atol=1e-7)
    # spatial velocity is Ad_g xi_b (paper eq. (95)), and equals vee(g_dot g^-1) from matrices
    np.testing.assert_allclose(geomech.spatial_velocity(g, g_dot), g.adjoint() @ xi_b, atol=1e-7)
    G = traj.as_matrix()
    G_dot = (G[2] - G[0]) / (2 * EPS)
    np.testing.assert_allclose(geomech.vee(G_dot @ np.linalg.inv(G[1]), atol=1e-6), geomech.spatial_velocity(g, g_dot), atol=1e-7)
    np.testing.assert_allclose(geomech.vee(np.linalg.inv(G[1]) @ G_dot, atol=1e-6), xi_b, atol=1e-7)
    # and back: g_dot from either velocity
    np.testing.assert_allclose(geomech.g_dot_from_body(g, xi_b), g_dot, atol=1e-7)
    np.testing.assert_allclose(geomech.g_dot_from_spatial(g, g.adjoint() @ xi_b), g_dot, atol=1e-7)


@samplers
def test_left_lift_preserves_body_velocity(kind, rng):
    """Moving a body by L_h leaves its body velocity unchanged (paper eqs. (52)-(54))."""
    g, h = sample_se2(kind, rng), sample_se2("uniform", rng)
    g_dot = rng.normal(size=g.batch_shape + (3,))
    moved = np.einsum("...ij,...j->...i", geomech.TgLh(g, h), g_dot)
    np.testing.assert_allclose(geomech.body_velocity(h @ g, moved), geomech.body_velocity(g, g_dot), rtol=RTOL, atol=1e-9)
    # ... but not, in general, its spatial velocity
    assert not np.allclose(geomech.spatial_velocity(h @ g, moved), geomech.spatial_velocity(g, g_dot))


@samplers
def test_right_lift_preserves_spatial_velocity(kind, rng):
    """Moving a body by R_h leaves its spatial velocity unchanged (paper eqs. (67)-(69))."""
    g, h = sample_se2(kind, rng), sample_se2("uniform", rng)
    g_dot = rng.normal(size=g.batch_shape + (3,))
    moved = np.einsum("...ij,...j->...i", geomech.TgRh(g, h), g_dot)
    np.testing.assert_allclose(geomech.spatial_velocity(g @ h, moved), geomech.spatial_velocity(g, g_dot), rtol=RTOL, atol=1e-9)
    assert not np.allclose(geomech.body_velocity(g @ h, moved), geomech.body_velocity(g, g_dot))


def test_lifted_actions_are_not_equal_contrary_to_paper_eq_26(rng):
    """Paper eq. (26) treats T_g L_h and T_g R_h as one Jacobian; on SE(2) they differ."""
    g, h = sample_se2("uniform", rng, 8), sample_se2("uniform", rng, 8)
    diff = np.abs(geomech.TgLh(g, h) - geomech.TgRh(g, h)).max(axis=(-1, -2))
    assert np.all(diff > 1e-3)


def test_spatial_velocity_is_velocity_of_body_point_at_origin(rng):
    """xi_s's linear part is the velocity of the body point passing through the origin."""
    g0 = sample_se2("uniform", rng, 1)[0]
    xi_b = sample_twist("exp_normal", rng, 1)[0]
    p_body = g0.inverse() @ np.zeros(2)  # the body point at the origin at t = 0
    t = np.array([-EPS, EPS])
    pts = _trajectory(t, xi_b, g0) @ p_body
    v = (pts[1] - pts[0]) / (2 * EPS)
    q = _trajectory(t, xi_b, g0).xy_theta()
    xi_s = geomech.spatial_velocity(g0, _unwrap(q[1] - q[0]) / (2 * EPS))
    np.testing.assert_allclose(xi_s[:2], v, atol=1e-7)
