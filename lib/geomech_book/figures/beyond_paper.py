r"""Figures of the chapter "Beyond the paper: the field's own tool" (``sysplotter``, both conventions).

Every function computes what it draws with :mod:`geomech_book.demos.sysplotter` (and through
it ``geomech``) and attaches the data to the returned figure as ``fig.data``, so that the
tests compare the drawing with the model. Shape space is drawn in degrees over
``sysplotter``'s range for this system, ``[-90, 90]^2`` (its ``s.grid_range``). Panels in
``sysplotter``'s convention have the axes ``alpha_h1``, ``alpha_h2``; panels in the book's
``alpha_1``, ``alpha_2``.

Snakes and gaits are drawn by :mod:`geomech_book.drawing` (``draw_snake``, ``draw_gait``). The
field panels draw their arrows themselves: ``draw_connection_field`` draws the book's
``A(alpha)`` of a snake, while the left panels show ``sysplotter``'s field in its own
coordinates, ``-A_h(alpha_h)``.
"""

from __future__ import annotations

import numpy as np

from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import EllipseGait
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2
from geomech_book.demos import sysplotter
from geomech_book.drawing import LINK_COLORS, draw_gait, draw_snake
from geomech_book.plotting import OKABE_ITO, draw_frame, pyplot

__all__ = ["LIMIT_DEG", "CONVENTION_COLORS", "conventions_figure", "fields_figure", "motion_figure"]

#: Half-width of the plotted square of shapes, in degrees (``sysplotter``'s ``grid_range``: ``pi/2``).
LIMIT_DEG = 90.0
#: Colours of the two conventions' curves.
CONVENTION_COLORS = {"sysplotter": OKABE_ITO["orange"], "book": OKABE_ITO["green"]}
_TEX = {"x": "x", "y": "y", "theta": r"\theta"}
_AXES = {"sysplotter": (r"$\alpha_{h,1}$ (deg)", r"$\alpha_{h,2}$ (deg)"),
         "book": (r"$\alpha_1$ (deg)", r"$\alpha_2$ (deg)")}


def _defaults(snake, gait_h):
    snake = sysplotter.sysplotter_snake() if snake is None else snake
    gait_h = sysplotter.hatton_circle_gait() if gait_h is None else gait_h
    return snake, gait_h


def _ticks(norm) -> list:
    """Colour-bar ticks of a symmetric log scale: 0 and the powers of ten outside its linear range."""
    top = int(np.floor(np.log10(norm.vmax)))
    low = int(np.ceil(np.log10(norm.linthresh)))
    powers = [10.0 ** e for e in range(low, top + 1)]
    return [-p for p in powers[::-1]] + [0.0] + powers


def _symlog(values):
    """A symmetric logarithmic colour scale shared by panels whose functions diverge on ``D = 0``."""
    from matplotlib.colors import SymLogNorm

    finite = np.abs(np.concatenate([v[np.isfinite(v)] for v in values]))
    finite = finite[finite > 0]
    if finite.size == 0:
        return SymLogNorm(linthresh=1.0, vmin=-1.0, vmax=1.0, base=10)
    vmax = float(np.percentile(finite, 99))
    return SymLogNorm(linthresh=max(float(np.percentile(finite, 25)), 1e-3 * vmax), vmin=-vmax, vmax=vmax, base=10)


