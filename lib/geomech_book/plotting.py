"""Drawing poses, frames and rigid bodies with matplotlib (the paper's figures: :mod:`geomech_book.figures`).

The chapters draw poses, frames and bodies with these functions and the snake, its
connection fields and its gaits with :mod:`geomech_book.drawing`, so that the figures are
computed from the model by the library (never drawn from remembered numbers) and can be
tested without a browser. The colour cycle is Okabe-Ito, readable by colour-blind readers.
"""

from __future__ import annotations

import re

import numpy as np

from geomech.validation import as_array
from geomech.se2 import SE2

__all__ = [
    "pyplot",
    "grid",
    "OKABE_ITO",
    "BODY_OUTLINE",
    "new_axes",
    "draw_frame",
    "draw_body",
    "draw_pose",
    "decompose_translation_rotation",
    "jshtml",
    "palette_png",
    "use_palette_figures",
    "auto_limits",
    "arrow",
    "arc",
]

#: Okabe & Ito (2008) colour-blind-safe palette.
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}

#: The outline of a rigid body in its own frame, a boat-like pentagon pointing along +x, so that both
#: position and heading are visible. Shape (5, 2), in body coordinates.
BODY_OUTLINE = np.array([[-0.35, -0.18], [0.2, -0.18], [0.4, 0.0], [0.2, 0.18], [-0.35, 0.18]])


def pyplot():
    """``matplotlib.pyplot``, imported on first use (so importing the book's modules stays light)."""
    import matplotlib.pyplot as plt

    return plt


def new_axes(ax=None, figsize=(5, 5), title=None, limits=None):
    """A square, gridded axes in world coordinates (creates a figure if ``ax`` is None)."""
    if ax is None:
        fig, ax = pyplot().subplots(figsize=figsize)
    ax.set_aspect("equal")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_xlabel("$x$ (world)")
    ax.set_ylabel("$y$ (world)")
    if limits is not None:
        ax.set_xlim(*limits[:2])
        ax.set_ylim(*limits[2:])
    if title:
        ax.set_title(title)
    return ax


def draw_frame(ax, g: SE2, label: str | None = None, length: float = 0.5, color="black",
               lw: float = 1.6, label_offset=(-0.12, -0.12), zorder: int = 3):
    """Draw the frame of the pose ``g``: its x axis (solid) and y axis (dashed) from its origin.

    Args:
        ax: matplotlib axes.
        g: a single ``SE2``.
        label: text placed near the origin (e.g. ``"$g$"``); None for no label.
        length: axis length in world units.
        color: line colour.

    Returns:
        dict of the artists: ``"x_axis"``, ``"y_axis"``, ``"origin"`` and ``"label"`` (or None).
    """
    if not isinstance(g, SE2) or g.batch_shape:
        raise TypeError("draw_frame: argument 'g' must be a single SE2 element")
    o = g @ np.zeros(2)
    ex = g @ np.array([length, 0.0])
    ey = g @ np.array([0.0, length])
    (x_axis,) = ax.plot([o[0], ex[0]], [o[1], ex[1]], color=color, lw=lw, zorder=zorder)
    (y_axis,) = ax.plot([o[0], ey[0]], [o[1], ey[1]], color=color, lw=lw, ls="--", zorder=zorder)
    (origin,) = ax.plot([o[0]], [o[1]], "o", color=color, ms=4, zorder=zorder)
    text = None
    if label:
        lp = g @ np.array(label_offset, dtype=float)
        text = ax.text(lp[0], lp[1], label, color=color, ha="center", va="center", zorder=zorder + 1)
    return {"x_axis": x_axis, "y_axis": y_axis, "origin": origin, "label": text}


def draw_body(ax, g: SE2, outline=BODY_OUTLINE, color="C0", alpha: float = 0.25, zorder: int = 2):
    """Draw a rigid body whose outline is given in body coordinates, placed at ``g``.

    The world coordinates of the outline are ``g @ outline`` (paper eq. (19)).

    Returns:
        the matplotlib ``Polygon`` patch.
    """
    from matplotlib.patches import Polygon

    pts = g @ np.asarray(outline, dtype=float)
    patch = Polygon(pts, closed=True, facecolor=color, edgecolor=color, alpha=alpha, zorder=zorder)
    ax.add_patch(patch)
    return patch


