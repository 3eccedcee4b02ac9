"""The explorers of the chapter "Configuration spaces and manifolds".

* :class:`ArmTorusExplorer`: the two joint angles of a planar arm move a point on the torus
  ``T^2`` (arm, angle chart and embedded torus side by side).
* :class:`TorusCurveExplorer`: a closed curve of ``T^2`` with winding numbers ``(p, q)`` and
  its tangent vector at a chosen parameter ``t``, in the chart and on the embedded torus.
"""

from __future__ import annotations

import numpy as np

from geomech_book import manifolds
from geomech_book.demos import manifolds as manifold_demos
from geomech_book.plotting import OKABE_ITO
from geomech_book.plotting3d import add_3d_axes, split_visible
from geomech_book.figures.manifolds import AZIM, ELEV, MAJOR, MINOR, draw_torus, style_torus_axes
from geomech_book.explorers.base import Explorer

__all__ = ["ArmTorusExplorer", "TorusCurveExplorer", "arrow_polyline"]

#: Colours: joint 1 / theta_1, joint 2 / theta_2, the configuration point.
C1, C2, CP = OKABE_ITO["blue"], OKABE_ITO["vermillion"], OKABE_ITO["black"]


def _torus_normals(q):
    return manifolds.torus_normal(q, MAJOR, MINOR)


def _square_axes(ax, title):
    ax.set_xlim(-np.pi, np.pi)
    ax.set_ylim(-np.pi, np.pi)
    ax.set_aspect("equal")
    ticks = [-np.pi, -np.pi / 2, 0, np.pi / 2, np.pi]
    labels = ["−π", "−π/2", "0", "π/2", "π"]  # plain text: no mathtext to parse on each redraw
    ax.set_xticks(ticks, labels)
    ax.set_yticks(ticks, labels)
    ax.set_xlabel("θ₁", fontsize=12)
    ax.set_ylabel("θ₂", fontsize=12)
    ax.tick_params(labelsize=11)
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_title(title, fontsize=12)


