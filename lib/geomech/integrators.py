r"""Lie-group integrators for ``g_dot = g hat(xi(t))`` on SE(2): Lie-Euler, RKMK4 and Magnus.

The reconstruction equation of a principally kinematic system (paper eq. (37) with
``xi = A(alpha) alpha_dot``, eq. (119)) gives the body velocity as a known function of time
along a gait, independent of ``g`` (the connection is invariant under the group). The
solution is ``g(t) = g(t0) exp(Omega(t))`` locally, where ``Omega`` solves

    Omega_dot = J_r(Omega)^-1 xi = xi + 1/2 [Omega, xi] + 1/12 [Omega, [Omega, xi]] + ...

with ``J_r`` the right Jacobian of ``exp`` (differentiate ``exp(Omega + dOmega) ~ exp(Omega)
exp(J_r(Omega) dOmega)``; Munthe-Kaas' ``dexp^-1_{-Omega}``, ``[., .]`` the bracket). RK4 on this
algebra ODE with the exact closed form :func:`geomech.se2.right_jacobian_inverse`, mapped back
by the exact ``SE2.exp`` at each step, is the Runge-Kutta-Munthe-Kaas method RKMK4, of order
4; every iterate stays exactly in SE(2).

Because ``xi`` does not depend on ``g``, the increment of a step is also a plain integral
formula in the samples of ``xi``, with no ``J_r^-1`` to evaluate: the Magnus expansion
(Picard iteration of the equation above), truncated and its integrals replaced by
Gauss-Legendre quadrature, gives :func:`magnus6_increments` (three nodes, order 6), which
:func:`geomech.locomotion.reconstruction.simulate` uses.

The first-order Lie-Euler method ``g_{n+1} = g_n exp(h xi(t_n))`` (:func:`lie_euler`) stays on
the group too; RKMK4 (:func:`integrate_body_velocity`) has order 4. Both take the body
velocity as a function of time, ``xi_fun(t) -> (K, 3)`` for a float array ``t`` of shape ``(K,)``.

Everything is vectorised over the steps: ``xi`` is sampled at all stage times at once, the
increments ``Omega_n`` are computed in one go, and the product
``g0 exp(Omega_0) exp(Omega_1) ...`` is the pairwise scan :meth:`geomech.se2.SE2.cumprod`
(error growing like ``log n``), with the heading summed pairwise alongside, unwrapped.
"""

from __future__ import annotations


import numpy as np

from geomech.validation import as_array, broadcast_batch, no_overflow, positive_integer, real_number, require_se2
from geomech.se2 import SE2, _bracket_components, _pairwise_scan, bracket, right_jacobian_inverse

__all__ = ["rkmk4_increments", "magnus6_increments", "GAUSS3_NODES",
           "compose_increments", "integrate_body_velocity", "lie_euler"]

#: The three Gauss-Legendre nodes of ``[0, 1]``, ``1/2 - sqrt(15)/10, 1/2, 1/2 + sqrt(15)/10``
#: (:func:`magnus6_increments`).
GAUSS3_NODES = 0.5 + np.sqrt(15.0) / 10.0 * np.array([-1.0, 0.0, 1.0])


