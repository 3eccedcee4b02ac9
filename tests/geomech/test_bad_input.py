"""Bad input raises a clear exception naming the user's argument and what was expected.

Organised by KIND of input (issue 12): each kind has a list of bad values and a list of
entry points that take such an argument; every entry point is tried with every bad value of
its kind. A new entry point joins by adding one ``Entry`` to the list of its kind.

An ``Entry`` names the function as its messages do (``where``), the argument as the user
wrote it (``argument``), and ``call(value)`` runs the entry point with ``value`` in that
argument and good values elsewhere. The message must read ``"<where>: argument
'<argument>' ..."`` (or name the argument, for the few kinds noted), so that the user sees
their own words, not an internal helper's.
"""

from __future__ import annotations

import dataclasses
import re
from fractions import Fraction
from typing import Callable

import numpy as np
import pytest

import geomech
from geomech import SE2, integrators, se2, velocities
from geomech_book import manifolds
from geomech.locomotion import body_frames, connection_fields

GOOD = SE2.from_xy_theta(1.0, 2.0, 0.3)
XI = np.array([0.5, -0.2, 0.7])
NORTH, SOUTH = manifolds.sphere_atlas()
TORUS = manifolds.TorusAngleChart()
SNAKE = geomech.KinematicSnake.paper()
GAIT = geomech.FourierGait([[0.45, 0.2, 0.0], [-0.4, 0.0, -0.18]], 2 * np.pi)
FLAT_FRAME = body_frames.PolynomialFrame(np.zeros(2), 1.0, np.zeros((3, 2, 2)))  # beta = identity


@dataclasses.dataclass(frozen=True)
class Entry:
    """One entry point and one of its arguments."""

    where: str
    argument: str
    call: Callable

    def __str__(self) -> str:
        return f"{self.where}({self.argument})"


def cases(entries, bad_values):
    """All pairs ``(entry, bad value)``, with readable ids."""
    return [pytest.param(entry, bad, id=f"{entry}-{bad_id}") for entry in entries for bad_id, bad in bad_values.items()]


def names_argument(entry: Entry, rest: str) -> str:
    return re.escape(f"{entry.where}: argument '{entry.argument}' ") + rest


# ============================================================= poses (SE2 arguments)
POSE_ENTRIES = [
    Entry("TgLh", "g", lambda v: velocities.TgLh(v, GOOD)),
    Entry("TgLh", "h", lambda v: velocities.TgLh(GOOD, v)),
    Entry("TgRh", "g", lambda v: velocities.TgRh(v, GOOD)),
    Entry("TgRh", "h", lambda v: velocities.TgRh(GOOD, v)),
    Entry("TeLg", "g", lambda v: velocities.TeLg(v)),
    Entry("TgLginv", "g", lambda v: velocities.TgLginv(v)),
    Entry("TeRg", "g", lambda v: velocities.TeRg(v)),
    Entry("TgRginv", "g", lambda v: velocities.TgRginv(v)),
    Entry("adjoint_from_lifted_actions", "g", lambda v: velocities.adjoint_from_lifted_actions(v)),
    Entry("body_velocity", "g", lambda v: velocities.body_velocity(v, XI)),
    Entry("spatial_velocity", "g", lambda v: velocities.spatial_velocity(v, XI)),
    Entry("g_dot_from_body", "g", lambda v: velocities.g_dot_from_body(v, XI)),
    Entry("g_dot_from_spatial", "g", lambda v: velocities.g_dot_from_spatial(v, XI)),
    Entry("transport", "g", lambda v: velocities.transport(v, XI, GOOD)),
    Entry("transport", "h", lambda v: velocities.transport(GOOD, XI, v)),
    Entry("velocity_field", "g", lambda v: velocities.velocity_field(v, XI, [0.0, 0.0])),
    Entry("body_point_velocity", "g", lambda v: velocities.body_point_velocity(v, XI, [0.0, 0.0])),
    Entry("origin_point_velocity", "g", lambda v: velocities.origin_point_velocity(v, XI)),
    Entry("instantaneous_centre", "g", lambda v: velocities.instantaneous_centre(v, XI)),
    Entry("SE2.between", "other", lambda v: GOOD.between(v)),
    Entry("SE2.rminus", "other", lambda v: GOOD.rminus(v)),
    Entry("SE2.lminus", "other", lambda v: GOOD.lminus(v)),
    Entry("SE2.isclose", "other", lambda v: GOOD.isclose(v)),
    Entry("SE2.allclose", "other", lambda v: GOOD.allclose(v)),
    Entry("interpolate", "a", lambda v: se2.interpolate(v, GOOD, 0.5)),
    Entry("interpolate", "b", lambda v: se2.interpolate(GOOD, v, 0.5)),
]
BAD_POSES = {"matrix": np.eye(3), "string": "g", "none": None, "xyt_list": [0.0, 0.0, 0.0]}


