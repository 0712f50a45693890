"""The Jeffcott drawings (rotorlab.plotting.jeffcott): the rotor with C, G, e and the phase,
and the rotor on its supports. What they draw must be the model's numbers: the end view's
O, C, G and orbit where the response puts them, the labels the model's values.

Tolerances: the drawing's coordinates are the model's numbers times one scale factor, in
floating point, so geometric checks hold to 1e-9 relative; labels are compared as the text
the model's values format to (three significant digits).
"""

import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import examples
from rotorlab.plotting.jeffcott import jeffcott_drawing, jeffcott_supports_drawing

ISO = examples.jeffcott()  # 10 kg, k_s = 4 MN/m, 2 % damping, e = 0.1 mm, rigid supports
ANISO = examples.jeffcott(support_stiffness_x=1e7, support_stiffness_y=1e8)
WN = ISO.critical_speeds[0]


def trace(fig, name):
    (found,) = [t for t in fig.data if t.name == name]
    return np.asarray(found.x, float), np.asarray(found.y, float)


def point(fig, name):
    x, y = trace(fig, name)
    return complex(x[0], y[0])


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


def end_view(fig, rotor):
    """O, C, G (complex, drawing units) and the scale (drawing units per metre)."""
    ox, oy = trace(fig, "O→C")
    o, c = complex(ox[0], oy[0]), complex(ox[1], oy[1])
    gx, gy = trace(fig, "e (C→G)")
    g = complex(gx[1], gy[1])
    return o, c, g, abs(g - c) / rotor.eccentricity


# ------------------------------------------------------------------ jeffcott_drawing
@pytest.mark.parametrize("ratio", [0.5, 1.0, 2.0, 3.0])
def test_the_end_view_puts_c_and_g_where_the_response_does(ratio):
    angle = 0.7
    fig = jeffcott_drawing(ISO, ratio * WN, angle=angle)
    o, c, g, scale = end_view(fig, ISO)
    X, _ = ISO.response(ratio * WN)
    assert math.isclose(abs(c - o) / scale, abs(X), rel_tol=1e-9)  # the whirl radius |X|
    assert math.isclose(np.angle(g - c), angle, abs_tol=1e-9)  # e along the unbalance
    # O→C lags the unbalance by the model's phase
    lag = (angle - np.angle(c - o)) % (2 * math.pi)
    assert math.isclose(lag, ISO.phase(ratio * WN), abs_tol=1e-9)
    assert f"φ = {math.degrees(ISO.phase(ratio * WN)):.0f}°" in texts(fig)
    assert f"|OC| = {abs(X) * 1e6:.3g} µm" in texts(fig) or (
        f"|OC| = {abs(X) * 1e3:.3g} mm" in texts(fig))
    assert "<i>e</i> = CG = 100 µm" in texts(fig)


def test_the_phase_at_the_critical_speed_is_a_right_angle():
    # analytic: at Ω = ω_n the response lags the unbalance by exactly 90° for any damping
    o, c, g, _ = end_view(jeffcott_drawing(ISO, WN, angle=0.0), ISO)
    assert math.isclose(abs(np.angle((g - c) / (c - o))), math.pi / 2, abs_tol=1e-9)


def test_far_above_the_critical_speed_g_tends_to_the_bearing_line():
    # undamped, r = 10: X = -e r²/(r² - 1), so G lies on OC between O and C, e/(r² - 1) from O
    undamped = examples.jeffcott(damping_ratio=0.0)
    o, c, g, scale = end_view(jeffcott_drawing(undamped, 10 * WN, angle=1.0), undamped)
    assert math.isclose(abs(g - o) / scale, undamped.eccentricity / 99, rel_tol=1e-9)
    assert math.isclose(abs(g - o) + abs(g - c), abs(c - o), rel_tol=1e-12)


def test_the_orbit_is_the_models_orbit_to_the_same_scale():
    for rotor, speed in ((ISO, 0.8 * WN), (ANISO, rl.rpm(5500))):
        fig = jeffcott_drawing(rotor, speed)
        o, _, _, scale = end_view(fig, rotor)
        x, y = trace(fig, "orbit")
        mx, my = rotor.orbit(speed, x.size)
        np.testing.assert_allclose(x - o.real, mx * scale, rtol=0, atol=1e-9 * abs(x).max())
        np.testing.assert_allclose(y - o.imag, my * scale, rtol=0, atol=1e-9 * abs(x).max())
    # isotropic: a circle of radius |X|
    fig = jeffcott_drawing(ISO, 0.8 * WN)
    o, _, _, scale = end_view(fig, ISO)
    x, y = trace(fig, "orbit")
    np.testing.assert_allclose(np.hypot(x - o.real, y - o.imag) / scale,
                               ISO.amplitude(0.8 * WN)[0], rtol=1e-9)


