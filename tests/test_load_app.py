"""The load-distribution app and its figure builders: the app as a user drives it (controls
redraw the figures, the varying-compliance curve is computed once per bearing and load and
cached, an impossible state shows a message and keeps the last plot), its numbers are the
library's (the shortcuts themselves are tested with the bearing layer: test_load.py,
test_clearance_sweep.py), and the builders' in-place updates without LaTeX."""

import json
import math

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
import rotorlab.ui.load_app as load_app
from rotorlab.bearing import clearance_sweep
from rotorlab.plotting.load import (
    load_distribution_figure,
    stiffness_figure,
    varying_compliance_figure,
)
from rotorlab.ui.load_app import LoadDistributionApp


def arr(values):
    return np.array(values, dtype=float)


@pytest.fixture
def counting_sweep(monkeypatch):
    """Count the varying-compliance curves the app computes: its clearance sweeps over more
    than one clearance (the one at the current clearance is cheap), as (radial, axial)."""
    calls = []

    def counted(bearing, radial_load, clearances, **kwargs):
        if len(clearances) > 1:
            calls.append((radial_load, kwargs.get("axial_load", 0.0)))
        return clearance_sweep(bearing, radial_load, clearances, **kwargs)

    monkeypatch.setattr(load_app, "clearance_sweep", counted)
    return calls


# --- the app -----------------------------------------------------------------------------------

def test_app_builds_and_shows_the_equilibrium():
    app = LoadDistributionApp()
    assert app.last_error is None
    assert len(app.load_figure.data) == 7
    assert len(app.stiffness_figure.data) == 4
    assert len(app.compliance_figure.data) == 4  # one curve + steps + labels + marker
    ld = app.state["ld"]
    # the thesis 6206 with its 40 µm clearance under 1000 N: three balls carry the load
    assert ld.n_loaded == 3
    np.testing.assert_allclose(arr(app.load_figure.data[1].r), ld.loads)
    assert f"{ld.max_ball_load:.4g} N" in app.table.value
    assert "3 of 9" in app.table.value
    # the marker of the current clearance sits at 40 µm
    assert app.compliance_figure.data[-1].x[0] == pytest.approx(40.0)
    assert "zig-zags" in app.explanation.value


def test_slider_steps_change_the_figures():
    app = LoadDistributionApp()
    loads0 = arr(app.load_figure.data[1].r)
    app.clearance.value = 0.0
    loads1 = arr(app.load_figure.data[1].r)
    assert app.last_error is None
    # zero clearance: more balls share the load, the largest ball load falls (thesis Fig. 3.6)
    assert np.count_nonzero(loads1) > np.count_nonzero(loads0)
    assert loads1.max() < loads0.max()
    assert app.compliance_figure.data[-1].x[0] == pytest.approx(0.0)
    theta0 = arr(app.load_figure.data[1].theta)
    app.cage_angle.value = 10.0
    np.testing.assert_allclose(np.mod(arr(app.load_figure.data[1].theta) - theta0, 360.0), 10.0)
    k0 = arr(app.stiffness_figure.data[0].y)
    app.load_angle.value = 0.0  # load along +x: k_xx and k_yy change places
    k1 = arr(app.stiffness_figure.data[1].y)
    np.testing.assert_allclose(np.sort(k1[:-1]), np.sort(k0[:-1]), rtol=1e-9)
    assert app.last_error is None
    # the marker on the stiffness curve is the tangent stiffness at the current cage angle
    ld = app.state["ld"]
    assert app.stiffness_figure.data[3].y[0] == pytest.approx(ld.stiffness[0, 0] * 1e-6)


def test_load_direction_turns_the_stiffness_exactly():
    app = LoadDistributionApp()
    app.load_angle.value = 30.0
    bs = app.state["bs"]
    direct = rl.bearing_stiffness(app.state["b"], 1000.0, load_angle=math.radians(30.0),
                                  cage_angle=float(bs.cage_angles[0]),
                                  n_angles=load_app.N_STIFFNESS_ANGLES)
    np.testing.assert_allclose(bs.radial_vs_angle, direct.radial_vs_angle, rtol=1e-9,
                               atol=1e-9 * np.abs(direct.radial_vs_angle).max())
    # and the marker (the equilibrium at the cage angle) lies on the curve at a sample
    app.cage_angle.value = math.degrees(float(bs.cage_angles[3]) % (2 * math.pi))
    k = app.state["ld"].stiffness[:2, :2]
    np.testing.assert_allclose(k, bs.radial_vs_angle[3], rtol=1e-6,
                               atol=1e-9 * np.abs(k).max())


