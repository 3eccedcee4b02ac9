r"""The paper's Appendices A-C as data: the Lie algebra, the exponential map, conjugation.

Paper eqs. (A2)-(A16): the generators of se(2) (Appendix A), the exponential map by its
series (Appendix B), and the body and spatial velocities by conjugation with ``g`` (Appendix
C), each transcribed as printed and paired with a derivation by :mod:`geomech.symbolic`.

Example:
    >>> from geomech_book import errata
    >>> errata.check("(A16)").matches
    False
"""

from __future__ import annotations

import sympy as sp

from geomech import symbolic  # noqa: F401
from geomech_book.paper.symbols import (
    x,
    y,
    t,
    xi_x,
    xi_y,
    xi_theta,
    xi_s,
    xi_b,
    delta_x,
    delta_y,
    delta_theta,
    cos_theta,
    sin_theta,
)
from geomech_book.paper.transcribe import add as _add, matrix as _M
from geomech_book.paper.derivations import (
    g as _g,
    g_inv as _g_inv,
    conj_body_from_spatial as _conj_body_from_spatial,
    conj_spatial_from_body as _conj_spatial_from_body,
    exp_t as _exp_t,
    exp_series_coefficients as _exp_series_coefficients,
    first_order_rates_at_identity as _first_order_rates_at_identity,
    Unsimplified as _raw,
)

__all__ = ["NUMBERS"]

# ----------------------------------------------------------------------------- Appendix A
_E_X = _M([[0, 0, 1], [0, 0, 0], [0, 0, 0]])
_E_Y = _M([[0, 0, 0], [0, 0, 1], [0, 0, 0]])
_E_TH = _M([[0, -1, 0], [1, 0, 0], [0, 0, 0]])
_add(
    "(A2)", "A", "the first-order Taylor terms of g_δ at the identity",
    sp.MatAdd(
        sp.ImmutableMatrix(sp.eye(3)),
        sp.MatMul(delta_x, _E_X, evaluate=False),
        sp.MatMul(delta_y, _E_Y, evaluate=False),
        sp.MatMul(delta_theta, _E_TH, evaluate=False),
        evaluate=False,
    ),
    lambda: sp.eye(3) + _first_order_rates_at_identity((delta_x, delta_y, delta_theta)),
    lhs_latex=r"g_\delta",
)
_add(
    "(A6)", "A", "the Lie algebra element ξ (the matrix of a twist)",
    _M([[0, -xi_theta, xi_x], [xi_theta, 0, xi_y], [0, 0, 0]]),
    lambda: _first_order_rates_at_identity((xi_x, xi_y, xi_theta)),
    lhs_latex=r"\xi",
)

