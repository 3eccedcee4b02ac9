r"""A symbolic (sympy) mirror of the SE(2) algebra, for the book's derivations.

Every function here *derives* its result from the definitions (matrix products, Jacobians,
conjugation, the matrix exponential, time derivatives along curves) rather than typing in a
closed form, so that the book can show each step and ``tests/geomech/test_symbolic.py`` can
check that the numeric library (:mod:`geomech.se2`, :mod:`geomech.velocities`) agrees with
it. Importing this package needs sympy; ``import geomech`` does not.

One argument convention, that of :mod:`geomech.se2`, for every function: a **pose** ``g``
(``h``) is its coordinates ``(x, y, theta)`` (paper eq. (11)) as three entries (tuple, list,
3x1 Matrix) or its 3x3 homogeneous Matrix; a **twist** ``xi = (v_x, v_y, omega)`` (paper eq.
(A6)) and **rates** ``g_dot = (x_dot, y_dot, theta_dot)`` are three entries. Entries are sympy
expressions: symbols, or expressions of a time symbol ``t`` such as ``(cos(t), 0, t**2)``;
where ``g_dot`` is omitted it is the ``t``-derivative of the coordinates (``t`` given, or the
one free symbol, or the one named ``t``). Results are sympy Matrices; the readers of matrices
(:func:`coordinates`, :func:`pose_coordinates`, :func:`rotation_angle`, :func:`vee`) take
Matrices. A wrong kind of argument raises ``TypeError`` or ``ValueError`` naming it.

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
#: What a pose and a twist (or rates) may be (the module docstring), for the error messages.
_POSE, _TWIST = "a pose (x, y, theta) or its 3x3 Matrix", "3 entries or a 3x1 Matrix"


def _triple(value, name: str, where: str, kind: str = _TWIST) -> tuple:
    """Three sympy entries of a sequence or of a 3x1/1x3 Matrix (the module's convention)."""
    matrix = isinstance(value, sp.MatrixBase)
    got = f"a {value.rows}x{value.cols} Matrix" if matrix else type(value).__name__
    try:
        if isinstance(value, (str, bytes)) or matrix and 1 not in value.shape:
            raise TypeError
        entries = tuple(sp.sympify(e, strict=True) for e in value)
    except (TypeError, sp.SympifyError):
        raise TypeError(f"{where}: argument {name!r} must be {kind}, of sympy expressions; "
                        f"got {got}") from None
    if len(entries) != 3:
        raise ValueError(f"{where}: argument {name!r} must be {kind}, got {len(entries)} entries")
    return entries


def _pose(g, name: str, where: str, matrix: bool = False):
    """A pose given either way: its coordinates (angle read off exactly), or its matrix."""
    if isinstance(g, sp.MatrixBase) and g.shape == (3, 3):
        return sp.Matrix(g) if matrix else tuple(pose_coordinates(g))
    coords = _triple(g, name, where, _POSE)
    return se2_matrix(*coords) if matrix else coords


def _differentiable(coords: tuple, held=()) -> tuple:
    """``(q, back)``: symbols to differentiate by (dummies unless ``coords`` are distinct symbols
    that the ``held`` expressions do not contain) and the way back."""
    held = set().union(*(sp.sympify(e).free_symbols for e in held))
    if all(isinstance(c, sp.Symbol) and c not in held for c in coords) and len(set(coords)) == len(coords):
        return coords, {}
    q = sp.symbols(f"q:{len(coords)}", real=True, cls=sp.Dummy)
    return q, dict(zip(q, coords))


def _back(m: sp.Matrix, back: dict) -> sp.Matrix:
    return simplify_matrix(m.subs(back, simultaneous=True)) if back else m


def _rates(coords: tuple, g_dot, t, where: str) -> tuple:
    """``g_dot``, or the time derivatives of the coordinates if it is omitted."""
    if g_dot is not None:
        return _triple(g_dot, "g_dot", where)
    free = sorted(set().union(*(c.free_symbols for c in coords)), key=lambda s: s.name)
    if t is None:
        named = [s for s in free if s.name == "t"]
        if len(free) > 1 and len(named) != 1:
            raise ValueError(f"{where}: give 'g_dot', or the time symbol 't' (the pose depends on {free})")
        t = (named or free or [sp.Dummy("t")])[0]
    elif not isinstance(t, sp.Symbol):
        raise TypeError(f"{where}: argument 't' must be a sympy Symbol, got {type(t).__name__}")
    return tuple(sp.diff(c, t) for c in coords)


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


_CANONICAL: dict = {}


def _simplify_entry(e: sp.Expr) -> sp.Expr:
    """``simplify(expand_trig(e))``, remembered, with the result as its own canonical form."""
    if e not in _CANONICAL:
        _CANONICAL[e] = sp.simplify(sp.expand_trig(e))
        _CANONICAL.setdefault(_CANONICAL[e], _CANONICAL[e])
    return _CANONICAL[e]


def simplify_matrix(m: sp.Matrix) -> sp.Matrix:
    """Entry-wise ``expand_trig`` then ``simplify`` (with its ``trigsimp``): the canonical form.

    Each entry's simplification is remembered for the session, so an entry met again (the
    entries of ``g^-1`` in every lifted action, paper eqs. (65)-(98)) costs a dictionary look-up,
    and a result is remembered as its own form: simplifying a simplified matrix again is free.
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
    _require_matrix(m, "m", ((3, 3),), "coordinates")
    angle = _simplify(sp.atan2(_simplify(m[1, 0]), _simplify(m[0, 0])))
    return sp.Matrix([_simplify(m[0, 2]), _simplify(m[1, 2]), angle])


def compose(g, h) -> sp.Matrix:
    """``g h`` simplified (paper eqs. (12)-(16)); ``g``, ``h`` poses (module docstring)."""
    return simplify_matrix(_pose(g, "g", "compose", True) * _pose(h, "h", "compose", True))


def inverse(g) -> sp.Matrix:
    """The inverse of a homogeneous matrix by Cramer's rule, ``adj(g) / det(g)``, simplified (eq. (20)).

    The determinant is simplified before the division (``cos^2 + sin^2 = 1`` for a pose), so
    the entries stay polynomials in the pose's sines and cosines.
    """
    g = _pose(g, "g", "inverse", True)
    det = _simplify_entry(sp.sympify(g.det()))
    if det == 0:
        raise ValueError("inverse: argument 'g' is singular (its determinant simplifies to 0)")
    return simplify_matrix(g.adjugate() / det)


def hat(xi) -> sp.Matrix:
    """The se(2) matrix of a twist ``(v_x, v_y, omega)`` (paper eq. (A6))."""
    vx, vy, w = _triple(xi, "xi", "hat")
    return sp.Matrix([[0, -w, vx], [w, 0, vy], [0, 0, 0]])


def vee(m: sp.Matrix) -> sp.Matrix:
    """The twist ``(v_x, v_y, omega)`` of an se(2) matrix; checks its structure symbolically."""
    _require_matrix(m, "m", ((3, 3),), "vee")
    structural = [m[0, 0], m[1, 1], m[0, 1] + m[1, 0], m[2, 0], m[2, 1], m[2, 2]]
    if any(_simplify(e) != 0 for e in structural):
        raise ValueError("vee: argument 'm' is not of the form [[0, -w, vx], [w, 0, vy], [0, 0, 0]]")
    return sp.Matrix([_simplify(m[0, 2]), _simplify(m[1, 2]), _simplify(m[1, 0])])


def adjoint(g) -> sp.Matrix:
    r"""``Ad_g`` derived column by column from ``hat(Ad_g e_i) = g hat(e_i) g^-1`` (paper eq. (92))."""
    g = _pose(g, "g", "adjoint", True)
    g_inv = inverse(g)
    return sp.Matrix.hstack(*[vee(simplify_matrix(g * hat(e) * g_inv)) for e in _E])


def exp(xi, t=1) -> sp.Matrix:
    r"""``exp(t hat(xi))`` by sympy's matrix exponential (paper eq. (44), Appendix B).

    Derived with a nonzero ``omega`` (``Matrix.exp`` diagonalises ``hat(xi)``); the
    ``omega -> 0`` limit is taken separately by :func:`exp_limit_omega_zero`.
    """
    m = (hat(_triple(xi, "xi", "exp")) * t).exp()
    return simplify_matrix(m.applyfunc(lambda e: _simplify(sp.expand_complex(sp.exptrigsimp(e)))))


def exp_limit_omega_zero(xi, t=1) -> sp.Matrix:
    """The limit of :func:`exp` as ``omega -> 0``: a pure translation by ``t (v_x, v_y)``."""
    xi = _triple(xi, "xi", "exp_limit_omega_zero")
    return exp(xi, t).applyfunc(lambda e: sp.limit(e, xi[2], 0))


def _lifted(g, h, where: str, left: bool) -> sp.Matrix:
    """The Jacobian of the coordinates of ``h g`` (``left``) or ``g h`` w.r.t. those of ``g``, at ``g``."""
    u, v, b = _pose(h, "h", where)
    q, back = _differentiable(_pose(g, "g", where), held=(u, v, b))
    m = se2_matrix(u, v, b) * se2_matrix(*q) if left else se2_matrix(*q) * se2_matrix(u, v, b)
    coords = sp.Matrix([sp.expand(m[0, 2]), sp.expand(m[1, 2]), q[2] + b])
    return _back(simplify_matrix(coords.jacobian(sp.Matrix(q))), back)


def TgLh(g, h) -> sp.Matrix:
    r"""``T_g L_h = d(h g)/dg``: Jacobian of the coordinates of ``h g`` w.r.t. ``(x, y, theta)``.

    ``g`` is the pose where the Jacobian is taken (symbols or expressions), ``h`` the acting pose.
    """
    return _lifted(g, h, "TgLh", left=True)


def TgRh(g, h) -> sp.Matrix:
    r"""``T_g R_h = d(g h)/dg``: Jacobian of the coordinates of ``g h`` w.r.t. ``(x, y, theta)``."""
    return _lifted(g, h, "TgRh", left=False)


def _at_identity(lifted, g_xyt) -> sp.Matrix:
    """``lifted(e, g)``: a lifted action of ``h = g`` evaluated at the identity ``e``."""
    e = sp.symbols("x_e y_e theta_e", real=True)
    return lifted(e, g_xyt).subs({s: 0 for s in e})


def _by_inverse(lifted, g_xyt) -> sp.Matrix:
    """``lifted(g, g^-1)``: a lifted action of ``h = g^-1`` at ``g``."""
    h, g_inv = sp.symbols("u_h v_h beta_h", real=True), inverse(se2_matrix(*g_xyt))
    return simplify_matrix(lifted(g_xyt, h).subs(dict(zip(h, (g_inv[0, 2], g_inv[1, 2], -g_xyt[2])))))


def TeLg(g) -> sp.Matrix:
    """``T_e L_g``: ``TgLh`` evaluated at ``g = e`` with ``h = g`` (paper eq. (66))."""
    return _at_identity(TgLh, _pose(g, "g", "TeLg"))


def TgLginv(g) -> sp.Matrix:
    """``T_g L_{g^-1}``: ``TgLh`` with ``h = g^-1`` (paper eq. (65))."""
    return _by_inverse(TgLh, _pose(g, "g", "TgLginv"))


def TeRg(g) -> sp.Matrix:
    """``T_e R_g``: ``TgRh`` evaluated at ``g = e`` with ``h = g`` (paper eq. (81))."""
    return _at_identity(TgRh, _pose(g, "g", "TeRg"))


def TgRginv(g) -> sp.Matrix:
    """``T_g R_{g^-1}``: ``TgRh`` with ``h = g^-1`` (paper eqs. (80), (85))."""
    return _by_inverse(TgRh, _pose(g, "g", "TgRginv"))


def _velocity(g, g_dot, t, where: str, body: bool) -> sp.Matrix:
    coords = _pose(g, "g", where)
    rates = _rates(coords, g_dot, t, where)
    q, back = _differentiable(coords)
    G = se2_matrix(*q)
    Gdot = sum((G.diff(qi) * r for qi, r in zip(q, rates)), sp.zeros(3, 3))
    return _back(vee(simplify_matrix(inverse(G) * Gdot if body else Gdot * inverse(G))), back)


def body_velocity(g, g_dot=None, t=None) -> sp.Matrix:
    r"""``vee(g^-1 g_dot)`` with ``g_dot`` the time derivative of the matrix (paper eq. (37)).

    Args:
        g: the pose, in symbols or as expressions of the time ``t``.
        g_dot: coordinate rates ``(x_dot, y_dot, theta_dot)``; if omitted, the derivatives of
            the coordinates with respect to ``t``.
        t: the time symbol, if ``g_dot`` is omitted (found if ``g`` has one free symbol).

    Example:
        >>> t = sp.Symbol("t", real=True)
        >>> body_velocity((sp.cos(t), 0, t**2)).T
        Matrix([[-sin(t)*cos(t**2), sin(t)*sin(t**2), 2*t]])
    """
    return _velocity(g, g_dot, t, "body_velocity", body=True)


def spatial_velocity(g, g_dot=None, t=None) -> sp.Matrix:
    r"""``vee(g_dot g^-1)`` (paper eq. (36)); arguments as in :func:`body_velocity`."""
    return _velocity(g, g_dot, t, "spatial_velocity", body=False)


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

    ``xi``, ``eta`` are twists (module docstring); the result is a 3x1 Matrix.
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
    d = adjoint(exp(xi, t)).diff(t)
    return simplify_matrix(d.applyfunc(lambda e: sp.limit(e, t, 0)))


def point_velocity(g, g_dot, p, t=None) -> sp.Matrix:
    r"""World velocity of the body point at the world position ``p``, for coordinate rates ``g_dot``.

    Derived, not typed in: a body point with body coordinates ``p_b`` is at ``g p_b``
    (paper eq. (19)); while ``(x, y, theta)`` change at the rates ``g_dot`` its world
    velocity is the time derivative of ``g p_b`` (:func:`geomech.symbolic.time_derivative`),
    and the body point at ``p`` is ``p_b = g^-1 p`` (paper eq. (20)).

    Args:
        g, g_dot, t: the pose and its rates, as in :func:`body_velocity` (``g_dot=None``: the
            time derivatives of the coordinates of ``g``).
        p: the world position ``(p_x, p_y)``.

    Returns:
        a 2x1 sympy Matrix.
    """
    coords = _pose(g, "g", "point_velocity")
    rates = _rates(coords, g_dot, t, "point_velocity")
    try:
        px, py = p
    except (TypeError, ValueError):
        raise ValueError("point_velocity: argument 'p' must have 2 entries") from None
    q, back = _differentiable(coords)
    pb = sp.symbols("p_bx p_by", real=True, cls=sp.Dummy)
    G = se2_matrix(*q)
    world = (G * sp.Matrix([pb[0], pb[1], 1]))[:2, 0]
    v = time_derivative(world, q, rates)
    p_body = inverse(G) * sp.Matrix([px, py, 1])
    v = v.subs({pb[0]: p_body[0], pb[1]: p_body[1]}, simultaneous=True)
    return _back(simplify_matrix(v), back)


def velocity_field(g, xi_b, p) -> sp.Matrix:
    r"""World velocity of the body point at the world position ``p``, for a body velocity ``xi_b``.

    :func:`point_velocity` with the coordinate rates ``g_dot = T_eL_g xi_b`` (paper eq. (66)).
    The numeric counterpart is :func:`geomech.velocities.velocity_field`.

    ``g`` is a pose and ``xi_b`` a twist (module docstring), ``p = (p_x, p_y)``; the result
    is a 2x1 Matrix.
    """
    coords = _pose(g, "g", "velocity_field")
    xi_b = _triple(xi_b, "xi_b", "velocity_field")
    rates = list(TeLg(coords) * sp.Matrix(xi_b))
    return point_velocity(coords, rates, p)


def instantaneous_centre(g, xi_b):
    r"""The world point where :func:`velocity_field` vanishes, solved by sympy.

    Returns:
        a 2x1 sympy Matrix (for a rotation rate that is not identically zero), or ``None``
        if the velocity field has no zero (a pure translation, ``omega = 0``).
    """
    px, py = sp.symbols("c_x c_y", real=True, cls=sp.Dummy)
    v = velocity_field(_pose(g, "g", "instantaneous_centre"), xi_b, (px, py))
    sol = sp.solve(list(v), [px, py], dict=True)
    if not sol or px not in sol[0] or py not in sol[0]:
        return None
    return simplify_matrix(sp.Matrix([sol[0][px], sol[0][py]]))
