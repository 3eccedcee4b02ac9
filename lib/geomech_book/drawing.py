r"""Drawing a kinematic snake, its connection fields and its gaits on your own matplotlib axes.

The one place where the book draws snakes and connection fields: the chapters' figures
(:mod:`geomech_book.figures`) and explorers (:mod:`geomech_book.explorers`) call these
functions, and so can a reader's own code. Every function draws on the ``ax`` it is given
(a ``matplotlib.axes.Axes``) and touches no global matplotlib state; what it draws is
computed by ``geomech`` and returned, so a test (or a user) can compare the picture with
the model.

* :func:`draw_snake` draws an N-link :class:`~geomech.locomotion.snake.KinematicSnake` at a
  shape ``alpha`` and body pose ``g_body`` and returns a :class:`SnakeArtist`, which redraws
  it in place with :meth:`SnakeArtist.update` (for animations and widgets).
* :func:`draw_connection_field` draws one row ``k`` of the local connection
  ``xi = A(alpha) alpha_dot`` (paper eq. (119)) as arrows over a grid of shapes, the
  **connection vector field** of the body-velocity component ``k`` (Hatton & Choset), with
  the singular set ``D = 0`` dashed (:func:`draw_singular_set`, computed by
  :func:`singular_curves`). For a snake with more than two joints it draws a plane slice
  of shape space: two joints vary, the others stay at the values given by ``at``, and the
  arrows are the two columns of row ``k`` that those joints multiply.
* :func:`draw_gait` draws a gait's closed loop in the same plane of shapes, with its sense.

Conventions are the library's (:mod:`geomech.locomotion.snake`): links numbered ``1..N``
from the front, joint ``i`` between links ``i`` and ``i + 1`` with angle
``alpha_i = theta_i - theta_{i+1}``, the body frame on the middle link. Joints are named by
their number ``1..N - 1`` (``joints=(1, 2)``: ``alpha_1`` across, ``alpha_2`` up). Shape
space is drawn in degrees by default (``degrees=True``); all angles given and returned are
in radians. Colours are Okabe-Ito.

Example:
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from geomech import KinematicSnake
    >>> snake = KinematicSnake([0.3, 0.25, 0.25, 0.2], wheels=(1, 3, 4))
    >>> fig, (ax, bx) = plt.subplots(1, 2)
    >>> art = draw_snake(ax, snake, [0.4, -0.3, 0.2])
    >>> len(art.links), len(art.wheels)                      # four links, three wheels
    (4, 3)
    >>> field = draw_connection_field(bx, snake, "theta", joints=(1, 2), at=[0.0, 0.0, 0.3])
    >>> field.data["arrows"].shape                           # a 25 x 25 grid of (alpha_1, alpha_2)
    (25, 25, 2)
    >>> plt.close(fig)
"""

from __future__ import annotations

import math

import numpy as np

from geomech.validation import as_array, positive_integer, require_instance
from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import Gait
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2
from geomech_book.demos import snake_geometry
from geomech_book.plotting import OKABE_ITO

__all__ = [
    "LINK_COLORS",
    "ARROW_COLOR",
    "SINGULAR_COLOR",
    "GAIT_COLOR",
    "as_pose",
    "link_segments",
    "SnakeArtist",
    "draw_snake",
    "singular_curves",
    "draw_singular_set",
    "ConnectionFieldArtist",
    "draw_connection_field",
    "draw_gait",
]

#: Colour of link ``i`` (1-based: ``LINK_COLORS[(i - 1) % 6]``); the paper's Figure 13 draws
#: the middle link red, and so does this cycle for three links.
LINK_COLORS = (OKABE_ITO["blue"], OKABE_ITO["vermillion"], OKABE_ITO["green"],
               OKABE_ITO["orange"], OKABE_ITO["purple"], OKABE_ITO["sky"])
#: Colour of the arrows of a connection vector field.
ARROW_COLOR = OKABE_ITO["blue"]
#: Colour of the singular set ``D = 0``.
SINGULAR_COLOR = "0.35"
#: Default colour of a gait (the paper draws its gait in green).
GAIT_COLOR = OKABE_ITO["green"]
_WHEEL_COLOR = "0.2"
_DEFAULT_LIMIT = math.radians(80.0)


# ---------------------------------------------------------------------- checks
def _require_axes(ax, where: str):
    from matplotlib.axes import Axes

    return require_instance(ax, Axes, "ax", where=where)


