r"""The paper's equations checked by computation, and the generated errata appendix.

For every record of :mod:`geomech_book.paper` (the printed form, transcribed as printed, and a
derivation by :mod:`geomech.symbolic`), :func:`check` decides whether the two agree:

1. entry by entry, the difference ``printed - derived`` is expanded (``expand_trig`` then
   ``expand``) and, if that does not already give 0, simplified with ``sympy.simplify``; an
   entry reduced to 0 is equal, **decided by simplify**;
2. an entry that simplify cannot reduce to 0 is evaluated at :data:`N_POINTS` random points
   (seeded, so the verdict is reproducible); it is equal if ``|printed - derived| <=``
   :data:`TOLERANCE` ``* (1 + |printed| + |derived|)`` at every point, and different
   otherwise, **decided by numeric evaluation** (a point where the two differ is a proof that
   they differ, up to rounding);
3. a shape mismatch (a matrix where a vector is meant) is **decided by shape**.

A ``"claim"`` record (paper eq. (26), (64), (87), the labels of (95), ...) holds if every one of
its :class:`~geomech_book.paper.Claim` pairs is equal in this sense.

:func:`errata_table` lists the mismatches (and, as low-severity rows, the typographic
corrections made in the transcriptions); :func:`errata_markdown` renders them as MyST markdown
for the book's appendix (``book/appendix_errata.ipynb``).

Example:
    >>> from geomech_book import errata
    >>> errata.check("(94)").matches
    True
    >>> v = errata.check("(58)")
    >>> v.matches, v.differences
    (False, ('entry (1, 3)',))
"""

from __future__ import annotations

import dataclasses
import math
from typing import Sequence

import numpy as np
import sympy as sp

from geomech_book import paper
from geomech_book.paper import Claim, PrintedEquation

__all__ = [
    "Verdict",
    "TOLERANCE",
    "N_POINTS",
    "compare",
    "check",
    "check_all",
    "verdict_table",
    "errata_table",
    "errata_markdown",
    "summary",
    "printed_latex",
    "correct_latex",
    "Comparison",
    "comparison",
]

#: Relative tolerance of the numeric comparison (see the module docstring).
TOLERANCE = 1e-12
#: Number of random points of the numeric comparison.
N_POINTS = 6
#: Seed of the random points.
SEED = 20240607
#: Expressions with more operations than this skip ``sympy.simplify`` and go to numbers.
MAX_OPS_FOR_SIMPLIFY = 80

_METHOD_TEXT = {
    "simplify": "sympy simplification of the difference to 0",
    "numeric": f"numeric evaluation at {N_POINTS} random points (tolerance {TOLERANCE:g})",
    "shape": "shape (the two sides are objects of different shapes)",
}


@dataclasses.dataclass(frozen=True)
class Verdict:
    """The computed verdict on one printed equation.

    Attributes:
        number: the equation's number in :mod:`geomech_book.paper`.
        matches: whether the printed form equals the derived one (or the claim holds).
        method: what decided: ``"simplify"`` (every difference simplified to 0),
            ``"numeric"`` (some difference was decided by numbers) or ``"shape"``.
        differences: where printed and derived differ, e.g. ``("entry (1, 3)",)``.
    """

    number: str
    matches: bool
    method: str
    differences: tuple = ()


# ----------------------------------------------------------------------------- comparison
def _to_matrix(value, what: str) -> sp.Matrix:
    if isinstance(value, sp.MatrixBase):
        return sp.Matrix(value)
    if isinstance(value, sp.MatrixExpr):
        done = value.doit()
        if isinstance(done, sp.MatrixBase):
            return sp.Matrix(done)
        raise TypeError(f"compare: {what} is a symbolic matrix expression ({value}); "
                        "give explicit matrices")
    if isinstance(value, sp.Basic) or isinstance(value, (int, float)):
        value = sp.sympify(value)
        if isinstance(value, sp.Basic) and value.is_Relational:
            raise TypeError(f"compare: {what} is a relation ({value}), not a value")
        return sp.Matrix([[value]])
    raise TypeError(f"compare: {what} must be a sympy expression or Matrix, got {type(value).__name__}")


