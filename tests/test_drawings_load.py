"""The drawings of notebook 03 (rotorlab.plotting.load): the load zone and the clearance.

Each is checked against the model it draws: as many balls as Z at the pitch radius, one arrow
per loaded ball whose length is the force scale times the ball load the solver gives, the
load-zone angle and the dimensions' labels equal to the model's numbers, the displaced race and
the compressions drawn k times the model's micrometres, and bad input refused with a message
naming the argument. Tolerances are 1e-9 relative: the drawings only scale the model's numbers
(mm from m, k times), so they agree to rounding.
"""

import math

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab.plotting import clearance_drawing, load_zone_drawing
from rotorlab.plotting.theme import COLORS

DOWN = -0.5 * math.pi
MM = 1e3
RTOL = 1e-9


def traces(fig, name):
    return [t for t in fig.data if t.name == name]


def centre_and_radius(trace):
    x, y = np.array(trace.x, dtype=float), np.array(trace.y, dtype=float)
    xc, yc = x[:-1].mean(), y[:-1].mean()  # evenly sampled closed outline
    return xc, yc, float(np.hypot(x - xc, y - yc).mean())


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


def arrows(fig, color=None):
    return [a for a in fig.layout.annotations if a.showarrow
            and (color is None or a.arrowcolor == color)]


@pytest.fixture(scope="module")
def c3():
    b = rl.bearing("6206")
    return b, rl.load_distribution(b, 1000.0, cage_angle=0.0)


# ------------------------------------------------------------------ load zone
def test_load_zone_draws_every_ball_at_the_pitch_radius(c3):
    b, ld = c3
    fig = load_zone_drawing(ld)
    assert isinstance(fig, go.Figure)
    balls = traces(fig, "ball")
    assert len(balls) == b.n_balls
    for trace, psi in zip(balls, ld.ball_angles, strict=True):
        xc, yc, r = centre_and_radius(trace)
        assert r == pytest.approx(0.5 * b.ball_diameter * MM, rel=1e-3)  # a 180-gon
        assert math.hypot(xc, yc) == pytest.approx(0.5 * b.pitch_diameter * MM, rel=RTOL)
        assert math.atan2(yc, xc) == pytest.approx(math.remainder(psi, 2 * math.pi), abs=1e-9)
    loaded = [t for t in balls if t.fillcolor == COLORS["ball"]]
    assert len(loaded) == ld.n_loaded == 3
    outside = traces(fig, "outer ring")[0]
    assert centre_and_radius(outside)[2] == pytest.approx(0.5 * b.outside_diameter * MM,
                                                          rel=RTOL)


def test_load_zone_arrows_are_the_ball_loads_on_one_scale(c3):
    b, ld = c3
    fig = load_zone_drawing(ld)
    scale = fig.layout.meta["force_scale"]
    ball_arrows = [a for a in arrows(fig) if a.arrowcolor != "#222831"]
    assert len(ball_arrows) == ld.n_loaded
    loads = ld.loads[ld.loads > 0]
    angles = ld.ball_angles[ld.loads > 0]
    for a, q, psi in zip(ball_arrows, loads, angles, strict=True):
        length = math.hypot(a.x - a.ax, a.y - a.ay)
        assert length == pytest.approx(scale * q, rel=RTOL)
        assert math.atan2(a.y - a.ay, a.x - a.ax) == pytest.approx(
            math.remainder(psi, 2 * math.pi), abs=1e-9)  # outwards along the contact line
        assert f"{q:.3g} N" in texts(fig)
    (applied,) = [a for a in arrows(fig) if a.arrowcolor == "#222831"]
    assert math.hypot(applied.x - applied.ax, applied.y - applied.ay) == pytest.approx(
        scale * 1000.0, rel=RTOL)
    assert applied.y < applied.ay and applied.x == pytest.approx(applied.ax)  # downwards
    assert "F<sub>r</sub> = 1000 N" in texts(fig)


def test_load_zone_angle_is_the_models(c3):
    _, ld = c3
    fig = load_zone_drawing(ld)
    half = math.degrees(ld.load_zone_half_angle)
    assert 0 < half < 90
    assert f"ψ<sub>l</sub> = {half:.1f}°" in texts(fig)
    assert fig.layout.meta["load_zone_half_angle"] == ld.load_zone_half_angle
    assert len(traces(fig, "load zone")) == 2  # the two dashed radii


def test_a_preloaded_bearing_has_every_ball_in_the_zone():
    ld = rl.load_distribution(rl.bearing("6206", clearance=-20e-6), 1000.0, cage_angle=DOWN)
    assert ld.n_loaded == ld.bearing.n_balls
    fig = load_zone_drawing(ld)
    assert "every ball loaded: ψ<sub>l</sub> = 180°" in texts(fig)
    assert len(arrows(fig)) == ld.bearing.n_balls + 1


def test_a_given_force_scale_is_used_and_a_bad_one_refused(c3):
    _, ld = c3
    fig = load_zone_drawing(ld, force_scale=0.01)
    assert fig.layout.meta["force_scale"] == 0.01
    (longest,) = [a for a in arrows(fig) if math.hypot(a.x - a.ax, a.y - a.ay)
                  == pytest.approx(0.01 * ld.max_ball_load, rel=RTOL)]
    assert longest
    for bad in (0.0, -1.0, math.inf):
        with pytest.raises(ValueError, match="force_scale"):
            load_zone_drawing(ld, force_scale=bad)
    with pytest.raises(TypeError, match="distribution"):
        load_zone_drawing(ld.bearing)
    with pytest.raises(ValueError, match="height"):
        load_zone_drawing(ld, height=50)


