r"""The paper's printed equations, transcribed as data and paired with their derivations.

Each :class:`PrintedEquation` holds one equation of "Mathematical Modeling of Robotic
Locomotion Systems" (its section modules, listed in :data:`EXTENSION_MODULES`, register them)
**exactly as printed**, as a sympy object built from the shared symbols of this module, and a
``derived`` callable that computes the same quantity from first principles with
:mod:`geomech.symbolic` (products, inverses, Jacobians, time derivatives, conjugation, the
matrix exponential) without ever typing the closed form in.

Only plainly typographic slips are corrected in a transcription (``cos θβ`` for ``cos β``,
``sin θ(θ+β)`` for ``sin(θ+β)``, ``x sin θ θ`` for ``x sin θ``, ``z_2^b`` for ``ξ_2^b``), and
every such correction is listed in the record's ``typographic_fixes``. Everything else, sign
errors included, is transcribed as printed, so that :mod:`geomech_book.errata` finds it by
computation. The record also states what the author of the record concluded after seeing the
derivation (``error_kind`` and ``explanation``); ``tests/paper/test_paper_equations.py`` checks that
this conclusion agrees with the computed verdict, so a change in either the transcription or
the library is caught.

The subsystem, by the paper's sections (each module listed once, in :data:`EXTENSION_MODULES`):

* this module: the record type, the registry and the section titles, nothing else;
* the transcriptions: :mod:`~geomech_book.paper.se2` (Sections 2.3-2.4),
  :mod:`~geomech_book.paper.velocities` (Sections 2.7-2.10), :mod:`~geomech_book.paper.appendices`
  (Appendices A-C), :mod:`~geomech_book.paper.manifolds` (Section 2.6),
  :mod:`~geomech_book.paper.exponential` (Section 2.8, Appendices A-B),
  :mod:`~geomech_book.paper.lifted` (Sections 2.7, 2.9-2.10), :mod:`~geomech_book.paper.adjoint`
  (Section 2.10), :mod:`~geomech_book.paper.snake` (Sections 3-4, Appendix D),
  :mod:`~geomech_book.paper.statements` (the sentences of Sections 2-3.3 that the chapters
  discuss);
* the shared parts: :mod:`~geomech_book.paper.symbols` (the symbols),
  :mod:`~geomech_book.paper.transcribe` (the helpers that write a printed matrix and register
  a record), :mod:`~geomech_book.paper.derivations` (the shared, cached derivations) and
  :mod:`~geomech_book.paper.printed_tex` (each tagged display as typeset in the article, typos
  included: :attr:`PrintedEquation.typeset`).

A record is registered in one way: every section module calls
:func:`geomech_book.paper.transcribe.add`, which calls :func:`register` once (and, when the
module is imported again, returns the record already registered); sections are added with
:func:`register_section`.
:mod:`geomech_book.errata` is the one comparison engine, and renders the report.

Example:
    >>> from geomech_book import paper
    >>> eq = paper.get("(58)")
    >>> eq.error_kind
    'sign error'
    >>> eq.printed[0, 2]
    -xdot*cos(beta) - ydot*sin(beta)
"""

from __future__ import annotations

import dataclasses
import importlib
from typing import Callable, Union

import sympy as sp

from geomech_book.paper import printed_tex

__all__ = [
    "Claim",
    "PrintedEquation",
    "COMPARISON_KINDS",
    "ERROR_KINDS",
    "EXTENSION_MODULES",
    "SECTIONS",
    "register",
    "registered",
    "register_section",
    "latex",
    "unregister",
    "equations",
    "get",
    "sections",
    # shared symbols
    "x", "y", "theta", "u", "v", "beta", "x1", "y1", "t",
    "xdot", "ydot", "thetadot", "xi_x", "xi_y", "xi_theta", "xi_s", "xi_b",
    "p_bx", "p_by", "delta_x", "delta_y", "delta_theta",
]

