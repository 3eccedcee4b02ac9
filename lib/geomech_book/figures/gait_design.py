r"""Figures of the chapter "Designing a better gait".

The optimizer is :func:`geomech.locomotion.gait_design.design_gait`; these functions draw what it
returns (:class:`~geomech.locomotion.gait_design.GaitDesign`) and attach the drawn data to the
figure as ``fig.data`` so that the tests can compare the picture with the model. Shape space is
drawn in degrees over the height function ``dA^x`` of the paper's snake
(:func:`~geomech.locomotion.connection_fields.height_functions`, symmetric logarithmic colours),
with the singular set ``D = 0`` dashed, the margin the optimizer keeps from it dotted and the
joint limits as a grey square (:func:`draw_design_space`).
"""

from __future__ import annotations

import math

import numpy as np

from geomech.locomotion import connection_fields
from geomech.locomotion.snake import KinematicSnake
from geomech_book.drawing import SnakeArtist, draw_gait, draw_singular_set, link_segments
from geomech_book.figures.snake_gaits import height_norm
from geomech_book.plotting import OKABE_ITO, pyplot

__all__ = ["LIMIT_DEG", "MARGIN_DEG", "COLORS", "draw_design_space", "progress_figure", "gaits_figure",
           "orders_figure", "motion_animation", "triangle_bound"]

#: The chapter's joint limit and margin from the singular set, in degrees (the paper's amplitude is 40).
LIMIT_DEG, MARGIN_DEG = 40.0, 5.0
#: Colours of the gaits, the paper's (green, as in the paper) and the two optima.
COLORS = {"paper": OKABE_ITO["green"], "displacement": OKABE_ITO["vermillion"], "efficiency": OKABE_ITO["blue"]}
_ORDER_COLORS = (OKABE_ITO["orange"], OKABE_ITO["purple"], OKABE_ITO["vermillion"], OKABE_ITO["sky"])


def _color(label: str, i: int):
    """The colour of :data:`COLORS` whose key the label contains, else one of a cycle."""
    return next((c for key, c in COLORS.items() if key in label), _ORDER_COLORS[i % len(_ORDER_COLORS)])


def draw_design_space(ax, snake: KinematicSnake, limit_deg: float = LIMIT_DEG, margin_deg: float = MARGIN_DEG,
                      view_deg: float | None = None, n: int = 121) -> dict:
    r"""The height function ``dA^x`` with the singular set, the margin around it and the joint limits.

    Args:
        ax: matplotlib axes (degrees).
        snake: a three-link snake.
        limit_deg, margin_deg: the joint limit (a square) and the margin (the level set of
            :func:`~geomech.locomotion.connection_fields.distance_to_singular_set`), degrees.
        view_deg: half-width of the square drawn (default ``1.25 limit_deg``).
        n: grid points per side.

    Returns:
        dict with ``"grid"`` (radians), ``"height"`` (``dA^x``, ``(n, n)``), ``"mesh"``, ``"margin"``
        (the contour set) and ``"limits"`` (the square's ``Line2D``).
    """
    view = 1.25 * limit_deg if view_deg is None else view_deg
    grid = connection_fields.shape_grid(math.radians(view), n)
    height = connection_fields.height_functions(snake, grid)[..., 0]
    deg = np.degrees(grid)
    mesh = ax.pcolormesh(deg[..., 0], deg[..., 1], np.ma.masked_invalid(height), cmap="PuOr_r",
                         norm=height_norm(height), shading="auto", zorder=0)
    draw_singular_set(ax, snake, math.radians(view), label=r"$D = 0$")
    distance = np.degrees(connection_fields.distance_to_singular_set(snake, grid))
    margin = ax.contour(deg[..., 0], deg[..., 1], distance, levels=[margin_deg], colors="0.2", linestyles=":",
                        linewidths=1.2, zorder=3)
    square = limit_deg * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]])
    (limits,) = ax.plot(square[:, 0], square[:, 1], color="0.45", lw=1.2, zorder=3, label="joint limits")
    ax.plot([], [], color="0.2", ls=":", lw=1.2, label=f"margin {margin_deg:g}°")
    ax.set_xlim(-view, view)
    ax.set_ylim(-view, view)
    ax.set_aspect("equal")
    ax.set_xlabel(r"$\alpha_1$ (deg)")
    ax.set_ylabel(r"$\alpha_2$ (deg)")
    return {"grid": grid, "height": height, "mesh": mesh, "margin": margin, "limits": limits}


