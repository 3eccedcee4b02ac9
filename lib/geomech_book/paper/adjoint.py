r"""Printed equations of paper Section 2.10 registered by the chapter "Spatial velocity and the adjoint".

:mod:`geomech_book.paper` already holds eqs. (87), (88), (91), (93)-(95), (97), (98) and Appendix C's
(A9)-(A16). This module adds the statements of Section 2.10 that are not matrices of numbers
but equalities between velocities, each checked as a :class:`~geomech_book.paper.Claim` whose two
sides are derived independently by the library:

* (89) ``g ξᵇ = ξˢ g`` (both equal ``ġ``), (90) ``ξ̂ᵇ = g⁻¹ ξ̂ˢ g`` and (92)
  ``ξ̂ˢ = g ξ̂ᵇ g⁻¹``, with ``ξᵇ = T_gL_{g⁻¹} ġ`` and ``ξˢ = T_gR_{g⁻¹} ġ`` from the
  lifted actions (paper eqs. (65), (80)) and ``ġ`` the time derivative of the matrix ``g``;
* "(85) frame": the sentence after eq. (84), that the spatial velocity "is represented in the
  body's local coordinate system". Its linear part is the velocity of the body point passing
  through the origin in **world** axes, not in body axes: a false claim.

The paper has no equation (96): its numbering jumps from (95) to (97).

Example:
    >>> from geomech_book import errata
    >>> import geomech_book.paper.adjoint
    >>> errata.check("(90)").matches, errata.check("(85) frame").matches
    (True, False)
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech import symbolic
from geomech_book.paper import derivations
from geomech_book.paper.transcribe import add as _add, named as _sym
from geomech_book.paper import (
    Claim,
    theta,
    thetadot,
    x,
    xdot,
    y,
    ydot,
)

__all__ = ["NUMBERS"]

_POSE = (x, y, theta)
_RATES = (xdot, ydot, thetadot)
_simp = symbolic.simplify_matrix
_raw = derivations.Unsimplified  # a last product: simplified only where shown

#: The records this module registers.
NUMBERS = ("(85) frame", "(89)", "(90)", "(92)")


@functools.cache
def _xi_b() -> sp.Matrix:
    """Body velocity T_gL_{g^-1} g_dot (paper eq. (65)): a Jacobian of the left action."""
    return _simp(symbolic.TgLginv(_POSE) * sp.Matrix(_RATES))


@functools.cache
def _xi_s() -> sp.Matrix:
    """Spatial velocity T_gR_{g^-1} g_dot (paper eq. (80)): a Jacobian of the right action."""
    return _simp(symbolic.TgRginv(_POSE) * sp.Matrix(_RATES))


def _claims_89():
    g, G_dot = derivations.g(), derivations.g_dot_matrix()
    g_xib = _raw(g * symbolic.hat(_xi_b()))
    xis_g = _raw(symbolic.hat(_xi_s()) * g)
    # both sides equal g_dot, hence each other
    return [
        Claim(r"\dot g", G_dot, r"g\,\hat\xi^b", g_xib),
        Claim(r"\dot g", G_dot, r"\hat\xi^s g", xis_g),
    ]


def _claims_90():
    g = derivations.g()
    return [Claim(r"\hat\xi^b", symbolic.hat(_xi_b()), r"g^{-1} \hat\xi^s g",
                  _raw(derivations.g_inv() * symbolic.hat(_xi_s()) * g))]


def _claims_92():
    g = derivations.g()
    return [Claim(r"\hat\xi^s", symbolic.hat(_xi_s()), r"g\, \hat\xi^b g^{-1}",
                  _raw(g * symbolic.hat(_xi_b()) * derivations.g_inv()))]


@functools.cache
def _origin_point_velocity() -> sp.Matrix:
    """World velocity of the body point at the world origin, by differentiating g(t) p_b."""
    return symbolic.point_velocity(_POSE, _RATES, (0, 0))


def _claims_85():
    v_world = _origin_point_velocity()
    R = derivations.g()[:2, :2]
    v_body = _raw(R.T * v_world)
    linear = _xi_s()[:2, 0]
    return [
        Claim(r"(\xi^s_1, \xi^s_2)", linear,
              r"R(\theta)^\mathsf{T} \dot p_O\ \text{(in body axes, as the text says)}", v_body),
        Claim(r"(\xi^s_1, \xi^s_2)", linear, r"\dot p_O\ \text{(in world axes)}", v_world),
    ]


_add(
    "(85) frame", "2.10",
    "the claim that the spatial velocity ξˢ is represented in the body's local coordinate system",
    sp.Eq(_sym(r"(\xi^s_1, \xi^s_2)", 2, 1),
          sp.MatMul(_sym(r"R(\theta)^\mathsf{T}", 2, 2), _sym(r"\dot p_O", 2, 1)), evaluate=False),
    _claims_85,
    kind="claim",
    printed_latex=(
        r"\xi^s\ \text{is represented in the body's local coordinate system, i.e. }"
        r"(\xi^s_1, \xi^s_2) = R(\theta)^\mathsf{T} \dot p_O"
    ),
    error_kind="false claim",
    explanation=(
        "The linear part of ξ^s = T_gR_{g^{-1}} ġ is the velocity ṗ_O of the body point passing "
        "through the origin in world (inertial) axes; in body axes it would be R(θ)^T ṗ_O, "
        "which differs unless θ = 0."
    ),
)
_add(
    "(89)", "2.10", "g ξᵇ = ξˢ g: both sides are ġ (ξ as se(2) matrices)",
    sp.Eq(sp.MatMul(_sym("g"), _sym(r"\xi^b")), sp.MatMul(_sym(r"\xi^s"), _sym("g")), evaluate=False),
    _claims_89,
    kind="claim",
)
_add(
    "(90)", "2.10", "ξ̂ᵇ = g⁻¹ ξ̂ˢ g (conjugation)",
    sp.Eq(_sym(r"\hat\xi^b"), sp.MatMul(sp.Inverse(_sym("g")), _sym(r"\hat\xi^s"), _sym("g")),
          evaluate=False),
    _claims_90,
    kind="claim",
    typographic_fixes=(r"$\tilde\xi^b$, $\tilde\xi^s$ in (90) read as $\hat\xi^b$, $\hat\xi^s$",),
)
_add(
    "(92)", "2.10", "ξ̂ˢ = g ξ̂ᵇ g⁻¹ (conjugation)",
    sp.Eq(_sym(r"\xi^s"), sp.MatMul(_sym("g"), _sym(r"\xi^b"), sp.Inverse(_sym("g"))), evaluate=False),
    _claims_92,
    kind="claim",
)
