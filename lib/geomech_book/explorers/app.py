"""The standalone snake explorer served by ``make app`` (Voila), built on the chapters' explorer.

:class:`SnakeApp` extends :class:`~geomech_book.explorers.snake_gaits.SnakeGaitExplorer` (chapter
"Connection vector fields and gaits") with a choice of gait family: the paper's gait
(eq. (121), with its amplitude, phase and phase reading) or an ellipse drawn in shape space
by its centre, semi-axes and tilt; and with a time slider (and a play button) that moves
the snake along its simulated cycle, so the reader sees it crawl. Everything it shows is
computed by the same library functions as the chapters.
"""

from __future__ import annotations

import numpy as np

from geomech.locomotion.gaits import EllipseGait
from geomech_book.explorers.snake_gaits import SnakeGaitExplorer

__all__ = ["SnakeApp"]


class SnakeApp(SnakeGaitExplorer):
    r"""Choose or draw a gait; see the connection field, the net displacement, the crawl.

    Controls (beyond :class:`~geomech_book.explorers.snake_gaits.SnakeGaitExplorer`'s amplitude,
    phase, phase reading and field component):

    * ``family``: ``"paper"`` (paper eq. (121)) or ``"ellipse"``;
    * ``c1``, ``c2`` (deg): the ellipse's centre in shape space; ``a``, ``b`` (deg): its
      semi-axes; ``tilt`` (deg): the angle of its first axis (period ``2 pi`` s, run
      counter-clockwise);
    * ``time`` (% of the cycle): where along the simulated cycle the snake is drawn; the
      play button advances it.

    ``model()`` adds ``family`` and ``time_index`` (the trajectory sample drawn) to the
    parent's quantities.

    Example:
        >>> app = SnakeApp(family="ellipse", c1=30.0, c2=-30.0, a=15.0, b=10.0, tilt=0.0)
        >>> m = app.model()
        >>> m["family"], m["error"] is None
        ('ellipse', True)
        >>> bool(np.allclose(np.degrees(m["gait"].alpha(0.0)), [45.0, -30.0]))
        True
    """

    PARAMETERS = {
        **SnakeGaitExplorer.PARAMETERS,
        "c1": ("centre α1 (deg)", -60.0, 60.0, 1.0, 30.0),
        "c2": ("centre α2 (deg)", -60.0, 60.0, 1.0, -30.0),
        "a": ("semi-axis a (deg)", 1.0, 45.0, 1.0, 20.0),
        "b": ("semi-axis b (deg)", 1.0, 45.0, 1.0, 12.0),
        "tilt": ("tilt (deg)", -90.0, 90.0, 1.0, 45.0),
        "time": ("time (% of cycle)", 0.0, 100.0, 1.0, 100.0),
    }
    CHOICES = {
        "family": ("gait", (("the paper's gait (eq. 121)", "paper"), ("an ellipse in shape space", "ellipse")),
                   "paper"),
        **SnakeGaitExplorer.CHOICES,
    }

    def _layout_controls(self, W):
        c, d = self.controls, self.choices
        self.play = W.Play(value=int(c["time"].value), min=0, max=100, step=2, interval=300,
                           description="play the cycle")
        W.jslink((self.play, "value"), (c["time"], "value"))
        paper = W.VBox([W.HTML("<b>The paper's gait</b>"), c["amplitude"], c["phase"], d["reading"]])
        ellipse = W.VBox([W.HTML("<b>An ellipse</b>"), c["c1"], c["c2"], c["a"], c["b"], c["tilt"]])
        view = W.VBox([W.HTML("<b>View</b>"), d["family"], d["component"], c["time"], self.play])
        return W.HBox([view, paper, ellipse])

    def gait(self):
        """The current gait: the paper's (eq. (121)) or the ellipse of the sliders."""
        if self.choice_values["family"] == "paper":
            return super().gait()
        v = self.values
        return EllipseGait(center=np.radians([v["c1"], v["c2"]]), semi_axes=np.radians([v["a"], v["b"]]),
                           tilt=np.radians(v["tilt"]), period=2 * np.pi)

    def _simulation_key(self) -> tuple:
        v, ch = self.values, self.choice_values
        names = ("amplitude", "phase") if ch["family"] == "paper" else ("c1", "c2", "a", "b", "tilt")
        return (ch["family"], ch["reading"]) + tuple(round(v[n], 9) for n in names)

    def model(self) -> dict:
        out = super().model()
        out["family"] = self.choice_values["family"]
        tr = out["trajectory"]
        out["time_index"] = None if tr is None else int(round(self.values["time"] / 100.0 * (len(tr) - 1)))
        return out

    #: The simulation key of the motion drawn last (see :meth:`dynamic_artists`).
    _drawn_motion = None

    def dynamic_artists(self) -> list:
        """While the motion stays (the time slider, the play button), only the snake and its title.

        When the gait changes, the gait on the field and the whole motion panel, as in
        :class:`~geomech_book.explorers.snake_gaits.SnakeGaitExplorer`.
        """
        if self._motion_moved:
            return super().dynamic_artists()
        return [*self.snake_end.artists(), self.axes[1].title]

    def static_key(self):
        """The field component, and the motion drawn while only the time moves."""
        return (super().static_key(), None if self._motion_moved else self._drawn_motion)

    def _redraw(self):
        key = self._simulation_key()
        self._motion_moved, self._drawn_motion = key != self._drawn_motion, key
        super()._redraw()
        m = self.model()
        tr, k = m["trajectory"], m["time_index"]
        if tr is not None:
            self.snake_end.update(tr.alpha[k], tr.g[k])
            self.axes[1].set_title(f"the snake at t = {tr.t[k]:.2f} s of its cycle (grey: t = 0)", fontsize=10)
