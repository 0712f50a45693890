"""The support-models app and the rig table builder: every support model updates the
figures, a slider step recomputes the improved model (its time: tests/benchmarks), the fit
button fits (one real fit, one fast fake), errors show in the status line, and the table
shows exactly the frequencies of rotorlab.rig.thesis_rig_frequencies."""

import json

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab import examples, rig
from rotorlab.linear.updating import FitResult, bending_frequencies, bending_modes
from rotorlab.plotting import mark_torsion, support_models_figure
from rotorlab.ui import SupportModelsApp, support_app


def table_column(fig, j):
    return list(fig.data[0].cells.values[j])


@pytest.fixture(scope="module")
def app():
    return SupportModelsApp()


# --- the app --------------------------------------------------------------------------------

def test_app_builds_with_table_campbell_and_mode_shape(app):
    assert app.last_error is None
    assert len(app.table_figure.data) == 9  # table + 2 bars per support model
    assert len(app.campbell_figure.data) == 8 and len(app.mode_figure.data) == 7
    # the improved model's row holds its five frequencies (model at the sliders' values)
    expected = rig.thesis_rig_frequencies("improved", **rig.RIG_PARAMETERS)
    np.testing.assert_allclose(app.improved.frequencies_hz, expected, rtol=1e-12)
    caption = app.campbell_caption.value.lower()
    assert "torsion" in caption and "splits" in caption and "hardly moves" in caption
    assert "measured" in app.comparison.value
    assert not any(s.disabled for s in app.sliders.values())


@pytest.mark.parametrize("variant", rig.RIG_VARIANTS)
def test_each_variant_updates_figures(variant):
    app = SupportModelsApp(variant="cylindrical" if variant != "cylindrical" else "improved")
    title_before = app.campbell_figure.layout.title.text
    app.variant.value = variant
    assert app.last_error is None
    assert app.state.variant == variant
    assert app.campbell_figure.layout.title.text != title_before
    np.testing.assert_allclose(app.state.frequencies_hz,
                               rig.thesis_rig_frequencies(variant), rtol=1e-12)
    # the mode shown is the chosen model's 1st horizontal bending mode
    assert f"{app.state.frequencies_hz[0]:.2f} Hz" in app.mode_figure.layout.title.text
    # the torsion mark follows the model; sliders only act on the improved model
    notes = [a.text for a in app.campbell_figure.layout.annotations]
    assert any(f"torsion {app.state.frequencies_hz[2]:.2f} Hz" in t for t in notes)
    assert all(s.disabled == (variant != "improved") for s in app.sliders.values())
    # the chosen model's rows are highlighted in the table
    fills = app.table_figure.data[0].cells.fill.color[0]
    rows = table_column(app.table_figure, 0)
    assert [r for r, c in zip(rows, fills, strict=True) if c != "white"][0].startswith(variant)


def test_mode_selector_shows_horizontal_and_vertical_modes():
    app = SupportModelsApp(variant="spherical")
    f = app.state.frequencies_hz
    for k, j in enumerate(support_app.LATERAL):
        app.mode.value = k
        assert f"{f[j]:.2f} Hz" in app.mode_figure.layout.title.text
        # the spherical rig is isotropic: its pair is turned into pure x (H) and pure y (V)
        ux, uy = app.state.modal.translations(app._mode_index())
        horizontal = rig.THESIS_MODES[j].endswith("H")
        a, b = (ux, uy) if horizontal else (uy, ux)
        assert np.max(np.abs(b)) < 1e-6 * np.max(np.abs(a))
    assert app.last_error is None


def test_bending_modes_turn_each_pair_into_modes_along_x_and_y():
    # what the mode selector shows, on Friswell's isotropic two-disc rotor at rest, whose
    # bending modes come in degenerate pairs (any combination of a pair is a mode)
    rotor = examples.friswell_two_disc()
    at_rest = rl.modal(rotor, 0.0, 8)
    bending = bending_modes(at_rest)
    horizontal, vertical = bending_frequencies(at_rest)
    np.testing.assert_array_equal(bending.horizontal_hz, horizontal)
    np.testing.assert_array_equal(bending.vertical_hz, vertical)
    assert bending.horizontal == (0, 2) and bending.vertical == (1, 3)
    M, K, _, _ = rotor.assembled.reduced()
    free = rotor.assembled.free
    for i in bending.horizontal + bending.vertical:
        ux, uy = bending.result.translations(i)
        along, across = (ux, uy) if i in bending.horizontal else (uy, ux)
        assert np.max(np.abs(across)) < 1e-9 * np.max(np.abs(along))
        assert np.max(np.abs(along)) == pytest.approx(1.0)  # largest translation 1
        # invariant: the turned shape still solves the undamped eigenproblem at rest
        phi = bending.result.shapes[free, i]
        w2 = (2 * np.pi * at_rest.frequencies_hz[i]) ** 2
        residual = np.linalg.norm((K - w2 * M) @ phi) / np.linalg.norm(K @ phi)
        assert residual < 1e-8
    with pytest.raises(ValueError, match="not enough bending modes"):
        bending_modes(at_rest, 5)
    with pytest.raises(TypeError, match="result must be a ModalResult"):
        bending_modes("modes")
    with pytest.raises(ValueError, match="n_per_direction=0"):
        bending_modes(at_rest, 0)


