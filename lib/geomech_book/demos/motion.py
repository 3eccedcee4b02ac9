r"""Studying the reconstructed motion of a kinematic snake (paper Section 4, Figures 13-14).

:func:`geomech.locomotion.reconstruction.simulate` solves the reconstruction equation
``g_dot = g hat(xi)``, ``xi = A(alpha) alpha_dot`` (paper eqs. (39), (119)) with the
sixth-order Magnus Lie-group integrator. This module holds the tools the book uses to *check*
that motion:

* :func:`convergence_study`: the order of convergence of RKMK4 (4,
  :func:`geomech.integrators.integrate_body_velocity`) next to the first-order Lie-Euler
  method ``g_{n+1} = g_n exp(h xi(t_n))`` (:func:`geomech.integrators.lie_euler`);
* :func:`lateral_velocities`: the sideways (body ``y``) velocity of any frame of the snake,
  from finite differences of the simulated world poses, i.e. independently of the
  constraint equations; a wheeled link centre must give zero, other points need not;
* :func:`cycle_poses`: ``g(k T)`` for every whole cycle, to check ``g(n T) = g(T)^n``;
* :func:`comparison_table`: the Stokes estimates of
  :func:`geomech.locomotion.connection_fields.stokes_comparison` as a Markdown table.

Example:
    >>> import numpy as np
    >>> import geomech
    >>> snake = geomech.KinematicSnake.paper()
    >>> tr = snake.simulate(geomech.paper_gait("25deg"), periods=3, steps_per_period=256)
    >>> gk = cycle_poses(tr)
    >>> bool(gk[3].allclose(gk[1] @ gk[1] @ gk[1], atol=1e-10))      # g(3T) = g(T)^3
    True
"""

from __future__ import annotations

import math

import numpy as np

from geomech.validation import as_array, is_real_number, require_instance
from geomech.integrators import integrate_body_velocity, lie_euler
from geomech.locomotion.connection_fields import StokesComparison
from geomech.locomotion.gaits import Gait
from geomech.locomotion.reconstruction import Trajectory, body_velocity_along
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2

__all__ = ["convergence_study", "lateral_velocities", "cycle_poses", "five_point_derivative", "comparison_table"]


def _check_steps(steps_per_period, where):
    if isinstance(steps_per_period, bool) or not isinstance(steps_per_period, (int, np.integer)) or steps_per_period < 1:
        raise ValueError(f"{where}: argument 'steps_per_period' must be a positive integer, got {steps_per_period!r}")
    return int(steps_per_period)


def convergence_study(snake: KinematicSnake, gait: Gait, steps=(8, 16, 32, 64, 128), reference_steps: int = 8192) -> dict:
    r"""Global error after one period versus the number of steps, for RKMK4 and Lie-Euler.

    Both integrate :func:`~geomech.locomotion.reconstruction.body_velocity_along` (removable
    crossings resolved). The error is the largest entry of ``|g_m(T) - g_ref(T)|`` (homogeneous
    matrices), with the reference computed by RKMK4 with ``reference_steps`` steps. The observed order is the
    slope of a least-squares line through ``(log m, -log error)``.

    Args:
        snake: a snake with a connection.
        gait: a periodic gait.
        steps: step counts per period (increasing, each ``>= 2``).
        reference_steps: steps of the reference solution (more than ``max(steps)``).

    Returns:
        dict with ``"steps"`` ``(S,)``, ``"errors"`` ``{"RKMK4": (S,), "Lie-Euler": (S,)}`` and
        ``"order"`` ``{"RKMK4": float, "Lie-Euler": float}``.

    Example:
        >>> import geomech
        >>> st = convergence_study(geomech.KinematicSnake.paper(), geomech.paper_gait(), steps=(16, 32, 64), reference_steps=2048)
        >>> round(st["order"]["RKMK4"]), round(st["order"]["Lie-Euler"])
        (4, 1)
    """
    where = "convergence_study"
    s = np.asarray(steps)
    if s.ndim != 1 or s.size < 2 or not np.issubdtype(s.dtype, np.integer) or np.any(s < 2) or np.any(np.diff(s) <= 0):
        raise ValueError(f"{where}: argument 'steps' must be at least two increasing integers >= 2, got {steps!r}")
    ref_m = _check_steps(reference_steps, where)
    if ref_m <= s.max():
        raise ValueError(f"{where}: argument 'reference_steps' must exceed max(steps) = {int(s.max())}, got {ref_m}")
    xi_fun = lambda t: body_velocity_along(snake, gait, t)  # noqa: E731 - removable crossings resolved

    ref = integrate_body_velocity(xi_fun, 0.0, gait.period, ref_m)[1][-1].as_matrix()
    errors = {"RKMK4": [], "Lie-Euler": []}
    for m in s:
        m = int(m)
        errors["RKMK4"].append(np.abs(integrate_body_velocity(xi_fun, 0.0, gait.period, m)[1][-1].as_matrix() - ref).max())
        lie_euler_end = lie_euler(xi_fun, 0.0, gait.period, m)[1][-1]
        errors["Lie-Euler"].append(np.abs(lie_euler_end.as_matrix() - ref).max())
    out = {"steps": s.astype(int), "errors": {k: np.array(v) for k, v in errors.items()}, "order": {}}
    for k, e in out["errors"].items():
        out["order"][k] = float(-np.polyfit(np.log(s), np.log(e), 1)[0])
    return out


