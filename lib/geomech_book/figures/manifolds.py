"""Figures of the chapter "Configuration spaces and manifolds": the paper's Figures 1-3, and the tangent bundle of the circle.

Every function returns a matplotlib ``Figure`` with the computed data attached as attributes
(``fig.point``, ``fig.coordinates``, ``fig.configurations``, ...), so that the tests can check
the drawing against the model.
"""

from __future__ import annotations

import numpy as np

from geomech_book import manifolds
from geomech_book.demos import manifolds as manifold_demos
from geomech_book.plotting import pyplot, OKABE_ITO
from geomech_book.plotting3d import (
    add_3d_axes,
    sort_facets_fast,
    sphere_mesh,
    split_visible,
    style_3d,
    tint,
    torus_mesh,
    view_direction,
)

__all__ = ["MAJOR", "MINOR", "ELEV", "AZIM", "style_torus_axes", "draw_torus", "figure1", "figure2", "figure3", "tangent_bundle_circle"]

BLUE, ORANGE, GREEN = OKABE_ITO["blue"], OKABE_ITO["orange"], OKABE_ITO["green"]
VERM, SKY, PURPLE = OKABE_ITO["vermillion"], OKABE_ITO["sky"], OKABE_ITO["purple"]

#: Radii of the torus drawn by the explorers and the chapter's figures.
MAJOR, MINOR = 2.0, 0.8
#: The fixed view of the 3-D torus panels (degrees).
ELEV, AZIM = 38.0, -60.0


def style_torus_axes(ax, major: float = MAJOR, minor: float = MINOR, title: str | None = None):
    """Equal aspect, fixed limits and the fixed view ``ELEV``, ``AZIM`` for a 3-D axes showing the torus."""
    style_3d(ax, major + minor, elev=ELEV, azim=AZIM, zoom=1.45, title=title)


def draw_torus(ax, major: float = MAJOR, minor: float = MINOR, color=OKABE_ITO["sky"]):
    """The torus as an opaque, lightly tinted, shaded surface (drawn first: ``zorder`` 0), its
    facets depth-sorted only when the view changes (:func:`~geomech_book.plotting3d.sort_facets_fast`)."""
    X, Y, Z = torus_mesh(36, 18, major, minor)
    return sort_facets_fast(ax.plot_surface(X, Y, Z, color=tint(color, 0.6), linewidth=0, antialiased=False,
                                            shade=True, zorder=0))


def _sphere_grid(n_lat=(-60, -30, 0, 30, 60), n_lon=8, m=121):
    """Latitude circles and meridians of S^2 as polylines in R^3 (poles excluded)."""
    s = np.linspace(-np.pi, np.pi, m)
    lats = [np.stack([np.cos(np.radians(a)) * np.cos(s), np.cos(np.radians(a)) * np.sin(s),
                      np.full_like(s, np.sin(np.radians(a)))], -1) for a in n_lat]
    phi = np.linspace(-np.pi / 2 + 0.02, np.pi / 2 - 0.02, m)
    lons = [np.stack([np.cos(phi) * np.cos(b), np.cos(phi) * np.sin(b), np.sin(phi)], -1)
            for b in np.linspace(-np.pi, np.pi, n_lon, endpoint=False)]
    return lats, lons


SPHERE_VIEW = (18.0, -55.0)


def _sphere_band(ax, lat_lo, lat_hi, color, amount=0.6, radius=1.0):
    X, Y, Z = sphere_mesh(48, max(2, int(abs(lat_hi - lat_lo) / 6)), (lat_lo, lat_hi), radius)
    return sort_facets_fast(ax.plot_surface(X, Y, Z, color=tint(color, amount), linewidth=0, antialiased=False,
                                            shade=False, zorder=0))


def _draw_on_sphere(ax, curve, view=SPHERE_VIEW, radius=1.0, **kw):
    """The visible part of a curve on the sphere (the hidden part is behind the opaque surface)."""
    front, _, _ = split_visible(curve, curve / np.linalg.norm(curve, axis=-1, keepdims=True), *view)
    kw.setdefault("zorder", 2)
    return ax.plot(*(radius * front).T, **kw)