def _jr_inverse_times(omega: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """``J_r(omega)^-1 xi`` for checked arrays (batch shapes broadcast)."""
    return np.einsum("...ij,...j->...i", right_jacobian_inverse(omega), xi)


def rkmk4_increments(xi_start, xi_mid, xi_end, h) -> np.ndarray:
    r"""One RKMK4 step per row: the algebra increment ``Omega`` with ``g_{n+1} = g_n exp(Omega)``.

    Classical RK4 applied to ``Omega_dot = J_r(Omega)^-1 xi(t)``, ``Omega(t_n) = 0``, with
    the exact inverse right Jacobian :func:`geomech.se2.right_jacobian_inverse`::

        k1 = xi(t_n)
        k2 = right_jacobian_inverse(h/2 k1) @ xi(t_n + h/2)
        k3 = right_jacobian_inverse(h/2 k2) @ xi(t_n + h/2)
        k4 = right_jacobian_inverse(h k3)   @ xi(t_n + h)
        Omega = h/6 (k1 + 2 k2 + 2 k3 + k4)

    Args:
        xi_start: ``xi(t_n)``, shape ``(..., 3)``.
        xi_mid: ``xi(t_n + h/2)``, shape ``(..., 3)``.
        xi_end: ``xi(t_n + h)``, shape ``(..., 3)``.
        h: step sizes, scalar or shape ``(...)``.

    Returns:
        ``Omega``, shape ``(..., 3)``.
    """
    (x0, xm, x1), h = _checked_samples({"xi_start": xi_start, "xi_mid": xi_mid, "xi_end": xi_end}, h,
                                       "rkmk4_increments")
    k1 = x0
    k2 = _jr_inverse_times(0.5 * h * k1, xm)
    k3 = _jr_inverse_times(0.5 * h * k2, xm)
    k4 = _jr_inverse_times(h * k3, x1)
    return h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def _checked_samples(samples: dict, h, where: str):
    """The twist samples (each ``(..., 3)``) and ``h[..., None]``, checked and their batch shapes broadcast."""
    arrays = [as_array(v, name, (3,), where=where) for name, v in samples.items()]
    h = as_array(h, "h", where=where)
    broadcast_batch({**{name: a.shape[:-1] for name, a in zip(samples, arrays)}, "h": h.shape}, where=where)
    return arrays, h[..., None]


def magnus6_increments(xi_1, xi_2, xi_3, h) -> np.ndarray:
    r"""One sixth-order Magnus step per row, from ``xi`` at the three Gauss-Legendre nodes of the step.

    With ``xi_k = xi(t_n + c_k h)``, ``c = 1/2 - sqrt(15)/10, 1/2, 1/2 + sqrt(15)/10``
    (:data:`GAUSS3_NODES`; the middle one is the midpoint), the increment with
    ``g(t_n + h) = g(t_n) exp(Omega)`` is (local error ``O(h^7)``)::

        a1 = h xi_2,   a2 = sqrt(15)/3 h (xi_3 - xi_1),   a3 = 10/3 h (xi_3 - 2 xi_2 + xi_1)
        C1 = [a2, a1],   C2 = -1/60 [2 a3 + C1, a1]
        Omega = a1 + a3/12 + 1/240 [a2 + C2, -20 a1 - a3 + C1]

    Derivation. Picard iteration of ``Omega_dot = xi + 1/2 [Omega, xi] + ...`` from
    ``Omega(0) = 0`` gives the Magnus series::

        Omega(h) = int_0^h xi dt + 1/2 int_0^h [int_0^t xi ds, xi(t)] dt + (two brackets and more).

    Expand about the midpoint, ``xi(t_n + h/2 + tau) = b_1 + b_2 tau + b_3 tau^2 + ...``. The
    combinations above are ``a_k = h^k b_k + O(h^{k+2})``: ``a1`` is ``h`` times the midpoint
    value, ``a2`` and ``a3`` scaled first and second differences over the nodes
    ``+-sqrt(15)/10 h``, and ``a1 + a3/12 = h/18 (5 xi_1 + 8 xi_2 + 5 xi_3)`` is three-point
    Gauss quadrature of the first integral, exact for polynomials of degree 5. To fourth order
    the single bracket is ``h^3/12 [b_1, b_2]`` (with ``int_0^t xi ds = b_1 t + ...`` the
    integrand is ``[b_1, b_2] t^2/2 + O(t^3)``) and the double brackets start with
    ``[b_1, [b_1, b_1]] = 0``; carried to ``O(h^7)`` with the Taylor polynomial of ``xi``, the
    terms are brackets of ``a1, a2, a3`` that Blanes, Casas and Ros (BIT 40, 2000) and Blanes,
    Casas, Oteo and Ros (Phys. Rep. 470, 2009) collect into the nested form above, written
    there for ``Y_dot = A Y``. For ``g_dot = g hat(xi)``: ``(g^-1)_dot = -hat(xi) g^-1`` is of
    that form with ``A = -hat(xi)``, and ``g(t_n + h) = g(t_n) exp(-Omega_A)``; a term of
    ``Omega_A`` with ``k`` brackets has ``k + 1`` factors ``A = -xi``, so ``-Omega_A`` keeps its
    terms with an even number of brackets and changes the sign of the others: every bracket is
    reversed, which is the form above. The order 6 and the sign are tested
    (``tests/geomech/test_magnus.py``, which also shows the fourth-order method with two nodes
    dropping to order 2 when its bracket has the sign of ``Y_dot = A Y``).

    Args:
        xi_1, xi_2, xi_3: ``xi`` at the three nodes, shapes ``(..., 3)``.
        h: step sizes, scalar or shape ``(...)``.

    Returns:
        ``Omega``, shape ``(..., 3)``.

    Example:
        >>> xi = np.array([1.0, 0.0, 0.5])
        >>> magnus6_increments(xi, xi, xi, 0.1)     # a constant twist: exactly h xi
        array([0.1 , 0.  , 0.05])
    """
    (x1, x2, x3), h = _checked_samples({"xi_1": xi_1, "xi_2": xi_2, "xi_3": xi_3}, h, "magnus6_increments")
    with no_overflow("magnus6_increments"):
        return _magnus6(x1, x2, x3, h)


def _magnus6(x1: np.ndarray, x2: np.ndarray, x3: np.ndarray, h) -> np.ndarray:
    """:func:`magnus6_increments` for checked twists ``(..., 3)`` and ``h`` a number or ``(..., 1)``."""
    a1 = h * x2
    a2 = np.sqrt(15.0) / 3.0 * h * (x3 - x1)
    a3 = 10.0 / 3.0 * h * (x3 - 2.0 * x2 + x1)
    c1 = _bracket(a2, a1)
    c2 = -1.0 / 60.0 * _bracket(2.0 * a3 + c1, a1)
    return a1 + a3 / 12.0 + 1.0 / 240.0 * _bracket(a2 + c2, -20.0 * a1 - a3 + c1)


def _bracket(xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """:func:`geomech.se2.bracket` of checked twists (the components, without the checks)."""
    shape = xi.shape if xi.shape == eta.shape else np.broadcast_shapes(xi.shape, eta.shape)
    return _bracket_components(xi, eta, shape[:-1])


def compose_increments(g0: SE2, omegas) -> tuple[SE2, np.ndarray]:
    r"""The poses ``g_n = g0 exp(Omega_0) ... exp(Omega_{n-1})`` for ``n = 0..M``.

    The running products :meth:`SE2.cumprod <geomech.se2.SE2.cumprod>` of ``g0, exp(Omega_0), ...,
    exp(Omega_{M-1})``; the heading is summed by the same pairwise scan, so both drift like
    ``log M`` (a few 1e-14, relative, over 10^5 steps).

    Args:
        g0: a single ``SE2``.
        omegas: ``(M, 3)`` algebra increments.

    Returns:
        ``(g, theta)``: an ``SE2`` of batch shape ``(M + 1,)`` and the *unwrapped* heading
        ``theta_n = theta_0 + sum_k omega_k``, shape ``(M + 1,)``.
    """
    require_se2(g0, "g0", single=True, where="compose_increments")
    om = as_array(omegas, "omegas", (3,), where="compose_increments")
    if om.ndim != 2:
        raise ValueError(f"compose_increments: argument 'omegas' must have shape (M, 3), got {om.shape}")
    return _compose(g0, om)


def _compose(g0: SE2, om: np.ndarray) -> tuple[SE2, np.ndarray]:
    """:func:`compose_increments` for a checked single pose and checked ``(M, 3)`` increments."""
    g = SE2.cumprod(SE2.concatenate([g0.reshape(1), SE2.exp(om)]))
    theta = g0.rotation_angle() + np.concatenate([[0.0], _pairwise_scan(om[:, 2], np.add)])
    return g, theta


def _uniform_grid(t0, t1, steps, where: str) -> np.ndarray:
    """``steps + 1`` equally spaced times from ``t0`` to ``t1`` (the last exactly ``t1``)."""
    steps = positive_integer(steps, "steps", where=where)
    t0, t1 = real_number(t0, "t0", where=where), real_number(t1, "t1", where=where)
    if not t1 > t0:
        raise ValueError(f"{where}: need t0 < t1, got t0={t0!r}, t1={t1!r}")
    t = t0 + (t1 - t0) / steps * np.arange(steps + 1)
    t[-1] = t1
    return t


def _sample_body_velocity(xi_fun, t: np.ndarray, where: str) -> np.ndarray:
    """``xi_fun(t)`` checked: real, finite, shape ``(K, 3)`` for ``K`` times."""
    if not callable(xi_fun):
        raise TypeError(f"{where}: argument 'xi_fun' must be a callable t -> (K, 3), got {type(xi_fun).__name__}")
    xi = as_array(xi_fun(t), "xi_fun(t)", (3,), where=where)
    if xi.shape != t.shape + (3,):
        raise ValueError(f"{where}: argument 'xi_fun' must return shape {t.shape + (3,)} for times of shape {t.shape}, got {xi.shape}")
    return xi


def integrate_body_velocity(xi_fun, t0: float, t1: float, steps: int, g0: SE2 | None = None, *,
                            method: str = "rkmk4"):
    r"""Solve ``g_dot = g hat(xi(t))`` on ``[t0, t1]`` with RKMK4 (or the Magnus method of order 6) on a uniform grid.

    Args:
        xi_fun: callable mapping a float array of times ``(K,)`` to body velocities ``(K, 3)``
            (real and finite); it is called once, with all the times it needs in increasing
            order (RKMK4: the nodes and midpoints; Magnus: the three Gauss nodes of each step).
        t0: start time.
        t1: end time (``> t0``).
        steps: number of steps ``M >= 1``.
        g0: initial pose (identity by default).
        method: ``"rkmk4"`` (:func:`rkmk4_increments`) or ``"magnus6"`` (:func:`magnus6_increments`).

    Returns:
        ``(t, g, theta)``: times ``(M + 1,)``, poses ``SE2`` of batch shape ``(M + 1,)``, and
        the unwrapped heading ``(M + 1,)``.

    Example:
        >>> import numpy as np
        >>> from geomech import SE2
        >>> xi = lambda t: np.tile([1.0, 0.0, 1.0], (len(t), 1))   # constant twist
        >>> t, g, th = integrate_body_velocity(xi, 0.0, 1.0, 4)
        >>> bool(g[-1].allclose(SE2.exp([1.0, 0.0, 1.0])))
        True
    """
    where = "integrate_body_velocity"
    if method not in ("rkmk4", "magnus6"):
        raise ValueError(f"{where}: argument 'method' must be 'rkmk4' or 'magnus6', got {method!r}")
    t_all = _uniform_grid(t0, t1, 2 * positive_integer(steps, "steps", where=where), where)  # every half step
    g0 = SE2.identity() if g0 is None else require_se2(g0, "g0", single=True, where=where)
    t, h = t_all[0::2], t_all[2] - t_all[0]
    if method == "rkmk4":
        xi = _sample_body_velocity(xi_fun, t_all, where)  # at increasing times: nodes even, midpoints odd
        om = rkmk4_increments(xi[0:-1:2], xi[1::2], xi[2::2], h)
    else:
        xi = _sample_body_velocity(xi_fun, (t[:-1, None] + h * GAUSS3_NODES).reshape(-1), where).reshape(-1, 3, 3)
        with no_overflow(where):
            om = _magnus6(xi[:, 0], xi[:, 1], xi[:, 2], h)
    g, theta = compose_increments(g0, om)
    return t, g, theta


def lie_euler(xi_fun, t0: float, t1: float, steps: int, g0: SE2 | None = None):
    r"""Solve ``g_dot = g hat(xi(t))`` with the first-order Lie-Euler method ``g_{n+1} = g_n exp(h xi(t_n))``.

    Like :func:`integrate_body_velocity` every iterate is exactly in SE(2), but the global
    error is ``O(h)`` instead of ``O(h^4)``.

    Args:
        xi_fun: callable mapping a float array of times ``(K,)`` to body velocities ``(K, 3)``.
        t0: start time.
        t1: end time (``> t0``).
        steps: number of steps ``M >= 1``.
        g0: initial pose (identity by default).

    Returns:
        ``(t, g, theta)`` as :func:`integrate_body_velocity`.

    Example:
        >>> import numpy as np
        >>> xi = lambda t: np.stack([np.ones_like(t), 0 * t, t], axis=-1)
        >>> t, g, th = lie_euler(xi, 0.0, 1.0, 4)
        >>> float(th[-1])                     # h (0 + 1/4 + 1/2 + 3/4): a left Riemann sum
        0.375
    """
    where = "lie_euler"
    t = _uniform_grid(t0, t1, steps, where)
    g0 = SE2.identity() if g0 is None else require_se2(g0, "g0", single=True, where=where)
    xi = _sample_body_velocity(xi_fun, t[:-1], where)
    return (t,) + compose_increments(g0, np.diff(t)[:, None] * xi)
