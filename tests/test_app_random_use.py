"""Every app survives random use: a seeded driver finds the controls of each App by walking
its widget tree (sliders, dropdowns, toggles, checkboxes, text fields and buttons, nothing
app-specific) and makes at least 300 interactions with values inside and at the edges of
their ranges. After each one:

* no exception escapes the callback;
* ``app.last_error``, when set, is a readable sentence: the exception's type, then a message
  of words; no traceback, no "nan";
* no curve (a scatter trace drawn with lines) of any figure holds NaN, except where the
  builder puts it on purpose (see :func:`check_curves`);
* an invalid state is left again: the control that caused it, set back to its last valid
  value, clears the error (an error from a Run/Fit click: the controls set back to the last
  valid run, the same click again).

The costly buttons (a simulation or a fit) are clicked only a few times; the defect app's
"run on release" is unticked first, so its sliders do not start a simulation each. The time
of every interaction is recorded: the mean and worst per app are printed (``pytest -s``) and
written to test-artifacts/app_random_use.json.
"""

from __future__ import annotations

import json
import math
import re
import time
from pathlib import Path

import ipywidgets as widgets
import numpy as np
import pytest

from rotorlab import ui

pytestmark = pytest.mark.slow

SEED = 20261217
N_INTERACTIONS = 300
APPS = [
    ui.HertzContactApp,
    ui.BearingKinematicsApp,
    ui.LoadDistributionApp,
    ui.JeffcottApp,
    ui.GyroscopicApp,
    ui.SupportModelsApp,
    ui.DefectSpectraApp,
    ui.RunupApp,
]
#: clicks allowed per costly button (a simulation or a fit); other buttons are cheap
#: The defect app's sliders wait for Run (FIXED), so its errors show on these clicks.
BUTTON_BUDGET = {
    ("DefectSpectraApp", "run_button"): 8,
    ("DefectSpectraApp", "preset"): 1,
    ("RunupApp", "run_button"): 3,
    ("SupportModelsApp", "fit_button"): 1,
}
#: controls the driver sets once and then leaves alone: (App, attribute) -> value
FIXED = {("DefectSpectraApp", "auto_run"): False}
#: figures whose builder masks a curve with NaN on purpose: rotorlab.plotting.rotor's Campbell
#: diagram draws each branch once per whirl class, NaN where the branch is of another class
#: (_branch_class_runs), and clips its reference curves above the plot (NaN)
MASKED_FIGURES = {("GyroscopicApp", "campbell_figure"), ("SupportModelsApp", "campbell_figure")}
ARTIFACT = Path(__file__).resolve().parent.parent / "test-artifacts" / "app_random_use.json"
#: text a user might type into a text field: valid, odd and wrong
TEXTS = [
    "1",
    "1, 2",
    "0.5, 1, 3",
    "2;3",
    "1x, 2×",
    "",
    "  ",
    "abc",
    "1, -2",
    "0",
    "nan",
    "inf",
    "1e3",
    "1,,2",
    "3 4 5",
]
READABLE = re.compile(r"^[A-Z][A-Za-z]*(Error|Exception): \S")
NOT_INPUT = (
    widgets.HTML,
    widgets.HTMLMath,
    widgets.Label,
    widgets.IntProgress,
    widgets.FloatProgress,
    widgets.Valid,
)

_times: dict[str, dict] = {}


def walk(widget):
    yield widget
    if isinstance(widget, widgets.Box):
        for child in widget.children:
            yield from walk(child)


def attribute_names(app) -> dict[int, str]:
    """id(widget) -> the App attribute holding it (for messages and the fixed controls)."""
    names = {}
    for name, value in vars(app).items():
        if isinstance(value, widgets.Widget):
            names.setdefault(id(value), name)
        elif isinstance(value, dict):
            for key, item in value.items():
                if isinstance(item, widgets.Widget):
                    names.setdefault(id(item), f"{name}[{key!r}]")
    return names


def discover(app):
    """(value controls, buttons, figures) found in ``app.widget``, in tree order."""
    controls, buttons, figures = [], [], []
    for w in walk(app.widget):
        if isinstance(w, widgets.Button):
            buttons.append(w)
        elif isinstance(w, widgets.ValueWidget) and not isinstance(w, NOT_INPUT):
            controls.append(w)
        elif hasattr(w, "data") and hasattr(w, "layout") and hasattr(w, "batch_update"):
            figures.append(w)
    return controls, buttons, figures


def _on_grid(value, low, high, step):
    if step and step > 0:
        value = low + round((value - low) / step) * step
    return min(max(value, low), high)


