"""Kinematic snake: frame poses and body-velocity Jacobians (paper eqs. (100)-(117), Appendix D)."""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech import SE2

SNAKES = {
    "paper": lambda: geomech.KinematicSnake.paper(1.3),
    "N3-unequal": lambda: geomech.KinematicSnake([0.7, 1.2, 0.4]),
    "N4-unequal": lambda: geomech.KinematicSnake([0.5, 1.0, 0.8, 0.3], wheels=(1, 2, 4)),
    "N4-body3": lambda: geomech.KinematicSnake([0.5, 1.0, 0.8, 0.3], body_link=3, wheels=(1, 3, 4)),
    "N5-unequal": lambda: geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], wheels=(1, 3, 5)),
    "N5-body1": lambda: geomech.KinematicSnake([0.6, 0.9, 1.1, 0.7, 0.5], body_link=1, wheels=(2, 3, 5)),
}


def _shapes(snake, rng, n=7):
    return rng.uniform(-2.5, 2.5, size=(n, snake.n_joints))


def test_default_body_link_and_names():
    assert geomech.KinematicSnake.paper().body_link == 2
    assert geomech.KinematicSnake([1, 1, 1, 1]).body_link == 2  # even N: the front one of the middle two
    assert geomech.KinematicSnake([1, 1, 1, 1, 1]).body_link == 3
    s = geomech.KinematicSnake.paper()
    assert s.frame_names == ("h1", "g1", "f1", "h2", "g2", "f2", "h3", "g3", "f3")
    assert s.wheels == (1, 2, 3) and s.has_connection
    assert not geomech.KinematicSnake([1, 1, 1, 1]).has_connection


@pytest.mark.parametrize("name", SNAKES)
def test_frames_chain_rule(name, rng):
    """h_i = g_i T(L_i/2), f_i = g_i T(-L_i/2), and f_i = h_{i+1} R(alpha_i) at every joint."""
    snake = SNAKES[name]()
    a = _shapes(snake, rng)
    gb = SE2.from_xy_theta(rng.normal(size=(a.shape[0], 3)))
    fr = snake.frames(a, gb)
    assert set(fr) == set(snake.frame_names)
    for i in range(1, snake.n_links + 1):
        half = 0.5 * snake.link_lengths[i - 1]
        assert (fr[f"g{i}"] @ SE2.from_xy_theta(half, 0.0, 0.0)).allclose(fr[f"h{i}"])
        assert (fr[f"g{i}"] @ SE2.from_xy_theta(-half, 0.0, 0.0)).allclose(fr[f"f{i}"])
        assert fr[f"g{i}"].batch_shape == (a.shape[0],)
    for i in range(1, snake.n_links):
        rot = SE2.from_xy_theta(np.zeros(a.shape[0]), 0.0, a[:, i - 1])
        assert (fr[f"h{i + 1}"] @ rot).allclose(fr[f"f{i}"])
        # heading rule alpha_i = theta_i - theta_{i+1}
        d = fr[f"g{i}"].rotation_angle() - fr[f"g{i + 1}"].rotation_angle()
        np.testing.assert_allclose(np.angle(np.exp(1j * (d - a[:, i - 1]))), 0.0, atol=1e-12)
    b = snake.body_link
    assert fr[f"g{b}"].allclose(gb)
    # link_poses agrees with the frames, in the broadcast batch layout (..., N)
    lp = snake.link_poses(a, gb)
    assert lp.batch_shape == (a.shape[0], snake.n_links)
    for i in range(snake.n_links):
        assert lp[:, i].allclose(fr[f"g{i + 1}"])


def test_frames_broadcast_over_grids():
    snake = geomech.KinematicSnake.paper()
    a = np.zeros((4, 5, 2))
    fr = snake.frames(a)  # identity body pose
    assert fr["h1"].batch_shape == (4, 5)
    np.testing.assert_allclose(fr["h1"].xy_theta()[..., 0], 1.5)
    np.testing.assert_allclose(fr["f3"].xy_theta()[..., 0], -1.5)
    assert snake.link_poses(a).batch_shape == (4, 5, 3)


