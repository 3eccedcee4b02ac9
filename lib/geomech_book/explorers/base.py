"""The base class of the book's interactive explorers.

Each explorer is a plain Python object holding

* ``controls``: a dict of ipywidgets sliders, keyed by parameter name;
* ``figure``: the matplotlib figure it draws into (updated in place);
* ``widget``: the ipywidgets container to display in a notebook;
* ``set(**values)``: change parameters programmatically (out-of-range values are clamped and
  the clamping is reported in ``status``, a visible HTML line under the controls);
* ``model()``: the quantities the figure shows, computed by the library.

Static HTML has no kernel, so chapters also show ``explorer.figure`` at the default values.
"""

from __future__ import annotations

import contextlib

import numpy as np

__all__ = ["Explorer"]


class Explorer:
    """Base class: sliders -> ``update()`` -> redrawn figure in an ``Output`` widget."""

    #: name -> (description, min, max, step, default)
    PARAMETERS: dict = {}

    def __init__(self, **defaults):
        import ipywidgets as W

        unknown = set(defaults) - set(self.PARAMETERS)
        if unknown:
            raise TypeError(f"{type(self).__name__}: unknown parameter(s) {sorted(unknown)}; "
                            f"expected some of {sorted(self.PARAMETERS)}")
        self.controls = {}
        for name, (desc, lo, hi, step, default) in self.PARAMETERS.items():
            value = defaults.get(name, default)
            self.controls[name] = W.FloatSlider(
                value=value, min=lo, max=hi, step=step, description=desc,
                continuous_update=False, readout_format=".2f",
                style={"description_width": "initial"},
            )
        self.status = W.HTML(value="")
        self.output = W.Output()
        self.figure = self._build_figure()
        for c in self.controls.values():
            c.observe(self._on_change, names="value")
        self.widget = W.VBox([self._layout_controls(W), self.status, self.output])
        self.update()

    # subclasses implement these
    def _build_figure(self):
        raise NotImplementedError

    def _redraw(self):
        raise NotImplementedError

    def _layout_controls(self, W):
        return W.VBox(list(self.controls.values()))

    @property
    def values(self) -> dict:
        """The current parameter values."""
        return {k: float(c.value) for k, c in self.controls.items()}

    def set(self, **values) -> dict:
        """Set parameters; values outside a slider's range are clamped and reported.

        Returns:
            the values actually applied.
        """
        notes = []
        applied = {}
        for name, value in values.items():
            if name not in self.controls:
                raise TypeError(f"{type(self).__name__}.set: unknown parameter {name!r}; "
                                f"expected one of {sorted(self.controls)}")
            if not np.isfinite(value):
                raise ValueError(f"{type(self).__name__}.set: parameter {name!r} must be finite, got {value}")
            c = self.controls[name]
            clamped = float(min(max(value, c.min), c.max))
            if clamped != value:
                notes.append(f"{name} = {value:g} is outside [{c.min:g}, {c.max:g}]; clamped to {clamped:g}")
            applied[name] = clamped
        with self._hold():
            for name, value in applied.items():
                self.controls[name].value = value
        self.status.value = ("<span style='color:#D55E00'>" + "; ".join(notes) + "</span>") if notes else ""
        self.update()
        return applied

    @contextlib.contextmanager
    def _hold(self):
        """Suppress per-slider redraws while several controls change at once."""
        self._holding = True
        try:
            yield
        finally:
            self._holding = False

    def _on_change(self, change):
        if getattr(self, "_holding", False):
            return
        self.status.value = ""
        self.update()

    #: Resolution of the PNG the Output widget shows (the static figure of each chapter is
    #: rendered by the notebook's own backend and is unaffected).
    PNG_DPI = 80

    def render_png(self) -> bytes:
        """The figure as PNG bytes at ``PNG_DPI``, drawn once on the figure's own Agg canvas.

        ``savefig`` would be about twice as slow here: it swaps in a fresh canvas (so every
        text extent is measured again), and a figure laid out by ``tight_layout`` keeps a
        placeholder layout engine that makes it draw the figure twice.  Drawing on the
        figure's persistent canvas keeps matplotlib's renderer and text caches between
        control changes; Pillow encodes the pixels with fast compression.
        """
        import io

        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from PIL import Image

        fig = self.figure
        canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
        dpi = fig.dpi
        fig.dpi = self.PNG_DPI
        try:
            canvas.draw()
            rgb = np.asarray(canvas.buffer_rgba())[..., :3]
        finally:
            fig.dpi = dpi
        buf = io.BytesIO()
        Image.fromarray(rgb).save(buf, format="png", compress_level=1)
        return buf.getvalue()

    def update(self):
        """Recompute the model and redraw the figure (called by every control change)."""
        import base64

        self._redraw()
        # Replace the Output widget's content in one state update (no flicker, and it works
        # outside a kernel too, which the unit tests rely on).
        data = {"image/png": base64.b64encode(self.render_png()).decode("ascii"), "text/plain": repr(self.figure)}
        self.output.outputs = ({"output_type": "display_data", "data": data, "metadata": {}},)
