"""Figures of the chapter "Local velocities and the local connection".

* :func:`axle_figure`: the wheel axle lines of a regular shape (they meet pairwise in three
  points) and of a shape on the singular set (the snake is a circular arc and the three
  axles meet at its centre, about which the frozen snake can rotate).
* :func:`determinant_map`: the paper's ``D(alpha)`` (eq. (120)) and the size of the local
  connection ``A(alpha)`` over shape space, with the singular set and the paper's gait.
* :func:`crossing_figure`: along the paper's gait, ``D`` and the Cramer numerator
  ``N(alpha) alpha_dot`` vanish together, so the body velocity stays finite.

All data are computed by :class:`~geomech.locomotion.snake.KinematicSnake` and :mod:`geomech_book.demos.snake_geometry`
and attached to the returned figure. Colours: Okabe-Ito; the diverging map is ``PuOr``
and the sequential one ``cividis``, both readable with colour-vision deficiencies.
"""

from __future__ import annotations

import numpy as np

from geomech.validation import require_instance
from geomech_book.demos import snake_geometry
from geomech.locomotion.gaits import paper_gait
from geomech_book.plotting import pyplot, OKABE_ITO, new_axes
from geomech.locomotion.snake import KinematicSnake
from geomech_book.drawing import SnakeArtist, draw_singular_set

__all__ = ["axle_figure", "determinant_map", "crossing_figure", "REGULAR_SHAPE", "SINGULAR_SHAPE"]

#: The regular shape ``(alpha_1, alpha_2)`` of :func:`axle_figure`, off the diagonal.
REGULAR_SHAPE = (1.0, 0.5)
#: The singular shape of :func:`axle_figure`, on the diagonal ``alpha_1 = alpha_2`` (``D = 0``).
SINGULAR_SHAPE = (0.75, 0.75)
_MARK = OKABE_ITO["black"]



def _paper_D(snake: KinematicSnake, alpha):
    """The paper's D of eq. (120): det(P_xi) divided by L/2 (the snake's mean half-length)."""
    return snake.constraint_determinant(alpha) / (0.5 * float(np.mean(snake.link_lengths)))


