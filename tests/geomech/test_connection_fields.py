"""Connection vector fields, height functions, Stokes' theorem and the Magnus expansion."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import geomech
from geomech import SE2, bracket
from geomech.locomotion import connection_fields
from geomech.locomotion.body_frames import centroid_frame, connection_in_frame
from geomech.symbolic import snake as snake_symbolic

PAPER = geomech.KinematicSnake.paper(1.0)
FOUR = geomech.KinematicSnake([1.15, 1.05, 0.95, 0.85], wheels=(1, 2, 4))
FIVE = geomech.KinematicSnake([1.0] * 5, wheels=(1, 3, 5))
OFF_DIAGONAL = geomech.EllipseGait([0.5, -0.5], [0.3, 0.2], tilt=0.3)


@pytest.fixture(scope="module")
def sympy_connection():
    A = snake_symbolic.connection().subs(snake_symbolic.L, 1)
    dA1 = A.diff(snake_symbolic.alpha1)
    dA2 = A.diff(snake_symbolic.alpha2)
    args = (snake_symbolic.alpha1, snake_symbolic.alpha2)

    def vectorised(M):
        fs = [[sp.lambdify(args, M[i, j], "numpy") for j in range(M.shape[1])] for i in range(M.shape[0])]

        def f(a1, a2):  # (n,) -> (n, rows, cols); constant entries broadcast
            return np.stack([np.stack([np.broadcast_to(fij(a1, a2), a1.shape) for fij in row], -1) for row in fs], -2)

        return f

    return vectorised(A), vectorised(dA1), vectorised(dA2)


def _random_shapes(rng, n=40):
    """Shapes in |alpha| < 1.4 at least 0.1 rad away from the diagonal."""
    a = rng.uniform(-1.4, 1.4, size=(4 * n, 2))
    a = a[np.abs(a[:, 0] - a[:, 1]) > 0.15]
    return a[:n]


# ---------------------------------------------------------------------- fields
def test_component_index():
    assert [connection_fields.component_index(c) for c in ("x", "y", "theta", "θ", 0, 2)] == [0, 1, 2, 2, 0, 2]
    for bad in ("z", 3, True, None, 1.0):
        with pytest.raises(ValueError, match="argument 'component' must be one of"):
            connection_fields.component_index(bad)


def test_shape_grid_layout():
    g = connection_fields.shape_grid(0.5, 5, center=(0.1, -0.2))
    assert g.shape == (5, 5, 2)
    np.testing.assert_allclose(g[0, :, 0], 0.1 + np.linspace(-0.5, 0.5, 5))  # alpha_1 along columns
    np.testing.assert_allclose(g[:, 0, 1], -0.2 + np.linspace(-0.5, 0.5, 5))
    with pytest.raises(ValueError, match="'limit' must be a positive number"):
        connection_fields.shape_grid(-1.0)
    with pytest.raises(ValueError, match="'n' must be an integer >= 2"):
        connection_fields.shape_grid(1.0, 1)


def test_connection_field_is_a_row_of_the_connection(rng):
    a = _random_shapes(rng)
    A = PAPER.connection(a)
    for k, name in enumerate(connection_fields.COMPONENTS):
        np.testing.assert_array_equal(connection_fields.connection_field(PAPER, a, name), A[:, k, :])
    # xi_k = A^k . alpha_dot
    ad = rng.normal(size=a.shape)
    xi = PAPER.body_velocity(a, ad)
    for k, name in enumerate(connection_fields.COMPONENTS):
        np.testing.assert_allclose(np.einsum("ni,ni->n", connection_fields.connection_field(PAPER, a, name), ad), xi[:, k], atol=1e-12)


def test_y_field_vanishes_and_field_is_nan_on_the_diagonal():
    grid = connection_fields.shape_grid(np.radians(80), 25)
    Fy = connection_fields.connection_field(PAPER, grid, "y")
    finite = np.isfinite(Fy).all(axis=-1)
    assert np.all(Fy[finite] == 0.0)
    diag = np.isclose(grid[..., 0], grid[..., 1])
    assert np.all(~finite == diag) and diag.sum() == 25
    # also for unequal links: the body link carries a wheel
    other = geomech.KinematicSnake([0.6, 1.3, 0.9])
    assert np.abs(connection_fields.connection_field(other, [[0.3, -0.4], [-0.2, 0.5]], "y")).max() == 0.0


def test_connection_matches_sympy(rng, sympy_connection):
    fA, _, _ = sympy_connection
    a = _random_shapes(rng)
    A_sym = fA(a[:, 0], a[:, 1])
    np.testing.assert_allclose(PAPER.connection(a), A_sym, rtol=1e-10, atol=1e-10)


def test_connection_jacobian_matches_sympy(rng, sympy_connection):
    _, f1, f2 = sympy_connection
    a = _random_shapes(rng)
    dA = connection_fields.connection_jacobian(PAPER, a)
    d1, d2 = f1(a[:, 0], a[:, 1]), f2(a[:, 0], a[:, 1])
    scale = np.abs(d1).max() + np.abs(d2).max()
    np.testing.assert_allclose(dA[..., 0], d1, atol=1e-9 * scale)
    np.testing.assert_allclose(dA[..., 1], d2, atol=1e-9 * scale)
    H = connection_fields.height_functions(PAPER, a)
    np.testing.assert_allclose(H, d1[:, :, 1] - d2[:, :, 0], atol=1e-9 * scale)
    assert np.all(H[:, 1] == 0.0)


def test_height_function_diverges_like_inverse_square_distance():
    """Near the diagonal A_x1 ~ A_x2 ~ (L/2) / u, u = alpha_1 - alpha_2, so dA_x ~ -L / u^2."""
    a0 = 0.3
    u = np.array([0.08, 0.04, 0.02])
    pts = np.stack([a0 + u / 2, a0 - u / 2], axis=-1)
    H = connection_fields.height_functions(PAPER, pts, step=1e-4)
    predicted = -1.0 / u**2
    np.testing.assert_allclose(H[:, 0] / predicted, 1.0, atol=3e-3)
    assert np.all(np.isnan(connection_fields.height_functions(PAPER, [[0.3, 0.3]])))


def test_lie_bracket_term(rng):
    a = _random_shapes(rng)
    A = PAPER.connection(a)
    br = connection_fields.lie_bracket_term(PAPER, a)
    np.testing.assert_allclose(br, bracket(A[:, :, 0], A[:, :, 1]), atol=1e-12)
    # only y: (0, A_theta1 A_x2 - A_theta2 A_x1, 0)
    np.testing.assert_allclose(br[:, 1], A[:, 2, 0] * A[:, 0, 1] - A[:, 2, 1] * A[:, 0, 0], atol=1e-12)
    assert np.all(br[:, [0, 2]] == 0.0)
    assert np.all(np.isnan(connection_fields.lie_bracket_term(PAPER, [0.2, 0.2])))
    np.testing.assert_allclose(connection_fields.total_lie_bracket(PAPER, a), connection_fields.height_functions(PAPER, a) + br, atol=1e-12)


# ---------------------------------------------------------------------- the curvature 2-form, n joints
def _off_singular(snake, rng, n=12):
    """Shapes in |alpha| < 0.9 at a first-order distance of at least 0.15 rad from D = 0."""
    a = rng.uniform(-0.9, 0.9, size=(20 * n, snake.n_joints))
    return a[connection_fields.distance_to_singular_set(snake, a) > 0.15][:n]


def test_curvature_of_two_joints_is_the_height_functions_and_bracket(rng):
    a = _random_shapes(rng)
    F, total = connection_fields.curvature(PAPER, a), connection_fields.curvature(PAPER, a, total=True)
    assert F.shape == (len(a), 3, 2, 2)
    np.testing.assert_array_equal(F[..., 0, 1], connection_fields.height_functions(PAPER, a))  # one code path
    np.testing.assert_array_equal(total[..., 0, 1], connection_fields.total_lie_bracket(PAPER, a))
    np.testing.assert_array_equal(-F[..., 1, 0], connection_fields.height_functions(PAPER, a))
    assert np.all(np.isnan(connection_fields.curvature(PAPER, [0.3, 0.3])))
    beta = lambda alpha: centroid_frame(PAPER, alpha)  # noqa: E731 - the frame= argument: the same code path
    np.testing.assert_array_equal(connection_fields.curvature(PAPER, a, frame=beta, total=True)[..., 0, 1],
                                  connection_fields.total_lie_bracket(PAPER, a, frame=beta))


def test_curvature_in_another_frame_is_the_line_integral_of_its_connection(rng):
    beta = lambda alpha: centroid_frame(FIVE, alpha)  # noqa: E731
    a0 = _off_singular(FIVE, rng, 1)[0]
    F = connection_fields.curvature(FIVE, a0, frame=beta)
    t, r = 2 * np.pi * np.arange(64) / 64, 0.01
    alpha = a0 + r * (np.cos(t)[:, None] * np.eye(4)[1] + np.sin(t)[:, None] * np.eye(4)[3])
    alpha_dot = r * (-np.sin(t)[:, None] * np.eye(4)[1] + np.cos(t)[:, None] * np.eye(4)[3])
    loop = np.einsum("mki,mi->k", connection_in_frame(FIVE, alpha, beta), alpha_dot) * (2 * np.pi / 64)
    np.testing.assert_allclose(loop / (np.pi * r**2), F[:, 1, 3], rtol=2e-3, atol=2e-3 * np.abs(F).max())


@pytest.mark.parametrize("snake", [FOUR, FIVE], ids=["four links", "five links"])
def test_curvature_is_antisymmetric_and_the_exterior_derivative(snake, rng):
    a = _off_singular(snake, rng)
    F, total = connection_fields.curvature(snake, a), connection_fields.curvature(snake, a, total=True)
    n = snake.n_joints
    assert F.shape == total.shape == (len(a), 3, n, n)
    np.testing.assert_array_equal(F, -np.swapaxes(F, -1, -2))
    np.testing.assert_array_equal(total, -np.swapaxes(total, -1, -2))
    dA = connection_fields.connection_jacobian(snake, a)  # dA[k, i, j] = d A_ki / d alpha_j
    A = snake.connection(a)
    for i in range(n):
        for j in range(n):
            np.testing.assert_allclose(F[..., i, j], dA[..., :, j, i] - dA[..., :, i, j], atol=1e-13)
            np.testing.assert_allclose(total[..., i, j] - F[..., i, j], bracket(A[..., i], A[..., j]), atol=1e-12)


@pytest.mark.parametrize("snake", [FOUR, FIVE], ids=["four links", "five links"])
def test_curvature_is_the_line_integral_around_small_loops_stokes(snake, rng):
    """oint A^k dalpha around a circle of radius r in the (i, j) plane = F^k_ij pi r^2 (1 + O(r^2))."""
    a0 = _off_singular(snake, rng, 1)[0]
    F = connection_fields.curvature(snake, a0)
    t = 2 * np.pi * np.arange(64) / 64
    r = 0.01
    for i, j in [(0, 1), (1, 2), (0, snake.n_joints - 1)]:
        e_i, e_j = np.eye(snake.n_joints)[i], np.eye(snake.n_joints)[j]
        alpha = a0 + r * (np.cos(t)[:, None] * e_i + np.sin(t)[:, None] * e_j)
        alpha_dot = r * (-np.sin(t)[:, None] * e_i + np.cos(t)[:, None] * e_j)
        loop = np.einsum("mki,mi->k", snake.connection(alpha), alpha_dot) * (2 * np.pi / 64)
        np.testing.assert_allclose(loop / (np.pi * r**2), F[:, i, j], rtol=2e-3, atol=2e-3 * np.abs(F).max())


def test_fields_and_distance_for_more_joints(rng):
    a = _off_singular(FIVE, rng)
    np.testing.assert_array_equal(connection_fields.connection_field(FIVE, a, "theta"), FIVE.connection(a)[:, 2])
    report = geomech.check_gait(FIVE, geomech.serpenoid_gait(4, 0.5, 1.0))
    assert np.all(connection_fields.distance_to_singular_set(FIVE, report.alpha_at_crossings) < 1e-8)
    d = connection_fields.distance_to_singular_set(FIVE, a)
    assert np.all(d > 0.15)


def test_field_arrows():
    f = np.array([[3.0, 4.0], [0.0, 0.0], [np.nan, np.nan], [0.3, 0.4]])
    out = connection_fields.field_arrows(f, spacing=0.2, saturation=5.0)
    # direction kept, length |v| / (1 + |v|/s) * 0.9 spacing / s
    np.testing.assert_allclose(out[0], f[0] / 2 * (0.18 / 5))
    np.testing.assert_allclose(out[3], f[3] / 1.1 * (0.18 / 5))
    assert np.all(out[1:3] == 0.0)
    assert np.abs(connection_fields.field_arrows(np.zeros((3, 2)), 1.0)).max() == 0.0
    with pytest.raises(ValueError, match="'field' must have shape"):
        connection_fields.field_arrows(np.zeros(3), 1.0)
    with pytest.raises(ValueError, match="'spacing' must be a positive number"):
        connection_fields.field_arrows(f, 0.0)


# ---------------------------------------------------------------------- gait geometry
def test_gait_points_and_curve():
    g = geomech.paper_gait("25rad")
    t, a = connection_fields.gait_points(g)
    np.testing.assert_allclose(t, np.arange(5) * np.pi / 2)
    np.testing.assert_allclose(a, g.alpha(t))
    t, a = connection_fields.gait_curve(g, 16)
    assert t.shape == (17,) and np.allclose(a[0], a[-1])
    with pytest.raises(ValueError, match="must be periodic"):
        connection_fields.gait_points(geomech.FunctionGait(lambda t: np.stack([t, t], -1), lambda t: np.ones(t.shape + (2,)), 2))
    with pytest.raises(ValueError, match="'n' must be an integer >= 2"):
        connection_fields.gait_points(g, 1)
    with pytest.raises(TypeError, match="'gait' must be a Gait, got str"):
        connection_fields.gait_curve("gait")


@pytest.mark.parametrize("phase", ["25deg", "25rad", "-60deg"])
def test_signed_area_of_the_paper_gait(phase):
    g = geomech.paper_gait(phase)
    assert connection_fields.signed_area(g) == pytest.approx(np.pi * g.amplitude**2 * np.sin(g.phase), rel=1e-12)


def test_winding_numbers_and_enclosed_integral():
    ccw = geomech.EllipseGait([0.2, -0.1], [0.5, 0.3], tilt=0.4)
    cw = geomech.EllipseGait([0.2, -0.1], [0.5, 0.3], tilt=0.4, clockwise=True)
    pts = np.array([[0.2, -0.1], [0.5, 0.0], [2.0, 2.0]])
    np.testing.assert_array_equal(connection_fields.winding_numbers(ccw, pts), [1, 1, 0])
    np.testing.assert_array_equal(connection_fields.winding_numbers(cw, pts), [-1, -1, 0])
    one = lambda a: np.ones(a.shape[:-1])
    assert connection_fields.enclosed_integral(one, ccw) == pytest.approx(np.pi * 0.15, rel=1e-12)
    assert connection_fields.enclosed_integral(one, cw) == pytest.approx(-np.pi * 0.15, rel=1e-12)
    # first moments: iint alpha = area * centre, for any apex of the cone
    mom = connection_fields.enclosed_integral(lambda a: a, ccw, center=[0.3, 0.0])
    np.testing.assert_allclose(mom, np.pi * 0.15 * np.array([0.2, -0.1]), atol=1e-12)
    # a figure eight: the two lobes have winding numbers +1 and -1 and cancel
    eight = geomech.FourierGait([[0.0, 0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.3]], period=1.0)
    assert abs(connection_fields.signed_area(eight)) < 1e-12
    assert abs(connection_fields.enclosed_integral(one, eight)) < 1e-12
    w = connection_fields.winding_numbers(eight, [[0.35, 0.05], [-0.35, 0.05]])
    assert sorted(w.tolist()) == [-1, 1]
    with pytest.raises(TypeError, match="'f' must be a callable"):
        connection_fields.enclosed_integral(1.0, ccw)
    with pytest.raises(ValueError, match="'points' must have shape"):
        connection_fields.winding_numbers(ccw, [1.0, 2.0, 3.0])


def test_distance_to_singular_set():
    a = np.array([[0.3, 0.1], [-0.5, -0.45], [1.0, 1.0]])
    d = connection_fields.distance_to_singular_set(PAPER, a)
    np.testing.assert_allclose(d[:2], np.abs(a[:2, 0] - a[:2, 1]) / np.sqrt(2), rtol=0.05)
    assert d[2] < 1e-12


# ---------------------------------------------------------------------- Stokes and Magnus
def test_stokes_theorem_for_a_gait_avoiding_the_singular_set():
    c = connection_fields.stokes_comparison(PAPER, OFF_DIAGONAL)
    assert not c.crosses_singular_set and c.crossings.size == 0
    np.testing.assert_allclose(c.height_integral, c.line_integral, atol=1e-9)
    assert c.line_integral[1] == 0.0  # the y field is zero ...
    assert abs(c.net[1]) > 0.01  # ... yet the snake moves sideways: the Lie bracket term
    assert np.sign(c.total_lie_bracket_integral[1]) == np.sign(c.net[1])
    # theta: exact (abelian), x: first order
    assert c.line_integral[2] == pytest.approx(c.net[2], abs=1e-10)
    tr = PAPER.simulate(OFF_DIAGONAL)
    np.testing.assert_allclose(c.net, tr.net_displacement(), atol=1e-12)
    np.testing.assert_allclose(c.net_log, (tr.g[0].inverse() @ tr.g[-1]).log(), atol=1e-12)


def test_second_order_estimates_are_accurate_to_third_order():
    """Shrinking a loop by 2 shrinks the estimates' errors about 8 times (leading terms: 4)."""
    errs_tlb, errs_mag, size = [], [], []
    for eps in (0.1, 0.05, 0.025):
        g = geomech.EllipseGait([0.5, -0.5], [eps, 0.7 * eps], tilt=0.5)
        c = connection_fields.stokes_comparison(PAPER, g)
        errs_tlb.append(np.abs(c.total_lie_bracket_integral - c.net_log).max())
        errs_mag.append(np.abs(c.magnus2 - c.net_log).max())
        size.append(np.abs(c.net_log).max())
    for errs in (errs_tlb, errs_mag):
        ratios = np.array(errs[:-1]) / np.array(errs[1:])
        assert np.all(ratios > 6.0) and np.all(ratios < 10)
    ratios = np.array(size[:-1]) / np.array(size[1:])
    assert np.all(ratios > 3.5) and np.all(ratios < 4.5)


