r"""Figures of the chapter "Lifted actions" (paper Sections 2.7, 2.9 and 2.10).

* :func:`lifted_velocities_figure`: one moving body transported by ``L_h`` and by ``R_h``,
  side by side, with the velocity fields of the rigid motions before and after;
* :func:`equivalent_velocities_figure`: the body brought to the origin by ``L_{g^-1}`` and by
  ``R_{g^-1}``, with its two "equivalent" velocities there, ``xi_b`` and ``xi_s`` (paper
  eqs. (65)-(66), (80)-(81));
* :func:`beta_sweep_animation`: a scrubber sweeping the angle ``beta`` of ``h``.

Each returns a matplotlib object with the computed data attached (``fig.data``,
``anim.sweep``), which ``tests/test_figures_lifted.py`` compares with the model. Velocities
are drawn as arrows of length ``velocity * 1 s`` (the linear velocity of a frame's origin,
in world axes) and arcs of angle ``theta_dot * 1 s`` about the origin (the angular velocity;
counter-clockwise for ``theta_dot > 0``).
"""

from __future__ import annotations

import numpy as np

from geomech.velocities import body_velocity, spatial_velocity
from geomech.velocities import transport
from geomech_book.demos.lifted import velocities_before_after
from geomech_book.plotting import (
    pyplot,
    BODY_OUTLINE,
    OKABE_ITO,
    draw_body,
    draw_frame,
    draw_pose,
    new_axes,
)
from geomech.velocities import instantaneous_centre, velocity_field
from geomech_book.plotting import grid
from geomech.se2 import SE2

__all__ = [
    "COLORS",
    "DEFAULT_G",
    "DEFAULT_G_DOT",
    "DEFAULT_H",
    "VelocityGlyph",
    "lifted_velocities_figure",
    "equivalent_velocities_figure",
    "beta_sweep_animation",
]

#: The colours used, with the body ``g`` blue, ``h g`` vermillion, ``g h`` purple, ``h`` green (as in the
#: chapter "SE(2) and its actions"), the fields grey.
COLORS = {
    "g": OKABE_ITO["blue"],
    "left": OKABE_ITO["vermillion"],
    "right": OKABE_ITO["purple"],
    "h": OKABE_ITO["green"],
    "field": "0.6",
}
#: The default pose ``g = (x, y, theta)`` of the moving body of the figures.
DEFAULT_G = (1.5, 0.5, np.pi / 6)
#: The default coordinate velocity ``g_dot = (x_dot, y_dot, theta_dot)`` of the moving body
#: (forward at about 1 while turning left at 0.5 rad/s).
DEFAULT_G_DOT = (0.85, 0.5, 0.5)
#: The default acting element ``h = (x, y, theta)`` of the figures.
DEFAULT_H = (1.0, 0.5, np.pi / 3)

_ARC_RADIUS = 0.55
_HEAD_LENGTH = 0.16
_HEAD_HALF_WIDTH = 0.07
_ARC_HEAD_LENGTH = 0.13



def _pose(value, name: str, where: str) -> SE2:
    if value is None:
        return None
    if isinstance(value, SE2):
        if value.batch_shape:
            raise ValueError(f"{where}: argument {name!r} must be a single SE2, got a batch")
        return value
    raise TypeError(f"{where}: argument {name!r} must be an SE2, got {type(value).__name__}")


def _head(tip: np.ndarray, direction: np.ndarray, length: float = _HEAD_LENGTH,
          half_width: float = _HEAD_HALF_WIDTH) -> np.ndarray:
    """Triangle of an arrow head with its tip at ``tip``, pointing along ``direction``."""
    d = direction / np.linalg.norm(direction)
    n = np.array([-d[1], d[0]])
    base = tip - length * d
    return np.array([tip, base + half_width * n, base - half_width * n])