def _style_sphere(ax, title=None, lim=1.0, view=SPHERE_VIEW, zoom=1.35):
    style_3d(ax, lim, elev=view[0], azim=view[1], zoom=zoom, title=title)


def figure1(point=(0.55, -0.25, 0.30), z_cut: float = 0.5):
    r"""Paper Figure 1, reproduced: the sphere ``S^2`` with two overlapping charts into ``R^2``.

    The charts are the stereographic projections restricted to the open caps
    ``U_N = {Z < z_cut}`` (projected from the north pole, image the disc of radius
    ``sqrt((1 + z_cut)/(1 - z_cut))``) and ``U_S = {Z > -z_cut}`` (from the south pole). Their
    overlap is the band ``|Z| < z_cut`` (green), whose images are annuli; the transition
    map ``sigma_S o sigma_N^{-1}: w -> w / |w|^2`` carries one annulus onto the other. A
    point ``P`` of the overlap and its coordinates in both charts are marked, and the
    latitude circles and meridians of the sphere are drawn with their images.

    Args:
        point: ``P``, a point of ``S^2`` with ``|Z| < z_cut`` (normalised to unit length).
        z_cut: height of the caps' boundaries, in ``(0, 1)``.

    Returns:
        the ``Figure``; ``fig.point`` is ``P``, ``fig.charts`` the two charts,
        ``fig.coordinates`` ``{"sigma_N": x_N, "sigma_S": x_S}``, ``fig.transition`` the
        transition map applied to ``x_N``, ``fig.disc_radius`` the radius of each image and
        ``fig.coordinate_markers`` the drawn markers of ``x_N`` and ``x_S``.
    """
    from matplotlib.patches import FancyArrowPatch

    from geomech.validation import as_array

    p = as_array(point, "point", (3,), where="figure1")
    if p.shape != (3,) or np.linalg.norm(p) == 0:
        raise ValueError("figure1: argument 'point' must be one nonzero 3-vector")
    p = p / np.linalg.norm(p)
    if not (isinstance(z_cut, (int, float)) and 0 < z_cut < 1):
        raise ValueError(f"figure1: argument 'z_cut' must be a number in (0, 1), got {z_cut!r}")
    if not abs(p[2]) < z_cut:
        raise ValueError(f"figure1: argument 'point' must lie in the overlap |Z| < z_cut = {z_cut:g}, got Z = {p[2]:.3g}")
    north, south = manifolds.sphere_atlas()
    xN, xS = north.coordinates(p), south.coordinates(p)
    rad = float(np.sqrt((1 + z_cut) / (1 - z_cut)))
    lat_cut = float(np.degrees(np.arcsin(z_cut)))

    plt = pyplot()
    fig = plt.figure(figsize=(11, 4.5))
    gs = fig.add_gridspec(1, 3, width_ratios=[1, 1.15, 1], left=0.07, right=0.93, top=0.88, bottom=0.2, wspace=0.3)
    ax_n = fig.add_subplot(gs[0])
    ax_s3 = add_3d_axes(fig, gs[1])
    ax_s = fig.add_subplot(gs[2])

    # the sphere: U_N only (blue), overlap (green), U_S only (orange)
    _sphere_band(ax_s3, -90, -lat_cut, BLUE)
    _sphere_band(ax_s3, -lat_cut, lat_cut, GREEN)
    _sphere_band(ax_s3, lat_cut, 90, ORANGE)
    lats, lons = _sphere_grid()
    for c in lats + lons:
        _draw_on_sphere(ax_s3, c, color="0.3", lw=0.6)
    d = view_direction(*SPHERE_VIEW)
    for z, name in ((1.0, "N"), (-1.0, "S")):
        hidden = z * d[2] < 0
        ax_s3.plot([0], [0], [z], "o", color="white" if hidden else "black", mec="black", ms=5, zorder=4)
        ax_s3.text(0, 0, 1.18 * z - 0.06, name + (" (behind)" if hidden else ""), ha="center", zorder=5, fontsize=11)
    ax_s3.plot([p[0]], [p[1]], [p[2]], "o", color=VERM, mec="black", ms=8, zorder=10)
    ax_s3.text(p[0] * 1.1, p[1] * 1.1, p[2] * 1.1 + 0.08, "P", color=VERM, fontsize=15, zorder=11)
    _style_sphere(ax_s3, title="the manifold $\\mathbb{S}^2$", zoom=1.25)

    fig.coordinate_markers = {}
    t = np.linspace(0, 2 * np.pi, 200)
    for ax, chart, x, col, name in ((ax_n, north, xN, BLUE, "sigma_N"), (ax_s, south, xS, ORANGE, "sigma_S")):
        ring = np.concatenate([rad * np.exp(1j * t), np.exp(-1j * t) / rad])
        ax.fill(ring.real, ring.imag, color=tint(GREEN, 0.6), lw=0)
        ax.fill(np.cos(t) / rad, np.sin(t) / rad, color=tint(col, 0.6), lw=0)
        ax.plot(rad * np.cos(t), rad * np.sin(t), color="black", lw=0.8, ls="--")
        for c in lats + lons:
            in_cap = (c[:, 2] < z_cut) if chart is north else (c[:, 2] > -z_cut)
            w = np.full((len(c), 2), np.nan)
            w[in_cap] = chart.coordinates(c[in_cap])
            ax.plot(w[:, 0], w[:, 1], color="0.3", lw=0.6)
        (marker,) = ax.plot([x[0]], [x[1]], "o", color=VERM, mec="black", ms=8, zorder=5)
        fig.coordinate_markers[name] = marker
        label = "\\sigma_N" if chart is north else "\\sigma_S"
        ax.annotate(f"${label}(P)$", xy=(x[0], x[1]), xytext=(6, 7), textcoords="offset points",
                    color=VERM, fontsize=12)
        lim = rad * 1.12
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.axhline(0, color="0.7", lw=0.5, zorder=0)
        ax.axvline(0, color="0.7", lw=0.5, zorder=0)
        ax.set_xlabel("$u$")
        ax.set_ylabel("$v$")
        region = "U_N" if chart is north else "U_S"
        ax.set_title(f"${label}({region}) \\subset \\mathbb{{R}}^2$,  ${label}(P) = ({x[0]:.2f}, {x[1]:.2f})$",
                     fontsize=12)
        if chart is south:
            ax.yaxis.tick_right()
            ax.yaxis.set_label_position("right")
    # the maps: sphere -> each plane, and the transition map between the planes
    for xy_a, xy_b, text, tx in (((0.43, 0.62), (0.32, 0.62), "$\\sigma_N$", 0.375),
                                 ((0.60, 0.62), (0.71, 0.62), "$\\sigma_S$", 0.655)):
        fig.add_artist(FancyArrowPatch(xy_a, xy_b, transform=fig.transFigure, arrowstyle="-|>",
                                       mutation_scale=14, color="black", lw=1.2))
        fig.text(tx, 0.65, text, ha="center", fontsize=14)
    fig.add_artist(FancyArrowPatch((0.2, 0.12), (0.84, 0.12), transform=fig.transFigure, arrowstyle="-|>",
                                   connectionstyle="arc3,rad=0.06", mutation_scale=14, color=GREEN, lw=1.5))
    fig.text(0.52, 0.02,
             "on the overlap (green): the transition map $\\sigma_S \\circ \\sigma_N^{-1}(w) = w / |w|^2$",
             ha="center", fontsize=12, color="black")
    fig.point = p
    fig.charts = (north, south)
    fig.coordinates = {"sigma_N": xN, "sigma_S": xS}
    fig.transition = manifolds.transition_map(north, south, xN)
    fig.disc_radius = rad
    return fig


