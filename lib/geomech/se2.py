r"""The special Euclidean group SE(2) and its Lie algebra se(2).

Conventions (used everywhere in ``geomech`` and in the book):

* A pose ``g = (x, y, theta)`` is the homogeneous matrix of paper eq. (11)::

      [[cos theta, -sin theta, x],
       [sin theta,  cos theta, y],
       [0,          0,         1]]

  It maps coordinates in the moving frame to coordinates in the fixed frame: ``g @ p_b``
  gives the world coordinates of a body point (paper eq. (19), "direct kinematics").
* A tangent vector (twist) is ordered ``xi = (v_x, v_y, omega)`` as in the paper
  (``xi_x, xi_y, xi_theta``), and ``hat(xi)`` is the matrix of paper eq. (A6).
* ``g @ h`` is the group product: ``L_h g = h @ g`` (left action, paper eq. (12)) and
  ``R_h g = g @ h`` (right action, paper eq. (15)).
* Manifold operations (``rplus``, ``rminus``, ``lplus``, ``lminus``, ``between``,
  :func:`interpolate`) and Jacobians (:func:`right_jacobian`, :func:`left_jacobian`, their
  inverses, :meth:`SE2.jlog`) are those of Sola, Deray and Atchuthan, "A micro Lie theory
  for state estimation in robotics" (2018), as in manif and jaxlie.

A pose is stored as two complex numbers, the unit rotor ``r = cos theta + i sin theta =
e^{i theta}`` and the translation ``t = x + i y`` (its :attr:`SE2.parameters` are the same
memory read as ``(cos theta, sin theta, x, y)``): then ``g @ p = r p + t`` for a point ``p``,
``g @ h = (r_g r_h, t_g + r_g t_h)`` and ``g^-1 = (conj(r), -conj(r) t)``.

Every operation accepts a batch: an ``SE2`` holds poses of any batch shape, and batch
dimensions broadcast like numpy arrays. Results are finite: an operation whose true result
exceeds the float64 range raises ``OverflowError`` instead of returning ``inf``.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from geomech.validation import as_array, broadcast_batch, no_overflow, positive_integer, require_instance, require_se2, tolerance

__all__ = ["SE2", "hat", "vee", "bracket", "ad", "interpolate", "right_jacobian", "left_jacobian",
           "right_jacobian_inverse", "left_jacobian_inverse", "RIGID_ATOL"]

#: Default tolerance of :meth:`SE2.from_matrix`, :func:`vee` and the constructor when they
#: decide whether a matrix (or a ``(cos, sin)`` pair) belongs to SE(2) or se(2).
RIGID_ATOL = 1e-9


def _as_complex_pairs(p: np.ndarray) -> np.ndarray:
    """Read float rows ``(a, b, c, d, ...)`` as complex rows ``(a + ib, c + id, ...)`` (one copy at most)."""
    return np.ascontiguousarray(p).view(np.complex128)


def _sin_over(h, sin_h):
    """``sin(h) / h``, and its limit 1 at ``h = 0`` (0/0 as printed), as ``(sin h + z) / (h + z)``, ``z = (h == 0)``.

    No series is needed: ``sin h`` is correctly rounded, so the quotient is accurate to an ulp
    for every ``h != 0`` (below ``|h| = 1.5e-8`` it is exactly 1, as is ``1 - h^2/6``)."""
    zero = h == 0.0
    return (sin_h + zero) / (h + zero)


def _half_cot_half(half):
    """``h cot h = h / tan h``, and its limit 1 at ``h = 0``, accurate to an ulp like :func:`_sin_over`."""
    zero = half == 0.0
    return (half + zero) / (np.tan(half) + zero)


_P_SERIES = [(-1) ** k / math.factorial(2 * k + 3) for k in range(8)]  # (theta - sin theta)/theta^3 in theta^2


def _theta_minus_sin_over_sq(theta):
    """``(theta - sin theta) / theta^2``: its Taylor series below ``|theta| = 1``, where the
    quotient cancels (truncation 5e-17 relative), and ``(1 - sin(theta)/theta) / theta`` above."""
    small = np.abs(theta) < 1.0
    ts, tb = np.where(small, theta, 0.0), np.where(small, 1.0, theta)
    return np.where(small, ts * np.polynomial.polynomial.polyval(ts * ts, _P_SERIES), (1.0 - np.sin(tb) / tb) / tb)


def _compose_pairs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(r_a r_b, t_a + r_a t_b)`` for complex pairs ``(r, t)`` of shape ``(..., 2)`` (broadcast)."""
    out = a[..., :1] * b
    out[..., 1] += a[..., 1]
    return out


def _pairwise_scan(z: np.ndarray, combine) -> np.ndarray:
    """The inclusive scan ``out[k] = z[0] * ... * z[k]`` along axis 0 (Hillis-Steele): round ``j`` sets
    ``out[k] = combine(out[k - 2^j], out[k])`` for ``k >= 2^j``; after ``ceil(log2 n)`` rounds each
    ``out[k]`` is a balanced tree of ``combine``s, its rounding error bounded like ``log n``, not ``n``."""
    out, d = np.array(z), 1
    while d < out.shape[0]:
        out[d:] = combine(out[:-d], out[d:])
        d *= 2
    return out


def _batch_shape(batch_shape, where: str) -> tuple:
    """A batch shape: a tuple (or list) of integers ``>= 0``, or one integer ``n`` for ``(n,)``."""
    shape = (batch_shape,) if isinstance(batch_shape, numbers.Integral) else batch_shape
    if not isinstance(shape, (tuple, list)):
        raise TypeError(f"{where}: argument 'batch_shape' must be an integer or a tuple of "
                        f"integers, got {type(batch_shape).__name__} {batch_shape!r}")
    return tuple(positive_integer(n, "batch_shape", minimum=0, where=where) for n in shape)


def _batch_axis(axis, ndim: int, where: str) -> int:
    """The batch axis ``axis`` (negative counts from the end) of ``ndim`` as an index ``>= 0``."""
    if ndim == 0:
        raise ValueError(f"{where}: a single pose (batch shape ()) has no batch axis 'axis' to run along")
    if isinstance(axis, bool) or not isinstance(axis, numbers.Integral) or not -ndim <= axis < ndim:
        raise ValueError(f"{where}: argument 'axis' must be an integer in [{-ndim}, {ndim - 1}] (batch axes), got {axis!r}")
    return int(axis) % ndim


