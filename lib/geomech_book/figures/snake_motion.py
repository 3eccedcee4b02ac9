r"""Figures of the chapter "Simulating the snake's motion": the paper's Figures 13 and 14.

Every function simulates with :meth:`~geomech.locomotion.snake.KinematicSnake.simulate` (Magnus, order 6) and attaches
what it computed to the figure as ``fig.data`` for the tests. Both readings of the paper's
phase are shown (:data:`geomech_book.figures.snake_gaits.PHASES`); the points 1-5 are the times
``0, T/4, T/2, 3T/4, T`` of one period (:func:`geomech.locomotion.connection_fields.gait_points`).
"""

from __future__ import annotations

import numpy as np

from geomech.locomotion import connection_fields
from geomech_book.demos import motion as motion_demos
from geomech.locomotion.gaits import Gait
from geomech_book.plotting import pyplot, OKABE_ITO
from geomech.locomotion.snake import KinematicSnake
from geomech_book.drawing import SnakeArtist, link_segments
from geomech_book.figures.snake_gaits import PHASE_LABELS, PHASES, paper_gaits

__all__ = [
    "figure13",
    "figure14",
    "convergence_figure",
    "singular_crossing_figure",
    "lateral_velocity_figure",
    "multi_cycle_figure",
    "crawl_animation",
]

READING_COLORS = {"25deg": OKABE_ITO["blue"], "25rad": OKABE_ITO["orange"]}
READING_STYLES = {"25deg": "-", "25rad": "--"}



