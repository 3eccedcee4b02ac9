r"""The helpers with which the section modules of :mod:`geomech_book.paper` transcribe the paper.

A printed matrix is an immutable sympy Matrix (:func:`matrix`, :func:`column`); a product
printed as factors side by side stays unevaluated (:func:`product`, evaluated by ``doit`` for
the comparison); a named matrix in a claim's statement is a :class:`sympy.MatrixSymbol`
(:func:`named`); and :func:`add` registers a record, the one way every section module does.

Example:
    >>> from geomech_book.paper import transcribe
    >>> transcribe.product([[1, 2], [0, 1]], [[1, 0], [3, 1]]).doit()
    Matrix([
    [7, 2],
    [3, 1]])
"""

from __future__ import annotations

import sympy as sp

from geomech_book import paper
from geomech_book.paper import PrintedEquation

__all__ = ["add", "matrix", "product", "named", "column"]


def add(number, section, description, printed, derived, **kw) -> PrintedEquation:
    """Register the record ``number`` (see :class:`~geomech_book.paper.PrintedEquation`).

    A module imported again (``importlib.reload``) finds its records registered and keeps them.
    """
    known = paper.registered(number)
    if known is not None:
        return known
    return paper.register(PrintedEquation(number, section, description, printed, derived, **kw))


def matrix(rows) -> sp.ImmutableMatrix:
    """A printed matrix, row by row."""
    return sp.ImmutableMatrix(rows)


def product(*factors) -> sp.MatMul:
    """An unevaluated product of explicit matrices, shown as printed (``doit`` evaluates it)."""
    return sp.MatMul(*[sp.ImmutableMatrix(f) for f in factors], evaluate=False)


def named(name: str, rows: int = 3, cols: int = 3) -> sp.MatrixSymbol:
    """A named matrix for the statement of a claim (the name is LaTeX, kept verbatim)."""
    return sp.MatrixSymbol("{" + name + "}", rows, cols)


def column(*entries) -> sp.ImmutableMatrix:
    """A printed column vector."""
    return sp.ImmutableMatrix([[e] for e in entries])
