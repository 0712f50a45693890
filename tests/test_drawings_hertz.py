"""The Hertz drawings of notebook 01 are drawn to scale from the model they are given.

* ``ball_groove_drawing``: the ball is a circle of radius D/2 on the pitch circle, each groove
  edge is an arc of radius r about its groove centre on the contact line at α, the labels are
  the model's numbers, and bad input is refused naming the argument.
* ``contact_ellipse_drawing``: the ellipse's semi-axes are the contact's a and b (µm), both
  pressure profiles are p₀ √(1 − …) of the contact, and a contact without one positive load is
  refused.

Tolerances: the drawings hold the model's numbers converted to mm or µm and rounded only by
float arithmetic, so lengths agree to 1e-9 relative (1e-12 would do; 1e-9 leaves room for the
sums of a polyline's points); the groove arcs are checked to 1e-9 mm in radius.
"""

import json
import math
from dataclasses import replace

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab.plotting import ball_groove_drawing, contact_ellipse_drawing

RTOL = 1e-9


def trace(fig, name):
    (found,) = [t for t in fig.data if t.name == name]
    return np.asarray(found.x, float), np.asarray(found.y, float)


def texts(fig):
    return [a.text for a in fig.layout.annotations]


def assert_to_scale(fig):
    assert fig.layout.yaxis.scaleanchor == "x" and fig.layout.yaxis.scaleratio == 1
    assert "$" not in json.dumps(fig.to_plotly_json()["layout"], default=str), "no LaTeX"


# ------------------------------------------------------------------ the ball in its grooves
@pytest.mark.parametrize("bearing", [
    rl.bearing("6206"),
    # an angular-contact geometry without boundary dimensions or name, unequal grooves
    rl.BallBearing(n_balls=12, ball_diameter=0.01, pitch_diameter=0.06,
                   inner_groove_radius=0.0052, outer_groove_radius=0.0056, contact_angle=0.7),
], ids=["6206", "angular"])
def test_ball_and_grooves_are_the_bearings(bearing):
    fig = ball_groove_drawing(bearing)
    assert isinstance(fig, go.Figure)
    assert_to_scale(fig)
    D, dm = bearing.ball_diameter * 1e3, bearing.pitch_diameter * 1e3
    x, y = trace(fig, "ball")
    np.testing.assert_allclose(np.hypot(x, y - dm / 2), D / 2, rtol=RTOL)
    # the groove centres lie on the contact line at α through the ball centre
    alpha = bearing.contact_angle
    n = np.array([math.sin(alpha), math.cos(alpha)])
    centre = np.array([0.0, dm / 2])
    for race, r in (("inner", bearing.inner_groove_radius), ("outer", bearing.outer_groove_radius)):
        r *= 1e3
        o = centre + (r - D / 2) * n if race == "inner" else centre - (r - D / 2) * n
        x, y = trace(fig, f"{race} ring")
        on_arc = np.abs(np.hypot(x - o[0], y - o[1]) - r) < 1e-9
        assert on_arc.sum() >= 60, f"the {race} groove is an arc of radius r about O"
        # the ball touches the groove on the contact line: the farthest point of the ball
        # from O is at distance r
        assert math.isclose(np.linalg.norm(o - centre) + D / 2, r, rel_tol=RTOL)
    x, y = trace(fig, "contact line")
    assert math.isclose(math.atan2(x[-1] - x[0], y[-1] - y[0]), alpha, abs_tol=1e-12)


def test_the_labels_are_the_models_numbers():
    b = rl.bearing("6206")
    labels = " ".join(texts(ball_groove_drawing(b)))
    for text in (f"<i>D</i> = {b.ball_diameter * 1e3:.2f} mm",
                 f"<i>r</i><sub>i</sub> = {b.inner_groove_radius * 1e3:.2f} mm",
                 f"<i>r</i><sub>o</sub> = {b.outer_groove_radius * 1e3:.2f} mm",
                 f"<i>d</i><sub>m</sub> = {b.pitch_diameter * 1e3:.2f} mm",
                 f"{b.contact_angle:.3f} rad",
                 f"{b.inner_conformity:.3f} (inner)", f"{b.inner_osculation:.3f}"):
        assert text in labels, text
    assert "D = 9.96 mm" in labels.replace("<i>", "").replace("</i>", "")  # catalogue's 6206
    wider = ball_groove_drawing(replace(b, inner_groove_radius=0.54 * b.ball_diameter))
    assert f"{0.54 * b.ball_diameter * 1e3:.2f} mm" in " ".join(texts(wider))


