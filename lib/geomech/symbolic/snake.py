r"""Symbolic (sympy) derivation of the three-link kinematic snake, paper Section 3 / Appendix D.

Everything is *derived* from the chain of relative poses with :mod:`geomech.symbolic`
(matrix products, the adjoint by conjugation), by the same steps as the numeric
:class:`geomech.locomotion.snake.KinematicSnake` — nothing is typed in from the paper. The paper's printed
equations are transcribed in :mod:`geomech_book.paper.snake` and compared with this
derivation by :mod:`geomech_book.errata`.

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

import sympy as sp

from geomech import symbolic

__all__ = [
    "L", "alpha1", "alpha2", "x", "y", "theta", "xi_x", "xi_y", "xi_theta", "alphadot1", "alphadot2",
    "velocity_vector", "relative_joint", "frames", "frame_jacobians", "body_jacobians",
    "body_jacobians_by_differentiation", "pfaffian", "constraint_determinant", "determinant_factorization",
    "connection_parts", "connection",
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
    """:func:`geomech.symbolic.simplify_matrix` of a matrix, or of a single expression."""
    if isinstance(m, sp.MatrixBase):
        return symbolic.simplify_matrix(m)
    return symbolic.simplify_matrix(sp.Matrix([m]))[0]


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
    r"""``det(omega_xi)`` of the constraints on ``xi``: equals ``(L/2) D`` with the paper's ``D`` (eq. (120)),
    ``D = sin a1 - sin a2 + sin(a1 - a2)``."""
    return _det()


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
