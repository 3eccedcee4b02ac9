"""The API reference documents every public name of the library.

For every public module of ``geomech`` (no component starting with ``_``), every name in its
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


def _public_names() -> list[tuple[str, str]]:
    import geomech

    names = []
    modules = ["geomech"] + [m.name for m in pkgutil.walk_packages(geomech.__path__, "geomech.")]
    for module in modules:
        if any(part.startswith("_") for part in module.split(".")):
            continue
        for name in importlib.import_module(module).__all__:
            names.append((module, name))
    return names


@pytest.mark.skipif(not API_DIR.is_dir(), reason="book not built (make book)")
def test_every_public_name_is_in_the_api_reference():
    import geomech

    html = "".join(p.read_text(encoding="utf-8") for p in API_DIR.glob("*.html"))
    anchors = set(re.findall(r'id="(geomech\.[\w.]+)"', html))
    missing = []
    for module, name in _public_names():
        obj = getattr(importlib.import_module(module), name)
        candidates = {f"{module}.{name}"}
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
    for entry in ("set_num_threads()", "KinematicSnake", "gait", "local connection"):
        assert entry in index, f"the index has no entry {entry!r}"
    intro = (site / "book" / "intro.html").read_text(encoding="utf-8")
    assert re.search(r'<a[^>]+href="\.\./genindex\.html"', intro), "the introduction does not link to the index"
