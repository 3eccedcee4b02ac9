r"""A symbolic (sympy) mirror of the SE(2) algebra, for the book's derivations.

Every function here *derives* its result from the definitions (matrix products, Jacobians,
conjugation, the matrix exponential, time derivatives along curves) rather than typing in a
closed form, so that the book can show each step and ``tests/geomech/test_symbolic.py`` can
check that the numeric library (:mod:`geomech.se2`, :mod:`geomech.velocities`) agrees with
it. Conventions are those of :mod:`geomech.se2`: poses ``(x, y, theta)`` as in paper eq.
(11), twists ``(v_x, v_y, omega)`` as in paper eq. (A6). Importing this package needs sympy;
``import geomech`` does not.

* The group: :func:`se2_matrix`, :func:`coordinates`, :func:`pose_coordinates` (with the
  angle read off exactly by :func:`rotation_angle`), :func:`compose` (the group product
  ``g h``), :func:`inverse`, :func:`hat`, :func:`vee`, :func:`exp` and its ``omega -> 0``
  limit, :func:`adjoint` (paper eq. (92)).
* Velocities (paper Sections 2.7-2.10): the lifted actions :func:`TgLh`, :func:`TgRh`,
  :func:`TeLg`, :func:`TgLginv`, :func:`TeRg`, :func:`TgRginv`, :func:`body_velocity`,
  :func:`spatial_velocity`, and :func:`time_derivative`, which differentiates along a curve.
* The Lie bracket and rigid velocity fields: :func:`bracket`, :func:`ad`,
  :func:`ad_from_adjoint` (``ad`` as the derivative of ``Ad``), :func:`point_velocity`,
  :func:`velocity_field` and :func:`instantaneous_centre` (solved by sympy).

Example:
    >>> import sympy as sp
    >>> from geomech import symbolic
    >>> x, y, th, u, v, b = sp.symbols("x y theta u v beta", real=True)
    >>> symbolic.simplify_matrix(symbolic.se2_matrix(u, v, b) * symbolic.se2_matrix(x, y, th))[0, 2]
    u + x*cos(beta) - y*sin(beta)
"""

from __future__ import annotations

import functools

import sympy as sp

__all__ = [
    # the group
    "se2_matrix", "coordinates", "pose_coordinates", "rotation_angle", "compose", "inverse",
    "hat", "vee", "exp", "exp_limit_omega_zero", "adjoint", "simplify_matrix",
    "pose_symbols", "twist_symbols",
    # velocities
    "TgLh", "TgRh", "TeLg", "TgLginv", "TeRg", "TgRginv", "body_velocity", "spatial_velocity",
    "time_derivative",
    # the Lie bracket and velocity fields
    "bracket", "ad", "ad_from_adjoint", "point_velocity", "velocity_field", "instantaneous_centre",
]


def _require_matrix(m, name: str, shapes: tuple, where: str) -> sp.Matrix:
    if not isinstance(m, sp.MatrixBase):
        raise TypeError(f"{where}: argument {name!r} must be a sympy Matrix, got {type(m).__name__}")
    if m.shape not in shapes:
        expected = " or ".join(f"{r}x{c}" for r, c in shapes)
        raise ValueError(f"{where}: argument {name!r} must be {expected}, got {m.shape[0]}x{m.shape[1]}")
    return m


#: The basis e_1, e_2, e_3 of se(2) in (v_x, v_y, omega) coordinates.
_E = ((1, 0, 0), (0, 1, 0), (0, 0, 1))


def _triple(value, name: str, where: str) -> tuple:
    try:
        items = tuple(value)
    except TypeError:
        raise TypeError(f"{where}: argument {name!r} must be a sequence of 3 entries") from None
    if len(items) != 3:
        raise ValueError(f"{where}: argument {name!r} must have 3 entries, got {len(items)}")
    return tuple(sp.sympify(e) for e in items)


def pose_symbols(name: str = "") -> tuple:
    """Real symbols ``(x, y, theta)``, suffixed by ``name`` (e.g. ``x_h, y_h, theta_h``)."""
    suffix = f"_{name}" if name else ""
    return sp.symbols(f"x{suffix} y{suffix} theta{suffix}", real=True)


