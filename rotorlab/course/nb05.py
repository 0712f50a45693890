"""Exercises of notebook 05, gyroscopic effects: their reference answers, from rotorlab.

The reference answers solve rotorlab's own models (the overhung-disc quartic,
:class:`~rotorlab.rotor.jeffcott.OverhungDisc`, and the finite-element overhung rotor of
:func:`rotorlab.examples.overhung_rotor`) by root finding, not the closed forms a student
derives, so a right answer agrees with the physics by two routes.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from .. import examples, units
from ..linear import campbell
from ..rotor import Disc
from ._exercise import Choice, Numeric, Open

#: rad/s → rpm, to show speeds as the notebook prints them
_RPM = 30.0 / math.pi


def _forward_critical(disc_model) -> float:
    """The lowest forward 1× critical speed of an overhung disc, rad/s: where the lowest
    forward root of its quartic meets the speed (it starts above and ends below 1×)."""
    return brentq(lambda s: disc_model.frequencies(s)[0][0] - s, 1.0, 1e5, xtol=1e-9)


def _thesis_synchronous() -> tuple[float, float]:
    """Ex 1: the Ø250 × 20 mm steel disc on a massless Ø30 mm cantilever 300 mm long: the
    lowest forward 1× critical speed with its Iₚ and with Iₚ set to zero, rad/s."""
    thin = examples.overhung_disc(length=0.3, diameter=0.03, disc_diameter=0.25,
                                  disc_width=0.02)
    return _forward_critical(thin), _forward_critical(replace(thin, polar_inertia=0.0))


def _drum_width() -> float:
    """Ex 3: the width of a solid Ø250 mm steel cylinder whose Iₚ equals its I_d, m."""
    def excess(w):
        return Disc.from_geometry(0, 0.25, w, 0.0, examples.BENCH_STEEL).inertia_ratio - 1.0

    return brentq(excess, 1e-3, 1.0, xtol=1e-12)


def _soft_conical_pair() -> tuple[float, float]:
    """Ex 4: the example overhung rotor on undamped bearings of 1e6 N/m at 25 000 rpm: the
    backward and forward frequency of its second pair of modes (tracked from rest), Hz."""
    soft = examples.overhung_rotor(bearing_stiffness=1e6, bearing_damping=0.0)
    result = campbell(soft, units.rpm(np.linspace(0.0, 25000.0, 101)), 4)
    backward, forward = np.sort(result.frequencies_hz[-1, 2:4])
    return float(backward), float(forward)


def _cantilever_diameter() -> float:
    """Ex 5: the smallest shaft diameter that puts the forward 1× critical speed of the
    Ø250 × 20 mm disc on a 300 mm massless steel cantilever at 1.5 × 3000 rpm, m."""
    target = 1.5 * units.rpm(3000.0)

    def margin(d):
        return _forward_critical(examples.overhung_disc(length=0.3, diameter=d)) - target

    return brentq(margin, 0.01, 0.1, xtol=1e-12)


EXERCISES = (
    Numeric("05.1", "the thesis's synchronous equations", _thesis_synchronous,
            asked="(with Ip, without Ip): the lowest forward 1× critical speed of the thin "
                  "disc on the 300 mm cantilever, in rad/s",
            rtol=0.01,
            why_rtol="1 %: the closed form is exact; the tolerance allows speeds rounded to "
                     "three significant figures and the inertias read from a printout",
            hint="set ω = Ω in the quartic (§1.5): a quadratic in Ω²; with Ip = 0 the moment "
                 "is −I_d Ω² ψ. Take the smallest positive root and keep Ω in rad/s",
            display_unit="rpm", display_scale=_RPM),
    Choice("05.2", "switching the gyroscopic moments off",
           options={
               "a": "Every branch becomes flat; each pair stays one frequency, and its 1× "
                    "critical speed lies between the backward and the forward critical speed "
                    "of the spinning rotor.",
               "b": "The branches still split, but less, because the shaft's own elements "
                    "keep their gyroscopic terms.",
               "c": "The forward branches stay as they were and the backward ones disappear.",
               "d": "All frequencies fall with the speed, because the centrifugal softening "
                    "of the spinning shaft remains.",
           },
           correct="a",
           why={
               "a": "Without G the undamped matrices M and K do not depend on Ω, so nothing "
                    "tells the two senses of whirl apart: the pairs stay degenerate and flat, "
                    "and the crossing with 1× falls between the split ones.",
               "b": "gyroscopic=False drops the whole G, the shaft elements' share (ρJ = 2ρI) "
                    "as well as the disc's Iₚ, so nothing splits.",
               "c": "A whirl needs both senses: without G each pair is degenerate, and any "
                    "combination of its two modes (forward, backward, planar) is a mode.",
               "d": "rotorlab's shaft model has no speed-dependent stiffness; the speed enters "
                    "only through ΩG, so without G the frequencies are flat (the bearing "
                    "damping shifts them by a hair).",
           }),
    Numeric("05.3", "when a disc becomes a drum", _drum_width,
            asked="the width w at which the Ø250 mm solid disc has Ip = Id, in m",
            rtol=0.01,
            why_rtol="1 %: the width to about 2 mm, which places the threshold well enough "
                     "for the sweep of the rotor's widths that follows",
            hint="Ip = mD²/8 and Id = Ip/2 + mw²/12 for a solid cylinder; the mass cancels",
            kind="inverse", display_unit="mm", display_scale=1e3),
    Numeric("05.4", "soft bearings", _soft_conical_pair,
            asked="(backward, forward): the frequencies of the second pair of modes at "
                  "25 000 rpm on undamped 1e6 N/m bearings, in Hz",
            rtol=0.01,
            why_rtol="1 %: the same finite-element model; the tolerance allows three "
                     "significant figures and a different grid of speeds",
            hint="examples.overhung_rotor(bearing_stiffness=1e6, bearing_damping=0.0); follow "
                 "the pairs from rest with rl.campbell, since at speed the branches of "
                 "different pairs may change order; frequencies in Hz, not rad/s",
            display_unit="Hz"),
    Numeric("05.5", "sizing an overhung shaft", _cantilever_diameter,
            asked="the smallest shaft diameter d, in m",
            rtol=0.01,
            why_rtol="1 %: the diameter to a few tenths of a millimetre, before it is rounded "
                     "up to a standard size",
            hint="the forward 1× critical of the quartic (ω = Ω) must equal 1.5 × the running "
                 "speed; EI = Eπd⁴/64 with the notebook's steel, and solve for d with a root "
                 "finder (the quadratic in Ω² has Ip − Id ≠ 0)",
            kind="design", display_unit="mm", display_scale=1e3),
    Open("05.6", "what the thesis measured",
         points=(
             "The split comes from the term IpΩω, which acts on the disc's tilt: a mode in "
             "which the disc tilts strongly (the conical, 2nd bending pair of the rig) splits "
             "much more than one in which it mostly translates (the 1st bending pair).",
             "How much the disc tilts in a mode is read from the mode shape (the slope at the "
             "disc, the r± of the disc node), not from the frequency alone.",
             "The size of Ip against the mode's own inertia matters, and Ip/Id decides "
             "whether the forward branch can meet 1× once or twice.",
             "Forward branches rise and backward ones fall; an unbalance excites only the "
             "forward crossing in an isotropic rotor, so a run-up shows the backward branch "
             "only where the supports are anisotropic or another excitation acts.",
             "To make the 1st pair split more: overhang the disc, move it away from a place "
             "of zero slope, use a thinner and larger disc, or make the bearings' tilt "
             "restraint softer; say which of these the rig allows.",
             "The measured split is limited by what the spectra resolve, and the numerical "
             "model's split depends on the bearing stiffness it uses.",
         )),
)