def draw_pose(ax, g: SE2, label=None, color="black", length=0.5, outline=BODY_OUTLINE, **kw):
    """A body outline plus its frame: the standard way the book draws a pose."""
    patch = draw_body(ax, g, outline=outline, color=color)
    artists = draw_frame(ax, g, label=label, color=color, length=length, **kw)
    artists["body"] = patch
    return artists


def decompose_translation_rotation(h: SE2):
    """Split ``h = T(u, v) R(beta)`` into its pure translation and pure rotation factors."""
    u, v, beta = h.xy_theta()
    return SE2.from_xy_theta(u, v, 0.0), SE2.from_xy_theta(0.0, 0.0, beta)


def auto_limits(poses, pad=0.8):
    """Square limits ``(xmin, xmax, ymin, ymax)`` enclosing the positions of ``poses``."""
    pts = np.array([p.translation() for p in poses])
    lo, hi = pts.min(axis=0) - pad, pts.max(axis=0) + pad
    c, half = 0.5 * (lo + hi), 0.5 * max(hi - lo)
    return (c[0] - half, c[0] + half, c[1] - half, c[1] + half)


def arrow(ax, start, end):
    """A thin grey arrow from ``start`` to ``end`` (world coordinates)."""
    ax.annotate("", xy=end, xytext=start, arrowprops=dict(arrowstyle="->", color="0.3", lw=1))


def arc(ax, centre, radius, start_angle, sweep, n=40):
    """A thin arc of angle ``sweep`` about ``centre``, ending in an arrow head."""
    a = start_angle + np.linspace(0.0, float(sweep), n)
    pts = centre + radius * np.column_stack([np.cos(a), np.sin(a)])
    ax.plot(pts[:-1, 0], pts[:-1, 1], color="0.3", lw=1, ls=":")
    arrow(ax, pts[-3], pts[-1])


_FA_LINK = re.compile(r'<link[^>]*font-awesome[^>]*>\s*', re.IGNORECASE)
_ANIM_IMG = re.compile(r'<img id="_anim_img[0-9a-f]*"')
_FRAME_PNG = re.compile(r'(frames\[\d+\] = "data:image/png;base64,)([^"]*)(")')


def _check_colors(colors, where: str) -> None:
    if isinstance(colors, bool) or not isinstance(colors, int) or not 2 <= colors <= 256:
        raise ValueError(f"{where}: argument 'colors' must be an integer in 2..256, got {colors!r}")


