"""Charts, transition maps, embeddings and tangent vectors (geomech_book.manifolds); the chapter demos too.

The chapter's demonstrations (geomech_book.demos.manifolds: the arm, torus lines, the blocks of
Section 2.2) are tested here until they move to tests/book/.

Points of the sphere are drawn three ways plus edge cases (as in ``conftest.py``):
uniform on the sphere, near the poles, near the equator, and fixed points on the axes.
Every identity is checked in float64 with ``rtol = atol = 1e-10`` unless a finite
difference is involved.
"""

from __future__ import annotations

import doctest

import numpy as np
import pytest
import sympy as sp

from conftest import ATOL, RTOL
from geomech_book import manifolds
from geomech_book.demos import manifolds as manifold_demos
from geomech_book.demos import manifolds_symbolic

SPHERE_SAMPLERS = ("uniform", "near_north", "near_south", "near_equator", "edge")
FD_STEP = 1e-6
FD_TOL = 1e-7


def sample_sphere(kind: str, rng: np.random.Generator, n: int = 32) -> np.ndarray:
    if kind == "uniform":
        p = rng.normal(size=(n, 3))
    elif kind == "near_north":
        p = np.column_stack([1e-4 * rng.normal(size=(n, 2)), np.ones(n)])
    elif kind == "near_south":
        p = np.column_stack([1e-4 * rng.normal(size=(n, 2)), -np.ones(n)])
    elif kind == "near_equator":
        a = rng.uniform(-np.pi, np.pi, n)
        p = np.column_stack([np.cos(a), np.sin(a), 1e-6 * rng.normal(size=n)])
    elif kind == "edge":
        p = np.resize(np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 0], [0, -1.0, 0],
                                [0.6, 0, 0.8], [0, -0.6, -0.8], [1.0, 1.0, 1.0]]), (n, 3))
    else:
        raise ValueError(kind)
    return p / np.linalg.norm(p, axis=-1, keepdims=True)


def _fd_jacobian(f, x, h=FD_STEP):
    """Central differences of f: (..., n) -> (..., k), shape (..., k, n)."""
    x = np.asarray(x, dtype=float)
    cols = []
    for i in range(x.shape[-1]):
        e = np.zeros(x.shape[-1])
        e[i] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.stack(cols, axis=-1)


NORTH, SOUTH = manifolds.sphere_atlas()
LATLON_Z = manifolds.SphericalChart(name="poles on z")
# poles on the y axis, date line through +x: together with LATLON_Z it covers S^2
LATLON_Y = manifolds.SphericalChart(np.array([[-1.0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]]), name="poles on y")


