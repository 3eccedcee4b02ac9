"""The shape issue 11 asks of the reusable library: small, and apart from the book's own code."""

from __future__ import annotations

import ast
from pathlib import Path

LIBRARY = Path(__file__).resolve().parents[2] / "lib" / "geomech"
MAX_LINES = 6000  # issue 11: lib/geomech, the symbolic part and the docstrings included


def _modules() -> list[Path]:
    return sorted(LIBRARY.rglob("*.py"))


def test_the_library_is_at_most_6000_lines():
    lines = {path.relative_to(LIBRARY).as_posix(): len(path.read_text(encoding="utf-8").splitlines())
             for path in _modules()}
    assert len(lines) >= 10, lines  # the package was found
    assert sum(lines.values()) <= MAX_LINES, sorted(lines.items(), key=lambda kv: -kv[1])


def test_the_library_does_not_import_the_book():
    for path in _modules():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            for name in names:
                assert not name.startswith(("geomech_book", "matplotlib", "ipywidgets", "IPython")), (path, name)
