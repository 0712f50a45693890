"""The defect-spectra app and its figure builders: the app as a user drives it (a run redraws
the figures and reports the lines found, the thesis preset sets the controls, the computing
indicator is on during a run and off after it, impossible input shows a message and keeps
the last plot), and the builders (in place with a fixed trace count, no LaTeX in labels,
peak-preserving decimation, the healthy twin enveloped in the same band)."""

import json

import numpy as np
import plotly.graph_objects as go
import pytest
import scipy.signal

import rotorlab as rl
from rotorlab.plotting.spectra import (
    FAMILIES,
    amplitude_spectrum_figure,
    display_decimate,
    envelope_spectrum_figure,
    time_signal_figure,
)
from rotorlab.signal import anti_alias_decimate
from rotorlab.signal.defect_analysis import defect_spectra
from rotorlab.sim import Spall, simulate_bearing
from rotorlab.ui.defect_app import THESIS_PRESET, DefectSpectraApp

B = rl.bearing("6206")
BUILDERS = (time_signal_figure, amplitude_spectrum_figure, envelope_spectrum_figure)
TRACES = {  # (overlay, columns): fixed by the layout, not by the data
    time_signal_figure: (4, 4),
    amplitude_spectrum_figure: (3 + 2 * len(FAMILIES), 2 * (2 + 2 * len(FAMILIES))),
    envelope_spectrum_figure: (3 + 2 * len(FAMILIES), 3 + 4 * len(FAMILIES)),
}


def xy(fig, i):
    return np.array(fig.data[i].x, dtype=float), np.array(fig.data[i].y, dtype=float)


def snapshot(app):
    return [xy(f, 0) for f in (app.time_figure, app.spectrum_figure, app.envelope_figure)]


def same_snapshot(a, b):
    return all(np.array_equal(x0, x1) and np.array_equal(y0, y1)
               for (x0, y0), (x1, y1) in zip(a, b, strict=True))


def stem_frequencies(fig, i):
    x = np.array(fig.data[i].x, dtype=float)
    return np.unique(x[np.isfinite(x)])


@pytest.fixture(scope="module")
def results():
    """An outer-race spall with its healthy twin, and the healthy bearing alone: 0.5 s
    simulated at 40 kHz, analysed at 20 kHz, as the app does."""
    kw = dict(speed=rl.rpm(1200), radial_load=500.0, duration=0.5, fs=40000.0)
    damaged = simulate_bearing(B, defects=[Spall("outer", 1e-3, 10e-6)], **kw)
    healthy = simulate_bearing(B, **kw)
    return (defect_spectra(damaged, "outer", healthy=healthy, decimate=2, noise_rms=0.5),
            defect_spectra(healthy, "none", decimate=2, noise_rms=0.5))


# --- the app ---------------------------------------------------------------------------------

def test_app_builds_and_finds_the_outer_race_lines():
    app = DefectSpectraApp()
    assert app.last_error is None and not app.running
    assert len(app.time_figure.data) == TRACES[time_signal_figure][0]
    assert len(app.spectrum_figure.data) == TRACES[amplitude_spectrum_figure][0]
    assert len(app.envelope_figure.data) == TRACES[envelope_spectrum_figure][0]
    # defaults: outer-race spall at 1200 rpm; all three BPFO harmonics stand out
    assert app.result.defect == "outer" and app.result.matches.all_found
    assert "BPFO found at" in app.report.value and "3 of 3" in app.report.value
    assert app.result.healthy is not None and not app.result.healthy.matches.found.any()
    assert "Computed in" in app.status.value
    # the stages are timed (tests/benchmarks/bench_app_callbacks.py holds the time targets)
    app.run()
    assert set(app.timings) >= {"simulation", "healthy", "analysis", "figures", "total"}


def test_a_run_redraws_the_figures_and_moves_the_markers():
    app = DefectSpectraApp()
    before = snapshot(app)
    bpfo0 = stem_frequencies(app.envelope_figure, 3)  # BPFO harmonics stems
    runs = app.runs
    app.speed.value = 1800.0  # a slider release runs (auto-run is on)
    assert app.runs == runs + 1 and app.last_error is None
    after = snapshot(app)
    assert not same_snapshot(before, after)
    np.testing.assert_allclose(stem_frequencies(app.envelope_figure, 3), 1.5 * bpfo0,
                               rtol=1e-9)
    assert "1800 rpm" in app.envelope_figure.layout.title.text
    # the same FigureWidgets, the same trace counts
    assert len(app.envelope_figure.data) == TRACES[envelope_spectrum_figure][0]
    # switching the defect shows its family and hides the others
    app.defect.value = "inner"
    visible = {name: app.envelope_figure.data[3 + 2 * i].visible
               for i, (name, _) in enumerate(FAMILIES)}
    assert visible["inner"] is True and visible["outer"] == "legendonly"
    assert app.result.matches.found.sum() >= 3


