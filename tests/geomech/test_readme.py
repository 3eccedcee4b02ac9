"""The README's library example runs unchanged, in a fresh interpreter, with the names it uses."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _library_example() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## The library"):]
    match = re.search(r"^```python\n(.*?)^```", section, re.M | re.S)
    assert match, "README.md: the section 'The library' must hold a ```python example"
    return match.group(1)


def test_the_readme_example_runs_in_a_fresh_interpreter():
    code = _library_example()
    assert "import geomech" in code and "design_gait" in code
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300,
                            env={"PYTHONPATH": str(ROOT / "lib"), "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"})
    assert result.returncode == 0, result.stderr
