"""simulate never returns an answer it cannot stand behind (issue 12): it refines, or it refuses."""

from __future__ import annotations

import math

import numpy as np
import pytest

import geomech
from geomech.locomotion import reconstruction

PAPER = geomech.KinematicSnake.paper()


def _circle(rate_factor=1.0, drift=0.0, period=2 * np.pi):
    """A circle of shapes around (0.3, -0.3), away from D = 0, with an optionally wrong derivative."""
    return geomech.FunctionGait(
        lambda t: np.stack([0.3 + 0.2 * np.sin(t) + drift * t, -0.3 - 0.2 * np.cos(t)], -1),
        lambda t: rate_factor * np.stack([0.2 * np.cos(t) + drift, 0.2 * np.sin(t)], -1),
        2, period=period)


# ---------------------------------------------------------------------- close to a pole
@pytest.mark.parametrize("steps_per_period", [512, 4096])
def test_unresolved_pass_near_a_pole_is_refused_with_time_and_distance(steps_per_period):
    r = 0.2 * math.sqrt(2) - 1e-6  # 1e-6 from the diagonal D = 0, never crossing it
    gait = geomech.EllipseGait([0.5, 0.1], [r, r], tilt=1e-3)
    with pytest.raises(ValueError, match=r"passes close to the singular set D = 0 near t = [\d.]+ \(\|D\| = [\d.e-]+ length scales\)"):
        PAPER.simulate(gait, steps_per_period=steps_per_period)


def test_resolved_pass_near_the_singular_set_converges():
    r = 0.2 * math.sqrt(2) - 1e-2
    gait = geomech.EllipseGait([0.5, 0.1], [r, r], tilt=1e-3)
    coarse = PAPER.simulate(gait).net_displacement()
    fine = PAPER.simulate(gait, steps_per_period=4096).net_displacement()
    np.testing.assert_allclose(coarse, fine, atol=1e-7)


@pytest.mark.parametrize("steps_per_period", [8, 16, 64])
def test_coarse_steps_on_a_removable_crossing_are_not_refused(steps_per_period):
    """The paper's gait crosses D = 0 removably: few steps are inaccurate, but not refused."""
    d = PAPER.simulate(geomech.paper_gait(), steps_per_period=steps_per_period).net_displacement()
    np.testing.assert_allclose(d, PAPER.simulate(geomech.paper_gait()).net_displacement(), atol=1e-4)


# ---------------------------------------------------------------------- a gait contradicting itself
@pytest.mark.parametrize("gait", [
    _circle(rate_factor=2.0),
    _circle(rate_factor=0.0),
    geomech.FunctionGait(lambda t: np.stack([0.1 + 0.3 * np.sign(np.sin(t)), -0.3 + 0 * t], -1),
                         lambda t: np.zeros(t.shape + (2,)), 2, period=2 * np.pi),  # a square wave
], ids=["twice the rate", "zero rate", "square wave"])
def test_alpha_dot_that_is_not_the_derivative_is_refused(gait):
    with pytest.raises(ValueError, match=r"alpha_dot that is not the derivative of its alpha: over \["):
        PAPER.simulate(gait)


def test_gait_declared_periodic_that_drifts_is_refused():
    with pytest.raises(ValueError, match=r"declares period .* alpha\(t0 \+ period\) - alpha\(t0\) = .* not periodic"):
        PAPER.simulate(_circle(drift=0.01))


def test_a_consistent_gait_is_accepted():
    assert PAPER.simulate(_circle()).net_displacement().shape == (3,)


# ---------------------------------------------------------------------- large start times
@pytest.mark.parametrize("t0", [1e12, 1e16, -1e16, 7 * 2 * np.pi + 1.0])
def test_large_t0_is_reduced_by_the_period(t0):
    gait = geomech.paper_gait()
    same_phase = math.fmod(t0, gait.period)
    tr = PAPER.simulate(gait, t0=t0)
    assert tr.t[0] == same_phase
    np.testing.assert_allclose(tr.net_displacement(), PAPER.simulate(gait, t0=same_phase).net_displacement(), atol=1e-14)


def test_large_t0_of_a_non_periodic_gait_is_refused():
    gait = geomech.FunctionGait(lambda t: np.stack([0.3 * np.sin(t), -0.3 + 0 * t], -1),
                                lambda t: np.stack([0.3 * np.cos(t), 0 * t], -1), 2)
    PAPER.simulate(gait, t0=100.0, duration=1.0)
    with pytest.raises(ValueError, match=r"'t0' = 1e\+12 is so large that consecutive floats near it are .* apart"):
        PAPER.simulate(gait, t0=1e12, duration=1.0)


# ---------------------------------------------------------------------- huge requests
@pytest.mark.parametrize("kwargs, steps", [
    ({"periods": 1e6}, 512_000_000),
    ({"periods": 1e6, "steps_per_period": 1}, 1_000_000),
    ({"duration": 1e9}, None),
])
def test_huge_requests_are_refused_up_front_with_their_size(kwargs, steps):
    gait = geomech.paper_gait()
    pattern = rf"needs {steps} steps" if steps else r"needs \d+ steps"
    with pytest.raises(ValueError, match=pattern + r" \(\d+ samples of the gait, about .* GB\), more than the"):
        PAPER.simulate(gait, **kwargs)
    assert reconstruction.MAX_SAMPLES == 2_000_000


def test_many_crossings_are_located_at_once():
    """Two crossings per period, 20000 of them, located together (vectorised regula falsi)."""
    tr = PAPER.simulate(geomech.paper_gait(), periods=10_000, steps_per_period=1)
    assert tr.singular_crossings.shape == (20_000,)
    first = PAPER.simulate(geomech.paper_gait()).singular_crossings
    np.testing.assert_allclose(tr.singular_crossings[:2], first, atol=1e-9)


def test_default_steps_per_period():
    tr = PAPER.simulate(geomech.paper_gait())
    assert tr.steps_per_period == reconstruction.DEFAULT_STEPS_PER_PERIOD == 512


# ---------------------------------------------------------------------- the period attribute
@pytest.mark.parametrize("period", [0, -2 * np.pi, np.nan, np.inf, "2pi"])
def test_a_bad_period_attribute_is_refused(period):
    gait = geomech.paper_gait()
    gait.period = period
    with pytest.raises(ValueError, match=r"argument 'gait' has period .*; expected a positive finite number or None"):
        PAPER.simulate(gait)
