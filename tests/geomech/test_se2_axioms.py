"""Group axioms, exp/log, adjoint and Lie-algebra identities of ``geomech.SE2``.

Each test runs over random elements drawn three ways plus fixed edge cases (see conftest),
in float64 with rtol = atol = 1e-10.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from conftest import ATOL, RTOL, SAMPLERS, assert_se2_close, sample_se2, sample_twist
from hypothesis import given, settings
from hypothesis import strategies as st

from geomech import SE2, ad, bracket, hat, vee

samplers = pytest.mark.parametrize("kind", SAMPLERS)


# ------------------------------------------------------------------ group axioms (paper (6)-(9))
@samplers
def test_closure_product_is_rigid_motion(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    m = (g @ h).as_matrix()
    rot = m[..., :2, :2]
    np.testing.assert_allclose(np.swapaxes(rot, -1, -2) @ rot, np.broadcast_to(np.eye(2), rot.shape), atol=ATOL)
    np.testing.assert_allclose(np.linalg.det(rot), 1.0, atol=ATOL)
    np.testing.assert_array_equal(m[..., 2, :], np.broadcast_to([0.0, 0.0, 1.0], m[..., 2, :].shape))


@samplers
def test_product_equals_matrix_product(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    np.testing.assert_allclose((g @ h).as_matrix(), g.as_matrix() @ h.as_matrix(), rtol=RTOL, atol=ATOL)


@samplers
def test_identity(kind, rng):
    g = sample_se2(kind, rng)
    e = SE2.identity()
    assert_se2_close(g @ e, g)
    assert_se2_close(e @ g, g)


@samplers
def test_inverse(kind, rng):
    g = sample_se2(kind, rng)
    e = SE2.identity(g.batch_shape)
    assert_se2_close(g @ g.inverse(), e)
    assert_se2_close(g.inverse() @ g, e)
    np.testing.assert_allclose(g.inverse().as_matrix(), np.linalg.inv(g.as_matrix()), rtol=RTOL, atol=ATOL)


@samplers
def test_associativity(kind, rng):
    g, h, k = (sample_se2(kind, rng) for _ in range(3))
    assert_se2_close((g @ h) @ k, g @ (h @ k))


def test_left_and_right_actions_differ(rng):
    """SE(2) is not abelian (paper eq. (5) fails): hg != gh unless the elements commute."""
    g = sample_se2("uniform", rng)
    h = sample_se2("uniform", rng)
    diff = np.abs((h @ g).as_matrix() - (g @ h).as_matrix()).max(axis=(-1, -2))
    assert np.all(diff > 1e-6)


# ------------------------------------------------------------------ matrices and coordinates
@samplers
def test_matrix_round_trip(kind, rng):
    g = sample_se2(kind, rng)
    assert_se2_close(SE2.from_matrix(g.as_matrix()), g)
    np.testing.assert_allclose(SE2.from_xy_theta(g.xy_theta()).as_matrix(), g.as_matrix(), rtol=RTOL, atol=ATOL)


def test_from_xy_theta_matches_paper_eq_11():
    x, y, t = 1.5, -0.25, 0.7
    expected = np.array([[np.cos(t), -np.sin(t), x], [np.sin(t), np.cos(t), y], [0, 0, 1]])
    np.testing.assert_allclose(SE2.from_xy_theta(x, y, t).as_matrix(), expected, rtol=RTOL, atol=ATOL)


def test_theta_range_is_half_open():
    assert SE2.from_xy_theta(0.0, 0.0, np.pi).xy_theta()[2] == np.pi
    assert SE2.from_xy_theta(0.0, 0.0, -np.pi).xy_theta()[2] == np.pi
    assert SE2.from_xy_theta(0.0, 0.0, 3 * np.pi / 2).xy_theta()[2] == pytest.approx(-np.pi / 2)


@samplers
def test_action_on_points_matches_homogeneous_matrix(kind, rng):
    """Paper eq. (19): [p; 1] = g [p_b; 1]."""
    g = sample_se2(kind, rng)
    pts = rng.normal(size=g.batch_shape + (2,))
    hom = np.concatenate([pts, np.ones(pts.shape[:-1] + (1,))], axis=-1)
    expected = np.einsum("...ij,...j->...i", g.as_matrix(), hom)[..., :2]
    np.testing.assert_allclose(g @ pts, expected, rtol=RTOL, atol=ATOL)


def test_action_broadcasts_one_pose_over_many_points():
    g = SE2.from_xy_theta(1.0, 2.0, np.pi / 2)
    pts = np.array([[1.0, 0.0], [0.0, 1.0], [2.0, 2.0]])
    np.testing.assert_allclose(g @ pts, [[1.0, 3.0], [0.0, 2.0], [-1.0, 4.0]], atol=1e-15)


def test_action_is_compatible_with_composition(rng):
    g, h = sample_se2("uniform", rng, 5), sample_se2("uniform", rng, 5)
    pts = rng.normal(size=(5, 2))
    np.testing.assert_allclose((g @ h) @ pts, g @ (h @ pts), rtol=RTOL, atol=ATOL)


def test_batch_broadcasting_of_compose():
    g = sample_se2("uniform", np.random.default_rng(0), 4)[:, None]  # (4, 1)
    h = sample_se2("uniform", np.random.default_rng(1), 3)[None, :]  # (1, 3)
    gh = g @ h
    assert gh.batch_shape == (4, 3)
    np.testing.assert_allclose(
        gh.as_matrix()[2, 1], g.as_matrix()[2, 0] @ h.as_matrix()[0, 1], rtol=RTOL, atol=ATOL
    )


def test_indexing_iteration_and_stack(rng):
    g = sample_se2("uniform", rng, 6)
    assert len(g) == 6
    assert_se2_close(SE2.stack(list(g)), g)
    assert g[1:3].batch_shape == (2,)
    with pytest.raises(IndexError):
        SE2.identity()[0]


def test_instances_are_immutable():
    g = SE2.from_xy_theta(1.0, 2.0, 0.3)
    with pytest.raises(ValueError):
        g.parameters[0] = 5.0
    with pytest.raises(AttributeError):
        g.foo = 1


# ------------------------------------------------------------------ exp and log (paper (44)-(49))
@samplers
def test_exp_matches_matrix_exponential(kind, rng):
    xi = sample_twist(kind, rng)
    expected = np.stack([scipy.linalg.expm(m) for m in hat(xi)])
    np.testing.assert_allclose(SE2.exp(xi).as_matrix(), expected, rtol=RTOL, atol=ATOL)


@samplers
def test_log_of_exp(kind, rng):
    xi = sample_twist(kind, rng)
    np.testing.assert_allclose(SE2.exp(xi).log(), xi, rtol=RTOL, atol=ATOL)


@samplers
def test_exp_of_log(kind, rng):
    g = sample_se2(kind, rng)
    assert_se2_close(SE2.exp(g.log()), g)


def test_log_rotation_in_half_open_interval(rng):
    g = sample_se2("uniform", rng, 200)
    w = g.log()[..., 2]
    assert np.all(w > -np.pi) and np.all(w <= np.pi)
    assert SE2.from_xy_theta(1.0, 1.0, -np.pi).log()[2] == np.pi


@pytest.mark.parametrize("w", [0.0, 1e-16, 1e-12, 1e-9, 1e-7, 1e-5, 9.99e-5, 1.001e-4, 1e-3, 0.1])
def test_exp_small_angle_relative_accuracy(w):
    """No blow-up as omega -> 0, and 1e-15 relative accuracy on both sides of the series switch."""
    import mpmath

    mpmath.mp.dps = 50
    vx, vy = 0.7, -1.3
    got = SE2.exp([vx, vy, w]).xy_theta()
    W = mpmath.mpf(w)
    if w == 0:
        ex, ey = mpmath.mpf(vx), mpmath.mpf(vy)
    else:
        sinc = mpmath.sin(W) / W
        cosc = (1 - mpmath.cos(W)) / W
        ex = sinc * vx - cosc * vy
        ey = cosc * vx + sinc * vy
    assert abs(got[0] - float(ex)) <= 1e-15 * abs(float(ex))
    assert abs(got[1] - float(ey)) <= 1e-15 * abs(float(ey))


@pytest.mark.parametrize("w", [1e-12, 1e-8, 1e-5, 1e-4, 0.5, 1.6, 3.0, np.pi - 1e-9])
def test_log_accuracy_against_high_precision(w):
    import mpmath

    mpmath.mp.dps = 50
    g = SE2.from_xy_theta(0.4, -2.0, w)
    W = mpmath.mpf(w)
    a = (W / 2) * mpmath.cot(W / 2)
    b = W / 2
    ex = a * mpmath.mpf(0.4) + b * mpmath.mpf(-2.0)
    ey = -b * mpmath.mpf(0.4) + a * mpmath.mpf(-2.0)
    got = g.log()
    assert abs(got[0] - float(ex)) <= 1e-14 * max(1.0, abs(float(ex)))
    assert abs(got[1] - float(ey)) <= 1e-14 * max(1.0, abs(float(ey)))


@samplers
def test_one_parameter_subgroup(kind, rng):
    """exp(s xi) exp(t xi) = exp((s + t) xi): the integral curve through e (paper Sec. 2.8)."""
    xi = sample_twist(kind, rng)
    s, t = 0.3, 0.45
    assert_se2_close(SE2.exp(s * xi) @ SE2.exp(t * xi), SE2.exp((s + t) * xi))


def test_exp_closed_form_paper_eqs_45_47():
    """Paper eqs. (45)-(47) as printed agree with exp for omega != 0 (no erratum there)."""
    xx, xy, xt, t = 0.8, -0.4, 1.3, 0.9
    x = (np.cos(xt * t) - 1) * xy / xt + xx / xt * np.sin(xt * t)
    y = np.sin(xt * t) * xy / xt + xx / xt * (1 - np.cos(xt * t))
    np.testing.assert_allclose(SE2.exp(t * np.array([xx, xy, xt])).xy_theta(), [x, y, xt * t], rtol=RTOL, atol=ATOL)


# ------------------------------------------------------------------ adjoint (paper (87)-(98))
@samplers
def test_adjoint_conjugation(kind, rng):
    """hat(Ad_g xi) = g hat(xi) g^-1 (paper eqs. (89)-(92))."""
    g = sample_se2(kind, rng)
    xi = sample_twist(kind, rng)
    lhs = hat(np.einsum("...ij,...j->...i", g.adjoint(), xi))
    rhs = g.as_matrix() @ hat(xi) @ g.inverse().as_matrix()
    np.testing.assert_allclose(lhs, rhs, rtol=RTOL, atol=1e-9)


@samplers
def test_adjoint_exp_identity(kind, rng):
    """g exp(xi) g^-1 = exp(Ad_g xi)."""
    g = sample_se2(kind, rng)
    xi = sample_twist("exp_normal", rng)
    lhs = g @ SE2.exp(xi) @ g.inverse()
    rhs = SE2.exp(np.einsum("...ij,...j->...i", g.adjoint(), xi))
    assert_se2_close(lhs, rhs, atol=1e-9)


@samplers
def test_adjoint_of_product(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    np.testing.assert_allclose((g @ h).adjoint(), g.adjoint() @ h.adjoint(), rtol=RTOL, atol=1e-9)


@samplers
def test_adjoint_of_inverse(kind, rng):
    g = sample_se2(kind, rng)
    np.testing.assert_allclose(g.inverse().adjoint(), np.linalg.inv(g.adjoint()), rtol=RTOL, atol=1e-9)


def test_ad_is_derivative_of_Ad(rng):
    xi = sample_twist("exp_normal", rng, 4)
    eps = 1e-6
    fd = (SE2.exp(eps * xi).adjoint() - SE2.exp(-eps * xi).adjoint()) / (2 * eps)
    np.testing.assert_allclose(fd, ad(xi), atol=1e-8)


# ------------------------------------------------------------------ manifold operations (Sola et al. 2018)
@samplers
def test_plus_of_minus_and_minus_of_plus(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    tau = sample_twist(kind, rng)
    assert_se2_close(h.rplus(g.rminus(h)), g)
    assert_se2_close(h.lplus(g.lminus(h)), g)
    np.testing.assert_allclose(g.rplus(tau).rminus(g), tau, rtol=RTOL, atol=1e-9)
    np.testing.assert_allclose(g.lplus(tau).lminus(g), tau, rtol=RTOL, atol=1e-9)


@samplers
def test_plus_minus_and_between_definitions(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    tau = sample_twist(kind, rng)
    assert_se2_close(g.rplus(tau), g @ SE2.exp(tau))
    assert_se2_close(g.lplus(tau), SE2.exp(tau) @ g)
    np.testing.assert_array_equal(g.rminus(h), (h.inverse() @ g).log())
    np.testing.assert_array_equal(g.lminus(h), (g @ h.inverse()).log())
    assert_se2_close(g.between(h), g.inverse() @ h)
    assert_se2_close(g @ g.between(h), h)


@samplers
def test_cumprod_of_two_is_the_product(kind, rng):
    g, h = sample_se2(kind, rng), sample_se2(kind, rng)
    both = SE2.cumprod(SE2.stack([g, h]))
    assert_se2_close(both[0], g)
    assert_se2_close(both[1], g @ h)


@samplers
def test_isclose_is_the_elementwise_allclose(kind, rng):
    g = sample_se2(kind, rng)
    assert g.isclose(g).all() and g.allclose(g)
    assert not g.isclose(g.rplus([0.0, 0.0, 1e-3])).any()


# ------------------------------------------------------------------ hat, vee, bracket
@samplers
def test_hat_vee_round_trip(kind, rng):
    xi = sample_twist(kind, rng)
    np.testing.assert_array_equal(vee(hat(xi)), xi)


@samplers
def test_bracket_is_matrix_commutator(kind, rng):
    xi, eta = sample_twist(kind, rng), sample_twist(kind, rng)
    comm = hat(xi) @ hat(eta) - hat(eta) @ hat(xi)
    np.testing.assert_allclose(hat(bracket(xi, eta)), comm, rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(np.einsum("...ij,...j->...i", ad(xi), eta), bracket(xi, eta), rtol=RTOL, atol=ATOL)


def test_bracket_antisymmetry_and_jacobi(rng):
    a, b, c = (rng.normal(size=(10, 3)) for _ in range(3))
    np.testing.assert_allclose(bracket(a, b), -bracket(b, a), atol=ATOL)
    jac = bracket(a, bracket(b, c)) + bracket(b, bracket(c, a)) + bracket(c, bracket(a, b))
    np.testing.assert_allclose(jac, 0.0, atol=1e-12)


# ------------------------------------------------------------------ property-based
finite = st.floats(-50, 50, allow_nan=False)
angle = st.floats(-np.pi, np.pi, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(finite, finite, angle, finite, finite, angle)
def test_hypothesis_inverse_of_product(x1, y1, t1, x2, y2, t2):
    g, h = SE2.from_xy_theta(x1, y1, t1), SE2.from_xy_theta(x2, y2, t2)
    assert_se2_close((g @ h).inverse(), h.inverse() @ g.inverse(), atol=1e-9)


@settings(max_examples=200, deadline=None)
@given(finite, finite, st.floats(-3.14, 3.14, allow_nan=False))
def test_hypothesis_log_exp(vx, vy, w):
    xi = np.array([vx, vy, w])
    np.testing.assert_allclose(SE2.exp(xi).log(), xi, rtol=1e-9, atol=1e-9)
