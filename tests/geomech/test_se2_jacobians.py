"""The Jacobians of exp and log on SE(2): right/left, their inverses, ``SE2.jlog``, and RKMK4.

Convention of Sola, Deray and Atchuthan, "A micro Lie theory" (2018), as in manif::

    exp(xi + d) ~ exp(xi) exp(J_r(xi) d),     exp(xi + d) ~ exp(J_l(xi) d) exp(xi)

Checked against central finite differences of that definition, against an independent
transcription of manif's formulas (``include/manif/impl/se2/SE2Tangent_base.h`` at commit
de52f8b8, ``SE2TangentBase::exp`` (its ``J_m_t``, the right Jacobian), ``ljac``, ``rjacinv``,
``ljacinv``), evaluated both in float64 and in 40-digit mpmath, and against the identities
``J_l(xi) = J_r(-xi) = Ad(exp xi) J_r(xi)``.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from conftest import ATOL, RTOL, SAMPLERS, sample_se2, sample_twist

from geomech import SE2, ad, integrators, vee
from geomech.se2 import left_jacobian, left_jacobian_inverse, right_jacobian, right_jacobian_inverse

samplers = pytest.mark.parametrize("kind", SAMPLERS)
JACOBIANS = {"rjac": right_jacobian, "ljac": left_jacobian, "rjacinv": right_jacobian_inverse, "ljacinv": left_jacobian_inverse}
MANIF_EPS = 100 * np.finfo(float).eps  # manif's Constants<double>::eps


# ------------------------------------------------------------------ manif's formulas, transcribed
def manif_jacobians(tau, m=math, eps=MANIF_EPS) -> dict:
    """manif's SE2Tangent rjac (from exp's J_m_t), ljac, rjacinv, ljacinv for one twist, as written there.

    ``m`` is ``math`` (float64, as manif computes) or ``mpmath`` (then with ``eps`` tiny, so that
    only ``theta == 0`` takes the Taylor branches, which are exact there).
    """
    x, y, theta = tau
    c, s, th2 = m.cos(theta), m.sin(theta), theta * theta
    if th2 < eps:
        A, B = 1 - th2 / 6, theta / 2 - theta * th2 / 24
        r02, r12 = -y / 2 + theta * x / 6, x / 2 + theta * y / 6
        l02, l12 = y / 2 + theta * x / 6, -x / 2 + theta * y / 6
    else:
        A, B = s / theta, (1 - c) / theta
        r02, r12 = (-y + theta * x + y * c - x * s) / th2, (x + theta * y - x * c - y * s) / th2
        l02, l12 = (y + theta * x - y * c - x * s) / th2, (-x + theta * y + x * c - y * s) / th2
    ts, tc = theta * s, theta * c
    if th2 > eps:
        d, den = -ts / (2 * c - 2), 2 * theta * (c - 1)
        ri02, ri12 = (ts * x + tc * y - theta * y + 2 * x * c - 2 * x) / den, (-tc * x + ts * y + theta * x + 2 * y * c - 2 * y) / den
        li02, li12 = (ts * x - tc * y + theta * y + 2 * x * c - 2 * x) / den, (tc * x + ts * y - theta * x + 2 * y * c - 2 * y) / den
    else:
        d = 1 - th2 / 12
        ri02, ri12 = y / 2 + theta * x / 12, -x / 2 + theta * y / 12
        li02, li12 = -y / 2 + theta * x / 12, x / 2 + theta * y / 12
    h = theta / 2
    return {"rjac": [[A, B, r02], [-B, A, r12], [0, 0, 1]], "ljac": [[A, -B, l02], [B, A, l12], [0, 0, 1]],
            "rjacinv": [[d, -h, ri02], [h, d, ri12], [0, 0, 1]], "ljacinv": [[d, h, li02], [-h, d, li12], [0, 0, 1]]}


def manif_float(xi, name):
    return np.array([manif_jacobians(tuple(map(float, t)))[name] for t in np.reshape(xi, (-1, 3))], dtype=float)


def manif_mp(xi, name):
    """manif's formulas in multiprecision: 40 digits plus the ~3 log10(1/|theta|) that their quotients cancel."""
    out = []
    for t in np.reshape(xi, (-1, 3)):
        with mpmath.workdps(40 + (int(-3 * math.log10(abs(t[2]))) if 0 < abs(t[2]) < 1 else 0)):
            tau = tuple(mpmath.mpf(float(v)) for v in t)
            out.append([[float(e) for e in row] for row in manif_jacobians(tau, mpmath, mpmath.mpf(10) ** -1000)[name]])
    return np.array(out)


