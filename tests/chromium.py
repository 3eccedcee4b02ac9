"""Debian's headless Chromium, as every browser test launches it (never a downloaded browser).

Used by the static-site check (``tests/browser``), the live JupyterLab and Voila tests
(``tests/live``) and the Live Code check of a sample build.
"""

from __future__ import annotations

from pathlib import Path

import pytest

__all__ = ["CHROMIUM", "CHROMIUM_ARGS", "LOCAL_HOSTS", "LOCAL_SCHEMES", "launch"]

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
    "--dns-prefetch-disable",
]
# Hosts and URL schemes a page may load from; anything else leaves the machine.
LOCAL_HOSTS = {"127.0.0.1", "localhost"}
LOCAL_SCHEMES = {"data", "blob", "about"}


def launch(playwright):
    """Launch Debian's Chromium headless through ``playwright`` (``sync_playwright()``'s object)."""
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: run `make setup` (installs Debian chromium)", pytrace=False)
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
