r"""Figures of the chapter "Connection vector fields and gaits": the paper's Figures 8-12.

Every function computes what it draws with the library (:mod:`geomech.locomotion.gaits`,
:mod:`geomech.locomotion.connection_fields`, :class:`~geomech.locomotion.snake.KinematicSnake`) and attaches the computed
data to the returned figure as ``fig.data``, so the tests can compare the drawing with the
model. Shape space is drawn in degrees (the paper's gait is given in degrees); a field's
arrows keep their direction under this uniform rescaling of both axes.

Conventions: the paper prints the gait's phase "25" without a unit, so the figures show
both readings, ``geomech.paper_gait("25deg")`` and ``geomech.paper_gait("25rad")``
(:data:`PHASES`). The "points 1-5" of the paper are taken at ``t = 0, T/4, T/2, 3T/4, T``
(:func:`geomech.locomotion.connection_fields.gait_points`).

The snakes, the connection vector fields, the singular set and the gaits are drawn by
:mod:`geomech_book.drawing` (``draw_gait`` is also importable from here).
"""

from __future__ import annotations

import numpy as np

from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import Gait, paper_gait
from geomech_book.drawing import SnakeArtist, draw_connection_field, draw_gait, draw_singular_set, link_segments
from geomech_book.plotting import pyplot, OKABE_ITO
from geomech.locomotion.snake import KinematicSnake

__all__ = [
    "PHASES",
    "PHASE_LABELS",
    "GAIT_COLORS",
    "height_norm",
    "paper_gaits",
    "figure8",
    "figure9",
    "connection_field_figure",
    "figure10",
    "figure11",
    "figure12",
    "shapes_at_points_figure",
    "height_functions_figure",
]

#: The two readings of the paper's phase "25" (eq. (121)).
PHASES = ("25deg", "25rad")
#: Panel titles of the two readings.
PHASE_LABELS = {
    "25deg": r"phase read as $25^\circ$",
    "25rad": r"phase read as $25$ rad ($\equiv -7.61^\circ$)",
}
#: Colours of the gait curves, by reading (the paper draws its gait in green).
GAIT_COLORS = {"25deg": OKABE_ITO["green"], "25rad": OKABE_ITO["orange"]}
_TEX = {"x": "x", "y": "y", "theta": r"\theta"}



def height_norm(Z):
    """A symmetric logarithmic colour scale for a function that diverges on the singular set."""
    from matplotlib.colors import SymLogNorm

    finite = np.abs(Z[np.isfinite(Z)])
    finite = finite[finite > 0]
    if finite.size == 0:
        return SymLogNorm(linthresh=1.0, vmin=-1.0, vmax=1.0, base=10)
    vmax = float(np.percentile(finite, 99))
    linthresh = max(float(np.percentile(finite, 25)), 1e-3 * vmax)
    return SymLogNorm(linthresh=linthresh, vmin=-vmax, vmax=vmax, base=10)


def paper_gaits(phases=PHASES, amplitude_deg: float = 40.0) -> dict:
    """``{reading: geomech.paper_gait(reading, amplitude_deg)}`` for each phase reading."""
    return {p: paper_gait(p, amplitude_deg=amplitude_deg) for p in phases}


def _gait_dict(gaits, where):
    if gaits is None:
        return paper_gaits()
    if isinstance(gaits, Gait):
        return {gaits.name: gaits}
    if not isinstance(gaits, dict) or not gaits or not all(isinstance(g, Gait) for g in gaits.values()):
        raise TypeError(f"{where}: argument 'gaits' must be a Gait or a non-empty dict label -> Gait")
    return dict(gaits)


def _title(label):
    return PHASE_LABELS.get(label, label)


def _color(label, i):
    if label in GAIT_COLORS:
        return GAIT_COLORS[label]
    return (OKABE_ITO["green"], OKABE_ITO["orange"], OKABE_ITO["purple"], OKABE_ITO["sky"])[i % 4]


