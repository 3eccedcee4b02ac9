r"""The paper's printed equations of Section 2.8 and Appendices A-B not registered in :mod:`geomech_book.paper`.

Registered here (the chapter "Velocities, the Lie algebra and the exponential map"): eqs.
(27)-(34), (36)-(43), (48)-(49) and Appendix A (A1), (A3)-(A5). Eqs. (35), (44)-(47), (A2),
(A6)-(A8) are registered in :mod:`geomech_book.paper` itself.

Each record holds the equation exactly as printed (plain typographic slips corrected and listed
in ``typographic_fixes``) and a derivation by :mod:`geomech.symbolic` and
:mod:`geomech_book.demos.exponential_symbolic`: limits of difference quotients along a trajectory
(eqs. (29)-(33), (36)-(37)), the first-order Taylor expansion of ``g`` at ``e`` (eqs. (34),
(A1)), curves leaving ``e`` (eqs. (A3)-(A5)), the matrix exponential (eqs. (42)-(43), (48)-(49))
and ``sympy.dsolve`` (eq. (41)).

Several printed statements are about limits or differential equations rather than closed
forms; they are ``"claim"`` records whose :class:`~geomech_book.paper.Claim` pairs compute what the
printed step asserts. For example, eq. (30) subtracts ``g^{-1} g_delta`` where ``(29)`` has
``e``; the claim compares the two numerators at ``delta_t = 0``, where a quotient with a finite
limit must have numerator 0.

Example:
    >>> from geomech_book import errata
    >>> import geomech_book.paper.exponential
    >>> errata.check("(37)").matches, errata.check("(30)").matches
    (True, False)
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech_book.demos import exponential_symbolic
from geomech_book import paper
from geomech_book.paper import derivations
from geomech_book.paper.transcribe import add as _add, named as _sym
from geomech import symbolic
from geomech_book.paper import Claim
from geomech_book.paper import (
    delta_theta,
    delta_x,
    delta_y,
    t,
    theta,
    x,
    xi_theta,
    xi_x,
    xi_y,
    y,
)

__all__ = ["NUMBERS"]

#: The equation numbers this module registers.
NUMBERS = (
    "(27)", "(28)", "(29)", "(30)", "(31)", "(32)", "(33)", "(34)", "(36)", "(37)", "(38)",
    "(39)", "(40)", "(41)", "(42)", "(43)", "(48)", "(49)", "(A1)", "(A3)", "(A4)", "(A5)",
)

_dt = exponential_symbolic.dt
_raw = derivations.Unsimplified  # a last product: simplified only where shown
_XI = (xi_x, xi_y, xi_theta)
_FIX_DELTA_T = r"the denominator $\delta_t$ read as $\delta t$"


def _statement(lhs: str, rhs: str) -> sp.Eq:
    return sp.Eq(_sym(lhs), _sym(rhs), evaluate=False)


# ----------------------------------------------------------------------------- derivations
@functools.cache
def _g_dot() -> sp.Matrix:
    """d/dt of the matrix g(t), written with the rates (x_dot, y_dot, theta_dot)."""
    return symbolic.simplify_matrix(symbolic.time_derivative(derivations.g(), exponential_symbolic.POSE, exponential_symbolic.RATES))


def _g_plus() -> sp.Matrix:
    """A general pose g(t + delta_t) = g(x+, y+, theta+), for statements that hold for any step."""
    return symbolic.se2_matrix(*sp.symbols(r"x^+ y^+ \theta^+", real=True))


@functools.cache
def _at_dt0() -> dict:
    """The factors of the printed numerators at delta_t = 0, each simplified."""
    return {
        "later": symbolic.simplify_matrix(exponential_symbolic.later_pose().subs(_dt, 0)),
        "right": symbolic.simplify_matrix(exponential_symbolic.displacement("right").subs(_dt, 0)),
        "left": symbolic.simplify_matrix(exponential_symbolic.displacement("left").subs(_dt, 0)),
    }


def _printed_numerator_30() -> sp.Matrix:
    """g^-1(t) g(t+dt) - g^-1 g_delta at dt = 0, with g_delta = g^-1(t) g(t+dt) (eq. (28))."""
    f = _at_dt0()
    return _raw(derivations.g_inv() * f["later"] - derivations.g_inv() * f["right"])


def _printed_numerator_31() -> sp.Matrix:
    """g(t+dt) - g_delta at dt = 0: the numerator left after g^-1(t) is factored out in (31)."""
    f = _at_dt0()
    return _raw(f["later"] - f["right"])


def _printed_numerator_32() -> sp.Matrix:
    """g(t+dt) g^-1(t) - g_delta g^-1(t) at dt = 0, g_delta the left displacement g(t+dt) g^-1(t)."""
    f = _at_dt0()
    return _raw(f["later"] * derivations.g_inv() - f["left"] * derivations.g_inv())


def _printed_numerator_33() -> sp.Matrix:
    """(g(t+dt) - g_delta) g^-1(t) at dt = 0."""
    f = _at_dt0()
    return _raw((f["later"] - f["left"]) * derivations.g_inv())


def _numerator_29(side: str) -> sp.Matrix:
    """g_delta - e at dt = 0 (the numerator of (29))."""
    return _at_dt0()[side] - sp.eye(3)


_NUM29_RIGHT = r"(g_\delta - e)\big\vert_{\delta t = 0}\ \text{(numerator of (29))}"
_NUM29_LEFT = (r"(g_\delta - e)\big\vert_{\delta t = 0}\ \text{(numerator of (29), } "
               r"g_\delta = g(t+\delta t)\,g^{-1}(t))")


# ----------------------------------------------------------------------------- (27)-(29)
#: The coordinates at time t of eq. (27). Nothing in (27) is differentiated, so symbols named
#: x(t), y(t), theta(t) stand for the functions (sympy's LaTeX of applied functions with folded
#: brackets is broken).
_tf = sp.symbols(r"x(t) y(t) \theta(t)", real=True)


def _frame_along_curve() -> sp.Matrix:
    """The frame at (x(t), y(t)) turned by theta(t): translation times exp(theta(t) E_theta)."""
    rot = exponential_symbolic.matrix_exp((0, 0, 1), theta).subs(theta, _tf[2])
    trans = sp.eye(3)
    trans[0, 2], trans[1, 2] = _tf[0], _tf[1]
    return _raw(trans * rot)


_add(
    "(27)", "2.8", "a trajectory t ↦ g(t) on SE(2) as a homogeneous matrix",
    sp.ImmutableMatrix([
        [sp.cos(_tf[2]), -sp.sin(_tf[2]), _tf[0]],
        [sp.sin(_tf[2]), sp.cos(_tf[2]), _tf[1]],
        [0, 0, 1],
    ]),
    _frame_along_curve,
    typographic_fixes=(
        r"$\cos\theta$, $\sin\theta$ read as $\cos\theta(t)$, $\sin\theta(t)$ (the argument $t$ "
        r"is printed on $x$ and $y$ only)",
    ),
    lhs_latex="g(t)",
)

_add(
    "(28)", "2.8", "the displacement g_δ = g⁻¹(t) g(t+δt) over a time step",
    _statement(r"g_\delta", r"g^{-1}(t)\, g(t+\delta t)"),
    lambda: [
        Claim(r"g(t)\, g_\delta,\ g(t+\delta t) = g(x^+, y^+, \theta^+)",
              _raw(derivations.g() * (derivations.g_inv() * _g_plus())),
              r"g(t+\delta t)\ \text{(}g_\delta\text{ is the right shift of the text)}", _g_plus()),
        Claim(r"g_\delta\big\vert_{\delta t = 0}", _at_dt0()["right"], "e", sp.eye(3)),
    ],
    kind="claim",
    printed_latex=r"g_\delta = g^{-1}(t)\, g(t+\delta t)",
)

_add(
    "(29)", "2.8", "the group velocity ξ = lim (g_δ − e)/δt",
    _statement(r"\xi", r"\lim_{\delta t \to 0} (g_\delta - e)/\delta t"),
    lambda: [
        Claim(r"\lim_{\delta t \to 0} \frac{g_\delta - e}{\delta t}", exponential_symbolic.group_velocity("right"),
              r"g^{-1}\dot g\ \text{(geomech.symbolic)}",
              symbolic.hat(symbolic.body_velocity(exponential_symbolic.POSE, exponential_symbolic.RATES))),
    ],
    kind="claim",
    printed_latex=r"\xi = \lim_{\delta t \to 0} \frac{g_\delta - \boldsymbol{e}}{\delta t}",
    typographic_fixes=(_FIX_DELTA_T,),
)

# ----------------------------------------------------------------------------- (30)-(33)
_EXPL_G_DELTA = (
    "g_δ is printed where g(t) belongs: the subtracted term must be {good} = e; as printed the "
    "numerator tends to e − g⁻¹(t) ≠ 0 as δt → 0, so the quotient has no limit{tail}."
)

_add(
    "(30)", "2.8", "the body velocity as a limit: rewriting the numerator of (29)",
    _statement(r"\xi", r"\lim (g^{-1}(t) g(t+\delta t) - g^{-1} g_\delta)/\delta t"),
    lambda: [
        Claim(r"\left(g^{-1}(t)\, g(t+\delta t) - g^{-1} g_\delta\right)\big\vert_{\delta t = 0}"
              r"\ \text{(printed numerator)}", _printed_numerator_30(),
              _NUM29_RIGHT, _numerator_29("right")),
    ],
    kind="claim",
    printed_latex=(
        r"\xi = \lim_{\delta t \to 0} \frac{g_\delta - \boldsymbol{e}}{\delta t} = "
        r"\lim_{\delta t \to 0} \frac{g^{-1}(t)\, g(t+\delta t) - g^{-1} g_\delta}{\delta t}"
    ),
    typographic_fixes=(_FIX_DELTA_T,),
    error_kind="wrong entry",
    explanation=_EXPL_G_DELTA.format(good="g⁻¹(t) g(t)", tail=""),
    inconsistent_with=("(29)",),
)
_add(
    "(31)", "2.8", "the body velocity g⁻¹(t) ġ(t), with g⁻¹(t) factored out of the limit",
    _statement(r"\xi", r"g^{-1}(t) \lim (g(t+\delta t) - g_\delta)/\delta t"),
    lambda: [
        Claim(r"\left(g(t+\delta t) - g_\delta\right)\big\vert_{\delta t = 0}\ \text{(printed numerator)}",
              _printed_numerator_31(),
              _NUM29_RIGHT, _numerator_29("right")),
        Claim(r"g^{-1}(t)\, \dot g(t)", _raw(derivations.g_inv() * _g_dot()),
              r"\lim_{\delta t \to 0} \frac{g_\delta - e}{\delta t}\ \text{(29)}", exponential_symbolic.group_velocity("right")),
    ],
    kind="claim",
    printed_latex=(
        r"\xi = g^{-1}(t) \lim_{\delta t \to 0} \frac{g(t+\delta t) - g_\delta}{\delta t} = "
        r"g^{-1}(t)\, \dot g(t) = \vec\xi"
    ),
    typographic_fixes=(_FIX_DELTA_T,),
    error_kind="wrong entry",
    explanation=(
        "g_δ is printed where g(t) belongs: the limit must be of (g(t+δt) − g(t))/δt; with g_δ the "
        "numerator tends to g(t) − e ≠ 0 and there is no limit. The result g⁻¹(t)ġ(t) is right."
    ),
    inconsistent_with=("(29)", "(37)"),
)
_add(
    "(32)", "2.8", "the spatial velocity as a limit, with the left displacement g(t+δt) g⁻¹(t)",
    _statement(r"\xi", r"\lim (g(t+\delta t) g^{-1}(t) - g_\delta g^{-1}(t))/\delta t"),
    lambda: [
        Claim(r"\left(g(t+\delta t)\, g^{-1}(t) - g_\delta\, g^{-1}(t)\right)\big\vert_{\delta t = 0}"
              r"\ \text{(printed numerator)}", _printed_numerator_32(),
              _NUM29_LEFT, _numerator_29("left")),
    ],
    kind="claim",
    printed_latex=(
        r"\xi = \lim_{\delta t \to 0} \frac{g_\delta - \boldsymbol{e}}{\delta t} = "
        r"\lim_{\delta t \to 0} \frac{g(t+\delta t)\, g^{-1}(t) - g_\delta\, g^{-1}(t)}{\delta t}"
    ),
    typographic_fixes=(_FIX_DELTA_T,),
    error_kind="wrong entry",
    explanation=_EXPL_G_DELTA.format(
        good="g(t) g⁻¹(t)",
        tail=" (the same holds if g_δ is read as the right displacement of (28))"),
    inconsistent_with=("(29)",),
)
_add(
    "(33)", "2.8", "the spatial velocity ġ(t) g⁻¹(t), with g⁻¹(t) factored out of the limit",
    _statement(r"\xi", r"\lim (g(t+\delta t) - g_\delta)/\delta t\, g^{-1}(t)"),
    lambda: [
        Claim(r"\left(g(t+\delta t) - g_\delta\right) g^{-1}(t)\big\vert_{\delta t = 0}"
              r"\ \text{(printed numerator)}", _printed_numerator_33(),
              _NUM29_LEFT, _numerator_29("left")),
        Claim(r"\dot g(t)\, g^{-1}(t)", _raw(_g_dot() * derivations.g_inv()),
              r"\lim_{\delta t \to 0} \frac{g_\delta - e}{\delta t}\ \text{(29), left displacement}",
              exponential_symbolic.group_velocity("left")),
    ],
    kind="claim",
    printed_latex=(
        r"\xi = \lim_{\delta t \to 0} \frac{g(t+\delta t) - g_\delta}{\delta t}\, g^{-1}(t) = "
        r"\dot g(t)\, g^{-1}(t) = \overleftarrow{\xi}"
    ),
    typographic_fixes=(_FIX_DELTA_T,),
    error_kind="wrong entry",
    explanation=(
        "g_δ is printed where g(t) belongs: the limit must be of (g(t+δt) − g(t))/δt; with g_δ the "
        "numerator tends to (g(t) − e) g⁻¹(t) ≠ 0 and there is no limit. The result ġ(t)g⁻¹(t) is right."
    ),
    inconsistent_with=("(29)", "(36)"),
)

# ----------------------------------------------------------------------------- (34), (A1)
_AT_E = {x: 0, y: 0, theta: 0}
_DELTAS = (delta_x, delta_y, delta_theta)


def _taylor_printed() -> sp.ImmutableMatrix:
    """e + sum_i (dg/dq^i)|_e delta_i, entry by entry with unevaluated derivatives (doit evaluates)."""
    g = derivations.g()
    return sp.ImmutableMatrix(3, 3, lambda i, j: sp.eye(3)[i, j] + sum(
        sp.Subs(sp.Derivative(g[i, j], q), (x, y, theta), (0, 0, 0)) * d
        for q, d in zip(exponential_symbolic.POSE, _DELTAS)))


def _bmat(m) -> str:
    return paper.latex(sp.ImmutableMatrix(m))


_G_LATEX = _bmat(symbolic.se2_matrix(x, y, theta))
_E3 = _bmat(sp.eye(3))

_add(
    "(34)", "2.8", "the infinitesimal displacement g_δ to first order at e",
    _taylor_printed(),
    lambda: exponential_symbolic.first_order_expansion(_DELTAS),
    typographic_fixes=(
        r"$\partial g/\partial g^i$ read as $\partial g/\partial q^i$",
        r"the misplaced evaluation bar read as $\vert_e$, and $q_\delta^i$ as $(\delta_x, "
        r"\delta_y, \delta_\theta)$ (as in (A1))",
    ),
    lhs_latex=r"g_\delta",
    printed_latex=r"\boldsymbol{e} + \sum_i \frac{\partial g}{\partial q^i}\Big\vert_e\, q_\delta^i",
)
_add(
    "(A1)", "A", "the first two terms of the Taylor series of g_δ, written with ∂g/∂x, ∂g/∂y, ∂g/∂θ",
    _taylor_printed(),
    lambda: exponential_symbolic.first_order_expansion(_DELTAS),
    typographic_fixes=(
        r"the evaluation bars carry no point; read as evaluated at $e$ ($x = y = \theta = 0$), as "
        r"in (34)-(35) (at a general $g$, $\partial g/\partial\theta$ is not the matrix of (A2))",
    ),
    lhs_latex=r"g_\delta",
    printed_latex=(
        _E3 + "".join(
            rf" + \frac{{\partial {_G_LATEX}}}{{\partial {q}}}\Big\vert\, \delta_{{{q}}}"
            for q in ("x", "y", r"\theta"))
    ),
)

# ----------------------------------------------------------------------------- (A3)-(A5)
_E_X = sp.ImmutableMatrix([[0, 0, 1], [0, 0, 0], [0, 0, 0]])
_E_Y = sp.ImmutableMatrix([[0, 0, 0], [0, 0, 1], [0, 0, 0]])
_E_TH = sp.ImmutableMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 0]])
_I3 = sp.ImmutableMatrix(sp.eye(3))


def _mm(scalar, m):
    return sp.MatMul(scalar, m, evaluate=False)


_A3 = sp.MatMul(
    1 / _dt,
    sp.MatAdd(_I3, _mm(delta_x, _E_X), _mm(delta_y, _E_Y), _mm(delta_theta, _E_TH),
              sp.MatMul(-1, _I3, evaluate=False), evaluate=False),
    evaluate=False,
)
_A4 = sp.MatAdd(
    _mm(sp.Limit(delta_x, _dt, 0), _E_X), _mm(sp.Limit(delta_y, _dt, 0), _E_Y),
    _mm(sp.Limit(delta_theta, _dt, 0), _E_TH), evaluate=False,
)
_A5 = sp.MatAdd(
    _mm(sp.Limit(delta_y / _dt * delta_x / _dt, _dt, 0), _E_X),
    _mm(sp.Limit(delta_y / _dt, _dt, 0), _E_Y),
    _mm(sp.Limit(delta_theta / _dt, _dt, 0), _E_TH), evaluate=False,
)
_CURVE_LABEL = r"\text{{{eq} along }} \delta_i = \xi_i\, \delta t + a_i\, \delta t^2"


def _along_curve(printed) -> sp.Matrix:
    """The printed expression with (delta_x, delta_y, delta_theta) of a curve leaving e with velocity xi."""
    inc = exponential_symbolic.increments_along_curve(_XI)
    value = printed.subs(dict(zip(_DELTAS, inc))).doit()
    return _raw(value)


def _curve_claims(printed, eq: str):
    return [Claim(_CURVE_LABEL.format(eq=eq), _along_curve(printed),
                  r"\hat\xi\ \text{(A6)}", symbolic.hat(_XI))]


_add(
    "(A3)", "A", "ξ from (A2) substituted into (29)",
    _A3,
    lambda: _curve_claims(_A3, "(A3)"),
    kind="claim",
    printed_latex=(
        r"\xi = \frac{" + _E3 + " + " + _bmat(_E_X) + r"\delta_x + " + _bmat(_E_Y) + r"\delta_y + "
        + _bmat(_E_TH) + r"\delta_\theta - " + _E3 + r"}{\delta t}"
    ),
    error_kind="missing term",
    explanation=(
        "The limit δt → 0 of (29) is dropped: without it the right side is a difference quotient "
        "that depends on δt (ξ̂ + δt â along a curve); (A4) restores the limit."
    ),
    inconsistent_with=("(A6)",),
)
_add(
    "(A4)", "A", "ξ as a sum of limits over the basis of se(2)",
    _A4,
    lambda: _curve_claims(_A4, "(A4)"),
    kind="claim",
    printed_latex=(
        r"\xi = \lim_{\delta t \to 0} " + _bmat(_E_X) + r"\delta_x + \lim_{\delta t \to 0} "
        + _bmat(_E_Y) + r"\delta_y + \lim_{\delta t \to 0} " + _bmat(_E_TH) + r"\delta_\theta"
    ),
    error_kind="missing term",
    explanation=(
        "The division by δt is missing: the increments δ_x, δ_y, δ_θ tend to 0, so the printed "
        "limits are all 0 and ξ would vanish; the terms must be the limits of δ_i/δt."
    ),
    inconsistent_with=("(A6)",),
)
_add(
    "(A5)", "A", "ξ with the limits of δ_i/δt as coefficients of the basis",
    _A5,
    lambda: _curve_claims(_A5, "(A5)"),
    kind="claim",
    printed_latex=(
        r"\xi = \lim_{\delta t \to 0} \frac{\delta_y}{\delta t} " + _bmat(_E_X)
        + r" \frac{\delta_x}{\delta t} + " + _bmat(_E_Y) + r" \lim_{\delta t \to 0} "
        r"\frac{\delta_y}{\delta t} + " + _bmat(_E_TH) + r" \lim_{\delta t \to 0} "
        r"\frac{\delta_\theta}{\delta t}"
    ),
    error_kind="wrong entry",
    explanation=(
        "A stray factor δ_y/δt multiplies the first term, so entry (1,3) becomes ξ_x ξ_y instead "
        "of ξ_x; (A6) has it right."
    ),
    inconsistent_with=("(A6)",),
)

# ----------------------------------------------------------------------------- (36)-(39)
_add(
    "(36)", "2.8", "the spatial velocity ξˢ = ġ(t) g⁻¹(t)",
    sp.MatMul(sp.ImmutableMatrix(_g_dot()), sp.ImmutableMatrix(derivations.g_inv()), evaluate=False),
    lambda: exponential_symbolic.group_velocity("left"),
    lhs_latex=r"\xi^s",
    printed_latex=r"\dot g(t)\, g^{-1}(t)",
)
_add(
    "(37)", "2.8", "the body (local) velocity ξᵇ = g⁻¹(t) ġ(t)",
    sp.MatMul(sp.ImmutableMatrix(derivations.g_inv()), sp.ImmutableMatrix(_g_dot()), evaluate=False),
    lambda: exponential_symbolic.group_velocity("right"),
    lhs_latex=r"\xi^b",
    printed_latex=r"g^{-1}(t)\, \dot g(t)",
)
_add(
    "(38)", "2.8", "the kinematic equation ġ = ξˢ g",
    _statement(r"\dot g(t)", r"\xi^s g(t)"),
    lambda: [Claim(r"\dot g(t)", _g_dot(),
                   r"\xi^s g(t),\ \xi^s = \lim (g_\delta - e)/\delta t\ \text{(left displacement)}",
                   exponential_symbolic.group_velocity("left") * derivations.g())],
    kind="claim",
    printed_latex=r"\dot g(t) = \xi^s g(t)",
)
_add(
    "(39)", "2.8", "the kinematic equation ġ = g ξᵇ",
    _statement(r"\dot g(t)", r"g(t) \xi^b"),
    lambda: [Claim(r"\dot g(t)", _g_dot(),
                   r"g(t)\,\xi^b,\ \xi^b = \lim (g_\delta - e)/\delta t\ \text{(28)-(29)}",
                   derivations.g() * exponential_symbolic.group_velocity("right"))],
    kind="claim",
    printed_latex=r"\dot g(t) = g(t)\, \xi^b",
)

# ----------------------------------------------------------------------------- (40)-(43)
_xi_scalar, _g0_scalar = sp.symbols("xi g_0", real=True)
_EXP_41 = sp.exp(_xi_scalar * t) * _g0_scalar


def _dsolve_41() -> sp.Expr:
    g = sp.Function("g")
    sol = sp.dsolve(sp.Eq(g(t).diff(t), _xi_scalar * g(t)), g(t), ics={g(0): _g0_scalar})
    return sol.rhs


_add(
    "(40)", "2.8", "the scalar model equation ġ = ξ g, solved by (41)",
    sp.Eq(sp.Derivative(sp.Function("g")(t), t), _xi_scalar * sp.Function("g")(t)),
    lambda: [Claim(r"\frac{d}{dt}\left(e^{\xi t} g_0\right)", sp.diff(_EXP_41, t),
                   r"\xi\, e^{\xi t} g_0", _xi_scalar * _EXP_41)],
    kind="claim",
    printed_latex=r"\dot g(t) = \xi\, g(t)",
)
_add(
    "(41)", "2.8", "the solution g(t) = e^{ξt} g₀ of the scalar equation (40)",
    _EXP_41,
    _dsolve_41,
    typographic_fixes=(r"$g0$ read as $g_0 = g(0)$",),
    lhs_latex="g(t)",
)
_G0 = symbolic.se2_matrix(x, y, theta)  # the initial pose g(0)


def _ivp_claims(side: str):
    """g(t) of (42)/(43) solves its kinematic equation with g(0) = g0 (so it is *the* solution)."""
    xi_hat = symbolic.hat(_XI)
    g_t = exponential_symbolic.constant_velocity_motion(_XI, _G0, side)
    rhs = xi_hat * g_t if side == "left" else g_t * xi_hat
    rhs_label = r"\hat\xi^s g(t)" if side == "left" else r"g(t)\, \hat\xi^b"
    return [
        Claim(r"\frac{d}{dt} g(t) - " + rhs_label, _raw(g_t.diff(t) - rhs), "0", sp.zeros(3, 3)),
        Claim(r"g(t)\big\vert_{t = 0}", _raw(g_t.subs(t, 0)), "g(0)", _G0),
    ]


_add(
    "(42)", "2.8", "g(t) = exp(ξˢ t) g(0) solves ġ = ξˢ g with constant ξˢ",
    _statement(r"g(t)", r"\exp(\xi^s t)\, g(0)"),
    lambda: _ivp_claims("left"),
    kind="claim",
    printed_latex=r"g(t) = \exp\left(\xi^s t\right) g(0)",
)
_add(
    "(43)", "2.8", "g(t) = g(0) exp(ξᵇ t) solves ġ = g ξᵇ with constant ξᵇ",
    _statement(r"g(t)", r"g(0)\, \exp(\xi^b t)"),
    lambda: _ivp_claims("right"),
    kind="claim",
    printed_latex=r"g(t) = g(0) \exp\left(\xi^b t\right)",
)

# ----------------------------------------------------------------------------- (48)-(49)


def _exp_in_se2_claims():
    E = exponential_symbolic.matrix_exp(_XI).subs(t, 1)
    R = E[:2, :2]
    return [
        Claim(r"R^\mathsf{T} R\ \text{of}\ \exp(\hat\xi)", _raw(R.T * R), "I", sp.eye(2)),
        Claim(r"\det R", sp.simplify(R.det()), "1", sp.Integer(1)),
        Claim(r"\text{last row of}\ \exp(\hat\xi)", E[2, :], r"(0, 0, 1)", sp.Matrix([[0, 0, 1]])),
    ]


_add(
    "(48)", "2.8", "exp maps se(2) into SE(2)",
    _statement(r"\exp(\mathfrak{se}(2))", r"\mathcal{SE}(2)"),
    _exp_in_se2_claims,
    kind="claim",
    printed_latex=r"\exp : \mathfrak{se}(2) \rightarrow \mathcal{SE}(2)",
)
_ORDER_49 = 6
_add(
    "(49)", "2.8", "exp(ξ) = e^ξ: the closed-form exponential is the exponential power series",
    _statement(r"\exp(\xi)", r"e^{\xi}"),
    lambda: [Claim(
        rf"T_{_ORDER_49}\left[\exp(t\hat\xi)\right] - \sum_{{k=0}}^{{{_ORDER_49}}} \frac{{(t\hat\xi)^k}}{{k!}}"
        rf"\ \text{{(}}T_{_ORDER_49}\text{{: Taylor polynomial in }} t\text{{ of the closed form)}}",
        _raw(exponential_symbolic.exp_taylor(_XI, _ORDER_49) - exponential_symbolic.exp_series(_XI, _ORDER_49 + 1, t)),
        "0", sp.zeros(3, 3),
    )],
    kind="claim",
    printed_latex=r"\xi \rightarrow \exp(\xi) = e^{\xi}",
    typographic_fixes=(r"$==$ read as $=$",),
)
