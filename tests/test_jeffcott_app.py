"""The Jeffcott-rotor app and its figure builders: the app as a user drives it (controls
redraw the figures, anisotropic bearings give two criticals and backward whirl between them,
invalid states show a message and keep the last plot), the builders' in-place updates, and
the app's off-centre stiffness formulas against the finite-element model."""

import json
import math

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab import examples
from rotorlab.plotting.jeffcott import (
    critical_speed_markers,
    jeffcott_response_figure,
    orbit_figure,
    orbit_marker,
    phase_lags_deg,
)
from rotorlab.ui.jeffcott_app import (
    JeffcottApp,
    shaft_stiffness_at,
    support_stiffness_at,
)

LIGHT = rl.Material(200e9, 0.3, 1e-3)  # a (nearly) massless shaft for closed-form limits


def trace_xy(fig, i):
    return np.array(fig.data[i].x, dtype=float), np.array(fig.data[i].y, dtype=float)


def critical_shapes(fig):
    return [s for s in fig.layout.shapes if s.name == "critical"]


# --- the app ---------------------------------------------------------------------------------

def test_app_builds_with_two_criticals_and_backward_whirl_between_them():
    app = JeffcottApp()
    assert app.last_error is None
    assert len(app.response.data) == 7 and len(app.orbit.data) == 5
    # default bearings are anisotropic (kx = 5 MN/m, ky = 50 MN/m each): two criticals
    wx, wy = app.rotor.critical_speeds
    assert wx < rl.rpm(app.orbit_rpm.value) < wy
    assert len(critical_speed_markers(app.response)) == 2
    assert len(critical_shapes(app.response)) == 6  # one per panel and critical
    assert "backward whirl" in app.table.value
    assert "backward whirl" in app.orbit.layout.title.text
    # the orbit is an ellipse, not a circle
    x, y = trace_xy(app.orbit, 0)
    r = np.hypot(x, y)
    assert r.min() < 0.5 * r.max()


def test_slider_step_changes_the_figures():
    app = JeffcottApp()
    amp0 = trace_xy(app.response, 0)[1].copy()
    w0 = app.rotor.critical_speeds
    app.mass.value = 2.0 * app.mass.value
    amp1 = trace_xy(app.response, 0)[1]
    assert app.last_error is None
    assert amp1.shape != amp0.shape or not np.allclose(amp0, amp1)
    np.testing.assert_allclose(np.array(app.rotor.critical_speeds) * math.sqrt(2), w0,
                               rtol=1e-12)
    # the critical-speed marker moved with it
    assert critical_shapes(app.response)[0].x0 == pytest.approx(
        rl.to_rpm(app.rotor.critical_speeds[0]))


def test_rigid_bearings_give_one_critical_and_a_circular_forward_orbit():
    app = JeffcottApp()
    app.rigid.value = True
    assert app.kx.disabled and app.ky.disabled
    assert len(critical_speed_markers(app.response)) == 1
    assert len(critical_shapes(app.response)) == 3
    x, y = trace_xy(app.orbit, 0)
    r = np.hypot(x, y)
    assert r.min() == pytest.approx(r.max(), rel=1e-9)
    assert "forward whirl" in app.orbit.layout.title.text
    # mid-span, rigid: k = 48EI/L³
    d, length = app.diameter.value * 1e-3, app.span.value * 1e-3
    k = 48 * rl.STEEL.youngs_modulus * math.pi * d**4 / 64 / length**3
    assert app.rotor.stiffness_x == pytest.approx(k, rel=1e-12)


def test_high_speed_limit_in_units_of_e():
    app = JeffcottApp()
    app.rigid.value = True
    app.unit.value = "e"
    app.speed_range.value = (0.0, 30000.0)
    app.log.value = True
    assert app.response.layout.yaxis.type == "log"
    assert "/ e" in app.response.layout.yaxis.title.text
    amp = trace_xy(app.response, 0)[1]
    r = 30000.0 / rl.to_rpm(app.rotor.critical_speeds[0])  # speed ratio at the top speed
    assert amp[-1] == pytest.approx(r**2 / abs(1 - r**2), rel=1e-2)  # → 1 (damping shifts it)


