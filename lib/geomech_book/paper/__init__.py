r"""The paper's printed equations, transcribed as data and paired with their derivations.

Each :class:`PrintedEquation` holds one equation of "Mathematical Modeling of Robotic
Locomotion Systems" (Sections 2.3-2.10 and Appendices A-C here; later chapters register more)
**exactly as printed**, as a sympy object built from the shared symbols of this module, and a
``derived`` callable that computes the same quantity from first principles with
:mod:`geomech.symbolic` (products, inverses, Jacobians, time derivatives, conjugation, the
matrix exponential) without ever typing the closed form in.

Only plainly typographic slips are corrected in a transcription (``cos θβ`` for ``cos β``,
``sin θ(θ+β)`` for ``sin(θ+β)``, ``x sin θ θ`` for ``x sin θ``, ``z_2^b`` for ``ξ_2^b``), and
every such correction is listed in the record's ``typographic_fixes``. Everything else, sign
errors included, is transcribed as printed, so that :mod:`geomech_book.errata` finds it by
computation. The record also states what the author of the record concluded after seeing the
derivation (``error_kind`` and ``explanation``); ``tests/test_paper_equations.py`` checks that
this conclusion agrees with the computed verdict, so a change in either the transcription or
the library is caught.

Later chapters add equations with :func:`register_section` and :func:`register`; a module that
does so names itself in :data:`EXTENSION_MODULES` so that :func:`equations` imports it.

Example:
    >>> from geomech_book import paper
    >>> eq = paper.get("(58)")
    >>> eq.error_kind
    'sign error'
    >>> eq.printed[0, 2]
    -xdot*cos(beta) - ydot*sin(beta)
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
from typing import Callable, Union

import sympy as sp

from geomech import symbolic

__all__ = [
    "Claim",
    "PrintedEquation",
    "COMPARISON_KINDS",
    "ERROR_KINDS",
    "EXTENSION_MODULES",
    "SECTIONS",
    "register",
    "register_section",
    "latex",
    "unregister",
    "equations",
    "get",
    "sections",
    # shared symbols
    "x", "y", "theta", "u", "v", "beta", "x1", "y1", "t",
    "xdot", "ydot", "thetadot", "xi_x", "xi_y", "xi_theta", "xi_s", "xi_b",
    "p_bx", "p_by", "delta_x", "delta_y", "delta_theta",
]

# ----------------------------------------------------------------------------- shared symbols
#: Pose ``g = (x, y, theta)`` (paper eq. (11)).
x, y, theta = sp.symbols("x y theta", real=True)
#: Acting element ``h = (u, v, beta)`` (paper eq. (11)).
u, v, beta = sp.symbols("u v beta", real=True)
#: The translation written ``x_1, y_1`` in paper eq. (20).
x1, y1 = sp.symbols("x_1 y_1", real=True)
#: Time.
t = sp.Symbol("t", real=True)
#: Coordinate rates ``g_dot = (x_dot, y_dot, theta_dot)`` (paper eqs. (57)-(79)).
xdot, ydot, thetadot = sp.symbols("xdot ydot thetadot", real=True)
#: Twist components ``(xi_x, xi_y, xi_theta)`` (paper eqs. (45)-(47), (A6), (95)).
xi_x, xi_y, xi_theta = symbolic.twist_symbols()
#: Spatial velocity components ``xi_1^s, xi_2^s, xi_3^s`` (paper eqs. (91)-(93), App. C).
xi_s = sp.symbols("xi_1^s xi_2^s xi_3^s", real=True)
#: Body velocity components ``xi_1^b, xi_2^b, xi_3^b`` (paper eqs. (91)-(93), App. C).
xi_b = sp.symbols("xi_1^b xi_2^b xi_3^b", real=True)
#: A body point ``(p_x^b, p_y^b)`` (paper eqs. (18)-(19)).
p_bx, p_by = sp.symbols("p_x^b p_y^b", real=True)
#: Infinitesimal coordinate changes ``delta_x, delta_y, delta_theta`` (paper eq. (A2)).
delta_x, delta_y, delta_theta = sp.symbols("delta_x delta_y delta_theta", real=True)
# the components of paper eq. (26)
_h1, _h2, _g1, _g2 = sp.symbols("h_1 h_2 g_1 g_2", real=True)

_POSE = (x, y, theta)
_ACTOR = (u, v, beta)
_RATES = (xdot, ydot, thetadot)
_c, _s = sp.cos(theta), sp.sin(theta)
_cb, _sb = sp.cos(beta), sp.sin(beta)

# ----------------------------------------------------------------------------- the record type
#: The ways a record is compared, ``"equality"`` (the printed expression must equal the derived
#: one, entry by entry) or ``"claim"`` (the printed text asserts that some quantities are equal;
#: ``derived`` returns them as :class:`Claim` pairs, each derived by the library).
COMPARISON_KINDS = ("equality", "claim")

#: The vocabulary of ``error_kind`` (several may be joined with ``"; "``).
ERROR_KINDS = (
    "sign error",
    "wrong entry",
    "missing term",
    "transposed",
    "wrong exponent",
    "wrong label",
    "false claim",
)

Printable = Union[sp.Basic, sp.MatrixBase]


@dataclasses.dataclass(frozen=True)
class Claim:
    """One equality asserted by the paper, with both sides derived by the library.

    Attributes:
        lhs_label: LaTeX name of the left side (e.g. ``r"T_g L_h"``).
        lhs: its value, derived by :mod:`geomech.symbolic`.
        rhs_label: LaTeX name of the right side.
        rhs: its value, derived by :mod:`geomech.symbolic`.
    """

    lhs_label: str
    lhs: Printable
    rhs_label: str
    rhs: Printable

    def __post_init__(self):
        for name in ("lhs_label", "rhs_label"):
            if not isinstance(getattr(self, name), str):
                raise TypeError(f"Claim: {name} must be a LaTeX string")
        for name in ("lhs", "rhs"):
            if not isinstance(getattr(self, name), (sp.Basic, sp.MatrixBase)):
                raise TypeError(f"Claim: {name} must be a sympy expression or Matrix")


@dataclasses.dataclass(frozen=True, eq=False)
class PrintedEquation:
    r"""A printed equation of the paper, as data.

    Attributes:
        number: the paper's tag, e.g. ``"(13)"`` or ``"(A12)"``; a suffix after a space names a
            part of an equation (``"(95) braces"``). Unique in the registry.
        section: a key of :data:`SECTIONS` (``"2.4"``, ``"A"``, ...).
        description: what the equation states, in a few words.
        printed: the printed expression, exactly as printed up to ``typographic_fixes``
            (unevaluated products and derivatives are kept as printed and evaluated with
            ``doit()`` for the comparison).
        derived: a zero-argument callable computing the same quantity from first principles
            with :mod:`geomech.symbolic`; for ``kind == "claim"`` it returns a sequence of
            :class:`Claim`.
        kind: ``"equality"`` or ``"claim"`` (see :data:`COMPARISON_KINDS`).
        typographic_fixes: each plainly typographic slip corrected in the transcription.
        error_kind: ``None`` if the record's author found the printed form correct, else a
            ``"; "``-joined subset of :data:`ERROR_KINDS`.
        explanation: one line on what is wrong (required when ``error_kind`` is set).
        lhs_latex: LaTeX of the printed left-hand side (e.g. ``r"(\dot{hg})_{\dot{x}}"``).
        printed_latex: LaTeX to show instead of ``sympy.latex(printed)`` (for brace labels).
        inconsistent_with: tags of registered equations of the paper that state the same
            quantity correctly (checked by the tests).
        blocks: names of equal-width matrices printed side by side in ``printed`` (e.g.
            ``("g⁻¹", "ξ̂ˢ", "g")``), used to name differing entries.
    """

    number: str
    section: str
    description: str
    printed: Printable
    derived: Callable[[], object]
    kind: str = "equality"
    typographic_fixes: tuple = ()
    error_kind: str | None = None
    explanation: str = ""
    lhs_latex: str = ""
    printed_latex: str | None = None
    inconsistent_with: tuple = ()
    blocks: tuple = ()

    def __post_init__(self):
        if not isinstance(self.number, str) or not self.number.startswith("("):
            raise ValueError(
                f"PrintedEquation: number must be a string like '(13)', got {self.number!r}"
            )
        if self.kind not in COMPARISON_KINDS:
            raise ValueError(
                f"PrintedEquation {self.number}: kind must be one of {COMPARISON_KINDS}, "
                f"got {self.kind!r}"
            )
        if not isinstance(self.printed, (sp.Basic, sp.MatrixBase)):
            raise TypeError(
                f"PrintedEquation {self.number}: printed must be a sympy expression or Matrix, "
                f"got {type(self.printed).__name__}"
            )
        if isinstance(self.printed, sp.MatrixBase) and not isinstance(self.printed, sp.ImmutableMatrix):
            object.__setattr__(self, "printed", sp.ImmutableMatrix(self.printed))
        if not callable(self.derived):
            raise TypeError(f"PrintedEquation {self.number}: derived must be callable")
        fixes = self.typographic_fixes
        if isinstance(fixes, str) or not all(isinstance(f, str) for f in fixes):
            raise TypeError(
                f"PrintedEquation {self.number}: typographic_fixes must be a sequence of strings"
            )
        object.__setattr__(self, "typographic_fixes", tuple(fixes))
        object.__setattr__(self, "inconsistent_with", tuple(self.inconsistent_with))
        object.__setattr__(self, "blocks", tuple(self.blocks))
        if self.blocks:
            cols = getattr(self.printed, "shape", (1, 1))[1]
            if cols % len(self.blocks):
                raise ValueError(
                    f"PrintedEquation {self.number}: {cols} columns cannot be split into "
                    f"{len(self.blocks)} blocks"
                )
        if self.error_kind is not None:
            parts = [p.strip() for p in self.error_kind.split(";")]
            unknown = [p for p in parts if p not in ERROR_KINDS]
            if unknown:
                raise ValueError(
                    f"PrintedEquation {self.number}: unknown error kind(s) {unknown}; "
                    f"use {ERROR_KINDS}"
                )
            if not self.explanation.strip():
                raise ValueError(
                    f"PrintedEquation {self.number}: an explanation is required with an error_kind"
                )
        object.__setattr__(self, "_cache", {})

    @property
    def tag(self) -> str:
        """The paper's equation tag alone, e.g. ``"(95)"`` for ``"(95) braces"``."""
        return self.number.split(" ")[0]

    @property
    def expects_match(self) -> bool:
        """Whether the record's author found the printed form correct (``error_kind is None``)."""
        return self.error_kind is None

    def printed_value(self):
        """The printed expression with unevaluated products/derivatives evaluated (``doit``)."""
        return self.printed.doit() if hasattr(self.printed, "doit") else self.printed

    def derive(self):
        """The derived quantity (cached): an expression/Matrix, or a list of :class:`Claim`."""
        cache = self._cache  # type: ignore[attr-defined]
        if "derived" not in cache:
            value = self.derived()
            if self.kind == "claim":
                value = list(value) if isinstance(value, (list, tuple)) else None
                if not value or not all(isinstance(c, Claim) for c in value):
                    raise TypeError(
                        f"PrintedEquation {self.number}: a claim's derived() must return "
                        "a non-empty sequence of Claim"
                    )
            elif not isinstance(value, (sp.Basic, sp.MatrixBase)):
                raise TypeError(
                    f"PrintedEquation {self.number}: derived() must return a sympy expression "
                    f"or Matrix, got {type(value).__name__}"
                )
            cache["derived"] = value
        return cache["derived"]


