"""The explorer of the chapter "Longer snakes"."""

from __future__ import annotations

import math

import numpy as np

from geomech.locomotion.gaits import serpenoid_gait
from geomech.locomotion.reconstruction import check_gait
from geomech_book.drawing import SnakeArtist
from geomech_book.explorers.base import ChoiceMixin, Explorer, fixed_width, wrap_lines
from geomech_book.figures.longer_snakes import SNAKES, make_snake
from geomech_book.plotting import OKABE_ITO

__all__ = ["LongerSnakeExplorer"]

# the direction of the "bend" offset per number of joints (the chapter's offset serpenoid)
_BEND = {2: (1.0, -1.0), 3: (1.0, 1.0, -1.0), 4: (1.0, 1.0, -1.0, -1.0)}


#: Round values (times a power of ten) for the panels' limits: a ratio of at most 1.5 between neighbours.
_LADDER = (1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0)


def _round_up(value: float) -> float:
    """The least value of ``_LADDER`` times a power of ten that is at least ``value`` (> 0)."""
    exponent = math.floor(math.log10(value))
    candidates = (m * 10.0 ** e for e in (exponent, exponent + 1) for m in _LADDER)
    return next(c for c in candidates if c >= value * (1 - 1e-12))


def _snapped_range(lo: float, hi: float, ticks: int = 4) -> tuple:
    """``[lo, hi]`` widened to multiples of a round step, about ``ticks`` steps wide."""
    step = _round_up(max(hi - lo, 1e-9) / ticks)
    return math.floor(lo / step) * step, math.ceil(hi / step) * step


def _snapped_view(points, pad: float) -> tuple:
    """A square view ``(x_lo, x_hi, y_lo, y_hi)`` holding ``points`` ``(n, 2)`` with margin ``pad``.

    Its half-width is a round value and its centre a multiple of a quarter of it, so the view
    stays while the points move a little (they span at least about 0.875 / 1.5 of its width).
    """
    lo, hi = points.min(axis=0) - pad, points.max(axis=0) + pad
    half = _round_up(0.5 * float(max(hi - lo)))
    while True:
        step = 0.25 * half
        centre = np.round(0.5 * (lo + hi) / step) * step
        if np.all(centre - half <= lo) and np.all(centre + half >= hi):
            return (float(centre[0] - half), float(centre[0] + half), float(centre[1] - half), float(centre[1] + half))
        half = _round_up(half * 1.000001)


def _kept(current, lo, hi, min_fill: float) -> bool:
    """Whether limits ``current`` (flat, ``lo, hi`` per axis) hold the box ``[lo, hi]``, filling ``min_fill`` of them."""
    if current is None:
        return False
    c_lo, c_hi = np.asarray(current[0::2]), np.asarray(current[1::2])
    return bool(np.all(c_lo <= lo) and np.all(c_hi >= hi) and max(hi - lo) >= min_fill * max(c_hi - c_lo))


