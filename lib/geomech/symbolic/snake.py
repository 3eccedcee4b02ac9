r"""Symbolic (sympy) derivation of the three-link kinematic snake, paper Section 3 / Appendix D.

Everything is *derived* from the chain of relative poses with :mod:`geomech.symbolic`
(matrix products, the adjoint by conjugation), by the same steps as the numeric
:class:`geomech.locomotion.snake.KinematicSnake` — nothing is typed in from the paper. The paper's printed
equations are transcribed separately in :func:`printed_equations` and compared with the
derivation.

Symbols: ``L`` (link length, positive), ``alpha1``, ``alpha2`` (joint angles), the body
pose ``x, y, theta`` of ``g_2`` (paper eq. (100)), the body velocity ``xi_x, xi_y, xi_theta``
and the joint rates ``alphadot1, alphadot2``. Conventions are those of
:mod:`geomech.locomotion.snake`: link 1 at the front, ``f_1 = h_2 R(alpha1)`` (eq. (A18)),
``h_3 = f_2 R(-alpha2)`` (eq. (A25)).

Example:
    >>> from geomech.symbolic import snake as snake_symbolic
    >>> snake_symbolic.body_jacobians()["g1"][1, :]                    # paper eq. (115), second row
    Matrix([[-sin(alpha_1), cos(alpha_1), L*(cos(alpha_1) + 1)/2, L/2, 0]])
"""

from __future__ import annotations

import functools
import random

import sympy as sp

from geomech import symbolic

__all__ = [
    "L",
    "alpha1",
    "alpha2",
    "x",
    "y",
    "theta",
    "xi_x",
    "xi_y",
    "xi_theta",
    "alphadot1",
    "alphadot2",
    "velocity_vector",
    "relative_joint",
    "frames",
    "frame_jacobians",
    "body_jacobians",
    "body_jacobians_by_differentiation",
    "pfaffian",
    "constraint_determinant",
    "paper_D",
    "determinant_factorization",
    "connection_parts",
    "connection",
    "printed_equations",
    "transcriptions",
]

#: The length ``L`` of each link (paper Section 3.1).
L = sp.Symbol("L", positive=True)
#: The joint angles ``alpha_1`` (front joint, link 1 relative to link 2) and ``alpha_2``
#: (rear joint, link 2 relative to link 3), the shape of paper eq. (99).
alpha1, alpha2 = sp.symbols("alpha_1 alpha_2", real=True)
#: The world pose ``(x, y, theta)`` of the body link ``g_2`` (paper eq. (100)).
x, y, theta = sp.symbols("x y theta", real=True)
#: The body velocity ``xi = (xi_x, xi_y, xi_theta)`` of ``g_2``.
xi_x, xi_y, xi_theta = sp.symbols("xi_x xi_y xi_theta", real=True)
#: The joint rates ``alpha_dot_1``, ``alpha_dot_2``.
alphadot1, alphadot2 = sp.symbols("alphadot_1 alphadot_2", real=True)


def velocity_vector() -> sp.Matrix:
    """The column ``[xi_x, xi_y, xi_theta, alphadot_1, alphadot_2]`` the Jacobians act on."""
    return sp.Matrix([xi_x, xi_y, xi_theta, alphadot1, alphadot2])


def _T(a) -> sp.Matrix:
    return symbolic.se2_matrix(a, 0, 0)


def _R(a) -> sp.Matrix:
    return symbolic.se2_matrix(0, 0, a)


def _simp(m):
    if isinstance(m, sp.MatrixBase):
        return m.applyfunc(lambda e: sp.simplify(sp.trigsimp(sp.expand_trig(e))))
    return sp.simplify(sp.trigsimp(sp.expand_trig(m)))