def axle_figure(snake: KinematicSnake | None = None, regular=REGULAR_SHAPE, singular=SINGULAR_SHAPE,
                velocity_scale: float = 0.6):
    r"""The wheel axle lines off and on the singular set ``D = 0``.

    Left panel, shape ``regular``: the three axle lines meet pairwise in three distinct
    points (a triangle, shaded); ``D != 0`` and the wheels allow no motion of the frozen
    snake. Right panel, shape ``singular`` (``alpha_1 = alpha_2`` for the paper's snake):
    the snake lies on a circular arc (dashed, through its joints and tips), the three axle
    lines meet at the arc's centre, and the frozen snake can rotate about that point: the
    arrows are the wheel velocities of that rotation
    (:func:`geomech_book.demos.snake_geometry.frozen_shape_motion`), each along its link.

    Args:
        snake: a snake with three wheels (the paper's by default).
        regular: a shape off the singular set.
        singular: a shape on it.
        velocity_scale: drawn length of the unit rotation's wheel velocities, per unit speed.

    Returns:
        a ``Figure``; ``fig.data["regular"]`` has ``alpha``, ``D``, ``intersections``;
        ``fig.data["singular"]`` also ``arc_centre``, ``xi`` (the frozen-shape body
        velocity), ``centre_of_rotation`` and ``wheel_velocities``.
    """
    where = "axle_figure"
    snake = KinematicSnake.paper() if snake is None else require_instance(snake, KinematicSnake, "snake", where=where)
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10.5, 5.4))
    data = {}
    for ax, key, alpha in ((axes[0], "regular", regular), (axes[1], "singular", singular)):
        a = np.asarray(alpha, dtype=float)
        art = SnakeArtist(ax, snake, frames=("g",), labels=False)
        drawn = art.update(a)
        inter = snake_geometry.axle_intersections(snake, a)
        d = {"alpha": a, "D": float(_paper_D(snake, a)), "intersections": inter, "frames": drawn["frames"]}
        pts = np.array([p for p in inter.values() if np.all(np.isfinite(p))])
        if key == "regular":
            if len(pts) == 3:
                ax.fill(pts[:, 0], pts[:, 1], color=OKABE_ITO["yellow"], alpha=0.35, zorder=0.5)
            ax.plot(pts[:, 0], pts[:, 1], "x", color=_MARK, ms=8, mew=2, zorder=5,
                    label="pairwise meeting points of the axles")
            title = (rf"$\alpha = ({a[0]:.2f}, {a[1]:.2f})$, $D = {d['D']:.2f}$: the axles meet in three points")
        else:
            fr = drawn["frames"]
            tips = [fr["h1"].translation(), fr["f1"].translation(), fr["f2"].translation()]
            centre = snake_geometry.circumcentre(*tips)
            radius = float(np.linalg.norm(tips[0] - centre))
            phi = np.linspace(0, 2 * np.pi, 200)
            ax.plot(centre[0] + radius * np.cos(phi), centre[1] + radius * np.sin(phi), color="0.55", lw=0.9,
                    ls="--", zorder=0.8, label="circle through the joints and tips")
            xi = snake_geometry.frozen_shape_motion(snake, a)
            cor = snake_geometry.frozen_shape_centre(snake, a)
            wv = snake_geometry.wheel_velocities(snake, a, xi, np.zeros(snake.n_joints))
            ax.quiver(wv["points"][:, 0], wv["points"][:, 1], velocity_scale * wv["world"][:, 0],
                      velocity_scale * wv["world"][:, 1], angles="xy", scale_units="xy", scale=1,
                      color=OKABE_ITO["vermillion"], width=0.006, zorder=6,
                      label="wheel velocities of the rotation (frozen shape)")
            ax.plot(*pts.mean(axis=0), "*", color=_MARK, ms=14, zorder=5, label="common point of the three axles")
            d.update({"arc_centre": centre, "arc_radius": radius, "xi": xi, "centre_of_rotation": cor,
                      "wheel_velocities": wv})
            title = (rf"$\alpha_1 = \alpha_2 = {a[0]:.2f}$, $D = {abs(d['D']):.0f}$: "
                     "one meeting point, the arc's centre")
        allpts = np.vstack([pts, np.array([p.translation() for p in drawn["frames"].values()])])
        lo, hi = allpts.min(axis=0) - 0.45, allpts.max(axis=0) + 0.45
        c, half = 0.5 * (lo + hi), 0.5 * max(hi - lo)
        new_axes(ax, limits=(c[0] - half, c[0] + half, c[1] - half, c[1] + half))
        ax.set_title(title, fontsize=10)
        ax.plot([], [], color="0.3", lw=1.1, ls=":", label="wheel axle lines")
        ax.legend(loc="lower left", fontsize=7.5, framealpha=0.9)
        data[key] = d
    fig.tight_layout()
    fig.snake = snake
    fig.data = data
    plt.close(fig)
    return fig