# ----------------------------------------------------------------------------- the registry
#: Section keys and titles, in the order the errata appendix lists them.
SECTIONS: dict = {
    "2.3": "Lie groups",
    "2.4": "The special Euclidean group SE(2)",
    "2.7": "Lifted actions with vectors in the tangent manifold",
    "2.8": "Velocities of a rigid body",
    "2.9": "Left- and right-lifted actions",
    "2.10": "Spatial velocity and its determination using adjoint operators",
    "A": "Appendix A (the Lie algebra element)",
    "B": "Appendix B (the exponential map)",
    "C": "Appendix C (body and spatial velocity by conjugation)",
}

#: The modules that register the equations of each part of the paper, in the paper's order;
#: :func:`equations` imports them, so that the registry is complete whatever was imported.
EXTENSION_MODULES: list = [
    "geomech_book.paper.manifolds",
    "geomech_book.paper.exponential",
    "geomech_book.paper.lifted",
    "geomech_book.paper.adjoint",
    "geomech_book.paper.snake",
]

_REGISTRY: dict = {}


def register_section(key: str, title: str) -> None:
    """Add a section (e.g. ``"3.1"``, ``"D"``) so that equations can be registered under it.

    Args:
        key: the section's key as used in :attr:`PrintedEquation.section`.
        title: its title, shown in the errata appendix.

    Raises:
        ValueError: if ``key`` is already registered with a different title.
    """
    if not isinstance(key, str) or not isinstance(title, str) or not key or not title:
        raise TypeError("register_section: key and title must be non-empty strings")
    if key in SECTIONS and SECTIONS[key] != title:
        raise ValueError(f"register_section: section {key!r} already has title {SECTIONS[key]!r}")
    SECTIONS[key] = title


def register(eq: PrintedEquation, *, replace: bool = False) -> PrintedEquation:
    """Add a :class:`PrintedEquation` to the registry checked by :mod:`geomech_book.errata`.

    Args:
        eq: the record.
        replace: allow replacing a record with the same number.

    Returns:
        ``eq``, so that ``register`` can be used inline.

    Raises:
        TypeError: if ``eq`` is not a PrintedEquation.
        ValueError: if its section is unknown (see :func:`register_section`) or its number is
            already registered and ``replace`` is false.
    """
    if not isinstance(eq, PrintedEquation):
        raise TypeError(f"register: expected a PrintedEquation, got {type(eq).__name__}")
    if eq.section not in SECTIONS:
        raise ValueError(
            f"register: equation {eq.number} has unknown section {eq.section!r}; "
            f"call register_section first (known: {list(SECTIONS)})"
        )
    if eq.number in _REGISTRY and not replace:
        raise ValueError(f"register: equation {eq.number} is already registered")
    _REGISTRY[eq.number] = eq
    return eq


def unregister(number: str) -> PrintedEquation:
    """Remove and return the record ``number`` (used by tests of the registry itself).

    Raises:
        KeyError: if no such record is registered.
    """
    if number not in _REGISTRY:
        raise KeyError(f"unregister: no equation {number!r} is registered")
    return _REGISTRY.pop(number)


def _load_extensions() -> None:
    for name in EXTENSION_MODULES:
        importlib.import_module(name)


def _section_key(key: str) -> tuple:
    """Sort key of a section: ``2 < 2.1 < 2.10 < 3 < 3.3 < 4 < A < B < D`` (the paper's order)."""
    parts = key.split(".")
    if all(p.isdigit() for p in parts):
        return (0, tuple(int(p) for p in parts), "")
    return (1, (), key)


def _number_key(number: str) -> tuple:
    """Sort key of an equation number: ``(13)`` < ``(70)`` < ``(70′)`` < ``(95) braces`` < ``(A2)``."""
    import re

    m = re.match(r"\(([A-Z]?)(\d+)([^)]*)\)\s*(.*)", number)
    if not m:
        return ("~", 0, number, "")
    letter, digits, mark, part = m.groups()
    return (letter, int(digits), mark, part)


def equations(section: str | None = None) -> list:
    """All registered records, grouped by section (in :data:`SECTIONS` order), and within a
    section in the order of their equation numbers.

    Args:
        section: restrict to one section key.

    Raises:
        ValueError: if ``section`` is not a known section key.
    """
    _load_extensions()
    if section is not None and section not in SECTIONS:
        raise ValueError(f"equations: unknown section {section!r}; known: {list(SECTIONS)}")
    eqs = sorted(_REGISTRY.values(), key=lambda e: (_section_key(e.section), _number_key(e.number)))
    return [e for e in eqs if section is None or e.section == section]


def sections() -> list:
    """The section keys that have at least one registered equation, in order."""
    present = {e.section for e in equations()}
    return sorted((k for k in SECTIONS if k in present), key=_section_key)


def get(number: str) -> PrintedEquation:
    """The record registered as ``number`` (e.g. ``"(58)"``).

    Raises:
        KeyError: with the list of registered numbers if there is none.
    """
    _load_extensions()
    try:
        return _REGISTRY[number]
    except KeyError:
        raise KeyError(
            f"get: no equation {number!r} is registered; registered: {list(_REGISTRY)}"
        ) from None


def latex(expr) -> str:
    """LaTeX of a sympy object as the errata appendix shows it (``sin θ`` without brackets)."""
    return sp.latex(expr, fold_func_brackets=True)


def _add(number, section, description, printed, derived, **kw) -> PrintedEquation:
    return register(PrintedEquation(number, section, description, printed, derived, **kw))