def test_slider_step_recomputes_the_improved_model():
    # (the time of a step is measured in tests/benchmarks/bench_app_callbacks.py)
    app = SupportModelsApp()
    s = app.sliders["housing_ky"]
    before = table_column(app.table_figure, 2)  # 1st bending V
    s.value = 6e7 * 1.2**5
    assert app.last_error is None
    assert app.improved.parameters["housing_ky"] == pytest.approx(s.value)
    assert table_column(app.table_figure, 2) != before  # the vertical mode moved
    # the vertical housing stiffens the vertical modes; the horizontal ones feel it only
    # through the static load split (the belt makes the rig statically indeterminate, so a
    # housing's sag moves load between the bearings, and a bearing's horizontal stiffness
    # follows its load): measured up to 1.4 % against 2.7 % and more on the vertical modes;
    # torsion not at all
    f0 = rig.thesis_rig_frequencies("improved", **{**rig.RIG_PARAMETERS,
                                                         "housing_ky": 6e7})
    f1 = app.improved.frequencies_hz
    assert f1[1] > f0[1] and f1[4] > f0[4]
    vertical = np.abs(f1[[1, 4]] / f0[[1, 4]] - 1).min()
    assert np.abs(f1[[0, 3]] / f0[[0, 3]] - 1).max() < vertical
    assert f1[2] == pytest.approx(f0[2], rel=1e-9)


def test_fixed_variants_are_computed_once():
    a = SupportModelsApp(variant="ball-bearing")
    b = SupportModelsApp(variant="ball-bearing")
    assert a.state is b.state


def _fake_fit(initial=None, **_):
    params = dict(rig.RIG_FITTED)
    f = rig.thesis_rig_frequencies("improved", **params)
    m = np.asarray(rig.THESIS_FREQUENCIES["measured"])
    return FitResult(params, dict(initial), dict(rig.RIG_BOUNDS), f, m,
                     100 * (f / m - 1), np.zeros((5, 4)), ("housing_kx",), True, "fake", 3)


def test_fit_button_with_fake_fit_sets_sliders_and_reports(monkeypatch):
    monkeypatch.setattr(support_app.rig, "fit_thesis_rig", _fake_fit)
    app = SupportModelsApp(variant="spherical")
    app.fit_button.click()
    assert app.last_error is None
    assert app.variant.value == "improved" and not app.fit_button.disabled
    for name, value in app.fit_result.parameters.items():
        assert app.sliders[name].value == pytest.approx(value)
    np.testing.assert_allclose(app.improved.frequencies_hz, app.fit_result.frequencies_hz)
    text = app.fit_report.value
    assert app.fit_result.at_bound == ("housing_kx",) and "housing_kx ended on a bound" in text
    # every fitted parameter is reported by its slider's label
    assert all(label in text for _, label in support_app._SLIDERS)
    assert "Fitted" in app.status.value


@pytest.mark.slow
def test_real_fit_lands_within_one_and_a_half_percent():
    # thesis Table 6.1 measured; the fit reaches 0.1–1.2 % (tests/test_rig.py checks 2 %)
    app = SupportModelsApp()
    app.fit_button.click()
    print(f"\nfit residuals: {np.round(app.fit_result.errors_percent, 2).tolist()} %")
    assert app.last_error is None and app.fit_result.success
    assert np.max(np.abs(app.fit_result.errors_percent)) < 1.5
    np.testing.assert_allclose(app.improved.frequencies_hz, app.fit_result.frequencies_hz,
                               rtol=1e-6)  # slider values round-trip the fitted parameters
    assert "housing_kx" in app.fit_result.at_bound
    assert "rms" in app.comparison.value