def progress_figure(designs: dict):
    r"""The optimizer at work: the objective of each iterate, one panel per design.

    Filled dots: the simulated objective of a feasible iterate; crosses: an infeasible one (the
    optimizer may step outside the constraints); line: the first-order estimate it optimises in
    the first stage; the dotted line marks the start of the simulated stage.

    Args:
        designs: ``{label: GaitDesign}``.

    Returns:
        the Figure; ``fig.data`` holds ``label -> (history, estimates, feasible)``.
    """
    plt = pyplot()
    fig, axes = plt.subplots(1, len(designs), figsize=(4.6 * len(designs), 3.3), squeeze=False)
    data = {}
    for ax, (label, d) in zip(axes[0], designs.items()):
        k = np.arange(len(d.history))
        ax.plot(k, d.estimates, color="0.5", lw=1.2, label="first-order estimate")
        ax.plot(k[d.feasible], d.history[d.feasible], "o", ms=4, color=COLORS.get(d.objective, "C0"),
                label="simulated, feasible")
        ax.plot(k[~d.feasible], d.history[~d.feasible], "x", ms=5, color="0.3", label="simulated, infeasible")
        ax.axvline(d.refined_from - 0.5, color="0.3", ls=":", lw=1)
        ax.axhline(d.value, color=COLORS.get(d.objective, "C0"), lw=0.8, alpha=0.6)
        top = np.nanmax(np.concatenate([d.history[d.feasible], d.estimates]))
        ax.set_ylim(min(0.0, np.nanmin(d.history[d.feasible])), 1.15 * top)
        ax.set_xlabel("iterate")
        ax.set_ylabel("net $x$ per cycle ($L$)" if d.objective == "displacement" else "net $x$ / path length ($L$/rad)")
        ax.set_title(label, fontsize=10)
        ax.grid(True, lw=0.4, alpha=0.5)
        data[label] = (d.history, d.estimates, d.feasible)
    axes[0][0].legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def gaits_figure(gaits: dict, snake: KinematicSnake | None = None, limit_deg: float = LIMIT_DEG,
                 margin_deg: float = MARGIN_DEG):
    r"""Gaits on the height function ``dA^x``, with the singular set, the margin and the joint limits.

    Args:
        gaits: ``{label: Gait}``; a label of :data:`COLORS` picks its colour.
        snake: the snake (the paper's by default).

    Returns:
        the Figure; ``fig.data`` holds the :func:`draw_design_space` data and ``"gaits"``
        (label -> the data of :func:`~geomech_book.drawing.draw_gait`).
    """
    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    fig, ax = plt.subplots(figsize=(6.2, 5.0))
    data = draw_design_space(ax, snake, limit_deg, margin_deg)
    data["gaits"] = {}
    for i, (label, gait) in enumerate(gaits.items()):
        data["gaits"][label] = draw_gait(ax, gait, _color(label, i), points=False, label=label, arrows=2)
    cb = fig.colorbar(data["mesh"], ax=ax, shrink=0.85)
    cb.set_label(r"height function $dA^x$ (symmetric log scale)")
    ax.legend(loc="upper left", fontsize=7, framealpha=0.9)
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def triangle_bound(snake: KinematicSnake, limit: float, margin: float, n: int = 801) -> float:
    r"""The first-order objective of the whole feasible region below the diagonal: ``iint |dA^x|``.

    The feasible shapes on the side ``alpha_1 > alpha_2`` within ``|alpha_j| <= limit`` at a
    distance ``>= margin`` from ``D = 0`` form (nearly) a triangle; since ``dA^x < 0`` everywhere,
    a clockwise loop around all of it has the largest line integral ``oint A^x . dalpha`` any
    feasible gait can reach. Midpoint rule on an ``n x n`` grid (radians).
    """
    h = 2 * limit / n
    a = -limit + h * (np.arange(n) + 0.5)
    grid = np.stack(np.meshgrid(a, a), axis=-1)
    inside = (grid[..., 0] > grid[..., 1]) & (connection_fields.distance_to_singular_set(snake, grid) >= margin)
    height = connection_fields.height_functions(snake, grid[inside])[:, 0]
    return float(-height.sum() * h * h)