def _M(rows) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(rows)


def _mul(*factors):
    """An unevaluated product of explicit matrices, shown as printed (``doit`` evaluates it)."""
    return sp.MatMul(*[sp.ImmutableMatrix(f) for f in factors], evaluate=False)


def _sym(name: str, rows: int = 3, cols: int = 3) -> sp.MatrixSymbol:
    """A named matrix for the statement of a claim (the name is LaTeX, kept verbatim)."""
    return sp.MatrixSymbol("{" + name + "}", rows, cols)


def _col(*entries) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix([[e] for e in entries])


# ----------------------------------------------------------------------------- derivations
# Every helper below computes from definitions with geomech.symbolic; none types a closed form.
_simp = symbolic.simplify_matrix


@functools.cache
def _g() -> sp.Matrix:
    return symbolic.se2_matrix(x, y, theta)


@functools.cache
def _h() -> sp.Matrix:
    return symbolic.se2_matrix(u, v, beta)


@functools.cache
def _g_inv() -> sp.Matrix:
    return symbolic.inverse(_g())


def _g_dot_vector() -> sp.Matrix:
    return sp.Matrix(_RATES)


@functools.cache
def _g_dot_matrix() -> sp.Matrix:
    """d/dt of the matrix g(t) (the printed factor of eq. (57))."""
    return _simp(symbolic.time_derivative(_g(), _POSE, _RATES))


@functools.cache
def _rotation_generator() -> sp.Matrix:
    """d g / d theta at the identity: the generator of rotations (paper eq. (A2))."""
    return _g().diff(theta).subs({x: 0, y: 0, theta: 0})


@functools.cache
def _homogeneous_pose(px, py, angle) -> sp.Matrix:
    """Translation by (px, py) after the rotation exp(angle * generator): a frame in the plane."""
    rot = (angle * _rotation_generator()).exp()
    rot = rot.applyfunc(lambda e: sp.simplify(e.rewrite(sp.cos)))
    trans = sp.eye(3)
    trans[0, 2], trans[1, 2] = px, py
    return _simp(trans * rot)


@functools.cache
def _hg() -> sp.Matrix:
    return symbolic.compose(_h(), _g())


@functools.cache
def _gh() -> sp.Matrix:
    return symbolic.compose(_g(), _h())


@functools.cache
def _hg_matrix_velocity() -> sp.Matrix:
    """d/dt (h g(t)) as a matrix, h constant: what eqs. (57)-(59) compute."""
    return _simp(symbolic.time_derivative(_h() * _g(), _POSE, _RATES))


@functools.cache
def _gh_matrix_velocity() -> sp.Matrix:
    """d/dt (g(t) h) as a matrix, h constant: what eqs. (70)-(73) compute."""
    return _simp(symbolic.time_derivative(_g() * _h(), _POSE, _RATES))


@functools.cache
def _hg_coordinate_velocity() -> sp.Matrix:
    """d/dt of the coordinates (x, y, theta) of h g(t): what eqs. (60)-(63) compute."""
    return _simp(symbolic.time_derivative(symbolic.pose_coordinates(_hg()), _POSE, _RATES))


@functools.cache
def _gh_coordinate_velocity() -> sp.Matrix:
    """d/dt of the coordinates of g(t) h: what eqs. (74)-(77), (82) compute."""
    return _simp(symbolic.time_derivative(symbolic.pose_coordinates(_gh()), _POSE, _RATES))


@functools.cache
def _TgLh() -> sp.Matrix:
    return symbolic.TgLh(_POSE, _ACTOR)


@functools.cache
def _TgRh() -> sp.Matrix:
    return symbolic.TgRh(_POSE, _ACTOR)


@functools.cache
def _TeLg() -> sp.Matrix:
    return symbolic.TeLg(_POSE)


@functools.cache
def _TgLginv() -> sp.Matrix:
    return symbolic.TgLginv(_POSE)


@functools.cache
def _TeRg() -> sp.Matrix:
    return symbolic.TeRg(_POSE)


@functools.cache
def _TgRginv() -> sp.Matrix:
    return symbolic.TgRginv(_POSE)


@functools.cache
def _Ad() -> sp.Matrix:
    return symbolic.adjoint(_g())


@functools.cache
def _Ad_inv() -> sp.Matrix:
    return symbolic.adjoint(_g_inv())


@functools.cache
def _conj_body_from_spatial() -> sp.Matrix:
    """g^-1 hat(xi^s) g (paper eq. (90)), multiplied out."""
    return _simp(_g_inv() * symbolic.hat(xi_s) * _g())


@functools.cache
def _conj_spatial_from_body() -> sp.Matrix:
    """g hat(xi^b) g^-1 (paper eq. (92)), multiplied out."""
    return _simp(_g() * symbolic.hat(xi_b) * _g_inv())


@functools.cache
def _exp_t() -> sp.Matrix:
    """exp(t hat(xi)) by sympy's matrix exponential (paper eq. (44), Appendix B)."""
    return symbolic.exp((xi_x, xi_y, xi_theta), t)


@functools.cache
def _exp_series_coefficients(order: int = 6) -> tuple:
    """Coefficients c_k of A^k in exp(A t) = sum c_k A^k: read off sympy's series of exp(a t)."""
    a = sp.Dummy("a")
    series = sp.series(sp.exp(a * t), a, 0, order + 1).removeO()
    return tuple(sp.simplify(series.coeff(a, k)) for k in range(order + 1))


def _first_order_rates_at_identity(rates) -> sp.Matrix:
    """sum_i (d g / d q^i)|_e * rate_i: the first-order Taylor term of g at e (eqs. (34), (A2))."""
    at_e = {x: 0, y: 0, theta: 0}
    return sum((_g().diff(q).subs(at_e) * r for q, r in zip(_POSE, rates)), sp.zeros(3, 3))


# ----------------------------------------------------------------------------- Section 2.3
_add(
    "(10)", "2.3", "the rotation matrix R(θ) of SO(2)",
    _M([[_c, -_s], [_s, _c]]),
    lambda: _homogeneous_pose(0, 0, theta)[:2, :2],
    lhs_latex=r"\mathcal{R}",
)

# ----------------------------------------------------------------------------- Section 2.4
_G_PRINTED = _M([[_c, -_s, x], [_s, _c, y], [0, 0, 1]])
_H_PRINTED = _M([[_cb, -_sb, u], [_sb, _cb, v], [0, 0, 1]])
_FIX_THETA_BETA = r"$\cos\theta\beta$, $\sin\theta\beta$ read as $\cos\beta$, $\sin\beta$"
_FIX_THETA_SUM = (
    r"$\cos\theta(\theta+\beta)$, $\sin\theta(\theta+\beta)$ read as "
    r"$\cos(\theta+\beta)$, $\sin(\theta+\beta)$"
)

