"""The run-up lesson's drawings (notebook 08), made from the model they are given:

* the measurement set-up (:func:`measurement_setup_drawing`): its dimensions are the rig's
  lengths, it draws two accelerometers per housing (and two more in the end view), the
  bearing's balls (Z of them in the end view, of the model's diameter), and the analysed
  channel in red; a solid disc's equivalent cylinder is the disc itself;
* the angular resampling (:func:`angular_resampling_drawing`): on a linear ramp from rest
  θ = αt²/2, so the sample instants are t_j = √(2jΔθ/α), and at constant speed they are
  evenly spaced; the dimensions are those intervals.

Bad input raises, naming the argument.
"""

import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.plotting.runup import (
    angular_resampling_drawing,
    equivalent_disc,
    measurement_setup_drawing,
)
from rotorlab.rig import RIG_DIMENSIONS, thesis_rig, thesis_rig_for_simulation
from rotorlab.rotor import Disc
from rotorlab.sim import constant, runup

RED = rl.plotting.COLORS["outer"]


@pytest.fixture(scope="module")
def rig():
    return thesis_rig_for_simulation()[0]


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


def named(fig, prefix):
    return [t for t in fig.data if (t.name or "").startswith(prefix)]


# ------------------------------------------------------------------ measurement set-up
def test_the_dimensions_are_the_rigs_lengths(rig):
    labels = texts(measurement_setup_drawing(rig))
    for key in ("lead", "span", "overhang"):  # pulley → A → B → disc, m
        assert f"{RIG_DIMENSIONS[key] * 1e3:.4g}" in labels, key
    assert "mm" in labels


def test_two_accelerometers_per_housing_and_the_analysed_one_in_red(rig):
    fig = measurement_setup_drawing(rig, sensor=("B", "vertical"))
    sensors = named(fig, "accelerometer")
    # side view: A and B, vertical and horizontal; end view: B's two
    assert len(sensors) == 2 * 2 + 2
    red = {t.name for t in sensors if t.fillcolor == RED}
    assert red == {"accelerometer B vertical"}
    assert sum(t.fillcolor == RED for t in sensors) == 2  # the side view and the end view
    fig = measurement_setup_drawing(rig, sensor=("housing A", "horizontal"))
    assert [t.name for t in named(fig, "accelerometer") if t.fillcolor == RED] == [
        "accelerometer A horizontal"]  # A is not in the end view


def test_the_balls_are_the_bearings(rig):
    bearing = rig.supports[1].bearing
    balls = named(measurement_setup_drawing(rig), "ball")
    assert len(balls) == 2 * 2 + bearing.n_balls  # two per bearing in section, Z at the end
    for t in balls:
        assert np.ptp(np.asarray(t.x, float)) == pytest.approx(bearing.ball_diameter * 1e3,
                                                               rel=1e-3)


def test_a_solid_disc_is_its_own_equivalent_cylinder():
    disc = Disc.from_geometry(0, 0.25, 0.0566)
    assert equivalent_disc(disc) == pytest.approx((0.25, 0.0566), rel=1e-12)
    bored = Disc.from_geometry(0, 0.25, 0.0566, 0.030)  # Iₚ = m(D² + d²)/8
    assert equivalent_disc(bored)[0] == pytest.approx(math.hypot(0.25, 0.030), rel=1e-12)


def test_the_set_up_drawing_refuses_what_it_cannot_draw(rig):
    with pytest.raises(TypeError, match="rotor"):
        measurement_setup_drawing(None)
    with pytest.raises(ValueError, match="rotor has no BallBearingSupport"):
        measurement_setup_drawing(thesis_rig("cylindrical")[0])
    with pytest.raises(ValueError, match="rotor: .* no Housing"):
        measurement_setup_drawing(thesis_rig("ball-bearing")[0])
    with pytest.raises(ValueError, match="sensor="):
        measurement_setup_drawing(rig, sensor=("C", "vertical"))
    with pytest.raises(ValueError, match="sensor direction"):
        measurement_setup_drawing(rig, sensor=("B", "axial"))
    with pytest.raises(TypeError, match="sensor"):
        measurement_setup_drawing(rig, sensor="B")


# ------------------------------------------------------------------ angular resampling
def sample_x(fig, name="samples at constant angle"):
    (trace,) = named(fig, name)
    return np.asarray(trace.x, float)


def test_on_a_ramp_from_rest_the_samples_fall_at_root_j():
    top, duration, n, revs = rl.rpm(1200), 10.0, 8, 2
    fig = angular_resampling_drawing(runup(0.0, top, duration), samples_per_rev=n,
                                     revolutions=revs)
    x = sample_x(fig)
    j = np.arange(n * revs + 1)
    assert x.size == j.size
    # θ = αt²/2 → t_j = √(2 j Δθ/α): the drawing's time axis is linear in t from 0
    np.testing.assert_allclose(x / x[-1], np.sqrt(j / j[-1]), rtol=1e-9, atol=1e-12)
    even = sample_x(fig, "samples at constant time step")
    np.testing.assert_allclose(np.diff(even), np.diff(even)[0], rtol=1e-12)
    alpha, dtheta = top / duration, 2 * math.pi / n
    first = math.sqrt(2 * dtheta / alpha)
    last = math.sqrt(2 * j[-1] * dtheta / alpha) - math.sqrt(2 * (j[-1] - 1) * dtheta / alpha)
    labels = texts(fig)
    assert f"{first * 1e3:.3g} ms" in labels and f"{last * 1e3:.3g} ms" in labels
    assert any(f"2π/{n}" in t for t in labels)
    assert f"{math.sqrt(2 * 2 * math.pi * revs / alpha):.3g} s, {revs} revolutions, " \
           f"{j.size} samples" in labels


def test_at_constant_speed_the_angle_samples_are_evenly_spaced():
    x = sample_x(angular_resampling_drawing(constant(rl.rpm(600)), samples_per_rev=6,
                                            revolutions=1.5))
    assert x.size == 10
    np.testing.assert_allclose(np.diff(x), np.diff(x)[0], rtol=1e-9)


def test_later_in_a_run_up_the_intervals_shrink_with_the_speed():
    fig = angular_resampling_drawing(runup(rl.rpm(300), rl.rpm(1200), 4.0), start=1.0,
                                     revolutions=3)
    assert np.all(np.diff(np.diff(sample_x(fig))) < 0)


@pytest.mark.parametrize("kwargs, match", [
    (dict(samples_per_rev=1), "samples_per_rev"),
    (dict(revolutions=0.0), "revolutions"),
    (dict(samples_per_rev=64, revolutions=20), "at most 400"),
    (dict(start=-1.0), "start"),
])
def test_the_resampling_drawing_refuses_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        angular_resampling_drawing(runup(0.0, rl.rpm(1200), 10.0), **kwargs)


def test_a_shaft_that_stands_still_has_no_angle_samples():
    with pytest.raises(ValueError, match="profile: the shaft does not turn"):
        angular_resampling_drawing(constant(0.0))
    with pytest.raises(TypeError, match="profile"):
        angular_resampling_drawing(object())