class SE2:
    r"""An element (or a batch of elements) of SE(2), stored as the complex pair ``(r, t)``.

    ``r = cos theta + i sin theta`` and ``t = x + i y`` (see the module docstring); the same
    memory read as floats is :attr:`parameters`, ``(cos theta, sin theta, x, y)``.

    Instances are immutable, also after ``pickle``, ``copy.deepcopy`` or a trip through a
    process pool. Construct them with :meth:`identity`, :meth:`from_xy_theta`,
    :meth:`from_matrix`, :meth:`exp` or :meth:`sample_uniform`; the constructor takes the
    ``(..., 4)`` array ``(cos, sin, x, y)`` and checks ``cos^2 + sin^2 = 1`` within :data:`RIGID_ATOL`.

    Defining identities (tested in ``tests/geomech/test_se2_axioms.py``)::

        (g @ h) @ k == g @ (h @ k)                      # paper eq. (7)
        g @ g.inverse() == SE2.identity()               # paper eqs. (9), (20)-(21)
        SE2.exp(xi).log() == xi    (|omega| < pi)       # paper eqs. (44)-(49)
        g @ SE2.exp(xi) == SE2.exp(g.adjoint() @ xi) @ g
        h.rplus(g.rminus(h)) == g,  h.lplus(g.lminus(h)) == g,  g.between(h) == g.inverse() @ h

    Example:
        >>> import numpy as np
        >>> from geomech import SE2
        >>> g = SE2.from_xy_theta(1.0, 2.0, np.pi / 2)
        >>> h = SE2.from_xy_theta(0.5, 0.0, 0.0)
        >>> np.round((g @ h).xy_theta(), 12)   # right action R_h g, paper eq. (16)
        array([1.        , 2.5       , 1.57079633])
        >>> np.round(g @ np.array([0.5, 0.0]), 12)   # acting on a body point, eq. (19)
        array([1. , 2.5])

    Args:
        cos_sin_xy: array of shape ``(..., 4)``.
    """

    __slots__ = ("_z",)
    __array_priority__ = 1000  # make ``ndarray @ SE2`` defer to SE2.__rmatmul__

    def __init__(self, cos_sin_xy):
        p = as_array(cos_sin_xy, "cos_sin_xy", (4,), where="SE2")
        norm = np.hypot(p[..., 0], p[..., 1])
        if not np.all(np.abs(norm - 1.0) <= RIGID_ATOL):
            worst = float(np.max(np.abs(norm - 1.0)))
            raise ValueError("SE2: argument 'cos_sin_xy' must hold a unit (cos, sin) pair in its first two entries; "
                             f"|(cos, sin)| deviates from 1 by {worst:.3g} (tolerance {RIGID_ATOL:g})")
        p = np.array(p, order="C")
        p[..., :2] /= norm[..., None]
        z = p.view(np.complex128)
        z.setflags(write=False)
        object.__setattr__(self, "_z", z)

    def __setattr__(self, name, value):
        raise AttributeError("SE2 elements are immutable")

    def __reduce__(self):
        # Unpickled and deep-copied elements get a fresh read-only array, like every other.
        return (_wrap, (np.array(self._z),))

    def __array__(self, dtype=None, copy=None):
        raise TypeError("an SE2 is not an array: use g.parameters (cos, sin, x, y), g.xy_theta() or g.as_matrix()")

    # ------------------------------------------------------------------ constructors
    @classmethod
    def identity(cls, batch_shape=()) -> "SE2":
        """The unit element ``e`` (paper eq. (8)), repeated over ``batch_shape`` (a tuple, or ``n`` for ``(n,)``).

        Example:
            >>> SE2.identity(4).batch_shape
            (4,)
        """
        z = np.zeros(_batch_shape(batch_shape, "SE2.identity") + (2,), np.complex128)
        z[..., 0] = 1.0
        return _wrap(z)

    @classmethod
    def sample_uniform(cls, rng: np.random.Generator, batch_shape=()) -> "SE2":
        """Random poses, ``theta`` uniform in ``[-pi, pi)`` and ``(x, y)`` in the box ``[-1, 1]^2`` (as jaxlie).

        Args:
            rng: a ``numpy.random.Generator`` (``np.random.default_rng(seed)``).
            batch_shape: as in :meth:`identity`.

        Example:
            >>> SE2.sample_uniform(np.random.default_rng(0), (2, 3)).batch_shape
            (2, 3)
        """
        where = "SE2.sample_uniform"
        require_instance(rng, np.random.Generator, "rng", where=where)
        u = rng.uniform(-1.0, 1.0, _batch_shape(batch_shape, where) + (3,))
        return cls.from_xy_theta(u[..., 0], u[..., 1], np.pi * u[..., 2])

    @classmethod
    def from_xy_theta(cls, x, y=None, theta=None) -> "SE2":
        """The pose ``g(x, y, theta)`` of paper eq. (11).

        ``x``, ``y``, ``theta`` (radians) broadcast against each other; or one array ``x`` of
        shape ``(..., 3)`` holding ``(x, y, theta)``.

        Example:
            >>> SE2.from_xy_theta([1.0, 2.0, 0.0]).xy_theta()
            array([1., 2., 0.])
        """
        where = "SE2.from_xy_theta"
        if y is None and theta is None:
            xyt = as_array(x, "x", (3,), where=where)
            x, y, theta = xyt[..., 0], xyt[..., 1], xyt[..., 2]
        elif y is None or theta is None:
            raise TypeError(f"{where}: pass either x, y and theta, or one (..., 3) array as x")
        else:
            x, y, theta = (as_array(v, n, where=where) for v, n in ((x, "x"), (y, "y"), (theta, "theta")))
            broadcast_batch({"x": x.shape, "y": y.shape, "theta": theta.shape}, where=where)
        p = np.empty(np.broadcast_shapes(x.shape, y.shape, theta.shape) + (4,))
        p[..., 0], p[..., 1], p[..., 2], p[..., 3] = np.cos(theta), np.sin(theta), x, y
        return _wrap(p.view(np.complex128))

    @classmethod
    def from_matrix(cls, matrix, atol: float = RIGID_ATOL) -> "SE2":
        """The pose whose homogeneous matrix is ``matrix`` (paper eq. (11)), inverse of :meth:`as_matrix`.

        ``matrix`` has shape ``(..., 3, 3)``; ``ValueError`` if one is not a rigid motion within the
        absolute tolerance ``atol`` (finite, ``>= 0``) on ``R^T R = I``, ``det R = 1`` and the last row.
        """
        where = "SE2.from_matrix"
        atol = tolerance(atol, "atol", where=where)
        m = as_array(matrix, "matrix", (3, 3), where=where)
        rot = m[..., :2, :2]
        ortho_err = np.max(np.abs(np.swapaxes(rot, -1, -2) @ rot - np.eye(2)), initial=0.0)
        bottom_err = np.max(np.abs(m[..., 2, :] - [0.0, 0.0, 1.0]), initial=0.0)
        problem = None
        if ortho_err > atol:
            problem = f"its rotation block is not orthonormal (max |R^T R - I| = {ortho_err:.3g}, tolerance {atol:g})"
        elif np.any(np.linalg.det(rot) < 0):
            problem = "its rotation block has determinant -1 (a reflection)"
        elif bottom_err > atol:
            problem = f"its last row must be (0, 0, 1), max deviation {bottom_err:.3g} (tolerance {atol:g})"
        if problem:
            raise ValueError(f"{where}: argument 'matrix' is not a rigid motion: {problem}")
        c = 0.5 * (m[..., 0, 0] + m[..., 1, 1])
        s = 0.5 * (m[..., 1, 0] - m[..., 0, 1])
        norm = np.hypot(c, s)
        return _wrap(np.stack([c / norm, s / norm, m[..., 0, 2], m[..., 1, 2]], axis=-1).view(np.complex128))

    @classmethod
    @no_overflow("SE2.exp")
    def exp(cls, xi) -> "SE2":
        r"""The exponential map ``exp: se(2) -> SE(2)`` in closed form (paper eqs. (44)-(49)).

        ``SE2.exp(xi)`` is the pose reached at ``t = 1`` with constant body velocity
        ``xi = (v_x, v_y, omega)``; ``exp(t xi)`` is paper eqs. (45)-(47) with ``t`` folded in::

            theta = omega
            x = sin(omega)/omega v_x - (1 - cos omega)/omega v_y
            y = (1 - cos omega)/omega v_x + sin(omega)/omega v_y

        The coefficients come from the half angle ``h = omega/2``, free of cancellation:
        ``sin(omega)/omega = (sin(h)/h) cos(h)`` and ``(1 - cos omega)/omega = (sin(h)/h) sin(h)``;
        with complex numbers (``v = v_x + i v_y``), ``r = (e^{i h})^2`` and
        ``t = (sin(h)/h) e^{i h} v``, ``sin(h)/h`` taken as its limit 1 at ``h = 0`` (see
        ``_sin_over``): accurate to about 1e-16 relative, and finite whenever the true value is.

        Defining identities (``xi`` of shape ``(..., 3)``, the result of batch shape ``xi.shape[:-1]``)::

            SE2.exp(xi).as_matrix() == expm(hat(xi))                    # paper eq. (44)
            SE2.exp(s * xi) @ SE2.exp(t * xi) == SE2.exp((s + t) * xi)

        Example:
            >>> np.round(SE2.exp([1.0, 0.0, np.pi / 2]).xy_theta(), 12)
            array([0.63661977, 0.63661977, 1.57079633])
        """
        xi = as_array(xi, "xi", (3,), where="SE2.exp")
        # ``[()]`` reads the 0-d array of one twist as a number (numpy's arithmetic on numbers
        # costs a fraction of that on 0-d arrays); a batch stays the array it is
        half = 0.5 * xi[..., 2][()]  # h = omega / 2
        rotor_half = np.exp(1j * half)  # e^{i h} = cos h + i sin h
        v = _as_complex_pairs(xi[..., :2])[..., 0][()]  # v_x + i v_y
        z = np.empty(xi.shape[:-1] + (2,), np.complex128)
        z[..., 0] = rotor_half * rotor_half  # r = e^{i omega}
        z[..., 1] = _sin_over(half, rotor_half.imag) * rotor_half * v  # t = (sin(h)/h) e^{i h} v
        return _wrap(z)

    # ------------------------------------------------------------------ batches: stack, join, reshape, compose
    @classmethod
    def stack(cls, elements, axis: int = 0) -> "SE2":
        """Stack ``SE2`` elements of one batch shape ``B`` along a new batch axis (like ``np.stack``).

        ``axis``: the new axis' place among the ``len(B) + 1`` batch axes of the result (negative from the end).
        """
        elements = _elements(elements, "SE2.stack")
        shapes = sorted({e.batch_shape for e in elements})
        if len(shapes) > 1:
            raise ValueError(f"SE2.stack: the elements must share one batch shape, got {shapes}")
        return _wrap(np.stack([e._z for e in elements], axis=_batch_axis(axis, len(shapes[0]) + 1, "SE2.stack")))

    @classmethod
    def concatenate(cls, elements, axis: int = 0) -> "SE2":
        """Join ``SE2`` elements along an existing batch ``axis`` (like ``np.concatenate``).

        Example:
            >>> SE2.concatenate([SE2.identity(2), SE2.identity(3)]).batch_shape
            (5,)
        """
        elements = _elements(elements, "SE2.concatenate")
        axis = _batch_axis(axis, len(elements[0].batch_shape), "SE2.concatenate")
        if len({e.batch_shape[:axis] + e.batch_shape[axis + 1:] for e in elements}) > 1:
            raise ValueError(f"SE2.concatenate: the elements' batch shapes must agree except along axis {axis}, "
                             f"got {[e.batch_shape for e in elements]}")
        return _wrap(np.concatenate([e._z for e in elements], axis=axis))

    def reshape(self, *shape) -> "SE2":
        """The same poses with batch shape ``shape`` (a tuple or integers; one ``-1`` is inferred).

        Example:
            >>> SE2.identity(6).reshape(2, -1).batch_shape
            (2, 3)
        """
        shape = shape[0] if len(shape) == 1 and isinstance(shape[0], (tuple, list)) else shape
        try:
            batch = np.empty(self.batch_shape, dtype=bool).reshape(shape).shape
        except (TypeError, ValueError) as exc:
            raise ValueError(f"SE2.reshape: argument 'shape' {shape!r} does not fit batch shape {self.batch_shape} ({exc})") from None
        return _wrap(self._z.reshape(batch + (2,)))

    @classmethod
    @no_overflow("SE2.cumprod")
    def cumprod(cls, increments, axis: int = 0, start: "SE2 | None" = None) -> "SE2":
        r"""The running products ``g_k = start @ d_0 @ ... @ d_k`` along a batch axis (as ``np.cumprod``).

        ``d_k`` is the step from pose ``k - 1`` to pose ``k`` in the frame of pose ``k - 1``
        (a body-frame increment, e.g. ``exp(h xi_k)``). The products are formed by a pairwise
        (Hillis-Steele) scan, ``ceil(log2 n)`` rounds of batched products, so rounding errors
        grow like ``log n``, not ``n``: over 10^5 steps a few 1e-14 of the path's size. The
        unwrapped heading is ``g.xy_theta(unwrap=True, axis=axis)`` (if every increment turns
        by less than ``pi``).

        Args:
            increments: ``SE2`` of batch shape ``B``, or twists ``B + (3,)`` (``d_k = exp(xi_k)``).
            axis: the axis of ``B`` to compose along; other axes are independent trajectories.
            start: a pose (default the identity) whose batch broadcasts against ``B`` without
                ``axis``; the result has batch shape ``B`` broadcast against it (the composed
                axis keeping its place counted from the end).

        Example:
            >>> g = SE2.cumprod(np.tile([1.0, 0.0, np.pi / 2], (4, 1)))   # four quarter circles
            >>> bool(g[-1].allclose(SE2.identity())), np.round(g.xy_theta(unwrap=True)[:, 2] / np.pi, 12)
            (True, array([0.5, 1. , 1.5, 2. ]))
        """
        where = "SE2.cumprod"
        if not isinstance(increments, SE2):
            increments = cls.exp(as_array(increments, "increments", (3,), where=where))
        batch = increments.batch_shape
        axis = _batch_axis(axis, len(batch), where)
        z = _pairwise_scan(np.moveaxis(increments._z, axis, 0), _compose_pairs)
        if start is not None:
            require_se2(start, "start", where=where)
            rest = broadcast_batch({"start": start.batch_shape, "increments without axis": z.shape[1:-1]}, where=where)
            grown = len(rest) - len(batch) + 1
            z = _compose_pairs(start._z, z.reshape(z.shape[:1] + (1,) * grown + z.shape[1:]))
            axis += grown
        return _wrap(np.moveaxis(z, 0, axis))

    # ------------------------------------------------------------------ accessors
    @property
    def batch_shape(self) -> tuple:
        """The batch shape (``()`` for a single pose)."""
        return self._z.shape[:-1]

    @property
    def parameters(self) -> np.ndarray:
        """The read-only ``(..., 4)`` array ``(cos theta, sin theta, x, y)``."""
        return self._z.view(np.float64)

    def __len__(self) -> int:
        if not self.batch_shape:
            raise TypeError("len() of a single SE2 element (batch shape ())")
        return self.batch_shape[0]

    def __getitem__(self, index) -> "SE2":
        if not self.batch_shape:
            raise IndexError("a single SE2 element (batch shape ()) cannot be indexed")
        return _wrap(np.array(self._z[(index if isinstance(index, tuple) else (index,)) + (slice(None),)]))

    def __iter__(self):
        for i in range(len(self)):
            yield self[i]

    def translation(self) -> np.ndarray:
        """The position ``(x, y)``, shape ``(..., 2)``."""
        return np.array(self._z[..., 1:]).view(np.float64)

    def rotation_angle(self) -> np.ndarray:
        """The angle ``theta = atan2(sin theta, cos theta)`` in ``(-pi, pi]``, shape ``(...)``."""
        r = self._z[..., 0]
        theta = np.arctan2(r.imag, r.real)
        return np.where(theta == -np.pi, np.pi, theta)

    def rotation_matrix(self) -> np.ndarray:
        """The rotation block ``R(theta)`` (paper eq. (10)), shape ``(..., 2, 2)``."""
        c, s = self._z[..., 0].real, self._z[..., 0].imag
        return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)

    def xy_theta(self, unwrap: bool = False, axis: int = 0) -> np.ndarray:
        """The coordinates ``(x, y, theta)``, shape ``(..., 3)``, with ``theta`` in ``(-pi, pi]``.

        With ``unwrap=True``, ``theta`` is made continuous along the batch axis ``axis``: a
        jump of more than ``pi`` between neighbours is taken as the nearest multiple of
        ``2 pi`` less (as ``numpy.unwrap``), the turns counted in integers (no drift).

        Example:
            >>> SE2.from_xy_theta(0.0, 0.0, [3.0, -3.0]).xy_theta(unwrap=True)[:, 2]
            array([3.        , 3.28318531])
        """
        theta = self.rotation_angle()
        if unwrap:
            k = _batch_axis(axis, theta.ndim, "SE2.xy_theta")
            jumps = np.diff(theta, axis=k, prepend=np.take(theta, [0], axis=k))
            theta = theta - 2 * np.pi * np.cumsum(np.round(jumps / (2 * np.pi)), axis=k)
        return np.concatenate([self.translation(), theta[..., None]], axis=-1)

    def as_matrix(self) -> np.ndarray:
        """The homogeneous matrix of paper eq. (11), shape ``(..., 3, 3)``."""
        c, s, x, y = np.moveaxis(self.parameters, -1, 0)
        m = np.zeros(self.batch_shape + (3, 3))
        m[..., 0, 0], m[..., 0, 1], m[..., 0, 2] = c, -s, x
        m[..., 1, 0], m[..., 1, 1], m[..., 1, 2] = s, c, y
        m[..., 2, 2] = 1.0
        return m

    # ------------------------------------------------------------------ group operations
    @no_overflow("SE2 @")
    def __matmul__(self, other):
        """``g @ h`` composes (paper eqs. (12)-(16)); ``g @ points`` acts (paper eq. (19)).

        ``g @ h = (r_g r_h, t_g + r_g t_h)``, the product of the homogeneous matrices, and
        ``g @ p = r_g p + t_g`` for points ``p = p_x + i p_y`` of shape ``(..., 2)`` given in
        the frame ``g`` maps from, ``g (p_x, p_y, 1)^T``. Batch shapes broadcast.
        """
        if isinstance(other, SE2):
            if other._z.shape != self._z.shape:
                broadcast_batch({"g": self.batch_shape, "h": other.batch_shape}, where="SE2 @ SE2")
            return _wrap(_compose_pairs(self._z, other._z))
        if isinstance(other, (np.ndarray, list, tuple)):
            points = as_array(other, "points", (2,), where="SE2 @ points")
            broadcast_batch({"g": self.batch_shape, "points": points.shape[:-1]}, where="SE2 @ points")
            moved = self._z[..., 0] * _as_complex_pairs(points)[..., 0] + self._z[..., 1]  # r p + t
            return moved[..., None].view(np.float64)
        return NotImplemented

    def __rmatmul__(self, other):
        raise TypeError("an array cannot act on an SE2 from the left; write g @ points (points of shape (..., 2))")

    @no_overflow("SE2.inverse")
    def inverse(self) -> "SE2":
        """The inverse ``g^-1`` (paper eq. (20)): ``(R, p)^-1 = (R^T, -R^T p)``, i.e. ``(conj(r), -conj(r) t)``."""
        z = self._z
        out = np.empty(z.shape, np.complex128)
        np.conjugate(z[..., 0], out=out[..., 0])  # conj(r)
        np.multiply(out[..., 0], z[..., 1], out=out[..., 1])
        np.negative(out[..., 1], out=out[..., 1])  # -conj(r) t
        return _wrap(out)

    @no_overflow("SE2.log")
    def log(self) -> np.ndarray:
        r"""The logarithm ``log: SE(2) -> se(2)``, inverse of :meth:`exp` (paper eqs. (44)-(49)), shape ``(..., 3)``.

        Solves paper eqs. (45)-(47) for the twist: ``omega = theta = atan2(sin, cos)`` in
        ``(-pi, pi]`` and, with ``a = (theta/2) cot(theta/2)`` (as ``(theta/2) / tan(theta/2)``,
        accurate on all of ``[-pi, pi]``, limit 1 at 0)::

            v_x =  a x + (theta/2) y
            v_y = -(theta/2) x + a y

        Defining identity: ``SE2.exp(g.log())`` is ``g``. At ``theta = pi`` the twist is one of
        two (``omega = -pi`` reaches the same pose); ``(-pi, pi]`` picks ``+pi``.
        """
        t, theta = self._z[..., 1], self.rotation_angle()
        half = 0.5 * theta
        a = _half_cot_half(half)
        out = np.empty(self.batch_shape + (3,))
        out[..., 0], out[..., 1], out[..., 2] = a * t.real + half * t.imag, a * t.imag - half * t.real, theta
        return out

    def adjoint(self) -> np.ndarray:
        r"""The adjoint matrix ``Ad_g`` (paper eq. (94)), shape ``(..., 3, 3)``::

            Ad_g = [[cos theta, -sin theta,  y],
                    [sin theta,  cos theta, -x],
                    [0,          0,          1]]

        ``Ad_g`` maps a body velocity to the spatial velocity of the same motion,
        ``xi_s = Ad_g xi_b`` (paper eqs. (87), (92)-(95)): ``hat(Ad_g xi) = g hat(xi) g^-1``,
        and ``Ad_g = TgRginv(g) @ TeLg(g)`` (paper eq. (87)). Defining identities::

            g @ SE2.exp(xi) == SE2.exp(g.adjoint() @ xi) @ g
            (g @ h).adjoint() == g.adjoint() @ h.adjoint()

        """
        c, s, x, y = np.moveaxis(self.parameters, -1, 0)
        m = np.empty((3, 3) + self.batch_shape)  # entry-major (contiguous writes): the result is a view
        m[0, 0], m[0, 1], m[0, 2] = c, -s, y
        m[1, 0], m[1, 1], m[1, 2] = s, c, -x
        m[2, 0], m[2, 1], m[2, 2] = 0.0, 0.0, 1.0
        return np.moveaxis(m, (0, 1), (-2, -1))

    def jlog(self) -> np.ndarray:
        """The Jacobian of :meth:`log`, ``right_jacobian_inverse(g.log())``, shape ``(..., 3, 3)``.

        Right perturbations, as jaxlie's ``jlog`` and manif's ``log(J)``:
        ``(g @ SE2.exp(d)).log() ~ g.log() + g.jlog() @ d`` for small ``d``.

        Example:
            >>> bool(np.allclose(SE2.exp([1.0, 2.0, 0.5]).jlog() @ right_jacobian([1.0, 2.0, 0.5]), np.eye(3)))
            True
        """
        return right_jacobian_inverse(self.log())

    # ------------------------------------------------------------------ manifold operations (Sola et al.)
    def _other(self, other, where: str) -> "SE2":
        require_se2(other, "other", where=where)
        broadcast_batch({"self": self.batch_shape, "other": other.batch_shape}, where=where)
        return other

    def _tangent(self, tau, where: str) -> np.ndarray:
        tau = as_array(tau, "tau", (3,), where=where)
        broadcast_batch({"self": self.batch_shape, "tau": tau.shape[:-1]}, where=where)
        return tau

    def between(self, other: "SE2") -> "SE2":
        """``g.between(h) = g^-1 h``, the pose of ``h`` in the frame of ``g`` (as manif and jaxlie).

        Example:
            >>> np.round(SE2.from_xy_theta(1.0, 0.0, np.pi / 2).between(SE2.from_xy_theta(1.0, 2.0, 0.0)).xy_theta(), 12)
            array([ 2.        ,  0.        , -1.57079633])
        """
        return self.inverse() @ self._other(other, "SE2.between")

    def rplus(self, tau) -> "SE2":
        """Right plus ``g (+) tau = g exp(tau)``, ``tau`` (shape ``(..., 3)``) a twist in ``g``'s body frame.

        ``g.plus`` is the same (manif's names; ``jaxlie.manifold.rplus(g, tau)``). Inverse of
        :meth:`rminus`: ``h.rplus(g.rminus(h)) == g``.

        Example:
            >>> np.round(SE2.from_xy_theta(0.0, 0.0, np.pi / 2).rplus([1.0, 0.0, 0.0]).translation(), 12)
            array([0., 1.])
        """
        return self @ SE2.exp(self._tangent(tau, "SE2.rplus"))

    def rminus(self, other: "SE2") -> np.ndarray:
        """Right minus ``g (-) h = log(h^-1 g)`` (Sola's and manif's ``g.rminus(h)``), shape ``(..., 3)``.

        The body-frame twist taking ``h`` to ``g`` in unit time, ``h.rplus(g.rminus(h)) == g``
        (for ``|theta(h^-1 g)| < pi``); ``g.minus`` is the same. jaxlie's function
        ``jaxlie.manifold.rminus(a, b) = log(a^-1 b)`` is ``b.rminus(a)``.

        Example:
            >>> h = SE2.from_xy_theta(1.0, 0.0, 0.0)
            >>> h.rplus([0.0, 0.0, 0.5]).rminus(h)
            array([0. , 0. , 0.5])
        """
        return (self._other(other, "SE2.rminus").inverse() @ self).log()

    plus, minus = rplus, rminus

    def lplus(self, tau) -> "SE2":
        """Left plus ``tau (+) g = exp(tau) g``, ``tau`` a twist in the fixed frame: ``g.lplus(Ad_g tau) == g.rplus(tau)``.

        Example:
            >>> SE2.from_xy_theta(0.0, 0.0, np.pi / 2).lplus([1.0, 0.0, 0.0]).translation()
            array([1., 0.])
        """
        return SE2.exp(self._tangent(tau, "SE2.lplus")) @ self

    def lminus(self, other: "SE2") -> np.ndarray:
        """Left minus ``g (-) h = log(g h^-1)``, the fixed-frame twist taking ``h`` to ``g``: ``h.lplus(g.lminus(h)) == g``.

        Example:
            >>> h = SE2.from_xy_theta(1.0, 0.0, 0.0)
            >>> np.round(h.lplus([0.0, 0.0, 0.5]).lminus(h), 12)
            array([0. , 0. , 0.5])
        """
        return (self @ self._other(other, "SE2.lminus").inverse()).log()

    # ------------------------------------------------------------------ comparison & display
    def isclose(self, other: "SE2", rtol: float = 1e-10, atol: float = 1e-10) -> np.ndarray:
        """Elementwise :meth:`allclose`: a bool array of the broadcast batch shape.

        Example:
            >>> SE2.from_xy_theta([0.0, 1.0], 0.0, 0.0).isclose(SE2.identity())
            array([ True, False])
        """
        return self._close(other, rtol, atol, "SE2.isclose")

    def allclose(self, other: "SE2", rtol: float = 1e-10, atol: float = 1e-10) -> bool:
        """Whether two poses (or batches, broadcast) agree in every entry of their homogeneous matrices.

        ``rtol``, ``atol``: tolerances of ``numpy.allclose`` (finite numbers ``>= 0``).
        """
        return bool(np.all(self._close(other, rtol, atol, "SE2.allclose")))

    def _close(self, other, rtol, atol, where: str) -> np.ndarray:
        self._other(other, where)
        rtol, atol = tolerance(rtol, "rtol", where=where), tolerance(atol, "atol", where=where)
        return np.all(np.isclose(self.as_matrix(), other.as_matrix(), rtol=rtol, atol=atol), axis=(-2, -1))

    def __repr__(self) -> str:
        if not self.batch_shape:
            x, y, t = self.xy_theta()
            return f"SE2(x={x:.6g}, y={y:.6g}, theta={t:.6g})"
        return f"SE2(batch_shape={self.batch_shape})"

    def __eq__(self, other):  # exact equality of floats is rarely what a user means
        raise TypeError("SE2 elements are compared with g.allclose(h), not with ==")

    __hash__ = None


