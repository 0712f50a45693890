"""Exercises of notebook 02, ball-bearing kinematics: their reference answers, from rotorlab."""

from __future__ import annotations

import math

from scipy.optimize import brentq

from .. import units
from ..bearing import bearing
from ..bearing.kinematics import bearing_frequencies, defect_lines
from ._exercise import Choice, Numeric, Open

#: the thesis's measured BPF order of its 6206 (thesis §4.1.2), at a reading of 1200 rpm
MEASURED_ORDER = 3.58


def _ball_centre_speed() -> tuple[float, float]:
    """Ex 2: the ball-centre speed (m/s) and the cage frequency FTF (Hz) of the thesis 6206,
    inner ring at 3000 rpm, outer ring fixed."""
    b = bearing("6206")
    f = bearing_frequencies(b, units.rpm(3000.0))
    return 2 * math.pi * f.cage_hz * 0.5 * b.pitch_diameter, f.ftf


def _idler_lines() -> tuple[float, float, float]:
    """Ex 4: the outer-race defect's fundamental and first sidebands (Hz) of a 6203 whose
    outer ring turns at 900 rpm about a fixed inner ring."""
    f = bearing_frequencies(bearing("6203"), inner_speed=0.0, outer_speed=units.rpm(900.0))
    return tuple(defect_lines(f, "outer", n_harmonics=1, n_sidebands=1).frequency_hz)


def _contact_angle_for_order() -> float:
    """Ex 5: the contact angle (rad) at which the 6206's kinematic BPFO order is 3.58,
    by a root search on the model's orders."""
    b = bearing("6206")

    def excess(alpha):
        return bearing_frequencies(b, 1.0, contact_angle=alpha).orders.bpfo - MEASURED_ORDER

    return brentq(excess, 0.0, 1.5, xtol=1e-12)


def _true_speed() -> float:
    """Ex 6: the shaft speed (rad/s) that puts the BPFO of the 6206 at α = 0.2 rad on the
    line the thesis measured, 3.58 × the 1200 rpm read by the tachometer."""
    b = bearing("6206")
    line_hz = MEASURED_ORDER * units.rad_s_to_hz(units.rpm(1200.0))

    def excess(speed):
        return bearing_frequencies(b, speed).bpfo - line_hz

    return brentq(excess, units.rpm(600.0), units.rpm(2400.0), xtol=1e-10)


_CWRU = bearing_frequencies(bearing("6205"), units.rpm(1797.0))

EXERCISES = (
    Choice("02.1", "which defect?",
           options={"a": "the outer race", "b": "the inner race", "c": "a ball",
                    "d": "the cage"},
           correct="b",
           why={"a": f"An outer-race defect rings at BPFO = {_CWRU.bpfo:.0f} Hz, and a fixed "
                     "outer race sits in the load zone all the time, so it has no sidebands.",
                "b": f"BPFI is {_CWRU.bpfi:.1f} Hz, and sidebands at ± f_r = "
                     f"{_CWRU.inner_hz:.1f} Hz are the inner race carrying the defect through "
                     "the load zone once per shaft turn.",
                "c": f"A ball spall strikes at 2×BSF = {_CWRU.bsf2:.0f} Hz with sidebands at "
                     f"± FTF = {_CWRU.ftf:.0f} Hz, not at ± f_r.",
                "d": f"The cage turns at FTF = {_CWRU.ftf:.0f} Hz; a cage fault shows at FTF "
                     "and its low harmonics, far below the peak."}),
    Numeric("02.2", "the ball centre's speed", _ball_centre_speed,
            asked="(the ball centre's speed v_c in m/s, the cage frequency FTF in Hz)",
            rtol=0.005, why_rtol="0.5 %: closed forms from the catalogue dimensions, kept to "
                                 "three significant digits",
            hint="the inner contact lies ½(d_m − D cos α) from the axis; with the outer "
                 "contact at rest the ball centre moves at half the inner contact's speed, "
                 "and the cage turns once for every π·d_m the centre travels"),
    Choice("02.3", "a wheel hub",
           options={"a": "FTF", "b": "BPFO", "c": "BPFI", "d": "2×BSF"},
           correct="c",
           why={"a": "FTF is |f_c| itself, the cage's speed: the balls pass a fixed point Z "
                     "times as often.",
                "b": "BPFO = Z|f_c − f_o| counts the balls passing a point of the turning outer "
                     "ring; it equals Z|f_c| only when the outer ring stands still.",
                "c": "With f_i = 0, BPFI = Z|f_i − f_c| = Z|f_c|: the fixed inner ring is the "
                     "part the load stands still with.",
                "d": "2×BSF is the ball spin's impact rate; it depends on d_m/D, not on Z, "
                     "and counts no passing balls."}),
    Numeric("02.4", "an idler pulley", _idler_lines,
            asked="(BPFO − f_o, BPFO, BPFO + f_o) of the outer-race defect, in Hz",
            rtol=0.005, why_rtol="0.5 %: closed forms, kept to three or four significant "
                                 "digits",
            hint="BPFO depends only on the rings' relative speed |f_i − f_o|; which ring "
                 "carries an outer-race defect through a load fixed in space, and how often?"),
    Numeric("02.5", "contact angle from a measured order", _contact_angle_for_order,
            asked="the contact angle α, in rad", rtol=0.01,
            why_rtol="1 %: α is steep in the order here (about 3 rad per unit of order), so "
                     "γ must be kept to four digits",
            hint="the BPFO order with the outer ring fixed is (Z/2)(1 − γ), γ = D cos α / d_m; "
                 "solve for γ first, then for α in radians",
            kind="inverse"),
    Numeric("02.6", "a tachometer reading low", _true_speed,
            asked="the true shaft speed, in rad/s", rtol=0.001,
            why_rtol="0.1 %: the true speed differs from the reading by only about 1 %, so "
                     "the kinematic order must not be rounded to the thesis's 3.55",
            hint="the BPFO line's frequency is the order at α = 0.2 rad times the true shaft "
                 "speed in Hz; the line sits at 3.58 times the speed read",
            kind="inverse", display_unit="rpm", display_scale=30 / math.pi),
    Open("02.7", "telling the explanations apart", points=(
        "A speed error scales every line by the same factor: the 1× shaft line moves with the "
        "defect lines and every ratio between them (BPFI/BPFO, BPFO/FTF) stays that of "
        "α = 0.2 rad.",
        "A larger contact angle lowers γ = D cos α / d_m: the BPFO order rises and the BPFI "
        "order falls by as much (BPFO + BPFI = Z·f_r), so BPFI's order or the ratio "
        "BPFI/BPFO separates it from a speed error.",
        "Cage slip lowers FTF, BPFO and BSF below their kinematic values and raises BPFI, so "
        "it cannot explain a BPFO order above the kinematic one.",
        "The hypotheses differ by about a tenth of an order in BPFI, a hertz or two at 20 Hz: "
        "the spectrum (record length) or the order map must resolve that.",
        "Independent evidence helps: the 1× line read from the same spectrum, a second speed "
        "sensor, or whether the rig's bearings carried an axial load.",
    )),
)
