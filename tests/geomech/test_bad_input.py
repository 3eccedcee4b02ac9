"""Bad input raises a clear exception naming the argument and what was expected."""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech import SE2

GOOD = SE2.from_xy_theta(1.0, 2.0, 0.3)


@pytest.mark.parametrize(
    "call, exc, pattern",
    [
        (lambda: SE2.exp([1.0, 2.0]), ValueError, r"'xi' must have shape \(\.\.\., 3\), got shape \(2,\)"),
        (lambda: SE2.exp([1.0, np.nan, 0.0]), ValueError, r"'xi' contains 1 non-finite"),
        (lambda: SE2.exp([1.0, np.inf, 0.0]), ValueError, r"non-finite"),
        (lambda: SE2.exp("abc"), TypeError, r"'xi' must be numeric"),
        (lambda: SE2.exp([1 + 1j, 0, 0]), TypeError, r"real numeric"),
        (lambda: SE2.exp([[1.0, 2.0], [3.0]]), TypeError, r"'xi' could not be converted"),
        (lambda: SE2.from_xy_theta(1.0, 2.0), TypeError, r"either x, y and theta"),
        (lambda: SE2.from_xy_theta([1.0, 2.0], [1.0, 2.0, 3.0], 0.0), ValueError, r"batch shapes do not broadcast: 'x' has batch shape \(2,\), 'y' has batch shape \(3,\)"),
        (lambda: SE2.from_xy_theta(0.0, 0.0, np.nan), ValueError, r"'theta' contains"),
        (lambda: SE2.from_matrix(np.eye(2)), ValueError, r"'matrix' must have shape \(\.\.\., 3, 3\)"),
        (lambda: SE2.from_matrix(np.diag([2.0, 1.0, 1.0])), ValueError, r"not a rigid motion: its rotation block is not orthonormal"),
        (lambda: SE2.from_matrix(np.diag([1.0, -1.0, 1.0])), ValueError, r"determinant -1"),
        (lambda: SE2.from_matrix(np.array([[1, 0, 0], [0, 1, 0], [0.1, 0, 1.0]])), ValueError, r"last row must be \(0, 0, 1\)"),
        (lambda: SE2([1.0, 1.0, 0.0, 0.0]), ValueError, r"unit \(cos, sin\) pair"),
        (lambda: GOOD @ np.zeros(3), ValueError, r"'points' must have shape \(\.\.\., 2\)"),
        (lambda: SE2.identity((3,)) @ SE2.identity((4,)), ValueError, r"'g' has batch shape \(3,\), 'h' has batch shape \(4,\)"),
        (lambda: SE2.identity((3,)) @ np.zeros((4, 2)), ValueError, r"'points' has batch shape \(4,\)"),
        (lambda: np.zeros(2) @ GOOD, TypeError, r"cannot act on an SE2 from the left"),
        (lambda: GOOD == GOOD, TypeError, r"allclose"),
        (lambda: geomech.hat(np.zeros((2, 2))), ValueError, r"'xi' must have shape"),
        (lambda: geomech.vee(np.eye(3)), ValueError, r"'matrix' is not in se\(2\)"),
        (lambda: geomech.bracket(np.zeros((2, 3)), np.zeros((3, 3))), ValueError, r"'xi' has batch shape \(2,\), 'eta' has batch shape \(3,\)"),
        (lambda: geomech.TgLh(np.eye(3), GOOD), TypeError, r"TgLh: argument 'g' must be an SE2"),
        (lambda: geomech.TgRh(GOOD, "h"), TypeError, r"TgRh: argument 'h' must be an SE2"),
        (lambda: geomech.body_velocity(GOOD, [1.0, 2.0]), ValueError, r"'g_dot' must have shape"),
        (lambda: geomech.g_dot_from_body(GOOD, [np.nan, 0, 0]), ValueError, r"'xi_b' contains"),
        (lambda: geomech.body_velocity(SE2.identity((2,)), np.zeros((3, 3))), ValueError, r"batch shapes do not broadcast"),
        (lambda: SE2.stack([]), TypeError, r"non-empty sequence of SE2"),
    ],
    ids=lambda v: None,
)
def test_bad_input_is_refused_with_a_clear_message(call, exc, pattern):
    with pytest.raises(exc, match=pattern):
        call()


def test_from_matrix_tolerance_is_adjustable():
    m = SE2.from_xy_theta(0.0, 0.0, 0.4).as_matrix()
    m[0, 0] += 1e-7
    with pytest.raises(ValueError):
        SE2.from_matrix(m)
    g = SE2.from_matrix(m, atol=1e-6)  # accepted, and re-orthonormalised
    c, s = g.parameters[:2]
    assert abs(c * c + s * s - 1.0) < 1e-15
