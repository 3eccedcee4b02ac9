"""The explorer of the chapter "Choosing the body frame": one gait, three frames, three Stokes estimates."""

from __future__ import annotations

import math

import numpy as np

from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import EllipseGait
from geomech.locomotion.snake import KinematicSnake
from geomech_book.explorers.base import Explorer, fixed_width
from geomech_book.figures.coordinate_choice import FRAME_COLORS, SQUARE, square_outline, paper_frames
from geomech_book.plotting import OKABE_ITO

__all__ = ["FrameChoiceExplorer"]


def _bilinear(values: np.ndarray, lo: np.ndarray, spacing: float, alpha: np.ndarray) -> np.ndarray:
    """Bilinear interpolation of ``values[i, j]`` (at ``lo + spacing (j, i)``) at shapes ``alpha (..., 2)``."""
    n = values.shape[0]
    s = np.clip((alpha - lo) / spacing, 0.0, n - 1 - 1e-9)
    j, i = np.floor(s[..., 0]).astype(int), np.floor(s[..., 1]).astype(int)
    fx, fy = (s[..., 0] - j)[..., None], (s[..., 1] - i)[..., None]
    return ((1 - fy) * ((1 - fx) * values[i, j] + fx * values[i, j + 1])
            + fy * ((1 - fx) * values[i + 1, j] + fx * values[i + 1, j + 1]))


