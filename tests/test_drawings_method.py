"""The capstone's drawings (notebook 10), from what they are given:

* the method (:func:`method_drawing`): one box per step and one for the measurement, each
  showing its title and the rotorlab functions of :data:`METHOD_STEPS`, every one of which
  exists under the name the box gives it; the arrows of the loop; the highlighted box;
* the frequency ladder (:func:`frequency_ladder_drawing`): one rung per frequency given, at
  exactly that frequency, labelled with it and (a prediction) with its relative error; the
  modes' names under their columns.

Bad input raises, naming the argument.
"""

import importlib

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import rig
from rotorlab.plotting.method import (
    LADDER_COLORS,
    METHOD_STEPS,
    frequency_ladder_drawing,
    method_drawing,
)

MEASURED = np.array(rig.THESIS_FREQUENCIES["measured"])
BEFORE = np.array(rig.THESIS_FREQUENCIES["ball-bearing"])   # any five positive frequencies
AFTER = np.array(rig.THESIS_FREQUENCIES["improved"])


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


def arrows(fig):
    return [a for a in fig.layout.annotations if a.showarrow]


def named(fig, prefix):
    return [t for t in fig.data if (t.name or "").startswith(prefix)]


# ------------------------------------------------------------------ the method
def test_one_box_per_step_with_its_title_and_its_functions():
    fig = method_drawing()
    boxes = named(fig, "box ")
    assert [t.name for t in boxes] == [f"box {key}" for key, _, _ in METHOD_STEPS]
    labels = texts(fig)
    for key, title, functions in METHOD_STEPS:
        assert f"<b>{title}</b>" in labels, key
        (shown,) = [t for t in labels if functions[0] in t]
        assert all(f in shown for f in functions), key


def resolve(name: str):
    """The object a box's function name refers to, after ``import rotorlab as rl`` and
    ``from rotorlab import rig`` (a subscript such as ``["measured"]`` is looked up too)."""
    name, _, key = name.partition("[")
    head, *rest = name.split(".")
    obj = {"rl": rl, "rig": rig}[head]
    for i, part in enumerate(rest):
        if not hasattr(obj, part):  # a subpackage not imported yet: rl.linear.updating
            obj = importlib.import_module(".".join(["rotorlab", *rest[:i + 1]]))
        else:
            obj = getattr(obj, part)
    return obj[key.strip('"]')] if key else obj


def test_every_function_a_box_names_exists():
    for _, _, functions in METHOD_STEPS:
        for name in functions:
            obj = resolve(name)
            assert obj is not None, name
            if not name.endswith("]"):
                assert callable(obj), name
    assert resolve('rig.THESIS_FREQUENCIES["measured"]') == tuple(MEASURED)


def test_the_loop_and_its_way_out():
    fig = method_drawing()
    # model → predict → compare → update → model, the measurement into compare, update →
    # predict again, and the head of the dashed arrow to a new test
    assert len(arrows(fig)) == 7
    assert len(named(fig, "arrow to a new test")) == 1


def test_the_highlighted_box_is_filled_and_the_others_not():
    plain = {t.name: t.fillcolor for t in named(method_drawing(), "box ")}
    fig = method_drawing(highlight="update")
    fills = {t.name: t.fillcolor for t in named(fig, "box ")}
    assert fills["box update"] != plain["box update"]
    assert {k: c for k, c in fills.items() if k != "box update"} == {
        k: c for k, c in plain.items() if k != "box update"}


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(highlight="fit"), ValueError, "highlight='fit'"),
    (dict(highlight=3), TypeError, "highlight"),
    (dict(height=100), ValueError, "height"),
])
def test_the_method_drawing_refuses_bad_arguments(kwargs, error, match):
    with pytest.raises(error, match=match):
        method_drawing(**kwargs)


# ------------------------------------------------------------------ the ladder
def test_one_rung_per_frequency_at_exactly_that_frequency():
    fig = frequency_ladder_drawing(MEASURED, BEFORE, AFTER)
    for key, values in (("measured", MEASURED), ("before", BEFORE), ("after", AFTER)):
        rungs = named(fig, key + " ")
        assert [t.name for t in rungs] == [f"{key} {m}" for m in rig.THESIS_MODES]
        for t, f in zip(rungs, values, strict=True):
            assert tuple(t.y) == (f, f)
            assert t.line.color == LADDER_COLORS[key]


def test_the_labels_are_the_values_and_the_errors():
    labels = texts(frequency_ladder_drawing(MEASURED, BEFORE, AFTER))
    for values in (MEASURED, BEFORE, AFTER):
        for f in values:
            assert f"{f:.2f}" in labels
    for values in (BEFORE, AFTER):
        for f, m in zip(values, MEASURED, strict=True):
            assert f"{100 * (f / m - 1):+.1f} %".replace("-", "−") in labels
    assert all(mode in labels for mode in rig.THESIS_MODES)


def test_without_an_update_two_rungs_per_mode_and_other_names():
    fig = frequency_ladder_drawing([30.0, 90.0, 150.0], [25.0, 100.0, 140.0],
                                   modes=["a", "b", "c"])
    assert len(named(fig, "measured ")) == len(named(fig, "before ")) == 3
    assert not named(fig, "after ")
    assert {"a", "b", "c"} <= set(texts(fig))
    fig = frequency_ladder_drawing([30.0, 90.0], [25.0, 100.0])
    assert {"mode 1", "mode 2"} <= set(texts(fig))


def test_the_frequency_axis_reaches_the_highest_rung():
    fig = frequency_ladder_drawing(MEASURED, BEFORE, AFTER)
    ticks = [float(t) for t in texts(fig) if t.replace(".", "").isdigit() and "." not in t]
    assert min(ticks) == 0.0 and max(ticks) >= max(MEASURED.max(), BEFORE.max(), AFTER.max())


@pytest.mark.parametrize("args, kwargs, error, match", [
    ((MEASURED, BEFORE[:4]), {}, ValueError, "predicted_before: 5 frequencies"),
    ((MEASURED, BEFORE, AFTER[:3]), {}, ValueError, "predicted_after: 5 frequencies"),
    ((MEASURED, -BEFORE), {}, ValueError, "predicted_before"),
    (([np.nan, 1.0], [1.0, 2.0]), {}, ValueError, "measured"),
    (([], []), {}, ValueError, "measured"),
    ((np.ones(13), np.ones(13)), {}, ValueError, "measured: at most 12"),
    ((MEASURED, BEFORE), dict(modes=("a", "b")), ValueError, "modes: 5 names"),
    ((MEASURED, BEFORE), dict(modes="abcde"), TypeError, "modes"),
    ((MEASURED, BEFORE), dict(modes=(1, 2, 3, 4, 5)), TypeError, r"modes\[0\]"),
    ((MEASURED, BEFORE), dict(height=2000), ValueError, "height"),
    ((MEASURED, "fast"), {}, TypeError, "predicted_before"),
])
def test_the_ladder_refuses_bad_arguments(args, kwargs, error, match):
    with pytest.raises(error, match=match):
        frequency_ladder_drawing(*args, **kwargs)
