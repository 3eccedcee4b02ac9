"""Input validation shared by the whole library.

Every public function converts its array arguments through :func:`as_array`, so that bad
input fails early with a message that names the argument and what was expected, instead of
propagating a silent NaN or a bare numpy broadcasting error.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["as_array", "broadcast_batch", "check_finite", "require_instance", "require_se2"]


def _describe_trailing(trailing: tuple) -> str:
    return "(..., " + ", ".join(str(t) for t in trailing) + ")" if trailing else "(...)"


def as_array(value, name: str, trailing: tuple = (), *, where: str = "") -> np.ndarray:
    """Convert ``value`` to a finite float64 array whose last dimensions are ``trailing``.

    Args:
        value: anything ``numpy.asarray`` accepts (a number, a list, an array).
        name: the argument's name, used in error messages.
        trailing: the required trailing shape, e.g. ``(3,)`` for a twist, ``(3, 3)`` for a
            homogeneous matrix; ``()`` accepts any shape (scalars and batches of scalars).
        where: the calling function, used in error messages.

    Returns:
        A float64 array of shape ``batch + trailing``.

    Raises:
        TypeError: if ``value`` is not numeric (strings, objects, complex numbers).
        ValueError: if the trailing shape is wrong or a value is NaN or infinite.
    """
    if type(value) is np.ndarray and value.dtype is _FLOAT64:
        arr = value  # the common case: nothing to convert
    else:
        prefix = f"{where}: " if where else ""
        if isinstance(value, (str, bytes)):
            raise TypeError(f"{prefix}argument {name!r} must be numeric, got {type(value).__name__}")
        try:
            arr = np.asarray(value)
        except Exception as exc:  # ragged lists and the like
            raise TypeError(f"{prefix}argument {name!r} could not be converted to an array: {exc}") from exc
        # kinds f, i, u, b: floating, integer and bool dtypes (np.issubdtype of np.floating,
        # np.integer, np.bool_); m: timedelta64, which numpy counts as an integer type.
        if arr.dtype.kind not in "fiubm":
            raise TypeError(
                f"{prefix}argument {name!r} must be a real numeric array, got dtype {arr.dtype}"
            )
        arr = arr.astype(np.float64, copy=False)
    k = len(trailing)
    if k and (arr.ndim < k or arr.shape[arr.ndim - k:] != tuple(trailing)):
        prefix = f"{where}: " if where else ""
        raise ValueError(
            f"{prefix}argument {name!r} must have shape {_describe_trailing(trailing)}, "
            f"got shape {arr.shape}"
        )
    check_finite(arr, name, where=where)
    return arr


_FLOAT64 = np.dtype(np.float64)


def check_finite(arr: np.ndarray, name: str, *, where: str = "") -> None:
    """Raise ``ValueError`` if ``arr`` holds a NaN or an infinity."""
    if arr.size <= 8 and arr.dtype is _FLOAT64:
        # for a few floats, Python's checks are several times cheaper than a ufunc call
        finite = all(map(math.isfinite, arr.ravel().tolist()))
    else:
        finite = bool(np.isfinite(arr).all())
    if not finite:
        prefix = f"{where}: " if where else ""
        bad = int(np.size(arr) - np.count_nonzero(np.isfinite(arr)))
        raise ValueError(
            f"{prefix}argument {name!r} contains {bad} non-finite value(s) (NaN or inf); "
            "expected finite real numbers"
        )


def broadcast_batch(shapes: dict, *, where: str = "") -> tuple:
    """Broadcast the batch shapes of several arguments, naming them on failure.

    Args:
        shapes: mapping from argument name to its batch shape.
        where: the calling function, used in error messages.

    Returns:
        The broadcast batch shape.
    """
    values = [tuple(s) for s in shapes.values()]
    if all(s == values[0] for s in values):
        return values[0]  # the common case, without np.broadcast_shapes' overhead
    try:
        return np.broadcast_shapes(*values)
    except ValueError:
        prefix = f"{where}: " if where else ""
        desc = ", ".join(f"{n!r} has batch shape {tuple(s)}" for n, s in shapes.items())
        raise ValueError(f"{prefix}batch shapes do not broadcast: {desc}") from None


def is_real_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def require_instance(value, cls, name: str, *, where: str = ""):
    """Return ``value`` if it is an instance of ``cls``; otherwise raise ``TypeError`` naming it.

    Example:
        >>> require_instance(1.5, float, "x", where="f")
        1.5
    """
    if not isinstance(value, cls):
        prefix = f"{where}: " if where else ""
        raise TypeError(f"{prefix}argument {name!r} must be a {cls.__name__}, got {type(value).__name__}")
    return value


def require_se2(value, name: str, *, where: str = ""):
    """Return ``value`` if it is an :class:`geomech.SE2`; otherwise raise ``TypeError`` naming it."""
    from geomech.se2 import SE2  # se2 imports this module

    return require_instance(value, SE2, name, where=where)
