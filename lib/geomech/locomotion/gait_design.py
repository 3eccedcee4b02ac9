r"""Gait design: the Fourier gait that moves a snake with three wheels farthest, or most efficiently, per cycle.

:func:`design_gait` maximises the net displacement per cycle (``"displacement"``) or that per unit path length
in shape space (``"efficiency"``, :func:`path_length`) within joint limits and a margin from ``D = 0``: SLSQP
(scipy, imported when used) on the first-order estimate with its exact gradient (:func:`first_order_objective`),
then on the simulated objective by finite differences. Any number ``n`` of joints: the gradient uses the
curvature 2-form :func:`~geomech.locomotion.connection_fields.curvature`."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from geomech.validation import positive_integer, positive_number, require_gait, require_snake, tolerance
from geomech.locomotion import connection_fields
from geomech.locomotion.gaits import FourierGait, Gait
from geomech.locomotion.snake import KinematicSnake

__all__ = ["OBJECTIVES", "GaitDesign", "path_length", "first_order_objective", "default_start", "design_gait"]

#: The objectives :func:`design_gait` maximises.
OBJECTIVES = ("displacement", "efficiency")


def _check(snake, gait, objective, component, where: str, name: str = "gait") -> int:
    require_snake(snake, where=where)
    if not isinstance(gait, FourierGait) or gait.n_shape != snake.n_joints:
        raise TypeError(f"{where}: argument '{name}' must be a FourierGait of {snake.n_joints} joint angles (the "
                        f"snake's), got {gait!r:.60}")
    if objective not in OBJECTIVES:
        raise ValueError(f"{where}: argument 'objective' must be one of {OBJECTIVES}, got {objective!r}")
    try:
        return connection_fields.component_index(component)
    except ValueError as exc:  # named in the caller's words
        raise ValueError(f"{where}: {exc}") from None


def _basis(order: int, period: float, samples: int):
    """The Fourier basis ``phi`` and its derivative at ``samples`` times, ``(m, 2 order + 1)``: ``alpha = phi @ c.T``."""
    kw = 2.0 * np.pi / period * np.arange(1, order + 1)
    phase = np.outer(period * np.arange(samples) / samples, kw)
    phi, dphi = np.ones((samples, 2 * order + 1)), np.zeros((samples, 2 * order + 1))
    phi[:, 1::2], phi[:, 2::2] = np.cos(phase), np.sin(phase)
    dphi[:, 1::2], dphi[:, 2::2] = -kw * np.sin(phase), kw * np.cos(phase)
    return phi, dphi


def path_length(gait: Gait, samples: int = 256) -> float:
    r"""The length ``P = int_0^T |alpha_dot| dt`` of one period of a gait in shape space (radians).

    Example:
        >>> import geomech
        >>> round(path_length(geomech.EllipseGait([0.3, -0.3], [0.2, 0.2])), 12)   # 2 pi r
        1.256637061436
    """
    require_gait(gait, periodic=True, where="path_length")
    m = positive_integer(samples, "samples", minimum=3, where="path_length")
    speed = np.linalg.norm(gait.alpha_dot(gait.period * np.arange(m) / m), axis=-1)
    return float(speed.mean() * gait.period)


def first_order_objective(snake: KinematicSnake, gait: FourierGait, objective: str = "displacement",
                          component="x", samples: int = 128) -> tuple[float, np.ndarray]:
    r"""``(J, dJ/dc)``: the first-order objective and its exact gradient ``(n, 2 order + 1)`` in the coefficients ``c``.

    ``J = oint A^k . dalpha = int_0^T A^k(alpha) . alpha_dot dt`` (``= iint dA^k`` over a spanning surface, by
    Stokes), or ``J / P`` for ``"efficiency"``. Vary the gait by ``delta alpha``, integrate the term
    ``A_i delta alpha_dot_i`` by parts over the period (no boundary term: the gait is closed)::

        delta J = int (d_j A_i delta alpha_j alpha_dot_i - d_j A_i alpha_dot_j delta alpha_i) dt
                = int F^k_ji delta alpha_j alpha_dot_i dt = int F^k(delta alpha, alpha_dot) dt

    with ``F^k_ji = d_j A_ki - d_i A_kj`` the curvature 2-form ``dA^k``
    (:func:`~geomech.locomotion.connection_fields.curvature`): the variation of the line integral of a 1-form
    along a closed curve is the integral of its exterior derivative contracted with the variation and the
    tangent. For two joints ``F^k(u, v) = dA^k (u_1 v_2 - u_2 v_1)``, ``dA^k`` the height function: moving the
    boundary out adds a strip of height ``dA^k``. Here ``d alpha / dc_jq = phi_q(t) e_j``; it needs ``A``
    smooth along the gait only. ``dP/dc = int (alpha_dot / |alpha_dot|) . d alpha_dot/dc dt``. Periodic
    trapezoidal rule on ``samples`` points; NaN if the gait meets ``D = 0``.

    Example:
        >>> import geomech
        >>> snake, gait = geomech.KinematicSnake.paper(), FourierGait([[0.5, 0.2, 0], [-0.5, 0, -0.2]], 2 * np.pi)
        >>> value, grad = first_order_objective(snake, gait)
        >>> round(value, 6), grad.shape
        (0.144774, (2, 3))
    """
    where = "first_order_objective"
    k = _check(snake, gait, objective, component, where)
    return _first_order(snake, gait, objective, k, positive_integer(samples, "samples", minimum=8, where=where))


def _first_order(snake, gait, objective, k, samples, gradient=True):  # checked; gradient=False: (J, no gradient)
    phi, dphi = _basis(gait.n_harmonics, gait.period, samples)
    a, ad, dt = phi @ gait.coefficients.T, dphi @ gait.coefficients.T, gait.period / len(phi)
    value = dt * float(np.einsum("mi,mi->", snake.connection(a, singular="nan")[:, k, :], ad))
    if not gradient:  # the log's estimate of an iterate: no curvature needed
        return (value / path_length(gait, samples) if objective == "efficiency" else value), np.zeros(0)
    F = connection_fields.curvature(snake, a)[:, k]
    grad = dt * np.einsum("mji,mi->jm", F, ad) @ phi  # row j: int F^k(e_j, alpha_dot) phi_q dt
    if objective == "efficiency":
        speed = np.linalg.norm(ad, axis=1)
        P, dP = dt * speed.sum(), dt * (ad.T / np.maximum(speed, 1e-300)) @ dphi
        value, grad = value / P, (grad * P - value * dP) / P**2
    return value, grad


@dataclasses.dataclass(frozen=True, eq=False)
class GaitDesign:
    r"""What :func:`design_gait` found: the best feasible ``gait``, the ``objective``, its simulated ``value`` and ``net``
    displacement per cycle ``(3,)``; ``limit_margin = limit - max |alpha_j|``, ``singular_margin = min distance -
    margin`` (``>= 0`` if met, at 8 times the samples); per iterate of the best start (the start first) the simulated
    objective ``history`` (NaN if it fails), the first-order ``estimates``, ``feasible`` (at the samples), ``(K,)``,
    ``refined_from`` the simulated stage's first; the starts' ``start_values``; ``success``: whether each SLSQP stage
    (first-order, simulated) met its tolerance (None: not run), SLSQP's ``message``."""

    gait: FourierGait
    objective: str
    value: float
    net: np.ndarray
    limit_margin: float
    singular_margin: float
    history: np.ndarray
    estimates: np.ndarray
    feasible: np.ndarray
    refined_from: int
    start_values: np.ndarray
    success: tuple
    message: str