def test_magnus_second_order_is_the_double_integral():
    tr = PAPER.simulate(geomech.paper_gait("25deg"), steps_per_period=2048)
    h = tr.t[1] - tr.t[0]
    xi = tr.xi
    Xi = np.concatenate([[np.zeros(3)], np.cumsum(0.5 * (xi[1:] + xi[:-1]) * h, axis=0)])
    brute = np.trapezoid(xi, dx=h, axis=0) + 0.5 * np.trapezoid(bracket(Xi, xi), dx=h, axis=0)
    np.testing.assert_allclose(connection_fields.magnus_second_order(tr), brute, atol=1e-6)
    # and it does not depend on the sampling (spectral accuracy)
    coarse = PAPER.simulate(geomech.paper_gait("25deg"), steps_per_period=128)
    np.testing.assert_allclose(connection_fields.magnus_second_order(coarse), connection_fields.magnus_second_order(tr), atol=1e-12)


def test_magnus_is_accurate_for_a_small_loop():
    g = geomech.EllipseGait([0.6, -0.6], [0.02, 0.02])
    tr = PAPER.simulate(g, steps_per_period=256)
    exact = (tr.g[0].inverse() @ tr.g[-1]).log()
    assert np.abs(connection_fields.magnus_second_order(tr) - exact).max() < 5e-3 * np.abs(exact).max()
    assert np.abs(connection_fields.line_integrals(tr) - exact).max() > 1e-2 * np.abs(exact).max()  # y needs the bracket


