"""The explorer of the chapter "Beyond the paper: the field's own tool" (sysplotter's conventions)."""

from __future__ import annotations

import math

import numpy as np

from geomech.validation import require_instance
from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import EllipseGait
from geomech.locomotion.snake import KinematicSnake
from geomech_book.demos import sysplotter
from geomech_book.explorers.base import ChoiceMixin, Explorer, fixed_width
from geomech_book.figures.beyond_paper import CONVENTION_COLORS
from geomech_book.plotting import OKABE_ITO

__all__ = ["ConventionsExplorer"]


class ConventionsExplorer(ChoiceMixin, Explorer):
    r"""A circle gait set in ``sysplotter``'s joint angles, seen in both conventions, and its motion.

    Sliders: the centre ``(c_1, c_2)`` (degrees, in ``sysplotter``'s angles ``alpha_h``) and the
    radius of a circle gait of period ``2 pi``, started at the angle ``3 pi / 4`` from its
    centre as ``sysplotter``'s demonstration circle (the defaults); dropdown: its sense in
    ``sysplotter``'s plane. Left panel: ``sysplotter``'s plane with its height function
    ``dA^x_h`` and field ``-A_h`` (:mod:`geomech_book.demos.sysplotter`); right panel: the
    book's plane with ``dA^x`` and ``A``, and the same gait with its angles swapped
    (:func:`~geomech_book.demos.sysplotter.reverse_joint_order`), of the opposite sense. Below:
    the net displacement per cycle computed in both conventions
    (:func:`~geomech_book.demos.sysplotter.net_displacements`, ``STEPS`` steps).

    A circle closer than ``MIN_GAP_DEG`` to the singular set ``alpha_1 = alpha_2`` (or
    crossing it) is drawn but not simulated: its motion is infinite or unresolved, and the
    message says so.

    ``model()`` returns ``gait_h``, ``gait`` (the book's), ``curve_h``, ``curve`` (``(t, alpha)``),
    ``gap_deg`` (the circle's distance to the singular set, degrees), ``nets`` (or None) and
    ``error`` (a message, or None).
    """

    PARAMETERS = {
        "c1": ("centre α_h,1 (deg)", -70.0, 70.0, 1.0, 45.0),
        "c2": ("centre α_h,2 (deg)", -70.0, 70.0, 1.0, -45.0),
        "radius": ("radius (deg)", 2.0, 40.0, 0.5, 22.5),
    }
    CHOICES = {"sense": ("sense (sysplotter)", (("counter-clockwise", "ccw"), ("clockwise", "cw")), "ccw")}
    STEPS = 256
    MIN_GAP_DEG = 3.0
    LIMIT_DEG = 90.0
    GRID = 19

    def __init__(self, snake: KinematicSnake | None = None, **defaults):
        if snake is not None:
            require_instance(snake, KinematicSnake, "snake", where="ConventionsExplorer")
        self.snake = sysplotter.sysplotter_snake() if snake is None else snake
        self._cache = {}
        super().__init__(**defaults)

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([c["c1"], c["c2"]]), W.VBox([c["radius"], self.choices["sense"]])])

    # ------------------------------------------------------------------ model
    def gait_h(self) -> EllipseGait:
        """The current circle in ``sysplotter``'s joint angles."""
        v = self.values
        r = math.radians(v["radius"])
        return EllipseGait((math.radians(v["c1"]), math.radians(v["c2"])), (r, r),
                           tilt=sysplotter.CIRCLE_START_ANGLE_HATTON, clockwise=self.choice_values["sense"] == "cw")

    def _motion(self, gait_h, gap_deg):
        v = self.values
        key = (round(v["c1"], 9), round(v["c2"], 9), round(v["radius"], 9), self.choice_values["sense"])
        if key not in self._cache:
            if gap_deg < self.MIN_GAP_DEG:
                what = "crosses" if gap_deg < 0 else "passes within {:.1f}° of".format(gap_deg)
                self._cache[key] = (None, f"the circle {what} the singular set D = 0, where the motion is "
                                          "infinite or unresolved: not simulated")
            else:
                try:
                    self._cache[key] = (sysplotter.net_displacements(gait_h, self.snake, self.STEPS), None)
                except ValueError as exc:
                    self._cache[key] = (None, str(exc))
        return self._cache[key]

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see the class docstring)."""
        gait_h = self.gait_h()
        gait = sysplotter.reverse_joint_order(gait_h)
        v = self.values
        gap_deg = abs(v["c1"] - v["c2"]) / math.sqrt(2.0) - v["radius"]
        nets, error = self._motion(gait_h, gap_deg)
        return {"gait_h": gait_h, "gait": gait, "curve_h": connection_fields.gait_curve(gait_h, 180),
                "curve": connection_fields.gait_curve(gait, 180), "gap_deg": gap_deg, "nets": nets, "error": error}

    # ------------------------------------------------------------------ drawing
    def _panel(self, ax, label, grid, fine):
        """The static background of one plane: ``dA^x`` (colour), the ``x`` field and ``D = 0``."""
        from matplotlib.colors import SymLogNorm

        if label == "sysplotter":
            height = sysplotter.hatton_height_functions(fine, self.snake)[..., 0]
            field = sysplotter.hatton_field(grid, "x", self.snake)
            names = (r"$\alpha_{h,1}$ (deg)", r"$\alpha_{h,2}$ (deg)")
            title = r"sysplotter: $dA^x_h$ and the field $-\mathbb{A}_h$, row $x$"
        else:
            height = connection_fields.height_functions(self.snake, fine)[..., 0]
            field = connection_fields.connection_field(self.snake, grid, "x")
            names = (r"$\alpha_1$ (deg)", r"$\alpha_2$ (deg)")
            title = r"book: $dA^x$ and the field $\vec{\mathbb{A}}^{\,x}$"
        vmax = float(np.nanpercentile(np.abs(height), 99))
        deg = np.degrees(fine)
        ax.pcolormesh(deg[..., 0], deg[..., 1], np.ma.masked_invalid(height), cmap="PuOr_r", shading="auto",
                      norm=SymLogNorm(linthresh=float(np.nanpercentile(np.abs(height), 25)), vmin=-vmax, vmax=vmax),
                      zorder=0)
        arrows = connection_fields.field_arrows(field, 2 * self.LIMIT_DEG / (self.GRID - 1))
        g = np.degrees(grid)
        ax.quiver(g[..., 0], g[..., 1], arrows[..., 0], arrows[..., 1], color=OKABE_ITO["blue"], angles="xy",
                  scale_units="xy", scale=1.0, width=0.0035, zorder=2)
        ax.plot([-self.LIMIT_DEG, self.LIMIT_DEG], [-self.LIMIT_DEG, self.LIMIT_DEG], color="0.35", lw=1.3, ls="--",
                zorder=3)
        ax.set_xlim(-self.LIMIT_DEG, self.LIMIT_DEG)
        ax.set_ylim(-self.LIMIT_DEG, self.LIMIT_DEG)
        ax.set_aspect("equal")
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        ax.set_title(title, fontsize=9.5)
        color = CONVENTION_COLORS[label]
        (line,) = ax.plot([], [], color=color, lw=2.2, zorder=4)
        (start,) = ax.plot([], [], "o", color="black", ms=5, zorder=6)
        sense = ax.quiver(np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2), color=color, angles="xy",
                          scale_units="xy", scale=1.0, width=0.008, headwidth=4, headlength=5, zorder=5)
        return {"line": line, "start": start, "sense": sense}

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10.0, 5.6))
        fig.subplots_adjust(left=0.07, right=0.98, top=0.93, bottom=0.27, wspace=0.25)
        plt.close(fig)
        limit = math.radians(self.LIMIT_DEG)
        grid = connection_fields.shape_grid(limit, self.GRID)
        fine = connection_fields.shape_grid(limit, 91)
        self.panels = {label: self._panel(ax, label, grid, fine) for ax, label in zip(axes, ("sysplotter", "book"))}
        self.text = axes[0].text(0.0, -0.16, "", transform=axes[0].transAxes, fontsize=8.5, va="top",
                                 family="monospace", zorder=8)
        self.axes = tuple(axes)
        return fig

    def dynamic_artists(self) -> list:
        """The two gaits and the text (the planes stay): blitted."""
        return [a for p in self.panels.values() for a in (p["line"], p["sense"], p["start"])] + [self.text]

    def _redraw(self):
        m = self.model()
        for label, key in (("sysplotter", "curve_h"), ("book", "curve")):
            deg = np.degrees(m[key][1])
            p = self.panels[label]
            p["line"].set_data(deg[:, 0], deg[:, 1])
            p["start"].set_data([deg[0, 0]], [deg[0, 1]])
            idx = (np.array([0.2, 0.7]) * (len(deg) - 1)).astype(int)
            direction = deg[idx + 1] - deg[idx - 1]
            direction = 8.0 * direction / np.maximum(np.linalg.norm(direction, axis=-1, keepdims=True), 1e-12)
            p["sense"].set_offsets(deg[idx] - 0.5 * direction)
            p["sense"].set_UVC(direction[:, 0], direction[:, 1])
        g = m["gait"]
        book = (f"book's circle: centre ({math.degrees(g.center[0]):.1f}°, {math.degrees(g.center[1]):.1f}°), "
                f"{'clockwise' if g.clockwise else 'counter-clockwise'}")
        if m["nets"] is None:
            self.text.set_text(book + "\nno motion: " + m["error"])
            return
        h, b = m["nets"]["hatton"], m["nets"]["book"]
        self.text.set_text(
            book + "\n"
            "net per cycle        x        y        θ\n"
            f"book            {fixed_width(b[0])} {fixed_width(b[1])} {fixed_width(b[2])}\n"
            f"sysplotter      {fixed_width(h[0])} {fixed_width(h[1])} {fixed_width(h[2])}\n"
            f"the two agree to 1e-10: {'yes' if np.abs(h - b).max() < 1e-10 else 'NO'}"
        )
