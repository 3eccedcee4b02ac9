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

A pose is stored as two complex numbers, the unit rotor ``r = cos theta + i sin theta =
e^{i theta}`` and the translation ``t = x + i y`` (its :attr:`SE2.parameters` are the same
memory read as ``(cos theta, sin theta, x, y)``): then ``g @ p = r p + t`` for a point ``p``,
``g @ h = (r_g r_h, t_g + r_g t_h)`` and ``g^-1 = (conj(r), -conj(r) t)``, which is how the
code below computes them.

Every operation accepts a batch: an ``SE2`` holds poses of any batch shape, and batch
dimensions broadcast like numpy arrays. Results are finite: an operation whose true result
exceeds the float64 range raises ``OverflowError`` instead of returning ``inf``.
"""

from __future__ import annotations

import numbers

import numpy as np

from geomech._validate import as_array, broadcast_batch, positive_integer, require_se2, tolerance

__all__ = ["SE2", "hat", "vee", "bracket", "ad", "RIGID_ATOL"]

#: Default tolerance of :meth:`SE2.from_matrix`, :func:`vee` and the constructor when they
#: decide whether a matrix (or a ``(cos, sin)`` pair) belongs to SE(2) or se(2).
RIGID_ATOL = 1e-9


def _no_overflow(where: str):
    """Decorator: an operation whose result overflows raises ``OverflowError`` naming ``where``.

    The inputs of every operation are finite (checked on the way in), so an overflow (or an
    ``inf - inf``) inside it means that its true result exceeds the float64 range. numpy
    reports it after the ufunc that met it (``np.errstate`` calls ``raise_overflow``), without
    another pass over the data.
    """

    def raise_overflow(kind: str, flag: int):
        raise OverflowError(f"{where}: the result exceeds the float64 range (|value| > 1.8e308)")

    return np.errstate(over="call", invalid="call", call=raise_overflow)


def _as_complex_pairs(p: np.ndarray) -> np.ndarray:
    """Read float rows ``(a, b, c, d, ...)`` as complex rows ``(a + ib, c + id, ...)`` (one copy at most)."""
    return np.ascontiguousarray(p).view(np.complex128)


def _sin_over(h, sin_h):
    """``sin(h) / h``, and its limit 1 at ``h = 0``, where the printed form is 0/0.

    Computed as ``(sin h + z) / (h + z)`` with ``z = 1`` where ``h == 0`` and ``0``
    elsewhere. No small-angle series is needed: ``sin h`` is correctly rounded, so the
    quotient is accurate to about an ulp for every ``h != 0`` (below ``|h| = 1.5e-8``,
    ``sin h`` rounds to ``h`` and the quotient is exactly ``1``, the rounded value of the
    series ``1 - h^2/6``).
    """
    zero = h == 0.0
    return (sin_h + zero) / (h + zero)


def _half_cot_half(half):
    """``h cot h = h / tan h``, and its limit 1 at ``h = 0``, like :func:`_sin_over`.

    Accurate to about an ulp for every ``h != 0`` (``tan h`` rounds to ``h`` below
    ``|h| = 1e-8``, where the series ``1 - h^2/3`` rounds to 1).
    """
    zero = half == 0.0
    return (half + zero) / (np.tan(half) + zero)


class SE2:
    r"""An element (or a batch of elements) of SE(2), stored as the complex pair ``(r, t)``.

    ``r = cos theta + i sin theta`` and ``t = x + i y`` (see the module docstring); the same
    memory read as floats is :attr:`parameters`, ``(cos theta, sin theta, x, y)``.

    Instances are immutable, also after ``pickle``, ``copy.deepcopy`` or a trip through a
    process pool. Construct them with :meth:`identity`, :meth:`from_xy_theta`,
    :meth:`from_matrix` or :meth:`exp`; the constructor itself takes the ``(..., 4)`` array
    ``(cos, sin, x, y)`` and checks that ``cos^2 + sin^2 = 1`` within :data:`RIGID_ATOL`.

    Defining identities (tested in ``tests/geomech/test_se2_axioms.py``)::

        (g @ h) @ k == g @ (h @ k)                      # paper eq. (7)
        g @ g.inverse() == SE2.identity()               # paper eqs. (9), (20)-(21)
        SE2.exp(xi).log() == xi    (|omega| < pi)       # paper eqs. (44)-(49)
        g @ SE2.exp(xi) == SE2.exp(g.adjoint() @ xi) @ g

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
            raise ValueError(
                "SE2: argument 'cos_sin_xy' must hold a unit (cos, sin) pair in its first two "
                f"entries; |(cos, sin)| deviates from 1 by {worst:.3g} (tolerance {RIGID_ATOL:g})"
            )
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

    # ------------------------------------------------------------------ constructors
    @classmethod
    def identity(cls, batch_shape=()) -> "SE2":
        """The unit element ``e`` (paper eq. (8)), optionally repeated over ``batch_shape``.

        Args:
            batch_shape: a tuple of non-negative integers, or one integer ``n`` for ``(n,)``.
        """
        shape = (batch_shape,) if isinstance(batch_shape, numbers.Integral) else batch_shape
        if not isinstance(shape, (tuple, list)):
            raise TypeError("SE2.identity: argument 'batch_shape' must be an integer or a tuple of "
                            f"integers, got {type(batch_shape).__name__} {batch_shape!r}")
        shape = tuple(positive_integer(n, "batch_shape", minimum=0, where="SE2.identity") for n in shape)
        z = np.zeros(shape + (2,), np.complex128)
        z[..., 0] = 1.0
        return _wrap(z)

    @classmethod
    def from_xy_theta(cls, x, y=None, theta=None) -> "SE2":
        """The pose ``g(x, y, theta)`` of paper eq. (11).

        Args:
            x: x coordinates, shape ``(...)``; or, when ``y`` and ``theta`` are omitted, an
                array of shape ``(..., 3)`` holding ``(x, y, theta)``.
            y: y coordinates, shape ``(...)``, broadcast against ``x`` and ``theta``.
            theta: rotation angles in radians, shape ``(...)``.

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
        """The pose whose homogeneous matrix is ``matrix`` (paper eq. (11)).

        Inverse of :meth:`as_matrix`: ``SE2.from_matrix(g.as_matrix())`` is ``g``.

        Args:
            matrix: array of shape ``(..., 3, 3)``.
            atol: absolute tolerance (a finite number ``>= 0``) on ``R^T R = I``,
                ``det R = 1`` and the bottom row ``(0, 0, 1)``.

        Raises:
            ValueError: if a matrix is not a rigid motion within ``atol``.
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
    @_no_overflow("SE2.exp")
    def exp(cls, xi) -> "SE2":
        r"""The exponential map ``exp: se(2) -> SE(2)`` in closed form (paper eqs. (44)-(49)).

        ``SE2.exp(xi)`` is the pose reached at ``t = 1`` along the one-parameter subgroup with
        constant body velocity ``xi = (v_x, v_y, omega)``; ``exp(t xi)`` is paper eqs.
        (45)-(47) with ``t`` folded into ``xi``::

            theta = omega
            x = sin(omega)/omega v_x - (1 - cos omega)/omega v_y
            y = (1 - cos omega)/omega v_x + sin(omega)/omega v_y

        The two coefficients come from the half angle ``h = omega/2``, free of cancellation::

            sin(omega)/omega       = (sin(h)/h) cos(h)
            (1 - cos omega)/omega  = (sin(h)/h) sin(h)

        that is, with complex numbers (``r = e^{i theta}``, ``t = x + i y``, ``v = v_x + i v_y``)::

            r = e^{i omega} = (e^{i h})^2,      t = (sin(h)/h) e^{i h} v

        with ``sin(h)/h`` taken as its limit 1 at ``h = 0``, where the printed form is 0/0
        (see ``_sin_over``): the result is accurate to about 1e-16 relative for every
        ``omega``. Both coefficients are at most 1, so the result is finite whenever
        its true value is.

        Defining identities::

            SE2.exp(xi).as_matrix() == expm(hat(xi))                    # paper eq. (44)
            SE2.exp(s * xi) @ SE2.exp(t * xi) == SE2.exp((s + t) * xi)

        Args:
            xi: twists ``(v_x, v_y, omega)``, shape ``(..., 3)``.

        Returns:
            SE2 with batch shape ``xi.shape[:-1]``.

        Example:
            >>> np.round(SE2.exp([1.0, 0.0, np.pi / 2]).xy_theta(), 12)
            array([0.63661977, 0.63661977, 1.57079633])
        """
        xi = as_array(xi, "xi", (3,), where="SE2.exp")
        i_half = 0.5j * xi[..., 2]  # i h, with h = omega / 2
        rotor_half = np.exp(i_half)  # e^{i h} = cos h + i sin h
        v = _as_complex_pairs(xi[..., :2])[..., 0]  # v_x + i v_y
        z = np.empty(xi.shape[:-1] + (2,), np.complex128)
        z[..., 0] = rotor_half * rotor_half  # r = e^{i omega}
        np.multiply(_sin_over(i_half.imag, rotor_half.imag) * rotor_half, v, out=z[..., 1])  # t = (sin(h)/h) e^{i h} v
        return _wrap(z)

    @classmethod
    def stack(cls, elements, axis: int = 0) -> "SE2":
        """Stack ``SE2`` elements of one batch shape along a new batch axis (like ``np.stack``).

        Args:
            elements: a non-empty sequence of ``SE2`` of equal batch shape ``B``.
            axis: where the new axis goes among the ``len(B) + 1`` batch axes (negative
                values count from the end, as in numpy).

        Returns:
            SE2 of batch shape ``B`` with ``len(elements)`` inserted at ``axis``.
        """
        is_sequence = isinstance(elements, (list, tuple)) or (hasattr(elements, "__iter__") and not isinstance(elements, SE2))
        elements = list(elements) if is_sequence else []
        if not elements or not all(isinstance(e, SE2) for e in elements):
            raise TypeError("SE2.stack: argument 'elements' must be a non-empty sequence of SE2")
        shapes = {e.batch_shape for e in elements}
        if len(shapes) > 1:
            raise ValueError(f"SE2.stack: the elements must share one batch shape, got {sorted(shapes)}")
        ndim = len(elements[0].batch_shape) + 1
        if isinstance(axis, bool) or not isinstance(axis, numbers.Integral) or not -ndim <= axis < ndim:
            raise ValueError(f"SE2.stack: argument 'axis' must be an integer in [{-ndim}, {ndim - 1}] "
                             f"(batch axes of the result), got {axis!r}")
        return _wrap(np.stack([e._z for e in elements], axis=int(axis) % ndim))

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
        if not isinstance(index, tuple):
            index = (index,)
        return _wrap(np.array(self._z[index + (slice(None),)]))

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

    def xy_theta(self) -> np.ndarray:
        """The coordinates ``(x, y, theta)`` with ``theta`` in ``(-pi, pi]``, shape ``(..., 3)``."""
        return np.concatenate([self.translation(), self.rotation_angle()[..., None]], axis=-1)

    def as_matrix(self) -> np.ndarray:
        """The homogeneous matrix of paper eq. (11), shape ``(..., 3, 3)``."""
        c, s, x, y = np.moveaxis(self.parameters, -1, 0)
        m = np.zeros(self.batch_shape + (3, 3))
        m[..., 0, 0], m[..., 0, 1], m[..., 0, 2] = c, -s, x
        m[..., 1, 0], m[..., 1, 1], m[..., 1, 2] = s, c, y
        m[..., 2, 2] = 1.0
        return m

    # ------------------------------------------------------------------ group operations
    @_no_overflow("SE2 @")
    def __matmul__(self, other):
        """``g @ h`` composes (paper eqs. (12)-(16)); ``g @ points`` acts (paper eq. (19)).

        With ``r = cos theta + i sin theta`` and ``t = x + i y`` (see the module docstring),
        ``g @ h = (r_g r_h, t_g + r_g t_h)``, the product of the homogeneous matrices, and
        ``g @ p = r_g p + t_g`` for a point ``p = p_x + i p_y``, the product
        ``g (p_x, p_y, 1)^T``.

        Args:
            other: an ``SE2`` (batch shapes broadcast), or points of shape ``(..., 2)``
                given in the frame ``g`` maps from (their batch broadcasts against ``g``'s).

        Returns:
            ``SE2`` for a composition; an array of shape ``(..., 2)`` for points.
        """
        if isinstance(other, SE2):
            z_g, z_h = self._z, other._z
            if z_h.shape != z_g.shape:
                broadcast_batch({"g": z_g.shape[:-1], "h": z_h.shape[:-1]}, where="SE2 @ SE2")
            out = np.multiply(z_g[..., :1], z_h)  # (r_g r_h, r_g t_h)
            t = out[..., 1]
            np.add(t, z_g[..., 1], out=t)  # t_g + r_g t_h
            return _wrap(out)
        if isinstance(other, (np.ndarray, list, tuple)):
            points = as_array(other, "points", (2,), where="SE2 @ points")
            broadcast_batch({"g": self.batch_shape, "points": points.shape[:-1]}, where="SE2 @ points")
            moved = self._z[..., 0] * _as_complex_pairs(points)[..., 0] + self._z[..., 1]  # r p + t
            return moved[..., None].view(np.float64)
        return NotImplemented

    def __rmatmul__(self, other):
        raise TypeError(
            "an array cannot act on an SE2 from the left; write g @ points (points of shape (..., 2))"
        )

    @_no_overflow("SE2.inverse")
    def inverse(self) -> "SE2":
        """The inverse ``g^-1`` (paper eq. (20)), so that ``g @ g.inverse()`` is the identity.

        ``(R, p)^-1 = (R^T, -R^T p)``; with ``r`` and ``t`` as in :meth:`__matmul__`,
        ``g^-1 = (conj(r), -conj(r) t)``.
        """
        z = self._z
        out = np.empty(z.shape, np.complex128)
        np.conjugate(z[..., 0], out=out[..., 0])  # conj(r)
        np.multiply(out[..., 0], z[..., 1], out=out[..., 1])
        np.negative(out[..., 1], out=out[..., 1])  # -conj(r) t
        return _wrap(out)

    @_no_overflow("SE2.log")
    def log(self) -> np.ndarray:
        r"""The logarithm ``log: SE(2) -> se(2)``, inverse of :meth:`exp` (paper eqs. (44)-(49)).

        Solves paper eqs. (45)-(47) for the twist: ``omega = theta = atan2(sin, cos)`` in
        ``(-pi, pi]`` and, with ``a = (theta/2) cot(theta/2)``::

            v_x =  a x + (theta/2) y
            v_y = -(theta/2) x + a y

        ``a`` is evaluated as ``(theta/2) / tan(theta/2)``, accurate on all of ``[-pi, pi]``,
        with its limit 1 at ``theta = 0``. At
        ``theta = pi`` the twist is one of two (``omega = -pi`` reaches the same pose);
        ``(-pi, pi]`` picks ``+pi``.

        Defining identity: ``SE2.exp(g.log())`` is ``g``.

        Returns:
            array of shape ``(..., 3)``.
        """
        t = self._z[..., 1]
        x, y = t.real, t.imag
        theta = self.rotation_angle()
        half = 0.5 * theta
        a = _half_cot_half(half)
        out = np.empty(self.batch_shape + (3,))
        out[..., 0], out[..., 1], out[..., 2] = a * x + half * y, a * y - half * x, theta
        return out

    def adjoint(self) -> np.ndarray:
        r"""The adjoint matrix ``Ad_g`` (paper eq. (94)), shape ``(..., 3, 3)``::

            Ad_g = [[cos theta, -sin theta,  y],
                    [sin theta,  cos theta, -x],
                    [0,          0,          1]]

        ``Ad_g`` maps a body velocity to the spatial velocity of the same motion,
        ``xi_s = Ad_g xi_b`` (paper eqs. (87), (92)-(95)); in matrix form
        ``hat(Ad_g xi) = g hat(xi) g^-1``. It factors as ``TgRginv(g) @ TeLg(g)``
        (paper eq. (87)).

        Defining identities::

            g @ SE2.exp(xi) == SE2.exp(g.adjoint() @ xi) @ g
            (g @ h).adjoint() == g.adjoint() @ h.adjoint()

        The result is a ``(..., 3, 3)`` view of an array stored entry by entry (not
        C-contiguous for a batch; ``np.ascontiguousarray`` makes one that is).
        """
        c, s, x, y = np.moveaxis(self.parameters, -1, 0)
        m = np.empty((3, 3) + self.batch_shape)  # entry-major: each entry one contiguous write
        m[0, 0], m[0, 1], m[0, 2] = c, -s, y
        m[1, 0], m[1, 1], m[1, 2] = s, c, -x
        m[2, 0], m[2, 1], m[2, 2] = 0.0, 0.0, 1.0
        return np.moveaxis(m, (0, 1), (-2, -1))

    # ------------------------------------------------------------------ comparison & display
    def allclose(self, other: "SE2", rtol: float = 1e-10, atol: float = 1e-10) -> bool:
        """Whether two poses (or batches) agree elementwise in their homogeneous matrices.

        Args:
            other: an ``SE2`` whose batch shape broadcasts against this one.
            rtol, atol: tolerances of ``numpy.allclose`` (finite numbers ``>= 0``).
        """
        where = "SE2.allclose"
        require_se2(other, "other", where=where)
        rtol, atol = tolerance(rtol, "rtol", where=where), tolerance(atol, "atol", where=where)
        broadcast_batch({"self": self.batch_shape, "other": other.batch_shape}, where=where)
        return bool(np.allclose(self.as_matrix(), other.as_matrix(), rtol=rtol, atol=atol))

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