_add(
    "(11)", "2.4", "the homogeneous matrices g(x, y, θ) and h(u, v, β), side by side",
    sp.ImmutableMatrix.hstack(_G_PRINTED, _H_PRINTED),
    lambda: sp.Matrix.hstack(_homogeneous_pose(x, y, theta), _homogeneous_pose(u, v, beta)),
    typographic_fixes=(_FIX_THETA_BETA + " in h",),
    blocks=("g", "h"),
    lhs_latex=r"\begin{bmatrix} g & h \end{bmatrix}",
)
_add(
    "(13)", "2.4", "the left action h g",
    _M([
        [sp.cos(theta + beta), -sp.sin(theta + beta), x * _cb - y * _sb + u],
        [sp.sin(theta + beta), sp.cos(theta + beta), x * _sb + y * _cb + v],
        [0, 0, 1],
    ]),
    _hg,
    typographic_fixes=(_FIX_THETA_SUM, _FIX_THETA_BETA),
    lhs_latex="h g",
)
_add(
    "(14)", "2.4", "the coordinates of h g",
    _M([[x * _cb - y * _sb + u, x * _sb + y * _cb + v, theta + beta]]),
    lambda: symbolic.pose_coordinates(_hg()).T,
    typographic_fixes=(_FIX_THETA_BETA,),
)
_add(
    "(16)", "2.4", "the right action g h",
    _M([
        [sp.cos(theta + beta), -sp.sin(theta + beta), x + u * _c - v * _s],
        [sp.sin(theta + beta), sp.cos(theta + beta), y + u * _s + v * _c],
        [0, 0, 1],
    ]),
    _gh,
    typographic_fixes=(_FIX_THETA_SUM,),
    lhs_latex="g h",
)
_add(
    "(17)", "2.4", "the coordinates of g h",
    _M([[x + u * _c - v * _s, y + u * _s + v * _c, theta + beta]]),
    lambda: symbolic.pose_coordinates(_gh()).T,
)
_add(
    "(18)", "2.4", "a body point mapped to world coordinates (garbled first form of (19))",
    _mul(_G_PRINTED, _col(p_bx, p_by, 1)),
    lambda: _col(*(_simp(_g() * symbolic.se2_matrix(p_bx, p_by, 0))[:2, 2]), 1),
    typographic_fixes=(
        r"both vectors are garbled (a $\varnothing$ entry, a 3x2 array); read as the "
        r"homogeneous columns of eq. (19)",
    ),
    lhs_latex=r"\begin{bmatrix} p_x \\ p_y \\ 1 \end{bmatrix}",
)
_add(
    "(19)", "2.4", "a body point mapped to world coordinates (direct kinematics)",
    _mul(_G_PRINTED, _col(p_bx, p_by, 1)),
    # the point as a frame at p^b with no rotation, composed with g: its origin, in the world
    lambda: _col(*(_simp(_g() * symbolic.se2_matrix(p_bx, p_by, 0))[:2, 2]), 1),
    lhs_latex=r"\begin{bmatrix} p_x \\ p_y \\ 1 \end{bmatrix}",
)
_add(
    "(20)", "2.4", "the inverse g⁻¹ (right factor)",
    _M([
        [_c, _s, -x1 * _c - y1 * _s],
        [-_s, _c, x1 * _s - y1 * _c],
        [0, 0, 1],
    ]),
    lambda: symbolic.inverse(symbolic.se2_matrix(x1, y1, theta)),
    lhs_latex="g^{-1}",
)
_add(
    "(21)", "2.4", "g ∘ g⁻¹ is the unit element",
    _M(sp.eye(3)),
    lambda: symbolic.compose(symbolic.se2_matrix(x1, y1, theta), symbolic.inverse(symbolic.se2_matrix(x1, y1, theta))),
    lhs_latex=r"g \circ g^{-1}",
)

# ----------------------------------------------------------------------------- Section 2.7
_add(
    "(26)", "2.7", "the claim T_gL_h = T_gR_h (derivative of an additive action)",
    sp.Eq(_sym(r"T_g L_h"), _sym(r"T_g R_h"), evaluate=False),
    lambda: [Claim(r"T_g L_h = \frac{\partial (h g)}{\partial g}", _TgLh(),
                   r"T_g R_h = \frac{\partial (g h)}{\partial g}", _TgRh())],
    kind="claim",
    printed_latex=(
        r"\frac{\partial (L_h g)}{\partial g} = \frac{\partial (R_h g)}{\partial g} = "
        + latex(sp.ImmutableMatrix(
            [[sp.Derivative(_h1 + _g1, _g1), sp.Derivative(_h1 + _g1, _g2)],
             [sp.Derivative(_h2 + _g2, _g1), sp.Derivative(_h2 + _g2, _g2)]]))
    ),
    error_kind="false claim",
    explanation=(
        "Left and right lifted actions coincide only on a commutative group such as "
        "(R², +), where both are the 2×2 identity; on SE(2) T_gL_h is the rotation by β and "
        "T_gR_h a shear depending on θ, u, v (the paper's own eqs. (51) and (84))."
    ),
    inconsistent_with=("(51)", "(84)"),
)

# ----------------------------------------------------------------------------- Section 2.8
_BASIS_SUM_35 = sp.MatAdd(
    *[sp.ImmutableMatrix(m) for m in (
        [[0, 0, 1], [0, 0, 0], [0, 0, 0]],
        [[0, 0, 0], [0, 0, 1], [0, 0, 0]],
        [[0, -1, 0], [1, 0, 0], [0, 0, 0]],
    )],
    evaluate=False,
)
_add(
    "(35)", "2.8", "the Lie algebra element as a sum over the coordinate directions at e",
    _BASIS_SUM_35,
    lambda: _first_order_rates_at_identity((xi_x, xi_y, xi_theta)),
    typographic_fixes=(r"$\partial g/\partial g^i$ read as $\partial g/\partial q^i$",),
    error_kind="missing term",
    explanation=(
        "The last step drops the rates: ξ = Σ_i (∂g/∂q^i)|_e ξ^i with ξ^i = lim q_δ^i/δt, "
        "not the bare sum of the basis matrices Σ_i ∂g/∂q^i (Appendix A, (A6), keeps them)."
    ),
    inconsistent_with=("(A6)",),
    lhs_latex=r"\xi",
    printed_latex=(
        r"\sum_i \frac{\partial g}{\partial q^i}\Big\vert_e = " + latex(_BASIS_SUM_35)
    ),
)
_add(
    "(44)", "2.8", "the series exp(ξ t) = I + ξ t + ξ² t²/2! + ξ³ t³/3! + …: coefficients",
    _M([[1, t, t**2 / sp.factorial(2), t**3 / sp.factorial(3)]]),
    lambda: sp.Matrix([list(_exp_series_coefficients(3))]),
    lhs_latex=r"\left[c_0, c_1, c_2, c_3\right] \text{ in } \exp(\xi t) = \sum_k c_k \xi^k",
)
_add(
    "(45)", "2.8", "x(t) on the one-parameter subgroup exp(t ξ)",
    (sp.cos(xi_theta * t) - 1) * xi_y / xi_theta + xi_x / xi_theta * sp.sin(xi_theta * t),
    lambda: _exp_t()[0, 2],
    lhs_latex="x(t)",
)
_add(
    "(46)", "2.8", "y(t) on the one-parameter subgroup exp(t ξ)",
    sp.sin(xi_theta * t) * xi_y / xi_theta + xi_x / xi_theta * (1 - sp.cos(xi_theta * t)),
    lambda: _exp_t()[1, 2],
    lhs_latex="y(t)",
)
_add(
    "(47)", "2.8", "θ(t) on the one-parameter subgroup exp(t ξ)",
    xi_theta * t,
    lambda: symbolic.rotation_angle(_exp_t()),
    lhs_latex=r"\theta(t)",
)