def relative_joint(i: int) -> sp.Matrix:
    r"""``K_i = T(L/2) R(alpha_i) T(L/2)``, with ``g_i = g_{i+1} K_i`` (joint ``i`` = 1 or 2).

    ``K_1 = h2_g2 f1_h2 g1_f1`` (eqs. (101), (A18), (A21)); ``K_2^-1 = f2_g2 h3_f2 g3_h3``
    (eqs. (105), (A25), (A27)).
    """
    if i not in (1, 2):
        raise ValueError(f"relative_joint: argument 'i' must be 1 or 2, got {i!r}")
    a = alpha1 if i == 1 else alpha2
    return symbolic.compose(symbolic.compose(_T(L / 2), _R(a)), _T(L / 2))


@functools.lru_cache(maxsize=None)
def _frames(world: bool) -> dict:
    g2 = symbolic.se2_matrix(x, y, theta) if world else sp.eye(3)
    out = {}
    h2 = symbolic.compose(g2, _T(L / 2))  # (101)-(102)
    f1 = symbolic.compose(h2, _R(alpha1))  # (A17)-(A20)
    g1 = symbolic.compose(f1, _T(L / 2))  # (A21)-(A22)
    h1 = symbolic.compose(g1, _T(L / 2))  # (A23)-(A24), (103)-(104)
    f2 = symbolic.compose(g2, _T(-L / 2))  # (105)
    h3 = symbolic.compose(f2, _R(-alpha2))  # (A25)-(A26)
    g3 = symbolic.compose(h3, _T(-L / 2))  # (A27)-(A28)
    f3 = symbolic.compose(g3, _T(-L / 2))  # (A29)-(A30), (106)-(107)
    for name, m in (("h1", h1), ("g1", g1), ("f1", f1), ("h2", h2), ("g2", g2), ("f2", f2),
                    ("h3", h3), ("g3", g3), ("f3", f3)):
        out[name] = m
    return out


def frames(world: bool = True) -> dict:
    r"""The homogeneous matrices of all nine frames ``h_i, g_i, f_i`` (paper eqs. (100)-(107), (A17)-(A30)).

    Args:
        world: if True (default) ``g_2`` is the pose ``(x, y, theta)`` of eq. (100);
            otherwise ``g_2 = e`` and the frames are relative to the body frame.

    Returns:
        dict ``name -> 3x3 sympy Matrix``, front to rear.
    """
    return dict(_frames(bool(world)))


def _Adinv(k: sp.Matrix) -> sp.Matrix:
    """``Ad_{k^-1}``, the inverse adjoint, derived by conjugation (paper eqs. (88), (90))."""
    return symbolic.adjoint(symbolic.inverse(k))


@functools.lru_cache(maxsize=None)
def _jacobians() -> dict:
    J = {}
    J["g2"] = sp.Matrix.hstack(sp.eye(3), sp.zeros(3, 2))  # (108)
    # front: g1 = g2 K1 ; xi_1 = Ad_{K1^-1} xi_2 + Ad_{T(-L/2)} e3 alphadot1
    K1 = relative_joint(1)
    col = sp.zeros(3, 5)
    col[:, 3] = _Adinv(_T(L / 2)) * sp.Matrix([0, 0, 1])
    J["g1"] = _simp(_Adinv(K1) * J["g2"] + col)
    # rear: g3 = g2 K2^-1 ; xi_3 = Ad_{K2} xi_2 + Ad_{T(L/2)} (-e3) alphadot2
    K2 = relative_joint(2)
    col = sp.zeros(3, 5)
    col[:, 4] = _Adinv(_T(-L / 2)) * sp.Matrix([0, 0, -1])
    J["g3"] = _simp(_Adinv(symbolic.inverse(K2)) * J["g2"] + col)
    # the link ends: h_i = g_i T(L/2), f_i = g_i T(-L/2)
    out = {}
    for i in (1, 2, 3):
        out[f"h{i}"] = _simp(_Adinv(_T(L / 2)) * J[f"g{i}"])
        out[f"g{i}"] = J[f"g{i}"]
        out[f"f{i}"] = _simp(_Adinv(_T(-L / 2)) * J[f"g{i}"])
    return out


def frame_jacobians() -> dict:
    r"""Body-velocity Jacobians of all nine frames: ``xi_frame = J @ [xi; alpha_dot]`` (3x5 each).

    Derived by propagation from ``J_g2 = [I 0]`` (eq. (108)) with the inverse adjoint of
    each relative transform, adding the joint rate where the chain crosses a joint (paper
    eqs. (109)-(117), (A31)-(A40)).
    """
    return dict(_jacobians())


