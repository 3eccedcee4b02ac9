"""The snake's printed equations (paper Section 3, Appendix D) against the sympy derivation."""

from __future__ import annotations

import sympy as sp

from geomech.symbolic import snake as snake_symbolic
from geomech_book import errata
from geomech_book import paper
from geomech_book.paper import snake as paper_snake

#: The transcribed matrices of Sections 3.1-3.3 and Appendix D that are compared as a whole.
TRANSCRIBED = ("(102)", "(104)", "(105)", "(107)", "(A18)", "(A20)", "(A22)", "(A24)", "(A25)", "(A26)",
               "(A28)", "(A30)", "(108)", "(109)", "(109) general", "(110)", "(111)", "(112)", "(113)",
               "(114)", "(A34)", "(A35)", "(A38)", "(A40)", "(115)", "(116)", "(117)", "(118)", "(119)",
               "(120)", "(122)")


def test_transcribed_records_are_registered_with_their_typeset_form():
    for number in TRANSCRIBED:
        eq = paper.get(number)
        assert number in paper_snake.NUMBERS
        assert eq.typeset, number  # the display as printed in the article


def test_which_transcribed_equations_are_wrong():
    wrong = {n for n in TRANSCRIBED if not errata.check(n).matches}
    assert wrong == {"(112)", "(117)"}
    assert {"(104)", "(114)", "(117)"} <= {n for n in TRANSCRIBED if paper.get(n).typographic_fixes}


def test_the_errors_are_what_the_records_say():
    # (112): the derived xi_h1 minus the printed one is (cos a1 - 1)(xi_y + xi_theta L/2) in row 2
    eq = paper.get("(112)")
    diff = sp.simplify(eq.derive() - eq.printed)
    lateral = snake_symbolic.xi_y + snake_symbolic.xi_theta * snake_symbolic.L / 2
    assert diff[0] == 0 and diff[2] == 0
    assert sp.simplify(diff[1] - (sp.cos(snake_symbolic.alpha1) - 1) * lateral) == 0
    # (117): only entry (3, 5) differs after the typographic fix: printed +1, derived -1
    eq = paper.get("(117)")
    expected = sp.zeros(3, 5)
    expected[2, 4] = -2
    assert sp.simplify(eq.derive() - eq.printed) == expected
    assert errata.check("(117)").differences == ("entry (3, 5)",)


def test_printed_D_is_the_determinant_over_half_the_link_length():
    D = snake_symbolic.constraint_determinant()
    assert sp.simplify(D - snake_symbolic.L / 2 * paper.get("(120)").printed) == 0
