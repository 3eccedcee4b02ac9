"""Benchmarks of geomech beside its peers, and the book's own timings (``make bench``).

Writes ``book/_generated/benchmarks.json`` (the data) and ``book/_generated/benchmarks.md``
(a report), which the book page ``book/computational_notes.ipynb`` renders. Run it in the
benchmark environment (``.venv-bench``, made by ``make bench``)::

    make bench                 # everything, notebook execution timed with nbclient
    make bench BENCH_BOOK=1    # also a clean `jupyter-book build` into a temporary folder
    .venv-bench/bin/python tests/benchmarks/run.py --quick --only se2   # a smoke test

The method (interleaved contenders, medians of repeats, CPU and wall time) is described in
``harness.py``. Targets are checked on a 2-core machine in float64; see TARGETS below.
"""

from __future__ import annotations

import argparse
import cProfile
import importlib
import io
import json
import os
import pkgutil
import pstats
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("GEOMSTATS_BACKEND", "numpy")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
sys.path.insert(1, str(HERE.parent))  # tests/book_toc.py

from harness import interleaved, load_average, machine_info, peak_allocation, per_call  # noqa: E402

import geomech  # noqa: E402
from geomech import SE2, KinematicSnake, paper_gait  # noqa: E402

SECTIONS = ("se2", "single", "snake", "widgets", "import", "notebooks")
# Timed with the process's CPU clock: XLA computes on its own threads, and geomech splits large
# batches over threads ("geomech (1 thread)" is the same call on the calling thread only).
JAX = ("jaxlie (jit)",)
THREADED = JAX + ("geomech", "geomech (numpy path)")
ONE = "geomech (1 thread)"


# --------------------------------------------------------------------------- helpers
def r4(x):
    return None if x is None else float(f"{x:.4g}")


def profile_text(fn, lines: int = 12, calls: int = 1) -> str:
    """The top functions of ``fn`` by own time (cProfile); numpy ufunc time shows in their callers."""
    pr = cProfile.Profile()
    pr.enable()
    for _ in range(calls):
        fn()
    pr.disable()
    s = io.StringIO()
    st = pstats.Stats(pr, stream=s).strip_dirs().sort_stats("tottime")
    st.print_stats(lines)
    text = s.getvalue()
    start = text.find("   ncalls")
    return text[start:].rstrip() if start >= 0 else text.strip()


def memory_breakdown(fn, lines: int = 6) -> str:
    import tracemalloc

    tracemalloc.start(5)
    fn()
    snap = tracemalloc.take_snapshot()
    tracemalloc.stop()
    stats = snap.statistics("lineno")[:lines]
    return "\n".join(str(s) for s in stats)


class Report:
    def __init__(self):
        self.targets = []
        self.results = {}

    def target(self, id, name, value, unit, limit, cmp="<=", peers=None, details=None, wall=None,
               estimated=False, profile=None, group=""):
        met = None if value is None else bool(value <= limit if cmp == "<=" else value >= limit)
        entry = {
            "id": id, "group": group, "name": name, "value": r4(value), "unit": unit,
            "target": limit, "comparison": cmp, "met": met, "wall": r4(wall),
            "estimated": estimated, "peers": peers or {}, "details": details or {},
        }
        if profile and met is False:
            entry["profile"] = profile
        self.targets.append(entry)
        flag = {True: "met", False: "MISSED", None: "n/a"}[met]
        print(f"  [{flag:6s}] {name}: {r4(value)} {unit} (target {cmp} {limit})", flush=True)
        return entry