def _entry_name(i: int, j: int, shape: tuple, blocks: Sequence[str]) -> str:
    rows, cols = shape
    if rows == 1 and cols == 1:
        return "value"
    if blocks:
        width = cols // len(blocks)
        return f"{blocks[j // width]}, entry ({i + 1}, {j % width + 1})"
    if rows == 1 or cols == 1:
        return f"component {max(i, j) + 1}"
    return f"entry ({i + 1}, {j + 1})"


def _symbolically_zero(d: sp.Expr) -> bool:
    if d == 0:
        return True
    e = sp.expand(sp.expand_trig(d))
    if e == 0:
        return True
    if sp.count_ops(e) > MAX_OPS_FOR_SIMPLIFY:
        return False
    return sp.simplify(e) == 0


def _numerically_equal(a: sp.Expr, b: sp.Expr, seed: int) -> bool:
    syms = sorted((a - b).free_symbols | a.free_symbols | b.free_symbols, key=lambda s: s.name)
    fa = sp.lambdify(syms, a, "math")
    fb = sp.lambdify(syms, b, "math")
    rng = np.random.default_rng(seed)
    for _ in range(N_POINTS):
        point = [float(p) for p in rng.uniform(-2.0, 2.0, len(syms))]
        va, vb = complex(fa(*point)), complex(fb(*point))
        if not (math.isfinite(abs(va)) and math.isfinite(abs(vb))):
            return False
        if abs(va - vb) > TOLERANCE * (1.0 + abs(va) + abs(vb)):
            return False
    return True


def compare(printed, derived, *, blocks: Sequence[str] = (), seed: int = SEED) -> tuple:
    """Compare a printed value with a derived one, entry by entry (see the module docstring).

    This is the comparison behind every verdict on paper eqs. (10)-(98) and (A2)-(A16); for
    example the printed (58) and ``d/dt (h g(t))`` differ only in ``"entry (1, 3)"``.

    Args:
        printed: a sympy expression or Matrix (unevaluated products are evaluated).
        derived: a sympy expression or Matrix.
        blocks: names of side-by-side blocks, used in the names of differing entries.
        seed: seed of the random points of the numeric comparison.

    Returns:
        ``(matches, method, differences)`` as in :class:`Verdict`.

    Raises:
        TypeError: if either side is not a sympy expression or explicit Matrix.
    """
    a = _to_matrix(printed, "printed")
    b = _to_matrix(derived, "derived")
    if a.shape != b.shape:
        return False, "shape", (f"shape {a.shape[0]}x{a.shape[1]} against {b.shape[0]}x{b.shape[1]}",)
    method = "simplify"
    differences = []
    for i in range(a.rows):
        for j in range(a.cols):
            ea, eb = sp.sympify(a[i, j]), sp.sympify(b[i, j])
            if _symbolically_zero(ea - eb):
                continue
            method = "numeric"
            if not _numerically_equal(ea, eb, seed + 7919 * i + 104729 * j):
                differences.append(_entry_name(i, j, a.shape, blocks))
    return not differences, method, tuple(differences)


def _check_claims(claims: Sequence[Claim]) -> tuple:
    methods, differences = [], []
    for claim in claims:
        ok, method, _ = compare(claim.lhs, claim.rhs)
        methods.append(method)
        if not ok:
            differences.append(f"{claim.lhs_label} ≠ {claim.rhs_label}")
    method = "shape" if "shape" in methods and differences else (
        "numeric" if "numeric" in methods else "simplify")
    return not differences, method, tuple(differences)


def check(eq) -> Verdict:
    """The computed verdict on one registered equation (cached on the record).

    For an ``"equality"`` record the printed form (e.g. paper eq. (94), ``Ad_g``) is compared
    with the derivation; for a ``"claim"`` (e.g. eq. (26), ``T_gL_h = T_gR_h``) every derived
    :class:`~geomech_book.paper.Claim` pair is compared.

    Args:
        eq: a :class:`~geomech_book.paper.PrintedEquation` or its number, e.g. ``"(58)"``.

    Returns:
        A :class:`Verdict`.

    Raises:
        KeyError: if ``eq`` is a number that is not registered.
        TypeError: if ``eq`` is neither a record nor a string.
    """
    if isinstance(eq, str):
        eq = paper.get(eq)
    if not isinstance(eq, PrintedEquation):
        raise TypeError(f"check: expected a PrintedEquation or its number, got {type(eq).__name__}")
    cache = eq._cache  # type: ignore[attr-defined]
    if "verdict" not in cache:
        derived = eq.derive()
        if eq.kind == "claim":
            ok, method, diffs = _check_claims(derived)
        else:
            ok, method, diffs = compare(eq.printed_value(), derived, blocks=eq.blocks)
        cache["verdict"] = Verdict(eq.number, ok, method, diffs)
    return cache["verdict"]


