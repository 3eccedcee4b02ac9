"""Figures of the chapter "Velocities, the Lie algebra and the exponential map".

* :func:`figure5`: the paper's Figure 5 ("Exponential representation in graphic form"),
  reproduced: ``exp`` maps the straight line ``t xi`` of the Lie algebra (the tangent space at
  ``e``) onto the curve ``exp(t xi)`` of the group, drawn in the coordinates
  ``(x, y, theta)``.
* :func:`sampled_velocities_figure`: body and spatial velocities of a sampled trajectory, by
  finite differences (paper eqs. (28)-(33)) against the closed forms (eqs. (36)-(37)).
* :func:`difference_quotient_figure`: the error of the difference quotients against the
  time step.
* :func:`series_convergence_figure`: the error of the truncated series (paper eq. (44))
  against the number of terms.
* :func:`small_omega_figure`: the closed form as printed (eqs. (45)-(46)) against
  :meth:`geomech.se2.SE2.exp` as ``omega -> 0``, in floating point.
* :func:`series_animation`: a scrubber over the number of series terms.

Every function returns a matplotlib ``Figure`` (or ``FuncAnimation``) with the computed data
attached as attributes, so that ``tests/test_figures_exponential.py`` can check the drawing
against the model.
"""

from __future__ import annotations

import numpy as np

from geomech_book.demos import exponential as exponential_demos
from geomech.validation import as_array
from geomech.velocities import body_velocity, spatial_velocity
from geomech_book.plotting import pyplot, BODY_OUTLINE, OKABE_ITO, draw_frame, draw_pose, new_axes
from geomech.se2 import SE2

__all__ = [
    "figure5",
    "sampled_velocities_figure",
    "difference_quotient_figure",
    "series_convergence_figure",
    "small_omega_figure",
    "series_animation",
    "DEFAULT_XI",
]

#: The twist used by default in the chapter's figures (forward, a little to the left, turning).
DEFAULT_XI = np.array([1.5, 0.3, 1.6])

#: Floor used to draw errors that are exactly 0 on a log scale.
ERROR_FLOOR = 1e-17



def _xi(xi, where):
    xi = DEFAULT_XI if xi is None else as_array(xi, "xi", (3,), where=where)
    if np.shape(xi) != (3,):
        raise ValueError(f"{where}: argument 'xi' must have shape (3,), got {np.shape(xi)}")
    return np.array(xi, dtype=float)