def twist_symbols(name: str = "") -> tuple:
    """Real symbols ``(xi_x, xi_y, xi_theta)`` (paper notation), optionally suffixed."""
    suffix = f"^{name}" if name else ""
    return sp.symbols(f"xi_x{suffix} xi_y{suffix} xi_theta{suffix}", real=True)


@functools.lru_cache(maxsize=None)
def _simplify(e: sp.Basic) -> sp.Basic:
    """``sympy.simplify``, remembered for the session (the same entries recur across derivations)."""
    return sp.simplify(sp.sympify(e))


@functools.lru_cache(maxsize=None)
def _simplify_entry(e: sp.Expr) -> sp.Expr:
    """``simplify(trigsimp(expand_trig(e)))``, remembered: derivations meet the same entries often."""
    return sp.simplify(sp.trigsimp(sp.expand_trig(e)))


def simplify_matrix(m: sp.Matrix) -> sp.Matrix:
    """Entry-wise ``expand_trig``, ``trigsimp`` then ``simplify``: the canonical form of derivations.

    Each entry's simplification is remembered for the session, so an entry met again (the
    entries of ``g^-1`` in every lifted action, paper eqs. (65)-(98)) costs a dictionary look-up.
    """
    return m.applyfunc(lambda e: _simplify_entry(sp.sympify(e)))


def se2_matrix(x, y, theta) -> sp.Matrix:
    """The homogeneous matrix of the pose ``(x, y, theta)`` (paper eq. (11))."""
    return sp.Matrix(
        [[sp.cos(theta), -sp.sin(theta), x], [sp.sin(theta), sp.cos(theta), y], [0, 0, 1]]
    )


def coordinates(m: sp.Matrix) -> sp.Matrix:
    """The ``(x, y, theta)`` column of a homogeneous matrix whose rotation angle is readable.

    The angle is recovered as ``atan2(m[1,0], m[0,0])`` and simplified, which gives the
    expected sum of angles for products of :func:`se2_matrix` factors.
    """
    angle = _simplify(sp.atan2(_simplify(m[1, 0]), _simplify(m[0, 0])))
    return sp.Matrix([_simplify(m[0, 2]), _simplify(m[1, 2]), angle])


def compose(g: sp.Matrix, h: sp.Matrix) -> sp.Matrix:
    """``g h`` simplified (paper eqs. (12)-(16))."""
    return simplify_matrix(g * h)


def inverse(g: sp.Matrix) -> sp.Matrix:
    """The inverse of a homogeneous matrix by Cramer's rule, ``adj(g) / det(g)``, simplified (eq. (20)).

    The determinant is simplified before the division (``cos^2 + sin^2 = 1`` for a pose), so
    the entries stay polynomials in the pose's sines and cosines.
    """
    det = _simplify_entry(sp.sympify(g.det()))
    if det == 0:
        raise ValueError("inverse: argument 'g' is singular (its determinant simplifies to 0)")
    return simplify_matrix(g.adjugate() / det)


def hat(xi) -> sp.Matrix:
    """The se(2) matrix of a twist ``(v_x, v_y, omega)`` (paper eq. (A6))."""
    vx, vy, w = xi
    return sp.Matrix([[0, -w, vx], [w, 0, vy], [0, 0, 0]])


def vee(m: sp.Matrix) -> sp.Matrix:
    """The twist ``(v_x, v_y, omega)`` of an se(2) matrix; checks its structure symbolically."""
    structural = [m[0, 0], m[1, 1], m[0, 1] + m[1, 0], m[2, 0], m[2, 1], m[2, 2]]
    if any(_simplify(e) != 0 for e in structural):
        raise ValueError("vee: argument 'm' is not of the form [[0, -w, vx], [w, 0, vy], [0, 0, 0]]")
    return sp.Matrix([_simplify(m[0, 2]), _simplify(m[1, 2]), _simplify(m[1, 0])])


