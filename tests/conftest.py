"""Shared fixtures: random SE(2) elements drawn three ways, plus fixed edge cases.

Following jaxlie/manif/Sophus, every axiom test runs over

* ``uniform``: x, y uniform in [-10, 10], theta uniform in (-pi, pi];
* ``exp_normal``: ``SE2.exp`` of a standard normal twist;
* ``exp_tiny``: ``SE2.exp`` of a normal twist scaled by 1e-7 (near the identity);
* ``edge``: theta in {0, 1e-5, pi, -pi + 1e-12} with assorted translations.

Each draw is a batch, so the batched code paths are exercised at the same time.
"""

from __future__ import annotations

import re
import zlib

import numpy as np
import pytest

from geomech import SE2

RTOL = 1e-10
ATOL = 1e-10

SAMPLERS = ("uniform", "exp_normal", "exp_tiny", "edge")
EDGE_THETAS = np.array([0.0, 1e-5, -1e-5, np.pi, -np.pi + 1e-12, np.pi / 2])


def sample_xy_theta(kind: str, rng: np.random.Generator, n: int) -> np.ndarray:
    if kind == "uniform":
        return np.column_stack(
            [rng.uniform(-10, 10, n), rng.uniform(-10, 10, n), rng.uniform(-np.pi, np.pi, n)]
        )
    if kind == "exp_normal":
        return SE2.exp(rng.normal(size=(n, 3))).xy_theta()
    if kind == "exp_tiny":
        return SE2.exp(1e-7 * rng.normal(size=(n, 3))).xy_theta()
    if kind == "edge":
        theta = np.resize(EDGE_THETAS, n)
        xy = np.resize(np.array([[0.0, 0.0], [1.0, -2.0], [-3.5, 0.25], [1e-6, 1e3]]), (n, 2))
        return np.column_stack([xy, theta])
    raise ValueError(kind)


def sample_se2(kind: str, rng: np.random.Generator, n: int = 24) -> SE2:
    return SE2.from_xy_theta(sample_xy_theta(kind, rng, n))


def sample_twist(kind: str, rng: np.random.Generator, n: int = 24) -> np.ndarray:
    """Twists whose rotation stays in (-pi, pi), so that log(exp(xi)) == xi."""
    if kind == "uniform":
        return np.column_stack(
            [rng.uniform(-5, 5, n), rng.uniform(-5, 5, n), rng.uniform(-3.1, 3.1, n)]
        )
    if kind == "exp_normal":
        xi = rng.normal(size=(n, 3))
        xi[:, 2] = np.clip(xi[:, 2], -3.1, 3.1)
        return xi
    if kind == "exp_tiny":
        return 1e-7 * rng.normal(size=(n, 3))
    if kind == "edge":
        w = np.resize(np.array([0.0, 1e-5, -1e-5, 1e-9, np.pi - 1e-6, -(np.pi - 1e-6)]), n)
        v = np.resize(np.array([[0.0, 0.0], [1.0, -2.0], [-3.5, 0.25]]), (n, 2))
        return np.column_stack([v, w])
    raise ValueError(kind)


@pytest.fixture
def rng(request) -> np.random.Generator:
    # A seed per test id: reproducible, and different tests see different draws.
    seed = zlib.crc32(request.node.nodeid.encode())
    return np.random.default_rng(seed)


def assert_se2_close(a: SE2, b: SE2, rtol: float = RTOL, atol: float = ATOL) -> None:
    np.testing.assert_allclose(a.as_matrix(), b.as_matrix(), rtol=rtol, atol=atol)


@pytest.fixture(scope="module")
def browser():
    """Debian's headless Chromium (tests/chromium.py), one per test module (browser and live tests)."""
    from chromium import launch
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = launch(pw)
        try:
            yield browser
        finally:
            browser.close()


# -- running on every core (`make test`: pytest-xdist, -n auto --dist loadgroup) ----------

# Modules whose tests share one expensive module-scoped fixture and are quick themselves: they
# run on one worker, which sets the fixture up once (the sample build of three pages).
WHOLE_MODULES = ("tests/browser/test_launch_and_downloads.py",)


def work_unit(nodeid: str) -> str:
    """The unit of work a test belongs to: its tests run on one worker, in order.

    * the cells of a notebook (nbval's ``book/<chapter>.ipynb::Cell N``): nbval runs them top
      to bottom in one kernel, so a notebook is one unit;
    * a module of ``WHOLE_MODULES``: one unit;
    * any other test: a unit of its own, so that the slow ones (a chapter in JupyterLab, a page
      in Chromium) spread over the workers.
    """
    path = nodeid.split("::", 1)[0]
    if path.endswith(".ipynb") or path in WHOLE_MODULES:
        return path
    return nodeid


# An object's default repr names its memory address ("<... at 0x7f...>"), which differs from
# one worker process to the other; a test id made from one would make the workers' collections
# differ, and pytest-xdist refuses to run then.
_ADDRESS = re.compile(r" at 0x[0-9A-Fa-f]+")


@pytest.hookimpl(optionalhook=True)  # a pytest-xdist hook: pytest runs without xdist too
def pytest_xdist_make_scheduler(config, log):
    """``--dist loadgroup`` with the units of :func:`work_unit`.

    pytest-xdist 3.8's own ``loadgroup`` reads its groups from the test ids, which pytest 9.2
    no longer lets it change (pytest-xdist issue #1386): its groups would silently be ignored
    and a notebook's cells spread over two kernels. The work units are named here instead.
    Like ``loadscope``, the units with most tests are handed out first (the notebooks).
    Memory addresses in test ids are compared as equal (the workers collect the same tests
    in the same order; only such an address differs).
    """
    if config.getvalue("dist") != "loadgroup":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class WorkUnitScheduling(LoadScopeScheduling):
        def add_node_collection(self, node, collection) -> None:
            super().add_node_collection(node, [_ADDRESS.sub(" at 0x...", nodeid) for nodeid in collection])

        def _split_scope(self, nodeid: str) -> str:
            return work_unit(nodeid)

    return WorkUnitScheduling(config, log)
