"""Benchmarks of geomech beside its peers, and the book's own timings (``make bench``).

Writes ``book/_generated/benchmarks.json`` (the data) and ``book/_generated/benchmarks.md``
(a report), which the book page ``book/computational_notes.ipynb`` renders. Run it in the
benchmark environment (``.venv-bench``, made by ``make bench``)::

    make bench                 # every ratio target, and the errata appendix's execution time
    make bench BENCH_BOOK=1    # also a clean `make book` and `make test` (slow; rebuilds _build)
    .venv-bench/bin/python tests/benchmarks/run.py --quick --only se2   # a smoke test

The machines are shared and differ, so every target but the wall-clock goals is a ratio of
two timings measured side by side in this run (``harness.interleaved``); the wall-clock goals
are reported beside the load average.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))

from harness import interleaved, load_average, machine_info, per_call  # noqa: E402

import geomech  # noqa: E402
from geomech import SE2  # noqa: E402

SECTIONS = ("se2", "single", "snake", "explorers", "import", "errata", "book")
JAX = ("jaxlie (jit)",)  # timed with the process's CPU clock (XLA computes on its own threads)
N = 10**6
ERRATA = ROOT / "book" / "appendix_errata.ipynb"


def r4(x):
    return None if x is None else float(f"{x:.4g}")


class Report:
    def __init__(self):
        self.targets = []
        self.results = {}

    def target(self, id, name, value, limit, cmp="<=", unit="x", details=None, group=""):
        """Record one target; ``value`` is a ratio (``unit="x"``) or a wall-clock figure."""
        met = None if value is None else bool(value <= limit if cmp == "<=" else value >= limit)
        self.targets.append({"id": id, "group": group, "name": name, "value": r4(value), "unit": unit,
                             "target": limit, "comparison": cmp, "met": met, "details": details or {},
                             "load_average": load_average()})
        flag = {True: "met", False: "MISSED", None: "n/a"}[met]
        print(f"  [{flag:6s}] {name}: {r4(value)} {unit} (target {cmp} {limit})", flush=True)


def _peer_ratio(rows: dict) -> tuple:
    """(slowest-to-beat peer name, its wall time / geomech's): the fastest peer decides."""
    peers = {k: v["wall"] for k, v in rows.items() if k != "geomech" and v.get("agrees", True)}
    if not peers:
        return None, None
    best = min(peers, key=peers.get)
    return best, peers[best] / rows["geomech"]["wall"]


# --------------------------------------------------------------------------- SE(2), batched
def bench_se2(rep: Report, quick: bool):
    from contenders import batched_contenders, load_peers, reference_result

    n = 10**4 if quick else N
    rng = np.random.default_rng(0)
    xi = rng.normal(size=(n, 3))
    g, h = SE2.exp(xi), SE2.exp(rng.normal(size=(n, 3)))
    peers = load_peers()
    small = {"spatialmath": 50 if quick else 400, "geomstats_matrix": 10 if quick else 40,
             "geomstats_matrix_compose": n, "geomstats_vector": 1000 if quick else 20_000}
    ops = {}
    for op in ("exp", "log", "compose", "adjoint"):
        print(f"SE(2) batched {op}, N = {n:,}", flush=True)
        cont = batched_contenders(op, xi, g, h, peers, small)
        samples = interleaved({k: c.fn for k, c in cont.items()}, repeats=3 if quick else 7, threaded=JAX)
        rows = {}
        for k, c in cont.items():
            got = np.asarray(c.result())[:1000]
            ref = reference_result(op, xi, g, h, min(1000, c.n))
            rows[k] = {"n": c.n, "wall": r4(samples[k].wall / c.n * 1e9), "cpu": r4(samples[k].cpu / c.n * 1e9),
                       "agrees": bool(np.allclose(got, ref, rtol=1e-8, atol=1e-8))}
            print(f"    {k:22s} {rows[k]['wall']:.4g} ns/element (wall){'' if rows[k]['agrees'] else '  DIFFERS'}")
        ops[op] = rows
        best, ratio = _peer_ratio(rows)
        rep.target(f"se2_{op}_batched", f"batched {op} at N = {n:,}: fastest peer ({best}) / geomech, wall",
                   ratio, 1.0, ">=", group="se2", details={"ns_per_element": {k: v["wall"] for k, v in rows.items()}})
    # compose against a plain one-thread pass over the same data: read both inputs, write one output
    p, q = np.array(g.parameters), np.array(h.parameters)
    out = np.empty_like(p)
    samples = interleaved({"geomech": lambda: g @ h, "numpy add": lambda: np.add(p, q, out=out)},
                          repeats=3 if quick else 9)
    ratio = samples["geomech"].wall / samples["numpy add"].wall
    ops["compose"]["numpy add of the same data"] = {"n": n, "wall": r4(samples["numpy add"].wall / n * 1e9),
                                                    "cpu": r4(samples["numpy add"].cpu / n * 1e9), "agrees": None}
    rep.target("se2_compose_vs_copy", f"batched compose / a one-thread numpy pass over the same data (N = {n:,})",
               ratio, 3.0, "<=", group="se2")
    rep.results["batched"] = {"N": n, "ops": ops}


# --------------------------------------------------------------------------- SE(2), one element
def bench_single(rep: Report, quick: bool):
    from contenders import load_peers, single_contenders

    peers = load_peers()
    x1 = np.array([0.7, -0.3, 1.1])
    g1, h1 = SE2.from_xy_theta(1.0, 2.0, 0.4), SE2.from_xy_theta(-0.5, 0.3, -1.2)
    rep.results["single"] = {}
    for op in ("exp", "compose"):
        print(f"SE(2) single {op}", flush=True)
        cont = single_contenders(op, x1, g1, h1, peers)
        loops = {k: per_call(f, 0.02 if quick else 0.05) for k, f in cont.items()}
        samples = interleaved(cont, repeats=3 if quick else 9, loops=loops, threaded=JAX)
        rows = {k: {"wall": r4(s.wall * 1e6), "cpu": r4(s.cpu * 1e6)} for k, s in samples.items()}  # us per call
        rep.results["single"][op] = rows
        best, ratio = _peer_ratio(rows)
        rep.target(f"se2_{op}_single", f"single-element {op}: fastest peer ({best}) / geomech, wall",
                   ratio, 1.0, ">=", group="se2", details={"us_per_call": {k: v["wall"] for k, v in rows.items()}})


# --------------------------------------------------------------------------- snake
def closed_form_rhs(gait, L: float = 1.0):
    r"""The right-hand side a user would write for scipy: paper eq. (119) in plain floats.

    The paper's three-link snake (equal links ``L``, body on link 2, a wheel on every link) has
    the Pfaffian constraints of eq. (118), one row per wheel (no slip along its axle)::

        -sin a1 xi_x + cos a1 xi_y + L/2 (1 + cos a1) xi_th + L/2 a1_dot = 0
                            xi_y                                        = 0
         sin a2 xi_x + cos a2 xi_y - L/2 (1 + cos a2) xi_th + L/2 a2_dot = 0

    so ``xi_y = 0`` and Cramer's rule on the other two rows gives eqs. (119)-(120)::

        D     = sin a1 - sin a2 + sin(a1 - a2)
        xi_x  = L/2 ((1 + cos a2) a1_dot + (1 + cos a1) a2_dot) / D
        xi_th = (sin a2 a1_dot + sin a1 a2_dot) / D

    (the common factor L/2 of the determinant cancels against the numerators). The pose
    ``q = (x, y, theta)`` then moves with ``q_dot = (R(theta) (xi_x, xi_y), xi_th)``. The
    gait is the paper's, ``a1 = A sin t``, ``a2 = -A sin(t + phi)`` (eq. (121)).
    """
    amplitude, phase = gait.amplitude, gait.phase
    half = 0.5 * L

    def rhs(t, q):
        a1, a2 = amplitude * math.sin(t), -amplitude * math.sin(t + phase)
        a1_dot, a2_dot = amplitude * math.cos(t), -amplitude * math.cos(t + phase)
        sin1, sin2 = math.sin(a1), math.sin(a2)
        det = sin1 - sin2 + math.sin(a1 - a2)
        xi_x = half * ((1.0 + math.cos(a2)) * a1_dot + (1.0 + math.cos(a1)) * a2_dot) / det
        xi_theta = (sin2 * a1_dot + sin1 * a2_dot) / det
        return [math.cos(q[2]) * xi_x, math.sin(q[2]) * xi_x, xi_theta]

    return rhs


def check_closed_form(snake, gait, rhs) -> float:
    """The largest difference between ``rhs`` and geomech's connection at a few shapes of the gait."""
    worst = 0.0
    for t in (0.1, 0.9, 2.0, 3.3, 4.4, 5.9):
        xi = snake.connection(gait.alpha(t)) @ gait.alpha_dot(t)
        got = rhs(t, [0.0, 0.0, 0.0])  # at theta = 0 the pose rate is (xi_x, xi_y, xi_th)
        worst = max(worst, float(np.max(np.abs(np.array(got) - xi) / (1.0 + np.abs(xi)))))
    if worst > 1e-13:
        raise AssertionError(f"the closed-form right-hand side differs from snake.connection by {worst:.3g}")
    return worst


def geomech_rhs(snake, gait):
    """The same right-hand side through geomech: ``snake.body_velocity`` at every call."""

    def rhs(t, q):
        vx, vy, w = snake.body_velocity(gait.alpha(t), gait.alpha_dot(t))
        c, s = np.cos(q[2]), np.sin(q[2])
        return [c * vx - s * vy, s * vx + c * vy, w]

    return rhs


def _scipy_period(rhs, period: float, rtol: float, atol: float):
    """The final pose of one period by scipy's DOP853 on ``q_dot = rhs(t, q)``, q = (x, y, theta)."""
    from scipy.integrate import solve_ivp

    sol = solve_ivp(rhs, (0.0, period), [0.0, 0.0, 0.0], method="DOP853", rtol=rtol, atol=atol)
    return sol.y[:, -1], sol.nfev


def _scipy_matching(rhs, period, reference, target_error):
    """The loosest DOP853 tolerance whose final pose is within ``target_error``: (rtol, error, nfev)."""
    for tol in (1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14):
        pose, nfev = _scipy_period(rhs, period, tol, tol * 1e-2)
        error = float(np.max(np.abs(pose - reference)))
        if error <= target_error:
            break
    return tol, error, nfev


def bench_snake(rep: Report, quick: bool):
    snake = geomech.KinematicSnake.paper()
    gait = geomech.paper_gait("25deg")
    print("one period of the paper's gait", flush=True)

    def final(steps):
        return snake.simulate(gait, steps_per_period=steps).g[-1].xy_theta()

    reference = final(1 << 15)
    # Every step count of 64, 80, ..., 512 that brings the final pose within 1e-12; of those, the
    # fastest (a coarse grid can cost more than a finer one: simulate then locates the crossings of
    # D = 0 by extra evaluations instead of from its samples), as scipy's loosest tolerance is its fastest.
    errors = {m: float(np.max(np.abs(final(m) - reference))) for m in range(64, 513, 16)}
    accurate = [m for m, e in errors.items() if e < 1e-12] or [512]
    trial = interleaved({m: (lambda m=m: snake.simulate(gait, steps_per_period=m)) for m in accurate},
                        repeats=3 if quick else 5, loops={m: 10 for m in accurate})
    chosen = min(accurate, key=lambda m: trial[m].wall)
    target_error = max(errors[chosen], 1e-13)
    fair = closed_form_rhs(gait)
    rhs_check = check_closed_form(snake, gait, fair)
    slow = geomech_rhs(snake, gait)
    fair_tol, fair_err, fair_nfev = _scipy_matching(fair, gait.period, reference, target_error)
    slow_tol, slow_err, slow_nfev = _scipy_matching(slow, gait.period, reference, target_error)
    fns = {"geomech": lambda: snake.simulate(gait, steps_per_period=chosen),
           "scipy DOP853, eq. (119) in floats": lambda: _scipy_period(fair, gait.period, fair_tol, fair_tol * 1e-2),
           "scipy DOP853, geomech body_velocity": lambda: _scipy_period(slow, gait.period, slow_tol, slow_tol * 1e-2)}
    samples = interleaved(fns, repeats=3 if quick else 7)
    ms = {k: samples[k].wall * 1e3 for k in fns}
    ratio = ms["scipy DOP853, eq. (119) in floats"] / ms["geomech"]
    rep.results["simulate"] = {"steps_per_period": chosen, "error": r4(errors[chosen]),
                               "errors_by_steps": {str(k): r4(v) for k, v in errors.items()},
                               "geomech_ms": r4(ms["geomech"]),
                               "scipy_ms": r4(ms["scipy DOP853, eq. (119) in floats"]),
                               "scipy_rtol": fair_tol, "scipy_error": r4(fair_err), "scipy_nfev": fair_nfev,
                               "scipy_rhs": "paper eq. (119) in plain floats (math module)",
                               "closed_form_vs_connection": r4(rhs_check),
                               "scipy_geomech_rhs_ms": r4(ms["scipy DOP853, geomech body_velocity"]),
                               "scipy_geomech_rhs_rtol": slow_tol, "scipy_geomech_rhs_error": r4(slow_err),
                               "scipy_geomech_rhs_nfev": slow_nfev,
                               "scipy_geomech_rhs_ratio": r4(ms["scipy DOP853, geomech body_velocity"] / ms["geomech"])}
    rep.target("snake_simulate_period", f"one period of the paper's gait to {errors[chosen]:.1g}: "
               f"scipy DOP853 on eq. (119) in floats (rtol {fair_tol:g}, error {fair_err:.1g}) / geomech "
               f"({chosen} steps), wall", ratio, 5.0, ">=", group="snake", details=rep.results["simulate"])
    print(f"    for information: scipy DOP853 calling geomech's body_velocity / geomech = "
          f"{rep.results['simulate']['scipy_geomech_rhs_ratio']} x")


# --------------------------------------------------------------------------- explorers
def bench_explorers(rep: Report, quick: bool):
    import matplotlib.pyplot as plt

    from geomech_book.explorers import all_explorers

    rows = {}
    repeats = 3 if quick else 5
    for key, cls in all_explorers().items():
        print(f"explorer {key}", flush=True)
        ex = cls()
        change, rebuild = [], []
        for name, (_, lo, hi, _, _) in ex.PARAMETERS.items():
            for f in np.linspace(0.2, 0.8, repeats):
                value = lo + (hi - lo) * f
                t0 = time.perf_counter()
                ex.set(**{name: value})
                change.append(time.perf_counter() - t0)
        for _ in range(repeats):
            values = ex.values
            t0 = time.perf_counter()
            fresh = cls(**values)
            rebuild.append(time.perf_counter() - t0)
            plt.close(fresh.figure)
        plt.close(ex.figure)
        rows[key] = {"change_ms": r4(statistics.median(change) * 1e3),
                     "rebuild_ms": r4(statistics.median(rebuild) * 1e3)}
        rows[key]["ratio"] = r4(rows[key]["change_ms"] / rows[key]["rebuild_ms"])
    slowest = max(rows, key=lambda k: rows[k]["change_ms"])
    rep.results["explorers"] = rows
    rep.target("explorer_change", f"slowest explorer ({slowest}): control change / full rebuild, each with its PNG",
               rows[slowest]["ratio"], 0.5, "<=", group="book", details=rows[slowest])


# --------------------------------------------------------------------------- import
def bench_import(rep: Report, quick: bool):
    code = "import time; w = time.perf_counter(); import {}; print(time.perf_counter() - w)"
    runs = 5 if quick else 15
    times = {"numpy": [], "geomech": []}
    for _ in range(runs):  # interleaved fresh interpreters
        for module in times:
            out = subprocess.run([sys.executable, "-c", code.format(module)], check=True, capture_output=True, text=True)
            times[module].append(float(out.stdout))
    ms = {k: statistics.median(v) * 1e3 for k, v in times.items()}
    rep.results["import"] = {"numpy_ms": r4(ms["numpy"]), "geomech_ms": r4(ms["geomech"]), "runs": runs}
    rep.target("import_geomech", "import geomech / import numpy, fresh interpreters, wall",
               ms["geomech"] / ms["numpy"], 1.5, "<=", group="book")


# --------------------------------------------------------------------------- wall-clock goals
def bench_errata(rep: Report, quick: bool):
    import nbformat

    print(f"executing {ERRATA.relative_to(ROOT)}", flush=True)
    seconds = _execute(nbformat.read(ERRATA, as_version=4))
    rep.results["errata"] = {"seconds": r4(seconds), "load_average": load_average(), "phases": _errata_phases()}
    rep.target("errata_appendix", "execute the errata appendix (nbclient, kernel start included)", seconds, 5.0,
               "<=", unit="s", group="book")


# The appendix's work, phase by phase, in a fresh kernel of its own (the outermost sympy.simplify calls timed).
_ERRATA_PROBE = """\
import time
t0 = time.perf_counter()
import sympy
from geomech_book import errata
t1 = time.perf_counter()
_simplify, _spent = sympy.simplify, [0.0]
def _timed_simplify(*args, **kwargs):
    start = time.perf_counter()
    try:
        return _simplify(*args, **kwargs)
    finally:
        _spent[0] += time.perf_counter() - start
sympy.simplify = _timed_simplify
t2 = time.perf_counter()
errata.check_all()
t3 = time.perf_counter()
errata.errata_markdown(), errata.summary()
t4 = time.perf_counter()
print(repr({"imports": t1 - t0, "verdicts": t3 - t2, "report": t4 - t3, "simplify": _spent[0]}))
"""


def _execute(nb) -> float:
    """Wall seconds to execute the notebook ``nb`` in place (nbclient, a fresh kernel, in the appendix's folder)."""
    from nbclient import NotebookClient

    t0 = time.perf_counter()
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(ERRATA.parent)}}).execute()
    return time.perf_counter() - t0


