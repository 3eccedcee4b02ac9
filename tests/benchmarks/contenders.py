"""The contenders of the SE(2) comparisons: geomech and its peer libraries.

Each ``*_contenders`` function takes the same random twists / poses (made by geomech) and
returns ``name -> Contender``: a zero-argument callable doing the whole batch, the number
of elements it handles, and a function returning its result as homogeneous matrices or
twists so that ``run.py`` can check that every contender computes the same thing.

geomech runs on the calling thread (numpy, one core).

Peers (each imported only if installed; a missing one is reported, not fatal):

* **jaxlie** 1.5 on jax's CPU backend, float64 (``jax_enable_x64``), every operation
  ``jax.jit``-compiled and called on arrays already on the device, timed up to
  ``block_until_ready()``. XLA may use several threads: CPU time counts all of them.
* **spatialmath-python**: its ``SE2`` class, one element at a time (a Python loop), on a
  smaller batch; the figure is per element.
* **geomstats** 2.8, numpy backend: ``SpecialEuclidean(2)`` in its default matrix form
  (``exp``/``log`` are generic matrix ``expm``/``logm``) and in its vector form
  ``SpecialEuclidean(2, point_type="vector")`` (closed forms), on smaller batches where
  slow. geomstats has no adjoint of SE(2).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from geomech import SE2, hat

__all__ = ["Contender", "load_peers", "batched_contenders", "single_contenders"]


@dataclass
class Contender:
    fn: object  # zero-argument callable, one batch
    n: int  # elements per call
    result: object  # zero-argument callable -> numpy result in geomech's convention
    note: str = ""


def load_peers() -> dict:
    """Import the peer libraries that are installed: ``name -> module info`` (or an error string)."""
    peers = {}
    try:
        import jax

        jax.config.update("jax_enable_x64", True)
        jax.config.update("jax_platforms", "cpu")
        import jax.numpy as jnp
        import jaxlie

        peers["jaxlie"] = {"jax": jax, "jnp": jnp, "jaxlie": jaxlie}
    except Exception as exc:  # noqa: BLE001
        peers["jaxlie"] = f"not available: {exc}"
    try:
        import spatialmath as sm

        peers["spatialmath"] = {"sm": sm}
    except Exception as exc:  # noqa: BLE001
        peers["spatialmath"] = f"not available: {exc}"
    try:
        os.environ.setdefault("GEOMSTATS_BACKEND", "numpy")
        from geomstats.geometry.special_euclidean import SpecialEuclidean

        peers["geomstats"] = {
            "matrix": SpecialEuclidean(2),
            "vector": SpecialEuclidean(2, point_type="vector"),
        }
    except Exception as exc:  # noqa: BLE001
        peers["geomstats"] = f"not available: {exc}"
    return peers


# --------------------------------------------------------------------------- conversions
def _gs_vec_from_twist(xi):  # geomstats vector form orders (theta, x, y)
    return np.ascontiguousarray(xi[:, [2, 0, 1]])


def _gs_vec_from_pose(g: SE2):
    xyt = g.xy_theta()
    return np.ascontiguousarray(xyt[:, [2, 0, 1]])


def _pose_from_gs_vec(v):
    return SE2.from_xy_theta(v[:, 1], v[:, 2], v[:, 0]).as_matrix()


def _sm_list(sm, mats):
    return [sm.SE2(m, check=False) for m in mats]


# --------------------------------------------------------------------------- batched
def batched_contenders(op: str, xi: np.ndarray, g: SE2, h: SE2, peers: dict, small: dict) -> dict:
    """Contenders of one batched operation ``op`` in {"exp", "log", "compose", "adjoint"}.

    Args:
        xi: twists ``(N, 3)``; ``g``, ``h``: poses of batch ``(N,)`` (``g = exp(xi)``).
        small: batch sizes for the slow peers, ``name -> n``.
    """
    N = xi.shape[0]
    out = {}
    # ---- geomech
    if op == "exp":
        out["geomech"] = Contender(lambda: SE2.exp(xi), N, lambda: SE2.exp(xi).as_matrix())
    elif op == "log":
        out["geomech"] = Contender(lambda: g.log(), N, lambda: g.log())
    elif op == "compose":
        out["geomech"] = Contender(lambda: g @ h, N, lambda: (g @ h).as_matrix())
    elif op == "adjoint":
        out["geomech"] = Contender(lambda: g.adjoint(), N, lambda: g.adjoint())

    # ---- jaxlie, jit, float64
    jl = peers.get("jaxlie")
    if isinstance(jl, dict):
        jax, jnp, jaxlie = jl["jax"], jl["jnp"], jl["jaxlie"]
        X = jax.device_put(jnp.asarray(xi))
        P = jax.device_put(jnp.asarray(g.parameters))
        Q = jax.device_put(jnp.asarray(h.parameters))
        if op == "exp":
            f = jax.jit(lambda t: jaxlie.SE2.exp(t).parameters())
            args = (X,)
            res = lambda: np.asarray(jax.jit(lambda t: jaxlie.SE2.exp(t).as_matrix())(X))  # noqa: E731
        elif op == "log":
            f = jax.jit(lambda p: jaxlie.SE2(p).log())
            args = (P,)
            res = lambda: np.asarray(f(P))  # noqa: E731
        elif op == "compose":
            f = jax.jit(lambda p, q: (jaxlie.SE2(p) @ jaxlie.SE2(q)).parameters())
            args = (P, Q)
            res = lambda: SE2(np.asarray(f(P, Q))).as_matrix()  # noqa: E731
        else:
            f = jax.jit(lambda p: jaxlie.SE2(p).adjoint())
            args = (P,)
            res = lambda: np.asarray(f(P))  # noqa: E731
        out["jaxlie (jit)"] = Contender(lambda: f(*args).block_until_ready(), N, res)

    # ---- spatialmath, per element
    smd = peers.get("spatialmath")
    if isinstance(smd, dict):
        sm = smd["sm"]
        n = small["spatialmath"]
        if op == "exp":
            tw = [np.array(r) for r in xi[:n]]
            out["spatialmath (loop)"] = Contender(
                lambda: [sm.SE2.Exp(t) for t in tw], n, lambda: np.array([sm.SE2.Exp(t).A for t in tw]))
        else:
            A = _sm_list(sm, g[:n].as_matrix())
            B = _sm_list(sm, h[:n].as_matrix())
            if op == "log":
                out["spatialmath (loop)"] = Contender(
                    lambda: [a.log(twist=True) for a in A], n, lambda: np.array([a.log(twist=True) for a in A]))
            elif op == "compose":
                out["spatialmath (loop)"] = Contender(
                    lambda: [a * b for a, b in zip(A, B)], n, lambda: np.array([(a * b).A for a, b in zip(A, B)]))
            else:
                out["spatialmath (loop)"] = Contender(
                    lambda: [a.Ad() for a in A], n, lambda: np.array([a.Ad() for a in A]))

    # ---- geomstats, matrix and vector forms
    gsd = peers.get("geomstats")
    if isinstance(gsd, dict) and op != "adjoint":
        Gm, Gv = gsd["matrix"], gsd["vector"]
        nm, nv = small["geomstats_matrix"], small["geomstats_vector"]
        if op == "compose":
            nm = small["geomstats_matrix_compose"]
        if op == "exp":
            Xm = hat(xi[:nm])
            out["geomstats (matrix)"] = Contender(lambda: Gm.exp(Xm), nm, lambda: Gm.exp(Xm))
            Xv = _gs_vec_from_twist(xi[:nv])
            out["geomstats (vector)"] = Contender(lambda: Gv.exp(Xv), nv, lambda: _pose_from_gs_vec(Gv.exp(Xv)))
        elif op == "log":
            Pm = g[:nm].as_matrix()
            out["geomstats (matrix)"] = Contender(
                lambda: Gm.log(Pm), nm, lambda: np.stack([Gm.log(Pm)[:, 0, 2], Gm.log(Pm)[:, 1, 2], Gm.log(Pm)[:, 1, 0]], -1))
            Pv = _gs_vec_from_pose(g[:nv])
            out["geomstats (vector)"] = Contender(
                lambda: Gv.log(Pv), nv, lambda: Gv.log(Pv)[:, [1, 2, 0]])
        else:
            Pm, Qm = g[:nm].as_matrix(), h[:nm].as_matrix()
            out["geomstats (matrix)"] = Contender(lambda: Gm.compose(Pm, Qm), nm, lambda: Gm.compose(Pm, Qm))
            Pv, Qv = _gs_vec_from_pose(g[:nv]), _gs_vec_from_pose(h[:nv])
            out["geomstats (vector)"] = Contender(
                lambda: Gv.compose(Pv, Qv), nv, lambda: _pose_from_gs_vec(Gv.compose(Pv, Qv)))
    return out


def reference_result(op: str, xi, g: SE2, h: SE2, n: int):
    """geomech's result on the first ``n`` elements, in the form the contenders return."""
    if op == "exp":
        return SE2.exp(xi[:n]).as_matrix()
    if op == "log":
        return g[:n].log()
    if op == "compose":
        return (g[:n] @ h[:n]).as_matrix()
    return np.ascontiguousarray(g[:n].adjoint())


