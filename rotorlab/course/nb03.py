"""Exercises of notebook 03, load distribution, load zone and stiffness: their reference
answers, from rotorlab."""

from __future__ import annotations

import math

from scipy import optimize

from ..bearing import bearing, contact_forces, load_distribution, varying_compliance
from ._exercise import Choice, Numeric, Open

DOWN = -0.5 * math.pi  # the load direction of every exercise: −y


def _stribeck_nine_balls() -> tuple[float, float]:
    """Ex 2: Z·Q_max/F_r of the 6206 at zero clearance under 1000 N, with a ball under the
    load and with two balls straddling it."""
    b = bearing("6206", clearance=0.0)
    pitch = 2 * math.pi / b.n_balls
    return tuple(b.n_balls * load_distribution(b, 1000.0, cage_angle=DOWN + offset)
                 .max_ball_load / 1000.0 for offset in (0.0, 0.5 * pitch))


def _load_of_a_displacement() -> tuple[float, float]:
    """Ex 3: the 6206 (C3) with its inner ring 30 µm straight down and a ball under the load:
    that ball's load and the radial load the balls then carry, N."""
    b = bearing("6206")
    force, _, _, loads, *_ = contact_forces(b, (0.0, -30e-6), DOWN)
    # ball 0 sits under the load; the balls push the ring up (+y) as hard as F_r pushes down
    return float(loads[0]), float(force[1])


def _varying_compliance_two_loads() -> tuple[float, float]:
    """Ex 4: the peak-to-peak of the ring's motion along the load over one pitch, 6206 (C3)
    under 200 N and under 1000 N, m."""
    b = bearing("6206")
    return tuple(varying_compliance(b, load).peak_to_peak for load in (200.0, 1000.0))


def _axial_contact_angles() -> tuple[float, float]:
    """Ex 5: the contact angle of the most loaded ball of the 6206 (C3) under 1000 N radial
    with 200 N and with 1000 N axial (cage angle 0), rad."""
    b = bearing("6206")
    angles = []
    for axial in (200.0, 1000.0):
        r = load_distribution(b, 1000.0, axial_load=axial)
        angles.append(float(r.contact_angles[r.loads.argmax()]))
    return tuple(angles)


def _preload_every_ball() -> float:
    """Ex 6: the largest diametral clearance (negative: a preload) at which all nine balls of
    the 6206 carry load under 1000 N with two balls straddling the load, m."""
    pitch = 2 * math.pi / 9

    def smallest_compression(clearance):
        b = bearing("6206", clearance=clearance)
        return load_distribution(b, 1000.0, cage_angle=DOWN + 0.5 * pitch).deflections.min()

    return optimize.brentq(smallest_compression, -30e-6, 0.0, xtol=1e-13)


def _quiet_clearance() -> float:
    """Ex 7: the clearance between 5 and 30 µm at which the 6206 under 200 N has (all but) no
    varying compliance: a ball under the load and two straddling it sit equally deep, m."""
    pitch = 2 * math.pi / 9

    def deeper_with_one_ball(clearance):
        b = bearing("6206", clearance=clearance)
        a, b_ = (load_distribution(b, 200.0, cage_angle=DOWN + offset).displacement[1]
                 for offset in (0.0, 0.5 * pitch))
        return a - b_

    return optimize.brentq(deeper_with_one_ball, 10e-6, 18e-6, xtol=1e-13)