# ----------------------------------------------------------------------------- Appendix B
_add(
    "(A7) powers", "B", "the rotation blocks of the powers ξ̂ᵏ, k = 1…6, in the series (A7)",
    sp.ImmutableMatrix.hstack(
        _M([[0, -xi_theta], [xi_theta, 0]]),
        _M([[-xi_theta**2, 0], [0, -xi_theta**2]]),
        _M([[0, xi_theta**3], [-xi_theta**3, 0]]),
        _M([[xi_theta**4, 0], [0, xi_theta**4]]),
        _M([[0, -xi_theta**5], [xi_theta**5, 0]]),
        _M([[-xi_theta**6, 0], [0, -xi_theta**6]]),
    ),
    lambda: sp.Matrix.hstack(*[(symbolic.hat((xi_x, xi_y, xi_theta)) ** k)[:2, :2] for k in range(1, 7)]),
    blocks=tuple(f"k = {k}" for k in range(1, 7)),
    typographic_fixes=(
        r"the translation columns of the terms $k \ge 2$ of (A7) are garbled beyond reading "
        r"(entries of $\hat\xi^{k-1}$ and $(\xi_x, \xi_y)$ interleaved) and are not transcribed",
        r"$\exp\theta(t\hat{\tilde\zeta})$ read as $\exp(t\hat\xi)$",
    ),
    lhs_latex=r"\left[(\hat\xi^k)_{1:2,1:2}\right]_{k=1}^{6}",
)
_add(
    "(A7) powers of t", "B", "the factor of ξ̂ᵏ/k! in each term of the series (A7)",
    _M([[1, t, t, t, t, t, t]]),
    lambda: sp.Matrix([[c * sp.factorial(k) for k, c in enumerate(_exp_series_coefficients(6))]]),
    error_kind="wrong exponent",
    explanation=(
        "The k-th term of exp(ξ̂ t) is ξ̂^k t^k/k!: every term of (A7) is multiplied by t "
        "instead of t^k (eq. (44) prints t^k correctly)."
    ),
    inconsistent_with=("(44)",),
    lhs_latex=r"\left[k!\, c_k\right]_{k=0}^{6}",
)
_add(
    "(A8)", "B", "g(t) = exp(t ξ̂) in closed form",
    _M([
        [sp.cos(xi_theta * t), sp.sin(xi_theta * t),
         (sp.cos(xi_theta * t) - 1) * xi_y / xi_theta + xi_x / xi_theta * sp.sin(xi_theta * t)],
        [sp.sin(xi_theta * t), sp.cos(xi_theta * t),
         sp.sin(xi_theta * t) * xi_y / xi_theta + xi_x / xi_theta * (1 - sp.cos(xi_theta * t))],
        [0, 0, 0],
    ]),
    _exp_t,
    typographic_fixes=(r"$\frac{\xi_x/\xi}{\xi_\theta}$ read as $\frac{\xi_x}{\xi_\theta}$",),
    error_kind="sign error; wrong entry",
    explanation=(
        "The rotation block must be R(ξ_θ t), with −sin ξ_θ t in entry (1,2); and the last "
        "row of a homogeneous matrix is (0, 0, 1), not (0, 0, 0). The translation column "
        "(eqs. (45)-(46)) is right."
    ),
    inconsistent_with=("(45)", "(46)", "(10)"),
    lhs_latex="g(t)",
)

# ----------------------------------------------------------------------------- Appendix C
_G_PRINTED_C = _M([[cos_theta, -sin_theta, x], [-sin_theta, cos_theta, y], [0, 0, 1]])  # (2,1) printed as -sin
_G_INV_PRINTED_C = _M([[cos_theta, sin_theta, -x * cos_theta - y * sin_theta], [-sin_theta, cos_theta, x * sin_theta - cos_theta], [0, 0, 1]])
_XIS_HAT_PRINTED = _M([[0, -xi_s[2], xi_s[0]], [xi_s[2], 0, xi_s[1]], [0, 0, 0]])
_XIB_HAT_PRINTED = _M([[0, -xi_b[2], xi_b[0]], [xi_b[2], 0, xi_b[1]], [0, 0, 0]])
_FIX_ZC = r"garbled $z_3^s$ and $\tilde\xi$ read as $\xi_3^s$ and $\xi$"
_FIX_TT = r"$x\sin\theta\theta$ read as $x\sin\theta$"

