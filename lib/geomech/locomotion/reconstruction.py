r"""Reconstruction of the motion of a kinematic snake along a gait (paper eqs. (37), (119)).

Along a gait ``t -> alpha(t)`` the body velocity is ``xi(t) = A(alpha(t)) alpha_dot(t)``, a
known function of time (the connection does not depend on ``g``), and the motion solves
``g_dot = g hat(xi)``. :func:`simulate` samples ``xi`` at the start and at the three
Gauss-Legendre nodes of every step (the middle one the midpoint) and integrates it with the
sixth-order Magnus method (:func:`geomech.integrators.magnus6_increments`), so ``g`` stays
exactly in SE(2).

The connection ``A = numerator / D`` has a pole where ``D = 0`` (the wheel axles are
concurrent, :meth:`~geomech.locomotion.snake.KinematicSnake.constraint_determinant`). Along a
gait that crosses ``D = 0`` with a shape velocity the axles allow, the numerator vanishes too
and ``xi`` has a finite limit (a removable singularity: the paper's gait crosses the
diagonal ``alpha_1 = alpha_2`` so); otherwise the motion is infinite. :func:`simulate`

* takes the limit where ``|D|`` is small (Lagrange extrapolation from nearby times),
* locates every sign change of ``D`` between samples (inverse interpolation through the
  samples around it, or at Chebyshev points of the bracket where those do not pin it down,
  all at once) and raises if the numerator does not vanish there (a pole),
* estimates the error where ``|D|`` is small by step doubling (Simpson's rule on the nodes
  and midpoints, with the step and with twice the step, a cruder rule than the Magnus
  method's) and raises if a close pass by ``D = 0`` is not resolved, naming the time and
  the distance,
* and checks the gait itself: finite real samples in ``|alpha_i| < pi``, ``alpha_dot``
  consistent with ``alpha`` (Simpson's rule on the samples), and periodicity.

:func:`check_gait` runs the same checks on a gait and reports what it finds, removable
crossings with their limits and poles alike, instead of refusing.

Example:
    >>> import geomech
    >>> snake = geomech.KinematicSnake.paper()
    >>> motion = simulate(snake, geomech.paper_gait("25deg"))
    >>> [round(float(v), 6) + 0.0 for v in motion.net_displacement()]
    [0.616242, 0.047612, 0.0]
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from geomech.validation import (
    as_array, is_real_number, positive_integer, positive_number, require_instance, require_se2,
)
from geomech.integrators import GAUSS3_NODES, _compose, _magnus6
from geomech.locomotion.gaits import Gait
from geomech.locomotion.snake import KinematicSnake
from geomech.se2 import SE2

__all__ = ["DEFAULT_STEPS_PER_PERIOD", "MAX_SAMPLES", "simulate", "body_velocity_along", "Trajectory", "check_gait",
           "GaitCheck"]

#: Default Magnus steps per gait period of :func:`simulate` (per 2 pi seconds for a
#: non-periodic gait).
DEFAULT_STEPS_PER_PERIOD = 512
#: The largest number of samples ``4 steps + 1`` one call of :func:`simulate` accepts (about
#: 1 kB of memory each for a three-link snake).
MAX_SAMPLES = 2_000_000

# |D| below _NEAR_REL (in units of the length scale): the ratio numerator / D loses digits
# (relative error ~ 1e-16 / |D|), so xi is taken as the limit along the gait instead.
_NEAR_REL = 1e-6
# Relative size of the compatibility residual above which a crossing is a genuine pole.
_POLE_REL = 1e-8
# Steps with |D| below _CLOSE_REL (length scale units) are checked by step doubling; the
# estimated error there must stay below _CLOSE_TOL (relative to the motion's size).
_CLOSE_REL = 1e-2
_CLOSE_TOL = 1e-6
# |D| (length scale units) at the level of rounding: a root of D found to full accuracy.
_ROUNDING = 8 * np.finfo(float).eps
# Interpolation nodes (multiples of the node spacing) for the limit at a removable point.
_NODES = np.array([-4.0, -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0])
# Lagrange weights of the value at 0 from those nodes: prod_{m != j} x_m / (x_m - x_j).
_WEIGHTS = np.array([np.prod([xm / (xm - xj) for xm in _NODES if xm != xj]) for xj in _NODES])
# The sample times of a step of simulate, in units of the step: its start and the three
# Gauss-Legendre nodes of magnus6_increments (the middle one the midpoint).
_STAGES = np.concatenate([[0.0], GAUSS3_NODES])
# Two Simpson steps minus one of twice the length, in units of h/6, on five samples h/2 apart.
_FOURTH_DIFFERENCE = np.array([1.0, 4.0, 2.0, 4.0, 1.0]) - 2.0 * np.array([1.0, 0.0, 4.0, 0.0, 1.0])
# The nine Chebyshev points of [0, 1], ends included: the nodes of a round of root location.
_CHEBYSHEV = 0.5 - 0.5 * np.cos(np.pi * np.arange(9) / 8)


@dataclasses.dataclass(eq=False, repr=False)
class Trajectory:
    r"""A simulated motion of a kinematic snake along a gait (returned by :func:`simulate`).

    Attributes:
        t: sample times ``(T,)`` (``T = steps + 1``).
        g: the body link's poses, ``SE2`` of batch shape ``(T,)``.
        alpha: shapes ``(T, N - 1)``; ``alpha_dot``: their rates ``(T, N - 1)``.
        xi: body velocities ``(T, 3)`` of the body link, ``A(alpha) alpha_dot``.
        theta: the body heading, unwrapped (continuous), ``(T,)``.
        periods: the number of gait periods simulated (``None`` for a non-periodic gait).
        steps_per_period: integrator steps per period (``None`` for a non-periodic gait).
        singular_crossings: times where the gait crossed ``D = 0`` (removable points).
        snake, gait: what was simulated.
    """

    snake: object
    gait: object
    t: np.ndarray
    g: SE2
    theta: np.ndarray
    alpha: np.ndarray
    alpha_dot: np.ndarray
    xi: np.ndarray
    periods: object
    steps_per_period: object
    singular_crossings: np.ndarray
    _links: object = dataclasses.field(default=None, init=False, repr=False)

    def __post_init__(self):
        for arr in (self.t, self.theta, self.alpha, self.alpha_dot, self.xi, self.singular_crossings):
            arr.setflags(write=False)

    @property
    def x(self) -> np.ndarray:
        """``x(t)`` of the body frame, ``(T,)``."""
        return self.g.translation()[:, 0]

    @property
    def y(self) -> np.ndarray:
        """``y(t)`` of the body frame, ``(T,)``."""
        return self.g.translation()[:, 1]

    @property
    def link_poses(self) -> SE2:
        """World poses of all link centres, ``SE2`` of batch shape ``(T, N)``."""
        if self._links is None:
            self._links = self.snake.link_poses(self.alpha, self.g)
        return self._links

    def __len__(self) -> int:
        return self.t.shape[0]

    def __repr__(self) -> str:
        return f"Trajectory({len(self)} samples, t in [{self.t[0]:g}, {self.t[-1]:g}], gait {self.gait.name!r})"

    def _cycle_check(self, where: str) -> int:
        if self.gait.period is None:
            raise ValueError(f"Trajectory.{where}: the gait ({self.gait.name}) is not periodic; there is no cycle")
        p = self.periods
        if p is None or abs(p - round(p)) > 1e-9 or round(p) < 1:
            raise ValueError(
                f"Trajectory.{where}: the simulation covers {p!r} periods; simulate a whole number "
                "of periods (periods=1, 2, ...) to get per-cycle displacements"
            )
        n = int(round(p))
        if (len(self) - 1) % n:
            raise ValueError(
                f"Trajectory.{where}: the {len(self) - 1} steps do not split into {n} equal cycles; "
                "use periods=... with steps_per_period=..."
            )
        return n

    def cycle_displacements(self, _where: str = "cycle_displacements") -> np.ndarray:
        r"""``(x, y, theta)`` of ``g(t_k)^-1 g(t_k + T)`` for each simulated cycle ``k``, shape ``(periods, 3)``.

        ``theta`` is the unwrapped change of heading over the cycle. For a periodic gait
        every row is the same (the connection is invariant under the group).
        """
        n = self._cycle_check(_where)
        m = (len(self) - 1) // n
        starts = self.g[np.arange(n) * m]
        ends = self.g[(np.arange(n) + 1) * m]
        d = (starts.inverse() @ ends).xy_theta()
        d[:, 2] = self.theta[(np.arange(n) + 1) * m] - self.theta[np.arange(n) * m]
        return d

    def net_displacement(self) -> np.ndarray:
        r"""The net motion over one cycle, ``(x, y, theta)`` of ``g(t0)^-1 g(t0 + T)`` in the
        body frame at the cycle's start (``theta`` unwrapped), shape ``(3,)``.

        Raises:
            ValueError: for a non-periodic gait, or if a non-integer number of periods was
                simulated.
        """
        return self.cycle_displacements(_where="net_displacement")[0]


# ---------------------------------------------------------------------- the gait's samples
def _gait_samples(gait: Gait, t: np.ndarray, n_joints: int, where: str, rates: bool = True):
    """``alpha(t)`` (and ``alpha_dot(t)``) checked: real, finite, the right shape, ``|alpha_i| < pi``."""
    out = []
    for name, values in zip(("alpha", "alpha_dot"), gait.sample(t) if rates else (gait.alpha(t),)):
        if np.iscomplexobj(values):
            raise TypeError(f"{where}: argument 'gait' returned a complex {name}(t); expected real radians")
        values = np.asarray(values, dtype=float)
        if values.shape != t.shape + (n_joints,):
            raise ValueError(
                f"{where}: argument 'gait' returned {name}(t) of shape {values.shape} for t of shape "
                f"{t.shape}; expected {t.shape + (n_joints,)}"
            )
        if not np.isfinite(values).all():
            bad = ~np.all(np.isfinite(values), axis=-1)
            raise ValueError(f"{where}: argument 'gait' returned a non-finite {name} at t = {t[np.argmax(bad)]:.12g}")
        out.append(values)
    if (np.abs(out[0]) >= np.pi).any():
        k = int(np.argmax(np.any(np.abs(out[0]) >= np.pi, axis=-1)))
        raise ValueError(
            f"{where}: argument 'gait' leaves the valid shape range |alpha_i| < pi (links folding onto "
            f"each other) at t = {t[k]:.12g}, alpha = {out[0][k].tolist()}"
        )
    return out if rates else out[0]


def _rate_mismatch(t: np.ndarray, alpha: np.ndarray, alpha_dot: np.ndarray):
    r"""How far ``alpha_dot`` is from the derivative of ``alpha``: ``(rise, Simpson, allowed total)`` per step.

    Over each step (samples every half step) ``alpha(t_{n+1}) - alpha(t_n)`` is compared with
    Simpson's rule on ``alpha_dot`` at ``t_n, t_n + h/2, t_{n+1}``. For an exact derivative the
    mismatch is Simpson's error, far below the trapezoid-minus-Simpson difference (the error
    estimate of the cruder rule), which is the allowance; a wrong derivative misses by ``O(1)``.
    """
    h = t[2] - t[0]
    a, ad = np.ascontiguousarray(alpha.T), np.ascontiguousarray(alpha_dot.T)  # one row per joint
    rise = a[:, 2::2] - a[:, :-2:2]
    simpson = h / 6.0 * (ad[:, :-2:2] + 4.0 * ad[:, 1::2] + ad[:, 2::2])
    trapezoid = h / 2.0 * (ad[:, :-2:2] + ad[:, 2::2])
    allowed = 10.0 * np.abs(trapezoid - simpson).sum() + 1e-9 * (np.abs(rise).sum() + h * np.abs(ad).sum())
    return rise, simpson, float(allowed)


def _check_consistency(t: np.ndarray, alpha: np.ndarray, alpha_dot: np.ndarray, where: str) -> None:
    """Refuse a gait whose ``alpha_dot`` does not integrate to its ``alpha`` (:func:`_rate_mismatch`)."""
    rise, simpson, allowed = _rate_mismatch(t, alpha, alpha_dot)
    mismatch = np.abs(rise - simpson).sum(axis=0)
    if mismatch.sum() > allowed:
        k = int(np.argmax(mismatch))
        raise ValueError(
            f"{where}: argument 'gait' has an alpha_dot that is not the derivative of its alpha: over "
            f"[{t[2 * k]:.6g}, {t[2 * k + 2]:.6g}] alpha changes by {np.round(rise[:, k], 9).tolist()} "
            f"but alpha_dot integrates to {np.round(simpson[:, k], 9).tolist()}"
        )


def _periodicity(gait: Gait, t0: float, n_joints: int, where: str, a=None) -> tuple[np.ndarray, bool]:
    """``(alpha(t0 + T) - alpha(t0), whether that is zero to 1e-9)``; ``a``: the two samples, if known."""
    if a is None:
        a = _gait_samples(gait, np.array([t0, t0 + gait.period]), n_joints, where, rates=False)
    drift = a[1] - a[0]
    return drift, float(np.abs(drift).max()) <= 1e-9 * (1.0 + float(np.abs(a).max()))


# ---------------------------------------------------------------------- xi along the gait
@functools.lru_cache(maxsize=16)
def _unit_snake(snake: KinematicSnake) -> KinematicSnake:
    """The same snake measured in units of its length scale (so that nothing over- or underflows); snakes are immutable."""
    return KinematicSnake(snake.link_lengths / snake.length_scale, snake.body_link, snake.wheels)


def _ratio(unit: KinematicSnake, gait: Gait, t: np.ndarray, where: str):
    """``(alpha, alpha_dot, numerator alpha_dot, D, |numerator| |alpha_dot|)`` at times ``t``.

    The numerator and ``D`` are :meth:`~geomech.locomotion.snake.KinematicSnake.connection_parts`
    of the unit snake (length scale 1).
    """
    a, ad = _gait_samples(gait, t, unit.n_joints, where)
    num, det = unit.connection_parts(a)
    size = np.sqrt(np.einsum("kij,kij->k", num, num) * np.einsum("kj,kj->k", ad, ad)) + 1e-300
    return a, ad, np.einsum("kij,kj->ki", num, ad), det, size


_CHECK_FIRST = "check_gait(snake, gait) reports every meeting with D = 0 before a simulation"


def _limits(unit, gait, tk: np.ndarray, nk, dk, sk, time_scale: float, where: str) -> np.ndarray:
    """The limits of ``numerator / D`` along the gait at times ``tk`` where ``D`` is (nearly) zero.

    Lagrange extrapolation of degree 7 from the nodes ``t + j delta`` (``j = +-1..+-4``), where
    the ratio is well conditioned (``delta`` grows by 4 until every node has ``|D| >= 1e-4``);
    then the compatibility residual ``|n - D xi|`` decides between a removable point and a pole.
    """
    delta = np.full(tk.shape, 1e-3 * time_scale)
    values = np.empty(tk.shape + (3,))
    todo = np.ones(tk.shape, dtype=bool)
    for _ in range(6):
        nodes = tk[todo, None] + delta[todo, None] * _NODES
        _, _, n_n, d_n, _ = _ratio(unit, gait, nodes.reshape(-1), where)
        n_n, d_n = n_n.reshape(nodes.shape + (3,)), d_n.reshape(nodes.shape)
        done = np.all(np.abs(d_n) >= 100 * _NEAR_REL, axis=-1)
        rows = np.nonzero(todo)[0]
        values[rows[done]] = np.einsum("j,kji->ki", _WEIGHTS, n_n[done] / d_n[done][..., None])
        delta[rows[~done]] *= 4.0
        todo[rows[done]] = False
        if not todo.any():
            break
    else:
        raise ValueError(
            f"{where}: argument 'gait' stays on the singular set D = 0 around t = {tk[todo][0]:.12g} (wheel axles "
            "concurrent over a whole interval); the motion is not determined by the constraints there"
        )
    pole = np.linalg.norm(nk - dk[:, None] * values, axis=-1) > _POLE_REL * sk
    if pole.any():
        raise ValueError(
            f"{where}: argument 'gait' meets the singular set D = 0 near t = {tk[pole][0]:.12g} with a shape velocity "
            f"that the concurrent wheel axles forbid; the body velocity A(alpha) alpha_dot is infinite there. {_CHECK_FIRST}"
        )
    return values


def _xi_samples(unit, gait, t: np.ndarray, time_scale: float, where: str):
    """``(alpha, alpha_dot, xi, D, numerator alpha_dot, its size)`` at times ``t`` (1-D), in units of the length scale."""
    a, ad, n, det, size = _ratio(unit, gait, t, where)
    near = np.abs(det) < _NEAR_REL
    xi = n / np.where(near, 1.0, det)[:, None]
    if near.any():
        xi[near] = _limits(unit, gait, t[near], n[near], det[near], size[near], time_scale, where)
    return a, ad, xi, det, n, size


def _inverse_interpolation(d: np.ndarray) -> np.ndarray:
    r"""The weights of the value at ``D = 0`` of the polynomial through ``(D_j, f_j)``, a row of ``D_j`` per bracket.

    Lagrange's basis at 0, ``l_j(0) = prod_{m != j} D_m / (D_m - D_j)``: with ``f_j = t_j`` it is
    the root of ``D(t)`` (inverse interpolation), with ``f_j`` the numerator its value there.
    Equal ``D_j`` give inf or NaN: an estimate that is rejected.
    """
    j = np.arange(d.shape[-1])
    factors = d[:, None, :] / (d[:, None, :] - d[:, :, None])
    factors[:, j, j] = 1.0
    return factors.prod(axis=-1)


def _locate_sign_changes(unit, gait, lo, hi, time_scale: float, where: str):
    r"""Roots of ``D(t)`` in the brackets ``[lo, hi]`` (``D`` changes sign), all at once.

    Each round samples every open bracket at the nine Chebyshev points of ``[lo, hi]`` (one
    evaluation for all brackets) and reads the root off the polynomial through the points
    ``(D_j, t_j)`` taken as ``t(D)``, at ``D = 0`` (inverse interpolation); the same through
    every other point is its error estimate. A bracket of a fine grid closes in one round;
    where the two differ by more than ``1e-13 time_scale``, the bracket shrinks to the first
    pair of points with a sign change (to at most a fifth) and is sampled again.

    Returns:
        ``(roots, numerator alpha_dot at the roots, |numerator| |alpha_dot| there)``: the
        numerator interpolated through the same points, its size the largest at them.
    """
    roots, n_root, size = np.empty(lo.shape), np.empty(lo.shape + (3,)), np.empty(lo.shape)
    todo, tol = np.arange(lo.shape[0]), 1e-13 * time_scale
    while todo.size:
        t = lo[:, None] + (hi - lo)[:, None] * _CHEBYSHEV
        _, _, n, d, s = _ratio(unit, gait, t.reshape(-1), where)
        n, d, s = n.reshape(t.shape + (3,)), d.reshape(t.shape), s.reshape(t.shape)
        with np.errstate(divide="ignore", invalid="ignore"):
            weights = _inverse_interpolation(d)
            root = (weights * t).sum(axis=-1)
            error = np.abs(root - (_inverse_interpolation(d[:, ::2]) * t[:, ::2]).sum(axis=-1))
        narrow = hi - lo <= np.maximum(tol, 4.0 * np.spacing(np.abs(hi)))  # or a few floats apart
        done = narrow | ((error <= tol) & (lo <= root) & (root <= hi))
        root[narrow], weights[narrow] = lo[narrow], np.eye(9)[0]
        roots[todo[done]] = root[done]
        n_root[todo[done]] = np.einsum("kj,kji->ki", weights[done], n[done])
        size[todo[done]] = s[done].max(axis=-1)
        rows = np.nonzero(~done)[0]
        k = np.argmax((d[rows, :-1] > 0) != (d[rows, 1:] > 0), axis=-1)
        lo, hi, todo = t[rows, k], t[rows, k + 1], todo[rows]
    return roots, n_root, size


def _roots_from_samples(t, det, n, size, between, tol: float):
    r"""Roots of ``D`` in the brackets ``[t_k, t_{k+1}]`` (``k`` in ``between``) from the samples already taken.

    Inverse interpolation (:func:`_inverse_interpolation`) through the eight samples around
    each bracket (three before it, three after, fewer at an end of ``t``), where ``D`` is
    monotonic among them; the difference from the value through the first seven estimates the
    error of the latter, more than that of all eight.

    Returns:
        ``(roots, numerator at the roots, size, found)``: like :func:`_locate_sign_changes`, and
        which brackets are done (error at most ``tol``, the root inside the bracket).
    """
    window = np.minimum(np.maximum(between - 3, 0), t.shape[0] - 8)[:, None] + np.arange(8)
    d, tw = det[window], t[window]
    rising = d[:, 1:] > d[:, :-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        weights = _inverse_interpolation(d)
        root = (weights * tw).sum(axis=-1)
        error = np.abs(root - (_inverse_interpolation(d[:, :-1]) * tw[:, :-1]).sum(axis=-1))
    found = (rising.all(axis=-1) | ~rising.any(axis=-1)) & (error <= tol) & (t[between] <= root) & (root <= t[between + 1])
    return root, np.einsum("kj,kji->ki", weights, n[window]), size[window].max(axis=-1), found


def _crossings(unit, gait, t: np.ndarray, det: np.ndarray, n: np.ndarray, size: np.ndarray, time_scale: float,
               where: str):
    """Times where ``D`` changes sign between or at samples, and which of them are poles.

    ``n`` and ``size``: the numerator ``adj(omega_xi) b`` and its scale at the samples
    (:func:`_ratio`). A sample on ``D = 0`` (to rounding) with a sign change across it, or at
    either end, is a root; a sign change between samples is located from the samples around
    it (:func:`_roots_from_samples`) or, where they do not pin it down, by sampling the bracket
    (:func:`_locate_sign_changes`). A root is a pole where the numerator does not vanish with
    ``D`` (relative to its size).

    Returns:
        ``(times, pole)``, sorted by time.
    """
    s = np.where(np.abs(det) <= _ROUNDING, 0.0, np.sign(det))
    between = np.nonzero(s[:-1] * s[1:] < 0)[0]
    times, ratio = [np.empty(0)], [np.empty(0)]
    if not s.all():  # samples on D = 0
        on = np.nonzero((s[1:-1] == 0) & (s[:-2] * s[2:] < 0))[0] + 1
        on = np.concatenate([[0] if s[0] == 0 else [], on, [len(s) - 1] if s[-1] == 0 else []]).astype(int)  # ends too
        times.append(t[on]), ratio.append(np.linalg.norm(n[on], axis=-1) / size[on])
    if between.size and t.shape[0] >= 8:
        root, n_at, size_at, found = _roots_from_samples(t, det, n, size, between, 1e-13 * time_scale)
        times.append(root[found]), ratio.append(np.linalg.norm(n_at[found], axis=-1) / size_at[found])
        between = between[~found]
    if between.size:
        located, n_at, size_at = _locate_sign_changes(unit, gait, t[between], t[between + 1], time_scale, where)
        times.append(located), ratio.append(np.linalg.norm(n_at, axis=-1) / size_at)
    times, ratio = np.concatenate(times), np.concatenate(ratio)
    order = np.argsort(times)
    return times[order], ratio[order] > _POLE_REL


def _refuse_poles(gait, times, pole, where: str) -> None:
    if pole.any():
        tk = times[pole][0]
        a, ad = gait.alpha(tk), gait.alpha_dot(tk)
        raise ValueError(
            f"{where}: argument 'gait' crosses the singular set D = 0 at t = {tk:.12g}, alpha = "
            f"{np.round(a, 12).tolist()} with alpha_dot = {np.round(ad, 12).tolist()}, which the concurrent "
            "wheel axles forbid; the body velocity A(alpha) alpha_dot is infinite there (a pole, not a removable "
            f"singularity). {_CHECK_FIRST}"
        )


def _check_close_passes(t, xi, det, om, where: str) -> None:
    r"""Step doubling where ``|D|`` is small: raise if a close pass by ``D = 0`` is not resolved.

    ``t``, ``xi``, ``det``: the samples at the nodes and midpoints (half-step spacing). The
    Magnus increment is, to first order, Gauss' rule on ``xi``; Simpson's rule on the same
    steps is a cruder one, its error an upper estimate. Over each pair of steps (samples
    ``t_{4j} .. t_{4j+4}``) the two Simpson steps and the one Simpson step of twice the length
    differ by about 15 times the error of the two; where ``|D|`` is small the body velocity
    can change faster than the steps resolve, and this difference shows it.
    """
    pairs = om.shape[0] // 2
    if pairs == 0:
        return
    window = np.abs(det[: 4 * pairs + 1])
    close = np.minimum.reduce([window[k:4 * pairs:4] for k in range(4)] + [window[4::4]]) < _CLOSE_REL
    if not close.any():
        return
    j = np.nonzero(close)[0]
    h = t[2] - t[0]
    # two Simpson steps h/6 (x0 + 4 x1 + 2 x2 + 4 x3 + x4) minus one, 2h/6 (x0 + 4 x2 + x4): a fourth difference
    difference = h / 6.0 * np.einsum("k,jki->ji", _FOURTH_DIFFERENCE, xi[4 * j[:, None] + np.arange(5)])
    error = np.linalg.norm(difference, axis=-1) / 15.0
    if error.sum() > _CLOSE_TOL * (1.0 + np.abs(om).sum()):
        k = j[int(np.argmax(error))]
        near = slice(4 * k, 4 * k + 5)
        raise ValueError(
            f"{where}: argument 'gait' passes close to the singular set D = 0 near t = "
            f"{t[near][np.argmin(np.abs(det[near]))]:.12g} (|D| = {np.abs(det[near]).min():.3g} "
            f"length scales) faster than the steps resolve: estimated error {error.sum():.3g}; "
            "use more steps_per_period (or steps), or a gait that stays farther from D = 0"
        )


def body_velocity_along(snake: KinematicSnake, gait: Gait, t) -> np.ndarray:
    r"""The body velocity ``xi(t) = A(alpha(t)) alpha_dot(t)`` along a gait, singular crossings resolved.

    Where ``D`` is (nearly) zero, ``xi`` is the limit along the gait; between consecutive
    times of ``t`` every sign change of ``D`` is located and refused if it is a pole.

    Args:
        snake: a snake with three wheels; gait: a gait with ``n_shape = N - 1``;
        t: increasing times ``(K,)``.

    Returns:
        ``(K, 3)``.

    Example:
        >>> import geomech
        >>> xi = body_velocity_along(geomech.KinematicSnake.paper(), geomech.paper_gait(), [0.0, 1.0])
        >>> xi.shape
        (2, 3)
    """
    where = "body_velocity_along"
    _check_model(snake, gait, where)
    tt = as_array(t, "t", where=where)
    if tt.ndim != 1 or np.any(np.diff(tt) <= 0):
        raise ValueError(f"{where}: argument 't' must be a 1-D array of increasing times, got shape {tt.shape}")
    unit = _unit_snake(snake)
    time_scale = gait.period if gait.period is not None else 1.0
    _, _, xi, det, n, size = _xi_samples(unit, gait, tt, time_scale, where)
    _refuse_poles(gait, *_crossings(unit, gait, tt, det, n, size, time_scale, where), where)
    return xi * np.array([snake.length_scale, snake.length_scale, 1.0])


# ---------------------------------------------------------------------- simulate
def _check_model(snake, gait, where: str) -> None:
    require_instance(snake, KinematicSnake, "snake", where=where)
    if not snake.has_connection:
        snake.connection_parts(np.zeros(snake.n_joints))  # raises with the explanation
    require_instance(gait, Gait, "gait", where=where)
    if gait.n_shape != snake.n_joints:
        raise ValueError(
            f"{where}: argument 'gait' has {gait.n_shape} shape variable(s), but this {snake.n_links}-link "
            f"snake has {snake.n_joints} joints"
        )
    period = gait.period
    if period is not None and (not is_real_number(period) or not math.isfinite(period) or period <= 0):
        raise ValueError(f"{where}: argument 'gait' has period {period!r}; expected a positive finite number or None")


def _time_grid(gait, periods, steps_per_period, t0, duration, steps, where: str):
    """Validate the request: ``(t0, duration, steps, periods or None, time scale)``."""
    if not is_real_number(t0) or not math.isfinite(t0):
        raise ValueError(f"{where}: argument 't0' must be a finite number, got {t0!r}")
    steps_per_period = positive_integer(
        DEFAULT_STEPS_PER_PERIOD if steps_per_period is None else steps_per_period, "steps_per_period", where=where
    )
    period = gait.period
    if duration is not None:
        duration = positive_number(duration, "duration", where=where)
        if steps is None:
            steps = max(1, math.ceil(steps_per_period * min(duration / (2 * math.pi), 1e18)))
        steps = positive_integer(steps, "steps", where=where)
        n_periods = None if period is None else duration / period
    else:
        if steps is not None:
            raise ValueError(f"{where}: argument 'steps' needs 'duration'; with periods use 'steps_per_period'")
        if period is None:
            raise ValueError(f"{where}: argument 'gait' ({gait.name}) is not periodic; pass duration=... (and steps=...)")
        n_periods = positive_number(periods, "periods", where=where)
        duration = n_periods * period
        steps = max(1, round(min(n_periods * steps_per_period, 1e18)))
    if 4 * steps + 1 > MAX_SAMPLES:
        raise ValueError(
            f"{where}: the request needs {steps} steps ({4 * steps + 1} samples of the gait, about "
            f"{(4 * steps + 1) * 1e-6:.3g} GB), more than the {MAX_SAMPLES} samples one call accepts; "
            "simulate fewer periods or fewer steps, or continue from the last pose with g0=..."
        )
    if period is not None and abs(t0) >= period:
        t0 = math.fmod(t0, period)  # exact: the same phase of a periodic gait, without the lost digits
    h = duration / steps
    if np.spacing(abs(t0) + duration) > 1e-10 * h:
        raise ValueError(
            f"{where}: argument 't0' = {t0:.6g} is so large that consecutive floats near it are "
            f"{np.spacing(abs(t0) + duration):.3g} apart, not far below the step {h:.3g}; shift the gait's time origin"
        )
    return t0, duration, steps, n_periods, steps_per_period


def simulate(snake: KinematicSnake, gait: Gait, periods=1, steps_per_period: int | None = None,
             g0: SE2 | None = None, *, t0: float = 0.0, duration: float | None = None,
             steps: int | None = None) -> Trajectory:
    r"""Reconstruct the motion ``g(t)`` of the body frame along a gait.

    Solves ``g_dot = g hat(xi)``, ``xi = A(alpha(t)) alpha_dot(t)`` (paper eqs. (37), (119))
    with the sixth-order Magnus method (:func:`geomech.integrators.magnus6_increments`), the
    body velocity sampled at the start and the three Gauss-Legendre nodes of every step:
    since ``xi`` does not depend on ``g``, each step is a closed formula in its samples.
    Where ``|D|`` is small ``xi`` is the limit along the gait; sign changes of ``D`` between
    samples are located (inverse interpolation) and refused if they are
    poles (:func:`check_gait` reports them beforehand); a close pass by ``D = 0`` that the
    steps do not resolve (step-doubling error estimate above 1e-6 of the motion; a tangential
    touch between two samples shows only there) is refused, naming the time and the distance.
    The gait is checked at the samples: real, finite, ``|alpha_i| < pi``, ``alpha_dot``
    consistent with ``alpha`` (Simpson's rule), ``alpha(t0 + period) = alpha(t0)``. For a
    periodic gait ``t0`` is reduced modulo the period, so ``Trajectory.t`` starts at ``fmod(t0, period)``.

    Args:
        snake: a :class:`~geomech.locomotion.snake.KinematicSnake` with three wheels.
        gait: a :class:`geomech.locomotion.gaits.Gait` with ``n_shape = N - 1``.
        periods: number of gait periods to simulate (needs ``gait.period``); may be
            fractional, but :meth:`Trajectory.net_displacement` then refuses.
        steps_per_period: integrator steps per period (default ``DEFAULT_STEPS_PER_PERIOD`` = 512;
            the final-pose error for the paper's gait is ~2e-12 with 64 steps, ~2e-14, the
            level of rounding, from 128 on).
        g0: the body frame's initial pose (identity by default).
        t0, duration: start time; simulate ``[t0, t0 + duration]`` instead of whole periods
            (required for a non-periodic gait).
        steps: number of steps when ``duration`` is given (default ``steps_per_period`` per
            ``2 pi`` seconds).

    Returns:
        a :class:`Trajectory`.

    Raises:
        TypeError: a snake, gait or ``g0`` of the wrong type, or a gait returning complex values.
        ValueError: a gait leaving ``|alpha_i| < pi``, crossing ``D = 0`` at a pole, running
            along ``D = 0`` or passing it unresolved, an inconsistent or non-periodic gait,
            a request of more than ``MAX_SAMPLES`` samples, or bad numbers.
    """
    where = "simulate"
    _check_model(snake, gait, where)
    g0 = SE2.identity() if g0 is None else require_se2(g0, "g0", single=True, where=where)
    t0, duration, steps, n_periods, steps_per_period = _time_grid(
        gait, periods, steps_per_period, t0, duration, steps, where)
    h = duration / steps
    t_all = t0 + h * np.append((np.arange(steps)[:, None] + _STAGES).reshape(-1), steps)  # t_n, Gauss nodes
    unit = _unit_snake(snake)
    time_scale = gait.period if gait.period is not None else 1.0
    alpha, alpha_dot, xi, det, n, size = _xi_samples(unit, gait, t_all, time_scale, where)
    _check_consistency(t_all[0::2], alpha[0::2], alpha_dot[0::2], where)  # nodes and midpoints
    if gait.period is not None:
        one_period = 4 * steps_per_period  # the sample index of t0 + period, if simulated
        known = alpha[[0, one_period]] if duration >= gait.period and one_period < alpha.shape[0] else None
        if known is not None and t_all[one_period] != t0 + gait.period:
            known = None
        drift, periodic = _periodicity(gait, t0, snake.n_joints, where, known)
        if not periodic:
            raise ValueError(
                f"{where}: argument 'gait' declares period {gait.period!r} but alpha(t0 + period) - alpha(t0) = "
                f"{np.round(drift, 12).tolist()} at t0 = {t0!r}; it is not periodic"
            )
    crossings, pole = _crossings(unit, gait, t_all, det, n, size, time_scale, where)
    _refuse_poles(gait, crossings, pole, where)
    om = _magnus6(xi[1::4], xi[2::4], xi[3::4], h)  # checked samples: magnus6_increments without the checks
    _check_close_passes(t_all[0::2], xi[0::2], det[0::2], om, where)
    scale = np.array([snake.length_scale, snake.length_scale, 1.0])
    g, theta = _compose(g0, om * scale)
    return Trajectory(snake=snake, gait=gait, t=t_all[0::4], g=g, theta=theta, alpha=alpha[0::4],
                      alpha_dot=alpha_dot[0::4], xi=xi[0::4] * scale, periods=n_periods,
                      steps_per_period=steps_per_period if gait.period is not None else None,
                      singular_crossings=crossings)


# ---------------------------------------------------------------------- check_gait
@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class GaitCheck:
    r"""What :func:`check_gait` found (seconds, radians; ``print`` it for a report).

    Attributes:
        gait, snake: what was checked; t0, duration: the time window.
        crossings: times ``(K,)`` where the gait meets ``D = 0``; alpha_at_crossings: ``(K, N - 1)``.
        removable: ``(K,)``: the body velocity has a finite limit there (else a pole, which
            :func:`simulate` refuses); limits: ``(K, 3)`` those limits (NaN at a pole).
        closest_distance, closest_time: elsewhere, the smallest local minimum of ``|D|`` along
            the samples (in length scales) and its time; NaN if there is none.
        rate_error, rate_error_time: the largest ``|alpha(t + h) - alpha(t) - Simpson's rule on
            alpha_dot| / h`` over the steps (rad/s) and where; rates_consistent: within the allowance.
        period: the declared period or ``None``; periodicity_error: ``max |alpha(t0 + period) - alpha(t0)|``;
            periodic: whether that is zero to :func:`simulate`'s tolerance (``None`` without a period).
    """

    gait: str
    snake: str
    t0: float
    duration: float
    crossings: np.ndarray
    alpha_at_crossings: np.ndarray
    removable: np.ndarray
    limits: np.ndarray
    closest_distance: float
    closest_time: float
    rate_error: float
    rate_error_time: float
    rates_consistent: bool
    period: object
    periodicity_error: object
    periodic: object

    def __post_init__(self):
        for arr in (self.crossings, self.alpha_at_crossings, self.removable, self.limits):
            arr.setflags(write=False)

    @property
    def ok(self) -> bool:
        """Whether :func:`simulate` accepts the gait (no pole, consistent rates, periodic if it says so)."""
        return bool(self.removable.all()) and self.rates_consistent and self.periodic is not False

    def summary(self) -> str:
        """The report, one finding a line."""
        lines = [f"check_gait: {self.gait} on {self.snake}, t in [{self.t0:.6g}, {self.t0 + self.duration:.6g}]",
                 f"  alpha_dot {'agrees with' if self.rates_consistent else 'is NOT the derivative of'} alpha: largest "
                 f"mismatch {self.rate_error:.3g} rad/s near t = {self.rate_error_time:.6g}"]
        if self.period is not None:
            lines.append(f"  periodic: {'yes' if self.periodic else 'NO'}, period {self.period:.6g} s, "
                         f"|alpha(t0 + period) - alpha(t0)| = {self.periodicity_error:.3g} rad")
        lines.append(f"  meets D = 0: {len(self.crossings)} time(s)")
        lines += [f"    t = {t:.9g}, alpha = {(np.round(a, 6) + 0.0).tolist()}: " + (  # + 0.0: no -0.0
                  f"removable, xi -> {(np.round(xi, 6) + 0.0).tolist()}" if ok else "POLE: the body velocity is infinite")
                  for t, a, ok, xi in zip(self.crossings, self.alpha_at_crossings, self.removable, self.limits)]
        lines.append(f"  closest approach otherwise: |D| = {self.closest_distance:.3g} length scales at t = "
                     f"{self.closest_time:.6g}" if np.isfinite(self.closest_distance) else "  no other approach to D = 0")
        return "\n".join(lines + [f"  simulate() {'accepts' if self.ok else 'refuses'} it"])

    __repr__ = summary


def check_gait(snake: KinematicSnake, gait: Gait, samples: int = 1024, *, t0: float = 0.0,
               duration: float | None = None) -> GaitCheck:
    r"""Check a gait on a snake before simulating it: where it meets ``D = 0``, and how.

    Runs :func:`simulate`'s own checks on ``samples`` equal intervals of one period from ``t0``
    (or of ``[t0, t0 + duration]``) and reports instead of refusing: every meeting with
    ``D = 0``, removable (the numerator of :meth:`~geomech.locomotion.snake.KinematicSnake.body_velocity_parts` vanishes
    too; the limit of ``xi``) or a pole; the closest approach elsewhere (where a touch between
    two samples shows); whether ``alpha_dot`` integrates to ``alpha``; periodicity. ``D = 0``
    where the wheeled links' axles are concurrent or parallel (:mod:`geomech.locomotion.snake`):
    at the straight shape, at arc shapes, and twice a period along any gait with
    ``alpha(t + T/2) = -alpha(t)`` (a zero-mean serpenoid), generically at a pole.

    Args:
        snake: a :class:`~geomech.locomotion.snake.KinematicSnake` with three wheels.
        gait: a :class:`~geomech.locomotion.gaits.Gait` with ``n_shape = N - 1``.
        samples: sample intervals (at least 2, rounded up to an even number).
        t0, duration: the window (``duration`` required for a non-periodic gait).

    Example:
        >>> import geomech
        >>> report = check_gait(geomech.KinematicSnake.paper(), geomech.paper_gait())
        >>> report.crossings.shape, bool(report.removable.all()), report.ok
        ((2,), True, True)
    """
    where = "check_gait"
    _check_model(snake, gait, where)
    steps = (positive_integer(samples, "samples", minimum=2, where=where) + 1) // 2
    t0, duration, steps, _, _ = _time_grid(gait, 1, steps, t0, duration, None if duration is None else steps, where)
    t = t0 + 0.5 * duration / steps * np.arange(2 * steps + 1)
    unit, time_scale = _unit_snake(snake), gait.period if gait.period is not None else 1.0
    alpha, alpha_dot, n, det, size = _ratio(unit, gait, t, where)
    times, pole = _crossings(unit, gait, t, det, n, size, time_scale, where)
    limits = np.full(times.shape + (3,), np.nan)
    if (~pole).any():
        _, _, nk, dk, sk = _ratio(unit, gait, times[~pole], where)
        limits[~pole] = _limits(unit, gait, times[~pole], nk, dk, sk, time_scale, where)
    # local minima of |D| with no sign change beside them; a window of one period wraps around
    wraps = gait.period is not None and duration == gait.period
    d = np.concatenate([det[-2:-1] if wraps else [-np.inf], det, det[1:2] if wraps else [-np.inf]])
    size, sign = np.abs(d), np.sign(d)
    minima = np.nonzero((size[1:-1] <= size[:-2]) & (size[1:-1] <= size[2:]) & (sign[:-2] == sign[1:-1])
                        & (sign[1:-1] == sign[2:]) & (size[1:-1] > _ROUNDING))[0]
    k = minima[np.argmin(size[1:-1][minima])] if minima.size else None
    rise, simpson, allowed = _rate_mismatch(t, alpha, alpha_dot)
    mismatch = np.abs(rise - simpson).sum(axis=0)
    worst = int(np.argmax(mismatch))
    drift, periodic = (None, None) if gait.period is None else _periodicity(gait, t0, snake.n_joints, where)
    return GaitCheck(
        gait=gait.name, snake=repr(snake), t0=float(t0), duration=float(duration), crossings=times,
        alpha_at_crossings=gait.alpha(times), removable=~pole,
        limits=limits * np.array([snake.length_scale, snake.length_scale, 1.0]),
        closest_distance=math.nan if k is None else float(size[k + 1]), closest_time=math.nan if k is None else float(t[k]),
        rate_error=float(mismatch[worst] / (t[2] - t[0])), rate_error_time=float(t[2 * worst + 1]),
        rates_consistent=bool(mismatch.sum() <= allowed), period=gait.period,
        periodicity_error=None if drift is None else float(np.abs(drift).max()), periodic=periodic)