def orders_figure(designs: dict, snake: KinematicSnake | None = None, limit_deg: float = LIMIT_DEG,
                  margin_deg: float = MARGIN_DEG):
    r"""The optimum as the number of Fourier terms grows: the gaits, and the objectives by order.

    Args:
        designs: ``{(objective, order): GaitDesign}``.

    Returns:
        the Figure; ``fig.data`` holds ``"orders"``, ``"values"`` (objective -> values by order)
        and ``"bound"`` (:func:`triangle_bound`).
    """
    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    orders = sorted({order for _, order in designs})
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(13.5, 4.3), gridspec_kw={"width_ratios": [1.0, 1.0, 0.9]})
    for panel, objective in zip((ax, bx), ("displacement", "efficiency")):
        draw_design_space(panel, snake, limit_deg, margin_deg)
        for i, order in enumerate(orders):
            if (objective, order) in designs:
                draw_gait(panel, designs[objective, order].gait, _ORDER_COLORS[i % 4], points=False, arrows=1,
                          label=f"order {order}")
        panel.set_title(f"{objective} optima", fontsize=10)
        panel.legend(loc="upper left", fontsize=7, framealpha=0.9)
    bound = triangle_bound(snake, math.radians(limit_deg), math.radians(margin_deg))
    values = {obj: [designs[obj, o].value for o in orders if (obj, o) in designs] for obj in ("displacement", "efficiency")}
    cx.plot(orders, values["displacement"], "o-", color=COLORS["displacement"], label="displacement (L)")
    cx.plot(orders, values["efficiency"], "s-", color=COLORS["efficiency"], label="efficiency (L/rad)")
    cx.axhline(bound, color="0.4", ls="--", lw=1, label=r"$\iint|dA^x|$ over the feasible triangle")
    cx.set_xticks(orders)
    cx.set_xlabel("Fourier order (harmonics per joint)")
    cx.set_ylabel("simulated objective")
    cx.set_ylim(0, 1.1 * max(bound, *values["displacement"]))
    cx.grid(True, lw=0.4, alpha=0.5)
    cx.legend(fontsize=7, loc="center right")
    fig.tight_layout()
    fig.data = {"orders": orders, "values": values, "bound": bound}
    plt.close(fig)
    return fig


def motion_animation(gaits: dict, snake: KinematicSnake | None = None, frames: int = 12, dpi: int = 50,
                     steps_per_period: int = 240):
    r"""One cycle of each gait, side by side: the snake and the path of its middle link (for ``jshtml``).

    Args:
        gaits: ``{label: Gait}`` (periodic).
        snake: the snake (the paper's by default).
        frames: frames per cycle (``steps_per_period`` must be a multiple).
        dpi: resolution of the frames.
        steps_per_period: steps per period of the simulations.

    Returns:
        ``(anim, fig)``; ``fig.data`` holds ``"trajectories"`` (label -> Trajectory), ``"frame_index"`` and
        ``"artists"`` (label -> the path's ``Line2D`` and the :class:`~geomech_book.drawing.SnakeArtist`).
    """
    from matplotlib import animation

    if steps_per_period % frames:
        raise ValueError("motion_animation: argument 'steps_per_period' must be a multiple of 'frames'")
    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    trajectories = {label: snake.simulate(g, steps_per_period=steps_per_period) for label, g in gaits.items()}
    idx = np.arange(frames + 1) * (steps_per_period // frames)
    fig, axes = plt.subplots(1, len(gaits), figsize=(3.4 * len(gaits), 3.0), dpi=dpi, squeeze=False)
    plt.close(fig)
    drawn = []
    for ax, (label, tr) in zip(axes[0], trajectories.items()):
        pts = np.concatenate([link_segments(snake, tr.alpha[i], tr.g[i]).reshape(-1, 2) for i in idx])
        centre, half = 0.5 * (pts.min(axis=0) + pts.max(axis=0)), 0.5 * np.ptp(pts, axis=0).max() + 0.3
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect("equal")
        ax.grid(True, lw=0.4, alpha=0.5)
        net = tr.net_displacement()
        ax.set_title(f"{label}\nnet x = {net[0]:.2f} L per cycle", fontsize=8)
        (path,) = ax.plot([], [], color=_color(label, 0), lw=1.2)
        art = SnakeArtist(ax, snake, frames=(), axles=False, lw=3.0, link_alpha=1.0, zorder=3)
        art.update(tr.alpha[0], tr.g[0])
        drawn.append((tr, path, art))

    def draw(k):
        i = idx[k]
        for tr, path, art in drawn:
            art.update(tr.alpha[i], tr.g[i])
            path.set_data(tr.x[: i + 1], tr.y[: i + 1])
        return []

    anim = animation.FuncAnimation(fig, draw, frames=len(idx), interval=150)
    fig.data = {"trajectories": trajectories, "frame_index": idx, "artists": {label: (path, art) for label, (_, path, art)
                                                                             in zip(trajectories, drawn)}}
    return anim, fig
