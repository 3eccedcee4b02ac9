"""Bad and borderline input to ``geomech.se2``, organised by kind of input (issue 12).

Each kind of argument has one list of entry points; a new entry point that takes that kind
of argument gets the whole family of checks by adding itself to the list.
"""

from __future__ import annotations

import copy
import math
import multiprocessing
import pickle
import re
import subprocess
import sys

import numpy as np
import pytest

from geomech import SE2, ad, bracket, hat, vee
from geomech.se2 import interpolate, left_jacobian_inverse, right_jacobian, right_jacobian_inverse

G = SE2.from_xy_theta(1.0, 2.0, 0.3)
M = SE2.from_xy_theta(1.0, 2.0, np.pi).as_matrix()  # exactly orthonormal: passes atol = 0

# ------------------------------------------------------------------ tolerances
# every entry point that takes a tolerance: name -> call with that tolerance
TOLERANCE_ENTRY_POINTS = {
    "SE2.from_matrix(atol)": lambda tol: SE2.from_matrix(M, atol=tol),
    "SE2.allclose(rtol)": lambda tol: G.allclose(G, rtol=tol),
    "SE2.allclose(atol)": lambda tol: G.allclose(G, atol=tol),
    "SE2.isclose(rtol)": lambda tol: G.isclose(G, rtol=tol),
    "SE2.isclose(atol)": lambda tol: G.isclose(G, atol=tol),
    "vee(atol)": lambda tol: vee(hat([1.0, 2.0, 3.0]), atol=tol),
}
BAD_TOLERANCES = [math.nan, math.inf, -math.inf, -1e-9, "1e-9", None, True, 1j]


@pytest.mark.parametrize("entry", TOLERANCE_ENTRY_POINTS)
@pytest.mark.parametrize("bad", BAD_TOLERANCES, ids=repr)
def test_bad_tolerance_is_refused_naming_it(entry, bad):
    name = entry.split("(")[1].rstrip(")")
    with pytest.raises((ValueError, TypeError), match=f"argument '{name}'"):
        TOLERANCE_ENTRY_POINTS[entry](bad)


@pytest.mark.parametrize("entry", TOLERANCE_ENTRY_POINTS)
@pytest.mark.parametrize("good", [0, 0.0, 1e-12, 1])
def test_valid_tolerance_is_accepted(entry, good):
    TOLERANCE_ENTRY_POINTS[entry](good)


def test_allclose_of_equal_poses_is_true_at_zero_tolerance():
    assert G.allclose(G, rtol=0.0, atol=0.0)


# ------------------------------------------------------------------ shapes and axes
@pytest.mark.parametrize("shape, expected", [(3, (3,)), (np.int64(2), (2,)), ((2, 3), (2, 3)), ([4], (4,)), ((), ())])
def test_identity_batch_shape_int_or_tuple(shape, expected):
    e = SE2.identity(shape)
    assert e.batch_shape == expected
    np.testing.assert_array_equal(e.as_matrix(), np.broadcast_to(np.eye(3), expected + (3, 3)))


@pytest.mark.parametrize("bad", [-1, 2.0, "3", (2, -1), (2.5,), None])
def test_identity_bad_batch_shape_is_refused(bad):
    with pytest.raises((TypeError, ValueError), match="batch_shape"):
        SE2.identity(bad)


@pytest.mark.parametrize("batch, axis, expected", [
    ((), 0, (2,)), ((), -1, (2,)),
    ((3,), 0, (2, 3)), ((3,), 1, (3, 2)), ((3,), -1, (3, 2)), ((3,), -2, (2, 3)),
])
def test_stack_axis_counts_batch_axes(batch, axis, expected):
    rng = np.random.default_rng(0)
    a, b = (SE2.exp(rng.normal(size=batch + (3,))) for _ in range(2))
    s = SE2.stack([a, b], axis=axis)
    assert s.batch_shape == expected
    np.testing.assert_array_equal(np.moveaxis(s.parameters, axis % len(expected), 0), np.stack([a.parameters, b.parameters]))


@pytest.mark.parametrize("batch, axis", [((), 1), ((), -2), ((3,), 2), ((3,), -3), ((3,), 0.5), ((3,), None)])
def test_stack_axis_out_of_range_is_refused(batch, axis):
    g = SE2.identity(batch)
    with pytest.raises(ValueError, match="argument 'axis'"):
        SE2.stack([g, g], axis=axis)


@pytest.mark.parametrize("bad", [[], [G, M], [G, SE2.identity(2)], 5, G])
def test_stack_bad_elements_are_refused(bad):
    with pytest.raises((TypeError, ValueError), match="SE2.stack"):
        SE2.stack(bad)


# ------------------------------------------------------------------ real numbers of any type
@pytest.mark.parametrize("x", [10**20, np.int64(7), 3, 2.5, np.float32(1.5)])
def test_from_xy_theta_accepts_any_real_number(x):
    g = SE2.from_xy_theta(x, 0, 0)
    assert g.xy_theta()[0] == float(x)


def test_from_xy_theta_refuses_complex():
    with pytest.raises(TypeError, match="argument 'x'"):
        SE2.from_xy_theta(1 + 2j, 0.0, 0.0)


# ------------------------------------------------------------------ scale: finite stays finite
def test_exp_of_huge_translation_is_the_finite_true_value():
    # x = sin(pi)/pi 1e300 - (1 - cos pi)/pi 1e300 = -2/pi 1e300 (up to 1e300 * 4e-17)
    x, y, theta = SE2.exp([1e300, 1e300, np.pi]).xy_theta()
    np.testing.assert_allclose([x, y], [-2e300 / np.pi, 2e300 / np.pi], rtol=1e-15)
    assert theta == pytest.approx(np.pi)


