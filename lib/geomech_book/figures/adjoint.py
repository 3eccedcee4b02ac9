r"""Figures of the chapter "Spatial velocity and the adjoint" (paper Section 2.10).

* :class:`VelocityFieldPanel`: one axes showing a rigid body at ``g`` moving with body velocity
  ``xi_b``: the velocity field of its points on a grid, the body point passing through the
  world origin with its velocity (the linear part of ``xi_s = Ad_g xi_b``), the velocity of
  the body frame's origin, and the instantaneous centre of rotation. Its artists are updated
  in place, so the same panel serves the static figure, the explorer widget
  (:class:`geomech_book.explorers.adjoint.SpatialVelocityExplorer`) and the animation.
* :func:`velocity_field_figure`: the static figure.
* :func:`spatial_velocity_sweep`: an animation sweeping the pose with ``xi_b`` fixed, next to
  the components of ``xi_s`` along the sweep.

Every number drawn is computed by :mod:`geomech.velocities` and ``SE2.adjoint``.
Arrows are drawn to scale: an arrow is the displacement its velocity produces in
``arrow_seconds`` seconds.
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array
from geomech_book.plotting import pyplot, BODY_OUTLINE, OKABE_ITO, new_axes
from geomech.velocities import instantaneous_centre, velocity_field
from geomech_book.plotting import grid
from geomech.se2 import SE2

__all__ = [
    "VelocityFieldPanel",
    "velocity_field_figure",
    "spatial_velocity_sweep",
    "DEFAULT_POSE",
    "DEFAULT_TWIST",
]

#: The default pose ``(x, y, theta)`` of the chapter's figures and explorer.
DEFAULT_POSE = (-1.8, 0.2, -np.pi / 6)
#: The default body velocity ``(xi_x, xi_y, xi_theta)``.
DEFAULT_TWIST = (1.0, 0.0, 0.6)

#: The body outline drawn by the panel: the book's outline, 1.5 times larger.
OUTLINE = 1.5 * BODY_OUTLINE

COLORS = {
    "body": OKABE_ITO["blue"],
    "origin": OKABE_ITO["vermillion"],
    "centre": OKABE_ITO["green"],
    "body_velocity": OKABE_ITO["purple"],
    "extension": "0.45",
}



def _single_pose(g, name: str, where: str) -> SE2:
    if not isinstance(g, SE2) or g.batch_shape:
        raise TypeError(f"{where}: argument {name!r} must be a single SE2 element")
    return g


def _single_twist(xi, where: str) -> np.ndarray:
    xi = as_array(xi, "xi_b", (3,), where=where)
    if xi.ndim != 1:
        raise ValueError(f"{where}: argument 'xi_b' must have shape (3,), got {xi.shape}")
    return xi


def _field_cmap():
    """``cividis`` without its lightest fifth, so that fast (yellow) arrows stay visible on white."""
    from matplotlib import colormaps
    from matplotlib.colors import ListedColormap

    return ListedColormap(colormaps["cividis"](np.linspace(0.0, 0.8, 256)), name="cividis_dark")


class VelocityFieldPanel:
    """The velocity field of a moving rigid body, drawn on one axes and updated in place.

    Args:
        ax: matplotlib axes (world coordinates).
        extent: ``(xmin, xmax, ymin, ymax)`` of the grid of field points and of the axes.
        n: grid points per side.
        arrow_seconds: an arrow shows ``velocity * arrow_seconds``.
        vmax: speed mapped to the top of the colour map (``cividis``).
        legend: draw a legend.

    Attributes:
        points: the grid, shape ``(n * n, 2)``.
        artists: dict of the matplotlib artists: ``"field"`` (Quiver), ``"body"`` (Polygon),
            ``"x_axis"``, ``"y_axis"``, ``"frame_origin"``, ``"extension"``,
            ``"centre"``, ``"centre_circle"`` (Line2D), ``"origin_arrow"``,
            ``"body_arrow"`` (Quiver, one arrow each), ``"world_origin"`` (Line2D) and
            ``"text"`` (Text).
        data: what :meth:`update` last drew (see there).
    """

    def __init__(self, ax, extent=(-3.0, 3.0, -3.0, 3.0), n: int = 13, arrow_seconds: float = 0.3,
                 vmax: float = 3.0, legend: bool = True):
        self.ax = ax
        self.extent = tuple(float(e) for e in extent)
        self.points = grid(self.extent, n)
        self.arrow_seconds = float(as_array(arrow_seconds, "arrow_seconds", where="VelocityFieldPanel"))
        if self.arrow_seconds <= 0:
            raise ValueError("VelocityFieldPanel: argument 'arrow_seconds' must be > 0")
        pad = 0.3
        ext = self.extent
        new_axes(ax, limits=(ext[0] - pad, ext[1] + pad, ext[2] - pad, ext[3] + pad))
        scale = 1.0 / self.arrow_seconds
        q = dict(angles="xy", scale_units="xy", scale=scale)
        zeros = np.zeros(len(self.points))
        a = {}
        a["field"] = ax.quiver(self.points[:, 0], self.points[:, 1], zeros, zeros, zeros,
                               cmap=_field_cmap(), width=0.004, zorder=1, **q)
        a["field"].set_clim(0.0, float(vmax))
        from matplotlib.patches import Polygon

        col = COLORS["body"]
        a["body"] = Polygon(OUTLINE, closed=True, facecolor=col, edgecolor=col, alpha=0.3, zorder=3)
        ax.add_patch(a["body"])
        (a["x_axis"],) = ax.plot([], [], color=col, lw=1.8, zorder=4)
        (a["y_axis"],) = ax.plot([], [], color=col, lw=1.8, ls="--", zorder=4)
        (a["frame_origin"],) = ax.plot([], [], "o", color=col, ms=5, zorder=5)
        (a["extension"],) = ax.plot([], [], color=COLORS["extension"], lw=1.0, ls=(0, (4, 3)), zorder=2,
                                    label="rigid extension of the body to $O$")
        (a["world_origin"],) = ax.plot([0.0], [0.0], "o", color=COLORS["origin"], ms=7, zorder=6,
                                       label="body point at the world origin $O$")
        a["origin_arrow"] = ax.quiver([0.0], [0.0], [0.0], [0.0], color=COLORS["origin"], width=0.012,
                                      zorder=6, label=r"its velocity $(\xi^s_1, \xi^s_2)$", **q)
        a["body_arrow"] = ax.quiver([0.0], [0.0], [0.0], [0.0], color=COLORS["body_velocity"], width=0.012, zorder=6,
                                    label=r"velocity of the body origin, $R(\theta)(\xi^b_1, \xi^b_2)$", **q)
        (a["centre_circle"],) = ax.plot([], [], color=COLORS["centre"], lw=1.0, ls=":", zorder=2)
        (a["centre"],) = ax.plot([], [], "X", color=COLORS["centre"], ms=10, mec="white", zorder=7,
                                 label="instantaneous centre $c$")
        # below the axes, so that it never hides the field or the centre
        a["text"] = ax.annotate("", xy=(0.5, 0.0), xycoords="axes fraction", xytext=(0, -38),
                                textcoords="offset points", ha="center", va="top", fontsize=8.5,
                            family="monospace", zorder=8,
                            bbox=dict(boxstyle="round", facecolor="white", alpha=0.85, edgecolor="0.7"))
        if legend:
            ax.legend(loc="lower right", fontsize=7.5, framealpha=0.9)
        self.artists = a
        self.data: dict = {}

    def compute(self, g: SE2, xi_b) -> dict:
        """The model of the panel at ``(g, xi_b)``, computed by the library.

        Returns:
            dict with ``"g"``, ``"xi_b"``, ``"xi_s" = Ad_g xi_b``, ``"points"`` (the grid),
            ``"velocities"`` (the field on the grid, world axes), ``"origin_velocity"``
            (``v(0)``), ``"body_origin_velocity"`` (``v(o)``) and ``"centre"`` (or None).
        """
        g = _single_pose(g, "g", "VelocityFieldPanel")
        xi_b = _single_twist(xi_b, "VelocityFieldPanel")
        o = g.translation()
        special = np.array([[0.0, 0.0], o])
        field = velocity_field(g, xi_b, np.concatenate([self.points, special]))
        return {
            "g": g,
            "xi_b": xi_b,
            "xi_s": g.adjoint() @ xi_b,
            "points": self.points,
            "velocities": field[:-2],
            "origin_velocity": field[-2],
            "body_origin_velocity": field[-1],
            "centre": instantaneous_centre(g, xi_b),
        }

    def update(self, g: SE2, xi_b) -> dict:
        """Redraw for the pose ``g`` and body velocity ``xi_b``; returns :meth:`compute`'s dict."""
        d = self.compute(g, xi_b)
        a = self.artists
        g = d["g"]
        V = d["velocities"]
        a["field"].set_UVC(V[:, 0], V[:, 1], np.hypot(V[:, 0], V[:, 1]))
        a["body"].set_xy(g @ OUTLINE)
        o = g.translation()
        ex, ey = g @ np.array([0.7, 0.0]), g @ np.array([0.0, 0.7])
        a["x_axis"].set_data([o[0], ex[0]], [o[1], ex[1]])
        a["y_axis"].set_data([o[0], ey[0]], [o[1], ey[1]])
        a["frame_origin"].set_data([o[0]], [o[1]])
        a["extension"].set_data([o[0], 0.0], [o[1], 0.0])
        vo, vb = d["origin_velocity"], d["body_origin_velocity"]
        a["origin_arrow"].set_UVC([vo[0]], [vo[1]])
        a["body_arrow"].set_offsets([o])
        a["body_arrow"].set_UVC([vb[0]], [vb[1]])
        c = d["centre"]
        if c is None:
            a["centre"].set_data([], [])
            a["centre_circle"].set_data([], [])
            centre_text = "c: none (xi_theta = 0)"
        else:
            a["centre"].set_data([c[0]], [c[1]])
            r = float(np.hypot(*c))
            s = np.linspace(0.0, 2.0 * np.pi, 121)
            a["centre_circle"].set_data(c[0] + r * np.cos(s), c[1] + r * np.sin(s))
            centre_text = f"c = ({c[0]:+.2f}, {c[1]:+.2f})"
        xb, xs = d["xi_b"], d["xi_s"]
        a["text"].set_text(
            f"xi_b = ({xb[0]:+.2f}, {xb[1]:+.2f}, {xb[2]:+.2f})   {centre_text}\n"
            f"xi_s = Ad_g xi_b = ({xs[0]:+.2f}, {xs[1]:+.2f}, {xs[2]:+.2f})"
        )
        self.data = d
        return d


