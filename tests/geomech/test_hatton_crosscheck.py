r"""Cross-check against the field's own tool: Hatton's ``sysplotter`` (issue 14, point 4).

The reference is ``sysplotter``'s own construction of the three-link kinematic snake,
transcribed here line by line from its MATLAB source, not from ``geomech``:

    repository OSU-LRAM/GeometricSystemPlotter, commit 6a54e1ec02f80a4e58b9d3dcd2d4eb2413e2d19b
    UserFiles/GenericUser/Systems/sysf_three_link_kinematic.m            (the system)
    ProgramFiles/Geometry/NLinkChain/N_link_chain.m                      (chain, Jacobians)
    ProgramFiles/Geometry/NLinkChain/N_link_conversion_factors.m         (base frame 'center')
    ProgramFiles/Geometry/NLinkChain/N_link_conversion.m                 (J_full)
    ProgramFiles/Physics/Nonholonomic/Nonholonomic_connection_discrete.m (Pfaffian, A)
    ProgramFiles/Utilities/kinematics/{vec_to_mat_SE2,mat_to_vec_SE2,Adjinv,TgLginv,TeRg}.m
    ProgramFiles/Utilities/se2_local_lie_bracket.m
    ProgramFiles/sys_calcsystem_fcns/{merge_connection,calc_constraint_curvature}.m
    ProgramFiles/sys_calcpath_fcns/se2_integrator.m                      (the motion)

and the explicit formula the system file typed in until commit e2ff74e4 (2018-09-09). The
system: ``linklengths = [1 1 1]`` scaled to ``length = 1``, ``baseframe = 'center'``, a
constraint ``[0 1 0]`` (no lateral velocity) on links 1, 2 and 3, ``xi = -A alpha_dot``.
``geomech``'s ``KinematicSnake([1/3] * 3).connection`` mapped by ``geomech.locomotion.hatton``
must agree with it to 1e-12 at many shapes, and so must the positions of the links in the body
frame, the height functions and the motion.
"""

from __future__ import annotations

import numpy as np
import pytest

import geomech
from geomech.locomotion import connection_fields
from geomech.locomotion.hatton import connection_from_hatton, connection_to_hatton, shape_from_hatton, shape_to_hatton


# ---------------------------------------------------------------------- sysplotter, transcribed
def vec_to_mat_SE2(v):
    """``vec_to_mat_SE2.m``: ``[cos -sin x; sin cos y; 0 0 1]``."""
    x, y, th = v
    c, s = np.cos(th), np.sin(th)
    return np.array([[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]])


def mat_to_vec_SE2(m):
    """``mat_to_vec_SE2.m``: ``[m(1,3) m(2,3) atan2(m(2,1), m(1,1))]``."""
    return np.array([m[0, 2], m[1, 2], np.arctan2(m[1, 0], m[0, 0])])


def TgLginv(g):
    """``TgLginv.m``: ``vec_to_mat_SE2([0, 0, theta])'``."""
    return vec_to_mat_SE2([0.0, 0.0, mat_to_vec_SE2(g)[2]]).T


def TeRg(g):
    """``TeRg.m``: ``vec_to_mat_SE2([-ydelta, xdelta, 0])``."""
    x, y, _ = mat_to_vec_SE2(g)
    return vec_to_mat_SE2([-y, x, 0.0])


def Adjinv(g):
    """``Adjinv.m``: ``TgLginv(g) * TeRg(g)``."""
    return TgLginv(g) @ TeRg(g)


def subdet(M, a, b):
    """``subdet`` of ``Nonholonomic_connection_discrete.m`` (0-based ``a``, ``b``): a signed cofactor."""
    w, x = (b + 1) % 3, (b + 2) % 3
    y, z = (a + 1) % 3, (a + 2) % 3
    return np.linalg.det(M[np.ix_([w, x], [y, z])])


