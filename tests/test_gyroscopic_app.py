"""The gyroscopic app and the rotor figure builders: controls change the figures, the
critical speeds are listed, invalid input shows a message and keeps the last valid plot,
the builders update in place with a fixed trace count and carry no LaTeX."""

import json
import math

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab import examples
from rotorlab.plotting.rotor import (
    campbell_figure,
    mode_shape_2d_figure,
    mode_shape_figure,
)
from rotorlab.ui.gyroscopic_app import (
    GyroscopicApp,
    cantilever_fe,
    parse_orders,
    single_threaded_blas,
)


def ys(fig, i):
    return np.array(fig.data[i].y, dtype=float)


@pytest.fixture(scope="module")
def app():
    return GyroscopicApp()


# --- the app --------------------------------------------------------------------------------

def test_app_builds_with_campbell_criticals_and_mode_shape(app):
    assert app.last_error is None
    assert len(app.campbell_figure.data) == 8 and len(app.mode_figure.data) == 7
    # default rotor: backward 1× critical near 3960 rpm, forward near 5730 rpm
    table = app.criticals_table.value
    assert "backward" in table and "forward" in table
    fw = app.result.criticals(1.0, "forward")
    assert fw and 5000 < fw[0].rpm < 6500
    assert f"{fw[0].rpm:.0f}" in table
    assert "I<sub>p</sub>/I<sub>d</sub> = 1.98" in app.disc_info.value
    assert "mode 1 at 10000 rpm" in app.mode_figure.layout.title.text


def test_default_app_rotor_is_the_example_rotor():
    # the span-by-span mesh (any overhang) is the 20-element mesh at the default overhang
    a = rl.modal(examples.overhung_rotor(None, bearing_damping=0.0), 500.0, 6).frequencies_hz
    b = rl.modal(examples.overhung_rotor(bearing_damping=0.0), 500.0, 6).frequencies_hz
    np.testing.assert_allclose(a, b, rtol=1e-10)


def test_slider_step_changes_campbell_and_recovers():
    app = GyroscopicApp()
    fw0 = ys(app.campbell_figure, 0)
    app.stiffness.value = 1e7  # softer bearings: lower natural frequencies
    fw1 = ys(app.campbell_figure, 0)
    assert fw1.shape == fw0.shape and np.nanmax(fw1) < np.nanmax(fw0)
    assert app.last_error is None
    assert len(app.campbell_figure.data) == 8
    # the mode-shape speed slider follows the maximum speed
    app.max_rpm.value = 5000.0
    assert app.mode_rpm.max == 5000.0 and app.mode_rpm.value <= 5000.0
    x = np.array(app.campbell_figure.data[0].x, dtype=float)
    assert np.nanmax(x) == pytest.approx(5000.0)


def test_drum_has_inertia_ratio_below_one_and_text_says_so():
    app = GyroscopicApp()
    app.disc_width.value = 300.0
    assert app.rotor.discs[0].inertia_ratio < 1.0
    assert "drum-like" in app.disc_info.value


def test_invalid_orders_show_error_and_keep_last_plot():
    app = GyroscopicApp()
    before = ys(app.campbell_figure, 3).copy()
    crit_before = app.criticals_table.value
    app.orders.value = "1, x"
    assert app.last_error is not None and "'x' is not a number" in app.last_error
    assert "rotorlab-error" in app.status.value
    np.testing.assert_array_equal(ys(app.campbell_figure, 3), before)
    assert app.criticals_table.value == crit_before
    app.orders.value = "0"
    assert "must be a number > 0" in app.last_error
    app.orders.value = "1, 2, 3"  # the app recovers
    assert app.last_error is None
    assert len(app.campbell_figure.layout.annotations) == 3
    assert any(c.order == 3.0 for c in app.result.critical_speeds)


def test_mode_and_speed_controls_update_mode_shape_and_marker():
    app = GyroscopicApp()
    x0 = np.array(app.mode_figure.data[3].y, dtype=float)
    app.mode.value = 2
    assert "mode 2" in app.mode_figure.layout.title.text
    app.mode_rpm.value = 20000.0
    x1 = np.array(app.mode_figure.data[3].y, dtype=float)
    assert not np.allclose(x0, x1)
    star = app.campbell_figure.data[7]
    assert star.x[0] == pytest.approx(20000.0)
    assert star.y[0] == pytest.approx(app.modal_result.frequencies_hz[1])


