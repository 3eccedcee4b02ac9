"""The reproduced figures are computed from the model: check the geometry they draw."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np

from geomech import SE2
from geomech_book.figures import figure4
from geomech_book.plotting import BODY_OUTLINE, jshtml


def test_figure4_positions_are_the_left_and_right_actions():
    g = SE2.from_xy_theta(0.7, -1.2, 0.4)
    h = SE2.from_xy_theta(1.1, 0.3, -0.9)
    fig = figure4(g, h)
    left, right = fig.poses["left"], fig.poses["right"]
    assert left[0].allclose(g) and right[0].allclose(g)
    assert left[2].allclose(h @ g)      # paper eqs. (12)-(14)
    assert right[2].allclose(g @ h)     # paper eqs. (15)-(17)
    # intermediate positions: world-frame rotation first (a), body-frame translation first (b)
    assert left[1].allclose(SE2.from_xy_theta(0, 0, -0.9) @ g)
    assert right[1].allclose(g @ SE2.from_xy_theta(1.1, 0.3, 0.0))
    # the bodies drawn in panel (a) are the computed poses
    drawn = [np.asarray(p.get_xy())[:5] for p in fig.axes[0].patches]
    for pose in left:
        assert any(np.allclose(d, pose @ BODY_OUTLINE) for d in drawn)


def test_jshtml_strips_the_font_awesome_cdn_link():
    import matplotlib.pyplot as plt
    from matplotlib import animation

    fig, ax = plt.subplots()
    (line,) = ax.plot([0, 1], [0, 1])
    anim = animation.FuncAnimation(fig, lambda i: line.set_ydata([0, i]), frames=2)
    html = jshtml(anim, alt='A line "rising" & turning')
    plt.close(fig)
    assert "font-awesome" not in html.lower() and "cdnjs" not in html
    assert "anim" in html  # the player itself is still there
    assert 'alt="A line &quot;rising&quot; &amp; turning"' in html
    import pytest

    with pytest.raises(ValueError, match="'alt' must be a non-empty"):
        jshtml(anim, alt=" ")


def test_jshtml_stores_every_frame_as_a_palette_png_that_looks_the_same():
    import base64
    import io
    import re

    import matplotlib.pyplot as plt
    import pytest
    from matplotlib import animation
    from PIL import Image

    fig, ax = plt.subplots(figsize=(3, 2), dpi=60)
    (line,) = ax.plot([0, 1], [0, 1], lw=3)
    anim = animation.FuncAnimation(fig, lambda i: line.set_ydata([0, 1 - i]), frames=3)
    light, full = jshtml(anim, alt="a line"), jshtml(anim, alt="a line", colors=None)
    plt.close(fig)

    def frames(html):
        found = re.findall(r'frames\[\d+\] = "data:image/png;base64,([^"]*)"', html)
        return [Image.open(io.BytesIO(base64.b64decode(f.replace("\\\n", "")))) for f in found]

    light_frames, full_frames = frames(light), frames(full)
    assert len(light_frames) == len(full_frames) == 3
    assert all(f.mode == "P" and len(f.getcolors(256)) <= 64 for f in light_frames)
    assert len(light) < len(full)
    for a, b in zip(light_frames, full_frames):
        diff = np.abs(np.asarray(a.convert("RGB"), float) - np.asarray(b.convert("RGB"), float))
        assert diff.mean() < 2.0   # out of 255: the same picture
    with pytest.raises(ValueError, match="'colors' must be an integer in 2..256"):
        jshtml(anim, alt="a line", colors=1000)


def test_jshtml_frames_are_those_of_matplotlibs_own_player():
    """jshtml skips the draw that saving does before savefig draws each frame again: the same
    player and the same frames (palette-encoded) as ``to_jshtml`` of the same animation."""
    import base64
    import re

    import matplotlib.pyplot as plt
    from matplotlib import animation

    from geomech_book.plotting import palette_png

    def make():
        fig, ax = plt.subplots(figsize=(3, 2), dpi=60)
        (line,) = ax.plot([0, 1], [0, 1], lw=3)
        ax.set_title("frame 0")

        def update(i):
            line.set_ydata([0, 1 - i / 3])
            ax.set_title(f"frame {i}")

        return fig, animation.FuncAnimation(fig, update, frames=4)

    fig, anim = make()
    light = jshtml(anim, alt="a line")
    plt.close(fig)
    fig, anim = make()
    own = anim.to_jshtml(default_mode="once")
    plt.close(fig)
    frame = re.compile(r'(frames\[\d+\] = "data:image/png;base64,)([^"]*)(")')

    def frames(html, encode):
        return [encode(base64.b64decode(m.group(2).replace("\\\n", ""))) for m in frame.finditer(html)]

    assert frames(light, lambda png: png) == frames(own, lambda png: palette_png(png, 64))
    assert len(frames(light, len)) == 4
    ids = re.compile(r"[0-9a-f]{32}")  # each player gets a random id
    strip = lambda html: ids.sub("ID", frame.sub("", html))  # noqa: E731
    assert strip(light).replace(' alt="a line"', "") == re.sub(r'<link[^>]*font-awesome[^>]*>\s*', "", strip(own))
    assert "draw_idle" not in vars(anim._fig.canvas)  # the canvas draws as before afterwards