def test_cage_slip_moves_the_simulated_lines_and_the_markers_with_them():
    # 2 % slip: BPFO of a fixed outer ring scales by 0.98 (rotorlab.bearing_frequencies);
    # the simulation's strikes and the drawn markers move together, and the lines are found
    app = DefectSpectraApp()
    bpfo0 = stem_frequencies(app.envelope_figure, 3)
    app.slip.value = 2.0
    assert app.last_error is None
    np.testing.assert_allclose(stem_frequencies(app.envelope_figure, 3), 0.98 * bpfo0,
                               rtol=1e-9)
    assert app.result.frequencies.bpfo == pytest.approx(0.98 * rl.bearing_frequencies(
        B, rl.rpm(1200)).bpfo, rel=1e-12)
    assert app.result.matches.all_found
    assert "cage slip 2.0 %" in app.envelope_figure.layout.title.text


def test_thesis_preset_sets_the_controls_and_runs():
    app = DefectSpectraApp()
    app.defect.value = "ball"
    app.band_mode.value = "manual"
    runs = app.runs
    app.preset.click()
    p = THESIS_PRESET
    assert app.runs == runs + 1  # one run for the whole preset, not one per control
    assert app.defect.value == p["defect"] == "outer"
    assert app.speed.value == p["speed"] == 1180.0
    for name in ("width", "depth", "angle", "load", "clearance", "duration", "noise"):
        assert getattr(app, name).value == pytest.approx(p[name]), name
    assert app.fs.value == p["fs"] and app.band_mode.value == "auto" and app.compare.value
    assert app.band.disabled and not app.width.disabled
    f = app.result.frequencies
    assert f.inner_hz == pytest.approx(1180.0 / 60.0)
    assert f.bpfo == pytest.approx(69.72, abs=0.01)
    assert app.result.matches.all_found
    assert "1180 rpm" in app.report.value


def test_computing_indicator_is_shown_during_a_run_and_cleared_after(monkeypatch):
    app = DefectSpectraApp()
    seen = []
    original = app._simulate

    def spy(*args, **kwargs):
        seen.append(dict(busy=app.busy.value, disabled=app.run_button.disabled,
                         label=app.run_button.description, running=app.running,
                         bar=app.progress.layout.visibility))
        return original(*args, **kwargs)

    monkeypatch.setattr(app, "_simulate", spy)
    app._healthy_cache = None
    app.run_button.click()
    assert len(seen) == 2  # the damaged bearing and its healthy twin
    for s in seen:
        assert "Computing" in s["busy"] and "rotorlab-busy" in s["busy"]
        assert s["disabled"] and s["label"] == "Running…" and s["running"]
        assert s["bar"] == "visible"
    assert "simulating" in seen[0]["busy"] and "healthy" in seen[1]["busy"]
    assert app.busy.value == "" and not app.run_button.disabled and not app.running
    assert app.run_button.description == "Run" and app.progress.layout.visibility == "hidden"

    # a failure inside the run clears the indicator too, and says what went wrong
    def broken(*args, **kwargs):
        raise ValueError("the integration diverged (test)")

    monkeypatch.setattr(app, "_simulate", broken)
    app.run()
    assert "diverged" in app.last_error and "rotorlab-error" in app.status.value
    assert app.busy.value == "" and not app.run_button.disabled and not app.running


def test_invalid_input_shows_an_error_and_keeps_the_last_plot():
    app = DefectSpectraApp()
    app.defect.value = "ball"
    assert app.last_error is None
    before = snapshot(app)
    result = app.result
    # a ball spall wider than half the ball's circumference (π·9.96 mm / 2 = 15.6 mm)
    app.width.value = 18.0
    assert app.last_error is not None and "wider than" in app.last_error
    assert "rotorlab-error" in app.status.value and "last valid state" in app.status.value
    assert same_snapshot(before, snapshot(app)) and app.result is result
    assert not app.running and app.busy.value == ""
    # a manual band of zero width
    app.width.value = 1.0
    assert app.last_error is None
    app.band_mode.value = "manual"
    app.band.value = (3.0, 3.0)
    assert "f_lo < f_hi" in app.last_error
    app.band.value = (2.0, 8.0)
    assert app.last_error is None and app.result.band_text().startswith("2.00–8.00 kHz (user)")