# ----------------------------------------------------------------------------- Section 2.9
_add(
    "(50)", "2.9", "T_gL_h as the Jacobian of the printed coordinates of h g",
    sp.ImmutableMatrix([
        [sp.Derivative(f, q) for q in _POSE]
        for f in (x * _cb - y * _sb + u, x * _sb + y * _cb + v, theta + beta)
    ]),
    _TgLh,
    lhs_latex=r"T_g L_h = \frac{\partial (h g)}{\partial g}",
)
_add(
    "(51)", "2.9", "the left-lifted action T_gL_h",
    _M([[_cb, -_sb, 0], [_sb, _cb, 0], [0, 0, 1]]),
    _TgLh,
    typographic_fixes=(_FIX_THETA_BETA,),
    lhs_latex=r"T_g L_h",
)
_add(
    "(56)", "2.9", "(h g) g⁻¹ = h",
    _H_PRINTED,
    lambda: symbolic.compose(_hg(), _g_inv()),
    lhs_latex=r"(h g) g^{-1}",
)
_G_DOT_PRINTED = _M([
    [-thetadot * _s, -thetadot * _c, xdot],
    [thetadot * _c, -thetadot * _s, ydot],
    [0, 0, 0],
])
_add(
    "(57)", "2.9", "d/dt(h g) = [(h g) g⁻¹] ġ, with ġ the derivative of the matrix g(t)",
    _mul(_H_PRINTED, _G_DOT_PRINTED),
    _hg_matrix_velocity,
    lhs_latex=r"(\dot{hg}) = \left[(h g) g^{-1}\right] \dot{g}",
)
_add(
    "(58)", "2.9", "the product [(h g) g⁻¹] ġ multiplied out",
    _M([
        [-thetadot * _cb * _s - thetadot * _sb * _c,
         -thetadot * _cb * _c + thetadot * _sb * _s,
         -xdot * _cb - ydot * _sb],
        [-thetadot * _sb * _s + thetadot * _cb * _c,
         -thetadot * _sb * _c - thetadot * _cb * _s,
         xdot * _sb + ydot * _cb],
        [0, 0, 0],
    ]),
    _hg_matrix_velocity,
    typographic_fixes=(_FIX_THETA_BETA,),
    error_kind="sign error",
    explanation=(
        "Entry (1,3) is the first row of h times the column (ẋ, ẏ, 0): ẋ cos β − ẏ sin β, "
        "not −ẋ cos β − ẏ sin β; the other entries are right."
    ),
    inconsistent_with=("(57)",),
    lhs_latex=r"\left[(h g) g^{-1}\right] \dot{g}",
)
_add(
    "(59)", "2.9", "d/dt(h g) simplified",
    _M([
        [-thetadot * sp.sin(theta - beta), -thetadot * sp.cos(theta - beta), -xdot * _cb - ydot * _sb],
        [thetadot * sp.cos(theta - beta), -thetadot * sp.sin(theta - beta), xdot * _sb + ydot * _cb],
        [0, 0, 1],
    ]),
    _hg_matrix_velocity,
    error_kind="sign error; wrong entry",
    explanation=(
        "The angles add: the rotation block is θ̇ times the derivative of R(θ+β), so θ − β "
        "must be θ + β; entry (1,3) must be ẋ cos β − ẏ sin β; and the derivative of the "
        "constant last row (0, 0, 1) is 0, not 1."
    ),
    inconsistent_with=("(57)", "(13)"),
    lhs_latex=r"(\dot{hg})",
)
_add(
    "(60)", "2.9", "x-component of the velocity of h g",
    -xdot * _cb - ydot * _sb,
    lambda: _hg_coordinate_velocity()[0],
    typographic_fixes=(r"$\cos\theta\beta$ read as $\cos\beta$",),
    error_kind="sign error",
    explanation=(
        "d/dt (x cos β − y sin β + u) = ẋ cos β − ẏ sin β: the sign of ẋ cos β is wrong "
        "(carried over from (58)); the paper's own matrix form (63) has it right."
    ),
    inconsistent_with=("(63)",),
    lhs_latex=r"(\dot{hg})_{\dot{x}}",
)
_add(
    "(61)", "2.9", "y-component of the velocity of h g",
    xdot * _sb + ydot * _cb,
    lambda: _hg_coordinate_velocity()[1],
    typographic_fixes=(r"$\sin\theta\beta$ read as $\sin\beta$",),
    lhs_latex=r"(\dot{hg})_{\dot{y}}",
)
_add(
    "(62)", "2.9", "θ-component of the velocity of h g",
    sp.Integer(1),
    lambda: _hg_coordinate_velocity()[2],
    error_kind="wrong entry",
    explanation=(
        "The angle of h g is θ + β, whose rate is θ̇; the printed 1 is the (3,3) entry of the "
        "Jacobian T_gL_h, not a velocity."
    ),
    inconsistent_with=("(63)",),
    lhs_latex=r"(\dot{hg})_{\dot{\theta}}",
)
_add(
    "(63)", "2.9", "the velocity of h g as T_gL_h ġ in matrix form",
    _mul(_M([[_cb, -_sb, 0], [_sb, _cb, 0], [0, 0, 1]]), _col(xdot, ydot, thetadot)),
    _hg_coordinate_velocity,
    lhs_latex=r"\begin{bmatrix} (\dot{hg})_{\dot x} \\ (\dot{hg})_{\dot y} \\ (\dot{hg})_{\dot\theta} \end{bmatrix}",
)
_add(
    "(64)", "2.9", "the claim (h g)˙ = T_gL_h ġ",
    sp.Eq(_sym(r"(\dot{hg})", 3, 1), sp.MatMul(_sym(r"T_g L_h"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\frac{d}{dt}\,(x, y, \theta)(h g)", _hg_coordinate_velocity(),
                   r"T_g L_h\, \dot g", _TgLh() * _g_dot_vector())],
    kind="claim",
)
_add(
    "(65)", "2.9", "the claim ξᵇ = T_gL_g⁻¹ ġ (body velocity)",
    sp.Eq(_sym(r"\xi", 3, 1), sp.MatMul(_sym(r"T_g L_{g^{-1}}"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\xi^b = (g^{-1}\dot g)^\vee", symbolic.body_velocity(_POSE, _RATES),
                   r"T_g L_{g^{-1}}\, \dot g", _TgLginv() * _g_dot_vector())],
    kind="claim",
    typographic_fixes=(r"$T_g L_{g-1}$ read as $T_g L_{g^{-1}}$",),
)
_add(
    "(66)", "2.9", "the claim (T_gL_g⁻¹)⁻¹ = T_eL_g",
    sp.Eq(sp.Inverse(_sym(r"T_g L_{g^{-1}}")), _sym(r"T_e L_g"), evaluate=False),
    lambda: [Claim(r"(T_g L_{g^{-1}})^{-1}", _simp(_TgLginv().inv()), r"T_e L_g", _TeLg())],
    kind="claim",
)
_add(
    "(70)", "2.9", "the claim (g h)˙ = ġ [g⁻¹(g h)] for matrices",
    sp.Eq(_sym(r"(\dot{gh})"), sp.MatMul(_sym(r"\dot{g}"), _sym(r"g^{-1}(g h)")), evaluate=False),
    lambda: [Claim(r"\frac{d}{dt}(g h)", _gh_matrix_velocity(),
                   r"\dot g\, [g^{-1}(g h)]", _simp(_g_dot_matrix() * _simp(_g_inv() * _gh())))],
    kind="claim",
)
_add(
    "(70′)", "2.9", "ġ [g⁻¹(g h)] multiplied out (the unnumbered display after (70))",
    _M([
        [-thetadot * _s * _cb - thetadot * _c * _sb,
         thetadot * _s * _sb - thetadot * _c * _cb,
         -u * thetadot * _s - v * thetadot * _c + xdot],
        [thetadot * _c * _cb - thetadot * _s * _sb,
         -thetadot * _c * _sb - thetadot * _s * _cb,
         u * thetadot * _c - v * thetadot * _s + ydot],
        [0, 0, 1],
    ]),
    _gh_matrix_velocity,
    error_kind="wrong entry",
    explanation=(
        "The last row of ġ h is (0, 0, 0)·h = 0: the printed (3,3) entry 1 is wrong; the "
        "other entries are right."
    ),
    inconsistent_with=("(70)",),
    lhs_latex=r"\dot g \left[g^{-1}(g h)\right]",
)
_add(
    "(73)", "2.9", "d/dt(g h) simplified",
    _M([
        [-thetadot * sp.sin(theta + beta), -thetadot * sp.cos(theta + beta),
         xdot - (u * _s + v * _c) * thetadot],
        [thetadot * sp.cos(theta + beta), -thetadot * sp.sin(theta + beta),
         ydot + (u * _c - v * _s) * thetadot],
        [0, 0, 1],
    ]),
    _gh_matrix_velocity,
    error_kind="wrong entry",
    explanation="The derivative of the constant last row (0, 0, 1) of g h is 0, not 1.",
    inconsistent_with=("(70)",),
    lhs_latex=r"(\dot{gh})",
)
_add(
    "(74)", "2.9", "x-component of the velocity of g h",
    xdot - (u * _s + v * _c) * thetadot,
    lambda: _gh_coordinate_velocity()[0],
    lhs_latex=r"(\dot{gh})_{\dot{x}}",
)
_add(
    "(75)", "2.9", "y-component of the velocity of g h",
    ydot + (u * _c - v * _s) * thetadot,
    lambda: _gh_coordinate_velocity()[1],
    typographic_fixes=(r"label $(g\dot{h})_{\dot y}$ read as $(\dot{gh})_{\dot y}$",),
    lhs_latex=r"(\dot{gh})_{\dot{y}}",
)
_add(
    "(76)", "2.9", "θ-component of the velocity of g h",
    sp.Integer(1),
    lambda: _gh_coordinate_velocity()[2],
    typographic_fixes=(r"label $(g\dot{h})_{\dot\theta}$ read as $(\dot{gh})_{\dot\theta}$",),
    error_kind="wrong entry",
    explanation=(
        "The angle of g h is θ + β, whose rate is θ̇; the printed 1 is the (3,3) entry of "
        "T_gR_h, not a velocity."
    ),
    inconsistent_with=("(82)",),
    lhs_latex=r"(\dot{gh})_{\dot{\theta}}",
)
_M77 = _M([
    [1, 0, xdot - (u * _s - v * _c) * thetadot],
    [0, 1, ydot - (u * _c - v * _s) * thetadot],
    [0, 0, 1],
])
_add(
    "(77)", "2.9", "the velocity of g h in matrix form",
    _mul(_M77, _col(xdot, ydot, thetadot)),
    _gh_coordinate_velocity,
    error_kind="wrong entry; sign error",
    explanation=(
        "The third column must hold the coefficients −(u sin θ + v cos θ) and "
        "u cos θ − v sin θ of θ̇, not the velocity components themselves (which makes the "
        "product quadratic in the rates); each entry also has a wrong sign (− v cos θ inside "
        "the first, −(u cos θ − v sin θ) in the second)."
    ),
    inconsistent_with=("(82)",),
    lhs_latex=r"\begin{bmatrix} (\dot{gh})_{\dot x} \\ (\dot{gh})_{\dot y} \\ (\dot{gh})_{\dot\theta} \end{bmatrix}",
)
_add(
    "(78)", "2.9", "the right-lifted action T_gR_h",
    _M([
        [1, 0, xdot - (u * _s + v * _c) * thetadot],
        [0, 1, ydot + (u * _c - v * _s) * thetadot],
        [0, 0, 1],
    ]),
    _TgRh,
    error_kind="wrong entry",
    explanation=(
        "The third column of the Jacobian d(g h)/dg is (−(u sin θ + v cos θ), "
        "u cos θ − v sin θ): the printed entries are the velocity components (74)-(75)."
    ),
    inconsistent_with=("(84)",),
    lhs_latex=r"T_g R_h",
)
_add(
    "(79)", "2.9", "the claim (g h)˙ = T_gR_h ġ",
    sp.Eq(_sym(r"(\dot{gh})", 3, 1), sp.MatMul(_sym(r"T_g R_h"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\frac{d}{dt}\,(x, y, \theta)(g h)", _gh_coordinate_velocity(),
                   r"T_g R_h\, \dot g", _TgRh() * _g_dot_vector())],
    kind="claim",
)
_add(
    "(80)", "2.9", "the claim ξˢ = T_gR_g⁻¹ ġ (spatial velocity; also eq. (85))",
    sp.Eq(_sym(r"\xi^s", 3, 1), sp.MatMul(_sym(r"T_g R_{g^{-1}}"), _sym(r"\dot{g}", 3, 1)), evaluate=False),
    lambda: [Claim(r"\xi^s = (\dot g g^{-1})^\vee", symbolic.spatial_velocity(_POSE, _RATES),
                   r"T_g R_{g^{-1}}\, \dot g", _TgRginv() * _g_dot_vector())],
    kind="claim",
    typographic_fixes=(r"$\tilde{\mathcal{S}}^S$ read as $\xi^s$",),
)
_add(
    "(81)", "2.9", "the claim (T_gR_g⁻¹)⁻¹ = T_eR_g (also eq. (86))",
    sp.Eq(sp.Inverse(_sym(r"T_g R_{g^{-1}}")), _sym(r"T_e R_g"), evaluate=False),
    lambda: [Claim(r"(T_g R_{g^{-1}})^{-1}", _simp(_TgRginv().inv()), r"T_e R_g", _TeRg())],
    kind="claim",
)

# ----------------------------------------------------------------------------- Section 2.10
_TGRH_PRINTED = _M([[1, 0, -(u * _s + v * _c)], [0, 1, u * _c - v * _s], [0, 0, 1]])
_add(
    "(82)", "2.10", "the velocity of g h by standard kinematics",
    _mul(_TGRH_PRINTED, _col(xdot, ydot, thetadot)),
    _gh_coordinate_velocity,
    lhs_latex=r"(\dot{gh})",
)
_add(
    "(83)", "2.10", "T_gR_h as the Jacobian of the printed coordinates of g h",
    sp.ImmutableMatrix([
        [sp.Derivative(f, q) for q in _POSE]
        for f in (x + u * _c - v * _s, y + u * _s + v * _c, theta + beta)
    ]),
    _TgRh,
    lhs_latex=r"T_g R_h = \frac{\partial (g h)}{\partial g}",
)
_add(
    "(84)", "2.10", "the right-lifted action T_gR_h",
    _TGRH_PRINTED,
    _TgRh,
    lhs_latex=r"T_g R_h",
)
_add(
    "(87)", "2.10", "the claim Ad_g = (T_gR_g⁻¹)(T_eL_g)",
    sp.Eq(_sym(r"\mathrm{Ad}_g"), sp.MatMul(_sym(r"T_g R_{g^{-1}}"), _sym(r"T_e L_g")), evaluate=False),
    lambda: [Claim(r"\mathrm{Ad}_g\ (\widehat{\mathrm{Ad}_g \xi} = g \hat\xi g^{-1})", _Ad(),
                   r"(T_g R_{g^{-1}})(T_e L_g)", _simp(_TgRginv() * _TeLg()))],
    kind="claim",
)
_add(
    "(88)", "2.10", "the claim Ad_g⁻¹ = (T_gL_g⁻¹)(T_eR_g)",
    sp.Eq(sp.Inverse(_sym(r"\mathrm{Ad}_g")), sp.MatMul(_sym(r"T_g L_{g^{-1}}"), _sym(r"T_e R_g")), evaluate=False),
    lambda: [Claim(r"\mathrm{Ad}_g^{-1} = \mathrm{Ad}_{g^{-1}}", _Ad_inv(),
                   r"(T_g L_{g^{-1}})(T_e R_g)", _simp(_TgLginv() * _TeRg()))],
    kind="claim",
)
_FIX_Z91 = r"garbled symbols $z_2^b$, $z_3^s$ read as $\xi_2^b$, $\xi_3^s$"
_FIX_Z93 = r"garbled symbols $\tilde\zeta_2^s$, $z_2^b$ read as $\xi_2^s$, $\xi_2^b$"
_add(
    "(91)", "2.10", "the body velocity from the spatial velocity, ξᵇ = g⁻¹ ξˢ g",
    _mul(
        _M([[_c, _s, x * _c - y * _s], [-_s, _c, x * _s + _c], [0, 0, 1]]),
        _col(*xi_s),
    ),
    lambda: symbolic.vee(_conj_body_from_spatial()),
    typographic_fixes=(_FIX_Z91,),
    error_kind="wrong entry",
    explanation=(
        "The third column of Ad_g^{-1} is (x sin θ − y cos θ, x cos θ + y sin θ): sin and "
        "cos are interchanged in entry (1,3), and entry (2,3) lost its y and has sin/cos "
        "swapped; Appendix C (A12) and eq. (98) have it right."
    ),
    inconsistent_with=("(A12)", "(98)"),
    lhs_latex=r"\begin{bmatrix} \xi_1^b \\ \xi_2^b \\ \xi_3^b \end{bmatrix}",
)
_add(
    "(93)", "2.10", "the spatial velocity from the body velocity, ξˢ = g ξᵇ g⁻¹",
    _mul(_M([[_c, -_s, y], [_s, _c, -x], [0, 0, 1]]), _col(*xi_b)),
    lambda: symbolic.vee(_conj_spatial_from_body()),
    typographic_fixes=(_FIX_Z93,),
    lhs_latex=r"\begin{bmatrix} \xi_1^s \\ \xi_2^s \\ \xi_3^s \end{bmatrix}",
)
_AD_PRINTED = _M([[_c, -_s, y], [_s, _c, -x], [0, 0, 1]])
_add(
    "(94)", "2.10", "the adjoint matrix Ad_g",
    _AD_PRINTED,
    _Ad,
    lhs_latex=r"\mathrm{Ad}_g",
)
_SHEAR_95 = _M([[1, 0, y], [0, 1, -x], [0, 0, 1]])
_ROT_95 = _M([[_c, -_s, 0], [_s, _c, 0], [0, 0, 1]])
_XI_COL = _col(xi_x, xi_y, xi_theta)
_add(
    "(95)", "2.10", "ξˢ = Ad_g ξ as the product of the two printed factors",
    _mul(_SHEAR_95, _ROT_95, _XI_COL),
    lambda: symbolic.vee(_simp(_g() * symbolic.hat((xi_x, xi_y, xi_theta)) * _g_inv())),
    lhs_latex=r"\xi^s",
)
_add(
    "(95) factors", "2.10", "the factors of (95) are T_gR_g⁻¹ and T_eL_g (eq. (87))",
    sp.ImmutableMatrix.hstack(_SHEAR_95, _ROT_95),
    lambda: sp.Matrix.hstack(_TgRginv(), _TeLg()),
    blocks=("left factor", "right factor"),
    lhs_latex=r"\begin{bmatrix} T_g R_{g^{-1}} & T_e L_g \end{bmatrix}",
)
_add(
    "(95) braces", "2.10", "the labels printed on the braces of (95)",
    sp.Eq(_sym(r"T_e L_g"), sp.MatMul(sp.ImmutableMatrix(_SHEAR_95), sp.ImmutableMatrix(_ROT_95)), evaluate=False),
    lambda: [
        Claim(r"\overbrace{\textstyle\cdots}^{T_e L_g}\ \text{(both matrices)}", _simp(_SHEAR_95 * _ROT_95),
              r"T_e L_g", _TeLg()),
        Claim(r"\underbrace{\textstyle\cdots}_{\dot g}\ \text{(the rotation matrix)}", sp.Matrix(_ROT_95),
              r"\dot g = T_e L_g\, \xi", _TeLg() * sp.Matrix(_XI_COL)),
        Claim(r"\underbrace{\textstyle\cdots}_{T_g R_{g^{-1}}}\ \text{(the vector } \xi)", sp.Matrix(_XI_COL),
              r"T_g R_{g^{-1}}", _TgRginv()),
    ],
    kind="claim",
    printed_latex=(
        r"\xi^s = \overbrace{" + latex(_SHEAR_95) + r"\underbrace{" + latex(_ROT_95)
        + r"}_{\dot g}\underbrace{" + latex(_XI_COL) + r"}_{T_g R_{g^{-1}}}}^{T_e L_g}"
    ),
    typographic_fixes=(r"brace label $\mathcal{F}_g R_g-1$ read as $T_g R_{g^{-1}}$",),
    error_kind="wrong label",
    explanation=(
        "The labels are shifted: the shear [[1,0,y],[0,1,−x],[0,0,1]] is T_gR_{g^{-1}}, the "
        "rotation is T_eL_g, their product is Ad_g, and T_eL_g ξ (not the matrix) is ġ."
    ),
    inconsistent_with=("(95) factors", "(87)"),
)
_ROT_T_97 = _M([[_c, _s, 0], [-_s, _c, 0], [0, 0, 1]])
_SHEAR_97 = _M([[1, 0, -y], [0, 1, x], [0, 0, 1]])
_add(
    "(97)", "2.10", "ξ = Ad_g⁻¹ ξˢ as the product of the two printed factors",
    _mul(_ROT_T_97, _SHEAR_97, _col(*xi_s)),
    lambda: symbolic.vee(_conj_body_from_spatial()),
    typographic_fixes=(
        r"garbled brace labels ($T_g L_g-1$, $T_e R_g$, $\dot g$) read as $T_g L_{g^{-1}}$ "
        r"over the first factor and $T_e R_g$ under the second",
        r"$\tilde\zeta^S_x, \tilde\zeta^s_y, \tilde\zeta^s_\theta$ read as $\xi^s_1, \xi^s_2, \xi^s_3$",
    ),
    lhs_latex=r"\xi",
)
_add(
    "(97) factors", "2.10", "the factors of (97) are T_gL_g⁻¹ and T_eR_g (eq. (88))",
    sp.ImmutableMatrix.hstack(_ROT_T_97, _SHEAR_97),
    lambda: sp.Matrix.hstack(_TgLginv(), _TeRg()),
    blocks=("left factor", "right factor"),
    lhs_latex=r"\begin{bmatrix} T_g L_{g^{-1}} & T_e R_g \end{bmatrix}",
)
_add(
    "(98)", "2.10", "the inverse adjoint matrix Ad_g⁻¹",
    _M([[_c, _s, x * _s - y * _c], [-_s, _c, x * _c + y * _s], [0, 0, 1]]),
    _Ad_inv,
    typographic_fixes=(
        r"$x\sin\theta\theta$ read as $x\sin\theta$",
        r"$\tau_\theta^s$ read as $\xi_\theta^s$",
    ),
    lhs_latex=r"\mathrm{Ad}_g^{-1}",
)

# ----------------------------------------------------------------------------- Appendix A
_E_X = _M([[0, 0, 1], [0, 0, 0], [0, 0, 0]])
_E_Y = _M([[0, 0, 0], [0, 0, 1], [0, 0, 0]])
_E_TH = _M([[0, -1, 0], [1, 0, 0], [0, 0, 0]])
_add(
    "(A2)", "A", "the first-order Taylor terms of g_δ at the identity",
    sp.MatAdd(
        sp.ImmutableMatrix(sp.eye(3)),
        sp.MatMul(delta_x, _E_X, evaluate=False),
        sp.MatMul(delta_y, _E_Y, evaluate=False),
        sp.MatMul(delta_theta, _E_TH, evaluate=False),
        evaluate=False,
    ),
    lambda: sp.eye(3) + _first_order_rates_at_identity((delta_x, delta_y, delta_theta)),
    lhs_latex=r"g_\delta",
)
_add(
    "(A6)", "A", "the Lie algebra element ξ (the matrix of a twist)",
    _M([[0, -xi_theta, xi_x], [xi_theta, 0, xi_y], [0, 0, 0]]),
    lambda: _first_order_rates_at_identity((xi_x, xi_y, xi_theta)),
    lhs_latex=r"\xi",
)

# ----------------------------------------------------------------------------- Appendix B
_add(
    "(A7) powers", "B", "the rotation blocks of the powers ξ̂ᵏ, k = 1…6, in the series (A7)",
    sp.ImmutableMatrix.hstack(
        _M([[0, -xi_theta], [xi_theta, 0]]),
        _M([[-xi_theta**2, 0], [0, -xi_theta**2]]),
        _M([[0, xi_theta**3], [-xi_theta**3, 0]]),
        _M([[xi_theta**4, 0], [0, xi_theta**4]]),
        _M([[0, -xi_theta**5], [xi_theta**5, 0]]),
        _M([[-xi_theta**6, 0], [0, -xi_theta**6]]),
    ),
    lambda: sp.Matrix.hstack(*[(symbolic.hat((xi_x, xi_y, xi_theta)) ** k)[:2, :2] for k in range(1, 7)]),
    blocks=tuple(f"k = {k}" for k in range(1, 7)),
    typographic_fixes=(
        r"the translation columns of the terms $k \ge 2$ of (A7) are garbled beyond reading "
        r"(entries of $\hat\xi^{k-1}$ and $(\xi_x, \xi_y)$ interleaved) and are not transcribed",
        r"$\exp\theta(t\hat{\tilde\zeta})$ read as $\exp(t\hat\xi)$",
    ),
    lhs_latex=r"\left[(\hat\xi^k)_{1:2,1:2}\right]_{k=1}^{6}",
)
_add(
    "(A7) powers of t", "B", "the factor of ξ̂ᵏ/k! in each term of the series (A7)",
    _M([[1, t, t, t, t, t, t]]),
    lambda: sp.Matrix([[c * sp.factorial(k) for k, c in enumerate(_exp_series_coefficients(6))]]),
    error_kind="wrong exponent",
    explanation=(
        "The k-th term of exp(ξ̂ t) is ξ̂^k t^k/k!: every term of (A7) is multiplied by t "
        "instead of t^k (eq. (44) prints t^k correctly)."
    ),
    inconsistent_with=("(44)",),
    lhs_latex=r"\left[k!\, c_k\right]_{k=0}^{6}",
)
_add(
    "(A8)", "B", "g(t) = exp(t ξ̂) in closed form",
    _M([
        [sp.cos(xi_theta * t), sp.sin(xi_theta * t),
         (sp.cos(xi_theta * t) - 1) * xi_y / xi_theta + xi_x / xi_theta * sp.sin(xi_theta * t)],
        [sp.sin(xi_theta * t), sp.cos(xi_theta * t),
         sp.sin(xi_theta * t) * xi_y / xi_theta + xi_x / xi_theta * (1 - sp.cos(xi_theta * t))],
        [0, 0, 0],
    ]),
    _exp_t,
    typographic_fixes=(r"$\frac{\xi_x/\xi}{\xi_\theta}$ read as $\frac{\xi_x}{\xi_\theta}$",),
    error_kind="sign error; wrong entry",
    explanation=(
        "The rotation block must be R(ξ_θ t), with −sin ξ_θ t in entry (1,2); and the last "
        "row of a homogeneous matrix is (0, 0, 1), not (0, 0, 0). The translation column "
        "(eqs. (45)-(46)) is right."
    ),
    inconsistent_with=("(45)", "(46)", "(10)"),
    lhs_latex="g(t)",
)

# ----------------------------------------------------------------------------- Appendix C
_G_PRINTED_C = _M([[_c, -_s, x], [-_s, _c, y], [0, 0, 1]])  # (2,1) printed as -sin
_G_INV_PRINTED_C = _M([[_c, _s, -x * _c - y * _s], [-_s, _c, x * _s - _c], [0, 0, 1]])
_XIS_HAT_PRINTED = _M([[0, -xi_s[2], xi_s[0]], [xi_s[2], 0, xi_s[1]], [0, 0, 0]])
_XIB_HAT_PRINTED = _M([[0, -xi_b[2], xi_b[0]], [xi_b[2], 0, xi_b[1]], [0, 0, 0]])
_FIX_ZC = r"garbled $z_3^s$ and $\tilde\xi$ read as $\xi_3^s$ and $\xi$"
_FIX_TT = r"$x\sin\theta\theta$ read as $x\sin\theta$"

_add(
    "(A9)", "C", "the three factors of ξᵇ = g⁻¹ ξ̂ˢ g, side by side",
    sp.ImmutableMatrix.hstack(_G_INV_PRINTED_C, _XIS_HAT_PRINTED, _G_PRINTED_C),
    lambda: sp.Matrix.hstack(_g_inv(), symbolic.hat(xi_s), _g()),
    blocks=("g⁻¹", "ξ̂ˢ", "g"),
    typographic_fixes=(_FIX_ZC,),
    error_kind="sign error; missing term",
    explanation=(
        "In g (third factor) entry (2,1) must be +sin θ (the next line (A10) multiplies with "
        "the correct g); in g^{-1} entry (2,3) must be x sin θ − y cos θ: the y is missing."
    ),
    inconsistent_with=("(11)", "(20)"),
    lhs_latex=r"\begin{bmatrix} g^{-1} & \hat\xi^s & g \end{bmatrix}",
)
_add(
    "(A10)", "C", "g⁻¹ and the product ξ̂ˢ g, side by side",
    sp.ImmutableMatrix.hstack(
        _G_INV_PRINTED_C,
        _M([
            [-xi_s[2] * _s, -xi_s[2] * _c, -xi_s[2] * y + xi_s[0]],
            [xi_s[2] * _c, -xi_s[2] * _s, xi_s[2] * x + xi_s[1]],
            [0, 0, 0],
        ]),
    ),
    lambda: sp.Matrix.hstack(_g_inv(), _simp(symbolic.hat(xi_s) * _g())),
    blocks=("g⁻¹", "ξ̂ˢ g"),
    typographic_fixes=(_FIX_TT, _FIX_ZC, r"$\xi^s$ in entry (2,3) read as $\xi_2^s$"),
    error_kind="missing term",
    explanation=(
        "Entry (2,3) of g^{-1} must be x sin θ − y cos θ (the y is missing, as in (A9)); the "
        "product ξ̂^s g is right."
    ),
    inconsistent_with=("(20)",),
    lhs_latex=r"\begin{bmatrix} g^{-1} & \hat\xi^s g \end{bmatrix}",
)
_add(
    "(A11)", "C", "the entries A_ij of g⁻¹ ξ̂ˢ g",
    _M([
        [-xi_s[2] * _c * _s + xi_s[2] * _s * _c,
         -xi_s[2] * _c**2 - xi_s[2] * _s**2,
         xi_s[0] * _c + xi_s[1] * _s + xi_s[2] * (-y * _c + x * _s)],
        [xi_s[2] * _s**2 + xi_s[2] * _c**2,
         xi_s[2] * _s * _c - xi_s[2] * _c * _s,
         -xi_s[0] * _s + xi_s[1] * _c + xi_s[2] * (y * _s + x * _c)],
        [0, 0, 0],
    ]),
    _conj_body_from_spatial,
    typographic_fixes=(r"$\tilde\xi_3^s$, $\zeta_3^s$ read as $\xi_3^s$",),
    lhs_latex=r"\left[A_{ij}\right]",
)
_add(
    "(A12)", "C", "ξ̂ᵇ = g⁻¹ ξ̂ˢ g simplified",
    _M([
        [0, -xi_s[2], xi_s[0] * _c + xi_s[1] * _s + xi_s[2] * (x * _s - y * _c)],
        [xi_s[2], 0, -xi_s[0] * _s + xi_s[1] * _c + xi_s[2] * (x * _c + y * _s)],
        [0, 0, 0],
    ]),
    _conj_body_from_spatial,
    lhs_latex=r"\hat\xi^b",
)
_add(
    "(A13)", "C", "the three factors of ξˢ = g ξ̂ᵇ g⁻¹, side by side",
    sp.ImmutableMatrix.hstack(_G_PRINTED_C, _XIB_HAT_PRINTED, _G_INV_PRINTED_C),
    lambda: sp.Matrix.hstack(_g(), symbolic.hat(xi_b), _g_inv()),
    blocks=("g", "ξ̂ᵇ", "g⁻¹"),
    typographic_fixes=(_FIX_TT, r"$\tilde\xi^b_i$ read as $\xi^b_i$"),
    error_kind="sign error; missing term",
    explanation=(
        "As in (A9): entry (2,1) of g must be +sin θ and entry (2,3) of g^{-1} must be "
        "x sin θ − y cos θ (the y is missing)."
    ),
    inconsistent_with=("(11)", "(20)"),
    lhs_latex=r"\begin{bmatrix} g & \hat\xi^b & g^{-1} \end{bmatrix}",
)
_add(
    "(A14)", "C", "g and the product ξ̂ᵇ g⁻¹, side by side",
    sp.ImmutableMatrix.hstack(
        _G_PRINTED_C,
        _M([
            [-xi_b[2] * _s, -xi_b[2] * _c, -xi_b[2] * (x * _s - y * _c) + xi_b[0]],
            [xi_b[2] * _c, -xi_b[2] * _s, xi_b[2] * (-x * _c - y * _s) + xi_b[1]],
            [0, 0, 0],
        ]),
    ),
    lambda: sp.Matrix.hstack(_g(), _simp(symbolic.hat(xi_b) * _g_inv())),
    blocks=("g", "ξ̂ᵇ g⁻¹"),
    error_kind="sign error",
    explanation=(
        "Entry (2,1) of g must be +sin θ; in ξ̂^b g^{-1} entries (1,1) and (2,2) must be "
        "+ξ_3^b sin θ: they were computed with R(θ) in place of R(θ)^T = R(−θ)."
    ),
    inconsistent_with=("(11)",),
    lhs_latex=r"\begin{bmatrix} g & \hat\xi^b g^{-1} \end{bmatrix}",
)
_add(
    "(A15)", "C", "the entries B_ij of g ξ̂ᵇ g⁻¹",
    _M([
        [xi_b[2] * _c * _s - xi_b[2] * _s * _c,
         -xi_b[2] * _c**2 - xi_b[2] * _s**2,
         -xi_b[2] * (x * _s * _c - y * _c**2) + xi_b[0] * _c
         + xi_b[2] * (x * _c * _s + y * _s**2) - xi_b[1] * _s],
        [xi_b[2] * _s**2 + xi_b[2] * _c**2,
         -xi_b[2] * _s * _c + xi_b[2] * _c * _s,
         -xi_b[2] * (x * _s**2 - y * _s * _c) + xi_b[0] * _s
         + xi_b[2] * (-x * _c**2 + y * _c * _s) - xi_b[1] * _c],
        [0, 0, 0],
    ]),
    _conj_spatial_from_body,
    typographic_fixes=(r"$\mathrm{y}\theta\sin^2\theta$, $\mathrm{y}\theta\cos\theta\sin\theta$ read as "
                       r"$y\sin^2\theta$, $y\cos\theta\sin\theta$",),
    error_kind="sign error",
    explanation=(
        "B_23 must be ξ_1^b sin θ + ξ_2^b cos θ − x ξ_3^b: the printed −ξ_2^b cos θ has the "
        "wrong sign and the two ξ_3^b y sin θ cos θ terms add instead of cancelling."
    ),
    inconsistent_with=("(94)", "(93)"),
    lhs_latex=r"\left[B_{ij}\right]",
)
_add(
    "(A16)", "C", "ξ̂ˢ = g ξ̂ᵇ g⁻¹ simplified",
    _M([
        [0, -xi_b[2], xi_b[0] * _c - xi_b[1] * _c + y * xi_b[2]],
        [xi_b[2], 0, xi_b[0] * _s + xi_b[1] * _c - x * xi_b[2]],
        [0, 0, 0],
    ]),
    _conj_spatial_from_body,
    error_kind="wrong entry",
    explanation=(
        "Entry (1,3) must be ξ_1^b cos θ − ξ_2^b sin θ + y ξ_3^b: cos θ is printed where "
        "sin θ belongs; entry (2,3) is right (and disagrees with the printed B_23)."
    ),
    inconsistent_with=("(94)", "(93)"),
    lhs_latex=r"\hat\xi^s",
)
