"""Every errata mention in a chapter is tied to an entry of the errata appendix.

The chapters (``book/*.ipynb``, read only here) show printed equations with
``errata.comparison``, ``errata.check``, ``errata.erratum`` and ``errata.correct_ticks``, and
discuss others in prose. The appendix (``errata.errata_markdown``) lists every registered record.
This file checks that

* every number a chapter passes to the errata functions is a registered record;
* every equation that a chapter's sentence calls wrong (wrong, garbled, an error, a sign
  error, missing, false) is an error of the appendix or has a typographic correction there;
* every sentence of the paper that a chapter criticises in prose (:data:`PROSE`) has a record,
  with the verdict the chapter gives;
* and the appendix shows each error with its number.
"""

from __future__ import annotations

import json
import pathlib
import re

import pytest

from geomech_book import errata
from geomech_book import paper

BOOK = pathlib.Path(__file__).resolve().parents[2] / "book"
CHAPTERS = sorted(p for p in BOOK.glob("*.ipynb") if p.name != "appendix_errata.ipynb")

#: A record number as chapters write it: "(58)", "(A12)", "(95) braces", "(S4) y constant".
_NUMBER_LITERAL = re.compile(r"""["'](\((?:[0-9]+|A[0-9]+|S[0-9.]+)[′']?\)(?: [a-z][a-z -]*)?)["']""")
#: An equation number cited in prose: "eq. (18)", "eqs. (30)-(33)", "(A9)".
_CITED = re.compile(r"(?<![A-Za-z}\\])\((A?[0-9]+)\)")
_WRONG = re.compile(r"\b(wrong|garbled|sign error|an error|errors?\b|missing|false|misprint)", re.I)
_RIGHT_ONLY = re.compile(r"\b(correct|right)\b", re.I)

#: The paper's sentences that chapters call wrong (or right) in prose: chapter, a phrase of the
#: chapter's discussion, the appendix record, and whether the chapter calls it right.
PROSE = [
    ("manifolds.ipynb", "uniquely", "(S2) unique", False),
    ("manifolds.ipynb", "is similar to", "(S2) dimension", False),
    ("manifolds.ipynb", "it is possible to perform", "(S2.1) differentiation", False),
    ("manifolds.ipynb", "not a set of rational numbers", "(S2.1) rational numbers", False),
    ("manifolds.ipynb", "a spherical surface with one dimension", "(S2.2) circle", False),
    ("manifolds.ipynb", "a magnitude corresponding to", "(S2.5) magnitude", False),
    ("manifolds.ipynb", "is a new configuration space", "(S2.6) configuration space", False),
    ("manifolds.ipynb", "The union is the standard informal way", "(S2.6) union", True),
    ("velocities_exp.ipynb", "external forces", "(S2.8) force-free", False),
    ("velocities_exp.ipynb", "straight-line geodetics", "(S2.8) geodetics", False),
    ("snake_gaits.ipynb", "three rules (Section 3.3)", "(S3.3) rule 1", True),
    ("snake_gaits.ipynb", "only cause the snake to turn", "(S3.3) rule 2", False),
    ("snake_gaits.ipynb", "and the snake does not rotate", "(S3.3) rule 3", False),
    ("se2_actions.ipynb", "eq. (18), printed just before it, is garbled", "(18)", False),
    ("adjoint.ipynb", "is represented in the body's", "(85) frame", False),
    ("snake_motion.ipynb", "Y of the transformation", "(S4) y constant", False),
]


def _cells(path: pathlib.Path, kind: str) -> list:
    notebook = json.loads(path.read_text(encoding="utf-8"))
    return ["".join(cell["source"]) for cell in notebook["cells"] if cell["cell_type"] == kind]


def _text(path: pathlib.Path) -> str:
    return "\n".join(_cells(path, "markdown") + _cells(path, "code"))


def _code_mentions() -> list:
    out = []
    for path in CHAPTERS:
        for source in _cells(path, "code"):
            if "errata." in source:
                out += [(path.name, n) for n in _NUMBER_LITERAL.findall(source)]
    return out


def _sentences(text: str) -> list:
    """Sentences and list items of a markdown cell."""
    return re.split(r"(?<=[.:;!?])\s+(?=[A-Z*(`$])|\n\s*(?:[0-9]+\.|\*|-)\s", text)


def _called_wrong(sentence: str) -> list:
    """The equation tags a sentence calls wrong: cited before its first word of error, or just after it."""
    match = _WRONG.search(sentence)
    if not match:
        return []
    before = _CITED.findall(sentence[:match.start()])
    after = _CITED.findall(sentence[match.end():match.end() + 20])
    return before + after


def _prose_wrong_mentions() -> list:
    """(chapter, tag, sentence) for each equation a chapter's sentence calls wrong."""
    out = []
    for path in CHAPTERS:
        for source in _cells(path, "markdown"):
            for sentence in _sentences(source):
                for tag in _called_wrong(sentence):
                    out.append((path.name, f"({tag})", sentence))
    return out


def test_the_chapters_mention_the_errata():
    assert CHAPTERS and _code_mentions() and _prose_wrong_mentions()


@pytest.mark.parametrize("chapter, number", sorted(set(_code_mentions())))
def test_every_number_a_chapter_shows_is_in_the_appendix(chapter, number):
    assert number in {eq.number for eq in paper.equations()}, f"{chapter} shows {number}, not registered"


def _erratum_or_typo(tag: str) -> bool:
    records = [eq for eq in paper.equations() if eq.tag == tag]
    return any(not errata.check(eq).matches or eq.typographic_fixes for eq in records)


@pytest.mark.parametrize("chapter, tag, sentence", _prose_wrong_mentions())
def test_every_equation_a_chapter_calls_wrong_is_an_erratum(chapter, tag, sentence):
    registered = {eq.tag for eq in paper.equations()}
    if tag not in registered:
        pytest.fail(f"{chapter} says of paper eq. {tag}: {sentence!r}, but the appendix has no record of it")
    if _RIGHT_ONLY.search(sentence) and not _erratum_or_typo(tag):
        return  # a sentence that calls this one right and another one wrong
    assert _erratum_or_typo(tag), (
        f"{chapter} calls paper eq. {tag} wrong ({sentence!r}); the appendix lists it as correct")


@pytest.mark.parametrize("chapter, phrase, number, right", PROSE)
def test_every_sentence_a_chapter_criticises_has_an_entry(chapter, phrase, number, right):
    assert phrase in _text(BOOK / chapter), f"{chapter} no longer says {phrase!r}: update PROSE"
    assert errata.check(number).matches is right


def test_the_appendix_shows_every_error():
    markdown = errata.errata_markdown()
    for row in errata.verdict_table():
        if row["verdict"] == "error":
            assert f"Eq. {row['equation']}:".replace("(", r"\(") in markdown or \
                f"Eq. {row['equation']}:" in markdown, row["equation"]
