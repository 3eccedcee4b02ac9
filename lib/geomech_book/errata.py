r"""The one comparison engine: the paper's statements checked by computation.

For every record of :mod:`geomech_book.paper` (the printed form, transcribed as printed, and a
derivation by :mod:`geomech.symbolic`), :func:`check` decides whether the two agree, entry by
entry of the difference ``d = printed - derived``:

1. **expanded**: sines and cosines of sums are expanded (``expand_trig``), then products; ``d``
   is put over one denominator and its numerator, a polynomial in the sines and cosines of the
   remaining arguments ``a`` and in everything else, is reduced modulo ``sin(a)**2 + cos(a)**2 =
   1`` for each ``a`` (every ``sin(a)**n``, ``n >= 2``, becomes ``sin(a)**(n % 2) * (1 -
   cos(a)**2)**(n // 2)``: the remainder of the division by ``sin(a)**2 + cos(a)**2 - 1``). A
   difference that is now 0 is proven 0 wherever it is defined: equal, **decided by
   simplification** (method ``"simplify"``). A nonzero remainder proves nothing (two arguments
   may be related, as ``theta`` and ``theta/2`` are);
2. **by numbers**: the entries left open are evaluated, both sides, with :data:`DIGITS`-digit
   arithmetic (mpmath) at :data:`N_POINTS` random points (seeded, so the verdict is
   reproducible; positive symbols drawn positive; one compiled function per comparison). A point
   where ``|printed - derived| >`` :data:`TOLERANCE` ``* (1 + |printed| + |derived|)``, or where
   one side is finite and the other is not, proves that they differ (the tolerance is far above
   the rounding of the evaluation, about ``10**-DIGITS`` relative): the entry differs, **decided
   by numeric evaluation**;
3. **proven**: an open entry that agrees at every point is equal only if it is proven so:
   ``sympy.simplify`` is tried (on at most ``MAX_OPS_FOR_SIMPLIFY`` operations), **decided by
   simplification**. An entry it does not prove equal is recorded as equal, decided by numeric
   evaluation: equal at random points is only *probable*; no registered record is decided so
   (``tests/paper`` checks that every equality is proven);
4. a shape mismatch (a matrix where a vector is meant) is **decided by shape**;
5. a ``"reading"`` record (a sentence no computation can check) is **decided by reading**,
   as its ``reading`` says; :func:`check` reports what the record states.

A derivation may leave its last product multiplied out but unsimplified
(:class:`~geomech_book.paper.derivations.Unsimplified`): the engine needs no simplified form,
and the report (:mod:`geomech_book.paper.report`) simplifies only what it shows, the errors.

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
from typing import Sequence

import mpmath
import numpy as np
import sympy as sp

from geomech_book import paper
from geomech_book.paper import Claim, PrintedEquation

__all__ = [
    "Verdict",
    "TOLERANCE",
    "N_POINTS",
    "DIGITS",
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
#: Decimal digits of the numeric comparison's arithmetic (mpmath).
DIGITS = 30
#: Seed of the random points.
SEED = 20240607
#: Differences with more operations than this are not given to ``sympy.simplify`` (step 3).
MAX_OPS_FOR_SIMPLIFY = 80


@dataclasses.dataclass(frozen=True)
class Verdict:
    """The computed verdict on one printed equation.

    Attributes:
        number: the equation's number in :mod:`geomech_book.paper`.
        matches: whether the printed form equals the derived one (or the claim holds).
        method: what decided: ``"simplify"`` (every difference proven 0, steps 1 and 3),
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


def _numerator(d: sp.Expr) -> sp.Expr:
    """The expanded numerator of the expanded ``d`` (``d`` itself if it has no symbolic denominator)."""
    if any(p.exp.is_negative for p in d.atoms(sp.Pow)):
        return sp.expand(sp.fraction(sp.together(d))[0])
    return d


def _pythagorean_reduction(num: sp.Expr) -> sp.Expr:
    """Step 1's reduction: ``num`` modulo ``sin(a)**2 + cos(a)**2 - 1`` for each argument ``a``.

    Every ``sin(a)**n``, ``n >= 2``, becomes ``sin(a)**(n % 2) * (1 - cos(a)**2)**(n // 2)``, which
    for a polynomial in ``sin(a)`` is its remainder on division by ``sin(a)**2 + cos(a)**2 - 1``;
    each replacement is an identity, so a result 0 proves ``num = 0``.
    """
    arguments = {f.args[0] for f in num.atoms(sp.sin, sp.cos) if f.args[0].free_symbols}
    for a in sorted(arguments, key=sp.default_sort_key):
        if num == 0:
            break
        s, c = sp.sin(a), sp.cos(a)
        num = sp.expand(num.replace(
            lambda e: e.is_Pow and e.base == s and e.exp.is_Integer and e.exp >= 2,
            lambda e: s ** (e.exp % 2) * (1 - c ** 2) ** (e.exp // 2)))
    return num


def _simplifies_to_zero(d: sp.Expr) -> bool:
    """Step 3: ``sympy.simplify`` proves ``d = 0`` (on at most :data:`MAX_OPS_FOR_SIMPLIFY` operations)."""
    return sp.count_ops(d) <= MAX_OPS_FOR_SIMPLIFY and sp.simplify(d) == 0


def _numerically_different(pairs: Sequence[tuple], seed: int) -> list:
    """Step 2, for several entries at once: for each pair ``(a, b)``, whether the two differ at one
    of :data:`N_POINTS` seeded random points, evaluated to :data:`DIGITS` digits."""
    if not pairs:
        return []
    syms = sorted(set().union(*(a.free_symbols | b.free_symbols for a, b in pairs)), key=lambda s: s.name)
    values = sp.lambdify(syms, [e for pair in pairs for e in pair], "mpmath")  # one function for all
    rng = np.random.default_rng(seed)
    different = [False] * len(pairs)
    with mpmath.workdps(DIGITS):
        for _ in range(N_POINTS):
            draws = rng.uniform(-2.0, 2.0, len(syms))
            point = [mpmath.mpf(abs(p) if s.is_nonnegative else p) for s, p in zip(syms, draws)]
            both = [mpmath.mpmathify(v) for v in values(*point)]
            for k, (va, vb) in enumerate(zip(both[::2], both[1::2])):
                finite = mpmath.isfinite(va), mpmath.isfinite(vb)
                if finite[0] != finite[1]:
                    different[k] = True  # defined on one side only: they differ here
                elif all(finite) and abs(va - vb) > TOLERANCE * (1 + abs(va) + abs(vb)):
                    different[k] = True
    return different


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
    open_entries = []  # (i, j, printed entry, derived entry, expanded difference): not decided by step 1
    for i in range(a.rows):
        for j in range(a.cols):
            ea, eb = sp.sympify(a[i, j]), sp.sympify(b[i, j])
            d = sp.expand(sp.expand_trig(ea - eb))
            if d != 0 and _pythagorean_reduction(_numerator(d)) != 0:
                open_entries.append((i, j, ea, eb, d))
    different = _numerically_different([(ea, eb) for _, _, ea, eb, _ in open_entries], seed)
    method = "simplify"
    differences = []
    for (i, j, _, _, d), differs in zip(open_entries, different):
        if differs:
            differences.append(_entry_name(i, j, a.shape, blocks))
        if differs or not _simplifies_to_zero(d):
            method = "numeric"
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