def as_pose(g_body, where: str) -> SE2:
    """One pose from an ``SE2``, ``(x, y, theta)`` or None (the identity)."""
    if g_body is None:
        return SE2.identity()
    if isinstance(g_body, SE2):
        if g_body.batch_shape:
            raise ValueError(f"{where}: argument 'g_body' must be a single pose, got batch shape {g_body.batch_shape}")
        return g_body
    try:
        xyt = as_array(g_body, "g_body", where=where)
    except TypeError:
        xyt = None
    if xyt is None or xyt.shape != (3,):
        raise ValueError(f"{where}: argument 'g_body' must be an SE2 or (x, y, theta), got {g_body!r}")
    return SE2.from_xy_theta(xyt)


def _one_shape(snake: KinematicSnake, alpha, where: str) -> np.ndarray:
    a = as_array(alpha, "alpha", where=where)
    if a.shape != (snake.n_joints,):
        raise ValueError(f"{where}: argument 'alpha' must have shape ({snake.n_joints},) (one shape: the snake's "
                         f"{snake.n_joints} joint angles), got shape {a.shape}")
    return a


def _columns(joints, n: int, where: str) -> tuple:
    """Two distinct joint numbers in ``1..n`` as 0-based columns."""
    try:
        numbers = [j for j in joints if isinstance(j, (int, np.integer)) and not isinstance(j, bool)]
        ok = len(numbers) == len(joints) == 2 and numbers[0] != numbers[1] and all(1 <= j <= n for j in numbers)
    except TypeError:
        ok = False
    if not ok:
        raise ValueError(f"{where}: argument 'joints' must be two distinct joint numbers in 1..{n}, got {joints!r}")
    return (int(numbers[0]) - 1, int(numbers[1]) - 1)


def _plane(snake: KinematicSnake, joints, at, where: str):
    """The two plotted joints as 0-based columns, and the shape ``(N - 1,)`` the plane passes through."""
    n = snake.n_joints
    cols = _columns(joints, n, where)
    base = np.zeros(n) if at is None else as_array(at, "at", where=where)
    if base.shape != (n,):
        raise ValueError(f"{where}: argument 'at' must be one shape ({n},) (the values of every joint), "
                         f"got shape {base.shape}")
    return cols, base


def _slice_shapes(plane_points: np.ndarray, cols, base: np.ndarray) -> np.ndarray:
    """Full shapes ``(..., N - 1)``: ``base`` with joints ``cols`` set to the plane's points ``(..., 2)``."""
    shapes = np.broadcast_to(base, plane_points.shape[:-1] + base.shape).copy()
    shapes[..., cols[0]] = plane_points[..., 0]
    shapes[..., cols[1]] = plane_points[..., 1]
    return shapes


def _require_connection(snake, where: str) -> KinematicSnake:
    require_instance(snake, KinematicSnake, "snake", where=where)
    if not snake.has_connection:
        raise ValueError(f"{where}: argument 'snake' has wheels on links {list(snake.wheels)}; a local connection "
                         "(and its singular set D = 0) needs exactly three wheeled links")
    return snake


def _plot_units(values, degrees: bool):
    return np.degrees(values) if degrees else np.asarray(values, dtype=float)


def _joint_label(joint: int, degrees: bool) -> str:
    sub = str(joint) if joint < 10 else f"{{{joint}}}"
    return rf"$\alpha_{sub}$ ({'deg' if degrees else 'rad'})"


# ---------------------------------------------------------------------- the snake
def link_segments(snake: KinematicSnake, alpha, g_body: SE2 | None = None) -> np.ndarray:
    """The links of the snake as segments from the rear end ``f_i`` to the front end ``h_i``.

    Args:
        snake: the snake.
        alpha: one shape ``(N - 1,)``.
        g_body: the body link's pose (identity by default).

    Returns:
        shape ``(N, 2, 2)``: ``[i - 1] = [f_i, h_i]`` in world coordinates.

    Example:
        >>> link_segments(KinematicSnake.paper(), [0.0, 0.0])[0].tolist()   # link 1, in front
        [[0.5, 0.0], [1.5, 0.0]]
    """
    where = "link_segments"
    require_instance(snake, KinematicSnake, "snake", where=where)
    a = _one_shape(snake, alpha, where)
    fr = snake.frames(a, g_body)
    return np.array([[fr[f"f{i}"].translation(), fr[f"h{i}"].translation()] for i in range(1, snake.n_links + 1)])


