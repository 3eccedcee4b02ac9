"""The one validation module, geomech.validation: each helper accepts what it should and refuses the rest.

The entry points that use these helpers are tried with bad input in ``test_bad_input.py``;
here each helper is checked on its own, including the borderline values (the smallest
meaningful step, Python ints beyond int64, ``Fraction``).
"""

from __future__ import annotations

import doctest
from fractions import Fraction

import numpy as np
import pytest

from geomech import SE2, validation
from geomech.validation import (
    MIN_RELATIVE_STEP,
    as_array,
    broadcast_batch,
    callback_result,
    is_real_number,
    positive_integer,
    positive_number,
    real_number,
    require_callable,
    require_instance,
    require_gait,
    require_se2,
    require_snake,
    step_size,
    tolerance,
)


def test_doctests():
    failures, _ = doctest.testmod(validation, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0


# ------------------------------------------------------------------------- arrays
def test_as_array_returns_float64_of_the_batch_and_trailing_shape():
    out = as_array(np.arange(6, dtype=np.int32).reshape(2, 3), "xi", (3,))
    assert out.dtype == np.float64 and out.shape == (2, 3)
    same = np.zeros((4, 3))
    assert as_array(same, "xi", (3,)) is same   # float64 arrays are not copied


@pytest.mark.parametrize(
    "value, expected",
    [
        ([Fraction(1, 3), 2, True], [1 / 3, 2.0, 1.0]),
        (10**20, 1e20),
        ([10**20, -(10**30)], [1e20, -1e30]),
        (np.float32(0.5), 0.5),
        (np.array([Fraction(1, 2)], dtype=object), [0.5]),
    ],
)
def test_as_array_accepts_every_real_number(value, expected):
    np.testing.assert_array_equal(as_array(value, "x"), expected)


@pytest.mark.parametrize(
    "value, exc, message",
    [
        ([1j, 0.0], TypeError, r"f: argument 'x' must be a real numeric array, got dtype complex128"),
        ([Fraction(1, 2), 1j], TypeError, r"got an element of type complex"),
        (np.array(["1.0"]), TypeError, r"must be a real numeric array, got dtype <U3"),
        (b"12", TypeError, r"must be numeric, got bytes"),
        (np.array([1, 2], dtype="timedelta64[s]"), TypeError, r"got dtype timedelta64"),
        ([10**400], ValueError, r"holds a number too large for a float"),
        ([0.0, np.nan, np.inf], ValueError, r"contains 2 non-finite value\(s\)"),
        (np.full(100, np.nan), ValueError, r"contains 100 non-finite"),
    ],
)
def test_as_array_refuses_what_is_not_finite_and_real(value, exc, message):
    with pytest.raises(exc, match=message):
        as_array(value, "x", where="f")


def test_as_array_checks_the_trailing_shape():
    with pytest.raises(ValueError, match=r"argument 'm' must have shape \(\.\.\., 3, 3\), got shape \(3,\)"):
        as_array([1.0, 2.0, 3.0], "m", (3, 3))
    assert as_array(np.zeros((5, 3, 3)), "m", (3, 3)).shape == (5, 3, 3)


def test_broadcast_batch_names_every_argument():
    assert broadcast_batch({"g": (2, 1), "xi": (3,)}) == (2, 3)
    with pytest.raises(ValueError, match=r"f: batch shapes do not broadcast: 'g' has batch shape \(2,\), 'xi' has batch shape \(3,\)"):
        broadcast_batch({"g": (2,), "xi": (3,)}, where="f")


# ------------------------------------------------------------------ instances
def test_require_instance_and_require_se2():
    g = SE2.identity()
    assert require_se2(g, "g") is g
    with pytest.raises(TypeError, match=r"f: argument 'g' must be an SE2, got ndarray"):
        require_se2(np.eye(3), "g", where="f")
    with pytest.raises(TypeError, match=r"argument 'x' must be an int, got str"):
        require_instance("1", int, "x")
    with pytest.raises(TypeError, match=r"argument 'x' must be a float, got str"):
        require_instance("1", float, "x")


# ------------------------------------------------------------------ locomotion models
def test_require_snake():
    import geomech

    paper, four = geomech.KinematicSnake.paper(), geomech.KinematicSnake([1.0, 1.0, 1.0, 1.0], wheels=(1, 2, 4))
    assert require_snake(paper, where="f") is paper and require_snake(four, where="f") is four
    assert require_snake(paper, n_joints=2, where="f") is paper
    with pytest.raises(TypeError, match=r"f: argument 'snake' must be a KinematicSnake, got SE2"):
        require_snake(SE2.identity(), where="f")
    with pytest.raises(ValueError, match=r"f: argument 'snake' has 3 joints; this needs a 3-link snake \(2 joints\)"):
        require_snake(four, n_joints=2, where="f")
    two_wheels = geomech.KinematicSnake([1.0, 1.0, 1.0], wheels=(1, 3))
    assert require_snake(two_wheels, connection=False, where="f") is two_wheels
    with pytest.raises(ValueError, match=r"f: argument 'snake' has no local connection \(it needs exactly three wheels\)"):
        require_snake(two_wheels, where="f")


def test_require_gait():
    import geomech

    gait = geomech.paper_gait()
    open_gait = geomech.FunctionGait(lambda t: np.stack([t, t], -1), lambda t: np.ones(t.shape + (2,)), 2)
    assert require_gait(gait, n_shape=2, periodic=True, where="f") is gait
    assert require_gait(open_gait, n_shape=2, where="f") is open_gait
    with pytest.raises(TypeError, match=r"f: argument 'gait' must be a Gait, got list"):
        require_gait([0.1, 0.2], where="f")
    with pytest.raises(ValueError, match=r"f: argument 'gait' must have 3 shape variables, got 2"):
        require_gait(gait, n_shape=3, where="f")
    with pytest.raises(ValueError, match=r"f: argument 'gait' \(.*\) must be periodic"):
        require_gait(open_gait, periodic=True, where="f")


# -------------------------------------------------------------------- real scalars
def test_is_real_number():
    assert all(is_real_number(v) for v in (0, -3, 2.5, Fraction(1, 2), np.float32(1), np.int64(2), 10**400))
    assert not any(is_real_number(v) for v in (True, np.bool_(False), 1j, "1", None, [1.0], np.array([1.0])))


def test_real_number():
    assert real_number(Fraction(1, 4), "x") == 0.25
    assert real_number(10**20, "x") == 1e20
    assert type(real_number(np.int64(3), "x")) is float
    with pytest.raises(TypeError, match=r"f: argument 'x' must be a real number, got complex"):
        real_number(1j, "x", where="f")
    with pytest.raises(TypeError, match=r"got bool"):
        real_number(True, "x")
    with pytest.raises(ValueError, match=r"too large for a float"):
        real_number(10**400, "x")
    with pytest.raises(ValueError, match=r"must be finite, got nan"):
        real_number(float("nan"), "x")


@pytest.mark.parametrize("value", [0, -1.0, float("nan"), float("inf"), "1", None, True, 1j, 10**400])
def test_positive_number_refuses(value):
    with pytest.raises(ValueError, match=r"f: argument 'L' "):
        positive_number(value, "L", where="f")


def test_positive_number_accepts():
    assert positive_number(Fraction(1, 2), "L") == 0.5
    assert positive_number(5e-324, "L") == 5e-324   # a size may be tiny; a step may not


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -1e-12, "0", None, True, 1j])
def test_tolerance_refuses(value):
    with pytest.raises(ValueError, match=r"f: argument 'atol' must be a finite number >= 0, got"):
        tolerance(value, "atol", where="f")