def hat(xi) -> np.ndarray:
    r"""The matrix of a twist, ``hat(xi)`` in se(2) (paper eq. (A6)).

    ``hat((v_x, v_y, omega)) = [[0, -omega, v_x], [omega, 0, v_y], [0, 0, 0]]``, so that
    ``g^-1 g_dot = hat(xi_b)`` (paper eq. (37)) and ``vee(hat(xi)) == xi``.

    Args:
        xi: shape ``(..., 3)``.

    Returns:
        shape ``(..., 3, 3)``.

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
    """The twist of an se(2) matrix, inverse of :func:`hat` (paper eq. (A6)).

    Defining identity: ``vee(hat(xi)) == xi`` for every finite ``xi``.

    Args:
        matrix: shape ``(..., 3, 3)`` of the form of paper eq. (A6).
        atol: tolerance (a finite number ``>= 0``) on the structure: a skew 2x2 block with
            zero diagonal and a zero last row.

    Returns:
        shape ``(..., 3)``: ``(m[0, 2], m[1, 2], (m[1, 0] - m[0, 1]) / 2)``.

    Raises:
        ValueError: if ``matrix`` is not an element of se(2) within ``atol``.
    """
    atol = tolerance(atol, "atol", where="vee")
    m = as_array(matrix, "matrix", (3, 3), where="vee")
    deviations = [m[..., 0, 0], m[..., 1, 1], m[..., 0, 1] + m[..., 1, 0], m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]]
    err = max(float(np.max(np.abs(d), initial=0.0)) for d in deviations)
    if err > atol:
        raise ValueError(
            "vee: argument 'matrix' is not in se(2): expected [[0, -w, vx], [w, 0, vy], [0, 0, 0]], "
            f"max structural deviation {err:.3g} (tolerance {atol:g})"
        )
    # halves first: (m10 - m01) / 2 would overflow for |omega| > 9e307
    return np.stack([m[..., 0, 2], m[..., 1, 2], 0.5 * m[..., 1, 0] - 0.5 * m[..., 0, 1]], axis=-1)


def ad(xi) -> np.ndarray:
    """The matrix ``ad_xi`` of the Lie bracket, ``ad(xi) @ eta == bracket(xi, eta)``.

    ``ad((v_x, v_y, omega)) = [[0, -omega, v_y], [omega, 0, -v_x], [0, 0, 0]]``; it is the
    derivative of ``Ad`` at the identity: ``d/dt SE2.exp(t xi).adjoint() |_{t=0} == ad(xi)``.

    Args:
        xi: shape ``(..., 3)``.

    Returns:
        shape ``(..., 3, 3)``.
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


@_no_overflow("bracket")
def bracket(xi, eta) -> np.ndarray:
    """The Lie bracket of se(2): ``vee(hat(xi) @ hat(eta) - hat(eta) @ hat(xi))``.

    In components, with ``xi = (u1, v1, w1)`` and ``eta = (u2, v2, w2)``::

        bracket(xi, eta) = (w2 v1 - w1 v2,  w1 u2 - w2 u1,  0)

    If a product of components exceeds the float range (twists beyond about 1e154), each
    twist is scaled by a power of two (exactly) to components of at most 1, the bracket
    taken, and the result scaled back: so ``bracket(xi, xi)`` is ``0`` at every scale and a
    result raises ``OverflowError`` only if its true value overflows.

    Args:
        xi: shape ``(..., 3)``.
        eta: shape ``(..., 3)``; batch shapes broadcast.

    Returns:
        shape ``(..., 3)``.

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
