"""Sphinx extension of the book (registered in _config.yml under ``sphinx.local_extensions``).

Download menu: every page offers its notebook (``.ipynb``) and its MyST Markdown twin
(``.md``, the text form jupytext pairs with the notebook), whichever of the two the page's
source is; the other is converted with jupytext into ``_build/html/_sources/`` as the page
is written. sphinx-book-theme alone offers only the source file.

Launch and repository buttons: Binder, JupyterHub and Colab open a notebook of the book's
repository, and the repository, issues and edit buttons link to it; all of them need the
repository's public URL (``repository.url`` in _config.yml). They are turned on here when
it is set, and off while it is empty, so that no page shows a button that leads nowhere.

Live Code (Thebe): with a repository, sphinx_thebe is loaded (it is left out of the
extension list otherwise, since Thebe runs the cells on a Binder of the repository), and
the inline script it registers twice is written once.

tests/browser/test_launch_and_downloads.py checks the menu of every page, the files, and
(building the book with a sample repository) every launch link.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["setup"]

# sphinx-book-theme builds its header buttons at priority 501.
_AFTER_THEME = 510


def _twin(pagename: str, source: Path, outdir: Path) -> tuple[str, str] | None:
    """Write the other format of ``source`` next to the copied sources; (url suffix, label)."""
    import jupytext

    if source.suffix == ".ipynb":
        target, fmt, text = outdir / "_sources" / f"{pagename}.md", "md:myst", ".md"
    elif source.suffix == ".md":
        target, fmt, text = outdir / "_sources" / f"{pagename}.ipynb", "ipynb", ".ipynb"
    else:
        return None
    notebook = jupytext.read(source)
    if source.suffix == ".ipynb":
        # the text twin carries no outputs; drop them before writing
        for cell in notebook.cells:
            if cell.cell_type == "code":
                cell.outputs = []
                cell.execution_count = None
    target.parent.mkdir(parents=True, exist_ok=True)
    jupytext.write(notebook, target, fmt=fmt)
    return f"{pagename}{target.suffix}", text


def add_twin_download(app, pagename, templatename, context, doctree):
    buttons = context.get("header_buttons")
    if not buttons or not context.get("page_source_suffix"):
        return
    group = next((b for b in buttons if b.get("label") == "download-buttons"), None)
    if group is None:
        return
    source = Path(app.env.doc2path(pagename))
    twin = _twin(pagename, source, Path(app.outdir))
    if twin is None:
        return
    rel, text = twin
    if any(b.get("text") == text for b in group["buttons"]):
        return
    entry = {
        "type": "link",
        "url": f"{context['pathto']('_sources', 1)}/{rel}",
        "text": text,
        "tooltip": "Download as a Jupyter notebook" if text == ".ipynb" else "Download as MyST Markdown (jupytext)",
        "icon": "fas fa-code" if text == ".ipynb" else "fas fa-file-lines",
        "label": "download-twin-button",
    }
    pdf = next((i for i, b in enumerate(group["buttons"]) if b.get("label") == "download-pdf-button"), len(group["buttons"]))
    group["buttons"].insert(pdf, entry)


_NEEDS_REPOSITORY = ("use_repository_button", "use_issues_button", "use_edit_page_button")


def repository_buttons(app, config):
    """With a repository URL: the repository, issues and edit buttons; without: no launch menu.

    (_config.yml keeps the three ``use_*`` options off because Jupyter Book refuses them
    while the URL is empty.)
    """
    opts = config.html_theme_options
    has_repository = bool(str(opts.get("repository_url") or "").strip())
    for key in _NEEDS_REPOSITORY:
        opts[key] = has_repository
    if not has_repository:
        opts["launch_buttons"] = {}


def drop_repeated_scripts(app, pagename, templatename, context, doctree):
    """Each script once: sphinx-thebe registers its inline ``const THEBE_JS_URL = ...`` script
    twice under Jupyter Book, and the second ``const`` is a SyntaxError on every page."""
    seen, unique = set(), []
    for js in context.get("script_files", []):
        # an inline script has filename None or "" depending on who added it
        key = (getattr(js, "filename", str(js)) or None, tuple(sorted(getattr(js, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            unique.append(js)
    context["script_files"] = unique


def setup(app):
    # Jupyter Book hands its configuration to Sphinx as overrides (there is no conf.py).
    cfg = app.config
    opts = {**cfg._raw_config, **getattr(cfg, "overrides", getattr(cfg, "_overrides", {}))}.get("html_theme_options", {})
    if str(opts.get("repository_url") or "").strip() and opts.get("launch_buttons", {}).get("thebe"):
        app.setup_extension("sphinx_thebe")
    app.connect("config-inited", repository_buttons)
    app.connect("html-page-context", add_twin_download, priority=_AFTER_THEME)
    app.connect("html-page-context", drop_repeated_scripts, priority=_AFTER_THEME)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
