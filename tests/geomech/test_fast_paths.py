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

from geomech import se2
from geomech import SE2, KinematicSnake, get_num_threads, set_num_threads
from geomech.se2 import _BLOCK, _PARALLEL_BLOCK, _PARALLEL_MIN, _half_cot_half, _sinc_and_cosc
from geomech.locomotion.snake import _adj3, _det3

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


_NO_KERNELS = "geomech._kernels not built (no C compiler at install time)"
needs_kernels = pytest.mark.skipif(se2._compiled_module is None, reason=_NO_KERNELS)


# ---------------------------------------------------------------------- threads
@pytest.fixture
def restore_threads():
    old = se2._threads["n"]
    yield
    se2._threads["n"] = old


@pytest.fixture
def restore_compiled():
    old = se2._compiled["on"]
    yield
    se2._compiled["on"] = old


@pytest.mark.parametrize("compiled", [True, False], ids=["compiled", "numpy"])
@pytest.mark.parametrize("n", [_PARALLEL_MIN, _PARALLEL_MIN + 12_345, 3 * _PARALLEL_BLOCK * 4 + 1])
def test_threaded_batches_equal_single_threaded_bitwise(n, compiled, restore_threads, restore_compiled):
    """Large batches split over threads give exactly the single-threaded result, whatever the count."""
    if compiled and se2._compiled_module is None:
        pytest.skip(_NO_KERNELS)
    se2.set_compiled_kernels(compiled)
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


# ---------------------------------------------------------------------- the compiled kernel
def _numpy_rounds_complex_products_with_fma() -> bool:
    """numpy's SIMD complex product fuses its multiply-adds where the CPU has AVX2 and FMA3."""
    from numpy._core._multiarray_umath import __cpu_features__ as features

    return bool(features.get("FMA3") and features.get("AVX2"))


def test_the_compiled_kernel_is_built_where_ci_runs():
    """`make setup` builds geomech._kernels (gcc is on every machine CI runs on)."""
    import os

    from geomech import compiled_kernels

    if not os.environ.get("CI"):
        pytest.skip("only CI requires the compiled kernel; elsewhere the numpy path is a valid install")
    assert se2._compiled_module is not None, "geomech._kernels was not built: is a C compiler installed?"
    assert compiled_kernels()


@needs_kernels
@pytest.mark.parametrize("n", [1, 7, _BLOCK + 11, _PARALLEL_MIN + 5])
def test_compiled_kernels_equal_the_numpy_path(n, restore_compiled, restore_threads):
    """exp and log to the bit (the same operations in the same order); compose too where both fuse."""
    from geomech import set_compiled_kernels

    rng = np.random.default_rng(40 + n)
    xi = _twists(rng, max(n, 8))[:n].reshape(n, 1, 3)  # a 2-D batch, with w = 0, +-pi, tiny w
    g, h = SE2.exp(xi), SE2.exp(rng.normal(size=(n, 1, 3)) * 4.0)
    gp = g.parameters.copy()
    gp[:2, 0] = [[-1.0, 0.0, 1.0, 2.0], [-1.0, -0.0, 1.0, 2.0]][:n]  # theta = pi; atan2 gives -pi
    g = SE2(gp)
    results = {}
    for on in (True, False):
        set_compiled_kernels(on)
        for threads in (1, 2):
            set_num_threads(threads)
            results[on, threads] = (SE2.exp(xi).parameters, g.log(), g.adjoint(), (g @ h).parameters)
    for a, b in zip(results[True, 1], results[True, 2]):
        np.testing.assert_array_equal(a, b)
    (exp_c, log_c, adj_c, compiled), (exp_n, log_n, adj_n, numpy_path) = results[True, 1], results[False, 1]
    np.testing.assert_array_equal(exp_c, exp_n)
    np.testing.assert_array_equal(log_c, log_n)
    np.testing.assert_array_equal(adj_c, adj_n)
    assert adj_c.shape == (n, 1, 3, 3) and adj_c.flags.c_contiguous
    assert exp_c.shape == compiled.shape == (n, 1, 4) and log_c.shape == (n, 1, 3)
    if se2._compiled_module.FMA and _numpy_rounds_complex_products_with_fma():
        np.testing.assert_array_equal(compiled, numpy_path)
    else:  # one rounding more or less per product
        np.testing.assert_allclose(compiled, numpy_path, rtol=0, atol=4 * np.finfo(float).eps * 10)


