"""Explorers of the chapter "Velocities, the Lie algebra and the exponential map".

* :class:`ExpSeriesExplorer`: the truncated exponential series ``S_N`` (paper eq. (44),
  Appendix B) against the closed form ``SE2.exp`` (eqs. (45)-(47)), and its error against
  ``N`` on a log scale.
* :class:`SubgroupExplorer`: the one-parameter subgroup ``exp(t xi)``, ``t in [0, 1]``, with
  the circle it runs on (centre and radius from :func:`geomech_book.demos.exponential.subgroup_circle`).
"""

from __future__ import annotations

import numpy as np

from geomech_book.demos import exponential as exponential_demos
from geomech_book.plotting import BODY_OUTLINE, OKABE_ITO, draw_frame, new_axes
from geomech.se2 import SE2
from geomech_book.explorers.base import Explorer

__all__ = ["ExpSeriesExplorer", "SubgroupExplorer"]

_FRAME_LENGTH = 0.45


def _frame_segments(matrix: np.ndarray, length: float = _FRAME_LENGTH):
    """Origin and the ends of the x and y axes of a frame mapped by a homogeneous matrix."""
    pts = exponential_demos.apply_matrix(matrix, np.array([[0.0, 0.0], [length, 0.0], [0.0, length]]))
    return pts[0], pts[1], pts[2]


class _FrameArtists:
    """A body outline, its x axis (solid), y axis (dashed), origin and label, updated in place."""

    def __init__(self, ax, color, label, alpha=0.3, ls="-", zorder=3):
        from matplotlib.patches import Polygon

        self.body = Polygon(BODY_OUTLINE, closed=True, facecolor=color, edgecolor=color, alpha=alpha,
                            ls=ls, zorder=zorder - 1)
        ax.add_patch(self.body)
        (self.x_axis,) = ax.plot([], [], color=color, lw=1.8, zorder=zorder)
        (self.y_axis,) = ax.plot([], [], color=color, lw=1.8, ls="--", zorder=zorder)
        (self.origin,) = ax.plot([], [], "o", color=color, ms=4, zorder=zorder)
        self.label = ax.text(0, 0, label, color=color, ha="center", va="center", fontsize=11,
                             zorder=zorder + 1) if label else None

    def set_matrix(self, matrix, outline=BODY_OUTLINE, label_offset=(-0.3, -0.3)):
        o, ex, ey = _frame_segments(matrix)
        self.body.set_xy(exponential_demos.apply_matrix(matrix, outline))
        self.x_axis.set_data([o[0], ex[0]], [o[1], ex[1]])
        self.y_axis.set_data([o[0], ey[0]], [o[1], ey[1]])
        self.origin.set_data([o[0]], [o[1]])
        if self.label is not None:
            self.label.set_position(tuple(exponential_demos.apply_matrix(matrix, np.array(label_offset))))


class _IntegerSliders:
    """Mixin: sliders listed in INTEGER_PARAMETERS show integer readouts and give ints."""

    INTEGER_PARAMETERS: tuple = ()

    def __init__(self, **defaults):
        super().__init__(**defaults)
        for name in self.INTEGER_PARAMETERS:
            self.controls[name].readout_format = ".0f"