def figure2(s: float = 0.9, theta: float = 2 * np.pi / 3, link_length: float = 1.0):
    r"""Paper Figure 2, reproduced: the configuration spaces (a) ``R^1`` and (b) ``S^1``.

    (a) A prismatic joint: a block sliding on a rail, its configuration the signed distance
    ``s`` of the block from a mark, a point of the line ``R^1``. (b) A revolute joint that
    turns all the way round: a link at the angle ``theta``, a point of the circle ``S^1``
    (``theta`` and ``theta + 2 pi`` are the same configuration).

    Returns:
        the ``Figure``; ``fig.configurations = {"prismatic": s, "revolute": theta}``,
        ``fig.points = {"R1": s, "S1": circle_point(theta)}``, ``fig.block_centre`` and
        ``fig.link_tip`` (the drawn mechanism).
    """
    from matplotlib.patches import Polygon, Rectangle

    for name, val in (("s", s), ("theta", theta), ("link_length", link_length)):
        if not isinstance(val, (int, float, np.floating)) or not np.isfinite(val):
            raise ValueError(f"figure2: argument {name!r} must be a finite number, got {val!r}")
    if not -1.8 <= s <= 1.8:
        raise ValueError(f"figure2: argument 's' must lie in [-1.8, 1.8] (the drawn rail), got {s!r}")
    if link_length <= 0:
        raise ValueError(f"figure2: argument 'link_length' must be positive, got {link_length!r}")
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.4), gridspec_kw={"height_ratios": [1.1, 1]})
    (ax_pm, ax_rm), (ax_ps, ax_rs) = axes

    # (a) prismatic joint
    ax_pm.add_patch(Rectangle((-2.2, -0.12), 4.4, 0.24, color="0.75"))
    ax_pm.plot([-2.2, 2.2], [0, 0], color="0.45", lw=0.8, ls="--")
    ax_pm.plot([0, 0], [-0.35, 0.35], color="black", lw=1.2)
    ax_pm.text(0, -0.55, "$s = 0$", ha="center", fontsize=11)
    block = Rectangle((s - 0.3, -0.25), 0.6, 0.5, color=BLUE, alpha=0.85)
    ax_pm.add_patch(block)
    ax_pm.annotate("", xy=(s, 0.55), xytext=(0, 0.55), arrowprops=dict(arrowstyle="->", color=VERM, lw=1.5))
    ax_pm.text(s / 2, 0.65, f"$s = {s:.2f}$", color=VERM, ha="center", fontsize=12)
    ax_pm.set_xlim(-2.4, 2.4)
    ax_pm.set_ylim(-1.0, 1.2)
    ax_pm.set_aspect("equal")
    ax_pm.set_axis_off()
    ax_pm.set_title("(a) prismatic joint: a block on a rail", fontsize=12)

    ax_ps.axhline(0, color="black", lw=1.2)
    for k in range(-2, 3):
        ax_ps.plot([k, k], [-0.06, 0.06], color="black", lw=1)
        ax_ps.text(k, -0.25, f"{k}", ha="center", fontsize=10)
    ax_ps.annotate("", xy=(2.4, 0), xytext=(2.25, 0), arrowprops=dict(arrowstyle="->", color="black"))
    (r1_marker,) = ax_ps.plot([s], [0], "o", color=VERM, ms=9, zorder=4)
    ax_ps.text(s, 0.2, "$s$", color=VERM, ha="center")
    ax_ps.set_xlim(-2.4, 2.4)
    ax_ps.set_ylim(-1.2, 1.2)
    ax_ps.set_aspect("equal")
    ax_ps.set_axis_off()
    ax_ps.set_title("its configuration space $\\mathbb{R}^1$", fontsize=12)

    # (b) revolute joint
    L = float(link_length)
    base = Polygon([[-0.25, -0.32], [0.25, -0.32], [0, 0]], closed=True, color="0.6")
    ax_rm.add_patch(base)
    ax_rm.plot([-0.4, 0.4], [-0.32, -0.32], color="0.3", lw=2)
    tip = L * np.array([np.cos(theta), np.sin(theta)])
    ax_rm.plot([0, tip[0]], [0, tip[1]], color=BLUE, lw=6, solid_capstyle="round")
    ax_rm.plot([0], [0], "o", color="white", mec="black", ms=9, zorder=4)
    ax_rm.plot([0, 0.6 * L], [0, 0], color="0.45", lw=0.8, ls="--")
    a = np.linspace(0, theta, 60)
    ax_rm.plot(0.35 * L * np.cos(a), 0.35 * L * np.sin(a), color=VERM, lw=1.3)
    ax_rm.text(0.45 * L * np.cos(theta / 2), 0.45 * L * np.sin(theta / 2), "$\\theta$", color=VERM, fontsize=13)
    ax_rm.set_xlim(-1.3 * L, 1.3 * L)
    ax_rm.set_ylim(-0.6 * L, 1.3 * L)
    ax_rm.set_aspect("equal")
    ax_rm.set_axis_off()
    ax_rm.set_title("(b) revolute joint: a link on a pin", fontsize=12)

    t = np.linspace(0, 2 * np.pi, 200)
    ax_rs.plot(np.cos(t), np.sin(t), color="black", lw=1.2)
    q = manifold_demos.circle_point(theta)
    (s1_marker,) = ax_rs.plot([q[0]], [q[1]], "o", color=VERM, ms=9, zorder=4)
    ax_rs.plot([0, q[0]], [0, q[1]], color="0.6", lw=0.8, ls=":")
    ax_rs.text(1.18 * q[0], 1.18 * q[1], "$\\theta$", color=VERM, ha="center", va="center")
    ax_rs.plot([1], [0], "|", color="black", ms=8)
    ax_rs.text(1.12, -0.12, "$0 \\equiv 2\\pi$", fontsize=10)
    ax_rs.set_xlim(-1.5, 1.5)
    ax_rs.set_ylim(-1.3, 1.3)
    ax_rs.set_aspect("equal")
    ax_rs.set_axis_off()
    ax_rs.set_title("its configuration space $\\mathbb{S}^1$", fontsize=12)
    fig.tight_layout()
    fig.configurations = {"prismatic": float(s), "revolute": float(theta)}
    fig.points = {"R1": float(s), "S1": q}
    fig.block_centre = np.array([block.get_x() + block.get_width() / 2, block.get_y() + block.get_height() / 2])
    fig.link_tip = tip
    fig.markers = {"R1": r1_marker, "S1": s1_marker}
    return fig


