"""Interactive explorers for the chapters, built from the library so they can be tested.

Each explorer is a plain Python object holding

* ``controls``: a dict of ipywidgets sliders, keyed by parameter name;
* ``figure``: the matplotlib figure it draws into (updated in place);
* ``widget``: the ipywidgets container to display in a notebook;
* ``set(**values)``: change parameters programmatically (out-of-range values are clamped and
  the clamping is reported in ``status``, a visible HTML line under the controls);
* ``model()``: the quantities the figure shows, computed by the library.

Static HTML has no kernel, so chapters also show ``explorer.figure`` at the default values.
One module per chapter (``geomech_book.explorers.actions``, ``geomech_book.explorers.snake_frames``...);
import an explorer from its module. ``Explorer`` and ``ActionsExplorer`` are re-exported here,
and :func:`all_explorers` lists every explorer of the chapters (the tests and the benchmarks
take them from it, so a new chapter's explorer joins them by itself).
"""

import importlib
import pkgutil

from geomech_book.explorers.actions import ActionsExplorer
from geomech_book.explorers.base import Explorer

__all__ = ["Explorer", "ActionsExplorer", "all_explorers"]


def all_explorers() -> dict:
    """Every explorer class of the chapters' modules, as ``{"module.ClassName": class}``, sorted.

    An explorer is a subclass of :class:`~geomech_book.explorers.base.Explorer` with
    ``PARAMETERS``, defined in one of this package's modules (not merely imported there).

    Example:
        >>> explorers = all_explorers()
        >>> explorers["actions.ActionsExplorer"] is ActionsExplorer
        True
    """
    found = {}
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        for obj in vars(module).values():
            if (isinstance(obj, type) and issubclass(obj, Explorer) and obj is not Explorer
                    and obj.__module__ == module.__name__ and obj.PARAMETERS):
                found[f"{info.name}.{obj.__name__}"] = obj
    return dict(sorted(found.items()))