def test_the_whirl_direction_is_named():
    assert "backward whirl" in jeffcott_drawing(ANISO, rl.rpm(5500)).layout.title.text
    assert "forward whirl" in jeffcott_drawing(ANISO, rl.rpm(3000)).layout.title.text


def test_the_side_view_shows_the_heavy_side_out_below_and_in_above():
    # below the critical speed G is on the outside of the bend, above it on the inside
    for ratio, outside in ((0.5, True), (3.0, False)):
        fig = jeffcott_drawing(ISO, ratio * WN)
        c, g = point(fig, "C (side)"), point(fig, "G (side)")
        assert (g.imag > c.imag) is outside
    labels = texts(jeffcott_drawing(ISO, WN))
    assert "<i>m</i> = 10 kg" in labels and "<i>k</i><sub>s</sub> = 4 MN/m" in labels
    assert f"<i>c</i> = {ISO.damping:.3g} N·s/m (at the disc)" in labels


@pytest.mark.parametrize("kwargs, error, name", [
    (dict(speed=-1.0), ValueError, "speed"),
    (dict(speed=2e7), ValueError, "speed"),
    (dict(speed=WN, angle=math.nan), ValueError, "angle"),
    (dict(speed=WN, height=1000), ValueError, "height"),
    (dict(speed=WN, height=300.0), TypeError, "height"),
])
def test_jeffcott_drawing_rejects_bad_input(kwargs, error, name):
    with pytest.raises(error, match=name):
        jeffcott_drawing(ISO, **kwargs)


def test_jeffcott_drawing_rejects_a_rotor_without_unbalance_and_other_models():
    with pytest.raises(ValueError, match="eccentricity"):
        jeffcott_drawing(examples.jeffcott(eccentricity=0.0), WN)
    with pytest.raises(TypeError, match="rotor"):
        jeffcott_drawing("a rotor", WN)


# ------------------------------------------------------------------ jeffcott_supports_drawing
def names(fig, prefix):
    return sorted(t.name for t in fig.data if (t.name or "").startswith(prefix))


def springs(fig):
    return names(fig, "spring")


def test_the_supports_drawing_carries_the_models_values():
    labels = texts(jeffcott_supports_drawing(ANISO))
    assert "<i>k</i><sub>x</sub> = 10 MN/m" in labels
    assert "<i>k</i><sub>y</sub> = 100 MN/m" in labels
    assert "<i>k</i><sub>y</sub>/2 = 50 MN/m" in labels  # each of the two bearings
    assert f"<i>c</i> = {ANISO.damping:.3g} N·s/m" in labels
    wx, wy = ANISO.critical_speeds
    assert (f"x: <i>k</i> = {ANISO.stiffness_x / 1e6:.3g} MN/m, ω<sub>c</sub> = "
            f"{rl.to_rpm(wx):.0f} rpm") in labels
    assert (f"y: <i>k</i> = {ANISO.stiffness_y / 1e6:.3g} MN/m, ω<sub>c</sub> = "
            f"{rl.to_rpm(wy):.0f} rpm") in labels


def test_the_supports_drawing_draws_a_spring_per_flexible_support_and_the_dampers():
    fig = jeffcott_supports_drawing(ANISO)
    assert springs(fig) == ["spring k_s (x)", "spring k_s (y)", "spring k_x (supports)",
                            "spring k_y (supports)", "spring k_y/2 A", "spring k_y/2 B"]
    assert set(names(fig, "damper")) == {"damper c (side)", "damper c (x)", "damper c (y)"}
    assert len(names(fig, "damper")) == 3 * 6  # a dashpot is six strokes
    assert fig.layout.title.text == "Jeffcott rotor on flexible supports"
    # rigid supports: only the shaft's springs, the bearings on pedestals; no damping, no damper
    rigid = jeffcott_supports_drawing(examples.jeffcott(damping_ratio=0.0))
    assert springs(rigid) == ["spring k_s (x)", "spring k_s (y)"]
    assert names(rigid, "rigid") == ["rigid pedestal A", "rigid pedestal B",
                                     "rigid support (x)", "rigid support (y)"]
    assert not names(rigid, "damper")
    assert "<i>k</i><sub>x</sub> = ∞ (rigid)" in texts(rigid)


def test_the_supports_drawing_rejects_bad_input():
    with pytest.raises(ValueError, match="height"):
        jeffcott_supports_drawing(ANISO, height=100)
    with pytest.raises(TypeError, match="rotor"):
        jeffcott_supports_drawing(rl.OverhungDisc(0.3, 1e4, 5.0, 0.02, 0.01))


def test_the_drawings_are_registered_builders():
    assert rl.plotting.jeffcott_drawing is jeffcott_drawing
    assert rl.plotting.jeffcott_supports_drawing is jeffcott_supports_drawing
    assert {"jeffcott_drawing", "jeffcott_supports_drawing"} <= set(rl.plotting.__all__)
