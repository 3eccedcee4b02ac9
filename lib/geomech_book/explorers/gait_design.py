"""The explorer of the chapter "Designing a better gait"."""

from __future__ import annotations

import functools

import numpy as np

from geomech.locomotion import connection_fields
from geomech.locomotion.gait_design import OBJECTIVES, GaitDesign, design_gait, path_length
from geomech.locomotion.gaits import paper_gait
from geomech.locomotion.snake import KinematicSnake
from geomech.validation import require_instance
from geomech_book.drawing import SnakeArtist
from geomech_book.explorers.base import ChoiceMixin, Explorer, fixed_width
from geomech_book.figures.gait_design import COLORS, LIMIT_DEG, MARGIN_DEG, draw_design_space

__all__ = ["GaitDesignExplorer", "quick_designs"]


@functools.lru_cache(maxsize=4)
def quick_designs(snake: KinematicSnake | None = None) -> dict:
    """Coarse optima of order 1-3 for both objectives (a few seconds; computed once per snake).

    The explorer's default when it is given no designs: few samples and iterations, so the gaits
    are close to, not at, the optima the chapter computes.
    """
    snake = KinematicSnake.paper() if snake is None else snake
    return {(objective, order): design_gait(snake, objective, order, samples=48, iterations=8, refine=2)
            for objective in OBJECTIVES for order in (1, 2, 3)}


