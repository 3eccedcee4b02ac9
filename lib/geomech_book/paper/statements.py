r"""Sentences of the paper that the chapters discuss: its wording (Sections 2-2.6), the
force-free claim and the "straight-line geodetics" of Section 2.8, and the reading rules of
Section 3.3.

Two kinds of record live here:

* ``"claim"`` records, where the sentence states something a computation can test: a
  force-free body has constant velocities (Section 2.8), the one-parameter subgroup is a
  straight line (Section 2.8), parallel arrows of the turning field do not turn the snake
  (Section 3.3). Both sides are derived with sympy and compared by :mod:`geomech_book.errata`.
* ``"reading"`` records, for wording that no computation can check (``"the dimension is
  similar to the number of degrees of freedom"``). Their verdict is decided by reading the
  sentence against the standard definitions, and the record says so in ``reading``.
  Standard informal identities (the tangent bundle written as a union of tangent spaces) are
  recorded as correct, with the reading that makes them so.

Each record keeps the sentence as printed in ``as_printed``.

Example:
    >>> from geomech_book import errata
    >>> errata.check("(S2.8) force-free").matches
    False
    >>> errata.check("(S2.8) force-free").method      # a point where the two sides differ
    'numeric'
    >>> errata.check("(S2.1) rational numbers").method
    'reading'
"""

from __future__ import annotations

import sympy as sp

from geomech import symbolic
from geomech_book import paper
from geomech_book.paper import Claim, PrintedEquation, derivations, transcribe

__all__ = ["NUMBERS"]

_NUMBERS: list = []


def _add(number, section, description, **kw) -> PrintedEquation:
    """:func:`~geomech_book.paper.transcribe.add` for a statement: a reading unless ``kind`` says otherwise."""
    _NUMBERS.append(number)
    kw.setdefault("kind", "reading")
    return transcribe.add(number, section, description, kw.pop("printed", None), kw.pop("derived", None), **kw)


def _quote(text: str) -> str:
    """A sentence as printed, as LaTeX: the words in ``\\text``, the ``$...$`` parts as math."""
    parts = ("``" + text + "''").split("$")
    return "".join(p if i % 2 else r"\text{" + p + "}" for i, p in enumerate(parts) if p)


_BY_DEFINITION = "by reading the sentence against the standard definition ({})"

# ----------------------------------------------------------------------------- Section 2
_add(
    "(S2) unique", "2", "the configuration variables 'uniquely specify' the configuration",
    as_printed=_quote("a set of variables $q_1, \\ldots, q_n$ that uniquely specify the position of any point"),
    error_kind="loose wording",
    explanation=("The variables determine the configuration, but not conversely: the joint angles θ and "
                 "θ + 2π give the same arm, so coordinates are unique only on a chart (a window of width 2π)."),
    reading=_BY_DEFINITION.format("coordinates on a chart; the chapter shows θ and θ + 2π give one arm"),
)
_add(
    "(S2) dimension", "2", "the dimension of Q 'is similar to' the number of degrees of freedom",
    as_printed=_quote("Its dimension is similar to the number of degrees of freedom of the mechanical system."),
    error_kind="loose wording",
    explanation="The number of degrees of freedom is the dimension of Q: the two are equal, not similar.",
    reading=_BY_DEFINITION.format("degrees of freedom = dim Q"),
)

# ----------------------------------------------------------------------------- Section 2.1
_add(
    "(S2.1) differentiation", "2.1", "a manifold as a space on which 'it is possible to perform differentiation'",
    as_printed=_quote("it is a continuous space that is locally Cartesian, and it is possible to perform "
                      "differentiation on it"),
    error_kind="loose wording",
    explanation=("Differentiation needs smoothly compatible charts; eqs. (1)-(3) ask only for continuous "
                 "bijections onto open sets (a topological manifold), and the Hausdorff and second-countability "
                 "conditions are missing."),
    reading=_BY_DEFINITION.format("smooth manifold: an atlas with smooth transition maps"),
)
_add(
    "(S2.1) rational numbers", "2.1", "'a manifold is therefore not a set of rational numbers'",
    as_printed=_quote("A manifold is therefore not a set of rational numbers."),
    error_kind="loose wording",
    explanation=("Presumably meant: the rational numbers ℚ are not a manifold (no open subset of ℚ is "
                 "homeomorphic to an interval). As printed the sentence does not follow from the one before."),
    reading=_BY_DEFINITION.format("ℚ is totally disconnected, so no chart maps onto an open interval"),
)