@needs_kernels
def test_compiled_kernel_rejects_bad_buffers():
    compose = se2._compiled_module.compose
    p, out = np.zeros((5, 4)), np.empty((5, 4))
    with pytest.raises(TypeError, match="argument 'p1' must be a C-contiguous float64"):
        compose(np.zeros((4, 5)).T, p, out)
    with pytest.raises(TypeError, match="argument 'p2' must hold float64"):
        compose(p, p.astype(np.float32), out)
    with pytest.raises(TypeError, match="argument 'out' must be a C-contiguous, writable"):
        ro = np.empty((5, 4))
        ro.flags.writeable = False
        compose(p, p, ro)
    with pytest.raises(ValueError, match="compose: arguments 'p1' 4 n, 'p2' 4 n and 'out' 4 n must hold that many "
                                         "float64 values for one n; got 20, 20 and 16 values"):
        compose(p, p, np.empty((4, 4)))
    with pytest.raises(ValueError, match="got 6, 6 and 6"):
        compose(np.zeros(6), np.zeros(6), np.empty(6))
    with pytest.raises(ValueError, match="compose: argument 'out' must not overlap the inputs"):
        compose(p, out, out)
    exp_rows, log_rows = se2._compiled_module.exp_rows, se2._compiled_module.log_rows
    xi, t = np.zeros((5, 3)), np.zeros(5)
    with pytest.raises(ValueError, match="exp_rows: arguments 'xi' 3 n, 't' 1 n and 'out' 4 n must hold that many "
                                         "float64 values for one n; got 15, 4 and 20 values"):
        exp_rows(xi, t[:4], out, 1e-4)
    with pytest.raises(TypeError, match="exp_rows: argument 'xi' must be a C-contiguous float64 array"):
        exp_rows(np.zeros((3, 5)).T, t, out, 1e-4)
    with pytest.raises(TypeError):  # the threshold must be a number
        exp_rows(xi, t, out, "small")
    with pytest.raises(ValueError, match="log_rows: argument 'out' must not overlap the inputs"):
        log_rows(p, t, p.reshape(-1)[:15], 1e-4)
    with pytest.raises(ValueError, match="log_rows: arguments 'p' 4 n, 'a' 1 n and 'out' 3 n must hold"):
        log_rows(p, t, np.empty((4, 3)), 1e-4)
    adjoint_rows = se2._compiled_module.adjoint_rows
    with pytest.raises(ValueError, match="adjoint_rows: arguments 'p' 4 n and 'out' 9 n must hold that many float64 "
                                         "values for one n; got 20 and 36 values"):
        adjoint_rows(p, np.empty((4, 3, 3)))
    with pytest.raises(TypeError, match="adjoint_rows: argument 'out' must be a C-contiguous, writable float64"):
        adjoint_rows(p, np.empty((5, 3, 3), order="F"))


def test_set_compiled_kernels_switches_and_validates(restore_compiled):
    from geomech import compiled_kernels, set_compiled_kernels

    with pytest.raises(ValueError, match="set_compiled_kernels: argument 'on' must be True or False"):
        set_compiled_kernels(1)
    assert set_compiled_kernels(False) in (True, False)
    assert compiled_kernels() is False
    g = SE2.from_xy_theta([[1.0, 2.0, 0.3], [0.0, -1.0, 2.0]])
    assert (g @ g.inverse()).allclose(SE2.identity(batch_shape=(2,)))
    if se2._compiled_module is None:
        with pytest.raises(RuntimeError, match="compiled kernels were not built"):
            set_compiled_kernels(True)
    else:
        assert set_compiled_kernels(True) is False
        assert compiled_kernels() is True


@pytest.mark.parametrize("env, expected", [("0", "False"), ("1", None), ("yes", "GEOMECH_COMPILED must be 0 or 1")])
def test_compiled_environment_variable(env, expected):
    import os
    import subprocess
    import sys

    code = "import geomech; print(geomech.compiled_kernels())"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "GEOMECH_COMPILED": env})
    if expected is None:  # "1": the kernel where it was built
        assert run.stdout.strip() == str(se2._compiled_module is not None), run.stderr
    elif expected.startswith("GEOMECH"):
        assert run.returncode != 0 and expected in run.stderr
    else:
        assert run.stdout.strip() == expected, run.stderr
