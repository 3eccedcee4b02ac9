r"""Printed equations of paper Section 3 and Appendix D (the three-link kinematic snake).

Registered by the chapters "The three-link kinematic snake" and "Local velocities and the
local connection". The printed matrices are typed in once, in
``_transcriptions`` (eqs. (102)-(122), (A18)-(A40) with their typographic fixes), together
with the pose (100), the shift matrices ``T(+-L/2)`` and the adjoint matrices ``Ad^-1`` printed
as factors, and the vectors of the appendix's velocity derivations (A31)-(A33), (A37); the
printed products and relations of those matrices are built from them.

Every ``derived`` value comes from :mod:`geomech.symbolic.snake` (the frames by composing
relative poses, the Jacobians by propagating velocities with the inverse adjoint, the
constraints and the connection by Cramer's rule), never from a closed form typed in.

What the records find (``tests/test_paper_equations.py`` pins it):

* errors: (112) misses the factor ``cos alpha_1`` in its second row; (117) has ``+1``
  instead of ``-1`` at entry (3, 5); the middle matrix of (109) is written with ``g_2``'s
  world pose ``(x, y, theta)`` where the pose of ``h_2`` relative to ``g_2`` is meant;
  the text calls (114) the velocity of the nearer end of link 3, but it is the far end's;
  Section 4 quotes a cycle of 6.5 s (it is ``2 pi = 6.28`` s) and says that ``y`` stays 0
  (it does not: ``y'' (0) = xi_theta xi_x != 0``);
* typographic slips (corrected in the transcription and listed): (99), (104), (107)'s
  preamble, (108), (114), (116), (117), (A20) (printed twice), and the garbled typesetting
  of (A31), (A32), (A35), (A37).
* the gait (121)-(122) prints its amplitude 40 and phase 25 without units; (122) is the
  correct derivative in any reading (:func:`geomech.locomotion.gaits.paper_gait` makes them explicit).

Not registered: (121) defines the gait (there is nothing to derive; its derivative (122) is
checked), and the paper has no equation (A36) (its numbering jumps from (A35) to (A37)).

Importing this module registers the records (once); :func:`geomech_book.paper.equations` imports
it automatically. The derivations (seconds of sympy) run only when a record is checked, not on
import.

Example:
    >>> from geomech_book import errata
    >>> errata.check("(117)").differences
    ('entry (3, 5)',)
    >>> errata.check("(119)").matches
    True
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech_book import paper
from geomech.symbolic import snake as snake_symbolic
from geomech import symbolic
from geomech_book.paper import Claim, PrintedEquation, derivations, transcribe
from geomech_book.paper.transcribe import column as _col, matrix as _M, named as _sym

__all__ = ["NUMBERS", "y_acceleration_at_start"]

L = snake_symbolic.L
_h = L / 2
_c1, _s1, _c2, _s2 = sp.cos(snake_symbolic.alpha1), sp.sin(snake_symbolic.alpha1), sp.cos(snake_symbolic.alpha2), sp.sin(snake_symbolic.alpha2)
_ct, _st = sp.cos(snake_symbolic.theta), sp.sin(snake_symbolic.theta)


# ----------------------------------------------------------------------------- transcriptions
_x, _y, _theta = snake_symbolic.x, snake_symbolic.y, snake_symbolic.theta
_xi_x, _xi_y, _xi_theta = snake_symbolic.xi_x, snake_symbolic.xi_y, snake_symbolic.xi_theta
_ad1, _ad2 = snake_symbolic.alphadot1, snake_symbolic.alphadot2


def _rows_104():
    """h1 of (104) and (A24) (in (104) after its typographic fix, row 2)."""
    a = _theta + snake_symbolic.alpha1
    return [[sp.cos(a), -sp.sin(a), _x + L * sp.cos(a) + _h * _ct],
            [sp.sin(a), sp.cos(a), _y + L * sp.sin(a) + _h * _st], [0, 0, 1]]


def _link3(shift):
    """The frames of link 3 (heading theta - alpha2, printed with alpha2 - theta) at `shift` from h3."""
    d = snake_symbolic.alpha2 - _theta
    return [[sp.cos(d), sp.sin(d), _x - shift * sp.cos(d) - _h * _ct],
            [-sp.sin(d), sp.cos(d), _y + shift * sp.sin(d) - _h * _st], [0, 0, 1]]


def _velocities_link1(far):
    """xi_g1 (far = L/2) and xi_h1 (far = L) of (111), (A34), (A35)."""
    lateral = _xi_y + _xi_theta * _h
    return [_xi_x * _c1 + lateral * _s1, -_xi_x * _s1 + far * (_xi_theta + _ad1) + lateral * _c1, _xi_theta + _ad1]


def _velocities_link3(far):
    """xi_h3 (far = 0), xi_g3 (far = L/2) and xi_f3 (far = L) of (114), (A38), (A40)."""
    lateral = _xi_y - _xi_theta * _h
    return [_xi_x * _c2 - lateral * _s2, _xi_x * _s2 - far * (_xi_theta - _ad2) + lateral * _c2, _xi_theta - _ad2]


@functools.lru_cache(maxsize=None)
def _transcriptions() -> dict:
    """The printed matrices of (102)-(122), (A18)-(A40), typed in with their typographic fixes.

    Each is typed as printed (the typeset form, slips included, is in
    :data:`geomech_book.paper.printed_tex.AS_PRINTED`); the corrections are listed in the
    records registered below.
    """
    j_g2 = sp.Matrix.hstack(sp.eye(3), sp.zeros(3, 2))
    xp, yp, tp = sp.symbols("x y theta", real=True)
    printed = {
        "(102)": [[_ct, -_st, _x + _h * _ct], [_st, _ct, _y + _h * _st], [0, 0, 1]],
        "(104)": _rows_104(),
        "(105)": [[_ct, -_st, _x - _h * _ct], [_st, _ct, _y - _h * _st], [0, 0, 1]],
        "(107)": _link3(L),
        "(A18)": [[_c1, -_s1, 0], [_s1, _c1, 0], [0, 0, 1]],
        "(A20)": [[sp.cos(_theta + snake_symbolic.alpha1), -sp.sin(_theta + snake_symbolic.alpha1), _x + _h * _ct],
                  [sp.sin(_theta + snake_symbolic.alpha1), sp.cos(_theta + snake_symbolic.alpha1), _y + _h * _st],
                  [0, 0, 1]],
        "(A22)": [[sp.cos(_theta + snake_symbolic.alpha1), -sp.sin(_theta + snake_symbolic.alpha1),
                   _x + _h * sp.cos(_theta + snake_symbolic.alpha1) + _h * _ct],
                  [sp.sin(_theta + snake_symbolic.alpha1), sp.cos(_theta + snake_symbolic.alpha1),
                   _y + _h * sp.sin(_theta + snake_symbolic.alpha1) + _h * _st], [0, 0, 1]],
        "(A24)": _rows_104(),
        "(A25)": [[_c2, _s2, 0], [-_s2, _c2, 0], [0, 0, 1]],
        "(A26)": _link3(0),
        "(A28)": _link3(_h),
        "(A30)": _link3(L),
        "(108)": j_g2,
        "(109) general": [[sp.cos(tp), sp.sin(tp), xp * sp.sin(tp) - yp * sp.cos(tp)],
                          [-sp.sin(tp), sp.cos(tp), xp * sp.cos(tp) + yp * sp.sin(tp)], [0, 0, 1]],
        "(109)": [[1, 0, 0], [0, 1, _h], [0, 0, 1]],
        "(110)": [[_xi_x], [_xi_y + _xi_theta * _h], [_xi_theta]],
        "(111)": [[e] for e in _velocities_link1(_h)],
        "(A34)": [[e] for e in _velocities_link1(_h)],
        # (112) as printed: row 2 lacks the factor cos(alpha1) of (xi_y + xi_theta L/2)
        "(112)": [[_xi_x * _c1 + (_xi_y + _xi_theta * _h) * _s1],
                  [-_xi_x * _s1 + L * (_xi_theta + _ad1) + (_xi_y + _xi_theta * _h)], [_xi_theta + _ad1]],
        "(A35)": [[e] for e in _velocities_link1(L)],
        "(113)": [[_xi_x], [_xi_y - _xi_theta * _h], [_xi_theta]],
        "(114)": [[e] for e in _velocities_link3(L)],
        "(A38)": [[e] for e in _velocities_link3(0)],
        "(A40)": [[e] for e in _velocities_link3(_h)],
        "(115)": [[_c1, _s1, _h * _s1, 0, 0], [-_s1, _c1, _h * (1 + _c1), _h, 0], [0, 0, 1, 1, 0]],
        "(116)": j_g2,
        # (117) as printed after its typographic fix: entry (3, 5) is +1
        "(117)": [[_c2, -_s2, _h * _s2, 0, 0], [_s2, _c2, -_h * (1 + _c2), 0, _h], [0, 0, 1, 0, 1]],
        "(118)": [[-_s1, _c1, _h * (1 + _c1), _h, 0], [0, 1, 0, 0, 0], [_s2, _c2, -_h * (1 + _c2), 0, _h]],
        "(119)": sp.Matrix([[_h * (_c2 + 1), _h * (_c1 + 1)], [0, 0], [_s2, _s1]]) / _D_PRINTED,
    }
    return {n: sp.ImmutableMatrix(m) for n, m in printed.items()}


#: The paper's printed denominator D of (119) (eq. (120)).
_D_PRINTED = (sp.sin(snake_symbolic.alpha1) - sp.sin(snake_symbolic.alpha2)
              + sp.sin(snake_symbolic.alpha1 - snake_symbolic.alpha2))


def _printed(number: str) -> sp.ImmutableMatrix:
    """The printed form of ``number`` (typographic fixes applied)."""
    return _transcriptions()[number]


def _frame(name: str):
    return lambda: snake_symbolic.frames()[name]


def _frame_relative(frame: str, to: str):
    """The pose of ``frame`` relative to ``to``: ``to^-1 frame`` (multiplied out, simplified where shown)."""
    frames = snake_symbolic.frames
    return lambda: derivations.Unsimplified(symbolic.inverse(frames()[to]) * frames()[frame])


def _velocity(name: str):
    """The body velocity of frame ``name`` as J_frame [xi; alpha_dot] (snake_symbolic)."""
    return lambda: snake_symbolic.frame_jacobians()[name] * snake_symbolic.velocity_vector()


def _jacobian(name: str):
    return lambda: snake_symbolic.frame_jacobians()[name]


def _ad_inverse_of_pose(xyt):
    """Ad of the inverse of the pose ``xyt``, by conjugation (paper eqs. (88), (90))."""
    return lambda: symbolic.adjoint(symbolic.inverse(symbolic.se2_matrix(*xyt)))


_DERIVED = {
    "(102)": _frame("h2"), "(104)": _frame("h1"), "(105)": _frame("f2"), "(107)": _frame("f3"),
    "(A18)": _frame_relative("f1", "h2"), "(A20)": _frame("f1"), "(A22)": _frame("g1"),
    "(A24)": _frame("h1"), "(A25)": _frame_relative("h3", "f2"), "(A26)": _frame("h3"),
    "(A28)": _frame("g3"), "(A30)": _frame("f3"),
    "(108)": _jacobian("g2"), "(116)": _jacobian("g2"), "(115)": _jacobian("g1"), "(117)": _jacobian("g3"),
    "(109) general": _ad_inverse_of_pose(sp.symbols("x y theta", real=True)),
    "(109)": _ad_inverse_of_pose((_h, 0, 0)),
    "(110)": _velocity("h2"), "(111)": _velocity("g1"), "(A34)": _velocity("g1"), "(112)": _velocity("h1"),
    "(A35)": _velocity("h1"), "(113)": _velocity("f2"), "(114)": _velocity("f3"), "(A38)": _velocity("h3"),
    "(A40)": _velocity("g3"),
    "(118)": snake_symbolic.pfaffian,
    "(119)": snake_symbolic.connection,
    "(120)": lambda: snake_symbolic.constraint_determinant() / _h,
}


def _derived_of(number: str):
    """The ``derived`` callable of ``number``: the derivation of :mod:`geomech.symbolic.snake`."""
    return _DERIVED[number]


def _mul(*factors):
    """An unevaluated product, shown as printed (``doit`` evaluates it)."""
    return sp.MatMul(*factors, evaluate=False)


def _sum(*terms):
    return sp.MatAdd(*terms, evaluate=False)


_NUMBERS: list = []


def _add(number, section, description, printed, derived, **kw) -> PrintedEquation:
    _NUMBERS.append(number)
    return transcribe.add(number, section, description, printed, derived, **kw)


# ----------------------------------------------------------------------------- transcriptions
#: (100): the pose of the body link g2.
_G2_PRINTED = _M([[_ct, -_st, snake_symbolic.x], [_st, _ct, snake_symbolic.y], [0, 0, 1]])


def _shift(a) -> sp.ImmutableMatrix:
    """The printed translation matrices [[1, 0, a], [0, 1, 0], [0, 0, 1]] of (101), (105), (A21)-(A29)."""
    return _M([[1, 0, a], [0, 1, 0], [0, 0, 1]])


def _ad_shift(a) -> sp.ImmutableMatrix:
    """The printed matrices [[1, 0, 0], [0, 1, a], [0, 0, 1]] (Ad^-1 of a shift) of (111), (A33), (A39)."""
    return _M([[1, 0, 0], [0, 1, a], [0, 0, 1]])


#: (A31): Ad^-1 of the joint rotation, printed [[cos a1, sin a1, 0], [-sin a1, cos a1, 0], [0, 0, 1]].
_AD_R1_PRINTED = _M([[_c1, _s1, 0], [-_s1, _c1, 0], [0, 0, 1]])
#: (A37): printed [[cos a2, -sin a2, 0], [sin a2, cos a2, 0], [0, 0, 1]].
_AD_R2_PRINTED = _M([[_c2, -_s2, 0], [_s2, _c2, 0], [0, 0, 1]])
#: (A33): the vector xi_f1 that Ad^-1_{g1,f1} multiplies (also the evident reading of (A32)).
_XI_F1_PRINTED = _col(
    snake_symbolic.xi_x * _c1 + (snake_symbolic.xi_y + snake_symbolic.xi_theta * _h) * _s1,
    -snake_symbolic.xi_x * _s1 + (snake_symbolic.xi_y + snake_symbolic.xi_theta * _h) * _c1,
    snake_symbolic.xi_theta + snake_symbolic.alphadot1,
)
_XI_G2 = _col(snake_symbolic.xi_x, snake_symbolic.xi_y, snake_symbolic.xi_theta)

_FIX_XI_VECTOR = r"$\tilde\zeta^\theta$ and $\tilde\zeta$ in the velocity vectors read as $\xi^\theta$ and $\xi$"


# ----------------------------------------------------------------------------- Section 3
def _claims_99():
    v = snake_symbolic.velocity_vector()
    shape = (snake_symbolic.alpha1, snake_symbolic.alpha2)
    group_dim = len(symbolic.twist_symbols())
    return [Claim(r"\dim Q\ (\text{velocities } [\xi; \dot\alpha] \text{ of the Jacobians})", sp.Integer(v.rows),
                  r"\dim SE(2) + \dim(\mathbb{S}^1 \times \mathbb{S}^1)", sp.Integer(group_dim + len(shape)))]


_add(
    "(99)", "3", "the configuration space Q = G × M = SE(2) × (S¹ × S¹) of the three-link snake",
    sp.Eq(sp.Symbol(r"\dim Q"), sp.Integer(5), evaluate=False),
    _claims_99,
    kind="claim",
    printed_latex=r"Q = G \times M = SE(2) \times (\mathbb{S}^1 \times \mathbb{S}^1)",
    typographic_fixes=(r"$S \times S$ read as $\mathbb{S}^1 \times \mathbb{S}^1$ (two circles, the joint angles)",),
)

# ----------------------------------------------------------------------------- Section 3.1
_add("(100)", "3.1", "the pose g₂ of the middle (body) link", _G2_PRINTED, _frame("g2"), lhs_latex="g_2")
_add("(101)", "3.1", "h₂ = g₂ T(L/2): the front end of link 2",
     _mul(_G2_PRINTED, _shift(_h)), _frame("h2"), lhs_latex="h_{2g_2}")
_add("(102)", "3.1", "h₂, the front end of link 2, multiplied out",
     _printed("(102)"), _derived_of("(102)"), lhs_latex="h_{2g_2}")
_add("(103)", "3.1", "h₁ as the chain h₂ · f₁ relative to h₂ · g₁ relative to f₁ · h₁ relative to g₁",
     _mul(_printed("(102)"), _printed("(A18)"), _shift(_h), _shift(_h)), _frame("h1"),
     lhs_latex=r"h_{1g_2} = h_{2g_2}\, f_{1h_2}\, g_{1f_1}\, h_{1g_1}")
_add("(104)", "3.1", "h₁, the front end of link 1 (the head's tip)",
     _printed("(104)"), _derived_of("(104)"), lhs_latex="h_{1g_2}",
     typographic_fixes=(r"$\sin\theta(\theta+\alpha_1)$, $\cos\theta(\theta+\alpha_1)$ in row 2 read as "
                        r"$\sin(\theta+\alpha_1)$, $\cos(\theta+\alpha_1)$ (as in (A24))",))
_add("(105)", "3.1", "f₂ = g₂ T(−L/2): the rear end of link 2",
     _printed("(105)"), _derived_of("(105)"), lhs_latex="f_{2g_2}")
_add("(106)", "3.1", "f₃ as the chain f₂ · h₃ relative to f₂ · g₃ relative to h₃ · f₃ relative to g₃",
     _mul(_printed("(105)"), _printed("(A25)"), _shift(-_h), _shift(-_h)), _frame("f3"),
     lhs_latex=r"f_{3g_2} = f_{2g_2}\, h_{3f_2}\, g_{3h_3}\, f_{3g_3}")
_add("(107)", "3.1", "f₃, the rear end of link 3 (the tail's tip)",
     _printed("(107)"), _derived_of("(107)"), lhs_latex="f_{3g_2}",
     typographic_fixes=("the sentence before (106) calls f₃ 'the end of the second link'; it is the end "
                        "of the third",))

# ----------------------------------------------------------------------------- Section 3.2
_add("(108)", "3.2", "the Jacobian J_g₂ = [I 0] of the body link", _printed("(108)"), _derived_of("(108)"),
     lhs_latex=r"J^b_{g_2}", typographic_fixes=(_FIX_XI_VECTOR,))
_add("(109)", "3.2", "Ad⁻¹ of h₂ relative to g₂ (the right-hand matrix of (109))",
     _printed("(109)"), _derived_of("(109)"), lhs_latex=r"\mathrm{Ad}^{-1}_{h_2,g_2}")
_add("(109) general", "3.2", "the middle matrix of (109) as the inverse adjoint Ad⁻¹ of a pose (x, y, θ)",
     _printed("(109) general"), _derived_of("(109) general"),
     lhs_latex=r"\mathrm{Ad}_{g(x, y, \theta)^{-1}}")


def _claims_109_pose():
    middle = _printed("(109) general")
    ad_h2 = _derived_of("(109)")()
    relative = middle.subs({snake_symbolic.x: _h, snake_symbolic.y: 0, snake_symbolic.theta: 0})
    return [
        Claim(r"\mathrm{Ad}^{-1}_{h_2,g_2}", ad_h2,
              r"\text{middle matrix of (109) with } (x, y, \theta) \text{ of } g_2 \text{ (eq. (100))}", middle),
        Claim(r"\mathrm{Ad}^{-1}_{h_2,g_2}", ad_h2,
              r"\text{middle matrix of (109) at the relative pose } (L/2, 0, 0)", relative),
    ]


_add(
    "(109) pose", "3.2", "the middle matrix of (109), in g₂'s world pose (x, y, θ), as Ad⁻¹ of h₂ relative to g₂",
    sp.Eq(_sym(r"\mathrm{Ad}^{-1}_{h_2,g_2}"), _sym(r"\mathrm{Ad}_{g_2^{-1}}"), evaluate=False),
    _claims_109_pose,
    kind="claim",
    printed_latex=(r"\mathrm{Ad}^{-1}_{h_2,g_2} = " + paper.latex(_printed("(109) general"))
                   + r"\ \text{with } (x, y, \theta) \text{ the pose of } g_2 \text{ (eq. (100))}"),
    error_kind="wrong label",
    explanation=(
        "The middle matrix of (109) is Ad^{-1} of a pose (x, y, θ), written with the symbols of g₂'s world pose "
        "(100); Ad^{-1}_{h2,g2} needs the pose of h₂ relative to g₂, (x, y, θ) = (L/2, 0, 0), which gives the "
        "printed right-hand matrix. With g₂'s pose it is Ad_{g₂^{-1}}, a different matrix."
    ),
)
_add("(110)", "3.2", "ξ_h₂, the body velocity of the front end of link 2",
     _printed("(110)"), _derived_of("(110)"), lhs_latex=r"\xi_{h_2}")
_add("(111)", "3.2", "ξ_h₁ = Ad⁻¹ of h₁ relative to g₁ times ξ_g₁",
     _mul(_ad_shift(_h), _printed("(111)")), _velocity("h1"),
     lhs_latex=r"\xi_{h_1} = \mathrm{Ad}^{-1}_{h_1,g_1} \xi_{g_1}")
_add("(112)", "3.2", "ξ_h₁, the body velocity of the head's tip, multiplied out",
     _printed("(112)"), _derived_of("(112)"), lhs_latex=r"\xi_{h_1}",
     error_kind="missing term",
     explanation=("Row 2 lacks the factor cos α₁ of (ξ^y + ξ^θ L/2): multiplying out (111) gives "
                  "(ξ^y + ξ^θ L/2) cos α₁; the paper's own (A35) has it."),
     inconsistent_with=("(A35)", "(111)"))
_add("(113)", "3.2", "ξ_f₂, the body velocity of the rear end of link 2",
     _printed("(113)"), _derived_of("(113)"), lhs_latex=r"\xi_{f_2}")
_add("(114)", "3.2", "ξ_f₃, the body velocity of the tail's tip",
     _printed("(114)"), _derived_of("(114)"), lhs_latex=r"\xi_{f_3}",
     typographic_fixes=(r"$(\xi^y - \xi^\theta L/2)^{\cos\alpha_2}$ read as the product "
                        r"$(\xi^y - \xi^\theta L/2)\cos\alpha_2$ (not a power)",))


def _claims_114_label():
    printed = _printed("(114)")
    v = snake_symbolic.velocity_vector()
    J = snake_symbolic.frame_jacobians()
    return [
        Claim(r"\xi_{h_3}\ \text{(the nearer end of link 3, as the text says)}", J["h3"] * v,
              r"\text{eq. (114)}", printed),
        Claim(r"\xi_{f_3}\ \text{(the far end, as its label says)}", J["f3"] * v, r"\text{eq. (114)}", printed),
    ]


_add(
    "(114) label", "3.2", "the text's claim that (114) is the velocity of the nearer end of link 3",
    sp.Eq(_sym(r"\xi_{h_3}", 3, 1), _sym(r"\text{(114)}", 3, 1), evaluate=False),
    _claims_114_label,
    kind="claim",
    printed_latex=r"\text{(114) is the local velocity of 'the nearer end of snake body member 3' } (h_3)",
    error_kind="wrong label",
    explanation=("The text introduces (114) as the velocity of the nearer end of link 3 (h₃, at the joint), but "
                 "(114), labelled ξ_f₃, is the velocity of the far end f₃; the nearer end's is (A38)."),
)
_add("(115)", "3.2", "the Jacobian J_g₁ of link 1's centre", _printed("(115)"), _derived_of("(115)"),
     lhs_latex=r"J^b_{g_1}")
_add("(116)", "3.2", "the Jacobian J_g₂ of link 2's centre (repeats (108))", _printed("(116)"),
     _derived_of("(116)"), lhs_latex=r"J^b_{g_2}",
     typographic_fixes=(r"$\dot\zeta_1$ in the velocity vector read as $\dot\alpha_1$",))
_add("(117)", "3.2", "the Jacobian J_g₃ of link 3's centre", _printed("(117)"), _derived_of("(117)"),
     lhs_latex=r"J^b_{g_3}",
     typographic_fixes=(r"row 1: the overbrace label $J^b_{g_3}$ was typeset into entry (1, 3) (as "
                        r"'$J^b_{J_3}$', pushing $\frac{L}{2}\sin\alpha_2$ to entry (1, 4)) and its column "
                        r"$[L/2, 0]$ into the brace; row 1 read as "
                        r"$[\cos\alpha_2, -\sin\alpha_2, \frac{L}{2}\sin\alpha_2, 0, 0]$",),
     error_kind="sign error",
     explanation=("Entry (3, 5) is printed +1 but is −1: ξ^θ of g₃ is ξ^θ − α̇₂, because link 3 turns by −α₂ "
                  "relative to link 2 (eq. (A25)); the paper's own (A38)-(A40) have −α̇₂."),
     inconsistent_with=("(A40)",))
_add("(118)", "3.2", "the Pfaffian (no lateral slip) constraint matrix ω, with 0 = ω [ξ; α̇]",
     _printed("(118)"), _derived_of("(118)"), lhs_latex=r"\omega(\alpha)")
_add("(119)", "3.2", "the local connection A(α), ξ = A(α) α̇", _printed("(119)"), _derived_of("(119)"),
     lhs_latex=r"\mathbb{A}")
_add("(120)", "3.2", "the denominator D of A (det of the constraints on ξ, divided by L/2)",
     _D_PRINTED, _derived_of("(120)"), lhs_latex="D")

# ----------------------------------------------------------------------------- Section 3.3
_t = sp.Symbol("t", real=True)


def _gait_121():
    return _col(40 * sp.sin(_t), -40 * sp.sin(_t + 25))


def _printed_122():
    """(122) as printed: the rates 40 cos t and -40 cos(t + 25) of the gait (121)."""
    return _col(40 * sp.cos(_t), -40 * sp.cos(_t + 25))


_add("(122)", "3.3",
     "the joint rates α̇ of the gait (121), α₁ = 40 sin t, α₂ = −40 sin(t + 25) (40 and 25 are printed "
     "without units; the derivative holds in any reading)",
     _printed_122(), lambda: _gait_121().diff(_t), lhs_latex=r"(\dot\alpha_1, \dot\alpha_2)")

# ----------------------------------------------------------------------------- Section 4
def _claims_cycle():
    g = _gait_121()
    periods = [sp.periodicity(e, _t) for e in g]
    period = functools.reduce(sp.lcm, periods)
    return [Claim(r"T\ \text{(the period of the gait (121), in s)}", period, r"6.5\ \text{s}", sp.Float(6.5))]


_add(
    "(S4) cycle time", "4", "the claim that one cycle of the gait (121) lasts 6.5 s",
    sp.Eq(sp.Symbol("T"), sp.Float(6.5), evaluate=False),
    _claims_cycle,
    kind="claim",
    printed_latex=r"\text{'the total cycle of change of rotation of both angles ... corresponds to a time of 6.5 s'}",
    error_kind="false claim",
    explanation=("Both angles of (121) are 2π-periodic in t (angular frequency 1 rad/s), so a cycle lasts "
                 "2π = 6.28 s, not 6.5 s."),
)


@functools.lru_cache(maxsize=None)
def y_acceleration_at_start(phase_deg=25) -> sp.Expr:
    r"""``y''(0)`` of the body frame on the paper's gait (121), started at ``g(0) = e``, exactly.

    The reconstruction ``g_dot = g hat(xi)`` (paper eq. (37)) gives
    ``y_dot = sin(theta) xi_x + cos(theta) xi_y``, with ``xi_y = 0`` identically (the second
    row of ``A`` vanishes). Differentiating, ``y'' = cos(theta) theta_dot xi_x + sin(theta) xi_x_dot``,
    which at ``theta = 0`` is ``xi_theta xi_x``, with ``xi = A(alpha(0)) alpha_dot(0)`` from
    :func:`geomech.symbolic.snake.connection`.

    Args:
        phase_deg: the gait's phase in degrees (the paper prints 25 without a unit).

    Returns:
        the exact sympy value (in units of ``L``; ``L = 1``).

    Example:
        >>> round(float(y_acceleration_at_start()), 6)
        -0.030207
    """
    th, vx, vy, w = snake_symbolic.theta, snake_symbolic.xi_x, snake_symbolic.xi_y, snake_symbolic.xi_theta
    g = symbolic.se2_matrix(snake_symbolic.x, snake_symbolic.y, th)
    y_dot = (g * symbolic.hat((vx, vy, w)))[1, 2]  # y-component of g_dot = g hat(xi)
    A = snake_symbolic.connection()
    if any(sp.simplify(e) != 0 for e in A[1, :]):  # pragma: no cover - a change in the derivation
        raise AssertionError("the connection's second row should vanish identically")
    # d/dt y_dot along theta_dot = xi_theta, with xi_y = 0 and xi_x_dot finite, at theta = 0
    xi_x_dot = sp.Symbol("xidot_x")
    y_ddot = (sp.diff(y_dot, th) * w + sp.diff(y_dot, vx) * xi_x_dot).subs({vy: 0, th: 0})
    amp, phi = sp.rad(40), sp.rad(phase_deg)
    t0 = sp.Integer(0)
    a0 = {snake_symbolic.alpha1: amp * sp.sin(t0), snake_symbolic.alpha2: -amp * sp.sin(t0 + phi), L: 1}
    ad0 = sp.Matrix([amp * sp.cos(t0), -amp * sp.cos(t0 + phi)])
    xi0 = A.subs(a0) * ad0
    return sp.simplify(y_ddot.subs({vx: xi0[0], w: xi0[2]}))


_add(
    "(S4) y constant", "4", "the claim that the y coordinate of the body stays 0 during the gait",
    sp.Eq(sp.Symbol("y(t)"), sp.Integer(0), evaluate=False),
    lambda: [Claim(r"\ddot y(0)\ \text{(gait (121), 25 in degrees, } g(0) = e)", y_acceleration_at_start(),
                   r"0\ \text{(if } y \equiv 0)", sp.Integer(0))],
    kind="claim",
    printed_latex=r"\text{'the value Y of the transformation is equal to the constant 0'}",
    error_kind="false claim",
    explanation=("The constraints forbid the body's lateral velocity ξ_y, not motion along the world y axis: "
                 "y' = sin θ ξ_x, and y''(0) = ξ_θ ξ_x ≠ 0 at the start of the gait, so y(t) is not constant "
                 "(with the phase read as 25 rad as well)."),
)

# ----------------------------------------------------------------------------- Appendix D: frames
_add("(A17)", "D", "f₁ = h₂ · (f₁ relative to h₂), with the matrices of (102) and (A18)",
     _mul(_printed("(102)"), _printed("(A18)")), _frame("f1"),
     lhs_latex=r"f_{1g_2} = h_{2g_2} \cdot f_{1h_2}")
_add("(A18)", "D", "f₁ relative to h₂: the rotation by α₁ at joint 1", _printed("(A18)"), _derived_of("(A18)"),
     lhs_latex=r"f_{1h_2}")
_add("(A19)", "D", "f₁ = h₂ R(α₁), the product as printed", _mul(_printed("(102)"), _printed("(A18)")),
     _frame("f1"), lhs_latex=r"f_{1g_2}")
_add("(A20)", "D", "f₁, the rear end of link 1, multiplied out", _printed("(A20)"), _derived_of("(A20)"),
     lhs_latex=r"f_{1g_2}", typographic_fixes=("(A20) is printed twice, the two copies identical",))
_add("(A21)", "D", "g₁ = f₁ T(L/2)", _mul(_printed("(A20)"), _shift(_h)), _frame("g1"),
     lhs_latex=r"g_{1g_2} = f_{1g_2} \cdot g_{1f_1}")
_add("(A22)", "D", "g₁, the centre of link 1, multiplied out", _printed("(A22)"), _derived_of("(A22)"),
     lhs_latex=r"g_{1g_2}")
_add("(A23)", "D", "h₁ = g₁ T(L/2)", _mul(_printed("(A22)"), _shift(_h)), _frame("h1"),
     lhs_latex=r"h_{1g_2} = g_{1g_2} \cdot h_{1g_1}")
_add("(A24)", "D", "h₁, the front end of link 1, multiplied out", _printed("(A24)"), _derived_of("(A24)"),
     lhs_latex=r"h_{1g_2}")
_add("(A25)", "D", "h₃ = f₂ · (h₃ relative to f₂), the rotation by −α₂ at joint 2",
     _mul(_printed("(105)"), _printed("(A25)")), _frame("h3"),
     lhs_latex=r"h_{3g_2} = f_{2g_2} \cdot h_{3f_2}")
_add("(A26)", "D", "h₃, the front end of link 3, multiplied out", _printed("(A26)"), _derived_of("(A26)"),
     lhs_latex=r"h_{3g_2}")
_add("(A27)", "D", "g₃ = h₃ T(−L/2)", _mul(_printed("(A26)"), _shift(-_h)), _frame("g3"),
     lhs_latex=r"g_{3g_2} = h_{3g_2} \cdot g_{3h_3}")
_add("(A28)", "D", "g₃, the centre of link 3, multiplied out", _printed("(A28)"), _derived_of("(A28)"),
     lhs_latex=r"g_{3g_2}")
_add("(A29)", "D", "f₃ = g₃ T(−L/2)", _mul(_printed("(A28)"), _shift(-_h)), _frame("f3"),
     lhs_latex=r"f_{3g_2} = g_{3g_2} \cdot f_{3g_3}")
_add("(A30)", "D", "f₃, the rear end of link 3, multiplied out", _printed("(A30)"), _derived_of("(A30)"),
     lhs_latex=r"f_{3g_2}")

# ----------------------------------------------------------------------------- Appendix D: velocities
_add(
    "(A31)", "D", "ξ_f₁ = Ad⁻¹ of the joint rotation times (ξ_h₂ + α̇₁ e₃)",
    _mul(_AD_R1_PRINTED, _sum(_printed("(110)"), _col(0, 0, snake_symbolic.alphadot1))), _velocity("f1"),
    lhs_latex=r"\xi_{f_1} = \mathrm{Ad}^{-1}_{f_1,f'_1} \xi_{f'_1}",
    typographic_fixes=(r"the vector $\xi_{h_2}$ is typeset garbled (as $[\xi^y + \xi^x;\ \xi^\theta]$ with "
                       r"$\xi^\theta \frac{L}{2}$ in an overbrace); read as (110), "
                       r"$[\xi^x, \xi^y + \xi^\theta \frac{L}{2}, \xi^\theta]$",),
)
_add(
    "(A32)", "D", "ξ_f₁, the body velocity of the rear end of link 1, multiplied out",
    _XI_F1_PRINTED, _velocity("f1"), lhs_latex=r"\xi_{f_1}",
    typographic_fixes=(
        r"rows 1-2 are typeset garbled (row 1 as a superscript of '$-\xi$', row 2 starting '$\xi_1 +$'); read "
        r"as the vector that (A33) multiplies",
        r"$\sin\theta\alpha_1$, $\cos\theta\alpha_1$ read as $\sin\alpha_1$, $\cos\alpha_1$",
    ),
)
_add("(A33)", "D", "ξ_g₁ = Ad⁻¹ of g₁ relative to f₁ times ξ_f₁", _mul(_ad_shift(_h), _XI_F1_PRINTED),
     _velocity("g1"), lhs_latex=r"\xi_{g_1} = \mathrm{Ad}^{-1}_{g_1,f_1} \xi_{f_1}")
_add("(A34)", "D", "ξ_g₁, the body velocity of link 1's centre", _printed("(A34)"), _derived_of("(A34)"),
     lhs_latex=r"\xi_{g_1}")
_add("(A35)", "D", "ξ_h₁, the body velocity of the head's tip", _printed("(A35)"), _derived_of("(A35)"),
     lhs_latex=r"\xi_{h_1}",
     typographic_fixes=(r"the first line is typeset garbled (the first row of $\mathrm{Ad}^{-1}_{h_1,g_1}$ is "
                        r"replaced by '$\xi_{h_1} = \mathrm{Ad}^{-1}_{h_1,g_1}\xi_{g_1}\ \xi_{h_1} =$'); the record "
                        r"is the result, with '$\xi h_1$' read as $\xi_{h_1}$",))
_add(
    "(A37)", "D", "ξ_h₃ = Ad⁻¹ of the joint rotation times (ξ_f₂ − α̇₂ e₃)",
    _mul(_AD_R2_PRINTED, _sum(_printed("(113)"), _col(0, 0, -snake_symbolic.alphadot2))), _velocity("h3"),
    lhs_latex=r"\xi_{h_3} = \mathrm{Ad}^{-1}_{h_3,h'_3} \xi_{h'_3}",
    typographic_fixes=(r"the sum $\xi_{f_2} + [0, 0, -\dot\alpha_2]$ is typeset garbled (the entries of "
                       r"$\xi_{f_2}$ in an underbrace); $\xi_{f_2}$ read as (113)",),
)
_add("(A38)", "D", "ξ_h₃, the body velocity of the front end of link 3", _printed("(A38)"),
     _derived_of("(A38)"), lhs_latex=r"\xi_{h_3}")
_add("(A39)", "D", "ξ_g₃ = Ad⁻¹ of g₃ relative to h₃ times ξ_h₃", _mul(_ad_shift(-_h), _printed("(A38)")),
     _velocity("g3"), lhs_latex=r"\xi_{g_3} = \mathrm{Ad}^{-1}_{g_3,h_3} \xi_{h_3}")
_add("(A40)", "D", "ξ_g₃, the body velocity of link 3's centre", _printed("(A40)"), _derived_of("(A40)"),
     lhs_latex=r"\xi_{g_3}")
_add("(A40) continued", "D", "the unlabelled line after (A40): Ad⁻¹ of f₃ relative to g₃ times ξ_g₃, i.e. ξ_f₃",
     _mul(_ad_shift(-_h), _printed("(A40)")), _velocity("f3"),
     lhs_latex=r"\xi_{f_3} = \mathrm{Ad}^{-1}_{f_3,g_3} \xi_{g_3}")

#: The records this module registers, in order.
NUMBERS = tuple(_NUMBERS)