class LongerSnakeExplorer(ChoiceMixin, Explorer):
    r"""A serpenoid on a three-, four- or five-link snake: can it follow it, and how far does it go?

    Dropdown: the snake (:data:`geomech_book.figures.longer_snakes.SNAKES`). Sliders: the
    serpenoid's amplitude ``a`` and phase lag ``zeta`` (degrees), a bend (the offset
    ``bend * (1, 1, -1, -1)`` on the joints, degrees), a turn (the same offset on every joint,
    degrees) and the number of cycles. Left: the path of the body frame and the snake at the
    start (grey) and at the end; right: ``D`` along one period of the gait, its zeros marked
    (circles: removable, crosses: poles). The text gives the net displacement per cycle, or
    why the snake cannot follow the gait (:func:`~geomech.locomotion.reconstruction.check_gait`).

    Motions are simulated with ``STEPS_PER_PERIOD = 128`` Magnus steps per cycle and cached.
    A control change redraws only the curves, the snakes and the texts over the kept axes
    (blitting, :meth:`dynamic_artists`): the limits of both panels stay while what they show
    fits in them and fills a good part of them (else they move to new round values), and the
    whole figure is drawn again only when they move (:meth:`static_key`).

    ``model()`` returns ``snake``, ``gait``, ``report`` (the ``GaitCheck``), ``trajectory`` (or
    None), ``net`` (``(3,)`` or None), ``cycles`` and ``error`` (a message, or None).
    """

    PARAMETERS = {
        "amplitude": ("amplitude a (deg)", 5.0, 45.0, 1.0, 30.0),
        "phase_lag": ("phase lag ζ (deg)", -170.0, 170.0, 5.0, 60.0),
        "bend": ("bend (deg)", 0.0, 80.0, 5.0, 0.0),
        "turn": ("turn (deg)", -10.0, 10.0, 1.0, 0.0),
        "cycles": ("cycles", 1.0, 6.0, 1.0, 2.0),
    }
    CHOICES = {"snake": ("snake", tuple((name, name) for name in SNAKES), "N5 equal 135")}
    STEPS_PER_PERIOD = 128
    D_SAMPLES = 256
    #: The limits of a panel stay while what it shows fits in them and spans this fraction of them.
    MIN_FILL = 0.4

    def __init__(self, **defaults):
        self._snakes = {name: make_snake(name) for name in SNAKES}
        self._cache = {}
        # the panels' limits: the path's (x_lo, x_hi, y_lo, y_hi), set by the first motion, and D's
        self._path_view = self._d_range = None
        super().__init__(**defaults)

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([self.choices["snake"], c["amplitude"], c["phase_lag"]]),
                       W.VBox([c["bend"], c["turn"], c["cycles"]])])

    def gait(self):
        """The current serpenoid, :func:`~geomech.locomotion.gaits.serpenoid_gait` with the sliders' values."""
        v, snake = self.values, self._snakes[self.choice_values["snake"]]
        offset = math.radians(v["bend"]) * np.array(_BEND[snake.n_joints]) + math.radians(v["turn"])
        return serpenoid_gait(snake.n_joints, math.radians(v["amplitude"]), math.radians(v["phase_lag"]), offset=offset)

    def _simulate(self, key, snake, gait, cycles):
        if key not in self._cache:
            report = check_gait(snake, gait, samples=self.D_SAMPLES)
            tr, error = None, None
            if report.ok:
                try:
                    tr = snake.simulate(gait, periods=cycles, steps_per_period=self.STEPS_PER_PERIOD)
                except ValueError as exc:  # e.g. a close pass by D = 0 that the steps do not resolve
                    error = str(exc)
            else:
                poles = report.crossings[~report.removable]
                error = (f"the gait meets D = 0 at a pole (t = {poles[0]:.3f} s): the body velocity is infinite "
                         "there, so the wheels cannot follow it" if poles.size else "check_gait refuses the gait")
            while len(self._cache) >= 64:
                self._cache.pop(next(iter(self._cache)))
            self._cache[key] = (report, tr, error)
        return self._cache[key]

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see the class docstring)."""
        v, name = self.values, self.choice_values["snake"]
        snake, gait, cycles = self._snakes[name], self.gait(), int(round(v["cycles"]))
        key = (name, *(round(v[k], 9) for k in ("amplitude", "phase_lag", "bend", "turn")), cycles)
        report, tr, error = self._simulate(key, snake, gait, cycles)
        return {"snake": snake, "gait": gait, "report": report, "trajectory": tr, "cycles": cycles, "error": error,
                "net": None if tr is None else tr.net_displacement()}

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(10.5, 5.0))
        plt.close(fig)
        gs = fig.add_gridspec(2, 2, width_ratios=[1.5, 1.0], height_ratios=[1.0, 0.55], left=0.07, right=0.98,
                              top=0.92, bottom=0.1, wspace=0.22, hspace=0.35)
        ax, self.d_axes = fig.add_subplot(gs[:, 0]), fig.add_subplot(gs[0, 1])
        (self.path_line,) = ax.plot([], [], color="black", lw=1.3, zorder=6)
        self.start_snakes = {n: SnakeArtist(ax, s, frames=(), axles=False, lw=2.5, link_alpha=1.0, color="0.72",
                                            zorder=3) for n, s in self._snakes.items()}
        self.end_snakes = {n: SnakeArtist(ax, s, frames=(), axles=False, lw=3.2, link_alpha=1.0, zorder=4)
                           for n, s in self._snakes.items()}
        ax.set_aspect("equal")
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.set_xlabel("$x$ (world)")
        ax.set_ylabel("$y$ (world)")
        self.title = ax.set_title("", fontsize=9.5, y=1.0)
        bx = self.d_axes
        (self.d_line,) = bx.plot([], [], color=OKABE_ITO["blue"], lw=1.5)
        (self.removable_marks,) = bx.plot([], [], "o", color=OKABE_ITO["green"], ms=6, label="removable")
        (self.pole_marks,) = bx.plot([], [], "X", color=OKABE_ITO["vermillion"], ms=8, label="pole")
        bx.axhline(0.0, color="0.3", lw=0.8)
        bx.set_xlabel("$t$ (s), one period")
        bx.set_ylabel(r"$D = \det P_\xi / \ell$")
        bx.grid(True, lw=0.4, alpha=0.5)
        bx.legend(fontsize=7, loc="upper right")
        self.text = fig.text(0.56, 0.27, "", fontsize=8.5, va="top", family="monospace")
        self.axes = ax
        return fig

    def dynamic_artists(self) -> list:
        """The path, the snakes, the curve of ``D`` and its zeros, the title and the text: blitted.

        The axes (ticks, grid, labels), the line ``D = 0`` and the legend stay, as long as the
        limits do (:meth:`static_key`).
        """
        snakes = [a for arts in (self.start_snakes, self.end_snakes) for art in arts.values() for a in art.artists()]
        return [self.path_line, *snakes, self.title, self.d_line, self.removable_marks, self.pole_marks, self.text]

    def static_key(self):
        """Both panels' limits: the kept background (ticks, grid) is drawn anew when they move."""
        return tuple(lim for a in (self.axes, self.d_axes) for lim in (a.get_xlim(), a.get_ylim()))

    def _redraw(self):
        m = self.model()
        snake, gait, report, tr = m["snake"], m["gait"], m["report"], m["trajectory"]
        name = self.choice_values["snake"]
        for n in self._snakes:
            self.start_snakes[n].set_visible(n == name and tr is not None)
            self.end_snakes[n].set_visible(n == name and tr is not None)
        t = np.linspace(0.0, gait.period, self.D_SAMPLES + 1)
        d = snake.constraint_determinant(gait.alpha(t)) / snake.length_scale
        self.d_line.set_data(t, d)
        self.removable_marks.set_data(report.crossings[report.removable], 0 * report.crossings[report.removable])
        self.pole_marks.set_data(report.crossings[~report.removable], 0 * report.crossings[~report.removable])
        self.d_axes.set_xlim(0.0, gait.period)
        pad = 0.1 * float(np.abs(d).max()) + 1e-3
        lo, hi = np.array([d.min() - pad]), np.array([d.max() + pad])
        if not _kept(self._d_range, lo, hi, self.MIN_FILL):
            self._d_range = _snapped_range(float(lo[0]), float(hi[0]))
            self.d_axes.set_ylim(*self._d_range)
        v = self.values
        self.title.set_text(f"{name}: a = {v['amplitude']:g}°, ζ = {v['phase_lag']:g}°, bend {v['bend']:g}°, "
                            f"turn {v['turn']:g}°, {m['cycles']} cycle(s)")
        if tr is None:
            self.path_line.set_data([], [])
            self.text.set_text("the snake cannot follow this gait:\n" + wrap_lines(m["error"], 52))
            return
        self.start_snakes[name].update(tr.alpha[0], tr.g[0])
        self.end_snakes[name].update(tr.alpha[-1], tr.g[-1])
        self.path_line.set_data(tr.x, tr.y)
        net = m["net"]
        per_period = int(np.count_nonzero(report.crossings < gait.period - 1e-9))
        self.text.set_text(
            (f"meets D = 0 {per_period} time(s) a period, removably\n" if per_period else "never meets D = 0\n")
            + f"per cycle g(T): x = {fixed_width(net[0])}  y = {fixed_width(net[1])}\n"
            + f"                θ = {fixed_width(net[2])}\n"
            + f"distance per cycle / length = {fixed_width(math.hypot(net[0], net[1]) / snake.link_lengths.sum())}")
        ends = [np.column_stack([tr.x, tr.y])] + [np.asarray(ln.get_xydata()) for art in
                                                   (self.start_snakes[name], self.end_snakes[name]) for ln in art.links]
        pts, pad = np.concatenate(ends), 0.4
        if not _kept(self._path_view, pts.min(axis=0) - pad, pts.max(axis=0) + pad, self.MIN_FILL):
            self._path_view = _snapped_view(pts, pad)
            self.axes.set_xlim(*self._path_view[:2])
            self.axes.set_ylim(*self._path_view[2:])