def adjoint(g: sp.Matrix) -> sp.Matrix:
    r"""``Ad_g`` derived column by column from ``hat(Ad_g e_i) = g hat(e_i) g^-1`` (paper eq. (92))."""
    g_inv = inverse(g)
    cols = [vee(simplify_matrix(g * hat(e) * g_inv)) for e in ([1, 0, 0], [0, 1, 0], [0, 0, 1])]
    return sp.Matrix.hstack(*cols)


def exp(xi, t=1) -> sp.Matrix:
    r"""``exp(t hat(xi))`` by sympy's matrix exponential (paper eq. (44), Appendix B).

    Derived with a nonzero ``omega`` (``Matrix.exp`` diagonalises ``hat(xi)``); the
    ``omega -> 0`` limit is taken separately by :func:`exp_limit_omega_zero`.
    """
    m = (hat(xi) * t).exp()
    return simplify_matrix(m.applyfunc(lambda e: _simplify(sp.expand_complex(sp.exptrigsimp(e)))))


def exp_limit_omega_zero(xi, t=1) -> sp.Matrix:
    """The limit of :func:`exp` as ``omega -> 0``: a pure translation by ``t (v_x, v_y)``."""
    w = xi[2]
    return exp(xi, t).applyfunc(lambda e: sp.limit(e, w, 0))


def _jacobian_of_coordinates(expr_xyt: sp.Matrix, wrt) -> sp.Matrix:
    return simplify_matrix(expr_xyt.jacobian(sp.Matrix(wrt)))


def _product_coordinates(left: sp.Matrix, right: sp.Matrix, angle) -> sp.Matrix:
    m = left * right
    return sp.Matrix([sp.expand(m[0, 2]), sp.expand(m[1, 2]), angle])


def TgLh(g_xyt, h_xyt) -> sp.Matrix:
    r"""``T_g L_h = d(h g)/dg``: Jacobian of the coordinates of ``h g`` w.r.t. ``(x, y, theta)``.

    Args:
        g_xyt: ``(x, y, theta)`` of ``g`` (symbols: the differentiation variables).
        h_xyt: ``(u, v, beta)`` of ``h``.
    """
    x, y, th = g_xyt
    u, v, b = h_xyt
    coords = _product_coordinates(se2_matrix(u, v, b), se2_matrix(x, y, th), th + b)
    return _jacobian_of_coordinates(coords, (x, y, th))


def TgRh(g_xyt, h_xyt) -> sp.Matrix:
    r"""``T_g R_h = d(g h)/dg``: Jacobian of the coordinates of ``g h`` w.r.t. ``(x, y, theta)``."""
    x, y, th = g_xyt
    u, v, b = h_xyt
    coords = _product_coordinates(se2_matrix(x, y, th), se2_matrix(u, v, b), th + b)
    return _jacobian_of_coordinates(coords, (x, y, th))


def _inverse_coordinates(g_xyt) -> tuple:
    x, y, th = g_xyt
    m = inverse(se2_matrix(x, y, th))
    return (m[0, 2], m[1, 2], -th)


def _at_identity(lifted, g_xyt) -> sp.Matrix:
    """``lifted(e, g)``: a lifted action of ``h = g`` evaluated at the identity ``e``."""
    e = sp.symbols("x_e y_e theta_e", real=True)
    return lifted(e, g_xyt).subs({s: 0 for s in e})


def _by_inverse(lifted, g_xyt) -> sp.Matrix:
    """``lifted(g, g^-1)``: a lifted action of ``h = g^-1`` at ``g``."""
    h = sp.symbols("u_h v_h beta_h", real=True)
    return simplify_matrix(lifted(g_xyt, h).subs(dict(zip(h, _inverse_coordinates(g_xyt)))))


def TeLg(g_xyt) -> sp.Matrix:
    """``T_e L_g``: ``TgLh`` evaluated at ``g = e`` with ``h = g`` (paper eq. (66))."""
    return _at_identity(TgLh, g_xyt)


def TgLginv(g_xyt) -> sp.Matrix:
    """``T_g L_{g^-1}``: ``TgLh`` with ``h = g^-1`` (paper eq. (65))."""
    return _by_inverse(TgLh, g_xyt)


