"""The sympy derivation of the three-link snake (its comparison with the printed equations is in tests/paper)."""

from __future__ import annotations

import pytest

sp = pytest.importorskip("sympy")

from geomech.symbolic import snake as snake_symbolic  # noqa: E402


def test_constraint_determinant_and_singular_set():
    D = snake_symbolic.constraint_determinant()
    assert sp.simplify(sp.expand_trig(D - snake_symbolic.determinant_factorization())) == 0
    # D vanishes on the diagonal
    assert sp.simplify(D.subs(snake_symbolic.alpha2, snake_symbolic.alpha1)) == 0


def test_connection_solves_the_pfaffian():
    om = snake_symbolic.pfaffian()
    A = snake_symbolic.connection()
    M = om[:, :3] * A + om[:, 3:]
    assert sp.simplify(M) == sp.zeros(3, 2)
    assert A[1, 0] == 0 and A[1, 1] == 0


def test_frames_relative_poses():
    fr = snake_symbolic.frames(world=False)
    assert fr["g2"] == sp.eye(3)
    # joints: f1 = h2 R(alpha1), h3 = f2 R(-alpha2)  (paper eqs. (A18), (A25))
    R = lambda a: sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])  # noqa: E731
    assert sp.simplify(fr["h2"] * R(snake_symbolic.alpha1) - fr["f1"]) == sp.zeros(3, 3)
    assert sp.simplify(fr["f2"] * R(-snake_symbolic.alpha2) - fr["h3"]) == sp.zeros(3, 3)