# --------------------------------------------------------------------------- SE(2), batched
def bench_se2(rep: Report, quick: bool):
    from contenders import NUMPY_PATH, batched_contenders, load_peers, reference_result

    N = 10_000 if quick else 1_000_000
    repeats = 3 if quick else 7
    small = {
        "spatialmath": 50 if quick else 400,
        "geomstats_matrix": 20 if quick else 200,
        "geomstats_matrix_compose": N,
        "geomstats_vector": 1000 if quick else 20_000,
    }
    peers = load_peers()
    rep.results["peers_available"] = {k: (v if isinstance(v, str) else "yes") for k, v in peers.items()}
    rng = np.random.default_rng(2026)
    xi = rng.normal(size=(N, 3))
    g = SE2.exp(xi)
    h = SE2.exp(rng.normal(size=(N, 3)))
    batched = {}
    for op in ("exp", "log", "compose", "adjoint"):
        print(f"SE(2) {op}, N = {N}", flush=True)
        cont = batched_contenders(op, xi, g, h, peers, small)
        rows = {}
        for name, c in cont.items():
            n = min(c.n, 1000)
            try:
                res = np.asarray(c.result())[:n]
                ref = reference_result(op, xi, g, h, n)
                diff = float(np.max(np.abs(res - ref)))
            except Exception as exc:  # noqa: BLE001
                diff = f"could not compare: {exc}"
            rows[name] = {"n": c.n, "max_abs_diff_vs_geomech": r4(diff) if not isinstance(diff, str) else diff}
        loops = {k: per_call(c.fn, 0.01 if quick else 0.04) for k, c in cont.items()}
        samples = interleaved({k: c.fn for k, c in cont.items()}, repeats=repeats, loops=loops, threaded=THREADED)
        for name, s in samples.items():
            n = cont[name].n
            rows[name].update(s.as_dict(scale=1e9 / n))  # ns per element
            rows[name]["agrees"] = isinstance(rows[name]["max_abs_diff_vs_geomech"], float) and rows[name]["max_abs_diff_vs_geomech"] < 1e-8
        # memory of geomech's operation
        peak, out = peak_allocation(cont["geomech"].fn)
        in_bytes = {"exp": xi.nbytes, "log": g.parameters.nbytes, "compose": g.parameters.nbytes + h.parameters.nbytes,
                    "adjoint": g.parameters.nbytes}[op]
        out_arr = out.parameters if isinstance(out, SE2) else out
        out_bytes = out_arr.nbytes
        rows["geomech"]["peak_alloc_bytes"] = peak
        rows["geomech"]["in_out_bytes"] = in_bytes + out_bytes
        batched[op] = rows
        for name, row in rows.items():
            print(f"    {name:22s} {row['cpu']:>12.4g} ns/element (wall {row['wall']:.4g}), n = {row['n']}, "
                  f"agrees: {row['agrees']}", flush=True)
    # The memory-traffic floor of compose: one ufunc pass reading 64 and writing 32 bytes per
    # element, as g @ h must (two (N, 4) inputs, one (N, 4) output), into fresh memory; on one
    # thread, and split over the threads geomech uses.
    a4, b4 = np.random.default_rng(1).normal(size=(2, 4 * N))
    floor = interleaved({"add": lambda: np.add(a4, b4)}, repeats=repeats)["add"].cpu / N * 1e9
    floor_threads = interleaved({"add": lambda: _threaded_add(a4, b4)}, repeats=repeats)["add"].wall / N * 1e9
    rep.results["batched"] = {"N": N, "ops": batched, "memory_floor_compose_ns": r4(floor),
                              "memory_floor_compose_threads_wall_ns": r4(floor_threads),
                              "threads": geomech.get_num_threads()}

    for op, rows in batched.items():
        ours, ours_wall = rows[ONE]["cpu"], rows["geomech"]["wall"]
        peer_rows = {k: v for k, v in rows.items() if not k.startswith("geomech")}
        peers_fig = {k: {"value": v["cpu"], "unit": "ns/element", "wall": v["wall"], "n": v["n"],
                         "agrees": v["agrees"], "speedup_of_geomech_wall": r4(v["wall"] / ours_wall)}
                     for k, v in peer_rows.items()}
        prof = profile_text(batched_contenders(op, xi, g, h, {}, small)[ONE].fn)
        if op == "compose":
            prof = compose_floor_note(floor, floor_threads, ours, ours_wall,
                                      rows.get("spatialmath (loop)", {}).get("wall"),
                                      rows.get(NUMPY_PATH, {}).get("wall")) + "\n" + prof
        rep.target(f"se2_{op}_batched", f"batched SE(2) {op}, N = {N:,} (one thread, CPU time)", ours, "ns/element",
                   40, "<=", peers=peers_fig, wall=rows[ONE]["wall"], group="se2", profile=prof,
                   details={"threads": geomech.get_num_threads(), "wall_ns_with_threads": ours_wall})
        # Speed-ups as a user sees them: wall-clock times, geomech as it comes (large batches on
        # every CPU), jax as it comes (XLA threads), spatialmath's loop on one thread.
        for peer, need in (("jaxlie (jit)", 2), ("spatialmath (loop)", 1000)):
            if peer in rows:
                rep.target(f"se2_{op}_vs_{peer.split()[0]}", f"batched {op}: speed-up over {peer} (wall time)",
                           rows[peer]["wall"] / ours_wall, "x", need, ">=", peers={peer: peers_fig[peer]},
                           details={"metric": "wall", "geomech_ns": ours_wall, "peer_ns": rows[peer]["wall"],
                                    "threads": geomech.get_num_threads(),
                                    "one_thread_cpu_ratio": r4(rows[peer]["cpu"] / ours) if peer not in THREADED else None},
                           group="se2", profile=prof)
        ratio = rows["geomech"]["peak_alloc_bytes"] / rows["geomech"]["in_out_bytes"]
        mem_prof = None
        if ratio > 3:
            mem_prof = memory_breakdown(batched_contenders(op, xi, g, h, {}, small)["geomech"].fn)
        rep.target(f"se2_{op}_memory", f"batched {op}: peak allocation / (inputs + outputs)", ratio, "x", 3, "<=",
                   details={"peak_alloc_MB": r4(rows["geomech"]["peak_alloc_bytes"] / 1e6),
                            "in_out_MB": r4(rows["geomech"]["in_out_bytes"] / 1e6)}, group="memory", profile=mem_prof)
    # "Batched adjoint at least as fast" (issue 5) is read as: the adjoint meets the targets of
    # exp, log and compose (the se2_adjoint_* targets above). Beside exp itself it writes 2.25
    # times the bytes, into fresh memory: the note below measures what that costs.
    fresh = interleaved({"(N, 3, 3)": lambda: np.empty((N, 3, 3)).fill(0.0),
                         "(N, 4)": lambda: np.empty((N, 4)).fill(0.0)}, repeats=repeats)
    rep.results["batched"]["notes"] = [adjoint_note(batched["exp"][ONE]["cpu"], batched["adjoint"][ONE]["cpu"],
                                                    fresh["(N, 3, 3)"].cpu / N * 1e9, fresh["(N, 4)"].cpu / N * 1e9, N)]


