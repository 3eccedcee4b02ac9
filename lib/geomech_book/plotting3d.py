"""Small helpers to draw embedded surfaces (sphere, torus, cylinder) with matplotlib's mplot3d.

mplot3d sorts whole artists by depth, so a curve drawn on a surface is either entirely in
front of it or entirely behind it. The book's 3-D panels therefore draw the surface first,
opaque and lightly tinted, with ``computed_zorder=False``, and then each curve in two parts:
the part facing the viewer solid and the hidden part thin and dashed (the hidden-line
convention of technical drawing). "Facing the viewer" is decided by the sign of
``n . d`` (``n`` the surface normal, ``d`` the direction towards the viewer): exact for the
sphere and the cylinder seen from outside, an approximation for the torus (parts of it that
face the viewer can still be hidden behind the near side of the tube).
"""

from __future__ import annotations

import numpy as np

from geomech_book import manifolds

__all__ = [
    "view_direction",
    "split_visible",
    "tint",
    "torus_mesh",
    "sphere_mesh",
    "style_3d",
    "add_3d_axes",
    "sort_facets_fast",
]


def view_direction(elev: float, azim: float) -> np.ndarray:
    """The unit vector pointing from the scene towards a viewer at ``elev``, ``azim`` (degrees)."""
    e, a = np.radians(elev), np.radians(azim)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def split_visible(points, normals, elev: float, azim: float):
    """Split a polyline into its visible and hidden parts (NaN where a part is absent).

    Args:
        points: shape ``(m, 3)``.
        normals: outward unit normals at the points, shape ``(m, 3)``.
        elev, azim: the view.

    Returns:
        ``(front, back, visible)``: two ``(m, 3)`` arrays with NaN rows where the other part
        is, overlapping by one sample so that the two parts join, and the boolean mask.
    """
    P = np.asarray(points, dtype=float)
    N = np.asarray(normals, dtype=float)
    vis = N @ view_direction(elev, azim) > 0
    grow_vis = vis.copy()
    grow_vis[1:] |= vis[:-1]
    grow_vis[:-1] |= vis[1:]
    grow_hid = ~vis
    grow_hid[1:] |= ~vis[:-1]
    grow_hid[:-1] |= ~vis[1:]
    front = np.where(grow_vis[:, None], P, np.nan)
    back = np.where(grow_hid[:, None], P, np.nan)
    return front, back, vis


def tint(color: str, amount: float = 0.7) -> tuple:
    """``color`` mixed with white (``amount`` of white), as an opaque RGB tuple."""
    from matplotlib.colors import to_rgb

    c = np.array(to_rgb(color))
    return tuple(c + (1.0 - c) * amount)


def torus_mesh(n1: int = 40, n2: int = 20, major: float = 2.0, minor: float = 0.8):
    """The grid ``(X, Y, Z)`` (each ``(n2 + 1, n1 + 1)``) of the embedded torus, for ``plot_surface``."""
    t1, t2 = np.meshgrid(np.linspace(-np.pi, np.pi, n1 + 1), np.linspace(-np.pi, np.pi, n2 + 1))
    P = manifolds.torus_point(np.stack([t1, t2], axis=-1), major, minor)
    return P[..., 0], P[..., 1], P[..., 2]


def sphere_mesh(n_lon: int = 48, n_lat: int = 24, lat_range=(-90.0, 90.0), radius: float = 1.0):
    """The grid ``(X, Y, Z)`` of a latitude band of the sphere (degrees), for ``plot_surface``."""
    lon = np.linspace(-np.pi, np.pi, n_lon + 1)
    lat = np.linspace(np.radians(lat_range[0]), np.radians(lat_range[1]), n_lat + 1)
    LON, LAT = np.meshgrid(lon, lat)
    return (radius * np.cos(LAT) * np.cos(LON), radius * np.cos(LAT) * np.sin(LON), radius * np.sin(LAT))