from geomech_book.paper.symbols import (  # noqa: F401  (the shared symbols, re-exported)
    x, y, theta, u, v, beta, x1, y1, t, xdot, ydot, thetadot, xi_x, xi_y, xi_theta, xi_s, xi_b,
    p_bx, p_by, delta_x, delta_y, delta_theta,
)

# ----------------------------------------------------------------------------- the record type
#: The ways a record is compared, ``"equality"`` (the printed expression must equal the derived
#: one, entry by entry) or ``"claim"`` (the printed text asserts that some quantities are equal;
#: ``derived`` returns them as :class:`Claim` pairs, each derived by the library), or
#: ``"reading"`` (a sentence of the text that no computation can check, such as loose wording;
#: the record's ``reading`` says how its verdict was decided, and ``printed``/``derived`` are
#: ``None``).
COMPARISON_KINDS = ("equality", "claim", "reading")

#: The vocabulary of ``error_kind`` (several may be joined with ``"; "``).
ERROR_KINDS = (
    "sign error",
    "wrong entry",
    "missing term",
    "transposed",
    "wrong exponent",
    "wrong label",
    "false claim",
    "garbled",
    "loose wording",
)

Printable = Union[sp.Basic, sp.MatrixBase]


@dataclasses.dataclass(frozen=True)
class Claim:
    """One equality asserted by the paper, with both sides derived by the library.

    Attributes:
        lhs_label: LaTeX name of the left side (e.g. ``r"T_g L_h"``).
        lhs: its value, derived by :mod:`geomech.symbolic`.
        rhs_label: LaTeX name of the right side.
        rhs: its value, derived by :mod:`geomech.symbolic`.
    """

    lhs_label: str
    lhs: Printable
    rhs_label: str
    rhs: Printable

    def __post_init__(self):
        for name in ("lhs_label", "rhs_label"):
            if not isinstance(getattr(self, name), str):
                raise TypeError(f"Claim: {name} must be a LaTeX string")
        for name in ("lhs", "rhs"):
            if not isinstance(getattr(self, name), (sp.Basic, sp.MatrixBase)):
                raise TypeError(f"Claim: {name} must be a sympy expression or Matrix")


