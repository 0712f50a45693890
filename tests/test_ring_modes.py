"""Closed-form natural frequencies of a bearing's rings and balls (rotorlab.bearing.ring_modes),
against references independent of the code: a Rayleigh quotient of the ring's inextensional
mode, the straight-beam limit, Blevins' tabulated coefficient, Lamb's published root for the
sphere and the elementary closed form of j_2's zeros."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import rotorlab as rl
from rotorlab.bearing.ring_modes import (
    RingSection,
    bearing_rings,
    ring_flexural_frequencies,
    sphere_torsional_frequencies,
    sphere_torsional_roots,
)

RING = RingSection(0.028, 0.031, 0.016)


def _rayleigh_frequency(section, material, n, points=4001):
    """Rayleigh's quotient of the inextensional mode w = cos nθ, v = −sin(nθ)/n (w radial, v
    tangential, w = −v′): strain energy ½ EI/R³ ∫ (w″ + w)² dθ, kinetic energy ½ ω² ρA R ∫
    (w² + v²) dθ, both by the trapezoidal rule over one turn (exact for trigonometric
    polynomials), Hz."""
    theta = np.linspace(0.0, 2 * math.pi, points)
    w = np.cos(n * theta)
    w2 = -n**2 * np.cos(n * theta)
    vt = -np.sin(n * theta) / n
    r = section.mean_radius
    strain = material.youngs_modulus * section.second_moment / r**3 * np.trapezoid(
        (w2 + w) ** 2, theta)
    kinetic = material.density * section.area * r * np.trapezoid(w**2 + vt**2, theta)
    return math.sqrt(strain / kinetic) / (2 * math.pi)


@pytest.mark.parametrize("n", [2, 3, 4, 7])
def test_ring_frequencies_equal_the_rayleigh_quotient_of_the_inextensional_mode(n):
    # the mode shape is exact for the thin ring, so the quotient is the frequency: agreement to
    # rounding (1e-9; the trapezoidal rule is exact here up to round-off)
    (f,) = ring_flexural_frequencies(RING, rl.STEEL, orders=(n,))
    assert f == pytest.approx(_rayleigh_frequency(RING, rl.STEEL, n), rel=1e-9)


def test_blevins_coefficient_and_the_straight_beam_limit():
    # Blevins Table 9-2: λ₂ = 2·3/√5 = 2.683 for n = 2 (published to 4 digits: 5e-4)
    unit = math.sqrt(rl.STEEL.youngs_modulus * RING.second_moment
                     / (rl.STEEL.density * RING.area * RING.mean_radius**4)) / (2 * math.pi)
    f2, f_high = ring_flexural_frequencies(RING, orders=(2, 400))
    assert f2 / unit == pytest.approx(2.683, rel=5e-4)
    # n ≫ 1: the ring's bending wave of wavenumber k = n/R is a straight beam's,
    # ω = k²√(EI/ρA); the ring's correction is 1 − 1.5/n² + ..., 1e-5 at n = 400
    k = 400 / RING.mean_radius
    beam = k**2 * math.sqrt(rl.STEEL.youngs_modulus * RING.second_moment
                            / (rl.STEEL.density * RING.area)) / (2 * math.pi)
    assert f_high == pytest.approx(beam, rel=2e-5)


def test_the_width_drops_out_and_the_frequency_scales_with_thickness_over_radius_squared():
    # I/A = t²/12: the width cancels; f ∝ t/R² (exact, to rounding)
    wide = RingSection(0.028, 0.031, 0.16)
    assert ring_flexural_frequencies(wide) == pytest.approx(ring_flexural_frequencies(RING),
                                                            rel=1e-12)
    double = RingSection(0.056, 0.062, 0.016)
    assert ring_flexural_frequencies(double) == pytest.approx(
        ring_flexural_frequencies(RING) / 2, rel=1e-12)


def test_the_6206_rings_are_the_assumed_groove_bottom_rectangles():
    b = rl.bearing("6206")
    outer, inner = bearing_rings(b)
    assert (outer.inner_radius, outer.outer_radius) == (b.outer_race_diameter / 2, 0.031)
    assert (inner.inner_radius, inner.outer_radius) == (0.015, b.inner_race_diameter / 2)
    assert outer.width == inner.width == b.width
    # the property the notebook relies on: every ring mode is far above the 400 Hz band
    assert ring_flexural_frequencies(outer)[0] > 5 * 400.0
    assert ring_flexural_frequencies(inner)[0] > ring_flexural_frequencies(outer)[0]


def test_lambs_torsional_root_of_the_sphere():
    # Lamb (1882): the lowest torsional mode of a free sphere, n = 2, at ωa/c_s = 2.501 (the
    # value is quoted to 4 significant digits: 1e-4)
    assert sphere_torsional_roots(2)[0] == pytest.approx(2.501, rel=1e-4)


def test_order_one_roots_are_the_zeros_of_j2():
    # n = 1: x j_2(x) = 0, and j_2(x) = 0 ⇔ tan x = 3x/(3 − x²), i.e. (3 − x²) sin x = 3x cos x
    # (elementary, solved here independently; to the root finder's 1e-10)
    def j2_numerator(x):
        return (3 - x**2) * math.sin(x) - 3 * x * math.cos(x)

    expected = [brentq(j2_numerator, a, b) for a, b in ((5.0, 6.5), (8.5, 9.5), (12.0, 13.0))]
    assert sphere_torsional_roots(1, 3) == pytest.approx(expected, rel=1e-10)


def test_sphere_frequency_scales_with_the_shear_wave_speed_over_the_diameter():
    f = sphere_torsional_frequencies(0.01, rl.STEEL)[0]
    shear_speed = math.sqrt(rl.STEEL.shear_modulus / rl.STEEL.density)
    assert f == pytest.approx(sphere_torsional_roots(2)[0] * shear_speed / (math.pi * 0.01),
                              rel=1e-12)
    assert sphere_torsional_frequencies(0.02)[0] == pytest.approx(f / 2, rel=1e-12)
    roots = sphere_torsional_roots(3, 4)
    assert np.all(np.diff(roots) > 2.0)  # successive roots about π apart, none skipped


@pytest.mark.parametrize("call, match", [
    (lambda: RingSection(0.03, 0.028, 0.016), "outer_radius=0.028"),
    (lambda: RingSection(-0.01, 0.028, 0.016), "inner_radius=-0.01"),
    (lambda: RingSection(0.028, 0.031, 0.0), "width=0"),
    (lambda: ring_flexural_frequencies(RING, orders=(1, 2)), r"orders=1: it must lie in \[2"),
    (lambda: ring_flexural_frequencies(RING, orders=()), r"orders=\(\)"),
    (lambda: sphere_torsional_frequencies(-1.0), "diameter=-1"),
    (lambda: sphere_torsional_roots(0), r"order=0: it must lie in \[1, 50\]"),
    (lambda: sphere_torsional_roots(2, 0), "count=0"),
    (lambda: bearing_rings(rl.BallBearing(9, 0.00996, 0.046, 0.00518, 0.00518)),
     "bearing.bore=None"),
])
def test_bad_input_raises_value_error_naming_the_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()