def TeRg(g_xyt) -> sp.Matrix:
    """``T_e R_g``: ``TgRh`` evaluated at ``g = e`` with ``h = g`` (paper eq. (81))."""
    return _at_identity(TgRh, g_xyt)


def TgRginv(g_xyt) -> sp.Matrix:
    """``T_g R_{g^-1}``: ``TgRh`` with ``h = g^-1`` (paper eqs. (80), (85))."""
    return _by_inverse(TgRh, g_xyt)


def body_velocity(g_xyt, g_dot) -> sp.Matrix:
    r"""``vee(g^-1 g_dot)`` with ``g_dot`` the time derivative of the matrix (paper eq. (37)).

    Args:
        g_xyt: ``(x, y, theta)`` as functions of a time symbol or as plain symbols.
        g_dot: coordinate rates ``(x_dot, y_dot, theta_dot)``.
    """
    x, y, th = g_xyt
    G = se2_matrix(x, y, th)
    Gdot = sum((G.diff(q) * qd for q, qd in zip((x, y, th), g_dot)), sp.zeros(3, 3))
    return vee(simplify_matrix(inverse(G) * Gdot))


def spatial_velocity(g_xyt, g_dot) -> sp.Matrix:
    r"""``vee(g_dot g^-1)`` (paper eq. (36))."""
    x, y, th = g_xyt
    G = se2_matrix(x, y, th)
    Gdot = sum((G.diff(q) * qd for q, qd in zip((x, y, th), g_dot)), sp.zeros(3, 3))
    return vee(simplify_matrix(Gdot * inverse(G)))


def rotation_angle(m: sp.Matrix) -> sp.Expr:
    r"""The rotation angle of a homogeneous (3x3) or rotation (2x2) matrix, read off exactly.

    Where :func:`coordinates` returns ``atan2(sin(beta + theta), cos(beta + theta))`` for a
    product such as ``h g`` (paper eqs. (13)-(14)), this returns ``beta + theta``: if the
    simplified ``(0, 0)`` and ``(1, 0)`` entries are ``cos(A)`` and ``sin(A)`` of one angle
    ``A`` (paper eqs. (10)-(11)), the angle is ``A``; ``(1, 0)`` gives ``0``; otherwise the
    result is the simplified ``atan2(m[1, 0], m[0, 0])``.

    Args:
        m: a sympy Matrix of shape 3x3 or 2x2 whose upper-left block is a rotation.

    Returns:
        The angle, a sympy expression.

    Raises:
        TypeError: if ``m`` is not a sympy Matrix.
        ValueError: if ``m`` has another shape, or its 2x2 block is provably not of the form
            ``[[c, -s], [s, c]]``.

    Example:
        >>> import sympy as sp
        >>> th, b = sp.symbols("theta beta", real=True)
        >>> rotation_angle(se2_matrix(0, 0, b) * se2_matrix(0, 0, th))
        beta + theta
    """
    _require_matrix(m, "m", ((3, 3), (2, 2)), "rotation_angle")
    c = _simplify(sp.trigsimp(m[0, 0]))
    s = _simplify(sp.trigsimp(m[1, 0]))
    for residual in (m[1, 1] - m[0, 0], m[0, 1] + m[1, 0]):
        r = _simplify(residual)
        if r.is_number and r != 0:
            raise ValueError(
                "rotation_angle: argument 'm' is not a rotation: its 2x2 block is not of the "
                "form [[c, -s], [s, c]]"
            )
    if c == 1 and s == 0:
        return sp.Integer(0)
    if isinstance(s, sp.sin):
        angle = s.args[0]
        if _simplify(c - sp.cos(angle)) == 0:
            return angle
    if isinstance(c, sp.cos):
        angle = c.args[0]
        if _simplify(s - sp.sin(angle)) == 0:
            return angle
    return _simplify(sp.atan2(s, c))


