"""Kinematic snake: Pfaffian constraints, local connection, singular set, conventions (eqs. (118)-(120))."""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech import SE2
from geomech.locomotion.hatton import (
    connection_from_hatton,
    connection_to_hatton,
    link_index_to_hatton,
    shape_from_hatton,
    shape_to_hatton,
)

CONNECTED = {
    "paper": lambda: geomech.KinematicSnake.paper(1.0),
    "N3-unequal": lambda: geomech.KinematicSnake([0.7, 1.2, 0.4]),
    "N3-body1": lambda: geomech.KinematicSnake([0.7, 1.2, 0.4], body_link=1),
    "N4-unequal": lambda: geomech.KinematicSnake([0.5, 1.0, 0.8, 0.3], wheels=(1, 2, 4)),
    "N5-unequal": lambda: geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], wheels=(1, 3, 5)),
    "N5-unwheeled-body": lambda: geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], wheels=(1, 2, 5)),
}


@pytest.mark.parametrize("name", CONNECTED)
def test_connection_satisfies_the_constraints(name, rng):
    snake = CONNECTED[name]()
    a = rng.uniform(-2.5, 2.5, size=(40, snake.n_joints))
    ad = rng.normal(size=a.shape)
    A = snake.connection(a)
    assert A.shape == (40, 3, snake.n_joints)
    xi = snake.body_velocity(a, ad)
    np.testing.assert_allclose(xi, np.einsum("kij,kj->ki", A, ad), rtol=1e-14, atol=1e-14)
    om = snake.pfaffian(a)
    assert om.shape == (40, 3, snake.n_links + 2)
    resid = np.einsum("kij,kj->ki", om, np.concatenate([xi, ad], axis=-1))
    scale = 1.0 + np.abs(xi).max(axis=-1, keepdims=True)
    np.testing.assert_allclose(resid / scale, 0.0, atol=1e-11)
    # the wheels' lateral body velocities vanish
    v = snake.link_velocities(a, xi, ad)
    np.testing.assert_allclose(v[:, [w - 1 for w in snake.wheels], 1] / scale, 0.0, atol=1e-11)


def test_connection_grid_is_vectorised():
    snake = geomech.KinematicSnake.paper()
    g = np.linspace(-1.2, 1.2, 40)
    a = np.stack(np.meshgrid(g + 0.013, g, indexing="ij"), axis=-1)  # off the diagonal
    A = snake.connection(a)
    assert A.shape == (40, 40, 3, 2)
    for i, j in [(0, 0), (3, 17), (39, 5)]:
        np.testing.assert_allclose(A[i, j], snake.connection(a[i, j]), rtol=1e-14)