def _threaded_add(a, b):
    """``a + b`` into fresh memory, split over threads by geomech's own block runner (as ``g @ h``)."""
    from geomech.se2 import _for_blocks

    a2, b2 = a.reshape(-1, 4), b.reshape(-1, 4)
    out = np.empty_like(a2)
    _for_blocks(a2.shape[0], lambda sl: np.add(a2[sl], b2[sl], out=out[sl]))
    return out


def adjoint_note(exp_ns: float, adjoint_ns: float, fresh_adjoint_ns: float, fresh_exp_ns: float, n: int) -> str:
    """Why the adjoint, which computes less than exp, may take longer: the size of its fresh output."""
    big, small = 72 * n / 1e6, 32 * n / 1e6
    return (f"The issue's \"batched adjoint at least as fast\" is read as the adjoint meeting the targets of exp, "
            f"log and compose (the adjoint rows of the targets). Beside exp itself, on one thread: the adjoint takes "
            f"{adjoint_ns:.3g} ns per element and exp {exp_ns:.3g}. The adjoint computes less but writes 72 bytes per "
            f"element ({big:.0f} MB at N = {n:,}) where exp writes 32 ({small:.0f} MB). glibc reuses freed blocks "
            f"of up to 32 MiB and maps larger ones anew on every call, pages the kernel must then zero: filling a "
            f"fresh (N, 3, 3) array costs {fresh_adjoint_ns:.3g} ns per element here, a fresh (N, 4) one "
            f"{fresh_exp_ns:.3g}.")


def compose_floor_note(floor: float, floor_threads: float, ours: float, ours_wall: float, spatialmath_ns,
                       numpy_path_ns=None) -> str:
    k = geomech.get_num_threads()
    how = ("geomech's compiled kernel (geomech/_kernels.c), one pass over the data" if geomech.compiled_kernels()
           else "geomech's numpy path (no compiled kernel built): three ufunc passes (two complex products and "
                "a sum) over each cache-resident block")
    note = (f"g @ h moves 96 bytes per element (reads two poses, writes one). One numpy pass with the same memory "
            f"traffic (np.add of two 4N arrays into a new one) takes {floor:.3g} ns per element here on one thread "
            f"and {floor_threads:.3g} ns (wall) split over {k} threads. Compose runs {how}: {ours:.3g} ns on one "
            f"thread and {ours_wall:.3g} ns (wall) on {k}")
    if numpy_path_ns:
        note += f"; the numpy path takes {numpy_path_ns:.3g} ns (wall) on {k}"
    note += "."
    if spatialmath_ns:
        need = spatialmath_ns / 1000
        note += (f" 1000x spatialmath's {spatialmath_ns / 1e3:.3g} us per element needs {need:.3g} ns per element, "
                 f"{need / floor_threads:.2g} times the cost of that single pass on {k} threads (a speed-up of "
                 f"{spatialmath_ns / floor_threads:.0f}x at most for any code that reads and writes the data once).")
    return note


# --------------------------------------------------------------------------- SE(2), one element
def bench_single(rep: Report, quick: bool):
    from contenders import load_peers, single_contenders

    peers = load_peers()
    x1 = np.array([0.7, -0.3, 1.1])
    g1 = SE2.from_xy_theta(1.0, 2.0, 0.4)
    h1 = SE2.from_xy_theta(-0.5, 0.3, -1.2)
    rep.results["single"] = {}
    for op in ("exp", "compose"):
        print(f"SE(2) single {op}", flush=True)
        cont = single_contenders(op, x1, g1, h1, peers)
        loops = {k: per_call(f, 0.02 if quick else 0.05) for k, f in cont.items()}
        samples = interleaved(cont, repeats=3 if quick else 9, loops=loops, threaded=JAX)
        rows = {k: s.as_dict(scale=1e6) for k, s in samples.items()}  # us per call
        rep.results["single"][op] = rows
        for k, v in rows.items():
            print(f"    {k:22s} {v['cpu']:.4g} us/call (wall {v['wall']:.4g})", flush=True)
        ours = rows["geomech"]["cpu"]
        rep.target(f"se2_{op}_single", f"single-element {op}", ours, "us/call", 3.0, "<=",
                   peers={k: {"value": v["cpu"], "unit": "us/call", "wall": v["wall"],
                              "speedup_of_geomech": r4(v["cpu"] / ours)} for k, v in rows.items() if k != "geomech"},
                   wall=rows["geomech"]["wall"], group="single",
                   profile=profile_text(cont["geomech"], calls=2000))


