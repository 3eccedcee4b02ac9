"""The sympy mirror ``geomech.symbolic`` against the numeric library, and its own identities.

Part 1 lambdifies every symbolic function and compares it with its numeric counterpart at
20 random points (rtol = atol = 1e-10). Part 2 checks defining identities symbolically:
``Ad_g = T_gR_{g^-1} T_eL_g`` (paper eq. (87)), the lifted actions preserve body/spatial
velocity (Section 2.9), ``g_dot = g hat(xi_b)`` (eq. (39)), and ``exp`` against the
truncated Appendix-B series.
"""

from __future__ import annotations

import doctest
import functools
import math

import numpy as np
import pytest
import sympy as sp

from geomech import velocities
from geomech import SE2
from geomech import hat as num_hat
from geomech import symbolic

RTOL = ATOL = 1e-10
N = 20

x, y, th = symbolic.pose_symbols()
u, v, b = symbolic.pose_symbols("h")
xd, yd, thd = sp.symbols("xdot ydot thetadot", real=True)
wx, wy, wt = symbolic.twist_symbols()
G = (x, y, th)
H = (u, v, b)
RATES = (xd, yd, thd)


def _zero(m) -> bool:
    return symbolic.simplify_matrix(sp.Matrix(m)) == sp.zeros(*sp.Matrix(m).shape)


@pytest.fixture(scope="module")
def pts():
    rng = np.random.default_rng(12345)
    g = np.column_stack([rng.uniform(-5, 5, N), rng.uniform(-5, 5, N), rng.uniform(-3.1, 3.1, N)])
    h = np.column_stack([rng.uniform(-5, 5, N), rng.uniform(-5, 5, N), rng.uniform(-3.1, 3.1, N)])
    rate = rng.normal(size=(N, 3))
    # twists whose rotation stays away from 0, where the symbolic closed form is 0/0
    w = rng.uniform(0.2, 3.0, N) * rng.choice([-1.0, 1.0], N)
    xi = np.column_stack([rng.normal(size=N), rng.normal(size=N), w])
    return {"g": g, "h": h, "rate": rate, "xi": xi}


def _lam(args, expr):
    f = sp.lambdify(args, sp.Matrix(expr), "numpy")
    return lambda *vals: np.array(f(*vals), dtype=float)


@functools.cache
def _symbolic(name):
    """Each symbolic function evaluated once on symbols (cached across tests)."""
    table = {
        "se2_matrix": lambda: symbolic.se2_matrix(x, y, th),
        "compose": lambda: symbolic.compose(symbolic.se2_matrix(x, y, th), symbolic.se2_matrix(u, v, b)),
        "inverse": lambda: symbolic.inverse(symbolic.se2_matrix(x, y, th)),
        "hat": lambda: symbolic.hat((wx, wy, wt)),
        "adjoint": lambda: symbolic.adjoint(symbolic.se2_matrix(x, y, th)),
        "exp": lambda: symbolic.exp((wx, wy, wt)),
        "TgLh": lambda: symbolic.TgLh(G, H),
        "TgRh": lambda: symbolic.TgRh(G, H),
        "TeLg": lambda: symbolic.TeLg(G),
        "TgLginv": lambda: symbolic.TgLginv(G),
        "TeRg": lambda: symbolic.TeRg(G),
        "TgRginv": lambda: symbolic.TgRginv(G),
        "body_velocity": lambda: symbolic.body_velocity(G, RATES),
        "spatial_velocity": lambda: symbolic.spatial_velocity(G, RATES),
    }
    return table[name]()


# ------------------------------------------------------------------ part 1: symbolic == numeric
def test_se2_matrix_matches_numeric(pts):
    f = _lam((x, y, th), _symbolic("se2_matrix"))
    for p in pts["g"]:
        np.testing.assert_allclose(f(*p), SE2.from_xy_theta(p).as_matrix(), rtol=RTOL, atol=ATOL)


def test_compose_matches_numeric(pts):
    f = _lam((x, y, th, u, v, b), _symbolic("compose"))
    for p, q in zip(pts["g"], pts["h"]):
        expected = (SE2.from_xy_theta(p) @ SE2.from_xy_theta(q)).as_matrix()
        np.testing.assert_allclose(f(*p, *q), expected, rtol=RTOL, atol=ATOL)


