"""Helpers of the live JupyterLab test (``test_jupyterlab.py``).

* :func:`toc_notebooks`: the chapter notebooks listed in ``_toc.yml``;
* :func:`prepare_copy`: copies ``book/`` to a temporary folder with every notebook's
  outputs and stored widget state cleared (so that whatever the browser shows was made
  by this run; the repository's notebooks are never touched);
* :class:`LabServer`: one headless JupyterLab on 127.0.0.1 with its own config, data,
  runtime, settings and workspaces folders, that fetches no news and checks for no
  updates, started from this interpreter's environment (the project's venv).

Not a ``conftest.py`` on purpose: ``tests/conftest.py`` is imported as ``conftest`` by the
unit tests, and a second one in this folder would replace it in ``sys.modules``.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT / "tests") not in sys.path:  # tests/book_toc.py (pytest puts tests/ there already)
    sys.path.insert(0, str(ROOT / "tests"))
from book_toc import TOC, toc_entries  # noqa: E402

# Settings of JupyterLab's own plugins for the test session (user settings in a temporary
# JUPYTERLAB_SETTINGS_DIR).  No news, no update check, no toasts over the notebook, no
# extension manager (it would ask PyPI for extension lists).
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
        "doNotDisturbMode": True,
    },
    "@jupyterlab/extensionmanager-extension/plugin.jupyterlab-settings": {"enabled": False},
    # The "Kernel" / "Save" dialogs must never block the run: autosave off, no
    # confirmation when a page closes.
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    # Every cell stays in the DOM (no virtual scrolling), so that every widget is found.
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}


def toc_notebooks(toc: Path = TOC) -> list[str]:
    """Every ``file:`` entry of the table of contents that is a notebook, in toc order.

    Entries are written without suffix; an entry is a notebook if ``<entry>.ipynb`` exists
    (or it is written with ``.ipynb``).  An entry with neither a notebook nor another source
    file next to it is returned as ``<entry>.ipynb`` so that the test fails loudly for it.
    """
    entries = toc_entries(toc)
    notebooks: list[str] = []
    for entry in entries:
        path = ROOT / entry
        if path.suffix == ".ipynb":
            candidate = path
        elif path.with_suffix(".ipynb").exists():
            candidate = path.with_suffix(".ipynb")
        elif any(path.with_suffix(s).exists() for s in (".md", ".rst", ".py")):
            continue  # a text page, not a notebook
        else:
            candidate = path.with_suffix(".ipynb")  # missing: let the test say so
        rel = candidate.relative_to(ROOT).as_posix()
        if rel not in notebooks:
            notebooks.append(rel)
    return notebooks


def clear_notebook(path: Path) -> None:
    """Remove outputs, execution counts and stored widget state from a notebook (in place)."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    for cell in nb.get("cells", []):
        if cell.get("cell_type") == "code":
            cell["outputs"] = []
            cell["execution_count"] = None
    nb.get("metadata", {}).pop("widgets", None)
    path.write_text(json.dumps(nb, indent=1, ensure_ascii=False), encoding="utf-8")