# --------------------------------------------------------------------------- snake
def _reference_connection(snake, alpha):
    """The Jacobian-propagation path the fast connection replaced (pfaffian + Cramer's rule)."""
    from geomech.locomotion.snake import _adj3, _det3

    om = snake.pfaffian(alpha)
    num, det = -_adj3(om[..., :3]) @ om[..., 3:], _det3(om[..., :3])
    with np.errstate(divide="ignore", invalid="ignore"):
        return num / det[..., None, None]


def bench_snake(rep: Report, quick: bool):
    snake = KinematicSnake.paper()
    n = 100 if quick else 1000
    a = np.linspace(-2.5, 2.5, n)
    grid = np.stack(np.meshgrid(a, a, indexing="ij"), axis=-1)  # contains the singular diagonal
    print(f"connection on a {n} x {n} grid", flush=True)
    sub = grid[::10, ::10] if n >= 1000 else grid
    ref_fn = lambda: _reference_connection(snake, sub)  # noqa: E731
    fast = snake.connection(sub, singular="nan")
    ref = ref_fn()
    ok = np.isfinite(ref) & np.isfinite(fast)  # fast: NaN where |D| <= 1e-13 (singular="nan")
    agree = float(np.max(np.abs(fast[ok] - ref[ok]) / np.maximum(1.0, np.abs(ref[ok]))))
    samples = interleaved({"geomech": lambda: snake.connection(grid, singular="nan"), "reference": ref_fn},
                          repeats=3 if quick else 7)
    ours = samples["geomech"].cpu / grid[..., 0].size * 1e9
    ref_ns = samples["reference"].cpu / sub[..., 0].size * 1e9
    rep.results["connection"] = {"grid": [n, n], "ns_per_point": r4(ours), "wall_ns_per_point": r4(samples["geomech"].wall / grid[..., 0].size * 1e9),
                                 "reference_ns_per_point": r4(ref_ns), "reference_grid": list(sub.shape[:2]),
                                 "max_rel_diff_vs_reference": r4(agree)}
    rep.target("snake_connection_grid", f"three-link connection on a {n} x {n} shape grid", ours, "ns/point", 60, "<=",
               wall=samples["geomech"].wall / grid[..., 0].size * 1e9, group="snake",
               details={"reference_jacobian_path_ns_per_point": r4(ref_ns), "speedup_over_reference": r4(ref_ns / ours),
                        "max_rel_diff_vs_reference": r4(agree)},
               profile=profile_text(lambda: snake.connection(grid, singular="nan")))

    print("one period of the paper's gait", flush=True)
    gait = paper_gait("25deg")
    ref_steps = 1 << 15
    ref_pose = snake.simulate(gait, steps_per_period=ref_steps).g[-1].parameters
    errors = {}
    chosen = None
    for m in (256, 384, 448, 512, 544, 576, 608, 640, 768, 1024):
        err = float(np.max(np.abs(snake.simulate(gait, steps_per_period=m).g[-1].parameters - ref_pose)))
        errors[m] = r4(err)
        if chosen is None and err < 1e-12:
            chosen = m
    chosen = chosen or 1024
    fns = {"chosen": lambda: snake.simulate(gait, steps_per_period=chosen),
           "default (512)": lambda: snake.simulate(gait)}
    loops = {k: per_call(f, 0.05) for k, f in fns.items()}
    samples = interleaved(fns, repeats=5 if quick else 15, loops=loops)
    ms = samples["chosen"].cpu * 1e3
    rep.results["simulate"] = {"steps_per_period": chosen, "error": errors[chosen], "errors_by_steps": errors,
                               "reference_steps": ref_steps, "ms": r4(ms), "wall_ms": r4(samples["chosen"].wall * 1e3),
                               "default_512_ms": r4(samples["default (512)"].cpu * 1e3)}
    rep.target("snake_simulate_period", f"one period of the paper's gait, {chosen} RKMK4 steps "
               f"(final-pose error {errors[chosen]:.2g} < 1e-12)", ms, "ms", 1.0, "<=",
               wall=samples["chosen"].wall * 1e3, group="snake",
               details={"steps_per_period": chosen, "final_pose_error": errors[chosen],
                        "reference_steps_per_period": ref_steps, "errors_by_steps": errors,
                        "default_512_steps_ms": r4(samples["default (512)"].cpu * 1e3)},
               profile=profile_text(fns["chosen"], calls=20))