# ---------------------------------------------------------------------- the two numberings
def conventions_figure(alpha_h=None, snake: KinematicSnake | None = None):
    r"""One snake, two numberings: the book's (from the front) and ``sysplotter``'s (from the tail).

    The snake is drawn in its body frame (the middle link's centre, ``x`` along it) at the
    shape ``alpha_h`` (default: the demonstration circle's start), each link labelled with
    both numbers and each joint with both names of its angle.

    Returns:
        the Figure; ``fig.data`` holds ``"alpha_h"``, ``"alpha"`` (the book's shape),
        ``"links"`` (``(3, 2, 2)``, book order) and ``"labels"`` (the link texts, book order).
    """
    snake, gait_h = _defaults(snake, None)
    alpha_h = gait_h.alpha(0.0) if alpha_h is None else np.asarray(alpha_h, dtype=float)
    alpha = alpha_h[::-1]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.6, 3.6))
    drawn = draw_snake(ax, snake, alpha, lw=7.0, link_alpha=0.8).data
    L = float(np.mean(snake.link_lengths))
    draw_frame(ax, SE2.identity(), length=0.5 * L, color="black", zorder=6)
    fr = drawn["frames"]
    labels = []
    for i in range(1, 4):
        p = fr[f"g{i}"] @ np.array([0.0, -0.45 * L])
        labels.append(ax.text(p[0], p[1], f"book: link {i}\nsysplotter: link {4 - i}", color=LINK_COLORS[i - 1],
                              ha="center", va="center", fontsize=8,
                              bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.85)))
    for i in (1, 2):
        joint = fr[f"f{i}"] @ np.zeros(2)
        ax.annotate(f"$\\alpha_{i} = \\alpha_{{h,{3 - i}}}$", joint, xytext=joint + np.array([0.0, 0.42 * L]),
                    ha="center", fontsize=10, arrowprops=dict(arrowstyle="-", color="0.5", lw=0.8))
    head = fr["h1"] @ np.zeros(2)
    ax.annotate("front (book)\nhead (sysplotter)", head, xytext=head + np.array([0.35 * L, 0.2 * L]), fontsize=8,
                color="0.3", arrowprops=dict(arrowstyle="->", color="0.4", lw=0.8))
    pts = drawn["links"].reshape(-1, 2)
    lo, hi = pts.min(axis=0) - 0.55 * L, pts.max(axis=0) + 0.55 * L
    ax.set_xlim(lo[0], hi[0] + 0.3 * L)
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title("one snake, one body frame (black: $x$ solid, $y$ dashed), two numberings\n"
                 f"sysplotter's shape $\\alpha_h$ = ({np.degrees(alpha_h[0]):.1f}°, {np.degrees(alpha_h[1]):.1f}°), "
                 f"the book's $\\alpha$ = ({np.degrees(alpha[0]):.1f}°, {np.degrees(alpha[1]):.1f}°)", fontsize=10)
    fig.tight_layout()
    fig.data = {"alpha_h": alpha_h, "alpha": alpha, "links": drawn["links"], "labels": labels}
    plt.close(fig)
    return fig


# ---------------------------------------------------------------------- fields and heights
def _field_panel(ax, label, heights, norm, fields, spacing, gait):
    """One panel: a height function (colour), a field's arrows (compressed) and a gait, in degrees.

    ``heights = (grid, values)`` and ``fields = (grid, vectors)`` in radians; ``label`` is
    ``"sysplotter"`` or ``"book"`` (axis names and colour). Returns ``(mesh, gait data)``.
    """
    fine, height = heights
    deg = np.degrees(fine)
    mesh = ax.pcolormesh(deg[..., 0], deg[..., 1], np.ma.masked_invalid(height), cmap="PuOr_r", norm=norm,
                         shading="auto", zorder=0)
    grid, field = fields
    deg = np.degrees(grid)
    arrows = connection_fields.field_arrows(field, spacing)
    ax.quiver(deg[..., 0], deg[..., 1], arrows[..., 0], arrows[..., 1], color=OKABE_ITO["blue"], angles="xy",
              scale_units="xy", scale=1.0, width=0.0035, zorder=2)
    ax.plot([-LIMIT_DEG, LIMIT_DEG], [-LIMIT_DEG, LIMIT_DEG], color="0.35", lw=1.4, ls="--", zorder=3,
            label="singular set $D = 0$")
    sense = "counter-clockwise" if label == "sysplotter" else "clockwise"
    drawn = draw_gait(ax, gait, CONVENTION_COLORS[label], label=f"demo circle ({sense})")
    ax.set_xlim(-LIMIT_DEG, LIMIT_DEG)
    ax.set_ylim(-LIMIT_DEG, LIMIT_DEG)
    ax.set_aspect("equal")
    ax.set_xlabel(_AXES[label][0])
    ax.set_ylabel(_AXES[label][1])
    ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
    return mesh, drawn


