"""Live end-to-end test of every chapter in a real JupyterLab, driven by a real browser.

For each notebook listed in ``_toc.yml`` (one test per notebook, so new chapters are
picked up by themselves):

1. ``book/`` is copied to a temporary folder and the copies' outputs and stored widget
   state are cleared (the repository's notebooks are never touched; whatever the browser
   shows was made by this run);
2. one headless JupyterLab (this venv's, on 127.0.0.1, a free port, a token, temporary
   config/data/runtime/settings/workspace folders, no news, no update check) serves the
   copies for the whole module, and is shut down at the end, also on failure;
3. Debian's Chromium (/usr/bin/chromium, through Playwright) opens the notebook in
   JupyterLab (``docmanager:open``), waits for its kernel to be idle, runs "Run All Cells"
   (JupyterLab's ``notebook:run-all-cells`` command) and waits until the kernel is idle
   and no prompt shows ``[*]``; then closes it and shuts its kernel down. JupyterLab is
   loaded in the browser once and serves notebook after notebook (its start-up takes
   longer than opening most chapters); after a notebook with a problem it is loaded anew,
   so that no notebook inherits the state of a failed one;
4. checks: every non-empty code cell ran, no cell has an error output or a traceback on
   stderr, no dialog is open, the page had no uncaught JavaScript exception and requested
   nothing outside 127.0.0.1 (other requests are aborted and listed);
5. every widget (an ``Explorer``: sliders and an ``Output`` showing a matplotlib PNG) was
   rendered, and for EACH of its sliders: focus the handle, press an arrow key five times
   (as a person would), and wait until the PNG in the widget's output changes and the
   kernel settles.  A slider that does not redraw (the kernel handled its values and stayed
   idle, the PNG unchanged), or a traceback in the kernel while handling the slider, fails
   the test.  Every chapter must have at least one widget,
   except the notebooks listed in ``WITHOUT_WIDGETS``.

Set GEOMECH_LIVE_NOTEBOOKS="book/a.ipynb book/b.ipynb" to run other notebooks than those of
``_toc.yml`` (e.g. a chapter before it is added to the table of contents).
Set GEOMECH_SCREENSHOT_DIR=/some/dir to save, per notebook, a screenshot of each widget
after its sliders were moved and of the whole page at the end.
Run alone: ``.venv/bin/python -m pytest tests/live -q``.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import time
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from playwright.sync_api import Error as PlaywrightError

from _lab import ROOT, LabServer, clear_notebook, prepare_copy, toc_notebooks

# GEOMECH_LIVE_NOTEBOOKS="book/a.ipynb book/b.ipynb" runs those instead (e.g. a chapter
# not yet in the table of contents).
NOTEBOOKS = os.environ.get("GEOMECH_LIVE_NOTEBOOKS", "").replace(",", " ").split() or toc_notebooks()

# Notebooks that have no widget on purpose (everything else must have at least one).
WITHOUT_WIDGETS = {
    "book/appendix_errata.ipynb": "generated errata tables",
    "book/computational_notes.ipynb": "benchmark tables generated from book/_generated/benchmarks.json",
    # its loops are explored with the gaits chapter's SnakeGaitExplorer, one chapter on
    "book/nonholonomy.ipynb": "worked examples and a figure; the loop explorer is the next chapter's",
    # a guide for reusers: the library's API in six executed tasks, its figure drawn on plain axes
    "book/using_geomech.ipynb": "worked examples of the library's API for reusers",
}

from chromium import LOCAL_HOSTS, LOCAL_SCHEMES  # noqa: E402  (tests/chromium.py; the browser fixture: tests/conftest.py)

TIMEOUT_MS = 30_000  # Playwright calls (navigation, locators)
KERNEL_READY_S = 90  # page load + kernel start
RUN_ALL_S = 300  # "Run All Cells" of one notebook (a chapter takes ~15-60 s, more on a loaded machine)
REDRAW_S = 30  # one slider move -> new PNG
SETTLE_S = 0.5  # the PNG and the kernel must stay unchanged this long after a redraw
QUIET_S = 3.0  # idle this long after handling a slider's values, with no new PNG: it redraws nothing
KEY_PRESSES = 5

# -- JavaScript run in the page (window.jupyterapp: --LabApp.expose_app_in_browser) ------

_PANEL = """
const app = window.jupyterapp;
let panel = null;
if (app && app.shell) {
  for (const w of app.shell.widgets("main")) {
    if (w.context && w.context.path === path) { panel = w; }
  }
}
"""

JS_STATUS = f"""
(path) => {{
  {_PANEL}
  const dialog = document.querySelector(".jp-Dialog");
  const out = {{
    app: !!app, panel: !!panel, ready: false, kernel: null,
    dialog: dialog ? dialog.innerText.slice(0, 600) : null, running: 0,
    open: window.__geomech_open || null,
  }};
  if (!panel) return out;
  const sc = panel.sessionContext;
  const kernel = sc && sc.session && sc.session.kernel;
  out.ready = !!(panel.context.isReady && sc.isReady);
  out.kernel = kernel ? kernel.status : null;
  out.running = Array.from(panel.node.querySelectorAll(".jp-InputPrompt"))
    .filter(e => e.textContent.includes("*")).length;
  return out;
}}
"""

# Opens the notebook in the JupyterLab of the page, as a click in the file browser would
# (JupyterLab's "docmanager:open" command; the notebook's kernel starts with it).
JS_OPEN = """
(path) => {
  window.__geomech_open = null;
  window.jupyterapp.commands.execute("docmanager:open", {path, factory: "Notebook"}).then(
    () => { window.__geomech_open = {ok: true}; },
    err => { window.__geomech_open = {error: String(err)}; });
}
"""

# Closes the notebook's panel without the "save changes?" dialog (the copy is thrown away).
JS_CLOSE = f"""
(path) => {{
  {_PANEL}
  if (panel) {{ panel.dispose(); }}
  return !!panel;
}}
"""

# JupyterLab has started and restored its (empty) workspace.
JS_LAB_STARTED = """
async () => { await window.jupyterapp.restored; return true; }
"""

# Records every error and stderr message of the kernel (including those caused by widget
# callbacks, which JupyterLab shows in no cell but in the log console).
JS_LISTEN = f"""
(path) => {{
  {_PANEL}
  const kernel = panel.sessionContext.session.kernel;
  window.__geomech_iopub = [];
  window.__geomech_comm_idle = {{count: 0, at: 0}};
  kernel.iopubMessage.connect((_, msg) => {{
    const t = msg.header.msg_type;
    const parent = (msg.parent_header && msg.parent_header.msg_type) || "";
    if (t === "status") {{
      window.__geomech_kernel_state = msg.content.execution_state;
      if (parent === "comm_msg" && msg.content.execution_state === "idle") {{
        // the kernel has handled a message of a widget (a slider's new value)
        window.__geomech_comm_idle = {{count: window.__geomech_comm_idle.count + 1, at: performance.now()}};
      }}
    }} else if (t === "error") {{
      window.__geomech_iopub.push({{parent, text: msg.content.ename + ": " + msg.content.evalue
        + "\\n" + (msg.content.traceback || []).join("\\n")}});
    }} else if (t === "stream" && msg.content.name === "stderr") {{
      window.__geomech_iopub.push({{parent, text: msg.content.text}});
    }}
  }});
  return kernel.id;
}}
"""

JS_RUN_ALL = f"""
(path) => {{
  {_PANEL}
  app.shell.activateById(panel.id);  // the command acts on the current notebook
  window.__geomech_run = null;
  app.commands.execute("notebook:run-all-cells").then(
    ok => {{ window.__geomech_run = {{ok: ok === undefined ? null : !!ok}}; }},
    err => {{ window.__geomech_run = {{error: String(err)}}; }});
}}
"""

JS_CELLS = f"""
(path) => {{
  {_PANEL}
  const cells = panel.content.model.cells;
  const out = [];
  for (let i = 0; i < cells.length; i++) {{
    const c = cells.get(i);
    if (c.type !== "code") continue;
    out.push({{
      index: i,
      source: c.sharedModel.getSource(),
      count: c.executionCount,
      outputs: c.outputs.toJSON(),
    }});
  }}
  return out;
}}
"""

# Marks the widgets displayed by cells (not those nested in other widgets) and describes them.
JS_WIDGETS = """
() => {
  const tops = Array.from(document.querySelectorAll(".jp-Notebook .jp-OutputArea-output > .jupyter-widgets"))
    .filter(el => !el.parentElement.closest(".jupyter-widgets"));
  return tops.map((el, i) => {
    el.setAttribute("data-geomech-widget", String(i));
    const cell = el.closest(".jp-Cell");
    const cells = Array.from(document.querySelectorAll(".jp-Notebook .jp-Cell"));
    return {
      index: i,
      cell: cells.indexOf(cell),
      sliders: el.querySelectorAll(".widget-slider").length,
      outputs: el.querySelectorAll(".widget-output").length,
      images: el.querySelectorAll(".widget-output img").length,
    };
  });
}
"""

# The images of a widget's Output areas, as one string (any redrawn image changes it).
JS_IMAGE_SRC = """
(el) => {
  const ims = Array.from(el.querySelectorAll(".widget-output img"));
  return ims.length ? ims.map(im => im.src).join("\\n") : null;
}
"""

# True once the widget's PNG differs from ``before``, or the kernel reported an error (a
# traceback, or "SomeError" at the start of a line, as ERROR_TEXT below) after message
# number ``seen``, or the kernel has handled the slider's messages (a widget message handled
# after the first ``handled`` of them) and stayed idle for ``QUIET_S`` with the PNG unchanged:
# a slider whose callback raised, or that redraws nothing, fails at once instead of waiting
# ``redraw_s`` for a figure that will not come. (A slider that works shows its new PNG
# before the kernel is idle again: the figure comes with the first value it handles.)
JS_REDRAWN_OR_RAISED = f"""
([el, before, seen, handled]) => {{
  const now = ({JS_IMAGE_SRC})(el);
  if (now !== null && now !== before) return "redrawn";
  if ((window.__geomech_iopub || []).slice(seen)
      .some(m => m.text.includes("Traceback") || /^\\w+Error\\b/m.test(m.text))) return "raised";
  const idle = window.__geomech_comm_idle;
  const quiet = idle.count > handled && window.__geomech_kernel_state === "idle"
    && performance.now() - idle.at > {1000 * QUIET_S};
  return quiet ? "idle" : null;
}}
"""

ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")
ERROR_TEXT = re.compile(r"^\w+Error\b", re.M)


def _bullets(items) -> str:
    return "\n".join(f"  - {item}" for item in items)


def _short(text: str, n: int = 1500) -> str:
    """At most ``n`` characters of a traceback: its head and its tail (the failing frame)."""
    text = ANSI.sub("", text).strip()
    return text if len(text) <= n else text[: n // 3] + "\n  [...]\n" + text[-2 * n // 3 :]


def _kernel_said(messages: list[dict], limit: int = 2) -> str:
    """The distinct error/stderr texts of the kernel, indented under a bullet list."""
    seen: list[str] = []
    for m in messages:
        text = _short(m["text"])
        if text and text not in seen:
            seen.append(text)
    more = f"\n    ({len(seen) - limit} more)" if len(seen) > limit else ""
    return "\n".join("    | " + t.replace("\n", "\n    | ") for t in seen[:limit]) + more


# -- fixtures -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """One JupyterLab for the module, serving a cleared copy of the book's folders."""
    if importlib.util.find_spec("jupyterlab") is None:
        pytest.fail("jupyterlab is not installed in this environment: run `make setup`", pytrace=False)
    if importlib.util.find_spec("ipykernel") is None:
        pytest.fail("ipykernel is not installed in this environment: run `make setup`", pytrace=False)
    base = tmp_path_factory.mktemp("live-lab")
    root = prepare_copy(base / "root", NOTEBOOKS)
    server = LabServer(root, base / "home")
    try:
        server.start()
    except RuntimeError as exc:
        pytest.fail(str(exc), pytrace=False)
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def lab_page(lab: LabServer, browser):
    """JupyterLab in a Chromium page, shared by the module's notebooks (see :class:`LabPage`)."""
    page = LabPage(lab, browser)
    try:
        yield page
    finally:
        page.discard()