def test_pfaffian_with_all_wheels_and_no_connection():
    snake = geomech.KinematicSnake([1.0, 0.5, 0.7, 0.9])
    assert snake.pfaffian(np.zeros((2, 3))).shape == (2, 4, 6)
    with pytest.raises(ValueError, match=r"4 wheels give 4 constraints on 3 \+ 3 velocities"):
        snake.connection([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"exactly three wheeled links"):
        snake.simulate(geomech.EllipseGait([0, 0], [0.1, 0.1]))
    with pytest.raises(ValueError, match=r"2 wheel\(s\) leave the body velocity undetermined"):
        geomech.KinematicSnake([1, 1, 1], wheels=(1, 3)).connection([0.1, 0.2])


def test_numeric_connection_equals_symbolic_and_printed_119(rng):
    import sympy as sp

    from geomech.symbolic import snake as snake_symbolic

    f = sp.lambdify((snake_symbolic.L, snake_symbolic.alpha1, snake_symbolic.alpha2), snake_symbolic.connection(), "numpy")
    from geomech_book import paper

    printed = {n: {"printed": paper.get(n).printed} for n in ("(119)", "(120)")}
    fp = sp.lambdify((snake_symbolic.L, snake_symbolic.alpha1, snake_symbolic.alpha2), printed["(119)"]["printed"], "numpy")
    fd = sp.lambdify((snake_symbolic.alpha1, snake_symbolic.alpha2), printed["(120)"]["printed"], "numpy")
    for _ in range(8):
        Lv = rng.uniform(0.3, 2.0)
        a = rng.uniform(-2.8, 2.8, size=2)
        snake = geomech.KinematicSnake.paper(Lv)
        A = snake.connection(a)
        np.testing.assert_allclose(A, np.array(f(Lv, *a), dtype=float), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(A, np.array(fp(Lv, *a), dtype=float), rtol=1e-12, atol=1e-12)
        # D(alpha) = (L/2) D_paper = 2 L sin((a1 - a2)/2) cos(a1/2) cos(a2/2)
        D = snake.constraint_determinant(a)
        np.testing.assert_allclose(D, 0.5 * Lv * fd(*a), rtol=1e-12)
        np.testing.assert_allclose(D, 2 * Lv * np.sin((a[0] - a[1]) / 2) * np.cos(a[0] / 2) * np.cos(a[1] / 2), rtol=1e-12)


@pytest.mark.parametrize("name", CONNECTED)
def test_determinant_is_axle_concurrency(name, rng):
    """D = det[x_i^T, x_i . p_i] over the wheeled links (in the body frame): zero iff the axles meet."""
    snake = CONNECTED[name]()
    a = rng.uniform(-2.5, 2.5, size=(20, snake.n_joints))
    poses = snake.link_poses(a)
    w = [i - 1 for i in snake.wheels]
    R = poses.rotation_matrix()[:, w]  # (20, 3, 2, 2)
    xdir = R[..., :, 0]
    p = poses.translation()[:, w]
    lines = np.concatenate([xdir, np.einsum("kwi,kwi->kw", xdir, p)[..., None]], axis=-1)
    np.testing.assert_allclose(snake.constraint_determinant(a), np.linalg.det(lines), atol=1e-12)


def test_singular_set_of_the_paper_snake_is_the_diagonal():
    snake = geomech.KinematicSnake.paper()
    diag = np.array([[0.3, 0.3], [-1.0, -1.0], [0.0, 0.0], [2.5, 2.5]])
    assert np.all(snake.is_singular(diag))
    assert not np.any(snake.is_singular(diag + [1e-3, 0.0]))
    with pytest.raises(ValueError, match=r"argument 'alpha' contains 1 shape\(s\) on the singular set"):
        snake.connection([[0.3, 0.3], [0.1, 0.2]])
    with pytest.raises(ValueError, match=r"singular set"):
        snake.body_velocity([0.4, 0.4], [1.0, -1.0])
    A = snake.connection([[0.3, 0.3], [0.1, 0.2]], singular="nan")
    assert np.all(np.isnan(A[0])) and np.all(np.isfinite(A[1]))
    # at a concurrent shape the axle lines meet in one point (the arc's centre)
    a = np.array([0.5, 0.5])
    poses = snake.link_poses(a)
    R = poses.rotation_matrix()
    p = poses.translation()
    # intersect axle 1 and axle 3 (lines p_i + s y_i), check axle 2 passes through it
    y1, y3 = R[0, :, 1], R[2, :, 1]
    s = np.linalg.solve(np.column_stack([y1, -y3]), p[2] - p[0])
    c = p[0] + s[0] * y1
    y2 = R[1, :, 1]
    assert abs(y2[0] * (c - p[1])[1] - y2[1] * (c - p[1])[0]) < 1e-12


# ---------------------------------------------------------------------- conventions
def _hatton_poses(lengths_rear_to_front, alpha_h, body_index):
    """Independent construction in the Hatton convention: links rear to front, joint j is the
    angle of link j+1 relative to link j, chain laid out along +x (towards the front)."""
    n = len(lengths_rear_to_front)
    theta = np.zeros(n)
    for j in range(1, n):
        theta[j] = theta[j - 1] + alpha_h[j - 1]
    pos = np.zeros((n, 2))
    for j in range(1, n):
        d0 = 0.5 * lengths_rear_to_front[j - 1] * np.array([np.cos(theta[j - 1]), np.sin(theta[j - 1])])
        d1 = 0.5 * lengths_rear_to_front[j] * np.array([np.cos(theta[j]), np.sin(theta[j])])
        pos[j] = pos[j - 1] + d0 + d1
    # express in the body link's frame
    R = np.array([[np.cos(theta[body_index]), np.sin(theta[body_index])], [-np.sin(theta[body_index]), np.cos(theta[body_index])]])
    return theta - theta[body_index], (pos - pos[body_index]) @ R.T


def test_hatton_convention_independent_implementation(rng):
    lengths = np.array([0.6, 0.9, 1.1, 0.7, 0.5])  # front to rear
    snake = geomech.KinematicSnake(lengths, wheels=(1, 3, 5))
    n = len(lengths)
    for _ in range(4):
        a = rng.uniform(-1.5, 1.5, size=n - 1)
        ad = rng.normal(size=n - 1)
        ah, adh = shape_to_hatton(a), shape_to_hatton(ad)
        body_h = int(link_index_to_hatton(snake.body_link, n)) - 1
        # poses of the Hatton chain agree with this library's link poses after renumbering
        th, pos = _hatton_poses(lengths[::-1], ah, body_h)
        lp = snake.link_poses(a)
        np.testing.assert_allclose(lp.translation()[::-1], pos, atol=1e-12)
        np.testing.assert_allclose(np.angle(np.exp(1j * (lp.rotation_angle()[::-1] - th))), 0.0, atol=1e-12)
        # xi = -A_h alpha_dot_h: lateral velocities of the wheels vanish (finite differences in
        # the Hatton chain, body velocity from the converted connection)
        A_h = connection_to_hatton(snake.connection(a))
        xi = -A_h @ adh
        eps = 1e-6
        wheels_h = [int(link_index_to_hatton(w, n)) - 1 for w in snake.wheels]

        def world(t):
            thh, ph = _hatton_poses(lengths[::-1], ah + t * adh, body_h)
            gb = SE2.exp(t * xi)
            return gb.rotation_angle() + thh, gb @ ph

        (t_p, p_p), (t_m, p_m) = world(eps), world(-eps)
        vel = (p_p - p_m) / (2 * eps)
        th0, _ = world(0.0)
        for w in wheels_h:
            axle = np.array([-np.sin(th0[w]), np.cos(th0[w])])
            assert abs(vel[w] @ axle) < 1e-8
        np.testing.assert_allclose(connection_from_hatton(A_h), snake.connection(a), rtol=1e-15)
        np.testing.assert_allclose(shape_from_hatton(ah), a)


def test_hatton_convention_matches_sysplotter_three_link_formula(rng):
    """sysplotter's sysf_three_link_kinematic.m: A_num = R [[R + L cos a2, R + L cos a1], [0, 0],
    [sin a2, sin a1]], A_den = R (sin a1 - sin a2) + L sin(a1 - a2), xi = -A alpha_dot, with R
    half the outer links and L half the middle link."""
    for Rh, Lh in [(1 / 6, 1 / 6), (0.3, 0.7), (0.8, 0.25)]:
        snake = geomech.KinematicSnake([2 * Rh, 2 * Lh, 2 * Rh])
        for _ in range(3):
            a = rng.uniform(-1.5, 1.5, size=2)
            a1, a2 = shape_to_hatton(a)
            ref = Rh * np.array([[Rh + Lh * np.cos(a2), Rh + Lh * np.cos(a1)], [0, 0], [np.sin(a2), np.sin(a1)]])
            ref /= Rh * (np.sin(a1) - np.sin(a2)) + Lh * np.sin(a1 - a2)
            np.testing.assert_allclose(connection_to_hatton(snake.connection(a)), ref, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("lengths, body, wheels", [([1.0, 1.0, 1.0], 2, (1, 2, 3)), ([0.7, 1.3, 0.9, 1.1], 2, (1, 3, 4)),
                                                   ([1.0, 2.0, 0.5, 1.5, 1.0], 3, (1, 3, 5)), ([1.0, 1.0, 1.0], 1, (1, 2, 3))])
def test_cramers_rule_agrees_with_a_linear_solve(lengths, body, wheels, rng):
    """numerator / D (Cramer's rule) equals -omega_xi^-1 omega_alpha solved by LAPACK, and omega_xi num = -D omega_alpha."""
    snake = geomech.KinematicSnake(lengths, body_link=body, wheels=wheels)
    alpha = rng.uniform(-2.0, 2.0, (50, snake.n_joints))
    omega = snake.pfaffian(alpha)
    num, det = snake.connection_parts(alpha)
    ok = np.abs(det) > 1e-3
    np.testing.assert_allclose(det, np.linalg.det(omega[..., :3]), atol=1e-12)
    np.testing.assert_allclose(omega[..., :3] @ num, -det[:, None, None] * omega[..., 3:], atol=1e-12)
    np.testing.assert_allclose(snake.connection(alpha[ok]), np.linalg.solve(omega[ok][..., :3], -omega[ok][..., 3:]),
                               rtol=1e-9, atol=1e-9)


def test_link_index_to_hatton():
    assert link_index_to_hatton(1, 3) == 3
    np.testing.assert_array_equal(link_index_to_hatton(np.arange(1, 6), 5), [5, 4, 3, 2, 1])
    with pytest.raises(ValueError, match=r"link_index_to_hatton: argument 'i' must hold link numbers in 1..3"):
        link_index_to_hatton(4, 3)
    with pytest.raises(ValueError, match=r"argument 'n_links' must be an integer >= 3"):
        link_index_to_hatton(1, 2.0)


# ---------------------------------------------------------------------- the convention switch
@pytest.mark.parametrize("name", CONNECTED)
def test_connection_in_hattons_convention_matches_the_converters(name, rng):
    snake = CONNECTED[name]()
    alpha_h = rng.uniform(-1.5, 1.5, size=(6, snake.n_joints))  # shapes in Hatton's convention
    rates_h = rng.normal(size=alpha_h.shape)
    A_h = snake.connection(alpha_h, convention="hatton")
    np.testing.assert_allclose(A_h, connection_to_hatton(snake.connection(shape_from_hatton(alpha_h))), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(connection_from_hatton(A_h), snake.connection(shape_from_hatton(alpha_h)), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(snake.connection(alpha_h[0], convention="paper"), snake.connection(alpha_h[0]))
    # xi = -A_h alpha_dot_h: the same body velocity of the same body frame
    xi = snake.body_velocity(alpha_h, rates_h, convention="hatton")
    np.testing.assert_allclose(xi, -np.einsum("kij,kj->ki", A_h, rates_h), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(xi, snake.body_velocity(shape_from_hatton(alpha_h), shape_from_hatton(rates_h)), rtol=1e-14, atol=1e-14)


def test_evaluating_at_a_shape_of_the_other_convention_is_the_mistake_the_switch_prevents():
    snake = geomech.KinematicSnake([0.3, 0.25, 0.25, 0.2], wheels=(1, 3, 4))
    alpha_h = np.array([0.4, -0.3, 0.7])
    wrong = connection_to_hatton(snake.connection(alpha_h))  # Hatton's shape read as the paper's
    assert np.abs(wrong - snake.connection(alpha_h, convention="hatton")).max() > 0.1


@pytest.mark.parametrize("convention", ["Hatton", "sysplotter", "", None, 1, ("hatton",)])
def test_unknown_convention_is_refused(convention):
    snake = geomech.KinematicSnake.paper()
    with pytest.raises(ValueError, match=r"KinematicSnake.connection: argument 'convention' must be 'paper' or 'hatton'"):
        snake.connection([0.3, -0.2], convention=convention)
    with pytest.raises(ValueError, match=r"KinematicSnake.body_velocity: argument 'convention' must be 'paper' or 'hatton'"):
        snake.body_velocity([0.3, -0.2], [1.0, 0.0], convention=convention)


def test_singular_shape_is_named_in_the_users_convention():
    snake = geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7], wheels=(1, 2, 4))
    singular = [0.0, 0.3, -0.3]  # links 1, 2 and 4 parallel: alpha_1 = 0, alpha_2 + alpha_3 = 0
    assert snake.is_singular(singular)
    with pytest.raises(ValueError, match=r"contains 1 shape\(s\) on the singular set D = 0 \(first: alpha = \[-0\.3, 0\.3, 0\.0\]\)"):
        snake.connection([[0.1, 0.2, 0.3], shape_to_hatton(singular)], convention="hatton")
    A = snake.connection([[0.1, 0.2, 0.3], shape_to_hatton(singular)], singular="nan", convention="hatton")
    assert np.all(np.isfinite(A[0])) and np.all(np.isnan(A[1]))
    with pytest.raises(ValueError, match=r"body_velocity: .*first: alpha = \[-0\.3, 0\.3, 0\.0\]\).*simulate\(\) takes the limit"):
        snake.body_velocity(shape_to_hatton(singular), [1.0, 0.0, 0.0], convention="hatton")


def test_body_velocity_parts_are_the_connection_parts_applied(rng):
    snake = geomech.KinematicSnake([0.7, 1.3, 0.9, 1.1], wheels=(1, 3, 4))
    alpha = rng.uniform(-2.0, 2.0, (30, 3))
    rates = rng.normal(size=alpha.shape)
    num, det = snake.connection_parts(alpha)
    n, d = snake.body_velocity_parts(alpha, rates)
    np.testing.assert_array_equal(d, det)
    np.testing.assert_allclose(n, np.einsum("kij,kj->ki", num, rates), rtol=1e-12, atol=1e-12)
    n1, _ = snake.body_velocity_parts(alpha[0], rates)  # one shape, many rates: broadcast
    np.testing.assert_allclose(n1, np.einsum("ij,kj->ki", num[0], rates), rtol=1e-12, atol=1e-12)