@dataclasses.dataclass(frozen=True, eq=False)
class PrintedEquation:
    r"""A printed equation of the paper, as data.

    Attributes:
        number: the paper's tag, e.g. ``"(13)"`` or ``"(A12)"``; a suffix after a space names a
            part of an equation (``"(95) braces"``). Unique in the registry.
        section: a key of :data:`SECTIONS` (``"2.4"``, ``"A"``, ...).
        description: what the equation states, in a few words.
        printed: the printed expression, exactly as printed up to ``typographic_fixes``
            (unevaluated products and derivatives are kept as printed and evaluated with
            ``doit()`` for the comparison).
        derived: a zero-argument callable computing the same quantity from first principles
            with :mod:`geomech.symbolic`; for ``kind == "claim"`` it returns a sequence of
            :class:`Claim`. A last product may be left unsimplified
            (:class:`~geomech_book.paper.derivations.Unsimplified`): it is simplified where shown.
        kind: ``"equality"`` or ``"claim"`` (see :data:`COMPARISON_KINDS`).
        typographic_fixes: each plainly typographic slip corrected in the transcription.
        error_kind: ``None`` if the record's author found the printed form correct, else a
            ``"; "``-joined subset of :data:`ERROR_KINDS`.
        explanation: one line on what is wrong (required when ``error_kind`` is set).
        lhs_latex: LaTeX of the printed left-hand side (e.g. ``r"(\dot{hg})_{\dot{x}}"``).
        printed_latex: LaTeX to show instead of ``sympy.latex(printed)`` (for brace labels).
        inconsistent_with: tags of registered equations of the paper that state the same
            quantity correctly (checked by the tests).
        blocks: names of equal-width matrices printed side by side in ``printed`` (e.g.
            ``("g⁻¹", "ξ̂ˢ", "g")``), used to name differing entries.
        as_printed: the LaTeX of the statement as typeset in the article, typos included, for
            a record without a tag of its own (a sentence, a brace label); a tagged record
            finds its display in :data:`geomech_book.paper.printed_tex.AS_PRINTED`.
        reading: for ``kind == "reading"``, how the verdict was decided, in words.
    """

    number: str
    section: str
    description: str
    printed: Printable
    derived: Callable[[], object]
    kind: str = "equality"
    typographic_fixes: tuple = ()
    error_kind: str | None = None
    explanation: str = ""
    lhs_latex: str = ""
    printed_latex: str | None = None
    inconsistent_with: tuple = ()
    blocks: tuple = ()
    as_printed: str | None = None
    reading: str = ""

    def __post_init__(self):
        if not isinstance(self.number, str) or not self.number.startswith("("):
            raise ValueError(
                f"PrintedEquation: number must be a string like '(13)', got {self.number!r}"
            )
        if self.kind not in COMPARISON_KINDS:
            raise ValueError(
                f"PrintedEquation {self.number}: kind must be one of {COMPARISON_KINDS}, "
                f"got {self.kind!r}"
            )
        if self.kind == "reading":
            if self.printed is not None or self.derived is not None or not self.reading.strip():
                raise ValueError(
                    f"PrintedEquation {self.number}: a reading record has printed = derived = None "
                    "and says in `reading` how its verdict was decided"
                )
        elif not isinstance(self.printed, (sp.Basic, sp.MatrixBase)):
            raise TypeError(
                f"PrintedEquation {self.number}: printed must be a sympy expression or Matrix, "
                f"got {type(self.printed).__name__}"
            )
        if isinstance(self.printed, sp.MatrixBase) and not isinstance(self.printed, sp.ImmutableMatrix):
            object.__setattr__(self, "printed", sp.ImmutableMatrix(self.printed))
        if self.kind != "reading" and not callable(self.derived):
            raise TypeError(f"PrintedEquation {self.number}: derived must be callable")
        fixes = self.typographic_fixes
        if isinstance(fixes, str) or not all(isinstance(f, str) for f in fixes):
            raise TypeError(
                f"PrintedEquation {self.number}: typographic_fixes must be a sequence of strings"
            )
        object.__setattr__(self, "typographic_fixes", tuple(fixes))
        object.__setattr__(self, "inconsistent_with", tuple(self.inconsistent_with))
        object.__setattr__(self, "blocks", tuple(self.blocks))
        if self.blocks:
            cols = getattr(self.printed, "shape", (1, 1))[1]
            if cols % len(self.blocks):
                raise ValueError(
                    f"PrintedEquation {self.number}: {cols} columns cannot be split into "
                    f"{len(self.blocks)} blocks"
                )
        if self.error_kind is not None:
            parts = [p.strip() for p in self.error_kind.split(";")]
            unknown = [p for p in parts if p not in ERROR_KINDS]
            if unknown:
                raise ValueError(
                    f"PrintedEquation {self.number}: unknown error kind(s) {unknown}; "
                    f"use {ERROR_KINDS}"
                )
            if not self.explanation.strip():
                raise ValueError(
                    f"PrintedEquation {self.number}: an explanation is required with an error_kind"
                )
        object.__setattr__(self, "_cache", {})

    @property
    def tag(self) -> str:
        """The paper's equation tag alone, e.g. ``"(95)"`` for ``"(95) braces"``."""
        return self.number.split(" ")[0]

    @property
    def typeset(self) -> str | None:
        r"""The LaTeX of the statement as typeset in the article (typos included), or None.

        ``as_printed`` if the record has one, else the display tagged ``tag`` in
        :data:`geomech_book.paper.printed_tex.AS_PRINTED`.

        Example:
            >>> from geomech_book import paper
            >>> paper.get("(94)").typeset.splitlines()[0]
            'A d_{g}=\\left(\\begin{array}{ccc}'
        """
        if self.as_printed is not None:
            return self.as_printed
        return printed_tex.AS_PRINTED.get(self.tag)

    @property
    def expects_match(self) -> bool:
        """Whether the record's author found the printed form correct (``error_kind is None``)."""
        return self.error_kind is None

    def printed_value(self):
        """The printed expression with unevaluated products/derivatives evaluated (``doit``)."""
        return self.printed.doit() if hasattr(self.printed, "doit") else self.printed

    def derive(self):
        """The derived quantity (cached): an expression/Matrix, or a list of :class:`Claim`."""
        cache = self._cache  # type: ignore[attr-defined]
        if "derived" not in cache:
            if self.kind == "reading":
                raise TypeError(f"PrintedEquation {self.number}: a reading record has nothing to derive")
            value = self.derived()
            if self.kind == "claim":
                value = list(value) if isinstance(value, (list, tuple)) else None
                if not value or not all(isinstance(c, Claim) for c in value):
                    raise TypeError(
                        f"PrintedEquation {self.number}: a claim's derived() must return "
                        "a non-empty sequence of Claim"
                    )
            elif not isinstance(value, (sp.Basic, sp.MatrixBase)):
                raise TypeError(
                    f"PrintedEquation {self.number}: derived() must return a sympy expression "
                    f"or Matrix, got {type(value).__name__}"
                )
            cache["derived"] = value
        return cache["derived"]


