r"""The paper's Sections 2.7-2.10 as data: lifted actions, velocities, the adjoint.

Paper eqs. (26)-(98) that the SE(2), lifted-actions and adjoint chapters build on: the
derivative of an action (2.7), the body and spatial velocities (2.8), the left- and
right-lifted actions with their velocities (2.9), and the spatial velocity by the adjoint
(2.10), each transcribed as printed and paired with a derivation by :mod:`geomech.symbolic`.
Further records of these sections live in :mod:`~geomech_book.paper.lifted` and
:mod:`~geomech_book.paper.adjoint`.

Example:
    >>> from geomech_book import errata
    >>> errata.check("(58)").differences
    ('entry (1, 3)',)
"""

from __future__ import annotations

import sympy as sp

from geomech import symbolic  # noqa: F401
from geomech_book.paper import Claim, latex  # noqa: F401
from geomech_book.paper.symbols import (
    x,
    y,
    theta,
    u,
    v,
    beta,
    t,
    xdot,
    ydot,
    thetadot,
    xi_x,
    xi_y,
    xi_theta,
    xi_s,
    xi_b,
    h1,
    h2,
    g1,
    g2,
    POSE as _POSE,
    RATES as _RATES,
    cos_theta,
    sin_theta,
    cos_beta,
    sin_beta,
)
from geomech_book.paper.transcribe import (  # noqa: F401
    add as _add, column as _col, matrix as _M, named as _sym, product as _mul,
)
from geomech_book.paper.derivations import (
    g as _g,
    g_inv as _g_inv,
    g_dot_vector as _g_dot_vector,
    g_dot_matrix as _g_dot_matrix,
    hg as _hg,
    gh as _gh,
    hg_matrix_velocity as _hg_matrix_velocity,
    gh_matrix_velocity as _gh_matrix_velocity,
    hg_coordinate_velocity as _hg_coordinate_velocity,
    gh_coordinate_velocity as _gh_coordinate_velocity,
    TgLh as _TgLh,
    TgRh as _TgRh,
    TeLg as _TeLg,
    TgLginv as _TgLginv,
    TeRg as _TeRg,
    TgRginv as _TgRginv,
    Ad as _Ad,
    Ad_inv as _Ad_inv,
    conj_body_from_spatial as _conj_body_from_spatial,
    conj_spatial_from_body as _conj_spatial_from_body,
    exp_t as _exp_t,
    exp_series_coefficients as _exp_series_coefficients,
    first_order_rates_at_identity as _first_order_rates_at_identity,
    simplify as _simp,
    Unsimplified as _raw,
)
from geomech_book.paper.se2 import FIX_THETA_BETA, H_PRINTED  # the printed h of eq. (11)

__all__ = ["NUMBERS"]

# ----------------------------------------------------------------------------- Section 2.7
_add(
    "(26)", "2.7", "the claim T_gL_h = T_gR_h (derivative of an additive action)",
    sp.Eq(_sym(r"T_g L_h"), _sym(r"T_g R_h"), evaluate=False),
    lambda: [Claim(r"T_g L_h = \frac{\partial (h g)}{\partial g}", _TgLh(),
                   r"T_g R_h = \frac{\partial (g h)}{\partial g}", _TgRh())],
    kind="claim",
    printed_latex=(
        r"\frac{\partial (L_h g)}{\partial g} = \frac{\partial (R_h g)}{\partial g} = "
        + latex(sp.ImmutableMatrix(
            [[sp.Derivative(h1 + g1, g1), sp.Derivative(h1 + g1, g2)],
             [sp.Derivative(h2 + g2, g1), sp.Derivative(h2 + g2, g2)]]))
    ),
    error_kind="false claim",
    explanation=(
        "Left and right lifted actions coincide only on a commutative group such as "
        "(R², +), where both are the 2×2 identity; on SE(2) T_gL_h is the rotation by β and "
        "T_gR_h a shear depending on θ, u, v (the paper's own eqs. (51) and (84))."
    ),
    inconsistent_with=("(51)", "(84)"),
)

