"""The optimised kernels agree with the reference expressions they replace.

``SE2.exp`` / ``log`` / ``@`` / ``adjoint`` run blocked kernels (se2.py) and
``KinematicSnake.connection`` a closed form of the three Pfaffian rows (snake.py). Here each
is compared with the plain formulas (``_sinc_and_cosc``, ``_half_cot_half``, the Jacobian
propagation of ``pfaffian``), over random inputs, batches larger than one block, odd shapes
and the edge cases (w = 0, tiny w, theta = +-pi, non-contiguous input, broadcasting).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from geomech import SE2, KinematicSnake, get_num_threads, set_num_threads
from geomech.se2 import _BLOCK, _PARALLEL_BLOCK, _PARALLEL_MIN, _half_cot_half, _sinc_and_cosc
from geomech.snake import _adj3, _det3

TOL = dict(rtol=1e-13, atol=1e-14)


def _twists(rng, n):
    xi = rng.normal(size=(n, 3)) * np.array([2.0, 2.0, 3.0])
    xi[: n // 8, 2] *= 1e-6  # tiny angles, below the series threshold
    xi[0, 2] = 0.0
    xi[1, 2] = np.pi
    xi[2, 2] = -np.pi
    xi[3, 2] = 1e-4
    xi[4, 2] = 50.0
    return xi


def _exp_reference(xi):
    vx, vy, w = xi[..., 0], xi[..., 1], xi[..., 2]
    sinc, cosc = _sinc_and_cosc(w)
    return np.stack([np.cos(w), np.sin(w), sinc * vx - cosc * vy, cosc * vx + sinc * vy], axis=-1)


def _log_reference(p):
    c, s, x, y = (p[..., i] for i in range(4))
    theta = np.arctan2(s, c)
    theta = np.where(theta == -np.pi, np.pi, theta)
    a = _half_cot_half(theta, c, s)
    b = 0.5 * theta
    return np.stack([a * x + b * y, -b * x + a * y, theta], axis=-1)


@pytest.mark.parametrize("n", [1, 7, _BLOCK + 3])
def test_exp_matches_reference(n):
    xi = _twists(np.random.default_rng(n), max(n, 8))[:n]
    np.testing.assert_allclose(SE2.exp(xi).parameters, _exp_reference(xi), **TOL)
    for row in xi[:8]:  # the single-element path
        np.testing.assert_allclose(SE2.exp(row).parameters, _exp_reference(row), **TOL)
    # a 2-D batch and a non-contiguous view
    xi2 = _twists(np.random.default_rng(1), 24).reshape(2, 4, 3, 3)[:, ::2, 1]
    np.testing.assert_allclose(SE2.exp(xi2).parameters, _exp_reference(xi2), **TOL)


def test_exp_is_a_rotation_and_matches_series_at_zero():
    xi = np.array([[1.0, 2.0, 0.0], [1.0, 2.0, 1e-300], [3.0, -1.0, 5e-324]])
    p = SE2.exp(xi).parameters
    np.testing.assert_array_equal(p[:, 2:], xi[:, :2])
    np.testing.assert_allclose(np.hypot(p[:, 0], p[:, 1]), 1.0, rtol=0, atol=1e-15)


@pytest.mark.parametrize("n", [1, 9, _BLOCK + 5])
def test_log_matches_reference(n):
    rng = np.random.default_rng(10 + n)
    xyt = np.column_stack([rng.uniform(-10, 10, (n, 2)), rng.uniform(-np.pi, np.pi, n)])
    edge = np.array([[1.0, 2.0, 0.0], [1.0, 2.0, np.pi], [1.0, 2.0, -np.pi], [1.0, 2.0, 1e-5], [0.5, 1.0, np.pi / 2]])
    xyt = np.concatenate([edge, xyt])[:max(n, 5)]
    g = SE2.from_xy_theta(xyt)
    np.testing.assert_allclose(g.log(), _log_reference(g.parameters), **TOL)
    # the single element and a 2-D batch
    np.testing.assert_allclose(g[1].log(), _log_reference(g[1].parameters), **TOL)
    assert g[1].log()[2] == np.pi and g[2].log()[2] == np.pi  # (-pi, pi]


def test_compose_matches_reference():
    rng = np.random.default_rng(3)
    g = SE2.exp(_twists(rng, _BLOCK + 11))
    h = SE2.exp(_twists(rng, _BLOCK + 11))

    def ref(p1, p2):
        c1, s1, x1, y1 = (p1[..., i] for i in range(4))
        c2, s2, x2, y2 = (p2[..., i] for i in range(4))
        return np.stack([c1 * c2 - s1 * s2, s1 * c2 + c1 * s2, x1 + c1 * x2 - s1 * y2, y1 + s1 * x2 + c1 * y2], -1)

    np.testing.assert_allclose((g @ h).parameters, ref(g.parameters, h.parameters), **TOL)
    np.testing.assert_allclose((g[3] @ h[5]).parameters, ref(g[3].parameters, h[5].parameters), **TOL)
    # broadcasting: (n, 1) @ (1, m) and a single element against a batch
    a, b = SE2(g.parameters[:5, None, :]), SE2(h.parameters[None, :4, :])
    np.testing.assert_allclose((a @ b).parameters, ref(a.parameters, b.parameters), **TOL)
    np.testing.assert_allclose((g[0] @ h[:6]).parameters, ref(g[0].parameters, h[:6].parameters), **TOL)
    assert (a @ b).batch_shape == (5, 4)
    with pytest.raises(ValueError, match="batch shapes do not broadcast"):
        g[:3] @ h[:4]


def test_adjoint_matches_reference():
    g = SE2.exp(_twists(np.random.default_rng(4), _BLOCK + 2))
    c, s, x, y = (g.parameters[..., i] for i in range(4))
    ref = np.zeros(g.batch_shape + (3, 3))
    ref[..., 0, 0], ref[..., 0, 1], ref[..., 0, 2] = c, -s, y
    ref[..., 1, 0], ref[..., 1, 1], ref[..., 1, 2] = s, c, -x
    ref[..., 2, 2] = 1.0
    np.testing.assert_array_equal(g.adjoint(), ref)
    np.testing.assert_array_equal(g[7].adjoint(), ref[7])
    g2 = SE2._wrap(g.parameters[:12].reshape(3, 4, 4).copy())  # no renormalisation
    np.testing.assert_array_equal(g2.adjoint(), ref[:12].reshape(3, 4, 3, 3))


def _connection_reference(snake, alpha):
    om = snake.pfaffian(alpha)
    num, det = -_adj3(om[..., :3]) @ om[..., 3:], _det3(om[..., :3])
    return num, det


SNAKES = [((1.0, 1.0, 1.0), None, None), ((0.7, 1.3, 0.9), 1, None), ((0.7, 1.3, 0.9), 3, None)] + [
    ((0.8, 1.1, 0.6, 1.4, 0.9), body, wheels)
    for body, wheels in itertools.product((1, 3, 5), [(1, 2, 3), (1, 3, 5), (2, 4, 5), (3, 4, 5)])
]


@pytest.mark.parametrize("lengths, body, wheels", SNAKES)
def test_connection_matches_the_jacobian_path(lengths, body, wheels):
    snake = KinematicSnake(lengths, body_link=body, wheels=wheels or (1, 2, 3))
    rng = np.random.default_rng(len(lengths) * 10 + (body or 0))
    alpha = rng.uniform(-2.5, 2.5, (300, snake.n_joints))
    num, det = snake.connection_parts(alpha)
    rnum, rdet = _connection_reference(snake, alpha)
    scale = np.abs(rdet).max()
    np.testing.assert_allclose(det, rdet, rtol=0, atol=1e-14 * scale)
    np.testing.assert_allclose(num, rnum, rtol=0, atol=1e-14 * np.abs(rnum).max())
    np.testing.assert_allclose(snake.constraint_determinant(alpha), det, rtol=0, atol=0)
    ok = np.abs(rdet) > 1e-3 * scale
    A = snake.connection(alpha[ok])
    np.testing.assert_allclose(A, rnum[ok] / rdet[ok][:, None, None], rtol=1e-11, atol=1e-11)


def test_connection_shapes_blocks_and_singular_points():
    snake = KinematicSnake.paper()
    a = np.linspace(-2.0, 2.0, 101)
    grid = np.stack(np.meshgrid(a, a, indexing="ij"), axis=-1)  # 10201 > one block, with the diagonal
    A = snake.connection(grid, singular="nan")
    assert A.shape == (101, 101, 3, 2)
    diag = np.isnan(A[..., 0, 0])
    np.testing.assert_array_equal(diag, np.eye(101, dtype=bool))
    assert np.all(np.isnan(A[diag])) and np.all(np.isfinite(A[~diag]))
    rnum, rdet = _connection_reference(snake, grid[~diag])
    np.testing.assert_allclose(A[~diag], rnum / rdet[:, None, None], rtol=1e-11, atol=1e-12)
    assert float(np.abs(A[~diag][:, 1]).max()) == 0.0  # the body link's own wheel: no lateral velocity
    with pytest.raises(ValueError, match="singular set"):
        snake.connection(grid)
    assert snake.connection([0.3, -0.2]).shape == (3, 2)
    assert snake.constraint_determinant([0.3, -0.2]).shape == ()


def test_crossing_through_an_exact_zero_of_D_is_found():
    """At 144 steps a sample lands on the crossing, where the closed form gives D = 0 exactly."""
    from geomech import paper_gait

    gait = paper_gait("25deg")
    tr = KinematicSnake.paper().simulate(gait, steps_per_period=144)
    expected = np.sort(np.mod(np.array([0.0, np.pi]) - gait.phase / 2, 2 * np.pi))
    np.testing.assert_allclose(np.sort(tr.singular_crossings), expected, atol=1e-12)


# ---------------------------------------------------------------------- threads
@pytest.fixture
def restore_threads():
    from geomech import se2

    old = se2._threads["n"]
    yield
    se2._threads["n"] = old


@pytest.mark.parametrize("n", [_PARALLEL_MIN, _PARALLEL_MIN + 12_345, 3 * _PARALLEL_BLOCK * 4 + 1])
def test_threaded_batches_equal_single_threaded_bitwise(n, restore_threads):
    """Large batches split over threads give exactly the single-threaded result, whatever the count."""
    rng = np.random.default_rng(n)
    xi = _twists(rng, n)
    g, h = SE2.exp(xi), SE2.exp(rng.normal(size=(n, 3)))
    results = {}
    for threads in (1, 2, 3, 5):
        set_num_threads(threads)
        assert get_num_threads() == threads
        results[threads] = (SE2.exp(xi).parameters, g.log(), (g @ h).parameters, np.asarray(g.adjoint()))
    for threads in (2, 3, 5):
        for a, b in zip(results[1], results[threads]):
            np.testing.assert_array_equal(a, b)
    # and the single-threaded kernels agree with the reference formulas
    np.testing.assert_allclose(results[1][0], _exp_reference(xi), **TOL)


def test_threaded_batch_keeps_its_shape(restore_threads):
    set_num_threads(2)
    rng = np.random.default_rng(7)
    xi = rng.normal(size=(3, _PARALLEL_MIN // 2, 3))
    g = SE2.exp(xi)
    assert g.batch_shape == xi.shape[:-1]
    assert g.log().shape == xi.shape
    assert SE2.exp(g.log()).allclose(g)
    assert (g @ g.inverse()).allclose(SE2.identity(batch_shape=g.batch_shape))
    assert g.adjoint().shape == xi.shape[:-1] + (3, 3)


@pytest.mark.parametrize("bad", [0, -1, 1.5, "2", True])
def test_set_num_threads_rejects_bad_values(bad, restore_threads):
    with pytest.raises(ValueError, match="set_num_threads: argument 'n' must be a positive integer"):
        set_num_threads(bad)


@pytest.mark.parametrize("env", ["0", "two", "-3"])
def test_bad_thread_environment_variable_is_named(env, monkeypatch, restore_threads):
    set_num_threads(None)
    monkeypatch.setenv("GEOMECH_NUM_THREADS", env)
    g = SE2.identity(batch_shape=(_PARALLEL_MIN,))
    with pytest.raises(ValueError, match="GEOMECH_NUM_THREADS must be a positive integer"):
        g @ g


def test_thread_environment_variable_sets_the_default(monkeypatch, restore_threads):
    set_num_threads(None)
    monkeypatch.setenv("GEOMECH_NUM_THREADS", "3")
    assert get_num_threads() == 3


def test_threads_work_in_a_forked_child(restore_threads):
    """A forked child has no copy of the pool's threads: it must make its own (not hang)."""
    import multiprocessing as mp

    set_num_threads(2)
    xi = np.random.default_rng(3).normal(size=(_PARALLEL_MIN, 3))
    expected = (SE2.exp(xi) @ SE2.exp(xi)).parameters  # creates the pool in this process
    ctx = mp.get_context("fork")
    with ctx.Pool(1) as pool:
        got = pool.apply_async(_exp_params, (xi,)).get(timeout=120)
    np.testing.assert_array_equal(got, expected)


def _exp_params(xi):
    return (SE2.exp(xi) @ SE2.exp(xi)).parameters
