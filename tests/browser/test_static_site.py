"""Browser check of the built book (``_build/html``, made by ``make book``).

Every HTML page is served from 127.0.0.1 and opened in Debian's headless
Chromium (/usr/bin/chromium) through Playwright.  For each page:

* nothing is requested from any host but this one (other requests are aborted
  and listed in the failure message);
* no local resource is missing (HTTP status >= 400 or a failed request);
* no JavaScript exception and no console error (see CONSOLE_ALLOWLIST);
* every ``<img>`` has loaded (``complete`` and ``naturalWidth > 0``), and every image of
  the content has alt text (widget-rendered images excepted, see below);
* if the page has math (elements with class ``math``), MathJax, loaded from
  the book's own ``_static/``, rendered all of it without errors;
* if the page embeds ipywidgets state, the widgets were rendered.

The checks live in this one module on purpose: a ``conftest.py`` in this
folder would replace ``tests/conftest.py`` in ``sys.modules`` (both are
imported as ``conftest``), and the unit tests import helpers from it.  The
``browser`` fixture, shared with the live tests, is in ``tests/conftest.py``.

Set GEOMECH_SCREENSHOT_DIR=/some/dir to save a full-page PNG of every page.
Set GEOMECH_HTML_DIR=/some/site to check another built site instead.
"""

from __future__ import annotations

import functools
import http.server
import os
import re
import threading
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

ROOT = Path(__file__).resolve().parents[2]
# GEOMECH_HTML_DIR points the check at another built site (used to test the check).
HTML_DIR = Path(os.environ.get("GEOMECH_HTML_DIR", ROOT / "_build" / "html")).resolve()
from chromium import LOCAL_HOSTS, LOCAL_SCHEMES  # noqa: E402  (tests/chromium.py; the browser fixture: tests/conftest.py)
TIMEOUT_MS = 120_000  # navigation and other Playwright calls (the largest pages, ~2.5 MB of
#                       embedded figures and animations, took > 30 s on a loaded 2-core CI run)
WAIT_MS = 15_000  # MathJax start-up, widget rendering

# Console messages of type "error" that are tolerated.  Each entry is a regex
# with a comment saying why it is harmless.  Keep this list short.
CONSOLE_ALLOWLIST: list[tuple[re.Pattern[str], str]] = [
    # (re.compile(r"..."), "why this is harmless"),
]


def _pages() -> list[str]:
    if not HTML_DIR.is_dir():
        return []
    pages = []
    for path in sorted(HTML_DIR.rglob("*.html")):
        rel = path.relative_to(HTML_DIR)
        # Theme/vendor assets and copied sources are not pages of the book.
        if rel.parts[0] in {"_static", "_sources", "_images"}:
            continue
        pages.append(rel.as_posix())
    return pages


PAGES = _pages()


class _PageFacts(HTMLParser):
    """What the static HTML of a page contains (before any script runs)."""

    def __init__(self) -> None:
        super().__init__()
        self.has_math = False
        self.has_widget_state = False
        self.has_widget_views = False
        self.redirect_to: str | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: (v or "") for k, v in attrs}
        if "math" in a.get("class", "").split():
            self.has_math = True
        if tag == "script":
            kind = a.get("type", "")
            if kind == "application/vnd.jupyter.widget-state+json":
                self.has_widget_state = True
            elif kind == "application/vnd.jupyter.widget-view+json":
                self.has_widget_views = True
        if tag == "meta" and a.get("http-equiv", "").lower() == "refresh":
            m = re.search(r"url=(.+)$", a.get("content", ""), re.I)
            if m:
                self.redirect_to = m.group(1).strip().strip("'\"")


def _facts(rel: str) -> _PageFacts:
    facts = _PageFacts()
    facts.feed((HTML_DIR / rel).read_text(encoding="utf-8"))
    return facts


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:  # noqa: A002
        pass


@pytest.fixture(scope="module")
def server() -> str:
    if not HTML_DIR.is_dir():
        pytest.fail(f"{HTML_DIR} does not exist: run `make book` first", pytrace=False)
    handler = functools.partial(_QuietHandler, directory=str(HTML_DIR))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