class ArmTorusExplorer(Explorer):
    r"""A planar two-link arm and its configuration ``(theta_1, theta_2)`` as a point of ``T^2``.

    Three panels: the arm (link 1 blue, link 2 vermillion); the angle chart, the square
    ``[-pi, pi]^2`` whose opposite edges are the same configurations; and the embedded torus
    :func:`geomech_book.manifolds.torus_point`, with the point ``E(theta_1, theta_2)`` and the two
    coordinate circles through it (``theta_2`` fixed in blue: joint 1 turns; ``theta_1``
    fixed in vermillion: joint 2 turns). On the torus, parts facing away from the viewer are
    dashed and a hidden point is drawn hollow (:func:`geomech_book.plotting3d.split_visible`).
    ``model()`` returns what is drawn.

    Example:
        >>> ex = ArmTorusExplorer()
        >>> ex.set(theta1=np.pi / 2)
        {'theta1': 1.5707963267948966}
        >>> np.round(ex.model()["torus_point"], 6) + 0.0   # (R + r cos t2)(cos t1, sin t1), r sin t2
        array([0.      , 2.289886, 0.745631])
    """

    PARAMETERS = {
        "theta1": ("joint 1: θ₁ (rad)", -np.pi, np.pi, 0.01, 0.6),
        "theta2": ("joint 2: θ₂ (rad)", -np.pi, np.pi, 0.01, 1.2),
    }
    ARM = manifold_demos.TwoLinkArm(1.0, 0.7)
    N_CIRCLE = 73

    def model(self) -> dict:
        """``q``; the arm's ``joints`` (base, elbow, tip); the ``torus_point`` and whether it
        is ``point_visible``; the two ``circles`` through it (``"theta2 fixed"`` and
        ``"theta1 fixed"``, each ``(N, 3)``) with their ``circle_visible`` masks."""
        v = self.values
        q = np.array([v["theta1"], v["theta2"]])
        s = np.linspace(-np.pi, np.pi, self.N_CIRCLE)
        ones = np.ones_like(s)
        qs = {"theta2 fixed": np.stack([s, q[1] * ones], -1), "theta1 fixed": np.stack([q[0] * ones, s], -1)}
        circles, visible = {}, {}
        for name, qq in qs.items():
            circles[name] = manifolds.torus_point(qq, MAJOR, MINOR)
            visible[name] = split_visible(circles[name], _torus_normals(qq), ELEV, AZIM)[2]
        return {
            "q": q,
            "joints": self.ARM.joint_positions(q),
            "torus_point": manifolds.torus_point(q, MAJOR, MINOR),
            "point_visible": bool(split_visible(manifolds.torus_point(q[None], MAJOR, MINOR), _torus_normals(q[None]),
                                                ELEV, AZIM)[2][0]),
            "circles": circles,
            "circle_visible": visible,
        }

    def frame(self, **values):
        """Set parameters and redraw ``figure`` in place, without refreshing the output
        widget: one frame of an animation (``matplotlib.animation.FuncAnimation``).

        Raises:
            TypeError: for an unknown parameter.
            ValueError: for a value outside a slider's range (animations must stay in range).
        """
        for name, value in values.items():
            if name not in self.controls:
                raise TypeError(f"{type(self).__name__}.frame: unknown parameter {name!r}; "
                                f"expected one of {sorted(self.controls)}")
            c = self.controls[name]
            if not (np.isfinite(value) and c.min <= value <= c.max):
                raise ValueError(f"{type(self).__name__}.frame: parameter {name!r} = {value!r} is outside "
                                 f"[{c.min:g}, {c.max:g}]")
        with self._hold():
            for name, value in values.items():
                self.controls[name].value = float(value)
        self._redraw()
        return self.figure

    def _build_figure(self):
        import matplotlib.pyplot as plt
        from matplotlib.ticker import MultipleLocator

        fig = plt.figure(figsize=(11.5, 4.2))
        plt.close(fig)
        ax_arm = fig.add_subplot(1, 3, 1)
        ax_sq = fig.add_subplot(1, 3, 2)
        ax_t = add_3d_axes(fig, 1, 3, 3)
        reach = self.ARM.l1 + self.ARM.l2 + 0.1
        ax_arm.set_xlim(-reach, reach)
        ax_arm.set_ylim(-reach, reach)
        ax_arm.set_aspect("equal")
        ax_arm.xaxis.set_major_locator(MultipleLocator(1.0))
        ax_arm.yaxis.set_major_locator(MultipleLocator(1.0))
        ax_arm.grid(True, lw=0.4, alpha=0.5)
        ax_arm.set_xlabel("x (world)", fontsize=12)
        ax_arm.set_ylabel("y (world)", fontsize=12)
        ax_arm.tick_params(labelsize=11)
        ax_arm.set_title("the arm in the plane", fontsize=12)
        a = {}
        (a["link1"],) = ax_arm.plot([], [], color=C1, lw=5, solid_capstyle="round", label="link 1, angle θ₁")
        (a["link2"],) = ax_arm.plot([], [], color=C2, lw=5, solid_capstyle="round", label="link 2, angle θ₂")
        (a["joints"],) = ax_arm.plot([], [], "o", color="white", mec="black", ms=7, zorder=4)
        (a["tip"],) = ax_arm.plot([], [], "s", color=CP, ms=5, zorder=4)
        ax_arm.legend(loc="lower left", fontsize=10)

        _square_axes(ax_sq, "the chart: angles (θ₁, θ₂)")
        (a["sq_h"],) = ax_sq.plot([-np.pi, np.pi], [0, 0], color=C1, lw=1.5)
        (a["sq_v"],) = ax_sq.plot([0, 0], [-np.pi, np.pi], color=C2, lw=1.5)
        (a["sq_point"],) = ax_sq.plot([], [], "o", color=CP, ms=8, zorder=4)

        draw_torus(ax_t)
        style_torus_axes(ax_t, title="the point E(θ₁, θ₂) on the torus T²")
        for key, col in (("circle1", C1), ("circle2", C2)):
            (a[key + "_front"],) = ax_t.plot([], [], [], color=col, lw=2, zorder=3)
            (a[key + "_back"],) = ax_t.plot([], [], [], color=col, lw=0.9, ls="--", zorder=2)
        (a["torus_point"],) = ax_t.plot([], [], [], "o", color=CP, mec=CP, ms=8, zorder=5)
        fig.tight_layout()
        self._artists = a
        self.axes = {"arm": ax_arm, "chart": ax_sq, "torus": ax_t}
        return fig

    def dynamic_artists(self) -> list:
        """Everything but the axes, the torus and the legend: blitted (see :meth:`~geomech_book.explorers.base.Explorer.render_png`)."""
        return list(self._artists.values())

    def _redraw(self):
        m = self.model()
        a = self._artists
        j = m["joints"]
        a["link1"].set_data(j[0:2, 0], j[0:2, 1])
        a["link2"].set_data(j[1:3, 0], j[1:3, 1])
        a["joints"].set_data(j[0:2, 0], j[0:2, 1])
        a["tip"].set_data(j[2:3, 0], j[2:3, 1])
        t1, t2 = m["q"]
        a["sq_h"].set_ydata([t2, t2])
        a["sq_v"].set_xdata([t1, t1])
        a["sq_point"].set_data([t1], [t2])
        for key, name in (("circle1", "theta2 fixed"), ("circle2", "theta1 fixed")):
            c = m["circles"][name]
            vis = m["circle_visible"][name]
            front, back = _split_by_mask(c, vis)
            a[key + "_front"].set_data_3d(front[:, 0], front[:, 1], front[:, 2])
            a[key + "_back"].set_data_3d(back[:, 0], back[:, 1], back[:, 2])
        p = m["torus_point"]
        a["torus_point"].set_data_3d([p[0]], [p[1]], [p[2]])
        a["torus_point"].set_markerfacecolor(CP if m["point_visible"] else "white")


