r"""The paper's Sections 2.3-2.4 as data: the rotation matrix, the group SE(2), its actions.

Paper eqs. (10)-(25): the rotation matrix of SO(2), the homogeneous matrix of a pose, the
products ``h g`` and ``g h``, the inverse, the identity, and the action on points, each
transcribed as printed and paired with a derivation by :mod:`geomech.symbolic` (see
:mod:`geomech_book.paper` for the record type).

Example:
    >>> from geomech_book import errata
    >>> errata.check("(13)").matches
    True
"""

from __future__ import annotations

import sympy as sp

from geomech import symbolic  # noqa: F401
from geomech_book.paper.symbols import (x, y, theta, u, v, beta, x1, y1, p_bx, p_by,
                                        cos_theta, sin_theta, cos_beta, sin_beta)
from geomech_book.paper.transcribe import add as _add, column as _col, matrix as _M, product as _mul
from geomech_book.paper.derivations import (
    g as _g,
    homogeneous_pose as _homogeneous_pose,
    hg as _hg,
    gh as _gh,
    Unsimplified as _raw,
)

__all__ = ["NUMBERS", "H_PRINTED", "FIX_THETA_BETA"]

# ----------------------------------------------------------------------------- Section 2.3
_add(
    "(10)", "2.3", "the rotation matrix R(θ) of SO(2)",
    _M([[cos_theta, -sin_theta], [sin_theta, cos_theta]]),
    lambda: _homogeneous_pose(0, 0, theta)[:2, :2],
    lhs_latex=r"\mathcal{R}",
)

# ----------------------------------------------------------------------------- Section 2.4
_G_PRINTED = _M([[cos_theta, -sin_theta, x], [sin_theta, cos_theta, y], [0, 0, 1]])
#: The acting element h of paper eq. (11) as printed (used again in Section 2.9).
H_PRINTED = _M([[cos_beta, -sin_beta, u], [sin_beta, cos_beta, v], [0, 0, 1]])
#: The typographic fix of ``cos θβ`` (eqs. (11), (13), (59)).
FIX_THETA_BETA = r"$\cos\theta\beta$, $\sin\theta\beta$ read as $\cos\beta$, $\sin\beta$"
_FIX_THETA_SUM = (
    r"$\cos\theta(\theta+\beta)$, $\sin\theta(\theta+\beta)$ read as "
    r"$\cos(\theta+\beta)$, $\sin(\theta+\beta)$"
)

_add(
    "(11)", "2.4", "the homogeneous matrices g(x, y, θ) and h(u, v, β), side by side",
    sp.ImmutableMatrix.hstack(_G_PRINTED, H_PRINTED),
    lambda: sp.Matrix.hstack(_homogeneous_pose(x, y, theta), _homogeneous_pose(u, v, beta)),
    typographic_fixes=(FIX_THETA_BETA + " in h",),
    blocks=("g", "h"),
    lhs_latex=r"\begin{bmatrix} g & h \end{bmatrix}",
)
_add(
    "(13)", "2.4", "the left action h g",
    _M([
        [sp.cos(theta + beta), -sp.sin(theta + beta), x * cos_beta - y * sin_beta + u],
        [sp.sin(theta + beta), sp.cos(theta + beta), x * sin_beta + y * cos_beta + v],
        [0, 0, 1],
    ]),
    _hg,
    typographic_fixes=(_FIX_THETA_SUM, FIX_THETA_BETA),
    lhs_latex="h g",
)
_add(
    "(14)", "2.4", "the coordinates of h g",
    _M([[x * cos_beta - y * sin_beta + u, x * sin_beta + y * cos_beta + v, theta + beta]]),
    lambda: symbolic.pose_coordinates(_hg()).T,
    typographic_fixes=(FIX_THETA_BETA,),
)
_add(
    "(16)", "2.4", "the right action g h",
    _M([
        [sp.cos(theta + beta), -sp.sin(theta + beta), x + u * cos_theta - v * sin_theta],
        [sp.sin(theta + beta), sp.cos(theta + beta), y + u * sin_theta + v * cos_theta],
        [0, 0, 1],
    ]),
    _gh,
    typographic_fixes=(_FIX_THETA_SUM,),
    lhs_latex="g h",
)
_add(
    "(17)", "2.4", "the coordinates of g h",
    _M([[x + u * cos_theta - v * sin_theta, y + u * sin_theta + v * cos_theta, theta + beta]]),
    lambda: symbolic.pose_coordinates(_gh()).T,
)
_VARNOTHING = sp.Symbol(r"\varnothing")
_add(
    "(18)", "2.4", "a body point mapped to world coordinates (a garbled first form of (19))",
    # as printed: g times a 3x2 array with a stray empty-set entry (the left side, rows of 2, 3
    # and 1 entries, is no matrix at all and is not transcribed)
    _mul(_G_PRINTED, _M([[_VARNOTHING, p_bx], [0, p_by], [0, 1]])),
    lambda: _raw(sp.Matrix([*(_g() * symbolic.se2_matrix(p_bx, p_by, 0))[:2, 2], 1])),
    error_kind="garbled",
    explanation=(
        "As printed, (18) is not a matrix equation: its left side has rows of 2, 3 and 1 entries, "
        "and g multiplies a 3×2 array with an empty-set entry ∅, giving a 3×2 result where the "
        "homogeneous point is a column. Eq. (19), printed just after it, is the intended statement."
    ),
    inconsistent_with=("(19)",),
    lhs_latex=r"\begin{bmatrix} p_x \\ p_y \\ 1 \end{bmatrix}",
)
_add(
    "(19)", "2.4", "a body point mapped to world coordinates (direct kinematics)",
    _mul(_G_PRINTED, _col(p_bx, p_by, 1)),
    # the point as a frame at p^b with no rotation, composed with g: its origin, in the world
    lambda: _raw(sp.Matrix([*(_g() * symbolic.se2_matrix(p_bx, p_by, 0))[:2, 2], 1])),
    lhs_latex=r"\begin{bmatrix} p_x \\ p_y \\ 1 \end{bmatrix}",
)
_add(
    "(20)", "2.4", "the inverse g⁻¹ (right factor)",
    _M([
        [cos_theta, sin_theta, -x1 * cos_theta - y1 * sin_theta],
        [-sin_theta, cos_theta, x1 * sin_theta - y1 * cos_theta],
        [0, 0, 1],
    ]),
    lambda: symbolic.inverse(symbolic.se2_matrix(x1, y1, theta)),
    lhs_latex="g^{-1}",
)
_add(
    "(21)", "2.4", "g ∘ g⁻¹ is the unit element",
    _M(sp.eye(3)),
    lambda: _raw(symbolic.se2_matrix(x1, y1, theta) * symbolic.inverse(symbolic.se2_matrix(x1, y1, theta))),
    lhs_latex=r"g \circ g^{-1}",
)

#: The records this module registers, in order.
NUMBERS = ('(10)', '(11)', '(13)', '(14)', '(16)', '(17)', '(18)', '(19)', '(20)', '(21)')
