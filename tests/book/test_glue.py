"""geomech_book.glue writes the record myst_nb.glue writes, for every kind of value the chapters glue."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from IPython.core.interactiveshell import InteractiveShell
from IPython.display import Markdown, Math
from IPython.utils.capture import capture_output
from myst_nb import glue as myst_nb_glue

from geomech_book.glue import glue


@pytest.fixture(scope="module", autouse=True)
def shell():
    return InteractiveShell.instance()


def _records(glue_function, name, value, display):
    with capture_output() as captured:
        glue_function(name, value, display=display)
    return [(out.data, out.metadata) for out in captured.outputs]


def _figure():
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [1, 0])
    return fig


VALUES = {"int": 42, "float": 0.1234, "numpy float": np.float64(2.5), "string": "three",
          "array": np.arange(3.0), "markdown": Markdown("**bold**, $x^2$"), "math": Math(r"\dot g = g\hat\xi")}


@pytest.mark.parametrize("display", [False, True])
@pytest.mark.parametrize("kind", VALUES)
def test_the_same_record_as_myst_nb(kind, display):
    ours = _records(glue, "key", VALUES[kind], display)
    theirs = _records(myst_nb_glue, "key", VALUES[kind], display)
    assert ours == theirs and len(ours) == 1
    data, metadata = ours[0]
    assert metadata["scrapbook"] == {"name": "key", "mime_prefix": "" if display else "application/papermill.record/"}
    assert all(k.startswith(metadata["scrapbook"]["mime_prefix"]) for k in data)


def test_a_figure_is_glued_as_myst_nb_glues_it(shell):
    from IPython.core.pylabtools import select_figure_formats

    select_figure_formats(shell, {"png"})  # as the inline backend of a kernel does
    fig = _figure()
    try:
        ours, theirs = (_records(f, "fig", fig, False) for f in (glue, myst_nb_glue))
    finally:
        plt.close(fig)
    assert ours == theirs
    assert "application/papermill.record/image/png" in ours[0][0]
