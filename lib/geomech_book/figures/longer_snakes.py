r"""Figures of the chapter "Longer snakes": four- and five-link snakes under serpenoid gaits.

Every function computes what it draws with the library
(:class:`~geomech.locomotion.snake.KinematicSnake`, :func:`~geomech.locomotion.gaits.serpenoid_gait`,
:func:`~geomech.locomotion.reconstruction.check_gait`, :meth:`~geomech.locomotion.snake.KinematicSnake.simulate`)
and attaches what it computed to the figure as ``fig.data`` for the tests.

The chapter's snakes are the entries of :data:`SNAKES` (links of total length about ``N``),
its gaits :func:`zero_mean_gait` (the classic serpenoid) and :func:`offset_gait` (a serpenoid
about a bent shape, for the snakes whose zero-mean serpenoid meets a pole). Shape space is
drawn in degrees.
"""

from __future__ import annotations

import math

import numpy as np

from geomech.locomotion.connection_fields import curvature, shape_grid
from geomech.locomotion.gait_design import design_gait, path_length
from geomech.locomotion.gaits import serpenoid_gait
from geomech.locomotion.reconstruction import check_gait
from geomech.locomotion.snake import KinematicSnake
from geomech_book.drawing import SnakeArtist, draw_connection_field, draw_gait, link_segments
from geomech_book.plotting import OKABE_ITO, pyplot

__all__ = [
    "SNAKES",
    "AMPLITUDE",
    "PHASE_LAG",
    "OFFSET_AMPLITUDE",
    "OFFSET_ANGLE",
    "make_snake",
    "span_is_symmetric",
    "zero_mean_gait",
    "offset_gait",
    "gait_for",
    "comparison",
    "comparison_table",
    "serpenoid_figure",
    "slices_figure",
    "singular_stack_figure",
    "determinant_figure",
    "motion_figure",
    "speed_figure",
    "DESIGNS",
    "designed_gaits",
    "design_table",
    "curvature_figure",
    "design_figure",
]

#: The chapter's snakes, name -> (link lengths, wheeled links). "tapered" links shorten from
#: head to tail, "palindromic" ones are the same read from either end.
SNAKES = {
    "N3 equal 123": ((1.0, 1.0, 1.0), (1, 2, 3)),
    "N4 equal 123": ((1.0, 1.0, 1.0, 1.0), (1, 2, 3)),
    "N4 equal 124": ((1.0, 1.0, 1.0, 1.0), (1, 2, 4)),
    "N4 tapered 124": ((1.15, 1.05, 0.95, 0.85), (1, 2, 4)),
    "N5 equal 135": ((1.0, 1.0, 1.0, 1.0, 1.0), (1, 3, 5)),
    "N5 equal 234": ((1.0, 1.0, 1.0, 1.0, 1.0), (2, 3, 4)),
    "N5 palindromic 135": ((0.8, 1.1, 1.2, 1.1, 0.8), (1, 3, 5)),
    "N5 tapered 135": ((1.2, 1.1, 1.0, 0.9, 0.8), (1, 3, 5)),
}
#: The amplitude of the chapter's zero-mean serpenoid, radians (30 degrees).
AMPLITUDE = math.radians(30.0)
#: The phase lag of the chapter's zero-mean serpenoid, radians (60 degrees).
PHASE_LAG = math.radians(60.0)
#: The amplitude of the offset serpenoid (:func:`offset_gait`), radians (20 degrees).
OFFSET_AMPLITUDE = math.radians(20.0)
#: The bend of the offset serpenoid, the joint angle of its centre shape, radians (60 degrees).
OFFSET_ANGLE = math.radians(60.0)
_OFFSET_PATTERNS = {3: (1.0, 1.0, -1.0), 4: (1.0, 1.0, -1.0, -1.0)}
_COLORS = (OKABE_ITO["blue"], OKABE_ITO["vermillion"], OKABE_ITO["green"], OKABE_ITO["orange"], OKABE_ITO["purple"])


