"""The lifted-actions explorer of the chapter "Lifted actions" (paper Sections 2.7, 2.9)."""

from __future__ import annotations

import numpy as np

from geomech_book.figures.lifted import (
    COLORS,
    DEFAULT_G,
    DEFAULT_G_DOT,
    DEFAULT_H,
    VelocityGlyph,
)
from geomech.velocities import SIDES
from geomech_book.demos.lifted import velocities_before_after
from geomech_book.plotting import BODY_OUTLINE, draw_frame, new_axes
from geomech.se2 import SE2
from geomech_book.explorers.base import Explorer, axes_content

__all__ = ["LiftedActionsExplorer"]

_SYMBOL = {"left": "hg", "right": "gh"}
_LIFT = {"left": r"T_gL_h\,\dot g", "right": r"T_gR_h\,\dot g"}
#: (model key, row label of the table)
# Plain text, not mathtext: matplotlib re-parses mathtext on every draw (~10 ms a string),
# and the widget redraws on every slider move.
_ROWS = (("g_dot", "coordinate velocity ġ"), ("body", "body velocity ξᵇ"),
         ("spatial", "spatial velocity ξˢ"))


def _fmt(vec) -> str:
    return "(" + ", ".join(f"{float(c):+.2f}" for c in vec) + ")"