class VelocityGlyph:
    """The drawing of one velocity ``g_dot`` at one pose, updated in place.

    A straight arrow from the frame's origin along ``(x_dot, y_dot)`` (times ``scale``) and an
    arc of radius ``arc_radius`` about the origin, starting on the frame's ``x`` axis, of
    angle ``theta_dot`` (times ``scale``, clipped to ``+-(2 pi - 0.4)``), ending in an arrow
    head. The artists are ``shaft``, ``head``, ``arc`` and ``arc_head``; ``tip`` is the tip of
    the straight arrow and ``arc_end`` that of the arc (``None`` if the arc is hidden).
    """

    def __init__(self, ax, color, lw: float = 2.2, scale: float = 1.0, zorder: int = 5,
                 ls: str = "-", arc_radius: float = _ARC_RADIUS):
        from matplotlib.patches import Polygon

        self.scale = float(scale)
        self.arc_radius = float(arc_radius)
        self.arc_end = None
        (self.shaft,) = ax.plot([], [], color=color, lw=lw, ls=ls, zorder=zorder,
                                solid_capstyle="butt")
        self.head = Polygon(np.zeros((3, 2)), closed=True, color=color, zorder=zorder)
        ax.add_patch(self.head)
        (self.arc,) = ax.plot([], [], color=color, lw=0.8 * lw, zorder=zorder)
        self.arc_head = Polygon(np.zeros((3, 2)), closed=True, color=color, zorder=zorder)
        ax.add_patch(self.arc_head)
        self.tip = np.zeros(2)

    def set_color(self, color) -> None:
        for a in (self.shaft, self.arc):
            a.set_color(color)
        for a in (self.head, self.arc_head):
            a.set_color(color)

    def set_linear(self, origin, vector) -> None:
        """Arrow from ``origin`` along ``vector * scale`` (world coordinates)."""
        origin = np.asarray(origin, float)
        vec = self.scale * np.asarray(vector, float)
        self.tip = origin + vec
        length = float(np.hypot(*vec))
        visible = length > 1e-9
        # the shaft stops at the base of the head, so the head's tip is the exact tip
        shorten = min(_HEAD_LENGTH, length) / length if visible else 0.0
        end = origin + (1.0 - shorten) * vec
        self.shaft.set_data([origin[0], end[0]], [origin[1], end[1]])
        self.head.set_visible(visible and length > 0.5 * _HEAD_LENGTH)
        if visible:
            self.head.set_xy(_head(self.tip, vec))

    def set_angular(self, origin, heading: float, rate: float) -> None:
        """Arc about ``origin`` from angle ``heading``, of angle ``rate * scale`` (clipped)."""
        sweep = float(np.clip(self.scale * rate, -(2 * np.pi - 0.4), 2 * np.pi - 0.4))
        visible = abs(sweep) > 0.05
        self.arc.set_visible(visible)
        self.arc_head.set_visible(visible)
        self.arc_end = None
        if not visible:
            self.arc.set_data([], [])
            return
        r = self.arc_radius
        head = min(_ARC_HEAD_LENGTH / r, abs(sweep))  # angle covered by the head
        a = heading + np.linspace(0.0, sweep - np.sign(sweep) * head, 40)
        o = np.asarray(origin, float)
        self.arc.set_data(o[0] + r * np.cos(a), o[1] + r * np.sin(a))
        end = heading + sweep
        self.arc_end = o + r * np.array([np.cos(end), np.sin(end)])
        tangent = np.sign(sweep) * np.array([-np.sin(end), np.cos(end)])
        self.arc_head.set_xy(_head(self.arc_end, tangent, _ARC_HEAD_LENGTH, 0.8 * _HEAD_HALF_WIDTH))

    def set(self, g: SE2, g_dot) -> None:
        """Draw the coordinate velocity ``g_dot`` at the pose ``g``."""
        g_dot = np.asarray(g_dot, float)
        o = g.translation()
        self.set_linear(o, g_dot[:2])
        self.set_angular(o, float(g.rotation_angle()), float(g_dot[2]))


def _defaults(g, g_dot, h, where):
    g = SE2.from_xy_theta(*DEFAULT_G) if g is None else _pose(g, "g", where)
    h = SE2.from_xy_theta(*DEFAULT_H) if h is None else _pose(h, "h", where)
    from geomech.validation import as_array

    g_dot = as_array(DEFAULT_G_DOT if g_dot is None else g_dot, "g_dot", (3,), where=where)
    if g_dot.ndim != 1:
        raise ValueError(f"{where}: argument 'g_dot' must have shape (3,), got {g_dot.shape}")
    return g, g_dot, h


def _centre(g, g_dot):
    c = instantaneous_centre(g, body_velocity(g, g_dot))
    return None if c is None else np.asarray(c)


