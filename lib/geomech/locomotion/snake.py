r"""The N-link kinematic snake: frames, Jacobians, Pfaffian constraints, connection, motion.

The paper (Section 3, Appendix D) models a three-link snake whose links carry passive
wheels at their centres, with axles perpendicular to the links: a wheel cannot slip
sideways. :class:`KinematicSnake` generalises it to ``N >= 3`` links of any positive
lengths and derives everything numerically from the same chain of relative poses.

Conventions (one rule for every ``N``; it is the paper's for ``N = 3``):

* Links are numbered ``1..N`` from the **front** (link 1 is the head, at ``+x`` of the body
  frame). Each link ``i`` of length ``L_i`` carries three frames, all with ``x`` along the
  link pointing forward: ``g_i`` at its centre, ``h_i = g_i T(L_i/2)`` at its front end and
  ``f_i = g_i T(-L_i/2)`` at its rear end (``T(a)`` translates by ``a`` along ``x``,
  ``R(a)`` rotates by ``a``; paper eqs. (100)-(107), (A17)-(A30)).
* Joint ``i`` (``i = 1..N-1``) joins the rear end of link ``i`` to the front end of link
  ``i+1``; its angle is the heading of the front link relative to the link behind it,
  ``alpha_i = theta_i - theta_{i+1}`` (counter-clockwise positive), i.e.::

      f_i = h_{i+1} R(alpha_i)      equivalently      h_{i+1} = f_i R(-alpha_i)

  For ``N = 3`` this is paper eq. (A18), ``f_1 = h_2 R(alpha_1)``, and eq. (A25),
  ``h_3 = f_2 R(-alpha_2)``: the paper's "rotation by -alpha_2" of link 3 is the same rule
  read from the other side of the body link.
* The body frame is ``g_b`` of the body link ``b`` (default: the middle link,
  ``b = (N + 1) // 2``, which for an even ``N`` is the front one of the two middle links).
  Group velocities are body velocities ``xi = (xi_x, xi_y, xi_theta)`` of that frame
  (paper eq. (108)); the local connection is ``xi = A(alpha) alpha_dot`` (eq. (119)).

The other common convention, used by Hatton & Choset and their ``sysplotter``, numbers the
links from the **rear** to the front, measures joint ``j`` as the angle of link ``j + 1``
relative to link ``j``, and writes the connection with a minus sign, ``xi = -A alpha_dot``.
Both conventions measure "front link relative to rear link", so the joint angles map by a
reversal of their order only: see :mod:`geomech.locomotion.hatton`.

Mechanics of the constraints. Each wheel forbids the lateral (body ``y``) velocity of its
link centre, one Pfaffian row per wheel (paper eq. (118)). The velocities are
``3 + (N - 1)`` (body twist and shape rates). With exactly three wheels the ``3 x 3`` block
acting on ``xi`` is generically invertible and gives a connection ``A = -omega_xi^-1 omega_alpha``
for *any* shape velocity (a principally kinematic system). With more wheels (e.g. one per
link, ``N > 3``) the shape velocities themselves are constrained and there is no
connection; :meth:`KinematicSnake.connection` then refuses with an explanation. Choose the
wheeled links with ``wheels=``.

The determinant ``D = det omega_xi`` vanishes exactly when the three axle lines are
concurrent (or all parallel): then a rotation about their common point (or a translation
across them) is allowed with the shape frozen, and ``A`` has a pole. For the paper's snake
``D = (L/2) (sin a1 - sin a2 + sin(a1 - a2)) = 2 L sin((a1 - a2)/2) cos(a1/2) cos(a2/2)``,
zero on the diagonal ``a1 = a2`` (the snake lies on a circular arc). Along a gait that
crosses the diagonal with ``alpha_dot_1 + alpha_dot_2 = 0`` (the paper's gait does), the
numerator vanishes too and the motion stays finite: :meth:`KinematicSnake.simulate` takes
the limit; where the numerator does not vanish the motion is infinite and it raises.
"""

from __future__ import annotations

import contextlib
import math

import numpy as np

from geomech._validate import as_array, broadcast_batch, is_real_number
from geomech.locomotion.gaits import Gait
from geomech.integrators import compose_increments, rkmk4_increments
from geomech.se2 import SE2

__all__ = [
    "KinematicSnake",
    "Trajectory",
]

#: Default RKMK4 steps per gait period of :meth:`KinematicSnake.simulate` (per 2 pi
#: seconds for a non-periodic gait).
DEFAULT_STEPS_PER_PERIOD = 512

# |D| below _NEAR_REL * length scale: the direct ratio N/D loses digits (relative error
# ~ 1e-16 / |D|), so the body velocity is taken as the limit along the gait instead.
_NEAR_REL = 1e-6
# Relative size of the compatibility residual above which a crossing is a genuine pole.
_POLE_REL = 1e-8
# connection(): |D| below this (relative) counts as exactly singular.
_SINGULAR_REL = 1e-13
# Interpolation nodes (multiples of the node spacing) for the limit at a removable point.
_NODES = np.array([-4.0, -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0])


def _lagrange_weights_at_zero(nodes: np.ndarray) -> np.ndarray:
    w = np.ones_like(nodes)
    for j, xj in enumerate(nodes):
        for m, xm in enumerate(nodes):
            if m != j:
                w[j] *= (0.0 - xm) / (xj - xm)
    return w


_WEIGHTS = _lagrange_weights_at_zero(_NODES)


def _trans(a) -> SE2:
    a = np.asarray(a, dtype=float)
    return SE2.from_xy_theta(a, np.zeros_like(a), np.zeros_like(a))


def _rot(angle) -> SE2:
    angle = np.asarray(angle, dtype=float)
    return SE2.from_xy_theta(np.zeros_like(angle), np.zeros_like(angle), angle)


def _det3(m: np.ndarray) -> np.ndarray:
    r0, r1, r2 = m[..., 0, :], m[..., 1, :], m[..., 2, :]
    return np.einsum("...i,...i->...", r0, np.cross(r1, r2))