# ----------------------------------------------------------------------------- Section 2.2
_add(
    "(S2.2) circle", "2.2", "the circle S¹ as 'a spherical surface with one dimension'",
    as_printed=_quote("The set is represented by a spherical surface with one dimension."),
    error_kind="loose wording",
    explanation="S¹ is the unit circle {x² + y² = 1}, the 1-sphere: a curve, not a surface.",
    reading=_BY_DEFINITION.format("the n-sphere Sⁿ ⊂ ℝⁿ⁺¹ has dimension n"),
)

# ----------------------------------------------------------------------------- Sections 2.5-2.6
_add(
    "(S2.5) magnitude", "2.5", "a tangent vector has 'a magnitude corresponding to the magnitude of the change'",
    as_printed=_quote("a magnitude corresponding to the magnitude of the change $\\gamma(t)$ at time $t$"),
    error_kind="loose wording",
    explanation=("A length needs a metric, which a manifold does not carry: two embeddings give two lengths "
                 "for the same tangent vector."),
    reading=_BY_DEFINITION.format("a tangent vector is a velocity of curves; its length needs a metric"),
)
_add(
    "(S2.6) configuration space", "2.6", "the tangent bundle as 'a new configuration space'",
    as_printed=_quote("The set of all such n-dimensional tangent spaces is a new configuration space, i.e., a "
                      "new manifold"),
    error_kind="loose wording",
    explanation=("TQ is a manifold of dimension 2n, the state (velocity phase) space; the configuration space "
                 "is still Q."),
    reading=_BY_DEFINITION.format("a configuration fixes positions only; (q, q̇) is a state"),
)
_add(
    "(S2.6) union", "2.6", "the tangent bundle as the union of the tangent spaces, with π(W) = P",
    as_printed=(r"\mathcal{T} \mathcal{Q} \equiv \bigcup_{P \in \mathcal{Q}} \mathcal{T}_{P} \mathcal{Q}"
                r"\quad \text{and} \quad \pi(W) = P"),
    reading=("a standard informal identity, not counted as an error: read, as textbooks do, as the disjoint "
             "union {(P, v) : v ∈ T_P Q}, whose points remember their base point, so π(W) = P is well defined"),
)

# ----------------------------------------------------------------------------- Section 2.8
_t = paper.t
_v, _w = sp.symbols("v omega", real=True, nonzero=True)


def _claims_force_free():
    """A force-free body: centre at (v t, 0), spinning at the constant rate omega."""
    g = sp.Matrix([[sp.cos(_w * _t), -sp.sin(_w * _t), _v * _t],
                   [sp.sin(_w * _t), sp.cos(_w * _t), 0], [0, 0, 1]])
    g_dot, g_inv = g.diff(_t), symbolic.inverse(g)
    body = (g_inv * g_dot).applyfunc(sp.expand)
    spatial = (g_dot * g_inv).applyfunc(sp.expand)
    return [
        Claim(r"\frac{d}{dt}\hat\xi^b\ (\text{centre at } (v t, 0),\ \text{heading } \omega t)",
              sp.simplify(body.diff(_t)), r"0\ \text{(constant } \xi^b)", sp.zeros(3, 3)),
        Claim(r"\frac{d}{dt}\hat\xi^s", sp.simplify(spatial.diff(_t)), r"0\ \text{(constant } \xi^s)",
              sp.zeros(3, 3)),
    ]


_add(
    "(S2.8) force-free", "2.8", "a body 'not acted upon by any external forces' has constant ξˢ and ξᵇ",
    kind="claim",
    printed=sp.Eq(sp.Symbol(r"\dot\xi^s"), sp.Integer(0), evaluate=False),
    derived=_claims_force_free,
    as_printed=_quote("is not acted upon by any external forces, the spatial $\\xi^{s}$ and local $\\xi^{b}$ "
                      "velocities are constant during the movement"),
    error_kind="false claim",
    explanation=("A force-free body moves its centre of mass on a straight line at constant speed while "
                 "spinning at a constant rate ω: then neither ξᵇ nor ξˢ is constant unless ω = 0 or v = 0. "
                 "A constant velocity is an input (a steady gait), not a consequence of force-freeness."),
)


def _factored(e: sp.Expr) -> sp.Expr:
    """``e`` expanded, with ``sin(a)**2 = 1 - cos(a)**2`` for every sine, and factored (exact)."""
    e = sp.expand(sp.expand_trig(e))
    for sine in e.atoms(sp.sin):
        e = sp.expand(e.subs(sine**2, 1 - sp.cos(sine.args[0])**2))
    return sp.factor(e)