def test_tolerance_accepts_zero_and_fractions():
    assert tolerance(0, "atol") == 0.0
    assert tolerance(Fraction(1, 1000), "rtol") == 0.001


# -------------------------------------------------------------------------- steps
def test_step_size_has_a_floor_relative_to_the_scale_of_the_point():
    assert step_size(1e-6, "step") == 1e-6
    assert step_size(MIN_RELATIVE_STEP, "step") == MIN_RELATIVE_STEP
    with pytest.raises(ValueError, match=r"f: argument 'step' is 1e-300, below the smallest meaningful step"):
        step_size(1e-300, "step", where="f")
    with pytest.raises(ValueError, match=r"below the smallest meaningful step 2.22e-07"):
        step_size(1e-9, "step", scale=np.array([1e6, -3.0]))   # fine at 1, rounding at 1e6
    assert step_size(1e-9, "step", scale=0.5) == 1e-9


def test_the_step_floor_keeps_a_central_difference_meaningful():
    # at the floor the rounding error of a central difference of sin at 1 stays below 1e-3
    h = MIN_RELATIVE_STEP
    x = 1.0
    estimate = (np.sin(x + h) - np.sin(x - h)) / (2 * h)
    assert abs(estimate - np.cos(x)) < 1e-3
    assert x + h / 4000 == x   # well below the floor, x + h is x itself


@pytest.mark.parametrize("value", [0.0, -1e-3, float("nan"), float("inf"), "1e-3", None])
def test_step_size_refuses_what_is_not_a_positive_number(value):
    with pytest.raises(ValueError, match=r"argument 'step' must be a positive number"):
        step_size(value, "step")


# ------------------------------------------------------------------------- counts
def test_positive_integer():
    assert positive_integer(3, "n") == 3
    assert positive_integer(np.int64(2), "n", minimum=2) == 2
    assert positive_integer(0, "digits", minimum=0) == 0
    with pytest.raises(ValueError, match=r"f: argument 'n' must be an integer >= 2, got 1"):
        positive_integer(1, "n", minimum=2, where="f")
    for bad in (2.0, 2.5, "3", None, True, np.bool_(True), float("nan")):
        with pytest.raises(TypeError, match=r"argument 'n' must be an integer, got"):
            positive_integer(bad, "n")


# ---------------------------------------------------------------------- callbacks
def test_require_callable():
    assert require_callable(len, "f") is len
    with pytest.raises(TypeError, match=r"f: argument 'xi_fun' must be callable, got float"):
        require_callable(1.0, "xi_fun", where="f")


@pytest.mark.parametrize(
    "returned, exc, message",
    [
        (np.array([1.0, 1j]), TypeError, r"g: the value returned by callback 'f' must be a real numeric array, got dtype complex128"),
        (np.array([1.0, np.nan, 0.0]), ValueError, r"g: the value returned by callback 'f' contains 1 non-finite"),
        ([1.0, 2.0], ValueError, r"the value returned by callback 'f' must have shape \(\.\.\., 3\), got shape \(2,\)"),
        (None, TypeError, r"the value returned by callback 'f' must be a real numeric array"),
    ],
)
def test_callback_result_names_the_callback(returned, exc, message):
    with pytest.raises(exc, match=message):
        callback_result(returned, "f", (3,), where="g")


def test_callback_result_gives_no_complex_warning(recwarn):
    with pytest.raises(TypeError):
        callback_result(np.array([1.0 + 0j]), "f")
    assert not [w for w in recwarn if "complex" in str(w.message).lower()]
    np.testing.assert_array_equal(callback_result([Fraction(1, 2), 1, 2], "f", (3,)), [0.5, 1.0, 2.0])
