r"""Gaits: prescribed shape trajectories ``t -> alpha(t)`` with exact derivatives.

A gait is a curve in shape space (paper Section 3.3, eq. (121)). The kinematic snake turns
it into motion through the local connection, ``xi = A(alpha) alpha_dot``
(:meth:`geomech.locomotion.snake.KinematicSnake.simulate`), so a gait must provide both the shape
``alpha(t)`` and its exact time derivative ``alpha_dot(t)``: nothing here differentiates
numerically.

Every gait takes times of any shape ``(...)`` and returns arrays of shape ``(..., n_shape)``
(``n_shape = N - 1`` joint angles of an ``N``-link snake), in radians and radians per
second, with ``t`` in seconds.

The paper's gait (eqs. (121)-(122))::

    alpha_1 = 40 sin t,   alpha_2 = -40 sin(t + 25)

prints the amplitude 40 without a unit (it can only be degrees: 40 rad is meaningless for a
joint angle) and the phase 25 without a unit either. :func:`paper_gait` makes both explicit:
the amplitude is 40 degrees, and ``phase="25deg"`` or ``phase="25rad"`` picks a reading of
the phase. The angular frequency is 1 rad/s, so a cycle lasts ``2 pi = 6.283 s``; the paper's
Section 4 quotes 6.5 s, which matches neither reading (it is presumably read off Figure 8).
Since ``25 rad = 25 - 8 pi rad = -0.1327 rad = -7.61 deg`` (mod ``2 pi``), the ``"25rad"``
reading is a much thinner loop traversed in the opposite sense to the ``"25deg"`` one.
"""

from __future__ import annotations

import math
import re

import numpy as np

from geomech.validation import as_array, positive_integer, positive_number, real_number

__all__ = [
    "Gait", "FourierGait", "EllipseGait", "FunctionGait", "paper_gait", "serpenoid_gait",
]


def _positive_period(period, where: str):
    """``None`` (a gait that is not periodic) or a positive period, as a float."""
    return None if period is None else positive_number(period, "period", where=where)