def n_link_chain(linklengths, length, jointangles):
    """``N_link_chain.m`` with link centres (``useLinkCenters``), ``baseframe = 'center'``, N odd.

    Returns ``(h_pos, J_full)``: the link poses in the base frame (rows ``[x y theta]``) and the
    full Jacobians ``[Adjinv(h_i), J_i]`` of ``N_link_conversion.m``.
    """
    ll = np.asarray(linklengths, float) / np.sum(linklengths) * length
    N, M = len(ll), len(ll) - 1
    joints_m = [vec_to_mat_SE2([0.0, 0.0, a]) for a in jointangles]
    links_m = [vec_to_mat_SE2([l / 2, 0.0, 0.0]) for l in ll]
    # work along the chain: start at the left end of link 1, stop at each link's centre
    chain_m = [None] * N
    current = vec_to_mat_SE2([-ll[0] / 2, 0.0, 0.0])
    current_link, current_arc = 0, 0.0
    for J in range(N):
        while current_link < J:
            current = current @ vec_to_mat_SE2([(1 - current_arc) * ll[current_link], 0, 0]) @ joints_m[current_link]
            current_arc, current_link = 0.0, current_link + 1
        current = current @ vec_to_mat_SE2([(0.5 - current_arc) * ll[current_link], 0, 0])
        chain_m[J] = current.copy()
        current_arc = 0.5
    # joint (stator) frames: the end of the link before each joint
    jointchain_m = [links_m[0]]
    for k in range(1, M):
        jointchain_m.append(jointchain_m[k - 1] @ joints_m[k - 1] @ links_m[k] @ links_m[k])
    # link Jacobians with link 1 fixed: Adjinv(joint^-1 link) [0; 0; 1] for the joints before the link
    J_temp = [np.zeros((3, M)) for _ in range(N)]
    for i in range(N):
        for k in range(M):
            if i > k:
                J_temp[i][:, k] = Adjinv(np.linalg.solve(jointchain_m[k], chain_m[i])) @ np.array([0.0, 0.0, 1.0])
    # N_link_conversion_factors, 'center', N odd: the middle link
    link_zero = int(np.ceil(N / 2)) - 1
    frame_zero, J_zero = chain_m[link_zero], J_temp[link_zero]
    # N_link_conversion
    h_m = [np.linalg.solve(frame_zero, c) for c in chain_m]
    J_full = [np.hstack([Adjinv(h_m[i]), J_temp[i] - Adjinv(h_m[i]) @ J_zero]) for i in range(N)]
    return np.array([mat_to_vec_SE2(h) for h in h_m]), J_full


def nonholonomic_connection_discrete(jointangles, numden="combined"):
    """``Nonholonomic_connection_discrete.m`` for ``sysf_three_link_kinematic.m``'s geometry."""
    _, J_full = n_link_chain([1, 1, 1], 1.0, jointangles)
    constraint_list = [(1, [0, 1, 0]), (2, [0, 1, 0]), (3, [0, 1, 0])]
    omega = np.array([np.asarray(d, float) @ J_full[link - 1] for link, d in constraint_list])
    omega_g, omega_alpha = omega[:, :3], omega[:, 3:]
    inv_omega_g_scaled = np.array([[subdet(omega_g, a, b) for b in range(3)] for a in range(3)])
    A_num = inv_omega_g_scaled @ omega_alpha
    A_den = np.linalg.det(omega_g) * np.ones_like(A_num)
    if numden == "num":
        return A_num
    return A_den if numden == "den" else A_num / A_den


def sysf_2018_formula(a1, a2):
    """``sysf_three_link_kinematic.m`` before commit e2ff74e4: ``Conn_num ./ Conn_den`` with ``L = R = 1/6``."""
    L = R = 1 / 6
    num = R * np.array([[R + L * np.cos(a2), R + L * np.cos(a1)], [0.0, 0.0], [np.sin(a2), np.sin(a1)]])
    return num / (R * (np.sin(a1) - np.sin(a2)) + L * np.sin(a1 - a2))


def avec(alpha_h):
    """``merge_connection.m``: the drawn field ``Avec = -A_num / A_den``."""
    return -nonholonomic_connection_discrete(alpha_h)


def se2_local_lie_bracket(u, v):
    """``se2_local_lie_bracket.m``."""
    return np.array([v[2] * u[1] - u[2] * v[1], u[2] * v[0] - v[2] * u[0], 0.0])


# ---------------------------------------------------------------------- shapes
SNAKE = geomech.KinematicSnake([1 / 3] * 3)