class SnakeArtist:
    r"""Draws a :class:`~geomech.locomotion.snake.KinematicSnake` of any length on matplotlib axes, redrawn in place.

    For each link ``i``: a thick translucent bar from ``f_i`` to ``h_i`` in the link's colour;
    for each wheeled link (:attr:`~geomech.locomotion.snake.KinematicSnake.wheels`, only
    those) a dark wheel at ``g_i``, rolling along the link, and (optionally) its **axle
    line**, the dotted line through ``g_i`` along ``g_i``'s ``y`` axis; a dot at each joint;
    and (optionally) the named frames ``h_i`` (front end), ``g_i`` (centre) and ``f_i`` (rear
    end), each with its ``x`` axis solid and ``y`` axis dashed, as
    :func:`geomech_book.plotting.draw_frame` draws frames. Nothing is drawn until
    :meth:`update` (or use :func:`draw_snake`, which does both).

    Args:
        ax: matplotlib axes.
        snake: the snake.
        frames: which kinds of frame to draw, a subset of ``("h", "g", "f")`` (``()`` for none).
        axles: draw the wheels' axle lines.
        labels: label the frames (``$g_1$``, ...).
        frame_length: length of the drawn frame axes (default ``0.32 * mean(L)``).
        axle_extent: half-length of the drawn axle lines (default ``4 * sum(L)``; the axes
            clip them).
        lw, link_alpha: width (points) and opacity of the link bars; ``lw=3.5, link_alpha=1``
            draws the solid snake of the motion figures.
        color: one colour for every link (e.g. grey for the snake at an earlier time);
            None for :data:`LINK_COLORS`.
        zorder: drawing order of the link bars (wheels and joints just above them).

    Attributes:
        links, wheels, axles: lists of artists, front to rear (axles and wheels for the
            wheeled links only, in :attr:`~geomech.locomotion.snake.KinematicSnake.wheels` order);
            joints: one ``Line2D`` of the joint markers.
        frames: ``name -> {"x_axis", "y_axis", "origin", "label"}``.
        data: what :meth:`update` drew last (``"alpha"``, ``"g_body"``, ``"frames"``,
            ``"links"`` (``(N, 2, 2)``: rear end ``f_i`` to front end ``h_i``), ``"joints"``
            (``(N - 1, 2)``), ``"axle_points"``, ``"axle_directions"``).

    Raises:
        TypeError: if ``ax`` is not a matplotlib ``Axes`` or ``snake`` not a ``KinematicSnake``.
        ValueError: if ``frames`` names another kind of frame.

    Example:
        >>> import matplotlib; matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> fig, ax = plt.subplots()
        >>> art = SnakeArtist(ax, KinematicSnake.paper())
        >>> d = art.update([0.3, -0.2])
        >>> sorted(d["frames"])[:3]
        ['f1', 'f2', 'f3']
        >>> plt.close(fig)
    """

    def __init__(self, ax, snake: KinematicSnake, *, frames=("h", "g", "f"), axles: bool = True,
                 labels: bool = True, frame_length: float | None = None, axle_extent: float | None = None,
                 lw: float = 9.0, link_alpha: float = 0.35, color=None, zorder: float = 1.0):
        where = "SnakeArtist"
        self.ax = _require_axes(ax, where)
        self.snake = require_instance(snake, KinematicSnake, "snake", where=where)
        frames = tuple(frames)
        bad = [k for k in frames if k not in ("h", "g", "f")]
        if bad:
            raise ValueError(f"{where}: argument 'frames' must be a subset of ('h', 'g', 'f'), got {frames!r}")
        from matplotlib.patches import Polygon

        L = self.snake.link_lengths
        scale = float(np.mean(L))
        self.frame_length = 0.32 * scale if frame_length is None else float(frame_length)
        self.axle_extent = 4.0 * float(np.sum(L)) if axle_extent is None else float(axle_extent)
        # the wheel: a dark bar along the link, as wide as the link bar (lw points ~ 0.011 lw L)
        half_width = float(np.clip(0.011 * lw, 0.03, 0.05))
        self._wheel_outline = np.array([[-0.16, -half_width], [0.16, -half_width], [0.16, half_width],
                                        [-0.16, half_width]]) * scale
        n = self.snake.n_links
        self.links = []
        for i in range(1, n + 1):
            (line,) = ax.plot([], [], color=LINK_COLORS[(i - 1) % 6] if color is None else color, lw=lw,
                              alpha=link_alpha, solid_capstyle="round", zorder=zorder)
            self.links.append(line)
        self.axles = []
        if axles:
            for w in self.snake.wheels:
                (line,) = ax.plot([], [], color=LINK_COLORS[(w - 1) % 6], lw=1.1, ls=":", zorder=zorder + 0.3)
                self.axles.append(line)
        self.wheels = []
        for _ in self.snake.wheels:
            patch = Polygon(self._wheel_outline, closed=True, facecolor=_WHEEL_COLOR,
                            edgecolor=_WHEEL_COLOR, zorder=zorder + 0.5)
            ax.add_patch(patch)
            self.wheels.append(patch)
        (self.joints,) = ax.plot([], [], "o", color="0.15", ms=4.5, zorder=zorder + 0.6)
        self.frames = {}
        self._label_offsets = {}
        for i in range(1, n + 1):
            col = LINK_COLORS[(i - 1) % 6]
            for kind in frames:
                name = f"{kind}{i}"
                (x_axis,) = ax.plot([], [], color=col, lw=1.5, zorder=3)
                (y_axis,) = ax.plot([], [], color=col, lw=1.5, ls="--", zorder=3)
                (origin,) = ax.plot([], [], "o", color=col, ms=3, zorder=3)
                label = None
                if labels:
                    label = ax.text(0, 0, f"${kind}_{{{i}}}$", color=col, ha="center", va="center",
                                    fontsize=10, zorder=4)
                self.frames[name] = {"x_axis": x_axis, "y_axis": y_axis, "origin": origin, "label": label}
                # labels in the frame's own axes: h ahead-left, f behind-right, g right of the wheel
                off = {"h": (-0.16, 0.2), "g": (0.12, -0.2), "f": (0.16, -0.2)}[kind]
                self._label_offsets[name] = np.array(off) * scale
        self.data = {}

    def artists(self) -> list:
        """Every matplotlib artist of the snake (links, axles, wheels, joints, frames)."""
        frame_artists = [a for art in self.frames.values() for a in art.values() if a is not None]
        return [*self.links, *self.axles, *self.wheels, self.joints, *frame_artists]

    def set_visible(self, visible: bool) -> None:
        """Show or hide every artist of the snake."""
        for artist in self.artists():
            artist.set_visible(visible)

    def update(self, alpha, g_body: SE2 | None = None) -> dict:
        """Redraw the snake at shape ``alpha`` with body pose ``g_body`` (identity by default).

        Args:
            alpha: one shape ``(N - 1,)``, radians.
            g_body: the body link's pose, an ``SE2`` or ``(x, y, theta)``.

        Returns:
            the drawn data (see :attr:`data`).

        Raises:
            ValueError: if ``alpha`` is not one shape of ``N - 1`` finite angles, or
                ``g_body`` not one pose.
        """
        where = "SnakeArtist.update"
        g = as_pose(g_body, where)
        a = _one_shape(self.snake, alpha, where)
        fr = self.snake.frames(a, g)
        n = self.snake.n_links
        links = np.array([[fr[f"f{i}"].translation(), fr[f"h{i}"].translation()] for i in range(1, n + 1)])
        for line, (f, h) in zip(self.links, links):
            line.set_data([f[0], h[0]], [f[1], h[1]])
        points, dirs = snake_geometry.axle_lines(self.snake, a, g)
        for k, line in enumerate(self.axles):
            p, d = points[k], dirs[k]
            ends = np.array([p - self.axle_extent * d, p + self.axle_extent * d])
            line.set_data(ends[:, 0], ends[:, 1])
        for w, patch in zip(self.snake.wheels, self.wheels):
            patch.set_xy(fr[f"g{w}"] @ self._wheel_outline)
        joints = np.array([fr[f"f{i}"].translation() for i in range(1, n)])
        self.joints.set_data(joints[:, 0], joints[:, 1])
        length = self.frame_length
        for name, art in self.frames.items():
            pose = fr[name]
            o = pose @ np.zeros(2)
            ex = pose @ np.array([length, 0.0])
            ey = pose @ np.array([0.0, length])
            art["x_axis"].set_data([o[0], ex[0]], [o[1], ex[1]])
            art["y_axis"].set_data([o[0], ey[0]], [o[1], ey[1]])
            art["origin"].set_data([o[0]], [o[1]])
            if art["label"] is not None:
                art["label"].set_position(tuple(pose @ self._label_offsets[name]))
        self.data = {"alpha": a.copy(), "g_body": g, "frames": fr, "links": links, "joints": joints,
                     "axle_points": points, "axle_directions": dirs}
        return self.data


