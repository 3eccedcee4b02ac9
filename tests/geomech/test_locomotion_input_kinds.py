"""Arguments of the locomotion and integrator API, checked by kind of input (issue 12).

Each kind of input has one list of entry points; a new entry point that takes that kind of
argument gets every case of the kind by adding itself to the list.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import geomech
from geomech import SE2, integrators
from geomech.locomotion import connection_fields, reconstruction
from geomech_book.demos import motion as motion_demos

PAPER = geomech.KinematicSnake.paper()
SHAPES = np.array([[0.3, -0.2], [0.5, 0.1]])
AWAY = geomech.EllipseGait([0.5, -0.5], [0.2, 0.2])  # a gait that stays away from D = 0

# ---------------------------------------------------------------------- finite-difference steps
STEP_ENTRY_POINTS = {
    "connection_jacobian": lambda step: connection_fields.connection_jacobian(PAPER, SHAPES, step=step),
    "height_functions": lambda step: connection_fields.height_functions(PAPER, SHAPES, step=step),
    "total_lie_bracket": lambda step: connection_fields.total_lie_bracket(PAPER, SHAPES, step=step),
    "distance_to_singular_set": lambda step: connection_fields.distance_to_singular_set(PAPER, SHAPES, step=step),
}
BAD_STEPS = [1e-300, 0.0, -1e-3, np.nan, np.inf, 1.0, 1e-3 + 0j, "0.001", None, True]


@pytest.mark.parametrize("entry", STEP_ENTRY_POINTS)
@pytest.mark.parametrize("step", BAD_STEPS, ids=repr)
def test_bad_difference_steps_are_refused(entry, step):
    with pytest.raises(ValueError, match=rf"{entry}: argument 'step' must be a number between .* and 0.1 radians"):
        STEP_ENTRY_POINTS[entry](step)


@pytest.mark.parametrize("entry", STEP_ENTRY_POINTS)
def test_valid_difference_steps_agree(entry):
    a = STEP_ENTRY_POINTS[entry](1e-3)
    b = STEP_ENTRY_POINTS[entry](1e-2 if entry != "distance_to_singular_set" else 1e-7)
    np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-8)


@pytest.mark.parametrize("limit", [np.pi, 4.0, 1e300])
def test_shape_grid_limit_stays_below_pi(limit):
    with pytest.raises(ValueError, match=r"shape_grid: argument 'limit' = .* reaches \|alpha_i\| >= pi"):
        connection_fields.shape_grid(limit)
    with pytest.raises(ValueError, match=r"reaches \|alpha_i\| >= pi"):
        connection_fields.shape_grid(1.0, center=(2.5, 0.0))
    assert connection_fields.shape_grid(np.pi - 1e-9, 3).shape == (3, 3, 2)


# ---------------------------------------------------------------------- callbacks: complex or NaN
def _gait_returning(poison):
    return geomech.FunctionGait(lambda t: poison(np.stack([0.3 * np.sin(t), -0.3 * np.cos(t) + 0.1], -1)),
                                lambda t: np.stack([0.3 * np.cos(t), 0.3 * np.sin(t)], -1), 2, period=2 * np.pi)


class _RawGait(geomech.Gait):
    """A Gait subclass that skips FunctionGait's own checks: simulate checks the samples itself."""

    n_shape, period, name = 2, 2 * np.pi, "raw"

    def __init__(self, poison):
        self._poison = poison

    def _alpha(self, t):
        return self._poison(np.stack([0.3 * np.sin(t), -0.3 * np.cos(t) + 0.1], -1))

    def _alpha_dot(self, t):
        return np.stack([0.3 * np.cos(t), 0.3 * np.sin(t)], -1)


def _twist(t):
    return np.stack([np.ones_like(t), 0 * t, 0.5 + 0 * t], -1)