def figure5(xi=None, n: int = 101, view=(25, -100)):
    r"""Paper Figure 5, reproduced: the exponential map in graphic form.

    Panel (a) draws SE(2) in the coordinates ``(x, y, theta)`` (the angle unwrapped, so the
    group appears as a slab of R^3). At the unit ``e`` (the origin) the Lie algebra
    ``se(2) = T_e SE(2)`` is drawn as a translucent plane: the 2-D slice of the 3-D tangent space
    spanned by ``xi`` and by the curve's initial acceleration ``(-xi_theta xi_y, xi_theta xi_x, 0)``
    (its osculating plane). In it runs the straight line ``t xi``, ``t in [0, 1]`` (dashed);
    ``exp`` maps each of its points ``t xi`` to the point ``exp(t xi)`` of the curve (solid),
    which leaves ``e`` tangent to the line, with velocity ``xi`` (the arrow), and bends away
    from the plane. Dotted segments join ``t xi`` to ``exp(t xi)`` for ``t = 1/4, 1/2, 3/4, 1``.
    Panel (b) shows what the curve means for a body: the poses ``exp(t xi)`` in the plane.

    Args:
        xi: the twist ``(xi_x, xi_y, xi_theta)`` (default :data:`DEFAULT_XI`).
        n: number of samples of ``t`` in ``[0, 1]``.
        view: ``(elevation, azimuth)`` of panel (a) in degrees.

    Returns:
        the ``Figure``, with attributes ``t`` (n,), ``xi`` (3,), ``line`` (n, 3) = ``t xi``,
        ``curve`` (n, 3) = coordinates of ``exp(t xi)`` with ``theta = xi_theta t``, ``tangent``
        (3,) = ``xi``, ``plane`` (4, 3) the corners of the drawn plane, ``poses`` (SE2 of the
        bodies drawn in (b)) and ``pose_t`` (their times).
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    xi = _xi(xi, "figure5")
    plt = pyplot()
    t = np.linspace(0.0, 1.0, int(n))
    g = exponential_demos.one_parameter_subgroup(xi, t)
    curve = np.column_stack([g.translation(), xi[2] * t])  # theta unwrapped: xi_theta t
    line = t[:, None] * xi
    accel = np.array([-xi[2] * xi[1], xi[2] * xi[0], 0.0])
    if np.linalg.norm(accel) < 1e-12:  # a straight line (xi_theta = 0 or (xi_x, xi_y) = 0): any normal
        accel = np.cross(xi, [0.0, 0.0, 1.0]) if np.linalg.norm(xi[:2]) > 1e-12 else np.array([1.0, 0.0, 0.0])
    # the plane's second direction: the acceleration made orthogonal to xi, scaled like xi
    a_perp = accel - accel @ xi / (xi @ xi) * xi
    a_perp *= 0.6 * np.linalg.norm(xi) / np.linalg.norm(a_perp)
    lo, hi = -0.25, 1.25
    plane = np.array([lo * xi - a_perp, hi * xi - a_perp, hi * xi + a_perp, lo * xi + a_perp])

    fig = plt.figure(figsize=(11, 5))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.add_collection3d(Poly3DCollection([plane], facecolor=OKABE_ITO["sky"], alpha=0.18,
                                         edgecolor=OKABE_ITO["sky"]))
    ax.plot(*line.T, ls="--", lw=2, color=OKABE_ITO["blue"], label=r"line $t\xi$ in $\mathfrak{se}(2)$")
    ax.plot(*curve.T, lw=2.5, color=OKABE_ITO["vermillion"], label=r"curve $\exp(t\xi)$ in $SE(2)$")
    marks = [len(t) // 4, len(t) // 2, 3 * len(t) // 4, len(t) - 1]
    for i in marks:
        ax.plot(*np.column_stack([line[i], curve[i]]), ls=":", color="0.35", lw=1.2)
        ax.scatter(*curve[i], color=OKABE_ITO["vermillion"], s=14)
        ax.scatter(*line[i], color=OKABE_ITO["blue"], s=14)
    arrow = 0.4 * xi
    ax.quiver(0, 0, 0, *arrow, color="black", lw=2, arrow_length_ratio=0.25)
    ax.scatter([0], [0], [0], color="black", s=30)
    side = a_perp / np.linalg.norm(a_perp)
    ax.text(*(-0.25 * side + np.array([0, 0, -0.15])), r"$e$", fontsize=13)
    ax.text(*(arrow * 0.5 - 0.45 * side), r"$\dot g(0) = \xi$", fontsize=10)
    ax.text(*(line[-1] - 0.25 * side), r"$\xi$", color=OKABE_ITO["blue"], fontsize=12)
    ax.text(*(curve[-1] + 0.15 * side), r"$\exp(\xi)$", color=OKABE_ITO["vermillion"], fontsize=12)
    ax.text(*plane[1], r"$\mathfrak{se}(2) = T_e SE(2)$", color=OKABE_ITO["blue"], fontsize=10)
    pts = np.vstack([line, curve, plane])
    lo_, hi_ = pts.min(axis=0) - 0.1, pts.max(axis=0) + 0.1
    for setter, a, b in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), lo_, hi_):
        setter(a, b)
    ax.set_box_aspect(tuple(hi_ - lo_))
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel(r"$\theta$")
    ax.view_init(elev=view[0], azim=view[1])
    ax.legend(loc="upper left", fontsize=9, bbox_to_anchor=(0.0, 1.02))
    ax.set_title("(a) the group in coordinates $(x, y, \\theta)$", fontsize=10)

    ax2 = fig.add_subplot(1, 2, 2)
    pose_t = np.linspace(0.0, 1.0, 5)
    poses = exponential_demos.one_parameter_subgroup(xi, pose_t)
    pts = np.vstack([g.translation(), np.zeros((1, 2))])
    c = 0.5 * (pts.min(0) + pts.max(0))
    half = 0.5 * max(np.ptp(pts, axis=0)) + 0.4
    new_axes(ax2, limits=(c[0] - half, c[0] + half, c[1] - half, c[1] + half),
             title="(b) the same curve as body poses in the plane")
    ax2.title.set_fontsize(10)
    ax2.plot(*g.translation().T, color=OKABE_ITO["vermillion"], lw=2)
    for k, (tk, pk) in enumerate(zip(pose_t, poses)):
        col = plt.cm.cividis(0.15 + 0.7 * k / (len(pose_t) - 1))
        draw_pose(ax2, pk, label=f"$t={tk:g}$", color=col, length=0.18, outline=0.35 * BODY_OUTLINE,
                  label_offset=(0.05, -0.22))
    fig.tight_layout()
    fig.t, fig.xi, fig.line, fig.curve, fig.tangent, fig.plane = t, xi, line, curve, xi.copy(), plane
    fig.poses, fig.pose_t = poses, pose_t
    plt.close(fig)
    return fig


def sampled_velocities_figure(dt: float = 0.1, t_end: float = 4.0, scheme: str = "central"):
    """A sampled trajectory and its velocities: finite differences against the closed forms.

    The trajectory is :func:`geomech_book.demos.exponential.wavy_trajectory` sampled every ``dt`` on
    ``[0, t_end]``. Panel (a) draws every fifth pose; panels (b) and (c) the body velocity
    ``g^-1 g_dot`` (paper eq. (37)) and the spatial velocity ``g_dot g^-1`` (eq. (36)): lines
    from the exact rates (:func:`geomech.velocities.body_velocity`, :func:`geomech.velocities.spatial_velocity`),
    markers from the samples alone (:func:`geomech_book.demos.exponential.velocity_from_samples`).

    Returns:
        the ``Figure``, with ``fig.data``: a dict with ``t`` (dense times), ``body`` and
        ``spatial`` (the closed forms there), ``t_samples``, ``body_fd`` and ``spatial_fd``
        (the estimates and their times), ``poses`` (the samples) and ``max_error`` (a dict of
        the largest component error of each estimate).
    """
    plt = pyplot()
    n = int(round(t_end / dt)) + 1
    ts = np.arange(n) * dt
    poses, _ = exponential_demos.wavy_trajectory(ts)
    k_b, body_fd = exponential_demos.velocity_from_samples(poses, dt, "body", scheme)
    k_s, spatial_fd = exponential_demos.velocity_from_samples(poses, dt, "spatial", scheme)
    t_dense = np.linspace(0.0, ts[-1], 400)
    g_dense, rates_dense = exponential_demos.wavy_trajectory(t_dense)
    body = body_velocity(g_dense, rates_dense)
    spatial = spatial_velocity(g_dense, rates_dense)
    g_k, rates_k = exponential_demos.wavy_trajectory(ts)
    err = {
        "body": float(np.max(np.abs(body_fd - body_velocity(g_k, rates_k)[k_b]))),
        "spatial": float(np.max(np.abs(spatial_fd - spatial_velocity(g_k, rates_k)[k_s]))),
    }
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), gridspec_kw={"width_ratios": [1.25, 1, 1]})
    ax = axes[0]
    xy = g_dense.translation()
    new_axes(ax, title="(a) the trajectory $g(t)$, every fifth sample")
    ax.plot(*xy.T, color="0.5", lw=1)
    for j in range(0, n, 5):
        draw_pose(ax, poses[j], color=plt.cm.cividis(j / max(n - 1, 1)), length=0.3,
                  outline=0.6 * BODY_OUTLINE)
    ax.set_xlim(xy[:, 0].min() - 0.6, xy[:, 0].max() + 0.6)
    ax.set_ylim(-2.0, 2.0)
    names = [r"$\xi_x$", r"$\xi_y$", r"$\xi_\theta$"]
    colors = [OKABE_ITO["blue"], OKABE_ITO["vermillion"], OKABE_ITO["green"]]
    for ax, exact, est, k, title in (
        (axes[1], body, body_fd, k_b, r"(b) body velocity $\xi^b = g^{-1}\dot g$"),
        (axes[2], spatial, spatial_fd, k_s, r"(c) spatial velocity $\xi^s = \dot g g^{-1}$"),
    ):
        for i in range(3):
            ax.plot(t_dense, exact[:, i], color=colors[i], lw=1.6, label=names[i])
            ax.plot(ts[k], est[:, i], "o", ms=3.5, mfc="none", color=colors[i])
        ax.plot([], [], "o", mfc="none", color="0.3", label=f"{scheme} difference")
        ax.set_xlabel("$t$")
        ax.set_title(title, fontsize=10)
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.legend(fontsize=8, loc="lower left", ncol=2)
    axes[0].title.set_fontsize(10)
    fig.tight_layout()
    fig.data = {
        "t": t_dense, "body": body, "spatial": spatial, "t_samples": ts,
        "t_body_fd": ts[k_b], "body_fd": body_fd, "t_spatial_fd": ts[k_s], "spatial_fd": spatial_fd,
        "poses": poses, "max_error": err,
    }
    plt.close(fig)
    return fig


def difference_quotient_errors(dts, t0: float = 1.0, frame: str = "body") -> dict:
    """Errors of the forward and central difference quotients at ``t0`` for each step in ``dts``.

    The samples are ``g(t0 - dt), g(t0), g(t0 + dt)`` of :func:`~geomech_book.demos.exponential.wavy_trajectory`;
    the error is the largest component error against the closed form at ``t0``.

    Returns:
        ``{"forward": (len(dts),), "central": (len(dts),), "log": (len(dts),)}``.
    """
    dts = as_array(dts, "dts", where="difference_quotient_errors")
    g0, rates0 = exponential_demos.wavy_trajectory(float(t0))
    exact = body_velocity(g0, rates0) if frame == "body" else spatial_velocity(g0, rates0)
    out = {"forward": [], "central": [], "log": []}
    for dt in dts:
        poses, _ = exponential_demos.wavy_trajectory(t0 + np.array([-dt, 0.0, dt]))
        for scheme in out:
            k, est = exponential_demos.velocity_from_samples(poses, float(dt), frame, scheme)
            out[scheme].append(np.max(np.abs(est[list(k).index(1)] - exact)))
    return {k: np.array(v) for k, v in out.items()}


def difference_quotient_figure(dts=None, t0: float = 1.0):
    r"""The error of the difference quotients of paper eq. (29) against the time step ``dt``.

    For the body velocity at ``t0`` of :func:`~geomech_book.demos.exponential.wavy_trajectory`: the
    forward quotient ``(g^-1(t) g(t+dt) - e)/dt`` has error ``O(dt)``, the central one
    ``O(dt^2)``; below some ``dt`` rounding (about ``1e-16/dt``) takes over, which is why the
    limit of eq. (29) is taken analytically and not numerically.

    Returns:
        the ``Figure``, with ``fig.dts`` and ``fig.errors`` (see ``difference_quotient_errors``).
    """
    plt = pyplot()
    dts = np.logspace(-10, -0.5, 39) if dts is None else as_array(dts, "dts", where="difference_quotient_figure")
    errors = difference_quotient_errors(dts, t0)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    styles = {"forward": (OKABE_ITO["vermillion"], "o", "forward, eq. (29) with $\\delta t$ = dt"),
              "central": (OKABE_ITO["blue"], "s", "central difference"),
              "log": (OKABE_ITO["green"], "^", "group logarithm")}
    for k, (col, mk, lab) in styles.items():
        ax.loglog(dts, np.maximum(errors[k], ERROR_FLOOR), mk + "-", color=col, ms=3.5, lw=1, label=lab)
    ax.loglog(dts, 1.1e-16 / dts, ":", color="0.4", label=r"rounding, $10^{-16}/\delta t$")
    ax.set_xlabel(r"time step $\delta t$")
    ax.set_ylabel("largest error of the body velocity")
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    ax.legend(fontsize=8)
    ax.set_ylim(1e-13, 10)
    fig.tight_layout()
    fig.dts, fig.errors = dts, errors
    plt.close(fig)
    return fig


def series_convergence_figure(twists=None, n_max: int = 40):
    """The error of the truncated series (paper eq. (44)) against the number of terms ``N``.

    Args:
        twists: a sequence of twists (default: ``DEFAULT_XI`` scaled by 0.5, 1, 2, 4).
        n_max: the largest ``N``.

    Returns:
        the ``Figure``, with ``fig.twists`` (m, 3), ``fig.n`` (n_max,) and ``fig.errors``
        (m, n_max) from :func:`geomech_book.demos.exponential.exp_series_errors`.
    """
    plt = pyplot()
    twists = np.outer([0.5, 1.0, 2.0, 4.0], DEFAULT_XI) if twists is None else as_array(
        twists, "twists", (3,), where="series_convergence_figure")
    n = np.arange(1, int(n_max) + 1)
    errors = exponential_demos.exp_series_errors(twists, int(n_max))
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for i, (xi, err) in enumerate(zip(twists, errors)):
        col = plt.cm.viridis(i / max(len(twists) - 1, 1) * 0.85)
        ax.semilogy(n, np.maximum(err, ERROR_FLOOR), "o-", ms=3, lw=1, color=col,
                    label=rf"$|\xi| = {np.linalg.norm(xi):.2f}$")
    ax.axhline(2.2e-16, color="0.4", ls=":", lw=1, label="machine epsilon")
    ax.set_xlabel("number of terms $N$")
    ax.set_ylabel(r"$\max_{ij} |S_N - \exp(\hat\xi)|_{ij}$")
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.twists, fig.n, fig.errors = twists, n, errors
    plt.close(fig)
    return fig


def small_omega_errors(omegas, v=(1.0, 0.0)) -> dict:
    """Relative errors of the lateral displacement ``y`` of ``exp((v, xi_theta))``, printed vs library.

    ``omegas`` are the turning rates ``xi_theta`` of the twists.

    The reference is :func:`geomech_book.demos.exponential.exp_reference` (50 digits).

    Returns:
        ``{"printed": ..., "SE2.exp": ..., "reference_y": ...}``, arrays of ``omegas``' shape
        (the printed formula gives NaN at ``xi_theta = 0``).
    """
    omegas = as_array(omegas, "omegas", where="small_omega_errors")
    xi = np.column_stack([np.full_like(omegas, v[0]), np.full_like(omegas, v[1]), omegas])
    ref = exponential_demos.exp_reference(xi)[:, 1]
    printed = exponential_demos.exp_closed_form_printed(xi)[:, 1]
    lib = SE2.exp(xi).translation()[:, 1]
    scale = np.where(ref == 0, 1.0, np.abs(ref))
    return {"printed": np.abs(printed - ref) / scale, "SE2.exp": np.abs(lib - ref) / scale,
            "reference_y": ref}


def small_omega_figure(omegas=None):
    r"""The printed closed form (45)-(46) against :meth:`geomech.se2.SE2.exp` as ``xi_theta -> 0``.

    For ``xi = (1, 0, xi_theta)`` the body moves forward and drifts sideways by
    ``y = (1 - cos xi_theta)/xi_theta ~ xi_theta/2``. Evaluated as printed, ``1 - cos xi_theta``
    cancels: the relative error of ``y`` grows like ``1e-16/xi_theta^2`` and reaches 100 % (``y = 0``)
    for ``xi_theta < 1e-8`` (the turning rates ``omegas``); :meth:`geomech.se2.SE2.exp` stays at rounding level. Errors of exactly 0 are drawn at
    ``ERROR_FLOOR``.

    Returns:
        the ``Figure``, with ``fig.omegas`` and ``fig.errors`` (see ``small_omega_errors``).
    """
    plt = pyplot()
    omegas = np.logspace(-12, 0, 49) if omegas is None else as_array(omegas, "omegas", where="small_omega_figure")
    errors = small_omega_errors(omegas)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.loglog(omegas, np.maximum(errors["printed"], ERROR_FLOOR), "o-", ms=3.5, lw=1,
              color=OKABE_ITO["vermillion"], label="closed form as printed, eqs. (45)-(46)")
    ax.loglog(omegas, np.maximum(errors["SE2.exp"], ERROR_FLOOR), "s-", ms=3.5, lw=1,
              color=OKABE_ITO["blue"], label=r"geomech SE2.exp")
    ax.loglog(omegas, np.minimum(1.1e-16 / omegas**2, 1.0), ":", color="0.4",
              label=r"$10^{-16}/\xi_\theta^2$")
    ax.set_xlabel(r"turning rate $\xi_\theta$ (rad)")
    ax.set_ylabel(r"relative error of $y$ in $\exp((1, 0, \xi_\theta))$")
    ax.set_ylim(ERROR_FLOOR / 3, 10)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.omegas, fig.errors = omegas, errors
    plt.close(fig)
    return fig


def series_animation(xi=None, n_max: int = 12, interval: int = 500):
    """A ``FuncAnimation`` over the number of series terms ``N = 1 .. n_max`` (paper eq. (44)).

    Each frame draws the exact pose ``exp(xi)`` and the body mapped by the truncated series
    ``S_N`` (:func:`geomech_book.demos.exponential.apply_matrix`), which is stretched and sheared until
    ``N`` is large enough. Display it with ``geomech_book.plotting.jshtml``.

    Returns:
        the animation, with ``anim.outlines`` (n_max, 5, 2): the series-mapped outlines drawn.
    """
    from matplotlib import animation

    plt = pyplot()
    xi = _xi(xi, "series_animation")
    exact = SE2.exp(xi)
    sums = [exponential_demos.exp_series(xi, n) for n in range(1, int(n_max) + 1)]
    outlines = np.array([exponential_demos.apply_matrix(s, BODY_OUTLINE) for s in sums])
    errors = exponential_demos.exp_series_errors(xi, int(n_max))
    fig, ax = plt.subplots(figsize=(5, 5))
    plt.close(fig)
    new_axes(ax, limits=(-2.0, 2.5, -1.5, 3.0))
    draw_frame(ax, SE2.identity(), label="$e$", color="0.5", length=0.4)
    ax.plot(*exponential_demos.one_parameter_subgroup(xi, np.linspace(0, 1, 60)).translation().T, ":", color="0.5")
    draw_pose(ax, exact, label=r"$\exp(\xi)$", color=OKABE_ITO["blue"], length=0.4)
    from matplotlib.patches import Polygon

    patch = Polygon(outlines[0], closed=True, facecolor=OKABE_ITO["vermillion"],
                    edgecolor=OKABE_ITO["vermillion"], alpha=0.35, zorder=4)
    ax.add_patch(patch)
    title = ax.set_title("")

    def draw(i):
        patch.set_xy(outlines[i])
        title.set_text(f"N = {i + 1} terms: error {errors[i]:.1e}")
        return patch, title

    anim = animation.FuncAnimation(fig, draw, frames=len(sums), interval=interval)
    anim.outlines = outlines
    return anim
