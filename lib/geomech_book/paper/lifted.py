r"""Printed equations of the chapter "Lifted actions" (paper Sections 2.7, 2.9 and 2.10).

Extends the registry of :mod:`geomech_book.paper` with the equations of the chapter that
:mod:`geomech_book.paper` does not hold: the definitions (24)-(25) of the lifted actions as
differentials, the derivations (52)-(55) (the left-lifted action preserves the body velocity)
and (67)-(69) (the right-lifted action preserves the spatial velocity), and (85)-(86), which
repeat (80)-(81). Each printed statement is transcribed exactly as printed (plain typographic
slips corrected and listed in ``typographic_fixes``) and paired with a derivation by
:mod:`geomech.symbolic`.

The paper writes ``xi^b`` and ``xi^s`` both for the twist and for its matrix; here
``hat(xi^b)`` is the matrix ``[[0, -w, v_x], [w, 0, v_y], [0, 0, 0]]`` of paper eq. (A6), and
the twists themselves are derived from the lifted actions, ``xi^b = T_gL_{g^-1} g_dot`` (paper
eq. (65)) and ``xi^s = T_gR_{g^-1} g_dot`` (eq. (80)), so that each claim compares a
matrix computation with a coordinate (Jacobian) computation.

Paper eqs. (22)-(23) are not registered: they state the domain and codomain of the lifted
actions (``T_gL_h: T_gG -> T_{hg}G``) and contain no formula to compare; their content is
checked by the claims (24) and (64) (left) and (25) and (79) (right).

Importing this module registers the records (once).

Example:
    >>> from geomech_book import errata
    >>> from geomech_book.paper import lifted as paper_lifted
    >>> errata.check("(68)").matches
    False
    >>> errata.check("(54)").matches
    True
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech_book import paper
from geomech_book.paper import derivations
from geomech_book.paper.transcribe import add, named as _sym
from geomech import symbolic
from geomech_book.paper import Claim

__all__ = ["NUMBERS", "lifted_action_from_velocities"]

_POSE = (paper.x, paper.y, paper.theta)
_ACTOR = (paper.u, paper.v, paper.beta)
_RATES = (paper.xdot, paper.ydot, paper.thetadot)

#: The equation numbers this module registers.
NUMBERS = ("(24)", "(25)", "(52)", "(53)", "(54)", "(55)", "(67)", "(68)", "(69)", "(85)", "(86)")

_simp = symbolic.simplify_matrix
_raw = derivations.Unsimplified  # a last product: simplified only where shown


@functools.lru_cache(maxsize=32)
def lifted_action_from_velocities(action: str, g_xyt=_POSE, h_xyt=_ACTOR, rates=_RATES) -> sp.Matrix:
    r"""The matrix of the map ``g_dot -> d/dt (x, y, theta)(h g(t))`` (or of ``g(t) h``).

    This derives a lifted action from what it does to velocities, not as a Jacobian: the
    coordinates of ``h g`` (``action="left"``) or ``g h`` (``action="right"``) are
    differentiated in time along a curve with rates ``rates`` (:func:`geomech.symbolic.time_derivative`), and the result, linear in the rates, is written as a matrix times
    ``g_dot``. Paper eqs. (24)-(25) assert that this matrix is the differential
    ``d(L_h g)/dg`` (or ``d(R_h g)/dg``), i.e. :func:`geomech.symbolic.TgLh`
    (:func:`geomech.symbolic.TgRh`).

    Args:
        action: ``"left"`` or ``"right"``.
        g_xyt: the symbols ``(x, y, theta)`` of ``g``.
        h_xyt: ``(u, v, beta)`` of ``h``.
        rates: the rate symbols ``(x_dot, y_dot, theta_dot)``.

    Returns:
        an immutable 3x3 sympy Matrix (cached per arguments).

    Raises:
        ValueError: if ``action`` is not ``"left"`` or ``"right"``.
        TypeError: if the symbol arguments are not hashable (pass tuples).

    Example:
        >>> lifted_action_from_velocities("right")[:, 2].T
        Matrix([[-u*sin(theta) - v*cos(theta), u*cos(theta) - v*sin(theta), 1]])
        >>> lifted_action_from_velocities("left")[:2, :2]
        Matrix([
        [cos(beta), -sin(beta)],
        [sin(beta),  cos(beta)]])
    """
    if action not in ("left", "right"):
        raise ValueError(
            f"lifted_action_from_velocities: argument 'action' must be 'left' or 'right', "
            f"got {action!r}"
        )
    g = symbolic.se2_matrix(*g_xyt)
    h = symbolic.se2_matrix(*h_xyt)
    product = h * g if action == "left" else g * h
    velocity = symbolic.time_derivative(symbolic.pose_coordinates(symbolic.simplify_matrix(product)), g_xyt, rates)
    return sp.ImmutableMatrix(_simp(sp.Matrix(velocity).jacobian(sp.Matrix(rates))))


# ----------------------------------------------------------------------------- derivations
@functools.cache
def _hg_inv() -> sp.Matrix:
    """(h g)^-1 = g^-1 h^-1, multiplied out (inverting the 3x3 product directly leaves sympy a mess)."""
    return derivations.g_inv() * derivations.h_inv()


@functools.cache
def _gh_inv() -> sp.Matrix:
    """(g h)^-1 = h^-1 g^-1, multiplied out."""
    return derivations.h_inv() * derivations.g_inv()


# The matrix velocities of g(t), h g(t) and g(t) h are the ones geomech_book.paper derives for
# eqs. (57)-(59) and (70)-(73).
_g_dot = derivations.g_dot_matrix
_hg_dot = derivations.hg_matrix_velocity
_gh_dot = derivations.gh_matrix_velocity


@functools.cache
def _xi_b_hat() -> sp.Matrix:
    """hat(T_gL_{g^-1} g_dot): the body velocity from the lifted action (paper eq. (65))."""
    return symbolic.hat(list(_simp(symbolic.TgLginv(_POSE) * sp.Matrix(_RATES))))


@functools.cache
def _xi_s_hat() -> sp.Matrix:
    """hat(T_gR_{g^-1} g_dot): the spatial velocity from the lifted action (paper eq. (80))."""
    return symbolic.hat(list(_simp(symbolic.TgRginv(_POSE) * sp.Matrix(_RATES))))


def _eq(lhs: str, rhs: str, rows: int = 3, cols: int = 3):
    return sp.Eq(_sym(lhs, rows, cols), _sym(rhs, rows, cols), evaluate=False)


_XIB = r"\hat\xi^b\ (\xi^b = T_g L_{g^{-1}}\dot g)"
_XIS = r"\hat\xi^s\ (\xi^s = T_g R_{g^{-1}}\dot g)"


def _register_all() -> None:
    # ------------------------------------------------------------------------- Section 2.7
    add(
        "(24)", "2.7", "the left-lifted action is the differential of L_h",
        _eq(r"T_g L_h", r"\frac{\partial (L_h g)}{\partial g}"),
        lambda: [Claim(r"T_g L_h\ (\dot g \mapsto \tfrac{d}{dt}(x, y, \theta)(h g))",
                       lifted_action_from_velocities("left"),
                       r"\frac{\partial (L_h g)}{\partial g}", symbolic.TgLh(_POSE, _ACTOR))],
        kind="claim",
    )
    add(
        "(25)", "2.7", "the right-lifted action is the differential of R_h",
        _eq(r"T_g R_h", r"\frac{\partial (R_h g)}{\partial g}"),
        lambda: [Claim(r"T_g R_h\ (\dot g \mapsto \tfrac{d}{dt}(x, y, \theta)(g h))",
                       lifted_action_from_velocities("right"),
                       r"\frac{\partial (R_h g)}{\partial g}", symbolic.TgRh(_POSE, _ACTOR))],
        kind="claim",
    )

    # ------------------------------------------------------------------------- Section 2.9
    add(
        "(52)", "2.9", "ġ = g ξᵇ, so ξᵇ = g⁻¹ ġ (the body velocity)",
        _eq(r"\dot g", r"g \xi^b"),
        lambda: [
            Claim(r"\dot g", _g_dot(), r"g\,\hat\xi^b", _raw(derivations.g() * _xi_b_hat())),
            Claim(_XIB, _xi_b_hat(), r"g^{-1}\dot g", _raw(derivations.g_inv() * _g_dot())),
        ],
        kind="claim",
        printed_latex=r"\dot{g} = g \xi^{b} \Rightarrow \xi^{b} = g^{-1} \dot{g}",
    )
    add(
        "(53)", "2.9", "(hg)˙ = h g ξᵇ, so ξᵇ = (hg)⁻¹(hg)˙: L_h keeps the body velocity",
        _eq(r"(\dot{hg})", r"h g \xi^b"),
        lambda: [
            Claim(r"(\dot{hg})", _hg_dot(), r"h g\,\hat\xi^b", _raw(derivations.hg() * _xi_b_hat())),
            Claim(_XIB, _xi_b_hat(), r"(h g)^{-1}(\dot{hg})", _raw(_hg_inv() * _hg_dot())),
        ],
        kind="claim",
        printed_latex=(
            r"(\dot{hg}) = h g \xi^{b} \Rightarrow \xi^{b} = (h g)^{-1}(\dot{hg})"
        ),
        typographic_fixes=(
            r"$\xi^b (hg)^{-1}(\dot{hg})$ read as $\xi^b = (hg)^{-1}(\dot{hg})$ (the $=$ sign "
            r"is missing)",
        ),
    )
    add(
        "(54)", "2.9", "(hg)⁻¹(hg)˙ = g⁻¹ ġ",
        _eq(r"(h g)^{-1}(\dot{hg})", r"g^{-1}\dot g"),
        lambda: [Claim(r"(h g)^{-1}(\dot{hg})", _raw(_hg_inv() * _hg_dot()),
                       r"g^{-1}\dot g", _raw(derivations.g_inv() * _g_dot()))],
        kind="claim",
    )
    add(
        "(55)", "2.9", "(hg)˙ = [(hg) g⁻¹] ġ",
        _eq(r"(\dot{hg})", r"\left[(h g) g^{-1}\right]\dot g"),
        lambda: [Claim(r"(\dot{hg})", _hg_dot(), r"\left[(h g) g^{-1}\right]\dot g",
                       _raw(derivations.hg() * derivations.g_inv() * _g_dot()))],
        kind="claim",
    )
    add(
        "(67)", "2.9", "ġ = ξˢ g, so ξˢ = ġ g⁻¹ (the spatial velocity)",
        _eq(r"\dot g", r"\xi^s g"),
        lambda: [
            Claim(r"\dot g", _g_dot(), r"\hat\xi^s g", _raw(_xi_s_hat() * derivations.g())),
            Claim(_XIS, _xi_s_hat(), r"\dot g\, g^{-1}", _raw(_g_dot() * derivations.g_inv())),
        ],
        kind="claim",
        printed_latex=r"\dot{g} = \xi^{s} g \Rightarrow \xi^{s} = \dot{g} g^{-1}",
    )
    add(
        "(68)", "2.9", "(gh)˙ = ξˢ g h, solved for ξˢ",
        _eq(r"(\dot{gh})", r"\xi^s g h"),
        lambda: [
            Claim(r"(\dot{gh})", _gh_dot(), r"\hat\xi^s g h", _raw(_xi_s_hat() * derivations.gh())),
            Claim(r"\hat\xi^s\,(g \dot g)", _raw(_xi_s_hat() * derivations.g() * _g_dot()),
                  r"g h", derivations.gh()),
        ],
        kind="claim",
        printed_latex=r"(\dot{gh}) = \xi^{s} g h \Rightarrow \xi^{s} = (g h)(g \dot{g})^{-1}",
        error_kind="false claim",
        explanation=(
            "The first half is right, but solving (ġh) = ξ̂ˢ g h for ξ̂ˢ gives "
            "ξ̂ˢ = (ġh)(g h)^{-1}; the printed (g h)(g ġ)^{-1} puts the inverse on g ġ, which "
            "is singular (the last row of ġ is 0): multiplied out, ξ̂ˢ (g ġ) has last row 0 "
            "and cannot equal g h. Reading (g ġ) as a garbled (ġh) does not help, as ġh is "
            "singular too; (69) uses the correct form."
        ),
        inconsistent_with=("(69)",),
    )
    add(
        "(69)", "2.9", "(gh)˙ (gh)⁻¹ = ġ g⁻¹",
        _eq(r"(\dot{gh})(g h)^{-1}", r"\dot g\, g^{-1}"),
        lambda: [Claim(r"(\dot{gh})(g h)^{-1}", _raw(_gh_dot() * _gh_inv()),
                       r"\dot g\, g^{-1}", _raw(_g_dot() * derivations.g_inv()))],
        kind="claim",
    )

    # ------------------------------------------------------------------------- Section 2.10
    fix_s = r"$\xi^{\mathcal{S}}$ read as $\xi^s$"
    add(
        "(85)", "2.10", "the claim ξˢ = T_gR_g⁻¹ ġ (repeats eq. (80))",
        sp.Eq(_sym(r"\xi^s", 3, 1), sp.MatMul(_sym(r"T_g R_{g^{-1}}"), _sym(r"\dot{g}", 3, 1)),
              evaluate=False),
        lambda: [Claim(r"\xi^s = (\dot g g^{-1})^\vee", symbolic.spatial_velocity(_POSE, _RATES),
                       r"T_g R_{g^{-1}}\, \dot g", symbolic.TgRginv(_POSE) * sp.Matrix(_RATES))],
        kind="claim",
        typographic_fixes=(fix_s,),
    )
    add(
        "(86)", "2.10", "the claim ġ = (T_gR_g⁻¹)⁻¹ ξˢ = T_eR_g ξˢ (repeats eq. (81))",
        sp.Eq(sp.Inverse(_sym(r"T_g R_{g^{-1}}")), _sym(r"T_e R_g"), evaluate=False),
        lambda: [
            Claim(r"(T_g R_{g^{-1}})^{-1}", _raw(symbolic.TgRginv(_POSE).inv()),
                  r"T_e R_g", symbolic.TeRg(_POSE)),
            Claim(r"\dot g", sp.Matrix(_RATES), r"T_e R_g\, \xi^s",
                  _raw(symbolic.TeRg(_POSE) * symbolic.spatial_velocity(_POSE, _RATES))),
        ],
        kind="claim",
        printed_latex=(
            r"\dot{g} = \left(T_g R_{g^{-1}}\right)^{-1} \xi^{s} = T_e R_g \xi^{s}"
        ),
        typographic_fixes=(fix_s,),
    )


_register_all()