@pytest.mark.parametrize("control, value, message", [
    ("position", 0.0, "disc position a=0 mm"),
    ("position", 1.0, "strictly between the bearings"),
    ("mass", 0.0, "mass=0 kg"),
])
def test_invalid_state_shows_error_keeps_plot_and_recovers(control, value, message):
    app = JeffcottApp()
    before = [trace_xy(app.response, i) for i in range(len(app.response.data))]
    orbit_before = trace_xy(app.orbit, 0)
    widget = getattr(app, control)
    good = widget.value
    widget.value = value
    assert app.last_error is not None and message in app.last_error
    assert "rotorlab-error" in app.status.value
    for i, (x, y) in enumerate(before):
        x1, y1 = trace_xy(app.response, i)
        np.testing.assert_array_equal(x, x1)
        np.testing.assert_array_equal(y, y1)
    np.testing.assert_array_equal(orbit_before[0], trace_xy(app.orbit, 0)[0])
    app.play.value = 3  # the animation keeps running on the last valid rotor
    assert app.last_error is not None
    widget.value = good
    assert app.last_error is None and "rotorlab-error" not in app.status.value


def test_empty_speed_range_is_an_error():
    app = JeffcottApp()
    app.speed_range.value = (6000.0, 6000.0)
    assert "upper end must be above" in app.last_error


def test_play_moves_only_the_markers():
    app = JeffcottApp()
    orbit0 = trace_xy(app.orbit, 0)
    c0 = trace_xy(app.orbit, 3)
    app.play.value = 18  # a quarter turn of the shaft
    c1 = trace_xy(app.orbit, 3)
    assert not np.allclose(c0, c1)
    np.testing.assert_array_equal(orbit0[0], trace_xy(app.orbit, 0)[0])
    assert "90°" in app.frame_info.value
    # the marker sits on the orbit: C at Ωt = π/2 is Re(X i), Re(Y i)
    x, y = app.rotor.response(rl.rpm(app.orbit_rpm.value))
    assert c1[0][0] == pytest.approx(np.real(1j * x) * 1e6)
    assert c1[1][0] == pytest.approx(np.real(1j * y) * 1e6)


# --- the app's stiffness formulas against the FE model ---------------------------------------

def test_off_centre_disc_on_flexible_bearings_matches_the_fe_model():
    # a point mass at a = 0.3 L on a light shaft carried by two equal anisotropic bearings
    length, a, d, m, c = 0.5, 0.15, 0.03, 10.0, 50.0
    kx, ky = 5e6, 5e7
    shaft = [rl.ShaftSection(a, d, material=LIGHT), rl.ShaftSection(length - a, d,
                                                                       material=LIGHT)]
    fe = rl.Rotor(shaft, supports=[rl.LinearBearing(0, kx, ky), rl.LinearBearing(2, kx, ky),
                                   rl.LinearBearing(1, 0.0, cxx=c)],
                  point_masses=[rl.PointMass(1, m)], shear=False, rotary_inertia=False)
    jeff = rl.JeffcottRotor(m, shaft_stiffness_at(a, length, d, LIGHT.youngs_modulus),
                            eccentricity=1e-4, damping=c,
                            support_stiffness_x=support_stiffness_at(a, length, kx),
                            support_stiffness_y=support_stiffness_at(a, length, ky))
    wn = rl.modal(fe, 0.0).natural_frequencies_hz[:2] * 2 * math.pi
    # the 1e-3 kg/m³ shaft adds ~1e-7 of the disc mass
    np.testing.assert_allclose(wn, jeff.critical_speeds, rtol=1e-6)
    speeds = np.linspace(10.0, 1500.0, 40)
    ub = rl.unbalance_response(fe, speeds, [(1, m * 1e-4, 0.0)])
    x, y = jeff.response(speeds)
    np.testing.assert_allclose(ub.response[:, 1, 0], x, rtol=1e-5)
    np.testing.assert_allclose(ub.response[:, 1, 1], y, rtol=1e-5)


def test_stiffness_helpers_limits():
    E, d, length = 200e9, 0.03, 0.5
    ei = E * math.pi * d**4 / 64
    assert shaft_stiffness_at(length / 2, length, d, E) == pytest.approx(48 * ei / length**3)
    assert support_stiffness_at(length / 2, length, 1e7) == pytest.approx(2e7)
    assert support_stiffness_at(0.1, length, math.inf) == math.inf
    # symmetric in a ↔ b
    assert shaft_stiffness_at(0.1, length, d, E) == pytest.approx(
        shaft_stiffness_at(0.4, length, d, E))
    with pytest.raises(ValueError, match="strictly between"):
        shaft_stiffness_at(0.0, length, d, E)


