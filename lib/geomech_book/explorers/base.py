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
import math
import textwrap

import ipywidgets
import numpy as np
import traitlets

from geomech.validation import is_real_number

__all__ = ["Explorer", "ChoiceMixin", "ParameterSlider", "axes_content", "check_parameter", "fixed_width",
           "redrawn_artists", "wrap_lines"]


def check_parameter(value, name: str, where: str) -> float:
    """``value`` as a float if it is a finite real number; otherwise one clear exception.

    The one check of every explorer parameter, wherever it comes from: the constructor,
    :meth:`Explorer.set` or a control's ``value``.

    Raises:
        TypeError: for None, a string, a complex number, an array or a bool.
        ValueError: for NaN or an infinity.

    Example:
        >>> check_parameter(2, "x", "Demo.set")
        2.0
        >>> check_parameter(float("nan"), "x", "Demo.set")
        Traceback (most recent call last):
        ...
        ValueError: Demo.set: parameter 'x' must be a finite real number, got nan
    """
    message = f"{where}: parameter {name!r} must be a finite real number, got {value!r}"
    if not is_real_number(value):
        raise TypeError(message)
    if not math.isfinite(value):
        raise ValueError(message)
    return float(value)


class _FiniteFloat(traitlets.CFloat):
    """The slider's ``value`` trait: refuses (unchanged) what :func:`~geomech_book.explorers.base.check_parameter` refuses."""

    def validate(self, obj, value):
        return check_parameter(value, getattr(obj, "parameter", "value"), getattr(obj, "owner", "slider"))


class ParameterSlider(ipywidgets.FloatSlider):
    """A ``FloatSlider`` whose ``value`` is checked by :func:`~geomech_book.explorers.base.check_parameter` (NaN, None, strings,
    complex numbers and arrays raise, and the slider keeps its value); out-of-range numbers are
    clamped to ``[min, max]`` as by any slider.

    Attributes:
        parameter: the explorer parameter this slider sets (named in error messages).
        owner: where the value is set from, e.g. ``"ActionsExplorer.controls['x']"``.
    """

    value = _FiniteFloat(0.0, help="Float value").tag(sync=True)


def fixed_width(value) -> str:
    """``value`` rounded to 4 decimals in 8 characters, without a ``-0.0000``.

    Example:
        >>> fixed_width(-1e-9)
        '  0.0000'
    """
    r = round(float(value), 4)
    return f"{0.0 if r == 0 else r:8.4f}"


def wrap_lines(text: str, width: int) -> str:
    """``text`` wrapped to lines of at most ``width`` characters (for figure text boxes)."""
    return "\n".join(textwrap.wrap(text, width))


def _clamp_note(name, value, lo, hi):
    clamped = min(max(value, lo), hi)
    note = f"{name} = {value:g} is outside [{lo:g}, {hi:g}]; clamped to {clamped:g}" if clamped != value else None
    return clamped, note


def _status_html(notes) -> str:
    return ("<span style='color:#D55E00'>" + "; ".join(notes) + "</span>") if notes else ""


def _draw_order(artists) -> list:
    """``artists`` in the order matplotlib draws them: by ``zorder``, ties in the given order."""
    return sorted(artists, key=lambda artist: artist.get_zorder())


def _axes_draw_list(ax) -> list:
    """What ``Axes.draw`` paints over the axes' background patch, in its order."""
    from matplotlib.axis import Axis
    from matplotlib.spines import Spine

    framed = ax.axison and ax.get_frame_on()
    return _draw_order(a for a in ax.get_children() if a is not ax.patch
                       and (framed or not isinstance(a, Spine)) and (ax.axison or not isinstance(a, Axis)))


def axes_content(ax) -> list:
    """What an axes holds (lines, patches, collections, texts, images): not its ticks, spines,
    titles or legend; the :meth:`Explorer.dynamic_artists` of an axes whose limits stay."""
    return [*ax.collections, *ax.patches, *ax.lines, *ax.texts, *ax.images, *ax.artists]


def redrawn_artists(figure, dynamic) -> list:
    """The artists to draw over a figure's kept background so that the pixels are a full draw's.

    In each 2D axes holding some of ``dynamic``, everything ``Axes.draw`` paints from the first
    of them on (a legend or a text of higher ``zorder`` is painted over them, so it is drawn
    again after them); a listed ``Axes`` whole; and every axes or figure artist the figure
    draws after the first of these, whole (it may overlap them). A 3D axes sorts its artists
    by depth as it draws, so its listed artists are drawn in the order given.

    Args:
        figure: the matplotlib figure.
        dynamic: the artists a control change alters (artists of the figure's axes, or axes).

    Returns:
        the artists to draw, in order; during the background's draw they are left out.
    """
    listed = set(dynamic)
    holders = {a.axes for a in dynamic if a.axes is not None and a.axes is not a}
    out, started = [], False
    for child in _draw_order(a for a in figure.get_children() if a is not figure.patch):
        if child in listed:
            out.append(child)
        elif child in holders and getattr(child, "name", "") == "3d":
            out += [a for a in dynamic if a.axes is child]
        elif child in holders:
            children = _axes_draw_list(child)
            first = next((i for i, a in enumerate(children) if a in listed), len(children))
            out += children[first:]
        elif started:
            out.append(child)
        else:
            continue
        started = True
    return out