def test_varying_compliance_curve_is_computed_once_per_bearing_and_load(counting_sweep):
    app = LoadDistributionApp()
    assert len(counting_sweep) == 1
    curve = arr(app.compliance_figure.data[0].y)
    for value in (30.0, 20.5, -5.0):
        app.clearance.value = value
    app.cage_angle.value = 12.0
    app.load_angle.value = -45.0
    assert len(counting_sweep) == 1  # none of these changes the curve
    np.testing.assert_array_equal(arr(app.compliance_figure.data[0].y), curve)
    app.radial.value = 2000.0
    assert len(counting_sweep) == 2 and counting_sweep[-1] == (2000.0, 0.0)
    assert not np.allclose(arr(app.compliance_figure.data[0].y), curve)
    app.radial.value = 1000.0  # back to a load seen before: from the cache
    assert len(counting_sweep) == 2
    np.testing.assert_array_equal(arr(app.compliance_figure.data[0].y), curve)
    app.axial.value = 200.0
    assert len(counting_sweep) == 3 and counting_sweep[-1] == (1000.0, 200.0)


def test_a_load_step_redraws_the_curve_at_once():
    # the sweep is fast (its equilibria are solved together): a load step redraws the curve
    # in the same callback, no deferred update and no stale curve
    app = LoadDistributionApp()
    app.radial.value = 2500.0
    sweep = app.state["sweep"]
    assert sweep.radial_load == 2500.0 and app.last_error is None
    fresh = varying_compliance_figure(sweep.clearances, sweep.peak_to_peak)
    np.testing.assert_array_equal(arr(app.compliance_figure.data[0].y), arr(fresh.data[0].y))
    assert "2500 N" in app.sweep_info.value


def test_no_load_inside_the_clearance_shows_an_error_and_keeps_the_plot():
    app = LoadDistributionApp()
    before = [arr(app.load_figure.data[1].r), arr(app.stiffness_figure.data[0].y)]
    table = app.table.value
    app.radial.value = 0.0  # 40 µm clearance, no load: no ball touches, no stiffness
    assert app.last_error is not None and "no ball touches" in app.last_error
    assert "rotorlab-error" in app.status.value
    np.testing.assert_array_equal(arr(app.load_figure.data[1].r), before[0])
    np.testing.assert_array_equal(arr(app.stiffness_figure.data[0].y), before[1])
    assert app.table.value == table
    app.clearance.value = -5.0  # a preload makes the unloaded bearing stiff: recovers
    assert app.last_error is None
    assert app.state["ld"].n_loaded == 9


def test_catalogue_choice_sets_its_clearance_and_ball_count():
    app = LoadDistributionApp()
    app.choice.value = "6203"
    assert app.last_error is None
    assert app.clearance.value == pytest.approx(10.0)
    assert len(app.load_figure.data[1].r) == 8
    assert app.compliance_figure.data[0].name == "6203"
    assert app.stiffness_figure.layout.xaxis.range[1] == pytest.approx(45.0)


# --- the app's numbers are the library's ---------------------------------------------------

def test_the_table_shows_the_library_quantities():
    app = LoadDistributionApp()
    app.load_angle.value = 30.0
    ld, bs = app.state["ld"], app.state["bs"]
    table = app.table.value
    assert f"{ld.stribeck_number:.3f}" in table
    assert f"±{math.degrees(ld.load_zone_half_angle):.1f}°" in table
    mean = bs.mean_radial * 1e-6
    assert f"{mean[0, 0]:.4g}, {mean[1, 1]:.4g}" in table
    # the current clearance's peak-to-peak is one point of the library's sweep
    point = clearance_sweep(app.state["b"], 1000.0, [app.state["b"].clearance])
    assert f"{point.peak_to_peak[0] * 1e6:.4f} µm" in table
    assert app.state["ptp"][1:] == tuple(point.n_loaded[0])
    # the curve spans the slider's range
    sweep = app.state["sweep"]
    assert sweep.clearances[0] == pytest.approx(app.clearance.min * 1e-6)
    assert sweep.clearances[-1] == pytest.approx(app.clearance.max * 1e-6)


def test_the_caches_are_per_app_and_bounded(counting_sweep):
    one, two = LoadDistributionApp(), LoadDistributionApp()
    assert one._sweeps is not two._sweeps and len(counting_sweep) == 2
    assert one._sweeps.maxsize == load_app.CACHE_SIZE
    one._sweeps.maxsize = 2  # the same logic, fewer redraws
    for load in (1100.0, 1200.0, 1000.0):  # 1000 N (the first) was dropped for 1200 N
        one.radial.value = load
    assert len(one._sweeps) == 2 and len(counting_sweep) == 5 and one.last_error is None
    one.radial.value = 1200.0  # kept: from the cache
    assert len(counting_sweep) == 5 and len(two._sweeps) == 1