def make_snake(name: str) -> KinematicSnake:
    """The snake :data:`SNAKES` ``[name]`` (body frame on the middle link, or the front middle one)."""
    if name not in SNAKES:
        raise ValueError(f"make_snake: argument 'name' must be one of {sorted(SNAKES)}, got {name!r}")
    lengths, wheels = SNAKES[name]
    return KinematicSnake(lengths, wheels=wheels)


def span_is_symmetric(snake: KinematicSnake) -> bool:
    """Whether the wheeled span (first to last wheeled link) reads the same from either end: lengths and wheels."""
    first, last = snake.wheels[0], snake.wheels[-1]
    lengths = snake.link_lengths[first - 1:last]
    wheels = [w - first for w in snake.wheels]
    return bool(np.allclose(lengths, lengths[::-1], rtol=1e-12, atol=0.0)
                and sorted(last - first - w for w in wheels) == wheels)


def zero_mean_gait(snake: KinematicSnake, amplitude: float = AMPLITUDE, phase_lag: float = PHASE_LAG):
    """The classic serpenoid of the chapter for this snake (no offset)."""
    return serpenoid_gait(snake.n_joints, amplitude, phase_lag)


def offset_gait(snake: KinematicSnake, amplitude: float = OFFSET_AMPLITUDE, phase_lag: float = -PHASE_LAG,
                angle: float = OFFSET_ANGLE):
    """A serpenoid about the bent shape ``angle * (1, 1, -1[, -1])``; the wave reversed (``-phase_lag``) runs forward."""
    return serpenoid_gait(snake.n_joints, amplitude, phase_lag, offset=angle * np.array(_OFFSET_PATTERNS[snake.n_joints]))


def gait_for(snake: KinematicSnake):
    """The zero-mean serpenoid if the snake can follow it (its wheeled span is symmetric), else the offset one."""
    return zero_mean_gait(snake) if span_is_symmetric(snake) else offset_gait(snake)


def _r(v, digits=4):
    r = round(float(v), digits)
    return 0.0 if r == 0 else r


def comparison(names=tuple(SNAKES), steps_per_period: int = 256) -> list:
    r"""One row per snake: what the zero-mean serpenoid meets, and the motion per cycle of the gait it can follow.

    Returns:
        a list of dicts: ``name``, ``links``, ``wheels``, ``total_length``, ``symmetric``,
        ``crossings`` (meetings with ``D = 0`` per period of the zero-mean serpenoid),
        ``removable`` (all of them), ``gait`` ("zero-mean" or "offset"), ``net`` ``(3,)`` per
        cycle, ``distance`` ``|(x, y)|`` and ``per_length`` (over the total length).
    """
    rows = []
    for name in names:
        snake = make_snake(name)
        report = check_gait(snake, zero_mean_gait(snake), samples=512)
        times = report.crossings[report.crossings < zero_mean_gait(snake).period - 1e-9]
        kind = "zero-mean" if report.ok else "offset"
        gait = zero_mean_gait(snake) if report.ok else offset_gait(snake)
        net = snake.simulate(gait, steps_per_period=steps_per_period).net_displacement()
        total = float(snake.link_lengths.sum())
        rows.append(dict(name=name, links=snake.n_links, wheels=snake.wheels, total_length=total,
                         symmetric=span_is_symmetric(snake), crossings=int(times.size),
                         removable=bool(report.removable.all()), gait=kind, net=net,
                         distance=float(np.hypot(net[0], net[1])), per_length=float(np.hypot(net[0], net[1])) / total))
    return rows


def comparison_table(rows) -> str:
    """The rows of :func:`comparison` as a Markdown table (rounded)."""
    out = ["| snake | wheels | span symmetric | zero-mean serpenoid meets $D = 0$ | gait followed | "
           "net $(x, y, \\theta)$ per cycle | distance / total length |", "|:--|:--|:--|:--|:--|:--|--:|"]
    for r in rows:
        meets = f"{r['crossings']} times, {'removable' if r['removable'] else 'poles'}"
        net = ", ".join(f"{_r(v, 3):.3f}" for v in r["net"])
        out.append(f"| {r['name']} | {', '.join(map(str, r['wheels']))} | {'yes' if r['symmetric'] else 'no'} | "
                   f"{meets} | {r['gait']} | ({net}) | {_r(r['per_length'], 3):.3f} |")
    return "\n".join(out)


