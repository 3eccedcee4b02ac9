"""The sympy derivation of the three-link snake against the paper's printed eqs. (102)-(122), (A18)-(A40)."""

from __future__ import annotations

import pytest

sp = pytest.importorskip("sympy")

from geomech.symbolic import snake as snake_symbolic  # noqa: E402


@pytest.fixture(scope="module")
def printed():
    return {e["number"]: e for e in snake_symbolic.printed_equations()}


def test_printed_equation_records_are_complete(printed):
    for key in ("(104)", "(107)", "(A26)", "(A28)", "(A30)", "(108)", "(109)", "(110)", "(111)", "(112)",
                "(113)", "(114)", "(115)", "(116)", "(117)", "(118)", "(119)", "(120)", "(122)"):
        assert key in printed, key
    for e in printed.values():
        assert set(e) == {"number", "quantity", "printed", "typographic_fixes", "printed_fixed", "derived",
                          "literal_match", "match", "note"}
        assert isinstance(e["match"], bool) and isinstance(e["literal_match"], bool)
        if e["typographic_fixes"] is None:
            assert e["printed_fixed"] == e["printed"]


def test_which_printed_equations_are_wrong(printed):
    wrong = {k for k, e in printed.items() if not e["match"]}
    assert wrong == {"(112)", "(117)"}
    typos = {k for k, e in printed.items() if e["typographic_fixes"]}
    assert typos == {"(104)", "(114)", "(117)"}
    literal_wrong = {k for k, e in printed.items() if not e["literal_match"]}
    assert literal_wrong == {"(104)", "(112)", "(114)", "(117)"}


def test_the_errors_are_what_the_notes_say(printed):
    v = snake_symbolic.velocity_vector()
    # (112): the derived xi_h1 minus the printed one is (1 - cos a1)(xi_y + xi_theta L/2) in row 2
    e = printed["(112)"]
    diff = sp.simplify(e["derived"] - e["printed"])
    assert diff[0] == 0 and diff[2] == 0
    assert sp.simplify(diff[1] - (sp.cos(snake_symbolic.alpha1) - 1) * (snake_symbolic.xi_y + snake_symbolic.xi_theta * snake_symbolic.L / 2)) == 0
    # (117): only entry (3, 5) differs after the typographic fix: printed +1, derived -1
    e = printed["(117)"]
    diff = sp.simplify(e["derived"] - e["printed_fixed"])
    expected = sp.zeros(3, 5)
    expected[2, 4] = -2
    assert diff == expected
    assert v.shape == (5, 1)


def test_constraint_determinant_and_singular_set():
    D = snake_symbolic.constraint_determinant()
    assert sp.simplify(D - snake_symbolic.L / 2 * snake_symbolic.paper_D()) == 0
    assert sp.simplify(sp.expand_trig(D - snake_symbolic.determinant_factorization())) == 0
    # D vanishes on the diagonal
    assert sp.simplify(D.subs(snake_symbolic.alpha2, snake_symbolic.alpha1)) == 0


def test_connection_solves_the_pfaffian():
    om = snake_symbolic.pfaffian()
    A = snake_symbolic.connection()
    M = om[:, :3] * A + om[:, 3:]
    assert sp.simplify(M) == sp.zeros(3, 2)
    assert A[1, 0] == 0 and A[1, 1] == 0


def test_frames_relative_poses():
    fr = snake_symbolic.frames(world=False)
    assert fr["g2"] == sp.eye(3)
    # joints: f1 = h2 R(alpha1), h3 = f2 R(-alpha2)  (paper eqs. (A18), (A25))
    R = lambda a: sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])  # noqa: E731
    assert sp.simplify(fr["h2"] * R(snake_symbolic.alpha1) - fr["f1"]) == sp.zeros(3, 3)
    assert sp.simplify(fr["f2"] * R(-snake_symbolic.alpha2) - fr["h3"]) == sp.zeros(3, 3)