def body_jacobians() -> dict:
    """``{"g1": J_g1, "g2": J_g2, "g3": J_g3}``, paper eqs. (115)-(117) (3x5 sympy matrices)."""
    J = _jacobians()
    return {k: J[k] for k in ("g1", "g2", "g3")}


@functools.lru_cache(maxsize=None)
def _jacobians_by_differentiation() -> dict:
    q = (x, y, theta, alpha1, alpha2)
    # world velocity of g2 from its body velocity: (x_dot, y_dot) = R(theta) (xi_x, xi_y)
    qdot = (
        sp.cos(theta) * xi_x - sp.sin(theta) * xi_y,
        sp.sin(theta) * xi_x + sp.cos(theta) * xi_y,
        xi_theta,
        alphadot1,
        alphadot2,
    )
    v = velocity_vector()
    out = {}
    for name in ("g1", "g2", "g3"):
        G = _frames(True)[name]
        Gdot = sum((G.diff(qk) * qdk for qk, qdk in zip(q, qdot)), sp.zeros(3, 3))
        # g^-1 g_dot = [[R^T R_dot, R^T p_dot], [0, 0]] (the inverse of g = (R, p) is (R^T, -R^T p))
        Rt = G[:2, :2].T
        w = (Rt * Gdot[:2, :2])[1, 0]
        vxy = Rt * Gdot[:2, 2]
        xi = sp.Matrix([vxy[0], vxy[1], w])
        out[name] = xi.jacobian(v).applyfunc(lambda e: sp.simplify(sp.expand(sp.expand_trig(e))))
    return out


def body_jacobians_by_differentiation() -> dict:
    r"""The same Jacobians by a different route: ``vee(g_i^-1 d g_i/dt)`` (paper eq. (37)).

    Differentiates the world frames of :func:`frames` with respect to
    ``(x, y, theta, alpha1, alpha2)`` along ``(x_dot, y_dot, theta_dot) = T_e L_{g_2} xi``
    and reads off the coefficients of ``[xi; alpha_dot]``. Must equal :func:`body_jacobians`.
    """
    return dict(_jacobians_by_differentiation())


def pfaffian() -> sp.Matrix:
    """The 3x5 Pfaffian constraint matrix: the ``y`` rows of ``J_g1, J_g2, J_g3`` (paper eq. (118))."""
    J = body_jacobians()
    return sp.Matrix.vstack(J["g1"][1, :], J["g2"][1, :], J["g3"][1, :])


@functools.lru_cache(maxsize=None)
def _det() -> sp.Expr:
    om = pfaffian()
    return sp.factor(sp.simplify(sp.expand_trig(om[:, :3].det())))


def constraint_determinant() -> sp.Expr:
    r"""``det(omega_xi)`` of the constraints on ``xi``: equals ``(L/2) D`` with the paper's ``D`` (eq. (120))."""
    return _det()


def paper_D() -> sp.Expr:
    """The paper's printed ``D = sin a1 - sin a2 + sin(a1 - a2)`` (eq. (120)), for comparison."""
    return sp.sin(alpha1) - sp.sin(alpha2) + sp.sin(alpha1 - alpha2)


def determinant_factorization() -> sp.Expr:
    r"""``2 L sin((a1 - a2)/2) cos(a1/2) cos(a2/2)``, equal to :func:`constraint_determinant`.

    So for ``|alpha_i| < pi`` the singular set ``D = 0`` is exactly the diagonal ``a1 = a2``,
    the shapes on a circular arc, whose three wheel axles meet at the arc's centre (all
    parallel for the straight snake).
    """
    return 2 * L * sp.sin((alpha1 - alpha2) / 2) * sp.cos(alpha1 / 2) * sp.cos(alpha2 / 2)


@functools.lru_cache(maxsize=None)
def _connection_parts():
    om = pfaffian()
    om_xi, om_a = om[:, :3], om[:, 3:]
    num = _simp(-om_xi.adjugate() * om_a)
    return num, constraint_determinant()