def _wrap(z: np.ndarray) -> SE2:
    """The ``SE2`` holding a valid complex ``(..., 2)`` array ``(r, t)`` that no one else holds (not re-checked)."""
    out = object.__new__(SE2)
    z.setflags(write=False)
    _set_slot(out, "_z", z)
    return out


_set_slot = object.__setattr__  # SE2.__setattr__ refuses: elements are immutable


def _elements(elements, where: str) -> list:
    """A non-empty list of ``SE2`` from a sequence (or iterable) of them."""
    is_sequence = isinstance(elements, (list, tuple)) or (hasattr(elements, "__iter__") and not isinstance(elements, SE2))
    elements = list(elements) if is_sequence else []
    if not elements or not all(isinstance(e, SE2) for e in elements):
        raise TypeError(f"{where}: argument 'elements' must be a non-empty sequence of SE2")
    return elements


@no_overflow("interpolate")
def interpolate(a: SE2, b: SE2, s) -> SE2:
    r"""The pose at fraction ``s`` of the geodesic from ``a`` to ``b``, ``a exp(s log(a^-1 b))``.

    The curve has constant body velocity ``b.rminus(a) = log(a^-1 b)``; ``s = 0`` gives ``a``,
    ``s = 1`` gives ``b`` (other ``s`` extrapolate). When ``a^-1 b`` turns by exactly ``pi``
    two geodesics tie and :meth:`SE2.log` picks ``+pi``. ``a``, ``b`` and the fractions ``s``
    (shape ``(...)``) broadcast; the result has the broadcast batch shape.

    Example:
        >>> interpolate(SE2.identity(), SE2.from_xy_theta(2.0, 0.0, 0.0), [0.0, 0.25, 1.0]).translation()
        array([[0. , 0. ],
               [0.5, 0. ],
               [2. , 0. ]])
    """
    where = "interpolate"
    require_se2(a, "a", where=where)
    require_se2(b, "b", where=where)
    s = as_array(s, "s", where=where)
    broadcast_batch({"a": a.batch_shape, "b": b.batch_shape, "s": s.shape}, where=where)
    return a @ SE2.exp(s[..., None] * a.between(b).log())