def _errata_phases() -> dict:
    """Seconds of the appendix's phases: kernel start (and messaging), imports, the verdicts of every record
    (derivations and comparisons), the report; and how much of the last two was spent in ``sympy.simplify``."""
    import ast
    import nbformat

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(_ERRATA_PROBE)])
    wall = _execute(nb)
    seconds = ast.literal_eval(nb.cells[0].outputs[0].text)
    seconds["kernel_start"] = wall - (seconds["imports"] + seconds["verdicts"] + seconds["report"])
    return {label: r4(seconds[key]) for key, label in ERRATA_PHASES.items()}


#: The errata appendix's phases, as the report names them (the last one is part of the two before it).
ERRATA_PHASES = {"kernel_start": "kernel start (and messaging)", "imports": "imports (sympy, geomech_book.errata)",
                 "verdicts": "verdicts: every record derived and compared", "report": "the report (tables, LaTeX)",
                 "simplify": "of the verdicts and the report: in sympy.simplify"}


def _timed(cmd: list, **extra_env) -> tuple:
    """Run ``cmd`` (a make target) as a user would: without the benchmark's own environment
    (``make bench`` sets MPLBACKEND=Agg, which the chapters' kernels would inherit)."""
    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "GEOMSTATS_BACKEND")} | extra_env
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=env)
    lines = (proc.stdout + proc.stderr).strip().splitlines()
    return time.perf_counter() - t0, proc.returncode == 0, [x for x in lines if x.startswith("FAILED")] + lines[-3:]