def _draw_body_shape(ax, snake, alpha, y, color):
    from geomech.se2 import SE2

    art = SnakeArtist(ax, snake, frames=(), axles=False, lw=3.0, link_alpha=1.0, color=color, zorder=4)
    art.update(alpha, SE2.from_xy_theta(0.0, y, 0.0))
    return art


def serpenoid_figure(name: str = "N5 equal 135"):
    r"""The serpenoid: joint angles over one period (left) and the snake at four instants (right).

    Returns:
        the Figure; ``fig.data``: ``"gait"``, ``"t"`` ``(T,)``, ``"alpha"`` ``(T, N - 1)``,
        ``"instants"`` ``(4,)`` and ``"segments"`` (the drawn links at those instants).
    """
    plt = pyplot()
    snake = make_snake(name)
    gait = zero_mean_gait(snake)
    t = np.linspace(0.0, gait.period, 241)
    alpha = gait.alpha(t)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.0, 4.2), gridspec_kw=dict(width_ratios=[1.0, 1.0]))
    for j in range(snake.n_joints):
        ax.plot(t, np.degrees(alpha[:, j]), color=_COLORS[j % 5], lw=1.8, label=rf"$\alpha_{j + 1}$")
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel("joint angle (deg)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(fontsize=8, ncol=snake.n_joints, loc="upper right")
    instants = gait.period * np.arange(4) / 4
    segments = []
    for k, tk in enumerate(instants):
        _draw_body_shape(bx, snake, gait.alpha(tk), -1.7 * k, "0.25")
        segments.append(link_segments(snake, gait.alpha(tk)))
        bx.text(-4.3, -1.7 * k, ("$t = 0$", "$t = T/4$", "$t = T/2$", "$t = 3T/4$")[k], fontsize=8, va="center")
    bx.set_aspect("equal")
    bx.set_xlim(-4.4, 2.7)
    bx.set_ylim(-1.7 * 3 - 0.9, 0.9)
    bx.axis("off")
    fig.tight_layout()
    fig.data = {"gait": gait, "t": t, "alpha": alpha, "instants": instants, "segments": segments}
    plt.close(fig)
    return fig


def slices_figure(names=("N3 equal 123", "N4 equal 124", "N5 equal 135", "N5 tapered 135"), limit=math.radians(60)):
    r"""The ``x`` connection field on the plane of joints 1 and 2 through the shape where the serpenoid meets ``D = 0``.

    One panel per snake: the plane through ``alpha(t*)`` (the first meeting of the zero-mean
    serpenoid with ``D = 0``), the slice of the singular set (dashed), the gait projected on the
    plane and the meeting point (a circle if it is removable, a cross at a pole).

    Returns:
        the Figure; ``fig.data[name]``: ``"at"`` (the shape of the plane), ``"report"`` (the
        :class:`~geomech.locomotion.reconstruction.GaitCheck`) and ``"field"`` (the drawn data).
    """
    plt = pyplot()
    fig, axes = plt.subplots(1, len(names), figsize=(3.4 * len(names), 3.9), squeeze=False)
    data = {}
    for ax, name in zip(axes[0], names):
        snake = make_snake(name)
        gait = zero_mean_gait(snake)
        report = check_gait(snake, gait, samples=512)
        at = report.alpha_at_crossings[0]
        field = draw_connection_field(ax, snake, "x", limit, 15, joints=(1, 2), at=at,
                                      singular=dict(label=None, lw=1.6))
        draw_gait(ax, gait, points=False, arrows=2, joints=(1, 2))
        p = np.degrees(at[:2])
        ok = bool(report.removable[0])
        ax.plot(*p, "o" if ok else "X", color="black", ms=8 if ok else 10, mfc="white" if ok else "black", zorder=8)
        ax.set_title(f"{name}\n" + ("removable" if ok else "pole") + " at " +
                     ", ".join(f"{v:.0f}°" for v in np.degrees(at)), fontsize=9)
        data[name] = {"at": at, "report": report, "field": field.data}
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def singular_stack_figure(levels_deg=(-40, -20, 0, 20, 40), limit=math.radians(80)):
    r"""The singular set of three- and four-dimensional shape spaces as stacks of plane slices.

    Left: four equal links, wheels 1, 2, 4, the planes ``alpha_3 = c``; right: five equal links,
    wheels 1, 3, 5, the planes ``alpha_3 = alpha_4 = c``; one colour per ``c``, and the zero-mean
    serpenoid projected on ``(alpha_1, alpha_2)``.

    Returns:
        the Figure; ``fig.data[name][c]`` the curves drawn (radians) at the level ``c`` (degrees).
    """
    from geomech_book.drawing import singular_curves

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 4.4))
    data = {}
    for ax, name in zip(axes, ("N4 equal 124", "N5 equal 135")):
        snake = make_snake(name)
        data[name] = {}
        for k, c in enumerate(levels_deg):
            at = np.zeros(snake.n_joints)
            at[2:] = math.radians(c)
            curves = singular_curves(snake, limit, joints=(1, 2), at=at, resolution=121)
            data[name][c] = curves
            for m, curve in enumerate(curves):
                ax.plot(*np.degrees(curve).T, color=_COLORS[k % 5], lw=1.5,
                        label=(rf"$\alpha_{{3}} = {c}^\circ$" if snake.n_joints == 3 else
                               rf"$\alpha_3 = \alpha_4 = {c}^\circ$") if m == 0 else None)
        draw_gait(ax, zero_mean_gait(snake), color="black", points=False, arrows=2, joints=(1, 2))
        ax.set_xlim(-80, 80)
        ax.set_ylim(-80, 80)
        ax.set_aspect("equal")
        ax.grid(True, lw=0.4, alpha=0.4)
        ax.set_xlabel(r"$\alpha_1$ (deg)")
        ax.set_ylabel(r"$\alpha_2$ (deg)")
        ax.set_title(name, fontsize=10)
        ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def _speed_along(snake, gait, t):
    """``|xi|`` along the gait at times ``t``, ``numerator / det P_xi`` (none of ``t`` on a zero of ``D``)."""
    num, det = snake.body_velocity_parts(*gait.sample(t))
    return np.linalg.norm(num / det[:, None], axis=-1)