# --------------------------------------------------------------------------- widgets
def discover_explorers():
    from geomech_book import explorers
    from geomech_book.explorers.base import Explorer

    found = {}
    errors = {}
    for mod in pkgutil.iter_modules(explorers.__path__):
        name = f"geomech_book.explorers.{mod.name}"
        try:
            m = importlib.import_module(name)
        except Exception as exc:  # noqa: BLE001 - a widget being written may not import yet
            errors[name] = f"{type(exc).__name__}: {exc}"
            continue
        for obj in vars(m).values():
            if isinstance(obj, type) and issubclass(obj, Explorer) and obj is not Explorer and obj.__module__ == name:
                found[f"{mod.name}.{obj.__name__}"] = obj
    return found, errors


def bench_widgets(rep: Report, quick: bool):
    import matplotlib

    matplotlib.use("Agg")
    # As in a kernel with matplotlib-inline: format_display_data (Explorer.update) renders
    # the figure to PNG with bbox_inches="tight"; outside IPython it would only give text.
    from IPython.core.interactiveshell import InteractiveShell
    from IPython.core.pylabtools import select_figure_formats

    select_figure_formats(InteractiveShell.instance(), {"png"}, bbox_inches="tight")
    explorers, import_errors = discover_explorers()
    per_widget = {}
    worst = (0.0, None)
    worst_wall = 0.0
    changes = 3 if quick else 5
    for key, cls in sorted(explorers.items()):
        print(f"widget {key}", flush=True)
        try:
            t0 = time.perf_counter()
            ex = cls()
            build_ms = (time.perf_counter() - t0) * 1e3
        except Exception as exc:  # noqa: BLE001
            per_widget[key] = {"error": f"{type(exc).__name__}: {exc}"}
            continue
        sliders = {}
        for name, ctl in ex.controls.items():
            lo, hi = float(ctl.min), float(ctl.max)
            default = float(ctl.value)
            values = [lo + (hi - lo) * f for f in np.linspace(0.15, 0.85, changes)]
            cpu, wall = [], []
            for v in values:
                c0, w0 = time.thread_time(), time.perf_counter()
                ex.set(**{name: v})
                wall.append(time.perf_counter() - w0)
                cpu.append(time.thread_time() - c0)
            ex.set(**{name: default})
            sliders[name] = {"cpu_ms": r4(statistics.median(cpu) * 1e3), "wall_ms": r4(statistics.median(wall) * 1e3)}
        slowest = max(sliders, key=lambda k: sliders[k]["cpu_ms"]) if sliders else None
        redraw = []
        for _ in range(3):  # the model and the artists alone, without rendering the PNG
            c0 = time.thread_time()
            ex._redraw()
            redraw.append(time.thread_time() - c0)
        per_widget[key] = {"build_ms": r4(build_ms), "sliders": sliders, "slowest_slider": slowest,
                           "redraw_without_png_ms": r4(statistics.median(redraw) * 1e3),
                           "cpu_ms": sliders[slowest]["cpu_ms"] if slowest else None,
                           "wall_ms": sliders[slowest]["wall_ms"] if slowest else None,
                           "png_bytes": len(ex.output.outputs[0]["data"].get("image/png", "")) if ex.output.outputs else 0}
        if slowest and sliders[slowest]["cpu_ms"] > worst[0]:
            worst = (sliders[slowest]["cpu_ms"], (key, ex, slowest))
            worst_wall = sliders[slowest]["wall_ms"]
    rep.results["widgets"] = {"explorers": per_widget, "import_errors": import_errors, "changes_per_slider": changes}
    prof = None
    if worst[1] is not None:
        key, ex, sl = worst[1]
        ctl = ex.controls[sl]
        share = [v["redraw_without_png_ms"] / v["cpu_ms"] for v in per_widget.values() if v.get("cpu_ms")]
        prof = (f"Recomputing the model and updating the artists (Explorer._redraw) takes at most "
                f"{max(share):.0%} of a control change in every widget; the rest is matplotlib drawing the "
                f"figure and encoding the PNG (format_display_data, bbox_inches='tight' draws it twice).\n"
                f"{key}, slider {sl!r}:\n" + profile_text(lambda: ex.set(**{sl: 0.5 * (ctl.min + ctl.max)}), lines=14))
    rep.target("widgets_redraw", f"every widget: control change -> recompute + redraw + PNG ({len(per_widget)} explorers)",
               worst[0] if per_widget else None, "ms (slowest slider median)", 100, "<=", wall=worst_wall,
               group="book", details={k: {"ms": v.get("cpu_ms"), "slider": v.get("slowest_slider")} for k, v in per_widget.items()},
               profile=prof)