def arrow_polyline(start, vector, normal, head: float = 0.25):
    """An arrow from ``start`` along ``vector`` as one polyline with NaN breaks, shape ``(8, 3)``.

    Rows: the shaft ``start, start + vector``; then the two strokes of the head, which lie in
    the plane orthogonal to ``normal`` (for a tangent vector: in the tangent plane). Row 1 is
    the arrow's tip.
    """
    P, V, n = (np.asarray(a, dtype=float) for a in (start, vector, normal))
    end = P + V
    length = float(np.linalg.norm(V))
    if length == 0.0:
        return np.array([P, end] + [[np.nan] * 3] * 6)
    d = V / length
    side = np.cross(n, d)
    h = min(head, 0.4 * length)
    left, right = end - h * d + 0.5 * h * side, end - h * d - 0.5 * h * side
    nan = [np.nan] * 3
    return np.array([P, end, nan, end, left, nan, end, right])


def _split_by_mask(points, visible):
    """Front and back polylines (NaN elsewhere, overlapping by one sample) from a visibility mask."""
    vis = np.asarray(visible, dtype=bool)
    gv, gh = vis.copy(), ~vis
    gv[1:] |= vis[:-1]
    gv[:-1] |= vis[1:]
    gh[1:] |= ~vis[:-1]
    gh[:-1] |= ~vis[1:]
    return np.where(gv[:, None], points, np.nan), np.where(gh[:, None], points, np.nan)


