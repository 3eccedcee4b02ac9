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

Every operation accepts a batch: an ``SE2`` holds poses of any batch shape, and batch
dimensions broadcast like numpy arrays.
"""

from __future__ import annotations

import contextlib
import math
import os

import numpy as np

from geomech._validate import as_array, broadcast_batch

__all__ = ["SE2", "hat", "vee", "bracket", "ad", "set_num_threads", "get_num_threads",
           "compiled_kernels", "set_compiled_kernels"]

#: Tolerance used by :meth:`SE2.from_matrix` and the constructor to decide whether a matrix
#: (or a ``(cos, sin)`` pair) is a rigid motion.
RIGID_ATOL = 1e-9

# Below this |omega| the closed forms sin(w)/w and (1-cos w)/w are replaced by their Taylor
# series (truncation error < |w|^6/5040 < 1e-27), so that exp has no 0/0 and stays accurate.
_SMALL_ANGLE = 1e-4


def _sinc_and_cosc(w: np.ndarray):
    """Return ``sin(w)/w`` and ``(1 - cos w)/w`` accurately for every ``w`` (0 included).

    The reference form of what :func:`_exp_block` computes in place (tests/test_fast_paths.py
    checks that they agree).
    """
    small = np.abs(w) < _SMALL_ANGLE
    w_safe = np.where(small, 1.0, w)
    half_sin = np.sin(0.5 * w_safe)
    sinc = np.where(small, 1.0 - w * w / 6.0 + w**4 / 120.0, np.sin(w_safe) / w_safe)
    # 1 - cos w = 2 sin^2(w/2) avoids the cancellation of 1 - cos w near w = 0.
    cosc = np.where(small, w / 2.0 - w**3 / 24.0 + w**5 / 720.0, 2.0 * half_sin * half_sin / w_safe)
    return sinc, cosc


def _half_cot_half(theta: np.ndarray, c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Return ``(theta/2) * cot(theta/2)`` accurately for theta in [-pi, pi].

    Uses ``cot(theta/2) = (1 + cos theta)/sin theta`` for |theta| < pi/2 and
    ``sin theta/(1 - cos theta)`` otherwise, each free of cancellation on its half. The
    reference form of what :func:`_log_block` computes in place (tests/test_fast_paths.py).
    """
    small = np.abs(theta) < _SMALL_ANGLE
    inner = np.abs(theta) < 0.5 * np.pi
    s_safe = np.where(inner & ~small, s, 1.0)
    one_minus_c = np.where(inner, 1.0, 1.0 - c)
    val = np.where(inner, (1.0 + c) / s_safe, s / one_minus_c) * (0.5 * theta)
    series = 1.0 - theta * theta / 12.0 - theta**4 / 720.0
    return np.where(small, series, val)


# ---------------------------------------------------------------------- batched kernels
# The batched operations flatten the batch and process it in blocks of _BLOCK elements,
# writing into preallocated outputs with ``out=``: the temporaries of a block stay in the
# CPU cache, and the peak memory of an operation stays close to the size of its output
# (tests/benchmarks measure both). They agree with the plain reference expressions
# (_sinc_and_cosc, _half_cot_half, and the component formulas of the docstrings) to a few
# ulps, which tests/test_fast_paths.py checks: exp and log use tan of the half angle, which
# numpy evaluates several times faster than sin and cos, and compose uses complex products.
_BLOCK = 8192


def _blocks(n: int, start: int = 0, size: int | None = None):
    size = size or _BLOCK
    return (slice(i, min(i + size, n)) for i in range(start, n, size))


# Batches of at least _PARALLEL_MIN elements are split into contiguous runs of blocks, one a
# thread: numpy releases the GIL inside each ufunc, so the runs compute at the same time.
# Every element is computed by the same expressions whichever thread computes it, so the
# results do not depend on the number of threads (tests/test_fast_paths.py).
_PARALLEL_MIN = 1 << 17
# Larger blocks on threads: fewer ufunc calls, so fewer hand-overs of the GIL between them
# (measured on the benchmark machine: 16384 beats 8192 and 32768 with two threads).
_PARALLEL_BLOCK = 16384
_threads = {"n": None, "pool": None, "pid": None}


