"""The notation page explains every symbol the chapters use (issue: reader's experience).

Every Greek letter and every accent that marks a symbol (``\\tilde``, ``\\bar``, ``\\vec``,
``\\hat``, ...) appearing in the math of a chapter's text must also appear on
``book/notation.md``, which says what it means there. Operators with one standard meaning
(``\\sin``, ``\\frac``, ``\\partial``, ...) are not symbols of the book and are not checked.
"""

from __future__ import annotations

import json
import re

import pytest
from book_toc import ROOT, source_of, toc_entries

GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta", "theta", "vartheta",
    "iota", "kappa", "lambda", "mu", "nu", "xi", "pi", "varpi", "rho", "varrho", "sigma", "varsigma",
    "tau", "upsilon", "phi", "varphi", "chi", "psi", "omega",
    "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega",
}
MARKS = {"tilde", "bar", "vec", "hat", "widehat", "check", "breve", "overline", "overleftarrow", "overrightarrow",
         "mathbb", "mathfrak", "mathcal", "mathbf", "operatorname", "vee"}
MATH = re.compile(r"\$\$.*?\$\$|\$[^$\n]+\$|\\begin\{(?:align|equation|gather)\*?\}.*?\\end\{(?:align|equation|gather)\*?\}", re.S)


def _commands(text: str) -> set[str]:
    return {c for m in MATH.findall(text) for c in re.findall(r"\\([A-Za-z]+)", m)}


def _chapter_texts() -> dict[str, str]:
    texts = {}
    for entry in toc_entries():
        source = source_of(entry)
        if source.suffix == ".ipynb":
            cells = json.loads(source.read_text(encoding="utf-8"))["cells"]
            texts[entry] = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        elif source != NOTATION_PAGE:
            texts[entry] = source.read_text(encoding="utf-8")
    return texts


NOTATION_PAGE = ROOT / "book" / "notation.md"
EXPLAINED = _commands(NOTATION_PAGE.read_text(encoding="utf-8"))
TEXTS = _chapter_texts()


@pytest.mark.parametrize("entry", sorted(TEXTS))
def test_every_greek_letter_and_mark_is_on_the_notation_page(entry):
    used = _commands(TEXTS[entry]) & (GREEK | MARKS)
    missing = ", ".join("\\" + c for c in sorted(used - EXPLAINED))
    assert not missing, f"{entry} uses {missing}, which book/notation.md does not explain"


def test_the_check_sees_the_chapters_symbols():
    """The pattern finds the book's core symbols (a check that cannot see them would pass vacuously)."""
    seen = set().union(*(_commands(t) for t in TEXTS.values()))
    assert {"xi", "alpha", "theta", "mathfrak", "hat"} <= seen