def _adj3(m: np.ndarray) -> np.ndarray:
    """Adjugate of stacked 3x3 matrices: ``m @ adj(m) == det(m) I`` (columns are cross products)."""
    r0, r1, r2 = m[..., 0, :], m[..., 1, :], m[..., 2, :]
    return np.stack([np.cross(r1, r2), np.cross(r2, r0), np.cross(r0, r1)], axis=-1)


# ---------------------------------------------------------------------- fast connection
# connection(), connection_parts() and constraint_determinant() evaluate the three Pfaffian
# rows of the wheeled links in closed form, elementwise over blocks of shapes (the
# temporaries of a block stay in the CPU cache), instead of propagating full Jacobians
# (body_jacobians, pfaffian: the reference they are tested against). Entries are numpy
# arrays or Python floats; the helpers below skip products with an exact 0 or 1 and sums
# with an exact 0 (exact operations, so no rounding changes), which removes most of the
# work for the usual snakes (e.g. the body link's row is (0, 1, 0 | 0, ..., 0)).
_CONNECTION_BLOCK = 8192


def _f_mul(a, b):
    if type(a) is float:
        if a == 0.0:
            return 0.0
        if a == 1.0:
            return b
        if a == -1.0:
            return -b
    if type(b) is float:
        if b == 0.0:
            return 0.0
        if b == 1.0:
            return a
        if b == -1.0:
            return -a
    return a * b


def _f_add(a, b):
    if type(a) is float and a == 0.0:
        return b
    if type(b) is float and b == 0.0:
        return a
    return a + b


def _f_sub(a, b):
    if type(b) is float and b == 0.0:
        return a
    if type(a) is float and a == 0.0:
        return -b
    return a - b


def _f_cross(u, v):
    return (
        _f_sub(_f_mul(u[1], v[2]), _f_mul(u[2], v[1])),
        _f_sub(_f_mul(u[2], v[0]), _f_mul(u[0], v[2])),
        _f_sub(_f_mul(u[0], v[1]), _f_mul(u[1], v[0])),
    )


def _cos_sin(angle: np.ndarray):
    """``(cos a, sin a)`` by the half-angle substitution ``t = tan(a/2)`` (see SE2.exp)."""
    t = np.tan(0.5 * angle)
    d = t * t
    d += 1.0
    c = np.subtract(1.0, t)
    c *= t + 1.0
    c /= d
    s = t * 2.0
    s /= d
    return c, s


