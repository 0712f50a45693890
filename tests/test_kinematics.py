"""Bearing kinematics against published defect-frequency tables, identities and limits."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotorlab as rl

# Case Western Reserve University Bearing Data Center, "Bearing information": defect
# frequencies as multiples of running speed. "Rolling element" there is 2×BSF. The same
# page gives the geometry in inches to 4 digits (d_m = 1.122 in ± 0.0005 in), which alone
# moves the orders by up to 2e-4 relative: tolerance 3e-4 relative.
CWRU = {
    "6205": dict(bpfi="5.4152", bpfo="3.5848", ftf="0.39828", bsf2="4.7135"),
    "6203": dict(bpfi="4.9469", bpfo="3.0530", ftf="0.3817", bsf2="3.9874"),
}


@pytest.mark.parametrize("name", list(CWRU))
def test_cwru_defect_frequency_orders(name):
    f = rl.bearing_frequencies(rl.bearing(name), inner_speed=rl.rpm(1797.0))
    orders = f.orders
    for key, printed in CWRU[name].items():
        assert getattr(orders, key) == pytest.approx(float(printed), rel=3e-4), key
    # in Hz at the data set's 1797 rpm
    assert f.bpfo == pytest.approx(orders.bpfo * 1797.0 / 60.0, rel=1e-14)


def test_thesis_6206_at_1200_rpm():
    # Thesis §4.1.2: BPF ≈ 71 Hz, computed BPF order 3.55 (measured 3.58). With the
    # thesis's α = 0.2 rad rotorlab gives 70.90 Hz and 3.545; its FTF of 7.72 Hz is 2 %
    # below the no-slip 7.88 Hz (cage slip in the multibody model).
    f = rl.bearing_frequencies(rl.bearing("6206"), inner_speed=rl.rpm(1200.0))
    assert f.bpfo == pytest.approx(71.0, abs=0.5)
    assert round(f.orders.bpfo, 2) == 3.55 or f.orders.bpfo == pytest.approx(3.55, abs=6e-3)
    assert f.varying_compliance_hz == pytest.approx(f.bpfo)  # fixed outer ring
    assert f.ftf == pytest.approx(7.878, abs=1e-3)


speeds = st.floats(min_value=-2000.0, max_value=2000.0, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(wi=speeds, wo=speeds, alpha=st.floats(0.0, 1.5))
def test_identities_for_any_ring_speeds(wi, wo, alpha):
    b = rl.bearing("6206")
    f = rl.bearing_frequencies(b, wi, wo, contact_angle=alpha)
    rel = abs(wi - wo) / (2 * math.pi)
    z = b.n_balls
    assert f.bpfo + f.bpfi == pytest.approx(z * rel, rel=1e-12, abs=1e-9)
    assert f.bpfo == pytest.approx(z * abs(f.cage_hz - f.outer_hz), rel=1e-12, abs=1e-9)
    # no slip, seen from the cage: each race's surface speed at its contact equals the
    # ball's surface speed f_b·D/2 (spin axis normal to the contact line, Harris ch. 8)
    g = f.diameter_ratio
    dm2 = b.pitch_diameter / 2
    half_d = b.ball_diameter / 2
    outer_surface = (f.outer_hz - f.cage_hz) * dm2 * (1 + g)
    inner_surface = (f.inner_hz - f.cage_hz) * dm2 * (1 - g)
    assert outer_surface == pytest.approx(f.ball_spin_hz * half_d, rel=1e-9, abs=1e-12)
    assert inner_surface == pytest.approx(-f.ball_spin_hz * half_d, rel=1e-9, abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(wi=speeds, wo=speeds, shift=speeds)
def test_a_common_rotation_changes_only_the_cage(wi, wo, shift):
    b = rl.bearing("6205")
    f1 = rl.bearing_frequencies(b, wi, wo)
    f2 = rl.bearing_frequencies(b, wi + shift, wo + shift)
    for key in ("bpfo", "bpfi", "bsf"):
        assert getattr(f2, key) == pytest.approx(getattr(f1, key), rel=1e-9, abs=1e-9)
    assert f2.cage_hz - f1.cage_hz == pytest.approx(shift / (2 * math.pi), rel=1e-9, abs=1e-9)


def test_fixed_outer_ring_relations():
    b = rl.bearing("6206")
    f = rl.bearing_frequencies(b, rl.rpm(600.0))
    assert f.bpfo == pytest.approx(b.n_balls * f.ftf, rel=1e-14)
    assert f.bpfi == pytest.approx(b.n_balls * (f.inner_hz - f.ftf), rel=1e-14)
    assert f.ball_spin_hz < 0 < f.cage_hz  # the balls spin against the inner ring


def test_outer_ring_rotating():
    # a wheel hub: inner ring fixed, outer ring driven. The cage runs at f_o (1 + γ)/2,
    # the outer race meets Z(f_o − f_c) balls per second, which is now the larger rate
    b = rl.bearing("6206", contact_angle=0.0)
    g = b.diameter_ratio
    f = rl.bearing_frequencies(b, inner_speed=0.0, outer_speed=rl.rpm(1200.0))
    assert f.cage_hz == pytest.approx(20.0 * (1 + g) / 2, rel=1e-14)
    assert f.bpfi == pytest.approx(9 * 20.0 * (1 + g) / 2, rel=1e-14)
    assert f.bpfo == pytest.approx(9 * 20.0 * (1 - g) / 2, rel=1e-14)
    assert f.orders.bpfo + f.orders.bpfi == pytest.approx(9.0, rel=1e-14)
    # every order is its Hz value over the relative speed, FTF included
    assert f.orders.ftf == pytest.approx(f.ftf / 20.0, rel=1e-14)
    for _, _, hz, order in f.table():
        assert order == pytest.approx(hz / 20.0, rel=1e-14)


def test_contact_angle_limits():
    b = rl.bearing("6206")
    f0 = rl.bearing_frequencies(b, rl.rpm(1200.0), contact_angle=0.0)
    g = b.ball_diameter / b.pitch_diameter
    assert f0.orders.bpfo == pytest.approx(4.5 * (1 - g), rel=1e-14)
    # α → 90°: γ → 0, the balls roll on a circle of the pitch diameter
    f90 = rl.bearing_frequencies(b, rl.rpm(1200.0), contact_angle=math.pi / 2 - 1e-9)
    assert f90.orders.bpfo == pytest.approx(4.5, rel=1e-8)
    assert f90.orders.ftf == pytest.approx(0.5, rel=1e-8)
    # a larger contact angle moves BPFO up and BPFI down
    f30 = rl.bearing_frequencies(b, rl.rpm(1200.0), contact_angle=math.radians(30))
    assert f0.bpfo < f30.bpfo < f90.bpfo and f0.bpfi > f30.bpfi > f90.bpfi


def test_equal_ring_speeds_rigid_rotation():
    f = rl.bearing_frequencies(rl.bearing("6206"), 10.0, 10.0)
    assert f.bpfo == f.bpfi == f.bsf == 0.0
    assert f.cage_hz == pytest.approx(10.0 / (2 * math.pi))
    with pytest.raises(ValueError, match="orders are undefined"):
        _ = f.orders


def test_vectorised_over_speeds():
    b = rl.bearing("6206")
    speeds = rl.rpm(np.linspace(0, 1200, 5))
    f = rl.bearing_frequencies(b, speeds)
    assert f.bpfo.shape == (5,)
    np.testing.assert_allclose(f.bpfo[1:] / speeds[1:], f.bpfo[-1] / speeds[-1], rtol=1e-14)


def test_defect_lines_inner_race_sidebands_at_shaft_speed():
    f = rl.bearing_frequencies(rl.bearing("6206"), rl.rpm(1200.0))
    lines = rl.defect_lines(f, "inner", n_harmonics=3, n_sidebands=2)
    assert len(lines.frequency_hz) == 3 * 5
    np.testing.assert_allclose(lines.carriers, [f.bpfi, 2 * f.bpfi, 3 * f.bpfi])
    sb = lines.frequency_hz[(lines.harmonic == 1)]
    np.testing.assert_allclose(np.diff(sb), 20.0, rtol=1e-12)  # f_i = 20 Hz
    assert "BPFI + 1×f_i" in lines.label and "2×BPFI − 2×f_i" in lines.label
    assert np.all(np.diff(lines.frequency_hz) >= 0)


def test_defect_lines_ball_and_outer():
    f = rl.bearing_frequencies(rl.bearing("6206"), rl.rpm(1200.0))
    ball = rl.defect_lines(f, "ball", n_harmonics=2, n_sidebands=1)
    np.testing.assert_allclose(ball.carriers, [f.bsf2, 2 * f.bsf2])
    assert ball.modulation_hz == pytest.approx(f.ftf)
    assert {"2×BSF", "4×BSF", "2×BSF + 1×FTF"} <= set(ball.label)
    # sidebands reaching below 0 Hz are folded to |f|, where a real spectrum shows them
    many = rl.defect_lines(f, "ball", n_harmonics=1, n_sidebands=20)
    assert np.all(many.frequency_hz >= 0) and len(many.frequency_hz) == 41
    assert abs(f.bsf2 - 20 * f.ftf) == pytest.approx(many.frequency_hz[many.sideband == -20][0])
    outer = rl.defect_lines(f, "outer", n_harmonics=4, n_sidebands=3)
    # a stationary outer ring does not move the defect through the load zone: no sidebands
    assert np.all(outer.sideband == 0) and len(outer.frequency_hz) == 4
    capped = rl.defect_lines(f, "inner", n_harmonics=5, max_frequency=250.0)
    assert capped.frequency_hz.max() <= 250.0
    with pytest.raises(ValueError, match="defect='race'"):
        rl.defect_lines(f, "race")
    with pytest.raises(TypeError):
        rl.defect_lines(rl.bearing_frequencies(rl.bearing("6206"), [1.0, 2.0]), "inner")


def test_kinematic_state():
    b = rl.bearing("6206")
    f = rl.bearing_frequencies(b, rl.rpm(1200.0))
    s = rl.kinematic_state(f, 0.05)
    assert s.inner == pytest.approx(2 * math.pi)  # one turn at 20 Hz in 50 ms
    np.testing.assert_allclose(np.diff(s.ball_centres), 2 * math.pi / 9)
    assert s.cage == pytest.approx(2 * math.pi * f.cage_hz * 0.05)


def test_bad_speeds():
    b = rl.bearing("6206")
    with pytest.raises(ValueError, match="inner_speed"):
        rl.bearing_frequencies(b, float("nan"))
    with pytest.raises(ValueError, match="contact_angle"):
        rl.bearing_frequencies(b, 1.0, contact_angle=2.0)
    with pytest.raises(TypeError):
        rl.bearing_frequencies("6206", 1.0)


def test_slip_shortens_the_cage_and_spin_speeds_relative_to_the_outer_ring():
    # slip s: f_c − f_o = (1 − s)·(f_i − f_o)(1 − γ)/2 and the spin likewise (definition);
    # BPFO = Z|f_c − f_o| scales by (1 − s), BPFI = Z|f_i − f_c| grows to keep the sum Z|f_i − f_o|
    b = rl.bearing("6206")
    for wo in (0.0, 30.0):
        pure = rl.bearing_frequencies(b, 125.0, wo)
        slow = rl.bearing_frequencies(b, 125.0, wo, slip=0.02)
        assert slow.cage_hz - slow.outer_hz == pytest.approx(0.98 * (pure.cage_hz - pure.outer_hz),
                                                             rel=1e-12)
        assert slow.bpfo == pytest.approx(0.98 * pure.bpfo, rel=1e-12)
        assert slow.bsf == pytest.approx(0.98 * pure.bsf, rel=1e-12)
        assert slow.bpfo + slow.bpfi == pytest.approx(pure.bpfo + pure.bpfi, rel=1e-12)
    with pytest.raises(ValueError, match="slip"):
        rl.bearing_frequencies(b, 125.0, slip=0.6)
