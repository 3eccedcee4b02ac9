r"""Symbolic derivations for velocities and the exponential map (paper Section 2.8, Appendices A-B).

Like :mod:`geomech.symbolic`, every function derives its result from definitions (matrix
products, limits, Taylor series, the matrix exponential, solving linear equations) and types
no closed form in. The chapter "Velocities, the Lie algebra and the exponential map" shows
these derivations, :mod:`geomech_book.paper.exponential` compares the paper's printed equations
with them, and ``tests/test_exponential.py`` checks them against the numeric library.

A smooth trajectory is modelled near ``t`` by its second-order Taylor polynomial,

.. math::

    g(t + \delta t) = g\big(x + \dot x\,\delta t + \ddot x\,\delta t^2/2,\ \dots,\
    \theta + \dot\theta\,\delta t + \ddot\theta\,\delta t^2/2\big),

with independent symbols for the rates and accelerations, so that the limits of paper
eqs. (29)-(33) are ordinary sympy limits and the results visibly depend on the rates only.

Example:
    >>> import sympy as sp
    >>> from geomech_book.demos import exponential_symbolic
    >>> exponential_symbolic.group_velocity("right")[0, 2]
    xdot*cos(theta) + ydot*sin(theta)
"""

from __future__ import annotations

import functools

import sympy as sp

from geomech import symbolic

__all__ = [
    "x", "y", "theta", "xdot", "ydot", "thetadot", "xddot", "yddot", "thetaddot", "t", "dt",
    "POSE", "RATES",
    "later_pose",
    "displacement",
    "difference_quotient",
    "group_velocity",
    "first_order_expansion",
    "basis",
    "increments_along_curve",
    "exp_series",
    "matrix_exp",
    "exp_taylor",
    "fixed_point",
    "constant_velocity_motion",
]

#: The pose ``g(t) = (x, y, theta)`` (paper eq. (27)).
x, y, theta = sp.symbols("x y theta", real=True)
#: Its rates ``(x_dot, y_dot, theta_dot)`` at ``t``.
xdot, ydot, thetadot = sp.symbols("xdot ydot thetadot", real=True)
#: Its second derivatives at ``t`` (they must drop out of every velocity).
xddot, yddot, thetaddot = sp.symbols("xddot yddot thetaddot", real=True)
#: Time ``t`` of paper eqs. (28)-(33).
t = sp.Symbol("t", real=True)
#: The time step ``delta_t`` of paper eqs. (28)-(33).
dt = sp.Symbol("delta_t", positive=True)

#: The pose symbols ``(x, y, theta)``, in the tangent order of the book.
POSE = (x, y, theta)
#: The rate symbols ``(x_dot, y_dot, theta_dot)``.
RATES = (xdot, ydot, thetadot)
_ACCELERATIONS = (xddot, yddot, thetaddot)
_SIDES = ("right", "left")


def _side(side: str, where: str) -> str:
    if side not in _SIDES:
        raise ValueError(f"{where}: argument 'side' must be 'right' or 'left', got {side!r}")
    return side


def later_pose() -> sp.Matrix:
    r"""``g(t + delta_t)``: the pose of eq. (27) at the second-order Taylor polynomial of the curve."""
    coords = [q + r * dt + a * dt**2 / 2 for q, r, a in zip(POSE, RATES, _ACCELERATIONS)]
    return symbolic.se2_matrix(*coords)


@functools.cache
def displacement(side: str = "right") -> sp.Matrix:
    r"""The displacement ``g_delta`` taking ``g(t)`` to ``g(t + delta_t)``.

    ``side="right"``: ``g_delta = g(t)^-1 g(t + delta_t)`` (paper eq. (28)), so that
    ``g(t) g_delta = g(t + delta_t)``: it acts on the right of ``g(t)``.
    ``side="left"``: ``g_delta = g(t + delta_t) g(t)^-1`` (the "left displacement" before paper
    eq. (32)), so that ``g_delta g(t) = g(t + delta_t)``.

    Returns:
        a 3x3 sympy Matrix in ``x, y, theta``, the rates, the accelerations and ``delta_t``
        (the product multiplied out but not simplified; :func:`group_velocity` takes its limit).
    """
    _side(side, "displacement")
    g, g_later = symbolic.se2_matrix(*POSE), later_pose()
    prod = symbolic.inverse(g) * g_later if side == "right" else g_later * symbolic.inverse(g)
    return prod.applyfunc(sp.expand)


