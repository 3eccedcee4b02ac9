"""Every explorer refuses a bad parameter value the same way, wherever it comes from.

Organised by kind of value: a number out of a slider's range is clamped with a visible
message (the constructor and ``set()`` give the same one); NaN, infinities, None, strings,
bools, complex numbers and arrays raise one clear message naming the parameter, from the
constructor, from ``set()`` and from a control's ``value``, and leave the explorer as it was.
Every explorer of :func:`geomech_book.explorers.all_explorers` takes part.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from geomech_book.explorers import all_explorers

#: Every explorer of the chapters (a new one joins by itself).
EXPLORERS = list(all_explorers().values())


#: Values that are not a finite real number, by kind.
BAD_VALUES = {
    "nan": float("nan"),
    "inf": float("inf"),
    "none": None,
    "string": "0.5",
    "bool": True,
    "complex": 0.5 + 1e-3j,
    "array": np.array([0.1, 0.2]),
    "0-d array": np.array(0.5),
}
MESSAGE = "parameter {name!r} must be a finite real number"


@pytest.fixture(scope="module", params=EXPLORERS, ids=lambda cls: cls.__name__)
def explorer(request):
    return request.param()


def _first_parameter(cls):
    return next(iter(cls.PARAMETERS))


def _state(ex):
    return ex.values, ex.status.value, ex.output.outputs


def _assert_unchanged(ex, state):
    values, status, outputs = state
    assert ex.values == values
    assert ex.status.value == status
    assert ex.output.outputs is outputs  # no redraw happened


@pytest.mark.parametrize("cls", EXPLORERS, ids=lambda cls: cls.__name__)
def test_out_of_range_constructor_value_is_clamped_with_the_message_set_gives(cls):
    name = _first_parameter(cls)
    hi = cls.PARAMETERS[name][2]
    built = cls(**{name: hi + 1e9})
    assert built.values[name] == hi
    assert f"clamped to {hi:g}" in built.status.value
    reset = cls()
    reset.set(**{name: hi + 1e9})
    assert built.status.value == reset.status.value
    assert built.values == reset.values


def test_out_of_range_set_is_clamped_and_the_message_clears_on_the_next_change(explorer):
    name = _first_parameter(type(explorer))
    lo, default = explorer.PARAMETERS[name][1], explorer.PARAMETERS[name][4]
    applied = explorer.set(**{name: lo - 1e9})
    assert applied[name] == lo and explorer.values[name] == lo
    assert "outside" in explorer.status.value
    explorer.set(**{name: default})
    assert explorer.status.value == ""


@pytest.mark.parametrize("kind", BAD_VALUES)
@pytest.mark.parametrize("cls", EXPLORERS, ids=lambda cls: cls.__name__)
def test_constructor_refuses_a_bad_value(cls, kind):
    name = _first_parameter(cls)
    with pytest.raises((TypeError, ValueError), match=f"{cls.__name__}: " + MESSAGE.format(name=name)):
        cls(**{name: BAD_VALUES[kind]})


@pytest.mark.parametrize("kind", BAD_VALUES)
def test_set_refuses_a_bad_value_and_leaves_the_explorer_as_it_was(explorer, kind):
    names = list(explorer.PARAMETERS)
    state = _state(explorer)
    # a good value beside the bad one is not applied either
    good = {names[-1]: explorer.PARAMETERS[names[-1]][1]} if len(names) > 1 else {}
    with pytest.raises((TypeError, ValueError), match=f"{type(explorer).__name__}.set: " + MESSAGE.format(name=names[0])):
        explorer.set(**{names[0]: BAD_VALUES[kind]}, **good)
    _assert_unchanged(explorer, state)


@pytest.mark.parametrize("kind", BAD_VALUES)
def test_a_control_refuses_a_bad_value_and_keeps_its_own(explorer, kind):
    name = _first_parameter(type(explorer))
    state = _state(explorer)
    where = f"{type(explorer).__name__}.controls[{name!r}]: "
    with pytest.raises((TypeError, ValueError), match=where.replace("[", r"\[").replace("]", r"\]") + MESSAGE.format(name=name)):
        explorer.controls[name].value = BAD_VALUES[kind]
    _assert_unchanged(explorer, state)