@pytest.mark.parametrize("entry, bad", cases(POSE_ENTRIES, BAD_POSES))
def test_a_pose_argument_must_be_an_SE2(entry, bad):
    with pytest.raises(TypeError, match=names_argument(entry, f"must be an SE2, got {type(bad).__name__}")):
        entry.call(bad)


# ================================================ arrays with a trailing shape (twists, points)
def _array_badness(n: int) -> dict:
    """Bad arrays for an argument of shape ``(..., n)``, with the message each must give."""
    wrong = list(range(n + 1))
    return {
        "wrong_shape": (wrong, ValueError, rf"must have shape \(\.\.\., {n}\), got shape \({n + 1},\)"),
        "nan": ([np.nan] + [0.0] * (n - 1), ValueError, r"contains 1 non-finite value\(s\) \(NaN or inf\)"),
        "inf": ([0.0] * (n - 1) + [-np.inf], ValueError, r"contains 1 non-finite value"),
        "complex": ([1j] + [0.0] * (n - 1), TypeError, r"must be a real numeric array, got dtype complex"),
        "string": ("abc", TypeError, r"must be numeric, got str"),
        "ragged": ([[0.0] * n, [0.0]], TypeError, r"could not be converted to an array"),
        "none_inside": ([None] + [0.0] * (n - 1), TypeError, r"must be a real numeric array, got an element of type NoneType"),
        "huge_int": ([10**400] + [0] * (n - 1), ValueError, r"holds a number too large for a float"),
    }


TWIST_ENTRIES = [  # arguments of shape (..., 3)
    Entry("SE2.exp", "xi", lambda v: SE2.exp(v)),
    Entry("hat", "xi", lambda v: geomech.hat(v)),
    Entry("bracket", "xi", lambda v: geomech.bracket(v, XI)),
    Entry("bracket", "eta", lambda v: geomech.bracket(XI, v)),
    Entry("ad", "xi", lambda v: geomech.ad(v)),
    Entry("body_velocity", "g_dot", lambda v: velocities.body_velocity(GOOD, v)),
    Entry("spatial_velocity", "g_dot", lambda v: velocities.spatial_velocity(GOOD, v)),
    Entry("g_dot_from_body", "xi_b", lambda v: velocities.g_dot_from_body(GOOD, v)),
    Entry("g_dot_from_spatial", "xi_s", lambda v: velocities.g_dot_from_spatial(GOOD, v)),
    Entry("transport", "g_dot", lambda v: velocities.transport(GOOD, v, GOOD)),
    Entry("velocity_field", "xi_b", lambda v: velocities.velocity_field(GOOD, v, [0.0, 0.0])),
    Entry("body_point_velocity", "xi_b", lambda v: velocities.body_point_velocity(GOOD, v, [0.0, 0.0])),
    Entry("origin_point_velocity", "xi_b", lambda v: velocities.origin_point_velocity(GOOD, v)),
    Entry("instantaneous_centre", "xi_b", lambda v: velocities.instantaneous_centre(GOOD, v)),
    Entry("rkmk4_increments", "xi_start", lambda v: integrators.rkmk4_increments(v, XI, XI, 0.1)),
    Entry("rkmk4_increments", "xi_mid", lambda v: integrators.rkmk4_increments(XI, v, XI, 0.1)),
    Entry("rkmk4_increments", "xi_end", lambda v: integrators.rkmk4_increments(XI, XI, v, 0.1)),
    Entry("magnus6_increments", "xi_1", lambda v: integrators.magnus6_increments(v, XI, XI, 0.1)),
    Entry("magnus6_increments", "xi_2", lambda v: integrators.magnus6_increments(XI, v, XI, 0.1)),
    Entry("magnus6_increments", "xi_3", lambda v: integrators.magnus6_increments(XI, XI, v, 0.1)),
    Entry("right_jacobian", "xi", lambda v: se2.right_jacobian(v)),
    Entry("left_jacobian", "xi", lambda v: se2.left_jacobian(v)),
    Entry("right_jacobian_inverse", "xi", lambda v: se2.right_jacobian_inverse(v)),
    Entry("left_jacobian_inverse", "xi", lambda v: se2.left_jacobian_inverse(v)),
    Entry("SE2.rplus", "tau", lambda v: GOOD.rplus(v)),
    Entry("SE2.lplus", "tau", lambda v: GOOD.lplus(v)),
    Entry("SE2.cumprod", "increments", lambda v: SE2.cumprod(v)),
    Entry("frame_velocity", "xi", lambda v: body_frames.frame_velocity(v, [0.5, -0.5], [0.1, 0.2], FLAT_FRAME)),
]
PLANE_POINT_ENTRIES = [  # arguments of shape (..., 2): points of the plane, chart coordinates
    Entry("velocity_field", "points", lambda v: velocities.velocity_field(GOOD, XI, v)),
    Entry("body_point_velocity", "points_body", lambda v: velocities.body_point_velocity(GOOD, XI, v)),
    Entry("StereographicChart.point", "x", lambda v: NORTH.point(v)),
    Entry("StereographicChart.point_jacobian", "x", lambda v: NORTH.point_jacobian(v)),
    Entry("SphericalChart.point", "x", lambda v: manifolds.SphericalChart().point(v)),
    Entry("TorusAngleChart.point", "x", lambda v: TORUS.point(v)),
    Entry("StereographicChart.in_image", "x", lambda v: NORTH.in_image(v)),
    Entry("transition_map", "x", lambda v: manifolds.transition_map(NORTH, SOUTH, v)),
    Entry("transition_jacobian", "x", lambda v: manifolds.transition_jacobian(NORTH, SOUTH, v)),
    Entry("overlap", "x", lambda v: manifolds.overlap(NORTH, SOUTH, v)),
    Entry("torus_point", "q", lambda v: manifolds.torus_point(v)),
    Entry("torus_jacobian", "q", lambda v: manifolds.torus_jacobian(v)),
    Entry("torus_normal", "q", lambda v: manifolds.torus_normal(v)),
    Entry("TangentVector", "x", lambda v: manifolds.TangentVector(NORTH, v, [1.0, 0.0])),
    Entry("TangentVector", "v", lambda v: manifolds.TangentVector(NORTH, [1.0, 0.0], v)),
    Entry("pushforward", "v", lambda v: manifolds.pushforward(np.zeros((3, 2)), v)),
    Entry("minimum_perturbation_frame", "center", lambda v: body_frames.minimum_perturbation_frame(SNAKE, v, 0.3, 2)),
    Entry("PolynomialFrame", "alpha", lambda v: FLAT_FRAME(v)),
]
SPACE_POINT_ENTRIES = [  # arguments of shape (..., 3): points of a surface in R^3
    Entry("StereographicChart.coordinates", "p", lambda v: NORTH.coordinates(v)),
    Entry("StereographicChart.coordinates_jacobian", "p", lambda v: NORTH.coordinates_jacobian(v)),
    Entry("SphericalChart.contains", "p", lambda v: manifolds.SphericalChart().contains(v)),
    Entry("TorusAngleChart.coordinates", "p", lambda v: TORUS.coordinates(v)),
    Entry("torus_angles", "p", lambda v: manifolds.torus_angles(v)),
]


