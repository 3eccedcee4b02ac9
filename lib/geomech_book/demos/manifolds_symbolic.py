r"""Symbolic (sympy) derivations for the chapter "Configuration spaces and manifolds".

Each function *derives* its result from a geometric definition (a line through a pole meeting
a plane, the solution of a system of equations, a composition of maps, a Jacobian) rather
than typing in a closed form; ``tests/geomech/test_manifolds.py`` checks the numeric module
:mod:`geomech_book.manifolds` against these derivations.

Example:
    >>> from geomech_book.demos import manifolds_symbolic
    >>> manifolds_symbolic.stereographic_transition("north", "south").T
    Matrix([[u/(u**2 + v**2), v/(u**2 + v**2)]])
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech import symbolic

__all__ = [
    "sphere_symbols",
    "plane_symbols",
    "angle_symbols",
    "stereographic_map",
    "stereographic_inverse",
    "stereographic_transition",
    "compose_maps",
    "jacobian",
    "as_complex",
    "torus_embedding",
    "two_link_tip",
    "cube_atlas_transition",
]


def sphere_symbols() -> tuple:
    """The coordinates ``(X, Y, Z)`` of ``R^3``, in which ``S^2`` is ``X^2 + Y^2 + Z^2 = 1``."""
    return sp.symbols("X Y Z", real=True)


def plane_symbols() -> tuple:
    """The coordinates ``(u, v)`` of a chart of ``S^2``."""
    return sp.symbols("u v", real=True)


def angle_symbols() -> tuple:
    """The angles ``(theta_1, theta_2)`` of ``T^2``."""
    return sp.symbols("theta_1 theta_2", real=True)


def _pole_sign(pole: str) -> int:
    if pole not in ("north", "south"):
        raise ValueError(f"argument 'pole' must be 'north' or 'south', got {pole!r}")
    return 1 if pole == "north" else -1


@functools.cache
def stereographic_map(pole: str = "north") -> sp.Matrix:
    r"""``sigma(X, Y, Z)``: where the line from the pole ``(0, 0, ±1)`` through ``(X, Y, Z)``
    meets the plane ``Z = 0``.

    The line is ``pole + t (p - pole)``; its third coordinate vanishes at the ``t`` solved
    for here, and ``sigma`` is the first two coordinates of that point.

    Example:
        >>> stereographic_map("north").T
        Matrix([[-X/(Z - 1), -Y/(Z - 1)]])
    """
    s = _pole_sign(pole)
    X, Y, Z = sphere_symbols()
    t = sp.Symbol("t", real=True)
    pole_pt = sp.Matrix([0, 0, s])
    line = pole_pt + t * (sp.Matrix([X, Y, Z]) - pole_pt)
    (t_hit,) = sp.solve(line[2], t)
    return sp.simplify(line[:2, 0].subs(t, t_hit))


@functools.cache
def stereographic_inverse(pole: str = "north") -> sp.Matrix:
    r"""``sigma^{-1}(u, v)``: the point of ``S^2`` (other than the pole) with ``sigma = (u, v)``.

    Solved from ``sigma(X, Y, Z) = (u, v)`` together with ``X^2 + Y^2 + Z^2 = 1``; the
    spurious solution (the pole itself, where ``sigma`` is undefined) is discarded.

    Example:
        >>> stereographic_inverse("north").T
        Matrix([[2*u/(u**2 + v**2 + 1), 2*v/(u**2 + v**2 + 1), (u**2 + v**2 - 1)/(u**2 + v**2 + 1)]])
    """
    s = _pole_sign(pole)
    X, Y, Z = sphere_symbols()
    u, v = plane_symbols()
    m = stereographic_map(pole)
    eqs = [sp.numer(sp.together(m[0] - u)), sp.numer(sp.together(m[1] - v)), X**2 + Y**2 + Z**2 - 1]
    sols = [sol for sol in sp.solve(eqs, [X, Y, Z], dict=True) if sp.simplify(sol[Z] - s) != 0]
    if len(sols) != 1:  # pragma: no cover - a change in sympy's solver
        raise RuntimeError(f"stereographic_inverse: expected one solution, got {sols}")
    sol = sols[0]
    return sp.Matrix([sp.factor(sol[X]), sp.factor(sol[Y]), sp.factor(sol[Z])])


def compose_maps(outer: sp.Matrix, inner: sp.Matrix, variables) -> sp.Matrix:
    """The map ``outer o inner``: the entries of ``inner`` substituted for ``variables`` in ``outer``, simplified.

    Function composition, not the group product :func:`geomech.symbolic.compose`.
    """
    variables = tuple(variables)
    inner = sp.Matrix(inner)
    if len(variables) != inner.rows:
        raise ValueError(f"compose_maps: {len(variables)} variables but inner has {inner.rows} entries")
    sub = dict(zip(variables, inner))
    return sp.Matrix(outer).subs(sub, simultaneous=True).applyfunc(lambda e: sp.factor(sp.simplify(e)))


@functools.cache
def stereographic_transition(pole_a: str = "north", pole_b: str = "south") -> sp.Matrix:
    r"""The transition map ``sigma_b o sigma_a^{-1}`` in the coordinates ``(u, v)`` of chart ``a``.

    Derived by composing :func:`stereographic_map` with :func:`stereographic_inverse`; for
    ``a != b`` it is ``(u, v) / (u^2 + v^2)``, for ``a == b`` the identity.
    """
    return compose_maps(stereographic_map(pole_b), stereographic_inverse(pole_a), sphere_symbols())


def jacobian(m: sp.Matrix, variables) -> sp.Matrix:
    """The Jacobian matrix ``d m_i / d variables_j``, simplified."""
    return sp.Matrix(m).jacobian(sp.Matrix(list(variables))).applyfunc(lambda e: sp.factor(sp.simplify(e)))


def as_complex(m: sp.Matrix, variables=None) -> sp.Expr:
    r"""A map ``(u, v) -> (f, g)`` of the plane written as a function of ``w = u + i v``.

    Returns ``f + i g`` with ``u, v`` replaced by ``(w + conj(w))/2`` and ``(w - conj(w))/(2 i)``
    (a complex symbol ``w``), simplified: e.g. ``1/conj(w)`` for the stereographic transition.
    """
    u, v = plane_symbols() if variables is None else tuple(variables)
    w = sp.Symbol("w")
    wb = sp.conjugate(w)
    expr = (m[0] + sp.I * m[1]).subs({u: (w + wb) / 2, v: (w - wb) / (2 * sp.I)}, simultaneous=True)
    return sp.simplify(sp.factor(sp.expand(expr)))


@functools.cache
def torus_embedding(major=None, minor=None) -> sp.Matrix:
    r"""``E(theta_1, theta_2)``: the circle of radius ``r`` about ``(R, 0, 0)`` in the ``XZ`` plane, turned by ``theta_1`` about ``Z``.

    Example:
        >>> torus_embedding().T
        Matrix([[(R + r*cos(theta_2))*cos(theta_1), (R + r*cos(theta_2))*sin(theta_1), r*sin(theta_2)]])
    """
    R = sp.Symbol("R", positive=True) if major is None else sp.sympify(major)
    r = sp.Symbol("r", positive=True) if minor is None else sp.sympify(minor)
    t1, t2 = angle_symbols()
    tube = sp.Matrix([R + r * sp.cos(t2), 0, r * sp.sin(t2)])
    turn = sp.rot_axis3(-t1)
    return (turn * tube).applyfunc(sp.factor)


@functools.cache
def two_link_tip() -> sp.Matrix:
    r"""The tip of the two-link arm, ``g_world_link2 (l_2, 0)``, from products of ``geomech.symbolic.se2_matrix``.

    ``symbolic.compose`` simplifies the product (``cos t1 cos t2 - sin t1 sin t2 = cos(t1 + t2)``),
    so the tip, linear in its entries, needs no further simplification.
    """
    t1, t2 = angle_symbols()
    l1, l2 = sp.symbols("l_1 l_2", positive=True)
    g_world_link1 = symbolic.se2_matrix(0, 0, t1)
    g_world_link2 = symbolic.compose(g_world_link1, symbolic.se2_matrix(l1, 0, t2))
    tip = g_world_link2 * sp.Matrix([l2, 0, 1])
    return sp.Matrix(tip[:2, 0])


def cube_atlas_transition() -> tuple:
    r"""Two charts of ``R`` that are each homeomorphisms but not smoothly compatible.

    ``phi_1(p) = p`` and ``phi_2(p) = p^3``. The transition ``phi_1 o phi_2^{-1}`` is the
    real cube root ``y -> y^{1/3}``, whose derivative ``1 / (3 y^{2/3})`` is unbounded at
    ``y = 0``. Returns ``(y, transition, derivative)`` for ``y > 0`` (the branch is the same
    for ``y < 0`` by symmetry).
    """
    p = sp.Symbol("p", real=True)
    y = sp.Symbol("y", positive=True)
    (inv,) = [s for s in sp.solve(sp.Eq(p**3, y), p) if s.is_real]
    return y, inv, sp.diff(inv, y)
