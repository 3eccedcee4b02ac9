"""The paper's printed equations (``geomech_book.paper``) checked by computation (``geomech_book.errata``).

For every registered equation, the verdict computed by comparing the printed form with the
library's derivation must equal what the record states (``error_kind is None`` means "the
printed form is correct"). A change in a transcription, in the library, or in a record's
explanation that makes them disagree fails here. The generated errata markdown must list
every mismatch.
"""

from __future__ import annotations

import doctest
import re

import pytest
import sympy as sp

from geomech_book import errata
from geomech_book import paper

ALL = [eq.number for eq in paper.equations()]

#: The equations this registry must cover (the brief of the errata appendix).
REQUIRED = [
    "(10)", "(11)", "(13)", "(14)", "(16)", "(17)", "(19)", "(20)", "(21)", "(26)",
    "(45)", "(46)", "(47)", "(51)", "(56)", "(58)", "(59)", "(60)", "(61)", "(62)", "(63)",
    "(73)", "(74)", "(75)", "(76)", "(77)", "(78)", "(82)", "(84)", "(91)", "(93)", "(94)",
    "(95)", "(95) factors", "(95) braces", "(97)", "(98)", "(A2)", "(A6)", "(A8)", "(A9)",
    "(A10)", "(A12)", "(A13)", "(A14)", "(A16)",
]

#: The sections this file's KNOWN_ERRORS cover (later chapters register others).
SECTIONS_2_AND_ABC = ("2", "2.1", "2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9", "2.10", "A", "B", "C")

#: The mismatches found in those sections when this file was written; a change here is a
#: finding to explain.
KNOWN_ERRORS = {
    # Sections 2.3-2.4, 2.7-2.10 and Appendices A-C (geomech_book.paper)
    "(26)", "(35)", "(58)", "(59)", "(60)", "(62)", "(70′)", "(73)", "(76)", "(77)", "(78)", "(91)",
    "(95) braces", "(A7) powers of t", "(A8)", "(A9)", "(A10)", "(A13)", "(A14)", "(A15)",
    "(A16)",
    # Section 2.4: eq. (18) is garbled (not a matrix equation)
    "(18)",
    # the sentences of Sections 2-2.8 (geomech_book.paper.statements)
    "(S2) unique", "(S2) dimension", "(S2.1) differentiation", "(S2.1) rational numbers", "(S2.2) circle",
    "(S2.5) magnitude", "(S2.6) configuration space", "(S2.8) force-free", "(S2.8) geodetics",
    # Section 2.8 and Appendix A (geomech_book.paper.exponential)
    "(30)", "(31)", "(32)", "(33)", "(A3)", "(A4)", "(A5)",
    # Section 2.9 (geomech_book.paper.lifted)
    "(68)",
    # Section 2.10 (geomech_book.paper.adjoint)
    "(85) frame",
}


#: The sections of the snake chapters (paper Section 3, its conclusions and Appendix D),
#: registered by ``geomech_book.paper.snake``.
SECTIONS_3_4_AND_D = ("3", "3.1", "3.2", "3.3", "4", "D")

#: Paper eqs. (99)-(122) and (A17)-(A40) (the paper has no (A36); (121) defines the gait).
REQUIRED_SNAKE = [f"({n})" for n in range(99, 121)] + ["(122)"] + [
    f"(A{n})" for n in range(17, 41) if n != 36
]

#: The mismatches found in those sections when ``geomech_book.paper.snake`` was written.
KNOWN_ERRORS_SNAKE = {
    "(109) pose", "(112)", "(114) label", "(117)", "(S4) cycle time", "(S4) y constant",
    "(S3.3) rule 2", "(S3.3) rule 3",
}


@pytest.mark.parametrize("number", ALL)
def test_computed_verdict_equals_recorded_expectation(number):
    eq = paper.get(number)
    verdict = errata.check(eq)
    if eq.expects_match:
        assert verdict.matches, (
            f"{number} is recorded as correct, but printed and derived differ in "
            f"{verdict.differences} (decided by {verdict.method})"
        )
    else:
        assert not verdict.matches, (
            f"{number} is recorded as '{eq.error_kind}' ({eq.explanation}), but the printed form "
            f"equals the derivation (decided by {verdict.method})"
        )
        assert verdict.differences