class Explorer:
    """Base class: sliders -> ``update()`` -> redrawn figure in an ``Output`` widget.

    Every parameter value, given to the constructor, to :meth:`set` or to a control's
    ``value``, is checked by :func:`~geomech_book.explorers.base.check_parameter` before anything changes; a number
    outside a slider's range is clamped, and the constructor and :meth:`set` report the
    clamping in ``status``.
    """

    #: name -> (description, min, max, step, default)
    PARAMETERS: dict = {}

    def __init__(self, **defaults):
        where = type(self).__name__
        unknown = set(defaults) - set(self.PARAMETERS)
        if unknown:
            raise TypeError(f"{where}: unknown parameter(s) {sorted(unknown)}; "
                            f"expected some of {sorted(self.PARAMETERS)}")
        values, notes = {}, []
        for name, (desc, lo, hi, step, default) in self.PARAMETERS.items():
            value = check_parameter(defaults.get(name, default), name, where)
            values[name], note = _clamp_note(name, value, lo, hi)
            notes += [note] if note else []
        self.controls = {}
        for name, (desc, lo, hi, step, default) in self.PARAMETERS.items():
            slider = ParameterSlider(
                value=values[name], min=lo, max=hi, step=step, description=desc,
                continuous_update=False, readout_format=".2f",
                style={"description_width": "initial"},
            )
            slider.parameter, slider.owner = name, f"{where}.controls[{name!r}]"
            self.controls[name] = slider
        self.status = ipywidgets.HTML(value="")
        self.output = ipywidgets.Output()
        self.figure = self._build_figure()
        for c in self.controls.values():
            c.observe(self._on_change, names="value")
        self.widget = ipywidgets.VBox([self._layout_controls(ipywidgets), self.status, self.output])
        self.update()
        self.status.value = _status_html(notes)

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
        """Set parameters with one redraw; values outside a slider's range are clamped and reported.

        Every value is checked first (:func:`~geomech_book.explorers.base.check_parameter`), so a bad one leaves the
        explorer as it was.

        Returns:
            the values actually applied.
        """
        applied, notes = self._checked(values, f"{type(self).__name__}.set")
        self._apply(applied, notes)
        return applied

    def _checked(self, values: dict, where: str) -> tuple:
        """The slider values to apply (checked and clamped) and the clamping notes."""
        notes, applied = [], {}
        for name, value in values.items():
            if name not in self.controls:
                raise TypeError(f"{where}: unknown parameter {name!r}; expected one of {sorted(self.controls)}")
            c = self.controls[name]
            applied[name], note = _clamp_note(name, check_parameter(value, name, where), c.min, c.max)
            notes += [note] if note else []
        return applied, notes

    def _apply(self, applied: dict, notes: list, **others):
        """Set checked slider values (and other controls, ``name -> (widget, value)``), then redraw once."""
        with self._hold():
            for widget, value in others.values():
                widget.value = value
            for name, value in applied.items():
                self.controls[name].value = value
        self.status.value = _status_html(notes)
        self.update()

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

    def dynamic_artists(self) -> list:
        """The artists a control change alters, if the rest of the figure stays as it is.

        An explorer that lists them is redrawn by blitting: :meth:`render_png` draws the
        static rest once, keeps its pixels, and afterwards draws only what the change alters
        over them (see :func:`~geomech_book.explorers.base.redrawn_artists`: the listed artists, and whatever a full draw
        paints after them). An entry may be a whole ``Axes`` (redrawn with its ticks, for one
        whose limits move). The default, an empty list, redraws the whole figure each time.
        """
        return []

    def static_key(self):
        """What the kept background depends on: for a new key the whole figure is drawn anew.

        For an explorer whose static rest depends on a control (a dropdown choosing the field
        drawn underneath, say). A background is kept per key and per list of redrawn artists
        (the last :attr:`BACKGROUNDS` of them), so an explorer may blit less when less moves.
        The default, None, keeps one background for good.
        """
        return None

    def render_png(self) -> bytes:
        """The figure as PNG bytes at ``PNG_DPI``, drawn on the figure's own Agg canvas.

        ``savefig`` would be about twice as slow here: it swaps in a fresh canvas (so every
        text extent is measured again), and a figure laid out by ``tight_layout`` keeps a
        placeholder layout engine that makes it draw the figure twice.  Drawing on the
        figure's persistent canvas keeps matplotlib's renderer and text caches between
        control changes; with :meth:`dynamic_artists` only :func:`~geomech_book.explorers.base.redrawn_artists` are drawn,
        in the full draw's order, over the kept pixels of the rest, so the pixels are those
        of a full draw. Pillow reads the canvas's buffer in place and encodes it with fast
        compression.
        """
        import io

        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from PIL import Image

        fig = self.figure
        canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
        dynamic = self.dynamic_artists()
        dpi = fig.dpi
        fig.dpi = self.PNG_DPI
        try:
            if dynamic:
                self._blit(canvas, redrawn_artists(fig, dynamic))
            else:
                canvas.draw()
            rgba = canvas.buffer_rgba()
            height, width = np.asarray(rgba).shape[:2]
            # read in place and dropped to RGB by Pillow (a strided numpy view costs a slow copy)
            rgb = Image.frombuffer("RGBA", (width, height), rgba, "raw", "RGBA", 0, 1).convert("RGB")
        finally:
            fig.dpi = dpi
        buf = io.BytesIO()
        rgb.save(buf, format="png", compress_level=1)
        return buf.getvalue()

    #: How many backgrounds an explorer keeps (one per static key and set of redrawn artists).
    BACKGROUNDS = 4

    def _blit(self, canvas, redrawn: list):
        """Restore the kept background (drawing it first if it is missing), then draw ``redrawn``."""
        key = (canvas, self.figure.bbox.bounds, self.static_key(), tuple(redrawn))
        backgrounds = self.__dict__.setdefault("_backgrounds", {})
        if key in backgrounds:
            canvas.restore_region(backgrounds[key])
        else:
            for artist in redrawn:
                artist.set_animated(True)  # left out of the full draw
            try:
                canvas.draw()
            finally:
                for artist in redrawn:
                    artist.set_animated(False)
            while len(backgrounds) >= self.BACKGROUNDS:
                backgrounds.pop(next(iter(backgrounds)))
            backgrounds[key] = canvas.copy_from_bbox(self.figure.bbox)
        for artist in redrawn:
            self.figure.draw_artist(artist)

    def update(self):
        """Recompute the model and redraw the figure (called by every control change)."""
        import base64

        self._redraw()
        # Replace the Output widget's content in one state update (no flicker, and it works
        # outside a kernel too, which the unit tests rely on).
        data = {"image/png": base64.b64encode(self.render_png()).decode("ascii"), "text/plain": repr(self.figure)}
        self.output.outputs = ({"output_type": "display_data", "data": data, "metadata": {}},)