def random_value(w, rng):
    """A value for control ``w``: at an edge of its range (or options) or inside it."""
    edge = rng.random()
    if isinstance(w, (widgets.Checkbox, widgets.ToggleButton)):
        return not w.value
    if isinstance(
        w,
        (
            widgets.Dropdown,
            widgets.ToggleButtons,
            widgets.RadioButtons,
            widgets.Select,
            widgets.SelectionSlider,
        ),
    ):
        n = len(w.options)
        i = 0 if edge < 0.15 else n - 1 if edge < 0.3 else int(rng.integers(n))
        return ("index", i)
    if isinstance(w, widgets.FloatLogSlider):
        e = w.min if edge < 0.2 else w.max if edge < 0.4 else rng.uniform(w.min, w.max)
        return float(w.base ** _on_grid(e, w.min, w.max, w.step))
    if isinstance(w, (widgets.FloatRangeSlider, widgets.IntRangeSlider)):
        ends = [w.min, w.max, rng.uniform(w.min, w.max), rng.uniform(w.min, w.max)]
        lo, hi = sorted(rng.choice(ends, 2, replace=True))
        if isinstance(w, widgets.IntRangeSlider):
            return (int(round(lo)), int(round(hi)))
        return (_on_grid(lo, w.min, w.max, w.step), _on_grid(hi, w.min, w.max, w.step))
    if isinstance(w, (widgets.IntSlider, widgets.BoundedIntText, widgets.Play)):
        return int(w.min if edge < 0.2 else w.max if edge < 0.4 else rng.integers(w.min, w.max + 1))
    if isinstance(w, (widgets.FloatSlider, widgets.BoundedFloatText)):
        v = w.min if edge < 0.2 else w.max if edge < 0.4 else rng.uniform(w.min, w.max)
        return float(_on_grid(v, w.min, w.max, getattr(w, "step", None)))
    if isinstance(w, (widgets.Text, widgets.Textarea)):
        return str(rng.choice(TEXTS))
    raise AssertionError(f"the driver does not know how to set a {type(w).__name__}")


def apply(w, value):
    if isinstance(value, tuple) and len(value) == 2 and value[0] == "index":
        w.index = value[1]
    else:
        w.value = value


def current(w):
    return ("index", w.index) if hasattr(w, "index") and hasattr(w, "options") else w.value


def check_error(app, where):
    msg = app.last_error
    if msg is None:
        return
    assert READABLE.match(msg), f"{where}: not '<Type>: <message>': {msg!r}"
    kind, body = msg.split(": ", 1)
    assert kind in ("ValueError", "TypeError"), f"{where}: an unexpected {kind}: {msg!r}"
    assert "Traceback" not in msg and 'File "' not in msg, f"{where}: traceback in {msg!r}"
    # a computed NaN must not leak into the text (the user's own input, quoted, may be "nan")
    unquoted = re.sub(r"'[^']*'", "", msg)
    assert not re.search(r"\bnan\b", unquoted, re.IGNORECASE), f"{where}: 'nan' in {msg!r}"
    assert len(re.findall(r"[A-Za-z]{2,}", body)) >= 3, f"{where}: not a sentence: {msg!r}"


def _coordinates(trace):
    out = []
    for key in ("x", "y", "z", "r", "theta"):
        values = getattr(trace, key, None) if key in trace else None
        if values is None or len(values) == 0:
            continue
        try:
            arr = np.array([np.nan if v is None else v for v in values], dtype=float)
        except (TypeError, ValueError):
            continue  # category labels, not numbers
        out.append(arr)
    return out


def check_curves(figure, masked, where):
    """No NaN in a curve, except as the builders put it on purpose.

    The builders join several polylines into one trace with a gap row between them (NaN or
    None in every coordinate: _gapped in plotting/rotor.py, the stems of kinematics.py and
    spectra.py, the order lines of runup.py): such a row may only separate two finite runs
    (or close the last one). A masked figure (MASKED_FIGURES) also blanks samples of the
    dependent coordinate, but its independent one (x) stays finite."""
    for i, trace in enumerate(figure.data):
        if not trace.type.startswith("scatter"):
            continue
        mode = getattr(trace, "mode", None) or "lines"
        if "lines" not in mode:
            continue
        coords = _coordinates(trace)
        if not coords or len({c.size for c in coords}) != 1:
            continue
        bad_any = np.any([~np.isfinite(c) for c in coords], axis=0)
        if not bad_any.any():
            continue
        label = f"{where}: trace {i} ({trace.name!r})"
        bad_all = np.all([~np.isfinite(c) for c in coords], axis=0)
        # gap rows: x missing; then every coordinate is (a masked figure may blank y alone)
        gaps = ~np.isfinite(coords[0]) if masked else bad_any
        assert np.array_equal(gaps, gaps & bad_all), f"{label}: NaN in some coordinates only"
        idx = np.flatnonzero(gaps)
        if idx.size:
            assert idx[0] > 0, f"{label}: starts with a gap"
            assert np.all(np.diff(idx) > 1), f"{label}: gap rows next to each other"