# --------------------------------------------------------------------------- import
def bench_import(rep: Report, quick: bool):
    code = ("import time; w = time.perf_counter(); c = time.process_time(); import geomech; "
            "print(time.perf_counter() - w, time.process_time() - c)")
    runs = 3 if quick else 9
    subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)  # warm the file cache
    walls, cpus = [], []
    for _ in range(runs):
        out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout.split()
        walls.append(float(out[0]))
        cpus.append(float(out[1]))
    it = subprocess.run([sys.executable, "-X", "importtime", "-c", "import geomech"], capture_output=True, text=True).stderr
    rows = []
    for line in it.splitlines():
        m = re.match(r"import time:\s+(\d+) \|\s+(\d+) \|(\s*)(.+)", line)
        if m:
            rows.append((int(m.group(2)), m.group(4).strip()))
    top = sorted(rows, reverse=True)[:12]
    prof = "cumulative us  module\n" + "\n".join(f"{c:>12d}  {n}" for c, n in top)
    ms = statistics.median(cpus) * 1e3
    rep.results["import"] = {"cpu_ms": r4(ms), "wall_ms": r4(statistics.median(walls) * 1e3), "runs": runs,
                             "slowest_imports_us": {n: c for c, n in top[:8]}}
    rep.target("import_geomech", "import geomech in a fresh interpreter", ms, "ms", 250, "<=",
               wall=statistics.median(walls) * 1e3, group="book", profile=prof,
               details={"runs": runs, "slowest_imports_us": {n: c for c, n in top[:6]}})


# --------------------------------------------------------------------------- notebooks / book
def toc_chapters() -> list:
    from book_toc import toc_entries

    files = toc_entries()
    nbs = [ROOT / (f + ".ipynb") for f in files if (ROOT / (f + ".ipynb")).exists()]
    # chapters not (yet) in the table of contents are executed by `make test` too
    extra = sorted(p for p in (ROOT / "book").glob("*.ipynb") if p not in nbs)
    return nbs + extra


def bench_notebooks(rep: Report, quick: bool, book_build: bool):
    import nbformat
    from nbclient import NotebookClient

    rows = {}
    for path in toc_chapters():
        print(f"executing {path.relative_to(ROOT)}", flush=True)
        nb = nbformat.read(path, as_version=4)
        client = NotebookClient(nb, timeout=600, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}})
        t0 = time.perf_counter()
        try:
            client.execute()
            error = None
        except Exception as exc:  # noqa: BLE001
            error = f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"[:300]
        seconds = time.perf_counter() - t0
        cells = []
        for i, cell in enumerate(nb.cells):
            ex = cell.get("metadata", {}).get("execution", {})
            s, e = ex.get("iopub.execute_input"), ex.get("shell.execute_reply")
            if s and e:
                from datetime import datetime

                d = (datetime.fromisoformat(e.replace("Z", "+00:00")) - datetime.fromisoformat(s.replace("Z", "+00:00"))).total_seconds()
                cells.append((d, i))
        cells.sort(reverse=True)
        rows[str(path.relative_to(ROOT))] = {"seconds": r4(seconds), "error": error,
                                            "slowest_cells": [{"cell": i, "seconds": r4(d)} for d, i in cells[:3]]}
        print(f"    {seconds:.1f} s{'  ERROR ' + error if error else ''}", flush=True)
    total = sum(v["seconds"] for v in rows.values())
    rep.results["notebooks"] = {"chapters": rows, "total_seconds": r4(total), "load_average": load_average()}
    build = None
    if book_build:
        build = clean_book_build()
        rep.results["book_build"] = build
    prof = "slowest cells: " + ", ".join(
        f"{k} cell {c['cell']} ({c['seconds']} s)" for k, v in rows.items() for c in v["slowest_cells"][:1])
    if build is not None:
        rep.target("book_build", "a clean `make book` (jupyter-book build, all notebooks executed)", build["seconds"], "s",
                   300, "<=", wall=build["seconds"], group="book", profile=prof,
                   details={"per_notebook_seconds": build.get("per_notebook_seconds"), "ok": build["ok"]})
    else:
        rep.target("book_build", "a clean `make book`: estimated by executing every notebook (nbclient)", total, "s",
                   300, "<=", wall=total, estimated=True, group="book", profile=prof,
                   details={"per_notebook_seconds": {k: v["seconds"] for k, v in rows.items()},
                            "note": "Sphinx's own build time comes on top; `make bench BENCH_BOOK=1` measures a clean build"})


def clean_book_build() -> dict:
    out = Path(tempfile.mkdtemp(prefix="bench-book-"))
    jb = Path(sys.executable).parent / "jupyter-book"
    print(f"clean jupyter-book build into {out}", flush=True)
    t0 = time.perf_counter()
    proc = subprocess.run([str(jb), "build", str(ROOT), "-W", "-n", "--keep-going", "--path-output", str(out)],
                          capture_output=True, text=True, cwd=ROOT)
    seconds = time.perf_counter() - t0
    log = proc.stdout + proc.stderr
    per = {}
    for m in re.finditer(r"(book/[\w\-]+)\.ipynb: Executed notebook in ([\d.]+) seconds", log):
        per[m.group(1) + ".ipynb"] = float(m.group(2))
    shutil.rmtree(out, ignore_errors=True)
    return {"seconds": r4(seconds), "ok": proc.returncode == 0, "per_notebook_seconds": per,
            "log_tail": log.strip().splitlines()[-5:]}