def test_without_auto_run_the_button_runs():
    app = DefectSpectraApp()
    app.auto_run.value = False
    runs = app.runs
    app.load.value = 1000.0
    assert app.runs == runs and "press <b>Run</b>" in app.status.value
    app.run_button.click()
    assert app.runs == runs + 1 and "1000 N" in app.result.label


def test_a_lower_sampling_rate_cuts_the_manual_band_and_a_higher_one_restores_it():
    app = DefectSpectraApp()
    app.auto_run.value = False
    app.band.value = (2.0, 8.0)
    app.band_mode.value = "manual"
    app.fs.value = 10000.0
    # the slider shows what 10 kHz can analyse; the band the user set is kept
    assert app.band.max < 5.0 and app.band.value == (2.0, app.band.max)
    assert app.requested_band == (2.0, 8.0)
    app.run()
    assert app.last_error is None
    lo, hi = app.result.band_hz
    assert lo == pytest.approx(2000.0) and hi == pytest.approx(app.band.max * 1e3)
    assert "analysed up to 4.90 kHz" in app.status.value
    app.fs.value = 20000.0  # the rate allows the band again: it comes back in full
    assert app.band.value == (2.0, 8.0) and app.requested_band == (2.0, 8.0)
    app.run()
    assert app.result.band_hz == pytest.approx((2000.0, 8000.0))
    assert "analysed up to" not in app.status.value


def test_a_manual_band_above_the_sampling_limit_is_refused_then_restored():
    app = DefectSpectraApp()
    app.band_mode.value = "manual"
    app.band.value = (5.0, 8.0)
    assert app.last_error is None
    result = app.result
    app.fs.value = 10000.0  # nothing of 5–8 kHz is below 4.9 kHz: refused, not clipped
    assert app.last_error is not None and "lies above" in app.last_error
    assert app.result is result and app.requested_band == (5.0, 8.0)
    app.fs.value = 20000.0
    assert app.last_error is None and app.band.value == (5.0, 8.0)
    assert app.result.band_hz == pytest.approx((5000.0, 8000.0))


def test_healthy_only_disables_the_defect_controls_and_has_no_twin():
    app = DefectSpectraApp()
    app.defect.value = "none"
    assert app.width.disabled and app.depth.disabled and app.angle.disabled
    assert app.result.healthy is None and app.last_error is None
    # a healthy bearing shows its ball-pass harmonics in the raw spectrum, no envelope lines
    assert app.result.compliance_matches.found.sum() >= 2
    assert not app.result.matches.found.any()


# --- the builders ----------------------------------------------------------------------------

@pytest.mark.parametrize("compare", ["overlay", "columns"])
@pytest.mark.parametrize("builder", BUILDERS, ids=lambda b: b.__name__)
def test_builders_update_in_place_without_latex(results, builder, compare):
    damaged, healthy_only = results
    fig = builder(damaged, compare=compare)
    n = TRACES[builder][compare == "columns"]
    assert isinstance(fig, go.Figure) and len(fig.data) == n
    text = json.dumps(fig.to_plotly_json()["layout"], default=str)
    assert "$" not in text, "LaTeX in a plotly label does not render offline"
    for trace in fig.data:
        assert "$" not in (trace.name or "")
    widget = go.FigureWidget(fig)
    # another result (no healthy twin, another defect): same object, same trace count
    same = builder(healthy_only, compare=compare, fig=widget)
    assert same is widget and len(widget.data) == n
    again = builder(damaged, compare=compare, fig=widget)
    assert again is widget and len(widget.data) == n
    np.testing.assert_array_equal(xy(widget, 0)[1], xy(fig, 0)[1])


def test_builder_given_a_figure_of_another_kind_rebuilds_it_in_the_same_object(results):
    damaged, _ = results
    widget = go.FigureWidget(envelope_spectrum_figure(damaged))
    same = envelope_spectrum_figure(damaged, compare="columns", fig=widget)
    assert same is widget and len(widget.data) == TRACES[envelope_spectrum_figure][1]
    same = amplitude_spectrum_figure(damaged, fig=widget)
    assert same is widget and len(widget.data) == TRACES[amplitude_spectrum_figure][0]


def test_markers_solid_harmonics_dashed_sidebands_and_labelled(results):
    damaged, _ = results
    fig = envelope_spectrum_figure(damaged)
    inner = 3 + 2 * [name for name, _ in FAMILIES].index("inner")
    harmonics, sidebands = fig.data[inner], fig.data[inner + 1]
    assert harmonics.line.dash == "solid" and sidebands.line.dash == "dash"
    f = damaged.frequencies
    np.testing.assert_allclose(stem_frequencies(fig, inner), [f.bpfi, 2 * f.bpfi, 3 * f.bpfi])
    assert any(t.startswith("BPFI + 1×f<sub>i</sub>") for t in sidebands.text)
    # the found lines are circled at the matched peaks
    found = fig.data[2]
    assert len(found.x) == int(damaged.matches.found.sum()) == 3