class _Recorder:
    """Collects everything a page did that the checks look at."""

    def __init__(self, origin: str) -> None:
        self.origin = origin
        self.external: list[str] = []
        self.broken: list[str] = []
        self.page_errors: list[str] = []
        self.console_errors: list[str] = []
        self.failed_loads: list[str] = []
        self.in_flight: dict = {}  # request -> time it started (time.monotonic)
        self.last_change = time.monotonic()

    def on_request(self, request) -> None:
        self.in_flight[request] = time.monotonic()
        self.last_change = time.monotonic()

    def on_request_done(self, request) -> None:
        self.in_flight.pop(request, None)
        self.last_change = time.monotonic()

    def is_local(self, url: str) -> bool:
        parts = urlsplit(url)
        if parts.scheme in LOCAL_SCHEMES:
            return True
        return parts.scheme in {"http", "https", "ws", "wss"} and parts.hostname in LOCAL_HOSTS

    def route(self, route) -> None:
        url = route.request.url
        if self.is_local(url):
            route.continue_()
        else:
            self.external.append(f"{route.request.resource_type}: {url}")
            route.abort("blockedbyclient")

    def on_response(self, response) -> None:
        if response.status >= 400 and self.is_local(response.url):
            self.broken.append(f"HTTP {response.status}: {response.url}")

    def on_request_failed(self, request) -> None:
        self.on_request_done(request)
        if self.is_local(request.url):
            self.broken.append(f"{request.failure}: {request.url}")

    def on_websocket(self, ws) -> None:
        if not self.is_local(ws.url):
            self.external.append(f"websocket: {ws.url}")

    def on_console(self, msg) -> None:
        if msg.type != "error":
            return
        text = msg.text
        loc = msg.location or {}
        where = f" ({loc.get('url', '')}:{loc.get('lineNumber', '')})" if loc.get("url") else ""
        if any(pattern.search(text) for pattern, _why in CONSOLE_ALLOWLIST):
            return
        if text.startswith("Failed to load resource") and loc.get("url"):
            # Reported (with its URL) as a blocked or broken request already.
            self.failed_loads.append(loc["url"])
            return
        self.console_errors.append(text + where)

    def on_page_error(self, error) -> None:
        self.page_errors.append(str(error))


def _wait_quiet(page, rec: _Recorder, what: str, quiet_s: float = 0.5) -> None:
    """Wait until no request has been in flight for ``quiet_s`` (like Playwright's
    ``networkidle``), failing after TIMEOUT_MS with the requests still pending."""
    deadline = time.monotonic() + TIMEOUT_MS / 1000
    while time.monotonic() < deadline:
        page.wait_for_timeout(100)  # lets Playwright deliver the request events
        if not rec.in_flight and time.monotonic() - rec.last_change >= quiet_s:
            return
    now = time.monotonic()
    pending = [f"{r.resource_type} {r.url[:160]} (pending {now - t0:.0f} s)" for r, t0 in rec.in_flight.items()]
    raise AssertionError(f"the page's requests did not settle within {TIMEOUT_MS // 1000} s ({what}); "
                         f"still pending:\n" + _bullets(pending or ["none (requests kept starting)"]))


def _bullets(items: list[str]) -> str:
    return "\n".join(f"  - {item}" for item in items)


def test_book_is_built() -> None:
    """Fails (never skips) when there is nothing to check."""
    assert HTML_DIR.is_dir(), f"{HTML_DIR} does not exist: run `make book` first"
    assert PAGES, f"no .html pages under {HTML_DIR}: run `make book` first"
    assert "index.html" in PAGES, "the book has no index.html"


_WAIT_FOR_IMAGES = """
async () => {
  const imgs = Array.from(document.images);
  for (const img of imgs) { img.loading = "eager"; }
  await Promise.all(imgs.map(img => img.complete ? null : new Promise(resolve => {
    img.addEventListener("load", resolve, {once: true});
    img.addEventListener("error", resolve, {once: true});
    setTimeout(resolve, 10000);
  })));
  return imgs.filter(img => !(img.complete && img.naturalWidth > 0))
             .map(img => img.currentSrc || img.src || img.outerHTML.slice(0, 200));
}
"""

# Accessibility: every image of the page's content says what it shows. Images that a live
# widget renders (inside .jupyter-widgets) are exempt: they duplicate a static figure of the
# same chapter, which carries the alt text, and the widget manager gives them none.
_IMAGES_WITHOUT_ALT = """
() => Array.from(document.querySelectorAll("main img, article img"))
  .filter(img => !img.closest(".jupyter-widgets"))
  .filter(img => !(img.getAttribute("alt") || "").trim())
  .map(img => (img.currentSrc || img.src || img.outerHTML).slice(0, 120))
"""

_MATHJAX_STATE = """
async () => {
  await MathJax.startup.promise;
  const maths = Array.from(document.querySelectorAll(".math"));
  const script = document.querySelector('script[src*="tex-chtml"]');
  return {
    containers: document.querySelectorAll("mjx-container").length,
    merrors: Array.from(document.querySelectorAll("mjx-merror"))
                  .map(e => e.getAttribute("data-mjx-error") || e.textContent).slice(0, 10),
    unrendered: maths.filter(m => !m.querySelector("mjx-container"))
                     .map(m => m.textContent.trim().slice(0, 80)).slice(0, 10),
    processingError: document.body.innerText.includes("[Math Processing Error]"),
    scriptSrc: script ? script.src : null,
    version: MathJax.version || null,
  };
}
"""