@pytest.mark.parametrize("phase", ["25deg", "25rad"])
def test_paper_gait_encloses_the_singular_set(phase):
    g = geomech.paper_gait(phase)
    c = connection_fields.stokes_comparison(PAPER, g)
    assert c.crosses_singular_set and c.crossings.size == 2
    assert np.all(np.isnan(c.height_integral)) and np.all(np.isnan(c.total_lie_bracket_integral))
    np.testing.assert_allclose(c.net, PAPER.simulate(g).net_displacement(), atol=1e-12)
    # the line integral: x is a first-order estimate, y is 0, theta exact (= 0 by symmetry)
    assert c.line_integral[1] == 0.0 and abs(c.line_integral[2]) < 1e-12
    assert abs(c.line_integral[0] - c.net[0]) < 0.05 * abs(c.net[0])
    assert np.sign(c.magnus2[1]) == np.sign(c.net[1])
    assert abs(c.magnus2[1] - c.net[1]) < 0.1 * abs(c.net[1])
    # the height function of x is not integrable across the diagonal: ~ 1/band
    ex = connection_fields.excised_height_integrals(PAPER, g, [0.1, 0.05, 0.025], n_t=512, n_r=48)
    r = ex[1:, 0] / ex[:-1, 0]
    assert np.all(np.abs(r - 2) < 0.25)
    assert np.sign(ex[-1, 0]) == -np.sign(c.signed_area) * 1.0  # the opposite sign of the line integral's
    assert np.abs(ex[:, 2]).max() < 1e-9  # theta: the divergences cancel by the symmetry alpha -> -alpha