class _Problem:
    """The design problem in the flat coefficients ``x``: objectives, constraints and the log of iterates."""

    def __init__(self, snake, objective, k, order, period, samples, steps, limit, margin, side):
        self.snake, self.objective, self.k, self.period = snake, objective, k, period
        self.shape = (snake.n_joints, 2 * order + 1)
        self.steps, self.margin, self.side, self.samples, self.log, self.cache = steps, margin, side, samples, [], {}
        self.phi = _basis(order, period, samples)[0]
        self.bound = limit * math.cos(math.pi * order / samples)  # Riesz: then |alpha_j| <= limit everywhere
        self.constraint = {"type": "ineq", "fun": self.margins, "jac": self.jacobian}

    def cached(self, kind, x, compute):  # SLSQP evaluates an iterate before the log (callback) revisits it
        return self.cache[key] if (key := (kind, x.tobytes())) in self.cache else self.cache.setdefault(key, compute(x))

    def estimate(self, x, gradient=True):  # minus the first-order objective and its gradient (large where D = 0 is met)
        v, g = _first_order(self.snake, FourierGait(x.reshape(self.shape), self.period), self.objective, self.k,
                            self.samples, gradient)
        return (-v, -g.ravel()) if np.isfinite(v) and np.isfinite(g).all() else (1e3, np.zeros(x.size))

    def simulated(self, x):
        try:
            gait = FourierGait(x.reshape(self.shape), self.period)
            net = self.snake.simulate(gait, steps_per_period=self.steps).net_displacement()[self.k]
        except ValueError:  # the trial gait meets D = 0 at a pole
            return math.nan
        return float(net / path_length(gait) if self.objective == "efficiency" else net)

    def distance(self, a):  # the first-order distance from D = 0, negative on the other side than the start
        return self.side * np.sign(self.snake.constraint_determinant(a)) * connection_fields.distance_to_singular_set(
            self.snake, a)

    def margins(self, x, phi=None, bound=None):  # bound -+ alpha_j, distance - margin at the samples (or phi's)
        if phi is None:
            return self.cached("margins", x, lambda x: self.margins(x, self.phi, self.bound))
        a = phi @ x.reshape(self.shape).T
        return np.concatenate([(bound - np.stack([a, -a])).ravel(), self.distance(a) - self.margin])

    def jacobian(self, x, h=1e-4):  # of margins: exact for the limits, central differences of the distance (one call)
        a, (m, q), n = self.phi @ x.reshape(self.shape).T, self.phi.shape, self.shape[0]
        da = np.zeros((m, n, n * q))  # d alpha[sample, joint] / d x
        for j in range(n):
            da[:, j, j * q:(j + 1) * q] = self.phi
        d = self.distance(a + np.concatenate([np.eye(n), -np.eye(n)])[:, None] * h)  # (2 n, m): a + h e_j, a - h e_j
        return np.concatenate([-da.reshape(n * m, -1), da.reshape(n * m, -1), np.einsum("jm,mjp->mp", (d[:n] - d[n:]) / (2 * h), da)])

    def record(self, x):
        x = np.array(x, dtype=float)  # a copy (SLSQP reuses its array); the estimate's value (no gradient), NaN at D = 0
        estimate = -(self.cache.get(("estimate", x.tobytes())) or self.estimate(x, False))[0]
        self.log.append((x.reshape(self.shape), self.cached("simulated", x, self.simulated),
                         estimate if estimate != -1e3 else math.nan, self.margins(x).min() >= -1e-8))

    def run(self, minimize, fun, jac, x0, iterations):  # every iterate recorded, the start first
        self.record(x0)  # simulated: objective / |its start value| (ftol relative), forward differences with h = 1e-7
        s = 1.0 / (abs(v) if not jac and math.isfinite(v := self.log[-1][1]) and v else 1.0)
        return minimize(fun if jac else (lambda x: s * fun(x)), x0, jac=jac or "2-point", method="SLSQP", constraints=[self.constraint], callback=self.record,
                        options={"maxiter": iterations, "ftol": 1e-8, **({} if jac else {"finite_diff_rel_step": 1e-7})}
                        ) if iterations else None

    def best(self):  # the feasible iterate with the largest simulated objective
        return max((e for e in self.log if e[3] and np.isfinite(e[1])), key=lambda e: e[1], default=(None, -math.inf))