def bench_book(rep: Report, quick: bool):
    """A clean ``make book`` (``make clean`` first: every chapter executed, on every core, and the
    strict build) and ``make test``: minutes each. The set-up is done beforehand, untimed."""
    _timed(["make", "setup"])
    _timed(["make", "clean"])
    seconds, ok, tail = _timed(["make", "book"])
    rep.results["book_build"] = {"seconds": r4(seconds), "ok": ok, "log_tail": tail, "load_average": load_average()}
    rep.target("book_build", "a clean `make book` (every chapter executed, strict build)", seconds, 150, "<=", unit="s", group="book",
               details={"ok": ok})
    junit = ROOT / "_build" / "bench-make-test.xml"
    junit.unlink(missing_ok=True)  # a run that stops before pytest must not report an older run's tests
    seconds, ok, tail = _timed(["make", "test"], PYTEST_ADDOPTS=f"--junitxml={junit}")
    rep.results["make_test"] = {"seconds": r4(seconds), "ok": ok, "log_tail": tail, "load_average": load_average(),
                                "test_seconds_by_part": _test_seconds_by_part(junit)}
    rep.target("make_test", "`make test`", seconds, 480, "<=", unit="s", group="book", details={"ok": ok})


#: The parts of `make test`, by where a test lives (the first matching prefix of its junit class path).
TEST_PARTS = (("book/", "chapters under nbval (every cell re-run, outputs compared)"),
              ("tests/live", "every chapter in JupyterLab, its sliders moved; the Voila app"),
              ("tests/browser", "the built site in Chromium"), ("tests/paper", "the article as data"),
              ("tests/book", "the book package: figures, explorers, chapter helpers"),
              ("tests/geomech", "the library"), ("lib/", "docstring examples"))


