"""The velocity field of a rigid body and its instantaneous centre (``geomech.velocities``).

Checked against finite differences of ``g exp(t xi_b)`` acting on body points, against the
adjoint (the field at the world origin is the linear part of ``Ad_g xi_b``), and against the
sympy derivations of :mod:`geomech.symbolic`; and ``transport`` against finite differences
of the moved curves ``h g(t)`` and ``g(t) h``. Bad input: ``test_bad_input.py``.
"""

from __future__ import annotations

import doctest

import numpy as np
import pytest
import sympy as sp

from geomech import SE2, ad, bracket
from geomech import symbolic
from geomech import velocities
from geomech_book import plotting

from conftest import ATOL, RTOL, SAMPLERS, sample_se2, sample_twist

N = 24


def _points(rng, n=N):
    return rng.uniform(-5.0, 5.0, (n, 2))


def _finite_difference_velocity(g: SE2, xi_b, points_body, h=1e-6):
    """Central difference of t -> (g exp(t xi_b)) p_b at t = 0 (world velocity of body points)."""
    plus = (g @ SE2.exp(h * np.asarray(xi_b))) @ points_body
    minus = (g @ SE2.exp(-h * np.asarray(xi_b))) @ points_body
    return (plus - minus) / (2 * h)


@pytest.mark.parametrize("kind", SAMPLERS)
def test_velocity_field_matches_finite_differences_of_the_motion(kind, rng):
    g = sample_se2(kind, rng, N)
    xi_b = sample_twist(kind, rng, N)
    p_body = _points(rng)
    fd = _finite_difference_velocity(g, xi_b, p_body)
    field = velocities.velocity_field(g, xi_b, g @ p_body)
    scale = 1.0 + np.abs(fd).max()
    np.testing.assert_allclose(field, fd, rtol=0, atol=1e-7 * scale)
    np.testing.assert_allclose(velocities.body_point_velocity(g, xi_b, p_body), field, rtol=RTOL, atol=ATOL * scale)


