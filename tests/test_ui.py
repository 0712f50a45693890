"""The apps as a user drives them, without a browser: controls change the figures, invalid
states show a message and keep the last valid plot, and the app recovers."""

import numpy as np
import pytest

from rotorlab.ui import BearingKinematicsApp, HertzContactApp


def trace_xy(fig, i):
    return np.array(fig.data[i].x, dtype=float), np.array(fig.data[i].y, dtype=float)


def test_hertz_app_load_step_redraws():
    app = HertzContactApp()
    x0, y0 = trace_xy(app.figure, 0)
    table0 = app.table.value
    app.load.value = app.load.value * 2.0
    x1, y1 = trace_xy(app.figure, 0)
    # the inner contact ellipse grows by 2^(1/3) in both semi-axes
    assert np.nanmax(x1) / np.nanmax(x0) == pytest.approx(2 ** (1 / 3), rel=1e-9)
    assert app.table.value != table0
    assert app.last_error is None


def test_hertz_app_invalid_bearing_keeps_last_plot_and_recovers():
    app = HertzContactApp()
    before = trace_xy(app.figure, 0)
    app.ball_diameter.value = 45.0  # 9 balls of 45 mm cannot fit on a 46 mm pitch circle
    assert app.last_error is not None and "n_balls=9" in app.last_error
    assert "rotorlab-error" in app.status.value
    after = trace_xy(app.figure, 0)
    np.testing.assert_array_equal(before[0], after[0])
    app.ball_diameter.value = 9.0
    assert app.last_error is None
    assert app.choice.value == "custom (edited)"


def test_hertz_app_error_clears_when_a_control_returns_to_its_valid_value():
    # 26 balls do not fit; back on 9 the geometry is the bearing shown: no stale banner
    app = HertzContactApp()
    app.n_balls.value = 26
    assert app.last_error is not None and "n_balls=26" in app.last_error
    app.n_balls.value = 9
    assert app.last_error is None and "rotorlab-error" not in app.status.value
    assert app.choice.value == "6206" and app.bearing.name == "6206"


def test_hertz_app_catalogue_and_method():
    app = HertzContactApp()
    app.choice.value = "209"
    assert app.ball_diameter.value == pytest.approx(12.7)
    assert app.bearing.name == "209"
    app.method.value = "brewe-hamrock"
    assert "Brewe–Hamrock fits" in app.table.value
    assert app.last_error is None


def test_kinematics_app_speed_step_and_animation():
    app = BearingKinematicsApp()
    lines0 = trace_xy(app.lines_figure, 0)[0]
    app.inner_rpm.value = 2400.0
    lines1 = trace_xy(app.lines_figure, 0)[0]
    # BPFO scales with speed: the first harmonic stem doubles in frequency
    assert np.nanmin(lines1) == pytest.approx(2.0 * np.nanmin(lines0), rel=1e-9)
    balls0 = trace_xy(app.schematic, 5)
    app.play.value = 5
    balls1 = trace_xy(app.schematic, 5)
    assert not np.allclose(balls0[0], balls1[0], equal_nan=True)
    assert "ms per frame" in app.frame_info.value
    # each defect draws its own lines, without an error (checked after every switch: a later
    # successful update would clear an earlier error)
    shown = {"outer": lines1}
    for defect in ("inner", "ball", "cage"):
        app.defect.value = defect
        assert app.last_error is None, defect
        shown[defect] = trace_xy(app.lines_figure, 0)[0]
    f = app.freqs
    firsts = {d: np.nanmin(x) for d, x in shown.items()}
    assert firsts["outer"] == pytest.approx(f.bpfo, rel=1e-9)
    assert firsts["cage"] == pytest.approx(f.ftf, rel=1e-9)
    assert len({round(v, 6) for v in firsts.values()}) == 4
    app.choice.value = "6203"
    assert app.bearing.n_balls == 8 and app.last_error is None


def test_kinematics_app_equal_speeds_has_no_orders_but_no_error():
    app = BearingKinematicsApp()
    app.outer_rpm.value = app.inner_rpm.value
    assert app.last_error is None
    assert "–" in app.table.value


def test_quiet_suppresses_observers_nests_and_restores_after_an_error():
    from rotorlab.ui._base import App

    app = App()
    assert not app.is_quiet
    with app.quiet():
        with app.quiet():
            assert app.is_quiet
        assert app.is_quiet  # the inner block does not end the outer one
    assert not app.is_quiet
    with pytest.raises(RuntimeError), app.quiet():
        raise RuntimeError("a failing preset")
    assert not app.is_quiet
    # a catalogue entry sets eight controls and redraws once, not nine times
    hertz = HertzContactApp()
    draws = []
    original = hertz._redraw
    hertz._redraw = lambda: (draws.append(1), original())
    hertz.choice.value = "6205"
    assert len(draws) == 1


def test_run_controls_show_a_run_and_give_the_button_back():
    from rotorlab.ui._base import RunControls

    rc = RunControls("run it", maximum=4, hide_idle_bar=True, busy_prefix="Computing: ")
    assert rc.progress.layout.visibility == "hidden" and not rc.running
    rc.start("simulating")
    assert rc.running and rc.button.disabled and rc.button.description == "Running…"
    assert rc.progress.layout.visibility == "visible"
    assert "Computing: simulating" in rc.busy.value and "rotorlab-busy" in rc.busy.value
    rc.stage(2, "spectra")
    assert rc.progress.value == 2
    rc.finish("success")
    assert not rc.running and not rc.button.disabled and rc.button.description == "Run"
    assert rc.busy.value == "" and rc.progress.layout.visibility == "hidden"
    shown = RunControls("run it")  # a bar that stays: it ends full, or red on a failure
    shown.start("x")
    shown.finish("success")
    assert shown.progress.value == shown.progress.max and shown.progress.bar_style == "success"
    shown.start("y")
    shown.finish("danger")
    assert shown.progress.bar_style == "danger"