@pytest.mark.parametrize(
    "entry, bad",
    cases(TWIST_ENTRIES, _array_badness(3)) + cases(PLANE_POINT_ENTRIES, _array_badness(2))
    + cases(SPACE_POINT_ENTRIES, _array_badness(3)),
)
def test_an_array_argument_must_be_finite_real_numbers_of_the_right_shape(entry, bad):
    value, exc, message = bad
    with pytest.raises(exc, match=names_argument(entry, message)):
        entry.call(value)


def test_a_point_off_the_manifold_is_refused_with_the_tolerance():
    off = [0.0, 0.6, 0.8 * (1 + 3 * manifolds.SPHERE_ATOL)]
    with pytest.raises(ValueError, match=r"'p' has 1 point\(s\) that do not lie on the unit sphere S\^2 \(tolerance 1e-09\)"):
        NORTH.coordinates(off)
    within = [0.0, 0.6, 0.8 * (1 + 0.5 * manifolds.SPHERE_ATOL)]
    np.testing.assert_allclose(NORTH.coordinates(within), [0.0, 3.0], rtol=1e-8)


# ======================================================= batch shapes that do not broadcast
BATCH_ENTRIES = [  # (where, the two arguments, a call with batches (3,) and (4,) in them)
    ("velocity_field", ("g", "xi_b"), lambda: velocities.velocity_field(SE2.identity((3,)), np.zeros((4, 3)), [0, 0])),
    ("velocity_field", ("xi_b", "points"), lambda: velocities.velocity_field(GOOD, np.zeros((3, 3)), np.zeros((4, 2)))),
    ("body_point_velocity", ("g", "xi_b"), lambda: velocities.body_point_velocity(SE2.identity((3,)), np.zeros((4, 3)), [0, 0])),
    ("origin_point_velocity", ("g", "xi_b"), lambda: velocities.origin_point_velocity(SE2.identity((3,)), np.zeros((4, 3)))),
    ("instantaneous_centre", ("g", "xi_b"), lambda: velocities.instantaneous_centre(SE2.identity((3,)), np.zeros((4, 3)))),
    ("body_velocity", ("g", "g_dot"), lambda: velocities.body_velocity(SE2.identity((3,)), np.zeros((4, 3)))),
    ("transport", ("g_dot", "h"), lambda: velocities.transport(GOOD, np.zeros((3, 3)), SE2.identity((4,)))),
    ("TgLh", ("g", "h"), lambda: velocities.TgLh(SE2.identity((3,)), SE2.identity((4,)))),
    ("TgRh", ("g", "h"), lambda: velocities.TgRh(SE2.identity((3,)), SE2.identity((4,)))),
    ("bracket", ("xi", "eta"), lambda: geomech.bracket(np.zeros((3, 3)), np.zeros((4, 3)))),
    ("SE2.between", ("self", "other"), lambda: SE2.identity(3).between(SE2.identity(4))),
    ("SE2.rminus", ("self", "other"), lambda: SE2.identity(3).rminus(SE2.identity(4))),
    ("SE2.lminus", ("self", "other"), lambda: SE2.identity(3).lminus(SE2.identity(4))),
    ("SE2.isclose", ("self", "other"), lambda: SE2.identity(3).isclose(SE2.identity(4))),
    ("SE2.rplus", ("self", "tau"), lambda: SE2.identity(3).rplus(np.zeros((4, 3)))),
    ("SE2.lplus", ("self", "tau"), lambda: SE2.identity(3).lplus(np.zeros((4, 3)))),
    ("interpolate", ("a", "b"), lambda: se2.interpolate(SE2.identity(3), SE2.identity(4), 0.5)),
    ("interpolate", ("b", "s"), lambda: se2.interpolate(GOOD, SE2.identity(3), np.zeros(4))),
    ("SE2.cumprod", ("start", "increments without axis"), lambda: SE2.cumprod(np.zeros((5, 4, 3)), start=SE2.identity(3))),
    ("SE2.from_xy_theta", ("x", "y"), lambda: SE2.from_xy_theta(np.zeros(3), np.zeros(4), 0.0)),
    ("TangentVector", ("x", "v"), lambda: manifolds.TangentVector(NORTH, np.zeros((3, 2)), np.zeros((4, 2)))),
    ("pushforward", ("jacobian", "v"), lambda: manifolds.pushforward(np.zeros((3, 3, 2)), np.zeros((4, 2)))),
]


