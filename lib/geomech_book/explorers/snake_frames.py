"""The explorer of the chapter "The three-link kinematic snake": shape and pose sliders."""

from __future__ import annotations

import numpy as np

from geomech_book.drawing import SnakeArtist
from geomech_book.plotting import draw_frame, new_axes
from geomech.se2 import SE2
from geomech.locomotion.snake import KinematicSnake
from geomech_book.explorers.base import Explorer, axes_content

__all__ = ["SnakeFramesExplorer"]


class SnakeFramesExplorer(Explorer):
    r"""The paper's three-link snake with every named frame and its wheel axle lines.

    Sliders: the joint angles ``alpha_1``, ``alpha_2`` (radians, ``|alpha_i| <= 2.6``: beyond
    ``pi`` the links would fold onto each other) and the body pose ``(x, y, theta)`` of
    ``g_2``. The figure draws the links, the wheels, the dotted axle lines and the frames
    ``h_i`` (front end), ``g_i`` (centre), ``f_i`` (rear end) of each link, computed by
    :meth:`~geomech.locomotion.snake.KinematicSnake.frames`. ``model()`` returns the frames and the axle lines.

    Example:
        >>> ex = SnakeFramesExplorer()
        >>> ex.set(alpha1=0.5, x=0.0, y=0.0, theta=0.0)["alpha1"]
        0.5
        >>> np.round(ex.model()["frames"]["h1"].xy_theta(), 6)   # (L/2 + L cos a1, L sin a1, a1), L = 1
        array([1.377583, 0.479426, 0.5     ])
    """

    PARAMETERS = {
        "alpha1": ("α₁ (rad)", -2.6, 2.6, 0.01, 0.6),
        "alpha2": ("α₂ (rad)", -2.6, 2.6, 0.01, -0.5),
        "x": ("body x", -1.0, 1.0, 0.05, 0.0),
        "y": ("body y", -1.0, 1.0, 0.05, 0.0),
        "theta": ("body θ (rad)", -np.pi, np.pi, 0.01, 0.0),
    }
    LIMITS = (-2.6, 2.6, -2.6, 2.6)

    def __init__(self, snake: KinematicSnake | None = None, **defaults):
        if snake is not None and not isinstance(snake, KinematicSnake):
            raise TypeError(f"SnakeFramesExplorer: argument 'snake' must be a KinematicSnake, got {type(snake).__name__}")
        self.snake = KinematicSnake.paper() if snake is None else snake
        if self.snake.n_joints != 2:
            raise ValueError("SnakeFramesExplorer: argument 'snake' must have three links (two joint sliders)")
        super().__init__(**defaults)

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([c["alpha1"], c["alpha2"]]), W.VBox([c["x"], c["y"], c["theta"]])])

    def model(self) -> dict:
        """``{"alpha", "g_body", "frames" (name -> SE2), "axle_points", "axle_directions"}``."""
        from geomech_book.demos import snake_geometry

        v = self.values
        alpha = np.array([v["alpha1"], v["alpha2"]])
        g = SE2.from_xy_theta(v["x"], v["y"], v["theta"])
        points, dirs = snake_geometry.axle_lines(self.snake, alpha, g)
        return {"alpha": alpha, "g_body": g, "frames": self.snake.frames(alpha, g),
                "axle_points": points, "axle_directions": dirs}

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.2, 6.2))
        plt.close(fig)  # displayed through the Output widget only
        new_axes(ax, limits=self.LIMITS, title="Frames $h_i$, $g_i$, $f_i$ and wheel axles")
        draw_frame(ax, SE2.identity(), label="$O$", color="0.5", length=0.5)
        self.artist = SnakeArtist(ax, self.snake)
        ax.plot([], [], color="0.3", lw=1.5, label="frame $x$ axis")
        ax.plot([], [], color="0.3", lw=1.5, ls="--", label="frame $y$ axis")
        ax.plot([], [], color="0.3", lw=1.1, ls=":", label="wheel axle line")
        ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
        self.axes = ax
        return fig

    def dynamic_artists(self) -> list:
        """The snake and its frames (the limits stay): blitted."""
        return axes_content(self.axes)

    def _redraw(self):
        m = self.model()
        self.artist.update(m["alpha"], m["g_body"])
