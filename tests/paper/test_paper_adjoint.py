"""The records of ``geomech_book.paper.adjoint`` (paper eqs. (85), (89), (90), (92)) and their verdicts."""

from __future__ import annotations

import doctest

import pytest

from geomech_book.paper import adjoint as paper_adjoint
from geomech_book import errata
from geomech_book import paper


@pytest.mark.parametrize("number", paper_adjoint.NUMBERS)
def test_records_are_registered_and_their_verdict_is_the_recorded_one(number):
    eq = paper.get(number)
    assert eq.section == "2.10" and eq.kind == "claim"
    verdict = errata.check(number)
    assert verdict.matches == eq.expects_match, (number, verdict)
    assert errata.printed_latex(eq).strip() and errata.correct_latex(eq).strip()
    assert "|" not in errata.printed_latex(eq) + errata.correct_latex(eq)


def test_the_spatial_velocity_is_in_world_axes_not_body_axes():
    v = errata.check("(85) frame")
    assert not v.matches
    assert len(v.differences) == 1 and "body axes" in v.differences[0]


def test_conjugation_claims_hold():
    assert all(errata.check(n).matches for n in ("(89)", "(90)", "(92)"))


def test_doctests_of_paper_adjoint():
    failures, _ = doctest.testmod(paper_adjoint, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0
