"""geomech_book.demos.exponential and geomech_book.demos.exponential_symbolic: the series, subgroups, velocities.

Numeric results are checked against the closed form ``SE2.exp``, against a 50-digit mpmath
reference, against sympy (``geomech_book.demos.exponential_symbolic``), and against the group laws they
must satisfy; bad input must raise an exception naming the argument.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
import sympy as sp

from geomech import SE2, body_velocity, hat, spatial_velocity, vee
from geomech_book.demos import exponential as exponential_demos
from geomech_book.demos import exponential_symbolic
from geomech import symbolic

from conftest import ATOL, RTOL, SAMPLERS, assert_se2_close, sample_se2, sample_twist


# ----------------------------------------------------------------------------- the series
@pytest.mark.parametrize("kind", SAMPLERS)
def test_series_converges_to_the_closed_form(kind, rng):
    xi = sample_twist(kind, rng)
    np.testing.assert_allclose(exponential_demos.exp_series(xi, 60), SE2.exp(xi).as_matrix(), rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("kind", SAMPLERS)
def test_each_term_is_the_next_power_over_factorial(kind, rng):
    xi = sample_twist(kind, rng, 6)
    for n in (1, 2, 5, 9):
        diff = exponential_demos.exp_series(xi, n + 1) - exponential_demos.exp_series(xi, n)
        expected = np.stack([np.linalg.matrix_power(m, n) for m in hat(xi)]) / math.factorial(n)
        np.testing.assert_allclose(diff, expected, rtol=1e-12, atol=1e-14)


def test_first_partial_sums():
    xi = np.array([0.3, -1.2, 0.7])
    np.testing.assert_array_equal(exponential_demos.exp_series(xi, 1), np.eye(3))
    np.testing.assert_array_equal(exponential_demos.exp_series(xi, 2), np.eye(3) + hat(xi))
    # a pure translation: hat(xi)^2 = 0, so two terms are exact
    v = np.array([2.0, -1.0, 0.0])
    np.testing.assert_allclose(exponential_demos.exp_series(v, 2), SE2.exp(v).as_matrix(), atol=1e-15)


def test_series_is_batched():
    xi = np.arange(24.0).reshape(2, 4, 3) / 10.0
    out = exponential_demos.exp_series(xi, 7)
    assert out.shape == (2, 4, 3, 3)
    np.testing.assert_allclose(out[1, 2], exponential_demos.exp_series(xi[1, 2], 7))


def test_series_errors_fall_to_rounding_level():
    xi = np.array([1.5, 0.3, 1.6])
    err = exponential_demos.exp_series_errors(xi, 30)
    assert err.shape == (30,)
    for n in (1, 4, 13):
        assert err[n - 1] == pytest.approx(np.abs(exponential_demos.exp_series(xi, n) - SE2.exp(xi).as_matrix()).max())
    assert err[0] > 0.5 and err[-1] < 1e-14
    assert np.all(np.diff(err[2:20]) < 0)  # monotone once the terms decrease
    assert exponential_demos.exp_series_errors(np.zeros((3, 3)), 4).shape == (3, 4)


def test_numeric_series_equals_the_symbolic_series():
    a, b, w = sp.symbols("a b w", real=True)
    sym = exponential_symbolic.exp_series((a, b, w), 6)
    values = {a: 0.4, b: -1.1, w: 0.9}
    np.testing.assert_allclose(np.array(sym.subs(values), dtype=float),
                               exponential_demos.exp_series([0.4, -1.1, 0.9], 6), rtol=1e-14, atol=1e-15)


def test_symbolic_closed_form_has_the_series_as_its_taylor_polynomial():
    xi = sp.symbols("a b w", real=True)
    diff = exponential_symbolic.exp_taylor(xi, 4) - exponential_symbolic.exp_series(xi, 5, exponential_symbolic.t)
    assert symbolic.simplify_matrix(diff) == sp.zeros(3, 3)


@pytest.mark.parametrize(
    "n_terms, exc, match",
    [(0, ValueError, "'n_terms' must be at least 1"), (2.5, TypeError, "'n_terms' must be an integer"),
     (True, TypeError, "'n_terms' must be an integer"), ("3", TypeError, "'n_terms' must be an integer")],
)
def test_series_rejects_bad_n_terms(n_terms, exc, match):
    with pytest.raises(exc, match=match):
        exponential_demos.exp_series([1.0, 0.0, 0.0], n_terms)


def test_series_rejects_bad_twists():
    with pytest.raises(ValueError, match="'xi' must have shape"):
        exponential_demos.exp_series([1.0, 0.0], 3)
    with pytest.raises(ValueError, match="'xi' contains 1 non-finite"):
        exponential_demos.exp_series([1.0, np.nan, 0.0], 3)
    with pytest.raises(ValueError, match="'n_max' must be at least 1"):
        exponential_demos.exp_series_errors([1.0, 0.0, 0.0], 0)


# ----------------------------------------------------------------------------- omega -> 0
def test_reference_agrees_with_the_closed_form(rng):
    xi = np.vstack([sample_twist("uniform", rng, 12), sample_twist("edge", rng, 12)])
    np.testing.assert_allclose(exponential_demos.exp_reference(xi), SE2.exp(xi).xy_theta(), rtol=1e-14, atol=1e-15)


def test_printed_closed_form_is_right_for_moderate_omega(rng):
    xi = sample_twist("uniform", rng)
    xi[:, 2] = np.where(np.abs(xi[:, 2]) < 0.1, 0.5, xi[:, 2])
    np.testing.assert_allclose(exponential_demos.exp_closed_form_printed(xi), SE2.exp(xi).xy_theta(), rtol=1e-12, atol=1e-12)


def test_printed_closed_form_cancels_catastrophically_but_exp_does_not():
    omegas = np.array([1e-4, 1e-6, 1e-7, 1e-9, 1e-12])
    xi = np.column_stack([np.ones(5), np.zeros(5), omegas])
    ref_y = exponential_demos.exp_reference(xi)[:, 1]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # evaluating the printed form must not warn
        printed_y = exponential_demos.exp_closed_form_printed(xi)[:, 1]
        nan = exponential_demos.exp_closed_form_printed([1.0, 0.0, 0.0])
    rel_printed = np.abs(printed_y - ref_y) / ref_y
    rel_lib = np.abs(SE2.exp(xi).translation()[:, 1] - ref_y) / ref_y
    assert np.all(rel_lib < 1e-15)
    assert rel_printed[0] > 1e-10                  # already 1e-16/omega^2 at 1e-4
    np.testing.assert_array_equal(rel_printed[-2:], 1.0)  # y = 0: 100 % wrong below 1e-8
    assert np.isnan(nan[0]) and np.isnan(nan[1]) and nan[2] == 0.0


def test_exp_tends_to_a_translation_as_omega_tends_to_zero():
    v = np.array([1.3, -0.4])
    for w in (1e-3, 1e-6, 1e-9, 0.0):
        g = SE2.exp([v[0], v[1], w])
        # exp((v, w)) = (V(w) v, w), V(w) = I + w J / 2 + O(w^2)
        np.testing.assert_allclose(g.translation(), v + 0.5 * w * np.array([-v[1], v[0]]), atol=2 * w**2 + 1e-16)
    a, b, w = sp.symbols("a b w", real=True)
    limit = symbolic.exp_limit_omega_zero((a, b, w))
    assert limit == sp.Matrix([[1, 0, a], [0, 1, b], [0, 0, 1]])


def test_reference_rejects_low_precision():
    with pytest.raises(ValueError, match="'digits' must be an integer >= 20"):
        exponential_demos.exp_reference([1.0, 0.0, 0.0], digits=10)


# ----------------------------------------------------------------------------- subgroups
def test_subgroup_is_a_one_parameter_group(rng):
    xi = rng.normal(size=3)
    s, t = 0.37, -1.21
    g = exponential_demos.one_parameter_subgroup(xi, [s, t, s + t])
    assert_se2_close(g[0] @ g[1], g[2])
    assert exponential_demos.one_parameter_subgroup(xi, 0.0).allclose(SE2.identity())
    h = 1e-6
    d = (exponential_demos.one_parameter_subgroup(xi, h).as_matrix() - exponential_demos.one_parameter_subgroup(xi, -h).as_matrix()) / (2 * h)
    np.testing.assert_allclose(vee(d, atol=1e-8), xi, atol=1e-8)  # it leaves e with velocity xi
    g0 = SE2.from_xy_theta(1.0, -2.0, 0.3)
    assert_se2_close(exponential_demos.one_parameter_subgroup(xi, [0.5], start=g0)[0], g0 @ SE2.exp(0.5 * xi))


@pytest.mark.parametrize("kind", SAMPLERS)
def test_subgroup_runs_on_its_circle(kind, rng):
    for xi in sample_twist(kind, rng, 8):
        if abs(xi[2]) < 1e-6:
            continue
        circle = exponential_demos.subgroup_circle(xi)
        t = np.linspace(-3.0, 3.0, 13)
        g = exponential_demos.one_parameter_subgroup(xi, t)
        dist = np.linalg.norm(g.translation() - circle.centre, axis=-1)
        np.testing.assert_allclose(dist, circle.radius, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(g @ circle.centre, np.tile(circle.centre, (13, 1)), rtol=1e-9, atol=1e-9)
        assert circle.radius == pytest.approx(np.hypot(xi[0], xi[1]) / abs(xi[2]))


def test_subgroup_circle_formula_and_start(rng):
    c = exponential_demos.subgroup_circle([1.0, 0.0, 0.5])
    np.testing.assert_array_equal(c.centre, [0.0, 2.0])
    assert c.radius == 2.0
    xi = np.array([0.8, -0.3, -1.7])
    g0 = sample_se2("uniform", rng, 1)[0]
    moved = exponential_demos.subgroup_circle(xi, start=g0)
    pts = exponential_demos.one_parameter_subgroup(xi, np.linspace(0, 4, 9), start=g0).translation()
    np.testing.assert_allclose(np.linalg.norm(pts - moved.centre, axis=-1), moved.radius, rtol=1e-12)
    np.testing.assert_allclose(moved.centre, g0 @ exponential_demos.subgroup_circle(xi).centre)


def test_subgroup_circle_matches_the_symbolic_fixed_point():
    a, b, w = sp.symbols("a b w", real=True)
    p = exponential_symbolic.fixed_point((a, b, w))
    xi = (0.7, -1.9, 2.3)
    np.testing.assert_allclose(np.array(p.subs(dict(zip((a, b, w), xi))), dtype=float).ravel(),
                               exponential_demos.subgroup_circle(xi).centre, rtol=1e-15)
    with pytest.raises(ValueError, match="no unique fixed point"):
        exponential_symbolic.fixed_point((a, b, 0))


def test_straight_lines_have_no_circle():
    assert exponential_demos.subgroup_circle([1.0, 2.0, 0.0]) is None
    assert exponential_demos.subgroup_circle([1.0, 2.0, 1e-10], atol=1e-9) is None
    batch = exponential_demos.subgroup_circle([[1.0, 0.0, 0.0], [1.0, 0.0, 0.5]])
    assert np.all(np.isnan(batch.centre[0])) and batch.radius[0] == np.inf
    np.testing.assert_allclose(batch.centre[1], [0.0, 2.0])
    g = exponential_demos.one_parameter_subgroup([1.0, 2.0, 0.0], np.linspace(0, 1, 5))
    np.testing.assert_allclose(g.translation(), np.outer(np.linspace(0, 1, 5), [1.0, 2.0]), atol=1e-15)


def test_subgroup_functions_reject_bad_input():
    with pytest.raises(ValueError, match="'xi' must have shape"):
        exponential_demos.subgroup_circle([1.0, 2.0])
    with pytest.raises(ValueError, match="'atol' must be a finite number >= 0"):
        exponential_demos.subgroup_circle([1.0, 2.0, 3.0], atol=-1.0)
    with pytest.raises(TypeError, match="'start' must be a single SE2"):
        exponential_demos.subgroup_circle([1.0, 2.0, 3.0], start=np.eye(3))
    with pytest.raises(ValueError, match=r"'xi' must have shape \(3,\)"):
        exponential_demos.one_parameter_subgroup(np.zeros((2, 3)), [0.0])
    with pytest.raises(ValueError, match="'t' contains"):
        exponential_demos.one_parameter_subgroup([1.0, 0.0, 0.0], [np.inf])
    with pytest.raises(TypeError, match="'start' must be an SE2 or None, got ndarray"):
        exponential_demos.one_parameter_subgroup([1.0, 0.0, 0.0], [0.0], start=np.eye(3))


def test_subgroup_from_a_batch_of_starts(rng):
    """A batch of starts (4, 1) against times (5,): the (4, 5) poses start_i exp(t_j xi), paper eq. (43)."""
    xi, t = np.array([0.8, -0.3, 1.7]), np.linspace(-1.0, 2.0, 5)
    starts = sample_se2("uniform", rng, 4)
    g = exponential_demos.one_parameter_subgroup(xi, t, start=starts[:, None])
    assert g.batch_shape == (4, 5)
    for i in range(4):
        for j in range(5):
            assert_se2_close(g[i, j], starts[i] @ SE2.exp(t[j] * xi))


# ----------------------------------------------------------------------------- velocities
def test_log_scheme_is_exact_for_constant_velocity(rng):
    xi = np.array([0.9, -0.4, 1.3])
    g0 = sample_se2("uniform", rng, 1)[0]
    poses = exponential_demos.one_parameter_subgroup(xi, np.arange(8) * 0.2, start=g0)
    k, body = exponential_demos.velocity_from_samples(poses, 0.2, "body", "log")
    np.testing.assert_array_equal(k, np.arange(7))
    np.testing.assert_allclose(body, np.tile(xi, (7, 1)), atol=1e-12)
    # constant body velocity => constant spatial velocity Ad_g0 xi (paper eqs. (38)-(39))
    _, spatial = exponential_demos.velocity_from_samples(poses, 0.2, "spatial", "log")
    np.testing.assert_allclose(spatial, np.tile(g0.adjoint() @ xi, (7, 1)), atol=1e-11)


@pytest.mark.parametrize("frame", ["body", "spatial"])
def test_difference_quotients_converge_at_their_order(frame):
    t0 = 0.8
    g, rates = exponential_demos.wavy_trajectory(t0)
    exact = body_velocity(g, rates) if frame == "body" else spatial_velocity(g, rates)
    errs = {}
    for dt in (1e-2, 5e-3):
        poses, _ = exponential_demos.wavy_trajectory(t0 + np.array([-dt, 0.0, dt]))
        for scheme in ("forward", "central", "log"):
            k, est = exponential_demos.velocity_from_samples(poses, dt, frame, scheme)
            errs[scheme, dt] = np.abs(est[list(k).index(1)] - exact).max()
    assert errs["forward", 1e-2] / errs["forward", 5e-3] == pytest.approx(2.0, rel=0.05)
    assert errs["log", 1e-2] / errs["log", 5e-3] == pytest.approx(2.0, rel=0.05)
    assert errs["central", 1e-2] / errs["central", 5e-3] == pytest.approx(4.0, rel=0.05)
    assert errs["central", 5e-3] < 1e-3


def test_wavy_trajectory_rates_are_its_derivative():
    t = np.linspace(0.0, 3.0, 7)
    h = 1e-6
    _, rates = exponential_demos.wavy_trajectory(t)
    plus, _ = exponential_demos.wavy_trajectory(t + h)
    minus, _ = exponential_demos.wavy_trajectory(t - h)
    np.testing.assert_allclose((plus.xy_theta() - minus.xy_theta()) / (2 * h), rates, atol=1e-8)


def test_project_and_apply_matrix(rng):
    xi = sample_twist("uniform", rng)
    np.testing.assert_allclose(exponential_demos.project_to_se2(hat(xi)), vee(hat(xi)))
    g = sample_se2("uniform", rng, 1)[0]
    pts = rng.normal(size=(5, 2))
    np.testing.assert_allclose(exponential_demos.apply_matrix(g.as_matrix(), pts), g @ pts, rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError, match=r"'matrix' must have shape \(3, 3\)"):
        exponential_demos.apply_matrix(np.zeros((2, 3, 3)), pts)


def test_velocity_from_samples_rejects_bad_input():
    poses = exponential_demos.one_parameter_subgroup([1.0, 0.0, 1.0], np.linspace(0, 1, 5))
    with pytest.raises(TypeError, match="'poses' must be an SE2"):
        exponential_demos.velocity_from_samples(np.zeros((5, 3)), 0.1)
    with pytest.raises(ValueError, match="'frame' must be one of"):
        exponential_demos.velocity_from_samples(poses, 0.1, frame="world")
    with pytest.raises(ValueError, match="'scheme' must be one of"):
        exponential_demos.velocity_from_samples(poses, 0.1, scheme="backward")
    with pytest.raises(ValueError, match="'dt' must be one positive number"):
        exponential_demos.velocity_from_samples(poses, 0.0)
    with pytest.raises(ValueError, match="'dt' must be one positive number"):
        exponential_demos.velocity_from_samples(poses, [0.1, 0.2])
    with pytest.raises(ValueError, match="at least 3 samples"):
        exponential_demos.velocity_from_samples(poses[:2], 0.1, scheme="central")


# ----------------------------------------------------------------------------- symbolic
def test_limits_of_the_difference_quotients_are_body_and_spatial_velocity():
    assert symbolic.simplify_matrix(exponential_symbolic.group_velocity("right") - symbolic.hat(symbolic.body_velocity(exponential_symbolic.POSE, exponential_symbolic.RATES))) == sp.zeros(3, 3)
    assert symbolic.simplify_matrix(exponential_symbolic.group_velocity("left") - symbolic.hat(symbolic.spatial_velocity(exponential_symbolic.POSE, exponential_symbolic.RATES))) == sp.zeros(3, 3)
    # and numerically, against the library
    values = dict(zip(exponential_symbolic.POSE + exponential_symbolic.RATES, (0.3, -1.2, 2.1, 0.7, 0.2, -1.4)))
    g = SE2.from_xy_theta(0.3, -1.2, 2.1)
    for side, fn in (("right", body_velocity), ("left", spatial_velocity)):
        sym = np.array(exponential_symbolic.group_velocity(side).subs(values), dtype=float)
        np.testing.assert_allclose(vee(sym), fn(g, [0.7, 0.2, -1.4]), rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError, match="'side' must be 'right' or 'left'"):
        exponential_symbolic.group_velocity("up")


@pytest.mark.parametrize("side", ["right", "left"])
def test_the_group_velocity_is_sympys_limit_of_the_difference_quotient(side):
    """group_velocity takes the limit of paper eq. (29) as a derivative at delta_t = 0: sympy's limit agrees."""
    quotient = exponential_symbolic.difference_quotient(side)
    by_limit = symbolic.simplify_matrix(quotient.applyfunc(lambda e: sp.limit(e, exponential_symbolic.dt, 0)))
    assert by_limit == exponential_symbolic.group_velocity(side)