# ----------------------------------------------------------------------------- the registry
#: The paper's section keys and titles, in the paper's order (the errata appendix lists them so).
SECTIONS: dict = {
    "2": "Materials and methods",
    "2.1": "Definition of manifold",
    "2.2": "Fundamental configuration blocks and operations within the configuration space",
    "2.3": "Lie groups",
    "2.4": "The special Euclidean group SE(2)",
    "2.5": "Function, curve, and vectors on the manifold",
    "2.6": "Velocities of the mechanical systems and tangent spaces",
    "2.7": "Lifted actions with vectors in the tangent manifold",
    "2.8": "Velocities of a rigid body",
    "2.9": "Left- and right-lifted actions",
    "2.10": "Spatial velocity and its determination using adjoint operators",
    "3": "Results: the three-link kinematic snake",
    "3.1": "Calculation of the position of the coordinate systems of the symmetric three-link kinematic snake",
    "3.2": "Calculation of local velocities of a three-link kinematic snake",
    "3.3": "Depiction of local connections using vector fields",
    "4": "Conclusions",
    "A": "Appendix A (the Lie algebra element)",
    "B": "Appendix B (the exponential map)",
    "C": "Appendix C (body and spatial velocity by conjugation)",
    "D": "Appendix D (link frames and local velocities of the three-link snake)",
}

#: The registry's one list of the modules that transcribe the paper, one per part of it;
#: :func:`equations` and :func:`get` import them, so that the registry is complete whatever
#: was imported.
EXTENSION_MODULES: list = [
    "geomech_book.paper.se2",
    "geomech_book.paper.velocities",
    "geomech_book.paper.appendices",
    "geomech_book.paper.manifolds",
    "geomech_book.paper.exponential",
    "geomech_book.paper.lifted",
    "geomech_book.paper.adjoint",
    "geomech_book.paper.snake",
    "geomech_book.paper.statements",
]

_REGISTRY: dict = {}


def register_section(key: str, title: str) -> None:
    """Add a section (e.g. ``"3.1"``, ``"D"``) so that equations can be registered under it.

    Args:
        key: the section's key as used in :attr:`PrintedEquation.section`.
        title: its title, shown in the errata appendix.

    Raises:
        ValueError: if ``key`` is already registered with a different title.
    """
    if not isinstance(key, str) or not isinstance(title, str) or not key or not title:
        raise TypeError("register_section: key and title must be non-empty strings")
    if key in SECTIONS and SECTIONS[key] != title:
        raise ValueError(f"register_section: section {key!r} already has title {SECTIONS[key]!r}")
    SECTIONS[key] = title