def _shapes(n, seed, limit=2.6, margin=0.05):
    """Random shapes in ``|alpha_i| < limit`` at least ``margin`` from the singular set ``a1 = a2``."""
    rng = np.random.default_rng(seed)
    a = rng.uniform(-limit, limit, (4 * n, 2))
    return a[np.abs(a[:, 0] - a[:, 1]) > margin][:n]


@pytest.mark.parametrize("seed", range(4))
def test_connection_agrees_with_sysplotters_chain_construction(seed):
    """geomech's connection, mapped to sysplotter's convention, equals sysplotter's N-link-chain A to 1e-12."""
    for alpha_h in _shapes(50, seed):
        reference = nonholonomic_connection_discrete(alpha_h)
        mapped = connection_to_hatton(SNAKE.connection(shape_from_hatton(alpha_h)))
        scale = max(1.0, float(np.abs(reference).max()))
        np.testing.assert_allclose(mapped, reference, rtol=0, atol=1e-12 * scale)
        # and back: sysplotter's A in the book's convention is geomech's connection
        np.testing.assert_allclose(connection_from_hatton(reference), SNAKE.connection(shape_from_hatton(alpha_h)),
                                   rtol=0, atol=1e-12 * scale)


def test_the_chain_construction_reproduces_sysplotters_earlier_formula():
    """The N-link chain and the 2018 explicit formula of the same system file agree (a check of the transcription)."""
    for a1, a2 in _shapes(40, 11):
        np.testing.assert_allclose(nonholonomic_connection_discrete([a1, a2]), sysf_2018_formula(a1, a2),
                                   rtol=1e-12, atol=1e-13)


def test_denominator_vanishes_on_the_same_singular_set():
    """sysplotter's det(omega_g) is geomech's det P_xi (same rows up to order and sign) and vanishes on a1 = a2."""
    for alpha_h in _shapes(30, 5):
        den = nonholonomic_connection_discrete(alpha_h, "den")[0, 0]
        det = SNAKE.constraint_determinant(shape_from_hatton(alpha_h))
        assert abs(abs(den) - abs(float(det))) < 1e-13
    for a in (-1.0, 0.0, 0.4, 2.0):
        assert abs(nonholonomic_connection_discrete([a, a], "den")[0, 0]) < 1e-15


@pytest.mark.parametrize("seed", range(2))
def test_body_frame_and_link_numbering_are_the_same_physical_frame(seed):
    """sysplotter's link k in its base frame is geomech's link 4 - k in the body frame: the same pose."""
    for alpha_h in _shapes(20, 100 + seed):
        h_pos, _ = n_link_chain([1, 1, 1], 1.0, alpha_h)
        poses = SNAKE.relative_link_poses(shape_from_hatton(alpha_h)).xy_theta()
        np.testing.assert_allclose(poses[::-1, :2], h_pos[:, :2], atol=1e-14)
        np.testing.assert_allclose(np.angle(np.exp(1j * (poses[::-1, 2] - h_pos[:, 2]))), 0.0, atol=1e-14)
        # the base frame is link 2's centre, x along it; link 3 (the book's link 1) is ahead (+x)
        np.testing.assert_allclose(h_pos[1], 0.0, atol=1e-15)
        assert h_pos[2, 0] > 0 > h_pos[0, 0]


def test_joint_angles_map_by_reversal_with_the_same_sign():
    """sysplotter's joint k is the heading of its link k + 1 relative to link k: the book's joint 3 - k."""
    alpha_h = np.array([0.7, -0.3])
    h_pos, _ = n_link_chain([1, 1, 1], 1.0, alpha_h)
    np.testing.assert_allclose(np.diff(h_pos[:, 2]), alpha_h, atol=1e-15)
    np.testing.assert_allclose(shape_to_hatton(shape_from_hatton(alpha_h)), alpha_h)
    theta = SNAKE.relative_link_poses(shape_from_hatton(alpha_h)).rotation_angle()   # book: front to rear
    np.testing.assert_allclose(theta[:-1] - theta[1:], shape_from_hatton(alpha_h), atol=1e-15)


