"""Manifold operations and batch tools of ``geomech.SE2``: plus/minus, between, interpolate, cumprod, the small things.

Conventions of Sola, Deray and Atchuthan (2018) and manif: ``g.rplus(tau) = g exp(tau)``,
``g.rminus(h) = log(h^-1 g)``, ``g.lplus(tau) = exp(tau) g``, ``g.lminus(h) = log(g h^-1)``,
``g.between(h) = g^-1 h``. The cumulative product is checked against a sequential product and
against an independent product of the same increments in extended precision (x87 long double,
eps 1.1e-19), itself checked against mpmath.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from conftest import ATOL, RTOL, SAMPLERS, assert_se2_close, sample_se2, sample_twist

from geomech import SE2, integrators
from geomech.se2 import interpolate

samplers = pytest.mark.parametrize("kind", SAMPLERS)


# ------------------------------------------------------------------ plus and minus (their axioms: test_se2_axioms.py)
@samplers
def test_left_and_right_increments_are_related_by_the_adjoint(kind, rng):
    """exp(Ad_g tau) g = g exp(tau), and log(g h^-1) = Ad_h log(h^-1 g)."""
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    tau = sample_twist(kind, rng)
    assert_se2_close(g.lplus(np.einsum("...ij,...j->...i", g.adjoint(), tau)), g.rplus(tau), atol=1e-9)
    keep = np.abs((h.inverse() @ g).rotation_angle()) < np.pi - 1e-6  # one log, not two, at theta = pi
    np.testing.assert_allclose(g.lminus(h)[keep], np.einsum("...ij,...j->...i", h.adjoint(), g.rminus(h))[keep],
                               rtol=RTOL, atol=1e-9)


def test_names_as_manif_and_jaxlie_users_expect(rng):
    assert SE2.plus is SE2.rplus and SE2.minus is SE2.rminus
    a, b = sample_se2("uniform", rng, 5), sample_se2("uniform", rng, 5)
    # jaxlie.manifold.rminus(a, b) = (a.inverse() @ b).log() is b.rminus(a)
    np.testing.assert_allclose((a.inverse() @ b).log(), b.rminus(a), rtol=RTOL, atol=ATOL)


def test_plus_minus_between_broadcast(rng):
    g = sample_se2("uniform", rng, 4).reshape(4, 1)
    h = sample_se2("uniform", rng, 3)
    tau = rng.normal(size=(3, 3))
    assert g.rplus(tau).batch_shape == g.lplus(tau).batch_shape == g.between(h).batch_shape == (4, 3)
    assert g.rminus(h).shape == g.lminus(h).shape == (4, 3, 3)
    assert_se2_close(g.rplus(tau)[2, 1], g[2, 0] @ SE2.exp(tau[1]))
    np.testing.assert_allclose(g.rminus(h)[3, 2], g[3, 0].rminus(h[2]), rtol=RTOL, atol=ATOL)
    assert SE2.identity().rplus(tau).batch_shape == (3,)


# ------------------------------------------------------------------ interpolation along the geodesic
@samplers
def test_interpolation_endpoints(kind, rng):
    a, b = sample_se2(kind, rng), sample_se2(kind, rng)
    assert_se2_close(interpolate(a, b, 0.0), a)
    assert_se2_close(interpolate(a, b, 1.0), b, atol=1e-9)


@samplers
def test_interpolation_is_the_geodesic_with_constant_body_velocity(kind, rng):
    a, b = sample_se2(kind, rng), sample_se2(kind, rng)
    tau = b.rminus(a)
    s = np.linspace(-0.5, 1.5, 9)[:, None]  # (9, 1) against the batch (24,)
    path = interpolate(a, b, s)
    assert path.batch_shape == (9, 24)
    assert_se2_close(path, a.rplus(s[..., None] * tau), atol=1e-9)
    steps = path[1:].rminus(path[:-1])  # equal steps, each (s_{k+1} - s_k) tau in the body frame
    np.testing.assert_allclose(steps, np.broadcast_to(0.25 * tau, steps.shape), rtol=1e-9, atol=1e-9)
    h = 1e-6  # d/ds at s = 0.3: the body velocity is tau
    fd = interpolate(a, b, 0.3 + h).rminus(interpolate(a, b, 0.3 - h)) / (2 * h)
    np.testing.assert_allclose(fd, tau, atol=1e-7)


@samplers
def test_the_midpoint_is_symmetric(kind, rng):
    a, b = sample_se2(kind, rng), sample_se2(kind, rng)
    keep = np.abs(a.between(b).rotation_angle()) < np.pi - 1e-6  # at a half turn two geodesics tie
    assert_se2_close(interpolate(a, b, 0.5)[keep], interpolate(b, a, 0.5)[keep], atol=1e-9)


def test_interpolation_at_a_half_turn_picks_plus_pi():
    b = SE2.from_xy_theta(0.0, 0.0, np.pi)
    assert interpolate(SE2.identity(), b, 0.5).rotation_angle() == pytest.approx(np.pi / 2)


# ------------------------------------------------------------------ the cumulative product
def _sequential(increments: SE2) -> SE2:
    out, g = [], SE2.identity()
    for d in increments:
        g = g @ d
        out.append(g)
    return SE2.stack(out)


@samplers
def test_cumprod_is_the_running_product(kind, rng):
    d = sample_se2(kind, rng, 37)
    assert_se2_close(SE2.cumprod(d), _sequential(d), atol=1e-9)
    xi = sample_twist(kind, rng, 37)
    assert_se2_close(SE2.cumprod(xi), _sequential(SE2.exp(xi)), atol=1e-9)


def test_cumprod_axes_starts_and_many_trajectories(rng):
    d = SE2.exp(rng.normal(size=(5, 7, 3)))  # 5 trajectories of 7 steps, along axis 1
    g = SE2.cumprod(d, axis=1)
    assert g.batch_shape == (5, 7)
    for i in range(5):
        assert_se2_close(g[i], _sequential(d[i]))
    assert_se2_close(SE2.cumprod(d, axis=-1), g)
    starts = sample_se2("uniform", rng, 5)
    assert_se2_close(SE2.cumprod(d, axis=1, start=starts), starts[:, None] @ g)  # one start per trajectory
    one_path = SE2.exp(rng.normal(size=(7, 3)))
    many = SE2.cumprod(one_path, start=starts)  # one path from 5 starts: (5, 7), the path axis last
    assert many.batch_shape == (5, 7)
    assert_se2_close(many, starts[:, None] @ _sequential(one_path)[None, :])
    assert_se2_close(SE2.cumprod(d[:, 0]), _sequential(d[:, 0]))  # axis 0
    assert SE2.cumprod(np.zeros((0, 3))).batch_shape == (0,)


def test_cumprod_heading_unwrapped_is_the_sum_of_the_turns(rng):
    xi = rng.normal(size=(400, 3)) * [0.1, 0.1, 1.0]
    xi[:, 2] = np.clip(xi[:, 2], -2.2, 2.2) + 0.3  # each turn less than pi
    theta = SE2.cumprod(xi).xy_theta(unwrap=True)[:, 2]
    np.testing.assert_allclose(theta, np.cumsum(xi[:, 2]), atol=1e-11)
    assert theta[-1] > 50.0


def _extended_precision_product(params: np.ndarray, block: int = 256) -> np.ndarray:
    """All prefix products of poses ``(cos, sin, x, y)`` in long double: sequential within blocks, then across."""
    z = params.astype(np.longdouble)
    r, t = z[:, 0] + 1j * z[:, 1], z[:, 2] + 1j * z[:, 3]  # complex long double
    n = len(r)
    pad = -n % block
    r = np.concatenate([r, np.ones(pad, r.dtype)]).reshape(-1, block)
    t = np.concatenate([t, np.zeros(pad, t.dtype)]).reshape(-1, block)
    for j in range(1, block):  # prefixes within each block
        t[:, j] = t[:, j - 1] + r[:, j - 1] * t[:, j]
        r[:, j] = r[:, j - 1] * r[:, j]
    big_r, big_t = np.ones(len(r), r.dtype), np.zeros(len(r), t.dtype)
    for b in range(1, len(r)):  # products of whole blocks before block b
        big_t[b] = big_t[b - 1] + big_r[b - 1] * t[b - 1, -1]
        big_r[b] = big_r[b - 1] * r[b - 1, -1]
    r, t = big_r[:, None] * r, big_t[:, None] + big_r[:, None] * t
    r, t = r.ravel()[:n], t.ravel()[:n]
    return np.stack([r.real, r.imag, t.real, t.imag], axis=-1)


def _wandering_path(rng, n):
    """n body-frame steps of a path that turns ~70 times round a region of size ~1."""
    xi = np.column_stack([np.full(n, 1e-3), np.zeros(n), np.full(n, 1.3e-3 * 3)])
    return xi + rng.normal(scale=[2e-4, 2e-4, 2e-3], size=(n, 3))


@pytest.mark.skipif(np.finfo(np.longdouble).eps > 1e-18, reason="needs an extended-precision long double")
def test_cumprod_of_a_hundred_thousand_steps_to_1e_13(rng):
    n = 10**5
    increments = SE2.exp(_wandering_path(rng, n))
    reference = _extended_precision_product(increments.parameters)
    scale = max(1.0, float(np.abs(reference[:, 2:]).max()))
    err = float(np.abs(SE2.cumprod(increments).parameters - reference).max())
    assert err < 1e-13 * scale, (err, scale)
    g, theta = integrators.compose_increments(SE2.identity(), _wandering_path(np.random.default_rng(5), n))
    steps = SE2.exp(_wandering_path(np.random.default_rng(5), n))
    assert float(np.abs(g[1:].parameters - _extended_precision_product(steps.parameters)).max()) < 1e-13 * scale
    exact_heading = np.cumsum(_wandering_path(np.random.default_rng(5), n)[:, 2].astype(np.longdouble))
    assert float(np.abs(theta[1:] - exact_heading).max()) < 1e-13 * max(1.0, float(abs(exact_heading[-1])))


def test_the_extended_precision_reference_agrees_with_mpmath(rng):
    increments = SE2.exp(_wandering_path(rng, 600))
    extended = _extended_precision_product(increments.parameters, block=16)
    with mpmath.workdps(40):
        r, t, err = mpmath.mpc(1), mpmath.mpc(0), mpmath.mpf(0)
        for params, ld in zip(increments.parameters.tolist(), extended):
            t, r = t + r * mpmath.mpc(*params[2:]), r * mpmath.mpc(*params[:2])
            ld = [mpmath.mpf(np.format_float_positional(v, unique=True)) for v in ld]
            err = max(err, abs(ld[0] - r.real), abs(ld[1] - r.imag), abs(ld[2] - t.real), abs(ld[3] - t.imag))
    assert err < 1e-17


def test_compose_increments_starts_at_g0_and_matches_cumprod(rng):
    g0 = SE2.from_xy_theta(1.0, -2.0, 3.0)
    om = rng.normal(size=(50, 3))
    g, theta = integrators.compose_increments(g0, om)
    assert g.batch_shape == (51,) and theta.shape == (51,)
    assert_se2_close(g[0], g0)
    assert_se2_close(g[1:], SE2.cumprod(om, start=g0))
    np.testing.assert_allclose(theta, 3.0 + np.concatenate([[0.0], np.cumsum(om[:, 2])]), rtol=1e-13, atol=1e-13)


# ------------------------------------------------------------------ the small things
def test_identity_of_an_int_batch_shape():
    assert SE2.identity(4).batch_shape == (4,)
    assert_se2_close(SE2.identity(4), SE2.identity((4,)))


def test_sample_uniform_ranges_shapes_and_seed():
    g = SE2.sample_uniform(np.random.default_rng(3), (200, 5))
    assert g.batch_shape == (200, 5)
    x, y, theta = np.moveaxis(g.xy_theta(), -1, 0)
    assert np.all(np.abs(x) <= 1) and np.all(np.abs(y) <= 1)
    assert np.all((theta >= -np.pi) & (theta <= np.pi))
    assert abs(theta.mean()) < 0.15 and theta.std() == pytest.approx(np.pi / np.sqrt(3), rel=0.05)  # uniform
    assert abs(x.mean()) < 0.05 and x.std() == pytest.approx(1 / np.sqrt(3), rel=0.05)
    np.testing.assert_array_equal(SE2.sample_uniform(np.random.default_rng(3), 7).parameters,
                                  SE2.sample_uniform(np.random.default_rng(3), 7).parameters)
    assert SE2.sample_uniform(np.random.default_rng(0)).batch_shape == ()


def test_concatenate_and_reshape(rng):
    a, b = sample_se2("uniform", rng, 4), sample_se2("uniform", rng, 6)
    ab = SE2.concatenate([a, b])
    np.testing.assert_array_equal(ab.parameters, np.concatenate([a.parameters, b.parameters]))
    grid = ab.reshape(2, 5)
    assert grid.batch_shape == (2, 5) and ab.reshape((5, -1)).batch_shape == (5, 2)
    np.testing.assert_array_equal(grid.reshape(-1).parameters, ab.parameters)
    np.testing.assert_array_equal(SE2.concatenate([grid, grid], axis=1).parameters[:, 5:], grid.parameters)
    assert SE2.concatenate((g for g in [a, b])).batch_shape == (10,)
    assert not grid.parameters.flags.writeable


def test_asarray_refuses_with_directions():
    with pytest.raises(TypeError, match=r"use g.parameters \(cos, sin, x, y\), g.xy_theta\(\) or g.as_matrix\(\)"):
        np.asarray(SE2.identity(3))


def test_isclose_is_elementwise_and_allclose_its_all(rng):
    g = sample_se2("uniform", rng, 6)
    moved = SE2.concatenate([g[:3], g[3:].rplus([1e-6, 0.0, 0.0])])
    np.testing.assert_array_equal(g.isclose(moved), [True, True, True, False, False, False])
    assert g.isclose(moved, atol=1e-5).all() and g.allclose(moved, atol=1e-5) and not g.allclose(moved)
    assert g.reshape(6, 1).isclose(g).shape == (6, 6)
    assert g.isclose(g[0]).dtype == bool and g.isclose(g[0]).shape == (6,)


def test_xy_theta_unwraps_along_a_chosen_axis():
    theta = np.cumsum(np.full((3, 40), 0.5), axis=1) + np.array([[0.0], [1.0], [-2.0]])
    g = SE2.from_xy_theta(0.0, 0.0, theta)
    np.testing.assert_allclose(g.xy_theta(unwrap=True, axis=1)[..., 2], theta, atol=1e-12)  # starts in (-pi, pi]
    np.testing.assert_allclose(g.xy_theta(unwrap=True, axis=-1)[..., 2], np.unwrap(g.rotation_angle(), axis=1), atol=1e-12)
    np.testing.assert_array_equal(g.xy_theta()[..., 2], g.rotation_angle())
    down = SE2.from_xy_theta(0.0, 0.0, -theta.T)  # axis 0, turning the other way
    np.testing.assert_allclose(down.xy_theta(unwrap=True)[..., 2], np.unwrap(down.rotation_angle(), axis=0), atol=1e-12)