def test_failing_callbacks_show_in_status_and_app_recovers(monkeypatch):
    app = SupportModelsApp()
    before = table_column(app.table_figure, 1)

    def broken(*a, **k):
        raise ValueError("tilt_stiffness=-1 N·m/rad: it must be > 0")

    monkeypatch.setattr(support_app, "thesis_rig", broken)
    app.sliders["tilt_stiffness"].value = 3e3
    assert app.last_error and "tilt_stiffness" in app.last_error
    assert "rotorlab-error" in app.status.value
    assert table_column(app.table_figure, 1) == before  # the last valid state stays

    def failing_fit(**_):
        raise RuntimeError("solver exploded")

    monkeypatch.setattr(support_app.rig, "fit_thesis_rig", failing_fit)
    app.fit_button.click()
    assert "solver exploded" in app.last_error and not app.fit_button.disabled
    monkeypatch.undo()
    app.sliders["tilt_stiffness"].value = 4e3
    assert app.last_error is None
    assert table_column(app.table_figure, 1) != before


def test_bad_app_arguments():
    with pytest.raises(ValueError, match="variant='rigid'"):
        SupportModelsApp(variant="rigid")
    with pytest.raises(ValueError, match="unknown rig parameters"):
        SupportModelsApp(housing_kz=1.0)
    with pytest.raises(ValueError, match="belt_stiffness"):
        SupportModelsApp(belt_stiffness=1.0)  # below RIG_BOUNDS


# --- builders -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def models():
    return {v: rig.thesis_rig_frequencies(v) for v in rig.RIG_VARIANTS}


def test_table_numbers_are_thesis_rig_frequencies(models):
    fig = support_models_figure(models)
    assert isinstance(fig, go.Figure) and len(fig.data) == 9
    assert "$" not in json.dumps(fig.to_plotly_json()["layout"], default=str)
    rows = table_column(fig, 0)
    measured = np.asarray(rig.THESIS_FREQUENCIES["measured"])
    for variant, f in models.items():
        r = rows.index(f"{variant}: rotorlab")
        for i in range(5):
            err = 100 * (f[i] / measured[i] - 1)
            assert table_column(fig, i + 1)[r] == f"{f[i]:.2f} ({err:+.1f} %)"
        # the thesis's own prediction in the next row (Tables 4.9, 4.10, 6.1)
        assert rows[r + 1] == f"{variant}: thesis"
        t = rig.THESIS_FREQUENCIES[variant]
        assert table_column(fig, 1)[r + 1].startswith(f"{t[0]:.2f}")
    assert table_column(fig, 1)[0] == "27.21"  # measured, thesis Table 6.1
    # bars: % error of each model, rotorlab then thesis
    bars = fig.data[1:]
    names = [b.name for b in bars]
    assert names[:2] == ["cylindrical (rotorlab)", "cylindrical (thesis)"]
    np.testing.assert_allclose(bars[0].y, 100 * (models["cylindrical"] / measured - 1))


def test_table_updates_in_place_and_validates(models):
    widget = go.FigureWidget(support_models_figure(models))
    other = dict(models, improved=models["improved"] * 1.01)
    same = support_models_figure(other, selected="improved", fig=widget)
    assert same is widget and len(widget.data) == 9
    assert widget.data[7].y[0] == pytest.approx(
        100 * (other["improved"][0] / rig.THESIS_FREQUENCIES["measured"][0] - 1))
    # without the thesis's predictions the thesis bars are empty, the table has no such row
    bare = support_models_figure(models, thesis={})
    assert not any(r.endswith("thesis") for r in table_column(bare, 0))
    with pytest.raises(ValueError, match="expected 5 frequencies"):
        support_models_figure({"x": [1.0, 2.0]})
    with pytest.raises(ValueError, match="finite and > 0"):
        support_models_figure({"x": [1.0, 2.0, 3.0, -4.0, 5.0]})
    with pytest.raises(TypeError, match="models must be"):
        support_models_figure([])


def test_mark_torsion_replaces_its_mark():
    fig = go.Figure()
    mark_torsion(fig, 44.72)
    mark_torsion(fig, 45.0)
    assert len(fig.layout.shapes) == 1 and fig.layout.shapes[0].y0 == 45.0
    assert len(fig.layout.annotations) == 1 and "45.00 Hz" in fig.layout.annotations[0].text
    with pytest.raises(ValueError, match="torsion_hz"):
        mark_torsion(fig, float("nan"))
