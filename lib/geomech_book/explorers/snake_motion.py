"""The explorer of the chapter "Simulating the snake's motion"."""

from __future__ import annotations

import numpy as np

from geomech_book.demos import motion as motion_demos
from geomech_book.drawing import SnakeArtist
from geomech.locomotion.gaits import paper_gait
from geomech_book.plotting import OKABE_ITO
from geomech.locomotion.snake import KinematicSnake
from geomech_book.explorers.base import ChoiceMixin, Explorer, fixed_width, wrap_lines

__all__ = ["SnakeMotionExplorer"]


class SnakeMotionExplorer(ChoiceMixin, Explorer):
    r"""The paper's gait with adjustable amplitude and phase: the snake's motion over several cycles.

    Sliders: amplitude ``A`` (degrees), phase ``phi`` (the printed number, read in degrees or
    radians by the dropdown) and the number of cycles ``n``. Left panel: the path of the
    middle link's centre from ``g(0) = e`` over ``n`` cycles and the snake at every
    ``t = kT`` (the last one in colour); right panels: ``x(t)``, ``y(t)`` and ``theta(t)``.
    The text under the figure gives the net displacement per cycle ``g(T)`` and checks
    ``g(nT) = g(T)^n``.

    The motion is simulated with ``STEPS_PER_PERIOD = 128`` Magnus steps per cycle (error of
    ``g(nT)`` below ``1e-12`` for the paper's gait and ``n <= 6``); trajectories are cached.

    ``model()`` returns ``gait``, ``cycles``, ``trajectory`` (or None), ``cycle_poses``
    (``SE2`` of batch ``(n + 1,)``), ``net`` (``(3,)``), ``power_error``
    (``max |g(nT) - g(T)^n|``) and ``error`` (a message, or None).
    """

    PARAMETERS = {
        "amplitude": ("amplitude A (deg)", 5.0, 80.0, 1.0, 40.0),
        "phase": ("phase φ", -30.0, 30.0, 0.5, 25.0),
        "cycles": ("cycles n", 1.0, 6.0, 1.0, 3.0),
    }
    CHOICES = {"reading": ("phase unit", (("degrees", "deg"), ("radians", "rad")), "deg")}
    STEPS_PER_PERIOD = 128
    MAX_CYCLES = 6

    def __init__(self, snake: KinematicSnake | None = None, **defaults):
        if snake is not None and not isinstance(snake, KinematicSnake):
            raise TypeError(f"SnakeMotionExplorer: argument 'snake' must be a KinematicSnake, got {type(snake).__name__}")
        self.snake = KinematicSnake.paper() if snake is None else snake
        if self.snake.n_joints != 2 or not self.snake.has_connection:
            raise ValueError("SnakeMotionExplorer: argument 'snake' must have three links and three wheels")
        self._cache = {}
        super().__init__(**defaults)

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([c["amplitude"], c["phase"]]), W.VBox([c["cycles"], self.choices["reading"]])])

    def gait(self):
        """The current gait, :func:`~geomech.locomotion.gaits.paper_gait` with the sliders' amplitude and phase."""
        v = self.values
        return paper_gait(f"{v['phase']:g}{self.choice_values['reading']}", amplitude_deg=v["amplitude"])

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see the class docstring)."""
        v = self.values
        n = int(round(v["cycles"]))
        gait = self.gait()
        key = (round(v["amplitude"], 9), round(v["phase"], 9), self.choice_values["reading"], n)
        if key not in self._cache:
            try:
                tr = self.snake.simulate(gait, periods=n, steps_per_period=self.STEPS_PER_PERIOD)
                self._cache[key] = (tr, None)
            except ValueError as exc:
                self._cache[key] = (None, str(exc))
        tr, error = self._cache[key]
        out = {"gait": gait, "cycles": n, "trajectory": tr, "error": error, "cycle_poses": None, "net": None,
               "power_error": None}
        if tr is not None:
            gk = motion_demos.cycle_poses(tr)
            power = gk[1]
            for _ in range(n - 1):
                power = power @ gk[1]
            out.update(cycle_poses=gk, net=tr.net_displacement(),
                       power_error=float(np.abs(gk[n].as_matrix() - power.as_matrix()).max()))
        return out

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(10.5, 5.4))
        plt.close(fig)
        gs = fig.add_gridspec(3, 2, width_ratios=[1.5, 1.0], left=0.07, right=0.98, top=0.93, bottom=0.2,
                              wspace=0.25, hspace=0.15)
        ax = fig.add_subplot(gs[:, 0])
        self.time_axes = [fig.add_subplot(gs[i, 1]) for i in range(3)]
        (self.path_line,) = ax.plot([], [], color="black", lw=1.5, zorder=6, label="path of $g_2$")
        (self.cycle_markers,) = ax.plot([], [], "o", color=OKABE_ITO["vermillion"], ms=5, zorder=7,
                                        label="$g(kT)$")
        self.snakes = [SnakeArtist(ax, self.snake, frames=(), axles=False, lw=2.5, link_alpha=1.0, color="0.72",
                                   zorder=3) for _ in range(self.MAX_CYCLES)]
        self.snake_last = SnakeArtist(ax, self.snake, frames=(), axles=False, lw=3.5, link_alpha=1.0, zorder=4)
        ax.set_aspect("equal")
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.set_xlabel("$x$ (world, $L$)")
        ax.set_ylabel("$y$ (world, $L$)")
        ax.legend(loc="upper left", fontsize=7)
        # placed at the top (y = 1, where matplotlib puts it: no ticks above), so matplotlib does not
        # measure the axes' ticks on every redraw to place it
        self.title = ax.set_title("", fontsize=10, y=1.0)
        self.time_lines = []
        for bx, lab in zip(self.time_axes, ("$x$", "$y$", r"$\theta$ (deg)")):
            (ln,) = bx.plot([], [], color=OKABE_ITO["blue"], lw=1.5)
            self.time_lines.append(ln)
            bx.set_ylabel(lab)
            bx.grid(True, lw=0.4, alpha=0.5)
        for bx in self.time_axes[:-1]:
            bx.tick_params(labelbottom=False)
        self.time_axes[-1].set_xlabel("$t$ (s)")
        self.text = ax.text(0.0, -0.13, "", transform=ax.transAxes, fontsize=8.5, va="top", family="monospace")
        self.axes = ax
        return fig

    #: The number of cycles drawn last (see :meth:`dynamic_artists`).
    _drawn_cycles = None

    def dynamic_artists(self) -> list:
        """The path panel whole, and the time plots whole if the number of cycles moved.

        Otherwise their time axes stay, and only their value axes and curves are redrawn.
        """
        if self._cycles_moved:
            return [self.axes, *self.time_axes]
        return [self.axes, *(a for bx, line in zip(self.time_axes, self.time_lines) for a in (bx.yaxis, line))]

    def static_key(self):
        """The number of cycles (the time plots' horizontal axes) while it stays."""
        return None if self._cycles_moved else self._drawn_cycles

    def _redraw(self):
        m = self.model()
        tr, n = m["trajectory"], m["cycles"]
        self._cycles_moved, self._drawn_cycles = n != self._drawn_cycles, n
        ax = self.axes
        if tr is None:
            self.path_line.set_data([], [])
            self.cycle_markers.set_data([], [])
            for s in self.snakes:
                s.set_visible(False)
            for ln in self.time_lines:
                ln.set_data([], [])
            self.text.set_text("no motion:\n" + wrap_lines(m["error"], 70))
            self.status.value = (self.status.value + " " if self.status.value else "") + (
                "<span style='color:#D55E00'>This gait cannot be simulated: " + m["error"] + "</span>")
            return
        gk = m["cycle_poses"]
        M = self.STEPS_PER_PERIOD
        for k, s in enumerate(self.snakes):
            s.set_visible(k < n)
            if k < n:
                s.update(tr.alpha[k * M], tr.g[k * M])
        self.snake_last.update(tr.alpha[-1], tr.g[-1])
        self.path_line.set_data(tr.x, tr.y)
        p = gk.translation()
        self.cycle_markers.set_data(p[:, 0], p[:, 1])
        values = (tr.x, tr.y, np.degrees(tr.theta))
        for ln, bx, val in zip(self.time_lines, self.time_axes, values):
            ln.set_data(tr.t, val)
            bx.set_xlim(tr.t[0], tr.t[-1])
            lo, hi = float(val.min()), float(val.max())
            pad = 0.08 * (hi - lo) + 1e-3
            bx.set_ylim(lo - pad, hi + pad)
        d = m["net"]
        self.title.set_text(f"{n} cycle(s) of {m['gait'].name.replace('paper eq. (121), ', '')}")
        self.text.set_text(
            f"net per cycle g(T):  x = {fixed_width(d[0])}  y = {fixed_width(d[1])}  θ = {fixed_width(d[2])}\n"
            f"after n = {n} cycles: g(nT) = ({fixed_width(p[-1, 0])}, {fixed_width(p[-1, 1])}, {fixed_width(tr.theta[-1])})\n"
            f"max |g(nT) - g(T)^n| = {m['power_error']:.1e}"
        )
        pts = np.concatenate([np.column_stack([tr.x, tr.y])]
                             + [ln.get_xydata() for s in self.snakes[:n] + [self.snake_last] for ln in s.links])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        c = 0.5 * (lo + hi)
        half = 0.5 * max(hi[0] - lo[0], 1.4 * (hi[1] - lo[1])) + 0.4
        ax.set_xlim(c[0] - half, c[0] + half)
        ax.set_ylim(c[1] - 0.72 * half, c[1] + 0.72 * half)
