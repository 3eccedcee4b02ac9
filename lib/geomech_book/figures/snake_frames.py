"""Figures of the chapter "The three-link kinematic snake": the paper's Figures 6 and 7.

Everything drawn is computed by :class:`~geomech.locomotion.snake.KinematicSnake` (its named frames
``g_i``, ``h_i``, ``f_i``) and :mod:`geomech_book.demos.snake_geometry` (the wheel axle lines). The
snake itself is drawn by :class:`geomech_book.drawing.SnakeArtist`, which every figure and
explorer of the book uses (``SnakeArtist``, ``link_segments`` and ``LINK_COLORS`` are also
importable from here), so the static figures and the widgets draw the same thing. Colours are
Okabe-Ito.
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array, require_instance
from geomech_book.demos import snake_geometry
from geomech_book.drawing import LINK_COLORS, SnakeArtist, as_pose, link_segments
from geomech_book.plotting import pyplot, OKABE_ITO, arc, arrow, draw_frame, new_axes
from geomech.se2 import SE2
from geomech.locomotion.snake import KinematicSnake

__all__ = ["snake_figure", "figure6", "figure7", "fibre_figure", "wheel_push_figure"]

#: Default shape and body pose of the paper's figures (a clearly bent snake, off the origin).
FIGURE_ALPHA = (0.6, -0.5)
FIGURE_POSE = (1.2, 0.9, 0.35)


def _limits(frames: dict, pad: float, min_aspect: float = 0.45):
    """Rectangular limits around the frames' origins (height at least ``min_aspect`` x width)."""
    pts = np.array([p.translation() for p in frames.values()])
    lo, hi = pts.min(axis=0) - pad, pts.max(axis=0) + pad
    c, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    half[1] = max(half[1], min_aspect * half[0])
    half[0] = max(half[0], min_aspect * half[1])
    return (c[0] - half[0], c[0] + half[0], c[1] - half[1], c[1] + half[1])


def _figsize(limits, width: float = 8.0):
    dx, dy = limits[1] - limits[0], limits[3] - limits[2]
    return (width, float(np.clip(width * dy / dx + 0.6, 3.2, 7.0)))


def _legend(ax, axles: bool):
    ax.plot([], [], color="0.3", lw=1.5, label="frame $x$ axis")
    ax.plot([], [], color="0.3", lw=1.5, ls="--", label="frame $y$ axis")
    if axles:
        ax.plot([], [], color="0.3", lw=1.1, ls=":", label="wheel axle line")
    ax.legend(loc="lower right", fontsize=8, framealpha=0.9)


def snake_figure(snake: KinematicSnake | None = None, alpha=None, g_body=None, *, frames=("h", "g", "f"),
                 axles: bool = True, title: str | None = None, figsize=None):
    r"""A snake of any number of links drawn with its named frames and wheel axle lines.

    Args:
        snake: the snake (the paper's three-link snake by default).
        alpha: its shape (default: ``0.45`` rad at every joint, alternating in sign).
        g_body: the body link's pose, an ``SE2`` or ``(x, y, theta)`` (identity by default).
        frames: the kinds of frame to draw (see :class:`~geomech_book.drawing.SnakeArtist`).
        axles: draw the axle lines.
        title: the axes title.
        figsize: the figure size in inches (default: 8 inches wide, the height to fit).

    Returns:
        a matplotlib ``Figure`` (closed in pyplot); ``fig.snake``, ``fig.alpha``,
        ``fig.g_body``, ``fig.frames`` (``name -> SE2``, from :meth:`~geomech.locomotion.snake.KinematicSnake.frames`)
        and ``fig.axle_points``, ``fig.axle_directions`` hold what was drawn.
    """
    where = "snake_figure"
    snake = KinematicSnake.paper() if snake is None else require_instance(snake, KinematicSnake, "snake", where=where)
    if alpha is None:
        alpha = 0.45 * (-1.0) ** np.arange(snake.n_joints)
    g = as_pose(g_body, where)
    plt = pyplot()
    lim = _limits(snake.frames(alpha, g), pad=0.45 * float(np.mean(snake.link_lengths)))
    fig, ax = plt.subplots(figsize=_figsize(lim) if figsize is None else figsize)
    art = SnakeArtist(ax, snake, frames=frames, axles=axles)
    data = art.update(alpha, g)
    new_axes(ax, limits=lim, title=title)
    _legend(ax, axles)
    fig.tight_layout()
    _attach(fig, snake, data)
    fig.artist = art
    plt.close(fig)
    return fig


def _attach(fig, snake, data):
    fig.snake = snake
    fig.alpha = data["alpha"]
    fig.g_body = data["g_body"]
    fig.frames = data["frames"]
    fig.axle_points = data["axle_points"]
    fig.axle_directions = data["axle_directions"]