def lifted_velocities_figure(g: SE2 | None = None, g_dot=None, h: SE2 | None = None,
                             extent=(-3.0, 4.0, -1.5, 5.5), n: int = 8, field_scale: float = 0.3):
    r"""One moving body transported by ``L_h`` (left panel) and by ``R_h`` (right panel).

    Both panels show the body ``g`` (blue) with its coordinate velocity ``g_dot`` and, in
    grey, the velocity field of its rigid motion (:func:`geomech.velocities.velocity_field`: the velocity of every point of the plane carried along with the body)
    with its instantaneous centre of rotation (a grey cross).

    * Left: the body ``h g`` with velocity ``T_gL_h g_dot`` (paper eqs. (51), (64)) and the
      field of the motion ``h g(t)`` (vermillion). The whole picture is moved rigidly by
      ``h``: the field, the centre and the velocity arrows are rotated by ``beta``; seen from
      the body, nothing changed (the body velocity is preserved, eqs. (52)-(54)).
    * Right: the body ``g h`` with velocity ``T_gR_h g_dot`` (eqs. (79), (84)) and the field
      of ``g(t) h`` (purple). ``g h`` is a frame rigidly attached to the same moving body,
      so the field is the same as the grey one (the spatial velocity is preserved, eqs.
      (67)-(69)), and the velocity of its origin is the field at that point (eq. (82)).

    Args:
        g: the body's pose (default :data:`DEFAULT_G`).
        g_dot: its coordinate velocity ``(x_dot, y_dot, theta_dot)`` (default
            ``DEFAULT_G_DOT``).
        h: the acting element (default ``DEFAULT_H``).
        extent: ``(xmin, xmax, ymin, ymax)`` of both panels and of the field's grid.
        n: grid points per axis of the field.
        field_scale: length in world units of a field arrow of speed 1.

    Returns:
        the ``Figure``; ``fig.data`` holds ``g``, ``g_dot``, ``h``, ``grid`` (the field's
        points, shape ``(n*n, 2)``), ``field`` and ``centre`` of the motion of ``g``, and for
        ``"left"`` and ``"right"`` the dict of
        :func:`geomech_book.demos.lifted.velocities_before_after` plus the ``field`` and
        ``centre`` of the transported motion.
    """
    where = "lifted_velocities_figure"
    g, g_dot, h = _defaults(g, g_dot, h, where)
    pts = grid(extent, n)
    field = velocity_field(g, body_velocity(g, g_dot), pts)
    data = {"g": g, "g_dot": g_dot, "h": h, "grid": pts, "field": field, "centre": _centre(g, g_dot)}
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10.5, 5.4))
    titles = {
        "left": r"(a) left: $hg$, velocity $T_gL_h\,\dot g$",
        "right": r"(b) right: $gh$, velocity $T_gR_h\,\dot g$",
    }
    for ax, side in zip(axes, ("left", "right")):
        table = velocities_before_after(g, g_dot, h, side)
        moved, moved_dot = table["after"]["pose"], table["after"]["g_dot"]
        moved_field = velocity_field(moved, table["after"]["body"], pts)
        table.update(field=moved_field, centre=_centre(moved, moved_dot))
        data[side] = table
        col = COLORS[side]
        new_axes(ax, title=titles[side], limits=extent)
        ax.title.set_fontsize(11)
        ax.quiver(pts[:, 0], pts[:, 1], field[:, 0], field[:, 1], color=COLORS["field"],
                  angles="xy", scale_units="xy", scale=1.0 / field_scale, width=0.007,
                  zorder=1, label=r"field of $g(t)$")
        ax.quiver(pts[:, 0], pts[:, 1], moved_field[:, 0], moved_field[:, 1], color=col,
                  angles="xy", scale_units="xy", scale=1.0 / field_scale, width=0.0035,
                  zorder=1.5, label=("field of $h\\,g(t)$" if side == "left" else "field of $g(t)\\,h$"))
        draw_frame(ax, SE2.identity(), label="$O$", color="0.4", length=0.5)
        draw_pose(ax, g, label="$g$", color=COLORS["g"])
        draw_pose(ax, moved, label="$hg$" if side == "left" else "$gh$", color=col)
        if side == "left":
            draw_frame(ax, h, label="$h$", color=COLORS["h"], length=0.35)
        else:
            # g h is rigidly attached to the body g: the "arm" from g's origin to g h's
            ax.plot(*np.array([g.translation(), moved.translation()]).T, ls=":", color=col, lw=1.2)
        VelocityGlyph(ax, COLORS["g"]).set(g, g_dot)
        VelocityGlyph(ax, col).set(moved, moved_dot)
        for c, colr, ms in ((data["centre"], COLORS["field"], 11), (table["centre"], col, 8)):
            if c is not None:
                ax.plot([c[0]], [c[1]], "X", color=colr, ms=ms, mec="white", mew=0.6, zorder=6)
        ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    fig.data = data
    return fig