def test_ball_groove_drawing_refuses_bad_input():
    with pytest.raises(TypeError, match="bearing must be a BallBearing"):
        ball_groove_drawing("6206")
    with pytest.raises(ValueError, match=r"height=10 px"):
        ball_groove_drawing(rl.bearing("6206"), height=10)
    with pytest.raises(TypeError, match="height"):
        ball_groove_drawing(rl.bearing("6206"), height=400.0)


# ------------------------------------------------------------------ the contact ellipse
@pytest.fixture(params=[("inner", 200.0), ("outer", 2000.0)], ids=["inner-200N", "outer-2kN"])
def loaded(request):
    race, load = request.param
    return rl.hertz_contact(rl.bearing("6206"), race).under_load(load)


def test_the_ellipse_has_the_contacts_semi_axes(loaded):
    fig = contact_ellipse_drawing(loaded)
    assert_to_scale(fig)
    a, b = loaded.semi_major * 1e6, loaded.semi_minor * 1e6
    x, y = trace(fig, "contact ellipse")
    assert math.isclose(x.max(), a, rel_tol=RTOL) and math.isclose(-x.min(), a, rel_tol=RTOL)
    assert math.isclose(y.max(), b, rel_tol=1e-3)  # the polygon's vertex nearest the minor axis
    np.testing.assert_allclose((x / a) ** 2 + (y / b) ** 2, 1.0, rtol=RTOL)
    labels = texts(fig)
    assert f"<i>a</i> = {a:.3g} µm" in labels and f"<i>b</i> = {b:.3g} µm" in labels
    assert any(f"{loaded.max_pressure * 1e-6:.4g} MPa" in t for t in labels)


def test_the_pressure_profiles_are_hertzs(loaded):
    fig = contact_ellipse_drawing(loaded)
    a, b = loaded.semi_major * 1e6, loaded.semi_minor * 1e6
    scale = 0.45 * a  # the drawn height of p0
    y, height = trace(fig, "pressure along y")
    base = height[0]  # the profile starts on its base line, at y = -a
    assert math.isclose(y.min(), -a, rel_tol=RTOL) and math.isclose(y.max(), a, rel_tol=RTOL)
    np.testing.assert_allclose(height - base, scale * np.sqrt(np.clip(1 - (y / a) ** 2, 0, None)),
                               rtol=RTOL, atol=1e-9 * a)
    assert math.isclose((height - base).max(), scale, rel_tol=RTOL)
    width, x = trace(fig, "pressure along x")
    side = width[0]
    assert math.isclose(x.max(), b, rel_tol=RTOL)
    np.testing.assert_allclose(width - side, scale * np.sqrt(np.clip(1 - (x / b) ** 2, 0, None)),
                               rtol=RTOL, atol=1e-9 * a)


def test_contact_ellipse_drawing_refuses_a_contact_without_one_positive_load():
    contact = rl.hertz_contact(rl.bearing("6206"), "inner")
    with pytest.raises(TypeError, match="contact must be a ContactUnderLoad"):
        contact_ellipse_drawing(contact)
    with pytest.raises(ValueError, match="contact: its load is 0 N"):
        contact_ellipse_drawing(contact.under_load(0.0))
    with pytest.raises(ValueError, match="contact: it is under the loads"):
        contact_ellipse_drawing(contact.under_load([100.0, 200.0]))
    with pytest.raises(ValueError, match="height=5000 px"):
        contact_ellipse_drawing(contact.under_load(100.0), height=5000)