def _angle_arc(ax, centre, start, sweep, radius, label, color, label_radius=1.45):
    arc(ax, np.asarray(centre), radius, start, sweep)
    mid = start + 0.5 * sweep
    p = np.asarray(centre) + label_radius * radius * np.array([np.cos(mid), np.sin(mid)])
    ax.text(p[0], p[1], label, color=color, ha="center", va="center", fontsize=12)


def figure6(alpha=FIGURE_ALPHA, g_body=FIGURE_POSE, L: float = 1.0):
    r"""Paper Figure 6, reproduced: the symmetric three-link snake, its wheels, angles and pose.

    Draws the three links (length ``L``) with a passive wheel at each link's centre (axle
    perpendicular to the link, its line dotted), the joint angles ``alpha_1`` (link 1
    relative to link 2) and ``alpha_2`` (link 2 relative to link 3), each as an arc from
    the rear link's direction to the front link's, and the body pose ``(x, y, theta)`` of
    ``g_2`` in the world frame ``O``.

    Args:
        alpha: the shape ``(alpha_1, alpha_2)`` in radians.
        g_body: the pose of ``g_2``, an ``SE2`` or ``(x, y, theta)``.
        L: the link length.

    Returns:
        a ``Figure`` with the drawn data attached (see :func:`snake_figure`), plus
        ``fig.angles`` (``{"alpha1": (centre, start, sweep), ...}``, the drawn arcs).
    """
    snake = KinematicSnake.paper(L)
    g = as_pose(g_body, "figure6")
    plt = pyplot()
    lim = _limits({**snake.frames(alpha, g), "O": SE2.identity()}, pad=0.55 * L)
    fig, ax = plt.subplots(figsize=_figsize(lim, 7.5))
    art = SnakeArtist(ax, snake, frames=("g",), labels=False)
    data = art.update(alpha, g)
    fr = data["frames"]
    new_axes(ax, limits=lim, title="The symmetric three-link kinematic snake")
    draw_frame(ax, SE2.identity(), label="$O$", color="0.4", length=0.5 * L)
    # the body pose (x, y, theta) of g2
    o2 = fr["g2"].translation()
    arrow(ax, np.zeros(2), o2)
    ax.text(*(0.5 * o2 + np.array([0.05, -0.18]) * L), r"$(x, y)$", fontsize=11, color="0.25")
    ax.plot([o2[0], o2[0] + 0.7 * L], [o2[1], o2[1]], color="0.5", lw=0.8, ls="--")
    theta = float(fr["g2"].rotation_angle())
    _angle_arc(ax, o2, 0.0, theta, 0.36 * L, r"$\theta$", "0.2", label_radius=1.25)
    # the joint angles: from the rear link's direction (dashed extension) to the front link's
    angles = {}
    for i in (1, 2):
        joint = fr[f"f{i}"].translation()
        rear_dir = float(fr[f"g{i + 1}"].rotation_angle())
        front_dir = float(fr[f"g{i}"].rotation_angle())
        ext = joint + 0.55 * L * np.array([np.cos(rear_dir), np.sin(rear_dir)])
        ax.plot([joint[0], ext[0]], [joint[1], ext[1]], color="0.5", lw=0.8, ls="--")
        sweep = float(np.angle(np.exp(1j * (front_dir - rear_dir))))
        _angle_arc(ax, joint, rear_dir, sweep, 0.28 * L, rf"$\alpha_{i}$", "0.2", label_radius=1.7)
        angles[f"alpha{i}"] = (joint, rear_dir, sweep)
    for i in (1, 2, 3):
        p = fr[f"g{i}"] @ np.array([0.0, 0.3 * L])
        ax.text(p[0], p[1], f"link {i}", color=LINK_COLORS[i - 1], ha="center", va="center", fontsize=9)
    ax.plot([], [], color="0.3", lw=1.1, ls=":", label="wheel axle line")
    ax.plot([], [], color="0.3", lw=1.5, label="link frames $g_i$ ($x$ axis)")
    ax.plot([], [], color="0.3", lw=1.5, ls="--", label="link frames $g_i$ ($y$ axis)")
    ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    _attach(fig, snake, data)
    fig.angles = angles
    fig.artist = art
    plt.close(fig)
    return fig