def draw_snake(ax, snake: KinematicSnake, alpha, g_body=None, *, frames=(), axles: bool = False,
               **style) -> SnakeArtist:
    r"""Draw an N-link snake at shape ``alpha`` and body pose ``g_body`` on ``ax``.

    The links (front end ``h_i`` to rear end ``f_i``), a wheel on each wheeled link, the
    joints, and on request the named frames and the wheels' axle lines. Where everything
    lies is :meth:`~geomech.locomotion.snake.KinematicSnake.frames` of the model. The axes'
    limits are left alone (call ``ax.set_aspect("equal")`` and ``ax.autoscale_view()`` or
    set them).

    Args:
        ax: matplotlib axes.
        snake: the snake, any number of links.
        alpha: one shape ``(N - 1,)``, radians.
        g_body: the body link's pose, an ``SE2`` or ``(x, y, theta)`` (identity by default).
        frames: kinds of frame to draw, a subset of ``("h", "g", "f")`` (none by default).
        axles: draw the axle lines (off by default).
        **style: the other options of :class:`SnakeArtist` (``labels``, ``lw``,
            ``link_alpha``, ``color``, ``zorder``, ``frame_length``, ``axle_extent``).

    Returns:
        the :class:`SnakeArtist`; ``artist.update(alpha, g_body)`` redraws it in place and
        ``artist.data`` holds what was drawn.

    Example:
        >>> import matplotlib; matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> fig, ax = plt.subplots()
        >>> art = draw_snake(ax, KinematicSnake.paper(), [0.0, 0.0], (1.0, 0.0, 0.0))
        >>> art.data["links"][0].tolist()                     # link 1, rear end to front end
        [[1.5, 0.0], [2.5, 0.0]]
        >>> art.update([0.0, 0.0], (0.0, 0.0, np.pi / 2))["links"][0].round(12).tolist()
        [[0.0, 0.5], [0.0, 1.5]]
        >>> plt.close(fig)
    """
    where = "draw_snake"
    _require_axes(ax, where)
    require_instance(snake, KinematicSnake, "snake", where=where)
    a, g = _one_shape(snake, alpha, where), as_pose(g_body, where)
    artist = SnakeArtist(ax, snake, frames=frames, axles=axles, **style)
    artist.update(a, g)
    return artist