# -- the check ----------------------------------------------------------------------------


class _Recorder:
    """External requests (aborted) and uncaught JavaScript exceptions of one page."""

    def __init__(self) -> None:
        self.clear()

    def clear(self) -> None:
        self.external: list[str] = []
        self.page_errors: list[str] = []
        self.console_errors: list[str] = []

    @staticmethod
    def is_local(url: str) -> bool:
        parts = urlsplit(url)
        if parts.scheme in LOCAL_SCHEMES:
            return True
        return parts.scheme in {"http", "https", "ws", "wss"} and parts.hostname in LOCAL_HOSTS

    def route(self, route) -> None:
        if self.is_local(route.request.url):
            route.continue_()
        else:
            self.external.append(f"{route.request.resource_type}: {route.request.url}")
            route.abort("blockedbyclient")

    def on_websocket(self, ws) -> None:
        if not self.is_local(ws.url):
            self.external.append(f"websocket: {ws.url}")

    def on_console(self, msg) -> None:
        if msg.type == "error":
            self.console_errors.append(msg.text[:300])

    def on_page_error(self, error) -> None:
        self.page_errors.append(str(error)[:1000])


class LabPage:
    """One Chromium page with JupyterLab loaded, for the notebooks checked one after another.

    :meth:`get` loads JupyterLab (an empty workspace of its own) the first time and after
    :meth:`discard`, which a notebook with problems calls: the next notebook then starts in
    a fresh JupyterLab. The recorder starts empty for each notebook.
    """

    def __init__(self, lab: LabServer, browser) -> None:
        self.lab = lab
        self.browser = browser
        self.rec = _Recorder()
        self.context = None
        self.page = None
        self.loads = 0

    def get(self, timings: dict[str, float]):
        if self.page is None:
            t0 = time.monotonic()
            self.loads += 1
            context = self.browser.new_context(viewport={"width": 1400, "height": 1000})
            context.set_default_timeout(TIMEOUT_MS)
            context.route("**/*", self.rec.route)
            page = context.new_page()
            page.on("websocket", self.rec.on_websocket)
            page.on("console", self.rec.on_console)
            page.on("pageerror", self.rec.on_page_error)
            self.context, self.page = context, page
            try:
                page.goto(f"{self.lab.url}/lab/workspaces/geomech-live-{self.loads}?token={self.lab.token}",
                          wait_until="domcontentloaded")
                page.wait_for_function("() => !!(window.jupyterapp && window.jupyterapp.shell)",
                                       timeout=KERNEL_READY_S * 1000)
                page.evaluate(JS_LAB_STARTED)
            except PlaywrightError as exc:
                raise AssertionError(f"JupyterLab did not start in the browser: {exc}") from exc
            timings["jupyterlab start"] = time.monotonic() - t0
        self.rec.clear()
        return self.page

    def discard(self) -> None:
        context, self.context, self.page = self.context, None, None
        if context is not None:
            try:
                context.close()
            except PlaywrightError:
                pass