# --------------------------------------------------------------------------- report
def fmt(x, unit=""):
    if x is None:
        return "–"
    if isinstance(x, str):
        return x
    if abs(x) >= 1000:
        s = f"{x:,.0f}"
    elif abs(x) >= 100:
        s = f"{x:.0f}"
    elif abs(x) >= 10:
        s = f"{x:.1f}"
    else:
        s = f"{x:.3g}"
    return s + (f" {unit}" if unit else "")


def render_markdown(data: dict) -> str:
    m = data["machine"]
    L = ["# geomech benchmarks", "",
         f"Measured {m['date']} on {m['cpu_model']} ({m['cores']} cores, {m['memory_gib']} GiB), "
         f"Python {m['python']}, numpy {m['numpy']}; load average {m['load_average_start']} at the start and "
         f"{data['load_average_end']} at the end (the machine is shared).", ""]
    L += ["## Targets", "", "| target | measured | wall | required | met |", "| --- | --- | --- | --- | --- |"]
    for t in data["targets"]:
        met = {True: "yes", False: "**no**", None: "–"}[t["met"]] + (" (estimate)" if t["estimated"] else "")
        L.append(f"| {t['name']} | {fmt(t['value'], t['unit'])} | {fmt(t['wall'])} | {t['comparison']} {fmt(t['target'])} | {met} |")
    L.append("")
    b = data["results"].get("batched")
    if b:
        names = []
        for rows in b["ops"].values():
            for k in rows:
                if k not in names:
                    names.append(k)
        L += [f"## Batched SE(2), ns per element (wall time; geomech and jaxlie at N = {b['N']:,})", "",
              f"geomech as it comes splits batches this large over {b.get('threads', '?')} threads and jax computes on "
              "its own threads; \"geomech (1 thread)\" is the same call on the calling thread, with its CPU time in "
              "brackets (the figure of the ns-per-element targets). Speed-ups compare wall times.", "",
              "| operation | " + " | ".join(names) + " | geomech vs best peer |",
              "| --- |" + " --- |" * (len(names) + 1)]
        for op, rows in b["ops"].items():
            ours = rows["geomech"]["wall"]
            # the fastest peer that computes the same thing
            peers = {k: v["wall"] for k, v in rows.items() if not k.startswith("geomech") and v.get("agrees", True)}
            best = min(peers, key=peers.get) if peers else None
            cells = []
            for k in names:
                if k not in rows:
                    cells.append("–")
                    continue
                c = fmt(rows[k]["wall"]) + (f" (CPU {fmt(rows[k]['cpu'])})" if k == ONE else "")
                cells.append(c + ("" if rows[k].get("agrees", True) else " (differs)"))
            versus = f"{fmt(peers[best] / ours)}x faster than {best}" if best else "no peer measured"
            L.append(f"| {op} | " + " | ".join(cells) + f" | {versus} |")
        smaller = [f"{k} N = {v['n']:,} ({op})" for op, rows in b["ops"].items() for k, v in rows.items() if v["n"] != b["N"]]
        L += ["", ("Smaller batches of the slower peers: " + ", ".join(smaller) + ".") if smaller else "", ""]
        for note in b.get("notes", []):
            L += [note, ""]
    s = data["results"].get("single")
    if s:
        names = list(next(iter(s.values())))
        L += ["## One element, microseconds per call", "", "| operation | " + " | ".join(names) + " |",
              "| --- |" + " --- |" * len(names)]
        for op, rows in s.items():
            L.append(f"| {op} | " + " | ".join(fmt(rows[k]["cpu"]) if k in rows else "–" for k in names) + " |")
        L.append("")
    w = data["results"].get("widgets")
    if w:
        L += ["## Widgets: one control change (ms, median)", "", "| explorer | slowest slider | CPU | wall | build |",
              "| --- | --- | --- | --- | --- |"]
        for k, v in w["explorers"].items():
            if "error" in v:
                L.append(f"| {k} | error: {v['error']} | | | |")
            else:
                L.append(f"| {k} | {v['slowest_slider']} | {fmt(v['cpu_ms'])} | {fmt(v['wall_ms'])} | {fmt(v['build_ms'])} |")
        for k, e in w["import_errors"].items():
            L.append(f"| {k} | does not import: {e} | | | |")
        L.append("")
    nb = data["results"].get("notebooks")
    if nb:
        L += ["## Chapters: execution time (s, wall)", "", "| notebook | seconds | slowest cell |", "| --- | --- | --- |"]
        for k, v in nb["chapters"].items():
            sc = v["slowest_cells"][0] if v["slowest_cells"] else None
            L.append(f"| {k} | {fmt(v['seconds'])}{' (error)' if v['error'] else ''} | "
                     f"{'cell ' + str(sc['cell']) + ', ' + fmt(sc['seconds']) + ' s' if sc else '–'} |")
        L += [f"| total | {fmt(nb['total_seconds'])} | |", ""]
    missed = [t for t in data["targets"] if t["met"] is False]
    if missed:
        L += ["## Missed targets: profiles", ""]
        for t in missed:
            L += [f"**{t['name']}**: {fmt(t['value'], t['unit'])}, required {t['comparison']} {fmt(t['target'])}.", ""]
            if t.get("profile"):
                L += ["```text", t["profile"], "```", ""]
    L += ["## Method", "", data["method"], ""]
    L += ["## Machine", "", "```json", json.dumps(m, indent=1), "```", ""]
    return "\n".join(L)