# ------------------------------------------------------------------ against manif
@pytest.mark.parametrize("name", JACOBIANS)
@pytest.mark.parametrize("kind", ["uniform", "exp_normal", "exp_tiny"])
def test_jacobians_match_manif_in_float64(name, kind, rng):
    """Where manif's quotients are accurate (theta away from the small, non-tiny range), manif as it computes."""
    xi = sample_twist(kind, rng)
    xi = xi[(np.abs(xi[:, 2]) > 0.05) | (xi[:, 2] ** 2 < MANIF_EPS)]
    np.testing.assert_allclose(JACOBIANS[name](xi), manif_float(xi, name), rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("name", JACOBIANS)
@samplers
def test_jacobians_match_manif_at_40_digits(name, kind, rng):
    xi = sample_twist(kind, rng)
    np.testing.assert_allclose(JACOBIANS[name](xi), manif_mp(xi, name), rtol=2e-15, atol=2e-15)


@pytest.mark.parametrize("name", JACOBIANS)
@pytest.mark.parametrize("theta", [0.0, 5e-324, 1e-300, 1e-12, 1.4e-7, 1e-5, 0.3, 1 - 1e-12, 1.0, 1 + 1e-12, 2.5, np.pi, 4.0, 6.0, -0.7, -1.0])
def test_accuracy_at_every_angle_including_the_series_switch(name, theta):
    """Relative accuracy ~1e-15 on both sides of |theta| = 1 (the Taylor series of (theta - sin)/theta^2) and at 0."""
    xi = np.array([[0.7, -1.3, theta]])
    np.testing.assert_allclose(JACOBIANS[name](xi), manif_mp(xi, name), rtol=4e-15, atol=0)


# ------------------------------------------------------------------ against the definition
def _fd_jacobian(xi, side, h=1e-6):
    """Central differences of d -> log(exp(xi)^-1 exp(xi + d)) (right) or log(exp(xi + d) exp(xi)^-1) (left)."""
    g = SE2.exp(xi)
    cols = []
    for j in range(3):
        d = np.zeros(3)
        d[j] = h
        plus, minus = SE2.exp(xi + d), SE2.exp(xi - d)
        diff = plus.rminus(g) - minus.rminus(g) if side == "right" else plus.lminus(g) - minus.lminus(g)
        cols.append(diff / (2 * h))
    return np.stack(cols, axis=-1)


@samplers
def test_right_and_left_jacobians_are_the_derivatives_of_exp(kind, rng):
    xi = sample_twist(kind, rng)
    np.testing.assert_allclose(right_jacobian(xi), _fd_jacobian(xi, "right"), atol=1e-8)
    np.testing.assert_allclose(left_jacobian(xi), _fd_jacobian(xi, "left"), atol=1e-8)


@samplers
def test_left_is_right_of_minus_and_adjoint_times_right(kind, rng):
    xi = sample_twist(kind, rng)
    np.testing.assert_allclose(left_jacobian(xi), right_jacobian(-xi), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(left_jacobian(xi), SE2.exp(xi).adjoint() @ right_jacobian(xi), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(left_jacobian_inverse(xi), right_jacobian_inverse(-xi), rtol=RTOL, atol=ATOL)


@samplers
def test_inverses_are_inverses(kind, rng):
    xi = sample_twist(kind, rng)
    eye = np.broadcast_to(np.eye(3), xi.shape[:-1] + (3, 3))
    for jac, inv in ((right_jacobian, right_jacobian_inverse), (left_jacobian, left_jacobian_inverse)):
        np.testing.assert_allclose(inv(xi) @ jac(xi), eye, atol=ATOL)
        np.testing.assert_allclose(jac(xi) @ inv(xi), eye, atol=ATOL)
        np.testing.assert_allclose(inv(xi), np.linalg.inv(jac(xi)), rtol=1e-9, atol=1e-9)


def test_the_series_in_ad(rng):
    """J_r = sum (-ad)^k / (k+1)!, J_r^-1 = I + ad/2 + ad^2/12 - ad^4/720 + ... (Bernoulli numbers)."""
    xi = 0.05 * rng.normal(size=(6, 3))
    a = ad(xi)
    eye = np.eye(3)
    jr_series = sum(np.linalg.matrix_power(-a, k) / math.factorial(k + 1) for k in range(12))
    np.testing.assert_allclose(right_jacobian(xi), jr_series, atol=1e-15)
    a2 = a @ a
    np.testing.assert_allclose(right_jacobian_inverse(xi), eye + a / 2 + a2 / 12 - a2 @ a2 / 720, atol=1e-12)


def test_the_translation_of_exp_is_the_left_jacobian_block(rng):
    xi = sample_twist("uniform", rng)
    np.testing.assert_allclose(np.einsum("...ij,...j->...i", left_jacobian(xi)[..., :2, :2], xi[..., :2]),
                               SE2.exp(xi).translation(), rtol=RTOL, atol=ATOL)


def test_jacobians_are_batched_over_leading_axes(rng):
    xi = rng.normal(size=(2, 4, 3))
    for name, jac in JACOBIANS.items():
        out = jac(xi)
        assert out.shape == (2, 4, 3, 3)
        np.testing.assert_array_equal(out[1, 2], jac(xi[1, 2]))
        assert jac(xi[0, 0]).shape == (3, 3)


def test_right_jacobian_is_singular_at_a_full_turn():
    assert abs(np.linalg.det(right_jacobian([1.0, 2.0, 2 * np.pi]))) < 1e-15
    assert np.abs(right_jacobian_inverse([1.0, 2.0, 2 * np.pi - 1e-9])).max() > 1e8  # large, finite


# ------------------------------------------------------------------ the Jacobian of log
@samplers
def test_jlog_is_the_derivative_of_log(kind, rng):
    g = sample_se2(kind, rng)
    g = g[np.abs(g.rotation_angle()) < np.pi - 1e-3]  # log is not differentiable at theta = pi
    h = 1e-6
    fd = np.stack([((g.rplus(h * e)).log() - (g.rplus(-h * e)).log()) / (2 * h) for e in np.eye(3)], axis=-1)
    np.testing.assert_allclose(g.jlog(), fd, atol=1e-8)
    np.testing.assert_allclose(g.jlog(), right_jacobian_inverse(g.log()), rtol=RTOL, atol=ATOL)


# ------------------------------------------------------------------ the reconstruction equation and RKMK4
@pytest.mark.parametrize("size", [0.6, 2.7])
def test_the_inverse_right_jacobian_solves_the_reconstruction_equation(size, rng):
    """g = exp(Omega(t)) has body velocity xi = vee(g^-1 g_dot) exactly when Omega_dot = J_r(Omega)^-1 xi.

    The truncated series xi + [Omega, xi]/2 + [Omega, [Omega, xi]]/12 of ``dexpinv`` missed it by
    9e-5 at |Omega| = 0.6 and 0.064 at 2.7; the closed form agrees to the finite-difference error.
    """
    a, b = rng.normal(size=3), rng.normal(size=3)
    omega = lambda t: size * (np.cos(t) * a + np.sin(t) * b) / np.linalg.norm(a)
    t, h = 0.4, 1e-5
    g_dot = (SE2.exp(omega(t + h)).as_matrix() - SE2.exp(omega(t - h)).as_matrix()) / (2 * h)
    xi = vee(SE2.exp(omega(t)).inverse().as_matrix() @ g_dot, atol=1e-8)
    omega_dot = (omega(t + h) - omega(t - h)) / (2 * h)
    np.testing.assert_allclose(right_jacobian_inverse(omega(t)) @ xi, omega_dot, atol=1e-8)
    np.testing.assert_allclose(right_jacobian(omega(t)) @ omega_dot, xi, atol=1e-8)


def test_rkmk4_has_order_four_on_a_known_solution():
    """g(t) = exp(Omega(t)) with Omega = (sin 3t, t^2, 2 t): body velocity J_r(Omega) Omega_dot (checked above)."""
    def xi_fun(t):
        om = np.stack([np.sin(3 * t), t**2, 2 * t], axis=-1)
        om_dot = np.stack([3 * np.cos(3 * t), 2 * t, 2 + 0 * t], axis=-1)
        return np.einsum("...ij,...j->...i", right_jacobian(om), om_dot)

    exact = SE2.exp([np.sin(3.0), 1.0, 2.0]).as_matrix()
    errors = [np.abs(integrators.integrate_body_velocity(xi_fun, 0.0, 1.0, n)[1][-1].as_matrix() - exact).max()
              for n in (10, 20, 40, 80)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.8), (errors, orders)
    assert errors[-1] < 1e-7


def test_rkmk4_increment_is_exact_for_a_constant_twist():
    """Constant xi: Omega = h xi exactly (J_r(s xi)^-1 xi = xi), at any step size."""
    xi = np.array([[0.3, -1.2, 2.9]])
    np.testing.assert_allclose(integrators.rkmk4_increments(xi, xi, xi, 1.0), xi, rtol=1e-14)
    np.testing.assert_allclose(right_jacobian_inverse(0.7 * xi[0]) @ xi[0], xi[0], rtol=1e-14)
    np.testing.assert_allclose(right_jacobian(0.7 * xi[0]) @ xi[0], xi[0], rtol=1e-14)