class LiveNotebook:
    """Opens one notebook in JupyterLab and runs the checks; ``problems`` lists failures."""

    def __init__(self, lab_page: LabPage, notebook: str, shots: Path | None = None,
                 redraw_s: float = REDRAW_S) -> None:
        self.lab_page = lab_page
        self.lab = lab_page.lab
        self.redraw_s = redraw_s
        self.notebook = notebook  # path relative to the server's root_dir
        self.shots = shots
        self.problems: list[str] = []
        self.timings: dict[str, float] = {}
        self.widgets: list[dict] = []
        self.run_all_ok: bool | None = None
        self.view_count = 0
        self.rec = lab_page.rec

    # small helpers
    def _status(self) -> dict:
        try:
            return self.page.evaluate(JS_STATUS, self.notebook)
        except PlaywrightError as exc:  # e.g. the page is still navigating
            return {"ready": False, "kernel": None, "running": 0, "dialog": None, "error": str(exc)}

    def _wait(self, what: str, timeout_s: float, predicate, stable_s: float = 0.0) -> dict:
        """Poll JS_STATUS until ``predicate(status)`` has held for ``stable_s`` seconds;
        fail early on a dialog or a dead kernel."""
        deadline = time.monotonic() + timeout_s
        held_since = None
        while True:
            status = self._status()
            if status.get("dialog"):
                raise AssertionError(f"{what}: JupyterLab shows a dialog:\n{status['dialog']}")
            if (status.get("open") or {}).get("error"):
                raise AssertionError(f"{what}: JupyterLab could not open it: {status['open']['error']}")
            if status.get("kernel") in {"dead", "autorestarting", "restarting"}:
                raise AssertionError(f"{what}: the kernel is {status['kernel']}\n"
                                     f"server log:\n{self.lab.log_tail()}")
            if predicate(status):
                held_since = held_since or time.monotonic()
                if time.monotonic() - held_since >= stable_s:
                    return status
            else:
                held_since = None
            if time.monotonic() > deadline:
                raise AssertionError(f"{what}: not within {timeout_s:.0f} s (last state {status})")
            time.sleep(0.1)

    def _iopub(self) -> list[dict]:
        return self.page.evaluate("() => window.__geomech_iopub || []")

    def run(self) -> "LiveNotebook":
        try:
            self.page = self.lab_page.get(self.timings)
            self._open()
            self._run_all()
            self._check_cells()
            self._check_widgets()
            if self.shots:
                self.page.screenshot(path=str(self.shots / "page.png"))
        except (AssertionError, PlaywrightError) as exc:
            self.problems.append(str(exc))
            if self.shots and self.lab_page.page is not None:
                try:
                    self.lab_page.page.screenshot(path=str(self.shots / "failure.png"))
                except PlaywrightError:
                    pass
        finally:
            self._close()
            self.lab.shutdown_kernels()
        if self.rec.external:
            self.problems.append("requests that would leave this machine (blocked):\n"
                                 + _bullets(self.rec.external))
        if self.rec.page_errors:
            self.problems.append("uncaught JavaScript exceptions:\n" + _bullets(self.rec.page_errors))
        if self.problems and self.rec.console_errors:  # context for the failure, not a failure
            self.problems.append("(browser console errors:\n"
                                 + _bullets(self.rec.console_errors[:20]) + ")")
        if self.problems:  # the next notebook starts in a fresh JupyterLab
            self.lab_page.discard()
        return self

    def _close(self) -> None:
        try:
            if self.lab_page.page is not None:
                self.lab_page.page.evaluate(JS_CLOSE, self.notebook)
        except PlaywrightError as exc:
            self.problems.append(f"closing the notebook failed: {exc}")

    def _open(self) -> None:
        t0 = time.monotonic()
        self.page.evaluate(JS_OPEN, self.notebook)
        self._wait("opening the notebook and starting its kernel", KERNEL_READY_S,
                   lambda s: s["ready"] and s["kernel"] == "idle")
        self.page.evaluate(JS_LISTEN, self.notebook)
        self.timings["open"] = time.monotonic() - t0

    def _run_all(self) -> None:
        t0 = time.monotonic()
        self.page.evaluate(JS_RUN_ALL, self.notebook)

        # JupyterLab's command resolves when every cell has run (or one failed); then the
        # kernel must be idle with no [*] prompt, and stay so (outputs may still arrive).
        def done(s: dict) -> bool:
            return (s["kernel"] == "idle" and s["running"] == 0
                    and self.page.evaluate("() => window.__geomech_run") is not None)

        self._wait("Run All Cells", RUN_ALL_S, done, stable_s=SETTLE_S)
        result = self.page.evaluate("() => window.__geomech_run")
        if "error" in result:
            raise AssertionError(f"notebook:run-all-cells failed: {result['error']}")
        self.run_all_ok = result.get("ok")
        self.timings["run_all"] = time.monotonic() - t0

    def _check_cells(self) -> None:
        problems = []
        cells = self.page.evaluate(JS_CELLS, self.notebook)
        for cell in cells:
            source = cell["source"].strip()
            where = f"cell {cell['index']} ({source.splitlines()[0][:60] if source else 'empty'})"
            if source and cell["count"] is None:
                problems.append(f"{where}: did not run")
            for out in cell["outputs"]:
                if out.get("output_type") == "error":
                    tb = "\n".join(out.get("traceback") or []) or f"{out.get('ename')}: {out.get('evalue')}"
                    problems.append(f"{where}: error output\n{_short(tb)}")
                elif out.get("output_type") == "stream" and out.get("name") == "stderr":
                    text = "".join(out.get("text") or "")
                    if "Traceback" in text or re.search(r"^\w+Error\b", text, re.M):
                        problems.append(f"{where}: traceback on stderr\n{_short(text)}")
        if self.run_all_ok is False and not problems:
            problems.append("notebook:run-all-cells reported a failure")
        self.view_count = sum(
            "application/vnd.jupyter.widget-view+json" in (out.get("data") or {})
            for cell in cells for out in cell["outputs"]
        )
        if problems:
            raise AssertionError("cells with errors:\n" + _bullets(problems))

    def _check_widgets(self) -> None:
        t0 = time.monotonic()
        text = self.page.inner_text(".jp-Notebook")
        if "Error displaying widget" in text:
            raise AssertionError("the notebook shows 'Error displaying widget'")
        self.widgets = self.page.evaluate(JS_WIDGETS)
        if len(self.widgets) != self.view_count:
            raise AssertionError(f"{self.view_count} widget outputs in the notebook model but "
                                 f"{len(self.widgets)} widgets rendered")
        if not self.widgets and self.notebook not in WITHOUT_WIDGETS:
            raise AssertionError("the chapter has no widget (every chapter is expected to have "
                                 "at least one Explorer; list exceptions in WITHOUT_WIDGETS)")
        problems = []
        for w in self.widgets:
            where = f"widget {w['index']} (cell {w['cell']})"
            if w["sliders"] < 1 or w["images"] < 1:
                problems.append(f"{where}: expected an Explorer (>= 1 slider and a PNG in its "
                                f"Output), found {w['sliders']} sliders and {w['images']} images")
                continue
            problems += self._move_sliders(w, where)
        self.timings["widgets"] = time.monotonic() - t0
        if problems:
            raise AssertionError("widgets that did not work:\n" + _bullets(problems))

    def _settle(self, widget_el) -> tuple[str | None, bool]:
        """Wait until the widget's PNG and the kernel stay unchanged for SETTLE_S.

        Five key presses can reach the kernel as several updates, each redrawing: the
        first new PNG is not necessarily the last one.
        """
        deadline = time.monotonic() + self.redraw_s
        src = self.page.evaluate(JS_IMAGE_SRC, widget_el)
        stable_since = time.monotonic()
        while time.monotonic() < deadline:
            time.sleep(0.1)
            now = self.page.evaluate(JS_IMAGE_SRC, widget_el)
            busy = self._status()["kernel"] != "idle"
            if now != src or busy:
                src, stable_since = now, time.monotonic()
            elif time.monotonic() - stable_since >= SETTLE_S:
                return src, True
        return src, False

    def _move_sliders(self, w: dict, where: str) -> list[str]:
        problems = []
        root = self.page.locator(f'[data-geomech-widget="{w["index"]}"]')
        root.scroll_into_view_if_needed()
        widget_el = root.element_handle()
        sliders = root.locator(".widget-slider")
        src_before, settled = self._settle(widget_el)
        moved = 0
        for j in range(sliders.count()):
            slider = sliders.nth(j)
            if not slider.is_visible():  # e.g. on a tab that is not shown
                continue
            moved += 1
            label = slider.locator(".widget-label").first.inner_text().strip() or f"slider {j}"
            if not settled:
                problems.append(f"{where}: the figure did not settle (kept changing, or the "
                                f"kernel stayed busy) before moving {label!r}")
                break
            handle = slider.locator(".noUi-handle").first
            readout = slider.locator(".widget-readout").first
            n_iopub = len(self._iopub())
            n_handled = self.page.evaluate("() => window.__geomech_comm_idle.count")
            value_before = readout.inner_text().strip()
            lo = float(handle.get_attribute("aria-valuemin"))
            hi = float(handle.get_attribute("aria-valuemax"))
            now = float(handle.get_attribute("aria-valuenow"))
            key = "ArrowRight" if now < (lo + hi) / 2 else "ArrowLeft"  # away from the nearer end
            t0 = time.monotonic()
            handle.scroll_into_view_if_needed()
            handle.focus()
            for _ in range(KEY_PRESSES):
                handle.press(key)
            value_after = value_before
            deadline = time.monotonic() + 3
            while value_after == value_before and time.monotonic() < deadline:
                time.sleep(0.05)
                value_after = readout.inner_text().strip()
            if value_after == value_before:
                problems.append(f"{where}: slider {label!r} did not move with {key} "
                                f"(value {value_before})")
                continue
            try:
                ended = self.page.wait_for_function(JS_REDRAWN_OR_RAISED, arg=[widget_el, src_before, n_iopub, n_handled],
                                                    timeout=self.redraw_s * 1000).json_value()
            except PlaywrightError:
                ended = None
            changed = self.page.evaluate(JS_IMAGE_SRC, widget_el) not in (None, src_before)
            src_before, settled = self._settle(widget_el)
            self.timings[f"redraw {w['index']}:{label}"] = time.monotonic() - t0
            messages = self._iopub()[n_iopub:]
            errors = [m for m in messages if "Traceback" in m["text"] or ERROR_TEXT.search(m["text"])]
            if errors:  # whether or not a figure came first
                problems.append(f"{where}: moving {label!r} from {value_before} to {value_after} "
                                f"raised in the kernel:\n" + _kernel_said(errors))
            elif not changed:
                problems.append(f"{where}: moving {label!r} from {value_before} to {value_after} "
                                "did not change the figure " + (
                                    f"(the kernel handled the new value and stayed idle {QUIET_S:.0f} s)"
                                    if ended == "idle" else f"within {self.redraw_s:.0f} s")
                                + ("; the kernel said:\n" + _kernel_said(messages) if messages else ""))
        if not moved:
            problems.append(f"{where}: none of its {sliders.count()} sliders is visible")
        if self.shots:
            root.screenshot(path=str(self.shots / f"widget-{w['index']}.png"))
        return problems