# ----------------------------------------------------------------------------- Section 2.8
_BASIS_SUM_35 = sp.MatAdd(
    *[sp.ImmutableMatrix(m) for m in (
        [[0, 0, 1], [0, 0, 0], [0, 0, 0]],
        [[0, 0, 0], [0, 0, 1], [0, 0, 0]],
        [[0, -1, 0], [1, 0, 0], [0, 0, 0]],
    )],
    evaluate=False,
)
_add(
    "(35)", "2.8", "the Lie algebra element as a sum over the coordinate directions at e",
    _BASIS_SUM_35,
    lambda: _first_order_rates_at_identity((xi_x, xi_y, xi_theta)),
    typographic_fixes=(r"$\partial g/\partial g^i$ read as $\partial g/\partial q^i$",),
    error_kind="missing term",
    explanation=(
        "The last step drops the rates: ξ = Σ_i (∂g/∂q^i)|_e ξ^i with ξ^i = lim q_δ^i/δt, "
        "not the bare sum of the basis matrices Σ_i ∂g/∂q^i (Appendix A, (A6), keeps them)."
    ),
    inconsistent_with=("(A6)",),
    lhs_latex=r"\xi",
    printed_latex=(
        r"\sum_i \frac{\partial g}{\partial q^i}\Big\vert_e = " + latex(_BASIS_SUM_35)
    ),
)
_add(
    "(44)", "2.8", "the series exp(ξ t) = I + ξ t + ξ² t²/2! + ξ³ t³/3! + …: coefficients",
    _M([[1, t, t**2 / sp.factorial(2), t**3 / sp.factorial(3)]]),
    lambda: sp.Matrix([list(_exp_series_coefficients(3))]),
    lhs_latex=r"\left[c_0, c_1, c_2, c_3\right] \text{ in } \exp(\xi t) = \sum_k c_k \xi^k",
)
_add(
    "(45)", "2.8", "x(t) on the one-parameter subgroup exp(t ξ)",
    (sp.cos(xi_theta * t) - 1) * xi_y / xi_theta + xi_x / xi_theta * sp.sin(xi_theta * t),
    lambda: _exp_t()[0, 2],
    lhs_latex="x(t)",
)
_add(
    "(46)", "2.8", "y(t) on the one-parameter subgroup exp(t ξ)",
    sp.sin(xi_theta * t) * xi_y / xi_theta + xi_x / xi_theta * (1 - sp.cos(xi_theta * t)),
    lambda: _exp_t()[1, 2],
    lhs_latex="y(t)",
)
_add(
    "(47)", "2.8", "θ(t) on the one-parameter subgroup exp(t ξ)",
    xi_theta * t,
    lambda: symbolic.rotation_angle(_exp_t()),
    lhs_latex=r"\theta(t)",
)