def test_frames_match_symbolic_derivation_and_printed_forms(rng):
    """Numeric frames == sympy derivation; and == the printed (104) (typo fixed), (A22), (A24)."""
    import sympy as sp

    from geomech.symbolic import snake as snake_symbolic

    sym = snake_symbolic.frames()
    names = list(sym)
    args = (snake_symbolic.L, snake_symbolic.x, snake_symbolic.y, snake_symbolic.theta, snake_symbolic.alpha1, snake_symbolic.alpha2)
    f = sp.lambdify(args, [sym[n] for n in names], "numpy")
    from geomech_book import paper

    printed = {n: {"printed_fixed": paper.get(n).printed} for n in ("(104)", "(A22)", "(A24)", "(107)", "(A30)")}
    fp = {k: sp.lambdify(args, printed[k]["printed_fixed"], "numpy") for k in ("(104)", "(A22)", "(A24)", "(107)", "(A30)")}
    for _ in range(5):
        Lv = rng.uniform(0.3, 2.0)
        xv, yv, tv = rng.normal(size=3)
        a1, a2 = rng.uniform(-2.5, 2.5, size=2)
        snake = geomech.KinematicSnake.paper(Lv)
        fr = snake.frames([a1, a2], SE2.from_xy_theta(xv, yv, tv))
        mats = f(Lv, xv, yv, tv, a1, a2)
        for n, m in zip(names, mats):
            np.testing.assert_allclose(fr[n].as_matrix(), np.array(m, dtype=float), atol=1e-12)
        np.testing.assert_allclose(fr["h1"].as_matrix(), fp["(104)"](Lv, xv, yv, tv, a1, a2), atol=1e-12)
        np.testing.assert_allclose(fr["h1"].as_matrix(), fp["(A24)"](Lv, xv, yv, tv, a1, a2), atol=1e-12)
        np.testing.assert_allclose(fr["g1"].as_matrix(), fp["(A22)"](Lv, xv, yv, tv, a1, a2), atol=1e-12)
        np.testing.assert_allclose(fr["f3"].as_matrix(), fp["(107)"](Lv, xv, yv, tv, a1, a2), atol=1e-12)
        np.testing.assert_allclose(fr["f3"].as_matrix(), fp["(A30)"](Lv, xv, yv, tv, a1, a2), atol=1e-12)


@pytest.mark.parametrize("name", SNAKES)
def test_jacobians_against_finite_differences_of_link_poses(name, rng):
    """xi_i = J_i [xi; alpha_dot] is g_i^-1 d g_i/dt along g_b(t) = g0 exp(t xi), alpha(t) = alpha0 + t alpha_dot."""
    snake = SNAKES[name]()
    n = 5
    a0 = _shapes(snake, rng, n)
    ad = rng.normal(size=a0.shape)
    xi = rng.normal(size=(n, 3))
    g0 = SE2.from_xy_theta(rng.normal(size=(n, 3)))
    eps = 1e-5

    def poses(t):
        return snake.link_poses(a0 + t * ad, g0 @ SE2.exp(t * xi))

    p0, pp, pm = poses(0.0), poses(eps), poses(-eps)
    fd = ((p0.inverse() @ pp).log() - (p0.inverse() @ pm).log()) / (2 * eps)  # (n, N, 3)
    J = snake.body_jacobians(a0)
    assert J.shape == (n, snake.n_links, 3, snake.n_links + 2)
    pred = np.einsum("knij,kj->kni", J, np.concatenate([xi, ad], axis=-1))
    np.testing.assert_allclose(pred, fd, atol=1e-8)
    np.testing.assert_allclose(snake.link_velocities(a0, xi, ad), pred, atol=1e-14)
    # the body link's Jacobian is [I 0] (paper eq. (108))
    b = snake.body_link - 1
    np.testing.assert_array_equal(J[:, b, :, :3], np.broadcast_to(np.eye(3), (n, 3, 3)))
    np.testing.assert_array_equal(J[:, b, :, 3:], 0.0)


def test_jacobians_match_symbolic(rng):
    import sympy as sp

    from geomech.symbolic import snake as snake_symbolic

    J = snake_symbolic.body_jacobians()
    f = sp.lambdify((snake_symbolic.L, snake_symbolic.alpha1, snake_symbolic.alpha2), [J["g1"], J["g2"], J["g3"]], "numpy")
    for _ in range(6):
        Lv = rng.uniform(0.2, 3.0)
        a = rng.uniform(-3.0, 3.0, size=2)
        num = geomech.KinematicSnake.paper(Lv).body_jacobians(a)
        np.testing.assert_allclose(num, np.array(f(Lv, *a), dtype=float), atol=1e-13)


def test_symbolic_propagation_equals_differentiation():
    import sympy as sp

    from geomech.symbolic import snake as snake_symbolic

    a, b = snake_symbolic.body_jacobians(), snake_symbolic.body_jacobians_by_differentiation()
    for k in ("g1", "g2", "g3"):
        assert sp.simplify(a[k] - b[k]) == sp.zeros(3, 5), k
