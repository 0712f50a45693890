"""Exercises of notebook 08, run-up and order tracking: their reference answers, from rotorlab.

The data are the notebook's: the thesis rig of :func:`rotorlab.rig.thesis_rig_for_simulation`,
a linear run-up 0 → 1200 rpm in 10 s sampled at 5 kHz, the 6206 bearing's BPFO order, and
the 30 g unbalance in the disc. Only 08.6 simulates (two run-ups of the nonlinear rig, about
two seconds of computing, once); the others are closed forms or the linear model.
"""

from __future__ import annotations

import math

import numpy as np

from .. import units
from ._exercise import Choice, Numeric, Open

FS = 5000.0                 # Hz, the notebook's sampling rate
TOP_RPM, DURATION = 1200.0, 10.0   # the notebook's run-up: 0 → 1200 rpm in 10 s
MIN_RPM = 100.0             # the order analysis starts here (the thesis's analyser)


def _sweep_1x() -> float:
    """Hz/s: the rate at which the 1× line rises on the notebook's linear ramp."""
    return units.rad_s_to_hz(units.rpm(TOP_RPM)) / DURATION


def _bpfo_order() -> float:
    from ..bearing import bearing
    from ..bearing.kinematics import bearing_frequencies

    return float(bearing_frequencies(bearing("6206"), 1.0).orders.bpfo)


def _segments() -> tuple[float, float, float, float]:
    """08.2: the bin width fs/n of 512- and 8192-sample segments, and how far the 9× line
    moves during one segment of each, Hz."""
    short, long = 512, 8192
    sweep_9x = 9 * _sweep_1x()
    return FS / short, FS / long, sweep_9x * short / FS, sweep_9x * long / FS


def _smearing() -> tuple[float, float]:
    """08.3: the stationary-phase estimate 2A/(T√(k ḟ)) of a line of A = 0.3 m/s² at the BPFO
    order and at order 9 in the fixed-rate spectrum of the record above 100 rpm, m/s²."""
    amplitude = 0.3
    span = DURATION * (1.0 - MIN_RPM / TOP_RPM)  # s of the linear ramp above 100 rpm
    return tuple(2 * amplitude / (span * math.sqrt(k * _sweep_1x()))
                 for k in (_bpfo_order(), 9.0))


def _slow_runup() -> float:
    """08.4: the shortest 0 → 1200 rpm ramp over which the 9× line moves at most one bin
    (fs/8192) during one 8192-sample segment, s: 9 ḟ T ≤ 1/T with ḟ = f_top/D."""
    segment = 8192 / FS
    return 9 * units.rad_s_to_hz(units.rpm(TOP_RPM)) * segment**2


def _crossings() -> tuple[float, float]:
    """08.5: the speeds at which the 2× line crosses the first bending pair of the linear
    rig model, rad/s (lower first)."""
    from ..linear import campbell
    from ..rig import thesis_rig_for_simulation

    rotor, _ = thesis_rig_for_simulation()
    speeds = np.linspace(0.0, units.rpm(TOP_RPM), 25)
    found = campbell(rotor, speeds, 6, orders=(2.0,)).critical_speeds
    return tuple(sorted(c.speed for c in found if c.branch < 2))


def _fast_runup() -> tuple[float, float]:
    """08.6: a 2 s run-up 0 → 1200 rpm with 30 g: the revolutions above 100 rpm, and the
    largest 2× of its order cut over that of the 10 s run-up (default analysis)."""
    from ..bearing import bearing
    from ..rig import rig_unbalance, thesis_rig_for_simulation
    from ..signal import runup_analysis
    from ..sim import runup, simulate_rotor

    rotor, nodes = thesis_rig_for_simulation()
    peaks = []
    for duration in (2.0, DURATION):
        sim = simulate_rotor(rotor, runup(0.0, units.rpm(TOP_RPM), duration), fs=FS,
                             unbalance=[rig_unbalance(0.030, nodes)])
        peaks.append(float(runup_analysis(sim, bearing=bearing("6206")).cuts["2×"]
                           .amplitude.max()))
    top, low = units.rpm(TOP_RPM), units.rpm(MIN_RPM)
    revolutions = (top**2 - low**2) / (2 * top / 2.0) / (2 * math.pi)  # ∫ω dt = Δ(ω²)/2α
    return revolutions, peaks[0] / peaks[1]