class ChoiceMixin:
    """Dropdown controls next to the base class's sliders (``choices``), settable through ``set``.

    Subclasses define ``CHOICES = {name: (description, ((label, value), ...), default)}`` and
    derive from ``(ChoiceMixin, Explorer)``: the dropdowns are made from ``defaults`` before
    ``Explorer.__init__`` builds the sliders and draws, and observed after.
    """

    CHOICES: dict = {}

    def __init__(self, **defaults):
        self._init_choices(defaults)
        super().__init__(**defaults)
        self._observe_choices()

    def _init_choices(self, given: dict):
        self.choices = {}
        for name, (desc, options, default) in self.CHOICES.items():
            value = given.pop(name, default)
            self._check_choice(name, value, where=type(self).__name__)
            self.choices[name] = ipywidgets.Dropdown(options=list(options), value=value, description=desc,
                                                   style={"description_width": "initial"})

    def _observe_choices(self):
        for c in self.choices.values():
            c.observe(self._on_change, names="value")

    def _check_choice(self, name, value, where):
        allowed = [v for _, v in self.CHOICES[name][1]]
        if value not in allowed:
            raise ValueError(f"{where}: argument {name!r} must be one of {allowed}, got {value!r}")

    def set(self, **values) -> dict:
        """Set sliders (clamped, reported) and dropdowns (validated) at once, with one redraw.

        Every value is checked before any control changes.
        """
        where = f"{type(self).__name__}.set"
        picked = {k: values.pop(k) for k in list(values) if k in self.CHOICES}
        for name, value in picked.items():
            self._check_choice(name, value, where=where)
        applied, notes = self._checked(values, where)
        self._apply(applied, notes, **{name: (self.choices[name], value) for name, value in picked.items()})
        return {**applied, **picked}

    @property
    def choice_values(self) -> dict:
        """The current dropdown values."""
        return {k: c.value for k, c in self.choices.items()}