@pytest.mark.parametrize("where, names, call", BATCH_ENTRIES, ids=[f"{w}{n}" for w, n, _ in BATCH_ENTRIES])
def test_batch_shapes_that_do_not_broadcast_are_named(where, names, call):
    a, b = names
    message = rf"batch shapes do not broadcast: .*'{a}' has batch shape \(3,\), .*'{b}' has batch shape \(4,\)"
    with pytest.raises(ValueError, match=re.escape(f"{where}: ") + message):
        call()


# ========================================================================= tolerances
TOLERANCE_ENTRIES = [
    Entry("instantaneous_centre", "atol", lambda v: velocities.instantaneous_centre(GOOD, XI, atol=v)),
    Entry("SE2.isclose", "rtol", lambda v: GOOD.isclose(GOOD, rtol=v)),
    Entry("SE2.isclose", "atol", lambda v: GOOD.isclose(GOOD, atol=v)),
    Entry("design_gait", "margin", lambda v: geomech.design_gait(SNAKE, margin=v)),
    Entry("design_gait", "perturbation", lambda v: geomech.design_gait(SNAKE, perturbation=v)),
]
BAD_TOLERANCES = {"nan": np.nan, "inf": np.inf, "negative": -1e-9, "string": "1e-9", "complex": 1e-9j,
                  "none": None, "bool": True, "array": np.array([1e-9, 1e-9])}


@pytest.mark.parametrize("entry, bad", cases(TOLERANCE_ENTRIES, BAD_TOLERANCES))
def test_a_tolerance_must_be_a_finite_number_at_least_zero(entry, bad):
    with pytest.raises(ValueError, match=names_argument(entry, "must be a finite number >= 0")):
        entry.call(bad)


# ========================================================== positive sizes (radii, lengths)
SIZE_ENTRIES = [
    Entry("torus_point", "major", lambda v: manifolds.torus_point([0.0, 0.0], major=v, minor=0.5)),
    Entry("torus_point", "minor", lambda v: manifolds.torus_point([0.0, 0.0], minor=v)),
    Entry("torus_jacobian", "major", lambda v: manifolds.torus_jacobian([0.0, 0.0], major=v, minor=0.5)),
    Entry("torus_normal", "minor", lambda v: manifolds.torus_normal([0.0, 0.0], minor=v)),
    Entry("torus_angles", "major", lambda v: manifolds.torus_angles([3.0, 0.0, 0.0], major=v, minor=0.5)),
    Entry("TorusAngleChart", "minor", lambda v: manifolds.TorusAngleChart((0.0, 0.0), minor=v)),
    Entry("minimum_perturbation_frame", "half_width", lambda v: body_frames.minimum_perturbation_frame(SNAKE, [0.8, -0.8], v, 2)),
    Entry("serpenoid_gait", "period", lambda v: geomech.serpenoid_gait(2, 0.5, 1.0, period=v)),
    Entry("design_gait", "limit", lambda v: geomech.design_gait(SNAKE, limit=v)),
    Entry("default_start", "limit", lambda v: geomech.locomotion.default_start(3, limit=v)),
]
BAD_SIZES = {"zero": 0.0, "negative": -2.0, "nan": np.nan, "inf": np.inf, "string": "2", "complex": 2j,
             "none": None, "bool": True}


