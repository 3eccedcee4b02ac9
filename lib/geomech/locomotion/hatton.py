r"""Converting the snake's conventions to those of Hatton and Choset (``sysplotter``).

This book follows the paper: links are numbered from the **front**, joint ``j`` is the angle
of link ``j`` relative to link ``j + 1``, and the local connection is written
``xi = +A(alpha) alpha_dot`` (paper eq. (119)). Hatton & Choset number the links from the
**rear** to the front, measure joint ``j`` as the angle of link ``j + 1`` relative to link
``j``, and write ``xi = -A alpha_dot``. Both measure "front link relative to rear link", so
joint angles map by a reversal of their order, and the connection by a reversal of its
columns and a change of sign.

The converters are exported at top level (``geomech.shape_to_hatton``, ``shape_from_hatton``,
``connection_to_hatton``, ``connection_from_hatton``, ``link_index_to_hatton``), and
:meth:`KinematicSnake.connection(alpha, convention="hatton")
<geomech.locomotion.snake.KinematicSnake.connection>` (and ``body_velocity``) applies them
inside, so that a shape is never evaluated in the other convention by mistake.

Example:
    >>> import numpy as np
    >>> shape_to_hatton([0.3, -0.2])
    array([-0.2,  0.3])
"""

from __future__ import annotations

import numpy as np

from geomech.validation import as_array

__all__ = [
    "link_index_to_hatton", "shape_to_hatton", "shape_from_hatton", "connection_to_hatton",
    "connection_from_hatton",
]


def link_index_to_hatton(i, n_links: int):
    """Link ``i`` (1-based, front to rear) is link ``n_links + 1 - i`` when numbered rear to front.

    Args:
        i: link numbers in ``1..n_links`` (an integer or an integer array).
        n_links: the number of links ``N >= 3``.

    Example:
        >>> link_index_to_hatton([1, 3], 3)
        array([3, 1])
    """
    where = "link_index_to_hatton"
    if isinstance(n_links, bool) or not isinstance(n_links, (int, np.integer)) or n_links < 3:
        raise ValueError(f"{where}: argument 'n_links' must be an integer >= 3, got {n_links!r}")
    links = np.asarray(i)
    if links.dtype.kind not in "iu" or np.any(links < 1) or np.any(links > n_links):
        raise ValueError(f"{where}: argument 'i' must hold link numbers in 1..{n_links}, got {i!r}")
    return n_links + 1 - links


def shape_to_hatton(alpha) -> np.ndarray:
    r"""Joint angles in the rear-to-front convention of Hatton & Choset (``sysplotter``).

    With links numbered rear to front, joint ``j`` joins links ``j`` and ``j + 1`` and its
    angle is that of link ``j + 1`` relative to link ``j``; that is joint ``N - j`` here,
    with the same sign (both measure the front link relative to the rear one)::

        alpha_hatton[j] = alpha[N - j]       (1-based), i.e. the order reversed

    Args:
        alpha: ``(..., N - 1)`` in this library's convention.

    Returns:
        ``(..., N - 1)``.
    """
    a = as_array(alpha, "alpha", where="shape_to_hatton")
    if a.ndim < 1:
        raise ValueError("shape_to_hatton: argument 'alpha' must have shape (..., N - 1)")
    return a[..., ::-1].copy()


def shape_from_hatton(alpha_hatton) -> np.ndarray:
    """Inverse of :func:`shape_to_hatton` (a reversal is its own inverse)."""
    a = as_array(alpha_hatton, "alpha_hatton", where="shape_from_hatton")
    if a.ndim < 1:
        raise ValueError("shape_from_hatton: argument 'alpha_hatton' must have shape (..., N - 1)")
    return a[..., ::-1].copy()


def connection_to_hatton(A) -> np.ndarray:
    r"""A connection in the convention ``xi = -A_h(alpha_h) alpha_dot_h`` (Hatton & Choset).

    The body frame is the same. From ``xi = A alpha_dot`` and ``alpha = reversed(alpha_h)``::

        A_h = -A[..., ::-1]          (columns reversed, sign flipped)

    For a three-link snake with outer links ``2R`` and middle link ``2L`` this gives the
    form of ``sysplotter``'s ``sysf_three_link_kinematic.m`` (with ``a = alpha_h``)::

        A_h = R [[R + L cos a2, R + L cos a1], [0, 0], [sin a2, sin a1]]
              / (R (sin a1 - sin a2) + L sin(a1 - a2))

    which for equal links (``R = L`` = half a link) is the same expression as paper
    eq. (119), read in the other convention (tested in ``tests/test_snake_connection.py``).

    Args:
        A: ``(..., 3, N - 1)`` with ``xi = A @ alpha_dot``.

    Returns:
        ``(..., 3, N - 1)``.
    """
    a = as_array(A, "A", where="connection_to_hatton")
    if a.ndim < 2 or a.shape[-2] != 3:
        raise ValueError(f"connection_to_hatton: argument 'A' must have shape (..., 3, N - 1), got {a.shape}")
    return -a[..., ::-1].copy()


def connection_from_hatton(A_hatton) -> np.ndarray:
    """Inverse of :func:`connection_to_hatton`: ``A = -A_h[..., ::-1]``."""
    a = as_array(A_hatton, "A_hatton", where="connection_from_hatton")
    if a.ndim < 2 or a.shape[-2] != 3:
        raise ValueError(f"connection_from_hatton: argument 'A_hatton' must have shape (..., 3, N - 1), got {a.shape}")
    return -a[..., ::-1].copy()