class KinematicSnake:
    r"""An N-link kinematic snake with passive wheels at link centres (paper Section 3).

    Args:
        link_lengths: ``N >= 3`` positive lengths, front (link 1) to rear (link N).
        body_link: the link (1-based) whose centre frame is the body frame; default the
            middle link ``(N + 1) // 2`` (for an even ``N`` the front one of the two middle
            links).
        wheels: the links (1-based) that carry a wheel; default all links. A local
            connection (:meth:`connection`, :meth:`simulate`) needs exactly three wheels.

    Example:
        >>> import numpy as np
        >>> snake = KinematicSnake.paper()          # three links of length 1
        >>> A = snake.connection([0.3, -0.2])       # xi = A @ alpha_dot, paper eq. (119)
        >>> A.shape
        (3, 2)
        >>> float(abs(A[1]).max())                  # no lateral velocity of the body link
        0.0
    """

    def __init__(self, link_lengths, body_link: int | None = None, wheels=None):
        where = "KinematicSnake"
        lengths = as_array(link_lengths, "link_lengths", where=where)
        if lengths.ndim != 1 or lengths.shape[0] < 3:
            raise ValueError(
                f"{where}: argument 'link_lengths' must be a 1-D sequence of at least 3 lengths, "
                f"got shape {lengths.shape}"
            )
        if np.any(lengths <= 0):
            raise ValueError(f"{where}: argument 'link_lengths' must be positive, got {lengths.tolist()}")
        n = lengths.shape[0]
        if body_link is None:
            body_link = (n + 1) // 2
        if isinstance(body_link, bool) or not isinstance(body_link, (int, np.integer)) or not 1 <= body_link <= n:
            raise ValueError(f"{where}: argument 'body_link' must be an integer in 1..{n}, got {body_link!r}")
        if wheels is None:
            wheels = tuple(range(1, n + 1))
        try:
            wheels = tuple(int(w) if not isinstance(w, bool) and float(w) == int(w) else None for w in wheels)
        except (TypeError, ValueError):
            raise TypeError(f"{where}: argument 'wheels' must be a sequence of link numbers 1..{n}") from None
        if not wheels or any(w is None or not 1 <= w <= n for w in wheels) or len(set(wheels)) != len(wheels):
            raise ValueError(
                f"{where}: argument 'wheels' must list distinct link numbers in 1..{n}, got {wheels!r}"
            )
        self._lengths = lengths.copy()
        self._lengths.setflags(write=False)
        self._n = n
        self._body = int(body_link)
        self._wheels = tuple(sorted(wheels))
        self._scale = 0.5 * float(np.mean(lengths))

    @classmethod
    def paper(cls, L: float = 1.0) -> "KinematicSnake":
        """The paper's symmetric three-link snake: equal lengths ``L``, body on link 2, three wheels."""
        if not is_real_number(L) or not math.isfinite(L) or L <= 0:
            raise ValueError(f"KinematicSnake.paper: argument 'L' must be a positive number, got {L!r}")
        return cls([L, L, L])

    # ------------------------------------------------------------------ properties
    @property
    def n_links(self) -> int:
        """The number of links ``N``."""
        return self._n

    @property
    def n_joints(self) -> int:
        """The number of joints (shape variables) ``N - 1``."""
        return self._n - 1

    @property
    def link_lengths(self) -> np.ndarray:
        """The read-only link lengths ``(N,)``, front to rear."""
        return self._lengths

    @property
    def body_link(self) -> int:
        """The body link ``b`` (1-based)."""
        return self._body

    @property
    def wheels(self) -> tuple:
        """The wheeled links (1-based, sorted)."""
        return self._wheels

    @property
    def has_connection(self) -> bool:
        """Whether the constraints define a local connection (exactly three wheels)."""
        return len(self._wheels) == 3

    @property
    def frame_names(self) -> tuple:
        """Names of the frames returned by :meth:`frames`, front to rear: ``h1, g1, f1, h2, ...``."""
        return tuple(f"{k}{i}" for i in range(1, self._n + 1) for k in ("h", "g", "f"))

    def __repr__(self) -> str:
        return (
            f"KinematicSnake(link_lengths={self._lengths.tolist()}, body_link={self._body}, "
            f"wheels={list(self._wheels)})"
        )

    # ------------------------------------------------------------------ kinematics
    def _shape(self, alpha, where: str, name: str = "alpha") -> np.ndarray:
        return as_array(alpha, name, (self.n_joints,), where=f"KinematicSnake.{where}")

    def _joint_transforms(self, alpha: np.ndarray) -> list:
        """``K_i = T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` with ``g_i = g_{i+1} K_i`` (joints 1..N-1)."""
        L = self._lengths
        batch = alpha.shape[:-1]
        return [
            _trans(np.full(batch, 0.5 * L[i])) @ _rot(alpha[..., i - 1]) @ _trans(np.full(batch, 0.5 * L[i - 1]))
            for i in range(1, self._n)
        ]

    def relative_link_poses(self, alpha) -> SE2:
        r"""The pose of every link centre ``g_i`` in the body frame ``g_b``.

        Built from the joint rule ``g_i = g_{i+1} T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` outward
        from the body link (paper eqs. (101)-(107), (A17)-(A30) with ``g_2 = e``).

        Args:
            alpha: joint angles, shape ``(..., N - 1)``.

        Returns:
            ``SE2`` of batch shape ``(..., N)``.
        """
        a = self._shape(alpha, "relative_link_poses")
        K = self._joint_transforms(a)
        batch = a.shape[:-1]
        rel = [None] * (self._n + 1)  # 1-based
        b = self._body
        rel[b] = SE2.identity(batch)
        for i in range(b - 1, 0, -1):
            rel[i] = rel[i + 1] @ K[i - 1]
        for i in range(b + 1, self._n + 1):
            rel[i] = rel[i - 1] @ K[i - 2].inverse()
        return SE2.stack(rel[1:], axis=-1)

    def link_poses(self, alpha, g_body: SE2 | None = None) -> SE2:
        r"""World poses of the link centres ``g_1..g_N``: ``g_i = g_body (g_b^-1 g_i)``.

        Args:
            alpha: joint angles, shape ``(..., N - 1)``.
            g_body: the body link's pose ``g_b`` (identity by default); its batch shape
                broadcasts against ``alpha.shape[:-1]``.

        Returns:
            ``SE2`` of batch shape ``broadcast(...) + (N,)``.
        """
        rel = self.relative_link_poses(alpha)
        if g_body is None:
            return rel
        if not isinstance(g_body, SE2):
            raise TypeError(f"KinematicSnake.link_poses: argument 'g_body' must be an SE2, got {type(g_body).__name__}")
        broadcast_batch({"g_body": g_body.batch_shape, "alpha": rel.batch_shape[:-1]}, where="KinematicSnake.link_poses")
        return SE2(g_body.parameters[..., None, :]) @ rel

    def frames(self, alpha, g_body: SE2 | None = None) -> dict:
        r"""The pose of every named frame of the paper: ``g_i``, ``h_i``, ``f_i`` for each link.

        ``g_i`` is the centre of link ``i``, ``h_i = g_i T(L_i/2)`` its front end and
        ``f_i = g_i T(-L_i/2)`` its rear end (paper eqs. (100)-(107), Appendix D). At a joint
        ``f_i`` and ``h_{i+1}`` share their origin and ``f_i = h_{i+1} R(alpha_i)``.

        Args:
            alpha: joint angles, shape ``(..., N - 1)``.
            g_body: the body link's pose (identity by default).

        Returns:
            A dict ``name -> SE2`` (batch shape of ``alpha.shape[:-1]`` broadcast with
            ``g_body``), with keys :attr:`frame_names` in front-to-rear order.

        Example:
            >>> import numpy as np
            >>> from geomech import SE2
            >>> fr = KinematicSnake.paper(2.0).frames([0.0, 0.0])
            >>> np.round(fr["h1"].xy_theta(), 12)     # straight snake: front tip at x = 3
            array([3., 0., 0.])
        """
        poses = self.link_poses(alpha, g_body)
        out = {}
        for i in range(1, self._n + 1):
            gi = poses[..., i - 1]
            half = 0.5 * self._lengths[i - 1]
            out[f"h{i}"] = gi @ _trans(half)
            out[f"g{i}"] = gi
            out[f"f{i}"] = gi @ _trans(-half)
        return out

    # ------------------------------------------------------------------ velocities
    def body_jacobians(self, alpha) -> np.ndarray:
        r"""Body-velocity Jacobians of every link centre (paper eqs. (108)-(117)).

        ``xi_i = J_i @ [xi; alpha_dot]`` is the body velocity of ``g_i`` when the body frame
        moves with body velocity ``xi`` and the joints with ``alpha_dot``. Computed by
        propagating velocities outward from ``J_b = [I 0]`` (eq. (108)) with the inverse
        adjoint of the relative transforms (paper Section 2.10):

        * front of the body (``g_i = g_{i+1} K_i``):
          ``J_i = Ad_{K_i^-1} J_{i+1} + (0, L_i/2, 1) e_{alpha_i}``;
        * behind it (``g_i = g_{i-1} K_{i-1}^-1``):
          ``J_i = Ad_{K_{i-1}} J_{i-1} + (0, L_i/2, -1) e_{alpha_{i-1}}``.

        Args:
            alpha: joint angles, shape ``(..., N - 1)``.

        Returns:
            shape ``(..., N, 3, N + 2)``; columns ``(xi_x, xi_y, xi_theta, alpha_dot_1, ...)``.
        """
        a = self._shape(alpha, "body_jacobians")
        K = self._joint_transforms(a)
        n, b, L = self._n, self._body, self._lengths
        batch = a.shape[:-1]
        J = np.zeros(batch + (n, 3, n + 2))
        J[..., b - 1, :, :3] = np.eye(3)
        for i in range(b - 1, 0, -1):
            J[..., i - 1, :, :] = K[i - 1].inverse().adjoint() @ J[..., i, :, :]
            J[..., i - 1, :, 3 + i - 1] += np.array([0.0, 0.5 * L[i - 1], 1.0])
        for i in range(b + 1, n + 1):
            J[..., i - 1, :, :] = K[i - 2].adjoint() @ J[..., i - 2, :, :]
            J[..., i - 1, :, 3 + i - 2] += np.array([0.0, 0.5 * L[i - 1], -1.0])
        return J

    def link_velocities(self, alpha, xi, alpha_dot) -> np.ndarray:
        """Body velocities of all link centres, ``J_i @ [xi; alpha_dot]``, shape ``(..., N, 3)``.

        Args:
            alpha: joint angles ``(..., N - 1)``.
            xi: body velocity of the body link ``(..., 3)``.
            alpha_dot: joint rates ``(..., N - 1)``.
        """
        where = "KinematicSnake.link_velocities"
        a = self._shape(alpha, "link_velocities")
        x = as_array(xi, "xi", (3,), where=where)
        ad = self._shape(alpha_dot, "link_velocities", "alpha_dot")
        broadcast_batch({"alpha": a.shape[:-1], "xi": x.shape[:-1], "alpha_dot": ad.shape[:-1]}, where=where)
        shape = np.broadcast_shapes(a.shape[:-1], x.shape[:-1], ad.shape[:-1])
        q = np.concatenate(
            [np.broadcast_to(x, shape + (3,)), np.broadcast_to(ad, shape + (self.n_joints,))], axis=-1
        )
        J = self.body_jacobians(np.broadcast_to(a, shape + (self.n_joints,)))
        return np.einsum("...nij,...j->...ni", J, q)

    # ------------------------------------------------------------------ constraints
    def _wheel_row(self, i: int, cs) -> tuple:
        r"""The Pfaffian row of the wheel on link ``i``, ``(-s_i, c_i, m_i | k_1 .. k_{N-1})``.

        ``(c_i, s_i)`` is the rotation of link ``i`` in the body frame and
        ``m_i = c_i x_i + s_i y_i`` (the y row of ``Ad_{g_i^-1}``, paper eqs. (108)-(118)).
        ``k_j`` is the lateral velocity of link ``i``'s centre per unit rate of joint ``j``:
        joint ``j`` turns the links beyond it (seen from the body) about the joint's point,
        at rate +1 in front of the body and -1 behind it, so ``k_j = -/+ q_x`` with ``q`` the
        joint's position in link ``i``'s frame. Everything is computed in link ``i``'s frame
        walking towards the body, with ``cs(j)`` giving ``(cos alpha_j, sin alpha_j)``.
        """
        L, b, nj = self._lengths, self._body, self._n - 1
        coefs = [0.0] * nj
        if i == b:
            return (0.0, 1.0, 0.0, coefs)
        cp, sp = 1.0, 0.0  # rotation of the current link relative to link i
        if i < b:  # in front of the body: joints i .. b-1
            px, py = -0.5 * float(L[i - 1]), 0.0  # joint i, at the rear end of link i
            coefs[i - 1] = 0.5 * float(L[i - 1])
            for j in range(i, b):
                cj, sj = cs(j)  # crossing joint j into link j + 1 rotates by -alpha_j
                cp, sp = _f_add(_f_mul(cp, cj), _f_mul(sp, sj)), _f_sub(_f_mul(sp, cj), _f_mul(cp, sj))
                if j + 1 == b:
                    m = _f_sub(_f_mul(0.5 * float(L[b - 1]), cp), px)
                else:
                    lj = float(L[j])
                    px, py = _f_sub(px, _f_mul(lj, cp)), _f_sub(py, _f_mul(lj, sp))
                    coefs[j] = -px if type(px) is float else np.negative(px)
        else:  # behind the body: joints i-1 down to b
            px, py = 0.5 * float(L[i - 1]), 0.0  # joint i-1, at the front end of link i
            coefs[i - 2] = 0.5 * float(L[i - 1])
            for j in range(i - 1, b - 1, -1):
                cj, sj = cs(j)  # crossing joint j into link j rotates by +alpha_j
                cp, sp = _f_sub(_f_mul(cp, cj), _f_mul(sp, sj)), _f_add(_f_mul(sp, cj), _f_mul(cp, sj))
                if j == b:
                    m = _f_sub(-px if type(px) is float else np.negative(px), _f_mul(0.5 * float(L[b - 1]), cp))
                else:
                    lj = float(L[j - 1])
                    px, py = _f_add(px, _f_mul(lj, cp)), _f_add(py, _f_mul(lj, sp))
                    coefs[j - 2] = px
        # (c_i, s_i) = (cp, -sp): the body's rotation relative to link i is (cp, sp)
        return (sp, cp, m, coefs)

    def _cramer(self, a: np.ndarray, with_numerator: bool = True):
        """Closed-form ``(numerator entries, D)`` for a block of shapes ``a`` of shape ``(B, N - 1)``.

        The numerator is a 3 x (N - 1) nested list of arrays or floats; see connection_parts.
        """
        cache = {}

        def cs(j):
            if j not in cache:
                cache[j] = _cos_sin(a[:, j - 1])
            return cache[j]

        rows = [self._wheel_row(w, cs) for w in self._wheels]
        r0, r1, r2 = (r[:3] for r in rows)
        cols = (_f_cross(r1, r2), _f_cross(r2, r0), _f_cross(r0, r1))  # columns of adj(omega_xi)
        det = _f_add(_f_add(_f_mul(r0[0], cols[0][0]), _f_mul(r0[1], cols[0][1])), _f_mul(r0[2], cols[0][2]))
        if not with_numerator:
            return None, det
        neg_a = [[-c if type(c) is float else np.negative(c) for c in r[3]] for r in rows]
        num = []
        for r in range(3):
            row = []
            for j in range(self._n - 1):
                acc = 0.0
                for k in range(3):
                    acc = _f_add(acc, _f_mul(cols[k][r], neg_a[k][j]))
                row.append(acc)
            num.append(row)
        return num, det

    def _connection_fast(self, alpha, where: str, kind: str):
        """Blocked evaluation for connection ('A'), connection_parts ('parts') and D ('det')."""
        a = self._shape(alpha, where)
        batch = a.shape[:-1]
        flat = np.ascontiguousarray(a).reshape(-1, self.n_joints)
        n, nj = flat.shape[0], self.n_joints
        det = np.empty(n)
        out = None if kind == "det" else np.empty((n, 3, nj))
        # only A = numerator / D divides by a possibly vanishing number
        with np.errstate(divide="ignore", invalid="ignore") if kind == "A" else contextlib.nullcontext():
            for start in range(0, n, _CONNECTION_BLOCK):
                sl = slice(start, min(start + _CONNECTION_BLOCK, n))
                num, d = self._cramer(flat[sl], with_numerator=out is not None)
                det[sl] = d
                if out is None:
                    continue
                for r in range(3):
                    for j in range(nj):
                        v = num[r][j]
                        if kind == "A" and type(v) is not float:
                            np.divide(v, d, out=out[sl, r, j])
                        else:
                            out[sl, r, j] = v
        det = det.reshape(batch)
        if out is not None:
            out = out.reshape(batch + (3, nj))
        return a, out, det
    def pfaffian(self, alpha) -> np.ndarray:
        r"""The no-lateral-slip constraints ``omega(alpha) @ [xi; alpha_dot] = 0`` (paper eq. (118)).

        One row per wheeled link: the ``y`` row of its Jacobian (the wheel at the centre of
        link ``i`` has its axle along the link's ``y`` axis, so ``xi_i^y = 0``).

        Args:
            alpha: joint angles ``(..., N - 1)``.

        Returns:
            shape ``(..., n_wheels, N + 2)``; ``(..., N, N + 2)`` with the default wheels.
        """
        J = self.body_jacobians(alpha)
        return J[..., [w - 1 for w in self._wheels], 1, :]

    def _require_connection(self, where: str) -> None:
        if self.has_connection:
            return
        nw, n = len(self._wheels), self._n
        if nw > 3:
            why = (
                f"{nw} wheels give {nw} constraints on 3 + {n - 1} velocities, so they restrict the "
                f"shape velocities themselves (only a {n + 2 - nw}-dimensional family of motions is "
                "admissible) and there is no connection xi = A(alpha) alpha_dot for arbitrary "
                "alpha_dot"
            )
        else:
            why = f"{nw} wheel(s) leave the body velocity undetermined (3 unknowns, {nw} constraints)"
        raise ValueError(
            f"KinematicSnake.{where}: this snake has wheels on links {list(self._wheels)}; {why}. "
            "Construct it with exactly three wheeled links, e.g. KinematicSnake(lengths, wheels=(1, 2, 3))."
        )

    def connection_parts(self, alpha) -> tuple[np.ndarray, np.ndarray]:
        r"""Numerator and denominator of the local connection: ``A = numerator / D``.

        With ``omega = [omega_xi | omega_alpha]`` the three Pfaffian rows,
        ``D = det(omega_xi)`` and ``numerator = -adj(omega_xi) @ omega_alpha`` (Cramer's rule),
        both smooth everywhere (paper eqs. (119)-(120) print ``D`` without its factor ``L/2``).

        Args:
            alpha: joint angles ``(..., N - 1)``.

        Returns:
            ``(numerator, D)`` of shapes ``(..., 3, N - 1)`` and ``(...)``.
        """
        self._require_connection("connection_parts")
        _, num, det = self._connection_fast(alpha, "connection_parts", "parts")
        return num, det

    def constraint_determinant(self, alpha) -> np.ndarray:
        r"""``D(alpha) = det(omega_xi)``, the determinant of the constraints on the body velocity.

        For the paper's snake (equal lengths ``L``) it is ``(L/2)`` times the paper's ``D``
        of eq. (120): ``(L/2)(sin a1 - sin a2 + sin(a1 - a2))``. It vanishes exactly where
        the three wheel axles' lines are concurrent or parallel (it equals the determinant
        of the axle lines' coordinates ``[x_i^T, x_i . p_i]``).

        Args:
            alpha: joint angles ``(..., N - 1)``.

        Returns:
            shape ``(...)``, in units of length.
        """
        self._require_connection("constraint_determinant")
        return self._connection_fast(alpha, "constraint_determinant", "det")[2]

    def is_singular(self, alpha, tol: float = 1e-9) -> np.ndarray:
        r"""Whether ``|D(alpha)| <= tol * mean(L)/2`` (for the paper's snake: ``|D_paper| <= tol``).

        Args:
            alpha: joint angles ``(..., N - 1)``.
            tol: relative tolerance.

        Returns:
            boolean array of shape ``(...)``.
        """
        if not is_real_number(tol) or not tol >= 0:
            raise ValueError(f"KinematicSnake.is_singular: argument 'tol' must be a non-negative number, got {tol!r}")
        return np.abs(self.constraint_determinant(alpha)) <= tol * self._scale

    def connection(self, alpha, singular: str = "raise") -> np.ndarray:
        r"""The local connection ``A(alpha)`` with ``xi = A(alpha) alpha_dot`` (paper eq. (119)).

        ``A = -omega_xi^-1 omega_alpha``, solved in closed form for every shape of a grid at
        once (Cramer's rule). ``A`` has a pole on the singular set ``D = 0``
        (:meth:`constraint_determinant`).

        Args:
            alpha: joint angles ``(..., N - 1)``.
            singular: ``"raise"`` (default): a ValueError if a shape is singular;
                ``"nan"``: return NaN there (explicit opt-in, e.g. for plotting a field on a
                grid that contains the diagonal).

        Returns:
            shape ``(..., 3, N - 1)``.

        Raises:
            ValueError: a singular shape with ``singular="raise"``, or a snake without
                exactly three wheels.
        """
        if singular not in ("raise", "nan"):
            raise ValueError(f"KinematicSnake.connection: argument 'singular' must be 'raise' or 'nan', got {singular!r}")
        self._require_connection("connection")
        a, A, det = self._connection_fast(alpha, "connection", "A")  # A = numerator / D
        bad = np.abs(det) <= _SINGULAR_REL * self._scale
        if bad.any():
            if singular == "raise":
                first = a[bad][0] if a.ndim > 1 else a
                raise ValueError(
                    "KinematicSnake.connection: argument 'alpha' contains "
                    f"{int(np.count_nonzero(bad))} shape(s) on the singular set D = 0 (first: "
                    f"alpha = {np.round(first, 12).tolist()}), where the wheel axles are concurrent "
                    "and A(alpha) is infinite; pass singular='nan' to mask them"
                )
            A[bad] = np.nan
        return A

    def body_velocity(self, alpha, alpha_dot) -> np.ndarray:
        r"""``xi = A(alpha) alpha_dot`` (paper eq. (119)), shape ``(..., 3)``.

        On the singular set the body velocity is not determined by ``(alpha, alpha_dot)``
        alone (either infinite or, for a compatible ``alpha_dot``, any rotation about the
        axles' common point), so a singular shape raises; along a gait,
        :meth:`simulate` takes the limit.

        Args:
            alpha: joint angles ``(..., N - 1)``.
            alpha_dot: joint rates ``(..., N - 1)``.
        """
        where = "KinematicSnake.body_velocity"
        ad = self._shape(alpha_dot, "body_velocity", "alpha_dot")
        a = self._shape(alpha, "body_velocity")
        broadcast_batch({"alpha": a.shape[:-1], "alpha_dot": ad.shape[:-1]}, where=where)
        return np.einsum("...ij,...j->...i", self.connection(a), ad)

    # ------------------------------------------------------------------ simulation
    def _gait_samples(self, gait: Gait, t: np.ndarray, rates: bool = True):
        a = np.asarray(gait.alpha(t), dtype=float)
        ad = np.asarray(gait.alpha_dot(t), dtype=float) if rates else None
        for name, arr in (("alpha", a), ("alpha_dot", ad)) if rates else (("alpha", a),):
            if arr.shape != t.shape + (self.n_joints,):
                raise ValueError(
                    f"KinematicSnake.simulate: argument 'gait' returned {name}(t) of shape {arr.shape} "
                    f"for t of shape {t.shape}; expected {t.shape + (self.n_joints,)}"
                )
            if not np.all(np.isfinite(arr)):
                k = int(np.argmax(~np.all(np.isfinite(arr), axis=-1)))
                raise ValueError(
                    f"KinematicSnake.simulate: argument 'gait' returned a non-finite {name} at t = {t[k]:.12g}"
                )
        out = np.abs(a) >= np.pi
        if np.any(out):
            k = int(np.argmax(np.any(out, axis=-1)))
            raise ValueError(
                "KinematicSnake.simulate: argument 'gait' leaves the valid shape range |alpha_i| < pi "
                f"(links folding onto each other) at t = {t[k]:.12g}, alpha = {a[k].tolist()}"
            )
        return a, ad

    def _xi_direct(self, gait: Gait, t: np.ndarray, with_scale: bool = True):
        a, ad = self._gait_samples(gait, t)
        num, det = self.connection_parts(a)
        n = np.einsum("...ij,...j->...i", num, ad)
        scale = self._residual_scale(num, ad) if with_scale else num
        return a, ad, n, det, scale

    @staticmethod
    def _residual_scale(num: np.ndarray, ad: np.ndarray) -> np.ndarray:
        """``|numerator| |alpha_dot|``: the size the compatibility residual is compared with."""
        return np.linalg.norm(num, axis=(-2, -1)) * np.linalg.norm(ad, axis=-1) + 1e-300

    def _xi_along(self, gait: Gait, t: np.ndarray, time_scale: float):
        """Body velocity along the gait at times ``t`` (1-D), with removable singularities resolved."""
        a, ad, n, det, num = self._xi_direct(gait, t, with_scale=False)
        near = np.abs(det) < _NEAR_REL * self._scale
        xi = n / np.where(near, 1.0, det)[:, None]
        if np.any(near):
            scale = self._residual_scale(num[near], ad[near])  # only where it is needed
            xi[near] = self._xi_limit(gait, t[near], n[near], det[near], scale, time_scale)
        return a, ad, xi, det

    def _xi_limit(self, gait, tk, nk, dk, sk, time_scale):
        """The limit of ``n(t)/D(t)`` along the gait at times where ``D`` is (nearly) zero.

        Lagrange interpolation of degree 7 from nodes ``t + j delta`` (``j = +-1..+-4``),
        where the ratio is well conditioned; then the compatibility residual
        ``|n - D xi|`` decides between a removable point and a pole.
        """
        out = np.empty((tk.shape[0], 3))
        for k in range(tk.shape[0]):
            delta = 1e-3 * time_scale
            for _ in range(6):
                nodes = tk[k] + delta * _NODES
                _, _, n_n, d_n, _ = self._xi_direct(gait, nodes, with_scale=False)
                if np.all(np.abs(d_n) >= 100 * _NEAR_REL * self._scale):
                    break
                delta *= 4.0
            else:
                raise ValueError(
                    "KinematicSnake.simulate: argument 'gait' stays on the singular set D = 0 around "
                    f"t = {tk[k]:.12g} (wheel axles concurrent over a whole interval); the motion is not "
                    "determined by the constraints there"
                )
            val = _WEIGHTS @ (n_n / d_n[:, None])
            resid = np.linalg.norm(nk[k] - dk[k] * val)
            if resid > _POLE_REL * sk[k]:
                raise ValueError(
                    "KinematicSnake.simulate: argument 'gait' meets the singular set D = 0 near "
                    f"t = {tk[k]:.12g} with a shape velocity that the concurrent wheel axles forbid; "
                    "the body velocity A(alpha) alpha_dot is infinite there"
                )
            out[k] = val
        return out

    def _check_crossings(self, gait: Gait, t: np.ndarray, det: np.ndarray) -> np.ndarray:
        """Locate sign changes of ``D`` between consecutive sample times; raise at a pole."""
        s = np.sign(det)
        idx = np.nonzero(s[:-1] * s[1:] < 0)[0]
        # a sample where D is exactly 0 between samples of opposite signs is a crossing too
        on = np.nonzero((s[1:-1] == 0) & (s[:-2] * s[2:] < 0))[0] + 1
        if idx.size == 0 and on.size == 0:
            return np.zeros(0)
        order = np.argsort(np.concatenate([idx, on]), kind="stable")
        lo = np.concatenate([t[idx], t[on]])[order]
        hi = np.concatenate([t[idx + 1], t[on]])[order]  # lo == hi: already located
        d_lo = np.concatenate([det[idx], det[on - 1]])[order]
        d_hi = np.concatenate([det[idx + 1], det[on + 1]])[order]
        # Regula falsi with the Illinois modification, safeguarded by bisection: the bracket
        # [lo, hi] keeps the sign change and shrinks to a few ulps in ~5-10 evaluations of D
        # (plain bisection needs ~45). The bracketing runs on Python floats, one root at a
        # time (a crossing or two per period: numpy's per-call overhead on arrays that small
        # would cost more than the arithmetic); D is evaluated for all open brackets at once.
        lo, hi, d_lo, d_hi = lo.tolist(), hi.tolist(), d_lo.tolist(), d_hi.tolist()
        kept = [0] * len(lo)  # +1: hi was replaced last, -1: lo was
        for _ in range(100):
            active = [k for k in range(len(lo))
                      if hi[k] - lo[k] > 4.0 * math.ulp(max(abs(lo[k]), abs(hi[k])))]
            if not active:
                break
            xs = []
            for k in active:
                slope = d_hi[k] - d_lo[k]
                x = hi[k] - d_hi[k] * ((hi[k] - lo[k]) / slope) if slope != 0.0 else math.nan
                xs.append(x if lo[k] < x < hi[k] else 0.5 * (lo[k] + hi[k]))
            a_x, _ = self._gait_samples(gait, np.array(xs), rates=False)
            d_xs = self._cramer(np.ascontiguousarray(a_x), with_numerator=False)[1]
            for k, x, d_x in zip(active, xs, np.broadcast_to(d_xs, (len(xs),)).tolist()):
                if d_x == 0.0:  # landed on the root
                    lo[k] = hi[k] = x
                elif (d_x > 0.0) == (d_hi[k] > 0.0):  # root in [lo, x]
                    if kept[k] == 1:
                        d_lo[k] *= 0.5
                    hi[k], d_hi[k], kept[k] = x, d_x, 1
                else:  # root in [x, hi]
                    if kept[k] == -1:
                        d_hi[k] *= 0.5
                    lo[k], d_lo[k], kept[k] = x, d_x, -1
        lo, hi = np.array(lo), np.array(hi)
        roots = 0.5 * (lo + hi)
        a, ad, n, det_r, scale = self._xi_direct(gait, roots)
        ratio = np.linalg.norm(n, axis=-1) / scale
        if np.any(ratio > _POLE_REL):
            k = int(np.argmax(ratio))
            raise ValueError(
                "KinematicSnake.simulate: argument 'gait' crosses the singular set D = 0 at "
                f"t = {roots[k]:.12g}, alpha = {np.round(a[k], 12).tolist()} with "
                f"alpha_dot = {np.round(ad[k], 12).tolist()}, which the concurrent wheel axles forbid; "
                "the body velocity A(alpha) alpha_dot is infinite there (a pole, not a removable "
                "singularity)"
            )
        return roots

    def simulate(
        self,
        gait: Gait,
        periods=1,
        steps_per_period: int | None = None,
        g0: SE2 | None = None,
        *,
        t0: float = 0.0,
        duration: float | None = None,
        steps: int | None = None,
    ) -> "Trajectory":
        r"""Reconstruct the motion ``g(t)`` of the body frame along a gait.

        Solves the reconstruction equation ``g_dot = g hat(xi)``, ``xi = A(alpha(t)) alpha_dot(t)``
        (paper eqs. (37), (119)) with the fourth-order Runge-Kutta-Munthe-Kaas method
        (:mod:`geomech.integrators`): exact ``SE2.exp`` per step, so ``g`` never leaves
        SE(2). Where the gait crosses the singular set ``D = 0`` with a vanishing numerator
        (a removable singularity, as for the paper's gait), the body velocity is the limit
        along the gait; where the numerator does not vanish the motion is infinite and a
        ValueError is raised. Crossings are found as sign changes of ``D`` between the
        sampled times (every half step) and located by bisection; a gait that only touches
        ``D = 0`` tangentially between two samples is not detected. The valid range
        ``|alpha_i| < pi`` is likewise checked at the sampled times.

        Args:
            gait: a :class:`geomech.locomotion.gaits.Gait` with ``n_shape = N - 1``.
            periods: number of gait periods to simulate (needs ``gait.period``); may be
                fractional, but :meth:`Trajectory.net_displacement` then refuses.
            steps_per_period: RKMK4 steps per period (default
                ``DEFAULT_STEPS_PER_PERIOD`` = 512, error ~1e-12 for the paper's gait).
            g0: the body frame's initial pose (identity by default).
            t0: start time.
            duration: simulate ``[t0, t0 + duration]`` instead of whole periods (required for a
                non-periodic gait).
            steps: number of steps when ``duration`` is given (default
                ``steps_per_period`` per ``2 pi`` seconds).

        Returns:
            a :class:`Trajectory`.

        Raises:
            ValueError: a gait leaving ``|alpha_i| < pi``, crossing ``D = 0`` at a pole,
                running along ``D = 0``, a non-periodic gait without ``duration``, or bad
                step counts.
        """
        where = "KinematicSnake.simulate"
        self._require_connection("simulate")
        if not isinstance(gait, Gait):
            raise TypeError(f"{where}: argument 'gait' must be a geomech Gait, got {type(gait).__name__}")
        if gait.n_shape != self.n_joints:
            raise ValueError(
                f"{where}: argument 'gait' has {gait.n_shape} shape variable(s), but this {self._n}-link "
                f"snake has {self.n_joints} joints"
            )
        if g0 is None:
            g0 = SE2.identity()
        if not isinstance(g0, SE2) or g0.batch_shape != ():
            raise TypeError(f"{where}: argument 'g0' must be a single SE2 (batch shape ())")
        if not is_real_number(t0) or not math.isfinite(t0):
            raise ValueError(f"{where}: argument 't0' must be a finite number, got {t0!r}")
        if steps_per_period is None:
            steps_per_period = DEFAULT_STEPS_PER_PERIOD
        if isinstance(steps_per_period, bool) or not isinstance(steps_per_period, (int, np.integer)) or steps_per_period < 1:
            raise ValueError(f"{where}: argument 'steps_per_period' must be a positive integer, got {steps_per_period!r}")
        if duration is not None:
            if not is_real_number(duration) or not math.isfinite(duration) or duration <= 0:
                raise ValueError(f"{where}: argument 'duration' must be a positive number, got {duration!r}")
            if steps is None:
                steps = max(1, int(math.ceil(steps_per_period * duration / (2 * math.pi))))
            if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
                raise ValueError(f"{where}: argument 'steps' must be a positive integer, got {steps!r}")
            n_periods = None if gait.period is None else duration / gait.period
            time_scale = gait.period if gait.period is not None else 1.0
        else:
            if steps is not None:
                raise ValueError(f"{where}: argument 'steps' needs 'duration'; with periods use 'steps_per_period'")
            if gait.period is None:
                raise ValueError(
                    f"{where}: argument 'gait' ({gait.name}) is not periodic; pass duration=... (and steps=...)"
                )
            if not is_real_number(periods) or not math.isfinite(periods) or periods <= 0:
                raise ValueError(f"{where}: argument 'periods' must be a positive number, got {periods!r}")
            duration = periods * gait.period
            steps = max(1, int(round(periods * steps_per_period)))
            n_periods = float(periods)
            time_scale = gait.period

        h = duration / steps
        k = np.arange(steps + 1)
        t_nodes = t0 + h * k
        t_mid = t_nodes[:-1] + 0.5 * h
        t_all = np.empty(2 * steps + 1)
        t_all[0::2] = t_nodes
        t_all[1::2] = t_mid
        a_all, ad_all, xi_all, det_all = self._xi_along(gait, t_all, time_scale)
        crossings = self._check_crossings(gait, t_all, det_all)
        xi_nodes, xi_mid = xi_all[0::2], xi_all[1::2]
        om = rkmk4_increments(xi_nodes[:-1], xi_mid, xi_nodes[1:], h)
        g, theta = compose_increments(g0, om)
        return Trajectory(
            snake=self,
            gait=gait,
            t=t_nodes,
            g=g,
            theta=theta,
            alpha=a_all[0::2],
            alpha_dot=ad_all[0::2],
            xi=xi_nodes,
            periods=n_periods,
            steps_per_period=steps_per_period if gait.period is not None else None,
            singular_crossings=crossings,
        )


