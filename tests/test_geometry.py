"""Bearing geometry, catalogue and validation (Harris & Kotzalas, Rolling Bearing Analysis,
ch. 2)."""

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotorlab as rl


def test_6206_is_the_thesis_bearing():
    b = rl.bearing("6206")
    # thesis Tables 4.1 and 4.6 (docs/thesis-errata.md, E26)
    assert b.n_balls == 9
    assert b.ball_diameter == pytest.approx(9.96e-3)
    assert b.pitch_diameter == pytest.approx(46e-3)
    assert b.inner_conformity == pytest.approx(0.52, abs=1e-3)
    assert b.clearance == pytest.approx(40e-6)
    assert b.contact_angle == pytest.approx(0.2)
    # Table 4.6 misprint: inner raceway radius ≈ 18 mm, outer ≈ 28 mm (d_m = R_in + R_out)
    assert b.inner_race_diameter / 2 + b.outer_race_diameter / 2 == pytest.approx(46e-3)
    assert b.inner_race_diameter / 2 == pytest.approx(18e-3, abs=0.05e-3)
    assert b.outer_race_diameter / 2 == pytest.approx(28e-3, abs=0.05e-3)


def test_209_matches_harris_example_2_1():
    # Harris & Kotzalas Example 2.1: d_i = 52.291 mm, d_o = 77.706 mm for the 209 bearing.
    # The catalogue stores d_m = 65 mm (Harris's d_m = 64.9985 mm), hence 2 µm tolerance.
    b = rl.bearing("209")
    assert b.inner_race_diameter == pytest.approx(52.291e-3, abs=2e-6)
    assert b.outer_race_diameter == pytest.approx(77.706e-3, abs=2e-6)
    # Harris eq. 2.1: P_d = d_o − d_i − 2D
    assert b.outer_race_diameter - b.inner_race_diameter - 2 * b.ball_diameter == pytest.approx(
        b.clearance, abs=1e-15)
    assert b.total_conformity == pytest.approx(0.04, abs=1e-9)  # B = f_i + f_o − 1


@settings(max_examples=100, deadline=None)
@given(clearance=st.floats(1e-7, 2e-4), f=st.floats(0.505, 0.56))
def test_free_contact_angle_and_end_play_from_groove_geometry(clearance, f):
    # Build the groove curvature centres from the race diameters (an independent path):
    # they lie at r_ic = d_i/2 + r_i and r_oc = d_o/2 − r_o. Shifting the rings axially by
    # half the end play must bring them exactly A = (f_i + f_o − 1)D apart, along the line
    # at the free contact angle.
    D = 10e-3
    b = rl.BallBearing(n_balls=8, ball_diameter=D, pitch_diameter=50e-3,
                       inner_groove_radius=f * D, outer_groove_radius=f * D,
                       clearance=min(clearance, 1.9 * (2 * f - 1) * D))
    r_ic = b.inner_race_diameter / 2 + b.inner_groove_radius
    r_oc = b.outer_race_diameter / 2 - b.outer_groove_radius
    radial_gap = r_ic - r_oc  # = A − P_d/2 > 0
    axial = b.axial_play / 2
    assert math.hypot(radial_gap, axial) == pytest.approx(b.groove_center_distance, rel=1e-9)
    assert math.atan2(axial, radial_gap) == pytest.approx(b.free_contact_angle, abs=1e-9)


def test_preload_has_no_free_angle():
    b = rl.bearing("6206", clearance=-5e-6)
    assert b.free_contact_angle == 0.0 and b.axial_play == 0.0


@pytest.mark.parametrize("name", rl.catalogue())
def test_max_balls_fit_and_one_more_does_not(name):
    b = rl.bearing(name)
    z = b.max_balls
    assert b.pitch_diameter * math.sin(math.pi / z) >= b.ball_diameter
    assert b.pitch_diameter * math.sin(math.pi / (z + 1)) < b.ball_diameter
    assert 3 <= b.n_balls <= z
    assert rl.bearing_source(name)  # every row carries its source
    assert b.bore < b.inner_race_diameter < b.outer_race_diameter < b.outside_diameter


def test_catalogue_has_the_required_bearings():
    assert {"6206", "6205", "6203", "209", "6002"} <= set(rl.catalogue())


def test_unknown_bearing_lists_close_matches():
    with pytest.raises(ValueError, match=r"name='6207'.*did you mean .*'6206'"):
        rl.bearing("6207")
    with pytest.raises(TypeError):
        rl.bearing(6206)


def test_overrides_and_frozen():
    b = rl.bearing("6206", clearance=0.0)
    assert b.clearance == 0.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        b.clearance = 1e-6
    assert dataclasses.replace(b, n_balls=8).n_balls == 8


BASE = dict(n_balls=9, ball_diameter=9.96e-3, pitch_diameter=46e-3,
            inner_groove_radius=5.18e-3, outer_groove_radius=5.18e-3, clearance=40e-6,
            contact_angle=0.0)


@pytest.mark.parametrize("field, value, exc, match", [
    ("n_balls", 2, ValueError, r"n_balls=2"),
    ("n_balls", 15, ValueError, r"n_balls=15: only 14 balls"),
    ("n_balls", 9.0, TypeError, r"n_balls must be an integer"),
    ("ball_diameter", 0.0, ValueError, r"ball_diameter=0 m: it must be > 0"),
    ("ball_diameter", 0.05, ValueError, r"ball_diameter=0.05 m does not fit"),
    ("pitch_diameter", float("inf"), ValueError, r"pitch_diameter=inf m: it must be finite"),
    ("inner_groove_radius", 4.9e-3, ValueError, r"inner_groove_radius=0.0049 m.*> 0.5"),
    ("outer_groove_radius", 4.98e-3, ValueError, r"outer_groove_radius=0.00498 m"),
    ("contact_angle", math.pi / 2, ValueError, r"contact_angle=1.5708 rad: it must lie in"),
    ("contact_angle", -0.1, ValueError, r"contact_angle=-0.1"),
    ("clearance", 1e-3, ValueError, r"clearance=0.001 m: it must lie in"),
    ("clearance", -2e-3, ValueError, r"clearance=-0.002 m"),
    ("material", "steel", TypeError, r"material must be a rotorlab Material"),
    ("bore", 40e-3, ValueError, r"bore=0.04 m"),
    ("outside_diameter", 50e-3, ValueError, r"outside_diameter=0.05 m"),
])
def test_invalid_bearings_name_the_field(field, value, exc, match):
    with pytest.raises(exc, match=match):
        rl.BallBearing(**{**BASE, field: value})


@pytest.mark.parametrize("field, value, match", [
    ("youngs_modulus", -1.0, "youngs_modulus"),
    ("poisson_ratio", 0.5, r"poisson_ratio=0.5: it must lie in \(-1, 0.5\)"),
    ("poisson_ratio", -1.0, "poisson_ratio"),
    ("density", 0.0, "density"),
])
def test_invalid_material(field, value, match):
    args = dict(youngs_modulus=200e9, poisson_ratio=0.3, density=7800.0)
    with pytest.raises(ValueError, match=match):
        rl.Material(**{**args, field: value})


def test_units_round_trip():
    assert rl.rpm(60.0) == pytest.approx(2 * math.pi)
    assert rl.to_rpm(rl.rpm(1234.5)) == pytest.approx(1234.5)
    assert rl.rad_s_to_hz(rl.hz_to_rad_s(7.0)) == pytest.approx(7.0)
    assert rl.to_mm(rl.mm(3.5)) == pytest.approx(3.5)
    assert list(rl.rpm([0.0, 60.0])) == pytest.approx([0.0, 2 * math.pi])