def test_inverse_matches_numeric(pts):
    f = _lam((x, y, th), _symbolic("inverse"))
    for p in pts["g"]:
        expected = SE2.from_xy_theta(p).inverse().as_matrix()
        np.testing.assert_allclose(f(*p), expected, rtol=RTOL, atol=ATOL)


def test_hat_and_vee_match_numeric(pts):
    f = _lam((wx, wy, wt), _symbolic("hat"))
    for xi in pts["xi"]:
        np.testing.assert_allclose(f(*xi), num_hat(xi), rtol=RTOL, atol=ATOL)
    assert symbolic.vee(symbolic.hat((wx, wy, wt))) == sp.Matrix([wx, wy, wt])


def test_adjoint_matches_numeric(pts):
    f = _lam((x, y, th), _symbolic("adjoint"))
    for p in pts["g"]:
        np.testing.assert_allclose(f(*p), SE2.from_xy_theta(p).adjoint(), rtol=RTOL, atol=ATOL)


def test_exp_matches_numeric(pts):
    f = _lam((wx, wy, wt), _symbolic("exp"))
    for xi in pts["xi"]:
        np.testing.assert_allclose(f(*xi), SE2.exp(xi).as_matrix(), rtol=RTOL, atol=ATOL)


def test_exp_limit_omega_zero_is_translation(pts):
    m = symbolic.exp_limit_omega_zero((wx, wy, wt))
    f = _lam((wx, wy), m)
    for xi in pts["xi"]:
        np.testing.assert_allclose(
            f(xi[0], xi[1]), SE2.exp([xi[0], xi[1], 0.0]).as_matrix(), rtol=RTOL, atol=ATOL
        )