def figure7(alpha=FIGURE_ALPHA, g_body=None, L: float = 1.0):
    r"""Paper Figure 7, reproduced: the frames ``h_i``, ``g_i``, ``f_i`` on the three links.

    ``g_i`` is the centre of link ``i``, ``h_i = g_i T(L/2)`` its front end and
    ``f_i = g_i T(-L/2)`` its rear end; at joint ``i`` the frames ``f_i`` and ``h_{i+1}``
    share their origin and differ by the rotation ``R(alpha_i)``.

    Args:
        alpha: the shape ``(alpha_1, alpha_2)``.
        g_body: the pose of ``g_2`` (identity by default: the body frame is the world frame).
        L: the link length.

    Returns:
        a ``Figure`` with the drawn data attached (see :func:`snake_figure`).
    """
    fig = snake_figure(KinematicSnake.paper(L), alpha, g_body, frames=("h", "g", "f"), axles=False,
                       title="The frames $h_i$, $g_i$, $f_i$ of the three links")
    return fig


def fibre_figure(alpha=FIGURE_ALPHA, poses=((-1.6, -0.6, -0.4), (0.4, 0.9, 0.9), (2.2, -0.4, 2.6)),
                 shapes=((0.0, 0.0), (0.9, 0.9), (-0.9, -0.9)), L: float = 1.0):
    r"""The principal fibre bundle ``Q = SE(2) x M`` of the snake, drawn: a fibre and a section.

    Left: one shape ``alpha`` at several body poses ``g`` (the fibre over ``alpha``: the
    group ``SE(2)`` moves the whole snake rigidly, ``frames(alpha, h g) = h frames(alpha, g)``).
    Right: several shapes at one body pose (the identity): moving in the shape space ``M``
    changes the joint angles and leaves ``g_2`` where it is.

    Args:
        alpha: the shape of the left panel.
        poses: body poses ``(x, y, theta)`` of the left panel.
        shapes: the shapes of the right panel.
        L: the link length.

    Returns:
        a ``Figure`` with ``fig.fibre`` (a list of frame dicts, one per pose) and
        ``fig.section`` (one per shape), from :meth:`~geomech.locomotion.snake.KinematicSnake.frames`.
    """
    snake = KinematicSnake.paper(L)
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.6))
    fibre, section = [], []
    for xyt in poses:
        art = SnakeArtist(axes[0], snake, frames=("g",), axles=False, labels=False)
        fibre.append(art.update(alpha, as_pose(xyt, "fibre_figure"))["frames"])
    for a in shapes:
        art = SnakeArtist(axes[1], snake, frames=("g",), axles=False, labels=False)
        fr = art.update(a)["frames"]
        section.append(fr)
        p = fr["h1"] @ np.array([0.12 * L, 0.0])
        axes[1].text(p[0], p[1], rf"$\alpha = ({a[0]:.1f}, {a[1]:.1f})$", fontsize=9, ha="left", va="center")
    lim0 = _limits({f"{k}{j}": v for j, fr in enumerate(fibre) for k, v in fr.items()}, pad=0.6 * L)
    new_axes(axes[0], limits=lim0, title=rf"a fibre: one shape $\alpha = ({alpha[0]:.1f}, {alpha[1]:.1f})$, "
                                         "three positions $g \\in SE(2)$")
    lim1 = _limits({f"{k}{j}": v for j, fr in enumerate(section) for k, v in fr.items()}, pad=0.6 * L)
    lim1 = (lim1[0], lim1[1] + 1.0 * L, lim1[2], lim1[3])
    new_axes(axes[1], limits=lim1, title="moving in the shape space: three shapes, one position $g_2 = e$")
    for ax in axes:
        ax.title.set_fontsize(10)
    fig.tight_layout()
    fig.snake = snake
    fig.fibre = fibre
    fig.section = section
    fig.poses = [as_pose(p, "fibre_figure") for p in poses]
    plt.close(fig)
    return fig


#: Shape and joint rates of :func:`wheel_push_figure`: an S-bend whose joints turn together,
#: which drives the paper's snake forward (body velocity about ``(0.96, 0, 0.04)``).
PUSH_ALPHA = (0.6, -0.5)
PUSH_ALPHA_DOT = (1.0, 1.0)


def _wheel_panel(ax, snake, alpha, velocities, along, across, scale, color, title):
    """One panel of :func:`wheel_push_figure`: the snake, each wheel's allowed and forbidden
    direction, and the wheel-centre velocities as arrows (returns the drawn vectors, unscaled)."""
    SnakeArtist(ax, snake, frames=(), axles=False, labels=False).update(alpha)
    pts, half = velocities["points"], 0.42 * float(np.mean(snake.link_lengths))
    for p, t, n in zip(pts, along, across):
        ax.plot(*np.transpose([p - half * t, p + half * t]), color="0.1", lw=1.2, zorder=2.8)
        ax.plot(*np.transpose([p - half * n, p + half * n]), color="0.45", lw=1.0, ls=(0, (2, 2)), zorder=2.8)
        ax.plot(*(p + half * n), "x", color="0.45", ms=6, zorder=2.8)
    world = velocities["world"]
    quiver = ax.quiver(pts[:, 0], pts[:, 1], scale * world[:, 0], scale * world[:, 1], angles="xy",
                       scale_units="xy", scale=1, color=color, width=0.007, zorder=6)
    lo, hi = pts.min(axis=0) - 1.3, pts.max(axis=0) + 1.3
    new_axes(ax, limits=(lo[0], hi[0], lo[1], hi[1]), title=title)
    ax.title.set_fontsize(10)
    return np.column_stack([quiver.U, quiver.V]) / scale