class LiftedActionsExplorer(Explorer):
    r"""A moving body transported by the left or the right action, with its velocity.

    Sliders set the body's pose ``g = (x, y, theta)``, its coordinate velocity
    ``g_dot = (x_dot, y_dot, theta_dot)`` and the acting element ``h = (u, v, beta)``; a
    toggle (``action_control``, values ``"left"`` and ``"right"``) chooses the transport:

    * ``"left"``: the body ``h g`` with velocity ``T_gL_h g_dot`` (paper eqs. (22), (24),
      (51), (64)); the body velocity is preserved (eqs. (52)-(54));
    * ``"right"``: the body ``g h`` with velocity ``T_gR_h g_dot`` (eqs. (23), (25), (79),
      (84)); the spatial velocity is preserved (eqs. (67)-(69)).

    The figure draws ``g`` (blue) and the transported body (vermillion for ``h g``, purple for
    ``g h``), each with its velocity: an arrow from the frame's origin along
    ``(x_dot, y_dot)`` and an arc of angle ``theta_dot`` (both over 1 s). At the world origin
    it draws the linear part of the spatial velocity of each motion (thin arrows: the velocity
    of the body point passing through the origin), and under the plot a table (``table``) of
    ``g_dot``, ``xi_b`` and ``xi_s`` before and after, marking the one that is preserved.
    ``model()`` returns the numbers drawn.

    ``set(action="right", beta=1.0)`` changes the toggle and sliders at once; sliders clamp
    out-of-range values (reported in ``status``), and an unknown action raises ``ValueError``.

    Example:
        >>> ex = LiftedActionsExplorer()
        >>> ex.set(action="right", beta=1.0)
        {'beta': 1.0, 'action': 'right'}
        >>> m = ex.model()
        >>> m["preserved"], bool(np.allclose(m["after"]["spatial"], m["before"]["spatial"]))
        ('spatial', True)
    """

    PARAMETERS = {
        "x": ("g: x", -3.0, 3.0, 0.05, DEFAULT_G[0]),
        "y": ("g: y", -3.0, 3.0, 0.05, DEFAULT_G[1]),
        "theta": ("g: θ (rad)", -np.pi, np.pi, 0.01, DEFAULT_G[2]),
        "x_dot": ("ġ: ẋ", -2.0, 2.0, 0.05, DEFAULT_G_DOT[0]),
        "y_dot": ("ġ: ẏ", -2.0, 2.0, 0.05, DEFAULT_G_DOT[1]),
        "theta_dot": ("ġ: θ̇ (rad/s)", -2.0, 2.0, 0.05, DEFAULT_G_DOT[2]),
        "u": ("h: u", -3.0, 3.0, 0.05, DEFAULT_H[0]),
        "v": ("h: v", -3.0, 3.0, 0.05, DEFAULT_H[1]),
        "beta": ("h: β (rad)", -np.pi, np.pi, 0.01, DEFAULT_H[2]),
    }
    LIMITS = (-4.5, 4.5, -4.5, 4.5)

    def __init__(self, action: str = "left", **defaults):
        self._initial_action = self._check_action(action, "LiftedActionsExplorer")
        super().__init__(**defaults)

    @staticmethod
    def _check_action(action, where: str) -> str:
        if action not in SIDES:
            raise ValueError(f"{where}: parameter 'action' must be 'left' or 'right', got {action!r}")
        return action

    # ------------------------------------------------------------------ controls
    def _layout_controls(self, W):
        self.action_control = W.ToggleButtons(
            options=[("left: h g, T_gL_h ġ", "left"), ("right: g h, T_gR_h ġ", "right")],
            value=self._initial_action, description="transport by",
            style={"description_width": "initial"},
        )
        self.action_control.observe(self._on_change, names="value")
        c = self.controls
        columns = W.HBox([
            W.VBox([W.HTML("<b>pose g</b>"), c["x"], c["y"], c["theta"]]),
            W.VBox([W.HTML("<b>velocity ġ</b>"), c["x_dot"], c["y_dot"], c["theta_dot"]]),
            W.VBox([W.HTML("<b>acting element h</b>"), c["u"], c["v"], c["beta"]]),
        ])
        return W.VBox([self.action_control, columns])

    @property
    def action(self) -> str:
        """The current transport, ``"left"`` or ``"right"``."""
        return self.action_control.value

    def set(self, action: str | None = None, **values) -> dict:
        """Set the toggle (``action="left"`` or ``"right"``) and sliders, redrawing once.

        Slider values outside their range are clamped and reported in ``status`` (see
        :meth:`geomech_book.explorers.base.Explorer.set`).

        Returns:
            the values actually applied (with ``"action"`` if it was given).

        Raises:
            ValueError: if ``action`` is neither ``"left"`` nor ``"right"``, or a value is not
                finite.
            TypeError: for an unknown parameter.
        """
        where = f"{type(self).__name__}.set"
        others = {}
        if action is not None:
            self._check_action(action, where)
            others["action"] = (self.action_control, action)
        applied, notes = self._checked(values, where)
        self._apply(applied, notes, **others)
        if action is not None:
            applied["action"] = action
        return applied

    # ------------------------------------------------------------------ model
    def model(self) -> dict:
        """The quantities drawn, from :func:`geomech_book.demos.lifted.velocities_before_after`.

        Returns:
            ``{"action", "g", "g_dot", "h", "before", "after", "preserved"}``: ``before`` and
            ``after`` hold ``pose``, ``g_dot``, ``body`` and ``spatial``; ``preserved`` is
            ``"body"`` (left) or ``"spatial"`` (right).
        """
        p = self.values
        g = SE2.from_xy_theta(p["x"], p["y"], p["theta"])
        g_dot = np.array([p["x_dot"], p["y_dot"], p["theta_dot"]])
        h = SE2.from_xy_theta(p["u"], p["v"], p["beta"])
        out = velocities_before_after(g, g_dot, h, self.action)
        out.update(action=self.action, g=g, g_dot=g_dot, h=h)
        return out

    # ------------------------------------------------------------------ drawing
    def _build_figure(self):
        import matplotlib.pyplot as plt
        from matplotlib.patches import Polygon

        fig = plt.figure(figsize=(6.2, 7.6))
        plt.close(fig)  # displayed through the Output widget only
        ax = fig.add_axes([0.12, 0.27, 0.84, 0.68])
        new_axes(ax, limits=self.LIMITS)
        self.title = ax.set_title("")
        self.title.set_fontsize(11)
        ax.set_xlabel("x (world)")
        ax.set_ylabel("y (world)")
        draw_frame(ax, SE2.identity(), label="O", color="0.4", length=0.6)
        self._artists = {}
        for name, col in (("g", COLORS["g"]), ("moved", COLORS["left"]), ("h", COLORS["h"])):
            art = {}
            if name != "h":
                art["body"] = Polygon(BODY_OUTLINE, closed=True, facecolor=col, edgecolor=col,
                                      alpha=0.25, zorder=2)
                ax.add_patch(art["body"])
            (art["x_axis"],) = ax.plot([], [], color=col, lw=1.6, zorder=3)
            (art["y_axis"],) = ax.plot([], [], color=col, lw=1.6, ls="--", zorder=3)
            (art["origin"],) = ax.plot([], [], "o", color=col, ms=4, zorder=3)
            art["label"] = ax.text(0, 0, "" if name == "moved" else name, color=col,
                                   ha="center", va="center", fontsize=12, style="italic",
                                   zorder=4)
            if name != "h":
                art["velocity"] = VelocityGlyph(ax, col)
                # the linear part of the spatial velocity, drawn at the world origin
                art["spatial"] = VelocityGlyph(ax, col, lw=1.2, ls="--" if name == "moved" else "-",
                                               zorder=4)
            self._artists[name] = art
        (self._arm,) = ax.plot([], [], ls=":", lw=1.2, color=COLORS["right"], zorder=2)
        ax.text(0.02, 0.02, "thick arrow, arc: velocity of a frame's origin, angular velocity\n"
                "thin arrows at O: velocity of the body point passing through O",
                transform=ax.transAxes, fontsize=7.5, color="0.25", va="bottom",
                bbox=dict(facecolor="white", edgecolor="0.8", alpha=0.9))
        self.axes = ax

        tax = fig.add_axes([0.03, 0.02, 0.94, 0.15])
        tax.axis("off")
        tax.set_xlim(0, 1)
        tax.set_ylim(0, 1)
        self.table_axes = tax
        # a light-weight table: one text artist per cell (a matplotlib Table costs ~70 ms per
        # redraw); cell (row, col), row 0 the header, col 0 the row labels
        self.table = {}
        xs = (0.0, 0.38, 0.66, 0.91)
        for r in range(len(_ROWS) + 1):
            y = 0.86 - 0.27 * r
            for c, x in enumerate(xs):
                text = ""
                if r == 0:
                    text = ("", "before: at g", "after", "preserved?")[c]
                elif c == 0:
                    text = _ROWS[r - 1][1]
                self.table[(r, c)] = tax.text(
                    x, y, text, ha="left" if c == 0 else "center", va="center", fontsize=8.5,
                    family="monospace" if (r and c) else None,
                    fontweight="bold" if r == 0 else None, transform=tax.transAxes)
        for c in range(4):
            self.table[(0, c)].set_fontweight("bold")
        # the band behind the preserved row
        from matplotlib.patches import Rectangle

        self._band = Rectangle((-0.01, 0.0), 1.02, 0.24, transform=tax.transAxes,
                               facecolor="#DCEFFA", edgecolor="none", zorder=0)
        tax.add_patch(self._band)
        return fig

    def dynamic_artists(self) -> list:
        """The plot's content and title, and the table (the limits stay): blitted."""
        return [*axes_content(self.axes), self.title, *axes_content(self.table_axes)]

    def _set_frame(self, art, g: SE2, length: float = 0.6, label_at=(-0.25, -0.32)) -> None:
        o = g @ np.zeros(2)
        ex = g @ np.array([length, 0.0])
        ey = g @ np.array([0.0, length])
        if "body" in art:
            art["body"].set_xy(g @ BODY_OUTLINE)
        art["x_axis"].set_data([o[0], ex[0]], [o[1], ex[1]])
        art["y_axis"].set_data([o[0], ey[0]], [o[1], ey[1]])
        art["origin"].set_data([o[0]], [o[1]])
        art["label"].set_position(tuple(g @ np.array(label_at)))

    def _redraw(self):
        m = self.model()
        side = m["action"]
        col = COLORS[side]
        before, after = m["before"], m["after"]
        a_g, a_m, a_h = self._artists["g"], self._artists["moved"], self._artists["h"]
        self._set_frame(a_g, m["g"])
        self._set_frame(a_m, after["pose"])
        self._set_frame(a_h, m["h"], length=0.4, label_at=(-0.2, 0.3))
        for art in (a_m["body"], a_m["x_axis"], a_m["y_axis"], a_m["origin"], a_m["label"]):
            art.set_color(col)
        a_m["body"].set_alpha(0.25)
        a_m["label"].set_text(_SYMBOL[side])
        a_m["velocity"].set_color(col)
        a_m["spatial"].set_color(col)
        a_g["velocity"].set(m["g"], before["g_dot"])
        a_m["velocity"].set(after["pose"], after["g_dot"])
        a_g["spatial"].set_linear(np.zeros(2), before["spatial"][:2])
        a_m["spatial"].set_linear(np.zeros(2), after["spatial"][:2])
        for art in (a_g["spatial"], a_m["spatial"]):
            art.set_angular(np.zeros(2), 0.0, 0.0)
        # h: in the world for the left action; for the right action, the arm g -> g h
        for art in (a_h["x_axis"], a_h["y_axis"], a_h["origin"], a_h["label"]):
            art.set_visible(side == "left")
        arm = np.array([m["g"].translation(), after["pose"].translation()])
        self._arm.set_data(arm[:, 0], arm[:, 1])
        self._arm.set_visible(side == "right")
        self.title.set_text(
            f"${_SYMBOL[side]}$ with velocity ${_LIFT[side]}$: "
            + ("the body velocity is kept" if side == "left" else "the spatial velocity is kept")
        )
        cells = self.table
        cells[(0, 2)].set_text(f"after: at {_SYMBOL[side]}")
        for row, (key, _) in enumerate(_ROWS, start=1):
            cells[(row, 1)].set_text(_fmt(before[key]))
            cells[(row, 2)].set_text(_fmt(after[key]))
            same = bool(np.allclose(before[key], after[key], atol=1e-9))
            cells[(row, 3)].set_text("yes" if same else "no")
            if key == m["preserved"]:
                self._band.set_y(0.86 - 0.27 * row - 0.12)