def palette_png(png: bytes, colors: int = 64) -> bytes:
    """``png`` re-encoded as an indexed-colour PNG of at most ``colors`` colours (no dithering).

    The book's figures are flat colours plus antialiased edges, so 64 colours look the
    same and take about a third of the bytes of a full-colour PNG.

    Example:
        >>> import io
        >>> from PIL import Image
        >>> buf = io.BytesIO(); Image.new("RGB", (8, 8), "#0072B2").save(buf, format="png")
        >>> Image.open(io.BytesIO(palette_png(buf.getvalue()))).mode
        'P'
    """
    import io

    from PIL import Image

    _check_colors(colors, "palette_png")
    image = Image.open(io.BytesIO(png)).convert("RGB")
    indexed = image.quantize(colors, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
    out = io.BytesIO()
    indexed.save(out, format="png")
    return out.getvalue()


def use_palette_figures(colors: int = 128) -> None:
    """Show every matplotlib figure of this notebook as a :func:`palette_png` of ``colors`` colours.

    The chapters call it once in their imports cell, so that a page with its figures stays
    light (each figure takes about a third of the bytes of matplotlib's full-colour PNG).
    It replaces IPython's ``image/png`` formatter for ``matplotlib.figure.Figure``
    (what the inline backend shows at the end of a cell, and what ``display(fig)`` shows)
    by one that crops the figure to its drawn content, as the inline backend does, and
    re-encodes it.

    Args:
        colors: colours per figure (2..256).

    Outside IPython (a plain script) it changes nothing.

    Raises:
        ValueError: if ``colors`` is out of range.
    """
    _check_colors(colors, "use_palette_figures")
    try:
        from IPython import get_ipython
    except ImportError:
        return
    shell = get_ipython()
    if shell is None:
        return
    import io

    import matplotlib
    from matplotlib.figure import Figure

    # load the backend now: the inline backend installs its own formatter when it loads
    pyplot().switch_backend(matplotlib.get_backend())

    def figure_png(fig: Figure) -> bytes:
        buffer = io.BytesIO()
        fig.canvas.print_figure(buffer, format="png", bbox_inches="tight", facecolor=fig.get_facecolor(), edgecolor=fig.get_edgecolor())
        return palette_png(buffer.getvalue(), colors)

    shell.display_formatter.formatters["image/png"].for_type(Figure, figure_png)


def jshtml(anim, alt: str, default_mode: str = "once", colors: int | None = 64) -> str:
    """``anim.to_jshtml()`` made fit for the offline, accessible and light book.

    Removes the player's Font Awesome CDN ``<link>`` (its buttons keep their ``fa`` icon
    classes, which the book theme's own local Font Awesome renders), gives the frame
    image the alt text ``alt``, which says what the animation shows, and stores every
    frame as a :func:`palette_png` of ``colors`` colours (about a third of the size). Each
    frame is drawn once (``to_jshtml`` draws it twice), so it takes about a third less time.

    Args:
        anim: a ``matplotlib.animation.Animation``.
        alt: alt text of the animation's image; must not be empty.
        default_mode: the player's loop mode (``"once"``, ``"loop"``, ``"reflect"``).
        colors: colours per frame (2..256), or None to keep matplotlib's full-colour frames.

    Raises:
        ValueError: if ``alt`` is empty or ``colors`` is out of range.
    """
    import base64

    if not isinstance(alt, str) or not alt.strip():
        raise ValueError("jshtml: argument 'alt' must be a non-empty description of the animation")
    if colors is not None:
        _check_colors(colors, "jshtml")
    # Saving draws every frame twice: the animation asks its canvas for a draw (draw_idle, which
    # an Agg canvas does at once) and savefig draws the frame again to save it. Only the second
    # is kept, so the first is skipped (the frames are the same bytes, tested).
    canvas = anim._fig.canvas
    canvas.draw_idle = lambda *args, **kwargs: None  # shadows the method on this canvas only
    try:
        html = anim.to_jshtml(default_mode=default_mode)
    finally:
        del canvas.draw_idle
    html = _FA_LINK.sub("", html)
    if colors is not None:
        def indexed(m):
            png = base64.b64decode(m.group(2).replace("\\\n", ""))
            return m.group(1) + base64.b64encode(palette_png(png, colors)).decode("ascii") + m.group(3)

        html = _FRAME_PNG.sub(indexed, html)
    escaped = alt.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")
    return _ANIM_IMG.sub(lambda m: f'{m.group(0)} alt="{escaped}"', html)


def grid(extent=(-4.0, 4.0, -4.0, 4.0), n: int = 9) -> np.ndarray:
    """A regular ``n x n`` grid of world points covering ``extent = (xmin, xmax, ymin, ymax)``.

    Returns:
        shape ``(n * n, 2)``, row-major (x varies fastest).

    Example:
        >>> grid((0.0, 1.0, 0.0, 1.0), 2)
        array([[0., 0.],
               [1., 0.],
               [0., 1.],
               [1., 1.]])
    """
    ext = as_array(extent, "extent", (4,), where="grid")
    if ext.ndim != 1:
        raise ValueError(f"grid: argument 'extent' must have shape (4,), got {ext.shape}")
    if not (ext[0] < ext[1] and ext[2] < ext[3]):
        raise ValueError(f"grid: argument 'extent' must satisfy xmin < xmax and ymin < ymax, got {tuple(ext)}")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"grid: argument 'n' must be an integer >= 2, got {n!r}")
    xs = np.linspace(ext[0], ext[1], n)
    ys = np.linspace(ext[2], ext[3], n)
    X, Y = np.meshgrid(xs, ys)
    return np.column_stack([X.ravel(), Y.ravel()])
