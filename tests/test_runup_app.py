"""The run-up app as a user drives it (it builds with the default run-up; Run simulates a
short one, the progress bar reaches its end, analysis settings re-analyse at once,
simulation settings wait for Run, a failing run shows its message and leaves the app
usable) and its figure builders (in place with a fixed trace count, no LaTeX)."""

import json

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab.ui.runup_app as runup_app
from rotorlab.plotting.runup import (
    order_cut_figure,
    order_map_figure,
    runup_spectra_figure,
    stft_campbell_figure,
)
from rotorlab.ui import RunupApp

BUILDERS = {stft_campbell_figure: 5, order_map_figure: 5, order_cut_figure: 3,
            runup_spectra_figure: 4}


@pytest.fixture(scope="module")
def app():
    """One app for the module (its default 10 s run-up takes 1–3 s): short runs after it."""
    a = RunupApp()
    a.runup_time.value = 2.0
    a.top_speed.value = 1000.0
    return a


@pytest.mark.slow
def test_app_builds_with_the_default_run_up():
    a = RunupApp()
    assert a.last_error is None and not a.running
    assert a.runup_time.value == 10.0 and a.unbalance.value == 0.030
    assert a.result.rpm_range == pytest.approx((0.0, 1200.0))
    assert a.progress.value == a.progress.max
    assert "Computed in" in a.status.value and "housing B, vertical" in a.status.value
    assert len(a.campbell_figure.data) == 5 and len(a.spectra_figure.data) == 4


def test_run_button_simulates_and_the_progress_reaches_the_end(app):
    seen = []
    app.progress.observe(lambda c: seen.append(c["new"]), names="value")
    runs = app.runs
    app.unbalance.value = 0.066
    assert app.runs == runs and "press <b>Run</b>" in app.status.value
    app.run_button.click()
    assert app.runs == runs + 1 and app.last_error is None
    assert seen[-1] == app.progress.max and seen == sorted(seen)  # it only advances
    # the integration itself moves the bar (simulate_rotor's progress), not only the stages
    assert len({v for v in seen if 0 < v < 80}) >= 10
    assert app.result.rpm_range == pytest.approx((0.0, 1000.0))
    assert app.result.label.startswith("66 g, 0 → 1000 rpm in 2 s")
    assert not app.running and not app.run_button.disabled and app.busy.value == ""
    heat = np.array(app.campbell_figure.data[0].x, dtype=float)
    assert heat.max() <= 1000.0


def test_analysis_settings_reanalyse_without_simulating(app):
    sim = app.sim
    app.housing.value = "A"
    app.direction.value = "horizontal"
    assert app.sim is sim and app.last_error is None
    assert app.result.sensor == ("A", "horizontal")
    np.testing.assert_array_equal(app.result.signal, sim.housing_acceleration[0, 0])
    assert "housing A, horizontal" in app.campbell_figure.layout.title.text
    app.segment.value = 512
    assert app.result.stft.nperseg == 512
    # the colour range only redraws: the top of the scale stays, its bottom moves
    z0 = app.campbell_figure.data[0].zmin
    app.colour_range.value = 40.0
    assert app.campbell_figure.data[0].zmin == pytest.approx(z0 + 20.0)


def test_a_failing_run_shows_its_message_and_the_app_stays_usable(app, monkeypatch):
    result = app.result

    def broken(*args, **kwargs):
        raise ValueError("the integration diverged: raise substeps (test)")

    monkeypatch.setattr(runup_app, "simulate_rotor", broken)
    assert app.run() is None
    assert "diverged" in app.last_error and "rotorlab-error" in app.status.value
    assert app.result is result and not app.running and not app.run_button.disabled
    assert app.busy.value == "" and app.progress.bar_style == "danger"
    monkeypatch.undo()
    assert app.run() is not None and app.last_error is None


@pytest.mark.parametrize("builder", list(BUILDERS), ids=lambda b: b.__name__)
def test_builders_update_in_place_without_latex(app, builder):
    fig = builder(app.result)
    assert isinstance(fig, go.Figure) and len(fig.data) == BUILDERS[builder]
    text = json.dumps(fig.to_plotly_json()["layout"], default=str)
    assert "$" not in text, "LaTeX in a plotly label does not render offline"
    widget = go.FigureWidget(fig)
    assert builder(app.result, fig=widget) is widget and len(widget.data) == BUILDERS[builder]
    other = go.FigureWidget(order_cut_figure(app.result))  # a figure of another kind
    assert builder(app.result, fig=other) is other and len(other.data) == BUILDERS[builder]


def test_builders_refuse_other_results():
    with pytest.raises(TypeError, match="RunupAnalysis"):
        stft_campbell_figure(object())