def determinant_figure(names=("N3 equal 123", "N5 equal 135", "N4 equal 124", "N5 tapered 135"), samples: int = 400):
    r"""``D`` along the zero-mean serpenoid over one period (left) and the speed ``|xi|`` near its first zero (right).

    Right, log-log: ``|xi(t* + s)|`` against the time ``s`` after the first meeting ``t*`` with
    ``D = 0``. Where it is removable ``|xi|`` tends to a finite limit; at a pole it grows like ``1 / s``.

    Returns:
        the Figure; ``fig.data[name]``: ``"t"``, ``"D"``, ``"s"``, ``"speed"`` (at ``t* + s``),
        ``"crossings"``, ``"removable"``.
    """
    plt = pyplot()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.0, 3.9))
    data = {}
    s = np.logspace(-7, -0.5, 60)
    for k, name in enumerate(names):
        snake = make_snake(name)
        gait = zero_mean_gait(snake)
        t = np.linspace(0.0, gait.period, samples + 1)
        det = snake.constraint_determinant(gait.alpha(t)) / snake.length_scale
        report = check_gait(snake, gait, samples=512)
        speed = _speed_along(snake, gait, report.crossings[0] + s)
        style = "-" if report.ok else "--"
        ax.plot(t, det, color=_COLORS[k], ls=style, lw=1.6, label=name + (" (removable)" if report.ok else " (poles)"))
        ax.plot(report.crossings, 0 * report.crossings, "o" if report.ok else "X", color=_COLORS[k], ms=6)
        bx.loglog(s, speed, color=_COLORS[k], ls=style, lw=1.6)
        data[name] = {"t": t, "D": det, "s": s, "speed": speed, "crossings": report.crossings,
                      "removable": report.removable}
    bx.loglog(s, 1e-2 / s, color="0.5", lw=0.8, ls=":", label="slope $-1$")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_ylabel(r"$D = \det P_\xi / \ell$")
    ax.set_xlabel("$t$ (s)")
    ax.set_xlim(0.0, 2 * math.pi)
    bx.set_ylabel(r"$|\xi(t^* + s)|$")
    bx.set_xlabel(r"time $s$ after the first zero $t^*$ of $D$ (s)")
    for a in (ax, bx):
        a.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(fontsize=7, loc="lower left")
    bx.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def _case_gait(snake, kind: str):
    return {"zero-mean": zero_mean_gait, "offset": offset_gait,
            "turning": lambda sn: serpenoid_gait(sn.n_joints, AMPLITUDE, PHASE_LAG, offset=math.radians(5.0))}[kind](snake)


