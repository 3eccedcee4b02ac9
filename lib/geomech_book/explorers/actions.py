"""The left/right actions explorer of the chapter "SE(2) and its actions"."""

from __future__ import annotations

import numpy as np

from geomech_book.plotting import BODY_OUTLINE, OKABE_ITO, draw_frame, new_axes
from geomech.se2 import SE2
from geomech_book.explorers.base import Explorer, axes_content

__all__ = ["ActionsExplorer"]


class ActionsExplorer(Explorer):
    """Left and right actions on SE(2): sliders for ``g`` and ``h``, frames ``g, h, hg, gh``.

    The figure draws four labelled frames with the book's body outline: ``g`` (the body),
    ``h`` (the acting element), ``hg = L_h g`` (paper eqs. (12)-(14)) and ``gh = R_h g``
    (paper eqs. (15)-(17)). ``model()`` returns the four poses as ``SE2``.

    Example:
        >>> ex = ActionsExplorer()
        >>> ex.set(theta=0.0, beta=np.pi / 2, u=1.0, v=0.0)["beta"] == np.pi / 2
        True
        >>> np.round(ex.model()["hg"].xy_theta(), 6)   # R(pi/2) (1.5, 0.5) + (1, 0)
        array([0.5     , 1.5     , 1.570796])
        >>> np.round(ex.model()["gh"].xy_theta(), 6)   # (1.5, 0.5) + R(0) (1, 0)
        array([2.5     , 0.5     , 1.570796])
    """

    PARAMETERS = {
        "x": ("g: x", -3.0, 3.0, 0.05, 1.5),
        "y": ("g: y", -3.0, 3.0, 0.05, 0.5),
        "theta": ("g: θ (rad)", -np.pi, np.pi, 0.01, np.pi / 6),
        "u": ("h: u", -3.0, 3.0, 0.05, 1.0),
        "v": ("h: v", -3.0, 3.0, 0.05, 0.5),
        "beta": ("h: β (rad)", -np.pi, np.pi, 0.01, np.pi / 3),
    }
    COLORS = {"g": OKABE_ITO["blue"], "h": OKABE_ITO["green"],
              "hg": OKABE_ITO["vermillion"], "gh": OKABE_ITO["purple"]}
    LIMITS = (-4.5, 4.5, -4.5, 4.5)

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([c["x"], c["y"], c["theta"]]), W.VBox([c["u"], c["v"], c["beta"]])])

    def model(self) -> dict:
        """The poses drawn: ``{"g": g, "h": h, "hg": h @ g, "gh": g @ h}``."""
        v = self.values
        g = SE2.from_xy_theta(v["x"], v["y"], v["theta"])
        h = SE2.from_xy_theta(v["u"], v["v"], v["beta"])
        return {"g": g, "h": h, "hg": h @ g, "gh": g @ h}

    def _build_figure(self):
        import matplotlib.pyplot as plt
        from matplotlib.patches import Polygon

        fig, ax = plt.subplots(figsize=(5.6, 5.6))
        plt.close(fig)  # displayed through the Output widget only
        new_axes(ax, limits=self.LIMITS, title="Left action $hg$ and right action $gh$")
        draw_frame(ax, SE2.identity(), label="$O$", color="0.5", length=0.6)
        self._artists = {}
        for name, col in self.COLORS.items():
            body = Polygon(BODY_OUTLINE, closed=True, facecolor=col, edgecolor=col, alpha=0.25, zorder=2)
            ax.add_patch(body)
            (x_axis,) = ax.plot([], [], color=col, lw=1.8, zorder=3)
            (y_axis,) = ax.plot([], [], color=col, lw=1.8, ls="--", zorder=3)
            (origin,) = ax.plot([], [], "o", color=col, ms=4, zorder=3)
            label = ax.text(0, 0, f"${name}$", color=col, ha="center", va="center", fontsize=12, zorder=4)
            self._artists[name] = dict(body=body, x_axis=x_axis, y_axis=y_axis, origin=origin, label=label)
        ax.plot([], [], color="0.3", lw=1.5, label="frame $x$ axis")
        ax.plot([], [], color="0.3", lw=1.5, ls="--", label="frame $y$ axis")
        ax.legend(loc="lower left", fontsize=8)
        self.axes = ax
        return fig

    def dynamic_artists(self) -> list:
        """The frames, bodies and labels (the limits stay): blitted."""
        return axes_content(self.axes)

    def _redraw(self):
        length = 0.6
        for name, g in self.model().items():
            a = self._artists[name]
            o = g @ np.zeros(2)
            ex = g @ np.array([length, 0.0])
            ey = g @ np.array([0.0, length])
            a["body"].set_xy(g @ BODY_OUTLINE)
            a["x_axis"].set_data([o[0], ex[0]], [o[1], ex[1]])
            a["y_axis"].set_data([o[0], ey[0]], [o[1], ey[1]])
            a["origin"].set_data([o[0]], [o[1]])
            a["label"].set_position(tuple(g @ np.array([-0.25, -0.3])))