def _claims_geodetics():
    """The curvature of the path t -> (x(t), y(t)) of exp(t xi) (paper eqs. (45)-(46))."""
    g = derivations.exp_t()
    px, py = g[0, 2], g[1, 2]
    vx, vy = px.diff(_t), py.diff(_t)
    ax, ay = vx.diff(_t), vy.diff(_t)
    speed_squared = _factored(vx**2 + vy**2)
    cross = _factored(vx * ay - vy * ax)
    return [Claim(r"\dot x \ddot y - \dot y \ddot x\ \text{on } \exp(t\hat\xi)", cross,
                  r"0\ \text{(a straight line)}", sp.Integer(0)),
            Claim(r"\text{curvature}^2 = \frac{(\dot x \ddot y - \dot y \ddot x)^2}{|\dot p|^6}",
                  sp.factor(cross**2 / speed_squared**3), "0", sp.Integer(0))]


_add(
    "(S2.8) geodetics", "2.8", "the one-parameter subgroup exp(tξ) goes 'uniformly in a straight-line geodetics'",
    kind="claim",
    printed=sp.Eq(sp.Symbol(r"\kappa"), sp.Integer(0), evaluate=False),
    derived=_claims_geodetics,
    as_printed=_quote("for the entire time we go uniformly in a straight-line geodetics"),
    error_kind="false claim",
    explanation=("The path of exp(tξ) has constant curvature ξ_θ/|(ξ_x, ξ_y)|: it is a circle, a straight "
                 "line only if ξ_θ = 0. It is a straight line in the Lie algebra, not in the group."),
)

# ----------------------------------------------------------------------------- Section 3.3
_a1, _a2, _b1, _b2, _s = sp.symbols("a_1 a_2 b_1 b_2 s", real=True)
_RULES = (r"If the arrows of the vector field $\overrightarrow{\mathbb{A}}^{\xi_{x}}$ are in the opposite "
          r"direction of the sense of the generated gait, then the kinematic snake will move in the negative "
          r"direction")


def _claims_rule_parallel():
    """alpha_dot = s A^theta: xi_theta = A^theta . alpha_dot = s |A^theta|^2, not 0."""
    arrow = sp.Matrix([_a1, _a2])
    xi_theta = (arrow.T * (_s * arrow))[0]
    return [Claim(r"\xi_\theta\ \text{for } \dot\alpha = s\,\vec{\mathbb{A}}^{\xi_\theta}", sp.expand(xi_theta),
                  r"0\ \text{(``the snake does not rotate'')}", sp.Integer(0))]


_add(
    "(S3.3) rule 1", "3.3", "reading rule 1: arrows of the x field against the gait mean backward motion",
    as_printed=_quote(_RULES + ", and in the opposite case, the snake will move in the positive direction."),
    reading=("by reading the rule against ξ_x = A^x·α̇ = ‖A^x‖ ‖α̇‖ cos∠(A^x, α̇) (eq. (119), row 1): right, "
             "as a statement about the body's forward velocity at that instant (not the net motion of a cycle)"),
)
_add(
    "(S3.3) rule 2", "3.3", "reading rule 2: arrows perpendicular to the gait 'only cause the snake to turn'",
    as_printed=_quote("Arrows that land perpendicular to the gait curve only cause the snake to turn."),
    error_kind="loose wording",
    explanation=("An arrow of the x field perpendicular to the gait means ξ_x = A^x·α̇ = 0 at that instant (no "
                 "forward velocity); whether the snake turns is decided by the other field, ξ_θ = A^θ·α̇."),
    reading=("by reading the rule against ξ_k = A^k·α̇ (eq. (119), row by row): perpendicularity to A^x "
             "constrains ξ_x only, and says nothing about ξ_θ"),
)
_add(
    "(S3.3) rule 3", "3.3", "reading rule 3: arrows of the θ field parallel to the gait do not turn the snake",
    kind="claim",
    printed=sp.Eq(sp.Symbol(r"\xi_\theta"), sp.Integer(0), evaluate=False),
    derived=_claims_rule_parallel,
    as_printed=_quote(r"In the case of the arrows of the local connection vector field "
                      r"$\overrightarrow{\mathbb{A}}^{\xi_{\theta}}$, which are parallel to the gait curve, they only "
                      r"cause the snake's joints to rotate, and the snake does not rotate"),
    error_kind="false claim",
    explanation=("Backwards: arrows of A^θ parallel to the gait give the largest turning rate, "
                 "|ξ_θ| = ‖A^θ‖ ‖α̇‖; the snake does not turn where they are perpendicular to it."),
)

#: The records this module registers, in order.
NUMBERS = tuple(_NUMBERS)
