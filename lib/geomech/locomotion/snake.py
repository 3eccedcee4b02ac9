r"""The N-link kinematic snake: frames, Jacobians, Pfaffian constraints, the local connection.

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
zero on the diagonal ``a1 = a2`` (the snake lies on a circular arc). For ``N`` links (all
tested): ``D``, the determinant of the axle lines' coordinates, does not depend on the body
link, only on the joints from the first to the last wheeled link; it vanishes at the straight
shape of every snake and wherever the wheeled links are parallel, at every arc shape (links
that are chords of one circle, ``alpha_i = +-(asin(L_i/2R) + asin(L_{i+1}/2R))``: the axles
meet at its centre), and ``D(-alpha) = -D(alpha)``, so a gait with ``alpha(t + T/2) = -alpha(t)``
(a zero-mean serpenoid) meets ``D = 0`` at least twice a period. Where a gait crosses ``D = 0``
with a shape velocity the axles allow (the paper's gait does: ``alpha_dot_1 + alpha_dot_2 = 0``
on the diagonal) the numerator vanishes too and the motion stays finite: the reconstruction
(:mod:`geomech.locomotion.reconstruction`, behind :meth:`KinematicSnake.simulate`) takes the
limit; elsewhere (generically) the motion is infinite and it raises;
:func:`~geomech.locomotion.reconstruction.check_gait` tells the two apart beforehand.
``convention="hatton"`` switches :meth:`KinematicSnake.connection` and ``body_velocity`` to
Hatton and Choset's convention.
"""

from __future__ import annotations

import math

import numpy as np

from geomech.validation import as_array, broadcast_batch, is_real_number, require_se2
from geomech.locomotion.hatton import connection_to_hatton, shape_from_hatton
from geomech.se2 import SE2

__all__ = ["KinematicSnake"]

# connection(): |D| below this (relative to the length scale) counts as exactly singular.
_SINGULAR_REL = 1e-13


def _hatton(convention, where: str) -> bool:
    """Whether ``convention`` is ``"hatton"`` (``"paper"``: False); anything else is refused."""
    if not isinstance(convention, str) or convention not in ("paper", "hatton"):
        raise ValueError(f"KinematicSnake.{where}: argument 'convention' must be 'paper' or 'hatton', got {convention!r}")
    return convention == "hatton"


def _translation(a) -> SE2:
    """``T(a)``: the translation by ``a`` along ``x``."""
    a = np.asarray(a, dtype=float)
    return SE2.from_xy_theta(a, np.zeros_like(a), np.zeros_like(a))


def _cross(u, v) -> tuple:
    """``u x v`` for 3-vectors given as triples of arrays (the component formulas)."""
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _cramer(rows) -> tuple:
    r"""Cramer's rule for ``omega_xi xi = b``: the adjugate's columns and ``D = det omega_xi``.

    With the rows ``r0, r1, r2`` of ``omega_xi`` (triples of arrays), the adjugate's columns are
    ``r1 x r2, r2 x r0, r0 x r1``, so ``omega_xi adj = D I`` with ``D = r0 . (r1 x r2)``, and
    ``xi = adj b / D``.
    """
    r0, r1, r2 = rows
    columns = (_cross(r1, r2), _cross(r2, r0), _cross(r0, r1))
    return columns, r0[0] * columns[0][0] + r0[1] * columns[0][1] + r0[2] * columns[0][2]