# ------------------------------------------------------------------ Jacobians of exp (Sola et al.)
def _jacobian(xi, where: str, left: bool, inverse: bool) -> np.ndarray:
    """``J_r``, ``J_l``, ``J_r^-1`` or ``J_l^-1`` of ``xi`` from their complex form (see :func:`right_jacobian`)."""
    xi = as_array(xi, "xi", (3,), where=where)
    with no_overflow(where):
        half = 0.5 * xi[..., 2]
        s = _sin_over(half, np.sin(half))
        p, q = _theta_minus_sin_over_sq(xi[..., 2]), 0.5 * s * s  # (theta - sin)/theta^2, (1 - cos)/theta^2
        if inverse:
            a = _half_cot_half(half)
            block, column = a + 1j * half, (half * q - a * p) - 0.5j  # h Q - a P = (1 - a)/theta
        else:
            block, column = s * np.exp(-1j * half), p + 1j * q
        if left:  # J_l(xi) = J_r(-xi): theta and v change sign, so the coefficients are conjugated
            block, column = block.conj(), column.conj()
        column = column * _as_complex_pairs(xi[..., :2])[..., 0]  # times v = v_x + i v_y
    out = np.zeros(xi.shape[:-1] + (3, 3))
    out[..., 0, 0] = out[..., 1, 1] = block.real
    out[..., 1, 0], out[..., 0, 1] = block.imag + 0.0, 0.0 - block.imag  # no negative zeros
    out[..., 0, 2], out[..., 1, 2], out[..., 2, 2] = column.real, column.imag, 1.0
    return out