# --- the figure builders ---------------------------------------------------------------------

def builders():
    iso = examples.jeffcott()
    aniso = examples.jeffcott(support_stiffness_x=1e7, support_stiffness_y=1e8)
    speeds = np.linspace(0.0, 1200.0, 300)
    return iso, aniso, speeds


@pytest.mark.parametrize("name", ["response", "orbit"])
def test_builders_without_latex_and_update_in_place(name):
    iso, aniso, speeds = builders()
    if name == "response":
        def build(rotor, **kw):
            return jeffcott_response_figure(rotor, speeds, orbit_speed=500.0, **kw)
    else:
        def build(rotor, **kw):
            return orbit_figure(rotor, 570.0, **kw)
    fig = build(aniso)
    assert isinstance(fig, go.Figure) and len(fig.data) > 0
    text = json.dumps(fig.to_plotly_json()["layout"], default=str)
    assert "$" not in text, "LaTeX in a plotly label does not render offline"
    widget = go.FigureWidget(fig)
    n = len(widget.data)
    y0 = trace_xy(widget, 0)[1].copy()
    with widget.batch_update():
        same = build(iso, fig=widget)
    assert same is widget and len(widget.data) == n
    assert not np.allclose(y0, trace_xy(widget, 0)[1])
    assert "$" not in json.dumps(widget.to_plotly_json()["layout"], default=str)


def test_response_figure_markers_units_and_log():
    iso, aniso, speeds = builders()
    fig = go.FigureWidget(jeffcott_response_figure(aniso, speeds))
    assert len(critical_speed_markers(fig)) == 2
    titles = {a.text for a in fig.layout.annotations if a.name != "critical"}
    jeffcott_response_figure(iso, speeds, log=True, amplitude_unit="e", fig=fig)
    assert len(critical_speed_markers(fig)) == 1
    # the subplot titles survive the update
    assert titles <= {a.text for a in fig.layout.annotations}
    assert fig.layout.yaxis.type == "log" and fig.layout.yaxis3.type == "log"
    assert fig.layout.yaxis2.type != "log"  # phase stays linear
    np.testing.assert_allclose(trace_xy(fig, 2)[1], 1.0)  # the high-speed limit line, in e
    # a critical speed outside the range gets no marker
    low = np.linspace(0.0, 0.5 * iso.critical_speeds[0], 50)
    jeffcott_response_figure(iso, low, fig=fig)
    assert critical_speed_markers(fig) == [] and critical_shapes(fig) == []
    with pytest.raises(ValueError, match="amplitude_unit"):
        jeffcott_response_figure(iso, speeds, amplitude_unit="mm")


def test_phase_lags_are_90_at_the_critical_and_180_above_undamped():
    rotor = examples.jeffcott(support_stiffness_x=1e7)
    wx, wy = rotor.critical_speeds
    lx, ly = phase_lags_deg(rotor, np.array([wx, wy]))
    assert lx[0] == pytest.approx(90.0) and ly[1] == pytest.approx(90.0)
    undamped = rl.JeffcottRotor(10.0, 4e6)
    lx, ly = phase_lags_deg(undamped, np.array([100.0, 2000.0]))
    np.testing.assert_allclose(lx, [0.0, 180.0], atol=1e-12)
    np.testing.assert_allclose(ly, [0.0, 180.0], atol=1e-12)


def test_orbit_marker_moves_only_the_markers_and_axes_are_equal():
    _, aniso, _ = builders()
    fig = go.FigureWidget(orbit_figure(aniso, 570.0))
    assert fig.layout.yaxis.scaleanchor == "x" and fig.layout.yaxis.scaleratio == 1
    assert tuple(fig.layout.xaxis.range) == tuple(fig.layout.yaxis.range)
    orbit = trace_xy(fig, 0)
    g0 = trace_xy(fig, 4)
    with fig.batch_update():
        orbit_marker(aniso, 570.0, math.pi, fig)
    np.testing.assert_array_equal(orbit[0], trace_xy(fig, 0)[0])
    (cx,), (cy,) = trace_xy(fig, 3)
    (gx,), (gy,) = trace_xy(fig, 4)
    assert not np.allclose(g0, ((gx,), (gy,)))
    # G is one eccentricity from C, along the unbalance (−x at Ωt = π)
    assert gx - cx == pytest.approx(-aniso.eccentricity * 1e6)
    assert gy - cy == pytest.approx(0.0, abs=1e-9)