_add(
    "(A9)", "C", "the three factors of ξᵇ = g⁻¹ ξ̂ˢ g, side by side",
    sp.ImmutableMatrix.hstack(_G_INV_PRINTED_C, _XIS_HAT_PRINTED, _G_PRINTED_C),
    lambda: sp.Matrix.hstack(_g_inv(), symbolic.hat(xi_s), _g()),
    blocks=("g⁻¹", "ξ̂ˢ", "g"),
    typographic_fixes=(_FIX_ZC,),
    error_kind="sign error; missing term",
    explanation=(
        "In g (third factor) entry (2,1) must be +sin θ (the next line (A10) multiplies with "
        "the correct g); in g^{-1} entry (2,3) must be x sin θ − y cos θ: the y is missing."
    ),
    inconsistent_with=("(11)", "(20)"),
    lhs_latex=r"\begin{bmatrix} g^{-1} & \hat\xi^s & g \end{bmatrix}",
)
_add(
    "(A10)", "C", "g⁻¹ and the product ξ̂ˢ g, side by side",
    sp.ImmutableMatrix.hstack(
        _G_INV_PRINTED_C,
        _M([
            [-xi_s[2] * sin_theta, -xi_s[2] * cos_theta, -xi_s[2] * y + xi_s[0]],
            [xi_s[2] * cos_theta, -xi_s[2] * sin_theta, xi_s[2] * x + xi_s[1]],
            [0, 0, 0],
        ]),
    ),
    lambda: _raw(sp.Matrix.hstack(_g_inv(), symbolic.hat(xi_s) * _g())),
    blocks=("g⁻¹", "ξ̂ˢ g"),
    typographic_fixes=(_FIX_TT, _FIX_ZC, r"$\xi^s$ in entry (2,3) read as $\xi_2^s$"),
    error_kind="missing term",
    explanation=(
        "Entry (2,3) of g^{-1} must be x sin θ − y cos θ (the y is missing, as in (A9)); the "
        "product ξ̂^s g is right."
    ),
    inconsistent_with=("(20)",),
    lhs_latex=r"\begin{bmatrix} g^{-1} & \hat\xi^s g \end{bmatrix}",
)
_add(
    "(A11)", "C", "the entries A_ij of g⁻¹ ξ̂ˢ g",
    _M([
        [-xi_s[2] * cos_theta * sin_theta + xi_s[2] * sin_theta * cos_theta,
         -xi_s[2] * cos_theta**2 - xi_s[2] * sin_theta**2,
         xi_s[0] * cos_theta + xi_s[1] * sin_theta + xi_s[2] * (-y * cos_theta + x * sin_theta)],
        [xi_s[2] * sin_theta**2 + xi_s[2] * cos_theta**2,
         xi_s[2] * sin_theta * cos_theta - xi_s[2] * cos_theta * sin_theta,
         -xi_s[0] * sin_theta + xi_s[1] * cos_theta + xi_s[2] * (y * sin_theta + x * cos_theta)],
        [0, 0, 0],
    ]),
    _conj_body_from_spatial,
    typographic_fixes=(r"$\tilde\xi_3^s$, $\zeta_3^s$ read as $\xi_3^s$",),
    lhs_latex=r"\left[A_{ij}\right]",
)
_add(
    "(A12)", "C", "ξ̂ᵇ = g⁻¹ ξ̂ˢ g simplified",
    _M([
        [0, -xi_s[2], xi_s[0] * cos_theta + xi_s[1] * sin_theta + xi_s[2] * (x * sin_theta - y * cos_theta)],
        [xi_s[2], 0, -xi_s[0] * sin_theta + xi_s[1] * cos_theta + xi_s[2] * (x * cos_theta + y * sin_theta)],
        [0, 0, 0],
    ]),
    _conj_body_from_spatial,
    lhs_latex=r"\hat\xi^b",
)
_add(
    "(A13)", "C", "the three factors of ξˢ = g ξ̂ᵇ g⁻¹, side by side",
    sp.ImmutableMatrix.hstack(_G_PRINTED_C, _XIB_HAT_PRINTED, _G_INV_PRINTED_C),
    lambda: sp.Matrix.hstack(_g(), symbolic.hat(xi_b), _g_inv()),
    blocks=("g", "ξ̂ᵇ", "g⁻¹"),
    typographic_fixes=(_FIX_TT, r"$\tilde\xi^b_i$ read as $\xi^b_i$"),
    error_kind="sign error; missing term",
    explanation=(
        "As in (A9): entry (2,1) of g must be +sin θ and entry (2,3) of g^{-1} must be "
        "x sin θ − y cos θ (the y is missing)."
    ),
    inconsistent_with=("(11)", "(20)"),
    lhs_latex=r"\begin{bmatrix} g & \hat\xi^b & g^{-1} \end{bmatrix}",
)
_add(
    "(A14)", "C", "g and the product ξ̂ᵇ g⁻¹, side by side",
    sp.ImmutableMatrix.hstack(
        _G_PRINTED_C,
        _M([
            [-xi_b[2] * sin_theta, -xi_b[2] * cos_theta, -xi_b[2] * (x * sin_theta - y * cos_theta) + xi_b[0]],
            [xi_b[2] * cos_theta, -xi_b[2] * sin_theta, xi_b[2] * (-x * cos_theta - y * sin_theta) + xi_b[1]],
            [0, 0, 0],
        ]),
    ),
    lambda: _raw(sp.Matrix.hstack(_g(), symbolic.hat(xi_b) * _g_inv())),
    blocks=("g", "ξ̂ᵇ g⁻¹"),
    error_kind="sign error",
    explanation=(
        "Entry (2,1) of g must be +sin θ; in ξ̂^b g^{-1} entries (1,1) and (2,2) must be "
        "+ξ_3^b sin θ: they were computed with R(θ) in place of R(θ)^T = R(−θ)."
    ),
    inconsistent_with=("(11)",),
    lhs_latex=r"\begin{bmatrix} g & \hat\xi^b g^{-1} \end{bmatrix}",
)
_add(
    "(A15)", "C", "the entries B_ij of g ξ̂ᵇ g⁻¹",
    _M([
        [xi_b[2] * cos_theta * sin_theta - xi_b[2] * sin_theta * cos_theta,
         -xi_b[2] * cos_theta**2 - xi_b[2] * sin_theta**2,
         -xi_b[2] * (x * sin_theta * cos_theta - y * cos_theta**2) + xi_b[0] * cos_theta
         + xi_b[2] * (x * cos_theta * sin_theta + y * sin_theta**2) - xi_b[1] * sin_theta],
        [xi_b[2] * sin_theta**2 + xi_b[2] * cos_theta**2,
         -xi_b[2] * sin_theta * cos_theta + xi_b[2] * cos_theta * sin_theta,
         -xi_b[2] * (x * sin_theta**2 - y * sin_theta * cos_theta) + xi_b[0] * sin_theta
         + xi_b[2] * (-x * cos_theta**2 + y * cos_theta * sin_theta) - xi_b[1] * cos_theta],
        [0, 0, 0],
    ]),
    _conj_spatial_from_body,
    typographic_fixes=(r"$\mathrm{y}\theta\sin^2\theta$, $\mathrm{y}\theta\cos\theta\sin\theta$ read as "
                       r"$y\sin^2\theta$, $y\cos\theta\sin\theta$",),
    error_kind="sign error",
    explanation=(
        "B_23 must be ξ_1^b sin θ + ξ_2^b cos θ − x ξ_3^b: the printed −ξ_2^b cos θ has the "
        "wrong sign and the two ξ_3^b y sin θ cos θ terms add instead of cancelling."
    ),
    inconsistent_with=("(94)", "(93)"),
    lhs_latex=r"\left[B_{ij}\right]",
)
_add(
    "(A16)", "C", "ξ̂ˢ = g ξ̂ᵇ g⁻¹ simplified",
    _M([
        [0, -xi_b[2], xi_b[0] * cos_theta - xi_b[1] * cos_theta + y * xi_b[2]],
        [xi_b[2], 0, xi_b[0] * sin_theta + xi_b[1] * cos_theta - x * xi_b[2]],
        [0, 0, 0],
    ]),
    _conj_spatial_from_body,
    error_kind="wrong entry",
    explanation=(
        "Entry (1,3) must be ξ_1^b cos θ − ξ_2^b sin θ + y ξ_3^b: cos θ is printed where "
        "sin θ belongs; entry (2,3) is right (and disagrees with the printed B_23)."
    ),
    inconsistent_with=("(94)", "(93)"),
    lhs_latex=r"\hat\xi^s",
)

#: The records this module registers, in order.
NUMBERS = ('(A2)', '(A6)', '(A7) powers', '(A7) powers of t', '(A8)', '(A9)', '(A10)', '(A11)', '(A12)', '(A13)', '(A14)', '(A15)', '(A16)')