def determinant_map(snake: KinematicSnake | None = None, n: int = 201, extent: float = 2.8, phase: str = "25deg"):
    r"""``D(alpha)`` and ``log10 |A(alpha)|`` over shape space, with the singular set and the gait.

    Left: the paper's ``D`` of eq. (120) (``det(P_xi)`` divided by ``L/2``) on a diverging
    map centred at 0; its zero set (black dashed) is the diagonal ``alpha_1 = alpha_2``.
    Right: the Frobenius norm of the local connection ``A(alpha)`` (paper eq. (119)), on a
    log scale; it blows up on the diagonal. Both panels show the paper's gait (121) (the
    closed curve) and the two points where it crosses the diagonal. The singular set is drawn
    by :func:`~geomech_book.drawing.draw_singular_set` (the zero set of ``D``, whatever the
    snake).

    Args:
        snake: a snake with three wheels and two joints (the paper's by default).
        n: grid points per axis (odd ``n`` puts grid points on the diagonal, masked there).
        extent: the grid covers ``[-extent, extent]^2`` radians (``extent < pi``).
        phase: the gait's phase reading (see :func:`~geomech.locomotion.gaits.paper_gait`).

    Returns:
        a ``Figure`` with ``fig.grid`` (1-D, radians), ``fig.D`` and ``fig.norm_A`` (``(n, n)``,
        row ``i`` is ``alpha_2 = grid[i]``, NaN on the singular set), ``fig.gait_alpha``
        (``(T, 2)``) and ``fig.crossings`` (times ``(k,)`` and shapes ``(k, 2)``).
    """
    where = "determinant_map"
    snake = KinematicSnake.paper() if snake is None else require_instance(snake, KinematicSnake, "snake", where=where)
    if snake.n_joints != 2:
        raise ValueError(f"{where}: argument 'snake' must have two joints (a map over a plane), got {snake.n_joints}")
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 11:
        raise ValueError(f"{where}: argument 'n' must be an integer >= 11, got {n!r}")
    if not (0 < extent < np.pi):
        raise ValueError(f"{where}: argument 'extent' must be in (0, pi), got {extent!r}")
    grid = np.linspace(-extent, extent, int(n))
    a1, a2 = np.meshgrid(grid, grid)
    shapes = np.stack([a1, a2], axis=-1)
    D = _paper_D(snake, shapes)
    A = snake.connection(shapes, singular="nan")
    norm_A = np.linalg.norm(A, axis=(-2, -1))
    D_plot = np.where(np.isfinite(norm_A), D, np.nan)
    gait = paper_gait(phase)
    t = np.linspace(0.0, gait.period, 400)
    g_alpha = gait.alpha(t)
    traj = snake.simulate(gait, periods=1, steps_per_period=256)
    crossings = np.asarray(traj.singular_crossings)
    c_alpha = gait.alpha(crossings) if crossings.size else np.zeros((0, 2))

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.9))
    deg = np.degrees
    ext = [deg(-extent), deg(extent), deg(-extent), deg(extent)]
    vmax = float(np.nanmax(np.abs(D_plot)))
    im0 = axes[0].imshow(D_plot, origin="lower", extent=ext, cmap="PuOr", vmin=-vmax, vmax=vmax, aspect="equal")
    fig.colorbar(im0, ax=axes[0], shrink=0.85, label=r"$D(\alpha)$ (paper eq. (120))")
    im1 = axes[1].imshow(np.log10(norm_A), origin="lower", extent=ext, cmap="cividis", aspect="equal")
    fig.colorbar(im1, ax=axes[1], shrink=0.85, label=r"$\log_{10} \Vert \mathbb{A}(\alpha) \Vert$")
    for ax, title in ((axes[0], r"$D(\alpha)$: its zero set is the diagonal"),
                      (axes[1], r"$\Vert \mathbb{A}(\alpha) \Vert$ blows up on the diagonal")):
        singular = draw_singular_set(ax, snake, extent, color="black", lw=1.3, zorder=2,
                                     label=r"singular set $D = 0$")
        if singular and all(np.allclose(ln.get_xdata(), ln.get_ydata()) for ln in singular):
            singular[0].set_label(r"singular set $\alpha_1 = \alpha_2$")
        ax.plot(deg(g_alpha[:, 0]), deg(g_alpha[:, 1]), color=OKABE_ITO["green"], lw=2.0,
                label=f"paper's gait (121), phase {phase}")
        ax.plot(deg(c_alpha[:, 0]), deg(c_alpha[:, 1]), "o", mfc="white", mec="black", ms=7, mew=1.5,
                label="gait crosses the singular set")
        ax.set_xlabel(r"$\alpha_1$ (degrees)")
        ax.set_ylabel(r"$\alpha_2$ (degrees)")
        ax.set_title(title, fontsize=10)
        ax.legend(loc="lower right", fontsize=7.5, framealpha=0.9)
    fig.tight_layout()
    fig.snake = snake
    fig.grid = grid
    fig.D = D_plot
    fig.norm_A = norm_A
    fig.gait_alpha = g_alpha
    fig.crossings = (crossings, c_alpha)
    plt.close(fig)
    return fig