def _fit_limits(ax, points, pad=0.4):
    lo, hi = points.min(axis=0) - pad, points.max(axis=0) + pad
    c, half = 0.5 * (lo + hi), 0.5 * max(hi[0] - lo[0], hi[1] - lo[1])
    ax.set_xlim(c[0] - half, c[0] + half)
    ax.set_ylim(c[1] - half, c[1] + half)


def motion_figure(cases=(("N5 equal 135", "zero-mean", 2), ("N5 equal 135", "turning", 3),
                         ("N4 equal 124", "offset", 8), ("N4 tapered 124", "offset", 8), ("N5 tapered 135", "offset", 8)),
                  steps_per_period: int = 256):
    r"""Simulated motion: the path of the body frame over some cycles, the snake at the start (grey) and the end.

    ``cases``: ``(snake name, gait kind, cycles)``; the kinds are ``"zero-mean"``
    (:func:`zero_mean_gait`), ``"offset"`` (:func:`offset_gait`) and ``"turning"`` (the zero-mean
    serpenoid with 5 degrees added to every joint).

    Returns:
        the Figure; ``fig.data[(name, kind)]`` is the :class:`~geomech.locomotion.reconstruction.Trajectory`.
    """
    plt = pyplot()
    fig, axes = plt.subplots(1, len(cases), figsize=(3.0 * len(cases), 3.6), squeeze=False)
    data = {}
    for ax, (name, kind, periods) in zip(axes[0], cases):
        snake = make_snake(name)
        tr = snake.simulate(_case_gait(snake, kind), periods=periods, steps_per_period=steps_per_period)
        segments = []
        for i, color in ((0, "0.7"), (-1, None)):
            SnakeArtist(ax, snake, frames=(), axles=False, lw=2.5, link_alpha=1.0, zorder=3, color=color).update(
                tr.alpha[i], tr.g[i])
            segments.append(link_segments(snake, tr.alpha[i], tr.g[i]).reshape(-1, 2))
        ax.plot(tr.x, tr.y, color="black", lw=1.0, zorder=5)
        _fit_limits(ax, np.concatenate([np.column_stack([tr.x, tr.y]), *segments]))
        ax.set_aspect("equal")
        ax.grid(True, lw=0.4, alpha=0.4)
        d = tr.net_displacement()
        ax.set_title(f"{name}, {kind}, {periods} cycles\nper cycle ({_r(d[0], 2)}, {_r(d[1], 2)}, {_r(d[2], 2)})",
                     fontsize=8)
        ax.tick_params(labelsize=7)
        data[(name, kind)] = tr
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


def speed_figure(names=("N3 equal 123", "N5 equal 135", "N5 palindromic 135"), lags_deg=tuple(range(20, 171, 10)),
                 amplitude: float = AMPLITUDE, steps_per_period: int = 256):
    r"""Distance travelled per cycle ``|(x, y)|`` of ``g(T)`` versus the phase lag, per unit of total length.

    The zero-mean serpenoid with the given amplitude on snakes with a symmetric wheeled span (no
    net turn, so the distance does not depend on where the cycle starts). The four- and
    five-link snakes with three consecutive wheels on equal links move exactly as the
    three-link snake.

    Returns:
        the Figure; ``fig.data[name]`` the distances ``(len(lags_deg),)`` (not divided by the length),
        ``fig.data["lags_deg"]``.
    """
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    data = {"lags_deg": np.array(lags_deg, dtype=float)}
    for k, name in enumerate(names):
        snake = make_snake(name)
        d = []
        for lag in lags_deg:
            net = snake.simulate(zero_mean_gait(snake, amplitude, math.radians(lag)),
                                 steps_per_period=steps_per_period).net_displacement()
            d.append(math.hypot(net[0], net[1]))
        data[name] = np.array(d)
        ax.plot(lags_deg, data[name] / snake.link_lengths.sum(), "o-", color=_COLORS[k], ms=3.5, lw=1.5, label=name)
    ax.set_xlabel(r"phase lag $\zeta$ (deg)")
    ax.set_ylabel("distance per cycle / total length")
    ax.set_yscale("log")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.data = data
    plt.close(fig)
    return fig