def test_required_equations_are_registered():
    missing = [n for n in REQUIRED if n not in ALL]
    assert not missing


def test_known_errors_are_exactly_the_recorded_errors():
    recorded = {
        eq.number for eq in paper.equations()
        if eq.section in SECTIONS_2_AND_ABC and not eq.expects_match
    }
    assert recorded == KNOWN_ERRORS


def test_snake_equations_are_registered():
    missing = [n for n in REQUIRED_SNAKE if n not in ALL]
    assert not missing


def test_known_snake_errors_are_exactly_the_recorded_errors():
    recorded = {
        eq.number for eq in paper.equations()
        if eq.section in SECTIONS_3_4_AND_D and not eq.expects_match
    }
    assert recorded == KNOWN_ERRORS_SNAKE


def test_specific_snake_differences():
    assert errata.check("(112)").differences == ("component 2",)
    assert errata.check("(117)").differences == ("entry (3, 5)",)
    # the typographic fix of (117) row 1 is in the transcription; the printed +1 is kept
    assert paper.get("(117)").printed[2, 4] == 1


@pytest.mark.parametrize("number", [eq.number for eq in paper.equations() if eq.inconsistent_with])
def test_inconsistent_with_points_at_correct_equations(number):
    """'Inconsistent with the paper's own eq. (x)': (x) is registered and checks out as correct."""
    for ref in paper.get(number).inconsistent_with:
        assert ref in ALL, f"{number} refers to unregistered {ref}"
        assert errata.check(ref).matches, f"{number} says {ref} is right, but {ref} mismatches"


def test_methods_are_reported():
    for v in errata.check_all():
        assert v.method in ("simplify", "numeric", "shape", "reading")
    assert errata.check("(94)").method == "simplify"
    assert errata.check("(18)").method == "shape"
    assert errata.check("(S2.2) circle").method == "reading"
    assert errata.check("(95) braces").method == "shape"
    assert errata.check("(58)").method == "numeric"


def test_transcriptions_keep_the_printed_errors():
    """Spot checks that the printed slips were transcribed, not silently corrected."""
    th = paper.theta
    a9 = paper.get("(A9)").printed
    assert a9[1, 6] == -sp.sin(th)  # the '-sin θ' in row 2, col 1 of the right factor g
    assert a9[1, 2] == paper.x * sp.sin(th) - sp.cos(th)  # g^-1 (2,3) printed without y
    assert paper.get("(59)").printed[2, 2] == 1
    assert paper.get("(62)").printed == 1
    assert paper.get("(A8)").printed[0, 1] == sp.sin(paper.xi_theta * paper.t)


def test_specific_differences():
    assert errata.check("(58)").differences == ("entry (1, 3)",)
    assert errata.check("(A16)").differences == ("entry (1, 3)",)
    assert errata.check("(A15)").differences == ("entry (2, 3)",)
    assert set(errata.check("(A9)").differences) == {"g⁻¹, entry (2, 3)", "g, entry (2, 1)"}
    assert set(errata.check("(A8)").differences) == {"entry (1, 2)", "entry (3, 3)"}


# ------------------------------------------------------------------ errata table and markdown
@pytest.fixture(scope="module")
def markdown():
    return errata.errata_markdown()


def test_errata_markdown_lists_every_mismatch(markdown):
    for v in errata.check_all():
        if not v.matches:
            assert f"Eq. {v.number}:" in markdown, v.number
    assert "UNEXPLAINED" not in markdown
    assert "{warning}" not in markdown


def test_errata_markdown_lists_every_typographic_fix(markdown):
    for eq in paper.equations():
        for fix in eq.typographic_fixes:
            assert fix.replace("|", r"\vert ") in markdown


