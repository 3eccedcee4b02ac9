r"""The derivations shared by the records of :mod:`geomech_book.paper`, each defined once and cached.

Every function computes from definitions with :mod:`geomech.symbolic` (products, inverses,
Jacobians, time derivatives, conjugation, the matrix exponential); none types a closed form
in. Each is cached, so a derivation used by several records (``g^-1``, ``Ad_g``,
``exp(t xi)``) is computed once per session. A record's last product is wrapped in
:class:`Unsimplified` instead of being simplified: the engine compares it as it is, and the
report simplifies it only if it shows it (in the book, only the errors are shown).
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech import symbolic
from geomech_book.demos import exponential_symbolic
from geomech_book.paper.symbols import (
    ACTOR, POSE, RATES, beta, t, theta, u, v, x, xi_b, xi_s, xi_theta, xi_x, xi_y, y,
)

simplify = symbolic.simplify_matrix


class Unsimplified(sp.ImmutableDenseMatrix):
    """A derived matrix multiplied out but not simplified (wrap a derivation's last product in it).

    The engine (:mod:`geomech_book.errata`) compares it as it is; the report simplifies it only
    where it is shown, for an erratum. The records that are right, most of them, never pay for
    the simplification.
    """


@functools.cache
def g() -> sp.Matrix:
    return symbolic.se2_matrix(x, y, theta)


@functools.cache
def h() -> sp.Matrix:
    return symbolic.se2_matrix(u, v, beta)


@functools.cache
def g_inv() -> sp.Matrix:
    return symbolic.inverse(g())


def g_dot_vector() -> sp.Matrix:
    return sp.Matrix(RATES)


@functools.cache
def g_dot_matrix() -> sp.Matrix:
    """d/dt of the matrix g(t) (the printed factor of eq. (57))."""
    return simplify(symbolic.time_derivative(g(), POSE, RATES))


@functools.cache
def rotation_generator() -> sp.Matrix:
    """d g / d theta at the identity: the generator of rotations (paper eq. (A2))."""
    return g().diff(theta).subs({x: 0, y: 0, theta: 0})


_ANGLE = sp.Dummy("angle", real=True)


@functools.cache
def rotation() -> sp.Matrix:
    """exp(angle * generator) by sympy's matrix exponential, for a real angle (a dummy symbol)."""
    rot = (_ANGLE * rotation_generator()).exp()
    return rot.applyfunc(lambda e: sp.simplify(e.rewrite(sp.cos)))


@functools.cache
def homogeneous_pose(px, py, angle) -> sp.Matrix:
    """Translation by (px, py) after the rotation exp(angle * generator): a frame in the plane."""
    rot = rotation().subs(_ANGLE, angle)
    trans = sp.eye(3)
    trans[0, 2], trans[1, 2] = px, py
    return simplify(trans * rot)


@functools.cache
def hg() -> sp.Matrix:
    return symbolic.compose(h(), g())


@functools.cache
def gh() -> sp.Matrix:
    return symbolic.compose(g(), h())


@functools.cache
def hg_matrix_velocity() -> sp.Matrix:
    """d/dt (h g(t)) as a matrix, h constant: what eqs. (57)-(59) compute."""
    return simplify(symbolic.time_derivative(h() * g(), POSE, RATES))


@functools.cache
def gh_matrix_velocity() -> sp.Matrix:
    """d/dt (g(t) h) as a matrix, h constant: what eqs. (70)-(73) compute."""
    return simplify(symbolic.time_derivative(g() * h(), POSE, RATES))


@functools.cache
def hg_coordinate_velocity() -> sp.Matrix:
    """d/dt of the coordinates (x, y, theta) of h g(t): what eqs. (60)-(63) compute."""
    return simplify(symbolic.time_derivative(symbolic.pose_coordinates(hg()), POSE, RATES))


@functools.cache
def gh_coordinate_velocity() -> sp.Matrix:
    """d/dt of the coordinates of g(t) h: what eqs. (74)-(77), (82) compute."""
    return simplify(symbolic.time_derivative(symbolic.pose_coordinates(gh()), POSE, RATES))


@functools.cache
def TgLh() -> sp.Matrix:
    return symbolic.TgLh(POSE, ACTOR)


@functools.cache
def TgRh() -> sp.Matrix:
    return symbolic.TgRh(POSE, ACTOR)


@functools.cache
def TeLg() -> sp.Matrix:
    return symbolic.TeLg(POSE)


@functools.cache
def TgLginv() -> sp.Matrix:
    return symbolic.TgLginv(POSE)


@functools.cache
def TeRg() -> sp.Matrix:
    return symbolic.TeRg(POSE)


@functools.cache
def TgRginv() -> sp.Matrix:
    return symbolic.TgRginv(POSE)


@functools.cache
def Ad() -> sp.Matrix:
    return symbolic.adjoint(g())


@functools.cache
def Ad_inv() -> sp.Matrix:
    return symbolic.adjoint(g_inv())


@functools.cache
def conj_body_from_spatial() -> sp.Matrix:
    """g^-1 hat(xi^s) g (paper eq. (90)), multiplied out."""
    return simplify(g_inv() * symbolic.hat(xi_s) * g())


@functools.cache
def conj_spatial_from_body() -> sp.Matrix:
    """g hat(xi^b) g^-1 (paper eq. (92)), multiplied out."""
    return simplify(g() * symbolic.hat(xi_b) * g_inv())


def exp_t() -> sp.Matrix:
    """exp(t hat(xi)) by sympy's matrix exponential (paper eq. (44), Appendix B), computed once
    with the chapter's (:func:`geomech_book.demos.exponential_symbolic.matrix_exp`)."""
    return exponential_symbolic.matrix_exp((xi_x, xi_y, xi_theta), t)


@functools.cache
def exp_series_coefficients(order: int = 6) -> tuple:
    """Coefficients c_k of A^k in exp(A t) = sum c_k A^k: read off sympy's series of exp(a t)."""
    a = sp.Dummy("a")
    series = sp.series(sp.exp(a * t), a, 0, order + 1).removeO()
    return tuple(sp.simplify(series.coeff(a, k)) for k in range(order + 1))


def first_order_rates_at_identity(rates) -> sp.Matrix:
    """sum_i (d g / d q^i)|_e * rate_i: the first-order Taylor term of g at e (eqs. (34), (A2))."""
    at_e = {x: 0, y: 0, theta: 0}
    return sum((g().diff(q).subs(at_e) * r for q, r in zip(POSE, rates)), sp.zeros(3, 3))


@functools.cache
def h_inv() -> sp.Matrix:
    return symbolic.inverse(h())