def crossing_figure(snake: KinematicSnake | None = None, phase: str = "25deg", steps_per_period: int = 512):
    r"""Along the paper's gait, ``D`` and the numerator ``N alpha_dot`` vanish at the same times.

    The connection is ``A = N / D`` (Cramer's rule, :meth:`~geomech.locomotion.snake.KinematicSnake.connection_parts`).
    Top: ``D(alpha(t))`` and the two non-zero components of ``N(alpha(t)) alpha_dot(t)``; at
    each crossing of the singular set (vertical lines) all three vanish, because there
    ``alpha_dot_1 + alpha_dot_2 = 0``. Bottom: the body velocity ``xi(t)`` of the simulated
    motion (:meth:`~geomech.locomotion.snake.KinematicSnake.simulate`, which takes the limit at the crossings): finite
    and smooth.

    Args:
        snake: the paper's snake by default.
        phase: the gait's phase reading.
        steps_per_period: simulation steps.

    Returns:
        a ``Figure`` with ``fig.t``, ``fig.D``, ``fig.numerator`` (``(T, 3)``), ``fig.xi``
        (``(T, 3)``), ``fig.crossings`` and ``fig.rate_sums`` (``alpha_dot_1 + alpha_dot_2`` at the
        crossings).
    """
    where = "crossing_figure"
    snake = KinematicSnake.paper() if snake is None else require_instance(snake, KinematicSnake, "snake", where=where)
    gait = paper_gait(phase)
    traj = snake.simulate(gait, periods=1, steps_per_period=steps_per_period)
    t = traj.t
    num, det = snake.connection_parts(traj.alpha)
    D = det / (0.5 * float(np.mean(snake.link_lengths)))
    N = np.einsum("...ij,...j->...i", num, traj.alpha_dot) / (0.5 * float(np.mean(snake.link_lengths)))
    crossings = np.asarray(traj.singular_crossings)
    rate_sums = gait.alpha_dot(crossings).sum(axis=-1) if crossings.size else np.zeros(0)
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(8.5, 5.6), sharex=True)
    axes[0].plot(t, D, color="black", lw=1.8, label=r"$D(\alpha(t))$")
    axes[0].plot(t, N[:, 0], color=OKABE_ITO["blue"], lw=1.5, ls="--", label=r"$(N\dot\alpha)_x$")
    axes[0].plot(t, N[:, 2], color=OKABE_ITO["vermillion"], lw=1.5, ls="-.", label=r"$(N\dot\alpha)_\theta$")
    axes[0].set_ylabel("numerator and denominator")
    axes[1].plot(t, traj.xi[:, 0], color=OKABE_ITO["blue"], lw=1.8, label=r"$\xi_x$")
    axes[1].plot(t, traj.xi[:, 1], color=OKABE_ITO["green"], lw=1.8, ls=":", label=r"$\xi_y$")
    axes[1].plot(t, traj.xi[:, 2], color=OKABE_ITO["vermillion"], lw=1.8, ls="-.", label=r"$\xi_\theta$")
    axes[1].set_ylabel(r"body velocity $\xi = \mathbb{A}\dot\alpha$")
    axes[1].set_xlabel("$t$ (s)")
    for ax in axes:
        ax.axhline(0.0, color="0.5", lw=0.6)
        for tc in crossings:
            ax.axvline(tc, color="0.35", lw=1.0, ls=":")
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.legend(loc="upper right", fontsize=8, ncol=3, framealpha=0.9)
    axes[0].set_title(f"The paper's gait (121), phase {phase}: crossings of $D = 0$ (dotted) are removable",
                      fontsize=10)
    fig.tight_layout()
    fig.snake = snake
    fig.t = t
    fig.D = D
    fig.numerator = N
    fig.xi = np.asarray(traj.xi)
    fig.crossings = crossings
    fig.rate_sums = rate_sums
    plt.close(fig)
    return fig