def velocity_field_figure(g: SE2 | None = None, xi_b=None, extent=(-3.0, 3.0, -3.0, 3.0), n: int = 13,
                          arrow_seconds: float = 0.3):
    r"""The velocity field of a moving rigid body, its spatial velocity and its instantaneous centre.

    The body at ``g`` moves with body velocity ``xi_b``. Drawn to scale: the field
    ``v(p) = xi_theta J (p - o) + R(theta) (xi_x, xi_y)`` on a grid (colour = speed); the
    (imaginary) body point at the world origin and its velocity, the linear part of
    ``xi_s = Ad_g xi_b`` (paper eqs. (87), (94)); the velocity of the body frame's origin; and
    the instantaneous centre ``c`` with the circle about it through the world origin.

    Args:
        g: the pose (default ``DEFAULT_POSE``).
        xi_b: the body velocity (default ``DEFAULT_TWIST``).
        extent: ``(xmin, xmax, ymin, ymax)`` of the grid.
        n: grid points per side.
        arrow_seconds: arrows show ``velocity * arrow_seconds``.

    Returns:
        the matplotlib ``Figure``; ``fig.field`` holds the computed data (see
        :meth:`VelocityFieldPanel.compute`) and ``fig.panel`` the panel.
    """
    g = SE2.from_xy_theta(*DEFAULT_POSE) if g is None else _single_pose(g, "g", "velocity_field_figure")
    xi_b = np.array(DEFAULT_TWIST) if xi_b is None else _single_twist(xi_b, "velocity_field_figure")
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    panel = VelocityFieldPanel(ax, extent=extent, n=n, arrow_seconds=arrow_seconds)
    data = panel.update(g, xi_b)
    cb = fig.colorbar(panel.artists["field"], ax=ax, shrink=0.8, pad=0.02)
    cb.set_label("speed of the body point")
    ax.set_title("Velocity field of a rigid body: $v(p) = \\xi_\\theta J(p - c)$", fontsize=10)
    fig.tight_layout()
    plt.close(fig)
    fig.field = data
    fig.panel = panel
    return fig