class Trajectory:
    r"""A simulated motion of a kinematic snake along a gait (returned by ``simulate``).

    Attributes:
        t: sample times ``(T,)`` (``T = steps + 1``).
        g: the body link's poses, ``SE2`` of batch shape ``(T,)``.
        alpha: shapes ``(T, N - 1)``; ``alpha_dot``: their rates ``(T, N - 1)``.
        xi: body velocities ``(T, 3)`` of the body link, ``A(alpha) alpha_dot``.
        theta: the body heading, unwrapped (continuous), ``(T,)``.
        singular_crossings: times where the gait crossed ``D = 0`` (removable points).
        snake, gait: what was simulated.
    """

    def __init__(
        self, snake, gait, t, g, theta, alpha, alpha_dot, xi, periods, steps_per_period, singular_crossings
    ):
        self.snake = snake
        self.gait = gait
        self.t = t
        self.g = g
        self.theta = theta
        self.alpha = alpha
        self.alpha_dot = alpha_dot
        self.xi = xi
        self.periods = periods
        self.steps_per_period = steps_per_period
        self.singular_crossings = singular_crossings
        self._links = None
        for arr in (t, theta, alpha, alpha_dot, xi, singular_crossings):
            arr.setflags(write=False)

    @property
    def x(self) -> np.ndarray:
        """``x(t)`` of the body frame, ``(T,)``."""
        return self.g.translation()[:, 0]

    @property
    def y(self) -> np.ndarray:
        """``y(t)`` of the body frame, ``(T,)``."""
        return self.g.translation()[:, 1]

    @property
    def link_poses(self) -> SE2:
        """World poses of all link centres, ``SE2`` of batch shape ``(T, N)``."""
        if self._links is None:
            self._links = self.snake.link_poses(self.alpha, self.g)
        return self._links

    def __len__(self) -> int:
        return self.t.shape[0]

    def __repr__(self) -> str:
        return f"Trajectory({len(self)} samples, t in [{self.t[0]:g}, {self.t[-1]:g}], gait {self.gait.name!r})"

    def _cycle_check(self, where: str) -> int:
        if self.gait.period is None:
            raise ValueError(f"Trajectory.{where}: the gait ({self.gait.name}) is not periodic; there is no cycle")
        p = self.periods
        if p is None or abs(p - round(p)) > 1e-9 or round(p) < 1:
            raise ValueError(
                f"Trajectory.{where}: the simulation covers {p!r} periods; simulate a whole number "
                "of periods (periods=1, 2, ...) to get per-cycle displacements"
            )
        n = int(round(p))
        if (len(self) - 1) % n:
            raise ValueError(
                f"Trajectory.{where}: the {len(self) - 1} steps do not split into {n} equal cycles; "
                "use periods=... with steps_per_period=..."
            )
        return n

    def cycle_displacements(self, _where: str = "cycle_displacements") -> np.ndarray:
        r"""``(x, y, theta)`` of ``g(t_k)^-1 g(t_k + T)`` for each simulated cycle ``k``, shape ``(periods, 3)``.

        ``theta`` is the unwrapped change of heading over the cycle. For a periodic gait
        every row is the same (the connection is invariant under the group).
        """
        n = self._cycle_check(_where)
        m = (len(self) - 1) // n
        starts = self.g[np.arange(n) * m]
        ends = self.g[(np.arange(n) + 1) * m]
        d = (starts.inverse() @ ends).xy_theta()
        d[:, 2] = self.theta[(np.arange(n) + 1) * m] - self.theta[np.arange(n) * m]
        return d

    def net_displacement(self) -> np.ndarray:
        r"""The net motion over one cycle, ``(x, y, theta)`` of ``g(t0)^-1 g(t0 + T)`` in the
        body frame at the cycle's start (``theta`` unwrapped), shape ``(3,)``.

        Raises:
            ValueError: for a non-periodic gait, or if a non-integer number of periods was
                simulated.
        """
        return self.cycle_displacements(_where="net_displacement")[0]