def _default_threads() -> int:
    env = os.environ.get("GEOMECH_NUM_THREADS")
    if env is not None:
        try:
            n = int(env)
        except ValueError:
            raise ValueError(f"GEOMECH_NUM_THREADS must be a positive integer, got {env!r}") from None
        if n < 1:
            raise ValueError(f"GEOMECH_NUM_THREADS must be a positive integer, got {env!r}")
        return n
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def set_num_threads(n: int | None) -> int:
    """Set how many threads the batched operations of large batches use; returns the old value.

    Compositions (``g @ h``), adjoints, and (with the compiled kernels,
    :func:`compiled_kernels`) ``exp`` and ``log`` of batches of at least 131072 elements are
    split over this many threads (numpy's ``exp`` and ``log`` gain nothing from threads and
    stay on one).
    The default is the environment variable ``GEOMECH_NUM_THREADS`` or, without it, the
    number of CPUs this process may run on; ``None`` restores the default.
    Results are identical for every value.

    Args:
        n: a positive integer, or ``None``.

    Example:
        >>> old = set_num_threads(1)
        >>> set_num_threads(old) == 1
        True
    """
    if n is not None and (isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1):
        raise ValueError(f"set_num_threads: argument 'n' must be a positive integer or None, got {n!r}")
    old = get_num_threads()
    _threads["n"] = None if n is None else int(n)
    return old


def get_num_threads() -> int:
    """How many threads the batched operations of large batches use (see :func:`set_num_threads`)."""
    return _threads["n"] if _threads["n"] is not None else _default_threads()