# ----------------------------------------------------------------------------- Section 2.9
_add(
    "(50)", "2.9", "T_gL_h as the Jacobian of the printed coordinates of h g",
    sp.ImmutableMatrix([
        [sp.Derivative(f, q) for q in _POSE]
        for f in (x * cos_beta - y * sin_beta + u, x * sin_beta + y * cos_beta + v, theta + beta)
    ]),
    _TgLh,
    lhs_latex=r"T_g L_h = \frac{\partial (h g)}{\partial g}",
)
_add(
    "(51)", "2.9", "the left-lifted action T_gL_h",
    _M([[cos_beta, -sin_beta, 0], [sin_beta, cos_beta, 0], [0, 0, 1]]),
    _TgLh,
    typographic_fixes=(FIX_THETA_BETA,),
    lhs_latex=r"T_g L_h",
)
_add(
    "(56)", "2.9", "(h g) g⁻¹ = h",
    H_PRINTED,
    lambda: _raw(_hg() * _g_inv()),
    lhs_latex=r"(h g) g^{-1}",
)
_G_DOT_PRINTED = _M([
    [-thetadot * sin_theta, -thetadot * cos_theta, xdot],
    [thetadot * cos_theta, -thetadot * sin_theta, ydot],
    [0, 0, 0],
])
_add(
    "(57)", "2.9", "d/dt(h g) = [(h g) g⁻¹] ġ, with ġ the derivative of the matrix g(t)",
    _mul(H_PRINTED, _G_DOT_PRINTED),
    _hg_matrix_velocity,
    lhs_latex=r"(\dot{hg}) = \left[(h g) g^{-1}\right] \dot{g}",
)
_add(
    "(58)", "2.9", "the product [(h g) g⁻¹] ġ multiplied out",
    _M([
        [-thetadot * cos_beta * sin_theta - thetadot * sin_beta * cos_theta,
         -thetadot * cos_beta * cos_theta + thetadot * sin_beta * sin_theta,
         -xdot * cos_beta - ydot * sin_beta],
        [-thetadot * sin_beta * sin_theta + thetadot * cos_beta * cos_theta,
         -thetadot * sin_beta * cos_theta - thetadot * cos_beta * sin_theta,
         xdot * sin_beta + ydot * cos_beta],
        [0, 0, 0],
    ]),
    _hg_matrix_velocity,
    typographic_fixes=(FIX_THETA_BETA,),
    error_kind="sign error",
    explanation=(
        "Entry (1,3) is the first row of h times the column (ẋ, ẏ, 0): ẋ cos β − ẏ sin β, "
        "not −ẋ cos β − ẏ sin β; the other entries are right."
    ),
    inconsistent_with=("(57)",),
    lhs_latex=r"\left[(h g) g^{-1}\right] \dot{g}",
)
_add(
    "(59)", "2.9", "d/dt(h g) simplified",
    _M([
        [-thetadot * sp.sin(theta - beta), -thetadot * sp.cos(theta - beta), -xdot * cos_beta - ydot * sin_beta],
        [thetadot * sp.cos(theta - beta), -thetadot * sp.sin(theta - beta), xdot * sin_beta + ydot * cos_beta],
        [0, 0, 1],
    ]),
    _hg_matrix_velocity,
    error_kind="sign error; wrong entry",
    explanation=(
        "The angles add: the rotation block is θ̇ times the derivative of R(θ+β), so θ − β "
        "must be θ + β; entry (1,3) must be ẋ cos β − ẏ sin β; and the derivative of the "
        "constant last row (0, 0, 1) is 0, not 1."
    ),
    inconsistent_with=("(57)", "(13)"),
    lhs_latex=r"(\dot{hg})",
)
_add(
    "(60)", "2.9", "x-component of the velocity of h g",
    -xdot * cos_beta - ydot * sin_beta,
    lambda: _hg_coordinate_velocity()[0],
    typographic_fixes=(r"$\cos\theta\beta$ read as $\cos\beta$",),
    error_kind="sign error",
    explanation=(
        "d/dt (x cos β − y sin β + u) = ẋ cos β − ẏ sin β: the sign of ẋ cos β is wrong "
        "(carried over from (58)); the paper's own matrix form (63) has it right."
    ),
    inconsistent_with=("(63)",),
    lhs_latex=r"(\dot{hg})_{\dot{x}}",
)
_add(
    "(61)", "2.9", "y-component of the velocity of h g",
    xdot * sin_beta + ydot * cos_beta,
    lambda: _hg_coordinate_velocity()[1],
    typographic_fixes=(r"$\sin\theta\beta$ read as $\sin\beta$",),
    lhs_latex=r"(\dot{hg})_{\dot{y}}",
)
_add(
    "(62)", "2.9", "θ-component of the velocity of h g",
    sp.Integer(1),
    lambda: _hg_coordinate_velocity()[2],
    error_kind="wrong entry",
    explanation=(
        "The angle of h g is θ + β, whose rate is θ̇; the printed 1 is the (3,3) entry of the "
        "Jacobian T_gL_h, not a velocity."
    ),
    inconsistent_with=("(63)",),
    lhs_latex=r"(\dot{hg})_{\dot{\theta}}",
)
_add(
    "(63)", "2.9", "the velocity of h g as T_gL_h ġ in matrix form",
    _mul(_M([[cos_beta, -sin_beta, 0], [sin_beta, cos_beta, 0], [0, 0, 1]]), _col(xdot, ydot, thetadot)),
    _hg_coordinate_velocity,
    lhs_latex=r"\begin{bmatrix} (\dot{hg})_{\dot x} \\ (\dot{hg})_{\dot y} \\ (\dot{hg})_{\dot\theta} \end{bmatrix}",
)
_add(
    "(64)", "2.9", "the claim (h g)˙ = T_gL_h ġ",
    sp.Eq(_sym(r"(\dot{hg})", 3, 1), sp.MatMul(_sym(r"T_g L_h"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\frac{d}{dt}\,(x, y, \theta)(h g)", _hg_coordinate_velocity(),
                   r"T_g L_h\, \dot g", _TgLh() * _g_dot_vector())],
    kind="claim",
)
_add(
    "(65)", "2.9", "the claim ξᵇ = T_gL_g⁻¹ ġ (body velocity)",
    sp.Eq(_sym(r"\xi", 3, 1), sp.MatMul(_sym(r"T_g L_{g^{-1}}"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\xi^b = (g^{-1}\dot g)^\vee", symbolic.body_velocity(_POSE, _RATES),
                   r"T_g L_{g^{-1}}\, \dot g", _TgLginv() * _g_dot_vector())],
    kind="claim",
    typographic_fixes=(r"$T_g L_{g-1}$ read as $T_g L_{g^{-1}}$",),
)
_add(
    "(66)", "2.9", "the claim (T_gL_g⁻¹)⁻¹ = T_eL_g",
    sp.Eq(sp.Inverse(_sym(r"T_g L_{g^{-1}}")), _sym(r"T_e L_g"), evaluate=False),
    lambda: [Claim(r"(T_g L_{g^{-1}})^{-1}", _raw(_TgLginv().inv()), r"T_e L_g", _TeLg())],
    kind="claim",
)
_add(
    "(70)", "2.9", "the claim (g h)˙ = ġ [g⁻¹(g h)] for matrices",
    sp.Eq(_sym(r"(\dot{gh})"), sp.MatMul(_sym(r"\dot{g}"), _sym(r"g^{-1}(g h)")), evaluate=False),
    lambda: [Claim(r"\frac{d}{dt}(g h)", _gh_matrix_velocity(),
                   r"\dot g\, [g^{-1}(g h)]", _raw(_g_dot_matrix() * _simp(_g_inv() * _gh())))],
    kind="claim",
)
_add(
    "(70′)", "2.9", "ġ [g⁻¹(g h)] multiplied out (the unnumbered display after (70))",
    _M([
        [-thetadot * sin_theta * cos_beta - thetadot * cos_theta * sin_beta,
         thetadot * sin_theta * sin_beta - thetadot * cos_theta * cos_beta,
         -u * thetadot * sin_theta - v * thetadot * cos_theta + xdot],
        [thetadot * cos_theta * cos_beta - thetadot * sin_theta * sin_beta,
         -thetadot * cos_theta * sin_beta - thetadot * sin_theta * cos_beta,
         u * thetadot * cos_theta - v * thetadot * sin_theta + ydot],
        [0, 0, 1],
    ]),
    _gh_matrix_velocity,
    error_kind="wrong entry",
    explanation=(
        "The last row of ġ h is (0, 0, 0)·h = 0: the printed (3,3) entry 1 is wrong; the "
        "other entries are right."
    ),
    inconsistent_with=("(70)",),
    lhs_latex=r"\dot g \left[g^{-1}(g h)\right]",
)
_add(
    "(73)", "2.9", "d/dt(g h) simplified",
    _M([
        [-thetadot * sp.sin(theta + beta), -thetadot * sp.cos(theta + beta),
         xdot - (u * sin_theta + v * cos_theta) * thetadot],
        [thetadot * sp.cos(theta + beta), -thetadot * sp.sin(theta + beta),
         ydot + (u * cos_theta - v * sin_theta) * thetadot],
        [0, 0, 1],
    ]),
    _gh_matrix_velocity,
    error_kind="wrong entry",
    explanation="The derivative of the constant last row (0, 0, 1) of g h is 0, not 1.",
    inconsistent_with=("(70)",),
    lhs_latex=r"(\dot{gh})",
)
_add(
    "(74)", "2.9", "x-component of the velocity of g h",
    xdot - (u * sin_theta + v * cos_theta) * thetadot,
    lambda: _gh_coordinate_velocity()[0],
    lhs_latex=r"(\dot{gh})_{\dot{x}}",
)
_add(
    "(75)", "2.9", "y-component of the velocity of g h",
    ydot + (u * cos_theta - v * sin_theta) * thetadot,
    lambda: _gh_coordinate_velocity()[1],
    typographic_fixes=(r"label $(g\dot{h})_{\dot y}$ read as $(\dot{gh})_{\dot y}$",),
    lhs_latex=r"(\dot{gh})_{\dot{y}}",
)
_add(
    "(76)", "2.9", "θ-component of the velocity of g h",
    sp.Integer(1),
    lambda: _gh_coordinate_velocity()[2],
    typographic_fixes=(r"label $(g\dot{h})_{\dot\theta}$ read as $(\dot{gh})_{\dot\theta}$",),
    error_kind="wrong entry",
    explanation=(
        "The angle of g h is θ + β, whose rate is θ̇; the printed 1 is the (3,3) entry of "
        "T_gR_h, not a velocity."
    ),
    inconsistent_with=("(82)",),
    lhs_latex=r"(\dot{gh})_{\dot{\theta}}",
)
_M77 = _M([
    [1, 0, xdot - (u * sin_theta - v * cos_theta) * thetadot],
    [0, 1, ydot - (u * cos_theta - v * sin_theta) * thetadot],
    [0, 0, 1],
])
_add(
    "(77)", "2.9", "the velocity of g h in matrix form",
    _mul(_M77, _col(xdot, ydot, thetadot)),
    _gh_coordinate_velocity,
    error_kind="wrong entry; sign error",
    explanation=(
        "The third column must hold the coefficients −(u sin θ + v cos θ) and "
        "u cos θ − v sin θ of θ̇, not the velocity components themselves (which makes the "
        "product quadratic in the rates); each entry also has a wrong sign (− v cos θ inside "
        "the first, −(u cos θ − v sin θ) in the second)."
    ),
    inconsistent_with=("(82)",),
    lhs_latex=r"\begin{bmatrix} (\dot{gh})_{\dot x} \\ (\dot{gh})_{\dot y} \\ (\dot{gh})_{\dot\theta} \end{bmatrix}",
)
_add(
    "(78)", "2.9", "the right-lifted action T_gR_h",
    _M([
        [1, 0, xdot - (u * sin_theta + v * cos_theta) * thetadot],
        [0, 1, ydot + (u * cos_theta - v * sin_theta) * thetadot],
        [0, 0, 1],
    ]),
    _TgRh,
    error_kind="wrong entry",
    explanation=(
        "The third column of the Jacobian d(g h)/dg is (−(u sin θ + v cos θ), "
        "u cos θ − v sin θ): the printed entries are the velocity components (74)-(75)."
    ),
    inconsistent_with=("(84)",),
    lhs_latex=r"T_g R_h",
)
_add(
    "(79)", "2.9", "the claim (g h)˙ = T_gR_h ġ",
    sp.Eq(_sym(r"(\dot{gh})", 3, 1), sp.MatMul(_sym(r"T_g R_h"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\frac{d}{dt}\,(x, y, \theta)(g h)", _gh_coordinate_velocity(),
                   r"T_g R_h\, \dot g", _TgRh() * _g_dot_vector())],
    kind="claim",
)
_add(
    "(80)", "2.9", "the claim ξˢ = T_gR_g⁻¹ ġ (spatial velocity; also eq. (85))",
    sp.Eq(_sym(r"\xi^s", 3, 1), sp.MatMul(_sym(r"T_g R_{g^{-1}}"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\xi^s = (\dot g g^{-1})^\vee", symbolic.spatial_velocity(_POSE, _RATES),
                   r"T_g R_{g^{-1}}\, \dot g", _TgRginv() * _g_dot_vector())],
    kind="claim",
    typographic_fixes=(r"$\tilde{\mathcal{S}}^S$ read as $\xi^s$",),
)
_add(
    "(81)", "2.9", "the claim (T_gR_g⁻¹)⁻¹ = T_eR_g (also eq. (86))",
    sp.Eq(sp.Inverse(_sym(r"T_g R_{g^{-1}}")), _sym(r"T_e R_g"), evaluate=False),
    lambda: [Claim(r"(T_g R_{g^{-1}})^{-1}", _raw(_TgRginv().inv()), r"T_e R_g", _TeRg())],
    kind="claim",
)

# ----------------------------------------------------------------------------- Section 2.10
_TGRH_PRINTED = _M([[1, 0, -(u * sin_theta + v * cos_theta)], [0, 1, u * cos_theta - v * sin_theta], [0, 0, 1]])
_add(
    "(82)", "2.10", "the velocity of g h by standard kinematics",
    _mul(_TGRH_PRINTED, _col(xdot, ydot, thetadot)),
    _gh_coordinate_velocity,
    lhs_latex=r"(\dot{gh})",
)
_add(
    "(83)", "2.10", "T_gR_h as the Jacobian of the printed coordinates of g h",
    sp.ImmutableMatrix([
        [sp.Derivative(f, q) for q in _POSE]
        for f in (x + u * cos_theta - v * sin_theta, y + u * sin_theta + v * cos_theta, theta + beta)
    ]),
    _TgRh,
    lhs_latex=r"T_g R_h = \frac{\partial (g h)}{\partial g}",
)
_add(
    "(84)", "2.10", "the right-lifted action T_gR_h",
    _TGRH_PRINTED,
    _TgRh,
    lhs_latex=r"T_g R_h",
)
_add(
    "(87)", "2.10", "the claim Ad_g = (T_gR_g⁻¹)(T_eL_g)",
    sp.Eq(_sym(r"\mathrm{Ad}_g"), sp.MatMul(_sym(r"T_g R_{g^{-1}}"), _sym(r"T_e L_g")), evaluate=False),
    lambda: [Claim(r"\mathrm{Ad}_g\ (\widehat{\mathrm{Ad}_g \xi} = g \hat\xi g^{-1})", _Ad(),
                   r"(T_g R_{g^{-1}})(T_e L_g)", _raw(_TgRginv() * _TeLg()))],
    kind="claim",
)
_add(
    "(88)", "2.10", "the claim Ad_g⁻¹ = (T_gL_g⁻¹)(T_eR_g)",
    sp.Eq(sp.Inverse(_sym(r"\mathrm{Ad}_g")), sp.MatMul(_sym(r"T_g L_{g^{-1}}"), _sym(r"T_e R_g")), evaluate=False),
    lambda: [Claim(r"\mathrm{Ad}_g^{-1} = \mathrm{Ad}_{g^{-1}}", _Ad_inv(),
                   r"(T_g L_{g^{-1}})(T_e R_g)", _raw(_TgLginv() * _TeRg()))],
    kind="claim",
)
_FIX_Z91 = r"garbled symbols $z_2^b$, $z_3^s$ read as $\xi_2^b$, $\xi_3^s$"
_FIX_Z93 = r"garbled symbols $\tilde\zeta_2^s$, $z_2^b$ read as $\xi_2^s$, $\xi_2^b$"
_add(
    "(91)", "2.10", "the body velocity from the spatial velocity, ξᵇ = g⁻¹ ξˢ g",
    _mul(
        _M([[cos_theta, sin_theta, x * cos_theta - y * sin_theta], [-sin_theta, cos_theta, x * sin_theta + cos_theta], [0, 0, 1]]),
        _col(*xi_s),
    ),
    lambda: symbolic.vee(_conj_body_from_spatial()),
    typographic_fixes=(_FIX_Z91,),
    error_kind="wrong entry",
    explanation=(
        "The third column of Ad_g^{-1} is (x sin θ − y cos θ, x cos θ + y sin θ): sin and "
        "cos are interchanged in entry (1,3), and entry (2,3) lost its y and has sin/cos "
        "swapped; Appendix C (A12) and eq. (98) have it right."
    ),
    inconsistent_with=("(A12)", "(98)"),
    lhs_latex=r"\begin{bmatrix} \xi_1^b \\ \xi_2^b \\ \xi_3^b \end{bmatrix}",
)
_add(
    "(93)", "2.10", "the spatial velocity from the body velocity, ξˢ = g ξᵇ g⁻¹",
    _mul(_M([[cos_theta, -sin_theta, y], [sin_theta, cos_theta, -x], [0, 0, 1]]), _col(*xi_b)),
    lambda: symbolic.vee(_conj_spatial_from_body()),
    typographic_fixes=(_FIX_Z93,),
    lhs_latex=r"\begin{bmatrix} \xi_1^s \\ \xi_2^s \\ \xi_3^s \end{bmatrix}",
)
_AD_PRINTED = _M([[cos_theta, -sin_theta, y], [sin_theta, cos_theta, -x], [0, 0, 1]])
_add(
    "(94)", "2.10", "the adjoint matrix Ad_g",
    _AD_PRINTED,
    _Ad,
    lhs_latex=r"\mathrm{Ad}_g",
)
_SHEAR_95 = _M([[1, 0, y], [0, 1, -x], [0, 0, 1]])
_ROT_95 = _M([[cos_theta, -sin_theta, 0], [sin_theta, cos_theta, 0], [0, 0, 1]])
_XI_COL = _col(xi_x, xi_y, xi_theta)
_add(
    "(95)", "2.10", "ξˢ = Ad_g ξ as the product of the two printed factors",
    _mul(_SHEAR_95, _ROT_95, _XI_COL),
    # the conjugation g hat(xi) g^-1 of (93), with xi for xi^b
    lambda: symbolic.vee(_conj_spatial_from_body()).xreplace(dict(zip(xi_b, (xi_x, xi_y, xi_theta)))),
    lhs_latex=r"\xi^s",
)
_add(
    "(95) factors", "2.10", "the factors of (95) are T_gR_g⁻¹ and T_eL_g (eq. (87))",
    sp.ImmutableMatrix.hstack(_SHEAR_95, _ROT_95),
    lambda: sp.Matrix.hstack(_TgRginv(), _TeLg()),
    blocks=("left factor", "right factor"),
    lhs_latex=r"\begin{bmatrix} T_g R_{g^{-1}} & T_e L_g \end{bmatrix}",
)
_add(
    "(95) braces", "2.10", "the labels printed on the braces of (95)",
    sp.Eq(_sym(r"T_e L_g"), sp.MatMul(sp.ImmutableMatrix(_SHEAR_95), sp.ImmutableMatrix(_ROT_95)), evaluate=False),
    lambda: [
        Claim(r"\overbrace{\textstyle\cdots}^{T_e L_g}\ \text{(both matrices)}", _raw(_SHEAR_95 * _ROT_95),
              r"T_e L_g", _TeLg()),
        Claim(r"\underbrace{\textstyle\cdots}_{\dot g}\ \text{(the rotation matrix)}", sp.Matrix(_ROT_95),
              r"\dot g = T_e L_g\, \xi", _TeLg() * sp.Matrix(_XI_COL)),
        Claim(r"\underbrace{\textstyle\cdots}_{T_g R_{g^{-1}}}\ \text{(the vector } \xi)", sp.Matrix(_XI_COL),
              r"T_g R_{g^{-1}}", _TgRginv()),
    ],
    kind="claim",
    printed_latex=(
        r"\xi^s = \overbrace{" + latex(_SHEAR_95) + r"\underbrace{" + latex(_ROT_95)
        + r"}_{\dot g}\underbrace{" + latex(_XI_COL) + r"}_{T_g R_{g^{-1}}}}^{T_e L_g}"
    ),
    typographic_fixes=(r"brace label $\mathcal{F}_g R_g-1$ read as $T_g R_{g^{-1}}$",),
    error_kind="wrong label",
    explanation=(
        "The labels are shifted: the shear [[1,0,y],[0,1,−x],[0,0,1]] is T_gR_{g^{-1}}, the "
        "rotation is T_eL_g, their product is Ad_g, and T_eL_g ξ (not the matrix) is ġ."
    ),
    inconsistent_with=("(95) factors", "(87)"),
)
_ROT_T_97 = _M([[cos_theta, sin_theta, 0], [-sin_theta, cos_theta, 0], [0, 0, 1]])
_SHEAR_97 = _M([[1, 0, -y], [0, 1, x], [0, 0, 1]])
_add(
    "(97)", "2.10", "ξ = Ad_g⁻¹ ξˢ as the product of the two printed factors",
    _mul(_ROT_T_97, _SHEAR_97, _col(*xi_s)),
    lambda: symbolic.vee(_conj_body_from_spatial()),
    typographic_fixes=(
        r"garbled brace labels ($T_g L_g-1$, $T_e R_g$, $\dot g$) read as $T_g L_{g^{-1}}$ "
        r"over the first factor and $T_e R_g$ under the second",
        r"$\tilde\zeta^S_x, \tilde\zeta^s_y, \tilde\zeta^s_\theta$ read as $\xi^s_1, \xi^s_2, \xi^s_3$",
    ),
    lhs_latex=r"\xi",
)
_add(
    "(97) factors", "2.10", "the factors of (97) are T_gL_g⁻¹ and T_eR_g (eq. (88))",
    sp.ImmutableMatrix.hstack(_ROT_T_97, _SHEAR_97),
    lambda: sp.Matrix.hstack(_TgLginv(), _TeRg()),
    blocks=("left factor", "right factor"),
    lhs_latex=r"\begin{bmatrix} T_g L_{g^{-1}} & T_e R_g \end{bmatrix}",
)
_add(
    "(98)", "2.10", "the inverse adjoint matrix Ad_g⁻¹",
    _M([[cos_theta, sin_theta, x * sin_theta - y * cos_theta], [-sin_theta, cos_theta, x * cos_theta + y * sin_theta], [0, 0, 1]]),
    _Ad_inv,
    typographic_fixes=(
        r"$x\sin\theta\theta$ read as $x\sin\theta$",
        r"$\tau_\theta^s$ read as $\xi_\theta^s$",
    ),
    lhs_latex=r"\mathrm{Ad}_g^{-1}",
)

#: The records this module registers, in order.
NUMBERS = ('(26)', '(35)', '(44)', '(45)', '(46)', '(47)', '(50)', '(51)', '(56)', '(57)', '(58)', '(59)', '(60)', '(61)', '(62)', '(63)', '(64)', '(65)', '(66)', '(70)', '(70′)', '(73)', '(74)', '(75)', '(76)', '(77)', '(78)', '(79)', '(80)', '(81)', '(82)', '(83)', '(84)', '(87)', '(88)', '(91)', '(93)', '(94)', '(95)', '(95) factors', '(95) braces', '(97)', '(97) factors', '(98)')