def connection_parts() -> tuple:
    r"""``(numerator, det)`` with ``A = numerator / det``: Cramer's rule on eq. (118)."""
    return _connection_parts()


@functools.lru_cache(maxsize=None)
def _connection() -> sp.Matrix:
    num, det = _connection_parts()
    return (num / det).applyfunc(lambda e: sp.factor(sp.simplify(e)))


def connection() -> sp.Matrix:
    r"""The local connection ``A(alpha)`` (3x2) with ``xi = A alpha_dot``: ``-omega_xi^-1 omega_alpha`` (eq. (119))."""
    return _connection()


# ---------------------------------------------------------------------- printed forms
def _M(rows) -> sp.Matrix:
    return sp.Matrix(rows)


def _is_zero(expr, free) -> bool:
    """Exact zero test: symbolic simplification, then (if inconclusive) random evaluation."""
    if isinstance(expr, sp.MatrixBase):
        return all(_is_zero(e, free) for e in expr)
    e = sp.expand(sp.expand_trig(expr))
    if e == 0:
        return True
    syms = sorted(e.free_symbols, key=str)
    rng = random.Random(12345)
    for _ in range(6):
        vals = {s: rng.uniform(-1.3, 1.3) if s != L else rng.uniform(0.5, 2.0) for s in syms}
        if abs(complex(e.evalf(subs=vals))) > 1e-10:
            return False
    # numerically zero: confirm symbolically
    return sp.simplify(sp.trigsimp(e)) == 0


def _compare(printed, derived) -> bool:
    if isinstance(printed, sp.MatrixBase) != isinstance(derived, sp.MatrixBase):
        return False
    if isinstance(printed, sp.MatrixBase) and printed.shape != derived.shape:
        return False
    return _is_zero(printed - derived, None)


class _Deferred:
    """``d[key]`` of a dict computed by ``make()`` on first use (the derivations are slow)."""

    def __init__(self, make):
        self._make = make

    def __getitem__(self, key):
        return self._make()[key]


