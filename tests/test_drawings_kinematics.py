"""The kinematics drawings (notebook 02) are drawn to scale from the model they are given.

* ``bearing_geometry_drawing``: Z balls of diameter D on the pitch circle d_m in the front
  view; in the 2:1 section the ball, the two contact points at ½(d_m ∓ D cos α) from the axis
  on the contact line at α, and grooves that touch the ball there without cutting into it;
  dimension labels that are the model's numbers and dimension lines as long as they say.
* ``rolling_velocity_drawing``: the inner contact's velocity ω_i·½(d_m − D cos α) and the
  ball centre's from the model's cage speed, as arrows in proportion; the centre's is half
  the inner contact's (rolling without slip on an outer ring at rest), and the scale arrow
  is on the same scale.

Every expected value is computed here from the bearing's fields, independently of the
drawing code. Tolerances: 1e-9 relative for the arithmetic the drawing and the test repeat;
the grooves' sampling (61 points on an arc) is checked to 1e-3·D.
"""

import math

import numpy as np
import plotly.graph_objects as go
import pytest

import rotorlab as rl
from rotorlab.plotting import bearing_geometry_drawing, rolling_velocity_drawing
from rotorlab.plotting.drawing import INK
from rotorlab.plotting.kinematics import SECTION_SCALE
from rotorlab.plotting.theme import COLORS

BEARINGS = ["6206", "6205", "6203"]


def traces(fig, name):
    return [t for t in fig.data if t.name == name]


def extent(trace):
    x = np.array([v for v in trace.x if v is not None], float)
    y = np.array([v for v in trace.y if v is not None], float)
    return x, y


def labelled(fig, start):
    """The annotation whose text starts with ``start`` and the arrow annotations before it."""
    annotations = list(fig.layout.annotations)
    i = next(k for k, a in enumerate(annotations) if (a.text or "").startswith(start))
    return annotations[i], annotations[:i]


def dimension_length(fig, start):
    """The length of the dimension line labelled ``start`` (its two arrows are just before
    its label) and the label's text."""
    label, before = labelled(fig, start)
    head, tail = before[-2], before[-1]
    assert head.showarrow and tail.showarrow
    assert (head.x, head.y) == (tail.ax, tail.ay)
    return math.hypot(head.x - head.ax, head.y - head.ay), label.text


# ------------------------------------------------------------------ the geometry drawing
@pytest.mark.parametrize("name", BEARINGS)
def test_front_view_draws_z_balls_of_diameter_d_on_the_pitch_circle(name):
    b = rl.bearing(name)
    fig = bearing_geometry_drawing(b)
    assert isinstance(fig, go.Figure)
    balls = traces(fig, "ball")
    assert len(balls) == b.n_balls
    for ball in balls:
        x, y = extent(ball)
        centre = (0.5 * (x.max() + x.min()), 0.5 * (y.max() + y.min()))
        assert 0.5 * (y.max() - y.min()) == pytest.approx(0.5e3 * b.ball_diameter, rel=1e-3)
        assert math.hypot(*centre) == pytest.approx(0.5e3 * b.pitch_diameter, rel=1e-3)
    assert fig.layout.yaxis.scaleanchor == "x" and fig.layout.yaxis.scaleratio == 1


@pytest.mark.parametrize("name", BEARINGS)
def test_dimension_labels_are_the_model_numbers_and_the_lines_as_long(name):
    b = rl.bearing(name)
    fig = bearing_geometry_drawing(b)
    dm, D = 1e3 * b.pitch_diameter, 1e3 * b.ball_diameter
    length, text = dimension_length(fig, "<i>d</i><sub>m</sub> = ")
    assert length == pytest.approx(dm, rel=1e-9) and text.endswith(f"{dm:.4g} mm")
    length, text = dimension_length(fig, "<i>D</i> = ")
    assert length == pytest.approx(D, rel=1e-9) and text.endswith(f"{D:.4g} mm")


@pytest.mark.parametrize("name, alpha", [("6206", None), ("6205", None), ("6206", 0.7)])
def test_section_contact_points_sit_at_half_dm_minus_and_plus_d_cos_alpha(name, alpha):
    b = rl.bearing(name)
    a = b.contact_angle if alpha is None else alpha
    fig = bearing_geometry_drawing(b, contact_angle=alpha)
    k, r_outside = SECTION_SCALE, 0.5e3 * b.outside_diameter
    (points,) = traces(fig, "contact points")
    radii = (np.array(points.y) + r_outside) / k  # the section's y from the bearing axis, mm
    expected = 0.5e3 * (b.pitch_diameter + np.array([-1, 1]) * b.ball_diameter * math.cos(a))
    np.testing.assert_allclose(radii, expected, rtol=1e-9)
    # on one line at α to the radial direction, through the ball centre
    (ball,) = traces(fig, "ball (section)")
    x, y = extent(ball)
    cx, cy = 0.5 * (x.max() + x.min()), 0.5 * (y.max() + y.min())
    assert 0.5 * (x.max() - x.min()) == pytest.approx(k * 0.5e3 * b.ball_diameter, rel=1e-3)
    dx, dy = np.array(points.x) - cx, np.array(points.y) - cy
    np.testing.assert_allclose(np.hypot(dx, dy), k * 0.5e3 * b.ball_diameter, rtol=1e-9)
    assert math.atan2(dx[1], dy[1]) == pytest.approx(a, abs=1e-9)
    assert dx[0] == pytest.approx(-dx[1]) and dy[0] == pytest.approx(-dy[1])
    # the labels: the two radii, α
    for sign, r in (("−", expected[0]), ("+", expected[1])):
        _, text = dimension_length(fig, f"½(<i>d</i><sub>m</sub> {sign} <i>D</i> cos")
        assert text.endswith(f"= {r:.4g} mm")
        length, _ = dimension_length(fig, f"½(<i>d</i><sub>m</sub> {sign} <i>D</i> cos")
        assert length == pytest.approx(k * r, rel=1e-9)
    assert any(a_.text == f"<i>α</i> = {a:.3g} rad" for a_ in fig.layout.annotations)