def _curl(field, alpha, h=1e-3):
    """``d F_2 / d a1 - d F_1 / d a2`` of a field ``(3, 2)`` at one shape, fourth-order central differences."""
    e1, e2 = np.array([h, 0.0]), np.array([0.0, h])

    def d(f, e, col):
        return (-f(alpha + 2 * e)[:, col] + 8 * f(alpha + e)[:, col] - 8 * f(alpha - e)[:, col]
                + f(alpha - 2 * e)[:, col]) / (12 * h)

    return d(field, e1, 1) - d(field, e2, 0)


def test_height_functions_and_total_lie_bracket_agree_with_sysplotters():
    """calc_constraint_curvature.m's dA = curl(Avec) and DA = dA + [Avec_1, Avec_2], Avec = -A: at the
    reflected shape they are minus the book's dA and DA (connection_fields)."""
    for alpha_h in _shapes(25, 21, limit=1.4, margin=0.3):
        dA_sys = _curl(avec, alpha_h)
        V = avec(alpha_h)
        DA_sys = dA_sys + se2_local_lie_bracket(V[:, 0], V[:, 1])
        alpha = shape_from_hatton(alpha_h)
        np.testing.assert_allclose(dA_sys, -connection_fields.height_functions(SNAKE, alpha), rtol=1e-7, atol=1e-8)
        np.testing.assert_allclose(DA_sys, -connection_fields.total_lie_bracket(SNAKE, alpha), rtol=1e-7, atol=1e-8)


def _sysplotter_motion(stroke, dstroke, T, steps):
    """``se2_integrator.m`` ('original' coordinates, 'disp' style): ``xi = -A dshape``,
    ``[x y theta]' = R(theta) xi``, integrated by classical RK4 in the world coordinates."""
    def V(t, X):
        A = nonholonomic_connection_discrete(stroke(t))
        xi = -A @ dstroke(t)
        c, s = np.cos(X[2]), np.sin(X[2])
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ xi

    X, h = np.zeros(3), T / steps
    for k in range(steps):
        t = k * h
        k1 = V(t, X)
        k2 = V(t + h / 2, X + h / 2 * k1)
        k3 = V(t + h / 2, X + h / 2 * k2)
        k4 = V(t + h, X + h * k3)
        X = X + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return X


def strokedef(t):
    """``strokedef`` of ``shchf_kinsnake_demo_circle.m``: ``t = t(:)'``; rows are shapes, ``(K, 2)``."""
    t = np.atleast_1d(np.asarray(t, float)).ravel()
    Rot = np.sqrt(2) / 2 * np.array([[1.0, 1.0], [-1.0, 1.0]])
    a = np.pi / 8
    return (Rot @ np.array([-a * np.cos(t), -a * np.sin(t)])).T + np.pi / 4 * np.column_stack(
        [np.ones(t.size), -np.ones(t.size)])


def dstrokedef(t):
    """The exact derivative of :func:`strokedef` (sysplotter differentiates it numerically)."""
    t = np.atleast_1d(np.asarray(t, float)).ravel()
    Rot = np.sqrt(2) / 2 * np.array([[1.0, 1.0], [-1.0, 1.0]])
    a = np.pi / 8
    return (Rot @ np.array([a * np.sin(t), -a * np.cos(t)])).T


def test_motion_along_sysplotters_demo_circle_agrees_with_geomech():
    """shchf_kinsnake_demo_circle.m integrated as se2_integrator.m does equals geomech's simulate of the
    reversed gait (the body frame starts at the origin, so the end pose is the net displacement)."""
    end = _sysplotter_motion(lambda t: strokedef(t)[0], lambda t: dstrokedef(t)[0], 2 * np.pi, 400)
    gait_book = geomech.FunctionGait(lambda t: shape_from_hatton(strokedef(t).reshape(t.shape + (2,))),
                                     lambda t: shape_from_hatton(dstrokedef(t).reshape(t.shape + (2,))),
                                     n_shape=2, period=2 * np.pi)
    net = SNAKE.simulate(gait_book, steps_per_period=512).net_displacement()
    np.testing.assert_allclose(end, net, atol=1e-9)
    assert net[0] > 0.05   # the snake crawls forward, towards sysplotter's link 3
    t = np.linspace(0, 2 * np.pi, 9)
    h = 1e-6
    np.testing.assert_allclose((strokedef(t + h) - strokedef(t - h)) / (2 * h), dstrokedef(t), atol=1e-9)