def test_closed_form_row_matches_fe_of_same_idealisation(app):
    c = app.comparison
    for k in (0, 1):  # the FE of the idealisation reproduces the quartic (cf. test_rotor_model)
        assert c["cantilever"][k] == pytest.approx(c["closed"][k], rel=1e-6)
    # the real rotor is softer than the clamped massless cantilever, forward and backward
    assert c["fe"][0] < c["rigid"][0] < c["closed"][0]
    assert c["fe"][1] < c["rigid"][1] < c["closed"][1]
    assert c["closed"][0] > c["closed"][1]  # gyroscopic splitting


def test_closed_form_helpers_and_parse_orders():
    rotor = examples.overhung_rotor(None, bearing_damping=0.0)
    od = examples.overhung_disc(length=0.15)
    disc = rotor.discs[0]
    assert (od.mass, od.polar_inertia, od.diametral_inertia) == (
        disc.mass, disc.polar_inertia, disc.diametral_inertia)
    m = rl.modal(cantilever_fe(0.15, disc, rotor.shaft[-1]), 1000.0)
    fw, bw = od.frequencies(1000.0)
    fe = np.sort(m.frequencies_hz) * 2 * math.pi
    np.testing.assert_allclose(fe, np.sort(np.r_[fw, bw]), rtol=1e-6)
    assert parse_orders("1, 2 0.5;3×") == (1.0, 2.0, 0.5, 3.0)
    assert parse_orders("1, 1") == (1.0,)
    for bad in ("", "a", "-1", "nan"):
        with pytest.raises(ValueError, match="excitation orders"):
            parse_orders(bad)


def test_closed_form_campbell_diagram_meets_its_analytic_limits():
    od = examples.overhung_disc(length=0.15)
    (k11, k12), (_, k22) = od.stiffness
    m, i_d = od.mass, od.diametral_inertia
    # at rest (or without polar inertia at any speed) the quartic is the 2-DOF eigenproblem
    # det(K − ω² diag(m, I_d)) = 0, a quadratic in ω²
    b, c = m * k22 + i_d * k11, k11 * k22 - k12**2
    root = math.sqrt(b * b - 4 * m * i_d * c)
    at_rest = np.sqrt([(b - root) / (2 * m * i_d), (b + root) / (2 * m * i_d)]) / (2 * math.pi)
    speeds = np.array([0.0, 500.0, 2000.0])
    fw, bw = od.frequencies_hz(speeds)
    assert fw.shape == bw.shape == (3, 2)
    np.testing.assert_allclose(fw[0], at_rest, rtol=1e-12)
    np.testing.assert_allclose(bw[0], at_rest, rtol=1e-12)
    no_spin = rl.OverhungDisc(od.length, od.bending_stiffness, m, 0.0, i_d)
    fw0, bw0 = no_spin.frequencies_hz(speeds)
    np.testing.assert_allclose(fw0, np.tile(at_rest, (3, 1)), rtol=1e-12)
    np.testing.assert_allclose(bw0, np.tile(at_rest, (3, 1)), rtol=1e-12)
    # spin stiffens forward whirl and softens backward whirl; one speed is one row
    assert np.all(np.diff(fw, axis=0) > 0) and np.all(np.diff(bw, axis=0) < 0)
    one_fw, one_bw = od.frequencies_hz(500.0)
    np.testing.assert_array_equal(one_fw[0], fw[1])
    np.testing.assert_array_equal(one_bw[0] * 2 * math.pi, od.frequencies(500.0)[1])
    # a slender disc (I_d → 0) leaves the point mass on a cantilever, √(3EI/(mL³))
    point = rl.OverhungDisc(od.length, od.bending_stiffness, m, 0.0, 1e-12 * i_d)
    expected = math.sqrt(3 * od.bending_stiffness / (m * od.length**3)) / (2 * math.pi)
    assert point.frequencies_hz(0.0)[0][0, 0] == pytest.approx(expected, rel=1e-9)
    for bad, match in ((-1.0, "speeds contains -1 rad/s"), ([math.nan], "speeds contains nan"),
                       ([[1.0]], "1-D"), (2e7, r"speeds contains 2e\+07 rad/s")):
        with pytest.raises(ValueError, match=match):
            od.frequencies_hz(bad)
    with pytest.raises(TypeError, match="speeds must be an array"):
        od.frequencies_hz("fast")