CALLBACK_ENTRY_POINTS = {
    "simulate (FunctionGait)": (lambda poison: PAPER.simulate(_gait_returning(poison)), r"'alpha'"),
    "simulate (Gait subclass)": (lambda poison: PAPER.simulate(_RawGait(poison)), r"simulate: argument 'gait' returned a"),
    "body_velocity_along": (lambda poison: reconstruction.body_velocity_along(PAPER, _RawGait(poison), [0.0, 1.0]),
                            r"body_velocity_along: argument 'gait' returned"),
    "check_gait": (lambda poison: reconstruction.check_gait(PAPER, _RawGait(poison)), r"check_gait: argument 'gait' returned a"),
    "integrate_body_velocity": (lambda poison: integrators.integrate_body_velocity(lambda t: poison(_twist(t)), 0.0, 1.0, 4),
                                r"integrate_body_velocity: argument 'xi_fun\(t\)'"),
    "lie_euler": (lambda poison: integrators.lie_euler(lambda t: poison(_twist(t)), 0.0, 1.0, 4),
                  r"lie_euler: argument 'xi_fun\(t\)'"),
    "enclosed_integral": (lambda poison: connection_fields.enclosed_integral(lambda a: poison(a[..., 0]), geomech.EllipseGait([0, 0], [0.3, 0.2])),
                          r"enclosed_integral: argument 'f\(alpha\)'"),
    "five_point_derivative": (lambda poison: motion_demos.five_point_derivative(poison(np.arange(8.0)), 0.1),
                              r"five_point_derivative: argument 'values'"),
}


def _complex(x):
    return x + 1e-3j


def _nan(x):
    x = np.array(x, dtype=float)
    x.flat[-1] = np.nan
    return x


@pytest.mark.parametrize("entry", CALLBACK_ENTRY_POINTS)
def test_complex_from_a_callback_is_an_error(entry):
    call, pattern = CALLBACK_ENTRY_POINTS[entry]
    with pytest.raises(TypeError, match=pattern + r".*(complex|real)"):
        call(_complex)


@pytest.mark.parametrize("entry", CALLBACK_ENTRY_POINTS)
def test_nan_from_a_callback_is_an_error(entry):
    call, pattern = CALLBACK_ENTRY_POINTS[entry]
    with pytest.raises(ValueError, match=pattern + r".*non-finite"):
        call(_nan)


def test_field_arrows_refuses_complex_and_keeps_nan_as_zero():
    with pytest.raises(TypeError, match=r"field_arrows: argument 'field' must be a real array"):
        connection_fields.field_arrows([[1.0 + 1j, 0.0]], 1.0)
    np.testing.assert_array_equal(connection_fields.field_arrows([[np.nan, np.nan]], 1.0, 1.0), [[0.0, 0.0]])


# ---------------------------------------------------------------------- scale of the snake
SCALE_ENTRY_POINTS = {
    # name: (f(snake) -> array, how the value scales with the length factor s)
    "connection": (lambda snake: snake.connection(SHAPES), lambda s: np.array([s, s, 1.0])[:, None]),
    "connection (hatton)": (lambda snake: snake.connection(SHAPES, convention="hatton"), lambda s: np.array([s, s, 1.0])[:, None]),
    "body_velocity": (lambda snake: snake.body_velocity(SHAPES, [1.0, -0.5]), lambda s: np.array([s, s, 1.0])),
    "constraint_determinant": (lambda snake: snake.constraint_determinant(SHAPES), lambda s: s),
    "pfaffian": (lambda snake: snake.pfaffian(SHAPES), lambda s: np.array([1, 1, s, s, s])),
    "body_jacobians": (lambda snake: snake.body_jacobians(SHAPES), lambda s: np.array([s, s, 1])[:, None] * np.array([1 / s, 1 / s, 1, 1, 1])),
    "link_poses": (lambda snake: snake.link_poses(SHAPES).parameters, lambda s: np.array([1, 1, s, s])),  # (cos, sin, x, y)
    "simulate": (lambda snake: snake.simulate(AWAY, steps_per_period=64).net_displacement(), lambda s: np.array([s, s, 1.0])),
    "body_velocity_along": (lambda snake: reconstruction.body_velocity_along(snake, AWAY, [0.5, 1.0]), lambda s: np.array([s, s, 1.0])),
    "length_scale": (lambda snake: np.array(snake.length_scale), lambda s: s),
    "check_gait": (lambda snake: np.array([reconstruction.check_gait(snake, AWAY, samples=64).closest_distance]), lambda s: 1.0),
}