def _for_blocks(n: int, body, quiet: bool = False, threaded: bool = True) -> None:
    """Call ``body(sl)`` for the block slices covering ``range(n)``, on several threads for large ``n``.

    ``quiet`` silences numpy's divide/invalid warnings (``np.errstate`` is per thread).
    ``threaded=False`` keeps the work on the calling thread: numpy's ``exp`` and ``log``
    make about twenty short ufunc calls per block, and the GIL hand-overs between them cost
    what a second core saves (tests/benchmarks measure both ways); ``@``, ``adjoint`` and
    the compiled ``exp`` and ``log`` make three to six calls and gain.
    """

    def run(lo: int, hi: int, size: int = _PARALLEL_BLOCK) -> None:
        with np.errstate(divide="ignore", invalid="ignore") if quiet else contextlib.nullcontext():
            for sl in _blocks(hi, lo, size):
                body(sl)

    if not threaded or n < _PARALLEL_MIN or (threads := get_num_threads()) == 1:
        run(0, n, _BLOCK)
        return
    pool = _threads["pool"]
    # A new pool when there is none yet, when it is too small, or in a forked child (whose
    # copy of the pool has no threads).
    if pool is None or pool._max_workers < threads - 1 or _threads["pid"] != os.getpid():
        from concurrent.futures import ThreadPoolExecutor

        if pool is not None and _threads["pid"] == os.getpid():
            pool.shutdown(wait=False)
        pool = ThreadPoolExecutor(threads - 1, thread_name_prefix="geomech")
        _threads.update(pool=pool, pid=os.getpid())
    per = -(-n // (threads * _PARALLEL_BLOCK)) * _PARALLEL_BLOCK  # whole blocks per thread
    futures = [pool.submit(run, lo, min(lo + per, n)) for lo in range(per, n, per)]
    run(0, min(per, n))
    for f in futures:
        f.result()


# The compiled kernels (geomech/_compiled_module.c, built by `pip install` where a C compiler is
# found): compose in one pass over the data instead of three numpy ufunc passes (at
# N = 10^6 the difference between the memory-traffic floor and 1.6 times it), exp and log
# in one pass after numpy's tangents instead of about twenty ufunc passes, and the adjoint
# matrices row by row (tests/benchmarks). They round as the numpy path does, operation for
# operation (tests/test_fast_paths.py checks both paths against each other).
try:
    from geomech import _kernels as _compiled_module
except ImportError:  # no compiler at install time: the numpy path
    _compiled_module = None


def _compiled_default() -> bool:
    env = os.environ.get("GEOMECH_COMPILED")
    if env not in (None, "", "0", "1"):
        raise ValueError(f"GEOMECH_COMPILED must be 0 or 1, got {env!r}")
    return _compiled_module is not None and env != "0"


_compiled = {"on": _compiled_default()}


def compiled_kernels() -> bool:
    """Whether batched ``SE2.exp``, ``log``, ``@`` and ``adjoint`` run compiled kernels (``True``) or numpy (``False``).

    The kernels are built by ``pip install`` where a C compiler is available; the environment
    variable ``GEOMECH_COMPILED=0`` (read at import) or :func:`set_compiled_kernels` turns
    them off. Both paths give the same results: ``exp``, ``log`` and ``adjoint`` to the last bit,
    ``@`` to the last bit where the CPU has FMA (as numpy's complex products use it there)
    and within an ulp elsewhere.

    Example:
        >>> isinstance(compiled_kernels(), bool)
        True
    """
    return _compiled["on"]


def set_compiled_kernels(on: bool) -> bool:
    """Use the compiled kernels (``True``) or the numpy path (``False``); returns the old setting.

    Args:
        on: ``True`` or ``False``.

    Raises:
        RuntimeError: ``on`` is ``True`` but the kernels were not built (no C compiler when
            geomech was installed).

    Example:
        >>> old = set_compiled_kernels(False)
        >>> compiled_kernels()
        False
        >>> _ = set_compiled_kernels(old)
    """
    if not isinstance(on, (bool, np.bool_)):
        raise ValueError(f"set_compiled_kernels: argument 'on' must be True or False, got {on!r}")
    if on and _compiled_module is None:
        raise RuntimeError("set_compiled_kernels: geomech's compiled kernels were not built (no C compiler "
                           "when geomech was installed); reinstall with one, e.g. `pip install -e lib`")
    old = _compiled["on"]
    _compiled["on"] = bool(on)
    return old


def _exp_block(xi: np.ndarray, out: np.ndarray) -> None:
    """``SE2.exp`` of the twists ``xi`` (rows ``(vx, vy, w)``) into ``out`` (rows ``(c, s, x, y)``).

    With ``t = tan(w/2)`` and ``d = 1 + t^2`` (the half-angle substitution)::

        cos w = (1 - t)(1 + t)/d,   sin w = 2 t/d,   (1 - cos w)/sin w = t

    each without cancellation (numpy evaluates ``tan`` several times faster than ``sin`` and
    ``cos``). The translation ``sinc(w) (vx, vy) + cosc(w) (-vy, vx)`` (:func:`_sinc_and_cosc`)
    is then ``sinc(w) (vx - t vy, t vx + vy)``, with ``sinc(w) = sin(w)/w`` replaced by its
    Taylor series for ``|w| < _SMALL_ANGLE``.
    """
    vx, vy, w = xi[:, 0], xi[:, 1], xi[:, 2]
    c, s, x, y = out[:, 0], out[:, 1], out[:, 2], out[:, 3]
    t = np.multiply(w, 0.5)
    np.tan(t, out=t)
    d = np.multiply(t, t)
    d += 1.0
    np.subtract(1.0, t, out=c)
    np.multiply(c, np.add(t, 1.0), out=c)
    c /= d
    np.multiply(t, 2.0, out=s)
    s /= d
    sinc = np.divide(s, w, out=d)  # 0/0 where w == 0: replaced below
    small = np.flatnonzero(np.abs(w) < _SMALL_ANGLE)
    if small.size:
        w2 = w[small] * w[small]
        sinc[small] = 1.0 - w2 / 6.0 + w2 * w2 / 120.0
    np.multiply(t, vy, out=x)
    np.subtract(vx, x, out=x)
    x *= sinc
    np.multiply(t, vx, out=y)
    y += vy
    y *= sinc


def _exp_single(vx: float, vy: float, w: float) -> np.ndarray:
    """:func:`_exp_block` for one twist, with Python floats (a single pose costs ~1 us)."""
    t = math.tan(0.5 * w)
    d = t * t + 1.0
    c, s = (1.0 - t) * (t + 1.0) / d, t * 2.0 / d
    if abs(w) < _SMALL_ANGLE:
        w2 = w * w
        sinc = 1.0 - w2 / 6.0 + w2 * w2 / 120.0
    else:
        sinc = s / w
    return np.array([c, s, (vx - t * vy) * sinc, (t * vx + vy) * sinc])


def _log_block(p: np.ndarray, out: np.ndarray) -> None:
    """The twists of the poses ``p`` (rows ``(c, s, x, y)``) into ``out`` (see SE2.log).

    ``theta = atan2(s, c)`` in ``(-pi, pi]``; ``a = (theta/2) cot(theta/2)``, evaluated as
    ``b / tan(b)`` with ``b = theta/2`` (accurate on all of ``[-pi, pi]``; the Taylor series
    of :func:`_half_cot_half` for ``|theta| < _SMALL_ANGLE``); then
    ``(vx, vy) = (a x + b y, -b x + a y)``.
    """
    c, s, x, y = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    theta = out[:, 2]
    np.arctan2(s, c, out=theta)
    theta[theta == -np.pi] = np.pi  # (-pi, pi]
    b = np.multiply(theta, 0.5)
    a = np.tan(b)
    np.divide(b, a, out=a)
    small = np.flatnonzero(np.abs(theta) < _SMALL_ANGLE)
    if small.size:
        ts = theta[small]
        t2 = ts * ts
        a[small] = 1.0 - t2 / 12.0 - t2 * t2 / 720.0
    tmp = np.multiply(b, y)
    np.multiply(a, x, out=out[:, 0])
    out[:, 0] += tmp
    np.multiply(b, x, out=tmp)
    np.multiply(a, y, out=out[:, 1])
    out[:, 1] -= tmp


def _exp_block_compiled(xi: np.ndarray, out: np.ndarray) -> None:
    """:func:`_exp_block` with its last sixteen ufunc passes fused into one compiled pass.

    numpy evaluates ``t = tan(w/2)``; ``_compiled_module.exp_rows`` does the rest, operation for
    operation as :func:`_exp_block` (so the two agree to the bit) and without the GIL, so
    that large batches gain from threads.
    """
    t = np.multiply(xi[:, 2], 0.5)
    np.tan(t, out=t)
    _compiled_module.exp_rows(xi, t, out, _SMALL_ANGLE)


def _log_block_compiled(p: np.ndarray, out: np.ndarray) -> None:
    """:func:`_log_block` with its products and series fused into one compiled pass.

    numpy evaluates ``theta = atan2(s, c)`` (moved into ``(-pi, pi]``) and ``tan(theta/2)``;
    ``_compiled_module.log_rows`` does the rest, operation for operation as :func:`_log_block`.
    """
    theta = out[:, 2]
    np.arctan2(p[:, 1], p[:, 0], out=theta)
    theta[theta == -np.pi] = np.pi  # (-pi, pi]
    a = np.multiply(theta, 0.5)
    np.tan(a, out=a)
    _compiled_module.log_rows(p, a, out, _SMALL_ANGLE)


def _compose_kernel(p1: np.ndarray, p2: np.ndarray, out: np.ndarray) -> None:
    """``out = p1 * p2`` for parameter arrays of one shape ``(..., 4)`` (contiguous last axis).

    With ``(c, s)`` read as the unit complex number ``r = c + i s`` and ``(x, y)`` as
    ``t = x + i y``, the product is ``(r1 r2, t1 + r1 t2)``: two complex products and a sum.
    """
    z1, z2, zo = p1.view(np.complex128), p2.view(np.complex128), out.view(np.complex128)
    r1 = z1[..., 0]
    np.multiply(r1, z2[..., 0], out=zo[..., 0])
    np.multiply(r1, z2[..., 1], out=zo[..., 1])
    zo[..., 1] += z1[..., 1]


def _adjoint_block(p: np.ndarray, out: np.ndarray) -> None:
    """The entries of ``Ad_g`` into the component-major ``out`` of shape ``(3, 3, n)``.

    ``Ad_g = [[c, -s, y], [s, c, -x], [0, 0, 1]]`` for rows ``p = (c, s, x, y)``; the last
    row is filled by the caller. Each entry is one contiguous write.
    """
    pt = p.T
    out[0, 0] = pt[0]
    np.negative(pt[1], out=out[0, 1])
    out[0, 2] = pt[3]
    out[1, 0] = pt[1]
    out[1, 1] = pt[0]
    np.negative(pt[2], out=out[1, 2])


def _unit_stride(p: np.ndarray) -> np.ndarray:
    """``p`` with a contiguous last axis (needed to view ``(c, s, x, y)`` as two complex numbers)."""
    return p if p.strides[-1] == p.itemsize else np.ascontiguousarray(p)


def _contiguous_rows(p: np.ndarray, width: int) -> np.ndarray:
    """``p`` as a C-contiguous ``(n, width)`` array (a view when it already is one)."""
    return np.ascontiguousarray(p).reshape(-1, width)


class SE2:
    r"""An element (or a batch of elements) of SE(2), stored as ``(cos theta, sin theta, x, y)``.

    Instances are immutable. Construct them with :meth:`identity`, :meth:`from_xy_theta`,
    :meth:`from_matrix` or :meth:`exp`; the constructor itself takes the internal
    ``(..., 4)`` array ``(cos, sin, x, y)`` and checks that ``cos^2 + sin^2 = 1``.

    Defining identities (tested in ``tests/test_se2_axioms.py``)::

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

    __slots__ = ("_p",)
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
        p = p.copy()
        p[..., 0] /= norm
        p[..., 1] /= norm
        p.setflags(write=False)
        self._p = p

    @classmethod
    def _wrap(cls, p: np.ndarray) -> "SE2":
        """Wrap an already valid parameter array without re-checking it."""
        out = object.__new__(cls)
        p.setflags(write=False)
        out._p = p
        return out

    # ------------------------------------------------------------------ constructors
    @classmethod
    def identity(cls, batch_shape: tuple = ()) -> "SE2":
        """The unit element ``e`` (paper eq. (8)), optionally repeated over ``batch_shape``."""
        p = np.zeros(tuple(batch_shape) + (4,))
        p[..., 0] = 1.0
        return cls._wrap(p)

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
        if y is None and theta is None:
            xyt = as_array(x, "x", (3,), where="SE2.from_xy_theta")
            x_, y_, t_ = xyt[..., 0], xyt[..., 1], xyt[..., 2]
        elif y is None or theta is None:
            raise TypeError(
                "SE2.from_xy_theta: pass either x, y and theta, or one (..., 3) array as x"
            )
        else:
            x_ = as_array(x, "x", where="SE2.from_xy_theta")
            y_ = as_array(y, "y", where="SE2.from_xy_theta")
            t_ = as_array(theta, "theta", where="SE2.from_xy_theta")
            shape = broadcast_batch(
                {"x": x_.shape, "y": y_.shape, "theta": t_.shape}, where="SE2.from_xy_theta"
            )
            x_, y_, t_ = (np.broadcast_to(a, shape) for a in (x_, y_, t_))
        p = np.empty(x_.shape + (4,))
        p[..., 0] = np.cos(t_)
        p[..., 1] = np.sin(t_)
        p[..., 2] = x_
        p[..., 3] = y_
        return cls._wrap(p)

    @classmethod
    def from_matrix(cls, matrix, atol: float = RIGID_ATOL) -> "SE2":
        """The pose whose homogeneous matrix is ``matrix`` (paper eq. (11)).

        Args:
            matrix: array of shape ``(..., 3, 3)``.
            atol: absolute tolerance on ``R^T R = I``, ``det R = 1`` and the bottom row
                ``(0, 0, 1)``.

        Raises:
            ValueError: if a matrix is not a rigid motion within ``atol``.
        """
        m = as_array(matrix, "matrix", (3, 3), where="SE2.from_matrix")
        rot = m[..., :2, :2]
        rtr = np.swapaxes(rot, -1, -2) @ rot
        ortho_err = np.max(np.abs(rtr - np.eye(2)), axis=(-1, -2)) if m.ndim else 0.0
        det = rot[..., 0, 0] * rot[..., 1, 1] - rot[..., 0, 1] * rot[..., 1, 0]
        bottom_err = np.max(np.abs(m[..., 2, :] - np.array([0.0, 0.0, 1.0])), axis=-1)
        if np.any(ortho_err > atol):
            raise ValueError(
                "SE2.from_matrix: argument 'matrix' is not a rigid motion: its rotation block "
                f"is not orthonormal (max |R^T R - I| = {float(np.max(ortho_err)):.3g}, "
                f"tolerance {atol:g})"
            )
        if np.any(det < 0):
            raise ValueError(
                "SE2.from_matrix: argument 'matrix' is not a rigid motion: its rotation block "
                "has determinant -1 (a reflection)"
            )
        if np.any(bottom_err > atol):
            raise ValueError(
                "SE2.from_matrix: argument 'matrix' is not a rigid motion: its last row must be "
                f"(0, 0, 1), max deviation {float(np.max(bottom_err)):.3g} (tolerance {atol:g})"
            )
        c = 0.5 * (m[..., 0, 0] + m[..., 1, 1])
        s = 0.5 * (m[..., 1, 0] - m[..., 0, 1])
        n = np.hypot(c, s)
        p = np.stack([c / n, s / n, m[..., 0, 2], m[..., 1, 2]], axis=-1)
        return cls._wrap(p)

    @classmethod
    def exp(cls, xi) -> "SE2":
        r"""The exponential map ``exp: se(2) -> SE(2)`` in closed form (paper eqs. (44)-(49)).

        ``SE2.exp(xi)`` is the pose reached at ``t = 1`` along the one-parameter subgroup with
        constant body velocity ``xi``; ``exp(t xi)`` is paper eqs. (45)-(47) with ``t``
        folded into ``xi``. It equals the matrix exponential of ``hat(xi)`` (paper eq. (44)),
        and stays accurate to about 1e-16 relative as ``omega -> 0``, where the closed form
        of eqs. (45)-(46) is 0/0.

        Defining identities::

            SE2.exp(xi).as_matrix() == expm(hat(xi))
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
        if xi.ndim == 1:
            return cls._wrap(_exp_single(*xi.tolist()))
        flat = _contiguous_rows(xi, 3)
        p = np.empty((flat.shape[0], 4))
        if _compiled["on"]:
            _for_blocks(flat.shape[0], lambda sl: _exp_block_compiled(flat[sl], p[sl]))
        else:
            _for_blocks(flat.shape[0], lambda sl: _exp_block(flat[sl], p[sl]), quiet=True, threaded=False)
        return cls._wrap(p.reshape(xi.shape[:-1] + (4,)))

    @classmethod
    def stack(cls, elements, axis: int = 0) -> "SE2":
        """Stack several ``SE2`` (of equal batch shape) along a new batch axis."""
        elements = list(elements)
        if not elements or not all(isinstance(e, SE2) for e in elements):
            raise TypeError("SE2.stack: argument 'elements' must be a non-empty sequence of SE2")
        if axis < 0:
            axis += elements[0]._p.ndim
        return cls._wrap(np.stack([e._p for e in elements], axis=axis))

    # ------------------------------------------------------------------ accessors
    @property
    def batch_shape(self) -> tuple:
        """The batch shape (``()`` for a single pose)."""
        return self._p.shape[:-1]

    @property
    def parameters(self) -> np.ndarray:
        """The read-only ``(..., 4)`` array ``(cos theta, sin theta, x, y)``."""
        return self._p

    def __len__(self) -> int:
        if not self.batch_shape:
            raise TypeError("len() of a single SE2 element (batch shape ())")
        return self.batch_shape[0]

    def __getitem__(self, index) -> "SE2":
        if not self.batch_shape:
            raise IndexError("a single SE2 element (batch shape ()) cannot be indexed")
        if not isinstance(index, tuple):
            index = (index,)
        return SE2._wrap(np.array(self._p[index + (slice(None),)]))

    def __iter__(self):
        for i in range(len(self)):
            yield self[i]

    def translation(self) -> np.ndarray:
        """The position ``(x, y)``, shape ``(..., 2)``."""
        return np.array(self._p[..., 2:4])

    def rotation_angle(self) -> np.ndarray:
        """The angle ``theta`` in ``(-pi, pi]``, shape ``(...)``."""
        theta = np.arctan2(self._p[..., 1], self._p[..., 0])
        return np.where(theta == -np.pi, np.pi, theta)

    def rotation_matrix(self) -> np.ndarray:
        """The rotation block ``R(theta)`` (paper eq. (10)), shape ``(..., 2, 2)``."""
        c, s = self._p[..., 0], self._p[..., 1]
        return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)

    def xy_theta(self) -> np.ndarray:
        """The coordinates ``(x, y, theta)`` with ``theta`` in ``(-pi, pi]``, shape ``(..., 3)``."""
        out = np.empty(self.batch_shape + (3,))
        out[..., :2] = self._p[..., 2:4]
        out[..., 2] = self.rotation_angle()
        return out

    def as_matrix(self) -> np.ndarray:
        """The homogeneous matrix of paper eq. (11), shape ``(..., 3, 3)``."""
        c, s, x, y = (self._p[..., i] for i in range(4))
        m = np.zeros(self.batch_shape + (3, 3))
        m[..., 0, 0] = c
        m[..., 0, 1] = -s
        m[..., 1, 0] = s
        m[..., 1, 1] = c
        m[..., 0, 2] = x
        m[..., 1, 2] = y
        m[..., 2, 2] = 1.0
        return m

    # ------------------------------------------------------------------ group operations
    def __matmul__(self, other):
        """``g @ h`` composes (paper eqs. (12)-(16)); ``g @ points`` acts (paper eq. (19)).

        Args:
            other: an ``SE2`` (batch shapes broadcast), or points of shape ``(..., 2)``
                given in the frame ``g`` maps from.

        Returns:
            ``SE2`` for a composition; an array of shape ``(..., 2)`` for points.
        """
        if isinstance(other, SE2):
            p1, p2 = self._p, other._p
            if p1.ndim == 1 and p2.ndim == 1:
                c1, s1, x1, y1 = p1.tolist()
                c2, s2, x2, y2 = p2.tolist()
                return SE2._wrap(np.array([
                    c1 * c2 - s1 * s2, s1 * c2 + c1 * s2,
                    x1 + c1 * x2 - s1 * y2, y1 + s1 * x2 + c1 * y2,
                ]))
            if p1.shape == p2.shape:
                f1, f2 = _contiguous_rows(p1, 4), _contiguous_rows(p2, 4)
                out = np.empty(f1.shape)
                kernel = _compiled_module.compose if _compiled["on"] else _compose_kernel
                _for_blocks(f1.shape[0], lambda sl: kernel(f1[sl], f2[sl], out[sl]))
                return SE2._wrap(out.reshape(p1.shape))
            batch = broadcast_batch({"g": self.batch_shape, "h": other.batch_shape}, where="SE2 @ SE2")
            out = np.empty(batch + (4,))
            _compose_kernel(np.broadcast_to(_unit_stride(p1), out.shape),
                            np.broadcast_to(_unit_stride(p2), out.shape), out)
            return SE2._wrap(out)
        if isinstance(other, (np.ndarray, list, tuple)):
            return self.act(other)
        return NotImplemented

    def __rmatmul__(self, other):
        raise TypeError(
            "an array cannot act on an SE2 from the left; write g @ points (points of shape (..., 2))"
        )

    def act(self, points) -> np.ndarray:
        """Map points from the frame of ``g`` to the frame ``g`` is expressed in (paper eq. (19)).

        Args:
            points: shape ``(..., 2)``; their batch broadcasts against ``g``'s.

        Returns:
            array of shape ``broadcast(batch, points.shape[:-1]) + (2,)``.
        """
        pts = as_array(points, "points", (2,), where="SE2.act")
        broadcast_batch({"g": self.batch_shape, "points": pts.shape[:-1]}, where="SE2.act")
        c, s, x, y = (self._p[..., i] for i in range(4))
        px, py = pts[..., 0], pts[..., 1]
        return np.stack([c * px - s * py + x, s * px + c * py + y], axis=-1)

    def inverse(self) -> "SE2":
        """The inverse ``g^-1`` (paper eq. (20)), so that ``g @ g.inverse()`` is the identity."""
        c, s, x, y = (self._p[..., i] for i in range(4))
        return SE2._wrap(np.stack([c, -s, -c * x - s * y, s * x - c * y], axis=-1))

    def log(self) -> np.ndarray:
        """The logarithm ``log: SE(2) -> se(2)``, inverse of :meth:`exp`.

        Returns the twist ``xi = (v_x, v_y, omega)`` with ``omega`` in ``(-pi, pi]`` such that
        ``SE2.exp(xi) == g``. At ``omega = pi`` the returned twist is one of two
        (``omega = -pi`` reaches the same pose); ``(-pi, pi]`` picks ``+pi``.

        Returns:
            array of shape ``(..., 3)``.
        """
        flat = _contiguous_rows(self._p, 4)
        out = np.empty((flat.shape[0], 3))
        if _compiled["on"]:
            _for_blocks(flat.shape[0], lambda sl: _log_block_compiled(flat[sl], out[sl]))
        else:
            _for_blocks(flat.shape[0], lambda sl: _log_block(flat[sl], out[sl]), quiet=True, threaded=False)
        return out.reshape(self.batch_shape + (3,))

    def adjoint(self) -> np.ndarray:
        r"""The adjoint matrix ``Ad_g`` (paper eq. (94)), shape ``(..., 3, 3)``.

        ``Ad_g`` maps a body velocity to the spatial velocity of the same motion,
        ``xi_s = Ad_g xi_b`` (paper eqs. (87), (92)-(95)); in matrix form
        ``hat(Ad_g xi) = g hat(xi) g^-1``. It factors as ``TgRginv(g) @ TeLg(g)``
        (paper eq. (87)).

        Defining identities::

            g @ SE2.exp(xi) == SE2.exp(g.adjoint() @ xi) @ g
            (g @ h).adjoint() == g.adjoint() @ h.adjoint()

        For a batch, the compiled kernel (:func:`compiled_kernels`) writes a C-contiguous
        array. The numpy path stores the matrices component by component (each of the nine
        entries contiguous over the batch, which is fastest to write with ufuncs) and returns
        a ``(..., 3, 3)`` view that is not C-contiguous; ``np.ascontiguousarray`` makes one
        that is. The values are the same.
        """
        flat = _contiguous_rows(self._p, 4)
        if _compiled["on"]:
            m = np.empty((flat.shape[0], 3, 3))
            _for_blocks(flat.shape[0], lambda sl: _compiled_module.adjoint_rows(flat[sl], m[sl]))
            return m.reshape(self.batch_shape + (3, 3))
        m = np.empty((3, 3, flat.shape[0]))
        _for_blocks(flat.shape[0], lambda sl: _adjoint_block(flat[sl], m[:, :, sl]))
        m[2, :2] = 0.0
        m[2, 2] = 1.0
        m = m.reshape((3, 3) + self.batch_shape)
        return np.moveaxis(m, (0, 1), (-2, -1))

    # ------------------------------------------------------------------ comparison & display
    def allclose(self, other: "SE2", rtol: float = 1e-10, atol: float = 1e-10) -> bool:
        """Whether two poses (or batches) agree elementwise in their homogeneous matrices."""
        if not isinstance(other, SE2):
            raise TypeError("SE2.allclose: argument 'other' must be an SE2")
        return bool(np.allclose(self.as_matrix(), other.as_matrix(), rtol=rtol, atol=atol))

    def __repr__(self) -> str:
        if not self.batch_shape:
            x, y, t = self.xy_theta()
            return f"SE2(x={x:.6g}, y={y:.6g}, theta={t:.6g})"
        return f"SE2(batch_shape={self.batch_shape})"

    def __eq__(self, other):  # exact equality of floats is rarely what a user means
        raise TypeError("SE2 elements are compared with g.allclose(h), not with ==")

    __hash__ = None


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
    m = np.zeros(xi.shape[:-1] + (3, 3))
    m[..., 0, 1] = -xi[..., 2]
    m[..., 1, 0] = xi[..., 2]
    m[..., 0, 2] = xi[..., 0]
    m[..., 1, 2] = xi[..., 1]
    return m


