"""Live test of the snake explorer app (``make app``): Voila on 127.0.0.1, driven by Chromium.

Starts Voila (this venv's) on ``book/app/snake_explorer.ipynb`` at a free port of
127.0.0.1, opens it in Debian's Chromium through Playwright, waits until the app's figure
is rendered, then changes controls as a person would (a slider moved with the keyboard, the
gait family switched in its dropdown) and asserts that the figure changed each time. The
page may request nothing outside 127.0.0.1 (such requests are aborted and fail the test);
an uncaught JavaScript exception fails it too. Voila is stopped at the end, also on failure.
Run alone: ``.venv/bin/python -m pytest tests/live/test_voila_app.py -q``.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from playwright.sync_api import sync_playwright

from _lab import ROOT, free_port
from chromium import launch

APP = ROOT / "book" / "app" / "snake_explorer.ipynb"
APP_SHARE = ROOT / "book" / "app" / "share"  # the app's Voila template (no CDN links)
FIGURE = ".widget-output img"


@pytest.fixture(scope="module")
def voila(tmp_path_factory):
    assert APP.is_file(), f"{APP} is missing"
    home = tmp_path_factory.mktemp("voila")
    port = free_port()
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(home / "config"), JUPYTER_RUNTIME_DIR=str(home / "runtime"),
               IPYTHONDIR=str(home / "ipython"), MPLBACKEND="module://matplotlib_inline.backend_inline",
               JUPYTER_PATH=str(APP_SHARE))
    log = open(home / "voila.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "voila", str(APP), "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1",
         "--show_tracebacks=True", "--theme=light", "--template=geomech"],
        cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
    )
    url = f"http://127.0.0.1:{port}/"
    try:
        deadline = time.monotonic() + 90
        while True:
            assert proc.poll() is None, f"voila exited with {proc.returncode}: {(home / 'voila.log').read_text()[-2000:]}"
            try:
                urllib.request.urlopen(url + "voila/static/", timeout=2)
                break
            except urllib.error.HTTPError:
                break  # the server answers
            except OSError:
                assert time.monotonic() < deadline, "voila did not start within 90 s"
                time.sleep(0.5)
        yield url
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
        log.close()


def _figure_src(page) -> str:
    return page.eval_on_selector(FIGURE, "img => img.src")


def _wait_for_change(page, before: str, what: str, timeout_s: float = 60.0) -> str:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        page.wait_for_timeout(300)
        now = _figure_src(page)
        if now != before:
            # settle: the kernel may still be sending redraws for repeated key presses
            while True:
                page.wait_for_timeout(600)
                later = _figure_src(page)
                if later == now:
                    return now
                now = later
    raise AssertionError(f"the app's figure did not change after {what}")


def test_app_redraws_when_controls_change(voila):
    external, errors = [], []

    def route(r):
        host = urlsplit(r.request.url).hostname
        if r.request.url.startswith(("data:", "blob:")) or host in ("127.0.0.1", "localhost"):
            r.continue_()
        else:
            external.append(r.request.url)
            r.abort()

    with sync_playwright() as p:
        browser = launch(p)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1100})
            page.route("**/*", route)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(voila, wait_until="load", timeout=180_000)
            page.wait_for_selector(FIGURE, timeout=180_000)
            page.wait_for_timeout(1000)
            before = _figure_src(page)

            # 1. move the "time (% of cycle)" slider with the keyboard
            slider = page.locator(".widget-slider", has_text="time (% of cycle)").locator(".noUi-handle, .ui-slider-handle").first
            slider.focus()
            for _ in range(10):
                page.keyboard.press("ArrowLeft")
            after_slider = _wait_for_change(page, before, "moving the time slider")

            # 2. switch the gait family to the ellipse
            page.locator("select").first.select_option(label="an ellipse in shape space")
            after_family = _wait_for_change(page, after_slider, "choosing the ellipse gait")
            assert after_family != before
            if os.environ.get("GEOMECH_SCREENSHOT_DIR"):
                out = Path(os.environ["GEOMECH_SCREENSHOT_DIR"]) / "snake_explorer_app.png"
                out.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(out), full_page=True)
            text = page.inner_text("body")
            assert "Traceback" not in text, text[-2000:]
        finally:
            browser.close()
    assert not external, "requests that would leave this machine (aborted):\n" + "\n".join(external)
    assert not errors, "JavaScript exceptions:\n" + "\n".join(errors)