@pytest.mark.parametrize("kind", SAMPLERS)
def test_field_at_the_world_origin_is_the_linear_part_of_the_spatial_velocity(kind, rng):
    g = sample_se2(kind, rng, N)
    xi_b = sample_twist(kind, rng, N)
    xi_s = np.einsum("...ij,...j->...i", g.adjoint(), xi_b)
    np.testing.assert_allclose(velocities.velocity_field(g, xi_b, np.zeros(2)), xi_s[:, :2], rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(velocities.origin_point_velocity(g, xi_b), xi_s[:, :2], rtol=RTOL, atol=ATOL)
    # and it is the spatial velocity of the lifted-actions chapter, T_gR_{g^-1} g_dot
    from geomech import g_dot_from_body, spatial_velocity

    np.testing.assert_allclose(spatial_velocity(g, g_dot_from_body(g, xi_b)), xi_s, rtol=RTOL, atol=1e3 * ATOL)


@pytest.mark.parametrize("kind", SAMPLERS)
def test_field_at_the_body_origin_is_the_rotated_linear_body_velocity(kind, rng):
    g = sample_se2(kind, rng, N)
    xi_b = sample_twist(kind, rng, N)
    expected = np.einsum("...ij,...j->...i", g.rotation_matrix(), xi_b[:, :2])
    np.testing.assert_allclose(velocities.velocity_field(g, xi_b, g.translation()), expected, rtol=RTOL, atol=1e3 * ATOL)


@pytest.mark.parametrize("kind", SAMPLERS)
def test_the_field_is_a_rotation_about_the_instantaneous_centre(kind, rng):
    g = sample_se2(kind, rng, N)
    xi_b = sample_twist(kind, rng, N)
    xi_b[:, 2] = np.where(np.abs(xi_b[:, 2]) < 1e-3, 0.5, xi_b[:, 2])  # keep the centre finite
    c = velocities.instantaneous_centre(g, xi_b)
    assert c.shape == (N, 2) and np.all(np.isfinite(c))
    v_c = velocities.velocity_field(g, xi_b, c)
    np.testing.assert_allclose(v_c, 0.0, atol=1e-9 * (1.0 + np.abs(c).max()))
    p = _points(rng)
    w = xi_b[:, 2:3]
    rot = np.stack([-(p - c)[:, 1], (p - c)[:, 0]], axis=-1) * w
    np.testing.assert_allclose(velocities.velocity_field(g, xi_b, p), rot, rtol=1e-9, atol=1e-8 * (1 + np.abs(c).max()))


def test_instantaneous_centre_of_a_translation_is_none_or_nan():
    g = SE2.from_xy_theta(1.0, 2.0, 0.3)
    assert velocities.instantaneous_centre(g, [1.0, -2.0, 0.0]) is None
    assert velocities.instantaneous_centre(g, [1.0, -2.0, 1e-13]) is None           # below atol
    assert velocities.instantaneous_centre(g, [1.0, -2.0, 1e-13], atol=0.0) is not None
    batch = velocities.instantaneous_centre(g, [[1.0, 0.0, 0.0], [1.0, 0.0, 1.0]])
    assert np.all(np.isnan(batch[0])) and np.all(np.isfinite(batch[1]))


def test_known_values():
    # a car at the origin heading along x, speed 1, turning left at 0.5 rad/s: centre 2 to its left
    np.testing.assert_allclose(velocities.instantaneous_centre(SE2.identity(), [1.0, 0.0, 0.5]), [0.0, 2.0])
    # a body turning on the spot at (3, 0): the origin point moves along -y
    g = SE2.from_xy_theta(3.0, 0.0, 1.0)
    np.testing.assert_allclose(velocities.origin_point_velocity(g, [0.0, 0.0, 2.0]), [0.0, -6.0], atol=1e-12)
    np.testing.assert_allclose(velocities.instantaneous_centre(g, [0.0, 0.0, 2.0]), [3.0, 0.0], atol=1e-12)


def test_broadcasting_of_poses_twists_and_points(rng):
    g = sample_se2("uniform", rng, 5)
    xi_b = sample_twist("uniform", rng, 5)
    pts = plotting.grid((-1, 1, -1, 1), 3)  # (9, 2)
    out = velocities.velocity_field(SE2(g.parameters[:, None, :]), xi_b[:, None, :], pts[None])
    assert out.shape == (5, 9, 2)
    for i in range(5):
        np.testing.assert_allclose(out[i], velocities.velocity_field(g[i], xi_b[i], pts), rtol=RTOL, atol=ATOL)
    # one pose, many twists; one twist, many poses
    assert velocities.velocity_field(g[0], xi_b, np.zeros(2)).shape == (5, 2)
    assert velocities.velocity_field(g, xi_b[0], np.zeros(2)).shape == (5, 2)
    assert velocities.velocity_field(g[0], xi_b[0], np.zeros(2)).shape == (2,)


def test_grid():
    pts = plotting.grid((-2.0, 2.0, -1.0, 1.0), 5)
    assert pts.shape == (25, 2)
    assert pts[0].tolist() == [-2.0, -1.0] and pts[-1].tolist() == [2.0, 1.0]


# ------------------------------------------------------------------ against sympy
def test_numeric_field_and_centre_equal_the_sympy_derivation(rng):
    pose = symbolic.pose_symbols()
    xi = symbolic.twist_symbols()
    px, py = sp.symbols("p_x p_y", real=True)
    v_sym = sp.lambdify((*pose, *xi, px, py), symbolic.velocity_field(pose, xi, (px, py)), "numpy")
    c_sym = sp.lambdify((*pose, *xi), symbolic.instantaneous_centre(pose, xi), "numpy")
    for _ in range(20):
        q = rng.uniform(-3, 3, 3)
        w = rng.uniform(-3, 3, 3)
        p = rng.uniform(-3, 3, 2)
        g = SE2.from_xy_theta(*q)
        np.testing.assert_allclose(velocities.velocity_field(g, w, p), np.ravel(v_sym(*q, *w, *p)), rtol=RTOL, atol=ATOL)
        np.testing.assert_allclose(velocities.instantaneous_centre(g, w), np.ravel(c_sym(*q, *w)), rtol=1e-9, atol=1e-9)


def test_sympy_centre_of_a_translation_is_none():
    pose = symbolic.pose_symbols()
    a, b = sp.symbols("a b", real=True)
    assert symbolic.instantaneous_centre(pose, (a, b, 0)) is None


def test_sympy_ad_and_bracket_equal_the_library(rng):
    xi = symbolic.twist_symbols()
    eta = sp.symbols("e1 e2 e3", real=True)
    f_ad = sp.lambdify(xi, symbolic.ad(xi), "numpy")
    f_br = sp.lambdify((*xi, *eta), symbolic.bracket(xi, eta), "numpy")
    for _ in range(10):
        x, y = rng.normal(size=3), rng.normal(size=3)
        np.testing.assert_allclose(ad(x), f_ad(*x), rtol=RTOL, atol=ATOL)
        np.testing.assert_allclose(bracket(x, y), np.ravel(f_br(*x, *y)), rtol=RTOL, atol=ATOL)


def test_small_ad_is_the_derivative_of_big_Ad():
    xi = symbolic.twist_symbols()
    assert symbolic.simplify_matrix(symbolic.ad_from_adjoint(xi) - symbolic.ad(xi)) == sp.zeros(3, 3)


def test_small_ad_is_the_derivative_of_big_Ad_numerically(rng):
    for _ in range(5):
        xi = rng.normal(size=3)
        h = 1e-6
        d = (SE2.exp(h * xi).adjoint() - SE2.exp(-h * xi).adjoint()) / (2 * h)
        np.testing.assert_allclose(d, ad(xi), atol=1e-8)


def test_derivative_of_Ad_along_g_exp_t_xi_is_Ad_g_ad_xi(rng):
    """d/dt Ad_{g exp(t xi)} = Ad_{g exp(t xi)} ad_xi (the chapter's computational exercise)."""
    g = sample_se2("uniform", rng, 6)
    xi = sample_twist("exp_normal", rng, 6)
    for t in (0.0, 0.7):
        h = 1e-6
        f = lambda s: (g @ SE2.exp(s * xi)).adjoint()
        d = (f(t + h) - f(t - h)) / (2 * h)
        np.testing.assert_allclose(d, f(t) @ ad(xi), atol=1e-6 * (1 + np.abs(d).max()))


# ------------------------------------------------------------------ transport
def _xy_theta(g: SE2) -> np.ndarray:
    c, s, x, y = np.moveaxis(g.parameters, -1, 0)
    return np.stack([x, y, np.arctan2(s, c)], axis=-1)


@pytest.mark.parametrize("kind", SAMPLERS)
@pytest.mark.parametrize("side", velocities.SIDES)
def test_transport_moves_the_pose_and_the_velocity_of_the_curve(kind, side, rng):
    g = sample_se2(kind, rng, N)
    h = sample_se2("uniform", rng, g.batch_shape[0])
    xi_b = sample_twist("uniform", rng, g.batch_shape[0])
    pose, velocity = velocities.transport(g, velocities.g_dot_from_body(g, xi_b), h, side)
    act = (lambda a: h @ a) if side == "left" else (lambda a: a @ h)
    np.testing.assert_allclose(pose.parameters, act(g).parameters, rtol=RTOL, atol=ATOL)
    step = 1e-6   # the velocity of the moved curve t -> act(g exp(t xi_b)) at t = 0
    change = _xy_theta(act(g @ SE2.exp(step * xi_b))) - _xy_theta(act(g @ SE2.exp(-step * xi_b)))
    change[:, 2] = np.mod(change[:, 2] + np.pi, 2 * np.pi) - np.pi
    np.testing.assert_allclose(velocity, change / (2 * step), rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("side, keeps", [("left", velocities.body_velocity), ("right", velocities.spatial_velocity)])
def test_transport_keeps_the_body_or_the_spatial_velocity(side, keeps, rng):
    g, h = sample_se2("uniform", rng, N), sample_se2("uniform", rng, N)
    g_dot = rng.normal(size=(N, 3))
    pose, velocity = velocities.transport(g, g_dot, h, side)
    np.testing.assert_allclose(keeps(pose, velocity), keeps(g, g_dot), rtol=RTOL, atol=ATOL)


def test_velocity_maps_are_inverse_pairs(rng):
    g = sample_se2("uniform", rng, N)
    g_dot = rng.normal(size=(N, 3))
    np.testing.assert_allclose(velocities.g_dot_from_body(g, velocities.body_velocity(g, g_dot)), g_dot, rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(velocities.g_dot_from_spatial(g, velocities.spatial_velocity(g, g_dot)), g_dot, rtol=RTOL, atol=ATOL)


# ------------------------------------------------------------------ bad input
# (the library's own entry points are in test_bad_input.py, by kind of input)
@pytest.mark.parametrize(
    "call, exc, match",
    [
        (lambda: plotting.grid((1, 0, 0, 1), 3), ValueError, "'extent'"),
        (lambda: plotting.grid((0, 1, 0, 1), 1), ValueError, "'n'"),
        (lambda: symbolic.velocity_field((1, 2), (0, 0, 1), (0, 0)), ValueError, "'g'"),
        (lambda: symbolic.ad((1, 2)), ValueError, "'xi'"),
        (lambda: symbolic.point_velocity(symbolic.pose_symbols(), (0, 0, 1), (0,)), ValueError, "'p'"),
    ],
)
def test_bad_input_names_the_argument(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_doctests():
    for module in (velocities, symbolic):
        failures, _ = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert failures == 0, module.__name__
