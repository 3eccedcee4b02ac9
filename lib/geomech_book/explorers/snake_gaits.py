"""The explorer of the chapter "Connection vector fields and gaits"."""

from __future__ import annotations

import numpy as np

from geomech.validation import require_instance

from geomech.locomotion import connection_fields
from geomech_book.drawing import SnakeArtist, draw_connection_field
from geomech.locomotion.gaits import paper_gait
from geomech_book.plotting import OKABE_ITO
from geomech.locomotion.snake import KinematicSnake
from geomech_book.explorers.base import ChoiceMixin, Explorer, fixed_width, wrap_lines

__all__ = ["SnakeGaitExplorer"]


class SnakeGaitExplorer(ChoiceMixin, Explorer):
    r"""The paper's gait on a connection vector field, and the motion it produces.

    Sliders: the amplitude ``A`` (degrees) and the phase ``phi`` of the gait
    ``alpha_1 = A sin t``, ``alpha_2 = -A sin(t + phi)`` (paper eq. (121)); dropdowns: the
    reading of the phase (degrees or radians: the paper prints "25" without a unit) and the
    field component (``x``, ``y``, ``theta``).

    Left panel (:func:`geomech_book.drawing.draw_connection_field`): row ``component`` of
    ``A(alpha)`` on a ``25 x 25`` grid of shapes (arrow lengths compressed by
    :func:`geomech.locomotion.connection_fields.field_arrows`), the singular set
    ``alpha_1 = alpha_2`` dashed, the gait with arrows for its sense and the points 1-4 (point
    5 is point 1). Right panel: the path of the middle link over one cycle, the snake at
    ``t = 0`` (faint) and ``t = T``, and the net displacement per cycle.

    The motion is simulated with ``STEPS_PER_PERIOD = 128`` steps of the sixth-order Magnus
    method (error of the net displacement ~1e-14 for the paper's gait, the level of rounding); trajectories are cached, so switching the field component only
    redraws the arrows.

    ``model()`` returns ``gait``, ``component``, ``grid`` (radians), ``field`` (raw),
    ``arrows`` (drawn), ``curve`` (``(t, alpha)``), ``points`` (``(t, alpha)``),
    ``trajectory`` (or None), ``net`` (or None), ``line_integral`` (or None) and ``error``
    (a message, or None).
    """

    PARAMETERS = {
        "amplitude": ("amplitude A (deg)", 5.0, 80.0, 1.0, 40.0),
        "phase": ("phase φ", -30.0, 30.0, 0.5, 25.0),
    }
    CHOICES = {
        "reading": ("phase unit", (("degrees", "deg"), ("radians", "rad")), "deg"),
        "component": ("field", (("x: forward", "x"), ("y: sideways", "y"), ("θ: turning", "theta")), "x"),
    }
    STEPS_PER_PERIOD = 128
    LIMIT_DEG = 80.0
    GRID = 25

    def __init__(self, snake: KinematicSnake | None = None, **defaults):
        if snake is not None:
            require_instance(snake, KinematicSnake, "snake", where="SnakeGaitExplorer")
        self.snake = KinematicSnake.paper() if snake is None else snake
        self._grid = connection_fields.shape_grid(np.radians(self.LIMIT_DEG), self.GRID)
        self._fields = {name: connection_fields.connection_field(self.snake, self._grid, name) for name in connection_fields.COMPONENTS}
        self._spacing = 2 * self.LIMIT_DEG / (self.GRID - 1)
        self._arrows = {name: connection_fields.field_arrows(f, self._spacing) for name, f in self._fields.items()}
        self._cache = {}
        super().__init__(**defaults)

    def _layout_controls(self, W):
        c, d = self.controls, self.choices
        return W.HBox([W.VBox([c["amplitude"], c["phase"]]), W.VBox([d["reading"], d["component"]])])

    # ------------------------------------------------------------------ model
    def gait(self):
        """The current gait, :func:`~geomech.locomotion.gaits.paper_gait` with the sliders' amplitude and phase."""
        v, ch = self.values, self.choice_values
        phase = f"{v['phase']:g}{ch['reading']}"
        return paper_gait(phase, amplitude_deg=v["amplitude"])

    def _simulation_key(self) -> tuple:
        """What the simulated cycle depends on (the cache key of :meth:`_simulate`)."""
        return (round(self.values["amplitude"], 9), round(self.values["phase"], 9), self.choice_values["reading"])

    def _simulate(self, gait):
        key = self._simulation_key()
        if key not in self._cache:
            try:
                self._cache[key] = (self.snake.simulate(gait, steps_per_period=self.STEPS_PER_PERIOD), None)
            except ValueError as exc:
                self._cache[key] = (None, str(exc))
        return self._cache[key]

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see the class docstring)."""
        comp = self.choice_values["component"]
        gait = self.gait()
        tr, error = self._simulate(gait)
        out = {
            "gait": gait,
            "component": comp,
            "grid": self._grid,
            "field": self._fields[comp],
            "arrows": self._arrows[comp],
            "curve": connection_fields.gait_curve(gait, 256),
            "points": connection_fields.gait_points(gait),
            "trajectory": tr,
            "net": None if tr is None else tr.net_displacement(),
            "line_integral": None if tr is None else connection_fields.line_integrals(tr),
            "error": error,
        }
        return out

    # ------------------------------------------------------------------ drawing
    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.5, 5.6), gridspec_kw={"width_ratios": [1.0, 1.25]})
        fig.subplots_adjust(left=0.07, right=0.98, top=0.93, bottom=0.22, wspace=0.22)
        plt.close(fig)
        self.field = draw_connection_field(ax, self.snake, self.choice_values["component"], np.radians(self.LIMIT_DEG),
                                           self.GRID, width=0.004, singular={"lw": 1.3, "label": "$D = 0$"})
        self.quiver = self.field.quiver
        (self.gait_line,) = ax.plot([], [], color=OKABE_ITO["green"], lw=2.2, zorder=4, label="gait")
        self.sense = ax.quiver(np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), color=OKABE_ITO["green"],
                               angles="xy", scale_units="xy", scale=1.0, width=0.008, headwidth=4, headlength=5, zorder=5)
        (self.point_markers,) = ax.plot([], [], "o", color="black", ms=5, zorder=6)
        self.point_labels = [ax.text(0, 0, "1, 5" if k == 0 else str(k + 1), fontsize=9, ha="center", va="center",
                                     zorder=7) for k in range(4)]
        ax.legend(loc="upper right", fontsize=7)
        self.field_title = ax.set_title("", fontsize=10)
        (self.path_line,) = bx.plot([], [], color="black", lw=1.6, zorder=6, label="path of $g_2$ over one cycle")
        self.snake_start = SnakeArtist(bx, self.snake, frames=(), axles=False, lw=3.0, link_alpha=1.0, color="0.7",
                                       zorder=3)
        self.snake_end = SnakeArtist(bx, self.snake, frames=(), axles=False, lw=3.5, link_alpha=1.0, zorder=4)
        self.net_arrow = bx.quiver([0.0], [0.0], [0.0], [0.0], color=OKABE_ITO["vermillion"], angles="xy",
                                   scale_units="xy", scale=1.0, width=0.008, zorder=7)
        self.text = bx.text(0.0, -0.16, "", transform=bx.transAxes, fontsize=8.5, va="top", family="monospace",
                            zorder=8)
        bx.set_aspect("equal")
        bx.grid(True, lw=0.4, alpha=0.5)
        bx.set_xlabel("$x$ (world, $L$)")
        bx.set_ylabel("$y$ (world, $L$)")
        bx.legend(loc="lower right", fontsize=7)
        bx.set_title("one cycle from $g(0) = e$: start (grey), end (colour)", fontsize=10)
        self.axes = (ax, bx)
        return fig

    def dynamic_artists(self) -> list:
        """The gait's artists on the field, and the whole motion panel (its limits follow the path)."""
        return [self.gait_line, self.sense, self.point_markers, *self.point_labels, self.axes[1]]

    def static_key(self):
        """The field drawn underneath (the arrows and the panel's title) follows the component."""
        return self.choice_values["component"]

    def _redraw(self):
        m = self.model()
        comp = m["component"]
        self.field.update(comp)
        tex = {"x": "x", "y": "y", "theta": r"\theta"}[comp]
        zero = " (identically zero)" if np.all(m["field"][np.isfinite(m["field"])] == 0) else ""
        self.field_title.set_text(f"field $\\vec{{\\mathbb{{A}}}}^{{\\,{tex}}}$, $\\xi_{{{tex}}} = \\vec{{\\mathbb{{A}}}}^{{\\,{tex}}}"
                                  f"\\cdot\\dot\\alpha${zero}")
        t, curve = m["curve"]
        deg = np.degrees(curve)
        self.gait_line.set_data(deg[:, 0], deg[:, 1])
        n = len(t) - 1
        idx = (np.array([0.15, 0.48, 0.82]) * n).astype(int)
        direction = deg[idx + 1] - deg[idx - 1]
        direction = 9.0 * direction / np.maximum(np.linalg.norm(direction, axis=-1, keepdims=True), 1e-12)
        self.sense.set_offsets(deg[idx] - 0.5 * direction)
        self.sense.set_UVC(direction[:, 0], direction[:, 1])
        pd = np.degrees(m["points"][1])
        self.point_markers.set_data(pd[:4, 0], pd[:4, 1])
        centre = deg.mean(axis=0)
        for k, lab in enumerate(self.point_labels):
            d = pd[k] - centre
            lab.set_position(tuple(pd[k] + 8.0 * d / (np.linalg.norm(d) + 1e-12)))
        tr = m["trajectory"]
        bx = self.axes[1]
        if tr is None:
            self.path_line.set_data([], [])
            self.net_arrow.set_UVC([0.0], [0.0])
            self.text.set_text("no motion:\n" + wrap_lines(m["error"], 60))
            self.status.value = (self.status.value + " " if self.status.value else "") + (
                "<span style='color:#D55E00'>This gait cannot be simulated: " + m["error"] + "</span>")
            return
        self.snake_start.update(tr.alpha[0], tr.g[0])
        self.snake_end.update(tr.alpha[-1], tr.g[-1])
        self.path_line.set_data(tr.x, tr.y)
        d, li = m["net"], m["line_integral"]
        self.net_arrow.set_offsets([[tr.x[0], tr.y[0]]])
        p_end = tr.g[-1].translation()
        self.net_arrow.set_UVC([p_end[0] - tr.x[0]], [p_end[1] - tr.y[0]])
        self.text.set_text(
            "net per cycle   x        y        θ\n"
            f"simulated    {fixed_width(d[0])} {fixed_width(d[1])} {fixed_width(d[2])}\n"
            f"line integral{fixed_width(li[0])} {fixed_width(li[1])} {fixed_width(li[2])}\n"
            f"D = 0 crossed {len(tr.singular_crossings)} times"
        )
        pts = np.concatenate([
            self.snake_start.links[0].get_xydata(), self.snake_end.links[0].get_xydata(),
            np.column_stack([tr.x, tr.y]),
            *[ln.get_xydata() for ln in self.snake_start.links + self.snake_end.links],
        ])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        c, half = 0.5 * (lo + hi), 0.5 * max(hi[0] - lo[0], 2.0 * (hi[1] - lo[1])) + 0.4
        bx.set_xlim(c[0] - half, c[0] + half)
        bx.set_ylim(c[1] - 0.75 * half, c[1] + 0.75 * half)