def figure3(cylinder=(0.6, 0.9), torus=(0.6, 1.2), sphere_latlon=(0.45, -0.5)):
    r"""Paper Figure 3, reproduced: (a) ``R^1 x S^1`` and (b) ``T^2`` and ``S^2``.

    Top row, the mechanisms; bottom row, their configuration spaces with the current
    configuration marked:

    * ``R^1 x S^1``: a slider (prismatic joint, ``s``) carrying a revolute joint (``theta``);
      the cylinder :func:`~geomech_book.demos.manifolds.cylinder_point`;
    * ``T^2``: the two-link arm (:class:`~geomech_book.demos.manifolds.TwoLinkArm`); the torus
      :func:`~geomech_book.manifolds.torus_point`;
    * ``S^2``: a rod on a ball joint (a spherical pendulum) pointing along ``u``; the sphere.

    On each space the two coordinate curves through the point are drawn in the colours of
    the joints that move along them (hidden parts dashed).

    Args:
        cylinder: ``(s, theta)`` with ``-1 <= s <= 1``.
        torus: ``(theta_1, theta_2)``.
        sphere_latlon: latitude and longitude of ``u`` (chart :class:`~geomech_book.manifolds.SphericalChart`).

    Returns:
        the ``Figure``; ``fig.configurations``, ``fig.points`` (the marked points of the three
        spaces, in ``R^3``) and ``fig.mechanisms`` (the drawn joint positions / rod tip).
    """
    from matplotlib.patches import Rectangle

    from geomech.validation import as_array

    cq = as_array(cylinder, "cylinder", (2,), where="figure3")
    tq = as_array(torus, "torus", (2,), where="figure3")
    sq = as_array(sphere_latlon, "sphere_latlon", (2,), where="figure3")
    if cq.shape != (2,) or tq.shape != (2,) or sq.shape != (2,):
        raise ValueError("figure3: arguments 'cylinder', 'torus' and 'sphere_latlon' must have shape (2,)")
    if not -1.0 <= cq[0] <= 1.0:
        raise ValueError(f"figure3: the slider position cylinder[0] must lie in [-1, 1], got {cq[0]:g}")
    u = manifolds.SphericalChart().point(sq)

    plt = pyplot()
    fig = plt.figure(figsize=(11, 7.6))
    # --- (a) slider + revolute joint
    ax = fig.add_subplot(2, 3, 1)
    s, th = cq
    L = 0.8
    ax.add_patch(Rectangle((-1.5, -0.08), 3.0, 0.16, color="0.75"))
    ax.add_patch(Rectangle((s - 0.25, -0.2), 0.5, 0.4, color=ORANGE, alpha=0.9))
    pin = np.array([s, 0.0])
    tip = pin + L * np.array([np.cos(th), np.sin(th)])
    ax.plot([pin[0], tip[0]], [pin[1], tip[1]], color=BLUE, lw=5, solid_capstyle="round")
    ax.plot([pin[0]], [pin[1]], "o", color="white", mec="black", ms=8, zorder=4)
    ax.annotate("", xy=(s, -0.45), xytext=(0, -0.45), arrowprops=dict(arrowstyle="->", color=VERM))
    ax.text(s / 2, -0.72, "$s$", color=VERM, ha="center")
    a = np.linspace(0, th, 40)
    ax.plot(s + 0.3 * np.cos(a), 0.3 * np.sin(a), color=VERM, lw=1.2)
    ax.text(s + 0.42 * np.cos(th / 2), 0.42 * np.sin(th / 2), "$\\theta$", color=VERM)
    ax.plot([0, 0], [-0.3, 0.3], color="black", lw=1)
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.0, 1.2)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title("(a) prismatic + revolute joint", fontsize=12)
    mech = {"slider_revolute": np.stack([pin, tip])}

    cyl_view = (22.0, 15.0)
    ax = add_3d_axes(fig, 2, 3, 4)
    S_, T_ = np.meshgrid(np.linspace(-1.2, 1.2, 7), np.linspace(-np.pi, np.pi, 49))
    P = manifold_demos.cylinder_point(np.stack([S_, T_], -1))
    sort_facets_fast(ax.plot_surface(P[..., 0], P[..., 1], P[..., 2], color=tint(SKY, 0.6), linewidth=0,
                                     antialiased=False, shade=False, zorder=0))
    ang = np.linspace(-np.pi, np.pi, 145)
    ring_normals = np.stack([np.cos(ang), np.sin(ang), np.zeros_like(ang)], -1)
    for height, col, lw in ((s, BLUE, 1.8), (-1.2, "0.35", 0.8), (1.2, "0.35", 0.8)):
        ring = manifold_demos.cylinder_point(np.stack([np.full_like(ang, height), ang], -1))
        front, back, _ = split_visible(ring, ring_normals, *cyl_view)
        if height == 1.2:  # the top rim is seen from above: all of it is visible
            front, back = ring, np.full_like(ring, np.nan)
        ax.plot(*front.T, color=col, lw=lw, zorder=3)
        ax.plot(*back.T, color=col, lw=0.7, ls="--", zorder=2)
    gen = manifold_demos.cylinder_point(np.stack([np.linspace(-1.2, 1.2, 2), np.full(2, th)], -1))
    gen_visible = bool(np.array([np.cos(th), np.sin(th), 0.0]) @ view_direction(*cyl_view) > 0)
    ax.plot(*gen.T, color=ORANGE, lw=1.8 if gen_visible else 0.8, ls="-" if gen_visible else "--", zorder=3)
    pc = manifold_demos.cylinder_point(cq)
    ax.plot([pc[0]], [pc[1]], [pc[2]], "o", color=VERM if gen_visible else "white", mec="black", ms=8, zorder=5)
    style_3d(ax, 1.2, elev=cyl_view[0], azim=cyl_view[1], zoom=1.3,
             title="$\\mathbb{R}^1 \\times \\mathbb{S}^1$: a cylinder (height $s$, angle $\\theta$)")

    # --- (b) two-link arm and the torus
    arm = manifold_demos.TwoLinkArm(1.0, 0.7)
    j = arm.joint_positions(tq)
    ax = fig.add_subplot(2, 3, 2)
    ax.plot(j[0:2, 0], j[0:2, 1], color=BLUE, lw=5, solid_capstyle="round", label="link 1 ($\\theta_1$)")
    ax.plot(j[1:3, 0], j[1:3, 1], color=VERM, lw=5, solid_capstyle="round", label="link 2 ($\\theta_2$)")
    ax.plot(j[0:2, 0], j[0:2, 1], "o", color="white", mec="black", ms=8, zorder=4)
    ax.set_xlim(-1.8, 1.8)
    ax.set_ylim(-1.0, 1.9)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.legend(loc="lower left", fontsize=10)
    ax.set_title("(b) two revolute joints: $(\\theta_1, \\theta_2)$", fontsize=12)
    mech["arm"] = j

    from geomech_book.explorers.manifolds import AZIM, ELEV

    ax = add_3d_axes(fig, 2, 3, 5)
    draw_torus(ax)
    s_ = np.linspace(-np.pi, np.pi, 145)
    for qq, col in ((np.stack([s_, np.full_like(s_, tq[1])], -1), BLUE),
                    (np.stack([np.full_like(s_, tq[0]), s_], -1), VERM)):
        c = manifolds.torus_point(qq, MAJOR, MINOR)
        front, back, _ = split_visible(c, manifolds.torus_normal(qq, MAJOR, MINOR), ELEV, AZIM)
        ax.plot(*front.T, color=col, lw=1.8, zorder=3)
        ax.plot(*back.T, color=col, lw=0.8, ls="--", zorder=2)
    pt = manifolds.torus_point(tq, MAJOR, MINOR)
    ax.plot([pt[0]], [pt[1]], [pt[2]], "o", color="black", ms=8, zorder=5)
    style_torus_axes(ax, title="$\\mathbb{T}^2 = \\mathbb{S}^1 \\times \\mathbb{S}^1$: a torus")

    # --- (b) spherical pendulum and the sphere
    ax = add_3d_axes(fig, 2, 3, 3)
    rod = 1.0
    tip3 = manifold_demos.spherical_pendulum_tip(u, rod)
    lats, lons = _sphere_grid(m=61)
    for c in lats + lons:
        ax.plot(*(rod * c).T, color="0.85", lw=0.4, zorder=0)
    ax.plot([0, 0], [0, 0], [-0.35, 0], color="0.4", lw=3, zorder=1)
    ax.plot([0, tip3[0]], [0, tip3[1]], [0, tip3[2]], color=BLUE, lw=4, zorder=3)
    ax.plot([0], [0], [0], "o", color="white", mec="black", ms=10, zorder=4)
    ax.plot([tip3[0]], [tip3[1]], [tip3[2]], "o", color=BLUE, ms=7, zorder=4)
    _style_sphere(ax, title="(b) a rod on a ball joint, pointing along $u$", lim=1.0)
    mech["pendulum_tip"] = tip3

    ax = add_3d_axes(fig, 2, 3, 6)
    _sphere_band(ax, -90, 90, SKY)
    for c in lats + lons:
        _draw_on_sphere(ax, c, color="0.45", lw=0.5)
    ax.plot([u[0]], [u[1]], [u[2]], "o", color=VERM, mec="black", ms=8, zorder=5)
    _style_sphere(ax, title="$\\mathbb{S}^2$: the unit sphere (directions $u$)", lim=1.0)
    fig.tight_layout()
    fig.configurations = {"cylinder": cq, "torus": tq, "sphere": u}
    fig.points = {"cylinder": pc, "torus": pt, "sphere": u}
    fig.mechanisms = mech
    return fig


