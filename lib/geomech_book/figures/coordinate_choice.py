r"""Figures of the chapter "Choosing the body frame" (Hatton and Choset's coordinate choice).

Three body frames of the paper's snake, each given as its pose ``beta(alpha)`` relative to the
middle link (:mod:`geomech.locomotion.body_frames`): the middle link itself (the paper's
``g_2``), the links' centroid with their mean heading, and the minimum perturbation frame
optimised on the square :data:`SQUARE` of shapes. Every function computes what it draws with
``geomech`` and attaches the data to the returned figure as ``fig.data``. Shapes are drawn in
degrees.
"""

from __future__ import annotations

import functools

import numpy as np

from geomech.locomotion import body_frames, connection_fields
from geomech.locomotion.gaits import EllipseGait
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2
from geomech_book.drawing import draw_gait, draw_singular_set, draw_snake
from geomech_book.plotting import OKABE_ITO, draw_frame, pyplot

__all__ = ["SQUARE", "square_outline", "FRAME_COLORS", "paper_frames", "example_gaits", "frames_on_snake_figure",
           "height_functions_figure", "stokes_errors", "stokes_error_figure"]

#: The square of shapes the minimum perturbation frame is optimised on, ``(center, half-width)``
#: in radians, ``[0.2, 1.4] x [-1.4, -0.2]``, on one side of the singular set ``alpha_1 = alpha_2``.
SQUARE = ((0.8, -0.8), 0.6)
#: The frames' names (in the order drawn) and colours.
FRAME_COLORS = {"middle link": OKABE_ITO["black"], "centroid": OKABE_ITO["orange"],
                "minimum perturbation": OKABE_ITO["blue"]}
_TEX = {"x": "x", "y": "y", "theta": r"\theta"}


@functools.lru_cache(maxsize=1)
def paper_frames() -> dict:
    """The three frames of the paper's snake: name -> ``beta(alpha) -> SE2`` (computed once)."""
    snake = KinematicSnake.paper()
    return {"middle link": lambda a: SE2.identity(np.shape(a)[:-1]),
            "centroid": functools.partial(body_frames.centroid_frame, snake),
            "minimum perturbation": body_frames.minimum_perturbation_frame(snake, *SQUARE)}


def example_gaits() -> dict:
    """The chapter's small and large gaits: circles about the square's centre, counter-clockwise."""
    center = np.asarray(SQUARE[0])
    return {"small": EllipseGait(center, (0.15, 0.15)), "large": EllipseGait(center, (0.5, 0.5))}


def square_outline() -> np.ndarray:
    """The corners of :data:`SQUARE` in degrees, closed (the first repeated last), shape ``(5, 2)``."""
    (c1, c2), h = SQUARE
    return np.degrees(np.array([[c1 - h, c2 - h], [c1 + h, c2 - h], [c1 + h, c2 + h], [c1 - h, c2 + h],
                                [c1 - h, c2 - h]]))


def frames_on_snake_figure(alpha=(1.1, -0.5)):
    r"""The snake at one shape, drawn in its middle link's frame, with the three body frames.

    Returns:
        the Figure; ``fig.data`` holds ``"alpha"`` and ``"poses"`` (name -> ``(x, y, theta)`` of
        ``beta(alpha)``).
    """
    plt = pyplot()
    snake, frames = KinematicSnake.paper(), paper_frames()
    alpha = np.asarray(alpha, dtype=float)
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    links = draw_snake(ax, snake, alpha, lw=7.0, link_alpha=0.6).data["links"].reshape(-1, 2)
    poses = {}
    for name, beta in frames.items():
        g = beta(alpha)
        poses[name] = g.xy_theta()
        draw_frame(ax, g, None, length=0.35, color=FRAME_COLORS[name], zorder=5)
        ax.plot([], [], color=FRAME_COLORS[name], lw=2, label=name)
    lo, hi = links.min(axis=0) - 0.3, links.max(axis=0) + 0.3
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.legend(loc="lower right", fontsize=8, frameon=False)
    ax.set_title(rf"the three body frames at $\alpha = ({alpha[0]:.2f}, {alpha[1]:.2f})$", fontsize=10)
    ax.set_axis_off()
    fig.data = {"alpha": alpha, "poses": poses}
    plt.close(fig)
    return fig