# ---------------------------------------------------------------------- Figures 8 and 9
def _time_figure(kind, phases, periods):
    plt = pyplot()
    gaits = paper_gaits(phases)
    fig, axes = plt.subplots(1, len(gaits), figsize=(5.2 * len(gaits), 3.6), sharey=True, squeeze=False)
    data = {}
    ylabel = {"angle": "joint angle (deg)", "speed": "joint speed (deg/s)"}[kind]
    names = {"angle": (r"$\alpha_1$", r"$\alpha_2$"), "speed": (r"$\dot\alpha_1$", r"$\dot\alpha_2$")}[kind]
    for ax, (label, gait) in zip(axes[0], gaits.items()):
        T = gait.period
        t = np.linspace(0.0, periods * T, 400 * periods + 1)
        values = np.degrees(gait.alpha(t) if kind == "angle" else gait.alpha_dot(t))
        ax.axvspan(0.0, T, color=OKABE_ITO["green"], alpha=0.12, lw=0, label=f"one period, $2\\pi$ = {T:.2f} s")
        ax.axvline(T, color=OKABE_ITO["green"], lw=1.5)
        ax.axvline(6.5, color="0.3", lw=1.0, ls=":", label="the paper's 6.5 s")
        ax.plot(t, values[:, 0], color=OKABE_ITO["blue"], lw=1.8, label=names[0])
        ax.plot(t, values[:, 1], color=OKABE_ITO["vermillion"], lw=1.8, ls="--", label=names[1])
        # the instants where the snake crosses the singular set alpha1 = alpha2
        tc = np.sort(np.mod(np.arange(2 * periods + 1) * np.pi - gait.phase / 2, periods * T))
        tc = tc[tc <= periods * T]
        vc = np.degrees(gait.alpha(tc) if kind == "angle" else gait.alpha_dot(tc))
        ax.plot(tc, vc[:, 0], "x", color="0.2", ms=6, mew=1.5, label=r"$\alpha_1 = \alpha_2$ ($D = 0$)")
        ax.plot(tc, vc[:, 1], "x", color="0.2", ms=6, mew=1.5)
        ax.set_xlabel("time $t$ (s)")
        ax.set_title(_title(label), fontsize=10)
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.set_xlim(0, periods * T)
        data[label] = {"t": t, "values_deg": values, "period": T, "singular_times": tc}
    axes[0][0].set_ylabel(ylabel)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    fig.data = data
    plt.close(fig)
    return fig


def figure8(phases=PHASES, periods: int = 2):
    r"""Paper Figure 8, reproduced: the joint angles of the gait (eq. (121)) over time.

    One panel per phase reading, two periods, the first period shaded green (as the paper
    marks it), the paper's claimed 6.5 s dotted and the instants where the snake crosses the
    singular set ``alpha_1 = alpha_2`` marked. ``fig.data[reading]`` holds ``t``,
    ``values_deg`` ``(len(t), 2)``, ``period`` and ``singular_times``.
    """
    return _time_figure("angle", phases, periods)


def figure9(phases=PHASES, periods: int = 2):
    r"""Paper Figure 9, reproduced: the joint speeds ``alpha_dot`` (eq. (122)) over time, in deg/s.

    Same layout and ``fig.data`` as :func:`figure8`.
    """
    return _time_figure("speed", phases, periods)


# ---------------------------------------------------------------------- Figures 10-12
def _label_diagonal(lines):
    """Label the singular set as the diagonal ``alpha_1 = alpha_2`` when it is (the paper's snake)."""
    if lines and all(np.allclose(ln.get_xdata(), ln.get_ydata()) for ln in lines):
        lines[0].set_label(r"singular set $D = 0$ ($\alpha_1 = \alpha_2$)")
    return lines