def test_healthy_twin_is_enveloped_in_the_same_band(results):
    damaged, _ = results
    assert damaged.healthy.band_hz == damaged.band_hz
    assert damaged.healthy.envelope.band_source == "user"
    assert damaged.envelope.band_source == "spectral kurtosis"
    assert damaged.matches.all_found and not damaged.healthy.matches.found.any()


def test_display_decimation_keeps_every_line_height():
    f = np.arange(0, 10001, 1.0)
    rng = np.random.default_rng(1)
    a = rng.random(f.size) * 1e-3
    lines = [71, 142, 1489, 7000, 9999]
    a[lines] = [1.0, 0.5, 3.0, 0.2, 0.1]
    fd, ad = display_decimate(f, a, n_bins=500)
    assert fd.size <= 500 and fd[0] >= 5.0
    for k in lines:
        assert a[k] in ad and f[k] in fd


def test_anti_aliasing_removes_the_beat_of_the_impacts_with_the_sample_grid():
    # Point samples of the sharp spall strikes alias into the band below fs/2; there the
    # envelope beats with the sample grid at |fs/BPFO − round(fs/BPFO)|·BPFO = 5.8 Hz
    # (1200 rpm, 20 kHz) and puts false lines at 5.8 Hz and BPFO ± 5.8 Hz, 15 dB below
    # BPFO (measured). Simulated at 40 kHz and low-pass filtered before decimation, the
    # strongest line that is not a BPFO harmonic is 38 dB below it (measured); the
    # thresholds sit midway.
    spall = [Spall("outer", 1e-3, 10e-6)]

    def strongest_other_db(r):
        e, f0 = r.envelope, r.frequencies.bpfo
        f, a = e.frequencies_hz, e.amplitude
        other = (f > 3) & (f < 250)
        for n in (1, 2, 3):
            other &= np.abs(f - n * f0) > 2.5
        return 20 * np.log10(a[other].max() / a[np.abs(f - f0) < 1.5].max())

    direct = simulate_bearing(B, rl.rpm(1200), 500.0, 1.0, 20000.0, defects=spall)
    over = simulate_bearing(B, rl.rpm(1200), 500.0, 1.0, 40000.0, defects=spall)
    aliased = defect_spectra(direct, "outer", noise_rms=0.5)
    clean = defect_spectra(over, "outer", decimate=2, noise_rms=0.5)
    assert clean.fs == 20000.0 and clean.time.size == aliased.time.size
    np.testing.assert_allclose(clean.time, aliased.time)
    assert strongest_other_db(aliased) > -22.0
    assert strongest_other_db(clean) < -28.0
    assert clean.matches.all_found


def test_anti_alias_decimate_passes_the_band_and_stops_above_it():
    fs, q = 40000.0, 2
    t = np.arange(40001) / fs
    low = np.sin(2 * np.pi * 5000.0 * t)    # 0.5 of the new Nyquist (10 kHz): passes
    high = np.sin(2 * np.pi * 14000.0 * t)  # above it: would alias to 6 kHz
    middle = slice(2000, -2000)              # away from the ends of filtfilt
    assert np.std(anti_alias_decimate(low, q)[middle]) == pytest.approx(np.std(low), rel=1e-3)
    assert np.std(anti_alias_decimate(high, q)[middle]) < 1e-3 * np.std(high)
    assert anti_alias_decimate(low, 1) is low
    # it is scipy's filtfilt (odd extension, |H|²) applied as one FFT convolution, ends too
    taps = scipy.signal.firwin(81, 0.4)
    np.testing.assert_allclose(anti_alias_decimate(high, q),
                               scipy.signal.filtfilt(taps, [1.0], high)[::q], rtol=0, atol=1e-12)
    with pytest.raises(TypeError, match="q must be an integer"):
        anti_alias_decimate(low, 1.5)


def test_defect_spectra_rejects_bad_arguments(results):
    sim = simulate_bearing(B, rl.rpm(1200), 500.0, 0.05, 20000.0)
    with pytest.raises(ValueError, match="defect='cage'"):
        defect_spectra(sim, "cage")
    with pytest.raises(ValueError, match="noise_rms"):
        defect_spectra(sim, "none", noise_rms=-1.0)
    with pytest.raises(ValueError, match="decimate=0"):
        defect_spectra(sim, "none", decimate=0)
    with pytest.raises(ValueError, match="compare='side'"):
        envelope_spectrum_figure(results[0], compare="side")