def _test_seconds_by_part(junit: Path) -> dict:
    """Seconds of test time (summed over the xdist workers, set-up and tear-down included) per part of the suite."""
    import xml.etree.ElementTree as ElementTree

    if not junit.is_file():
        return {}
    parts = dict.fromkeys([label for _, label in TEST_PARTS] + ["other"], 0.0)
    for case in ElementTree.parse(junit).iter("testcase"):
        where = case.get("classname", "").replace(".", "/")  # e.g. tests.live.test_jupyterlab, book.adjoint.ipynb
        label = next((label for prefix, label in TEST_PARTS if where.startswith(prefix)), "other")
        parts[label] += float(case.get("time", 0.0))
    return {k: r4(v) for k, v in parts.items() if v}


# --------------------------------------------------------------------------- report
def fmt(x, unit=""):
    if x is None:
        return "–"
    s = f"{x:,.0f}" if abs(x) >= 100 else f"{x:.3g}"
    return s + (f" {unit}" if unit else "")


def render_markdown(data: dict) -> str:
    m = data["machine"]
    lines = ["# geomech benchmarks", "",
             f"Measured {m['date']} on {m['cpu_model']} ({m['cores']} cores), Python {m['python']}, "
             f"numpy {m['numpy']}; load average {m['load_average_start']} at the start and "
             f"{data['load_average_end']} at the end (the machine is shared).", "",
             "| target | measured | required | met | load average |", "| --- | --- | --- | --- | --- |"]
    for t in data["targets"]:
        met = {True: "yes", False: "**no**", None: "–"}[t["met"]]
        lines.append(f"| {t['name']} | {fmt(t['value'], t['unit'])} | {t['comparison']} {fmt(t['target'], t['unit'])} "
                     f"| {met} | {t['load_average']} |")
    b = data["results"].get("batched")
    if b:
        names = list(dict.fromkeys(k for rows in b["ops"].values() for k in rows))
        lines += ["", f"## Batched SE(2), ns per element (wall), N = {b['N']:,}", "",
                  "| operation | " + " | ".join(names) + " |", "| --- |" + " --- |" * len(names)]
        for op, rows in b["ops"].items():
            lines.append(f"| {op} | " + " | ".join(fmt(rows[k]["wall"]) if k in rows else "–" for k in names) + " |")
    s = data["results"].get("single")
    if s:
        names = list(dict.fromkeys(k for rows in s.values() for k in rows))
        lines += ["", "## One element, microseconds per call (wall)", "",
                  "| operation | " + " | ".join(names) + " |", "| --- |" + " --- |" * len(names)]
        for op, rows in s.items():
            lines.append(f"| {op} | " + " | ".join(fmt(rows[k]["wall"]) if k in rows else "–" for k in names) + " |")
    e = data["results"].get("explorers")
    if e:
        lines += ["", "## Explorers: control change and full rebuild (ms, median, with the PNG)", "",
                  "| explorer | change | rebuild | ratio |", "| --- | --- | --- | --- |"]
        lines += [f"| {k} | {fmt(v['change_ms'])} | {fmt(v['rebuild_ms'])} | {fmt(v['ratio'])} |" for k, v in e.items()]
    lines += _breakdown_lines(data["results"])
    lines += ["", "## Method", "", data["method"], ""]
    return "\n".join(lines)


