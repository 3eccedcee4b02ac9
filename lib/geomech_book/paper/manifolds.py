r"""Printed formulas of paper Section 2.6 (tangent spaces and the tangent bundle).

Registered by the chapter "Configuration spaces and manifolds". The paper's eqs. (1)-(3)
(Section 2.1) define a manifold in words and set notation; the chapter's remarks on that
wording are records of :mod:`geomech_book.paper.statements`, as is the unnumbered
``TQ = ∪ T_P Q`` of Section 2.6 (a standard informal identity). This module registers the one
formula of Section 2.6 a computation can check, under the tag ``(S2.6)``:

* ``(S2.6) projection``: in natural coordinates the projection of the tangent bundle is
  ``pi(x^1..x^n, v^1..v^n) = (x^1..x^n)``: correct.

Every ``derived`` value is computed with sympy from the definitions: tangent vectors as
velocities of curves, tangent planes of the sphere as the null spaces of its normal.

Importing this module registers the records (once); :func:`geomech_book.paper.equations` imports
it automatically.

Example:
    >>> from geomech_book import errata
    >>> import geomech_book.paper.manifolds
    >>> errata.check("(S2.6) projection").matches
    True
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech_book.paper.transcribe import add as _add

__all__ = ["NUMBERS", "natural_coordinates_of_a_curve", "tangent_plane_basis"]

#: The equation numbers this module registers.
NUMBERS = ("(S2.6) projection",)

_x = sp.symbols("x^1 x^2", real=True)
_v = sp.symbols("v^1 v^2", real=True)
_a = sp.symbols("a^1 a^2", real=True)
_t = sp.Symbol("t", real=True)


@functools.lru_cache(maxsize=None)
def natural_coordinates_of_a_curve() -> sp.Matrix:
    r"""The natural coordinates ``(x(0), x'(0))`` of the velocity of a curve through ``x``.

    The curve is ``x(t) = x + t v + t^2 a`` in a chart of a 2-manifold (any curve through
    ``x`` with velocity ``v``, to second order); its velocity at ``t = 0`` is the point
    ``W`` of ``TQ`` whose natural coordinates are the position and the derivative at 0.
    """
    curve = sp.Matrix(_x) + _t * sp.Matrix(_v) + _t**2 * sp.Matrix(_a)
    return sp.Matrix.vstack(curve.subs(_t, 0), sp.diff(curve, _t).subs(_t, 0))


def _projection_derived() -> sp.Matrix:
    """``pi(W)``: the base point of ``W``, the curve's position at ``t = 0`` (its first 2 entries)."""
    W = natural_coordinates_of_a_curve()
    return W[:2, 0]


@functools.lru_cache(maxsize=None)
def tangent_plane_basis(point) -> sp.Matrix:
    r"""A basis (columns) of ``T_P S^2`` as a subspace of ``R^3``: the null space of ``grad(|p|^2)^T`` at ``P``.

    Args:
        point: a tuple of three sympy numbers on the unit sphere.
    """
    X, Y, Z = sp.symbols("X Y Z", real=True)
    grad = sp.Matrix([X**2 + Y**2 + Z**2 - 1]).jacobian([X, Y, Z]).subs(dict(zip((X, Y, Z), point)))
    return sp.Matrix.hstack(*grad.nullspace())



_add(
    "(S2.6) projection", "2.6", "the projection of the tangent bundle in natural coordinates (printed for any n; checked for n = 2)",
    sp.ImmutableMatrix(_x),
    _projection_derived,
    lhs_latex=r"\pi\left(x^1, x^2, v^1, v^2\right)",
)