def spatial_velocity_sweep(xi_b=None, frames: int = 16, radii=(2.0, 1.5), dpi: int = 75):
    r"""An animation: the pose sweeps an ellipse while the body velocity ``xi_b`` stays fixed.

    Frame ``k`` puts the body at ``g_k = (a cos s_k, b sin s_k, s_k)``, ``s_k = 2 pi k / frames``
    (``(a, b) = radii``). The left panel is a :class:`VelocityFieldPanel`; the right panel plots
    the three components of ``xi_s = Ad_{g_k} xi_b`` along the sweep, with a cursor at the
    current frame: the body velocity never changes, the spatial velocity does (only its
    turning rate ``xi_s[2] = xi_b[2]`` (``xi_theta``) stays fixed).

    Args:
        xi_b: the fixed body velocity (default ``DEFAULT_TWIST``).
        frames: number of frames.
        radii: semi-axes ``(a, b)`` of the ellipse of positions.
        dpi: resolution of the frames.

    Returns:
        a ``matplotlib.animation.FuncAnimation``; its attributes ``poses`` (``SE2`` of batch
        ``(frames,)``), ``spatial_velocities`` (shape ``(frames, 3)``) and ``sweep`` (the
        parameters ``s_k``) hold the computed data, and ``panel`` the left panel.
    """
    from matplotlib import animation

    xi_b = np.array(DEFAULT_TWIST) if xi_b is None else _single_twist(xi_b, "spatial_velocity_sweep")
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 2:
        raise ValueError(f"spatial_velocity_sweep: argument 'frames' must be an integer >= 2, got {frames!r}")
    a_, b_ = (float(r) for r in as_array(radii, "radii", (2,), where="spatial_velocity_sweep"))
    s = np.linspace(0.0, 2.0 * np.pi, frames, endpoint=False)
    poses = SE2.from_xy_theta(a_ * np.cos(s), b_ * np.sin(s), s)
    xi_s = np.einsum("kij,j->ki", poses.adjoint(), xi_b)
    plt = pyplot()
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(8.6, 4.2), dpi=dpi, gridspec_kw={"width_ratios": [1.1, 1]})
    plt.close(fig)
    panel = VelocityFieldPanel(ax, n=11, legend=False)  # a coarser grid keeps the frames small
    ax.set_title(r"$\xi^b$ fixed, pose swept", fontsize=10)
    names = (r"$\xi^s_x$", r"$\xi^s_y$", r"$\xi^s_\theta = \xi^b_\theta$")
    colors = (OKABE_ITO["vermillion"], OKABE_ITO["sky"], OKABE_ITO["black"])
    for i in range(3):
        ax2.plot(np.degrees(s), xi_s[:, i], color=colors[i], lw=1.6, label=names[i])
    for i, ls in zip(range(3), ("-", "--", ":")):
        ax2.axhline(xi_b[i], color="0.6", lw=0.8, ls=ls)
    ax2.plot([], [], color="0.6", lw=0.8, label=r"$\xi^b$ components (fixed)")
    cursor = ax2.axvline(0.0, color="0.3", lw=1)
    markers = ax2.scatter(np.zeros(3), xi_s[0], c=colors, zorder=5)
    ax2.set_xlabel(r"sweep parameter $s$ (deg): $g = (a\cos s,\ b\sin s,\ s)$")
    ax2.set_ylabel("velocity component")
    ax2.set_title(r"$\xi^s = \mathrm{Ad}_g\, \xi^b$ along the sweep", fontsize=10)
    ax2.grid(True, lw=0.4, alpha=0.5)
    ax2.legend(loc="lower left", fontsize=8)
    panel.update(poses[0], xi_b)  # fill the text under the panel before laying out
    fig.tight_layout()
    fig.set_layout_engine(None)  # laid out once: saving a frame need not draw it once more to lay it out

    def draw(k):
        panel.update(poses[k], xi_b)
        deg = np.degrees(s[k])
        cursor.set_xdata([deg, deg])
        markers.set_offsets(np.column_stack([np.full(3, deg), xi_s[k]]))
        return ()

    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=200)
    anim.poses = poses
    anim.spatial_velocities = xi_s
    anim.sweep = s
    anim.panel = panel
    return anim