class GaitDesignExplorer(ChoiceMixin, Explorer):
    r"""Precomputed optimal gaits on the height function, and the motion they produce.

    Controls: the Fourier order (a slider over the orders of ``designs``), the time ``t / T``
    within the cycle, and the objective (``"displacement"`` or ``"efficiency"``).

    Left panel (:func:`geomech_book.figures.gait_design.draw_design_space`): the height function
    ``dA^x``, the singular set, the margin and the joint limits, the paper's gait (green, thin)
    and the chosen optimum with a dot at time ``t``. Right panel: one cycle of the optimum's
    motion (the path of the middle link), the snake at ``t = 0`` (grey) and at ``t``, and its
    numbers (objective, net displacement, path length, constraint margins).

    Args:
        designs: ``{(objective, order): GaitDesign}`` from
            :func:`geomech.locomotion.gait_design.design_gait` (the chapter computes them once);
            default :func:`quick_designs`.
        snake: the snake they were designed for (the paper's by default).

    ``model()`` returns ``design``, ``trajectory`` (``STEPS_PER_PERIOD`` steps),
    ``index`` (the sample at ``t``), ``alpha`` (the shape there), ``net`` and ``path_length``.
    """

    PARAMETERS = {"order": ("Fourier order", 1.0, 3.0, 1.0, 3.0), "time": ("time t / T", 0.0, 1.0, 0.05, 0.0)}
    CHOICES = {"objective": ("objective", (("net displacement", "displacement"), ("efficiency", "efficiency")),
                             "displacement")}
    STEPS_PER_PERIOD = 240

    def __init__(self, designs: dict | None = None, snake: KinematicSnake | None = None, **defaults):
        where = "GaitDesignExplorer"
        if snake is not None:
            require_instance(snake, KinematicSnake, "snake", where=where)
        designs = quick_designs(snake) if designs is None else designs
        if not isinstance(designs, dict) or not designs or not all(
                isinstance(d, GaitDesign) and k[0] == d.objective for k, d in designs.items()):
            raise TypeError(f"{where}: argument 'designs' must be a non-empty dict (objective, order) -> GaitDesign")
        orders = sorted({order for _, order in designs})
        missing = [(o, n) for o in ("displacement", "efficiency") for n in orders if (o, n) not in designs]
        if missing:
            raise ValueError(f"{where}: argument 'designs' lacks {missing}; give both objectives for every order")
        self.snake = KinematicSnake.paper() if snake is None else snake
        self.designs, self.paper = designs, paper_gait("25deg")
        self.PARAMETERS = {**self.PARAMETERS, "order": ("Fourier order", float(orders[0]), float(orders[-1]), 1.0,
                                                        float(orders[-1]))}
        self._trajectories = {key: self.snake.simulate(d.gait, steps_per_period=self.STEPS_PER_PERIOD)
                              for key, d in designs.items()}
        super().__init__(**defaults)

    def _layout_controls(self, W):
        return W.HBox([W.VBox([self.controls["order"], self.controls["time"]]), self.choices["objective"]])

    def key(self) -> tuple:
        """The chosen ``(objective, order)``."""
        return self.choice_values["objective"], int(round(self.values["order"]))

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see the class docstring)."""
        design, tr = self.designs[self.key()], self._trajectories[self.key()]
        index = int(round(self.values["time"] * self.STEPS_PER_PERIOD))
        return {"design": design, "trajectory": tr, "index": index, "alpha": tr.alpha[index],
                "net": tr.net_displacement(), "path_length": path_length(design.gait)}

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.5, 5.2), gridspec_kw={"width_ratios": [1.0, 1.2]})
        fig.subplots_adjust(left=0.07, right=0.98, top=0.93, bottom=0.27, wspace=0.2)
        plt.close(fig)
        draw_design_space(ax, self.snake, LIMIT_DEG, MARGIN_DEG, n=81)
        _, paper = connection_fields.gait_curve(self.paper, 200)
        ax.plot(*np.degrees(paper).T, color=COLORS["paper"], lw=1.4, zorder=4, label="paper's gait")
        (self.gait_line,) = ax.plot([], [], lw=2.2, zorder=5, label="optimum")
        (self.marker,) = ax.plot([], [], "o", color="black", ms=6, zorder=6)
        ax.legend(loc="upper left", fontsize=7, framealpha=0.9)
        ax.set_title(r"height function $dA^x$ and the optimum", fontsize=10)
        (self.path_line,) = bx.plot([], [], color="black", lw=1.4, zorder=5, label="path of $g_2$ over one cycle")
        self.snake_start = SnakeArtist(bx, self.snake, frames=(), axles=False, lw=3.0, link_alpha=1.0, color="0.7")
        self.snake_now = SnakeArtist(bx, self.snake, frames=(), axles=False, lw=3.5, link_alpha=1.0, zorder=4)
        self.text = bx.text(0.0, -0.19, "", transform=bx.transAxes, fontsize=8.5, va="top", family="monospace")
        bx.set_aspect("equal")
        bx.grid(True, lw=0.4, alpha=0.5)
        bx.set_xlabel("$x$ (world, $L$)")
        bx.set_ylabel("$y$ (world, $L$)")
        bx.legend(loc="lower right", fontsize=7)
        self.axes = (ax, bx)
        return fig

    def dynamic_artists(self) -> list:
        """The optimum and its marker on the (static) height function, and the whole motion panel."""
        return [self.gait_line, self.marker, self.axes[1]]

    def _redraw(self):
        m = self.model()
        d, tr, i = m["design"], m["trajectory"], m["index"]
        _, curve = connection_fields.gait_curve(d.gait, 256)
        self.gait_line.set_data(*np.degrees(curve).T)
        self.gait_line.set_color(COLORS[d.objective])
        self.marker.set_data(*np.degrees(m["alpha"])[:, None])
        self.path_line.set_data(tr.x, tr.y)
        self.snake_start.update(tr.alpha[0], tr.g[0])
        self.snake_now.update(tr.alpha[i], tr.g[i])
        net = m["net"]
        self.text.set_text(
            f"{d.objective} optimum, order {d.gait.n_harmonics}: objective {fixed_width(d.value)}\n"
            f"net per cycle  x {fixed_width(net[0])}  y {fixed_width(net[1])}  θ {fixed_width(net[2])}\n"
            f"path length {fixed_width(m['path_length'])} rad   t = {tr.t[i]:.2f} s\n"
            f"margins: joint limit {fixed_width(np.degrees(d.limit_margin))}°, "
            f"singular set {fixed_width(np.degrees(d.singular_margin))}°")
        pts = np.concatenate([np.column_stack([tr.x, tr.y]), *[ln.get_xydata() for ln in
                                                              self.snake_start.links + self.snake_now.links]])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        c, half = 0.5 * (lo + hi), 0.5 * max(hi[0] - lo[0], 1.6 * (hi[1] - lo[1])) + 0.4
        self.axes[1].set_xlim(c[0] - half, c[0] + half)
        self.axes[1].set_ylim(c[1] - 0.65 * half, c[1] + 0.65 * half)