# --------------------------------------------------------------------------- single element
def single_contenders(op: str, x1: np.ndarray, g1: SE2, h1: SE2, peers: dict) -> dict:
    """One-element ``exp`` / ``compose`` (``g1 @ h1``) for every contender."""
    out = {}
    if op == "exp":
        out["geomech"] = lambda: SE2.exp(x1)
    else:
        out["geomech"] = lambda: g1 @ h1
    jl = peers.get("jaxlie")
    if isinstance(jl, dict):
        jax, jnp, jaxlie = jl["jax"], jl["jnp"], jl["jaxlie"]
        if op == "exp":
            f = jax.jit(lambda t: jaxlie.SE2.exp(t).parameters())
            a = jax.device_put(jnp.asarray(x1))
            out["jaxlie (jit)"] = lambda: f(a).block_until_ready()
        else:
            f = jax.jit(lambda p, q: (jaxlie.SE2(p) @ jaxlie.SE2(q)).parameters())
            p, q = jax.device_put(jnp.asarray(g1.parameters)), jax.device_put(jnp.asarray(h1.parameters))
            out["jaxlie (jit)"] = lambda: f(p, q).block_until_ready()
    smd = peers.get("spatialmath")
    if isinstance(smd, dict):
        sm = smd["sm"]
        if op == "exp":
            t = np.array(x1)
            out["spatialmath"] = lambda: sm.SE2.Exp(t)
        else:
            A, B = sm.SE2(g1.as_matrix(), check=False), sm.SE2(h1.as_matrix(), check=False)
            out["spatialmath"] = lambda: A * B
    gsd = peers.get("geomstats")
    if isinstance(gsd, dict):
        Gv = gsd["vector"]
        if op == "exp":
            v = np.array([x1[2], x1[0], x1[1]])
            out["geomstats (vector)"] = lambda: Gv.exp(v)
        else:
            xg, xh = g1.xy_theta(), h1.xy_theta()
            pv, qv = np.array([xg[2], xg[0], xg[1]]), np.array([xh[2], xh[0], xh[1]])
            out["geomstats (vector)"] = lambda: Gv.compose(pv, qv)
    return out
