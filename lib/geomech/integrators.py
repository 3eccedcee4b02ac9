r"""Lie-group integrators for ``g_dot = g hat(xi(t))`` on SE(2): Lie-Euler and RKMK4.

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

from geomech.validation import as_array, broadcast_batch, positive_integer, real_number, require_se2
from geomech.se2 import SE2, _pairwise_scan, right_jacobian_inverse

__all__ = ["rkmk4_increments", "compose_increments", "integrate_body_velocity", "lie_euler"]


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
    where = "rkmk4_increments"
    x0 = as_array(xi_start, "xi_start", (3,), where=where)
    xm = as_array(xi_mid, "xi_mid", (3,), where=where)
    x1 = as_array(xi_end, "xi_end", (3,), where=where)
    h = as_array(h, "h", where=where)
    broadcast_batch({"xi_start": x0.shape[:-1], "xi_mid": xm.shape[:-1], "xi_end": x1.shape[:-1], "h": h.shape},
                    where=where)
    h = h[..., None]
    k1 = x0
    k2 = _jr_inverse_times(0.5 * h * k1, xm)
    k3 = _jr_inverse_times(0.5 * h * k2, xm)
    k4 = _jr_inverse_times(h * k3, x1)
    return h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def compose_increments(g0: SE2, omegas) -> tuple[SE2, np.ndarray]:
    r"""The poses ``g_n = g0 exp(Omega_0) ... exp(Omega_{n-1})`` for ``n = 0..M``.

    ``g0`` then ``SE2.cumprod(omegas, start=g0)``; the heading is summed by the same pairwise
    scan, so both drift like ``log M`` (a few 1e-14, relative, over 10^5 steps).

    Args:
        g0: a single ``SE2``.
        omegas: ``(M, 3)`` algebra increments.

    Returns:
        ``(g, theta)``: an ``SE2`` of batch shape ``(M + 1,)`` and the *unwrapped* heading
        ``theta_n = theta_0 + sum_k omega_k``, shape ``(M + 1,)``.
    """
    _require_single_pose(g0, "compose_increments")
    om = as_array(omegas, "omegas", (3,), where="compose_increments")
    if om.ndim != 2:
        raise ValueError(f"compose_increments: argument 'omegas' must have shape (M, 3), got {om.shape}")
    g = SE2.concatenate([g0.reshape(1), SE2.cumprod(om, start=g0)])
    theta = g0.rotation_angle() + np.concatenate([[0.0], _pairwise_scan(om[:, 2], np.add)])
    return g, theta


def _require_single_pose(g0, where: str) -> SE2:
    require_se2(g0, "g0", where=where)
    if g0.batch_shape != ():
        raise ValueError(f"{where}: argument 'g0' must be a single SE2 (batch shape ()), got batch shape {g0.batch_shape}")
    return g0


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


def integrate_body_velocity(xi_fun, t0: float, t1: float, steps: int, g0: SE2 | None = None):
    r"""Solve ``g_dot = g hat(xi(t))`` on ``[t0, t1]`` with RKMK4 on a uniform grid.

    Args:
        xi_fun: callable mapping a float array of times ``(K,)`` to body velocities ``(K, 3)``
            (real and finite).
        t0: start time.
        t1: end time (``> t0``).
        steps: number of steps ``M >= 1``.
        g0: initial pose (identity by default).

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
    t = _uniform_grid(t0, t1, steps, where)
    g0 = SE2.identity() if g0 is None else _require_single_pose(g0, where)
    h = t[1] - t[0]
    xi_all = _sample_body_velocity(xi_fun, np.concatenate([t, t[:-1] + 0.5 * h]), where)
    xi_nodes, xi_mid = xi_all[: steps + 1], xi_all[steps + 1:]
    om = rkmk4_increments(xi_nodes[:-1], xi_mid, xi_nodes[1:], h)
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
    g0 = SE2.identity() if g0 is None else _require_single_pose(g0, where)
    xi = _sample_body_velocity(xi_fun, t[:-1], where)
    return (t,) + compose_increments(g0, np.diff(t)[:, None] * xi)