@pytest.mark.parametrize("entry", SCALE_ENTRY_POINTS)
@pytest.mark.parametrize("factor", [1e200, 1e-200, 1e300, 3.0])
def test_results_scale_with_the_snake_and_stay_finite(entry, factor):
    f, units = SCALE_ENTRY_POINTS[entry]
    unit = f(geomech.KinematicSnake([1.0, 2.0, 1.5]))
    scaled = f(geomech.KinematicSnake([factor, 2.0 * factor, 1.5 * factor]))
    assert np.all(np.isfinite(scaled))
    np.testing.assert_allclose(scaled / units(factor), unit, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("factor", [1e200, 1e-200])
def test_connection_parts_refuse_a_numerator_outside_float64(factor):
    with pytest.raises(ValueError, match=r"connection_parts: the numerator scales as length_scale\*\*2"):
        geomech.KinematicSnake.paper(factor).connection_parts(SHAPES)
    with pytest.raises(ValueError, match=r"body_velocity_parts: the numerator scales as length_scale\*\*2"):
        geomech.KinematicSnake.paper(factor).body_velocity_parts(SHAPES, SHAPES)
    num, det = geomech.KinematicSnake.paper(1e100).connection_parts(SHAPES)
    np.testing.assert_allclose(num / det[:, None, None] / np.array([1e100, 1e100, 1])[:, None],
                               PAPER.connection(SHAPES), rtol=1e-12)


@pytest.mark.parametrize("L", [Fraction(1, 2), np.float32(0.5), 0.5, np.int64(2)])
def test_valid_lengths_are_accepted(L):
    np.testing.assert_allclose(geomech.KinematicSnake.paper(L).connection(SHAPES),
                               PAPER.connection(SHAPES) * np.array([float(L), float(L), 1])[:, None], rtol=1e-6)


# ---------------------------------------------------------------------- errors name the user's argument
NAMING_CASES = [
    (lambda: integrators.rkmk4_increments(np.zeros((4, 3)), np.zeros((4, 2)), np.zeros((4, 3)), 0.1),
     r"rkmk4_increments: argument 'xi_mid' must have shape"),
    (lambda: integrators.rkmk4_increments(np.zeros((4, 3)), np.zeros((5, 3)), np.zeros((4, 3)), 0.1),
     r"rkmk4_increments: batch shapes do not broadcast: 'xi_start'"),
    (lambda: integrators.integrate_body_velocity(lambda t: np.zeros((len(t), 2)), 0.0, 1.0, 4),
     r"integrate_body_velocity: argument 'xi_fun\(t\)' must have shape"),
    (lambda: integrators.integrate_body_velocity(lambda t: np.zeros((3, 3)), 0.0, 1.0, 4),
     r"integrate_body_velocity: argument 'xi_fun' must return shape \(9, 3\)"),
    (lambda: integrators.integrate_body_velocity("xi", 0.0, 1.0, 4), r"integrate_body_velocity: argument 'xi_fun' must be a callable"),
    (lambda: integrators.integrate_body_velocity(_twist, 0.0, 1.0, 4, g0=SE2.identity((2,))),
     r"integrate_body_velocity: argument 'g0' must be a single SE2"),
    (lambda: integrators.lie_euler(_twist, 1.0, 0.0, 4), r"lie_euler: need t0 < t1"),
    (lambda: integrators.lie_euler(_twist, 0.0, 1j, 4), r"lie_euler: argument 't1' must be a real number, got complex 1j"),
    (lambda: integrators.lie_euler(_twist, 0.0, 1.0, 2.0), r"lie_euler: argument 'steps' must be an integer, got float 2.0"),
    (lambda: integrators.compose_increments(SE2.identity(), np.zeros(3)), r"compose_increments: argument 'omegas' must have shape \(M, 3\)"),
    (lambda: motion_demos.lateral_velocities(PAPER.simulate(geomech.paper_gait(), steps_per_period=2)),
     r"lateral_velocities: argument 'trajectory' needs at least 5 samples"),
    (lambda: motion_demos.five_point_derivative(np.arange(8.0), 0j), r"five_point_derivative: argument 'h' must be a positive number"),
    (lambda: reconstruction.body_velocity_along(PAPER, geomech.paper_gait(), [1.0, 0.0]),
     r"body_velocity_along: argument 't' must be a 1-D array of increasing times"),
    (lambda: reconstruction.simulate("snake", geomech.paper_gait()), r"simulate: argument 'snake' must be a KinematicSnake"),
    (lambda: reconstruction.check_gait("snake", geomech.paper_gait()), r"check_gait: argument 'snake' must be a KinematicSnake"),
    (lambda: reconstruction.check_gait(PAPER, "gait"), r"check_gait: argument 'gait' must be a Gait"),
    (lambda: reconstruction.check_gait(PAPER, geomech.paper_gait(), samples=1), r"check_gait: argument 'samples' must be an integer >= 2"),
    (lambda: reconstruction.check_gait(PAPER, geomech.paper_gait(), samples=64.0), r"check_gait: argument 'samples' must be an integer"),
    (lambda: reconstruction.check_gait(PAPER, geomech.paper_gait(), t0=np.nan), r"check_gait: argument 't0' must be a finite number"),
    (lambda: reconstruction.check_gait(PAPER, geomech.paper_gait(), duration=-1.0), r"check_gait: argument 'duration' must be a positive"),
    (lambda: reconstruction.check_gait(geomech.KinematicSnake([1, 1, 1, 1]), AWAY), r"check_gait: argument 'gait' has 2 shape variable|exactly three wheeled links"),
    (lambda: PAPER.connection(SHAPES, convention="Hatton"), r"KinematicSnake.connection: argument 'convention' must be 'paper' or 'hatton'"),
    (lambda: PAPER.body_velocity(SHAPES, SHAPES, convention=None), r"KinematicSnake.body_velocity: argument 'convention' must be 'paper' or 'hatton'"),
    (lambda: PAPER.body_velocity_parts(SHAPES, [1.0, 2.0, 3.0]), r"KinematicSnake.body_velocity_parts: argument 'alpha_dot' must have shape"),
    (lambda: PAPER.body_velocity_parts(SHAPES, np.zeros((3, 2))), r"KinematicSnake.body_velocity_parts: batch shapes do not broadcast"),
    (lambda: PAPER.body_velocity_parts([np.nan, 0.0], [1.0, 0.0]), r"KinematicSnake.body_velocity_parts: argument 'alpha' contains 1 non-finite"),
]


@pytest.mark.parametrize("call, pattern", NAMING_CASES, ids=[p.split(":")[0] + str(i) for i, (_, p) in enumerate(NAMING_CASES)])
def test_errors_name_the_users_argument(call, pattern):
    with pytest.raises((TypeError, ValueError), match=pattern):
        call()


def test_compose_increments_accumulates_the_heading_unwrapped():
    om = np.tile([0.1, 0.0, 2.0], (5, 1))
    g, theta = integrators.compose_increments(SE2.from_xy_theta(1.0, 0.0, 0.5), om)
    np.testing.assert_allclose(theta, 0.5 + 2.0 * np.arange(6))
    expected = SE2.from_xy_theta(1.0, 0.0, 0.5)
    for k in range(5):
        expected = expected @ SE2.exp(om[k])
    assert g[-1].allclose(expected, atol=1e-12)


def test_stokes_comparison_record():
    c = connection_fields.stokes_comparison(PAPER, geomech.EllipseGait([0.5, -0.5], [0.2, 0.2]), steps_per_period=64, n_t=64, n_r=8)
    assert isinstance(c, connection_fields.StokesComparison)
    assert not c.crosses_singular_set and c.crossings.shape == (0,)
    np.testing.assert_allclose(c.net, PAPER.simulate(geomech.EllipseGait([0.5, -0.5], [0.2, 0.2]), steps_per_period=64).net_displacement())