def default_start(n_joints: int, limit=math.radians(40.0)) -> FourierGait:
    r""":func:`design_gait`'s default start: a serpenoid of amplitude ``limit / 4`` about a bent shape, period ``2 pi``.

    ``alpha_j(t) = s_j limit / 2 + limit / 4 sin(t + j pi / 2)`` (``j = 1..n``; the wave runs from the tail, a
    phase lag of ``-90`` degrees), ``s_j = +1`` for the first ``ceil(n / 2)`` joints and ``-1`` for the others.
    For two joints it is the clockwise circle about ``(limit / 2, -limit / 2)`` where the paper's snake moves
    forward; for the longer snakes of the book (wheels 1, 2, 4 on four links, 1, 3, 5 or 2, 3, 4 on five) it
    stays on one side of ``D = 0`` and moves them forward (a zero-mean serpenoid cannot: it meets ``D = 0``).

    Example:
        >>> default_start(2, 0.4).coefficients
        array([[ 0.2,  0.1,  0. ],
               [-0.2,  0. , -0.1]])
    """
    n = positive_integer(n_joints, "n_joints", minimum=1, where="default_start")
    limit = positive_number(limit, "limit", where="default_start")
    j = np.arange(n)
    bend = np.where(j < (n + 1) // 2, 1.0, -1.0) * (limit / 2)
    return FourierGait(np.stack([bend, np.array([1.0, 0.0, -1.0, 0.0])[j % 4] * (limit / 4),
                                 np.array([0.0, -1.0, 0.0, 1.0])[j % 4] * (limit / 4)], axis=1), 2 * np.pi)


def design_gait(snake: KinematicSnake, objective: str = "displacement", order: int = 2, *, limit=math.radians(40.0),
                margin=math.radians(5.0), component="x", initial: FourierGait | None = None, starts: int = 1,
                perturbation=0.02, seed=0, samples: int = 128, iterations: int = 100, refine: int = 100,
                steps_per_period: int = 64) -> GaitDesign:
    r"""The Fourier gait of order ``order`` that maximises ``objective`` of ``component`` (see the module).

    Args:
        snake: a snake with three wheels (``n`` joints); limit: the joint limit (radians, below pi); margin: the smallest first-order
            distance from ``D = 0`` (radians), on the start's side, imposed at ``samples`` times (there
            ``|alpha_j| <= limit cos(pi order / samples)``: by Riesz's lemma ``|alpha_j| <= limit`` everywhere).
        initial: the start (at most ``order`` harmonics); default :func:`default_start`.
        starts, perturbation, seed: ``initial`` plus ``perturbation`` times normal noise from
            ``numpy.random.default_rng(seed)``; the best after the first stage is refined.
        iterations, refine: the most SLSQP iterations of the two stages (0: none; each stops when the objective changes
            by less than 1e-8 of the start's; a simulated stage that fails otherwise restarts from its best, at most
            twice, and ``success`` is its last run's); steps_per_period: of every simulation.

    Returns a :class:`GaitDesign`. Raises ImportError without scipy; TypeError, ValueError for bad arguments,
    or if no iterate is feasible.
    """
    where = "design_gait"
    try:
        from scipy.optimize import minimize
    except ImportError as exc:  # pragma: no cover - scipy is installed with the tests
        raise ImportError(f"{where} needs scipy: pip install scipy (or geomech[design])") from exc
    order, starts, samples, steps, iterations, refine = (
        positive_integer(v, name, minimum=low, where=where) for v, name, low in (
            (order, "order", 1), (starts, "starts", 1), (samples, "samples", 8),
            (steps_per_period, "steps_per_period", 8), (iterations, "iterations", 0), (refine, "refine", 0)))
    limit, margin = positive_number(limit, "limit", where=where), tolerance(margin, "margin", where=where)
    if limit >= math.pi:
        raise ValueError(f"{where}: argument 'limit' must be below pi (links folding onto each other), got {limit!r}")
    require_snake(snake, where=where)
    gait0 = default_start(snake.n_joints, limit) if initial is None else initial
    k = _check(snake, gait0, objective, component, where, "initial")
    if gait0.n_harmonics > order:
        raise ValueError(f"{where}: argument 'initial' has {gait0.n_harmonics} harmonics, more than order = {order}")
    noise = tolerance(perturbation, "perturbation", where=where)
    rng = np.random.default_rng(None if seed is None else positive_integer(seed, "seed", minimum=0, where=where))
    c0 = np.pad(gait0.coefficients, ((0, 0), (0, 2 * (order - gait0.n_harmonics))))
    side = float(np.sign(np.mean(snake.constraint_determinant(gait0.alpha(np.arange(64) * gait0.period / 64)))))
    problems = [_Problem(snake, objective, k, order, gait0.period, samples, steps, limit, margin, side)
                for _ in range(starts)]
    runs = [[p.run(minimize, lambda x, p=p: p.cached("estimate", x, p.estimate), True,
                   (c0 + noise * rng.standard_normal(c0.shape)).ravel(), iterations)]
            for p in problems]
    p, runs = max(zip(problems, runs), key=lambda pair: pair[0].best()[1])
    refined_from = len(p.log)
    for _ in range(3 if refine and p.best()[0] is not None else 0):  # restarted from the best if SLSQP fails, <= twice
        runs[1:] = [p.run(minimize, lambda x: np.nan_to_num(-p.cached("simulated", x, p.simulated), nan=1e3), None,
                          p.best()[0].ravel(), refine)]
        if runs[1].success or runs[1].status == 9:  # converged, or out of iterations (9): no restart
            break
    c_best, value = p.best()[:2]
    if c_best is None:
        raise ValueError(f"{where}: no feasible gait found from argument 'initial'; start within the limits")
    gait = FourierGait(c_best, p.period, name=f"{objective}-optimal Fourier gait of order {order}")
    dense, n = p.margins(c_best, _basis(order, p.period, 8 * p.samples)[0], limit), 16 * p.samples * p.shape[0]
    return GaitDesign(gait, objective, float(value), snake.simulate(gait, steps_per_period=p.steps).net_displacement(),
                      float(dense[:n].min()), float(dense[n:].min()), *(np.array([e[i] for e in p.log]) for i in (1, 2, 3)),
                      refined_from, np.array([q.log[0][1] for q in problems]),
                      tuple(None if r is None else bool(r.success) for r in (runs + [None])[:2]),
                      "; ".join(f"{stage} stage: {'not run' if r is None else r.message}"
                                for stage, r in zip(("first-order", "simulated"), runs)))
