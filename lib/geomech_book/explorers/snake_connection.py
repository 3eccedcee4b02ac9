"""The explorer of the chapter "Local velocities and the local connection"."""

from __future__ import annotations

import textwrap

import numpy as np

from geomech.validation import require_instance

from geomech_book.drawing import SnakeArtist
from geomech_book.plotting import OKABE_ITO, new_axes
from geomech.locomotion.snake import KinematicSnake
from geomech_book.explorers.base import Explorer, axes_content

__all__ = ["SnakeVelocityExplorer", "NEAR_SINGULAR"]

#: ``|D| <`` this (the paper's D of eq. (120)) counts as near the singular set.
NEAR_SINGULAR = 0.1
#: ``|D| <=`` this counts as on the singular set (the connection is not defined there).
ON_SINGULAR = 1e-9


def _mathtext(text: str) -> str:
    """The plain-text message with its symbols as matplotlib mathtext (combining dots render badly)."""
    for a, b in (("α̇₁", r"$\dot\alpha_1$"), ("α̇₂", r"$\dot\alpha_2$"), ("α₁", r"$\alpha_1$"),
                 ("α₂", r"$\alpha_2$"), ("ξ", r"$\xi$")):
        text = text.replace(a, b)
    return text


class SnakeVelocityExplorer(Explorer):
    r"""Shape and shape-velocity sliders; the body velocity ``xi = A(alpha) alpha_dot`` and the wheel velocities.

    The body frame ``g_2`` is held at the origin. For the shape ``alpha`` and the joint rates
    ``alpha_dot`` of the sliders the explorer computes the body velocity
    ``xi = A(alpha) alpha_dot`` (paper eq. (119), :meth:`~geomech.locomotion.snake.KinematicSnake.body_velocity`)
    and, from the Jacobians (eqs. (108)-(117)), the velocity of every wheel: an arrow (drawn
    as the displacement in ``ARROW_TIME`` seconds) that lies along its link, because the
    constraints (118) forbid lateral slip. The crosses are the pairwise meeting points of the
    axle lines; they merge as the shape approaches the singular set ``alpha_1 = alpha_2``.

    Near the singular set (``|D| < NEAR_SINGULAR``) a warning line appears under the sliders
    (``warning``) and in the figure; on it, the body velocity is not determined by
    ``(alpha, alpha_dot)`` and no arrows are drawn.

    ``model()`` returns ``alpha``, ``alpha_dot``, ``D`` (the paper's), ``singular``, ``xi``,
    ``wheel_points``, ``wheel_velocities`` (world), ``lateral`` (the wheels' lateral speeds)
    and ``intersections``.
    """

    PARAMETERS = {
        "alpha1": ("α₁ (rad)", -2.5, 2.5, 0.01, 0.6),
        "alpha2": ("α₂ (rad)", -2.5, 2.5, 0.01, -0.4),
        "alpha1_dot": ("α̇₁ (rad/s)", -1.0, 1.0, 0.01, 0.5),
        "alpha2_dot": ("α̇₂ (rad/s)", -1.0, 1.0, 0.01, 0.3),
    }
    LIMITS = (-2.6, 2.6, -2.6, 2.6)
    #: The wheel velocity arrows are drawn as the displacement in this many seconds.
    ARROW_TIME = 2.0

    def __init__(self, snake: KinematicSnake | None = None, **defaults):
        if snake is not None:
            require_instance(snake, KinematicSnake, "snake", where="SnakeVelocityExplorer")
        self.snake = KinematicSnake.paper() if snake is None else snake
        if self.snake.n_joints != 2 or not self.snake.has_connection:
            raise ValueError("SnakeVelocityExplorer: argument 'snake' must have three links and three wheels")
        super().__init__(**defaults)

    def _layout_controls(self, W):
        c = self.controls
        return W.VBox([W.HBox([W.VBox([c["alpha1"], c["alpha2"]]), W.VBox([c["alpha1_dot"], c["alpha2_dot"]])]),
                       self.warning])

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see the class docstring)."""
        from geomech_book.demos import snake_geometry

        v = self.values
        alpha = np.array([v["alpha1"], v["alpha2"]])
        alpha_dot = np.array([v["alpha1_dot"], v["alpha2_dot"]])
        half = 0.5 * float(np.mean(self.snake.link_lengths))
        D = float(self.snake.constraint_determinant(alpha)) / half
        singular = abs(D) <= ON_SINGULAR
        out = {"alpha": alpha, "alpha_dot": alpha_dot, "D": D, "singular": singular,
               "intersections": snake_geometry.axle_intersections(self.snake, alpha)}
        if singular:
            nan = np.full((3, 2), np.nan)
            out.update(xi=np.full(3, np.nan), wheel_points=snake_geometry.axle_lines(self.snake, alpha)[0],
                       wheel_velocities=nan, lateral=np.full(3, np.nan))
        else:
            xi = self.snake.body_velocity(alpha, alpha_dot)
            wv = snake_geometry.wheel_velocities(self.snake, alpha, xi, alpha_dot)
            out.update(xi=xi, wheel_points=wv["points"], wheel_velocities=wv["world"], lateral=wv["lateral"])
        return out

    def message(self, m: dict | None = None) -> str:
        """The warning for the current shape ("" when it is far from the singular set)."""
        m = self.model() if m is None else m
        if m["singular"]:
            return ("on the singular set α₁ = α₂: the three axle lines meet in one point and the constraints do "
                    "not determine ξ (infinite unless α̇₁ + α̇₂ = 0)")
        if abs(m["D"]) < NEAR_SINGULAR:
            return (f"near the singular set α₁ = α₂ (D = {m['D']:.3f}): the axle lines almost meet in one point "
                    "and ξ is large unless α̇₁ + α̇₂ ≈ 0")
        return ""

    def _build_figure(self):
        import ipywidgets as W
        import matplotlib.pyplot as plt

        self.warning = W.HTML(value="")
        fig, ax = plt.subplots(figsize=(6.2, 6.2))
        plt.close(fig)  # displayed through the Output widget only
        new_axes(ax, limits=self.LIMITS, title=r"Body velocity $\xi = \mathbb{A}(\alpha)\dot\alpha$ and wheel velocities")
        self.artist = SnakeArtist(ax, self.snake, frames=("g",), labels=False)
        self.quiver = ax.quiver(np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), angles="xy", scale_units="xy",
                                scale=1, color=OKABE_ITO["vermillion"], width=0.007, zorder=6,
                                label=f"wheel velocity (× {self.ARROW_TIME:g} s)")
        (self.meeting,) = ax.plot([], [], "x", color="black", ms=7, mew=1.8, zorder=5,
                                  label="pairwise meeting points of the axles")
        self.readout = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", ha="left", fontsize=9,
                               family="monospace", bbox=dict(facecolor="white", alpha=0.85, edgecolor="0.7"))
        self.alert = ax.text(0.5, 0.03, "", transform=ax.transAxes, va="bottom", ha="center", fontsize=9,
                             color=OKABE_ITO["vermillion"],
                             bbox=dict(facecolor="white", alpha=0.9, edgecolor="none"))
        ax.plot([], [], color="0.3", lw=1.1, ls=":", label="wheel axle line")
        ax.legend(loc="upper right", fontsize=7.5, framealpha=0.9)
        self.axes = ax
        return fig

    #: The shape drawn last (see :meth:`dynamic_artists`).
    _drawn_shape = None

    def dynamic_artists(self) -> list:
        """The snake, the wheel velocities and the readouts (the limits stay): blitted.

        While the shape stays (only the joint speeds move), only the wheel velocities and the
        readouts are redrawn.
        """
        if self._shape_moved:
            return axes_content(self.axes)
        return [self.quiver, self.readout, self.alert]

    def static_key(self):
        """The shape drawn, while only the joint speeds move."""
        return None if self._shape_moved else self._drawn_shape

    def _redraw(self):
        m = self.model()
        shape = tuple(m["alpha"])
        self._shape_moved, self._drawn_shape = shape != self._drawn_shape, shape
        self.artist.update(m["alpha"])
        vel = np.nan_to_num(m["wheel_velocities"]) * self.ARROW_TIME
        self.quiver.set_offsets(m["wheel_points"])
        self.quiver.set_UVC(vel[:, 0], vel[:, 1])
        pts = np.array([p for p in m["intersections"].values()])
        self.meeting.set_data(pts[:, 0], pts[:, 1])
        if m["singular"]:
            text = f"D  = {m['D']:+.3f}\nξ  undetermined"
        else:
            xi = m["xi"] + 0.0  # no "-0.000"
            lat = float(np.max(np.abs(m["lateral"])))
            lat_text = "0 (< 1e-12)" if lat < 1e-12 else f"{lat:.1e}"
            text = (f"D  = {m['D']:+.3f}\nξx = {xi[0]:+.3f}\nξy = {xi[1]:+.3f}\nξθ = {xi[2]:+.3f}\n"
                    f"lateral wheel speeds: {lat_text}")
        self.readout.set_text(text)
        msg = self.message(m)
        self.alert.set_text(_mathtext("\n".join(textwrap.wrap("⚠ " + msg, 58))) if msg else "")
        self.warning.value = (f"<span style='color:#D55E00'>⚠ {msg}</span>" if msg else "")