def _breakdown_lines(results: dict) -> list:
    """The tables of where the errata appendix and `make test` spend their time (if measured)."""
    lines = []
    phases = results.get("errata", {}).get("phases")
    if phases:
        lines += ["", "## The errata appendix, phase by phase (s)", "", "| phase | seconds |", "| --- | --- |"]
        lines += [f"| {label} | {fmt(value)} |" for label, value in phases.items()]
    parts = results.get("make_test", {}).get("test_seconds_by_part")
    if parts:
        lines += ["", "## `make test`: test seconds by part (summed over the workers)", "", "| part | seconds |",
                  "| --- | --- |"] + [f"| {k} | {fmt(v)} |" for k, v in sorted(parts.items(), key=lambda kv: -kv[1])]
    return lines


METHOD = (
    "Every target but the wall-clock goals is a ratio of two wall-clock timings taken side by side in one run: "
    "the contenders of a comparison are interleaved (every repeat runs each of them, in a rotated order, after "
    "0.15 s of untimed warm-up) and each figure is the median over the repeats. geomech runs numpy on one thread. "
    "jaxlie runs on jax's CPU backend in float64, jit-compiled, on inputs already on the device, timed to "
    "block_until_ready(), on every core. spatialmath (a Python loop over its SE2 class) and geomstats (matrix "
    "form: generic expm/logm) run on smaller batches, reported per element. Every peer's result is checked against "
    "geomech's on the first 1000 elements, and only peers that agree count. The gait: the fastest of the step counts per period "
    "(64, 80, ..., 512) whose final pose is within 1e-12 of a 32768-step reference, against scipy's "
    "solve_ivp (DOP853) at the loosest tolerance reaching the same error, its right-hand side the closed-form "
    "connection of paper eq. (119) written in plain floats (checked against geomech's snake.connection); scipy "
    "calling geomech's body_velocity at every step is reported beside it for information. Explorers: each control set to five "
    "values through Explorer.set() (recompute, redraw, PNG), against building the explorer anew with the same "
    "values (its figure and PNG). Import: fresh interpreters, interleaved. Wall-clock goals are single runs, "
    "reported with the load average."
)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes and few repeats (a smoke test)")
    ap.add_argument("--book", action="store_true", help="also time a clean jupyter-book build and `make test`")
    ap.add_argument("--only", nargs="*", choices=SECTIONS, help="run only these sections")
    ap.add_argument("--out", default=str(ROOT / "book" / "_generated"), help="output folder")
    args = ap.parse_args(argv)
    sections = args.only or [s for s in SECTIONS if s != "book" or args.book]
    rep = Report()
    machine = machine_info()
    print(f"{machine['cpu_model']}, {machine['cores']} cores, numpy {machine['numpy']}, load {machine['load_average_start']}")
    t0 = time.perf_counter()
    for section in sections:
        globals()[f"bench_{section}"](rep, args.quick)
    data = {
        "schema": 2,
        "generated_by": "tests/benchmarks/run.py" + (" --quick" if args.quick else "") + (" --book" if args.book else ""),
        "quick": args.quick, "sections": list(sections), "machine": machine,
        "load_average_end": load_average(), "duration_s": r4(time.perf_counter() - t0), "method": METHOD,
        "summary": {"targets": len(rep.targets), "met": sum(t["met"] is True for t in rep.targets),
                    "missed": [t["id"] for t in rep.targets if t["met"] is False]},
        "targets": rep.targets, "results": rep.results,
    }
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "benchmarks.json").write_text(json.dumps(data, indent=1) + "\n")
    (out / "benchmarks.md").write_text(render_markdown(data))
    print(f"\n{data['summary']['met']}/{data['summary']['targets']} targets met; missed: {data['summary']['missed']}")


if __name__ == "__main__":
    # only when run as a script: pytest imports this module for its doctests, and the
    # notebooks it runs later must keep the inline backend
    os.environ.setdefault("MPLBACKEND", "Agg")
    os.environ.setdefault("GEOMSTATS_BACKEND", "numpy")
    main()