def connection_field_figure(component, gaits=None, snake: KinematicSnake | None = None, limit_deg: float = 80.0,
                            n: int = 25, background: bool = False):
    r"""The connection vector field of one body-velocity component with gait loops on it.

    One panel per gait (default: both readings of the paper's gait), drawn by
    :func:`~geomech_book.drawing.draw_connection_field` and
    :func:`~geomech_book.drawing.draw_gait`: the arrows are row ``component`` of ``A(alpha)``
    on an ``n x n`` grid, lengths compressed by
    :func:`~geomech.locomotion.connection_fields.field_arrows` (the field is infinite on the
    singular set), the singular set ``D = 0`` dashed (the diagonal ``alpha_1 = alpha_2`` for
    the paper's snake), the gait with arrows for its sense and the points 1-5. With
    ``background=True`` the component's height function
    (:func:`~geomech.locomotion.connection_fields.height_functions`) is shaded underneath.

    Returns:
        the Figure; ``fig.data`` holds ``"component"``, ``"grid"`` (radians, ``(n, n, 2)``),
        ``"field"`` (raw, ``(n, n, 2)``), ``"arrows"`` (drawn, ``(n, n, 2)``), ``"quivers"``
        (the artists) and ``"gaits"`` (label -> the data of
        :func:`~geomech_book.drawing.draw_gait`).
    """
    where = "connection_field_figure"
    k = connection_fields.component_index(component)
    name = connection_fields.COMPONENTS[k]
    gaits = _gait_dict(gaits, where)
    snake = KinematicSnake.paper() if snake is None else snake
    plt = pyplot()
    fig, axes = plt.subplots(1, len(gaits), figsize=(5.0 * len(gaits) + 0.4, 5.0), squeeze=False)
    data = {"component": name, "quivers": [], "gaits": {}}
    height = None
    if background:
        fine = connection_fields.shape_grid(np.radians(limit_deg), 161)
        height = connection_fields.height_functions(snake, fine)[..., k]
        data["height"] = height
        norm = height_norm(height)
    for i, (ax, (label, gait)) in enumerate(zip(axes[0], gaits.items())):
        if height is not None:
            fd = np.degrees(fine)
            mesh = ax.pcolormesh(fd[..., 0], fd[..., 1], np.ma.masked_invalid(height), cmap="PuOr_r",
                                 norm=norm, shading="auto", zorder=0)
        drawn = draw_connection_field(ax, snake, name, np.radians(limit_deg), n)
        _label_diagonal(drawn.singular)
        data.update(grid=drawn.grid, field=drawn.data["field"], arrows=drawn.data["arrows"])
        data["quivers"].append(drawn.quiver)
        data["gaits"][label] = draw_gait(ax, gait, _color(label, i), label="gait")
        field = drawn.data["field"]
        ax.set_title(_title(label), fontsize=10)
        if name == "y" and np.all(field[np.isfinite(field)] == 0):
            ax.text(0.97, 0.03, r"$\vec{\mathbb{A}}^{\,y} \equiv 0$: no arrows", transform=ax.transAxes, ha="right",
                    va="bottom", fontsize=10, bbox=dict(fc="white", ec="0.6"))
    axes[0][0].legend(loc="upper right", fontsize=7, framealpha=0.9)
    tex = _TEX[name]
    fig.suptitle(f"connection vector field $\\vec{{\\mathbb{{A}}}}^{{\\,{tex}}}$: $\\xi_{{{tex}}} = \\vec{{\\mathbb{{A}}}}^{{\\,{tex}}} \\cdot \\dot\\alpha$",
                 fontsize=11)
    if height is not None:
        cb = fig.colorbar(mesh, ax=list(axes[0]), shrink=0.8, pad=0.02)
        cb.set_label(f"height function $dA^{{{tex}}}$ (symmetric log scale)")
    else:
        fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def figure10(**kw):
    r"""Paper Figure 10, reproduced: the ``x`` connection vector field with the gait (both readings)."""
    return connection_field_figure("x", **kw)


def figure11(**kw):
    r"""Paper Figure 11, reproduced: the ``y`` field, identically zero (the body link has a wheel)."""
    return connection_field_figure("y", **kw)


def figure12(**kw):
    r"""Paper Figure 12, reproduced: the ``theta`` connection vector field with the gait."""
    return connection_field_figure("theta", **kw)


