"""Exercises of notebook 01, Hertz contact: their reference answers, from rotorlab."""

from __future__ import annotations

import math
from dataclasses import replace

from .. import units
from ..bearing import bearing, effective_modulus, hertz_contact, point_contact
from ._exercise import Choice, Numeric, Open

#: Table 4.7 of the thesis: the inner contact's constant of the 6206, N/mm^1.5 (data)
THESIS_K_INNER = 9.2201e5
#: ISO 76: the contact pressure that defines the basic static load rating C0, Pa
ISO76_PRESSURE = 4200e6


def _open_groove() -> tuple[float, float]:
    """Ex 1: the 6206 with both grooves opened to the conformity f = r/D = 0.54: the inner
    contact's K (N/m^1.5) and its maximum pressure under a 200 N ball load (Pa), exact."""
    b = bearing("6206")
    r = 0.54 * b.ball_diameter
    contact = hertz_contact(replace(b, inner_groove_radius=r, outer_groove_radius=r), "inner")
    return contact.stiffness, contact.under_load(200.0).max_pressure


def _ball_on_flat() -> float:
    """Ex 2: a steel ball of 10 mm diameter on a flat plate of the same steel (E = 200 GPa,
    ν = 0.29): K of W = K δ^1.5, N/m^1.5 (the reduced radii are both the ball's radius)."""
    r = 5e-3
    return point_contact(Rx=r, Ry=r, effective_modulus=effective_modulus(200e9, 0.29)).stiffness


def _table_47_modulus() -> tuple[float, float]:
    """Ex 4: the contact modulus E′ that makes the Brewe–Hamrock K of the 6206's inner contact
    equal Table 4.7 (K ∝ E′), and the Young's modulus E = E′(1 − ν²) it means for ν = 0.29,
    both in Pa."""
    contact = hertz_contact(bearing("6206"), "inner", method="brewe-hamrock")
    e_table = contact.effective_modulus * THESIS_K_INNER / (
        contact.stiffness * units.N_PER_M15_TO_N_PER_MM15)
    return e_table, e_table * (1 - 0.29**2)


def _static_rating() -> tuple[float, float]:
    """Ex 5: the ball load that raises p₀ at the 6206's inner contact to 4200 MPa (ISO 76),
    and the radial bearing load Stribeck's rule Q = 5 F_r / (Z cos α) gives for it, in N."""
    b = bearing("6206")
    contact = hertz_contact(b, "inner")
    p_1n = contact.under_load(1.0).max_pressure  # p₀ ∝ W^(1/3)
    q_max = (ISO76_PRESSURE / p_1n) ** 3
    return q_max, q_max * b.n_balls * math.cos(b.contact_angle) / 5.0


EXERCISES = (
    Numeric("01.1", "opening the groove", _open_groove,
            asked="(K, p0): the inner contact's K in N/m^1.5 and its maximum pressure under "
                  "200 N in Pa, for f = 0.54, exact solution",
            rtol=0.005,
            why_rtol="0.5 %: three significant digits (the Brewe–Hamrock fits are within "
                     "0.2 % of the exact solution here, so either is right)",
            hint="build the bearing with rl.bearing('6206', inner_groove_radius=r, "
                 "outer_groove_radius=r) with r = f·D; K is in N/m^1.5 (not N/mm^1.5), the "
                 "pressure in Pa"),
    Numeric("01.2", "a ball on a flat plate", _ball_on_flat,
            asked="K of W = K δ^1.5 for the 10 mm ball on the flat, in N/m^1.5",
            rtol=0.005,
            why_rtol="0.5 %: the closed form is exact for a sphere on a flat; the tolerance "
                     "allows E′ or √r rounded to three digits",
            hint="a flat has no curvature, so both reduced radii are the ball's radius (not "
                 "its diameter); Hertz's K = (4/3) E* √r with E* = E′/2 = E / (2(1 − ν²))"),
    Choice("01.3", "one ball between two races",
           options={
               "a": "K = K_i + K_o: the two contacts share the load like parallel springs",
               "b": "K is smaller than both K_i and K_o",
               "c": "K lies between K_i and K_o, near their mean",
               "d": "K = K_i, because the inner contact is the softer one and sets the "
                    "stiffness",
           },
           correct="b",
           why={
               "a": "the two contacts are not side by side: each carries the whole ball "
                    "load, so they are in series and their approaches add (the thesis's "
                    "'summation' is a misprint, errata E6).",
               "b": "in series the approaches add, δ = (W/K_i)^(2/3) + (W/K_o)^(2/3), so the "
                    "ball is softer than either contact alone: "
                    "K = (K_i^(−2/3) + K_o^(−2/3))^(−3/2).",
               "c": "a mean would hold if one of the contacts could be bypassed; the load "
                    "passes through both, and each adds its own approach.",
               "d": "the softer contact dominates, but the outer contact still adds its "
                    "approach, so K is below K_i too (by a large fraction when K_i ≈ K_o).",
           }),
    Numeric("01.4", "reverse-engineering Table 4.7", _table_47_modulus,
            asked="(E′, E): the contact modulus Table 4.7 used and the Young's modulus it "
                  "means for ν = 0.29, both in Pa",
            rtol=0.005,
            why_rtol="0.5 %: the inner and outer contacts give the same E′ to 2e-5; the "
                     "exact Hertz solution instead of the fits would be about 1.7 % off",
            hint="K is proportional to E′ and to nothing else that you change; Table 4.7 "
                 "was computed with the Brewe–Hamrock fits, in N/mm^1.5; for one material "
                 "E′ = E / (1 − ν²)",
            kind="inverse", display_unit="GPa", display_scale=1e-9),
    Numeric("01.5", "what load is too much?", _static_rating,
            asked="(Q_max, F_r): the ball load that raises p0 at the inner contact to "
                  "4200 MPa and the radial bearing load Stribeck's rule gives, both in N",
            rtol=0.01,
            why_rtol="1 %: Q ∝ p0³, so p0 rounded to 0.3 % is 1 % in the load",
            hint="p0 grows like W^(1/3): one call of under_load at any load gives the "
                 "factor; then F_r = Q_max·Z·cos α / 5",
            kind="inverse", display_unit="kN", display_scale=1e-3),
    Open("01.6", "why not a groove that fits the ball?",
         points=(
             "a closer groove (f → 0.5) makes R_y and the ellipse longer: K rises and p0 "
             "falls (exercise 01.1's numbers, in the other direction)",
             "on a long ellipse the points across the contact sit at different radii from "
             "the ball's axis of rotation, so they cannot all roll: differential (Heathcote) "
             "slip, friction, heat and wear grow with the length of the ellipse",
             "the groove radius must stay above D/2 with every tolerance of ball and groove "
             "and with the ring misaligned: a near-perfect fit would pinch the ball",
             "a lubricant film and the Hertz assumption of a contact small against the radii "
             "both need room; as f → 0.5 the contact is no longer small",
             "so f ≈ 0.52 is a compromise, often a little larger at the outer race, whose "
             "contact is the less stressed one",
         )),
)