def test_basis_is_the_first_order_taylor_term_at_the_identity():
    E = exponential_symbolic.basis()
    xi = sp.symbols("a b w", real=True)
    assert sum((e * c for e, c in zip(E, xi)), sp.zeros(3, 3)) == symbolic.hat(xi)
    d = sp.symbols("d_x d_y d_theta", real=True)
    assert exponential_symbolic.first_order_expansion(d) == sp.eye(3) + symbolic.hat(d)


def test_constant_velocity_motions_solve_their_kinematic_equations():
    xi = sp.symbols("a b w", real=True)
    g0 = symbolic.se2_matrix(*sp.symbols("p q r", real=True))
    right = exponential_symbolic.constant_velocity_motion(xi, g0, "right")
    left = exponential_symbolic.constant_velocity_motion(xi, g0, "left")
    assert symbolic.simplify_matrix(right.diff(exponential_symbolic.t) - right * symbolic.hat(xi)) == sp.zeros(3, 3)
    assert symbolic.simplify_matrix(left.diff(exponential_symbolic.t) - symbolic.hat(xi) * left) == sp.zeros(3, 3)


def test_increments_along_a_curve_have_the_velocity_as_limit():
    xi = sp.symbols("a b w", real=True)
    inc = exponential_symbolic.increments_along_curve(xi)
    assert [sp.limit(d / exponential_symbolic.dt, exponential_symbolic.dt, 0) for d in inc] == list(xi)
    assert [sp.limit(d, exponential_symbolic.dt, 0) for d in inc] == [0, 0, 0]


# ----------------------------------------------------------------------------- errata records
def test_records_of_this_chapter_have_the_recorded_verdicts():
    from geomech_book.paper import exponential as paper_exponential
    from geomech_book import errata
    from geomech_book import paper

    wrong = set()
    for number in paper_exponential.NUMBERS:
        eq = paper.get(number)
        v = errata.check(eq)
        assert v.matches == eq.expects_match, (number, v)
        if not v.matches:
            wrong.add(number)
    assert wrong == {"(30)", "(31)", "(32)", "(33)", "(A3)", "(A4)", "(A5)"}