EXERCISES = (
    Choice(
        "03.1", "why a perfect bearing shakes",
        options={
            "a": "The balls that carry the load, and where they sit, change as the cage turns, "
                 "so the ring's equilibrium and the bearing's stiffness repeat every ball "
                 "pitch.",
            "b": "The Hertz contact is nonlinear, Q = Kδ^1.5.",
            "c": "The cage is never perfectly balanced.",
            "d": "Only the clearance does it: with zero clearance or any preload the motion "
                 "vanishes.",
        },
        correct="a",
        why={
            "a": "The loaded geometry repeats every 2π/Z of cage rotation, Z times per cage "
                 "turn: the ring moves at Z·f_c, the varying compliance of thesis §3.1.2.1.",
            "b": "The nonlinearity sets each contact's stiffness, but with the balls frozen in "
                 "place a constant load gives a constant displacement; the motion comes from "
                 "the balls moving round.",
            "c": "An unbalanced cage would shake at the cage frequency f_c, once per cage "
                 "turn, not Z times; and in this model the cage carries no load at all.",
            "d": "At zero clearance and under a light preload the ball set still changes "
                 "over a pitch (§2.5 and §2.6): the variation shrinks as the preload loads "
                 "every ball more evenly, but it never becomes exactly zero.",
        },
    ),
    Numeric("03.2", "Stribeck with nine balls", _stribeck_nine_balls,
            asked="Z·Q_max/F_r with a ball under the load and with two balls straddling it, "
                  "dimensionless (two numbers)",
            rtol=0.01, why_rtol="1 %: a hand calculation with cosines to three or four "
                                "digits (the model at zero clearance is exact to rounding)",
            hint="at zero clearance δ_j = δ_0 cos ψ_j, so Q_j = Q_0 cos^1.5 ψ_j and F_r = "
                 "Σ Q_j cos ψ_j over the lower half; with two balls straddling, Q_max is "
                 "not Q_0"),
    Numeric("03.3", "the load a displacement carries", _load_of_a_displacement,
            asked="the load on the ball under the load and the radial load F_r the ring "
                  "carries, in N (two numbers)",
            rtol=0.01, why_rtol="1 %: K and the cosines to three or four digits",
            hint="the compression is δ_j = δ_r cos ψ_j − P_d/2 (ψ_j from the load line), "
                 "Q_j = K δ_j^1.5 for δ_j > 0 with K = rl.ball_stiffness(b), and F_r is the "
                 "sum of Q_j cos ψ_j; P_d is a diameter"),
    Numeric("03.4", "varying compliance at two loads", _varying_compliance_two_loads,
            asked="the peak-to-peak of the ring's motion along the load over one pitch under "
                  "200 N and under 1000 N, in m (two numbers)",
            rtol=0.02, why_rtol="2 %: near a dip the extremes fall between the symmetric "
                                "cage positions, so the value depends on the cage angles "
                                "sampled by up to 1 %",
            hint="rl.varying_compliance(b, load).peak_to_peak, with b the catalogue 6206; the "
                 "answer is in metres, not µm",
            display_unit="µm", display_scale=1e6),
    Numeric("03.5", "an axial load", _axial_contact_angles,
            asked="the contact angle of the most loaded ball under 200 N and under 1000 N of "
                  "axial load, in rad (two numbers)",
            rtol=0.01, why_rtol="1 %: the angle to three significant figures",
            hint="rl.load_distribution(b, 1000.0, axial_load=...) gives contact_angles and "
                 "loads; pick the angle of the ball with the largest load, in radians",
            display_unit="°", display_scale=180 / math.pi),
    Numeric("03.6", "a preload that loads every ball", _preload_every_ball,
            asked="the largest diametral clearance P_d at which every ball carries load, in m "
                  "(negative: a preload)",
            rtol=0.01, why_rtol="1 %: a root found to three significant figures",
            hint="the ball opposite the load is the last to lose contact: find the P_d at "
                 "which its compression is zero, by a root finder on "
                 "load_distribution(...).deflections.min() or from δ_r = −P_d/2 by hand",
            kind="inverse", display_unit="µm", display_scale=1e6),
    Numeric("03.7", "a clearance without varying compliance", _quiet_clearance,
            asked="the diametral clearance P_d between 5 and 30 µm at which the varying "
                  "compliance under 200 N all but vanishes, in m",
            rtol=0.03, why_rtol="3 %: a scan in steps of 0.5 µm finds the dip to a quarter "
                                "of a step, and the smallest peak-to-peak lies a few nm of "
                                "clearance from where the two symmetric positions are "
                                "equally deep",
            hint="the peak-to-peak is the difference in depth between a ball under the load "
                 "and two balls straddling it; scan rl.varying_compliance over the "
                 "clearance, or find where the two depths are equal",
            kind="design", display_unit="µm", display_scale=1e6),
    Open("03.8", "clearance or preload for the thesis rig", points=(
        "The varying compliance depends on the clearance and on the load non-monotonically: "
        "a clearance at a dip for one load (C3 at 1000 N) is far from it at another (200 N), "
        "so no clearance suits a rig whose load varies.",
        "The operating clearance is not the catalogue one: interference fits, the inner ring "
        "running warmer than the outer and wear change it by micrometres, enough to cross a "
        "dip.",
        "Clearance raises the largest ball load (Z·Q_max/F_r above 5) and so shortens the "
        "fatigue life; it also lowers and varies the stiffness, which moves the critical "
        "speeds.",
        "An axial preload (a wave spring, a matched pair) that is large next to the radial "
        "load engages every ball at a contact angle, so the variation all but vanishes and "
        "the bearing is stiffer and more nearly isotropic; a small one can make it worse "
        "(200 N axial under 1000 N radial).",
        "Preload has costs: it adds to every ball's load, friction and heat, and needs a "
        "spring or adjustment; too much shortens the life.",
        "Decide with numbers: sweep the varying compliance over the loads and the operating "
        "clearances expected, or measure the line at Z·f_c in the spectrum.",
    )),
)