EXERCISES = (
    Choice("08.1", "a natural frequency on the order map",
           options={
               "a": "a horizontal line, like the shaft orders",
               "b": "a curve order = 60·f/rpm that falls as the speed rises",
               "c": "a straight line through the origin",
               "d": "nothing: resampling in shaft angle removes whatever is not locked to "
                    "the shaft",
           },
           correct="b",
           why={
               "a": "A horizontal line on the order map is a constant order, a frequency that "
                    "grows in proportion to the speed; a resonance stays at its frequency.",
               "b": "At a fixed frequency f the order is f divided by the shaft speed in rev/s, "
                    "60·f/rpm: a hyperbola falling with speed (the thesis's 'paraboloid "
                    "curves').",
               "c": "A line through the origin is how an order looks on the Campbell diagram "
                    "(frequency against speed), not how a resonance looks on the order map.",
               "d": "Resampling changes the time axis, it filters nothing out: a resonance is "
                    "still there, smeared over the orders it passes.",
           }),
    Numeric("08.2", "segment length", _segments,
            asked="the bin widths of 512- and 8192-sample segments and how far the 9× line "
                  "moves during one segment of each, (Δf₅₁₂, Δf₈₁₉₂, sweep₅₁₂, sweep₈₁₉₂) in Hz",
            rtol=0.01, why_rtol="1 %: closed forms, rounded to three digits",
            hint="a bin is fs/nperseg wide; a segment lasts nperseg/fs seconds, and the 9× "
                 "line rises nine times as fast as 1×, whose rise is the top speed in Hz over "
                 "the run-up time",
            display_unit="Hz"),
    Numeric("08.3", "smearing by hand", _smearing,
            asked="the stationary-phase estimate of the fixed-rate spectrum's peak for a "
                  "0.3 m/s² line at the BPFO order and one at order 9, (BPFO, 9×) in m/s²",
            rtol=0.02, why_rtol="2 %: the BPFO order and the record's length rounded to "
                                "three digits",
            hint="the estimate is 2A/(T√ḟ) with T the length of the record above 100 rpm "
                 "and ḟ the sweep rate of that order's line, k times that of 1×",
            display_unit="m/s²"),
    Numeric("08.4", "a run-up slow enough", _slow_runup,
            asked="the shortest duration of the 0 → 1200 rpm ramp, in s",
            rtol=0.01, why_rtol="1 %: a closed form, rounded to three digits",
            hint="during one segment of length T the 9× line moves 9·ḟ·T; that must not exceed "
                 "one bin, 1/T; and ḟ, the sweep rate of 1×, is the top speed in Hz over the "
                 "ramp's duration",
            kind="design", display_unit="s"),
    Numeric("08.5", "where 2× meets the first bending pair", _crossings,
            asked="the two shaft speeds at which the 2× line crosses the first bending pair, "
                  "lower first, in rad/s",
            rtol=0.01, why_rtol="1 %: the crossings interpolated on the Campbell diagram's "
                                "speed grid; a finer grid moves them by less than 0.01 %",
            hint="cross 2·Ω/2π with the two lowest natural frequencies of the linear model "
                 "against speed (rl.campbell with orders=...); the answer is in rad/s, not rpm",
            kind="inverse", display_unit="rpm", display_scale=30 / math.pi),
    Numeric("08.6", "a faster run-up", _fast_runup,
            asked="for the 2 s run-up: the revolutions above 100 rpm, and its largest 2× "
                  "order-cut amplitude over that of the 10 s run-up (both dimensionless)",
            rtol=0.05, why_rtol="5 %: the peak of an order cut of 8-revolution blocks, read "
                                "from a nonlinear simulation whose rattle in the clearance "
                                "moves it by a few per cent with the block alignment",
            hint="the angle turned on a linear ramp is (Ω₂² − Ω₁²)/(2α); for the peaks, simulate "
                 "the 2 s run-up with 30 g and compare the maxima of the cuts['2×'] of the two "
                 "runup_analysis results"),
    Open("08.7", "linear or not, seen from housing A",
         points=(
             "the ratio of the 1× order cuts, 66 g over 30 g, on housing A against housing B, "
             "speed band by speed band, and 66/30 = 2.2 for a linear system",
             "where the two sensors disagree (the low speeds, on A) and where they agree (the "
             "higher speeds)",
             "bearing A carries very little of the rotor (§5.1), so its journal leaves the balls "
             "for part of every turn: content that does not scale with the unbalance, heard "
             "first at the sensor next to it",
             "linearity is a property of the system, but how linear a run-up looks depends on "
             "the transfer path from the nonlinearity to the sensor and on how strong 1× is "
             "there against that content",
             "what would settle it: more unbalance masses and phases, the bearing forces or "
             "orbits, a sensor on both housings at once",
         )),
)
