r"""The exponential map of SE(2) in numbers: its series, its subgroups, velocities from samples.

The chapter "Velocities, the Lie algebra and the exponential map" (paper Section 2.8,
eqs. (27)-(49), Appendices A and B) computes everything it shows with this module and
:mod:`geomech.se2`:

* :func:`exp_series` sums the power series ``I + X + X^2/2! + ...`` of ``X = hat(xi)``
  (paper eq. (44), Appendix B (A7)) by repeated matrix products; :func:`exp_series_errors`
  measures how fast it converges to the closed form :meth:`geomech.se2.SE2.exp`.
* :func:`exp_closed_form_printed` evaluates the closed form exactly as the paper prints it
  (eqs. (45)-(47)), divisions by ``omega`` included, to show what floating point does to it
  as ``omega -> 0``; :func:`exp_reference` is a 50-digit reference computed with mpmath.
* :func:`one_parameter_subgroup` samples ``t -> g0 exp(t xi)`` and :func:`subgroup_circle`
  gives the circle it runs on: centre ``J v / omega`` (the point that ``exp(t xi)`` fixes),
  radius ``|v| / |omega|``, or ``None`` for a straight line (``omega = 0``).
* :func:`velocity_from_samples` turns a sampled trajectory into body or spatial velocities
  by the difference quotient of paper eqs. (28)-(33), or by the group logarithm.

Conventions are those of :mod:`geomech.se2`: twists ``xi = (v_x, v_y, omega)``, ``hat(xi)``
as in paper eq. (A6), and ``J = [[0, -1], [1, 0]]`` the rotation by +90 degrees.
"""

from __future__ import annotations

import collections
import numbers

import numpy as np

from geomech.validation import as_array
from geomech.se2 import SE2, hat

__all__ = [
    "exp_series",
    "exp_series_errors",
    "exp_closed_form_printed",
    "exp_reference",
    "one_parameter_subgroup",
    "subgroup_circle",
    "SubgroupCircle",
    "project_to_se2",
    "apply_matrix",
    "velocity_from_samples",
    "wavy_trajectory",
]

#: The centre and radius of the circle a one-parameter subgroup runs on (see
#: :func:`subgroup_circle`).
SubgroupCircle = collections.namedtuple("SubgroupCircle", ["centre", "radius"])


def _n_terms(n_terms, name: str = "n_terms", where: str = "exp_series") -> int:
    if isinstance(n_terms, bool) or not isinstance(n_terms, (numbers.Integral, np.integer)):
        raise TypeError(f"{where}: argument {name!r} must be an integer, got {type(n_terms).__name__}")
    if n_terms < 1:
        raise ValueError(f"{where}: argument {name!r} must be at least 1, got {n_terms}")
    return int(n_terms)


def _partial_sums(xi: np.ndarray, n_max: int):
    """Yield the partial sums S_N = sum_{k<N} X^k/k!, N = 1..n_max, of X = hat(xi)."""
    x_mat = hat(xi)
    term = np.broadcast_to(np.eye(3), x_mat.shape).copy()
    total = term.copy()
    yield total.copy()
    for k in range(1, n_max):
        term = term @ x_mat / k  # X^k / k! from X^(k-1) / (k-1)!
        total += term
        yield total.copy()


def exp_series(xi, n_terms: int) -> np.ndarray:
    r"""The truncated exponential series ``sum_{k=0}^{N-1} hat(xi)^k / k!`` (paper eqs. (44), (A7)).

    The terms are built by repeated matrix products, ``X^k/k! = (X^(k-1)/(k-1)!) X / k``,
    exactly as the series is written, so ``N = 1`` gives ``I``, ``N = 2`` gives ``I + X``, and
    the result converges to the closed form ``SE2.exp(xi).as_matrix()`` as ``N`` grows. A
    truncated sum is in general **not** a rigid motion (its rotation block is not orthonormal),
    which is why the result is a matrix and not an :class:`geomech.se2.SE2`.

    Defining identity::

        exp_series(xi, N + 1) == exp_series(xi, N) + hat(xi)^N / N!

    Args:
        xi: twists ``(v_x, v_y, omega)``, shape ``(..., 3)``.
        n_terms: the number of terms ``N >= 1``.

    Returns:
        shape ``(..., 3, 3)``.

    Raises:
        TypeError: if ``n_terms`` is not an integer.
        ValueError: if ``n_terms < 1`` or ``xi`` has the wrong shape or is not finite.

    Example:
        >>> exp_series([1.0, 0.0, 0.0], 2)          # I + hat(xi): exact for a translation
        array([[1., 0., 1.],
               [0., 1., 0.],
               [0., 0., 1.]])
        >>> S = exp_series([1.0, 0.5, 2.0], 30)
        >>> bool(np.allclose(S, SE2.exp([1.0, 0.5, 2.0]).as_matrix(), atol=1e-12))
        True
    """
    xi = as_array(xi, "xi", (3,), where="exp_series")
    n = _n_terms(n_terms)
    *_, total = _partial_sums(xi, n)
    return total


