"""Gait design: the gradient of the first-order objective, and the optimizer's promises.

The optimum is at least as good as every start, meets its constraints at a dense resampling,
its objective is confirmed by an independent, finer simulation, and it is reproducible from
a seed. The runs are small (order 1, coarse samples, few iterations) to keep the tests fast.
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

import geomech
from geomech.locomotion import connection_fields
from geomech.locomotion.gait_design import OBJECTIVES, default_start, design_gait, first_order_objective, path_length

SNAKE = geomech.KinematicSnake.paper()
LIMIT, MARGIN = math.radians(40.0), math.radians(5.0)
SMALL = dict(order=1, samples=64, iterations=15, refine=3, starts=2, seed=1)
# an order-2 gait below the diagonal, clockwise, far from the singular set
GAIT = geomech.FourierGait([[0.45, 0.2, 0.03, 0.02, -0.01], [-0.4, 0.02, -0.18, 0.01, 0.03]], 2 * np.pi)


# snakes with three wheels and three or four joints (the longer-snakes chapter's), and gaits on one side of D = 0
LONGER = {4: geomech.KinematicSnake([1.0] * 4, wheels=(1, 2, 4)), 5: geomech.KinematicSnake([1.0] * 5, wheels=(1, 3, 5))}
LONGER_GAIT = {n: geomech.FourierGait(np.pad(default_start(n - 1, math.radians(60)).coefficients, ((0, 0), (0, 2)))
                                      + 0.02 * np.random.default_rng(n).standard_normal((n - 1, 5)), 2 * np.pi)
               for n in LONGER}


@pytest.fixture(scope="module")
def designs():
    return {objective: design_gait(SNAKE, objective, **SMALL) for objective in OBJECTIVES}


@pytest.mark.parametrize("objective", OBJECTIVES)
def test_gradient_matches_finite_differences(objective):
    value, grad = first_order_objective(SNAKE, GAIT, objective)
    h, c = 1e-5, np.asarray(GAIT.coefficients)
    numeric = np.zeros_like(c)
    for idx in np.ndindex(c.shape):
        e = np.zeros_like(c)
        e[idx] = h
        plus = first_order_objective(SNAKE, geomech.FourierGait(c + e, GAIT.period), objective)[0]
        minus = first_order_objective(SNAKE, geomech.FourierGait(c - e, GAIT.period), objective)[0]
        numeric[idx] = (plus - minus) / (2 * h)
    np.testing.assert_allclose(grad, numeric, rtol=1e-6, atol=1e-8 * np.abs(numeric).max())


@pytest.mark.parametrize("n", sorted(LONGER))
@pytest.mark.parametrize("objective", OBJECTIVES)
def test_gradient_for_more_joints_matches_finite_differences(n, objective):
    snake, gait = LONGER[n], LONGER_GAIT[n]
    value, grad = first_order_objective(snake, gait, objective, samples=64)
    assert grad.shape == (n - 1, 5) and np.isfinite(value)
    h, c = 1e-5, np.asarray(gait.coefficients)
    numeric = np.zeros_like(c)
    for idx in np.ndindex(c.shape):
        e = np.zeros_like(c)
        e[idx] = h
        numeric[idx] = (first_order_objective(snake, geomech.FourierGait(c + e, gait.period), objective, samples=64)[0]
                        - first_order_objective(snake, geomech.FourierGait(c - e, gait.period), objective,
                                                samples=64)[0]) / (2 * h)
    np.testing.assert_allclose(grad, numeric, rtol=1e-6, atol=1e-8 * np.abs(numeric).max())


def test_default_start_for_two_joints_is_the_clockwise_circle_and_longer_snakes_stay_on_one_side():
    np.testing.assert_array_equal(default_start(2, 0.8).coefficients, [[0.4, 0.2, 0.0], [-0.4, 0.0, -0.2]])
    t = np.linspace(0.0, 2 * np.pi, 256, endpoint=False)
    for snake in LONGER.values():
        gait = default_start(snake.n_joints, math.radians(40))
        D = snake.constraint_determinant(gait.alpha(t))
        assert np.all(D > 0) and snake.simulate(gait, steps_per_period=64).net_displacement()[0] > 0.1


@pytest.fixture(scope="module")
def longer_designs():
    return {n: design_gait(LONGER[n], order=1, limit=math.radians(50), samples=32, iterations=8, refine=2, starts=2,
                           seed=3, steps_per_period=48) for n in LONGER}


@pytest.mark.parametrize("n", sorted(LONGER))
def test_longer_snake_optimum_beats_its_start_meets_its_constraints_and_is_confirmed(longer_designs, n):
    d, snake, limit = longer_designs[n], LONGER[n], math.radians(50)
    assert d.gait.coefficients.shape == (n - 1, 3)
    assert d.value >= d.start_values.max() and d.value > 1.5 * d.start_values.max()
    alpha = d.gait.alpha(np.linspace(0.0, d.gait.period, 2048))
    assert np.abs(alpha).max() <= limit and d.limit_margin >= 0
    assert connection_fields.distance_to_singular_set(snake, alpha).min() >= 0.99 * MARGIN
    assert np.all(snake.constraint_determinant(alpha) > 0) and len(geomech.check_gait(snake, d.gait).crossings) == 0
    net = snake.simulate(d.gait, steps_per_period=512).net_displacement()  # independent, finer
    np.testing.assert_allclose(d.net, net, atol=1e-4 * np.abs(net).max())
    assert d.value == pytest.approx(net[0], rel=1e-4)


def test_longer_snake_design_is_reproducible_from_a_seed():
    kw = dict(order=1, limit=math.radians(50), samples=16, iterations=3, refine=1, starts=2, steps_per_period=32)
    a, b = design_gait(LONGER[5], seed=4, **kw), design_gait(LONGER[5], seed=4, **kw)
    np.testing.assert_array_equal(a.gait.coefficients, b.gait.coefficients)
    np.testing.assert_array_equal(a.history, b.history)


def test_first_order_objective_is_the_stokes_estimate():
    comparison = connection_fields.stokes_comparison(SNAKE, GAIT)
    value, _ = first_order_objective(SNAKE, GAIT, "displacement", "x")
    assert value == pytest.approx(comparison.line_integral[0], rel=1e-10)
    assert value == pytest.approx(comparison.height_integral[0], rel=1e-8)
    rotation, _ = first_order_objective(SNAKE, GAIT, "displacement", "theta")  # exact for the rotation
    assert rotation == pytest.approx(SNAKE.simulate(GAIT).net_displacement()[2], abs=1e-10)
    efficiency, _ = first_order_objective(SNAKE, GAIT, "efficiency")
    assert efficiency == pytest.approx(value / path_length(GAIT), rel=1e-10)


def test_path_length_of_a_circle():
    assert path_length(geomech.EllipseGait([0.2, -0.3], [0.25, 0.25])) == pytest.approx(2 * np.pi * 0.25, rel=1e-12)


@pytest.mark.parametrize("objective", OBJECTIVES)
def test_optimum_is_at_least_as_good_as_every_start_and_every_feasible_iterate(designs, objective):
    d = designs[objective]
    assert d.start_values.shape == (SMALL["starts"],)
    assert d.value >= d.start_values.max()
    assert d.value == np.nanmax(d.history[d.feasible])
    assert d.value > 5 * d.start_values.max()  # the optimizer does move (from a small circle)
    assert d.history.shape == d.estimates.shape == d.feasible.shape and 0 < d.refined_from < len(d.history)
    assert isinstance(d.message, str) and "first-order stage" in d.message


def test_the_start_is_the_initial_gait_without_perturbation():
    initial = geomech.FourierGait([[0.35, 0.15, 0.0], [-0.35, 0.0, -0.15]], 2 * np.pi)
    d = design_gait(SNAKE, initial=initial, order=1, samples=32, iterations=3, refine=0, perturbation=0)
    start = SNAKE.simulate(initial, steps_per_period=64).net_displacement()[0]
    assert d.start_values[0] == pytest.approx(start, rel=1e-12) and d.value >= start
    assert d.success[1] is None and isinstance(d.success[0], bool) and "simulated stage" not in d.message


@pytest.mark.parametrize("objective", OBJECTIVES)
def test_constraints_are_met_at_a_dense_resampling(designs, objective):
    d = designs[objective]
    t = np.linspace(0.0, d.gait.period, 4096)
    alpha = d.gait.alpha(t)
    assert np.abs(alpha).max() <= LIMIT and d.limit_margin >= 0  # exactly, by Riesz's lemma
    distance = connection_fields.distance_to_singular_set(SNAKE, alpha)
    assert distance.min() >= 0.99 * MARGIN and d.singular_margin >= -0.01 * MARGIN  # between samples: within 1 %
    assert np.all(SNAKE.constraint_determinant(alpha) > 0)  # one side: it never crosses D = 0
    assert check_crossings(d.gait) == 0


def check_crossings(gait) -> int:
    return len(geomech.check_gait(SNAKE, gait).crossings)


@pytest.mark.parametrize("objective", OBJECTIVES)
def test_objective_is_confirmed_by_an_independent_finer_simulation(designs, objective):
    d = designs[objective]
    net = SNAKE.simulate(d.gait, steps_per_period=512).net_displacement()
    np.testing.assert_allclose(d.net, net, atol=1e-5 * np.abs(net).max())
    expected = net[0] / path_length(d.gait, 4096) if objective == "efficiency" else net[0]
    assert d.value == pytest.approx(expected, rel=1e-5)


def test_each_optimum_beats_the_other_at_its_own_objective(designs):
    disp, eff = designs["displacement"], designs["efficiency"]
    assert disp.net[0] > eff.net[0]
    assert eff.value > disp.net[0] / path_length(disp.gait)


def test_reproducible_from_a_seed():
    kw = dict(order=1, samples=32, iterations=6, refine=2, starts=2, perturbation=0.05)
    a, b = design_gait(SNAKE, seed=7, **kw), design_gait(SNAKE, seed=7, **kw)
    np.testing.assert_array_equal(a.gait.coefficients, b.gait.coefficients)
    np.testing.assert_array_equal(a.history, b.history)
    np.testing.assert_array_equal(a.start_values, b.start_values)
    c = design_gait(SNAKE, seed=8, **kw)
    assert not np.array_equal(a.start_values, c.start_values)


def test_a_higher_order_does_at_least_as_well_as_its_lower_order_start():
    low = design_gait(SNAKE, order=1, samples=32, iterations=10, refine=0, perturbation=0)
    high = design_gait(SNAKE, order=2, initial=low.gait, samples=32, iterations=10, refine=0, perturbation=0)
    assert high.gait.n_harmonics == 2 and high.value >= low.value - 1e-6  # the start re-simulated at 32 samples


def test_importing_the_module_does_not_import_scipy():
    code = "import sys, geomech.locomotion.gait_design; print('scipy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_without_scipy_the_error_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "scipy.optimize", None)
    with pytest.raises(ImportError, match="pip install scipy"):
        design_gait(SNAKE)


ELLIPSE = geomech.EllipseGait([0.3, -0.3], [0.1, 0.1])
BAD = [
    (lambda: design_gait("snake"), TypeError, "design_gait: argument 'snake'"),
    (lambda: design_gait(SNAKE, "speed"), ValueError, "design_gait: argument 'objective' must be one of"),
    (lambda: design_gait(SNAKE, order=0), ValueError, "design_gait: argument 'order' must be an integer >= 1"),
    (lambda: design_gait(SNAKE, order=1.5), TypeError, "design_gait: argument 'order' must be an integer"),
    (lambda: design_gait(SNAKE, limit=4.0), ValueError, "design_gait: argument 'limit' must be below pi"),
    (lambda: design_gait(SNAKE, limit=-1.0), ValueError, "design_gait: argument 'limit' must be a positive number"),
    (lambda: design_gait(SNAKE, margin=-0.1), ValueError, "design_gait: argument 'margin' must be a finite number >= 0"),
    (lambda: design_gait(SNAKE, component="z"), ValueError, "design_gait: argument 'component' must be one of"),
    (lambda: design_gait(SNAKE, initial=ELLIPSE), TypeError, "design_gait: argument 'initial' must be a FourierGait"),
    (lambda: design_gait(SNAKE, order=1, initial=GAIT), ValueError, "design_gait: argument 'initial' has 2 harmonics"),
    (lambda: design_gait(SNAKE, samples=4), ValueError, "design_gait: argument 'samples' must be an integer >= 8"),
    (lambda: design_gait(SNAKE, seed=-1), ValueError, "design_gait: argument 'seed' must be an integer >= 0"),
    (lambda: design_gait(SNAKE, seed="x"), TypeError, "design_gait: argument 'seed' must be an integer"),
    (lambda: design_gait(SNAKE, perturbation=math.nan), ValueError, "design_gait: argument 'perturbation'"),
    (lambda: design_gait(SNAKE, iterations=-1), ValueError, "design_gait: argument 'iterations'"),
    (lambda: design_gait(geomech.KinematicSnake([1.0] * 4, wheels=(1, 2))), ValueError,
     "design_gait: argument 'snake' has no local connection"),
    (lambda: design_gait(LONGER[4], initial=GAIT), TypeError, "design_gait: argument 'initial' must be a FourierGait of 3"),
    (lambda: first_order_objective(LONGER[5], GAIT), TypeError, "first_order_objective: argument 'gait' must be a FourierGait of 4"),
    (lambda: default_start(0), ValueError, "default_start: argument 'n_joints' must be an integer >= 1"),
    (lambda: first_order_objective(SNAKE, ELLIPSE), TypeError, "first_order_objective: argument 'gait'"),
    (lambda: first_order_objective(SNAKE, GAIT, samples=2), ValueError, "first_order_objective: argument 'samples'"),
    (lambda: first_order_objective(SNAKE, GAIT, "fast"), ValueError, "first_order_objective: argument 'objective'"),
    (lambda: path_length(ELLIPSE, samples=2), ValueError, "path_length: argument 'samples'"),
    (lambda: path_length("gait"), TypeError, "path_length: argument 'gait'"),
]


@pytest.mark.parametrize("call, kind, message", BAD, ids=[m for _, _, m in BAD])
def test_bad_input_is_refused_in_the_users_words(call, kind, message):
    with pytest.raises(kind, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        call()


def test_no_feasible_start_is_refused_clearly():
    far = geomech.FourierGait([[0.05, 0.3, 0.0], [0.0, 0.0, -0.3]], 2 * np.pi)  # crosses the diagonal
    with pytest.raises(ValueError, match="design_gait: no feasible gait"):
        design_gait(SNAKE, order=1, initial=far, samples=16, iterations=0, refine=0)


@pytest.fixture(scope="module")
def chapter_designs():  # the designs of the chapter "Designing a better gait", with its defaults
    return {(objective, order): design_gait(SNAKE, objective, order, limit=LIMIT, margin=MARGIN)
            for objective in OBJECTIVES for order in (1, 2, 3)}


@pytest.mark.parametrize("key", [(o, n) for o in OBJECTIVES for n in (1, 2, 3)], ids=str)
def test_the_chapters_designs_converge_in_both_stages(chapter_designs, key):
    d = chapter_designs[key]
    assert d.success == (True, True), d.message  # stopped on the tolerance, not on the iteration limit
    assert "Iteration limit" not in d.message
    assert d.value == np.nanmax(d.history[d.feasible]) and len(d.history) - d.refined_from < 100


@pytest.mark.parametrize("key, shift", [(("displacement", 2), 1e-13), (("efficiency", 2), 3e-13)], ids=str)
def test_a_perturbed_objective_still_converges(monkeypatch, key, shift):
    # a shift of the simulated objective in its 13th digit (as another CPU's rounding) once ended these designs'
    # simulated stage on a failed line search ("Positive directional derivative"); it now restarts from its best
    from geomech.locomotion import gait_design
    simulated = gait_design._Problem.simulated
    monkeypatch.setattr(gait_design._Problem, "simulated", lambda self, x: simulated(self, x) + shift)
    d = design_gait(SNAKE, *key, limit=LIMIT, margin=MARGIN)
    assert d.success == (True, True), d.message
    assert d.value == np.nanmax(d.history[d.feasible])