METHOD = (
    "Contenders of a comparison are interleaved (every repeat runs each of them, in a rotated order) and each figure "
    "is the median over the repeats. In every repeat a contender first runs untimed for 0.15 s, then is timed "
    "(for about 0.04 s or at least one call): timed straight after another contender, it would run in that one's "
    "wake (jax's runtime threads spin on for tens of milliseconds after a call; a core left idle by a one-thread "
    "peer starts slow). geomech runs as it comes (batches of at least 131072 elements are split over "
    "the CPUs, geomech.set_num_threads) and on one thread. The ns-per-element targets use the one-thread CPU time "
    "(time.thread_time), which does not grow when other jobs compete for the cores; the speed-ups over the peers "
    "compare wall-clock times, as a user sees them: geomech and jax as they come (both may use every core), "
    "spatialmath and geomstats on one thread, as they run. The CPU figures of threaded contenders are the whole "
    "process's (time.process_time), listed for reference only. "
    "geomech's batched operations run its compiled kernels where they were built (geomech.compiled_kernels()); "
    "'geomech (numpy path)' is the same call with them off. "
    "geomech and jaxlie run at N = 10^6; spatialmath (one element at a "
    "time in a Python loop) and geomstats (matrix form: generic expm/logm) on smaller batches, reported per "
    "element. jaxlie: jax CPU backend, float64, jit-compiled, inputs on the device, timed to "
    "block_until_ready(). Every peer's result is checked against geomech's on the first 1000 elements. Memory: "
    "tracemalloc's peak during the call (numpy reports its allocations), i.e. outputs plus temporaries. "
    "Widgets: matplotlib Agg; each control is set to 5 values across its range through Explorer.set(), which "
    "recomputes the model, redraws and renders the PNG the Output widget shows (Explorer.render_png). Import: "
    "median of fresh interpreters. Chapters: each notebook executed with nbclient (wall time)."
)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes and few repeats (a smoke test)")
    ap.add_argument("--book", action="store_true", help="also time a clean jupyter-book build (slow)")
    ap.add_argument("--only", nargs="*", choices=SECTIONS, help="run only these sections")
    ap.add_argument("--out", default=str(ROOT / "book" / "_generated"), help="output folder")
    ap.add_argument("--render-only", action="store_true", help="rewrite benchmarks.md from benchmarks.json")
    args = ap.parse_args(argv)
    if args.render_only:
        out = Path(args.out)
        (out / "benchmarks.md").write_text(render_markdown(json.loads((out / "benchmarks.json").read_text())))
        print(f"wrote {out / 'benchmarks.md'}")
        return
    sections = args.only or SECTIONS
    rep = Report()
    machine = machine_info()
    print(f"{machine['cpu_model']}, {machine['cores']} cores, numpy {machine['numpy']}, load {machine['load_average_start']}")
    t0 = time.perf_counter()
    if "se2" in sections:
        bench_se2(rep, args.quick)
    if "single" in sections:
        bench_single(rep, args.quick)
    if "snake" in sections:
        bench_snake(rep, args.quick)
    if "widgets" in sections:
        bench_widgets(rep, args.quick)
    if "import" in sections:
        bench_import(rep, args.quick)
    if "notebooks" in sections:
        bench_notebooks(rep, args.quick, args.book)
    data = {
        "schema": 1,
        "generated_by": "tests/benchmarks/run.py" + (" --quick" if args.quick else "") + (" --book" if args.book else ""),
        "quick": args.quick,
        "sections": list(sections),
        "machine": machine,
        "load_average_end": load_average(),
        "duration_s": r4(time.perf_counter() - t0),
        "method": METHOD,
        "summary": {"targets": len(rep.targets), "met": sum(t["met"] is True for t in rep.targets),
                    "missed": [t["id"] for t in rep.targets if t["met"] is False]},
        "targets": rep.targets,
        "results": rep.results,
    }
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "benchmarks.json").write_text(json.dumps(data, indent=1) + "\n")
    (out / "benchmarks.md").write_text(render_markdown(data))
    print(f"\n{data['summary']['met']}/{data['summary']['targets']} targets met; missed: {data['summary']['missed']}")
    print(f"wrote {out / 'benchmarks.json'} and {out / 'benchmarks.md'}")


if __name__ == "__main__":
    main()