@functools.lru_cache(maxsize=None)
def transcriptions() -> tuple:
    """The printed equations of :func:`printed_equations`, without derivations or comparisons.

    Each record has the keys of :func:`printed_equations` but ``literal_match`` and
    ``match``, and its ``derived`` is a zero-argument callable (the derivation runs when
    called). Transcribing is quick; deriving and comparing take seconds, which
    :mod:`geomech_book.paper.snake` defers until a record is checked.
    """
    c1, s1, c2, s2 = sp.cos(alpha1), sp.sin(alpha1), sp.cos(alpha2), sp.sin(alpha2)
    ct, st = sp.cos(theta), sp.sin(theta)
    fr = _Deferred(lambda: _frames(True))
    J = _Deferred(_jacobians)
    v = velocity_vector()
    xi = sp.Matrix([xi_x, xi_y, xi_theta])
    h = L / 2
    entries = []

    def add(number, quantity, printed, derived, fixes=None, fixed=None, note=""):
        fixed = printed if fixed is None else fixed
        entries.append(
            {
                "number": number,
                "quantity": quantity,
                "printed": printed,
                "typographic_fixes": fixes,
                "printed_fixed": fixed,
                "derived": functools.cache(derived),
                "note": note,
            }
        )

    # ---- frames (Section 3.1, Appendix D)
    add("(102)", "h2 (front end of link 2)",
        _M([[ct, -st, x + h * ct], [st, ct, y + h * st], [0, 0, 1]]), lambda: fr["h2"])
    lit104 = _M([[sp.cos(theta + alpha1), -sp.sin(theta + alpha1), x + L * sp.cos(theta + alpha1) + h * ct],
                 [st * (theta + alpha1), ct * (theta + alpha1), y + L * sp.sin(theta + alpha1) + h * st],
                 [0, 0, 1]])
    fix104 = _M([[sp.cos(theta + alpha1), -sp.sin(theta + alpha1), x + L * sp.cos(theta + alpha1) + h * ct],
                 [sp.sin(theta + alpha1), sp.cos(theta + alpha1), y + L * sp.sin(theta + alpha1) + h * st],
                 [0, 0, 1]])
    add("(104)", "h1 (front end of link 1)", lit104, lambda: fr["h1"],
        fixes="second row prints 'sin theta(theta + alpha1)', 'cos theta(theta + alpha1)' for "
              "sin(theta + alpha1), cos(theta + alpha1) (as in (A24))",
        fixed=fix104)
    add("(105)", "f2 (rear end of link 2)",
        _M([[ct, -st, x - h * ct], [st, ct, y - h * st], [0, 0, 1]]), lambda: fr["f2"])
    d = alpha2 - theta
    add("(107)", "f3 (rear end of link 3)",
        _M([[sp.cos(d), sp.sin(d), x - L * sp.cos(d) - h * ct],
            [-sp.sin(d), sp.cos(d), y + L * sp.sin(d) - h * st], [0, 0, 1]]), lambda: fr["f3"],
        note="correct: the heading of link 3 is theta - alpha2, written with cos(alpha2 - theta) = "
             "cos(theta - alpha2) and sin(alpha2 - theta) = -sin(theta - alpha2); the text before "
             "(106) says 'end of the second link' for the third")
    add("(A18)", "f1 relative to h2 (joint 1)", _M([[c1, -s1, 0], [s1, c1, 0], [0, 0, 1]]),
        lambda: symbolic.compose(symbolic.inverse(fr["h2"]), fr["f1"]), note="rotation by +alpha1")
    add("(A20)", "f1 (rear end of link 1)",
        _M([[sp.cos(theta + alpha1), -sp.sin(theta + alpha1), x + h * ct],
            [sp.sin(theta + alpha1), sp.cos(theta + alpha1), y + h * st], [0, 0, 1]]), lambda: fr["f1"],
        note="printed twice")
    add("(A22)", "g1 (centre of link 1)",
        _M([[sp.cos(theta + alpha1), -sp.sin(theta + alpha1), x + h * sp.cos(theta + alpha1) + h * ct],
            [sp.sin(theta + alpha1), sp.cos(theta + alpha1), y + h * sp.sin(theta + alpha1) + h * st],
            [0, 0, 1]]), lambda: fr["g1"])
    add("(A24)", "h1 (front end of link 1)", fix104, lambda: fr["h1"])
    add("(A25)", "h3 relative to f2 (joint 2)", _M([[c2, s2, 0], [-s2, c2, 0], [0, 0, 1]]),
        lambda: symbolic.compose(symbolic.inverse(fr["f2"]), fr["h3"]),
        note="rotation by -alpha2: joint angles are 'front link relative to rear link' at both joints")
    add("(A26)", "h3 (front end of link 3)",
        _M([[sp.cos(d), sp.sin(d), x - h * ct], [-sp.sin(d), sp.cos(d), y - h * st], [0, 0, 1]]), lambda: fr["h3"])
    add("(A28)", "g3 (centre of link 3)",
        _M([[sp.cos(d), sp.sin(d), x - h * sp.cos(d) - h * ct],
            [-sp.sin(d), sp.cos(d), y + h * sp.sin(d) - h * st], [0, 0, 1]]), lambda: fr["g3"])
    add("(A30)", "f3 (rear end of link 3)",
        _M([[sp.cos(d), sp.sin(d), x - L * sp.cos(d) - h * ct],
            [-sp.sin(d), sp.cos(d), y + L * sp.sin(d) - h * st], [0, 0, 1]]), lambda: fr["f3"])

    # ---- velocities (Section 3.2, Appendix D)
    add("(108)", "J_g2", sp.Matrix.hstack(sp.eye(3), sp.zeros(3, 2)), lambda: J["g2"])
    xp, yp, tp = sp.symbols("x y theta", real=True)
    add("(109) general", "Ad^-1 of a pose (x, y, theta)",
        _M([[sp.cos(tp), sp.sin(tp), xp * sp.sin(tp) - yp * sp.cos(tp)],
            [-sp.sin(tp), sp.cos(tp), xp * sp.cos(tp) + yp * sp.sin(tp)], [0, 0, 1]]),
        lambda: _Adinv(symbolic.se2_matrix(xp, yp, tp)),
        note="correct as Ad_{g^-1} of a pose (x, y, theta), but here (x, y, theta) must be the "
             "pose of h2 relative to g2, (L/2, 0, 0), not g2's world pose of eq. (100)")
    add("(109)", "Ad^-1_{h2,g2}", _M([[1, 0, 0], [0, 1, h], [0, 0, 1]]), lambda: _Adinv(_T(h)))
    add("(110)", "xi_h2", _M([xi_x, xi_y + xi_theta * h, xi_theta]), lambda: J["h2"] * v)
    xg1 = _M([xi_x * c1 + (xi_y + xi_theta * h) * s1,
              -xi_x * s1 + h * (xi_theta + alphadot1) + (xi_y + xi_theta * h) * c1,
              xi_theta + alphadot1])
    add("(111)", "xi_g1 (the vector Ad^-1_{h1,g1} acts on)", xg1, lambda: J["g1"] * v)
    add("(A34)", "xi_g1", xg1, lambda: J["g1"] * v)
    lit112 = _M([xi_x * c1 + (xi_y + xi_theta * h) * s1,
                 -xi_x * s1 + L * (xi_theta + alphadot1) + (xi_y + xi_theta * h),
                 xi_theta + alphadot1])
    fixed_h1 = _M([xi_x * c1 + (xi_y + xi_theta * h) * s1,
                   -xi_x * s1 + L * (xi_theta + alphadot1) + (xi_y + xi_theta * h) * c1,
                   xi_theta + alphadot1])
    add("(112)", "xi_h1", lit112, lambda: J["h1"] * v,
        note="ERROR: the factor cos(alpha1) of (xi_y + xi_theta L/2) is missing in the second row "
             "(the appendix's (A35) has it)")
    add("(A35)", "xi_h1", fixed_h1, lambda: J["h1"] * v)
    add("(113)", "xi_f2", _M([xi_x, xi_y - xi_theta * h, xi_theta]), lambda: J["f2"] * v)
    lit114 = _M([xi_x * c2 - (xi_y - xi_theta * h) * s2,
                 xi_x * s2 - L * (xi_theta - alphadot2) + (xi_y - xi_theta * h) ** c2,
                 xi_theta - alphadot2])
    fix114 = _M([xi_x * c2 - (xi_y - xi_theta * h) * s2,
                 xi_x * s2 - L * (xi_theta - alphadot2) + (xi_y - xi_theta * h) * c2,
                 xi_theta - alphadot2])
    add("(114)", "xi_f3 (rear end of link 3)", lit114, lambda: J["f3"] * v,
        fixes="'(xi_y - xi_theta L/2)^{cos alpha2}' is a product with cos(alpha2), not a power",
        fixed=fix114,
        note="the text calls it the velocity of 'the nearer end of member 3', but (114) is xi_f3, "
             "the far end; the nearer end h3 is (A38)")
    add("(A38)", "xi_h3", _M([xi_x * c2 - (xi_y - xi_theta * h) * s2,
                              xi_x * s2 + (xi_y - xi_theta * h) * c2,
                              xi_theta - alphadot2]), lambda: J["h3"] * v)
    add("(A40)", "xi_g3", _M([xi_x * c2 - (xi_y - xi_theta * h) * s2,
                              xi_x * s2 - h * (xi_theta - alphadot2) + (xi_y - xi_theta * h) * c2,
                              xi_theta - alphadot2]), lambda: J["g3"] * v)
    add("(115)", "J_g1", _M([[c1, s1, h * s1, 0, 0], [-s1, c1, h * (1 + c1), h, 0], [0, 0, 1, 1, 0]]),
        lambda: J["g1"])
    add("(116)", "J_g2", sp.Matrix.hstack(sp.eye(3), sp.zeros(3, 2)), lambda: J["g2"],
        note="the column vector prints 'zeta-dot_1' for alpha-dot_1")
    garbled = sp.Symbol("J^b_{J_3}")
    lit117 = _M([[c2, -s2, garbled, h * s2, 0], [s2, c2, -h * (1 + c2), 0, h], [0, 0, 1, 0, 1]])
    fix117 = _M([[c2, -s2, h * s2, 0, 0], [s2, c2, -h * (1 + c2), 0, h], [0, 0, 1, 0, 1]])
    add("(117)", "J_g3", lit117, lambda: J["g3"],
        fixes="first row: the overbrace label 'J^b_{g3}' and its column [L/2, 0] were typeset "
              "into the matrix; the row reads [cos a2, -sin a2, (L/2) sin a2, 0, 0]",
        fixed=fix117,
        note="ERROR: entry (3, 5) is printed +1; it is -1 (xi_theta_3 = xi_theta - alphadot2, as "
             "(A38)-(A40) state): link 3 turns by -alpha2 relative to link 2 (eq. (A25))")
    add("(118)", "Pfaffian constraints",
        _M([[-s1, c1, h * (1 + c1), h, 0], [0, 1, 0, 0, 0], [s2, c2, -h * (1 + c2), 0, h]]), lambda: pfaffian(),
        note="consistent with the y rows of the correct J_g1, J_g2, J_g3 (the sign error of (117) "
             "is in a row that does not enter)")
    Dp = paper_D()
    add("(119)", "local connection A",
        _M([[h * (c2 + 1), h * (c1 + 1)], [0, 0], [s2, s1]]) / Dp, lambda: connection(),
        note="correct, with D of (120); xi = A alpha_dot (no minus sign)")
    add("(120)", "D", Dp, lambda: constraint_determinant() / h,
        note="det of the constraints on xi is (L/2) D; the paper drops the factor L/2, which "
             "cancels against the common factor L/2 of the Cramer numerator. D = 4 sin((a1-a2)/2) "
             "cos(a1/2) cos(a2/2): zero on the diagonal a1 = a2")
    # ---- the gait (Section 3.3)
    t = sp.Symbol("t", real=True)
    p = sp.Symbol("phi", real=True)
    A = sp.Symbol("A", positive=True)
    add("(122)", "time derivative of the gait (121)",
        _M([A * sp.cos(t), -A * sp.cos(t + p)]), lambda: sp.Matrix([A * sp.sin(t), -A * sp.sin(t + p)]).diff(t),
        note="correct derivative of (121) with A = 40 (degrees, so the rates are in deg/s) and "
             "phi = 25 (unit not printed: degrees or radians); period 2 pi = 6.28 s, not the 6.5 s "
             "of Section 4")
    return tuple(entries)