class FrameChoiceExplorer(Explorer):
    r"""A circle gait in the square of shapes: its estimate ``iint dA`` in three body frames, and the exact motion.

    Sliders: the circle's centre ``(c_1, c_2)`` and radius, degrees; the circle runs
    counter-clockwise, and a radius that would leave the square :data:`~geomech_book.figures.coordinate_choice.SQUARE`
    (where the minimum perturbation frame was optimised) is reduced to fit, with a note.
    Left: the square over the minimum perturbation frame's ``dA^x``, with the gait. Right:
    the net translation per cycle ``log(g(0)^-1 g(T))`` (x, y) in each frame, exact (dots)
    and estimated by ``iint dA`` (crosses), each pair joined by its error.

    A control change only integrates over the new gait: each frame's height functions are
    computed once on a ``GRID x GRID`` grid of the square and interpolated bilinearly; the
    exact motion is one simulation (``STEPS`` steps), conjugated into each frame.

    ``model()`` returns ``gait``, ``radius_deg`` (the radius used), ``note`` (or None),
    ``exact`` and ``estimate`` (frame name -> ``(3,)``).
    """

    PARAMETERS = {
        "c1": ("centre α₁ (deg)", 25.0, 67.0, 0.5, 45.8),
        "c2": ("centre α₂ (deg)", -67.0, -25.0, 0.5, -45.8),
        "radius": ("radius (deg)", 1.0, 34.0, 0.5, 20.0),
    }
    STEPS = 256
    GRID = 121

    def __init__(self, **defaults):
        self.snake = KinematicSnake.paper()
        self.frames = paper_frames()
        (center, h) = SQUARE
        self._lo, self._spacing = np.asarray(center) - h, 2 * h / (self.GRID - 1)
        grid = connection_fields.shape_grid(h, self.GRID, center)
        self._height = {name: connection_fields.height_functions(self.snake, grid, frame=beta)
                        for name, beta in self.frames.items()}
        self._grid = grid
        super().__init__(**defaults)

    def _layout_controls(self, W):
        return W.HBox([self.controls["c1"], self.controls["c2"], self.controls["radius"]])

    # ------------------------------------------------------------------ model
    def model(self) -> dict:
        """The quantities drawn (see the class docstring)."""
        v = self.values
        center = np.radians([v["c1"], v["c2"]])
        room = SQUARE[1] - float(np.abs(center - np.asarray(SQUARE[0])).max())
        radius = min(math.radians(v["radius"]), room)
        note = None if radius == math.radians(v["radius"]) else (
            f"radius reduced to {math.degrees(radius):.1f}° to stay in the square where the frame was optimised")
        gait = EllipseGait(center, (radius, radius))
        trajectory = self.snake.simulate(gait, steps_per_period=self.STEPS)
        g_net = trajectory.g[0].inverse() @ trajectory.g[-1]
        exact, estimate = {}, {}
        for name, beta in self.frames.items():
            b0 = beta(gait.alpha(0.0))
            exact[name] = (b0.inverse() @ g_net @ b0).log()
            H = self._height[name]
            estimate[name] = connection_fields.enclosed_integral(
                lambda a: _bilinear(H, self._lo, self._spacing, a), gait, n_t=128, n_r=16)
        return {"gait": gait, "radius_deg": math.degrees(radius), "note": note, "exact": exact, "estimate": estimate}

    # ------------------------------------------------------------------ drawing
    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, (left, right) = plt.subplots(1, 2, figsize=(10.0, 5.2), gridspec_kw={"width_ratios": [1.0, 1.1]})
        fig.subplots_adjust(left=0.07, right=0.97, top=0.92, bottom=0.3, wspace=0.3)
        plt.close(fig)
        deg = np.degrees(self._grid)
        H = self._height["minimum perturbation"][..., 0]
        vmax = float(np.abs(H).max())
        left.pcolormesh(deg[..., 0], deg[..., 1], H, cmap="PuOr_r", vmin=-vmax, vmax=vmax, shading="auto")
        outline = square_outline()
        left.plot(outline[:, 0], outline[:, 1], color="0.3", lw=1.0)
        left.set_aspect("equal")
        left.set_xlabel(r"$\alpha_1$ (deg)")
        left.set_ylabel(r"$\alpha_2$ (deg)")
        left.set_title(r"the gait over $dA^x$ (minimum perturbation frame)", fontsize=9.5)
        (self.gait_line,) = left.plot([], [], color=OKABE_ITO["green"], lw=2.2)
        (self.start,) = left.plot([], [], "o", color="black", ms=5)
        self.pairs = {}
        for name, color in FRAME_COLORS.items():
            (link,) = right.plot([], [], color=color, lw=1.0, alpha=0.7)
            (exact,) = right.plot([], [], "o", color=color, ms=7, label=name)
            (est,) = right.plot([], [], "x", color=color, ms=9, mew=2)
            self.pairs[name] = (link, exact, est)
        right.axhline(0.0, color="0.8", lw=0.8, zorder=0)
        right.axvline(0.0, color="0.8", lw=0.8, zorder=0)
        right.set_xlabel("net x per cycle")
        right.set_ylabel("net y per cycle")
        right.set_title(r"net translation per cycle: exact (dots), $\iint dA$ (crosses)", fontsize=9.5)
        right.legend(fontsize=7.5, loc="best")
        self.text = left.text(0.0, -0.17, "", transform=left.transAxes, fontsize=8.5, va="top", family="monospace")
        self.axes = (left, right)
        return fig

    def dynamic_artists(self) -> list:
        """The gait, the right panel (its limits move) and the text."""
        return [self.gait_line, self.start, self.axes[1], self.text]

    def _redraw(self):
        m = self.model()
        t, alpha = connection_fields.gait_curve(m["gait"], 180)
        deg = np.degrees(alpha)
        self.gait_line.set_data(deg[:, 0], deg[:, 1])
        self.start.set_data([deg[0, 0]], [deg[0, 1]])
        points = []
        lines = ["frame                  estimate x,y          exact x,y       error"]
        for name, (link, exact, est) in self.pairs.items():
            e, s = m["exact"][name][:2], m["estimate"][name][:2]
            link.set_data([e[0], s[0]], [e[1], s[1]])
            exact.set_data([e[0]], [e[1]])
            est.set_data([s[0]], [s[1]])
            points += [e, s]
            lines.append(f"{name:<20} {fixed_width(s[0])} {fixed_width(s[1])}  {fixed_width(e[0])} "
                         f"{fixed_width(e[1])}  {fixed_width(np.linalg.norm(s - e))}")
        points = np.array(points)
        lo, hi = points.min(axis=0), points.max(axis=0)
        pad = 0.12 * max(float((hi - lo).max()), 1e-6)
        right = self.axes[1]
        right.set_xlim(min(lo[0], 0.0) - pad, max(hi[0], 0.0) + pad)
        right.set_ylim(min(lo[1], 0.0) - pad, max(hi[1], 0.0) + pad)
        self.text.set_text("\n".join(lines + ([m["note"]] if m["note"] else [])))
