r"""The errata report: LaTeX, tables, the Markdown appendix and the chapters' displays.

Everything here renders the verdicts of the one comparison engine, :mod:`geomech_book.errata`
(:func:`~geomech_book.errata.check`), and computes nothing of its own: the appendix
(:func:`errata_markdown`, ``book/appendix_errata.ipynb``), its tables (:func:`verdict_table`,
:func:`errata_table`, :func:`summary`), and what a chapter shows: :func:`comparison` (one record
beside its derivation), :func:`erratum` (one wrong printed statement, as typeset in the article
and as derived) and :func:`correct_ticks` (one line of ticks for the right ones). The names are
re-exported by :mod:`geomech_book.errata`, where the chapters find them.

Example:
    >>> from geomech_book import errata
    >>> errata.correct_ticks(["(94)"])
    <correct as printed (eqs. (94)): (94)>
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from geomech import symbolic
from geomech_book import paper
from geomech_book.errata import N_POINTS, TOLERANCE, Verdict, check
from geomech_book.paper import PrintedEquation
from geomech_book.paper.derivations import Unsimplified

__all__ = [
    "printed_latex",
    "correct_latex",
    "verdict_table",
    "errata_table",
    "summary",
    "errata_markdown",
    "Comparison",
    "comparison",
    "Erratum",
    "erratum",
    "Ticks",
    "correct_ticks",
]

_METHOD_TEXT = {
    "simplify": "exact simplification of the difference to 0",
    "numeric": f"numeric evaluation at {N_POINTS} random points (tolerance {TOLERANCE:g})",
    "shape": "shape (the two sides are objects of different shapes)",
    "reading": "reading the sentence (no computation can check it)",
}


# ----------------------------------------------------------------------------- LaTeX
def _latex(value) -> str:
    return paper.latex(value)


def printed_latex(eq: PrintedEquation) -> str:
    """LaTeX of the printed form of ``eq`` (with its left-hand side, if recorded).

    Example: for paper eq. (60), ``(\\dot{hg})_{\\dot{x}} = - \\dot{x} \\cos{\\beta} - ...``.
    """
    if eq.kind == "reading":
        return eq.typeset or ""
    body = eq.printed_latex if eq.printed_latex is not None else _latex(eq.printed)
    return f"{eq.lhs_latex} = {body}" if eq.lhs_latex else body


def correct_latex(eq: PrintedEquation) -> str:
    """LaTeX of what the library derives for ``eq``; for a claim, each pair with = or ≠.

    Example: for paper eq. (26), ``T_gL_h = [...] \\neq T_gR_h = [...]`` in an ``aligned``
    environment.
    """
    cache = eq._cache  # type: ignore[attr-defined]
    if "correct_latex" not in cache:
        cache["correct_latex"] = _correct_latex(eq)
    return cache["correct_latex"]


def _shown(value):
    """A derived value as shown: an :class:`~geomech_book.paper.derivations.Unsimplified` product
    simplified (:func:`geomech.symbolic.simplify_matrix`) here, where it is shown, and only here."""
    return symbolic.simplify_matrix(sp.Matrix(value)) if isinstance(value, Unsimplified) else value


def _correct_latex(eq: PrintedEquation) -> str:
    if eq.kind == "reading":
        return ""
    derived = eq.derive()
    if eq.kind == "claim":
        check(eq)  # caches which claims hold
        lines = []
        for claim, ok in zip(derived, eq._cache["claims_hold"]):  # type: ignore[attr-defined]
            rel = "=" if ok else r"\neq"
            lines.append(
                f"& {claim.lhs_label} = {_latex(_shown(claim.lhs))} \\\\ {rel}\\ & {claim.rhs_label} = "
                f"{_latex(_shown(claim.rhs))}"
            )
        return r"\begin{aligned}" + r" \\[1ex] ".join(lines) + r"\end{aligned}"
    body = _latex(_shown(derived))
    return f"{eq.lhs_latex} = {body}" if eq.lhs_latex else body


def _kind_text(eq: PrintedEquation) -> str:
    kind = eq.error_kind or "error not described by the record"
    if eq.inconsistent_with:
        kind += "; inconsistent with the paper's own eq. " + ", ".join(eq.inconsistent_with)
    return kind


# ----------------------------------------------------------------------------- tables
def verdict_table(section: str | None = None) -> list:
    """One dict per registered equation: number, section, description, verdict, decided_by.

    This is the overview table of the errata appendix (paper eqs. (10)-(A16) and whatever later
    chapters register).

    ``verdict`` is ``"correct"`` or ``"error"`` from the computation; ``recorded`` is what the
    record states (``"correct"`` or its ``error_kind``); ``agrees`` tells whether they agree.
    """
    rows = []
    for eq in paper.equations(section):
        v = check(eq)
        rows.append({
            "equation": eq.number,
            "section": eq.section,
            "section_title": paper.SECTIONS[eq.section],
            "description": eq.description,
            "comparison": eq.kind,
            "verdict": "correct" if v.matches else "error",
            "decided_by": v.method,
            "differences": list(v.differences),
            "recorded": "correct" if eq.expects_match else eq.error_kind,
            "agrees": v.matches == eq.expects_match,
        })
    return rows


def errata_table(section: str | None = None) -> list:
    """The errata: one dict per mismatch, then one per typographic correction.

    Each mismatch row has ``equation``, ``section``, ``section_title``, ``description``,
    ``severity`` (``"error"``), ``kind`` (the recorded kind of error, plus the equations of
    the paper it contradicts), ``printed`` and ``correct`` (LaTeX), ``explanation``,
    ``decided_by`` and ``differences``. A mismatch that the record does not describe (its
    ``error_kind`` is ``None``) still gets a row, with a kind and explanation saying so.

    Each typographic row has ``severity == kind == "typographic"``, the correction as
    ``explanation``, and empty ``printed``/``correct``.

    Args:
        section: restrict to one section key of :data:`geomech_book.paper.SECTIONS`.
    """
    errors, typos = [], []
    for eq in paper.equations(section):
        v = check(eq)
        common = {
            "equation": eq.number,
            "section": eq.section,
            "section_title": paper.SECTIONS[eq.section],
            "description": eq.description,
        }
        if not v.matches:
            errors.append({
                **common,
                "severity": "error",
                "kind": _kind_text(eq),
                "printed": printed_latex(eq),
                "correct": correct_latex(eq),
                "explanation": eq.explanation if eq.error_kind else (
                    "UNEXPLAINED: the computation finds a mismatch that the record does not describe."
                ),
                "decided_by": v.method,
                "differences": list(v.differences),
            })
        for fix in eq.typographic_fixes:
            typos.append({
                **common,
                "severity": "typographic",
                "kind": "typographic",
                "printed": "",
                "correct": "",
                "explanation": fix,
                "decided_by": "transcription",
                "differences": [],
            })
    return errors + typos


def summary() -> dict:
    """Counts: equations checked, correct as printed, errors, typographic corrections.

    Also how many verdicts were decided by simplification, by numbers and by shape (of paper
    eqs. (10)-(A16) and any equations registered later).
    """
    rows = verdict_table()
    return {
        "checked": len(rows),
        "correct": sum(r["verdict"] == "correct" for r in rows),
        "errors": sum(r["verdict"] == "error" for r in rows),
        "typographic": sum(len(eq.typographic_fixes) for eq in paper.equations()),
        "decided_by_simplify": sum(r["decided_by"] == "simplify" for r in rows),
        "decided_by_numeric": sum(r["decided_by"] == "numeric" for r in rows),
        "decided_by_shape": sum(r["decided_by"] == "shape" for r in rows),
        "decided_by_reading": sum(r["decided_by"] == "reading" for r in rows),
    }


# ----------------------------------------------------------------------------- markdown
_MD_SPECIAL = str.maketrans({c: "\\" + c for c in "\\`*_[]<>|#"})


def _md(text: str) -> str:
    """Escape plain text for a markdown paragraph or table cell."""
    return text.translate(_MD_SPECIAL)


_PRETTY = (("_{g^{-1}}", "_g⁻¹"), ("^{-1}", "⁻¹"), ("^k", "ᵏ"), ("^i", "ⁱ"), ("^b", "ᵇ"), ("^s", "ˢ"))


def _pretty(text: str) -> str:
    """Plain-text superscripts for descriptions and explanations (``g^{-1}`` -> ``g⁻¹``)."""
    for a, b in _PRETTY:
        text = text.replace(a, b)
    return text


def _display_math(latex: str) -> str:
    return "$$\n" + latex.replace("|", r"\vert ") + "\n$$"


def errata_markdown() -> str:
    r"""The errata appendix as MyST markdown (tables, ``{rubric}``, ``{admonition}``, ``$$``).

    Sections: a summary; an overview table of every checked equation with its computed
    verdict and what decided it; per section of the paper, one admonition per error with the
    printed form, the derived form and the explanation; and a table of the typographic
    corrections. No LaTeX is put in table cells except inline ``$...$`` without ``|``.

    Display it in a notebook with ``IPython.display.Markdown(errata_markdown())`` (the cell
    needs ``mystnb: {markdown_format: myst}`` metadata for Jupyter Book to parse it as MyST).
    """
    counts = summary()
    rows = verdict_table()
    table_rows = errata_table()
    errors = [r for r in table_rows if r["severity"] == "error"]
    typos = [r for r in table_rows if r["severity"] == "typographic"]
    out = []
    out.append(
        f"**{counts['checked']} printed equations checked:** {counts['correct']} agree with "
        f"the derivation, **{counts['errors']} do not**; {counts['typographic']} plainly "
        f"typographic slips were corrected while transcribing. Verdicts decided by "
        f"simplification: {counts['decided_by_simplify']}; by numeric evaluation: "
        f"{counts['decided_by_numeric']}; by shape: {counts['decided_by_shape']}; by reading the "
        f"text (sentences no computation can check): {counts['decided_by_reading']}."
    )
    undescribed = [r["equation"] for r in rows if not r["agrees"]]
    if undescribed:
        out.append(
            ":::{warning}\nThe computed verdict disagrees with the recorded one for "
            + ", ".join(_md(n) for n in undescribed) + ".\n:::"
        )

    out.append("```{rubric} Every equation checked\n```")
    table = ["| Equation | Section | Statement | Verdict | Decided by |", "|---|---|---|---|---|"]
    for r in rows:
        verdict = "correct" if r["verdict"] == "correct" else "**error**"
        table.append(
            f"| {_md(r['equation'])} | {_md(r['section'])} | {_md(_pretty(r['description']))} | "
            f"{verdict} | {_md(_METHOD_WORDS[r['decided_by']])} |"
        )
    out.append("\n".join(table))

    for key in paper.sections():
        section_errors = [r for r in errors if r["section"] == key]
        if not section_errors:
            continue
        out.append(f"```{{rubric}} Errors in {_md(_section_name(key))}\n```")
        for r in section_errors:
            eq = paper.get(r["equation"])
            body = [
                f":::{{admonition}} Eq. {_md(r['equation'])}: {_md(r['kind'])}",
                ":class: error",
                "",
                *_erratum_lines(eq, check(eq)),
                ":::",
            ]
            out.append("\n".join(body))

    if typos:
        out.append("```{rubric} Typographic corrections made in the transcription\n```")
        table = ["| Equation | Section | Correction |", "|---|---|---|"]
        for r in typos:
            fix = r["explanation"].replace("|", r"\vert ")
            table.append(f"| {_md(r['equation'])} | {_md(r['section'])} | {fix} |")
        out.append("\n".join(table))
    return "\n\n".join(out) + "\n"


def _typeset_math(tex: str) -> str:
    """A display as typeset in the article (alignment marks kept) inside ``aligned``."""
    return _display_math(r"\begin{aligned}" + tex + r"\end{aligned}")


def _erratum_lines(eq: PrintedEquation, verdict: Verdict) -> list:
    """Markdown lines of one wrong printed statement: as printed, as derived, and why.

    Shared by the appendix (:func:`errata_markdown`) and the chapters (:func:`erratum`).
    """
    lines = [f"*{_md(_pretty(eq.description))}.* {_md(_pretty(eq.explanation))}", ""]
    if eq.typeset:
        lines += ["As printed in the article:", "", _typeset_math(eq.typeset), ""]
    if eq.kind == "reading":
        lines.append(f"Decided by {_md(_pretty(eq.reading))}.")
        return lines
    fixes = ""
    if eq.typographic_fixes:
        fixes = " (typographic slips corrected: " + "; ".join(eq.typographic_fixes) + ")"
    lines += [f"Transcribed for the computation{fixes}:", "", _display_math(printed_latex(eq)), ""]
    lines += ["Derived with `geomech.symbolic`:", "", _display_math(correct_latex(eq)), ""]
    if eq.kind == "claim":
        where = "the equalities marked ≠ above"
    else:
        where = _md("; ".join(verdict.differences))
    lines.append(f"Differs in: {where}. Decided by: {_md(_METHOD_TEXT[verdict.method])}.")
    return lines


def _section_name(key: str) -> str:
    title = paper.SECTIONS[key]
    return f"Section {key}: {title}" if key[:1].isdigit() else title


# ----------------------------------------------------------------------------- chapters
@dataclasses.dataclass(frozen=True)
class Comparison:
    """A printed equation shown beside its derivation, for display in a chapter.

    In a notebook it renders as MyST markdown (the book sets ``nb_render_markdown_format:
    myst``): the printed form, the derived form and the computed verdict. Its ``repr`` is one
    deterministic line, so nbval can compare it.

    Attributes:
        equation: the :class:`~geomech_book.paper.PrintedEquation`.
        verdict: its computed :class:`~geomech_book.errata.Verdict`.
    """

    equation: PrintedEquation
    verdict: Verdict

    @property
    def matches(self) -> bool:
        return self.verdict.matches

    def _where(self) -> str:
        if self.equation.kind == "claim":
            return "the equalities marked ≠"
        return ", ".join(self.verdict.differences) or "as a whole"

    def __repr__(self) -> str:
        if self.equation.kind == "reading":
            verdict = "right" if self.matches else "wrong"
            return f"<paper {self.equation.number}: {verdict} as printed (decided by reading the text)>"
        if self.matches:
            return f"<paper eq. {self.equation.number}: the printed form equals the derivation>"
        return (f"<paper eq. {self.equation.number}: the printed form differs from the "
                f"derivation ({self._where()})>")

    def _repr_markdown_(self) -> str:
        eq = self.equation
        if eq.kind == "reading":
            verdict = "✔ **Correct**" if self.matches else "✘ **Wrong**"
            return "\n".join([f"{verdict}: paper {_md(eq.number)}.", "", *_erratum_lines(eq, self.verdict)])
        lines = [f"**Paper eq. {eq.number}**: {_md(_pretty(eq.description))}.", ""]
        lines += ["As printed" + (" (typographic slips corrected: " + "; ".join(
            _md(_pretty(f)) if "$" not in f else f for f in eq.typographic_fixes) + ")" if eq.typographic_fixes else "") + ":", ""]
        lines += [_display_math(printed_latex(eq)), ""]
        lines += ["Derived by `geomech`:", "", _display_math(correct_latex(eq)), ""]
        how = _METHOD_TEXT[self.verdict.method]
        if self.matches:
            lines.append(f"✔ **The printed form is correct** (decided by {how}).")
        else:
            where = self._where()
            expl = f" {_md(_pretty(eq.explanation))}" if eq.explanation else ""
            lines.append(f"✘ **The printed form is wrong**: it differs at {where} (decided by {how}).{expl} "
                         "See the {ref}`errata appendix <appendix-errata>`.")
        return "\n".join(lines)


def comparison(number: str) -> Comparison:
    """The printed equation ``number`` beside its derivation, with the computed verdict.

    Example:
        >>> from geomech_book import errata
        >>> errata.comparison("(94)")
        <paper eq. (94): the printed form equals the derivation>

    Args:
        number: a registered equation number, e.g. ``"(13)"``.

    Raises:
        KeyError: if ``number`` is not registered.
    """
    eq = paper.get(number)
    return Comparison(eq, check(eq))


@dataclasses.dataclass(frozen=True)
class Erratum:
    """One wrong printed statement of the paper, for display in a chapter.

    In a notebook it renders as Markdown: the paper's typeset form as printed (typos
    included), the transcription the computation uses, the derived form, and what differs.
    Its ``repr`` is one deterministic line, so nbval can compare it.

    Attributes:
        equation: the :class:`~geomech_book.paper.PrintedEquation`.
        verdict: its computed :class:`~geomech_book.errata.Verdict` (``matches`` is False).
    """

    equation: PrintedEquation
    verdict: Verdict

    def __repr__(self) -> str:
        eq = self.equation
        return f"<erratum: paper {_label(eq)} ({eq.error_kind}); see the errata appendix>"

    def _repr_markdown_(self) -> str:
        eq = self.equation
        head = f"✘ **Paper {_md(_label(eq))} is wrong** ({_md(eq.error_kind or 'error')})."
        tail = "See the {ref}`errata appendix <appendix-errata>`."
        return "\n".join([head, "", *_erratum_lines(eq, self.verdict), "", tail])


def _label(eq: PrintedEquation) -> str:
    return f"eq. {eq.number}" if eq.number[1:2].isdigit() or eq.number[1:2] == "A" else eq.number


def erratum(number: str) -> Erratum:
    r"""Show one wrong printed statement in a chapter: as printed and as derived.

    Example:
        >>> from geomech_book import errata
        >>> errata.erratum("(58)")
        <erratum: paper eq. (58) (sign error); see the errata appendix>
        >>> errata.erratum("(94)")
        Traceback (most recent call last):
        ...
        ValueError: erratum: paper eq. (94) is correct as printed; show it with correct_ticks

    Args:
        number: a registered number, e.g. ``"(58)"`` or ``"(S2.8) force-free"``.

    Returns:
        An :class:`Erratum` (display it, or let it be the cell's last value).

    Raises:
        KeyError: if ``number`` is not registered.
        ValueError: if the statement is correct as printed.
    """
    eq = paper.get(number)
    verdict = check(eq)
    if verdict.matches:
        raise ValueError(f"erratum: paper eq. {number} is correct as printed; show it with correct_ticks")
    return Erratum(eq, verdict)


@dataclasses.dataclass(frozen=True)
class Ticks:
    """One compact line of ticks for printed statements that are right.

    Renders as one Markdown line, ``✔ (10) ✔ (11) ...``, with how the verdicts were decided;
    its ``repr`` is one deterministic line.

    Attributes:
        numbers: the registered numbers, in the paper's order.
        caption: what the line covers, e.g. ``"Section 2.4"``.
    """

    numbers: tuple
    caption: str

    def __repr__(self) -> str:
        return f"<correct as printed ({self.caption}): {', '.join(self.numbers)}>"

    def _repr_markdown_(self) -> str:
        methods = sorted({check(n).method for n in self.numbers})
        how = "; ".join(_METHOD_WORDS[m] for m in methods)
        ticks = " ".join(f"✔\u00a0{_md(n)}" for n in self.numbers)
        return (f"**Correct as printed** ({_md(self.caption)}, decided by {how}): {ticks}. "
                "Every verdict is in the {ref}`errata appendix <appendix-errata>`.")


_METHOD_WORDS = {
    "simplify": "simplification",
    "numeric": f"numbers at {N_POINTS} random points",
    "shape": "shape",
    "reading": "reading the text",
}


def correct_ticks(section_or_numbers) -> Ticks:
    """The printed statements of a section (or a list of numbers) that are right, as one line.

    Example:
        >>> from geomech_book import errata
        >>> errata.correct_ticks("2.4")
        <correct as printed (Section 2.4): (11), (13), (14), (16), (17), (19), (20), (21)>
        >>> errata.correct_ticks(["(94)", "(98)"])
        <correct as printed (eqs. (94), (98)): (94), (98)>

    Args:
        section_or_numbers: a section key of :data:`geomech_book.paper.SECTIONS` (e.g.
            ``"2.9"``: every right record of the section), or a list of registered numbers
            (each must be right).

    Returns:
        A :class:`Ticks` line.

    Raises:
        KeyError: if a number is not registered.
        ValueError: if the section is unknown, has no right record, or a listed number is
            wrong as printed (show that one with :func:`erratum`).
    """
    if isinstance(section_or_numbers, str):
        rows = [eq.number for eq in paper.equations(section_or_numbers) if check(eq).matches]
        if not rows:
            raise ValueError(f"correct_ticks: section {section_or_numbers!r} has no record correct as printed")
        return Ticks(tuple(rows), f"Section {section_or_numbers}")
    numbers = list(section_or_numbers)
    if not numbers or not all(isinstance(n, str) for n in numbers):
        raise ValueError("correct_ticks: expected a section key or a non-empty list of equation numbers")
    wrong = [n for n in numbers if not check(n).matches]
    if wrong:
        raise ValueError(f"correct_ticks: {', '.join(wrong)} is wrong as printed; show it with erratum")
    return Ticks(tuple(numbers), "eqs. " + ", ".join(numbers))
