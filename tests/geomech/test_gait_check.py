"""check_gait (issue 15): where a gait meets D = 0 and how, before simulating; and the singular sets it documents."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import geomech
from geomech.locomotion.reconstruction import GaitCheck, check_gait

PAPER = geomech.KinematicSnake.paper()
FOUR = geomech.KinematicSnake([0.3, 0.25, 0.25, 0.2], wheels=(1, 3, 4))  # the four-link snake


def _serpenoid(a=0.5, omega=1.0, phase=0.8, t_shift=0.0, fourier=False):
    """alpha_i(t) = a sin(omega (t - t_shift) + i phase), i = 1..3: zero mean, alpha(t + T/2) = -alpha(t)."""
    i = np.arange(1, 4)
    if fourier:  # a sin(x + i phase) = a sin(i phase) cos x + a cos(i phase) sin x
        assert t_shift == 0.0
        return geomech.FourierGait(np.stack([0 * i, a * np.sin(i * phase), a * np.cos(i * phase)], -1), 2 * np.pi / omega)
    return geomech.FunctionGait(lambda t: a * np.sin(omega * (t[..., None] - t_shift) + i * phase),
                                lambda t: a * omega * np.cos(omega * (t[..., None] - t_shift) + i * phase),
                                3, period=2 * np.pi / omega, name="serpenoid")


# ---------------------------------------------------------------------- the paper's gait: two removable crossings
@pytest.mark.parametrize("phase", ["25deg", "25rad"])
def test_paper_gait_meets_the_diagonal_twice_removably(phase):
    gait = geomech.paper_gait(phase)
    report = check_gait(PAPER, gait)
    expected = np.sort(np.mod(np.array([0.0, np.pi]) - gait.phase / 2, 2 * np.pi))
    np.testing.assert_allclose(report.crossings, expected, atol=1e-12)
    assert report.removable.tolist() == [True, True] and report.ok
    np.testing.assert_allclose(report.alpha_at_crossings[:, 0], report.alpha_at_crossings[:, 1], atol=1e-12)
    # the limit is the body velocity approached from both sides (away from D = 0, where A is finite)
    for t, limit in zip(report.crossings, report.limits):
        sides = [PAPER.body_velocity(gait.alpha(t + e), gait.alpha_dot(t + e)) for e in (-1e-4, 1e-4)]
        np.testing.assert_allclose(limit, 0.5 * (sides[0] + sides[1]), atol=1e-6)
    assert report.rates_consistent and report.rate_error < 1e-8 and report.periodic
    assert math.isnan(report.closest_distance) and math.isnan(report.closest_time)  # |D| is smallest at the crossings
    # the crossings are those simulate reports
    np.testing.assert_allclose(report.crossings, PAPER.simulate(gait).singular_crossings, atol=1e-13)


def test_removable_limits_scale_with_the_snake():
    big = check_gait(geomech.KinematicSnake.paper(3.0), geomech.paper_gait())
    np.testing.assert_allclose(big.limits, check_gait(PAPER, geomech.paper_gait()).limits * [3.0, 3.0, 1.0], rtol=1e-10)


# ---------------------------------------------------------------------- a zero-mean serpenoid: poles
@pytest.mark.parametrize("fourier", [False, True], ids=["FunctionGait", "FourierGait"])
def test_zero_mean_serpenoid_on_the_four_link_snake_meets_poles(fourier):
    gait = _serpenoid(fourier=fourier)
    report = check_gait(FOUR, gait)
    assert len(report.crossings) >= 2 and not report.removable.any() and not report.ok
    assert np.all(np.isnan(report.limits))
    # D changes sign at each crossing, and alpha(t + T/2) = -alpha(t) makes them come in pairs half a period apart
    for t in report.crossings:
        d = FOUR.constraint_determinant(gait.alpha(np.array([t - 1e-6, t, t + 1e-6])))
        assert d[0] * d[2] < 0 and abs(d[1]) < 1e-12
    np.testing.assert_allclose(np.sort(np.mod(report.crossings + np.pi, 2 * np.pi)), report.crossings, atol=1e-12)
    with pytest.raises(ValueError, match=r"a pole, not a removable singularity\). check_gait\(snake, gait\) reports"):
        FOUR.simulate(gait)


def test_serpenoid_about_an_s_shape_avoids_the_singular_set():
    gait = geomech.FourierGait([[0.7, 0.0, 0.4], [-0.7, 0.4 * np.sin(2.1), 0.4 * np.cos(2.1)],
                                [0.7, 0.4 * np.sin(4.2), 0.4 * np.cos(4.2)]], period=2 * np.pi)
    report = check_gait(FOUR, gait)
    assert report.ok and report.crossings.shape == (0,) and report.alpha_at_crossings.shape == (0, 3)
    assert report.closest_distance > 1e-3 and FOUR.simulate(gait).net_displacement().shape == (3,)


def test_serpenoid_through_the_straight_shape():
    """With phase pi the serpenoid passes through alpha = 0, where all axles are parallel: a pole."""
    gait = _serpenoid(phase=np.pi, t_shift=1.0)
    report = check_gait(FOUR, gait)
    np.testing.assert_allclose(report.crossings, [1.0, 1.0 + np.pi], atol=1e-12)
    np.testing.assert_allclose(report.alpha_at_crossings, 0.0, atol=1e-12)
    assert not report.removable.any()


def test_a_crossing_at_the_window_start_is_reported():
    gait = _serpenoid(phase=np.pi)  # straight at t = 0, the start of the window
    report = check_gait(FOUR, gait)
    assert report.crossings[0] == 0.0 and not report.removable[0]
    with pytest.raises(ValueError, match=r"singular set D = 0"):
        FOUR.simulate(gait)


# ---------------------------------------------------------------------- alpha_dot that is not the derivative
def _circle(rate_factor=1.0, drift=0.0):
    return geomech.FunctionGait(lambda t: np.stack([0.3 + 0.2 * np.sin(t) + drift * t, -0.3 - 0.2 * np.cos(t)], -1),
                                lambda t: rate_factor * np.stack([0.2 * np.cos(t) + drift, 0.2 * np.sin(t)], -1),
                                2, period=2 * np.pi, name="circle")


def test_wrong_alpha_dot_is_reported_with_its_size_and_place():
    report = check_gait(PAPER, _circle(rate_factor=2.0))
    assert not report.rates_consistent and not report.ok
    # alpha_dot is twice the derivative: it misses by |alpha_dot_1| + |alpha_dot_2| = 0.2 (|cos t| + |sin t|) <= 0.2 sqrt 2
    assert report.rate_error == pytest.approx(0.2 * math.sqrt(2), rel=1e-4)
    assert abs(math.remainder(report.rate_error_time - np.pi / 4, np.pi / 2)) < 1e-2
    assert "alpha_dot is NOT the derivative of alpha" in report.summary()
    with pytest.raises(ValueError, match=r"alpha_dot that is not the derivative of its alpha"):
        PAPER.simulate(_circle(rate_factor=2.0))  # the same test refuses it


def test_consistent_and_periodic_gait_is_ok():
    report = check_gait(PAPER, _circle())
    assert report.ok and report.rates_consistent and report.rate_error < 1e-9 and report.crossings.shape == (0,)


def test_drifting_gait_is_not_periodic():
    report = check_gait(PAPER, _circle(drift=0.01))
    assert report.periodic is False and not report.ok
    assert report.periodicity_error == pytest.approx(0.01 * 2 * np.pi, rel=1e-12)


# ---------------------------------------------------------------------- how close otherwise
def test_closest_approach_without_crossing():
    r = 0.2 * math.sqrt(2) - 1e-6  # 1e-6 from the diagonal, never crossing it
    gait = geomech.EllipseGait([0.5, 0.1], [r, r], tilt=1e-3)
    report = check_gait(PAPER, gait, samples=4096)
    assert report.crossings.shape == (0,)
    t = np.linspace(0.0, gait.period, 4097)
    d = np.abs(PAPER.constraint_determinant(gait.alpha(t))) / PAPER.length_scale
    assert report.closest_distance == pytest.approx(d.min(), rel=1e-9) and report.closest_distance < 1e-5
    assert report.closest_time == pytest.approx(t[np.argmin(d)], abs=1e-12)


def test_non_periodic_gait_needs_a_duration():
    gait = geomech.FunctionGait(lambda t: np.stack([0.3 * np.sin(t), -0.3 + 0 * t], -1),
                                lambda t: np.stack([0.3 * np.cos(t), 0 * t], -1), 2)
    with pytest.raises(ValueError, match=r"check_gait: argument 'gait' \(user gait\) is not periodic; pass duration"):
        check_gait(PAPER, gait)
    report = check_gait(PAPER, gait, duration=4.0)
    assert report.period is None and report.periodic is None and report.duration == 4.0
    np.testing.assert_allclose(report.crossings, PAPER.simulate(gait, duration=4.0).singular_crossings, atol=1e-12)


def test_report_is_frozen_and_readable():
    report = check_gait(PAPER, geomech.paper_gait())
    assert isinstance(report, GaitCheck)
    with pytest.raises(dataclasses.FrozenInstanceError):
        report.ok = False
    with pytest.raises(ValueError):
        report.crossings[0] = 0.0
    text = repr(report)
    assert text == report.summary() and "meets D = 0: 2 time(s)" in text and "simulate() accepts it" in text
    assert "POLE" in repr(check_gait(FOUR, _serpenoid())) and "simulate() refuses it" in repr(check_gait(FOUR, _serpenoid()))


# ---------------------------------------------------------------------- where the singular sets lie (module docstring)
SNAKES = {
    "paper": geomech.KinematicSnake.paper(),
    "N3-unequal": geomech.KinematicSnake([0.7, 1.2, 0.4]),
    "N4-issue": FOUR,
    "N4-head": geomech.KinematicSnake([0.5, 1.0, 0.8, 0.3], wheels=(1, 2, 3)),
    "N5-spread": geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], wheels=(1, 3, 5)),
    "N6-tail": geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5, 0.8], wheels=(3, 5, 6), body_link=2),
}


@pytest.mark.parametrize("name", SNAKES)
def test_straight_shape_and_parallel_wheeled_links_are_singular(name, rng):
    snake = SNAKES[name]
    assert snake.constraint_determinant(np.zeros(snake.n_joints)) == 0.0
    # any shape with the three wheeled links parallel: the joints between consecutive wheels sum to zero
    i, j, k = (w - 1 for w in snake.wheels)
    a = rng.uniform(-0.8, 0.8, size=(20, snake.n_joints))
    for first, last in ((i, j), (j, k)):
        a[:, last - 1] = -a[:, first:last - 1].sum(axis=-1)
    np.testing.assert_allclose(snake.constraint_determinant(a), 0.0, atol=1e-14)
    # and generically it is not singular
    assert np.all(np.abs(snake.constraint_determinant(rng.uniform(-2, 2, (20, snake.n_joints)))) > 1e-8)


@pytest.mark.parametrize("name", SNAKES)
@pytest.mark.parametrize("radius_factor", [0.51, 0.8, 2.0, 50.0])
def test_arc_shapes_are_singular(name, radius_factor):
    """Links as chords of one circle: the axles (their perpendicular bisectors) meet at its centre."""
    snake = SNAKES[name]
    L = snake.link_lengths
    R = radius_factor * L.max()
    arc = np.arcsin(L[:-1] / (2 * R)) + np.arcsin(L[1:] / (2 * R))
    np.testing.assert_allclose(snake.constraint_determinant(np.stack([arc, -arc])), 0.0, atol=1e-14)
    # every link end lies on the circle: its centre is where the first and last links' bisectors meet
    frames = snake.frames(arc)
    ends = np.stack([frames[f"{e}{n}"].translation() for n in range(1, snake.n_links + 1) for e in "hf"])
    mid, direction = 0.5 * (ends[[0, -2]] + ends[[1, -1]]), ends[[0, -2]] - ends[[1, -1]]
    centre = np.linalg.solve(direction, np.einsum("ij,ij->i", direction, mid))
    np.testing.assert_allclose(np.linalg.norm(ends - centre, axis=-1), R, rtol=1e-9)


@pytest.mark.parametrize("name", SNAKES)
def test_determinant_is_odd_and_depends_only_on_the_wheeled_span(name, rng):
    snake = SNAKES[name]
    a = rng.uniform(-2.0, 2.0, size=(20, snake.n_joints))
    d = snake.constraint_determinant(a)
    np.testing.assert_allclose(snake.constraint_determinant(-a), -d, atol=1e-14)  # the mirror image
    first, last = snake.wheels[0], snake.wheels[-1]
    outside = [j for j in range(snake.n_joints) if not first - 1 <= j < last - 1]
    b = a.copy()
    b[:, outside] = rng.uniform(-2.0, 2.0, size=(20, len(outside)))
    np.testing.assert_allclose(snake.constraint_determinant(b), d, atol=1e-14)
    for body in range(1, snake.n_links + 1):  # any body frame: D is the determinant of the axle lines
        other = geomech.KinematicSnake(snake.link_lengths, body_link=body, wheels=snake.wheels)
        np.testing.assert_allclose(other.constraint_determinant(a), d, atol=1e-14)