def wheel_push_figure(snake: KinematicSnake | None = None, alpha=PUSH_ALPHA, alpha_dot=PUSH_ALPHA_DOT,
                      scale: float = 0.8, figsize=(10.0, 4.4)):
    r"""Why bending plus passive wheels drives the snake: the wheel velocities of one shape change.

    Each wheel sits at a link centre ``g_i`` and may roll along its link (dark line) but not
    slide across it (grey dashed line, crossed): the constraint ``(xi_i)_y = 0`` of paper eq.
    (118). Left: the joints bend at ``alpha_dot`` with the body link held still
    (``xi = 0``); the outer wheels would then slide sideways (their velocity has a lateral
    part), which the wheels forbid. Right: the wheels' side forces move the body with the
    one body velocity ``xi = A(alpha) alpha_dot`` (paper eq. (119)) that cancels every lateral
    part: each wheel velocity now lies along its link, and the outer links push the body link
    along its own axis. Wheel velocities are
    :func:`geomech_book.demos.snake_geometry.wheel_velocities` (``R_i ((xi_i)_x, (xi_i)_y)``,
    with ``xi_i = J_i [xi; alpha_dot]``, paper eqs. (108)-(117)).

    Args:
        snake: the snake (the paper's by default); it needs a local connection (three wheels).
        alpha: the shape ``(N - 1,)`` (regular: off the singular set).
        alpha_dot: the joint rates ``(N - 1,)``.
        scale: drawn arrow length per unit speed.
        figsize: the figure size in inches.

    Returns:
        a ``Figure`` (closed in pyplot) with ``fig.data``: ``"alpha"``, ``"alpha_dot"``,
        ``"xi"`` (the body velocity), ``"held"`` and ``"moving"`` (the
        :func:`~geomech_book.demos.snake_geometry.wheel_velocities` dicts of the two panels),
        ``"along"`` and ``"across"`` (unit link ``x`` and ``y`` axes at the wheels, world,
        ``(W, 2)``) and ``"drawn"`` (``{"held", "moving"}``: the drawn arrows, unscaled).
    """
    where = "wheel_push_figure"
    snake = KinematicSnake.paper() if snake is None else require_instance(snake, KinematicSnake, "snake", where=where)
    a = as_array(alpha, "alpha", (snake.n_joints,), where=where)
    a_dot = as_array(alpha_dot, "alpha_dot", (snake.n_joints,), where=where)
    if a.ndim != 1 or a_dot.ndim != 1:
        raise ValueError(f"{where}: arguments 'alpha' and 'alpha_dot' must each be one vector of shape ({snake.n_joints},)")
    xi = snake.body_velocity(a, a_dot)
    held = snake_geometry.wheel_velocities(snake, a, np.zeros(3), a_dot)
    moving = snake_geometry.wheel_velocities(snake, a, xi, a_dot)
    rotations = snake.link_poses(a).as_matrix()[[w - 1 for w in snake.wheels], :2, :2]
    along, across = rotations[:, :, 0], rotations[:, :, 1]
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=figsize)
    drawn = {
        "held": _wheel_panel(axes[0], snake, a, held, along, across, scale, "0.3",
                             "bending with the body held still:\nthe outer wheels would slide sideways (forbidden)"),
        "moving": _wheel_panel(axes[1], snake, a, moving, along, across, scale, OKABE_ITO["vermillion"],
                               "the side forces move the body with "
                               rf"$\xi = ({xi[0]:.2f}, {xi[1]:.2f}, {xi[2]:.2f})$:" "\nevery wheel rolls along its link"),
    }
    axes[1].plot([], [], color="0.1", lw=1.2, label="allowed: along the link")
    axes[1].plot([], [], color="0.45", lw=1.0, ls=(0, (2, 2)), label="forbidden: across the link")
    axes[1].legend(loc="lower right", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    fig.data = {"alpha": a, "alpha_dot": a_dot, "xi": xi, "held": held, "moving": moving,
                "along": along, "across": across, "drawn": drawn}
    plt.close(fig)
    return fig