def tangent_bundle_circle(n_fibres: int = 12, vector=(2 * np.pi / 3, 0.8)):
    r"""The tangent spaces of ``S^1`` and the tangent bundle ``TS^1 = S^1 x R``.

    (a) The circle with its tangent lines ``T_theta S^1`` at ``n_fibres`` points, drawn in the
    plane (where they cross each other), and one tangent vector ``v`` at ``theta``.
    (b) The same lines stood upright, one over each point: the tangent bundle, a cylinder
    with natural coordinates ``(theta, v)``; the point ``W = (theta, v)`` and its
    projection ``pi(W) = theta`` onto the circle at height 0.

    Returns:
        the ``Figure``; ``fig.fibre_angles``, ``fig.W`` (natural coordinates of ``W``),
        ``fig.projection`` (``pi(W)``), ``fig.ambient_vector`` (``v`` drawn in the plane).
    """
    from geomech.validation import as_array

    if not isinstance(n_fibres, (int, np.integer)) or n_fibres < 1:
        raise ValueError(f"tangent_bundle_circle: argument 'n_fibres' must be a positive integer, got {n_fibres!r}")
    W = as_array(vector, "vector", (2,), where="tangent_bundle_circle")
    theta0, v0 = W
    angles = np.linspace(0, 2 * np.pi, n_fibres, endpoint=False)
    plt = pyplot()
    fig = plt.figure(figsize=(10, 4.6))
    ax = fig.add_subplot(1, 2, 1)
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(t), np.sin(t), color="black", lw=1.3)
    for a in angles:
        p = manifold_demos.circle_point(a)
        d = np.array([-np.sin(a), np.cos(a)])
        seg = np.stack([p - 1.1 * d, p + 1.1 * d])
        ax.plot(seg[:, 0], seg[:, 1], color="0.6", lw=0.7)
    p0 = manifold_demos.circle_point(theta0)
    e_theta = np.array([-np.sin(theta0), np.cos(theta0)])  # d/dtheta drawn in R^2
    amb = v0 * e_theta
    ax.plot(*(np.stack([p0 - 1.1 * e_theta, p0 + 1.1 * e_theta])).T, color=BLUE, lw=1.5)
    ax.annotate("", xy=p0 + amb, xytext=p0, arrowprops=dict(arrowstyle="-|>", color=VERM, lw=2))
    ax.plot([p0[0]], [p0[1]], "o", color=BLUE, ms=7)
    ax.text(*(p0 + amb + 0.12 * e_theta), "$v$", color=VERM, fontsize=14)
    ax.text(*(1.15 * p0 - 0.25 * e_theta), "$T_\\theta\\mathbb{S}^1$", color=BLUE, fontsize=12)
    ax.set_aspect("equal")
    ax.set_xlim(-2.1, 2.1)
    ax.set_ylim(-2.1, 2.1)
    ax.set_axis_off()
    ax.set_title("(a) tangent lines of $\\mathbb{S}^1$ drawn in the plane: they cross", fontsize=12)

    ax = add_3d_axes(fig, 1, 2, 2)
    for a in angles:
        p = manifold_demos.circle_point(a)
        ax.plot([p[0], p[0]], [p[1], p[1]], [-1.5, 1.5], color="0.6", lw=0.7)
    for h in (-1.5, 1.5):
        ax.plot(np.cos(t), np.sin(t), h + 0 * t, color="0.75", lw=0.7, ls="--")
    ax.plot(np.cos(t), np.sin(t), 0 * t, color="black", lw=1.3, zorder=2)
    ax.plot([p0[0], p0[0]], [p0[1], p0[1]], [-1.5, 1.5], color=BLUE, lw=1.5, zorder=3)
    ax.plot([p0[0], p0[0]], [p0[1], p0[1]], [v0, 0], color=VERM, lw=2.5, ls=":", zorder=4)
    ax.plot([p0[0]], [p0[1]], [v0], "o", color=VERM, ms=8, zorder=5)
    ax.plot([p0[0]], [p0[1]], [0], "o", color=BLUE, ms=7, zorder=5)
    ax.text(p0[0], p0[1], v0 + 0.2, "$W = (\\theta, v)$", color=VERM)
    ax.text(p0[0] + 0.1, p0[1], -0.35, "$\\pi(W) = \\theta$", color=BLUE)
    style_3d(ax, 1.5, elev=20.0, azim=-50.0, zoom=1.3,
             title="(b) the tangent bundle $T\\mathbb{S}^1$: the lines side by side")
    fig.tight_layout()
    fig.fibre_angles = angles
    fig.W = W.copy()
    fig.projection = manifolds.bundle_projection(W, 1)
    fig.ambient_vector = amb
    return fig
