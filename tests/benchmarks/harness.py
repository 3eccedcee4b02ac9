"""Timing, memory and machine-description helpers of the benchmarks (``make bench``).

Method (also written into the report):

* Contenders of one comparison are **interleaved**: each repeat runs every contender once,
  in an order rotated from repeat to repeat, so a burst of load from other jobs on the
  shared machine hits all of them alike.
* Each contender is timed **warm**: in every repeat it first runs untimed for at least
  ``settle`` seconds (0.15 s by default, at least one call), right before its timed calls.
  Without it a contender is timed in the wake of the one before: jax's runtime threads go
  on spinning for tens of milliseconds after a call, and a core left idle by a one-thread
  peer runs its first milliseconds of work slower (measured: a single 10^6-element
  ``g @ h`` took 7-11 ms right after jaxlie or an idle pause, 4 ms once warm).
* Each figure is the **median** over the repeats.
* Every repeat records the wall-clock time (``time.perf_counter``) and the CPU time: that of
  the calling thread (``time.thread_time``) for single-threaded contenders, that of the whole
  process (``time.process_time``) for the contenders named in ``threaded`` (jax, whose XLA
  runtime computes on its own threads). Every target is a ratio of wall times measured side
  by side in one run (see ``run.METHOD``).
"""

from __future__ import annotations

import datetime as _dt
import gc
import os
import platform
import subprocess
import sys
import time
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Sample", "interleaved", "per_call", "machine_info", "load_average"]


@dataclass
class Sample:
    """Medians of one contender over the repeats, in seconds per unit of work."""

    cpu: float
    wall: float
    cpu_all: list = field(default_factory=list)
    wall_all: list = field(default_factory=list)

    def as_dict(self, scale: float = 1.0, digits: int = 4) -> dict:
        def r(x):
            return float(f"{x * scale:.{digits}g}")

        return {
            "cpu": r(self.cpu),
            "wall": r(self.wall),
            "cpu_min": r(min(self.cpu_all)),
            "cpu_max": r(max(self.cpu_all)),
            "repeats": len(self.cpu_all),
        }


def _run_once(fn, loops: int, clock) -> tuple[float, float]:
    gc.disable()
    try:
        w0, c0 = time.perf_counter(), clock()
        for _ in range(loops):
            fn()
        c1, w1 = clock(), time.perf_counter()
    finally:
        gc.enable()
    return (c1 - c0) / loops, (w1 - w0) / loops


def _settle(fn, seconds: float) -> None:
    """Call ``fn`` untimed until ``seconds`` have passed (at least once)."""
    t0 = time.perf_counter()
    fn()
    while time.perf_counter() - t0 < seconds:
        fn()


def interleaved(contenders: dict, repeats: int = 7, loops: dict | None = None, warmup: int = 1,
                threaded=(), settle: float = 0.15) -> dict:
    """Time several zero-argument callables, interleaved, and return ``name -> Sample``.

    Args:
        contenders: ``name -> fn``; each call of ``fn`` is one unit of work.
        repeats: number of rounds; each round runs every contender (``loops[name]`` calls).
        loops: calls per round for each contender (default 1), for work too short to time.
        warmup: untimed calls of each contender first (jit compilation, caches, page faults).
        settle: seconds each contender runs untimed (at least one call) right before its
            timed calls in every repeat, so that it is timed warm (see the module docstring).
        threaded: names whose CPU time is the whole process's (work on other threads);
            the others are timed with the calling thread's CPU clock.
    """
    loops = loops or {}
    names = list(contenders)
    for name in names:
        for _ in range(warmup):
            contenders[name]()
    cpu = {n: [] for n in names}
    wall = {n: [] for n in names}
    for r in range(repeats):
        order = names[r % len(names):] + names[: r % len(names)]
        for name in order:
            clock = time.process_time if name in threaded else time.thread_time
            _settle(contenders[name], settle)
            c, w = _run_once(contenders[name], loops.get(name, 1), clock)
            cpu[name].append(c)
            wall[name].append(w)
    return {
        n: Sample(float(np.median(cpu[n])), float(np.median(wall[n])), cpu[n], wall[n]) for n in names
    }


def per_call(fn, target_seconds: float = 0.05) -> int:
    """A loop count such that ``loops`` calls of ``fn`` take about ``target_seconds``."""
    fn()
    t0 = time.perf_counter()
    n = 0
    while time.perf_counter() - t0 < 0.01:
        fn()
        n += 1
    per = (time.perf_counter() - t0) / n
    return max(1, int(target_seconds / per))


def load_average() -> list:
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:  # pragma: no cover - not on Linux
        return []


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:  # pragma: no cover
        pass
    return platform.processor() or "unknown"


def _blas() -> list:
    try:
        from threadpoolctl import threadpool_info
    except ImportError:  # pragma: no cover
        return [{"note": "threadpoolctl not installed"}]
    keys = ("user_api", "internal_api", "version", "architecture", "num_threads", "prefix")
    return [{k: info.get(k) for k in keys if k in info} for info in threadpool_info()]


def _version(module: str):
    try:
        from importlib.metadata import version

        return version(module)
    except Exception:  # noqa: BLE001 - any failure means "not installed"
        return None


def _git_commit() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True)
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "lib"], capture_output=True, text=True).stdout
        return out.stdout.strip() + (" (lib/ modified)" if dirty.strip() else "")
    except Exception:  # noqa: BLE001
        return None


def machine_info() -> dict:
    """CPU, cores, memory, Python, numpy and its BLAS, peer versions, date, load."""
    mem = None
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    mem = round(int(line.split()[1]) / 2**20, 1)
    except OSError:  # pragma: no cover
        pass
    flags = set()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    break
    except OSError:  # pragma: no cover
        pass
    simd = [f for f in ("avx2", "fma", "avx512f") if f in flags]
    return {
        "cpu_model": _cpu_model(),
        "cores": os.cpu_count(),
        "simd": simd,
        "memory_gib": mem,
        "os": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "blas": _blas(),
        "openblas_env": {k: os.environ.get(k) for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")},
        "versions": {
            m: _version(m)
            for m in ("geomech", "jax", "jaxlib", "jaxlie", "spatialmath-python", "geomstats", "matplotlib", "ipywidgets")
        },
        "git_commit": _git_commit(),
        "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "load_average_start": load_average(),
        "executable": os.path.relpath(sys.executable),
    }