@pytest.mark.parametrize("rel", PAGES)
def test_page(rel: str, server: str, browser) -> None:
    facts = _facts(rel)
    rec = _Recorder(server)
    context = browser.new_context()
    context.set_default_timeout(TIMEOUT_MS)
    context.route("**/*", rec.route)
    page = context.new_page()
    page.on("response", rec.on_response)
    page.on("requestfailed", rec.on_request_failed)
    page.on("request", rec.on_request)
    page.on("requestfinished", rec.on_request_done)
    page.on("websocket", rec.on_websocket)
    page.on("console", rec.on_console)
    page.on("pageerror", rec.on_page_error)
    problems: list[str] = []
    try:
        page.goto(f"{server}/{rel}", wait_until="load")
        if facts.redirect_to:
            target = (HTML_DIR / rel).parent / facts.redirect_to
            assert target.is_file(), f"{rel} redirects to missing {facts.redirect_to}"
            page.wait_for_url(f"**/{target.relative_to(HTML_DIR).as_posix()}")
            page.wait_for_load_state("load")
            facts = _facts(target.relative_to(HTML_DIR).as_posix())
        _wait_quiet(page, rec, "after the load event")

        not_loaded = page.evaluate(_WAIT_FOR_IMAGES)
        if not_loaded:
            problems.append("images that did not load:\n" + _bullets(not_loaded))

        no_alt = page.evaluate(_IMAGES_WITHOUT_ALT)
        if no_alt:
            problems.append("images without alt text:\n" + _bullets(no_alt))

        if facts.has_math:
            mj = None
            try:
                page.wait_for_function(
                    "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                    timeout=WAIT_MS,
                )
                mj = page.evaluate(_MATHJAX_STATE)
            except PlaywrightTimeoutError:
                problems.append(f"page has math but MathJax did not start within {WAIT_MS} ms")
        if facts.has_math and mj is not None:
            if mj["containers"] == 0:
                problems.append("page has math but MathJax rendered nothing (no mjx-container)")
            if mj["merrors"]:
                problems.append("MathJax errors (mjx-merror):\n" + _bullets(mj["merrors"]))
            if mj["unrendered"]:
                problems.append("math elements without rendered output:\n" + _bullets(mj["unrendered"]))
            if mj["processingError"]:
                problems.append("page shows [Math Processing Error]")
            src = mj["scriptSrc"] or ""
            if not src.startswith(f"{server}/_static/mathjax/"):
                problems.append(f"MathJax not loaded from this book's _static/: {src!r}")
            elif not (mj["version"] or "").startswith("3."):
                problems.append(f"expected MathJax 3, got {mj['version']!r}")

        if facts.has_widget_views:
            if not facts.has_widget_state:
                problems.append(
                    "widget views but no widget state: execute notebooks with "
                    "store_widget_state (`make notebooks`, or the book build)"
                )
            else:
                try:
                    page.wait_for_function(
                        "() => document.querySelectorAll('.jupyter-widgets').length > 0",
                        timeout=WAIT_MS,
                    )
                except PlaywrightTimeoutError:
                    problems.append(f"page has widgets but none rendered within {WAIT_MS} ms")
            if "Error displaying widget" in page.inner_text("body"):
                problems.append("page shows 'Error displaying widget'")

        _wait_quiet(page, rec, "after the checks")
        shots = os.environ.get("GEOMECH_SCREENSHOT_DIR")
        if shots:
            out = Path(shots) / (rel.replace("/", "__") + ".png")
            out.parent.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(out), full_page=True)
    finally:
        context.close()

    if rec.external:
        problems.append("requests that would leave this machine (blocked):\n" + _bullets(rec.external))
    if rec.broken:
        problems.append("local resources that failed:\n" + _bullets(rec.broken))
    if rec.page_errors:
        problems.append("JavaScript exceptions:\n" + _bullets(rec.page_errors))
    reported = set(rec.external) | set(rec.broken)
    unexplained = [u for u in rec.failed_loads if not any(u in r for r in reported)]
    if unexplained:
        problems.append("resources that failed to load:\n" + _bullets(unexplained))
    if rec.console_errors:
        problems.append("console errors:\n" + _bullets(rec.console_errors))
    assert not problems, f"{rel}:\n" + "\n".join(problems)


PAGE_BUDGET_BYTES = 1_000_000  # issue 13: a chapter page, its images included, loads on a slow link


def _page_weight(rel: str) -> int:
    """Bytes of a built page's HTML plus the local images it references (``<img src=...>``)."""
    path = HTML_DIR / rel
    html = path.read_text(encoding="utf-8")
    total = len(html.encode("utf-8"))
    for src in set(re.findall(r'<img[^>]+src="([^"#?]+)"', html)):
        if src.startswith(("data:", "http:", "https:")):
            continue  # inlined (counted in the HTML) or remote (refused by the browser check)
        image = (path.parent / src).resolve()
        if image.is_file():
            total += image.stat().st_size
    return total


@pytest.mark.skipif(not PAGES, reason="book not built (make book)")
@pytest.mark.parametrize("rel", [p for p in PAGES if p.startswith("book/") and "/api/" not in p])
def test_every_page_with_its_images_is_at_most_one_megabyte(rel):
    weight = _page_weight(rel)
    assert weight <= PAGE_BUDGET_BYTES, f"{rel}: {weight / 1e6:.2f} MB with its images (budget 1 MB)"