def right_jacobian(xi) -> np.ndarray:
    r"""The right Jacobian ``J_r(xi)`` of ``exp``, shape ``(..., 3) -> (..., 3, 3)`` (Sola et al. eq. (163)).

    Convention (Sola, Deray and Atchuthan 2018; manif's ``rjac``), for small ``d``::

        SE2.exp(xi + d)  ~  SE2.exp(xi) @ SE2.exp(right_jacobian(xi) @ d)
        SE2.exp(xi + d)  ~  SE2.exp(left_jacobian(xi) @ d) @ SE2.exp(xi)
        left_jacobian(xi) == right_jacobian(-xi) == SE2.exp(xi).adjoint() @ right_jacobian(xi)

    With ``xi = (v_x, v_y, theta)``, ``v = v_x + i v_y``, ``h = theta/2``: the 2x2 block is
    ``(sin(h)/h) e^{-ih}`` as a complex number, ``[[A, B], [-B, A]]`` with ``A = sin(theta)/theta``,
    ``B = (1 - cos theta)/theta``; the last column is ``(P + i Q) v`` over 1, ``P = (theta - sin
    theta)/theta^2`` (Taylor series below ``|theta| = 1``), ``Q = (1 - cos theta)/theta^2 =
    (sin(h)/h)^2 / 2``. Accurate to ~1e-16; singular at non-zero multiples of ``2 pi``.

    Example:
        >>> right_jacobian([1.0, 0.0, 0.0])   # theta = 0: [[I, J v / 2], [0, 1]], J = rotation by +90 deg
        array([[1. , 0. , 0. ],
               [0. , 1. , 0.5],
               [0. , 0. , 1. ]])
    """
    return _jacobian(xi, "right_jacobian", left=False, inverse=False)