def register(eq: PrintedEquation, *, replace: bool = False) -> PrintedEquation:
    """Add a :class:`PrintedEquation` to the registry checked by :mod:`geomech_book.errata`.

    Args:
        eq: the record.
        replace: allow replacing a record with the same number.

    Returns:
        ``eq``, so that ``register`` can be used inline.

    Raises:
        TypeError: if ``eq`` is not a PrintedEquation.
        ValueError: if its section is unknown (see :func:`register_section`) or its number is
            already registered and ``replace`` is false.
    """
    if not isinstance(eq, PrintedEquation):
        raise TypeError(f"register: expected a PrintedEquation, got {type(eq).__name__}")
    if eq.section not in SECTIONS:
        raise ValueError(
            f"register: equation {eq.number} has unknown section {eq.section!r}; "
            f"call register_section first (known: {list(SECTIONS)})"
        )
    if eq.number in _REGISTRY and not replace:
        raise ValueError(f"register: equation {eq.number} is already registered")
    _REGISTRY[eq.number] = eq
    return eq


def registered(number: str) -> PrintedEquation | None:
    """The record registered as ``number`` so far, or None (unlike :func:`get`, this imports no
    section module: a section module asks it while it registers its own records)."""
    return _REGISTRY.get(number)


def unregister(number: str) -> PrintedEquation:
    """Remove and return the record ``number`` (used by tests of the registry itself).

    Raises:
        KeyError: if no such record is registered.
    """
    if number not in _REGISTRY:
        raise KeyError(f"unregister: no equation {number!r} is registered")
    return _REGISTRY.pop(number)


def _load_extensions() -> None:
    for name in EXTENSION_MODULES:
        importlib.import_module(name)


def _section_key(key: str) -> tuple:
    """Sort key of a section: ``2 < 2.1 < 2.10 < 3 < 3.3 < 4 < A < B < D`` (the paper's order)."""
    parts = key.split(".")
    if all(p.isdigit() for p in parts):
        return (0, tuple(int(p) for p in parts), "")
    return (1, (), key)


def _number_key(number: str) -> tuple:
    """Sort key of an equation number: ``(13)`` < ``(70)`` < ``(70′)`` < ``(95) braces`` < ``(A2)``."""
    import re

    m = re.match(r"\(([A-Z]?)(\d+)([^)]*)\)\s*(.*)", number)
    if not m:
        return ("~", 0, number, "")
    letter, digits, mark, part = m.groups()
    return (letter, int(digits), mark, part)


def equations(section: str | None = None) -> list:
    """All registered records, grouped by section (in :data:`SECTIONS` order), and within a
    section in the order of their equation numbers.

    Args:
        section: restrict to one section key.

    Raises:
        ValueError: if ``section`` is not a known section key.
    """
    _load_extensions()
    if section is not None and section not in SECTIONS:
        raise ValueError(f"equations: unknown section {section!r}; known: {list(SECTIONS)}")
    eqs = sorted(_REGISTRY.values(), key=lambda e: (_section_key(e.section), _number_key(e.number)))
    return [e for e in eqs if section is None or e.section == section]


def sections() -> list:
    """The section keys that have at least one registered equation, in order."""
    present = {e.section for e in equations()}
    return sorted((k for k in SECTIONS if k in present), key=_section_key)


def get(number: str) -> PrintedEquation:
    """The record registered as ``number`` (e.g. ``"(58)"``).

    Raises:
        KeyError: with the list of registered numbers if there is none.
    """
    _load_extensions()
    try:
        return _REGISTRY[number]
    except KeyError:
        raise KeyError(
            f"get: no equation {number!r} is registered; registered: {list(_REGISTRY)}"
        ) from None


def latex(expr) -> str:
    """LaTeX of a sympy object as the errata appendix shows it (``sin θ`` without brackets)."""
    return sp.latex(expr, fold_func_brackets=True)