def equivalent_velocities_figure(g: SE2 | None = None, g_dot=None, limits=(-1.5, 3.0, -1.5, 3.0)):
    r"""The body brought to the origin with an "equivalent" velocity, from the left and the right.

    Both ``L_{g^-1}`` and ``R_{g^-1}`` take ``g`` to the identity ``e``, but their lifted
    actions take ``g_dot`` to different velocities at ``e``: the body velocity
    ``xi_b = T_gL_{g^-1} g_dot`` (paper eq. (65)) and the spatial velocity
    ``xi_s = T_gR_{g^-1} g_dot`` (eq. (80)). Going back, ``g_dot = T_eL_g xi_b`` (eq. (66))
    ``= T_eR_g xi_s`` (eqs. (81), (86)). The figure draws ``g`` with ``g_dot`` (blue), and at
    the origin the body placed at ``e`` with velocity ``xi_b`` (vermillion) and with velocity
    ``xi_s`` (purple), plus the grey velocity field of the motion of ``g`` (whose value at
    the origin is the linear part of ``xi_s``).

    Args:
        g: the body's pose (default :data:`DEFAULT_G`).
        g_dot: its coordinate velocity (default ``DEFAULT_G_DOT``).
        limits: axes limits.

    Returns:
        the ``Figure``; ``fig.data`` holds ``g``, ``g_dot``, ``xi_b``, ``xi_s``, the poses
        ``left`` (``g^-1 g``) and ``right`` (``g g^-1``), and the velocities ``left_dot``
        (``T_gL_{g^-1} g_dot``) and ``right_dot`` (``T_gR_{g^-1} g_dot``).
    """
    where = "equivalent_velocities_figure"
    g, g_dot, _ = _defaults(g, g_dot, None, where)
    g_inv = g.inverse()
    left, left_dot = transport(g, g_dot, g_inv, "left")
    right, right_dot = transport(g, g_dot, g_inv, "right")
    data = {"g": g, "g_dot": g_dot, "xi_b": body_velocity(g, g_dot),
            "xi_s": spatial_velocity(g, g_dot), "left": left, "right": right,
            "left_dot": left_dot, "right_dot": right_dot}
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.8, 5.8))
    new_axes(ax, limits=limits, title=r"Two ways to bring $(g, \dot g)$ to the origin")
    ax.title.set_fontsize(11)
    pts = grid(limits, 7)
    field = velocity_field(g, data["xi_b"], pts)
    ax.quiver(pts[:, 0], pts[:, 1], field[:, 0], field[:, 1], color=COLORS["field"],
              angles="xy", scale_units="xy", scale=1 / 0.35, width=0.005, zorder=1,
              label=r"field of $g(t)$")
    draw_pose(ax, g, label="$g$", color=COLORS["g"])
    draw_body(ax, SE2.identity(), color="0.5", alpha=0.2)
    draw_frame(ax, SE2.identity(), label="$e$", color="0.4", length=0.5)
    VelocityGlyph(ax, COLORS["g"]).set(g, g_dot)
    VelocityGlyph(ax, COLORS["left"]).set(left, left_dot)
    VelocityGlyph(ax, COLORS["right"], lw=1.6, ls="--", arc_radius=0.8).set(right, right_dot)
    ax.plot([], [], color=COLORS["g"], lw=2, label=r"$\dot g$ at $g$")
    ax.plot([], [], color=COLORS["left"], lw=2, label=r"$\xi^b = T_gL_{g^{-1}}\dot g$ at $e$")
    ax.plot([], [], color=COLORS["right"], lw=1.6, ls="--",
            label=r"$\xi^s = T_gR_{g^{-1}}\dot g$ at $e$")
    ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    fig.data = data
    return fig