@pytest.mark.parametrize("entry, bad", cases(SIZE_ENTRIES, BAD_SIZES))
def test_a_size_must_be_a_positive_finite_number(entry, bad):
    with pytest.raises(ValueError, match=names_argument(entry, r"must be a positive number")):
        entry.call(bad)


# ================================================================= finite-difference steps
# Each entry point states its own range of steps (connection_fields: 1e-5 to 0.1 radians;
# validation.step_size: at least 1000 eps times the point's scale); a step outside it, and a
# step at which x + step rounds to x, is refused with a message naming the argument.
STEP_ENTRIES = [
    Entry("connection_jacobian", "step", lambda v: connection_fields.connection_jacobian(SNAKE, [0.1, 0.2], step=v)),
    Entry("distance_to_singular_set", "step", lambda v: connection_fields.distance_to_singular_set(SNAKE, [0.1, 0.2], step=v)),
    Entry("curvature", "step", lambda v: connection_fields.curvature(geomech.KinematicSnake([1.0] * 5, wheels=(1, 3, 5)), [0.1, 0.2, -0.3, -0.4], step=v)),
]
BAD_STEPS = {"zero": 0.0, "negative": -1e-3, "nan": np.nan, "inf": np.inf, "string": "1e-3", "none": None,
             "1e-300": 1e-300, "1e-17": 1e-17}


@pytest.mark.parametrize("entry, bad", cases(STEP_ENTRIES, BAD_STEPS))
def test_a_step_must_be_positive_finite_and_above_rounding(entry, bad):
    with pytest.raises(ValueError, match=names_argument(entry, r"(must be|is) ")):
        entry.call(bad)


# =========================================================================== counts
COUNT_ENTRIES = [  # (entry, the smallest count it accepts)
    (Entry("bundle_projection", "dim", lambda v: manifolds.bundle_projection([0.1, 0.2], v)), 1),
    (Entry("shape_grid", "n", lambda v: connection_fields.shape_grid(1.0, n=v)), 2),
    (Entry("integrate_body_velocity", "steps", lambda v: integrators.integrate_body_velocity(lambda t: XI, 0.0, 1.0, v)), 1),
    (Entry("SE2.identity", "batch_shape", lambda v: SE2.identity(v)), 0),
    (Entry("SE2.sample_uniform", "batch_shape", lambda v: SE2.sample_uniform(np.random.default_rng(0), (2, v))), 0),
    (Entry("minimum_perturbation_frame", "degree", lambda v: body_frames.minimum_perturbation_frame(SNAKE, [0.8, -0.8], 0.6, v)), 1),
    (Entry("serpenoid_gait", "n_joints", lambda v: geomech.serpenoid_gait(v, 0.5, 1.0)), 1),
    (Entry("design_gait", "order", lambda v: geomech.design_gait(SNAKE, order=v)), 1),
    (Entry("design_gait", "starts", lambda v: geomech.design_gait(SNAKE, starts=v)), 1),
    (Entry("design_gait", "samples", lambda v: geomech.design_gait(SNAKE, samples=v)), 8),
    (Entry("design_gait", "steps_per_period", lambda v: geomech.design_gait(SNAKE, steps_per_period=v)), 8),
    (Entry("design_gait", "iterations", lambda v: geomech.design_gait(SNAKE, iterations=v)), 0),
    (Entry("design_gait", "refine", lambda v: geomech.design_gait(SNAKE, refine=v)), 0),
    (Entry("first_order_objective", "samples", lambda v: geomech.first_order_objective(SNAKE, GAIT, samples=v)), 8),
    (Entry("path_length", "samples", lambda v: geomech.path_length(GAIT, samples=v)), 3),
    (Entry("default_start", "n_joints", lambda v: geomech.locomotion.default_start(v)), 1),
]
WRONG_TYPE_COUNTS = {"float": 2.5, "integral_float": 2.0, "string": "3", "none": None, "bool": True, "nan": np.nan}


@pytest.mark.parametrize("entry, minimum", COUNT_ENTRIES, ids=[str(e) for e, _ in COUNT_ENTRIES])
def test_a_count_below_its_minimum_is_refused(entry, minimum):
    for value in (minimum - 1, -1):
        with pytest.raises(ValueError, match=names_argument(entry, rf"must be (an integer >= {minimum}|a positive integer)")):
            entry.call(value)


