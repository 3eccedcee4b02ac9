"""``glue``: a value computed in a chapter, pasted into its prose (``{glue:text}`name```).

The same record as ``myst_nb.glue`` writes (tested equal in ``tests/book/test_glue.py``), without
its import cost: ``myst_nb.ext.glue`` imports ``nbformat``, which imports ``jsonschema``, which
imports ``rfc3987_syntax``, which builds a grammar at import (about 1.4 s on these machines, paid
by every chapter's kernel). The record is one display output: the value's mimebundle, with the
keys prefixed by ``application/papermill.record/`` when it is not displayed, and
``metadata["scrapbook"] = {"name": name, "mime_prefix": prefix}``, from which Jupyter Book's
``{glue}`` roles and directives read it when the book is built.
"""

from __future__ import annotations

__all__ = ["glue", "GLUE_PREFIX"]

#: The prefix of the mime types of a glued value that is not displayed (myst-nb's).
GLUE_PREFIX = "application/papermill.record/"


def glue(name: str, variable, display: bool = True) -> None:
    """Store the display value of ``variable`` under ``name``, for ``{glue}`` in the chapter's prose.

    Args:
        name: the key the prose refers to (unique in the book).
        variable: any object; what is stored is what a notebook would display for it.
        display: also show it in the cell's output.

    Example:
        >>> glue("answer", 42, display=False)  # outside a kernel IPython displays nothing
    """
    from IPython.core.formatters import format_display_data
    from IPython.display import display as ipython_display

    mimebundle, metadata = format_display_data(variable)
    prefix = "" if display else GLUE_PREFIX
    metadata["scrapbook"] = {"name": name, "mime_prefix": prefix}
    ipython_display({prefix + k: v for k, v in mimebundle.items()}, raw=True, metadata=metadata)