# ---------------------------------------------------------------------- curvature and gait design
#: The chapter's gait designs, snake name -> keyword arguments of :func:`~geomech.locomotion.gait_design.design_gait`
#: (small: order 1, coarse samples, few iterations, to keep the chapter fast).
DESIGNS = {
    "N4 equal 124": dict(order=1, limit=math.radians(40.0), samples=32, iterations=15, refine=3, steps_per_period=64),
    "N5 equal 135": dict(order=1, limit=math.radians(60.0), samples=32, iterations=15, refine=3, steps_per_period=64),
}


def designed_gaits(names=tuple(DESIGNS), steps_per_period: int = 256) -> list:
    r"""One row per snake: the displacement-optimal Fourier gait beside the serpenoid the snake can follow.

    Returns:
        a list of dicts: ``name``, ``snake``, ``design`` (the
        :class:`~geomech.locomotion.gait_design.GaitDesign`), ``serpenoid`` (:func:`gait_for`) and, for
        ``"serpenoid"`` and ``"optimum"``, the net motion per cycle ``net_<kind>`` ``(3,)`` simulated with
        ``steps_per_period`` steps and the efficiency ``efficiency_<kind>`` (``x`` per cycle over the path
        length in shape space).
    """
    rows = []
    for name in names:
        snake = make_snake(name)
        row = dict(name=name, snake=snake, design=design_gait(snake, **DESIGNS[name]), serpenoid=gait_for(snake))
        for kind, gait in (("serpenoid", row["serpenoid"]), ("optimum", row["design"].gait)):
            row[f"net_{kind}"] = snake.simulate(gait, steps_per_period=steps_per_period).net_displacement()
            row[f"efficiency_{kind}"] = float(row[f"net_{kind}"][0] / path_length(gait))
        rows.append(row)
    return rows


def _significant(v, digits: int = 3) -> str:
    """``v`` with ``digits`` significant digits (``"0.00"`` for values below ``1e-6``), for optimizer results."""
    return np.format_float_positional(_r(v, 6), precision=digits, unique=False, fractional=False, trim="k")


def design_table(rows) -> str:
    """The rows of :func:`designed_gaits` as a Markdown table, rounded to 3 significant digits.

    The optimum is the result of an optimizer run, reproducible to a few digits only; the
    serpenoids' rows are rounded the same way to be read side by side.
    """
    out = ["| snake | gait | net $(x, y, \\theta)$ per cycle | $x$ per unit path length |", "|:--|:--|:--|--:|"]
    for r in rows:
        serpenoid = "zero-mean serpenoid" if np.all(r["serpenoid"].offset == 0) else "offset serpenoid"
        for kind, label in (("serpenoid", serpenoid), ("optimum", "optimum (order 1)")):
            net = ", ".join(_significant(v) for v in r[f"net_{kind}"])
            out.append(f"| {r['name']} | {label} | ({net}) | {_significant(r[f'efficiency_{kind}'])} |")
    return "\n".join(out)