# -- tests --------------------------------------------------------------------------------


def test_toc_lists_notebooks() -> None:
    """Fails (never skips) when the table of contents has no notebook to run."""
    assert NOTEBOOKS, "_toc.yml lists no .ipynb chapter"


@pytest.mark.parametrize("notebook", NOTEBOOKS)
def test_notebook_in_jupyterlab(notebook: str, lab: LabServer, lab_page: LabPage) -> None:
    assert (ROOT / notebook).is_file(), f"{notebook} is listed (in _toc.yml) but does not exist"
    # Copy the notebook again now: chapters change while the suite runs.
    copy = lab.root_dir / notebook
    copy.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(ROOT / notebook, copy)
    clear_notebook(copy)
    shots = None
    if os.environ.get("GEOMECH_SCREENSHOT_DIR"):
        shots = Path(os.environ["GEOMECH_SCREENSHOT_DIR"]) / "live" / Path(notebook).stem
        shots.mkdir(parents=True, exist_ok=True)
    live = LiveNotebook(lab_page, notebook, shots).run()
    timings = ", ".join(f"{k} {v:.1f} s" for k, v in live.timings.items()
                        if not k.startswith("redraw"))
    print(f"{notebook}: {len(live.widgets)} widget(s); {timings}")
    assert not live.problems, f"{notebook} in JupyterLab:\n" + "\n".join(live.problems) + (
        f"\n(timings: {timings})")