# ---------------------------------------------------------------------- shapes and heights
def shapes_at_points_figure(phases=PHASES, snake: KinematicSnake | None = None):
    r"""The snake's shape at the points 1-5 of each reading, drawn in the body frame (``g_2 = e``).

    Returns:
        the Figure; ``fig.data[reading]`` holds ``"t"`` ``(5,)``, ``"alpha"`` ``(5, 2)`` and
        ``"segments"`` (five ``(3, 2, 2)`` link segments,
        :func:`geomech_book.drawing.link_segments`).
    """
    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    gaits = paper_gaits(phases)
    fig, axes = plt.subplots(len(gaits), 4, figsize=(10.0, 2.3 * len(gaits) + 0.3), squeeze=False)
    data = {}
    for r, (label, gait) in enumerate(gaits.items()):
        t, a = connection_fields.gait_points(gait)
        segs = []
        for c in range(4):
            ax = axes[r][c]
            segs.append(SnakeArtist(ax, snake, frames=(), axles=False, lw=5.0, link_alpha=1.0).update(a[c])["links"])
            ax.set_aspect("equal")
            ax.set_xlim(-2.1, 2.1)
            ax.set_ylim(-1.3, 1.3)
            ax.set_xticks([])
            ax.set_yticks([])
            pt = "1 and 5" if c == 0 else str(c + 1)
            ax.set_title(
                f"point {pt}: $t$ = {t[c]:.2f} s\n"
                f"$\\alpha$ = ({np.degrees(a[c, 0]):.1f}°, {np.degrees(a[c, 1]):.1f}°)",
                fontsize=8,
            )
            ax.annotate("", xy=(1.9, -1.05), xytext=(1.2, -1.05),
                        arrowprops=dict(arrowstyle="-|>", color="0.4", lw=1))
            ax.text(1.2, -0.9, "front", fontsize=7, color="0.4")
        axes[r][0].set_ylabel(_title(label), fontsize=8)
        segs.append(link_segments(snake, a[4]))
        data[label] = {"t": t, "alpha": a, "segments": segs}
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def height_functions_figure(gaits=None, snake: KinematicSnake | None = None, limit_deg: float = 80.0, n: int = 161):
    r"""Height functions ``dA^x``, ``dA^theta`` and the Lie bracket term ``[A_1, A_2]^y`` over shape space.

    Colours are on a symmetric logarithmic scale (all three diverge on the singular set,
    drawn dashed); the gaits are drawn on top.

    Returns:
        the Figure; ``fig.data`` holds ``"grid"`` (radians), ``"height"`` (``(n, n, 3)``),
        ``"bracket"`` (``(n, n, 3)``) and ``"panels"`` (the three arrays drawn).
    """
    where = "height_functions_figure"
    gaits = _gait_dict(gaits, where)
    snake = KinematicSnake.paper() if snake is None else snake
    plt = pyplot()
    grid = connection_fields.shape_grid(np.radians(limit_deg), n)
    H = connection_fields.height_functions(snake, grid)
    B = connection_fields.lie_bracket_term(snake, grid)
    panels = {
        r"height function $dA^x$": H[..., 0],
        r"height function $dA^\theta$": H[..., 2],
        r"Lie bracket term $[A_1, A_2]^y$": B[..., 1],
    }
    deg = np.degrees(grid)
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 4.6))
    for ax, (title, Z) in zip(axes, panels.items()):
        m = ax.pcolormesh(deg[..., 0], deg[..., 1], np.ma.masked_invalid(Z), cmap="PuOr_r", norm=height_norm(Z),
                          shading="auto")
        fig.colorbar(m, ax=ax, shrink=0.8)
        _label_diagonal(draw_singular_set(ax, snake, np.radians(limit_deg)))
        for i, (label, gait) in enumerate(gaits.items()):
            draw_gait(ax, gait, _color(label, i), points=False, label=_title(label), arrows=2)
        ax.set_aspect("equal")
        ax.set_xlim(-limit_deg, limit_deg)
        ax.set_ylim(-limit_deg, limit_deg)
        ax.set_xlabel(r"$\alpha_1$ (deg)")
        ax.set_ylabel(r"$\alpha_2$ (deg)")
        ax.set_title(title, fontsize=10)
    axes[0].legend(loc="upper right", fontsize=7, framealpha=0.9)
    fig.tight_layout()
    fig.data = {"grid": grid, "height": H, "bracket": B, "panels": list(panels.values())}
    plt.close(fig)
    return fig