def check_all(section: str | None = None) -> list:
    """Verdicts on every registered equation (optionally of one section), in order.

    Args:
        section: a key of :data:`geomech_book.paper.SECTIONS` (``"2.9"`` for eqs. (50)-(81)).
    """
    return [check(eq) for eq in paper.equations(section)]


# ----------------------------------------------------------------------------- LaTeX
def _latex(value) -> str:
    return paper.latex(value)


def printed_latex(eq: PrintedEquation) -> str:
    """LaTeX of the printed form of ``eq`` (with its left-hand side, if recorded).

    Example: for paper eq. (60), ``(\\dot{hg})_{\\dot{x}} = - \\dot{x} \\cos{\\beta} - ...``.
    """
    body = eq.printed_latex if eq.printed_latex is not None else _latex(eq.printed)
    return f"{eq.lhs_latex} = {body}" if eq.lhs_latex else body


def correct_latex(eq: PrintedEquation) -> str:
    """LaTeX of what the library derives for ``eq``; for a claim, each pair with = or ≠.

    Example: for paper eq. (26), ``T_gL_h = [...] \\neq T_gR_h = [...]`` in an ``aligned``
    environment.
    """
    derived = eq.derive()
    if eq.kind == "claim":
        lines = []
        for claim in derived:
            ok, _, _ = compare(claim.lhs, claim.rhs)
            rel = "=" if ok else r"\neq"
            lines.append(
                f"& {claim.lhs_label} = {_latex(claim.lhs)} \\\\ {rel}\\ & {claim.rhs_label} = "
                f"{_latex(claim.rhs)}"
            )
        return r"\begin{aligned}" + r" \\[1ex] ".join(lines) + r"\end{aligned}"
    body = _latex(derived)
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
    errors = [r for r in errata_table() if r["severity"] == "error"]
    typos = [r for r in errata_table() if r["severity"] == "typographic"]
    out = []
    out.append(
        f"**{counts['checked']} printed equations checked:** {counts['correct']} agree with "
        f"the derivation, **{counts['errors']} do not**; {counts['typographic']} plainly "
        f"typographic slips were corrected while transcribing. Verdicts decided by "
        f"simplification: {counts['decided_by_simplify']}; by numeric evaluation: "
        f"{counts['decided_by_numeric']}; by shape: {counts['decided_by_shape']}."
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
            f"{verdict} | {_md(r['decided_by'])} |"
        )
    out.append("\n".join(table))

    for key in paper.sections():
        section_errors = [r for r in errors if r["section"] == key]
        if not section_errors:
            continue
        out.append(f"```{{rubric}} Errors in {_md(_section_name(key))}\n```")
        for r in section_errors:
            eq = paper.get(r["equation"])
            if eq.kind == "claim":
                where = "the equalities marked ≠ above"
            else:
                where = _md("; ".join(r["differences"]))
            body = [
                f":::{{admonition}} Eq. {_md(r['equation'])}: {_md(r['kind'])}",
                ":class: error",
                "",
                f"*{_md(_pretty(r['description']))}.* {_md(_pretty(r['explanation']))}",
                "",
                "Printed:",
                "",
                _display_math(r["printed"]),
                "",
                "Derived with `geomech.symbolic`:",
                "",
                _display_math(r["correct"]),
                "",
                f"Differs in: {where}. Decided by: "
                f"{_md(_METHOD_TEXT[r['decided_by']])}.",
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
        verdict: its computed :class:`Verdict`.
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
        if self.matches:
            return f"<paper eq. {self.equation.number}: the printed form equals the derivation>"
        return (f"<paper eq. {self.equation.number}: the printed form differs from the "
                f"derivation ({self._where()})>")

    def _repr_markdown_(self) -> str:
        eq = self.equation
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
