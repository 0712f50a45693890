"""The defect drawings of notebook 07 (rotorlab.plotting.spectra): drawn to scale from the bearing
model, their impulse trains timed by the kinematics and weighted by the load distribution, and
their bad input refused naming the argument."""

import json
import math
import re

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab import plotting
from rotorlab.plotting.spectra import inner_race_modulation_drawing, outer_race_defect_drawing

B = rl.bearing("6206")
SPEED, LOAD = rl.rpm(1200), 500.0


def traces(fig, name):
    return [t for t in fig.data if t.name == name]


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


def number_in(fig, pattern):
    (text,) = [t for t in texts(fig) if re.search(pattern, t)]
    return float(re.search(pattern, text).group(1))


@pytest.fixture(scope="module")
def outer():
    return outer_race_defect_drawing(B, SPEED, LOAD, n_impacts=5)


@pytest.fixture(scope="module")
def inner():
    return inner_race_modulation_drawing(B, SPEED, LOAD, revolutions=3.0)


def test_the_drawings_are_registered_and_are_figures_without_latex(outer, inner):
    assert plotting.outer_race_defect_drawing is outer_race_defect_drawing
    assert plotting.inner_race_modulation_drawing is inner_race_modulation_drawing
    for fig in (outer, inner):
        assert isinstance(fig, go.Figure)
        assert "$" not in json.dumps(fig.to_plotly_json()["layout"], default=str)
        assert fig.layout.yaxis.scaleanchor == "x" and fig.layout.yaxis.scaleratio == 1


@pytest.mark.parametrize("which", ["outer", "inner"])
def test_every_ball_is_drawn_on_the_pitch_circle_to_scale(which, outer, inner):
    fig = {"outer": outer, "inner": inner}[which]
    balls = traces(fig, "ball")
    assert len(balls) == B.n_balls
    for t in balls:
        x, y = np.array(t.x[:-1]), np.array(t.y[:-1])  # the outline, not repeating its start
        centre = np.array([x.mean(), y.mean()])
        # the radius of each ball is D/2 and its centre on d_m/2, in mm (to drawing rounding)
        assert np.hypot(x - centre[0], y - centre[1]) == pytest.approx(
            500 * B.ball_diameter, rel=1e-3)
        assert np.hypot(*centre) == pytest.approx(500 * B.pitch_diameter, rel=1e-3)


def test_outer_drawing_loaded_balls_and_the_spall_come_from_the_model(outer):
    centre = -0.5 * math.pi + 0.5e-3 / (0.5 * B.outer_race_diameter)
    ld = rl.load_distribution(B, LOAD, cage_angle=centre)
    assert len(traces(outer, "ball load")) == ld.n_loaded
    assert number_in(outer, r"<sub>max</sub> = (\d+) N") == round(ld.max_ball_load)
    (spall,) = traces(outer, "spall")
    x, y = np.array(spall.x), np.array(spall.y)
    assert np.hypot(x, y) == pytest.approx(500 * B.outer_race_diameter, rel=1e-9)
    arc = np.unwrap(np.arctan2(y, x))
    # the arc's length on the raceway is the spall's width, 1 mm
    assert (arc[-1] - arc[0]) * 500 * B.outer_race_diameter == pytest.approx(1.0, rel=1e-9)


def test_outer_impacts_are_equal_and_one_bpfo_period_apart(outer):
    f = rl.bearing_frequencies(B, SPEED)
    stems = traces(outer, "impact")
    assert len(stems) == 5
    xs = np.array([t.x[0] for t in stems])
    heights = np.array([t.y[1] - t.y[0] for t in stems])
    assert np.ptp(heights) == pytest.approx(0.0, abs=1e-12)  # the spall does not move
    # the axis holds 5.5 periods: stem spacing / axis length = 1/5.5
    (axis,) = traces(outer, "time axis")
    assert np.diff(xs) == pytest.approx(np.full(4, (axis.x[1] - axis.x[0]) / 5.5), rel=1e-9)
    assert number_in(outer, r"1/BPFO = ([\d.]+) ms") == round(1e3 / f.bpfo, 2)
    assert number_in(outer, r"BPFO = ([\d.]+) Hz") == round(f.bpfo, 2)


def test_inner_impacts_sample_the_load_of_a_ball_at_the_spall(inner):
    f = rl.bearing_frequencies(B, SPEED)
    meetings = np.arange(0.0, 3.0 / f.inner_hz, 1.0 / f.bpfi)
    stems, dots = traces(inner, "impact"), traces(inner, "unloaded meeting")
    assert len(stems) + len(dots) == meetings.size
    centre0 = 0.5 * math.pi + 0.5e-3 / (0.5 * B.inner_race_diameter)
    loads = np.array([rl.load_distribution(B, LOAD, cage_angle=centre0 + 2 * math.pi
                                           * f.inner_hz * t).loads[0] for t in meetings])
    assert np.count_nonzero(loads > 0) == len(stems)
    heights = np.array([t.y[1] - t.y[0] for t in stems])
    # the stems are the loads, to one scale
    assert heights / heights.max() == pytest.approx(loads[loads > 0] / loads.max(), rel=1e-9)
    assert number_in(inner, r"1/<i>f</i><sub>r</sub> = ([\d.]+) ms") == round(1e3 / f.inner_hz, 2)
    assert number_in(inner, r"BPFI = ([\d.]+) Hz") == round(f.bpfi, 2)
    # the spall is drawn at 8 places on the inner raceway
    marks = traces(inner, "spall") + traces(inner, "spall later")
    assert len(marks) == 8
    for t in marks:
        assert np.hypot(t.x, t.y) == pytest.approx(500 * B.inner_race_diameter, rel=1e-9)


@pytest.mark.parametrize("call, error, match", [
    (lambda: outer_race_defect_drawing(B, 0.0, LOAD), ValueError, "speed=0"),
    (lambda: outer_race_defect_drawing(B, SPEED, -1.0), ValueError, "radial_load=-1"),
    (lambda: outer_race_defect_drawing(B, SPEED, LOAD, spall_width=0.05), ValueError,
     "spall_width=0.05"),
    (lambda: outer_race_defect_drawing(B, SPEED, LOAD, n_impacts=1), ValueError,
     "n_impacts=1"),
    (lambda: outer_race_defect_drawing(B, SPEED, LOAD, height=50), ValueError, "height=50"),
    (lambda: outer_race_defect_drawing("6206", SPEED, LOAD), TypeError, "BallBearing"),
    (lambda: inner_race_modulation_drawing(B, SPEED, LOAD, revolutions=10.0), ValueError,
     "revolutions=10"),
    (lambda: inner_race_modulation_drawing(B, SPEED, LOAD, positions=0), ValueError,
     "positions=0"),
    (lambda: inner_race_modulation_drawing(B, SPEED, LOAD, spall_width=0.0), ValueError,
     "spall_width=0"),
])
def test_bad_input_is_refused_naming_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()
