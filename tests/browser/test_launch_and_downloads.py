"""The download menu of every page, and the launch and repository buttons (issue: reader's experience).

* The built book (``_build/html``, made by ``make book`` or ``make book-stored``): every
  page of the table of contents offers its notebook (``.ipynb``) and its MyST Markdown twin
  (``.md``) for download, both files exist, and the twin holds the same cells as the page's
  source (book/_ext/book_pages.py writes it with jupytext). The launch and repository
  buttons appear exactly when ``_config.yml`` names a repository.
* A small build of three pages with a sample repository and a sample JupyterHub: every
  notebook page links to Binder, the JupyterHub and Colab at the notebook's path in that
  repository (a path that exists in this one), and to the repository itself.
"""

from __future__ import annotations

import html
import os
import re
import subprocess
import sys
from pathlib import Path
from urllib.parse import parse_qsl, unquote, urlsplit

import pytest
import yaml
from book_toc import source_of, toc_entries

ROOT = Path(__file__).resolve().parents[2]
HTML_DIR = Path(os.environ.get("GEOMECH_HTML_DIR", ROOT / "_build" / "html")).resolve()
CONFIG = yaml.safe_load((ROOT / "_config.yml").read_text())


def _links(page_html: str) -> list[str]:
    return [html.unescape(h) for h in re.findall(r'href="([^"]+)"', page_html)]


def _canonical(url: str) -> tuple:
    """A URL with its query decoded, so that equivalent percent-encodings compare equal."""
    parts = urlsplit(url)
    return parts.scheme, parts.netloc, unquote(parts.path), tuple(sorted(parse_qsl(parts.query)))


def _cells(notebook) -> list[tuple[str, str]]:
    return [(c.cell_type, c.source.strip()) for c in notebook.cells if c.source.strip()]


PAGES = toc_entries()
needs_site = pytest.mark.skipif(not (HTML_DIR / "index.html").exists(), reason="book not built (make book)")


@needs_site
@pytest.mark.parametrize("page", PAGES)
def test_every_page_offers_ipynb_and_md(page):
    import jupytext

    page_html = (HTML_DIR / f"{page}.html").read_text()
    menu = page_html[page_html.index('aria-label="Download this page"'):]
    menu = menu[: menu.index("</ul>")]
    downloads = {Path(h).suffix: h for h in _links(menu) if "/_sources/" in h}
    assert set(downloads) == {".ipynb", ".md"}, f"{page}: download menu offers {sorted(downloads)}"
    files = {s: (HTML_DIR / page).parent / h for s, h in downloads.items()}
    for suffix, path in files.items():
        assert path.resolve().is_file(), f"{page}: the {suffix} download {path} does not exist"
    source = source_of(page)
    original = jupytext.read(source)
    for suffix, path in files.items():
        copy = jupytext.read(path.resolve())
        assert _cells(copy) == _cells(original), f"{page}: the {suffix} download differs from {source.name}"


@needs_site
def test_launch_and_repository_buttons_appear_exactly_with_a_repository():
    has_repository = bool(str(CONFIG.get("repository", {}).get("url") or "").strip())
    for page in PAGES:
        page_html = (HTML_DIR / f"{page}.html").read_text()
        assert ("repository-button" in page_html) == has_repository, page
        if source_of(page).suffix == ".ipynb" and has_repository:
            assert "launch-buttons" in page_html, page
        if not has_repository:
            assert "launch-buttons" not in page_html, page


SAMPLE_REPOSITORY = "https://github.com/geomech-sample/geomech-book"
SAMPLE_HUB = "https://hub.geomech-sample.org"
SAMPLE_PAGES = ["book/intro", "book/se2_actions", "book/notation"]


@pytest.fixture(scope="module")
def sample_build(tmp_path_factory):
    """The intro, one chapter and the notation page, built with a sample repository and hub."""
    tmp = tmp_path_factory.mktemp("launch")
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    config["repository"]["url"] = SAMPLE_REPOSITORY
    config["launch_buttons"]["jupyterhub_url"] = SAMPLE_HUB
    config["execute"]["execute_notebooks"] = "off"
    config["sphinx"]["local_extensions"] = {"book_pages": str(ROOT / "book" / "_ext")}
    config["bibtex_bibfiles"] = [str(ROOT / b) for b in config["bibtex_bibfiles"]]
    (tmp / "_config.yml").write_text(yaml.safe_dump(config, sort_keys=False))
    toc = {"format": "jb-book", "root": SAMPLE_PAGES[0], "chapters": [{"file": f} for f in SAMPLE_PAGES[1:]]}
    (tmp / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False))
    # Not strict (-W): the three pages link to chapters this build leaves out. Warnings about
    # the buttons are checked below instead.
    cmd = [str(Path(sys.executable).with_name("jupyter-book")), "build", str(ROOT), "--keep-going",
           "--config", str(tmp / "_config.yml"), "--toc", str(tmp / "_toc.yml"), "--path-output", str(tmp)]
    run = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-4000:]
    about_buttons = [line for line in (run.stdout + run.stderr).splitlines()
                     if "WARNING" in line and re.search(r"repositor|launch|binder|colab|jupyterhub|thebe", line, re.I)]
    assert not about_buttons, about_buttons
    return tmp / "_build" / "html"