def printed_equations() -> list:
    r"""The paper's printed equations (104)-(122), (A18)-(A40), compared with the derivation.

    Returns:
        A list of dicts with keys

        * ``number``: the equation number, e.g. ``"(104)"``;
        * ``quantity``: what it is;
        * ``printed``: the sympy transcription exactly as printed (a garbled entry becomes a
          symbol, a misprinted superscript a power);
        * ``typographic_fixes``: the typesetting glitches repaired in ``printed_fixed`` (or
          ``None``);
        * ``printed_fixed``: the printed form after those fixes;
        * ``derived``: the library's derivation;
        * ``literal_match``: ``printed == derived``;
        * ``match``: ``printed_fixed == derived`` (False means a genuine error);
        * ``note``: what differs and why.
    """
    return [dict(e) for e in _printed_equations()]


@functools.lru_cache(maxsize=None)
def _printed_equations() -> tuple:
    out = []
    for e in transcriptions():
        derived = e["derived"]()
        out.append({
            "number": e["number"],
            "quantity": e["quantity"],
            "printed": e["printed"],
            "typographic_fixes": e["typographic_fixes"],
            "printed_fixed": e["printed_fixed"],
            "derived": derived,
            "literal_match": _compare(e["printed"], derived),
            "match": _compare(e["printed_fixed"], derived),
            "note": e["note"],
        })
    return tuple(out)