def exp_series_errors(xi, n_max: int) -> np.ndarray:
    """The error of the truncated series against the closed form, for ``N = 1 .. n_max`` terms.

    The error of ``N`` terms is ``max_ij |exp_series(xi, N) - SE2.exp(xi).as_matrix()|_ij``
    (paper eq. (44) against eqs. (45)-(47)). For large ``N`` it reaches rounding level, about
    ``1e-16 * max(1, |xi|^k/k!)`` for the largest term.

    Args:
        xi: twists, shape ``(..., 3)``.
        n_max: the largest number of terms (``>= 1``).

    Returns:
        shape ``(..., n_max)``; entry ``N - 1`` is the error of ``N`` terms.

    Example:
        >>> err = exp_series_errors([1.0, 0.5, 2.0], 25)
        >>> bool(err[0] > 1.0), bool(err[-1] < 1e-14)
        (True, True)
    """
    xi = as_array(xi, "xi", (3,), where="exp_series_errors")
    n = _n_terms(n_max, "n_max", "exp_series_errors")
    exact = SE2.exp(xi).as_matrix()
    errs = [np.max(np.abs(s - exact), axis=(-1, -2)) for s in _partial_sums(xi, n)]
    return np.stack(errs, axis=-1)


def exp_closed_form_printed(xi) -> np.ndarray:
    r"""The closed form of paper eqs. (45)-(47) at ``t = 1``, evaluated **as printed** in float64.

    ::

        x = (cos w - 1) v_y / w + (v_x / w) sin w
        y = (sin w) v_y / w + (v_x / w) (1 - cos w)
        theta = w

    The formula is correct, but as written it divides by ``w = omega``: at ``omega = 0`` it is
    ``0/0`` (the result is NaN; no warning is emitted), and for small ``|omega|`` the
    difference ``1 - cos w`` cancels catastrophically, so the part of the displacement
    perpendicular to ``v`` has a relative error of about ``1e-16 / omega^2`` (100 % once
    ``|omega| < 1e-8``, where ``cos w`` rounds to 1). :meth:`geomech.se2.SE2.exp` does not have this problem.

    Args:
        xi: twists ``(v_x, v_y, omega)``, shape ``(..., 3)``.

    Returns:
        ``(x, y, theta)``, shape ``(..., 3)``; NaN where ``omega == 0``.

    Example:
        >>> float(exp_closed_form_printed([1.0, 0.0, 1e-9])[1])   # the true y is 5e-10
        0.0
        >>> bool(np.isnan(exp_closed_form_printed([1.0, 0.0, 0.0])[0]))
        True
    """
    xi = as_array(xi, "xi", (3,), where="exp_closed_form_printed")
    vx, vy, w = xi[..., 0], xi[..., 1], xi[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        x = (np.cos(w) - 1.0) * vy / w + vx / w * np.sin(w)
        y = np.sin(w) * vy / w + vx / w * (1.0 - np.cos(w))
    return np.stack([x, y, w], axis=-1)


def exp_reference(xi, digits: int = 50) -> np.ndarray:
    r"""``exp(hat(xi))`` as ``(x, y, theta)`` computed with ``digits`` significant digits (mpmath).

    Uses ``x = s v_x - c v_y``, ``y = c v_x + s v_y`` with ``s = sin(w)/w`` and
    ``c = (1 - cos w)/w = 2 sin^2(w/2)/w`` evaluated in multiprecision (``s = 1``, ``c = 0`` at
    ``w = 0``), then rounded to float64: a reference for the accuracy of :meth:`geomech.se2.SE2.exp` and of
    :func:`exp_closed_form_printed`. Needs mpmath (installed with sympy); slow, for small
    batches.

    Args:
        xi: twists, shape ``(..., 3)``.
        digits: working precision in decimal digits (``>= 20``).

    Returns:
        shape ``(..., 3)``.

    Example:
        >>> np.round(exp_reference([1.0, 0.0, np.pi / 2]), 12)
        array([0.63661977, 0.63661977, 1.57079633])
    """
    import mpmath

    xi = as_array(xi, "xi", (3,), where="exp_reference")
    if isinstance(digits, bool) or not isinstance(digits, numbers.Integral) or digits < 20:
        raise ValueError(f"exp_reference: argument 'digits' must be an integer >= 20, got {digits!r}")
    out = np.empty(xi.shape)
    flat_in, flat_out = xi.reshape(-1, 3), out.reshape(-1, 3)
    with mpmath.workdps(int(digits)):
        for i, (vx, vy, w) in enumerate(flat_in):
            vx, vy, w = mpmath.mpf(float(vx)), mpmath.mpf(float(vy)), mpmath.mpf(float(w))
            if w == 0:
                s, c = mpmath.mpf(1), mpmath.mpf(0)
            else:
                s = mpmath.sin(w) / w
                c = 2 * mpmath.sin(w / 2) ** 2 / w
            flat_out[i] = (float(s * vx - c * vy), float(c * vx + s * vy), float(w))
    return out


def one_parameter_subgroup(xi, t, start: SE2 | None = None) -> SE2:
    r"""The poses ``start @ exp(t xi)`` along the one-parameter subgroup of ``xi`` (paper eqs. (43)-(47)).

    With ``start = None`` (the identity ``e``) this is the curve ``t -> exp(t xi)`` that leaves
    ``e`` with velocity ``xi`` (paper eq. (44)); with ``start = g0`` it is the solution
    ``g(t) = g0 exp(t xi)`` of ``g_dot = g xi`` (constant body velocity, eqs. (39), (43)),
    that is ``g0.rplus(t xi)`` (:meth:`geomech.se2.SE2.rplus`).

    Args:
        xi: one twist, shape ``(3,)``.
        t: times, shape ``(m,)`` (or a scalar, or any shape).
        start: an ``SE2`` (default: the identity); its batch shape broadcasts against ``t``'s.

    Returns:
        ``SE2`` of batch shape ``t.shape`` (broadcast against ``start``'s).

    Example:
        >>> g = one_parameter_subgroup([1.0, 0.0, np.pi], [0.0, 0.5, 1.0])
        >>> np.round(g.xy_theta(), 6)
        array([[0.      , 0.      , 0.      ],
               [0.31831 , 0.31831 , 1.570796],
               [0.      , 0.63662 , 3.141593]])
    """
    xi = as_array(xi, "xi", (3,), where="one_parameter_subgroup")
    if xi.shape != (3,):
        raise ValueError(f"one_parameter_subgroup: argument 'xi' must have shape (3,), got {xi.shape}")
    tau = as_array(t, "t", where="one_parameter_subgroup")[..., None] * xi
    if start is None:
        return SE2.exp(tau)
    if not isinstance(start, SE2):
        raise TypeError(f"one_parameter_subgroup: argument 'start' must be an SE2 or None, got {type(start).__name__}")
    return start.rplus(tau)


def subgroup_circle(xi, start: SE2 | None = None, atol: float = 0.0):
    r"""The circle that the one-parameter subgroup ``start @ exp(t xi)`` runs on.

    For ``omega != 0``, ``exp(t xi)`` is the rotation by ``omega t`` about the point
    ``c = J v / omega = (-v_y / omega, v_x / omega)``: ``c`` is the only point with
    ``hat(xi) (c, 1)^T = 0``, so every ``exp(t xi)`` fixes it. The body origin therefore runs
    on the circle of centre ``c`` and radius ``|c| = |v| / |omega|``; with ``start = g0`` the
    circle is ``g0`` applied to it (centre ``g0 @ c``, same radius). For ``omega = 0`` the
    subgroup is the straight line ``t v`` and there is no circle.

    Args:
        xi: twists ``(v_x, v_y, omega)``, shape ``(..., 3)``.
        start: a single ``SE2`` the motion starts from (default: the identity).
        atol: ``|omega| <= atol`` counts as a straight line.

    Returns:
        For a single twist: ``SubgroupCircle(centre, radius)`` with ``centre`` of shape
        ``(2,)``, or ``None`` if ``|omega| <= atol``. For a batch: a ``SubgroupCircle`` of
        arrays of shapes ``(..., 2)`` and ``(...)``, with centre NaN and radius ``inf`` where
        ``|omega| <= atol``.

    Example:
        >>> subgroup_circle([1.0, 0.0, 0.5])
        SubgroupCircle(centre=array([0., 2.]), radius=2.0)
        >>> subgroup_circle([1.0, 0.0, 0.0]) is None
        True
    """
    xi = as_array(xi, "xi", (3,), where="subgroup_circle")
    if not np.isfinite(atol) or atol < 0:
        raise ValueError(f"subgroup_circle: argument 'atol' must be a finite number >= 0, got {atol!r}")
    if start is not None and (not isinstance(start, SE2) or start.batch_shape):
        raise TypeError("subgroup_circle: argument 'start' must be a single SE2 or None")
    vx, vy, w = xi[..., 0], xi[..., 1], xi[..., 2]
    line = np.abs(w) <= atol
    w_safe = np.where(line, 1.0, w)
    centre = np.stack([-vy / w_safe, vx / w_safe], axis=-1) + 0.0  # + 0.0: no negative zeros
    if start is not None:
        centre = start @ centre
    radius = np.hypot(vx, vy) / np.abs(w_safe)
    centre = np.where(line[..., None], np.nan, centre)
    radius = np.where(line, np.inf, radius)
    if xi.ndim == 1:
        return None if bool(line) else SubgroupCircle(centre, float(radius))
    return SubgroupCircle(centre, radius)


def project_to_se2(matrix) -> np.ndarray:
    r"""The twist of the element of se(2) nearest to a 3x3 matrix (in the Frobenius norm).

    ``(m[0, 2], m[1, 2], (m[1, 0] - m[0, 1]) / 2)``: the diagonal and the last row are
    dropped and the 2x2 block is replaced by its skew part. For a matrix already in se(2) this
    is :func:`geomech.se2.vee`; for a difference quotient such as ``(g_delta - e) / delta_t``
    (paper eq. (29)), which lies in se(2) only in the limit, it is the natural estimate of the
    velocity.

    Args:
        matrix: shape ``(..., 3, 3)``.

    Returns:
        shape ``(..., 3)``.
    """
    m = as_array(matrix, "matrix", (3, 3), where="project_to_se2")
    return np.stack([m[..., 0, 2], m[..., 1, 2], 0.5 * (m[..., 1, 0] - m[..., 0, 1])], axis=-1)


def apply_matrix(matrix, points) -> np.ndarray:
    r"""Map points by a 3x3 homogeneous matrix that need not be a rigid motion.

    ``(p, 1)^T -> M (p, 1)^T``, i.e. ``M[:2, :2] p + M[:2, 2]``. For an ``SE2`` matrix this is
    ``g @ p`` (paper eq. (19)); the chapter uses it to draw what a truncated exponential series
    (:func:`exp_series`) does to a rigid body: it stretches and shears it.

    Args:
        matrix: shape ``(3, 3)``.
        points: shape ``(..., 2)``.

    Returns:
        shape ``(..., 2)``.

    Example:
        >>> apply_matrix(np.diag([2.0, 1.0, 1.0]), [[1.0, 1.0]])
        array([[2., 1.]])
    """
    m = as_array(matrix, "matrix", (3, 3), where="apply_matrix")
    if m.shape != (3, 3):
        raise ValueError(f"apply_matrix: argument 'matrix' must have shape (3, 3), got {m.shape}")
    pts = as_array(points, "points", (2,), where="apply_matrix")
    return pts @ m[:2, :2].T + m[:2, 2]


_SCHEMES = ("forward", "central", "log")
_FRAMES = ("body", "spatial")


def velocity_from_samples(poses: SE2, dt, frame: str = "body", scheme: str = "central"):
    r"""Body or spatial velocities of a trajectory sampled at equal time steps.

    With ``g_k = poses[k]`` sampled every ``dt``:

    * ``"forward"``: the difference quotient of paper eq. (29) with ``delta_t = dt``:
      ``(g_k^-1 g_{k+1} - e) / dt`` (body, the displacement of eq. (28)) or
      ``(g_{k+1} g_k^-1 - e) / dt`` (spatial, the displacement of eq. (32)); error ``O(dt)``.
    * ``"central"``: ``g_k^-1 (g_{k+1} - g_{k-1}) / (2 dt)`` or
      ``(g_{k+1} - g_{k-1}) g_k^-1 / (2 dt)``, i.e. eqs. (37) and (36) with a central
      difference for ``g_dot``; error ``O(dt^2)``.
    * ``"log"``: ``log(g_k^-1 g_{k+1}) / dt`` or ``log(g_{k+1} g_k^-1) / dt``; exact when the
      velocity is constant between the samples (``|omega dt| < pi``), since then
      ``g_{k+1} = g_k exp(dt xi_b)`` (eq. (43)); error ``O(dt)`` otherwise.

    The matrices of ``"forward"`` and ``"central"`` lie in se(2) only up to their error; they
    are mapped to twists by :func:`project_to_se2`.

    Args:
        poses: ``SE2`` of batch shape ``(n, ...)``, the samples along axis 0 (``n >= 2``, or
            ``n >= 3`` for ``"central"``).
        dt: the time step, a positive number.
        frame: ``"body"`` (``xi_b = g^-1 g_dot``, eq. (37)) or ``"spatial"``
            (``xi_s = g_dot g^-1``, eq. (36)).
        scheme: ``"forward"``, ``"central"`` or ``"log"``.

    Returns:
        ``(k, xi)``: the sample indices the estimates belong to (``0 .. n-2`` for
        ``"forward"`` and ``"log"``, ``1 .. n-2`` for ``"central"``), and the twists, shape
        ``(len(k), ..., 3)``.

    Example:
        >>> xi = np.array([1.0, 0.2, 0.7])
        >>> g = one_parameter_subgroup(xi, np.arange(5) * 0.1)
        >>> k, est = velocity_from_samples(g, 0.1, scheme="log")
        >>> bool(np.allclose(est, xi, atol=1e-12))
        True
    """
    if not isinstance(poses, SE2):
        raise TypeError(f"velocity_from_samples: argument 'poses' must be an SE2, got {type(poses).__name__}")
    if frame not in _FRAMES:
        raise ValueError(f"velocity_from_samples: argument 'frame' must be one of {_FRAMES}, got {frame!r}")
    if scheme not in _SCHEMES:
        raise ValueError(f"velocity_from_samples: argument 'scheme' must be one of {_SCHEMES}, got {scheme!r}")
    dt_arr = as_array(dt, "dt", where="velocity_from_samples")
    if dt_arr.ndim or not dt_arr > 0:
        raise ValueError(f"velocity_from_samples: argument 'dt' must be one positive number, got {dt!r}")
    dt = float(dt_arr)
    need = 3 if scheme == "central" else 2
    if len(poses.batch_shape) < 1 or poses.batch_shape[0] < need:
        raise ValueError(
            f"velocity_from_samples: argument 'poses' must hold at least {need} samples along "
            f"axis 0 for scheme {scheme!r}, got batch shape {poses.batch_shape}"
        )
    n = poses.batch_shape[0]
    body = frame == "body"
    if scheme == "log":
        a, b = poses[: n - 1], poses[1:]
        step = a.inverse() @ b if body else b @ a.inverse()
        return np.arange(n - 1), step.log() / dt
    mats = poses.as_matrix()
    if scheme == "forward":
        a, b = poses[: n - 1], poses[1:]
        step = (a.inverse() @ b if body else b @ a.inverse()).as_matrix()
        quotient = (step - np.eye(3)) / dt
        return np.arange(n - 1), project_to_se2(quotient)
    g_dot = (mats[2:] - mats[: n - 2]) / (2.0 * dt)
    inv = poses[1 : n - 1].inverse().as_matrix()
    quotient = inv @ g_dot if body else g_dot @ inv
    return np.arange(1, n - 1), project_to_se2(quotient)


def wavy_trajectory(t, amplitude: float = 0.6, heading_amplitude: float = 0.8,
                    speed: float = 1.5, frequency: float = 1.5):
    r"""A smooth example trajectory ``g(t)`` on SE(2) (paper eq. (27)) and its coordinate rates.

    A body that advances along the world ``x`` axis while its position and heading oscillate,
    out of phase, so that it also slips sideways (its body velocity has all three components)::

        x(t) = speed * t
        y(t) = amplitude * sin(frequency t)
        theta(t) = heading_amplitude * cos(frequency t)

    Args:
        t: times, shape ``(...)``.
        amplitude, heading_amplitude, speed, frequency: the parameters above.

    Returns:
        ``(g, g_dot)``: the poses (``SE2`` of batch shape ``t.shape``) and the exact
        coordinate velocities ``(x_dot, y_dot, theta_dot)``, shape ``t.shape + (3,)``.

    Example:
        >>> g, g_dot = wavy_trajectory(0.0)
        >>> g.xy_theta().tolist(), np.round(g_dot, 12).tolist()
        ([0.0, 0.0, 0.8], [1.5, 0.9, 0.0])
    """
    t = as_array(t, "t", where="wavy_trajectory")
    for name, value in (("amplitude", amplitude), ("heading_amplitude", heading_amplitude),
                        ("speed", speed), ("frequency", frequency)):
        as_array(value, name, where="wavy_trajectory")
    f = float(frequency)
    x = speed * t
    y = amplitude * np.sin(f * t)
    th = heading_amplitude * np.cos(f * t)
    rates = np.stack(
        [np.full_like(t, float(speed)), amplitude * f * np.cos(f * t), -heading_amplitude * f * np.sin(f * t) + 0.0],
        axis=-1,
    )
    return SE2.from_xy_theta(x, y, th), rates
