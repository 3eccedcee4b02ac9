"""Figures of the chapter "SE(2) and its actions": the paper's Figure 4."""

from __future__ import annotations

import numpy as np

from geomech_book.plotting import (
    pyplot,
    OKABE_ITO,
    arc,
    arrow,
    auto_limits,
    decompose_translation_rotation,
    draw_frame,
    draw_pose,
    new_axes,
)
from geomech.se2 import SE2

__all__ = ["figure4"]



def figure4(g: SE2 | None = None, h: SE2 | None = None):
    """Paper Figure 4, reproduced: (a) the left action ``h g``, (b) the right action ``g h``.

    Both panels start from the same body pose ``g`` (position 1) and act with the same
    element ``h = T(u, v) R(beta)``:

    * (a) left action ``L_h g = h g = T(u, v) (R(beta) g)``: the body is rotated by ``beta``
      about the *world* origin (position 2) and then translated along the *world* axes by
      ``(u, v)`` (position 3); paper eqs. (12)-(14).
    * (b) right action ``R_h g = g h = (g T(u, v)) R(beta)``: the body is translated by
      ``(u, v)`` along its *own* axes (position 2) and then rotated by ``beta`` about its own
      new origin (position 3); paper eqs. (15)-(17).

    Args:
        g: the initial pose (default ``(1.5, 0.5, pi/6)``).
        h: the acting element (default ``(1, 0.5, pi/3)``).

    Returns:
        the matplotlib ``Figure`` (closed in pyplot, so a notebook shows it once, when it is
        displayed); ``fig.poses`` holds the computed poses of both panels.
    """
    g = SE2.from_xy_theta(1.5, 0.5, np.pi / 6) if g is None else g
    h = SE2.from_xy_theta(1.0, 0.5, np.pi / 3) if h is None else h
    T, R = decompose_translation_rotation(h)
    left = [g, R @ g, T @ R @ g]
    right = [g, g @ T, g @ T @ R]
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.8))
    colors = [OKABE_ITO["blue"], OKABE_ITO["orange"], OKABE_ITO["vermillion"]]
    limits = auto_limits(left + right + [SE2.identity()])
    panels = (
        (axes[0], left, "(a) left action $hg$: world-frame rotation, then translation"),
        (axes[1], right, "(b) right action $gh$: body-frame translation, then rotation"),
    )
    for ax, poses, title in panels:
        new_axes(ax, title=title, limits=limits)
        ax.title.set_fontsize(10)
        draw_frame(ax, SE2.identity(), label="$O$", color="0.4", length=0.6)
        for i, (pose, col) in enumerate(zip(poses, colors), start=1):
            draw_pose(ax, pose, label=str(i), color=col)
        centres = np.array([p.translation() for p in poses])
        if poses is left:
            # rotation by beta about the world origin: an arc of the circle through position 1
            arc(ax, np.zeros(2), np.linalg.norm(centres[0]), np.arctan2(*centres[0][::-1]),
                 R.rotation_angle())
            arrow(ax, centres[1], centres[2])
        else:
            # translation along the body's own axes, then rotation about the new origin
            arrow(ax, centres[0], centres[1])
            arc(ax, centres[2], 0.3, float((g @ T).rotation_angle()), R.rotation_angle())
    fig.tight_layout()
    fig.poses = {"left": left, "right": right}
    plt.close(fig)  # not shown twice in notebooks: the caller displays the returned figure
    return fig