# ============================================================================ charts
@pytest.mark.parametrize("kind", SPHERE_SAMPLERS)
@pytest.mark.parametrize("chart", [NORTH, SOUTH], ids=["north", "south"])
def test_stereographic_round_trips(kind, chart, rng):
    p = sample_sphere(kind, rng)
    pole = np.array([0, 0, 1.0 if chart is NORTH else -1.0])
    p = p[np.linalg.norm(p - pole, axis=-1) > 1e-3]  # stay away from the chart's own pole
    x = chart.coordinates(p)
    np.testing.assert_allclose(chart.point(x), p, rtol=RTOL, atol=ATOL)
    w = rng.normal(size=(16, 2)) * 3
    np.testing.assert_allclose(chart.coordinates(chart.point(w)), w, rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(np.linalg.norm(chart.point(w), axis=-1), 1.0, atol=1e-14)


@pytest.mark.parametrize("chart", [LATLON_Z, LATLON_Y], ids=["z", "y"])
def test_spherical_chart_round_trips(chart, rng):
    x = np.column_stack([rng.uniform(-1.5, 1.5, 40), rng.uniform(-3.1, 3.1, 40)])
    p = chart.point(x)
    np.testing.assert_allclose(chart.coordinates(p), x, rtol=RTOL, atol=ATOL)
    # the poles and the date line are outside the domain
    pole = chart.frame[:, 2]
    date_line = -chart.frame[:, 0]
    assert not chart.contains(np.stack([pole, -pole, date_line])).any()
    assert chart.contains(chart.frame[:, 0])


@pytest.mark.parametrize("kind", SPHERE_SAMPLERS)
def test_chart_derivatives_are_inverse_and_match_finite_differences(kind, rng):
    p = sample_sphere(kind, rng)
    for chart in (NORTH, SOUTH, LATLON_Z, LATLON_Y):
        pole_ok = chart.contains(p)
        if isinstance(chart, manifolds.StereographicChart):
            pole = np.array([0, 0, 1.0 if chart is NORTH else -1.0])
            pole_ok &= np.linalg.norm(p - pole, axis=-1) > 1e-2
        else:
            q = p @ chart.frame
            pole_ok &= (np.abs(q[:, 2]) < 0.999) & ~((np.abs(q[:, 1]) < 1e-3) & (q[:, 0] < 0))
        pp = p[pole_ok]
        if len(pp) == 0:
            continue
        x = chart.coordinates(pp)
        Jp = chart.point_jacobian(x)
        Jc = chart.coordinates_jacobian(pp)
        np.testing.assert_allclose(Jc @ Jp, np.broadcast_to(np.eye(2), (len(pp), 2, 2)), rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(Jp, _fd_jacobian(chart.point, x), atol=FD_TOL * (1 + np.abs(x).max() ** 2))
        # the columns of D(phi^-1) are tangent to the sphere
        np.testing.assert_allclose(np.einsum("ni,nij->nj", pp, Jp), 0.0, atol=1e-12)


def test_coordinates_of_the_poles_and_domains():
    assert not NORTH.contains([0.0, 0.0, 1.0])
    assert SOUTH.contains([0.0, 0.0, 1.0])
    np.testing.assert_allclose(SOUTH.coordinates([0.0, 0.0, 1.0]), [0.0, 0.0])
    np.testing.assert_allclose(NORTH.coordinates([0.0, 0.0, -1.0]), [0.0, 0.0])
    np.testing.assert_allclose(NORTH.coordinates([1.0, 0.0, 0.0]), [1.0, 0.0])  # equator is fixed
    # the two latitude-longitude charts cover the sphere: no sample is outside both
    p = sample_sphere("uniform", np.random.default_rng(1), 2000)
    p = np.concatenate([p, [[0, 0, 1.0], [0, 0, -1.0], [-1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0], [0, -1.0, 0]]])
    assert np.all(LATLON_Z.contains(p) | LATLON_Y.contains(p))


# ===================================================================== transition maps
def _stereo_transition_symbolic():
    u, v = manifolds_symbolic.plane_symbols()
    return sp.lambdify((u, v), manifolds_symbolic.stereographic_transition("north", "south"), "numpy")


def test_stereographic_transition_is_chart2_after_chart1_inverse_numerically_and_symbolically(rng):
    w = rng.normal(size=(50, 2)) * rng.choice([1e-3, 1.0, 1e3], size=(50, 1))
    numeric = manifolds.transition_map(NORTH, SOUTH, w)
    np.testing.assert_allclose(numeric, SOUTH.coordinates(NORTH.point(w)), rtol=RTOL, atol=ATOL)
    f = _stereo_transition_symbolic()
    symbolic = np.stack([np.asarray(f(a, b), dtype=float).ravel() for a, b in w])
    np.testing.assert_allclose(numeric, symbolic, rtol=1e-9, atol=1e-12)
    # the derived closed form is the inversion in the unit circle
    u, v = manifolds_symbolic.plane_symbols()
    T = manifolds_symbolic.stereographic_transition("north", "south")
    assert sp.simplify(T - sp.Matrix([u, v]) / (u**2 + v**2)) == sp.zeros(2, 1)
    assert manifolds_symbolic.stereographic_transition("south", "north") == T
    assert manifolds_symbolic.stereographic_transition("north", "north") == sp.Matrix([u, v])


def test_symbolic_stereographic_inverse_inverts_the_chart():
    u, v = manifolds_symbolic.plane_symbols()
    X, Y, Z = manifolds_symbolic.sphere_symbols()
    for pole in ("north", "south"):
        inv = manifolds_symbolic.stereographic_inverse(pole)
        assert sp.simplify(inv.dot(inv) - 1) == 0  # on the sphere
        back = manifolds_symbolic.compose_maps(manifolds_symbolic.stereographic_map(pole), inv, (X, Y, Z))
        assert sp.simplify(back - sp.Matrix([u, v])) == sp.zeros(2, 1)


def test_stereographic_transition_is_its_own_inverse_and_in_complex_form_1_over_conj():
    u, v = manifolds_symbolic.plane_symbols()
    T = manifolds_symbolic.stereographic_transition()
    assert manifolds_symbolic.compose_maps(T, T, (u, v)) == sp.Matrix([u, v])
    w = sp.Symbol("w")
    assert sp.simplify(manifolds_symbolic.as_complex(T) - 1 / sp.conjugate(w)) == 0
    J = manifolds_symbolic.jacobian(T, (u, v))
    assert sp.simplify(J.det() + 1 / (u**2 + v**2) ** 2) == 0  # orientation-reversing


@pytest.mark.parametrize("pair", ["stereo", "latlon", "torus"])
def test_transition_maps_invert_and_their_jacobians_match_finite_differences(pair, rng):
    if pair == "stereo":
        a, b = NORTH, SOUTH
        x = rng.normal(size=(40, 2)) * 2
    elif pair == "latlon":
        a, b = LATLON_Z, LATLON_Y
        x = np.column_stack([rng.uniform(-1.4, 1.4, 200), rng.uniform(-3.0, 3.0, 200)])
        ok = manifolds.overlap(a, b, x)
        q = b._local(a.point(x))
        ok &= (np.abs(q[:, 2]) < 0.99) & ~((np.abs(q[:, 1]) < 1e-2) & (q[:, 0] < 0))
        x = x[ok]
        assert len(x) > 100
    else:
        a, b = manifolds.torus_atlas()[:2]
        x = np.column_stack([rng.uniform(-3.0, 3.0, 60), rng.uniform(-3.0, 3.0, 60)])
        x = x[np.abs(np.abs(x[:, 0]) - 0.0) > 0.05]  # stay off chart B's cut theta_1 = 0
    y = manifolds.transition_map(a, b, x)
    np.testing.assert_allclose(manifolds.transition_map(b, a, y), x, rtol=RTOL, atol=1e-9)
    J = manifolds.transition_jacobian(a, b, x)
    J_fd = _fd_jacobian(lambda z: manifolds.transition_map(a, b, z), x)
    np.testing.assert_allclose(J, J_fd, rtol=1e-5, atol=1e-6)
    # the Jacobians of the two directions are inverse matrices
    np.testing.assert_allclose(J @ manifolds.transition_jacobian(b, a, y), np.broadcast_to(np.eye(2), J.shape), atol=1e-9)


def test_stereographic_transition_jacobian_equals_the_symbolic_one(rng):
    u, v = manifolds_symbolic.plane_symbols()
    Jsym = sp.lambdify((u, v), manifolds_symbolic.jacobian(manifolds_symbolic.stereographic_transition(), (u, v)), "numpy")
    w = rng.normal(size=(20, 2))
    J = manifolds.transition_jacobian(NORTH, SOUTH, w)
    np.testing.assert_allclose(J, np.stack([np.asarray(Jsym(*wi), dtype=float) for wi in w]), rtol=1e-10, atol=1e-12)


def test_torus_transition_maps_shift_angles_by_multiples_of_two_pi(rng):
    atlas = manifolds.torus_atlas()
    q = np.column_stack([rng.uniform(0.1, 3.0, 30), rng.uniform(0.1, 3.0, 30)])
    for a in atlas:
        for b in atlas:
            x = manifolds.wrap_angle(q, a.centre)
            y = manifolds.transition_map(a, b, x)
            k = (y - x) / (2 * np.pi)
            np.testing.assert_allclose(k, np.round(k), atol=1e-12)
            np.testing.assert_allclose(manifolds.transition_jacobian(a, b, x), np.broadcast_to(np.eye(2), (30, 2, 2)), atol=1e-12)
    # the four charts cover the torus
    grid = np.stack(np.meshgrid(np.linspace(-np.pi, np.pi, 9), np.linspace(-np.pi, np.pi, 9)), -1).reshape(-1, 2)
    P = manifolds.torus_point(grid)
    assert np.all(np.any([c.contains(P) for c in atlas], axis=0))


def test_overlap_and_outside_overlap_errors():
    assert not manifolds.overlap(NORTH, SOUTH, [0.0, 0.0])  # sigma_N(S) = 0 is the south pole
    assert manifolds.overlap(NORTH, SOUTH, [0.1, 0.0])
    with pytest.raises(ValueError, match=r"'x' has 1 point\(s\) outside the overlap"):
        manifolds.transition_map(NORTH, SOUTH, [[1.0, 0.0], [0.0, 0.0]])
    with pytest.raises(ValueError, match="outside the image"):
        LATLON_Z.point([2.0, 0.0])


def test_non_smoothly_compatible_charts_of_the_line():
    y, inv, d = manifolds_symbolic.cube_atlas_transition()
    assert sp.simplify(inv**3 - y) == 0
    assert sp.limit(d, y, 0, "+") == sp.oo


# ============================================================================ the torus
def test_torus_embedding_matches_the_symbolic_one_and_its_jacobian(rng):
    q = rng.uniform(-np.pi, np.pi, (30, 2))
    E = sp.lambdify(manifolds_symbolic.angle_symbols(), manifolds_symbolic.torus_embedding(2, 0.8), "numpy")
    ref = np.stack([np.asarray(E(*qi), dtype=float).ravel() for qi in q])
    np.testing.assert_allclose(manifolds.torus_point(q, 2.0, 0.8), ref, rtol=RTOL, atol=ATOL)
    J = manifolds.torus_jacobian(q, 2.0, 0.8)
    np.testing.assert_allclose(J, _fd_jacobian(lambda z: manifolds.torus_point(z, 2.0, 0.8), q), atol=1e-8)
    n = manifolds.torus_normal(q, 2.0, 0.8)
    np.testing.assert_allclose(np.einsum("ni,nij->nj", n, J), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0)
    # angles back (mod 2 pi)
    back = manifolds.torus_angles(manifolds.torus_point(q, 2.0, 0.8), 2.0, 0.8)
    np.testing.assert_allclose(manifolds.wrap_angle(back - q), 0.0, atol=1e-12)


def test_torus_angle_chart_round_trip_and_cut(rng):
    chart = manifolds.TorusAngleChart((0.5, -1.0))
    x = chart.centre + rng.uniform(-3.1, 3.1, (30, 2))
    np.testing.assert_allclose(chart.coordinates(chart.point(x)), x, rtol=RTOL, atol=1e-12)
    on_cut = manifolds.torus_point(chart.centre + np.array([np.pi, 0.3]))
    assert not chart.contains(on_cut)


# ====================================================================== tangent vectors
@pytest.mark.parametrize("winding", [(1, 2), (-3, 1), (0, 1), (2.5, -0.5)])
def test_tangent_of_a_torus_line_is_the_derivative_of_the_embedded_curve(winding, rng):
    line = manifold_demos.TorusLine(winding, start=(0.3, -0.2))
    t = rng.uniform(0, 2 * np.pi, 25)
    fd = (line.point(t + FD_STEP) - line.point(t - FD_STEP)) / (2 * FD_STEP)
    np.testing.assert_allclose(line.tangent(t), fd, atol=1e-8)
    np.testing.assert_allclose(line.velocity(t), np.broadcast_to(winding, (25, 2)))
    # tangent to the torus: orthogonal to the normal
    n = manifolds.torus_normal(line.coordinates(t))
    np.testing.assert_allclose(np.sum(n * line.tangent(t), axis=-1), 0.0, atol=1e-12)
    # via the chart: the tangent vector's pushforward is the same vector
    w = line.tangent_vector(t[3])
    np.testing.assert_allclose(w.ambient(), line.tangent(t[3]), atol=1e-12)


def test_closed_torus_lines_close():
    for winding in [(1, 2), (3, -2), (0, 1)]:
        line = manifold_demos.TorusLine(winding)
        np.testing.assert_allclose(line.point(2 * np.pi), line.point(0.0), atol=1e-12)
    assert not np.allclose(manifold_demos.TorusLine((0.5, 1.0)).point(2 * np.pi), manifold_demos.TorusLine((0.5, 1.0)).point(0.0))


def test_tangent_vector_in_two_charts_is_one_vector(rng):
    x = rng.normal(size=(20, 2))
    v = rng.normal(size=(20, 2))
    w = manifolds.TangentVector(NORTH, x, v)
    ws = w.to_chart(SOUTH)
    np.testing.assert_allclose(ws.ambient(), w.ambient(), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(ws.base_point(), w.base_point(), rtol=RTOL, atol=ATOL)
    # the ambient vector is the derivative of the curve t -> sigma_N^-1(x + t v)
    fd = (NORTH.point(x + FD_STEP * v) - NORTH.point(x - FD_STEP * v)) / (2 * FD_STEP)
    np.testing.assert_allclose(w.ambient(), fd, atol=1e-8)
    # pi(W) = P in natural coordinates (x, v)
    np.testing.assert_allclose(w.natural_coordinates, np.concatenate([x, v], axis=-1))
    np.testing.assert_allclose(w.base(), x)
    np.testing.assert_allclose(manifolds.bundle_projection(w.natural_coordinates, 2), x)
    # back again
    back = ws.to_chart(NORTH)
    np.testing.assert_allclose(back.x, x, rtol=1e-9, atol=1e-10)
    np.testing.assert_allclose(back.v, v, rtol=1e-9, atol=1e-10)


def test_pushforward_is_the_chain_rule(rng):
    q = rng.uniform(-3, 3, (10, 2))
    v = rng.normal(size=(10, 2))
    np.testing.assert_allclose(manifolds.pushforward(manifolds.torus_jacobian(q), v),
                               np.einsum("nij,nj->ni", manifolds.torus_jacobian(q), v))


# ================================================================== blocks, the arm
def test_circle_cylinder_and_pan_tilt():
    np.testing.assert_allclose(manifold_demos.circle_point(np.pi / 2, 2.0), [0.0, 2.0], atol=1e-15)
    np.testing.assert_allclose(manifold_demos.cylinder_point([0.5, 0.0], 2.0), [2.0, 0.0, 0.5])
    q = np.array([0.7, 0.4])
    a = manifold_demos.pan_tilt_direction(q)
    b = manifold_demos.pan_tilt_direction([q[0] + np.pi, np.pi - q[1]])
    np.testing.assert_allclose(a, b, atol=1e-15)  # every direction is reached twice
    J_pole = _fd_jacobian(manifold_demos.pan_tilt_direction, np.array([0.3, np.pi / 2]))
    assert np.linalg.matrix_rank(J_pole, tol=1e-6) == 1  # gimbal lock at the pole
    J = _fd_jacobian(manifold_demos.pan_tilt_direction, q)
    assert np.linalg.matrix_rank(J, tol=1e-6) == 2
    np.testing.assert_allclose(manifold_demos.spherical_pendulum_tip([0.0, 0.6, 0.8], 2.0), [0.0, 1.2, 1.6])


def test_two_link_arm_kinematics(rng):
    arm = manifold_demos.TwoLinkArm(1.3, 0.6)
    q = rng.uniform(-np.pi, np.pi, (40, 2))
    tip_sym = sp.lambdify((*manifolds_symbolic.angle_symbols(), *sp.symbols("l_1 l_2", positive=True)), manifolds_symbolic.two_link_tip(), "numpy")
    ref = np.stack([np.asarray(tip_sym(*qi, 1.3, 0.6), dtype=float).ravel() for qi in q])
    np.testing.assert_allclose(arm.tip(q), ref, rtol=RTOL, atol=ATOL)
    J = arm.joint_positions(q)
    np.testing.assert_allclose(J[:, 0], 0.0)
    np.testing.assert_allclose(np.linalg.norm(J[:, 1] - J[:, 0], axis=-1), 1.3)
    np.testing.assert_allclose(np.linalg.norm(J[:, 2] - J[:, 1], axis=-1), 0.6)
    # configurations are points of the torus: adding 2 pi to an angle changes nothing
    np.testing.assert_allclose(arm.joint_positions(q + [2 * np.pi, -4 * np.pi]), J, atol=1e-12)
    np.testing.assert_allclose(arm.tip_jacobian(q), _fd_jacobian(arm.tip, q), atol=1e-8)
    # the link frames: heading of link 2 is theta_1 + theta_2
    f = arm.frames(q)
    np.testing.assert_allclose(np.cos(f["g_world_link2"].rotation_angle()), np.cos(q.sum(-1)), atol=1e-12)
    # elbow up / elbow down: (theta_1, theta_2) and its mirror reach the same tip
    tip = arm.tip(q)
    beta = np.arctan2(tip[:, 1], tip[:, 0])
    q_mirror = np.column_stack([2 * beta - q[:, 0], -q[:, 1]])
    np.testing.assert_allclose(arm.tip(q_mirror), tip, atol=1e-12)
    assert abs(np.linalg.det(arm.tip_jacobian([0.3, 0.0]))) < 1e-12  # straight arm: singular


def test_wrap_angle_and_polyline():
    np.testing.assert_allclose(manifolds.wrap_angle([np.pi, -np.pi, 3 * np.pi, 0.1]), [-np.pi, -np.pi, -np.pi, 0.1])
    np.testing.assert_allclose(manifolds.wrap_angle([0.0, -0.5], centre=np.pi), [0.0, 2 * np.pi - 0.5])  # [0, 2 pi)
    line = manifold_demos.TorusLine((1, 2))
    poly = manifold_demos.wrap_polyline(line.coordinates(np.linspace(0, 2 * np.pi, 361)))
    finite = poly[np.all(np.isfinite(poly), axis=1)]
    assert len(finite) == 361 and np.all(np.abs(finite) <= np.pi)
    assert np.isnan(poly).any(axis=1).sum() == 3  # theta_1 wraps once, theta_2 twice


# ============================================================================ bad input
@pytest.mark.parametrize(
    "call, exc, pattern",
    [
        (lambda: manifold_demos.TwoLinkArm(0.0, 1.0), ValueError, r"'l1' must be a positive"),
        (lambda: manifold_demos.TwoLinkArm().tip([0.0]), ValueError, r"'q' must have shape \(\.\.\., 2\)"),
        (lambda: manifold_demos.spherical_pendulum_tip([1.0, 1.0, 0.0]), ValueError, r"'direction' has 1 vector\(s\) that are not unit"),
        (lambda: manifold_demos.wrap_polyline([1.0, 2.0]), ValueError, r"'angles' must have shape \(m, d\)"),
        (lambda: manifold_demos.TorusLine((1.0, 2.0, 3.0)), ValueError, r"'winding' must have shape"),
        (lambda: manifold_demos.circle_point(0.0, radius=0.0), ValueError, r"'radius' must be a positive"),
        (lambda: manifold_demos.TorusLine(minor=3.0), ValueError, r"TorusLine: the torus needs minor < major"),
    ],
    ids=lambda v: None,
)
def test_bad_input_to_the_chapter_demonstrations_is_refused(call, exc, pattern):
    with pytest.raises(exc, match=pattern):
        call()


def test_doctests_of_the_manifold_modules():
    from geomech_book import plotting3d

    for module in (manifolds, manifold_demos, manifolds_symbolic, plotting3d):
        failures, _ = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert failures == 0, module.__name__


def test_stereographic_coordinates_keep_full_relative_accuracy_near_the_projection_pole():
    w = np.array([[1e-3, 2e-3], [1e-6, -1e-6], [3e-8, 1e-8]])
    T = manifolds.transition_map(NORTH, SOUTH, w)   # the points are near S, the pole sigma_S projects from
    exact = w / np.sum(w * w, axis=1, keepdims=True)
    np.testing.assert_allclose(T, exact, rtol=1e-13)
    p = SOUTH.point(np.array([1e-7, 0.0]))   # near N
    np.testing.assert_allclose(NORTH.coordinates(p), [1e7, 0.0], rtol=1e-13)