@pytest.mark.parametrize("name", ["TgLh", "TgRh"])
def test_lifted_actions_with_h_match_numeric(pts, name):
    f = _lam((x, y, th, u, v, b), _symbolic(name))
    numeric = getattr(velocities, name)
    for p, q in zip(pts["g"], pts["h"]):
        expected = numeric(SE2.from_xy_theta(p), SE2.from_xy_theta(q))
        np.testing.assert_allclose(f(*p, *q), expected, rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("name", ["TeLg", "TgLginv", "TeRg", "TgRginv"])
def test_lifted_actions_of_g_match_numeric(pts, name):
    f = _lam((x, y, th), _symbolic(name))
    numeric = getattr(velocities, name)
    for p in pts["g"]:
        np.testing.assert_allclose(f(*p), numeric(SE2.from_xy_theta(p)), rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("name", ["body_velocity", "spatial_velocity"])
def test_velocities_match_numeric(pts, name):
    f = _lam((x, y, th, xd, yd, thd), _symbolic(name))
    numeric = getattr(velocities, name)
    for p, r in zip(pts["g"], pts["rate"]):
        got = f(*p, *r).ravel()
        np.testing.assert_allclose(got, numeric(SE2.from_xy_theta(p), r), rtol=RTOL, atol=ATOL)


def test_coordinates_and_pose_coordinates_match_numeric(pts):
    prod = symbolic.se2_matrix(u, v, b) * symbolic.se2_matrix(x, y, th)
    f_old = _lam((x, y, th, u, v, b), symbolic.coordinates(prod))
    f_new = _lam((x, y, th, u, v, b), symbolic.pose_coordinates(prod))
    for p, q in zip(pts["g"], pts["h"]):
        expected = (SE2.from_xy_theta(q) @ SE2.from_xy_theta(p)).xy_theta()
        for got in (f_old(*p, *q).ravel(), f_new(*p, *q).ravel()):
            np.testing.assert_allclose(got[:2], expected[:2], rtol=RTOL, atol=ATOL)
            # the angle is defined modulo 2 pi: compare its cosine and sine
            np.testing.assert_allclose(
                [math.cos(got[2]), math.sin(got[2])],
                [math.cos(expected[2]), math.sin(expected[2])], rtol=RTOL, atol=ATOL,
            )


# ------------------------------------------------------------------ part 2: identities
def test_adjoint_factors_as_lifted_actions():
    """Ad_g = (T_g R_{g^-1})(T_e L_g), paper eq. (87); Ad_g^-1 = (T_g L_{g^-1})(T_e R_g), eq. (88)."""
    Ad = _symbolic("adjoint")
    assert _zero(Ad - _symbolic("TgRginv") * _symbolic("TeLg"))
    Ad_inv = symbolic.adjoint(symbolic.inverse(symbolic.se2_matrix(x, y, th)))
    assert _zero(Ad_inv - _symbolic("TgLginv") * _symbolic("TeRg"))
    assert _zero(Ad * Ad_inv - sp.eye(3))


def test_lifted_inverses():
    """(T_g L_{g^-1})^-1 = T_e L_g (eq. (66)) and (T_g R_{g^-1})^-1 = T_e R_g (eq. (81))."""
    assert _zero(_symbolic("TgLginv").inv() - _symbolic("TeLg"))
    assert _zero(_symbolic("TgRginv").inv() - _symbolic("TeRg"))


def test_adjoint_conjugates_twists():
    """hat(Ad_g xi) = g hat(xi) g^-1 (paper eq. (92))."""
    g = symbolic.se2_matrix(x, y, th)
    lhs = symbolic.hat(list(_symbolic("adjoint") * sp.Matrix([wx, wy, wt])))
    assert _zero(lhs - g * symbolic.hat((wx, wy, wt)) * symbolic.inverse(g))


def _velocity_at(fn, pose_exprs, rate_exprs):
    """fn (body or spatial velocity) at a pose given by expressions, via fresh symbols."""
    P = sp.symbols("P_x P_y P_theta", real=True)
    R = sp.symbols("R_x R_y R_theta", real=True)
    general = fn(P, R)
    return general.subs(dict(zip(P, pose_exprs)) | dict(zip(R, rate_exprs)), simultaneous=True)


def test_TgLh_preserves_body_velocity():
    """The velocity T_gL_h g_dot at h g has the body velocity of g_dot at g (Section 2.9)."""
    pose = symbolic.pose_coordinates(symbolic.se2_matrix(u, v, b) * symbolic.se2_matrix(x, y, th))
    moved = _symbolic("TgLh") * sp.Matrix(RATES)
    assert _zero(_velocity_at(symbolic.body_velocity, pose, moved) - _symbolic("body_velocity"))


def test_TgRh_preserves_spatial_velocity():
    """The velocity T_gR_h g_dot at g h has the spatial velocity of g_dot at g (Section 2.9)."""
    pose = symbolic.pose_coordinates(symbolic.se2_matrix(x, y, th) * symbolic.se2_matrix(u, v, b))
    moved = _symbolic("TgRh") * sp.Matrix(RATES)
    assert _zero(_velocity_at(symbolic.spatial_velocity, pose, moved) - _symbolic("spatial_velocity"))


def test_lifted_actions_are_jacobians_of_the_actions():
    """(h g(t))' in coordinates equals T_gL_h g_dot, and (g(t) h)' equals T_gR_h g_dot (eqs. (64), (79))."""
    hg = symbolic.pose_coordinates(symbolic.se2_matrix(u, v, b) * symbolic.se2_matrix(x, y, th))
    gh = symbolic.pose_coordinates(symbolic.se2_matrix(x, y, th) * symbolic.se2_matrix(u, v, b))
    assert _zero(symbolic.time_derivative(hg, G, RATES) - _symbolic("TgLh") * sp.Matrix(RATES))
    assert _zero(symbolic.time_derivative(gh, G, RATES) - _symbolic("TgRh") * sp.Matrix(RATES))


def test_time_derivative_of_g_is_g_times_body_velocity():
    """g_dot = g hat(xi_b) (eq. (39)) and g_dot = hat(xi_s) g (eq. (38))."""
    g = symbolic.se2_matrix(x, y, th)
    g_dot = symbolic.time_derivative(g, G, RATES)
    assert _zero(g_dot - g * symbolic.hat(list(_symbolic("body_velocity"))))
    assert _zero(g_dot - symbolic.hat(list(_symbolic("spatial_velocity"))) * g)


def test_exp_agrees_with_truncated_series(pts):
    """exp(t hat(xi)) against the Appendix-B series sum_k (t hat(xi))^k / k!, k <= 40."""
    t = sp.Symbol("t", real=True)
    f = _lam((wx, wy, wt, t), symbolic.exp((wx, wy, wt), t))
    rng = np.random.default_rng(7)
    for xi in pts["xi"]:
        tt = rng.uniform(-1.5, 1.5)
        a = num_hat(xi) * tt
        term, series = np.eye(3), np.eye(3)
        for k in range(1, 41):
            term = term @ a / k
            series = series + term
        np.testing.assert_allclose(f(*xi, tt), series, rtol=RTOL, atol=ATOL)


def test_exp_is_one_parameter_subgroup():
    """exp(s xi) exp(t xi) = exp((s + t) xi), symbolically (paper eqs. (42)-(44))."""
    s_, t_ = sp.symbols("s t", real=True)
    xi = (wx, wy, wt)
    assert _zero(symbolic.exp(xi, s_) * symbolic.exp(xi, t_) - symbolic.exp(xi, s_ + t_))


def test_inverse_and_compose_are_group_operations():
    g = symbolic.se2_matrix(x, y, th)
    assert symbolic.compose(g, symbolic.inverse(g)) == sp.eye(3)
    assert symbolic.compose(symbolic.inverse(g), g) == sp.eye(3)


# ------------------------------------------------------------------ helpers added for the paper
def test_rotation_angle_reads_sums_exactly():
    assert symbolic.rotation_angle(symbolic.se2_matrix(u, v, b) * symbolic.se2_matrix(x, y, th)) == b + th
    assert symbolic.rotation_angle(symbolic.se2_matrix(x, y, 0)) == 0
    assert symbolic.rotation_angle(symbolic.exp((wx, wy, wt), 2)) == 2 * wt
    assert symbolic.rotation_angle(symbolic.se2_matrix(x, y, th)[:2, :2]) == th


def test_pose_coordinates_of_products():
    c = symbolic.pose_coordinates(symbolic.se2_matrix(x, y, th) * symbolic.se2_matrix(u, v, b))
    expected = sp.Matrix([x + u * sp.cos(th) - v * sp.sin(th), y + u * sp.sin(th) + v * sp.cos(th), th + b])
    assert _zero(c - expected)


def test_bad_input_raises_clear_errors():
    with pytest.raises(TypeError, match="sympy Matrix"):
        symbolic.rotation_angle([[1, 0], [0, 1]])
    with pytest.raises(ValueError, match="3x3 or 2x2"):
        symbolic.rotation_angle(sp.zeros(2, 3))
    with pytest.raises(ValueError, match="not a rotation"):
        symbolic.rotation_angle(sp.Matrix([[1, 2], [0, 1]]))
    with pytest.raises(ValueError, match="last row"):
        symbolic.pose_coordinates(sp.Matrix([[1, 0, x], [0, 1, y], [0, 0, 2]]))
    with pytest.raises(ValueError, match="3x3"):
        symbolic.pose_coordinates(sp.eye(2))
    with pytest.raises(ValueError, match="2 coordinates but 3 rates"):
        symbolic.time_derivative(x + y, (x, y), RATES)
    with pytest.raises(ValueError, match="Symbols"):
        symbolic.time_derivative(x, (x + 1,), (xd,))
    with pytest.raises(ValueError, match="not of the form"):
        symbolic.vee(sp.eye(3))


def test_doctests_of_symbolic():
    failures, _ = doctest.testmod(symbolic, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0


# ------------------------------------------------------------------ one argument convention
#: Each function of a pose, called with the pose ``g``; ``h`` is a second pose.
POSE_FUNCTIONS = {
    "compose": lambda g: symbolic.compose(g, H),
    "compose (h)": lambda g: symbolic.compose(H, g),
    "inverse": symbolic.inverse,
    "adjoint": symbolic.adjoint,
    "TgLh": lambda g: symbolic.TgLh(g, H),
    "TgLh (h)": lambda g: symbolic.TgLh(G, g),
    "TgRh": lambda g: symbolic.TgRh(g, H),
    "TeLg": symbolic.TeLg,
    "TgLginv": symbolic.TgLginv,
    "TeRg": symbolic.TeRg,
    "TgRginv": symbolic.TgRginv,
    "body_velocity": lambda g: symbolic.body_velocity(g, RATES),
    "spatial_velocity": lambda g: symbolic.spatial_velocity(g, RATES),
    "point_velocity": lambda g: symbolic.point_velocity(g, RATES, (u, v)),
    "velocity_field": lambda g: symbolic.velocity_field(g, (wx, wy, wt), (u, v)),
}
#: Each function of a twist, called with the twist ``xi``.
TWIST_FUNCTIONS = {
    "hat": symbolic.hat,
    "exp": symbolic.exp,
    "exp_limit_omega_zero": symbolic.exp_limit_omega_zero,
    "bracket": lambda xi: symbolic.bracket(xi, (u, v, b)),
    "bracket (eta)": lambda xi: symbolic.bracket((u, v, b), xi),
    "ad": symbolic.ad,
    "velocity_field (xi_b)": lambda xi: symbolic.velocity_field(G, xi, (u, v)),
    "body_velocity (g_dot)": lambda xi: symbolic.body_velocity(G, xi),
}
POSE_FORMS = {
    "tuple": lambda p: tuple(p),
    "list": lambda p: list(p),
    "column": lambda p: sp.Matrix(p),
    "row": lambda p: sp.Matrix([list(p)]),
    "matrix": lambda p: symbolic.se2_matrix(*p),
}
TWIST_FORMS = {k: f for k, f in POSE_FORMS.items() if k != "matrix"}


@pytest.mark.parametrize("form", [k for k in POSE_FORMS if k != "tuple"])
@pytest.mark.parametrize("name", POSE_FUNCTIONS)
def test_every_pose_argument_takes_coordinates_or_the_matrix(name, form):
    fn = POSE_FUNCTIONS[name]
    assert _zero(fn(POSE_FORMS[form](G)) - fn(G))


@pytest.mark.parametrize("form", [k for k in TWIST_FORMS if k != "tuple"])
@pytest.mark.parametrize("name", TWIST_FUNCTIONS)
def test_every_twist_argument_takes_a_sequence_or_a_column(name, form):
    fn = TWIST_FUNCTIONS[name]
    xi = (wx, wy, wt)
    assert _zero(fn(TWIST_FORMS[form](xi)) - fn(xi))


def test_the_example_of_issue_15_adjoint_of_coordinates():
    """``symbolic.adjoint`` took a Matrix only ("'tuple' object has no attribute 'inv'")."""
    assert symbolic.adjoint(G) == _symbolic("adjoint")
    assert symbolic.adjoint([0, 0, 0]) == sp.eye(3)


T = sp.Symbol("t", real=True)
#: A pose along a curve, as expressions of t (x = cos t, theta = t^2), and its rates.
CURVE = (sp.cos(T), 3 * sp.sin(2 * T), T**2)
CURVE_RATES = tuple(sp.diff(c, T) for c in CURVE)


def _along_curve(m):
    """A result in the plain symbols, evaluated on CURVE (the reference for expressions of t)."""
    return sp.Matrix(m).subs(dict(zip(G + RATES, CURVE + CURVE_RATES)), simultaneous=True)


@pytest.mark.parametrize("name", ["body_velocity", "spatial_velocity"])
def test_velocities_of_expressions_of_t_differentiate_in_t(name):
    fn = getattr(symbolic, name)
    expected = _along_curve(_symbolic(name))
    assert _zero(fn(CURVE) - expected)
    assert _zero(fn(CURVE, t=T) - expected)
    assert _zero(fn(CURVE, CURVE_RATES) - expected)                  # rates given
    assert _zero(fn(symbolic.se2_matrix(*CURVE)) - expected)        # the matrix g(t)


@pytest.mark.parametrize("name", ["body_velocity", "spatial_velocity"])
def test_velocities_of_expressions_of_t_match_numeric(name):
    f = sp.lambdify(T, getattr(symbolic, name)(CURVE), "numpy")
    pose = sp.lambdify(T, sp.Matrix(CURVE), "numpy")
    rates = sp.lambdify(T, sp.Matrix(CURVE_RATES), "numpy")
    for tt in np.linspace(-2.0, 2.0, 7):
        expected = getattr(velocities, name)(SE2.from_xy_theta(np.ravel(pose(tt))), np.ravel(rates(tt)))
        np.testing.assert_allclose(np.ravel(f(tt)), expected, rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("name", ["TgLh", "TgRh", "TeLg", "TgLginv", "TeRg", "TgRginv", "adjoint"])
def test_functions_of_a_pose_take_expressions_of_t(name):
    fn = POSE_FUNCTIONS[name]
    assert _zero(fn(CURVE) - _along_curve(fn(G)))


def test_point_velocity_of_expressions_of_t():
    expected = _along_curve(symbolic.point_velocity(G, RATES, (u, v)))
    assert _zero(symbolic.point_velocity(CURVE, None, (u, v)) - expected)
    assert _zero(symbolic.point_velocity(CURVE, CURVE_RATES, (u, v)) - expected)
    field = symbolic.velocity_field(CURVE, (wx, wy, wt), (u, v))
    assert _zero(field - _along_curve(symbolic.velocity_field(G, (wx, wy, wt), (u, v))))


def test_the_time_symbol_is_given_or_found():
    a, s = sp.symbols("a s", real=True)
    # several free symbols: the one named t is time
    assert _zero(symbolic.body_velocity((a * T, 0, 0)) - sp.Matrix([a, 0, 0]))
    # one free symbol, whatever its name, is time
    assert _zero(symbolic.body_velocity((s**2, 0, 0)) - sp.Matrix([2 * s, 0, 0]))
    assert _zero(symbolic.body_velocity((a * s, 0, 0), t=s) - sp.Matrix([a, 0, 0]))
    assert symbolic.body_velocity((1, 2, 3)) == sp.zeros(3, 1)          # a constant pose
    with pytest.raises(ValueError, match="'t'"):
        symbolic.body_velocity((a * s, 0, 0))
    with pytest.raises(TypeError, match="'t'"):
        symbolic.spatial_velocity((a * s, 0, 0), t="s")


BAD_POSES = {"a string": ("xyz", TypeError), "a 2x2 Matrix": (sp.eye(2), TypeError),
             "2 entries": ((x, y), ValueError), "a number": (1.5, TypeError),
             "non-sympy entries": ((x, "y", th), TypeError)}


@pytest.mark.parametrize("bad", BAD_POSES)
@pytest.mark.parametrize("name", POSE_FUNCTIONS)
def test_a_wrong_pose_names_the_argument(name, bad):
    value, exc = BAD_POSES[bad]
    argument = "'h'" if "(h)" in name else "'g'"
    with pytest.raises(exc, match=argument):
        POSE_FUNCTIONS[name](value)


BAD_TWISTS = {"a string": ("abc", TypeError), "a 3x3 Matrix": (sp.eye(3), TypeError),
              "4 entries": ((1, 2, 3, 4), ValueError), "None": (None, TypeError)}
TWIST_ARGUMENTS = {"bracket (eta)": "'eta'", "velocity_field (xi_b)": "'xi_b'"}


@pytest.mark.parametrize("bad", BAD_TWISTS)
@pytest.mark.parametrize("name", [k for k in TWIST_FUNCTIONS if k != "body_velocity (g_dot)"])
def test_a_wrong_twist_names_the_argument(name, bad):
    value, exc = BAD_TWISTS[bad]
    with pytest.raises(exc, match=TWIST_ARGUMENTS.get(name, "'xi'")):
        TWIST_FUNCTIONS[name](value)


@pytest.mark.parametrize("bad", [b for b in BAD_TWISTS if b != "None"])
def test_wrong_rates_name_the_argument(bad):
    value, exc = BAD_TWISTS[bad]
    for fn in (symbolic.body_velocity, symbolic.spatial_velocity):
        with pytest.raises(exc, match="'g_dot'"):
            fn(G, value)
    with pytest.raises(exc, match="'g_dot'"):
        symbolic.point_velocity(G, value, (u, v))


def test_a_wrong_matrix_for_the_readers_names_the_argument():
    for fn in (symbolic.vee, symbolic.coordinates, symbolic.pose_coordinates):
        with pytest.raises(TypeError, match="'m'"):
            fn(G)


def test_lifted_actions_hold_h_fixed_even_when_it_shares_symbols_with_g():
    """T_g L_h at h = g: the Jacobian in g with h held, then h set to g (not d(g g)/dg)."""
    for name in ("TgLh", "TgRh"):
        fn = getattr(symbolic, name)
        assert _zero(fn(G, G) - _symbolic(name).subs(dict(zip(H, G)), simultaneous=True))


def test_instantaneous_centre_takes_either_pose_and_expressions_of_t():
    xi = (wx, wy, wt)
    c = symbolic.instantaneous_centre(G, xi)
    assert _zero(symbolic.instantaneous_centre(symbolic.se2_matrix(*G), xi) - c)
    assert _zero(symbolic.instantaneous_centre(CURVE, xi) - _along_curve(c))
    with pytest.raises(TypeError, match="instantaneous_centre: argument 'g'"):
        symbolic.instantaneous_centre("xyz", xi)