def pose_coordinates(m: sp.Matrix) -> sp.Matrix:
    r"""The column ``(x, y, theta)`` of a homogeneous matrix, with the angle read off exactly.

    Like :func:`coordinates`, but the angle comes from :func:`rotation_angle`, so the
    coordinates of ``h g`` are ``(x cos beta - y sin beta + u, x sin beta + y cos beta + v,
    theta + beta)`` as in paper eq. (14), not an ``atan2`` of them.

    Args:
        m: a 3x3 sympy Matrix of the form of paper eq. (11).

    Returns:
        A 3x1 sympy Matrix.

    Raises:
        TypeError: if ``m`` is not a sympy Matrix.
        ValueError: if ``m`` is not 3x3, or its last row is provably not ``(0, 0, 1)``.
    """
    _require_matrix(m, "m", ((3, 3),), "pose_coordinates")
    for entry, expected in zip(m[2, :], (0, 0, 1)):
        r = _simplify(entry - expected)
        if r.is_number and r != 0:
            raise ValueError("pose_coordinates: argument 'm' must have last row (0, 0, 1)")
    return sp.Matrix([_simplify(m[0, 2]), _simplify(m[1, 2]), rotation_angle(m)])


def time_derivative(expr, coords, rates, t=None):
    r"""``d/dt`` of ``expr`` along a curve whose coordinates ``coords`` have rates ``rates``.

    Each symbol in ``coords`` is replaced by a function of time, ``expr`` is differentiated
    by sympy with respect to time, and the result is written back in the plain symbols, with
    ``d coords_i / dt`` replaced by ``rates_i``. This is how the velocity equations of paper
    Section 2.9 (eqs. (57)-(63), (70)-(79)) are derived here: for example the coordinate
    velocity of ``h g(t)`` is ``time_derivative(pose_coordinates(h * g), (x, y, theta),
    (x_dot, y_dot, theta_dot))``.

    Args:
        expr: a sympy expression or Matrix.
        coords: the coordinate symbols (e.g. ``(x, y, theta)``).
        rates: one symbol or expression per coordinate (e.g. ``(x_dot, y_dot, theta_dot)``).
        t: the time symbol; a fresh dummy is used if omitted.

    Returns:
        The derivative, of the same type as ``expr``.

    Raises:
        ValueError: if ``coords`` and ``rates`` differ in length or ``coords`` are not symbols.
    """
    coords = tuple(coords)
    rates = tuple(rates)
    if len(coords) != len(rates):
        raise ValueError(
            f"time_derivative: {len(coords)} coordinates but {len(rates)} rates were given"
        )
    if not all(isinstance(q, sp.Symbol) for q in coords):
        raise ValueError("time_derivative: argument 'coords' must hold sympy Symbols")
    t = sp.Dummy("t", real=True) if t is None else t
    funcs = [sp.Function(q.name, real=True)(t) for q in coords]
    along = expr.subs(dict(zip(coords, funcs)), simultaneous=True)
    d = sp.diff(along, t)
    back = {sp.Derivative(f, t): r for f, r in zip(funcs, rates)}
    d = d.subs(back)
    return d.subs(dict(zip(funcs, coords)), simultaneous=True)


# ------------------------------------------------------ the Lie bracket and velocity fields
def bracket(xi, eta) -> sp.Matrix:
    r"""``[xi, eta] = vee(hat(xi) hat(eta) - hat(eta) hat(xi))`` (the commutator of paper eq. (A6)).

    Args:
        xi, eta: twists ``(v_x, v_y, omega)`` (sympy expressions or numbers).

    Returns:
        a 3x1 sympy Matrix.
    """
    xi = _triple(xi, "xi", "bracket")
    eta = _triple(eta, "eta", "bracket")
    A, B = hat(xi), hat(eta)
    return vee(simplify_matrix(A * B - B * A))


def ad(xi) -> sp.Matrix:
    r"""``ad_xi``: the 3x3 matrix with ``ad_xi eta = [xi, eta]``, column ``i`` being ``[xi, e_i]``."""
    xi = _triple(xi, "xi", "ad")
    return sp.Matrix.hstack(*[bracket(xi, e) for e in _E])