@pytest.mark.parametrize("entry, bad", cases([e for e, _ in COUNT_ENTRIES], WRONG_TYPE_COUNTS))
def test_a_count_must_be_an_integer(entry, bad):
    with pytest.raises((TypeError, ValueError), match=names_argument(entry, r"must be (an integer|a positive integer)")):
        entry.call(bad)


# ================================================ batch axes (stack, concatenate, scans, unwrap)
AXIS_ENTRIES = [  # each with a batch of ndim 1 (stack: 2 axes in the result)
    Entry("SE2.stack", "axis", lambda v: SE2.stack([GOOD, GOOD], axis=v)),
    Entry("SE2.concatenate", "axis", lambda v: SE2.concatenate([SE2.identity(2), SE2.identity(3)], axis=v)),
    Entry("SE2.cumprod", "axis", lambda v: SE2.cumprod(np.zeros((4, 3)), axis=v)),
    Entry("SE2.xy_theta", "axis", lambda v: SE2.identity(4).xy_theta(unwrap=True, axis=v)),
]
BAD_AXES = {"float": 0.5, "none": None, "bool": True, "string": "0", "too_large": 2, "too_negative": -3}


@pytest.mark.parametrize("entry, bad", cases(AXIS_ENTRIES, BAD_AXES))
def test_a_batch_axis_must_be_an_integer_in_range(entry, bad):
    with pytest.raises(ValueError, match=names_argument(entry, r"must be an integer in \[-\d, \d\] \(batch axes\)")):
        entry.call(bad)


@pytest.mark.parametrize("entry", [Entry("SE2.cumprod", "axis", lambda: SE2.cumprod(GOOD)),
                                   Entry("SE2.xy_theta", "axis", lambda: GOOD.xy_theta(unwrap=True))], ids=str)
def test_a_scan_over_a_single_pose_is_refused(entry):
    with pytest.raises(ValueError, match=re.escape(f"{entry.where}: a single pose (batch shape ()) has no batch axis")):
        entry.call()


# ============================================= sequences of poses, random generators, cumprod's start
SEQUENCE_ENTRIES = [Entry("SE2.stack", "elements", SE2.stack), Entry("SE2.concatenate", "elements", SE2.concatenate)]


@pytest.mark.parametrize("entry, bad", cases(SEQUENCE_ENTRIES, {"empty": [], "matrix_inside": [GOOD, np.eye(3)],
                                                               "number": 5, "one_pose": GOOD, "string": "gh"}))
def test_a_sequence_of_poses_must_be_a_non_empty_sequence_of_SE2(entry, bad):
    with pytest.raises(TypeError, match=names_argument(entry, "must be a non-empty sequence of SE2")):
        entry.call(bad)


@pytest.mark.parametrize("bad", [0, None, "rng", np.random.RandomState(0)], ids=["0", "None", "str", "RandomState"])
def test_sample_uniform_needs_a_numpy_generator(bad):
    with pytest.raises(TypeError, match=r"SE2.sample_uniform: argument 'rng' must be a Generator, got "):
        SE2.sample_uniform(bad, 3)


@pytest.mark.parametrize("bad", [np.eye(3), "g", [0.0, 0.0, 0.0]], ids=repr)
def test_cumprod_start_must_be_an_SE2_or_None(bad):
    with pytest.raises(TypeError, match=r"SE2.cumprod: argument 'start' must be an SE2, got "):
        SE2.cumprod(np.zeros((4, 3)), start=bad)


# ======================================================================== chart arguments
CHART_ENTRIES = [
    Entry("transition_map", "chart_a", lambda v: manifolds.transition_map(v, SOUTH, [1.0, 0.0])),
    Entry("transition_map", "chart_b", lambda v: manifolds.transition_map(NORTH, v, [1.0, 0.0])),
    Entry("transition_jacobian", "chart_b", lambda v: manifolds.transition_jacobian(NORTH, v, [1.0, 0.0])),
    Entry("overlap", "chart_a", lambda v: manifolds.overlap(v, SOUTH, [1.0, 0.0])),
    Entry("TangentVector", "chart", lambda v: manifolds.TangentVector(v, [1.0, 0.0], [0.0, 1.0])),
]


@pytest.mark.parametrize("entry, bad", cases(CHART_ENTRIES, {"string": "north", "none": None, "tuple": (NORTH, SOUTH)}))
def test_a_chart_argument_must_be_a_chart(entry, bad):
    with pytest.raises(TypeError, match=names_argument(entry, "must be a Chart")):
        entry.call(bad)


def test_charts_of_different_manifolds_are_refused():
    with pytest.raises(ValueError, match=r"transition_map: charts 'sigma_N' and .* are charts of different manifolds"):
        manifolds.transition_map(NORTH, TORUS, [1.0, 0.0])