def left_jacobian(xi) -> np.ndarray:
    r"""The left Jacobian ``J_l(xi) = J_r(-xi)`` of ``exp`` (Sola et al. eq. (164); manif's ``ljac``), ``(..., 3, 3)``.

    ``SE2.exp(xi + d) ~ SE2.exp(left_jacobian(xi) @ d) @ SE2.exp(xi)``. The coefficients of
    :func:`right_jacobian` conjugated: block ``V = (sin(h)/h) e^{ih}`` (``exp(xi)`` has
    translation ``V v``), last column ``(P - i Q) v``.

    Example:
        >>> xi = np.array([1.0, 2.0, 0.5])
        >>> bool(np.allclose(left_jacobian(xi)[:2, :2] @ xi[:2], SE2.exp(xi).translation()))
        True
    """
    return _jacobian(xi, "left_jacobian", left=True, inverse=False)


def right_jacobian_inverse(xi) -> np.ndarray:
    r"""The inverse right Jacobian ``J_r(xi)^-1`` in closed form (manif's ``rjacinv``), ``(..., 3, 3)``.

    ``right_jacobian_inverse(xi) @ right_jacobian(xi) == I``. With ``a = h cot h`` (limit 1 at 0):
    block ``a + i h`` (``[[a, -h], [h, a]]``), last column ``((1 - a)/theta - i/2) v`` with
    ``(1 - a)/theta = h Q - a P`` (no cancellation); series ``I + ad(xi)/2 + ad(xi)^2/12 + ...``.
    ``g = g0 exp(Omega(t))`` solves ``g^-1 g_dot = xi`` exactly when ``Omega_dot =
    right_jacobian_inverse(Omega) @ xi`` (:mod:`geomech.integrators`); at ``g.log()`` it is :meth:`SE2.jlog`.

    Example:
        >>> right_jacobian_inverse([1.0, 0.0, 0.0])
        array([[ 1. ,  0. ,  0. ],
               [ 0. ,  1. , -0.5],
               [ 0. ,  0. ,  1. ]])
    """
    return _jacobian(xi, "right_jacobian_inverse", left=False, inverse=True)