def _depth_sorted_quads(coll):
    """``Poly3DCollection.do_3d_projection`` for facets of one length, with plain numpy.

    mplot3d sorts the facets one by one through masked arrays (about 0.1 s for the 648 facets
    of the torus, at every draw); this does the same sort on ``(facets, corners)`` arrays
    (stable, furthest first, as ``sorted(..., reverse=True)``), and keeps the result while the
    view and the facets stay the same (an animation with a fixed view redraws the same
    surface at every frame). Returns the same value as mplot3d's method.
    """
    from matplotlib.collections import PolyCollection
    from mpl_toolkits.mplot3d import proj3d

    M = coll.axes.M
    key = (coll._vec, coll._facecolor3d, coll._edgecolor3d, coll._zsortfunc, coll._sort_zpos)
    cache = getattr(coll, "_depth_sort_cache", None)
    if cache is not None and all(a is b for a, b in zip(cache[0], key)) and np.array_equal(cache[1], M):
        return cache[2]
    txs, tys, tzs = proj3d._proj_transform_vec(coll._vec, M)
    n = len(coll._segslices)
    xs, ys, zs = (np.asarray(t).reshape(n, -1) for t in (txs, tys, tzs))
    cface = coll._facecolor3d
    cedge = coll._edgecolor3d
    if len(cface) != n:
        cface = cface.repeat(n, axis=0)
    if len(cedge) != n:
        cedge = cface if len(cedge) == 0 else cedge.repeat(n, axis=0)
    order = np.argsort(-coll._zsortfunc(zs, axis=1), kind="stable")
    PolyCollection.set_verts(coll, np.stack([xs, ys], axis=-1)[order], coll._closed)
    coll._facecolors2d = cface[order]
    coll._edgecolors2d = cedge[order] if len(coll._edgecolor3d) == len(cface) else coll._edgecolor3d
    if coll._sort_zpos is not None:
        z = proj3d._proj_transform_vec(np.array([[0], [0], [coll._sort_zpos], [1]]), M)[2][0]
    else:
        z = np.min(tzs) if tzs.size else np.nan
    coll._depth_sort_cache = (key, M.copy(), z)
    return z


_FAST_CLASSES: dict = {}


def _fast_class(cls):
    """``cls`` (a ``Poly3DCollection`` class) with :func:`_depth_sorted_quads` as its projection."""
    if cls not in _FAST_CLASSES:
        def do_3d_projection(self):
            if (self._A is not None or self._axlim_clip or self._codes3d is not None
                    or len({sl.stop - sl.start for sl in self._segslices}) != 1):
                return cls.do_3d_projection(self)   # colour-mapped, clipped or mixed facets: mplot3d's own
            return _depth_sorted_quads(self)

        _FAST_CLASSES[cls] = type("DepthSorted" + cls.__name__, (cls,), {"do_3d_projection": do_3d_projection})
        _FAST_CLASSES[_FAST_CLASSES[cls]] = _FAST_CLASSES[cls]
    return _FAST_CLASSES[cls]


def sort_facets_fast(surface):
    """Make a surface of ``plot_surface`` depth-sort its facets with plain numpy, and only
    when the view changes: the same pixels as mplot3d's own sort, which goes facet by facet
    through masked arrays (~0.1 s per draw for the chapter's torus, at every frame of an
    animation). Colour-mapped, clipped or mixed-length facets keep mplot3d's sort.

    Returns:
        ``surface`` (its class is now a subclass of its ``Poly3DCollection`` class).

    Raises:
        TypeError: if ``surface`` is not a ``Poly3DCollection``.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    if not isinstance(surface, Poly3DCollection):
        raise TypeError(f"sort_facets_fast: argument 'surface' must be a Poly3DCollection, "
                        f"got {type(surface).__name__}")
    surface.__class__ = _fast_class(type(surface))
    return surface


def add_3d_axes(fig, *args, **kw):
    """``fig.add_subplot(*args, projection="3d", computed_zorder=False)``: artists are drawn in
    the order of their ``zorder``, surfaces first."""
    return fig.add_subplot(*args, projection="3d", computed_zorder=False, **kw)


def style_3d(ax, lim: float, elev: float = 25.0, azim: float = -60.0, zoom: float = 1.3, title=None):
    """Equal aspect, limits ``[-lim, lim]^3``, a fixed view, no axes, and an optional title."""
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=12)