def test_errata_markdown_is_valid_myst(markdown):
    # display math blocks contain no '|' and are closed
    blocks = re.findall(r"\$\$\n(.*?)\n\$\$", markdown, flags=re.S)
    assert blocks and all("|" not in b for b in blocks)
    assert markdown.count("$$") == 2 * len(blocks)
    # every table row has as many unescaped cell separators as its header
    for table in re.findall(r"((?:^\|.*\|$\n?)+)", markdown, flags=re.M):
        rows = table.strip().split("\n")
        counts = {len(re.findall(r"(?<!\\)\|", r)) for r in rows}
        assert len(counts) == 1, rows[0]
    # admonitions are balanced
    assert markdown.count(":::{admonition}") == sum(1 for r in errata.errata_table() if r["severity"] == "error")
    assert markdown.count("\n:::\n") + markdown.count("\n:::") >= markdown.count(":::{admonition}")


def test_errata_table_rows():
    rows = errata.errata_table()
    errors = [r for r in rows if r["severity"] == "error"]
    typos = [r for r in rows if r["severity"] == "typographic"]
    assert {r["equation"] for r in errors if r["section"] in SECTIONS_2_AND_ABC} == KNOWN_ERRORS
    assert {r["equation"] for r in errors if r["section"] in SECTIONS_3_4_AND_D} == KNOWN_ERRORS_SNAKE
    assert {r["equation"] for r in errors} == {v.number for v in errata.check_all() if not v.matches}
    assert len(typos) == sum(len(eq.typographic_fixes) for eq in paper.equations())
    keys = {"equation", "section", "section_title", "description", "severity", "kind",
            "printed", "correct", "explanation", "decided_by", "differences"}
    for r in rows:
        assert keys <= set(r)
    for r in errors:
        assert r["printed"] and r["explanation"]
        if paper.get(r["equation"]).kind != "reading":  # a sentence has no derived form
            assert r["correct"] and r["printed"] != r["correct"]
    assert any("inconsistent with the paper's own eq. (63)" in r["kind"] for r in errors)


def test_summary_counts():
    s = errata.summary()
    assert s["checked"] == len(ALL)
    assert s["errors"] == sum(not eq.expects_match for eq in paper.equations())
    assert s["correct"] + s["errors"] == s["checked"]
    assert (s["decided_by_simplify"] + s["decided_by_numeric"] + s["decided_by_shape"]
            + s["decided_by_reading"] == s["checked"])


def test_latex_renders_for_every_equation():
    for eq in paper.equations():
        assert errata.printed_latex(eq).strip()
        assert errata.correct_latex(eq).strip() or eq.kind == "reading"


# ------------------------------------------------------------------ the comparison itself
def test_compare_simplify_numeric_and_shape():
    th = paper.theta
    assert errata.compare(sp.sin(th) ** 2 + sp.cos(th) ** 2, sp.Integer(1)) == (True, "simplify", ())
    ok, method, diffs = errata.compare(sp.Matrix([[sp.sin(th), 0]]), sp.Matrix([[sp.cos(th), 0]]))
    assert (ok, method, diffs) == (False, "numeric", ("component 1",))
    ok, method, _ = errata.compare(sp.eye(3), sp.Matrix([1, 0, 0]))
    assert (ok, method) == (False, "shape")


def test_compare_decides_trigonometric_identities_exactly(monkeypatch):
    """Step 1 (expand, reduce modulo sin^2 + cos^2 = 1) needs no sympy.simplify."""
    th, b = paper.theta, paper.beta
    monkeypatch.setattr(errata, "MAX_OPS_FOR_SIMPLIFY", -1)
    monkeypatch.setattr(sp, "simplify", None)   # step 3 is never reached
    assert errata.compare(sp.sin(2 * th), 2 * sp.sin(th) * sp.cos(th)) == (True, "simplify", ())
    assert errata.compare(sp.cos(th) ** 2, 1 - sp.sin(th) ** 2) == (True, "simplify", ())
    assert errata.compare(sp.cos(th + b) ** 3 / paper.x, (1 - sp.sin(th + b) ** 2) * sp.cos(th + b) / paper.x,
                          ) == (True, "simplify", ())