class TorusCurveExplorer(Explorer):
    r"""The closed curve ``x(t) = t (p, q)`` of ``T^2`` and its tangent vector at ``t``.

    Left: the curve in the angle chart (a straight line of slope ``q/p``, broken where it
    leaves the square and re-enters on the opposite side) with the tangent vector's
    components ``x'(t) = (p, q)``. Right: the curve ``E(x(t))`` on the embedded torus
    (hidden parts dashed) with the tangent vector ``DE(x(t)) (p, q)``
    (:class:`geomech_book.demos.manifolds.TorusLine`). Both arrows are drawn scaled by
    ``ARROW_SCALE``. ``model()`` returns what is drawn.
    """

    PARAMETERS = {
        "t": ("parameter t", 0.0, 2 * np.pi, 0.01, 0.9),
        "p": ("winding p (around the axis)", -3.0, 3.0, 1.0, 1.0),
        "q": ("winding q (around the tube)", -3.0, 3.0, 1.0, 2.0),
    }
    ARROW_SCALE = 0.35
    N_SAMPLES = 721

    def model(self) -> dict:
        """``line`` (a :class:`~geomech_book.demos.manifolds.TorusLine`), the chart ``coordinates``
        (wrapped) and ``velocity`` at ``t``, the ``point`` and ``tangent`` in ``R^3``, the
        sampled ``curve_chart`` (wrapped, NaN at the jumps) and ``curve_torus`` with its
        ``curve_visible`` mask, and ``point_visible``."""
        v = self.values
        line = manifold_demos.TorusLine((v["p"], v["q"]), major=MAJOR, minor=MINOR)
        ts = np.linspace(0.0, 2 * np.pi, self.N_SAMPLES)
        qs = line.coordinates(ts)
        x = line.coordinates(v["t"])
        return {
            "line": line,
            "t": v["t"],
            "coordinates": manifolds.wrap_angle(x),
            "velocity": line.velocity(v["t"]),
            "point": line.point(v["t"]),
            "tangent": line.tangent(v["t"]),
            "point_visible": bool(split_visible(line.point(v["t"])[None], _torus_normals(x[None]), ELEV, AZIM)[2][0]),
            "curve_chart": manifold_demos.wrap_polyline(qs),
            "curve_torus": line.point(ts),
            "curve_visible": split_visible(line.point(ts), _torus_normals(qs), ELEV, AZIM)[2],
        }

    def _layout_controls(self, W):
        c = self.controls
        return W.VBox([c["t"], W.HBox([c["p"], c["q"]])])

    def _build_figure(self):
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(10.5, 4.6))
        plt.close(fig)
        ax_sq = fig.add_subplot(1, 2, 1)
        ax_t = add_3d_axes(fig, 1, 2, 2)
        a = {}
        _square_axes(ax_sq, "")
        (a["sq_curve"],) = ax_sq.plot([], [], color=OKABE_ITO["blue"], lw=1.6)
        (a["sq_point"],) = ax_sq.plot([], [], "o", color=CP, ms=7, zorder=4)
        a["sq_arrow"] = ax_sq.quiver([0.0], [0.0], [0.0], [0.0], color=OKABE_ITO["vermillion"], angles="xy",
                                     scale_units="xy", scale=1.0, width=0.012, zorder=5)
        draw_torus(ax_t)
        style_torus_axes(ax_t)
        (a["curve_front"],) = ax_t.plot([], [], [], color=OKABE_ITO["blue"], lw=1.8, zorder=3)
        (a["curve_back"],) = ax_t.plot([], [], [], color=OKABE_ITO["blue"], lw=0.8, ls="--", zorder=2)
        (a["point"],) = ax_t.plot([], [], [], "o", color=CP, mec=CP, ms=7, zorder=5)
        (a["arrow"],) = ax_t.plot([], [], [], color=OKABE_ITO["vermillion"], lw=3, zorder=6)
        fig.tight_layout()
        self._artists = a
        self.axes = {"chart": ax_sq, "torus": ax_t}
        return fig

    def dynamic_artists(self) -> list:
        """The curve, point, arrows and the two titles: blitted (see :meth:`~geomech_book.explorers.base.Explorer.render_png`)."""
        return [*self._artists.values(), self.axes["chart"].title, self.axes["torus"].title]

    def _redraw(self):
        m = self.model()
        a = self._artists
        k = self.ARROW_SCALE
        c = m["curve_chart"]
        a["sq_curve"].set_data(c[:, 0], c[:, 1])
        x, v = m["coordinates"], m["velocity"]
        a["sq_point"].set_data([x[0]], [x[1]])
        a["sq_arrow"].set_offsets([x])
        a["sq_arrow"].set_UVC([k * v[0]], [k * v[1]])
        p_, q_ = m["line"].winding
        self.axes["chart"].set_title(
            f"chart: x(t) = t ({p_:g}, {q_:g}),  x′(t) = ({v[0]:g}, {v[1]:g})", fontsize=12)
        front, back = _split_by_mask(m["curve_torus"], m["curve_visible"])
        a["curve_front"].set_data_3d(front[:, 0], front[:, 1], front[:, 2])
        a["curve_back"].set_data_3d(back[:, 0], back[:, 1], back[:, 2])
        P, T = m["point"], m["tangent"]
        a["point"].set_data_3d([P[0]], [P[1]], [P[2]])
        a["point"].set_markerfacecolor(CP if m["point_visible"] else "white")
        A = arrow_polyline(P, k * T, _torus_normals(m["coordinates"]))
        a["arrow"].set_data_3d(A[:, 0], A[:, 1], A[:, 2])
        self.axes["torus"].set_title(
            f"torus: d/dt E(x(t)) = DE x′(t) = ({T[0]:.2f}, {T[1]:.2f}, {T[2]:.2f})", fontsize=12,
            y=1.0)  # a fixed place: a 3-D axes left out of a draw would move an automatic one (blitting)
