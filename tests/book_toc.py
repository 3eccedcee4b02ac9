"""The book's table of contents as a list of entries (one reader for every test and benchmark).

Used by the live JupyterLab test (``tests/live/_lab.py``), the download and launch checks
(``tests/browser/test_launch_and_downloads.py``) and the chapter benchmark
(``tests/benchmarks/run.py``).
"""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TOC = ROOT / "_toc.yml"

__all__ = ["ROOT", "TOC", "toc_entries", "source_of"]


def toc_entries(toc: Path = TOC) -> list[str]:
    """Every ``root`` and ``file`` entry of ``toc``, in the order of the table of contents.

    Entries are as written (paths from the repository root, usually without suffix).
    """
    import yaml

    data = yaml.safe_load(Path(toc).read_text(encoding="utf-8"))
    entries: list[str] = []

    def walk(node) -> None:
        if isinstance(node, dict):
            for key in ("root", "file"):
                if isinstance(node.get(key), str) and node[key] not in entries:
                    entries.append(node[key])
            for value in node.values():
                if isinstance(value, (dict, list)):
                    walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk(data)
    return entries


def source_of(entry: str) -> Path:
    """The source file of a table-of-contents entry: its notebook, else its Markdown page."""
    for suffix in (".ipynb", ".md"):
        path = ROOT / f"{entry}{suffix}"
        if path.exists():
            return path
    raise FileNotFoundError(f"{entry}: no {entry}.ipynb or {entry}.md")