def test_the_reduction_modulo_sin2_plus_cos2_is_exact(monkeypatch):
    """Higher powers reduce (sin^4 = (1 - cos^2)^2), and a reduction that is not 0 leaves the entry
    to the numbers, which find a difference."""
    th, b = paper.theta, paper.beta
    monkeypatch.setattr(errata, "MAX_OPS_FOR_SIMPLIFY", -1)
    monkeypatch.setattr(sp, "simplify", None)
    assert errata.compare(sp.sin(th) ** 4 * sp.cos(b) ** 5, (1 - sp.cos(th) ** 2) ** 2 * (1 - sp.sin(b) ** 2) ** 2
                          * sp.cos(b)) == (True, "simplify", ())
    assert errata.compare(sp.Matrix([[sp.sin(th) ** 4, sp.sin(th) ** 2]]),
                          sp.Matrix([[1 - sp.cos(th) ** 2, 1 - sp.cos(th) ** 2]])) == (False, "numeric", ("component 1",))


def test_compare_falls_back_to_simplify_then_to_numbers(monkeypatch):
    """An identity outside step 1 (hyperbolic functions): simplify proves it, or numbers make it
    probable; 30 digits are needed here, as float64 would see a spurious difference."""
    z = paper.theta + 15
    identity = (sp.cosh(z) ** 2 - sp.sinh(z) ** 2, sp.Integer(1))
    assert errata.compare(*identity) == (True, "simplify", ())
    monkeypatch.setattr(errata, "MAX_OPS_FOR_SIMPLIFY", -1)
    assert errata.compare(*identity) == (True, "numeric", ())
    monkeypatch.setattr(errata, "DIGITS", 15)
    assert errata.compare(*identity)[0] is False


def test_a_difference_at_one_point_is_a_difference():
    x = paper.x
    assert errata.compare(x, x + sp.Rational(1, 10**9)) == (False, "numeric", ("value",))
    assert errata.compare(sp.Matrix([x, 2]), sp.Matrix([x, 2 + 10**-9])) == (False, "numeric", ("component 2",))


def test_positive_symbols_are_drawn_positive():
    """atan(1/d) = pi/2 - atan(d) holds for d > 0 only."""
    for d, holds in ((sp.Symbol("d", positive=True), True), (sp.Symbol("d", real=True), False)):
        assert errata.compare(sp.atan(1 / d), sp.pi / 2 - sp.atan(d))[0] is holds


def test_every_equality_of_the_registry_is_proven():
    """Equality at random points is only probable: no record relies on it (module docstring)."""
    for eq in paper.equations():
        v = errata.check(eq)
        assert not (v.matches and v.method == "numeric"), eq.number


def test_compare_rejects_bad_input():
    with pytest.raises(TypeError):
        errata.compare("sin(theta)", sp.Integer(1))
    with pytest.raises(TypeError):
        errata.compare(sp.Eq(paper.x, 1), sp.Integer(1))


def test_check_by_number_and_errors():
    assert errata.check("(94)") is errata.check(paper.get("(94)"))
    with pytest.raises(KeyError, match="no equation"):
        errata.check("(9999)")
    with pytest.raises(TypeError):
        errata.check(94)


# ------------------------------------------------------------------ the registry API
def test_register_a_new_section_and_equation():
    """Later chapters register equations the same way; they appear in the errata."""
    paper.register_section("T", "A test section")
    eq = paper.PrintedEquation(
        "(T1)", "T", "a deliberately wrong toy equation",
        sp.ImmutableMatrix([[paper.x + 1]]),
        lambda: sp.Matrix([[paper.x]]),
        error_kind="wrong entry",
        explanation="x + 1 is not x.",
        typographic_fixes=("a toy fix",),
    )
    try:
        paper.register(eq)
        assert paper.equations("T") == [eq]
        assert "T" in paper.sections()
        assert not errata.check("(T1)").matches
        md = errata.errata_markdown()
        assert "Eq. (T1):" in md and "A test section" in md and "a toy fix" in md
        with pytest.raises(ValueError, match="already registered"):
            paper.register(eq)
        paper.register(eq, replace=True)
    finally:
        paper.unregister("(T1)")
        del paper.SECTIONS["T"]
    assert "(T1)" not in [e.number for e in paper.equations()]