def left_jacobian_inverse(xi) -> np.ndarray:
    r"""The inverse left Jacobian ``J_l(xi)^-1 = J_r(-xi)^-1`` in closed form (manif's ``ljacinv``), ``(..., 3, 3)``.

    ``left_jacobian_inverse(xi) @ left_jacobian(xi) == I``; block ``a - i h``, last column
    ``((1 - a)/theta + i/2) v`` (see :func:`right_jacobian_inverse`).

    Example:
        >>> bool(np.allclose(left_jacobian_inverse([1.0, 2.0, 0.5]) @ left_jacobian([1.0, 2.0, 0.5]), np.eye(3)))
        True
    """
    return _jacobian(xi, "left_jacobian_inverse", left=True, inverse=True)


def hat(xi) -> np.ndarray:
    r"""The matrix of a twist, ``hat(xi)`` in se(2) (paper eq. (A6)), shape ``(..., 3) -> (..., 3, 3)``.

    ``hat((v_x, v_y, omega)) = [[0, -omega, v_x], [omega, 0, v_y], [0, 0, 0]]``, so that
    ``g^-1 g_dot = hat(xi_b)`` (paper eq. (37)) and ``vee(hat(xi)) == xi``.

    Example:
        >>> hat([1.0, 2.0, 3.0])
        array([[ 0., -3.,  1.],
               [ 3.,  0.,  2.],
               [ 0.,  0.,  0.]])
    """
    xi = as_array(xi, "xi", (3,), where="hat")
    vx, vy, w = xi[..., 0], xi[..., 1], xi[..., 2]
    m = np.zeros(np.shape(w) + (3, 3))
    m[..., 0, 1], m[..., 0, 2] = -w, vx
    m[..., 1, 0], m[..., 1, 2] = w, vy
    return m


