"""The gyroscopic drawings of rotorlab.plotting.rotor (notebook 05): drawn to scale from the
model they are given, the whirl senses right, the momentum vectors of thesis Fig. 3.10 in
proportion, bad input refused with the argument named."""

import dataclasses
import json
import math

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab import examples
from rotorlab.plotting import gyroscopic_moment_drawing, overhung_whirl_drawing

STEEL = examples.BENCH_STEEL
D, W = 0.25, 0.02        # the example disc, m


def cantilever(length=0.3):
    """The notebook's disc on a (nearly) massless clamped cantilever, one element."""
    light = rl.Material(STEEL.youngs_modulus, STEEL.poisson_ratio, 1e-3)
    disc = rl.Disc.from_geometry(1, D, W, 0.0, STEEL)
    return rl.Rotor([rl.ShaftSection(length, 0.03, material=light)], [disc],
                    [rl.Joint("cylindrical", 0)], shear=False, rotary_inertia=False)


@pytest.fixture(scope="module")
def whirl():
    m = rl.modal(cantilever(), rl.rpm(10000))
    return m, overhung_whirl_drawing(m)


@pytest.fixture(scope="module")
def moment():
    disc = rl.Disc.from_geometry(0, D, W, 0.0, STEEL)
    speed, rate, dt = rl.rpm(3000), 2.0, 0.1
    return disc, speed, rate, dt, gyroscopic_moment_drawing(disc, speed, rate, dt=dt)


def trace(fig, name):
    (t,) = [t for t in fig.data if t.name == name]
    return np.array(t.x, float), np.array(t.y, float)


def arrow(fig, name):
    (a,) = [a for a in fig.layout.annotations if a.name == name]
    return np.array([a.ax, a.ay]), np.array([a.x, a.y])


def cross(a, b):
    """The z component of a × b for vectors in the drawing's plane (> 0: counter-clockwise)."""
    return a[0] * b[1] - a[1] * b[0]


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


# ------------------------------------------------------------------ overhung_whirl_drawing
def test_whirl_drawing_is_a_figure_without_latex(whirl):
    _, fig = whirl
    assert isinstance(fig, go.Figure)
    assert fig.layout.yaxis.scaleanchor == "x", "equal scales: the drawing is to scale"
    assert "$" not in json.dumps(fig.to_plotly_json()["layout"], default=str)


def test_whirl_drawing_draws_the_disc_to_scale_tilted_by_the_shaft_slope(whirl):
    m, fig = whirl
    for mode in (m.whirl.index("forward"), m.whirl.index("backward")):
        x, y = trace(fig, f"disc (mode {mode + 1})")
        corners = np.column_stack([x, y])[:4]
        sides = np.hypot(*np.diff(np.vstack([corners, corners[:1]]), axis=0).T)
        # the polygon's sides: the disc's width and diameter in mm (its solid cylinder)
        assert sides[0::2] == pytest.approx([1e3 * W] * 2, rel=1e-9)
        assert sides[1::2] == pytest.approx([1e3 * D] * 2, rel=1e-9)
        # its tilt is the drawn slope of the deflected axis at the disc (the last node)
        zl, yl = trace(fig, f"deflected axis (mode {mode + 1})")
        slope = (yl[-1] - yl[-2]) / (zl[-1] - zl[-2])
        tilt = math.atan2(corners[1, 1] - corners[0, 1], corners[1, 0] - corners[0, 0])
        assert tilt == pytest.approx(math.atan(slope), abs=0.02)
        assert abs(tilt) > 0.05, "the overhung disc visibly tilts"


def test_whirl_drawing_deflection_is_exaggerated_as_it_says(whirl):
    _, fig = whirl
    for name in ("deflected axis (mode 1)", "deflected axis (mode 2)"):
        _, y = trace(fig, name)
        row = y[0]                            # the clamped end: zero deflection
        assert np.max(np.abs(y - row)) == pytest.approx(0.15 * 300.0, rel=1e-9)
    assert any("45 mm, 15 % of the shaft length" in t for t in texts(fig))


def test_whirl_drawing_senses_forward_and_backward(whirl):
    m, fig = whirl
    for mode, expected in ((m.whirl.index("forward"), +1), (m.whirl.index("backward"), -1)):
        # the end view looks at the free end (z towards the reader): a +z spin turns
        # counter-clockwise; forward whirl goes round the same way, backward the other
        x, y = trace(fig, f"orbit (mode {mode + 1})")
        area = 0.5 * np.sum(x[:-1] * y[1:] - x[1:] * y[:-1])     # > 0: counter-clockwise
        assert np.sign(area) == expected
        tail, head = arrow(fig, f"whirl (mode {mode + 1})")
        centre = np.array([x.mean(), y.mean()])
        turn = cross(tail - centre, head - centre)
        assert np.sign(turn) == expected
        spin_tail, spin_head = arrow(fig, f"end-view spin (mode {mode + 1})")
        assert cross(spin_tail - head, spin_head - head) > 0   # the spin: always +z
        label = "the same sense" if expected > 0 else "opposite senses"
        assert any(label in t and f"mode {mode + 1}:" in t for t in texts(fig))


