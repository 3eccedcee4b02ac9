"""The API pages (book/api/*.md) are checked like code: their examples run, their tables are complete.

Each page has a prose introduction, an example, a table of its names and then the autodoc
directives, so that it reads in the repository as well as in the built book. Here:

* every ```python block of a page runs (the blocks of one page in one namespace, in order)
  and prints exactly the ```text block that follows it (or nothing, if none follows);
* every page has at least one such example with its output;
* every name in the ``__all__`` of a module the page documents (``.. automodule::``; the
  index page documents ``geomech`` itself) is listed in the first cell of a table row of
  the page, as `` `name` ``, and so is every public method or property of ``SE2`` and
  ``KinematicSnake``. A new public name needs a row (``| `name` | one line |``).

The built pages are checked by tests/browser/test_api_reference.py (every public name has an
entry in the generated reference).
"""

from __future__ import annotations

import contextlib
import importlib
import io
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = sorted((ROOT / "book" / "api").glob("*.md"))
FENCE = re.compile(r"^(?P<fence>`{3,})(?P<info>[^`\n]*)\n(?P<body>.*?)^(?P=fence)[ \t]*$", re.M | re.S)
AUTOMODULE = re.compile(r"^\.\. automodule:: ([\w.]+)", re.M)
#: Classes whose public methods and properties must each have a row on their page.
CLASSES = {"geomech.se2": "SE2", "geomech.locomotion.snake": "KinematicSnake"}


def _blocks(text: str) -> list[tuple[str, str, int]]:
    """``(info, body, line)`` of every fenced block, in order."""
    return [(m["info"].strip(), m["body"], text.count("\n", 0, m.start()) + 1) for m in FENCE.finditer(text)]


def _examples(text: str) -> list[tuple[str, str | None, int]]:
    """``(code, expected output or None, line)`` of every ```python block."""
    blocks = _blocks(text)
    out = []
    for k, (info, body, line) in enumerate(blocks):
        if info == "python":
            following = blocks[k + 1] if k + 1 < len(blocks) else None
            expected = following[1] if following and following[0] == "text" else None
            out.append((body, expected, line))
    return out


def _normalise(output: str) -> str:
    return "\n".join(line.rstrip() for line in output.strip("\n").split("\n"))


def _listed(text: str) -> set[str]:
    """The names in the first cell of the table rows of a page."""
    names = set()
    for line in text.split("\n"):
        if line.startswith("|") and not set(line) <= set("|- "):
            names.update(re.findall(r"`([\w.]+)[^`]*`", line.split("|")[1]))
    return names


def _documented_modules(page: Path, text: str) -> list[str]:
    modules = AUTOMODULE.findall(text)
    return ["geomech"] if page.stem == "index" else modules


def _ids(page: Path) -> str:
    return page.stem


def test_the_pages_are_found():
    assert {"index", "se2", "velocities", "integrators", "manifolds", "locomotion", "symbolic", "drawing"} <= {
        p.stem for p in PAGES}


@pytest.mark.parametrize("page", PAGES, ids=_ids)
def test_every_page_has_an_example_with_its_output(page):
    examples = _examples(page.read_text(encoding="utf-8"))
    assert any(expected is not None for _, expected, _ in examples), (
        f"{page.name}: no ```python example followed by the ```text block of what it prints")


@pytest.mark.parametrize("page", PAGES, ids=_ids)
def test_the_examples_print_what_the_page_shows(page):
    import matplotlib.pyplot as plt

    namespace = {"__name__": f"api_page_{page.stem}"}
    open_figures = set(plt.get_fignums())
    try:
        for code, expected, line in _examples(page.read_text(encoding="utf-8")):
            printed = io.StringIO()
            with contextlib.redirect_stdout(printed):
                exec(compile(code, f"{page.relative_to(ROOT)}:{line + 1}", "exec"), namespace)
            assert _normalise(printed.getvalue()) == _normalise(expected or ""), (
                f"{page.name}, the example at line {line}: it printed\n{printed.getvalue()}\n"
                f"the page shows\n{expected}")
    finally:
        for number in set(plt.get_fignums()) - open_figures:
            plt.close(number)


@pytest.mark.parametrize("page", PAGES, ids=_ids)
def test_every_public_name_has_a_row(page):
    text = page.read_text(encoding="utf-8")
    listed = _listed(text)
    missing = []
    for module in _documented_modules(page, text):
        mod = importlib.import_module(module)
        missing += [f"{module}.{name}" for name in getattr(mod, "__all__", ()) if name not in listed]
        if module in CLASSES:
            cls = getattr(mod, CLASSES[module])
            public = [n for n in vars(cls) if not n.startswith("_")]
            missing += [f"{module}.{cls.__name__}.{n}" for n in public if n not in listed]
    assert not missing, f"{page.name}: add a table row | `name` | one line | for each of {missing}"


def test_the_table_reader_reads_rows_and_skips_the_rest():
    text = "| name | what |\n| --- | --- |\n| `a`, `b` | `c` |\n| `g @ h` (`d`) | x |\nprose `e`\n"
    assert _listed(text) == {"a", "b", "g", "d"}  # first cells only: not `c` (second cell) nor `e` (prose)
    blocks = _examples("```python\nprint(1)\n```\n\n```text\n1\n```\n```python\nx = 2\n```\n")
    assert blocks == [("print(1)\n", "1\n", 1), ("x = 2\n", None, 8)]
