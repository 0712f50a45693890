"""Exercises of notebook 07, spectra of bearing defects: their reference answers, from rotorlab.

The numeric answers are closed forms (kinematics, a bearing's stiffness, a ring's flexural
mode); the simulations are in the notebook's solutions, which check them.
"""

from __future__ import annotations

import math

from scipy.optimize import brentq

from .. import units
from ..bearing import bearing, bearing_stiffness
from ..bearing.kinematics import bearing_frequencies
from ..bearing.ring_modes import RingSection, bearing_rings, ring_flexural_frequencies
from ._exercise import Choice, Numeric, Open


def _third_bpfo_with_slip() -> float:
    """Ex 2: the third BPFO harmonic of the 6206 at 1200 rpm with 2 % cage slip, Hz."""
    return 3 * float(bearing_frequencies(bearing("6206"), units.rpm(1200.0), slip=0.02).bpfo)


def _inner_sidebands() -> tuple[float, float]:
    """Ex 3: BPFI − f_r and BPFI + f_r of the 6206 at 1500 rpm, Hz."""
    f = bearing_frequencies(bearing("6206"), units.rpm(1500.0))
    return float(f.bpfi - f.inner_hz), float(f.bpfi + f.inner_hz)


def _band_centre() -> float:
    """Ex 5: the natural frequency of a 2 kg journal on the 6206's ball contacts at 1500 N
    (cage-averaged vertical stiffness), Hz."""
    k = bearing_stiffness(bearing("6206"), 1500.0, cage_averaged=True).kyy
    return math.sqrt(k / 2.0) / (2 * math.pi)


def _thinnest_outer_ring() -> float:
    """Ex 6: the radial thickness of the 6206's outer ring (raceway radius and width kept)
    whose lowest in-plane flexural mode is at 400 Hz, m."""
    outer, _ = bearing_rings(bearing("6206"))

    def above_400_hz(t):
        ring = RingSection(outer.inner_radius, outer.inner_radius + t, outer.width)
        return float(ring_flexural_frequencies(ring, orders=(2,))[0]) - 400.0

    return brentq(above_400_hz, 1e-6, outer.thickness, xtol=1e-12)


EXERCISES = (
    Choice("07.1", "the lines of a ball spall",
           options={"a": "BSF and its harmonics",
                    "b": "2×BSF and its harmonics, sidebands ±FTF around them, and a line at FTF",
                    "c": "2×BSF and its harmonics with sidebands ±f_r",
                    "d": "2×BSF and its harmonics only, no sidebands, as for the outer race"},
           correct="b",
           why={"a": "the spall touches a race twice per spin turn, once the inner and once the "
                     "outer race, so the impacts repeat at 2×BSF; nothing marks BSF itself.",
                "b": "twice per spin turn gives 2×BSF, and the cage carries the spall through "
                     "the load zone once per cage turn, which modulates the impacts at FTF.",
                "c": "the ball travels with the cage, not with the shaft: its trips through "
                     "the load zone repeat at FTF, not at f_r.",
                "d": "unlike the fixed outer-race spall, the ball spall moves through the load "
                     "zone and out of it, so its impacts are not alike: they are modulated at "
                     "FTF."}),
    Numeric("07.2", "slip moves the lines", _third_bpfo_with_slip,
            asked="the frequency of the third BPFO harmonic with 2 % slip, in Hz",
            rtol=0.005, why_rtol="0.5 %: a peak read off a 1 s record (1 Hz bins) near 200 Hz",
            hint="slip slows the cage, and BPFO = Z·f_c slows with it; the n-th harmonic moves "
                 "n times as far as the first"),
    Numeric("07.3", "sidebands of an inner-race spall", _inner_sidebands,
            asked="BPFI − f_r and BPFI + f_r at 1500 rpm, in Hz (two values)",
            rtol=0.004, why_rtol="0.4 %: a line read off a 1 Hz bin grid near 110 Hz",
            hint="BPFI = (Z/2) f_r (1 + D cos α/d_m) with the 6206's contact angle; f_r is the "
                 "shaft speed in rev/s, not rpm"),
    Choice("07.4", "a ball spall needs a long record",
           options={"a": "the spall needs time to grow into a detectable defect",
                    "b": "the start of the simulation is a transient that fills a short record",
                    "c": "its lines are only FTF apart: a 0.25 s record has bins a quarter of "
                         "that wide, and holds only two trips of the spall through the load zone",
                    "d": "the kurtogram needs a longer record to pick a good band"},
           correct="c",
           why={"a": "the spall has a fixed size in the model; nothing grows.",
                "b": "the simulation starts at the static equilibrium, and a 0.25 s record of "
                     "the outer-race spall shows all its lines (the solution checks it).",
                "c": "to stand out, a line needs several bins between it and its neighbour, and "
                     "a modulation needs several of its periods in the record.",
                "d": "the band is not the trouble: the 0.25 s record enveloped in the band that "
                     "works for 1 s still shows no line (the solution checks it)."}),
    Numeric("07.5", "choosing the demodulation band", _band_centre,
            asked="the frequency the band should be centred on, in Hz",
            rtol=0.03, why_rtol="3 %: the natural frequency changes by up to 2 % over one ball "
                                "pass, so an estimate at any cage angle is right",
            hint="the impacts ring the journal on its ball contacts: a mass on a spring, "
                 "√(k/m) with k the bearing's vertical stiffness at this load (in rad/s: "
                 "divide by 2π for Hz)",
            kind="design"),
    Numeric("07.6", "how thin may the outer ring be?", _thinnest_outer_ring,
            asked="the radial thickness of the outer ring, in m",
            rtol=0.01, why_rtol="1 %: the root of a smooth closed form, found to the µm",
            hint="f₂ of a thin ring grows as t/R², with R = r + t/2 the mean radius: keep the "
                 "raceway radius r and solve f₂(t) = 400 Hz (the width drops out)",
            kind="inverse", display_unit="mm", display_scale=1e3),
    Open("07.7", "where do the thesis's sidebands come from?",
         points=(
             "a fixed outer-race spall under a fixed load strikes every ball alike: lines at "
             "n·BPFO only; a sideband needs a modulation the ideal model lacks",
             "sidebands ±f_r: something that turns with the shaft changes the load at the "
             "spall once per revolution: unbalance (simulate_bearing(unbalance=...)), a bent "
             "shaft, misalignment, a belt pull that varies",
             "sidebands ±FTF: something that turns with the cage makes one ball differ: a ball "
             "of another size or with a defect, an out-of-round cage, the open chain of balls "
             "of the thesis's ADAMS model; a ball spall shows the structure in rotorlab",
             "telling them apart: f_r and FTF differ by a factor of about 2.5, so the spacing "
             "says which, given a record with bins well below FTF and a tachometer for f_r",
             "and before believing a sideband: the acquisition's anti-aliasing (§2.6 shows how "
             "point samples fake lines near BPFO ± FTF)",
         )),
)