@pytest.mark.parametrize(
    "call, exc, pattern",
    [
        (lambda: connection_fields.connection_field("snake", [0.1, 0.2], "x"), TypeError, "'snake' must be a KinematicSnake"),
        (lambda: connection_fields.height_functions(FIVE, [0.1, 0.2, 0.3, 0.4]), ValueError,
         "height_functions: argument 'snake' has 4 joints"),
        (lambda: connection_fields.curvature(FIVE, [0.1, 0.2]), ValueError, r"curvature: argument 'alpha' must have shape \(\.\.\., 4\)"),
        (lambda: connection_fields.curvature(FIVE, [0.1, 0.2, 0.3, 0.4], step=1.0), ValueError, "curvature: argument 'step'"),
        (lambda: connection_fields.curvature(FIVE, [0.1, 0.2, 0.3, 0.4], total=1), TypeError, "curvature: argument 'total'"),
        (lambda: connection_fields.curvature(geomech.KinematicSnake([1] * 5, wheels=(1, 3)), [0.1] * 4), ValueError,
         "curvature: argument 'snake' has no local connection"),
        (lambda: connection_fields.connection_field(geomech.KinematicSnake([1, 1, 1]).__class__([1, 1, 1], wheels=(1, 2)), [0.1, 0.2], "x"),
         ValueError, "'snake' has no local connection"),
        (lambda: connection_fields.connection_field(PAPER, [0.1, 0.2, 0.3], "x"), ValueError, r"'alpha' must have shape \(\.\.\., 2\)"),
        (lambda: connection_fields.connection_field(PAPER, [0.1, np.nan], "x"), ValueError, "'alpha' contains 1 non-finite"),
        (lambda: connection_fields.connection_jacobian(PAPER, [0.1, 0.2], step=0), ValueError, "'step' must be a number between 1e-05 and 0.1 radians"),
        (lambda: connection_fields.signed_area(geomech.FourierGait(np.zeros((3, 3)), period=1.0)), ValueError, "must have 2 shape variables"),
        (lambda: connection_fields.line_integrals("trajectory"), TypeError, "'trajectory' must be a Trajectory"),
        (lambda: connection_fields.magnus_second_order(PAPER.simulate(geomech.paper_gait(), periods=0.5, steps_per_period=64)),
         ValueError, "whole number of periods"),
        (lambda: connection_fields.excised_height_integrals(PAPER, geomech.paper_gait(), [0.0]), ValueError, "'bands' must hold positive"),
        (lambda: connection_fields.stokes_comparison(PAPER, geomech.paper_gait(), steps_per_period=4), ValueError, "'steps_per_period' must be an integer >= 8"),
    ],
)
def test_bad_input_is_refused(call, exc, pattern):
    with pytest.raises(exc, match=pattern):
        call()