class ExpSeriesExplorer(_IntegerSliders, Explorer):
    r"""The exponential series ``S_N = sum_{k<N} hat(xi)^k / k!`` against ``exp(xi)``.

    Left panel: the exact pose ``exp(xi)`` (blue body and frame), and the body mapped by the
    truncated series ``S_N`` (vermillion): ``S_N`` is not a rigid motion, so the body is
    stretched and sheared until ``N`` is large enough. The dotted curve is the one-parameter
    subgroup ``exp(t xi)``, ``t in [0, 1]``. Right panel: the error
    ``max_ij |S_N - exp(hat(xi))|_ij`` for ``N = 1 .. N_MAX`` on a log scale (errors of exactly 0
    are drawn at ``ERROR_FLOOR``), the current ``N`` marked.

    ``model()`` returns ``xi``, ``n_terms``, the matrices ``series`` and ``exact``, the
    ``errors`` for every ``N``, the current ``error`` and the drawn outlines.

    Example:
        >>> ex = ExpSeriesExplorer()
        >>> ex.set(n_terms=10)
        {'n_terms': 10.0}
        >>> bool(ex.model()["error"] < 1e-4)              # ten terms: within 1e-4 of exp
        True
    """

    PARAMETERS = {
        "n_terms": ("N (terms)", 1, 25, 1, 3),
        "vx": ("ξ_x", -2.0, 2.0, 0.05, 1.5),
        "vy": ("ξ_y", -2.0, 2.0, 0.05, 0.3),
        "omega": ("ξ_θ (rad)", -4.0, 4.0, 0.05, 1.6),
    }
    INTEGER_PARAMETERS = ("n_terms",)
    N_MAX = 25
    ERROR_FLOOR = 1e-17
    LIMITS = (-1.5, 3.0, -1.0, 3.5)

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([c["n_terms"]]), W.VBox([c["vx"], c["vy"], c["omega"]])])

    def model(self) -> dict:
        """What the figure shows, computed by :mod:`geomech_book.demos.exponential`."""
        v = self.values
        xi = np.array([v["vx"], v["vy"], v["omega"]])
        n = int(round(v["n_terms"]))
        series = exponential_demos.exp_series(xi, n)
        exact = SE2.exp(xi).as_matrix()
        errors = exponential_demos.exp_series_errors(xi, self.N_MAX)
        return {
            "xi": xi, "n_terms": n, "series": series, "exact": exact, "errors": errors,
            "error": float(errors[n - 1]),
            "series_outline": exponential_demos.apply_matrix(series, BODY_OUTLINE),
            "exact_outline": exponential_demos.apply_matrix(exact, BODY_OUTLINE),
            "path": exponential_demos.one_parameter_subgroup(xi, np.linspace(0.0, 1.0, 61)).translation(),
        }

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, (ax, ax_err) = plt.subplots(1, 2, figsize=(10, 4.6))
        plt.close(fig)
        new_axes(ax, limits=self.LIMITS, title="exact pose and truncated series")
        ax.title.set_fontsize(10)
        draw_frame(ax, SE2.identity(), label="$e$", color="0.5", length=0.4)
        (self._path,) = ax.plot([], [], ":", color="0.4", lw=1.2, label=r"$\exp(t\xi)$, $t \in [0, 1]$")
        self._exact = _FrameArtists(ax, OKABE_ITO["blue"], r"$\exp(\xi)$")
        self._series = _FrameArtists(ax, OKABE_ITO["vermillion"], r"$S_N$", alpha=0.35, zorder=5)
        ax.legend(loc="lower left", fontsize=8)
        n = np.arange(1, self.N_MAX + 1)
        (self._err_line,) = ax_err.semilogy(n, np.ones(self.N_MAX), "o-", ms=3, lw=1,
                                            color=OKABE_ITO["blue"])
        (self._err_mark,) = ax_err.semilogy([1], [1], "o", ms=10, mfc="none", mew=2,
                                            color=OKABE_ITO["vermillion"])
        ax_err.axhline(2.2e-16, color="0.4", ls=":", lw=1, label="machine epsilon")
        ax_err.set_xlabel("number of terms $N$")
        ax_err.set_ylabel(r"$\max_{ij} |S_N - \exp(\hat\xi)|_{ij}$")
        ax_err.set_ylim(self.ERROR_FLOOR / 3, 1e4)
        # fixed, plain-text tick labels: matplotlib's log labels are mathtext, whose parse
        # cache is too small for a figure with this many of them, so every redraw re-parsed
        # them (the widget must redraw in well under 100 ms)
        from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

        ax_err.yaxis.set_major_locator(FixedLocator(10.0 ** np.arange(-16, 4, 3)))
        ax_err.yaxis.set_minor_locator(NullLocator())
        ax_err.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"1e{int(round(np.log10(v)))}"))
        ax_err.set_xlim(0, self.N_MAX + 1)
        ax_err.grid(True, which="both", lw=0.3, alpha=0.5)
        ax_err.legend(loc="upper right", fontsize=8)
        self._err_title = ax_err.set_title("", fontsize=10)
        self.axes, self.error_axes = ax, ax_err
        fig.tight_layout()
        return fig

    def _redraw(self):
        m = self.model()
        self._path.set_data(*m["path"].T)
        self._exact.set_matrix(m["exact"])
        self._series.set_matrix(m["series"], label_offset=(0.3, 0.35))
        errs = np.maximum(m["errors"], self.ERROR_FLOOR)
        self._err_line.set_ydata(errs)
        self._err_mark.set_data([m["n_terms"]], [errs[m["n_terms"] - 1]])
        self._err_title.set_text(f"N = {m['n_terms']}: error {m['error']:.1e}")