def ad_from_adjoint(xi) -> sp.Matrix:
    r"""``d/dt Ad_{exp(t hat(xi))}`` at ``t = 0``, derived from :func:`geomech.symbolic.exp`.

    ``Ad`` is computed by conjugation (:func:`geomech.symbolic.adjoint`, paper eq. (92)) of the
    matrix exponential (paper eq. (44)), differentiated in ``t`` and evaluated at ``t = 0``;
    the result equals :func:`ad` (the rotation rate must be a nonzero symbol, as in
    :func:`geomech.symbolic.exp`, or the limit is taken).
    """
    xi = _triple(xi, "xi", "ad_from_adjoint")
    t = sp.Dummy("t", real=True)
    Ad_t = adjoint(exp(xi, t))
    d = Ad_t.diff(t)
    return simplify_matrix(d.applyfunc(lambda e: sp.limit(e, t, 0)))


def point_velocity(g_xyt, g_dot, p) -> sp.Matrix:
    r"""World velocity of the body point at the world position ``p``, for coordinate rates ``g_dot``.

    Derived, not typed in: a body point with body coordinates ``p_b`` is at ``g p_b``
    (paper eq. (19)); while ``(x, y, theta)`` change at the rates ``g_dot`` its world
    velocity is the time derivative of ``g p_b`` (:func:`geomech.symbolic.time_derivative`),
    and the body point at ``p`` is ``p_b = g^-1 p`` (paper eq. (20)).

    Args:
        g_xyt: the pose ``(x, y, theta)`` (sympy Symbols).
        g_dot: the rates ``(x_dot, y_dot, theta_dot)``.
        p: the world position ``(p_x, p_y)``.

    Returns:
        a 2x1 sympy Matrix.
    """
    g_xyt = _triple(g_xyt, "g_xyt", "point_velocity")
    g_dot = _triple(g_dot, "g_dot", "point_velocity")
    try:
        px, py = p
    except (TypeError, ValueError):
        raise ValueError("point_velocity: argument 'p' must have 2 entries") from None
    if not all(isinstance(q, sp.Symbol) for q in g_xyt):
        raise ValueError("point_velocity: argument 'g_xyt' must hold sympy Symbols")
    pb = sp.symbols("p_bx p_by", real=True, cls=sp.Dummy)
    G = se2_matrix(*g_xyt)
    world = (G * sp.Matrix([pb[0], pb[1], 1]))[:2, 0]
    v = time_derivative(world, g_xyt, g_dot)
    p_body = inverse(G) * sp.Matrix([px, py, 1])
    v = v.subs({pb[0]: p_body[0], pb[1]: p_body[1]}, simultaneous=True)
    return simplify_matrix(v)


def velocity_field(g_xyt, xi_b, p) -> sp.Matrix:
    r"""World velocity of the body point at the world position ``p``, for a body velocity ``xi_b``.

    :func:`point_velocity` with the coordinate rates ``g_dot = T_eL_g xi_b`` (paper eq. (66)).
    The numeric counterpart is :func:`geomech.velocities.velocity_field`.

    Args:
        g_xyt: the pose ``(x, y, theta)`` (sympy Symbols).
        xi_b: the body velocity ``(v_x, v_y, omega)``.
        p: the world position ``(p_x, p_y)``.

    Returns:
        a 2x1 sympy Matrix.
    """
    g_xyt = _triple(g_xyt, "g_xyt", "velocity_field")
    xi_b = _triple(xi_b, "xi_b", "velocity_field")
    if not all(isinstance(q, sp.Symbol) for q in g_xyt):
        raise ValueError("velocity_field: argument 'g_xyt' must hold sympy Symbols")
    rates = list(TeLg(g_xyt) * sp.Matrix(xi_b))
    return point_velocity(g_xyt, rates, p)


def instantaneous_centre(g_xyt, xi_b):
    r"""The world point where :func:`velocity_field` vanishes, solved by sympy.

    Returns:
        a 2x1 sympy Matrix (for a rotation rate that is not identically zero), or ``None``
        if the velocity field has no zero (a pure translation, ``omega = 0``).
    """
    px, py = sp.symbols("c_x c_y", real=True, cls=sp.Dummy)
    v = velocity_field(g_xyt, xi_b, (px, py))
    sol = sp.solve(list(v), [px, py], dict=True)
    if not sol or px not in sol[0] or py not in sol[0]:
        return None
    return simplify_matrix(sp.Matrix([sol[0][px], sol[0][py]]))