# ------------------------------------------------------------------ clearance
def test_clearance_drawing_exaggerates_by_a_round_factor(c3):
    b, ld = c3
    fig = clearance_drawing(b, ld.displacement, cage_angle=ld.cage_angle)
    k = fig.layout.meta["exaggeration"]
    mantissa = k / 10 ** math.floor(math.log10(k))
    assert any(mantissa == pytest.approx(m) for m in (1.0, 2.0, 5.0))
    size = max(ld.radial_displacement, b.clearance / 2)
    assert k * size <= 0.5 * b.ball_diameter < 2.5 * k * size  # the largest round factor
    assert f"×{k:g}" in fig.layout.title.text


def test_clearance_drawing_shows_the_models_displacement_and_compressions(c3):
    b, ld = c3
    fig = clearance_drawing(b, ld.displacement, cage_angle=ld.cage_angle)
    k = fig.layout.meta["exaggeration"]
    # the inner ring's centre: the displacement arrow's head, k·δ
    (shift,) = arrows(fig, COLORS["inner"])
    assert (shift.x, shift.y) == pytest.approx(tuple(k * ld.displacement[:2] * MM), rel=RTOL)
    # every loaded ball's overlap with the displaced race is k·δ_j of the solver
    marks = traces(fig, "compression")
    assert len(marks) == ld.n_loaded
    for mark, d in zip(marks, ld.deflections[ld.deflections > 0], strict=True):
        length = math.hypot(mark.x[1] - mark.x[0], mark.y[1] - mark.y[0])
        assert length == pytest.approx(k * d * MM, rel=RTOL)
    # the race as drawn: at each ball, r_i + k·(δ · n_j); the ball's inner surface k·P_d/2
    # beyond the centred race, so their difference is k·δ_j
    (race,) = traces(fig, "inner race")
    x, y = np.array(race.x), np.array(race.y)
    r_race, phi = np.hypot(x, y), np.arctan2(y, x)
    r_centred = 0.5 * (b.pitch_diameter - b.ball_diameter) * MM - 0.25 * k * b.clearance * MM
    for psi, d in zip(ld.ball_angles, ld.deflections, strict=True):
        i = int(np.argmin(np.abs(np.remainder(phi - psi + math.pi, 2 * math.pi) - math.pi)))
        surface = r_centred + 0.5 * k * b.clearance * MM
        assert r_race[i] - surface == pytest.approx(k * d * MM, abs=1e-9)
    # the labels are the model's numbers
    most = int(np.argmax(ld.deflections))
    assert fig.layout.meta["ball"] == most
    words = " ".join(texts(fig))
    assert f"= {ld.deflections[most] * 1e6:.3g} µm" in words
    assert f"P<sub>d</sub>/2 = {b.clearance / 2 * 1e6:.3g} µm" in words
    assert f"δ<sub>r</sub> = {ld.radial_displacement * 1e6:.3g} µm" in words


def test_clearance_drawing_draws_z_balls_against_the_outer_race(c3):
    b, ld = c3
    fig = clearance_drawing(b, ld.displacement, cage_angle=ld.cage_angle, exaggeration=50)
    balls = traces(fig, "ball")
    assert len(balls) == b.n_balls
    r_outer_race = 0.5 * (b.pitch_diameter + b.ball_diameter) * MM + 0.25 * 50 * b.clearance * MM
    for trace in balls:
        xc, yc, r = centre_and_radius(trace)
        assert math.hypot(xc, yc) + r == pytest.approx(r_outer_race, rel=1e-4)


def test_clearance_drawing_under_preload_compresses_every_ball():
    ld = rl.load_distribution(rl.bearing("6206", clearance=-20e-6), 1000.0, cage_angle=DOWN)
    fig = clearance_drawing(ld.bearing, ld.displacement, cage_angle=ld.cage_angle)
    assert len(traces(fig, "compression")) == ld.bearing.n_balls
    assert "P<sub>d</sub>/2 = -10 µm (preload)" in texts(fig)


def test_clearance_drawing_refuses_bad_input(c3):
    b, ld = c3
    with pytest.raises(ValueError, match="exaggeration"):
        clearance_drawing(b, ld.displacement, exaggeration=0.5)
    with pytest.raises(ValueError, match="exaggeration"):
        clearance_drawing(b, ld.displacement, exaggeration=1e4)  # gaps wider than a ball
    with pytest.raises(ValueError, match="ball"):
        clearance_drawing(b, ld.displacement, ball=b.n_balls)
    for bad in ([1e-6], [0.0, 1e-6, 0.0, 0.0], [0.0, math.nan], [0.0, -1e-5, 1e-6]):
        with pytest.raises(ValueError, match="displacement"):
            clearance_drawing(b, bad)
    with pytest.raises(ValueError, match="displacement"):
        clearance_drawing(b, [0.0, -1e-3])  # a millimetre: far outside Hertz theory
    with pytest.raises(ValueError, match="cage_angle"):
        clearance_drawing(b, ld.displacement, cage_angle=math.inf)
    with pytest.raises(TypeError, match="bearing"):
        clearance_drawing(ld, ld.displacement)


def test_clearance_drawing_labels_a_ball_with_a_gap():
    b = rl.bearing("6206")
    fig = clearance_drawing(b, (0.0, -30e-6), ball=0)  # ball 0 at +x, 90° from the push
    assert fig.layout.meta["compression"] == pytest.approx(-b.clearance / 2, rel=RTOL)
    assert any(t.startswith("gap −δ<sub>ψ</sub>") and "= 20 µm (ψ = 90°)" in t
               for t in texts(fig))