def fields_figure(components=("x", "theta"), snake: KinematicSnake | None = None, gait_h: EllipseGait | None = None,
                  n: int = 19, n_height: int = 121):
    r"""The connection vector fields and height functions in ``sysplotter``'s convention and the book's.

    One row per component. Left: ``sysplotter``'s plane ``alpha_h``, its drawn field ``-A_h``
    (:func:`~geomech_book.demos.sysplotter.hatton_field`) over its height function
    (:func:`~geomech_book.demos.sysplotter.hatton_height_functions`) and the demonstration
    circle (counter-clockwise). Right: the book's plane, ``A`` over ``dA``
    (:mod:`geomech.locomotion.connection_fields`) and the same gait with its angles swapped
    (clockwise). Colours share one symmetric logarithmic scale per row; arrows are compressed
    (:func:`~geomech.locomotion.connection_fields.field_arrows`); the singular set is dashed.

    Returns:
        the Figure; ``fig.data[component]`` holds ``"grid"`` (radians, ``(n, n, 2)``),
        ``"field_sysplotter"``, ``"field_book"`` (raw, ``(n, n, 2)``), ``"height_grid"``
        (``(n_height, n_height, 2)``), ``"height_sysplotter"``, ``"height_book"``
        (``(n_height, n_height)``); ``fig.data["gaits"]`` the two gaits' drawn data.
    """
    snake, gait_h = _defaults(snake, gait_h)
    gaits = {"sysplotter": gait_h, "book": sysplotter.reverse_joint_order(gait_h)}
    plt = pyplot()
    limit = np.radians(LIMIT_DEG)
    grid = connection_fields.shape_grid(limit, n)
    fine = connection_fields.shape_grid(limit, n_height)
    spacing = 2 * LIMIT_DEG / (n - 1)
    fig, axes = plt.subplots(len(components), 2, figsize=(10.6, 4.9 * len(components)), squeeze=False)
    fig.subplots_adjust(wspace=0.28)
    data = {"gaits": {}}
    for row, component in zip(axes, components):
        k = connection_fields.component_index(component)
        name, tex = connection_fields.COMPONENTS[k], _TEX[connection_fields.COMPONENTS[k]]
        fields = {"sysplotter": sysplotter.hatton_field(grid, name, snake),
                  "book": connection_fields.connection_field(snake, grid, name)}
        heights = {"sysplotter": sysplotter.hatton_height_functions(fine, snake)[..., k],
                   "book": connection_fields.height_functions(snake, fine)[..., k]}
        norm = _symlog(list(heights.values()))
        titles = {"sysplotter": f"sysplotter: field $-\\mathbb{{A}}_h$, row ${tex}$, over $dA^{{{tex}}}_h$",
                  "book": f"book: field $\\vec{{\\mathbb{{A}}}}^{{\\,{tex}}}$ over $dA^{{{tex}}}$"}
        for ax, label in zip(row, ("sysplotter", "book")):
            mesh, data["gaits"][label] = _field_panel(ax, label, (fine, heights[label]), norm, (grid, fields[label]),
                                                      spacing, gaits[label])
            ax.set_title(titles[label], fontsize=10)
        cb = fig.colorbar(mesh, ax=list(row), shrink=0.85, pad=0.02, ticks=_ticks(norm))
        cb.set_label(f"height function of ${tex}$ (symmetric log scale)")
        data[name] = {"grid": grid, "field_sysplotter": fields["sysplotter"], "field_book": fields["book"],
                      "height_grid": fine, "height_sysplotter": heights["sysplotter"], "height_book": heights["book"]}
    fig.data = data
    plt.close(fig)
    return fig