def difference_quotient(side: str = "right") -> sp.Matrix:
    r"""``(g_delta - e) / delta_t``, the quotient under the limit of paper eq. (29)."""
    return (displacement(_side(side, "difference_quotient")) - sp.eye(3)) / dt


@functools.cache
def group_velocity(side: str = "right") -> sp.Matrix:
    r"""``xi = lim_{delta_t -> 0} (g_delta - e) / delta_t`` (paper eq. (29)), taken exactly.

    ``g_delta`` is smooth in ``delta_t`` and equals ``e`` at ``delta_t = 0``, so the limit of
    the difference quotient is the derivative ``d g_delta / d delta_t`` at ``delta_t = 0``;
    this takes it so (sympy's ``limit`` of each entry gives the same, tested, in seven times
    the time).

    ``side="right"`` gives the body velocity ``g^-1 g_dot`` (paper eqs. (31), (37)), the paper's
    "right group velocity"; ``side="left"`` gives the spatial velocity ``g_dot g^-1`` (paper
    eqs. (33), (36)), the paper's "left group velocity". Both are elements of se(2): matrices of
    the form of paper eq. (A6).

    Example:
        >>> symbolic.vee(group_velocity("left")).T
        Matrix([[thetadot*y + xdot, -thetadot*x + ydot, thetadot]])
    """
    derivative = displacement(_side(side, "group_velocity")).diff(dt)
    return symbolic.simplify_matrix(derivative.subs(dt, 0))


def first_order_expansion(direction, at=(0, 0, 0)) -> sp.Matrix:
    r"""The first two terms of the Taylor series of ``g`` about a pose, in a direction.

    ``g(at + eps * direction) = g(at) + eps * sum_i (dg/dq^i)(at) direction_i + O(eps^2)``;
    this returns the two terms with ``eps = 1``, computed by sympy's ``series`` in ``eps``.
    At ``at = e`` and ``direction = (delta_x, delta_y, delta_theta)`` it is the infinitesimal
    displacement ``g_delta`` of paper eqs. (34), (A1)-(A2).

    Args:
        direction: three sympy expressions ``(d_x, d_y, d_theta)``.
        at: the pose ``(x, y, theta)`` to expand about (default: the identity ``e``).
    """
    eps = sp.Dummy("epsilon")
    g = symbolic.se2_matrix(*[a + eps * d for a, d in zip(at, direction)])
    return g.applyfunc(lambda e: sp.series(e, eps, 0, 2).removeO().subs(eps, 1))


def basis() -> tuple:
    r"""The basis ``(E_x, E_y, E_theta)`` of se(2): ``dg/dq^i`` at the identity (paper eq. (A2)).

    Each is read off the first-order expansion about ``e`` in a coordinate direction, so that
    ``hat(xi) = xi_x E_x + xi_y E_y + xi_theta E_theta`` (paper eq. (A6)).

    Example:
        >>> basis()[2]
        Matrix([
        [0, -1, 0],
        [1,  0, 0],
        [0,  0, 0]])
    """
    out = []
    for i in range(3):
        d = [0, 0, 0]
        d[i] = 1
        out.append(first_order_expansion(d) - sp.eye(3))
    return tuple(out)


def increments_along_curve(xi, accelerations=None) -> tuple:
    r"""Coordinate increments ``delta_i(delta_t) = xi_i delta_t + a_i delta_t^2`` of a curve leaving e.

    A curve through the identity with initial velocity ``xi`` has, to second order, these
    increments; ``lim delta_i / delta_t = xi_i`` while ``delta_i -> 0``. Substituting them for
    ``delta_x, delta_y, delta_theta`` tests the steps (A3)-(A5) of the paper's Appendix A.

    Args:
        xi: three sympy expressions ``(xi_x, xi_y, xi_theta)``.
        accelerations: three expressions ``(a_x, a_y, a_theta)`` (default: symbols ``a_x, ...``).
    """
    if accelerations is None:
        accelerations = sp.symbols("a_x a_y a_theta", real=True)
    return tuple(v * dt + a * dt**2 for v, a in zip(xi, accelerations))