def vee(matrix, atol: float = RIGID_ATOL) -> np.ndarray:
    """The twist ``(m[0, 2], m[1, 2], (m[1, 0] - m[0, 1]) / 2)`` of an se(2) matrix, inverse of :func:`hat` (paper eq. (A6)).

    Defining identity: ``vee(hat(xi)) == xi`` for every finite ``xi``.

    ``matrix`` has shape ``(..., 3, 3)``; ``ValueError`` if it is not of the form of paper eq. (A6)
    (a skew 2x2 block with zero diagonal and a zero last row) within ``atol`` (finite, ``>= 0``).
    """
    atol = tolerance(atol, "atol", where="vee")
    m = as_array(matrix, "matrix", (3, 3), where="vee")
    deviations = [m[..., 0, 0], m[..., 1, 1], m[..., 0, 1] + m[..., 1, 0], m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]]
    err = max(float(np.max(np.abs(d), initial=0.0)) for d in deviations)
    if err > atol:
        raise ValueError("vee: argument 'matrix' is not in se(2): expected [[0, -w, vx], [w, 0, vy], [0, 0, 0]], "
                         f"max structural deviation {err:.3g} (tolerance {atol:g})")
    # halves first: (m10 - m01) / 2 would overflow for |omega| > 9e307
    return np.stack([m[..., 0, 2], m[..., 1, 2], 0.5 * m[..., 1, 0] - 0.5 * m[..., 0, 1]], axis=-1)


def ad(xi) -> np.ndarray:
    """The matrix ``ad_xi`` of the Lie bracket, ``ad(xi) @ eta == bracket(xi, eta)``, shape ``(..., 3, 3)``.

    ``ad((v_x, v_y, omega)) = [[0, -omega, v_y], [omega, 0, -v_x], [0, 0, 0]]``; it is the
    derivative of ``Ad`` at the identity: ``d/dt SE2.exp(t xi).adjoint() |_{t=0} == ad(xi)``.
    """
    xi = as_array(xi, "xi", (3,), where="ad")
    vx, vy, w = xi[..., 0], xi[..., 1], xi[..., 2]
    m = np.zeros(np.shape(w) + (3, 3))
    m[..., 0, 1], m[..., 0, 2] = -w, vy
    m[..., 1, 0], m[..., 1, 2] = w, -vx
    return m


def _bracket_components(xi: np.ndarray, eta: np.ndarray, batch: tuple) -> np.ndarray:
    """``(w2 v1 - w1 v2, w1 u2 - w2 u1, 0)`` for checked twists ``xi = (u1, v1, w1)``, ``eta = (u2, v2, w2)``."""
    u1, v1, w1 = xi[..., 0], xi[..., 1], xi[..., 2]
    u2, v2, w2 = eta[..., 0], eta[..., 1], eta[..., 2]
    out = np.zeros(batch + (3,))
    out[..., 0], out[..., 1] = w2 * v1 - w1 * v2, w1 * u2 - w2 * u1
    return out


@no_overflow("bracket")
def bracket(xi, eta) -> np.ndarray:
    """The Lie bracket of se(2): ``vee(hat(xi) @ hat(eta) - hat(eta) @ hat(xi))``, shape ``(..., 3)``.

    In components, with ``xi = (u1, v1, w1)`` and ``eta = (u2, v2, w2)`` (batch shapes broadcast)::

        bracket(xi, eta) = (w2 v1 - w1 v2,  w1 u2 - w2 u1,  0)

    If a product of components overflows (twists beyond about 1e154), each twist is scaled
    exactly by a power of two to components of at most 1 and the result scaled back: so
    ``bracket(xi, xi)`` is ``0`` at every scale, and ``OverflowError`` means a true overflow.

    Example:
        >>> bracket([1.0, 0.0, 0.0], [0.0, 0.0, 1.0])   # translate x, then rotate
        array([ 0., -1.,  0.])
    """
    xi = as_array(xi, "xi", (3,), where="bracket")
    eta = as_array(eta, "eta", (3,), where="bracket")
    batch = broadcast_batch({"xi": xi.shape[:-1], "eta": eta.shape[:-1]}, where="bracket")
    try:
        return _bracket_components(xi, eta, batch)
    except OverflowError:  # a product of components overflowed (the bracket itself may not): rescale
        pass
    _, exp_xi = np.frexp(np.max(np.abs(xi), axis=-1))
    _, exp_eta = np.frexp(np.max(np.abs(eta), axis=-1))
    scaled = _bracket_components(np.ldexp(xi, -exp_xi[..., None]), np.ldexp(eta, -exp_eta[..., None]), batch)
    return np.ldexp(scaled, (exp_xi + exp_eta)[..., None])
