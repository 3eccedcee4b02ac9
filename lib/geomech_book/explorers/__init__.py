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
import an explorer from its module. ``Explorer`` and ``ActionsExplorer`` are re-exported here.
"""

from geomech_book.explorers.actions import ActionsExplorer
from geomech_book.explorers.base import Explorer

__all__ = ["Explorer", "ActionsExplorer"]