def test_rotor_for_any_overhang_on_pins_and_refusals():
    pinned = examples.overhung_rotor(None, overhang=0.2, rigid_bearings=True)
    assert [type(s).__name__ for s in pinned.supports] == ["Joint", "Joint"]
    assert [s.node for s in pinned.supports] == [pinned.node_at(0.05), pinned.node_at(0.35)]
    soft = rl.modal(examples.overhung_rotor(None, 1e7, 0.0, overhang=0.2), 0.0, 2)
    rigid = rl.modal(pinned, 0.0, 2)
    assert soft.frequencies_hz[0] < rigid.frequencies_hz[0]  # bearings yield
    with pytest.raises(ValueError, match="overhang=-0.1 m"):
        examples.overhung_rotor(None, overhang=-0.1)
    with pytest.raises(TypeError, match="rigid_bearings must be True or False"):
        examples.overhung_rotor(None, overhang=0.1, rigid_bearings=1)


def test_critical_speeds_of_other_orders_are_the_crossings_campbell_finds():
    rotor = examples.overhung_rotor(None, bearing_damping=0.0)
    speeds = np.linspace(0.0, rl.rpm(20000), 41)
    cb = rl.campbell(rotor, speeds, 6, orders=(1.0, 2.0))
    assert cb.critical_speeds_of((1.0, 2.0)) == list(cb.critical_speeds)
    assert cb.critical_speeds_of(2.0) == cb.criticals(2.0)
    third = cb.critical_speeds_of((1.0, 3.0))
    direct = rl.campbell(rotor, speeds, 6, orders=(3.0,)).critical_speeds
    assert third == cb.criticals(1.0) + list(direct) and direct
    # at each crossing the branch (linear between the speeds) meets the order line
    for c in third:
        assert c.frequency_hz == pytest.approx(c.order * c.speed / (2 * math.pi), rel=1e-12)
        f = np.interp(c.speed, cb.speeds, cb.frequencies_hz[:, c.branch])
        assert f == pytest.approx(c.frequency_hz, rel=1e-9)
    for bad in (0.0, -1.0, math.nan):
        with pytest.raises(ValueError, match="order="):
            cb.critical_speeds_of((1.0, bad))


def test_any_overhang_gets_nodes_at_bearings_and_disc():
    for overhang in (0.025, 0.1, 0.137, 0.4):
        r = examples.overhung_rotor(None, bearing_damping=0.0, overhang=overhang)
        assert r.node_at(0.05) >= 0 and r.node_at(0.35) >= 0
        assert r.discs[0].node == r.n_nodes - 1
        assert r.length == pytest.approx(0.35 + overhang)


def test_single_threaded_blas_restores_and_changes_nothing_numerically():
    rotor = examples.overhung_rotor(None, bearing_damping=0.0)
    speeds = np.linspace(0.0, 2000.0, 11)
    a = rl.campbell(rotor, speeds, 4).frequencies_hz
    with single_threaded_blas():
        b = rl.campbell(rotor, speeds, 4).frequencies_hz
    np.testing.assert_allclose(a, b, rtol=1e-12)


# --- builders -------------------------------------------------------------------------------

def _results():
    rotor = examples.overhung_rotor()
    cb = rl.campbell(rotor, np.linspace(0.0, rl.rpm(20000), 41), 6, orders=(1.0, 2.0))
    m = rl.modal(rotor, rl.rpm(8000), 6)
    return rotor, cb, m


def _layout_text(fig):
    return json.dumps(fig.to_plotly_json()["layout"], default=str)