# --- the builders ------------------------------------------------------------------------------

def builders():
    b = rl.bearing("6206")
    ld = rl.load_distribution(b, 1000.0)
    ld2 = rl.load_distribution(rl.bearing("6206", clearance=-5e-6), 3000.0, axial_load=200.0,
                               load_angle=0.3, cage_angle=0.2)
    bs = rl.bearing_stiffness(b, 1000.0, n_angles=12)
    bs2 = rl.bearing_stiffness(b, 3000.0, load_angle=0.3, n_angles=12)
    c = np.linspace(-10e-6, 60e-6, 8)
    ptp = np.abs(np.sin(c * 1e5)) * 1e-6
    n = np.array([[5, 6]] * 3 + [[3, 4]] * 3 + [[2, 3]] * 2)
    return {
        "load": (load_distribution_figure, (ld,), {}, (ld2,), {}),
        "stiffness": (stiffness_figure, (bs, ld), {}, (bs2,), {}),
        "compliance": (varying_compliance_figure, (c, ptp), dict(n_loaded=n, current=(0.0, 1e-7)),
                       (c, 2 * ptp), dict(current=(3e-5, 2e-7))),
        "per ball count": (varying_compliance_figure, (c, np.vstack([ptp, 2 * ptp, 3 * ptp])),
                           dict(labels=["Z = 8", "Z = 9", "Z = 10"], n_loaded=n),
                           (c, np.vstack([ptp, ptp, ptp])),
                           dict(labels=["Z = 7", "Z = 9", "Z = 11"])),
    }


@pytest.mark.parametrize("name", ["load", "stiffness", "compliance", "per ball count"])
def test_builders_without_latex_and_update_in_place(name):
    builder, args, kwargs, args2, kwargs2 = builders()[name]
    fig = builder(*args, **kwargs)
    assert isinstance(fig, go.Figure) and len(fig.data) > 0
    text = json.dumps(fig.to_plotly_json()["layout"], default=str)
    assert "$" not in text, "LaTeX in a plotly label does not render offline"
    widget = go.FigureWidget(fig)
    n = len(widget.data)
    same = builder(*args2, fig=widget, **kwargs2)
    assert same is widget and len(widget.data) == n
    fresh = builder(*args2, **kwargs2)
    for a, b in zip(widget.data, fresh.data, strict=True):  # in place == built afresh
        for key in ("x", "y", "r", "theta"):
            if key in a:
                va, vb = getattr(a, key), getattr(b, key)
                assert (va is None) == (vb is None)
                if va is not None:
                    np.testing.assert_array_equal(np.array(va, dtype=float),
                                                  np.array(vb, dtype=float))
    assert "$" not in json.dumps(widget.to_plotly_json()["layout"], default=str)


def test_load_figure_shows_zone_direction_and_displacement():
    ld = rl.load_distribution(rl.bearing("6206"), 1000.0, load_angle=math.radians(30.0))
    fig = load_distribution_figure(ld)
    zone, bars, balls, direction, circle, disp, _ = fig.data
    assert zone.width[0] == pytest.approx(2 * math.degrees(ld.load_zone_half_angle))
    assert zone.theta[0] == pytest.approx(math.degrees(math.atan2(ld.displacement[1],
                                                                  ld.displacement[0])))
    assert direction.theta[-1] == pytest.approx(30.0)
    assert len(bars.r) == len(balls.r) == 9
    assert disp.x[1] == pytest.approx(ld.displacement[0] * 1e6)
    # the clearance circle has radius P_d/2 = 20 µm; a preloaded bearing has none
    assert np.hypot(circle.x, circle.y).max() == pytest.approx(20.0)
    pre = load_distribution_figure(rl.load_distribution(rl.bearing("6206", clearance=-5e-6),
                                                        1000.0))
    assert len(pre.data[4].x) == 0


def test_compliance_figure_labels_the_loaded_ball_bands():
    c = np.arange(0.0, 61e-6, 2.5e-6)
    s = clearance_sweep(rl.bearing("6206"), 1000.0, c)
    fig = varying_compliance_figure(s.clearances, s.peak_to_peak, n_loaded=s.n_loaded)
    steps, labels = fig.data[1], fig.data[2]
    edges = [x for x in steps.x if x is not None][::2]
    assert len(edges) == len(labels.text) - 1 == 2  # 4–5 | 3–4 | 2–3 balls
    assert list(labels.text) == ["4–5 balls", "3–4 balls", "2–3 balls"]
    with pytest.raises(ValueError, match="labels"):
        varying_compliance_figure(c, np.vstack([s.peak_to_peak] * 2), labels=["one"])