def test_record_validation():
    good = dict(number="(X)", section="2.4", description="d", printed=sp.Integer(1),
                derived=lambda: sp.Integer(1))
    with pytest.raises(ValueError, match="kind"):
        paper.PrintedEquation(**good, kind="approx")
    with pytest.raises(ValueError, match="explanation"):
        paper.PrintedEquation(**good, error_kind="sign error")
    with pytest.raises(ValueError, match="unknown error kind"):
        paper.PrintedEquation(**good, error_kind="oops", explanation="e")
    with pytest.raises(TypeError, match="printed"):
        paper.PrintedEquation(**{**good, "printed": "1"})
    with pytest.raises(TypeError, match="callable"):
        paper.PrintedEquation(**{**good, "derived": 1})
    with pytest.raises(ValueError, match="number"):
        paper.PrintedEquation(**{**good, "number": "12"})
    with pytest.raises(ValueError, match="unknown section"):
        paper.register(paper.PrintedEquation(**{**good, "section": "nope"}))
    with pytest.raises(TypeError, match="PrintedEquation"):
        paper.register("(10)")
    with pytest.raises(ValueError, match="unknown section"):
        paper.equations("nope")
    with pytest.raises(ValueError, match="already has title"):
        paper.register_section("2.4", "another title")
    with pytest.raises(ValueError, match="reading"):
        paper.PrintedEquation(**good, kind="reading", reading="by reading")
    with pytest.raises(ValueError, match="reading"):
        paper.PrintedEquation(number="(R)", section="2.4", description="d", printed=None, derived=None,
                              kind="reading")
    bad_claim = paper.PrintedEquation(**{**good, "number": "(Y)"}, kind="claim")
    with pytest.raises(TypeError, match="Claim"):
        bad_claim.derive()


def test_doctests_of_paper_and_errata():
    for module in (paper, errata):
        failures, _ = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert failures == 0, module.__name__


def test_every_tagged_record_keeps_its_typeset_form():
    """The LaTeX as printed in the article, so that a reader holding the PDF can match it."""
    for eq in paper.equations():
        if eq.kind == "reading" or eq.tag[1:2].isdigit() or eq.tag[1:2] == "A":
            assert eq.typeset, eq.number
    assert r"\cos \theta(\theta+\beta)" in paper.get("(13)").typeset  # the typo, as printed
    assert r"\varnothing" in paper.get("(18)").typeset


def test_erratum_and_correct_ticks_for_the_chapters():
    shown = errata.erratum("(58)")
    markdown = shown._repr_markdown_()
    assert "As printed in the article:" in markdown and "Derived with" in markdown
    assert paper.get("(58)").typeset.splitlines()[0] in markdown
    with pytest.raises(ValueError, match="correct as printed"):
        errata.erratum("(94)")
    ticks = errata.correct_ticks("2.10")
    assert "(94)" in ticks.numbers and "(91)" not in ticks.numbers
    assert "✔" in ticks._repr_markdown_()
    with pytest.raises(ValueError, match="wrong as printed"):
        errata.correct_ticks(["(94)", "(91)"])
    with pytest.raises(KeyError):
        errata.correct_ticks(["(999)"])
    with pytest.raises(ValueError, match="unknown section"):
        errata.correct_ticks("9.9")


def test_every_section_module_registers_through_transcribe_add():
    """One way to register a record: only ``transcribe.add`` calls ``paper.register`` (issue 11)."""
    import ast
    from pathlib import Path

    package = Path(paper.__file__).parent
    callers = set()
    for path in sorted(package.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call):
                name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", None)
                if name == "register":
                    callers.add(path.name)
    assert callers == {"transcribe.py"}, callers
    for module in paper.EXTENSION_MODULES:
        assert "transcribe" in Path(__import__(module, fromlist=["_"]).__file__).read_text(encoding="utf-8"), module
