"""The records of paper Section 2.6 registered by geomech_book.paper.manifolds."""

from __future__ import annotations

import doctest

import sympy as sp

from geomech_book.paper import manifolds as paper_manifolds
from geomech_book import errata
from geomech_book import paper


def test_records_are_registered_and_their_verdicts_are_as_recorded():
    for number in paper_manifolds.NUMBERS:
        eq = paper.get(number)
        assert eq.section == "2.6"
        assert errata.check(number).matches == eq.expects_match, number
    assert errata.check("(S2.6) projection").matches
    # the union TQ = U T_P Q is a standard informal identity: decided by reading, not an error
    assert errata.check("(S2.6) union").matches
    assert errata.check("(S2.6) union").method == "reading"


def test_the_shared_vector_is_tangent_at_both_points():
    w = sp.Matrix([0, 1, 0])
    for point in ((0, 0, 1), (1, 0, 0)):
        basis = paper_manifolds.tangent_plane_basis(tuple(sp.Integer(c) for c in point))
        assert basis.shape == (3, 2)
        assert (sp.Matrix(point).T * basis) == sp.zeros(1, 2)     # orthogonal to the normal
        assert sp.Matrix.hstack(basis, w).rank() == 2


def test_natural_coordinates_of_a_curve_are_position_and_velocity():
    W = paper_manifolds.natural_coordinates_of_a_curve()
    x1, x2 = sp.symbols("x^1 x^2", real=True)
    v1, v2 = sp.symbols("v^1 v^2", real=True)
    assert W == sp.Matrix([x1, x2, v1, v2])


def test_comparison_displays_one_deterministic_line():
    assert repr(errata.comparison("(S2.6) projection")) == (
        "<paper eq. (S2.6) projection: the printed form equals the derivation>")
    assert repr(errata.comparison("(S2.6) union")) == (
        "<paper (S2.6) union: right as printed (decided by reading the text)>")


def test_doctests_of_paper_manifolds():
    failures, _ = doctest.testmod(paper_manifolds, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0
