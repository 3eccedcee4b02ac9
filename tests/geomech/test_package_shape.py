"""The shape issue 11 asks of the reusable library: small, and apart from the book's own code."""

from __future__ import annotations

import ast
from pathlib import Path

LIBRARY = Path(__file__).resolve().parents[2] / "lib" / "geomech"
BOOK_PACKAGE = LIBRARY.parent / "geomech_book"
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


# The checked-array kernels (CONTRIBUTING, "Layout"): the formula of a public function without its argument checks,
# called by another module on arrays it has checked. No other underscore name crosses a module boundary.
CHECKED_ARRAY_KERNELS = {
    ("geomech.integrators", "geomech.se2", "_bracket_components"), ("geomech.integrators", "geomech.se2", "_pairwise_scan"),
    ("geomech.locomotion.reconstruction", "geomech.integrators", "_magnus6"),
    ("geomech.locomotion.reconstruction", "geomech.integrators", "_compose"),
}


def _private_imports(path: Path, package_root: Path) -> set:
    """``(importer, module, name)`` for every underscore name imported from, or read off, another of our modules."""
    importer = ".".join(path.relative_to(package_root.parent).with_suffix("").parts).removesuffix(".__init__")
    tree, found, modules = ast.parse(path.read_text(encoding="utf-8")), set(), {}
    ours = ("geomech", "geomech_book")
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] in ours:
            for alias in node.names:
                modules[alias.asname or alias.name] = f"{node.module}.{alias.name}"
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    found.add((importer, node.module, alias.name))
        elif isinstance(node, ast.Import):
            modules.update({a.asname or a.name: a.name for a in node.names if a.name.split(".")[0] in ours})
    for node in ast.walk(tree):  # module._name, for a module of ours imported above
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in modules
                and node.attr.startswith("_") and not node.attr.startswith("__")):
            found.add((importer, modules[node.value.id], node.attr))
    return found


def test_no_module_imports_another_modules_private_names():
    found = set()
    for root in (LIBRARY, BOOK_PACKAGE):
        for path in sorted(root.rglob("*.py")):
            found |= _private_imports(path, root)
    assert found - CHECKED_ARRAY_KERNELS == set(), sorted(found - CHECKED_ARRAY_KERNELS)
    assert found >= CHECKED_ARRAY_KERNELS, "a kernel left the list's module: update CHECKED_ARRAY_KERNELS and CONTRIBUTING"


MAX_LOGIC_LINES = 60  # issue 11: "no function in the library longer than about 60 lines of logic"


def _logic_lines(node: ast.FunctionDef, lines: list) -> int:
    """The function's non-blank, non-comment lines after its docstring (nested functions included)."""
    body = node.body
    has_docstring = isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) and isinstance(body[0].value.value, str)
    if has_docstring and len(body) == 1:
        return 0
    start = body[1].lineno if has_docstring else body[0].lineno
    return sum(1 for line in lines[start - 1:node.end_lineno] if line.strip() and not line.strip().startswith("#"))


def test_no_library_function_has_more_than_60_lines_of_logic():
    lengths = {}
    for path in _modules():
        text = path.read_text(encoding="utf-8")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                lengths[f"{path.relative_to(LIBRARY)}:{node.lineno} {node.name}"] = _logic_lines(node, text.splitlines())
    assert len(lengths) > 100 and max(lengths.values()) > 20, "the count found no functions (or only trivial ones)"
    assert {name: n for name, n in lengths.items() if n > MAX_LOGIC_LINES} == {}