def curvature_figure(name: str = "N5 equal 135", pairs=((1, 2), (2, 3), (1, 4)), at=(0.0, 0.0, -0.5, -0.5),
                     limit=math.radians(60.0), n: int = 41, component: int = 0):
    r"""Components ``F^k_ij`` of the curvature 2-form on the plane of joints 1 and 2 through the shape ``at``.

    One panel per pair ``(i, j)`` (joints numbered from 1): the component, coloured on a
    symmetric logarithmic scale (it grows like ``1 / distance^2`` near ``D = 0``), and the
    slice of the singular set (dashed).

    Returns:
        the Figure; ``fig.data``: ``"grid"`` ``(n, n, N - 1)`` (the shapes), ``"F"`` ``(n, n, 3, N - 1, N - 1)``
        and ``"at"``.
    """
    from matplotlib.colors import SymLogNorm

    from geomech_book.drawing import singular_curves

    plt = pyplot()
    snake = make_snake(name)
    at = np.asarray(at, dtype=float)
    grid = np.broadcast_to(at, (n, n, snake.n_joints)).copy()
    grid[..., :2] = shape_grid(limit, n, center=at[:2])
    F = curvature(snake, grid)
    fig, axes = plt.subplots(1, len(pairs), figsize=(3.4 * len(pairs), 3.4), squeeze=False)
    norm = SymLogNorm(linthresh=0.1, vmin=-100.0, vmax=100.0)
    curves = singular_curves(snake, limit, joints=(1, 2), at=at, resolution=81)
    for ax, (i, j) in zip(axes[0], pairs):
        mesh = ax.pcolormesh(*np.degrees(grid[..., :2]).transpose(2, 0, 1), F[..., component, i - 1, j - 1],
                             cmap="RdBu_r", norm=norm, shading="auto")
        for curve in curves:
            ax.plot(*np.degrees(curve).T, color="black", ls="--", lw=1.2)
        ax.set_aspect("equal")
        ax.set_xlabel(r"$\alpha_1$ (deg)")
        if ax is axes[0][0]:
            ax.set_ylabel(r"$\alpha_2$ (deg)")
        ax.set_title(rf"$F^{{{'x y theta'.split()[component]}}}_{{{i}{j}}}$".replace("theta", r"\theta"), fontsize=10)
    fig.colorbar(mesh, ax=list(axes[0]), shrink=0.8)
    fig.data = {"grid": grid, "F": F, "at": at}
    plt.close(fig)
    return fig


def design_figure(row, periods: int = 3, steps_per_period: int = 256):
    r"""A designed gait beside the serpenoid: joint angles over a period (left), the snake crawling (right).

    ``row`` is one of :func:`designed_gaits`. Right: the path of the body frame over ``periods``
    cycles of the optimum and the snake at the start of every cycle (grey) and at the end.

    Returns:
        the Figure; ``fig.data``: ``"t"``, ``"optimum"`` and ``"serpenoid"`` (joint angles ``(T, N - 1)``),
        ``"trajectory"`` (the optimum's :class:`~geomech.locomotion.reconstruction.Trajectory`).
    """
    plt = pyplot()
    snake, gait, serpenoid = row["snake"], row["design"].gait, row["serpenoid"]
    t = np.linspace(0.0, gait.period, 241)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    for j in range(snake.n_joints):
        ax.plot(t, np.degrees(gait.alpha(t)[:, j]), color=_COLORS[j % 5], lw=1.8, label=rf"$\alpha_{j + 1}$ optimum")
        ax.plot(t, np.degrees(serpenoid.alpha(t)[:, j]), color=_COLORS[j % 5], lw=1.0, ls="--")
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel("joint angle (deg)  (dashed: serpenoid)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    tr = snake.simulate(gait, periods=periods, steps_per_period=steps_per_period)
    segments = []
    for i in list(range(0, periods * steps_per_period, steps_per_period)) + [-1]:
        SnakeArtist(bx, snake, frames=(), axles=False, lw=2.5, link_alpha=1.0, zorder=3,
                    color="0.7" if i >= 0 else None).update(tr.alpha[i], tr.g[i])
        segments.append(link_segments(snake, tr.alpha[i], tr.g[i]).reshape(-1, 2))
    bx.plot(tr.x, tr.y, color="black", lw=1.0, zorder=5)
    _fit_limits(bx, np.concatenate([np.column_stack([tr.x, tr.y]), *segments]))
    bx.set_aspect("equal")
    bx.grid(True, lw=0.4, alpha=0.4)
    bx.set_title(f"{row['name']}, optimum, {periods} cycles", fontsize=9)
    fig.tight_layout()
    fig.data = {"t": t, "optimum": gait.alpha(t), "serpenoid": serpenoid.alpha(t), "trajectory": tr}
    plt.close(fig)
    return fig