# -- the check checked: it must catch a broken widget and a failing cell -------------------

_BROKEN_WIDGET = '''\
from geomech_book.explorers.base import Explorer


class Broken(Explorer):
    PARAMETERS = {
        "a": ("a", 0.0, 1.0, 0.05, 0.5),  # redraws
        "b": ("b", 0.0, 1.0, 0.05, 0.5),  # ignored by the figure
        "c": ("c", 0.0, 1.0, 0.05, 0.5),  # raises when moved
    }

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(2, 2), dpi=50)
        plt.close(fig)
        (self._line,) = ax.plot([0, 1], [0, 0.5])
        ax.set_ylim(0, 1)
        return fig

    def _redraw(self):
        if self.values["c"] != 0.5:
            raise ValueError("selftest: c moved")
        self._line.set_ydata([0, self.values["a"]])


broken = Broken()
broken.widget
'''


def _write_notebook(path: Path, *sources: str) -> None:
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in sources]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)",
                                 "language": "python"}
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)


def test_check_catches_broken_widget_and_failing_cell(lab: LabServer, lab_page: LabPage) -> None:
    """The live check itself: a slider that does not redraw, one whose callback raises in
    the kernel, and a cell that raises must all be reported (a working slider must not)."""
    _write_notebook(lab.root_dir / "_selftest" / "broken_widget.ipynb", _BROKEN_WIDGET)
    _write_notebook(lab.root_dir / "_selftest" / "failing_cell.ipynb",
                    "print('before')", "raise RuntimeError('selftest: this cell fails')",
                    "print('never run')")

    # 20 s for a working slider to redraw: a machine loaded by the rest of the suite has
    # taken more than 8 s. The broken sliders are reported sooner: once the kernel has handled
    # their values ('c' raises; 'b' stays idle QUIET_S with the PNG unchanged).
    widget = LiveNotebook(lab_page, "_selftest/broken_widget.ipynb", redraw_s=20).run()
    report = "\n".join(widget.problems)
    assert len(widget.widgets) == 1, report
    assert "'b' from 0.50 to" in report and "did not change the figure (the kernel handled" in report, report
    assert "'c' from 0.50 to" in report and "selftest: c moved" in report, report
    assert "'a' from" not in report, report

    cell = LiveNotebook(lab_page, "_selftest/failing_cell.ipynb").run()
    report = "\n".join(cell.problems)
    assert "cell 1" in report and "selftest: this cell fails" in report, report
    assert "cell 2" in report and "did not run" in report, report