class Gait:
    """Base type of a gait: a shape trajectory with an exact derivative.

    Subclasses implement ``_alpha`` and ``_alpha_dot`` for a float array of times
    and set :attr:`n_shape` and :attr:`period`.

    Attributes:
        n_shape: the number of shape variables (joint angles), ``N - 1`` for ``N`` links.
        period: the period in seconds, or ``None`` if the gait is not periodic. A periodic
            gait satisfies ``alpha(t + period) == alpha(t)``.
        name: a short human-readable description.
    """

    n_shape: int = 0
    period: float | None = None
    name: str = "gait"

    def alpha(self, t) -> np.ndarray:
        """The shape ``alpha(t)`` in radians at times ``t`` (seconds): shape ``t.shape + (n_shape,)``."""
        return self._alpha(as_array(t, "t", where=f"{type(self).__name__}.alpha"))

    def alpha_dot(self, t) -> np.ndarray:
        """The exact shape velocity ``d alpha / dt`` (radians per second): shape ``t.shape + (n_shape,)``."""
        return self._alpha_dot(as_array(t, "t", where=f"{type(self).__name__}.alpha_dot"))

    def sample(self, t) -> tuple[np.ndarray, np.ndarray]:
        """``(alpha(t), alpha_dot(t))`` at once, as the reconstruction samples a gait (a Fourier series shares its sines)."""
        return self._sample(as_array(t, "t", where=f"{type(self).__name__}.sample"))

    def _sample(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self._alpha(t), self._alpha_dot(t)

    def _alpha(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _alpha_dot(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name}, n_shape={self.n_shape}, period={self.period})"


class FourierGait(Gait):
    r"""A periodic gait given by a truncated Fourier series in each joint angle.

    With ``w = 2 pi / period`` and ``K`` harmonics::

        alpha_j(t) = a_j0 + sum_{k=1..K} ( a_jk cos(k w t) + b_jk sin(k w t) )

    and ``alpha_dot`` is its exact derivative.

    Args:
        coefficients: array of shape ``(n_shape, 2K + 1)`` ordered
            ``[a_0, a_1, b_1, a_2, b_2, ..., a_K, b_K]`` for each joint (radians).
        period: the period in seconds (positive).
        name: optional description.

    Example:
        >>> import numpy as np
        >>> g = FourierGait([[0.0, 0.0, 0.5], [0.0, 0.5, 0.0]], period=2 * np.pi)
        >>> np.round(g.alpha(np.pi / 2), 12)     # (0.5 sin t, 0.5 cos t)
        array([0.5, 0. ])
    """

    def __init__(self, coefficients, period, name: str | None = None):
        where = "FourierGait"
        c = as_array(coefficients, "coefficients", where=where)
        if c.ndim != 2 or c.shape[1] % 2 != 1 or c.shape[0] < 1:
            raise ValueError(
                f"{where}: argument 'coefficients' must have shape (n_shape, 2K + 1) "
                f"([a0, a1, b1, ..., aK, bK] per joint), got shape {c.shape}"
            )
        self.period = _positive_period(period, where)
        if self.period is None:
            raise ValueError(f"{where}: argument 'period' is required (a Fourier series is periodic)")
        self.coefficients = c.copy()
        self.coefficients.setflags(write=False)
        self.n_shape = c.shape[0]
        self.n_harmonics = (c.shape[1] - 1) // 2
        self.name = name or f"Fourier, {self.n_harmonics} harmonic(s), period {self.period:g} s"

    def _terms(self, t):
        """``cos(k w t)``, ``sin(k w t)`` of shape ``(K, ...)`` and the frequencies ``k w``."""
        kw = 2.0 * np.pi / self.period * np.arange(1, self.n_harmonics + 1)
        phases = np.multiply.outer(kw, t)
        return np.cos(phases), np.sin(phases), kw

    @staticmethod
    def _series(a0, a, b, cos, sin):
        """``a0 + a @ cos + b @ sin`` over the harmonics, computed joint by joint: shape ``(..., n_shape)``."""
        k = cos.shape[0]
        by_joint = a @ cos.reshape(k, -1) + b @ sin.reshape(k, -1) + a0[:, None]
        return by_joint.T.reshape(cos.shape[1:] + a0.shape)

    def _alpha(self, t, terms=None):
        cos, sin, _ = terms or self._terms(t)
        c = self.coefficients
        return self._series(c[:, 0], c[:, 1::2], c[:, 2::2], cos, sin)

    def _alpha_dot(self, t, terms=None):
        cos, sin, kw = terms or self._terms(t)
        c = self.coefficients
        return self._series(0.0 * c[:, 0], c[:, 2::2] * kw, -c[:, 1::2] * kw, cos, sin)

    def _sample(self, t):
        terms = self._terms(t)  # shared by alpha and alpha_dot
        return self._alpha(t, terms), self._alpha_dot(t, terms)


class EllipseGait(Gait):
    r"""An elliptical loop in a two-dimensional shape space (three-link snakes).

    With ``w = 2 pi / period``, ``R`` the rotation by ``tilt`` and ``(a, b) = semi_axes``::

        alpha(t) = center + R(tilt) @ (a cos(w t), s b sin(w t)),   s = +1 (or -1 if clockwise)

    so at ``t = 0`` the shape sits at the end of the first semi-axis, and the loop is run
    counter-clockwise in the ``(alpha_1, alpha_2)`` plane unless ``clockwise=True``.

    Args:
        center: shape of the centre, ``(2,)`` radians.
        semi_axes: ``(a, b)``, non-negative radians.
        tilt: angle of the first semi-axis from the ``alpha_1`` axis, radians.
        period: seconds (positive).
        clockwise: run the loop clockwise.
    """

    def __init__(self, center, semi_axes, tilt=0.0, period=2 * np.pi, clockwise: bool = False):
        where = "EllipseGait"
        self.center = as_array(center, "center", (2,), where=where).reshape(2).copy()
        ab = as_array(semi_axes, "semi_axes", (2,), where=where).reshape(2).copy()
        if np.any(ab < 0):
            raise ValueError(f"{where}: argument 'semi_axes' must be non-negative, got {ab.tolist()}")
        self.semi_axes = ab
        tilt_arr = as_array(tilt, "tilt", where=where)
        if tilt_arr.shape != ():
            raise ValueError(f"{where}: argument 'tilt' must be a scalar, got shape {tilt_arr.shape}")
        self.tilt = float(tilt_arr)
        self.period = _positive_period(period, where)
        if self.period is None:
            raise ValueError(f"{where}: argument 'period' is required")
        self.clockwise = bool(clockwise)
        self.n_shape = 2
        self.name = (
            f"ellipse centre {self.center.tolist()}, semi-axes {ab.tolist()}, tilt {self.tilt:g}, "
            f"{'clockwise' if clockwise else 'counter-clockwise'}"
        )
        c, s = math.cos(self.tilt), math.sin(self.tilt)
        sign = -1.0 if self.clockwise else 1.0
        # columns: direction of the cos part and of the sin part
        self._m = np.array([[c * ab[0], -s * sign * ab[1]], [s * ab[0], c * sign * ab[1]]])

    def _alpha(self, t):
        w = 2.0 * np.pi / self.period
        cs = np.stack([np.cos(w * t), np.sin(w * t)], axis=-1)
        return self.center + cs @ self._m.T

    def _alpha_dot(self, t):
        w = 2.0 * np.pi / self.period
        cs = np.stack([-w * np.sin(w * t), w * np.cos(w * t)], axis=-1)
        return cs @ self._m.T


class FunctionGait(Gait):
    """A gait from two user functions (the derivative must be exact).

    Args:
        alpha: callable ``t -> (..., n_shape)`` for a float array ``t`` of shape ``(...)``.
        alpha_dot: callable with the same signature, the exact derivative of ``alpha``.
        n_shape: the number of shape variables.
        period: seconds, or ``None`` for a non-periodic gait.
        name: optional description.
    """

    def __init__(self, alpha, alpha_dot, n_shape: int, period=None, name: str = "user gait"):
        where = "FunctionGait"
        if not callable(alpha) or not callable(alpha_dot):
            raise TypeError(f"{where}: arguments 'alpha' and 'alpha_dot' must be callables t -> (..., n_shape)")
        if not isinstance(n_shape, (int, np.integer)) or n_shape < 1:
            raise ValueError(f"{where}: argument 'n_shape' must be a positive integer, got {n_shape!r}")
        self._fa, self._fad = alpha, alpha_dot
        self.n_shape = int(n_shape)
        self.period = _positive_period(period, where)
        self.name = name

    def _call(self, f, t, what):
        out = as_array(f(t), what, where=f"FunctionGait ({self.name})")
        if out.shape != t.shape + (self.n_shape,):
            raise ValueError(
                f"FunctionGait ({self.name}): {what}(t) must return shape {t.shape + (self.n_shape,)} "
                f"for t of shape {t.shape}, got {out.shape}"
            )
        return out

    def _alpha(self, t):
        return self._call(self._fa, t, "alpha")

    def _alpha_dot(self, t):
        return self._call(self._fad, t, "alpha_dot")


_PHASE_RE = re.compile(r"^\s*([-+]?\d+(?:\.\d*)?)\s*(deg|rad)\s*$")


def paper_gait(phase="25deg", amplitude_deg: float = 40.0) -> FourierGait:
    r"""The paper's lateral-undulation gait, eqs. (121)-(122), with its units made explicit.

    ::

        alpha_1(t) =  A sin t,          alpha_dot_1 =  A cos t
        alpha_2(t) = -A sin(t + phi),   alpha_dot_2 = -A cos(t + phi)

    with ``A = 40 deg`` (converted to radians), ``t`` in seconds and period ``2 pi`` s.

    Args:
        phase: ``"25deg"`` (phi = 25 degrees = 0.4363 rad) or ``"25rad"`` (phi = 25 rad,
            i.e. -7.61 degrees mod 360): the paper prints "25" without a unit. Any string
            ``"<number>deg"`` / ``"<number>rad"`` is accepted, so that the book can vary it.
        amplitude_deg: the amplitude ``A`` in degrees (the paper: 40).

    Returns:
        A :class:`FourierGait` with ``n_shape = 2`` and ``period = 2 pi``.

    Example:
        >>> import numpy as np
        >>> g = paper_gait("25deg")
        >>> np.round(np.degrees(g.alpha(np.pi / 2)), 6)     # (40 sin t, -40 sin(t + 25 deg))
        array([ 40.      , -36.252311])
    """
    if not isinstance(phase, str):
        raise TypeError(
            "paper_gait: argument 'phase' must be a string such as '25deg' or '25rad' "
            f"(the paper's phase 25 has no unit), got {type(phase).__name__}"
        )
    m = _PHASE_RE.match(phase)
    if not m:
        raise ValueError(
            f"paper_gait: argument 'phase' must look like '25deg' or '25rad', got {phase!r}"
        )
    value, unit = float(m.group(1)), m.group(2)
    phi = math.radians(value) if unit == "deg" else value
    a = math.radians(real_number(amplitude_deg, "amplitude_deg", where="paper_gait"))
    # -A sin(t + phi) = -A sin(phi) cos t - A cos(phi) sin t
    coeffs = [[0.0, 0.0, a], [0.0, -a * math.sin(phi), -a * math.cos(phi)]]
    gait = FourierGait(coeffs, period=2 * np.pi, name=f"paper eq. (121), A = {amplitude_deg:g} deg, phase {phase.strip()}")
    gait.phase = phi
    gait.amplitude = a
    return gait


def serpenoid_gait(n_joints, amplitude, phase_lag, offset=0.0, period=2 * np.pi) -> FourierGait:
    r"""Hirose's serpenoid, the curvature wave ``a sin(omega t - b s)`` sampled at the joints.

    ::

        alpha_i(t) = offset_i + a sin(omega t - (i - 1) zeta),   i = 1..n_joints,  omega = 2 pi / period

    Joint 1 is the front joint (:mod:`geomech.locomotion.snake`), so with ``zeta > 0`` each joint
    lags the one in front of it: the wave runs from head to tail. A first-order
    :class:`FourierGait` (``a sin(x - phi) = -a sin(phi) cos x + a cos(phi) sin x``). A zero
    ``offset`` gives ``alpha(t + T/2) = -alpha(t)``: it meets ``D = 0`` twice a period
    (:func:`~geomech.locomotion.reconstruction.check_gait` tells whether there is a pole).

    Args:
        n_joints: the number of joints ``N - 1`` (a positive integer).
        amplitude: ``a`` in radians (any real; a negative one shifts the wave by half a period).
        phase_lag: ``zeta``, the phase between neighbouring joints, radians.
        offset: a constant added to every joint (a scalar: turning along an arc) or one per
            joint, shape ``(n_joints,)``, radians.
        period: ``T`` in seconds (positive).

    Returns:
        a :class:`FourierGait` with attributes ``amplitude``, ``phase_lag``, ``offset`` ``(n_joints,)``.

    Example:
        >>> import numpy as np
        >>> g = serpenoid_gait(3, 0.5, np.pi / 2)
        >>> np.round(g.alpha(np.pi / 2), 12) + 0.0     # 0.5 sin(pi/2 - (i - 1) pi/2)
        array([ 0.5,  0. , -0.5])
    """
    where = "serpenoid_gait"
    n = positive_integer(n_joints, "n_joints", where=where)
    a, zeta = real_number(amplitude, "amplitude", where=where), real_number(phase_lag, "phase_lag", where=where)
    off = as_array(offset, "offset", where=where)
    if off.shape not in ((), (n,)):
        raise ValueError(f"{where}: argument 'offset' must be a scalar or have shape ({n},), got shape {off.shape}")
    period = positive_number(period, "period", where=where)
    phi = zeta * np.arange(n)
    gait = FourierGait(np.stack([np.broadcast_to(off, (n,)), -a * np.sin(phi), a * np.cos(phi)], axis=-1), period,
                       name=f"serpenoid, {n} joints, a = {a:.4g}, zeta = {zeta:.4g}, period {period:.4g} s")
    gait.amplitude, gait.phase_lag, gait.offset = a, zeta, np.broadcast_to(off, (n,)).copy()
    return gait