def height_functions_figure(n: int = 61, arrows: int = 13):
    r"""The height functions ``dA^x``, ``dA^y`` (colour) and fields (arrows) of the three frames.

    Over the square :data:`SQUARE`, one column per frame, one colour scale per row; the
    chapter's small and large gaits (:func:`example_gaits`) drawn on top.

    Returns:
        the Figure; ``fig.data`` holds ``"grid"`` (``(n, n, 2)``) and ``"height"`` (name ->
        ``(n, n, 3)``).
    """
    from matplotlib.colors import TwoSlopeNorm

    plt = pyplot()
    snake, frames = KinematicSnake.paper(), paper_frames()
    center, h = SQUARE
    grid = connection_fields.shape_grid(h, n, center)
    coarse = connection_fields.shape_grid(0.92 * h, arrows, center)
    height = {name: connection_fields.height_functions(snake, grid, frame=beta) for name, beta in frames.items()}
    fig, axes = plt.subplots(2, 3, figsize=(10.0, 6.6), sharex=True, sharey=True)
    fig.subplots_adjust(left=0.07, right=0.9, top=0.93, bottom=0.08, wspace=0.08, hspace=0.16)
    deg, cdeg = np.degrees(grid), np.degrees(coarse)
    for row, k in enumerate(("x", "y")):
        vmax = max(float(np.abs(H[..., row]).max()) for H in height.values())
        norm = TwoSlopeNorm(0.0, -vmax, vmax)
        for col, (name, beta) in enumerate(frames.items()):
            ax = axes[row, col]
            mesh = ax.pcolormesh(deg[..., 0], deg[..., 1], height[name][..., row], cmap="PuOr_r", norm=norm,
                                 shading="auto")
            field = connection_fields.connection_field(snake, coarse, k, frame=beta)
            arrow = connection_fields.field_arrows(np.degrees(field), np.degrees(2 * 0.92 * h / (arrows - 1)))
            ax.quiver(cdeg[..., 0], cdeg[..., 1], arrow[..., 0], arrow[..., 1], color="0.15", angles="xy",
                      scale_units="xy", scale=1.0, width=0.004)
            for gait in example_gaits().values():
                draw_gait(ax, gait, color=FRAME_COLORS[name] if col else OKABE_ITO["green"], points=False, arrows=1)
            ax.set_aspect("equal")
            ax.set_title(rf"{name}: $dA^{_TEX[k]}$", fontsize=9.5)
            if row == 1:
                ax.set_xlabel(r"$\alpha_1$ (deg)")
            if col == 0:
                ax.set_ylabel(r"$\alpha_2$ (deg)")
        fig.colorbar(mesh, ax=list(axes[row]), fraction=0.03, pad=0.02)
    fig.data = {"grid": grid, "height": height}
    plt.close(fig)
    return fig


def stokes_errors(radii, steps: int = 256) -> dict:
    r"""Relative errors of ``iint dA`` and ``iint (dA + [A_1, A_2])`` against ``log(g(0)^-1 g(T))``.

    For counter-clockwise circles of the given radii about the square's centre, in each frame:
    ``|estimate_xy - exact_xy| / |exact_xy|`` (the translation; the rotation is exact at first
    order in every frame).

    Returns:
        name -> ``{"height": (R,), "total": (R,)}``.
    """
    snake, frames = KinematicSnake.paper(), paper_frames()
    out = {name: {"height": [], "total": []} for name in frames}
    for r in radii:
        gait = EllipseGait(SQUARE[0], (r, r))
        for name, beta in frames.items():
            c = connection_fields.stokes_comparison(snake, gait, steps, 128, 16, frame=beta)
            size = np.linalg.norm(c.net_log[:2])
            out[name]["height"].append(np.linalg.norm(c.height_integral[:2] - c.net_log[:2]) / size)
            out[name]["total"].append(np.linalg.norm(c.total_lie_bracket_integral[:2] - c.net_log[:2]) / size)
    return {name: {k: np.array(v) for k, v in d.items()} for name, d in out.items()}


def stokes_error_figure(radii=(0.05, 0.1, 0.2, 0.3, 0.45, 0.6)):
    r"""The relative error of the Stokes estimates against the circle's radius, in the three frames.

    Solid: ``iint dA``; dashed: ``iint (dA + [A_1, A_2])`` (:func:`stokes_errors`).

    Returns:
        the Figure; ``fig.data`` holds ``"radii"`` and ``"errors"`` (:func:`stokes_errors`).
    """
    plt = pyplot()
    radii = np.asarray(radii, dtype=float)
    errors = stokes_errors(radii)
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for name, e in errors.items():
        ax.loglog(np.degrees(radii), e["height"], "o-", color=FRAME_COLORS[name], label=rf"{name}: $\iint dA$")
        ax.loglog(np.degrees(radii), e["total"], "s--", color=FRAME_COLORS[name], ms=4,
                  label=rf"{name}: $\iint (dA + [A_1, A_2])$")
    ax.set_xlabel("radius of the circle (deg)")
    ax.set_ylabel("relative error of the translation")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7.5, ncol=2, loc="lower right", frameon=False)
    fig.tight_layout()
    fig.data = {"radii": radii, "errors": errors}
    plt.close(fig)
    return fig