def _point_times_index(tr, n_points=5):
    m = tr.steps_per_period
    if m % (n_points - 1):
        raise ValueError(f"steps_per_period must be a multiple of {n_points - 1} to hit the points exactly, got {m}")
    return np.arange(n_points) * (m // (n_points - 1))


def _r(v, digits=3):
    """Round for display, without a negative zero."""
    r = round(float(v), digits)
    return 0.0 if r == 0 else r


def figure13(phases=PHASES, snake: KinematicSnake | None = None, steps_per_period: int = 512,
             row_spacing: float = 0.9):
    r"""Paper Figure 13, reproduced: the snake at the points 1-5 and the path of its middle link.

    One panel per phase reading, drawn as a film strip: row ``k`` shows the snake at point
    ``k`` (``t = 0, T/4, T/2, 3T/4, T``) at its true world pose shifted down by
    ``(k - 1) row_spacing`` (the true lateral excursions are only a few hundredths of ``L``,
    so the five poses would otherwise lie on top of each other), with the whole path of the
    middle (vermillion) link's centre over the cycle (thin grey) and its part up to that
    instant (thick black). The dotted vertical line is the start position.

    Returns:
        the Figure; ``fig.data[reading]`` holds ``"trajectory"`` (a :class:`~geomech.locomotion.reconstruction.Trajectory`),
        ``"points_t"`` ``(5,)``, ``"poses"`` (``SE2`` of batch ``(5, 3)``, the link centres, true
        world poses), ``"segments"`` (five ``(3, 2, 2)`` link segments,
        :func:`~geomech_book.drawing.link_segments`, true world coordinates) and ``"row_offsets"`` ``(5,)``.
    """
    from geomech.se2 import SE2

    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    gaits = paper_gaits(phases)
    fig, axes = plt.subplots(1, len(gaits), figsize=(5.2 * len(gaits), 6.0), squeeze=False, sharey=True)
    data = {}
    for ax, (label, gait) in zip(axes[0], gaits.items()):
        tr = snake.simulate(gait, periods=1, steps_per_period=steps_per_period)
        idx = _point_times_index(tr)
        offsets = -row_spacing * np.arange(len(idx))
        segs = []
        for k, (i, off) in enumerate(zip(idx, offsets)):
            shift = SE2.from_xy_theta(0.0, off, 0.0)
            SnakeArtist(ax, snake, frames=(), axles=False, lw=3.5, link_alpha=1.0, zorder=4).update(
                tr.alpha[i], shift @ tr.g[i])
            segs.append(link_segments(snake, tr.alpha[i], tr.g[i]))
            ax.plot(tr.x, tr.y + off, color="0.55", lw=0.9, zorder=5)
            ax.plot(tr.x[: i + 1], tr.y[: i + 1] + off, color="black", lw=2.0, zorder=5)
            ax.plot([tr.x[i]], [tr.y[i] + off], "o", color="black", ms=4, zorder=6)
            ax.text(-2.05, off + 0.18, f"{k + 1}: $t$ = {tr.t[i]:.2f} s", fontsize=8, va="bottom")
        ax.axvline(0.0, color="0.4", lw=0.8, ls=":")
        ax.set_aspect("equal")
        ax.grid(True, lw=0.4, alpha=0.4)
        ax.set_xlabel("$x$ (world, units of $L$)")
        ax.set_yticks(offsets)
        ax.set_yticklabels([f"point {k + 1}" for k in range(len(idx))], fontsize=8)
        ax.set_ylim(offsets[-1] - 0.6, 0.6)
        ax.set_xlim(-2.1, 2.6)
        d = tr.net_displacement()
        ax.set_title(f"{PHASE_LABELS.get(label, label)}\nnet displacement per cycle ({_r(d[0])}, {_r(d[1])}, {_r(d[2])})", fontsize=10)
        data[label] = {"trajectory": tr, "points_t": tr.t[idx], "poses": tr.link_poses[idx], "segments": segs,
                       "row_offsets": offsets}
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def figure14(phases=PHASES, snake: KinematicSnake | None = None, periods: int = 2, steps_per_period: int = 512):
    r"""Paper Figure 14, reproduced: ``x(t)``, ``y(t)`` and ``theta(t)`` of the body frame.

    Three stacked panels, both readings in each (solid and dashed), the first period shaded;
    the ``y`` panel also shows the paper's claim ``y = 0``.

    Returns:
        the Figure; ``fig.data[reading]`` is the :class:`~geomech.locomotion.reconstruction.Trajectory`.
    """
    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    gaits = paper_gaits(phases)
    fig, axes = plt.subplots(3, 1, figsize=(9.0, 7.0), sharex=True)
    data = {}
    T = None
    for label, gait in gaits.items():
        tr = snake.simulate(gait, periods=periods, steps_per_period=steps_per_period)
        T = gait.period
        for ax, values in zip(axes, (tr.x, tr.y, np.degrees(tr.theta))):
            ax.plot(tr.t, values, color=READING_COLORS.get(label, "0.3"), ls=READING_STYLES.get(label, "-"),
                    lw=1.8, label=PHASE_LABELS.get(label, label))
        data[label] = tr
    axes[1].axhline(0.0, color="0.3", lw=1.0, ls=":", label="the paper's claim $y = 0$")
    for ax, lab in zip(axes, ("$x$ ($L$)", "$y$ ($L$)", r"$\theta$ (deg)")):
        ax.axvspan(0.0, T, color=OKABE_ITO["green"], alpha=0.1, lw=0)
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.set_ylabel(lab)
    axes[0].legend(loc="upper left", fontsize=8)
    axes[1].legend(loc="upper left", fontsize=8)
    axes[-1].set_xlabel("time $t$ (s); one period $2\\pi$ s shaded")
    axes[-1].set_xlim(0, periods * T)
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def convergence_figure(study: dict | None = None, snake: KinematicSnake | None = None, gait: Gait | None = None):
    r"""Log-log plot of the global error after one period versus steps (RKMK4 and Lie-Euler).

    Args:
        study: a result of :func:`geomech_book.demos.motion.convergence_study` (computed for the
            paper's gait, 25 degrees, if None).

    Returns:
        the Figure; ``fig.data`` is the study.
    """
    plt = pyplot()
    if study is None:
        snake = KinematicSnake.paper() if snake is None else snake
        gait = paper_gaits(("25deg",))["25deg"] if gait is None else gait
        study = motion_demos.convergence_study(snake, gait, steps=(8, 16, 32, 64, 128, 256, 512), reference_steps=8192)
    s = study["steps"]
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    styles = {"RKMK4": (OKABE_ITO["blue"], "o"), "Lie-Euler": (OKABE_ITO["vermillion"], "s")}
    for name, err in study["errors"].items():
        col, mk = styles.get(name, ("0.3", "^"))
        ax.loglog(s, err, mk + "-", color=col, lw=1.6, label=f"{name}: observed order {study['order'][name]:.2f}")
    for p, ls in ((1, ":"), (4, "--")):
        e0 = study["errors"]["RKMK4" if p == 4 else "Lie-Euler"][0]
        ax.loglog(s, e0 * (s / s[0]) ** (-p), ls, color="0.5", lw=1, label=f"slope $-{p}$")
    ax.set_xlabel("steps per period $M$ (step $h = 2\\pi / M$)")
    ax.set_ylabel(r"error of $g(T)$, $\max|g_M(T) - g_{\mathrm{ref}}(T)|$")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.data = study
    plt.close(fig)
    return fig


def singular_crossing_figure(phase: str = "25deg", snake: KinematicSnake | None = None, steps_per_period: int = 512):
    r"""The body velocity along the gait next to the determinant ``D``: finite through ``D = 0``.

    Top: ``D(alpha(t))`` (the paper's ``D`` times ``L/2``) and ``d/dt (alpha_1 - alpha_2)``;
    bottom: ``xi_x`` and ``xi_theta``. The crossing times found by the simulation are marked.

    Returns:
        the Figure; ``fig.data`` holds ``"trajectory"``, ``"D"`` ``(T,)`` and ``"crossings"``.
    """
    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    gait = paper_gaits((phase,))[phase]
    tr = snake.simulate(gait, periods=1, steps_per_period=steps_per_period)
    D = snake.constraint_determinant(tr.alpha)
    fig, axes = plt.subplots(2, 1, figsize=(8.0, 5.0), sharex=True)
    axes[0].plot(tr.t, D, color="0.2", lw=1.8, label=r"$D(\alpha(t))$")
    axes[0].plot(tr.t, tr.alpha_dot[:, 0] + tr.alpha_dot[:, 1], color=OKABE_ITO["green"], lw=1.5, ls="--",
                 label=r"$\dot\alpha_1 + \dot\alpha_2$")
    axes[1].plot(tr.t, tr.xi[:, 0], color=OKABE_ITO["blue"], lw=1.8, label=r"$\xi_x$")
    axes[1].plot(tr.t, tr.xi[:, 2], color=OKABE_ITO["vermillion"], lw=1.8, ls="--", label=r"$\xi_\theta$")
    for ax in axes:
        for tc in tr.singular_crossings:
            ax.axvline(tc, color="0.4", lw=1, ls=":")
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.legend(fontsize=8, loc="upper right")
    axes[0].set_title(f"{PHASE_LABELS.get(phase, phase)}: crossings of $D = 0$ (dotted) at t = "
                      + ", ".join(f"{t:.3f}" for t in tr.singular_crossings) + " s", fontsize=10)
    axes[1].set_xlabel("time $t$ (s)")
    axes[1].set_ylabel("body velocity")
    axes[0].set_ylabel("length units / rad/s")
    fig.tight_layout()
    fig.data = {"trajectory": tr, "D": D, "crossings": tr.singular_crossings}
    plt.close(fig)
    return fig


def lateral_velocity_figure(trajectory, frames=("g1", "g2", "g3", "h1", "f3")):
    r"""Sideways velocities (along each frame's own ``y`` axis) of the wheels and of the snake's ends.

    Log scale of ``|v_lateral|`` from :func:`geomech_book.demos.motion.lateral_velocities`.

    Returns:
        the Figure; ``fig.data`` holds ``"t"`` and ``"lateral"`` (name -> array).
    """
    plt = pyplot()
    t, lat = motion_demos.lateral_velocities(trajectory, frames)
    fig, ax = plt.subplots(figsize=(8.0, 3.8))
    colors = [OKABE_ITO["blue"], OKABE_ITO["vermillion"], OKABE_ITO["green"], OKABE_ITO["orange"], OKABE_ITO["purple"]]
    names = {"g1": "wheel of link 1", "g2": "wheel of link 2 (body)", "g3": "wheel of link 3",
             "h1": "front tip $h_1$ (no wheel)", "f3": "rear tip $f_3$ (no wheel)"}
    for (name, v), col in zip(lat.items(), colors * 2):
        ax.semilogy(t, np.maximum(np.abs(v), 1e-18), color=col, lw=1.3, ls="-" if name.startswith("g") else "--",
                    label=names.get(name, name))
    ax.set_xlabel("time $t$ (s)")
    ax.set_ylabel("|lateral velocity| ($L$/s)")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(fontsize=7, ncol=2, loc="center right")
    fig.tight_layout()
    fig.data = {"t": t, "lateral": lat}
    plt.close(fig)
    return fig


def multi_cycle_figure(snake: KinematicSnake, gait: Gait, periods: int = 3, steps_per_period: int = 256,
                       title: str | None = None):
    r"""The body link's path over several cycles, the snake drawn at the start of every cycle.

    Returns:
        the Figure; ``fig.data`` holds ``"trajectory"`` and ``"cycle_poses"`` (``SE2``, batch
        ``(periods + 1,)``).
    """
    plt = pyplot()
    tr = snake.simulate(gait, periods=periods, steps_per_period=steps_per_period)
    gk = motion_demos.cycle_poses(tr)
    m = steps_per_period
    fig, ax = plt.subplots(figsize=(9.0, 4.0))
    for k in range(periods + 1):
        SnakeArtist(ax, snake, frames=(), axles=False, lw=3.0, link_alpha=1.0, zorder=3).update(
            tr.alpha[k * m], tr.g[k * m])
    ax.plot(tr.x, tr.y, color=OKABE_ITO["vermillion"], lw=1.3, label=f"path of the body link's centre $g_{snake.body_link}$")
    p = gk.translation()
    ax.plot(p[:, 0], p[:, 1], "o", color="black", ms=4, label="$g(kT)$, $k = 0, 1, \\ldots$")
    ax.set_aspect("equal")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_xlabel("$x$ (world)")
    ax.set_ylabel("$y$ (world)")
    ax.legend(fontsize=8, loc="best")
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.data = {"trajectory": tr, "cycle_poses": gk}
    plt.close(fig)
    return fig


def crawl_animation(snake: KinematicSnake | None = None, gait: Gait | None = None, periods: int = 3,
                    frames_per_period: int = 12, dpi: int = 60, steps_per_period: int = 240):
    r"""An animation of the snake crawling for a few cycles (small: for ``geomech_book.plotting.jshtml``).

    Args:
        snake: the snake (the paper's by default).
        gait: the gait (the paper's, 25 degrees, by default).
        periods: cycles shown.
        frames_per_period: frames per cycle (``steps_per_period`` must be a multiple).
        dpi: resolution of the frames.
        steps_per_period: integrator steps per period.

    Returns:
        ``(anim, fig)``: a ``matplotlib.animation.FuncAnimation`` and its figure (closed);
        ``fig.data`` holds ``"trajectory"`` and ``"frame_index"`` (the samples shown).
    """
    from matplotlib import animation

    plt = pyplot()
    snake = KinematicSnake.paper() if snake is None else snake
    gait = paper_gaits(("25deg",))["25deg"] if gait is None else gait
    if steps_per_period % frames_per_period:
        raise ValueError("crawl_animation: 'steps_per_period' must be a multiple of 'frames_per_period'")
    tr = snake.simulate(gait, periods=periods, steps_per_period=steps_per_period)
    idx = np.arange(periods * frames_per_period + 1) * (steps_per_period // frames_per_period)
    pts = np.concatenate([link_segments(snake, tr.alpha[i], tr.g[i]).reshape(-1, 2) for i in idx])
    lo, hi = pts.min(axis=0) - 0.3, pts.max(axis=0) + 0.3
    fig, ax = plt.subplots(figsize=(7.5, 7.5 * (hi[1] - lo[1]) / (hi[0] - lo[0]) + 0.7), dpi=dpi)
    plt.close(fig)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.grid(True, lw=0.4, alpha=0.5)
    (path,) = ax.plot([], [], color=OKABE_ITO["vermillion"], lw=1.2)
    art = SnakeArtist(ax, snake, frames=(), axles=False, lw=4.0, link_alpha=1.0, zorder=3)
    art.update(tr.alpha[0], tr.g[0])
    text = ax.text(0.02, 0.95, "", transform=ax.transAxes, fontsize=9, va="top")

    def draw(k):
        i = idx[k]
        art.update(tr.alpha[i], tr.g[i])
        path.set_data(tr.x[: i + 1], tr.y[: i + 1])
        text.set_text(f"t = {tr.t[i]:.2f} s   cycle {min(int(tr.t[i] // gait.period) + 1, periods)}")
        return []

    anim = animation.FuncAnimation(fig, draw, frames=len(idx), interval=120)
    fig.data = {"trajectory": tr, "frame_index": idx, "artists": art, "path": path}
    return anim, fig
