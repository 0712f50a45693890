"""Exercises of notebook 04, the Jeffcott rotor: their reference answers, from rotorlab."""

from __future__ import annotations

import math

from scipy.optimize import brentq

from .. import examples, units
from ..rotor.jeffcott import JeffcottRotor, shaft_stiffness_at, support_stiffness_at
from ._exercise import Choice, Numeric, Open


def _shaft_diameter() -> float:
    """Ex 1: the smallest steel shaft (E = 200 GPa, 600 mm between rigid bearings, massless)
    whose critical speed with a 12 kg disc at mid-span is 1.5 × 3000 rpm, in m."""
    mass, span, young = 12.0, 0.6, 200e9
    stiffness = mass * (1.5 * units.rpm(3000.0)) ** 2  # ω_n² = k/m
    return (64 * stiffness * span**3 / (48 * math.pi * young)) ** 0.25  # k = 48EI/L³


def _mass_centre() -> tuple[float, float]:
    """Ex 3: the distance of the mass centre G from the bearing line, m, for
    ``examples.jeffcott()`` at 3 and 10 times its critical speed (G = C + e, complex)."""
    rotor = examples.jeffcott()
    wn = rotor.critical_speeds[0]
    return tuple(float(abs(rotor.response(r * wn)[0] + rotor.eccentricity)) for r in (3, 10))


def _off_centre_criticals() -> tuple[float, float]:
    """Ex 4: the critical speeds in x and y, rad/s, of a 6 kg disc 120 mm from one bearing of
    a 400 mm steel shaft Ø25 mm (E = 200 GPa, massless) on two equal bearings of 2 MN/m
    horizontally and 10 MN/m vertically each."""
    a, span, d, young, mass = 0.12, 0.4, 0.025, 200e9, 6.0
    rotor = JeffcottRotor(mass, shaft_stiffness_at(a, span, d, young),
                          support_stiffness_x=support_stiffness_at(a, span, 2e6),
                          support_stiffness_y=support_stiffness_at(a, span, 1e7))
    return rotor.critical_speeds


def _whirl_switches() -> tuple[float, float]:
    """Ex 5: the two speeds, rad/s, at which the orbit of ``examples.jeffcott`` on supports of
    10 MN/m (x) and 100 MN/m (y) changes between forward and backward whirl: the roots of
    r₊ − r₋ = (|X + iY| − |X − iY|)/2 on either side of the middle of the band."""
    rotor = examples.jeffcott(support_stiffness_x=1e7, support_stiffness_y=1e8)
    wx, wy = rotor.critical_speeds

    def forward_minus_backward(w):
        x, y = rotor.response(w)
        return abs(x + 1j * y) - abs(x - 1j * y)

    middle = 0.5 * (wx + wy)
    return (brentq(forward_minus_backward, 0.9 * wx, middle, xtol=1e-9),
            brentq(forward_minus_backward, middle, 1.1 * wy, xtol=1e-9))


def _isolating_supports() -> float:
    """Ex 6: the support stiffness (both bearings together, at the disc), N/m, for which the
    undamped ``examples.jeffcott()`` disc (10 kg, k_s = 4 MN/m) at 3000 rpm passes 10 % of its
    unbalance force to the ground; the stiffer of the supports that do (r > √2)."""
    speed = units.rpm(3000.0)

    def transmissibility_minus_tenth(log_kb):
        rotor = examples.jeffcott(damping_ratio=0.0, support_stiffness_x=10.0**log_kb,
                                  support_stiffness_y=10.0**log_kb)
        force = rotor.transmitted_force(speed)[0]
        return force / (rotor.mass * rotor.eccentricity * speed**2) - 0.1

    # above the critical speed T falls with softer supports; search the isolating side
    log_at_critical = math.log10(1 / (1 / (10.0 * speed**2) - 1 / 4e6))
    return 10.0 ** brentq(transmissibility_minus_tenth, 2.0, log_at_critical - 1e-3, xtol=1e-12)


