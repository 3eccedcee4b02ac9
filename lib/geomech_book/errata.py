r"""The one comparison engine: the paper's statements checked by computation.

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
3. a shape mismatch (a matrix where a vector is meant) is **decided by shape**;
4. a ``"reading"`` record (a sentence no computation can check) is **decided by reading**,
   as its ``reading`` says; :func:`check` reports what the record states.

A ``"claim"`` record (paper eq. (26), (64), (87), the labels of (95), ...) holds if every one of
its :class:`~geomech_book.paper.Claim` pairs is equal in this sense.

The report (LaTeX, tables, the Markdown appendix ``book/appendix_errata.ipynb`` and the
chapters' displays) lives apart, in :mod:`geomech_book.paper.report`; its names
(``errata_markdown``, ``verdict_table``, ``summary``, ``comparison``, ``erratum``,
``correct_ticks``, ...) are re-exported here for the chapters.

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
    "Erratum",
    "erratum",
    "Ticks",
    "correct_ticks",
]

#: Relative tolerance of the numeric comparison (see the module docstring).
TOLERANCE = 1e-12
#: Number of random points of the numeric comparison.
N_POINTS = 6
#: Seed of the random points.
SEED = 20240607
#: Expressions with more operations than this skip ``sympy.simplify`` and go to numbers.
MAX_OPS_FOR_SIMPLIFY = 80



@dataclasses.dataclass(frozen=True)
class Verdict:
    """The computed verdict on one printed equation.

    Attributes:
        number: the equation's number in :mod:`geomech_book.paper`.
        matches: whether the printed form equals the derived one (or the claim holds).
        method: what decided: ``"simplify"`` (every difference simplified to 0),
            ``"numeric"`` (some difference was decided by numbers), ``"shape"``, or
            ``"reading"`` (a sentence no computation can check; the record's ``reading`` says
            how it was decided).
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
    """``(matches, method, differences, holds)``, ``holds`` telling which claims hold."""
    methods, differences, holds = [], [], []
    for claim in claims:
        ok, method, _ = compare(claim.lhs, claim.rhs)
        methods.append(method)
        holds.append(ok)
        if not ok:
            differences.append(f"{claim.lhs_label} ≠ {claim.rhs_label}")
    method = "shape" if "shape" in methods and differences else (
        "numeric" if "numeric" in methods else "simplify")
    return not differences, method, tuple(differences), tuple(holds)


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
    if "verdict" not in cache and eq.kind == "reading":
        differences = () if eq.expects_match else ("the sentence as printed",)
        cache["verdict"] = Verdict(eq.number, eq.expects_match, "reading", differences)
    if "verdict" not in cache:
        derived = eq.derive()
        if eq.kind == "claim":
            ok, method, diffs, cache["claims_hold"] = _check_claims(derived)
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


# ----------------------------------------------------------------------------- the report
#: The names of :mod:`geomech_book.paper.report` that the chapters find here.
_REPORT_NAMES = (
    "printed_latex", "correct_latex", "verdict_table", "errata_table", "summary", "errata_markdown",
    "Comparison", "comparison", "Erratum", "erratum", "Ticks", "correct_ticks",
)


def __getattr__(name: str):
    """The report's names (rendering lives apart from the engine, in geomech_book.paper.report)."""
    if name in _REPORT_NAMES:
        from geomech_book.paper import report

        return getattr(report, name)
    raise AttributeError(f"module 'geomech_book.errata' has no attribute {name!r}")