def test_campbell_figure_in_place_fixed_trace_count_and_no_latex():
    rotor, cb, m = _results()
    fig = campbell_figure(cb)
    assert isinstance(fig, go.Figure) and len(fig.data) == 8
    assert "$" not in _layout_text(fig)
    names = [t.name for t in fig.data]
    assert names[:5] == ["forward whirl", "backward whirl", "mixed / planar whirl",
                         "excitation orders", "critical speeds"]
    # critical-speed markers = the result's crossings
    assert len(fig.data[4].x) == len(cb.critical_speeds)
    widget = go.FigureWidget(fig)
    # other orders (one the result lacks), a reference and a selected point: same 8 traces
    od = examples.overhung_disc(length=0.15)
    ref_fw = np.array([od.frequencies(s)[0] for s in cb.speeds]) / (2 * math.pi)
    ref_bw = np.array([od.frequencies(s)[1] for s in cb.speeds]) / (2 * math.pi)
    same = campbell_figure(cb, orders=(1.0, 3.0), fig=widget,
                           reference=dict(name="closed form", forward_hz=ref_fw,
                                          backward_hz=ref_bw),
                           selected=(m.speed, m.frequencies_hz[0], "mode 1"))
    assert same is widget and len(widget.data) == 8
    assert [a.text for a in widget.layout.annotations] == ["1×", "3×"]
    # criticals of 3× are found from the branches as campbell() would
    third = rl.campbell(rotor, cb.speeds, 6, orders=(3.0,)).critical_speeds
    assert len(widget.data[4].x) == len(cb.criticals(1.0)) + len(third)
    assert widget.data[5].name == "closed form, forward" and len(widget.data[5].x) > 0
    assert widget.data[7].x[0] == pytest.approx(8000.0)
    # reference curves are hidden above the highest branch
    top = 1.05 * np.nanmax(cb.frequencies_hz)
    assert np.nanmax(np.array(widget.data[5].y, dtype=float)) <= top
    with pytest.raises(ValueError, match="orders contains"):
        campbell_figure(cb, orders=(0.0,))


def test_campbell_branch_changing_whirl_is_drawn_without_gaps():
    from rotorlab.plotting.rotor import _branch_class_runs

    f = np.arange(6.0)
    w = np.array(["forward"] * 3 + ["backward"] * 3, dtype=object)
    fw = _branch_class_runs(f, w, ("forward",))
    bw = _branch_class_runs(f, w, ("backward",))
    # together the two traces cover every segment once: forward 0-2, backward 2-5
    np.testing.assert_array_equal(np.isnan(fw), [False, False, False, True, True, True])
    np.testing.assert_array_equal(np.isnan(bw), [True, True, False, False, False, False])


@pytest.mark.parametrize("builder, n_traces", [(mode_shape_figure, 7),
                                               (mode_shape_2d_figure, 4)])
def test_mode_shape_figures_in_place(builder, n_traces):
    rotor, cb, m = _results()
    fig = builder(m, 0)
    assert len(fig.data) == n_traces
    assert "$" not in _layout_text(fig)
    widget = go.FigureWidget(fig)
    other = rl.modal(examples.overhung_rotor(n_elements=10), rl.rpm(12000), 6)
    same = builder(other, 1, fig=widget)  # another mesh, another mode: same trace count
    assert same is widget and len(widget.data) == n_traces
    assert "mode 2 at 12000 rpm" in widget.layout.title.text
    with pytest.raises(ValueError, match="mode=6"):
        builder(m, 6)


def test_mode_shape_3d_orbit_sense_is_forward_for_forward_mode():
    _, _, m = _results()
    i = m.whirl.index("forward")
    fig = mode_shape_figure(m, i)
    disc = m.rotor.discs[0].node
    # shaft at t = 0 (trace 3) and T/8 later (trace 4): the disc turns about +z
    x0, y0 = fig.data[3].y[disc], fig.data[3].z[disc]
    x1, y1 = fig.data[4].y[disc], fig.data[4].z[disc]
    assert x0 * y1 - y0 * x1 > 0
    fig2 = mode_shape_2d_figure(m, i)
    assert np.max(fig2.data[0].y) > 10 * np.max(fig2.data[1].y)  # forward part dominates