# ======================================================================= user callbacks
def _twist_of(value):
    """A twist-valued return ``(a, b, 0)`` from a shape-valued one ``(a, b)``; other values unchanged."""
    if isinstance(value, np.ndarray):
        return np.concatenate([value, np.zeros(value.shape[:-1] + (1,))], axis=-1)
    return value


def _gait_alpha(f):
    return geomech.FunctionGait(f, lambda t: np.stack([t, t], axis=-1), 2).alpha(np.array([0.5]))


def _gait_alpha_dot(f):
    return geomech.FunctionGait(lambda t: np.stack([t, t], axis=-1), f, 2).alpha_dot(np.array([0.5]))


CALLBACK_ENTRIES = [  # entry.call(f) runs the entry point with the user's callback f : t -> (..., 2)
    Entry("FunctionGait (user gait)", "alpha", _gait_alpha),
    Entry("FunctionGait (user gait)", "alpha_dot", _gait_alpha_dot),
    Entry("integrate_body_velocity", "xi_fun",
          lambda f: integrators.integrate_body_velocity(lambda t: _twist_of(f(t)), 0.0, 1.0, 2)),
]
BAD_RETURNS = {
    "complex": (lambda t: np.stack([1j * t, t], axis=-1), TypeError, "real numeric"),
    "nan": (lambda t: np.stack([np.nan * t, t], axis=-1), ValueError, "non-finite"),
    "inf": (lambda t: np.stack([np.inf + t, t], axis=-1), ValueError, "non-finite"),
    "string": (lambda t: "abc", TypeError, "numeric"),
}


@pytest.mark.parametrize("entry, bad", cases(CALLBACK_ENTRIES, BAD_RETURNS))
def test_a_callback_returning_complex_or_non_finite_values_is_an_error_naming_it(entry, bad):
    f, exc, message = bad
    with pytest.raises(exc, match=rf"{re.escape(entry.where)}: .*'{entry.argument}(\(t\))?'.*{message}"):
        with np.errstate(invalid="ignore"):
            entry.call(f)


NOT_CALLABLE_ENTRIES = [
    Entry("FunctionGait", "alpha", lambda v: geomech.FunctionGait(v, lambda t: t, 2)),
    Entry("enclosed_integral", "f", lambda v: connection_fields.enclosed_integral(SNAKE, geomech.paper_gait(), v)),
    Entry("frame_velocity", "beta", lambda v: body_frames.frame_velocity(XI, [0.5, -0.5], [0.1, 0.2], v)),
    Entry("connection_in_frame", "beta", lambda v: body_frames.connection_in_frame(SNAKE, [0.5, -0.5], v)),
]


@pytest.mark.parametrize("entry, bad", cases(NOT_CALLABLE_ENTRIES, {"number": 3.0, "string": "f", "none": None}))
def test_a_callback_argument_must_be_callable(entry, bad):
    with pytest.raises(TypeError, match=rf"{re.escape(entry.where)}: .*'{entry.argument}'.* must be (a )?callable"):
        entry.call(bad)


