r"""Printed formulas of paper Section 2.6 (tangent spaces and the tangent bundle).

Registered by the chapter "Configuration spaces and manifolds". The paper's eqs. (1)-(3)
(Section 2.1) define a manifold in words and set notation; they hold no formula that a
computation could check, so they are discussed in the chapter and not registered here (the
registry has no kind of error for loose wording). Section 2.6 prints two unnumbered formulas,
registered under the tag ``(S2.6)``:

* ``(S2.6) projection``: in natural coordinates the projection of the tangent bundle is
  ``pi(x^1..x^n, v^1..v^n) = (x^1..x^n)``: correct;
* ``(S2.6) union``: ``TQ ≡ ∪_{P in Q} T_P Q`` together with the paper's next sentence, that a
  point ``W`` of ``TQ`` determines the point ``P`` it is attached to (``pi(W) = P``). As a
  plain union this fails: the zero vector (and, for ``S^2`` drawn in ``R^3``, any vector on
  the line where two tangent planes meet) lies in several tangent spaces, so ``pi`` is not
  well defined; the union must be disjoint, ``TQ = {(P, v) : v in T_P Q}``.

Every ``derived`` value is computed with sympy from the definitions: tangent vectors as
velocities of curves, tangent planes of the sphere as the null spaces of its normal.

Importing this module registers the records (once); :func:`geomech_book.paper.equations` imports
it automatically.

Example:
    >>> from geomech_book import errata
    >>> import geomech_book.paper.manifolds
    >>> errata.check("(S2.6) projection").matches
    True
    >>> errata.check("(S2.6) union").matches
    False
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech_book import paper
from geomech_book.paper import Claim, PrintedEquation

__all__ = ["NUMBERS", "SECTION_TITLES", "natural_coordinates_of_a_curve", "tangent_plane_basis"]

#: The sections this module adds to :data:`geomech_book.paper.SECTIONS`.
SECTION_TITLES = {"2.6": "Velocities of the mechanical systems and tangent spaces"}
for _key, _title in SECTION_TITLES.items():
    paper.register_section(_key, _title)

#: The equation numbers this module registers.
NUMBERS = ("(S2.6) projection", "(S2.6) union")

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


def _in_span(basis: sp.Matrix, w: sp.Matrix) -> bool:
    return sp.Matrix.hstack(basis, w).rank() == basis.rank()


def _union_claims() -> list:
    """Two tangent spaces of ``S^2`` that share vectors: under a plain union, ``pi(W)`` has two values."""
    north = (sp.Integer(0), sp.Integer(0), sp.Integer(1))
    east = (sp.Integer(1), sp.Integer(0), sp.Integer(0))
    w = sp.Matrix([0, 1, 0])
    if not (_in_span(tangent_plane_basis(north), w) and _in_span(tangent_plane_basis(east), w)):
        raise AssertionError("(S2.6) union: (0, 1, 0) should be tangent to S^2 at N and at (1, 0, 0)")
    return [
        Claim(r"\pi(W) \text{ for } W = e_y \in T_N\mathbb{S}^2", sp.Matrix(north),
              r"\pi(W) \text{ for } W = e_y \in T_{e_x}\mathbb{S}^2", sp.Matrix(east)),
    ]


def _add(number, section, description, printed, derived, **kw) -> PrintedEquation:
    if number in {e.number for e in paper._REGISTRY.values()}:  # re-import (e.g. importlib.reload)
        return paper.get(number)
    return paper.register(PrintedEquation(number, section, description, printed, derived, **kw))


_add(
    "(S2.6) projection", "2.6", "the projection of the tangent bundle in natural coordinates (printed for any n; checked for n = 2)",
    sp.ImmutableMatrix(_x),
    _projection_derived,
    lhs_latex=r"\pi\left(x^1, x^2, v^1, v^2\right)",
)
_add(
    "(S2.6) union", "2.6", "the tangent bundle as the union of the tangent spaces, with π(W) = P",
    sp.Eq(sp.Symbol(r"\mathcal{TQ}"), sp.Symbol(r"\bigcup_{P} \mathcal{T}_P\mathcal{Q}"), evaluate=False),
    _union_claims,
    kind="claim",
    printed_latex=(r"\mathcal{TQ} \equiv \bigcup_{P \in \mathcal{Q}} \mathcal{T}_P\mathcal{Q}"
                   r"\quad\text{and}\quad \pi(W) = P"),
    error_kind="false claim",
    explanation=(
        "In a plain union a vector does not remember its base point: the zero vector lies in every "
        "tangent space, and for S² drawn in R³ the vector e_y = (0, 1, 0) is tangent both at the "
        "north pole N and at e_x = (1, 0, 0), so π(W) = P is not well defined. TQ must be the "
        "disjoint union {(P, v) : P ∈ Q, v ∈ T_P Q}."
    ),
)