EXERCISES = (
    Numeric("04.1", "sizing a shaft", _shaft_diameter, asked="the smallest diameter d, in m",
            rtol=0.02, why_rtol="2 %: the diameter rounded to the millimetre",
            hint="the critical speed is √(k/m), the shaft's mid-span stiffness 48EI/L³ with "
                 "I = πd⁴/64; the speed must be in rad/s",
            kind="design", display_unit="mm", display_scale=1e3),
    Choice("04.2", "the mass centre above the critical speed",
           options={"a": "G is farther from the bearing line than C: the heavy side is on the "
                         "outside of the bend.",
                    "b": "G lies between the bearing line and C: the shaft bends away from its "
                         "heavy side.",
                    "c": "G lies exactly on the bearing line.",
                    "d": "OC is at right angles to CG."},
           correct="b",
           why={"a": "That is the picture below the critical speed, where the lag is near 0° "
                     "and |X| ≈ e r²; at r = 2 the lag is near 180°.",
                "b": "At r = 2 the lag is close to 180°, so C sits on the far side of the "
                     "unbalance at |X| ≈ e r²/(r² − 1) = 4e/3, and G = C + e is about e/3 from "
                     "the bearing line, on C's side: the rotor begins to turn about its mass "
                     "centre.",
                "c": "Only in the limit r → ∞ (and without damping) does G reach the bearing "
                     "line; at r = 2 the whirl radius 4e/3 still exceeds e.",
                "d": "A 90° lag belongs to the critical speed itself (r = 1), not to r = 2."}),
    Numeric("04.3", "where is the mass centre?", _mass_centre,
            asked="the distances of G from the bearing line at r = 3 and r = 10, in m",
            rtol=0.01, why_rtol="1 %: three significant digits; the distances are a small "
                                "difference of two nearly equal lengths",
            hint="G = C + e along the unbalance, so with complex amplitudes |OG| = |X + e|; "
                 "keep the damping in X, it sets the small part of X + e that is left",
            display_unit="µm", display_scale=1e6),
    Numeric("04.4", "an off-centre disc on anisotropic bearings", _off_centre_criticals,
            asked="the critical speeds (ω_x, ω_y), in rad/s",
            rtol=0.01, why_rtol="1 %: the data to three significant digits",
            hint="an off-centre disc sees the shaft stiffness 3EIL/(a²b²) and the two bearings "
                 "as k_b L²/(a² + b²); shaft and supports are springs in series, and "
                 "ω = √(k/m) in rad/s",
            display_unit="rpm", display_scale=30 / math.pi),
    Numeric("04.5", "the backward band", _whirl_switches,
            asked="the two speeds at which the whirl changes direction, lower first, in rad/s",
            rtol=1e-3, close_rtol=2e-3,
            why_rtol="0.1 %: about 5 rpm, what a root finder or a careful look at the app "
                     "gives",
            hint="find where r₊ − r₋ = (|X + iY| − |X − iY|)/2 changes sign, once near each "
                 "critical speed; the damped switch-overs are not exactly the undamped "
                 "critical speeds",
            kind="inverse", display_unit="rpm", display_scale=30 / math.pi),
    Numeric("04.6", "isolating the ground", _isolating_supports,
            asked="the support stiffness k_b at the disc (both bearings together), in N/m",
            rtol=0.01, why_rtol="1 %: three significant digits",
            hint="undamped, T = 1/|1 − r²|, and isolation needs r > √2; find the total "
                 "stiffness k, then take the shaft out of the series: 1/k_b = 1/k − 1/k_s",
            kind="design", display_unit="kN/m", display_scale=1e-3),
    Open("04.7", "damping a supercritical fan",
         points=("Damping limits the resonance peak the rotor passes on every run-up and "
                 "run-down, ≈ e/(2ζ): that is where it helps.",
                 "At the running speed, well above the critical speed, the amplitude hardly "
                 "depends on damping: the disc already turns about its mass centre (|X| → e).",
                 "Above r = √2 damping raises the force on the ground (the damper force cΩX "
                 "grows with speed): 'quieter' for the foundation is the wrong promise.",
                 "Alternatives: balance the rotor (every amplitude and force scales with e), "
                 "pass the critical speed quickly, or damping that acts only near it.",
                 "The limits of the model: where the damper sits (at the disc or at the "
                 "bearings, in series with the shaft), the shaft's mass, gyroscopic moments and "
                 "higher modes.")),
)
