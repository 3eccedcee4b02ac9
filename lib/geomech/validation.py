"""Argument checks shared by the whole library: every argument checked once, in the user's words.

Each public function of ``geomech`` passes its arguments through these helpers, so bad
input fails at once with an exception that names the argument the user passed (and the
function called) and says what was expected, instead of a silent NaN, a ``ComplexWarning``
or a numpy broadcasting error from deep inside. One helper per kind of input:

* arrays (poses' parameters, twists, points): :func:`as_array`, :func:`check_finite`,
  :func:`broadcast_batch`;
* group elements: :func:`require_se2`, :func:`require_instance`;
* locomotion models: :func:`require_snake`, :func:`require_gait`;
* real scalars: :func:`real_number`, :func:`positive_number`, :func:`tolerance` (``atol``,
  ``rtol``), :func:`step_size` (finite-difference and integration steps);
* counts: :func:`positive_integer`;
* user callbacks: :func:`require_callable`, :func:`callback_result`;
* results: :func:`no_overflow` (an overflow raises, never a silent inf or NaN).

Real input means any ``numbers.Real`` except ``bool`` (Python ``int`` of any size that fits a
float, ``fractions.Fraction``, numpy scalars) and arrays of them; complex input is refused,
never truncated to its real part.

Example:
    >>> as_array([1, 2, 3], "xi", (3,), where="f")
    array([1., 2., 3.])
    >>> tolerance(float("nan"), "atol", where="f")
    Traceback (most recent call last):
        ...
    ValueError: f: argument 'atol' must be a finite number >= 0, got nan
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "as_array", "broadcast_batch", "check_finite", "is_real_number", "require_instance", "require_se2",
    "require_snake", "require_gait", "real_number", "positive_number", "tolerance", "step_size",
    "MIN_RELATIVE_STEP", "positive_integer", "require_callable", "callback_result", "no_overflow",
]

_FLOAT64 = np.dtype(np.float64)

#: The smallest step :func:`step_size` accepts, relative to ``max(1, |scale|)``: about
#: ``1000 eps``. Below it a difference quotient is dominated by rounding (its relative error
#: ``~ eps / step`` exceeds 1e-3) and ``x + step`` may even equal ``x``.
MIN_RELATIVE_STEP = 1000 * float(np.finfo(float).eps)


def _prefix(where: str) -> str:
    return f"{where}: " if where else ""


def _describe_trailing(trailing: tuple) -> str:
    return "(..., " + ", ".join(str(t) for t in trailing) + ")" if trailing else "(...)"


def is_real_number(value) -> bool:
    """Whether ``value`` is one real number: a ``numbers.Real`` that is not a ``bool``.

    Example:
        >>> from fractions import Fraction
        >>> [is_real_number(v) for v in (2, 0.5, Fraction(1, 2), True, 1j, "1")]
        [True, True, True, False, False, False]
    """
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def _object_to_float(arr: np.ndarray, label: str, prefix: str) -> np.ndarray:
    """Convert an object array of real numbers (big ``int``, ``Fraction``) to float64."""
    flat = arr.ravel().tolist()
    if not all(is_real_number(v) or isinstance(v, (bool, np.bool_)) for v in flat):
        bad = next(v for v in flat if not (is_real_number(v) or isinstance(v, (bool, np.bool_))))
        raise TypeError(f"{prefix}{label} must be a real numeric array, got an element of type {type(bad).__name__}")
    try:
        return np.array([float(v) for v in flat], dtype=np.float64).reshape(arr.shape)
    except OverflowError:
        raise ValueError(f"{prefix}{label} holds a number too large for a float (|x| > 1.8e308)") from None


def _to_float_array(value, label: str, prefix: str) -> np.ndarray:
    if type(value) is np.ndarray and value.dtype is _FLOAT64:
        return value  # the common case: nothing to convert
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{prefix}{label} must be numeric, got {type(value).__name__}")
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise TypeError(f"{prefix}{label} could not be converted to an array: {exc}") from exc
    if arr.dtype == object:
        return _object_to_float(arr, label, prefix)
    # kinds f, i, u, b: floating, integer and bool dtypes; complex (c), strings, dates refused
    if arr.dtype.kind not in "fiub":
        raise TypeError(f"{prefix}{label} must be a real numeric array, got dtype {arr.dtype}")
    return arr.astype(np.float64, copy=False)


def _check_array(value, label: str, trailing: tuple, where: str) -> np.ndarray:
    prefix = _prefix(where)
    arr = _to_float_array(value, label, prefix)
    k = len(trailing)
    if k and (arr.ndim < k or arr.shape[arr.ndim - k:] != tuple(trailing)):
        raise ValueError(f"{prefix}{label} must have shape {_describe_trailing(trailing)}, got shape {arr.shape}")
    if not _all_finite(arr):
        bad = int(np.size(arr) - np.count_nonzero(np.isfinite(arr)))
        raise ValueError(f"{prefix}{label} contains {bad} non-finite value(s) (NaN or inf); expected finite real numbers")
    return arr


def as_array(value, name: str, trailing: tuple = (), *, where: str = "") -> np.ndarray:
    """Convert ``value`` to a finite float64 array whose last dimensions are ``trailing``.

    Args:
        value: a real number, a (nested) list of them, or a real array.
        name: the argument's name, used in error messages.
        trailing: the required trailing shape, e.g. ``(3,)`` for a twist, ``(3, 3)`` for a
            homogeneous matrix; ``()`` accepts any shape (scalars and batches of scalars).
        where: the calling function, used in error messages.

    Returns:
        A float64 array of shape ``batch + trailing``.

    Raises:
        TypeError: if ``value`` is not real numeric (strings, objects, complex numbers).
        ValueError: if the trailing shape is wrong, a value is NaN or infinite, or a Python
            ``int`` is too large for a float.

    Example:
        >>> as_array(10**20, "x")
        array(1.e+20)
        >>> as_array([1j, 2], "xi", where="f")
        Traceback (most recent call last):
            ...
        TypeError: f: argument 'xi' must be a real numeric array, got dtype complex128
    """
    return _check_array(value, f"argument {name!r}", tuple(trailing), where)


def _all_finite(arr: np.ndarray) -> bool:
    if arr.size <= 8 and arr.dtype is _FLOAT64:
        # for a few floats, Python's checks are several times cheaper than a ufunc call
        return all(map(math.isfinite, arr.ravel().tolist()))
    return bool(np.isfinite(arr).all())


def check_finite(arr: np.ndarray, name: str, *, where: str = "") -> None:
    """Raise ``ValueError`` naming ``name`` if the float array ``arr`` holds a NaN or an infinity."""
    if not _all_finite(arr):
        bad = int(np.size(arr) - np.count_nonzero(np.isfinite(arr)))
        raise ValueError(
            f"{_prefix(where)}argument {name!r} contains {bad} non-finite value(s) (NaN or inf); "
            "expected finite real numbers"
        )


def broadcast_batch(shapes: dict, *, where: str = "") -> tuple:
    """Broadcast the batch shapes of several arguments, naming them on failure.

    Args:
        shapes: mapping from argument name to its batch shape.
        where: the calling function, used in error messages.

    Returns:
        The broadcast batch shape.

    Example:
        >>> broadcast_batch({"g": (4,), "xi": ()})
        (4,)
    """
    values = [tuple(s) for s in shapes.values()]
    if all(s == values[0] for s in values):
        return values[0]  # the common case, without np.broadcast_shapes' overhead
    try:
        return np.broadcast_shapes(*values)
    except ValueError:
        desc = ", ".join(f"{n!r} has batch shape {tuple(s)}" for n, s in shapes.items())
        raise ValueError(f"{_prefix(where)}batch shapes do not broadcast: {desc}") from None


def require_instance(value, cls, name: str, *, where: str = ""):
    """Return ``value`` if it is an instance of ``cls``; otherwise raise ``TypeError`` naming it.

    Example:
        >>> require_instance(1.5, float, "x", where="f")
        1.5
    """
    if not isinstance(value, cls):
        article = "an" if cls.__name__ == "SE2" or cls.__name__[0].lower() in "aeiou" else "a"
        raise TypeError(f"{_prefix(where)}argument {name!r} must be {article} {cls.__name__}, got {type(value).__name__}")
    return value


def require_se2(value, name: str, *, single: bool = False, where: str = ""):
    """Return ``value`` if it is an :class:`geomech.se2.SE2` (``TypeError`` naming it if not), and if
    ``single``, one pose (batch shape ``()``; ``ValueError`` if not)."""
    from geomech.se2 import SE2  # se2 imports this module

    require_instance(value, SE2, name, where=where)
    if single and value.batch_shape != ():
        raise ValueError(f"{_prefix(where)}argument {name!r} must be a single SE2 (batch shape ()), "
                         f"got batch shape {value.batch_shape}")
    return value


def require_snake(value, name: str = "snake", *, n_joints: int | None = None, connection: bool = True,
                  where: str = ""):
    """Return ``value`` if it is a :class:`~geomech.locomotion.snake.KinematicSnake` with ``n_joints``
    joints (``None``: any) and, if ``connection``, a local connection (exactly three wheels)."""
    from geomech.locomotion.snake import KinematicSnake  # the snake imports this module

    require_instance(value, KinematicSnake, name, where=where)
    if n_joints is not None and value.n_joints != n_joints:
        raise ValueError(f"{_prefix(where)}argument '{name}' has {value.n_joints} joints; this needs a "
                         f"{n_joints + 1}-link snake ({n_joints} joints)")
    if connection and not value.has_connection:
        raise ValueError(f"{_prefix(where)}argument '{name}' has no local connection (it needs exactly three wheels)")
    return value


def require_gait(value, name: str = "gait", *, n_shape: int | None = None, periodic: bool = False,
                 where: str = ""):
    """Return ``value`` if it is a :class:`~geomech.locomotion.gaits.Gait` with ``n_shape`` shape
    variables (``None``: any) and, if ``periodic``, a period (a closed loop in shape space)."""
    from geomech.locomotion.gaits import Gait  # the gaits import this module

    require_instance(value, Gait, name, where=where)
    if n_shape is not None and value.n_shape != n_shape:
        raise ValueError(f"{_prefix(where)}argument '{name}' must have {n_shape} shape variables, got {value.n_shape}")
    if periodic and value.period is None:
        raise ValueError(f"{_prefix(where)}argument '{name}' ({value.name}) must be periodic (a closed loop in shape space)")
    return value


def _float_or_nan(value) -> float:
    """``float(value)`` for a real number (``inf`` if it overflows), NaN for anything else."""
    if not is_real_number(value):
        return math.nan
    try:
        return float(value)
    except OverflowError:
        return math.inf


def real_number(value, name: str, *, where: str = "") -> float:
    """One finite real number (``int`` of any size a float holds, ``Fraction``, numpy scalar) as a float.

    Raises:
        TypeError: if ``value`` is not a real number (``bool``, complex, string, array).
        ValueError: if it is NaN, infinite or too large for a float.

    Example:
        >>> from fractions import Fraction
        >>> real_number(Fraction(1, 2), "length")
        0.5
    """
    prefix = _prefix(where)
    if not is_real_number(value):
        raise TypeError(f"{prefix}argument {name!r} must be a real number, got {type(value).__name__} {value!r}")
    try:
        x = float(value)
    except OverflowError:
        raise ValueError(f"{prefix}argument {name!r} is too large for a float (|x| > 1.8e308)") from None
    if not math.isfinite(x):
        raise ValueError(f"{prefix}argument {name!r} must be finite, got {x!r}")
    return x


def positive_number(value, name: str, *, where: str = "") -> float:
    """A finite real number ``> 0`` (a length, a radius, a period) as a float.

    Example:
        >>> positive_number(0, "radius", where="f")
        Traceback (most recent call last):
            ...
        ValueError: f: argument 'radius' must be a positive number (finite, > 0), got 0
    """
    x = _float_or_nan(value)
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"{_prefix(where)}argument {name!r} must be a positive number (finite, > 0), got {value!r:.40}")
    return x


def tolerance(value, name: str, *, where: str = "") -> float:
    """A tolerance (``atol``, ``rtol``): a finite real number ``>= 0``, as a float."""
    x = _float_or_nan(value)
    if not (math.isfinite(x) and x >= 0):
        raise ValueError(f"{_prefix(where)}argument {name!r} must be a finite number >= 0, got {value!r:.40}")
    return x


def step_size(value, name: str, *, scale=0.0, where: str = "") -> float:
    """A step ``h`` (finite difference, integration): finite, and ``>= MIN_RELATIVE_STEP * max(1, |scale|)``.

    Args:
        value: the step.
        name: the argument's name.
        scale: the size of the point the step is taken from (a number or an array; its
            largest absolute value counts): ``x + h`` must differ from ``x`` by much more
            than rounding.
        where: the calling function.

    Example:
        >>> step_size(1e-300, "step", where="f")
        Traceback (most recent call last):
            ...
        ValueError: f: argument 'step' is 1e-300, below the smallest meaningful step 2.22e-13 (1000 eps x max(1, |x|) = 1)
    """
    h = positive_number(value, name, where=where)
    size = float(np.max(np.abs(scale), initial=0.0))
    floor = MIN_RELATIVE_STEP * max(1.0, size)
    if h < floor:
        raise ValueError(
            f"{_prefix(where)}argument {name!r} is {h:.3g}, below the smallest meaningful step "
            f"{floor:.3g} (1000 eps x max(1, |x|) = {max(1.0, size):.3g})"
        )
    return h


def positive_integer(value, name: str, *, minimum: int = 1, where: str = "") -> int:
    """A count (samples, steps, grid points): an integer ``>= minimum`` (not a bool or a float).

    Raises:
        TypeError: if ``value`` is not an integer.
        ValueError: if it is below ``minimum``.

    Example:
        >>> positive_integer(2.0, "n", where="f")
        Traceback (most recent call last):
            ...
        TypeError: f: argument 'n' must be an integer, got float 2.0
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{_prefix(where)}argument {name!r} must be an integer, got {type(value).__name__} {value!r}")
    if value < minimum:
        raise ValueError(f"{_prefix(where)}argument {name!r} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def require_callable(value, name: str, *, where: str = ""):
    """Return ``value`` if it can be called; otherwise raise ``TypeError`` naming it."""
    if not callable(value):
        raise TypeError(f"{_prefix(where)}argument {name!r} must be callable, got {type(value).__name__}")
    return value


def callback_result(value, name: str, trailing: tuple = (), *, where: str = "") -> np.ndarray:
    """Check what the user's callback ``name`` returned, like :func:`as_array`, naming the callback.

    A callback that returns complex values, NaN or infinity, or the wrong shape, is the
    user's error in the user's function: the message names the callback argument.

    Example:
        >>> callback_result(float("nan"), "f", where="g")
        Traceback (most recent call last):
            ...
        ValueError: g: the value returned by callback 'f' contains 1 non-finite value(s) (NaN or inf); expected finite real numbers
    """
    return _check_array(value, f"the value returned by callback {name!r}", tuple(trailing), where)


def no_overflow(where: str):
    """Guard (a decorator, or ``with``): an overflow or ``inf - inf`` inside raises ``OverflowError`` naming ``where``.

    With inputs checked finite, an overflow means that the true result exceeds the float64 range.

    Example:
        >>> with no_overflow("f"):
        ...     np.array([1e308]) * 10
        Traceback (most recent call last):
            ...
        OverflowError: f: the result exceeds the float64 range (|value| > 1.8e308)
    """

    def raise_overflow(kind: str, flag: int):  # np.errstate calls it at the ufunc that met the overflow
        raise OverflowError(f"{where}: the result exceeds the float64 range (|value| > 1.8e308)")
    return np.errstate(over="call", invalid="call", call=raise_overflow)
