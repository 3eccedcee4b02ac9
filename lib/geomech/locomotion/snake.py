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
zero on the diagonal ``a1 = a2`` (the snake lies on a circular arc). Along a gait that
crosses the diagonal with ``alpha_dot_1 + alpha_dot_2 = 0`` (the paper's gait does), the
numerator vanishes too and the motion stays finite: the reconstruction of the motion
(:mod:`geomech.locomotion.reconstruction`, behind :meth:`KinematicSnake.simulate`) takes the
limit; where the numerator does not vanish the motion is infinite and it raises.
"""

from __future__ import annotations

import math

import numpy as np

from geomech._validate import as_array, broadcast_batch, is_real_number, require_se2
from geomech.se2 import SE2

__all__ = ["KinematicSnake"]

# connection(): |D| below this (relative to the length scale) counts as exactly singular.
_SINGULAR_REL = 1e-13


def _translation(a) -> SE2:
    """``T(a)``: the translation by ``a`` along ``x``."""
    a = np.asarray(a, dtype=float)
    return SE2.from_xy_theta(a, np.zeros_like(a), np.zeros_like(a))


def _cramer(omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r"""Cramer's rule for ``omega_xi xi = -omega_alpha alpha_dot``: ``(numerator, D)``.

    With the rows ``r0, r1, r2`` of ``omega_xi`` (the first three columns of ``omega``), the
    adjugate's columns are the cross products ``r1 x r2, r2 x r0, r0 x r1``, so
    ``omega_xi adj(omega_xi) = D I`` with ``D = r0 . (r1 x r2)``, and
    ``A = numerator / D`` with ``numerator = -adj(omega_xi) omega_alpha``.

    Args:
        omega: three Pfaffian rows, shape ``(..., 3, N + 2)``.

    Returns:
        ``(numerator, D)`` of shapes ``(..., 3, N - 1)`` and ``(...)``.
    """
    r0, r1, r2 = omega[..., 0, :3], omega[..., 1, :3], omega[..., 2, :3]
    adjugate = np.stack([np.cross(r1, r2), np.cross(r2, r0), np.cross(r0, r1)], axis=-1)
    det = np.einsum("...i,...i->...", r0, adjugate[..., :, 0])
    return -adjugate @ omega[..., 3:], det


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

    def _link_centres(self, a: np.ndarray, L: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        r"""Headings ``(..., N)`` and centres ``(..., N, 2)`` of the links in the body frame.

        The joint rule ``g_i = g_{i+1} T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` multiplied out, with
        ``e(theta) = (cos theta, sin theta)``: in front of the body link
        ``theta_i = theta_{i+1} + alpha_i`` and ``p_i = p_{i+1} + (L_{i+1}/2) e(theta_{i+1}) + (L_i/2) e(theta_i)``;
        behind it ``theta_i = theta_{i-1} - alpha_{i-1}`` and
        ``p_i = p_{i-1} - (L_{i-1}/2) e(theta_{i-1}) - (L_i/2) e(theta_i)``; ``theta_b = 0``, ``p_b = 0``.
        """
        n, b = self._n, self._body
        theta = np.zeros(a.shape[:-1] + (n,))
        for i in range(b - 1, 0, -1):  # 1-based link i sits at index i - 1
            theta[..., i - 1] = theta[..., i] + a[..., i - 1]
        for i in range(b + 1, n + 1):
            theta[..., i - 1] = theta[..., i - 2] - a[..., i - 2]
        half = 0.5 * L[:, None] * np.stack([np.cos(theta), np.sin(theta)], axis=-1)  # (L_i/2) e(theta_i)
        p = np.zeros(theta.shape + (2,))
        for i in range(b - 1, 0, -1):
            p[..., i - 1, :] = p[..., i, :] + half[..., i, :] + half[..., i - 1, :]
        for i in range(b + 1, n + 1):
            p[..., i - 1, :] = p[..., i - 2, :] - half[..., i - 2, :] - half[..., i - 1, :]
        return theta, p

    def relative_link_poses(self, alpha) -> SE2:
        r"""The pose of every link centre ``g_i`` in the body frame ``g_b``.

        Built from the joint rule ``g_i = g_{i+1} T(L_{i+1}/2) R(alpha_i) T(L_i/2)`` outward
        from the body link (paper eqs. (101)-(107), (A17)-(A30) with ``g_2 = e``).

        Args:
            alpha: joint angles, shape ``(..., N - 1)``.

        Returns:
            ``SE2`` of batch shape ``(..., N)``.
        """
        theta, p = self._link_centres(self._shape(alpha, "relative_link_poses"), self._lengths)
        return SE2.from_xy_theta(p[..., 0], p[..., 1], theta)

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
        return self._jacobians(self._shape(alpha, "body_jacobians"), self._lengths)

    def _jacobians(self, a: np.ndarray, L: np.ndarray) -> np.ndarray:
        """:meth:`body_jacobians` for validated shapes ``a`` and link lengths ``L``."""
        K = self._joint_transforms(a, L)
        n, b = self._n, self._body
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
        rows = self._unit_pfaffian(self._shape(alpha, "pfaffian"))
        rows[..., 2:] *= self._scale
        return rows

    def _unit_pfaffian(self, a: np.ndarray) -> np.ndarray:
        r"""The Pfaffian rows of this snake measured in units of :attr:`length_scale`.

        The wheel of link ``i`` (heading ``theta_i``, centre ``p_i``, axle ``(-sin, cos)(theta_i)``)
        forbids any velocity of ``p_i`` along its axle. A body twist ``(v, omega)`` moves ``p_i``
        with ``v + omega (-p_y, p_x)``; joint ``j`` between link ``i`` and the body turns link ``i``
        about the joint's point ``q_j`` at rate ``+alpha_dot_j`` (in front of the body) or
        ``-alpha_dot_j`` (behind it). Along the axle that gives the row

            (-sin theta_i, cos theta_i, p_i . e_i | k_j = +-(p_i - q_j) . e_i),   e_i = e(theta_i)

        (``k_j = 0`` for joints not between link ``i`` and the body): the ``y`` row of
        :meth:`body_jacobians` for link ``i`` (tested).
        """
        theta, p = self._link_centres(a, self._unit_lengths)
        e = np.stack([np.cos(theta), np.sin(theta)], axis=-1)
        q = p[..., :-1, :] - 0.5 * self._unit_lengths[:-1, None] * e[..., :-1, :]  # joint j: rear end of link j
        rows = np.zeros(a.shape[:-1] + (len(self._wheels), self._n + 2))
        for r, i in enumerate(self._wheels):
            e_i, p_i = e[..., i - 1, :], p[..., i - 1, :]
            rows[..., r, 0], rows[..., r, 1] = -e_i[..., 1], e_i[..., 0]
            rows[..., r, 2] = np.einsum("...k,...k->...", p_i, e_i)
            joints = range(i, self._body) if i < self._body else range(self._body, i)
            sign = 1.0 if i < self._body else -1.0
            for j in joints:  # 1-based joint j at index j - 1
                rows[..., r, 3 + j - 1] = sign * np.einsum("...k,...k->...", p_i - q[..., j - 1, :], e_i)
        return rows

    def _unit_parts(self, alpha, where: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(alpha, numerator, D)`` of Cramer's rule in units of :attr:`length_scale`."""
        self._require_connection(where)
        a = self._shape(alpha, where)
        return (a,) + _cramer(self._unit_pfaffian(a))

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
        _, num, det = self._unit_parts(alpha, "connection_parts")
        s = self._scale
        if not np.finfo(float).tiny <= s * s <= np.finfo(float).max:
            raise ValueError(
                f"KinematicSnake.connection_parts: the numerator scales as length_scale**2 = {s:.3g}**2, "
                "outside the float64 range; use connection(), which is invariant under scaling"
            )
        return num * np.array([s * s, s * s, s])[:, None], s * det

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
        return self._scale * self._unit_parts(alpha, "constraint_determinant")[2]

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
        return np.abs(self._unit_parts(alpha, "is_singular")[2]) <= tol

    def connection(self, alpha, singular: str = "raise") -> np.ndarray:
        r"""The local connection ``A(alpha)`` with ``xi = A(alpha) alpha_dot`` (paper eq. (119)).

        ``A = -omega_xi^-1 omega_alpha``, solved by Cramer's rule for every shape of a grid
        at once. ``A`` has a pole on the singular set ``D = 0`` (:meth:`constraint_determinant`).
        Its ``x`` and ``y`` rows are lengths and scale with the snake, its ``theta`` row does
        not depend on the size.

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
        a, num, det = self._unit_parts(alpha, "connection")
        bad = np.abs(det) <= _SINGULAR_REL
        if bad.any() and singular == "raise":
            first = a[bad][0] if a.ndim > 1 else a
            raise ValueError(
                "KinematicSnake.connection: argument 'alpha' contains "
                f"{int(np.count_nonzero(bad))} shape(s) on the singular set D = 0 (first: "
                f"alpha = {np.round(first, 12).tolist()}), where the wheel axles are concurrent "
                "and A(alpha) is infinite; pass singular='nan' to mask them"
            )
        with np.errstate(divide="ignore", invalid="ignore"):
            A = num / det[..., None, None]
        A[bad] = np.nan
        return A * np.array([self._scale, self._scale, 1.0])[:, None]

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