def five_point_derivative(values, h: float) -> np.ndarray:
    r"""``(f[n-2] - 8 f[n-1] + 8 f[n+1] - f[n+2]) / (12 h)`` along axis 0: samples ``2 .. T-3``.

    Args:
        values: samples ``(T, ...)`` at spacing ``h``.
        h: the spacing.

    Returns:
        ``(T - 4, ...)``, fourth-order accurate.
    """
    where = "five_point_derivative"
    f = as_array(values, "values", where=where)
    if f.ndim < 1 or f.shape[0] < 5:
        raise ValueError(f"{where}: argument 'values' needs at least 5 samples, got shape {f.shape}")
    if not is_real_number(h) or not math.isfinite(h) or h <= 0:
        raise ValueError(f"{where}: argument 'h' must be a positive number, got {h!r}")
    return (f[:-4] - 8 * f[1:-3] + 8 * f[3:-1] - f[4:]) / (12 * h)


def lateral_velocities(trajectory: Trajectory, frames=None) -> tuple[np.ndarray, dict]:
    r"""Sideways velocities of the snake's frames along a simulated motion, by finite differences.

    For each named frame (``"g1"``, ``"h2"``, ... of :meth:`~geomech.locomotion.snake.KinematicSnake.frames`) the world
    velocity of its origin is differentiated from the simulated poses (five-point stencil),
    and projected on the frame's own ``y`` axis. This uses only the trajectory, not the
    constraint equations: a wheel at a link centre ``g_i`` must give ``~0`` (up to the
    integration and differencing error), other points such as the head ``h1`` slide.

    Args:
        trajectory: from :meth:`~geomech.locomotion.snake.KinematicSnake.simulate`.
        frames: frame names (default: every link centre ``g1..gN``).

    Returns:
        ``(t, {name: (T - 4,)})``: the interior sample times and the lateral velocities.
    """
    where = "lateral_velocities"
    require_instance(trajectory, Trajectory, "trajectory", where=where)
    if len(trajectory) < 5:
        raise ValueError(f"{where}: argument 'trajectory' needs at least 5 samples for the five-point stencil, got {len(trajectory)}")
    snake = trajectory.snake
    if frames is None:
        frames = tuple(f"g{i}" for i in range(1, snake.n_links + 1))
    if isinstance(frames, str):
        frames = (frames,)
    unknown = [f for f in frames if f not in snake.frame_names]
    if unknown:
        raise ValueError(f"{where}: argument 'frames' has unknown frame(s) {unknown}; expected names from {snake.frame_names}")
    h = trajectory.t[1] - trajectory.t[0]
    poses = snake.frames(trajectory.alpha, trajectory.g)
    out = {}
    for name in frames:
        p = poses[name]
        v = five_point_derivative(p.translation(), h)
        axle = p.rotation_matrix()[2:-2, :, 1]
        out[name] = np.einsum("ti,ti->t", v, axle)
    return trajectory.t[2:-2], out


def cycle_poses(trajectory: Trajectory) -> SE2:
    r"""``g(t0 + k T)`` for ``k = 0..n`` over the ``n`` simulated whole cycles, ``SE2`` of batch ``(n + 1,)``.

    With ``g(t0) = e`` the motion repeats itself cycle after cycle, ``g(t0 + k T) = g(t0 + T)^k``
    (the connection does not depend on ``g``).
    """
    where = "cycle_poses"
    require_instance(trajectory, Trajectory, "trajectory", where=where)
    d = trajectory.cycle_displacements(_where=where)  # validates whole cycles
    n = d.shape[0]
    m = (len(trajectory) - 1) // n
    return trajectory.g[np.arange(n + 1) * m]


def _fmt(v, digits):
    if not np.isfinite(v):
        return "undefined"
    r = round(float(v), digits)
    return f"{0.0 if r == 0 else r:.{digits}f}"


def comparison_table(comparisons: dict, digits: int = 4) -> str:
    r"""A Markdown table of :class:`~geomech.locomotion.connection_fields.StokesComparison` results, one block of rows per gait.

    Args:
        comparisons: ``label -> StokesComparison``.
        digits: decimals shown.

    Returns:
        MyST/Markdown text.
    """
    if not isinstance(comparisons, dict) or not all(isinstance(c, StokesComparison) for c in comparisons.values()):
        raise TypeError("comparison_table: argument 'comparisons' must be a dict of label -> StokesComparison")
    if isinstance(digits, bool) or not isinstance(digits, (int, np.integer)) or digits < 0:
        raise ValueError(f"comparison_table: argument 'digits' must be an integer >= 0, got {digits!r}")
    rows = [
        "| gait | quantity | $x$ | $y$ | $\\theta$ |",
        "|:--|:--|--:|--:|--:|",
    ]
    names = (
        ("line_integral", "line integral $\\oint_\\phi A\\,d\\alpha$ (first order)"),
        ("height_integral", "$\\iint dA$ over the enclosed region (Stokes)"),
        ("total_lie_bracket_integral", "$\\iint (dA + [A_1, A_2])$ (second order)"),
        ("magnus2", "Magnus expansion, two terms (second order)"),
        ("net", "simulated net displacement (exact)"),
    )
    for label, c in comparisons.items():
        for i, (attr, text) in enumerate(names):
            vals = getattr(c, attr)
            cells = " | ".join(_fmt(v, digits) for v in vals)
            rows.append(f"| {label if i == 0 else ''} | {text} | {cells} |")
    return "\n".join(rows)