def drive(cls, seed):
    rng = np.random.default_rng(seed)
    app = cls()
    app_name = cls.__name__
    names = attribute_names(app)
    controls, buttons, figures = discover(app)
    assert controls, f"{app_name}: no controls found"
    figure_names = {id(f): names.get(id(f), f"figure {k}") for k, f in enumerate(figures)}
    for (owner, attr), value in FIXED.items():
        if owner == app_name:
            getattr(app, attr).value = value
    fixed = {id(getattr(app, attr)) for owner, attr in FIXED if owner == app_name}
    controls = [c for c in controls if id(c) not in fixed]
    clicks = {names.get(id(b), b.description): 0 for b in buttons}
    times: list[float] = []
    log: list[str] = []
    errors = recoveries = 0

    def name_of(w):
        return names.get(id(w), getattr(w, "description", type(w).__name__))

    def act(fn, what):
        t = time.perf_counter()
        try:
            fn()
        except Exception as exc:  # noqa: BLE001 - the point: nothing may escape
            pytest.fail(
                f"{app_name}: {what} raised {type(exc).__name__}: {exc}\n"
                "last steps:\n" + "\n".join(log[-8:])
            )
        times.append(time.perf_counter() - t)
        log.append(what)
        check_error(app, f"{app_name} after {what}")
        for f in figures:
            check_curves(
                f,
                (app_name, figure_names[id(f)]) in MASKED_FIGURES,
                f"{app_name}.{figure_names[id(f)]} after {what}",
            )

    def snapshot():
        return [(c, current(c)) for c in controls]

    # the controls at the last successful click of each button (a Run validates the settings
    # it runs; the app's construction was one)
    clicked_ok = {id(b): snapshot() for b in buttons}
    while len(times) < N_INTERACTIONS:
        usable = [
            b
            for b in buttons
            if not b.disabled
            and clicks[name_of(b)] < BUTTON_BUDGET.get((app_name, name_of(b)), 10**6)
        ]
        if usable and rng.random() < 0.05:
            button = usable[int(rng.integers(len(usable)))]
            clicks[name_of(button)] += 1
            act(button.click, f"click {name_of(button)}")
            if app.last_error is not None:
                errors += 1
                # back to the controls of this button's last successful click, and again
                for _ in range(2):  # in tree order; twice, as one control may move another
                    for control, value in clicked_ok[id(button)]:
                        if current(control) != value and not control.disabled:
                            act(
                                lambda c=control, v=value: apply(c, v),
                                f"restore {name_of(control)} = {value!r}",
                            )
                act(button.click, f"click {name_of(button)} again")
                assert app.last_error is None, (
                    f"{app_name}: {name_of(button)} still fails on the last valid settings: "
                    f"{app.last_error}"
                )
                recoveries += 1
            clicked_ok[id(button)] = snapshot()
        else:
            enabled = [c for c in controls if not c.disabled]
            control = enabled[int(rng.integers(len(enabled)))]
            before = current(control)
            value = random_value(control, rng)
            act(lambda c=control, v=value: apply(c, v), f"{name_of(control)} = {value!r}")
            if app.last_error is not None:
                errors += 1
                act(
                    lambda c=control, v=before: apply(c, v),
                    f"{name_of(control)} back to {before!r}",
                )
                assert app.last_error is None, (
                    f"{app_name}: setting {name_of(control)} back to {before!r} (valid just "
                    f"before) leaves the error {app.last_error!r}"
                )
                recoveries += 1
    return dict(
        interactions=len(times),
        mean_ms=1e3 * float(np.mean(times)),
        worst_ms=1e3 * float(np.max(times)),
        errors_shown=errors,
        recoveries_checked=recoveries,
        clicks={k: v for k, v in clicks.items() if v},
        controls=len(controls),
        buttons=len(buttons),
        figures=len(figures),
    )


@pytest.fixture(scope="module", autouse=True)
def report():
    yield
    if not _times:
        return
    print("\nrandom use: interactions, mean and worst time per interaction")
    for name, t in _times.items():
        print(
            f"  {name:22s} {t['interactions']:4d}  mean {t['mean_ms']:7.1f} ms  "
            f"worst {t['worst_ms']:7.1f} ms  ({t['errors_shown']} errors shown, "
            f"{t['recoveries_checked']} recoveries)"
        )
    ARTIFACT.parent.mkdir(exist_ok=True)
    old = json.loads(ARTIFACT.read_text()) if ARTIFACT.exists() else {}
    ARTIFACT.write_text(json.dumps({**old, **_times}, indent=2) + "\n")


@pytest.mark.parametrize("cls", APPS, ids=lambda c: c.__name__)
def test_random_use(cls):
    seed = SEED + APPS.index(cls)
    result = drive(cls, seed)
    _times[cls.__name__] = dict(result, seed=seed)
    assert result["interactions"] >= N_INTERACTIONS
    assert math.isfinite(result["mean_ms"])