def test_whirl_drawing_dimensions_are_the_models(whirl):
    _, fig = whirl
    assert "300 mm" in texts(fig) and "Ø250 mm" in texts(fig)
    rotor = examples.overhung_rotor()
    fig = overhung_whirl_drawing(rl.modal(rotor, rl.rpm(5000), 4))
    assert "150 mm" in texts(fig), "the overhang: second bearing to the disc"
    # one symbol per support and row: the two bearings as springs, at their nodes
    names = [t.name for t in fig.data if " at node " in (t.name or "")]
    assert sorted(names) == sorted([f"bearing at node {s.node}" for s in rotor.supports] * 2)
    (clamp,) = [t.name for t in whirl[1].data if " at node " in (t.name or "")][:1]
    assert clamp == "clamp at node 0"
    pinned = rotor.with_supports([rl.Joint("spherical", s.node) for s in rotor.supports])
    fig = overhung_whirl_drawing(rl.modal(pinned, rl.rpm(5000), 4), [0])
    assert sorted(t.name for t in fig.data if " at node " in (t.name or "")) == [
        "pin at node 14", "pin at node 2"]


def test_whirl_drawing_refuses_bad_input(whirl):
    m, _ = whirl
    with pytest.raises(ValueError, match="deflection"):
        overhung_whirl_drawing(m, deflection=0.5)
    with pytest.raises(ValueError, match="mode=7"):
        overhung_whirl_drawing(m, [0, 7])
    with pytest.raises(TypeError, match="mode must be an integer"):
        overhung_whirl_drawing(m, [0.5])
    with pytest.raises(TypeError, match="modal_result"):
        overhung_whirl_drawing(m.rotor)
    bare = rl.Rotor([rl.ShaftSection(0.3, 0.03)], [], [rl.Joint("cylindrical", 0)])
    with pytest.raises(ValueError, match="no disc"):
        overhung_whirl_drawing(rl.modal(bare, 0.0, 2), [0])
    # without gyroscopic moments the pairs are planar: no forward or backward mode to pick
    flat = rl.modal(dataclasses.replace(cantilever(), gyroscopic=False), 0.0, 2)
    with pytest.raises(ValueError, match="modes=None"):
        overhung_whirl_drawing(flat)


# ------------------------------------------------------------------ gyroscopic_moment_drawing
def test_moment_drawing_vectors_are_in_proportion(moment):
    disc, speed, rate, dt, fig = moment
    o0, h0 = arrow(fig, "H(t)")
    o1, h1 = arrow(fig, "H(t+δt)")
    d0, d1 = arrow(fig, "ΔH")
    assert np.allclose(o0, 0) and np.allclose(o1, 0)
    length = np.hypot(*h0)
    assert np.hypot(*h1) == pytest.approx(length, rel=1e-12)
    # the momentum turns by θ̇δt about y, towards +x (right-hand rule) for θ̇ > 0
    assert math.atan2(h1[1], h1[0]) == pytest.approx(rate * dt, rel=1e-12)
    assert np.allclose(d0, h0) and np.allclose(d1, h1)
    assert np.hypot(*(d1 - d0)) / length == pytest.approx(2 * math.sin(rate * dt / 2), rel=1e-12)
    # M_g along +x, drawn as M_g·δt = Ip Ω θ̇ δt to the momentum scale
    m0, m1 = arrow(fig, "M_g")
    assert m1[0] == pytest.approx(m0[0]) and m1[1] - m0[1] == pytest.approx(length * rate * dt)


def test_moment_drawing_labels_are_the_models_numbers(moment):
    disc, speed, rate, dt, fig = moment
    text = " ".join(texts(fig))
    h = disc.polar_inertia * speed
    assert f"= {h:.3g} N·m·s" in text
    assert f"= {h * rate * dt:.3g} N·m·s" in text
    assert f"= {h * rate:.3g} N·m" in text
    x, y = trace(fig, "disc at t")
    assert np.ptp(x) == pytest.approx(1e3 * W) and np.ptp(y) == pytest.approx(1e3 * D)


def test_moment_drawing_backward_precession_turns_the_other_way():
    disc = rl.Disc.from_geometry(0, D, W, 0.0, STEEL)
    fig = gyroscopic_moment_drawing(disc, rl.rpm(3000), -2.0)
    _, h1 = arrow(fig, "H(t+δt)")
    m0, m1 = arrow(fig, "M_g")
    assert h1[1] < 0 and m1[1] < m0[1]
    assert math.atan2(h1[1], h1[0]) == pytest.approx(-0.3, rel=1e-12), "default δt: 0.3 rad"


def test_moment_drawing_refuses_bad_input():
    disc = rl.Disc.from_geometry(0, D, W, 0.0, STEEL)
    with pytest.raises(ValueError, match="dt="):
        gyroscopic_moment_drawing(disc, 300.0, 2.0, dt=1.0)
    with pytest.raises(ValueError, match="precession_rate"):
        gyroscopic_moment_drawing(disc, 300.0, 0.0)
    with pytest.raises(ValueError, match="speed"):
        gyroscopic_moment_drawing(disc, 0.0, 2.0)
    with pytest.raises(TypeError, match="disc"):
        gyroscopic_moment_drawing("disc", 300.0, 2.0)
    with pytest.raises(ValueError, match="polar_inertia"):
        gyroscopic_moment_drawing(rl.Disc(0, 1.0, 0.0, 0.01), 300.0, 2.0)
    with pytest.raises(ValueError, match="diametral_inertia"):
        gyroscopic_moment_drawing(rl.Disc(0, 1.0, 0.02, 0.001), 300.0, 2.0)