# ---------------------------------------------------------------------- the singular set
def _simplify(points: np.ndarray, tol: float) -> np.ndarray:
    """Ramer-Douglas-Peucker: keep the vertices farther than ``tol`` from the chords."""
    keep = np.zeros(len(points), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        d, rel = points[j] - points[i], points[i + 1:j] - points[i]
        chord = math.hypot(*d)
        dist = np.abs(d[0] * rel[:, 1] - d[1] * rel[:, 0]) / chord if chord > 0 else np.hypot(*rel.T)
        k = int(np.argmax(dist))
        if dist[k] > tol:
            keep[i + 1 + k] = True
            stack += [(i, i + 1 + k), (i + 1 + k, j)]
    return points[keep]


def singular_curves(snake: KinematicSnake, limit=_DEFAULT_LIMIT, *, joints=(1, 2), at=None,
                    resolution: int = 161) -> list:
    r"""The singular set ``D(alpha) = 0`` in a plane of shapes, as polylines (radians).

    ``D`` is :meth:`~geomech.locomotion.snake.KinematicSnake.constraint_determinant`, zero
    where the three wheel axles are concurrent (or parallel) and the connection has its pole.
    It is evaluated on a ``resolution x resolution`` grid of the plane (the joints ``joints``
    over ``at[joints] + [-limit, limit]^2``, the other joints at ``at``) and its zero level
    traced between the grid points (where ``D`` changes sign; a zero that touches without a
    change of sign is not found). Collinear vertices are merged (to ``1e-9 limit``), so a
    straight piece is one segment, and an open curve starts at its end with the smaller
    coordinates. For the paper's snake it is the diagonal ``alpha_1 = alpha_2``.

    Args:
        snake: a snake with exactly three wheels.
        limit: half-width of the plane's square, radians (as
            :func:`~geomech.locomotion.connection_fields.shape_grid`).
        joints: the two joints of the plane, numbered ``1..N - 1``.
        at: a shape ``(N - 1,)`` in the plane (default zero): the grid's centre and the fixed
            values of the other joints.
        resolution: grid points per side.

    Returns:
        a list of arrays ``(k, 2)``: ``(alpha_joints[0], alpha_joints[1])`` along each curve.

    Example:
        >>> [c.round(6).tolist() for c in singular_curves(KinematicSnake.paper(), 1.0)]
        [[[-1.0, -1.0], [1.0, 1.0]]]
    """
    import contourpy

    where = "singular_curves"
    _require_connection(snake, where)
    cols, base = _plane(snake, joints, at, where)
    resolution = positive_integer(resolution, "resolution", minimum=3, where=where)
    grid = connection_fields.shape_grid(limit, resolution, center=base[list(cols)])
    D = snake.constraint_determinant(_slice_shapes(grid, cols, base))
    lines = contourpy.contour_generator(grid[..., 0], grid[..., 1], D,
                                        line_type=contourpy.LineType.Separate).lines(0.0)
    tol = 1e-9 * float(limit)
    curves = []
    for line in lines:
        c = _simplify(np.asarray(line, dtype=float), tol)
        if not np.allclose(c[0], c[-1]) and tuple(c[-1]) < tuple(c[0]):
            c = c[::-1]
        curves.append(c)
    return curves


def draw_singular_set(ax, snake: KinematicSnake, limit=_DEFAULT_LIMIT, *, joints=(1, 2), at=None,
                      degrees: bool = True, resolution: int = 161, color=SINGULAR_COLOR, lw: float = 1.4,
                      ls="--", label: str | None = r"singular set $D = 0$", zorder: float = 3.0, **line_kw) -> list:
    r"""Draw the singular set ``D = 0`` of a plane of shapes (:func:`singular_curves`) as dashed lines.

    Args:
        ax: matplotlib axes (shape space, in degrees if ``degrees``).
        snake, limit, joints, at, resolution: as :func:`singular_curves`.
        degrees: draw in degrees (else radians).
        color, lw, ls, label, zorder: the lines' style (the label on the first curve); any other
            keyword argument goes to ``ax.plot``.

    Returns:
        the list of ``Line2D``, one per curve.
    """
    _require_axes(ax, "draw_singular_set")
    drawn = []
    for k, c in enumerate(singular_curves(snake, limit, joints=joints, at=at, resolution=resolution)):
        p = _plot_units(c, degrees)
        (line,) = ax.plot(p[:, 0], p[:, 1], color=color, lw=lw, ls=ls, zorder=zorder,
                          label=label if k == 0 else None, **line_kw)
        drawn.append(line)
    return drawn


# ---------------------------------------------------------------------- connection fields
class ConnectionFieldArtist:
    r"""A connection vector field drawn as arrows over a grid of shapes, redrawn in place by component.

    Row ``k`` of the local connection ``A(alpha)`` (paper eq. (119)), ``xi_k = A^k . alpha_dot``,
    on the ``n x n`` grid :func:`~geomech.locomotion.connection_fields.shape_grid` of the plane
    of the joints ``joints`` through the shape ``at``. For a two-joint snake with
    ``joints=(1, 2)`` the arrows are
    :func:`~geomech.locomotion.connection_fields.connection_field`; for more joints they are the
    entries ``(A_k,i, A_k,j)`` of the two plotted joints, with the other joints held at
    ``at`` (a slice: ``xi_k`` of a motion of those two joints only). The lengths are
    compressed by :func:`~geomech.locomotion.connection_fields.field_arrows` (the field is
    infinite on ``D = 0``, where it is NaN and drawn as no arrow) and drawn in the axes'
    units (``quiver(..., angles="xy", scale_units="xy", scale=1)``).

    Built by :func:`draw_connection_field` (see it for the arguments).

    Attributes:
        quiver: the ``Quiver``.
        singular: the ``Line2D`` of the singular set (empty if not drawn).
        grid: the plane's shapes ``(n, n, 2)``, radians (``grid[i, j] = (alpha_i[j], alpha_j[i])``).
        shapes: the full shapes ``(n, n, N - 1)``.
        connection: ``A`` on the grid, ``(n, n, 3, N - 1)``, NaN on the singular set.
        spacing: the grid spacing in the axes' units.
        data: what :meth:`update` drew last: ``"component"``, ``"grid"``, ``"field"``
            (raw, ``(n, n, 2)``) and ``"arrows"`` (drawn, ``(n, n, 2)``).
    """

    def __init__(self, ax, snake, component, limit, n, *, joints, at, degrees, saturation, singular, color,
                 width, zorder, labels, where, **quiver_kw):
        self.ax = _require_axes(ax, where)
        self.snake = _require_connection(snake, where)
        self._cols, base = _plane(snake, joints, at, where)
        self.joints = tuple(c + 1 for c in self._cols)
        n = positive_integer(n, "n", minimum=2, where=where)
        self.grid = connection_fields.shape_grid(limit, n, center=base[list(self._cols)])
        self.shapes = _slice_shapes(self.grid, self._cols, base)
        self.connection = snake.connection(self.shapes, singular="nan")
        self.degrees = bool(degrees)
        self.spacing = float(_plot_units(2.0 * float(limit) / (n - 1), self.degrees))
        self.saturation = saturation
        data = self._data(component)
        xy = _plot_units(self.grid, self.degrees)
        self.quiver = ax.quiver(xy[..., 0], xy[..., 1], data["arrows"][..., 0], data["arrows"][..., 1], color=color,
                                angles="xy", scale_units="xy", scale=1.0, width=width, zorder=zorder, **quiver_kw)
        self.data = data
        self.singular = []
        if singular is not False:
            style = {} if singular is True else dict(singular)
            self.singular = draw_singular_set(ax, snake, limit, joints=self.joints, at=base, degrees=self.degrees,
                                              **style)
        lo, hi = xy.min(axis=(0, 1)), xy.max(axis=(0, 1))
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        if labels:
            ax.set_xlabel(_joint_label(self.joints[0], self.degrees))
            ax.set_ylabel(_joint_label(self.joints[1], self.degrees))

    def _data(self, component) -> dict:
        k = connection_fields.component_index(component)
        field = self.connection[..., k, list(self._cols)]
        arrows = connection_fields.field_arrows(field, self.spacing, self.saturation)
        return {"component": connection_fields.COMPONENTS[k], "grid": self.grid, "field": field, "arrows": arrows}

    def update(self, component) -> dict:
        """Redraw the arrows as the field of another component (``"x"``, ``"y"``, ``"theta"`` or 0-2).

        Returns:
            the drawn data (see :attr:`data`).
        """
        self.data = self._data(component)
        a = self.data["arrows"]
        self.quiver.set_UVC(a[..., 0], a[..., 1])
        return self.data

    def artists(self) -> list:
        """The quiver and the lines of the singular set."""
        return [self.quiver, *self.singular]


def draw_connection_field(ax, snake: KinematicSnake, component, limit=_DEFAULT_LIMIT, n: int = 25, *,
                          joints=(1, 2), at=None, degrees: bool = True, saturation: float | None = None,
                          singular=True, color=ARROW_COLOR, width: float = 0.0035, zorder: float = 2.0,
                          labels: bool = True, **quiver_kw) -> ConnectionFieldArtist:
    r"""Draw the connection vector field of one body-velocity component over a square of shapes.

    The arrow at a shape ``alpha`` is row ``component`` of the local connection ``A(alpha)``
    (``xi = A(alpha) alpha_dot``, paper eq. (119)), so the body velocity ``xi_k`` of a motion
    through ``alpha`` is the dot product of the arrow with ``alpha_dot``; the singular set
    ``D = 0``, where ``A`` is infinite, is dashed. Sets the axes' limits to the square, an
    equal aspect and the labels ``alpha_i (deg)``.

    Two-joint snakes (three links) draw their whole shape plane; for more joints the plane
    through ``at`` of the joints ``joints`` (the other joints fixed at their values in
    ``at``), with the two entries of row ``k`` that those joints multiply.

    Args:
        ax: matplotlib axes.
        snake: a snake with exactly three wheels (a local connection).
        component: ``"x"``, ``"y"``, ``"theta"`` (or 0, 1, 2).
        limit: half-width of the square of shapes, radians (``at[joints] + [-limit, limit]^2``).
        n: grid points per side.
        joints: the two joints drawn across and up, numbered ``1..N - 1``.
        at: a shape ``(N - 1,)``: the square's centre and the other joints' values (default zero).
        degrees: draw shape space in degrees (else radians).
        saturation: the arrow length at which arrows saturate (see
            :func:`~geomech.locomotion.connection_fields.field_arrows`; default their median).
        singular: True to dash the singular set, False not to, or a dict of its style for
            :func:`draw_singular_set` (``label``, ``lw``, ``color``, ...).
        color, width, zorder: the arrows' style; any other keyword argument goes to
            ``ax.quiver``.
        labels: label the axes ``alpha_i``.

    Returns:
        the :class:`ConnectionFieldArtist`; ``artist.update(component)`` switches the
        component in place, ``artist.data`` holds what was drawn.

    Raises:
        TypeError: if ``ax`` is not an ``Axes`` or ``snake`` not a ``KinematicSnake``.
        ValueError: a snake without exactly three wheels, an unknown component, bad
            ``joints`` or ``at``, a ``limit`` that leaves ``|alpha_i| < pi``.

    Example:
        >>> import matplotlib; matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> fig, ax = plt.subplots()
        >>> field = draw_connection_field(ax, KinematicSnake.paper(), "x", limit=1.0, n=5)
        >>> field.data["field"][0, 4].round(6)        # A_x at alpha = (1, -1)
        array([0.297099, 0.297099])
        >>> [c.get_xydata().round(6).tolist() for c in field.singular]   # the diagonal, in degrees
        [[[-57.29578, -57.29578], [57.29578, 57.29578]]]
        >>> plt.close(fig)
    """
    return ConnectionFieldArtist(ax, snake, component, limit, n, joints=joints, at=at, degrees=degrees,
                                 saturation=saturation, singular=singular, color=color, width=width, zorder=zorder,
                                 labels=labels, where="draw_connection_field", **quiver_kw)


# ---------------------------------------------------------------------- gaits
def draw_gait(ax, gait: Gait, color=GAIT_COLOR, points: bool = True, label=None, samples: int = 256,
              arrows: int = 3, *, joints=(1, 2), degrees: bool = True) -> dict:
    r"""Draw a periodic gait's loop in a plane of shapes, with arrows for its sense and the points 1-5.

    The loop is :func:`~geomech.locomotion.connection_fields.gait_curve` (one period, closed),
    the points those of :func:`~geomech.locomotion.connection_fields.gait_points` (``t = 0,
    T/4, T/2, 3T/4``; point 5 is point 1 a period later). A gait of more than two shape
    variables is drawn projected on the joints ``joints``.

    Args:
        ax: matplotlib axes.
        gait: a periodic :class:`~geomech.locomotion.gaits.Gait`.
        color: its colour.
        points: mark and label the points 1-4.
        label: the legend label of the loop.
        samples: points along the loop.
        arrows: arrows along the loop for its sense.
        joints: the two shape variables drawn across and up, numbered from 1.
        degrees: draw in degrees (else radians).

    Returns:
        dict of artists ``"line"``, ``"arrows"`` (list), ``"points"`` (Line2D or None),
        ``"labels"`` (list of Text) and the data ``"t"``, ``"alpha"``, ``"points_t"``,
        ``"points_alpha"`` (radians, every shape variable).

    Example:
        >>> import matplotlib; matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> import geomech
        >>> fig, ax = plt.subplots()
        >>> d = draw_gait(ax, geomech.paper_gait("25deg"))
        >>> np.degrees(d["points_alpha"][1]).round(3)          # point 2, at t = T/4
        array([ 40.   , -36.252])
        >>> plt.close(fig)
    """
    where = "draw_gait"
    _require_axes(ax, where)
    require_instance(gait, Gait, "gait", where=where)
    t, a = connection_fields.gait_curve(gait, samples)
    i, j = _columns(joints, gait.n_shape, where)
    curve = _plot_units(a[:, [i, j]], degrees)
    (line,) = ax.plot(curve[:, 0], curve[:, 1], color=color, lw=2.2, label=label, zorder=4)
    arrow_artists = []
    for k in range(arrows):
        m = int((k + 0.15) * samples / arrows)
        arrow_artists.append(ax.annotate("", xy=curve[m + 1], xytext=curve[m - 1],
                                         arrowprops=dict(arrowstyle="-|>", color=color, lw=2, mutation_scale=16),
                                         zorder=5))
    out = {"line": line, "arrows": arrow_artists, "points": None, "labels": [], "t": t, "alpha": a}
    tp, ap = connection_fields.gait_points(gait)
    out["points_t"], out["points_alpha"] = tp, ap
    if points:
        pd = _plot_units(ap[:, [i, j]], degrees)
        (marks,) = ax.plot(pd[:4, 0], pd[:4, 1], "o", color="black", ms=5, zorder=6)
        out["points"] = marks
        centre = curve.mean(axis=0)
        offset = 7.0 if degrees else math.radians(7.0)
        for k in range(4):
            d = pd[k] - centre
            d = d / (np.linalg.norm(d) + 1e-12) * offset
            out["labels"].append(ax.annotate("1, 5" if k == 0 else str(k + 1), pd[k], xytext=(pd[k] + d), fontsize=9,
                                             ha="center", va="center", zorder=7,
                                             bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8)))
    return out