# ================================================= valid real input is accepted, not refused
REAL_ENTRIES = [  # entry.call(v) with v = (a, b, c): three real numbers in one array argument
    Entry("SE2.exp", "xi", lambda v: SE2.exp(v).parameters),
    Entry("right_jacobian", "xi", lambda v: se2.right_jacobian(v)),
    Entry("right_jacobian_inverse", "xi", lambda v: se2.right_jacobian_inverse(v)),
    Entry("SE2.rplus", "tau", lambda v: GOOD.rplus(v).parameters),
    Entry("velocity_field", "xi_b", lambda v: velocities.velocity_field(GOOD, v, [1.0, -1.0])),
    Entry("instantaneous_centre", "xi_b", lambda v: velocities.instantaneous_centre(GOOD, v)),
    Entry("body_velocity", "g_dot", lambda v: velocities.body_velocity(GOOD, v)),
    Entry("torus_point", "q", lambda v: manifolds.torus_point(v[:2])),
    Entry("transition_map", "x", lambda v: manifolds.transition_map(NORTH, SOUTH, v[:2])),
    Entry("serpenoid_gait", "offset", lambda v: geomech.serpenoid_gait(3, 0.5, 1.0, offset=v).coefficients),
]
REAL_FORMS = {
    "fractions": [Fraction(1, 2), Fraction(-1, 4), Fraction(3, 4)],
    "python_ints": [1, -2, 3],
    "numpy_ints": np.array([1, -2, 3], dtype=np.int64),
    "float32": np.array([0.5, -0.25, 0.75], dtype=np.float32),
    "mixed_objects": np.array([Fraction(1, 2), np.float64(-0.25), 3 // 4 + 0.75], dtype=object),
}


@pytest.mark.parametrize("entry, form", cases(REAL_ENTRIES, REAL_FORMS))
def test_real_numbers_of_every_kind_give_the_float_result(entry, form):
    as_floats = [float(v) for v in form]
    np.testing.assert_array_equal(entry.call(form), entry.call(as_floats))


def test_python_ints_beyond_int64_are_accepted_when_a_float_holds_them():
    big = 10**20   # beyond int64 (numpy makes an object array of it)
    np.testing.assert_array_equal(velocities.g_dot_from_body(SE2.identity(), [big, 0, 0]), [1e20, 0.0, 0.0])
    np.testing.assert_array_equal(manifolds.wrap_angle(10**20), manifolds.wrap_angle(1e20))


# ============================================= the rest of SE2's own checks (structure, actions)
@pytest.mark.parametrize(
    "call, exc, pattern",
    [
        (lambda: SE2.from_xy_theta(1.0, 2.0), TypeError, r"either x, y and theta"),
        (lambda: SE2.from_matrix(np.diag([2.0, 1.0, 1.0])), ValueError, r"not a rigid motion: its rotation block is not orthonormal"),
        (lambda: SE2.from_matrix(np.diag([1.0, -1.0, 1.0])), ValueError, r"determinant -1"),
        (lambda: SE2.from_matrix(np.array([[1, 0, 0], [0, 1, 0], [0.1, 0, 1.0]])), ValueError, r"last row must be \(0, 0, 1\)"),
        (lambda: SE2.from_matrix(np.eye(2)), ValueError, r"'matrix' must have shape \(\.\.\., 3, 3\)"),
        (lambda: SE2([1.0, 1.0, 0.0, 0.0]), ValueError, r"unit \(cos, sin\) pair"),
        (lambda: GOOD @ np.zeros(3), ValueError, r"'points' must have shape \(\.\.\., 2\)"),
        (lambda: SE2.identity((3,)) @ SE2.identity((4,)), ValueError, r"'g' has batch shape \(3,\), 'h' has batch shape \(4,\)"),
        (lambda: SE2.identity((3,)) @ np.zeros((4, 2)), ValueError, r"'points' has batch shape \(4,\)"),
        (lambda: np.zeros(2) @ GOOD, TypeError, r"cannot act on an SE2 from the left"),
        (lambda: GOOD == GOOD, TypeError, r"allclose"),
        (lambda: geomech.vee(np.eye(3)), ValueError, r"'matrix' is not in se\(2\)"),
        (lambda: SE2.stack([]), TypeError, r"non-empty sequence of SE2"),
        (lambda: SE2.concatenate([SE2.identity((2, 3)), SE2.identity((2, 4))]), ValueError,
         r"SE2.concatenate: the elements' batch shapes must agree except along axis 0, got \[\(2, 3\), \(2, 4\)\]"),
        (lambda: SE2.concatenate([SE2.identity(2), SE2.identity((2, 1))]), ValueError, r"must agree except along axis 0"),
        (lambda: SE2.identity(6).reshape(4, 2), ValueError, r"SE2.reshape: argument 'shape' \(4, 2\) does not fit batch shape \(6,\)"),
        (lambda: SE2.identity(6).reshape("a"), ValueError, r"SE2.reshape: argument 'shape'"),
        (lambda: np.asarray(GOOD), TypeError, r"an SE2 is not an array: use g.parameters .*g.as_matrix\(\)"),
        (lambda: np.array([GOOD, GOOD]), TypeError, r"an SE2 is not an array"),
        (lambda: se2.interpolate(GOOD, GOOD, [np.nan]), ValueError, r"interpolate: argument 's' contains 1 non-finite"),
        (lambda: se2.interpolate(GOOD, GOOD, 1j), TypeError, r"interpolate: argument 's' must be a real numeric array"),
        (lambda: velocities.transport(GOOD, XI, GOOD, side="up"), ValueError, r"transport: argument 'side' must be 'left' or 'right'"),
        (lambda: manifolds.StereographicChart("east"), ValueError, r"'pole' must be 'north' or 'south'"),
        (lambda: manifolds.SphericalChart(np.diag([1.0, 1.0, -1.0])), ValueError, r"'frame' must be a rotation"),
        (lambda: manifolds.torus_point([0.0, 0.0], major=1.0, minor=2.0), ValueError, r"minor < major"),
        (lambda: manifolds.torus_angles([0.0, 0.0, 5.0]), ValueError, r"'p' has 1 point\(s\) that do not lie on the torus"),
        (lambda: NORTH.coordinates([0.0, 0.0, 1.0]), ValueError, r"'p' has 1 point\(s\) outside the domain U of chart 'sigma_N'"),
        (lambda: manifolds.transition_map(NORTH, SOUTH, [0.0, 0.0]), ValueError, r"outside the overlap"),
        (lambda: manifolds.bundle_projection([1.0, 2.0, 3.0], 2), ValueError, r"'w' must have shape \(\.\.\., 4\)"),
    ],
    ids=lambda v: None,
)
def test_structural_checks_give_a_clear_message(call, exc, pattern):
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