def prepare_copy(dest: Path, notebooks: list[str]) -> Path:
    """Copy the folders holding ``notebooks`` (relative to ROOT) under ``dest``, cleared."""
    folders = sorted({Path(nb).parent for nb in notebooks})
    ignore = shutil.ignore_patterns(".ipynb_checkpoints", "_build", "__pycache__", "*.pyc")
    for folder in folders:
        src = ROOT / folder
        if src.is_dir():
            shutil.copytree(src, dest / folder, ignore=ignore, dirs_exist_ok=True)
    for path in dest.rglob("*.ipynb"):
        clear_notebook(path)
    return dest


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class LabServer:
    """A headless JupyterLab serving ``root_dir``; use as a context manager."""

    def __init__(self, root_dir: Path, home: Path, startup_timeout: float = 90.0) -> None:
        self.root_dir = root_dir
        self.home = home
        self.startup_timeout = startup_timeout
        self.token = secrets.token_hex(24)
        self.port = 0
        self.proc: subprocess.Popen | None = None
        self.log_path = home / "jupyterlab.log"

    # -- environment -------------------------------------------------------------------
    def _env(self) -> dict[str, str]:
        """Temporary user folders.  The venv's own ``share/jupyter`` (lab extensions such as
        the ipywidgets manager, the python3 kernelspec) stays on the data path: jupyter
        always searches ``sys.prefix`` besides JUPYTER_DATA_DIR."""
        dirs = {
            "JUPYTER_CONFIG_DIR": self.home / "config",
            "JUPYTER_DATA_DIR": self.home / "data",
            "JUPYTER_RUNTIME_DIR": self.home / "runtime",
            "JUPYTERLAB_SETTINGS_DIR": self.home / "lab-settings",
            "JUPYTERLAB_WORKSPACES_DIR": self.home / "lab-workspaces",
            "IPYTHONDIR": self.home / "ipython",
        }
        for d in dirs.values():
            d.mkdir(parents=True, exist_ok=True)
        for rel, values in LAB_SETTINGS.items():
            f = dirs["JUPYTERLAB_SETTINGS_DIR"] / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_text(json.dumps(values, indent=1), encoding="utf-8")
        env = dict(os.environ)
        env.update({k: str(v) for k, v in dirs.items()})
        env.pop("JUPYTER_PATH", None)
        env.pop("JUPYTER_CONFIG_PATH", None)
        env.pop("JUPYTER_TOKEN", None)
        env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
        return env

    def _argv(self) -> list[str]:
        argv = [
            sys.executable, "-m", "jupyter", "lab",
            "--no-browser",
            "--ip=127.0.0.1",
            f"--port={self.port}",
            "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root_dir}",
            "--ServerApp.open_browser=False",
            # no news feed, no update check, no extension-manager listing from PyPI
            "--LabApp.news_url=None",
            "--LabApp.check_for_updates_class=jupyterlab.handlers.announcements.NeverCheckForUpdate",
            "--LabApp.extension_manager=readonly",
            # lets the test drive JupyterLab's commands and read its models
            "--LabApp.expose_app_in_browser=True",
            # no terminals, no "lab build" prompts
            "--ServerApp.terminals_enabled=False",
            "--LabApp.dev_mode=False",
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            argv.append("--allow-root")
        return argv

    # -- life cycle ----------------------------------------------------------------------
    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def api(self, method: str, path: str, body: dict | None = None, timeout: float = 10.0):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(
            f"{self.url}{path}", data=data, method=method,
            headers={"Authorization": f"token {self.token}", "Content-Type": "application/json"},
        )
        with urllib.request.urlopen(req, timeout=timeout) as resp:
            raw = resp.read()
        return json.loads(raw) if raw else None

    def start(self) -> "LabServer":
        env = self._env()
        last_error = ""
        for _attempt in range(3):  # a port picked by free_port() can be taken meanwhile
            self.port = free_port()
            log = open(self.log_path, "ab")
            self.proc = subprocess.Popen(
                self._argv(), cwd=self.root_dir, env=env, stdin=subprocess.DEVNULL,
                stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
            )
            log.close()
            deadline = time.monotonic() + self.startup_timeout
            while time.monotonic() < deadline:
                if self.proc.poll() is not None:
                    break
                try:
                    status = self.api("GET", "/api/status", timeout=2)
                    if isinstance(status, dict):
                        return self
                except (urllib.error.URLError, ConnectionError, OSError, ValueError):
                    pass
                time.sleep(0.25)
            last_error = self.log_tail()
            self.stop()
        raise RuntimeError(f"JupyterLab did not answer /api/status:\n{last_error}")

    def stop(self) -> None:
        proc, self.proc = self.proc, None
        if proc is None or proc.poll() is not None:
            return
        try:  # the clean way: the server shuts its kernels down and exits
            self.api("POST", "/api/shutdown", timeout=5)
            proc.wait(timeout=20)
        except Exception:
            pass
        for sig in (signal.SIGTERM, signal.SIGKILL):
            if proc.poll() is not None:
                break
            try:
                os.killpg(proc.pid, sig)  # our own process group (start_new_session)
            except ProcessLookupError:
                break
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass

    def log_tail(self, n: int = 60) -> str:
        try:
            lines = self.log_path.read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError:
            return ""
        return "\n".join(lines[-n:])

    def shutdown_kernels(self) -> None:
        """Shut every running kernel down (between notebooks, to keep the 2 cores free)."""
        try:
            for s in self.api("GET", "/api/sessions") or []:
                self.api("DELETE", f"/api/sessions/{s['id']}")
        except Exception:
            pass

    def __enter__(self) -> "LabServer":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()
