"""The API reference documents every public name of the library.

For every public module of ``geomech`` and of ``geomech_book`` (no component starting with
``_``), every name in its
``__all__`` must have an entry (an anchor ``id="<module>.<name>"``) in the built API pages
(``_build/html/book/api``), or, for a name that ``geomech`` itself re-exports, an entry
under ``geomech.<name>``, or, for a class or function defined in another module, under that
module. A new function without a place in ``book/api/*.md`` fails here.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
API_DIR = Path(os.environ.get("GEOMECH_HTML_DIR", ROOT / "_build" / "html")).resolve() / "book" / "api"


def _public_modules() -> list[str]:
    import geomech
    import geomech_book

    modules = []
    for package in (geomech, geomech_book):
        prefix = package.__name__
        modules += [prefix] + [m.name for m in pkgutil.walk_packages(package.__path__, prefix + ".")]
    return [m for m in modules if not any(part.startswith("_") for part in m.split("."))]


def _public_names() -> list[tuple[str, str]]:
    return [
        (module, name)
        for module in _public_modules()
        for name in getattr(importlib.import_module(module), "__all__", ())
    ]


@pytest.mark.skipif(not API_DIR.is_dir(), reason="book not built (make book)")
def test_every_public_name_is_in_the_api_reference():
    import geomech

    html = "".join(p.read_text(encoding="utf-8") for p in API_DIR.glob("*.html"))
    anchors = set(re.findall(r'id="(geomech(?:_book)?\.[\w.]+)"', html))
    names = _public_names()
    modules = {module: importlib.import_module(module) for module in _public_modules()}
    missing = []
    for module, name in names:
        obj = getattr(modules[module], name)
        # a constant re-exported (e.g. the paper's shared sympy symbols, which
        # geomech_book.paper re-exports from geomech_book.paper.symbols) counts as documented
        # in any public module that holds the same object under the same name
        candidates = {f"{other}.{name}" for other, m in modules.items() if getattr(m, name, None) is obj}
        if getattr(geomech, name, None) is obj:
            candidates.add(f"geomech.{name}")
        home = getattr(obj, "__module__", None)
        if isinstance(home, str) and home.startswith("geomech"):  # a class or function re-exported
            candidates.add(f"{home}.{getattr(obj, '__qualname__', name)}")
        if not candidates & anchors:
            missing.append(f"{module}.{name}")
    assert not missing, f"not in the API reference (book/api/*.md): {missing}"


@pytest.mark.skipif(not API_DIR.is_dir(), reason="book not built (make book)")
def test_the_index_lists_functions_and_glossary_terms_and_is_linked():
    site = API_DIR.parents[1]
    index = (site / "genindex.html").read_text(encoding="utf-8")
    for entry in ("bracket()", "KinematicSnake", "gait", "local connection"):
        assert entry in index, f"the index has no entry {entry!r}"
    intro = (site / "book" / "intro.html").read_text(encoding="utf-8")
    assert re.search(r'<a[^>]+href="\.\./genindex\.html"', intro), "the introduction does not link to the index"