def test_sample_repository_gives_every_launch_link(sample_build):
    page = "book/se2_actions"
    links = _links((sample_build / f"{page}.html").read_text())
    notebook = f"{page}.ipynb"
    assert (ROOT / notebook).exists()
    org_repo = SAMPLE_REPOSITORY.removeprefix("https://github.com/")
    repo = org_repo.split("/")[1]
    expected = {
        "Binder": f"https://mybinder.org/v2/gh/{org_repo}/main?urlpath=lab/tree/{notebook}",
        "JupyterHub": (f"{SAMPLE_HUB}/hub/user-redirect/git-pull?repo={SAMPLE_REPOSITORY}"
                       f"&urlpath=lab/tree/{repo}/{notebook}&branch=main"),
        "Colab": f"https://colab.research.google.com/github/{org_repo}/blob/main/{notebook}",
        "repository": SAMPLE_REPOSITORY,
        "issues": f"{SAMPLE_REPOSITORY}/issues/new?title=Issue%20on%20page%20%2F{page.replace('/', '%2F')}.html&body=Your%20issue%20content%20here.",
        "edit": f"{SAMPLE_REPOSITORY}/edit/main/{notebook}",
    }
    missing = {name: url for name, url in expected.items() if _canonical(url) not in {_canonical(l) for l in links}}
    assert not missing, f"missing links {missing}; the page links to {sorted(set(l for l in links if 'sample' in l))}"


def test_sample_repository_gives_live_code(sample_build):
    """Thebe is configured for the sample repository's Binder, and its inline script appears once."""
    page_html = (sample_build / "book/se2_actions.html").read_text()
    assert "btn-launch-thebe" in page_html and "initThebeSBT()" in page_html
    assert page_html.count("const THEBE_JS_URL") == 1
    assert "sphinx-thebe.js" in page_html
    config = page_html[page_html.index('<script type="text/x-thebe-config">'):]
    config = config[: config.index("</script>")]
    org_repo = SAMPLE_REPOSITORY.removeprefix("https://github.com/")
    assert f'repo: "{org_repo}"' in config and 'ref: "main"' in config
    assert 'path: "./book"' in config  # the kernel starts in the notebook's folder


@needs_site
def test_without_repository_no_thebe():
    """The book as configured (no repository): no Thebe script on any page."""
    if str(CONFIG.get("repository", {}).get("url") or "").strip():
        pytest.skip("_config.yml names a repository")
    for page in PAGES:
        assert "THEBE_JS_URL" not in (HTML_DIR / f"{page}.html").read_text(), page


def test_sample_repository_live_code_runs_in_chromium(sample_build):
    """In Chromium the page has no script error, and the Live Code button asks for Thebe.

    Offline the request to unpkg.com is answered here with a stub instead of Thebe itself;
    the test asserts that the click requests the configured Thebe bundle.
    """
    import functools
    import http.server
    import threading

    from chromium import LOCAL_HOSTS, launch
    from playwright.sync_api import sync_playwright

    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(sample_build))
    handler.log_message = lambda *a, **k: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    errors, asked = [], []
    try:
        with sync_playwright() as p:
            browser = launch(p)
            page = browser.new_page()
            page.on("pageerror", lambda e: errors.append(str(e)))

            def route(r):
                host = urlsplit(r.request.url).hostname
                if host in LOCAL_HOSTS:
                    return r.continue_()
                asked.append(r.request.url)
                if "thebe" in r.request.url:  # a stand-in bundle: records the bootstrap call
                    return r.fulfill(status=200, content_type="application/javascript",
                                     body="window.thebelab = {on() {}, bootstrap() { window.__bootstrapped = true; }};")
                return r.abort()

            page.route("**/*", route)
            port = server.server_address[1]
            page.goto(f"http://127.0.0.1:{port}/book/se2_actions.html", wait_until="load", timeout=120_000)
            assert not errors, errors
            page.evaluate("initThebeSBT()")
            page.wait_for_function("window.__bootstrapped === true", timeout=30_000)
            browser.close()
    finally:
        server.shutdown()
    assert "https://unpkg.com/thebe@0.8.2/lib/index.js" in asked, asked
    assert not errors, errors


def test_sample_repository_text_pages_have_no_launch_menu(sample_build):
    """A page without code (the notation page) has nothing to launch, but links to the repository."""
    page_html = (sample_build / "book/notation.html").read_text()
    assert "launch-buttons" not in page_html
    assert SAMPLE_REPOSITORY in _links(page_html)