@pytest.mark.parametrize("xi", [[0.0, 0.0, 1e308], [1e308, -1e308, 0.5], [-1.7e308, 1.7e308, -1e308]])
def test_vee_hat_round_trip_at_the_float_range(xi):
    np.testing.assert_array_equal(vee(hat(xi)), xi)


@pytest.mark.parametrize("scale", [1e-200, 1.0, 1e150, 1e200, 1e300])
def test_bracket_of_a_twist_with_itself_is_zero_at_every_scale(scale):
    xi = scale * np.array([1.0, -2.0, 3.0])
    np.testing.assert_array_equal(bracket(xi, xi), 0.0)


@pytest.mark.parametrize("xi", [[1.7e308, -1.7e308, 3.0], [1e300, 1e300, 1e-300], [0.0, 0.0, 1e300]])
def test_jacobians_of_huge_twists_are_the_finite_true_values(xi):
    """|P + iQ| <= 1/2 and the block has modulus <= 1: J_r of any finite twist is finite (no OverflowError)."""
    jac = right_jacobian(xi)
    assert np.all(np.isfinite(jac)) and np.all(np.abs(jac[:2, 2]) <= 0.5 * abs(xi[0]) + 0.5 * abs(xi[1]))


def test_bracket_at_large_scale_is_the_scaled_bracket():
    xi, eta = np.array([1.0, -2.0, 3.0]), np.array([0.5, 0.25, -1.0])
    np.testing.assert_allclose(bracket(1e200 * xi, 1e100 * eta), 1e300 * bracket(xi, eta), rtol=1e-15)
    np.testing.assert_allclose(ad(xi) @ eta, bracket(xi, eta), rtol=1e-15)


# every entry point whose true result overflows float64 for these finite inputs
OVERFLOWING = {
    "SE2.exp": lambda: SE2.exp([1.7e308, -1.7e308, np.pi / 2]),
    "SE2.log": lambda: SE2.from_xy_theta(1.7e308, 1.7e308, 3.0).log(),
    "SE2 @ (compose)": lambda: SE2.from_xy_theta(1.7e308, 0.0, 0.0) @ SE2.from_xy_theta(1.7e308, 0.0, 0.0),
    "SE2 @ (points)": lambda: SE2.from_xy_theta(1.7e308, 0.0, 0.0) @ np.array([1.7e308, 0.0]),
    "SE2.inverse": lambda: SE2.from_xy_theta(1.7e308, 1.7e308, np.pi / 4).inverse(),
    "bracket": lambda: bracket([1e200, 0.0, 0.0], [0.0, 0.0, 1e200]),
    "SE2.cumprod": lambda: SE2.cumprod(SE2.from_xy_theta([1.7e308, 1.7e308], 0.0, 0.0)),
    "interpolate": lambda: interpolate(SE2.identity(), SE2.from_xy_theta(1e308, 0.0, 0.0), 1e10),
    "right_jacobian_inverse": lambda: right_jacobian_inverse([1e308, 0.0, 2 * np.pi - 1e-10]),
    "left_jacobian_inverse": lambda: left_jacobian_inverse([0.0, 1e308, 2 * np.pi - 1e-10]),
}


@pytest.mark.parametrize("entry", OVERFLOWING)
def test_a_result_that_truly_overflows_raises(entry):
    with pytest.raises(OverflowError, match=re.escape(entry.split(" (")[0])):
        OVERFLOWING[entry]()


# ------------------------------------------------------------------ immutability
def _pickle_round_trip(g):
    return pickle.loads(pickle.dumps(g))


def _identity_of(g):  # a module-level function, so that a process pool can pickle it
    return g


def _pool_round_trip(g):
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        return pool.apply(_identity_of, (g,))


ROUND_TRIPS = {"pickle": _pickle_round_trip, "copy.copy": copy.copy, "copy.deepcopy": copy.deepcopy,
               "process pool": _pool_round_trip}


@pytest.mark.parametrize("trip", ROUND_TRIPS)
@pytest.mark.parametrize("g", [G, SE2.exp(np.random.default_rng(1).normal(size=(4, 3)))], ids=["single", "batch"])
def test_se2_stays_immutable_after_a_round_trip(trip, g):
    h = ROUND_TRIPS[trip](g)
    np.testing.assert_array_equal(h.parameters, g.parameters)
    assert not h.parameters.flags.writeable
    with pytest.raises(ValueError):
        h.parameters[..., 0] = 2.0
    with pytest.raises(AttributeError):
        h._p = np.zeros(4)
    np.testing.assert_array_equal(g.parameters, h.parameters)


def test_indexing_and_accessors_return_independent_arrays():
    g = SE2.exp(np.random.default_rng(2).normal(size=(3, 3)))
    assert not g[0].parameters.flags.writeable
    t = g.translation()
    t[...] = 0.0  # a copy: the pose is unchanged
    assert np.all(g.translation() != 0.0)


# ------------------------------------------------------------------ import
def test_import_geomech_loads_numpy_only():
    code = ("import sys, geomech; heavy = {'sympy', 'matplotlib', 'ipywidgets', 'scipy', 'IPython'}; "
            "print(sorted(m for m in heavy if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_performance_layer_is_gone():
    import geomech

    for name in ("set_num_threads", "get_num_threads", "compiled_kernels", "set_compiled_kernels"):
        assert not hasattr(geomech, name)


def test_every_public_name_resolves_on_first_use():
    code = ("import sys, geomech; assert 'geomech.locomotion' not in sys.modules; "
            "values = [getattr(geomech, name) for name in geomech.__all__]; "
            "assert geomech.KinematicSnake is geomech.locomotion.KinematicSnake; print(len(values))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert int(out) == len(__import__("geomech").__all__)