def _adjugate_times(columns, b) -> list:
    """``adj(omega_xi) @ b``, ``b`` given per constraint row (an array, or None for zero): its three components."""
    terms = [(column, bk) for column, bk in zip(columns, b) if bk is not None]
    if not terms:  # a joint outside the wheeled links moves none of them
        return [np.zeros(np.shape(columns[0][0]))] * 3
    return [sum(column[i] * bk for column, bk in terms) for i in range(3)]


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
        longest = float(lengths.max())
        self._scale = 0.5 * float(np.mean(lengths / longest)) * longest  # no overflow for huge links
        # the same snake measured in units of the length scale: the connection, D and the
        # Pfaffian rows are computed on it and rescaled, so that no intermediate over- or
        # underflows for links of any length (A is invariant under scaling up to its units)
        self._unit_lengths = lengths / self._scale

    @classmethod
    def paper(cls, L: float = 1.0) -> "KinematicSnake":
        """The paper's symmetric three-link snake: equal lengths ``L``, body on link 2, three wheels."""
        if not is_real_number(L) or not math.isfinite(L) or L <= 0:
            raise ValueError(f"KinematicSnake.paper: argument 'L' must be a positive number, got {L!r}")
        return cls([float(L)] * 3)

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
    def length_scale(self) -> float:
        """The mean half-length ``mean(L)/2``: the unit of the relative tolerances on ``D``.

        Example:
            >>> KinematicSnake([1.0, 2.0, 3.0]).length_scale
            1.0
        """
        return self._scale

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

    def _joint_transforms(self, alpha: np.ndarray, L: np.ndarray) -> list:
        """``K_i = T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` with ``g_i = g_{i+1} K_i`` (joints 1..N-1).

        Multiplied out: the rotation ``alpha_i`` with translation
        ``(L_{i+1}/2 + (L_i/2) cos alpha_i, (L_i/2) sin alpha_i)``.
        """
        return [
            SE2.from_xy_theta(0.5 * L[i] + 0.5 * L[i - 1] * np.cos(alpha[..., i - 1]),
                              0.5 * L[i - 1] * np.sin(alpha[..., i - 1]), alpha[..., i - 1])
            for i in range(1, self._n)
        ]

    def _chain(self, a: np.ndarray, L=None) -> tuple:
        r"""``(theta, cos theta, sin theta, x, y)`` of the links in the body frame (lists over the links).

        The joint rule ``g_i = g_{i+1} T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` multiplied out, outward
        from ``theta_b = 0``, ``p_b = 0``, with ``e(theta) = (cos theta, sin theta)``: in front of
        the body ``theta_i = theta_{i+1} + alpha_i``, ``p_i = p_{i+1} + (L_{i+1}/2) e(theta_{i+1}) +
        (L_i/2) e(theta_i)``; behind it the same with ``i - 1`` for ``i + 1`` and minus signs. The
        centres ``p_i = (x_i, y_i)`` only if the lengths ``L`` are given.
        """
        n, b = self._n, self._body
        zero = np.zeros(a.shape[:-1])
        theta, c, s, x, y = ([zero] * n for _ in range(5))
        c[b - 1] = zero + 1.0
        for i in [*range(b - 1, 0, -1), *range(b + 1, n + 1)]:
            k, m = i - 1, (i if i < b else i - 2)  # indices of link i and of its neighbour towards the body
            sign = 1.0 if i < b else -1.0
            theta[k] = theta[m] + sign * a[..., min(k, m)]  # joint min(k, m) + 1 joins the two
            c[k], s[k] = np.cos(theta[k]), np.sin(theta[k])
            if L is not None:
                x[k] = x[m] + sign * 0.5 * L[m] * c[m] + sign * 0.5 * L[k] * c[k]
                y[k] = y[m] + sign * 0.5 * L[m] * s[m] + sign * 0.5 * L[k] * s[k]
        return theta, c, s, x, y

    def relative_link_poses(self, alpha) -> SE2:
        r"""The pose of every link centre ``g_i`` in the body frame ``g_b``.

        Built from the joint rule ``g_i = g_{i+1} T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` outward
        from the body link (paper eqs. (101)-(107), (A17)-(A30) with ``g_2 = e``).

        Args:
            alpha: joint angles, shape ``(..., N - 1)``.

        Returns:
            ``SE2`` of batch shape ``(..., N)``.
        """
        theta, _, _, x, y = self._chain(self._shape(alpha, "relative_link_poses"), self._lengths)
        return SE2.from_xy_theta(np.stack(x, axis=-1), np.stack(y, axis=-1), np.stack(theta, axis=-1))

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
        require_se2(g_body, "g_body", where="KinematicSnake.link_poses")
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
            out[f"h{i}"] = gi @ _translation(half)
            out[f"g{i}"] = gi
            out[f"f{i}"] = gi @ _translation(-half)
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
        a, L, n, b = self._shape(alpha, "body_jacobians"), self._lengths, self._n, self._body
        K = self._joint_transforms(a, L)
        J = np.zeros(a.shape[:-1] + (n, 3, n + 2))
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
    def pfaffian(self, alpha) -> np.ndarray:
        r"""The no-lateral-slip constraints ``omega(alpha) @ [xi; alpha_dot] = 0`` (paper eq. (118)).

        One row per wheeled link: the ``y`` row of its Jacobian (the wheel at the centre of
        link ``i`` has its axle along the link's ``y`` axis, so ``xi_i^y = 0``). A row is
        ``(-sin, cos, m | k_1 .. k_{N-1})``: the entries from ``xi_theta`` on are lengths.

        Args:
            alpha: joint angles ``(..., N - 1)``.

        Returns:
            shape ``(..., n_wheels, N + 2)``; ``(..., N, N + 2)`` with the default wheels.
        """
        xi_rows, alpha_rows = self._unit_rows(self._shape(alpha, "pfaffian"))
        zero = np.zeros(xi_rows[0][0].shape)
        rows = np.stack([np.stack([*r, *(zero + k.get(j, 0.0) for j in range(self.n_joints))], axis=-1)
                         for r, k in zip(xi_rows, alpha_rows)], axis=-2)
        rows[..., 2:] *= self._scale
        return rows

    def _unit_rows(self, a: np.ndarray) -> tuple[list, list]:
        r"""The Pfaffian rows of this snake in units of :attr:`length_scale`, entry by entry.

        The wheel of link ``i`` (heading ``theta_i``, centre ``p_i``, axle ``(-sin, cos)(theta_i)``)
        forbids any velocity of ``p_i`` along its axle. A body twist ``(v, omega)`` moves ``p_i``
        with ``v + omega (-p_y, p_x)``; joint ``j`` between link ``i`` and the body turns link ``i``
        about the joint's point ``q_j`` at rate ``+alpha_dot_j`` (in front of the body) or
        ``-alpha_dot_j`` (behind it). Along the axle that gives the row

            (-sin theta_i, cos theta_i, m_i = p_i . e_i | k_j = +-(p_i - q_j) . e_i),   e_i = e(theta_i)

        (``k_j = 0`` for joints not between link ``i`` and the body; the ``y`` row of
        :meth:`body_jacobians`, tested), both projections onto link ``i`` of the chain towards the
        body: ``k_j = L_i/2 + sum_m L_m cos(theta_m - theta_i)`` over the links between link ``i``
        and joint ``j``, ``m_i = +-(the same up to the body link + (L_b/2) cos(theta_b - theta_i))``.
        Per wheel: ``(-sin, cos, m)`` and a dict ``{joint index: k_j}`` of the nonzero ``k_j``.
        """
        _, c, s, _, _ = self._chain(a)
        L, body = self._unit_lengths, self._body - 1
        xi_rows, alpha_rows = [], []
        for w in (i - 1 for i in self._wheels):
            step = 1 if w < body else -1  # towards the body link
            lever, k = 0.5 * L[w], {}
            if w != body:
                k[min(w, w + step)] = lever  # the joint at link i's own end
            for link in range(w + step, body, step):  # the links in between: + L_m cos(theta_m - theta_i)
                lever = lever + L[link] * (c[link] * c[w] + s[link] * s[w])
                k[min(link, link + step)] = lever
            m = 0.0 * c[w] if w == body else step * (lever + 0.5 * L[body] * (c[body] * c[w] + s[body] * s[w]))
            xi_rows.append((-s[w], c[w], m))
            alpha_rows.append(k)
        return xi_rows, alpha_rows

    def _unit_parts(self, a: np.ndarray, where: str) -> tuple:
        """``(adjugate columns, alpha rows, D)`` of Cramer's rule, in units of :attr:`length_scale`."""
        self._require_connection(where)
        xi_rows, alpha_rows = self._unit_rows(a)
        columns, det = _cramer(xi_rows)
        return columns, alpha_rows, det

    def _unit_velocity(self, a: np.ndarray, ad: np.ndarray, where: str) -> tuple:
        """``(adj(omega_xi) b, D)`` with ``b = -omega_alpha alpha_dot``, in units of :attr:`length_scale`."""
        columns, alpha_rows, det = self._unit_parts(a, where)
        b = [-sum(kj * ad[..., j] for j, kj in k.items()) if k else None for k in alpha_rows]
        return _adjugate_times(columns, b), det

    def _numerator(self, columns, alpha_rows) -> list:
        """The three rows of ``-adj(omega_xi) omega_alpha``, column by column: shapes ``(..., N - 1)``."""
        by_column = [_adjugate_times(columns, [-k[j] if j in k else None for k in alpha_rows]) for j in range(self.n_joints)]
        return [np.stack([column[i] for column in by_column], axis=-1) for i in range(3)]

    def _rescaled(self, where: str, rows, det: np.ndarray, axis: int) -> tuple:
        """The numerator's rows stacked at ``axis`` and ``D``, in the snake's units (lengths squared, lengths)."""
        s = self._scale
        if not np.finfo(float).tiny <= s * s <= np.finfo(float).max:
            raise ValueError(
                f"KinematicSnake.{where}: the numerator scales as length_scale**2 = {s:.3g}**2, "
                "outside the float64 range; use connection() or body_velocity(), which are invariant under scaling"
            )
        return np.stack([s * s * rows[0], s * s * rows[1], s * rows[2]], axis=axis), s * det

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
        The numerator's ``x`` and ``y`` rows are lengths squared, its ``theta`` row a length.

        Args:
            alpha: joint angles ``(..., N - 1)``.

        Returns:
            ``(numerator, D)`` of shapes ``(..., 3, N - 1)`` and ``(...)``.

        Raises:
            ValueError: if the numerator, of size ``length_scale**2``, is outside the range of
                float64 (links longer than about 1e154 or shorter than about 1e-154; the
                connection itself, :meth:`connection`, has no such limit).
        """
        columns, alpha_rows, det = self._unit_parts(self._shape(alpha, "connection_parts"), "connection_parts")
        return self._rescaled("connection_parts", self._numerator(columns, alpha_rows), det, -2)

    def body_velocity_parts(self, alpha, alpha_dot) -> tuple[np.ndarray, np.ndarray]:
        r"""Numerator and denominator of the body velocity, ``xi = numerator / D``: shapes ``(..., 3)``, ``(...)``.

        Cramer's rule on ``omega_xi xi = b``, ``b = -omega_alpha alpha_dot``: ``numerator =
        adj(omega_xi) b = connection_parts(alpha)[0] @ alpha_dot``. Along a gait through ``D = 0``
        the body velocity has a finite limit exactly where it vanishes too (removable).
        ``alpha`` and ``alpha_dot``: ``(..., N - 1)``, broadcast.
        """
        a, ad = self._shape_and_rate(alpha, alpha_dot, "body_velocity_parts")
        return self._rescaled("body_velocity_parts", *self._unit_velocity(a, ad, "body_velocity_parts"), -1)

    def constraint_determinant(self, alpha) -> np.ndarray:
        r"""``D(alpha) = det(omega_xi)``, the determinant of the constraints on the body velocity.

        For the paper's snake (equal lengths ``L``) it is ``(L/2)`` times the paper's ``D``
        of eq. (120): ``(L/2)(sin a1 - sin a2 + sin(a1 - a2))``. It vanishes exactly where
        the three wheel axles' lines are concurrent or parallel (it equals the determinant
        of the axle lines' coordinates ``[x_i^T, x_i . p_i]``); see the module docstring for
        where that happens.

        Args:
            alpha: joint angles ``(..., N - 1)``.

        Returns:
            shape ``(...)``, in units of length.
        """
        return self._scale * self._unit_parts(self._shape(alpha, "constraint_determinant"), "constraint_determinant")[2]

    def is_singular(self, alpha, tol: float = 1e-9) -> np.ndarray:
        r"""Whether ``|D(alpha)| <= tol * length_scale`` (for the paper's snake: ``|D_paper| <= tol``).

        Args:
            alpha: joint angles ``(..., N - 1)``.
            tol: relative tolerance.

        Returns:
            boolean array of shape ``(...)``.
        """
        if not is_real_number(tol) or not tol >= 0:
            raise ValueError(f"KinematicSnake.is_singular: argument 'tol' must be a non-negative number, got {tol!r}")
        return np.abs(self._unit_parts(self._shape(alpha, "is_singular"), "is_singular")[2]) <= tol

    def connection(self, alpha, singular: str = "raise", convention: str = "paper") -> np.ndarray:
        r"""The local connection ``A(alpha)`` with ``xi = A(alpha) alpha_dot`` (paper eq. (119)).

        ``A = -omega_xi^-1 omega_alpha``, solved by Cramer's rule for every shape of a grid
        at once. ``A`` has a pole on the singular set ``D = 0`` (:meth:`constraint_determinant`).
        Its ``x`` and ``y`` rows are lengths and scale with the snake, its ``theta`` row does
        not depend on the size.

        Args:
            alpha: joint angles ``(..., N - 1)``, in the given ``convention``.
            singular: ``"raise"`` (default): a ValueError if a shape is singular;
                ``"nan"``: return NaN there (explicit opt-in, e.g. for plotting a field on a
                grid that contains the diagonal).
            convention: ``"paper"`` (default), or ``"hatton"``: ``alpha`` in Hatton and Choset's
                rear-to-front order and their ``A_h``, ``xi = -A_h alpha_dot_h``, returned
                (:mod:`geomech.locomotion.hatton`'s converters applied inside).

        Returns:
            shape ``(..., 3, N - 1)``.

        Raises:
            ValueError: a singular shape with ``singular="raise"``, an unknown ``singular``
                or ``convention``, or a snake without exactly three wheels.
        """
        if not isinstance(singular, str) or singular not in ("raise", "nan"):
            raise ValueError(f"KinematicSnake.connection: argument 'singular' must be 'raise' or 'nan', got {singular!r}")
        hatton = _hatton(convention, "connection")
        a = self._shape(alpha, "connection")
        a = shape_from_hatton(a) if hatton else a
        columns, alpha_rows, det = self._unit_parts(a, "connection")
        bad = self._singular(a, det, "connection", hatton, "pass singular='nan' to mask them", singular == "nan")
        x, y, theta = self._numerator(columns, alpha_rows)
        with np.errstate(divide="ignore", invalid="ignore"):
            A = np.stack([self._scale * x, self._scale * y, theta], axis=-2) / det[..., None, None]
        A[bad] = 0.0
        A = connection_to_hatton(A) if hatton else A
        A[bad] = np.nan
        return A

    def _singular(self, a, det, where: str, hatton: bool, hint: str, allow: bool) -> np.ndarray:
        """The shapes with ``|D| <= 1e-13`` length scales; raise naming the first unless ``allow``."""
        bad = np.abs(det) <= _SINGULAR_REL
        if bad.any() and not allow:
            first = (a[bad][0] if a.ndim > 1 else a)[::-1 if hatton else 1]
            raise ValueError(
                f"KinematicSnake.{where}: argument 'alpha' contains {int(np.count_nonzero(bad))} shape(s) on the "
                f"singular set D = 0 (first: alpha = {np.round(first, 12).tolist()}), where the wheel axles are "
                f"concurrent or parallel and A(alpha) is infinite; {hint}"
            )
        return bad

    def _shape_and_rate(self, alpha, alpha_dot, where: str) -> tuple[np.ndarray, np.ndarray]:
        """``alpha`` and ``alpha_dot`` checked and broadcast to one batch shape."""
        a, ad = self._shape(alpha, where), self._shape(alpha_dot, where, "alpha_dot")
        if a.shape == ad.shape:
            return a, ad
        shape = broadcast_batch({"alpha": a.shape[:-1], "alpha_dot": ad.shape[:-1]}, where=f"KinematicSnake.{where}")
        return np.broadcast_to(a, shape + a.shape[-1:]), np.broadcast_to(ad, shape + ad.shape[-1:])

    def body_velocity(self, alpha, alpha_dot, convention: str = "paper") -> np.ndarray:
        r"""``xi = A(alpha) alpha_dot`` (paper eq. (119)), shape ``(..., 3)``.

        On the singular set the body velocity is not determined by ``(alpha, alpha_dot)``
        alone (either infinite or, for a compatible ``alpha_dot``, any rotation about the
        axles' common point), so a singular shape raises; along a gait,
        :meth:`simulate` takes the limit.

        Args:
            alpha: joint angles ``(..., N - 1)``, in the given ``convention``.
            alpha_dot: joint rates ``(..., N - 1)``, in the same convention.
            convention: ``"paper"`` (default) or ``"hatton"`` (shapes and rates in Hatton and
                Choset's order, as for :meth:`connection`); ``xi`` is the same in both.
        """
        where = "body_velocity"
        hatton = _hatton(convention, where)
        a, ad = self._shape_and_rate(alpha, alpha_dot, where)
        a, ad = (shape_from_hatton(a), shape_from_hatton(ad)) if hatton else (a, ad)
        (x, y, theta), det = self._unit_velocity(a, ad, where)
        self._singular(a, det, where, hatton, "along a gait, simulate() takes the limit", False)
        return np.stack([self._scale * x / det, self._scale * y / det, theta / det], axis=-1)

    # ------------------------------------------------------------------ motion
    def simulate(self, gait, periods=1, steps_per_period=None, g0=None, *, t0=0.0, duration=None, steps=None):
        """The motion along a gait: :func:`geomech.locomotion.reconstruction.simulate` for this snake.

        Example:
            >>> import geomech
            >>> KinematicSnake.paper().simulate(geomech.paper_gait(), steps_per_period=64).net_displacement().shape
            (3,)
        """
        from geomech.locomotion.reconstruction import simulate  # reconstruction imports this module

        return simulate(self, gait, periods, steps_per_period, g0, t0=t0, duration=duration, steps=steps)
