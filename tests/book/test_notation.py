"""The notation page explains every symbol the chapters use (issue: reader's experience).

Every Greek letter and every accent that marks a symbol (``\\tilde``, ``\\bar``, ``\\vec``,
``\\hat``, ...) appearing in the math of a chapter's text must also appear on
``book/notation.md``, which says what it means there. Operators with one standard meaning
(``\\sin``, ``\\frac``, ``\\partial``, ...) are not symbols of the book and are not checked.
"""

from __future__ import annotations

import ast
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


# One way through the book (issue 13): symbols that were retired in favour of one notation.
# Each entry: a pattern in a chapter's math, and what replaced it.
RETIRED = {
    r"\\mathbf\{A\}": r"the local connection is \mathbb{A}",
    r"\\omega_\\xi|\\omega_\{\\xi\}": r"the Pfaffian block acting on xi is P_\xi",
    r"\\omega_\\alpha|\\omega_\{\\alpha\}": r"the Pfaffian block acting on alpha_dot is P_\alpha",
    r"\\omega\(\\alpha\)|\\omega\(q\)": r"the Pfaffian constraint matrix is P(\alpha)",
    r"\\xi\^(?:x|y|\\theta)(?![A-Za-z])": r"twist components are \xi_x, \xi_y, \xi_\theta",
    r"(?<![A-Za-z\\])v_x|(?<![A-Za-z\\])v_y": r"twist components are \xi_x, \xi_y (not v_x, v_y)",
    r"\\vec\{A\}": r"a connection vector field is a row of \mathbb{A}: \vec{\mathbb{A}}^{\,k}",
}
SENTENCE = re.compile(r"(?<=[.!?])\s+|\n\s*\n")
CITES_PAPER = re.compile(r"paper.{0,80}?(?:writ|print|notation|symbol|call)|(?:writ|print|notation|symbol|call).{0,80}?paper", re.I | re.S)


def _retired_uses(text: str) -> list[str]:
    """Sentences whose math uses a retired symbol, unless the sentence cites the paper's own notation."""
    found = []
    for sentence in SENTENCE.split(text):
        if CITES_PAPER.search(sentence):
            continue
        for m in MATH.findall(sentence):
            for pattern, replacement in RETIRED.items():
                if re.search(pattern, m):
                    found.append(f"{m.strip()[:60]!r} ({replacement})")
    return found


def _captions(entry: str) -> str:
    """The figure captions of a notebook chapter (stored in the cells' ``mystnb`` metadata)."""
    source = source_of(entry)
    if source.suffix != ".ipynb":
        return ""
    cells = json.loads(source.read_text(encoding="utf-8"))["cells"]
    return "\n\n".join(c["metadata"].get("mystnb", {}).get("figure", {}).get("caption", "") for c in cells)


@pytest.mark.parametrize("entry", sorted(TEXTS))
def test_no_chapter_uses_a_retired_symbol(entry):
    uses = _retired_uses(TEXTS[entry] + "\n\n" + _captions(entry))
    assert not uses, f"{entry} uses retired notation: " + "; ".join(uses[:5])


def test_the_notation_page_uses_the_unified_symbols():
    page = NOTATION_PAGE.read_text(encoding="utf-8")
    for symbol in (r"\mathbb{A}(\alpha)", r"P(\alpha) = [\,P_\xi \;\; P_\alpha\,]", r"\det P_\xi = \tfrac{L}{2}D",
                   r"(\xi_x, \xi_y, \xi_\theta)"):
        assert symbol in page, f"book/notation.md does not define {symbol}"
    glossary = page.split("## Glossary")[1]
    assert not _retired_uses(glossary), "the glossary uses retired notation"


def test_the_retired_symbol_check_can_fail():
    """The check sees a retired symbol outside a sentence about the paper, and spares one inside it."""
    assert _retired_uses(r"The connection $\xi = \mathbf{A}\dot\alpha$ is smooth.")
    assert _retired_uses(r"Solve $\omega_\xi \xi = 0$ for the body velocity.")
    assert not _retired_uses(r"In Section 3 the paper writes $\xi^x$ for $\xi_x$.")
    assert _retired_uses(r"As in the paper, $\omega_\xi$ is invertible.")
    assert not _retired_uses(r"The connection $\xi = \mathbb{A}\dot\alpha$, with $P_\xi$ invertible.")


# The figures and explorers draw their labels with matplotlib mathtext and ipywidgets text:
# the same one notation must hold there, and the angular rate is never omega in a label.
LABEL_MODULES = sorted((ROOT / "lib" / "geomech_book" / "figures").glob("*.py")) + sorted(
    (ROOT / "lib" / "geomech_book" / "explorers").glob("*.py"))
RETIRED_IN_LABELS = dict(RETIRED, **{r"\\omega(?![A-Za-z])": r"the angular rate is \xi_\theta (not \omega)"})


def _string_literals(source: str) -> list[str]:
    """Every string literal of a module; an f-string with its replacement fields as ``{}``."""
    texts = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.JoinedStr):
            texts.append("".join(v.value if isinstance(v, ast.Constant) else "{}" for v in node.values))
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            texts.append(node.value)
    return texts


def _retired_in_labels(source: str) -> list[str]:
    found = []
    for text in _string_literals(source):
        if "ω" in text:
            found.append(f"{text.strip()[:60]!r} (the angular rate is ξ_θ, not ω)")
        for m in re.findall(r"\$[^$\n]+\$", text):
            found += [f"{m[:60]!r} ({why})" for pattern, why in RETIRED_IN_LABELS.items() if re.search(pattern, m)]
    return found


@pytest.mark.parametrize("module", LABEL_MODULES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_no_figure_or_explorer_label_uses_a_retired_symbol(module):
    uses = _retired_in_labels(module.read_text(encoding="utf-8"))
    assert not uses, f"{module.name} labels use retired notation: " + "; ".join(uses[:5])


def test_the_label_check_can_fail():
    """The label check sees retired symbols in plain strings, f-strings and slider descriptions."""
    assert _retired_in_labels('ax.set_xlabel(r"$\\omega$ (rad)")')
    assert _retired_in_labels('t = f"field $\\\\vec{{A}}^{{\\\\,{tex}}}$"')
    assert _retired_in_labels('names = (r"$v_x$", r"$v_y$")')
    assert _retired_in_labels('P = {"omega": ("ξ: ω (rad/s)", -1.0, 1.0)}')
    assert not _retired_in_labels('ax.set_title(r"$\\vec{\\mathbb{A}}^{\\,x}$, $\\xi_\\theta$, $P_\\xi$")')