class SubgroupExplorer(Explorer):
    r"""The one-parameter subgroup ``exp(t xi)`` of SE(2) and the circle it runs on.

    The body is drawn at ``exp(t xi)`` for ``t = 0, 1/4, 1/2, 3/4, 1`` (colours from dark to
    light), the path of its origin for ``t in [0, 1]`` (solid) and the whole circle it would
    run on for all ``t`` (dashed): centre ``c = (-v_y / omega, v_x / omega)`` (marked x), the
    point the subgroup fixes, and radius ``|v| / |omega|`` (the dotted segment from ``c`` to
    ``e``). For ``omega = 0`` the path is a straight line and there is no circle.

    ``model()`` returns ``xi``, the times and ``poses`` of the drawn bodies, the ``path``, the
    ``circle`` (a :class:`geomech_book.demos.exponential.SubgroupCircle` or ``None``) and the
    ``circle_points`` drawn.
    """

    PARAMETERS = {
        "vx": ("ξ_x", -2.0, 2.0, 0.05, 1.5),
        "vy": ("ξ_y", -2.0, 2.0, 0.05, 0.5),
        "omega": ("ξ_θ (rad)", -6.0, 6.0, 0.05, 1.0),
    }
    LIMITS = (-3.0, 3.0, -3.0, 3.0)
    POSE_TIMES = np.linspace(0.0, 1.0, 5)
    #: ``|omega|`` at or below this is treated as a straight line.
    OMEGA_ATOL = 1e-9

    def model(self) -> dict:
        """What the figure shows, computed by :mod:`geomech_book.demos.exponential`."""
        v = self.values
        xi = np.array([v["vx"], v["vy"], v["omega"]])
        path = exponential_demos.one_parameter_subgroup(xi, np.linspace(0.0, 1.0, 101)).translation()
        circle = exponential_demos.subgroup_circle(xi, atol=self.OMEGA_ATOL)
        if circle is None:
            circle_points = np.empty((0, 2))
        else:
            a = np.linspace(0.0, 2.0 * np.pi, 181)
            circle_points = circle.centre + circle.radius * np.column_stack([np.cos(a), np.sin(a)])
        return {"xi": xi, "t": self.POSE_TIMES, "poses": exponential_demos.one_parameter_subgroup(xi, self.POSE_TIMES),
                "path": path, "circle": circle, "circle_points": circle_points}

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(5.8, 5.8))
        plt.close(fig)
        new_axes(ax, limits=self.LIMITS, title=r"the one-parameter subgroup $\exp(t\xi)$, $t \in [0, 1]$")
        ax.title.set_fontsize(10)
        (self._circle,) = ax.plot([], [], "--", color=OKABE_ITO["sky"], lw=1.4, label="its circle (all $t$)")
        (self._radius,) = ax.plot([], [], ":", color=OKABE_ITO["sky"], lw=1.2)
        (self._centre,) = ax.plot([], [], "x", color=OKABE_ITO["blue"], ms=9, mew=2, label="centre $c$")
        (self._path,) = ax.plot([], [], color=OKABE_ITO["vermillion"], lw=2, label=r"path of the origin")
        import matplotlib

        cmap = matplotlib.colormaps["cividis"]
        self._bodies = [
            _FrameArtists(ax, cmap(0.1 + 0.75 * k / (len(self.POSE_TIMES) - 1)), None, alpha=0.35)
            for k in range(len(self.POSE_TIMES))
        ]
        self._info = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", fontsize=9,
                             bbox=dict(facecolor="white", edgecolor="0.8", alpha=0.9))
        ax.legend(loc="lower right", fontsize=8)
        self.axes = ax
        fig.tight_layout()
        return fig

    def _redraw(self):
        m = self.model()
        self._path.set_data(*m["path"].T)
        for art, g in zip(self._bodies, m["poses"]):
            art.set_matrix(g.as_matrix(), outline=0.6 * BODY_OUTLINE)
        circle = m["circle"]
        if circle is None:
            self._circle.set_data([], [])
            self._radius.set_data([], [])
            self._centre.set_data([], [])
            self._info.set_text("ξ_θ = 0: a straight line, no circle\n"
                                f"exp(ξ) = translation by ({m['xi'][0]:.2f}, {m['xi'][1]:.2f})")
        else:
            c, r = circle
            self._circle.set_data(*m["circle_points"].T)
            self._radius.set_data([c[0], 0.0], [c[1], 0.0])
            self._centre.set_data([c[0]], [c[1]])
            period = 2.0 * np.pi / abs(m["xi"][2])
            self._info.set_text(f"centre c = ({c[0]:.2f}, {c[1]:.2f}), radius {r:.2f}\n"
                                f"full turn after t = 2π/|ξ_θ| = {period:.2f}")