# ---------------------------------------------------------------------- the motion
def motion_figure(snake: KinematicSnake | None = None, gait_h: EllipseGait | None = None, steps: int = 512,
                  periods: int = 4):
    r"""The motion along the demonstration gait, computed in both conventions.

    Left: ``periods`` cycles (the book's ``simulate``), the snake drawn at the start and at
    the end, and the path of its body frame. Middle: one cycle's path of the body frame, from
    the book's ``simulate`` (solid) and from the integration of ``xi = -A_h alpha_dot_h`` in
    ``sysplotter``'s convention (dots), and the net displacement (arrow). Right: the body
    velocity ``(xi_x, xi_y, xi_theta)`` over the cycle in both.

    Returns:
        the Figure; ``fig.data`` holds ``"book"`` (the one-cycle
        :class:`~geomech.locomotion.reconstruction.Trajectory`), ``"crawl"`` (the
        ``periods``-cycle one), ``"sysplotter"`` (``(t, g, theta)`` of
        :func:`~geomech_book.demos.sysplotter.hatton_motion`) and ``"xi_sysplotter"``
        (``(steps + 1, 3)``).
    """
    snake, gait_h = _defaults(snake, gait_h)
    gait_b = sysplotter.reverse_joint_order(gait_h)
    tr = snake.simulate(gait_b, steps_per_period=steps)
    m = max(64, steps // 4)   # steps per cycle of the drawn crawl
    crawl = snake.simulate(gait_b, periods=periods, steps_per_period=m)
    t_h, g_h, theta_h = sysplotter.hatton_motion(gait_h, snake, steps)
    xi_h = sysplotter.hatton_body_velocity(gait_h, t_h, snake)
    plt = pyplot()
    fig, (ax0, ax, ax2) = plt.subplots(1, 3, figsize=(13.0, 3.8), gridspec_kw={"width_ratios": [1.3, 0.9, 1.0]})
    ends = [draw_snake(ax0, snake, crawl.alpha[k * m], crawl.g[k * m], lw=3.0, link_alpha=1.0,
                       color="0.7" if k == 0 else None, zorder=2 + k).data["links"] for k in (0, periods)]
    ax0.plot(crawl.x, crawl.y, color="black", lw=1.0, zorder=5, label="body frame's path")
    pts = np.concatenate([e.reshape(-1, 2) for e in ends])
    pad = 0.15 * float(np.sum(snake.link_lengths))
    ax0.set_xlim(pts[:, 0].min() - pad, pts[:, 0].max() + pad)
    ax0.set_ylim(pts[:, 1].min() - pad, pts[:, 1].max() + pad)
    ax0.set_aspect("equal")
    ax0.grid(True, lw=0.4, alpha=0.5)
    ax0.set_xlabel("$x$ (world)")
    ax0.set_ylabel("$y$ (world)")
    ax0.legend(fontsize=7, loc="upper left")
    ax0.set_title(f"the snake at $t = 0$ (grey) and after {periods} cycles", fontsize=9)
    ax.plot(tr.x, tr.y, color=CONVENTION_COLORS["book"], lw=1.6, label="book: $\\xi = \\mathbb{A}\\dot\\alpha$")
    p_h = g_h.translation()
    every = max(1, steps // 32)
    ax.plot(p_h[::every, 0], p_h[::every, 1], "o", color=CONVENTION_COLORS["sysplotter"], ms=3.5,
            label="sysplotter: $\\xi = -\\mathbb{A}_h\\dot\\alpha_h$")
    ax.annotate("", xy=tr.g[-1].translation(), xytext=(0.0, 0.0),
                arrowprops=dict(arrowstyle="-|>", color="black", lw=1.2), zorder=5)
    ax.set_aspect("equal")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_xlabel("$x$ (world)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("one cycle: the body frame's path, net displacement", fontsize=9)
    names = (r"$\xi_x$", r"$\xi_y$", r"$\xi_\theta$")
    colors = (OKABE_ITO["blue"], OKABE_ITO["vermillion"], OKABE_ITO["purple"])
    for k in range(3):
        ax2.plot(tr.t, tr.xi[:, k], color=colors[k], lw=1.6, label=f"{names[k]} (book)")
        ax2.plot(t_h[::every], xi_h[::every, k], "o", color=colors[k], ms=3, mfc="none")
    ax2.plot([], [], "o", color="0.3", ms=3, mfc="none", label="sysplotter's convention")
    ax2.axhline(0.0, color="0.5", lw=0.8)
    ax2.set_xlabel("$t$ (s)")
    ax2.set_ylabel("body velocity")
    ax2.grid(True, lw=0.4, alpha=0.5)
    ax2.legend(fontsize=7, loc="upper right", ncol=2)
    fig.tight_layout()
    fig.data = {"book": tr, "crawl": crawl, "sysplotter": (t_h, g_h, theta_h), "xi_sysplotter": xi_h}
    plt.close(fig)
    return fig
