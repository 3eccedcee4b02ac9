"""The spatial-velocity explorer of the chapter "Spatial velocity and the adjoint"."""

from __future__ import annotations

import numpy as np

from geomech_book.figures.adjoint import DEFAULT_POSE, DEFAULT_TWIST, VelocityFieldPanel
from geomech.se2 import SE2
from geomech_book.explorers.base import Explorer, axes_content

__all__ = ["SpatialVelocityExplorer"]


class SpatialVelocityExplorer(Explorer):
    r"""A rigid body's velocity field, its spatial velocity and its instantaneous centre.

    Sliders set the pose ``g = (x, y, theta)`` and the body velocity
    ``xi_b = (xi_x, xi_y, xi_theta)`` (slider keys ``vx``, ``vy``, ``omega``). The figure (a
    :class:`geomech_book.figures.adjoint.VelocityFieldPanel`) draws the body, the velocity field of
    its points on a grid (:func:`geomech.velocities.velocity_field`), the imaginary body
    point at the world origin with its velocity, which is the linear part of
    ``xi_s = Ad_g xi_b`` (paper eqs. (87), (94)), the velocity of the body frame's origin, and
    the instantaneous centre of rotation (:func:`geomech.velocities.instantaneous_centre`;
    none when ``xi_theta = 0``). ``model()`` returns the data drawn.

    Example:
        >>> ex = SpatialVelocityExplorer()
        >>> ex.set(omega=0.0)
        {'omega': 0.0}
        >>> ex.model()["centre"] is None                   # a translation has no centre
        True
    """

    PARAMETERS = {
        "x": ("g: x", -2.5, 2.5, 0.05, DEFAULT_POSE[0]),
        "y": ("g: y", -2.5, 2.5, 0.05, DEFAULT_POSE[1]),
        "theta": ("g: θ (rad)", -np.pi, np.pi, 0.01, DEFAULT_POSE[2]),
        "vx": ("ξᵇ_x", -2.0, 2.0, 0.05, DEFAULT_TWIST[0]),
        "vy": ("ξᵇ_y", -2.0, 2.0, 0.05, DEFAULT_TWIST[1]),
        "omega": ("ξᵇ_θ (rad/s)", -1.5, 1.5, 0.01, DEFAULT_TWIST[2]),
    }

    def _layout_controls(self, W):
        c = self.controls
        return W.HBox([W.VBox([c["x"], c["y"], c["theta"]]), W.VBox([c["vx"], c["vy"], c["omega"]])])

    def pose_and_twist(self) -> tuple:
        """The current ``(g, xi_b)`` as an ``SE2`` and an array of shape ``(3,)``."""
        v = self.values
        return SE2.from_xy_theta(v["x"], v["y"], v["theta"]), np.array([v["vx"], v["vy"], v["omega"]])

    def model(self) -> dict:
        """The quantities drawn, computed by the library (see ``VelocityFieldPanel.compute``)."""
        return self.panel.compute(*self.pose_and_twist())

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(5.6, 5.6))
        plt.close(fig)  # displayed through the Output widget only
        # no legend: it costs about a third of each redraw; the chapter's prose gives the key
        self.panel = VelocityFieldPanel(ax, legend=False)
        ax.set_title(r"Spatial velocity $\xi^s = \mathrm{Ad}_g \xi^b$: the velocity of the body point at $O$",
                     fontsize=9.5)
        fig.tight_layout()
        self.axes = ax
        return fig

    def dynamic_artists(self) -> list:
        """The field, the body and its velocities (the limits stay): blitted."""
        return axes_content(self.axes)

    def _redraw(self):
        self.panel.update(*self.pose_and_twist())