def vee(matrix, atol: float = RIGID_ATOL) -> np.ndarray:
    """The twist of an se(2) matrix, inverse of :func:`hat`.

    Args:
        matrix: shape ``(..., 3, 3)`` of the form of paper eq. (A6).
        atol: tolerance on the structure (skew 2x2 block with zero diagonal, zero last row).

    Returns:
        shape ``(..., 3)``.

    Raises:
        ValueError: if ``matrix`` is not an element of se(2) within ``atol``.
    """
    m = as_array(matrix, "matrix", (3, 3), where="vee")
    err = np.max(
        np.abs(
            np.stack(
                [m[..., 0, 0], m[..., 1, 1], m[..., 0, 1] + m[..., 1, 0],
                 m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]], axis=-1
            )
        ),
        initial=0.0,
    )
    if err > atol:
        raise ValueError(
            "vee: argument 'matrix' is not in se(2): expected [[0, -w, vx], [w, 0, vy], [0, 0, 0]], "
            f"max structural deviation {err:.3g} (tolerance {atol:g})"
        )
    return np.stack([m[..., 0, 2], m[..., 1, 2], 0.5 * (m[..., 1, 0] - m[..., 0, 1])], axis=-1)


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
    m = np.zeros(xi.shape[:-1] + (3, 3))
    m[..., 0, 1] = -xi[..., 2]
    m[..., 1, 0] = xi[..., 2]
    m[..., 0, 2] = xi[..., 1]
    m[..., 1, 2] = -xi[..., 0]
    return m


def bracket(xi, eta) -> np.ndarray:
    """The Lie bracket of se(2): ``vee(hat(xi) @ hat(eta) - hat(eta) @ hat(xi))``.

    In components, with ``xi = (u1, v1, w1)`` and ``eta = (u2, v2, w2)``::

        bracket(xi, eta) = (w2 v1 - w1 v2,  w1 u2 - w2 u1,  0)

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
    u1, v1, w1 = xi[..., 0], xi[..., 1], xi[..., 2]
    u2, v2, w2 = eta[..., 0], eta[..., 1], eta[..., 2]
    out = np.empty(batch + (3,))
    np.subtract(w2 * v1, w1 * v2, out=out[..., 0])
    np.subtract(w1 * u2, w2 * u1, out=out[..., 1])
    out[..., 2] = 0.0
    return out


def _check_se2(g, name: str, where: str) -> SE2:
    if not isinstance(g, SE2):
        raise TypeError(f"{where}: argument {name!r} must be an SE2, got {type(g).__name__}")
    return g