def beta_sweep_animation(g: SE2 | None = None, g_dot=None, u: float = DEFAULT_H[0],
                         v: float = DEFAULT_H[1], frames: int = 18, dpi: int = 80):
    r"""A scrubber sweeping ``beta`` in ``h = (u, v, beta)`` over a full turn.

    Left panel: ``h g`` with velocity ``T_gL_h g_dot``: the body orbits the point ``(u, v)``
    and its velocity arrow turns with it by ``beta`` (paper eq. (51)). Right panel: ``g h``
    with velocity ``T_gR_h g_dot``: the body turns in place at the body point ``(u, v)``, and
    its velocity does not change at all, since ``T_gR_h`` depends on ``theta, u, v`` but not
    on ``beta`` (eq. (84)): it is the velocity of that point of the body (eq. (82)).

    Args:
        g: the body's pose (default :data:`DEFAULT_G`).
        g_dot: its coordinate velocity (default ``DEFAULT_G_DOT``).
        u, v: the translation of ``h``.
        frames: number of values of ``beta`` in ``[0, 2 pi)``.
        dpi: resolution of the frames.

    Returns:
        a ``matplotlib.animation.FuncAnimation`` (its figure is closed; show it with
        :func:`geomech_book.plotting.jshtml`); ``anim.sweep`` holds ``betas`` and, for ``"left"``
        and ``"right"``, the transported ``poses`` (``SE2`` of batch ``(frames,)``) and
        ``velocities`` (shape ``(frames, 3)``).
    """
    from matplotlib import animation
    from matplotlib.patches import Polygon

    where = "beta_sweep_animation"
    g, g_dot, _ = _defaults(g, g_dot, None, where)
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 2:
        raise ValueError(f"{where}: argument 'frames' must be an integer >= 2, got {frames!r}")
    betas = np.linspace(0.0, 2 * np.pi, frames, endpoint=False)
    hs = SE2.from_xy_theta(np.full(frames, float(u)), np.full(frames, float(v)), betas)
    sweep = {"betas": betas}
    for side in ("left", "right"):
        poses, vel = transport(g, g_dot, hs, side)
        sweep[side] = {"poses": poses, "velocities": vel}
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 4.6), dpi=dpi)
    plt.close(fig)
    every = np.concatenate([sweep[s]["poses"].translation() for s in ("left", "right")])
    lo = np.minimum(every.min(axis=0), g.translation()) - 1.3
    hi = np.maximum(every.max(axis=0), g.translation()) + 1.3
    c, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
    limits = (c[0] - half, c[0] + half, c[1] - half, c[1] + half)
    moving = {}
    titles = {"left": r"left: $hg$, $T_gL_h\,\dot g$", "right": r"right: $gh$, $T_gR_h\,\dot g$"}
    for ax, side in zip(axes, ("left", "right")):
        col = COLORS[side]
        new_axes(ax, limits=limits, title=titles[side])
        draw_frame(ax, SE2.identity(), label="$O$", color="0.4", length=0.5)
        draw_pose(ax, g, label="$g$", color=COLORS["g"])
        VelocityGlyph(ax, COLORS["g"]).set(g, g_dot)
        trace = sweep[side]["poses"].translation()
        ax.plot(*np.vstack([trace, trace[:1]]).T, ":", color=col, lw=1)
        body = Polygon(BODY_OUTLINE, closed=True, facecolor=col, edgecolor=col, alpha=0.25, zorder=2)
        ax.add_patch(body)
        (x_axis,) = ax.plot([], [], color=col, lw=1.6, zorder=3)
        glyph = VelocityGlyph(ax, col)
        moving[side] = (body, x_axis, glyph)
    label = fig.suptitle("")

    def draw(i):
        for side, (body, x_axis, glyph) in moving.items():
            p = sweep[side]["poses"][i]
            body.set_xy(p @ BODY_OUTLINE)
            o, ex = p @ np.zeros(2), p @ np.array([0.5, 0.0])
            x_axis.set_data([o[0], ex[0]], [o[1], ex[1]])
            glyph.set(p, sweep[side]["velocities"][i])
        label.set_text(f"$\\beta$ = {np.degrees(betas[i]):.0f} deg")
        return ()

    draw(0)
    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=200)
    anim.sweep = sweep
    return anim