@pytest.mark.parametrize("name, alpha", [("6206", None), ("6203", None), ("6206", 0.7)])
def test_grooves_touch_the_ball_at_the_contacts_and_do_not_cut_into_it(name, alpha):
    b = rl.bearing(name)
    fig = bearing_geometry_drawing(b, contact_angle=alpha)
    k, D = SECTION_SCALE, 1e3 * b.ball_diameter
    (ball,) = traces(fig, "ball (section)")
    x, y = extent(ball)
    cx, cy = 0.5 * (x.max() + x.min()), 0.5 * (y.max() + y.min())
    for ring in ("outer ring (section)", "inner ring (section)"):
        (outline,) = traces(fig, ring)
        rx, ry = extent(outline)
        gap = np.hypot(rx - cx, ry - cy) - k * 0.5 * D
        assert gap.min() > -1e-9 * D, ring  # the ring never overlaps the ball
        assert gap.min() < 1e-3 * k * D, ring  # and touches it (a sampled arc)


def test_the_groove_radii_are_labelled():
    b = rl.bearing("6206")
    texts = [a.text for a in bearing_geometry_drawing(b).layout.annotations]
    for sub, r in (("o", b.outer_groove_radius), ("i", b.inner_groove_radius)):
        assert f"groove radius <i>r</i><sub>{sub}</sub> = {1e3 * r:.4g} mm" in texts


def test_geometry_drawing_refuses_bad_input():
    with pytest.raises(TypeError, match="bearing"):
        bearing_geometry_drawing("6206")
    for bad in (-0.1, math.pi / 2, float("nan")):
        with pytest.raises(ValueError, match="contact_angle"):
            bearing_geometry_drawing(rl.bearing("6206"), contact_angle=bad)


# ------------------------------------------------------------------ the velocity drawing
def arrows(fig, color):
    return [a for a in fig.layout.annotations if a.showarrow and a.arrowcolor == color]


@pytest.mark.parametrize("name, rpm, alpha", [("6206", 1200.0, None), ("6205", 1797.0, None),
                                              ("6206", 3000.0, 0.7)])
def test_velocity_arrows_are_to_scale_and_the_centre_moves_at_half(name, rpm, alpha):
    b = rl.bearing(name)
    a = b.contact_angle if alpha is None else alpha
    w = rl.rpm(rpm)
    fig = rolling_velocity_drawing(b, w, contact_angle=alpha)
    (inner,), (cage,), (scale,) = (arrows(fig, c) for c in (COLORS["inner"], COLORS["cage"],
                                                             INK))
    r_ci = 0.5 * (b.pitch_diameter - b.ball_diameter * math.cos(a))  # m
    v_i = w * r_ci
    # tails on the radial line through the ball centre, at the inner contact and the centre
    assert inner.ax == 0 and cage.ax == 0
    assert inner.y == inner.ay == pytest.approx(1e3 * r_ci, rel=1e-9)
    assert cage.y == cage.ay == pytest.approx(0.5e3 * b.pitch_diameter, rel=1e-9)
    # no slip on an outer ring at rest: the model's cage makes the centre's arrow half as long
    assert cage.x / inner.x == pytest.approx(0.5, rel=1e-9)
    # the scale arrow: its label's velocity on the same scale
    mm_per_m_s = inner.x / v_i
    label, _ = labelled(fig, "velocity scale: ")
    bar = float(label.text.removeprefix("velocity scale: ").removesuffix(" m/s"))
    assert (scale.x - scale.ax) / mm_per_m_s == pytest.approx(bar, rel=1e-9)
    assert 0 < bar <= v_i
    texts = [t.text for t in fig.layout.annotations]
    assert any(t.endswith(f"= {v_i:.3g} m/s") for t in texts if t)
    assert any(t.startswith(f"<i>v</i><sub>c</sub> = {0.5 * v_i:.3g} m/s") for t in texts if t)


def test_velocity_drawing_refuses_bad_input():
    b = rl.bearing("6206")
    for bad in (0.0, -10.0, float("nan"), 1e8):
        with pytest.raises(ValueError, match="speed"):
            rolling_velocity_drawing(b, bad)
    with pytest.raises(ValueError, match="contact_angle"):
        rolling_velocity_drawing(b, 100.0, contact_angle=2.0)
    with pytest.raises(TypeError, match="bearing"):
        rolling_velocity_drawing(None, 100.0)


def test_drawings_are_served_by_rotorlab_plotting():
    assert rl.plotting.bearing_geometry_drawing is bearing_geometry_drawing
    assert rl.plotting.rolling_velocity_drawing is rolling_velocity_drawing