def test_field_alignment_and_velocity_zeros():
    gait = geomech.paper_gait("25deg")
    t = np.array([0.0, np.pi / 2, np.pi, 1.5 * np.pi])
    al = connection_fields.field_alignment(PAPER, gait, t, "theta")
    xi = PAPER.body_velocity(gait.alpha(t), gait.alpha_dot(t))
    np.testing.assert_allclose(al["xi"], xi[:, 2], atol=1e-12)
    assert np.all(np.sign(al["cos_angle"]) == np.sign(xi[:, 2]))
    assert np.all(np.isnan(connection_fields.field_alignment(PAPER, gait, t, "y")["cos_angle"]))
    tr = PAPER.simulate(gait, steps_per_period=1024)
    z = connection_fields.velocity_zeros(tr, "theta")
    assert z.size == 2
    # at those instants the theta arrow is perpendicular to the gait: no turning
    np.testing.assert_allclose(connection_fields.field_alignment(PAPER, gait, z, "theta")["cos_angle"], 0.0, atol=1e-5)
    assert connection_fields.velocity_zeros(tr, "x").size == 0  # xi_x > 0 throughout: never perpendicular
    with pytest.raises(TypeError, match="'trajectory' must be a Trajectory"):
        connection_fields.velocity_zeros(None, "x")