def exp_series(xi, n_terms: int, t_=1) -> sp.Matrix:
    r"""``sum_{k<N} (t hat(xi))^k / k!`` by repeated products (paper eqs. (44), (A7)), expanded.

    Args:
        xi: three sympy expressions.
        n_terms: ``N >= 1``.
        t_: the time (default 1).
    """
    if isinstance(n_terms, bool) or not isinstance(n_terms, int) or n_terms < 1:
        raise ValueError(f"exp_series: argument 'n_terms' must be an integer >= 1, got {n_terms!r}")
    X = symbolic.hat(xi) * t_
    term, total = sp.eye(3), sp.eye(3)
    for k in range(1, n_terms):
        term = term * X / k
        total += term
    return total.applyfunc(sp.expand)


@functools.cache
def _matrix_exp(xi: tuple, t_) -> sp.Matrix:
    return symbolic.exp(xi, t_)


def matrix_exp(xi, t_=t) -> sp.Matrix:
    r"""``exp(t hat(xi))`` by :func:`geomech.symbolic.exp` (sympy's matrix exponential), cached.

    Args:
        xi: three sympy expressions.
        t_: the time (default: the symbol ``t``).

    Returns:
        a copy of the cached 3x3 Matrix.
    """
    return _matrix_exp(tuple(sp.sympify(c) for c in xi), sp.sympify(t_)).copy()


def exp_taylor(xi, order: int, t_=t) -> sp.Matrix:
    r"""The Taylor polynomial in ``t`` of degree ``order`` of the closed form ``exp(t hat(xi))``.

    The closed form is sympy's matrix exponential (:func:`geomech.symbolic.exp`); its series in
    ``t`` must reproduce :func:`exp_series` term by term (paper eqs. (44), (49)).
    """
    closed = matrix_exp(xi, t_)
    return closed.applyfunc(lambda e: sp.expand(sp.series(e, t_, 0, order + 1).removeO()))


def fixed_point(xi) -> sp.Matrix:
    r"""The point ``p`` fixed by the whole one-parameter subgroup ``exp(t hat(xi))``.

    ``exp(t hat(xi)) (p, 1)^T = (p, 1)^T`` for all ``t`` iff ``hat(xi) (p, 1)^T = 0``; solving this
    linear system gives ``p = (-xi_y / xi_theta, xi_x / xi_theta)`` for ``xi_theta != 0``: the
    centre of the circle the body origin runs on.

    Returns:
        a 2x1 sympy Matrix.

    Raises:
        ValueError: if there is no unique fixed point (``xi_theta = 0``).

    Example:
        >>> a, b, w = sp.symbols("a b w", real=True)
        >>> fixed_point((a, b, w)).T
        Matrix([[-b/w, a/w]])
    """
    px, py = sp.symbols("p_x p_y", real=True)
    eqs = symbolic.hat(xi) * sp.Matrix([px, py, 1])
    sol = sp.solve(list(eqs[:2]), [px, py], dict=True)
    if len(sol) != 1 or px not in sol[0] or py not in sol[0]:
        raise ValueError("fixed_point: the subgroup has no unique fixed point (xi_theta = 0?)")
    return sp.Matrix([sol[0][px], sol[0][py]])


def constant_velocity_motion(xi, start: sp.Matrix, side: str = "right", t_=t) -> sp.Matrix:
    r"""The motion with constant velocity ``xi`` from ``g(0) = start``.

    ``side="right"``: ``g(t) = g(0) exp(t hat(xi))``, constant body velocity (paper eqs. (39),
    (43)); ``side="left"``: ``g(t) = exp(t hat(xi)) g(0)``, constant spatial velocity (paper
    eqs. (38), (42)). The product is multiplied out, not simplified.
    """
    _side(side, "constant_velocity_motion")
    E = matrix_exp(xi, t_)
    return start * E if side == "right" else E * start
