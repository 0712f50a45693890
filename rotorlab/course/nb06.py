"""Exercises of notebook 06, the support models of the thesis rig: their reference answers,
from rotorlab."""

from __future__ import annotations

from .. import units
from ._exercise import Choice, Numeric, Open

#: the pinned horizontal housing of exercise 06.5, N/m, and its bounds
_PINNED_KX = 1e8
_PINNED_BOUNDS = (0.99e8, 1.01e8)


def _first_bending(rotor) -> tuple[float, float]:
    """First horizontal and first vertical bending frequency of a rotor at rest, Hz."""
    from ..linear import modal
    from ..linear.updating import bending_frequencies

    horizontal, vertical = bending_frequencies(modal(rotor, 0.0, n_modes=12))
    return float(horizontal[0]), float(vertical[0])


def _clearance_80() -> tuple[float, float]:
    """Ex 2: the first horizontal and vertical bending frequencies of the ball-bearing rig
    with 80 µm diametral clearance, Hz."""
    from ..rig import thesis_rig

    rotor, _, _ = thesis_rig("ball-bearing", clearance=80e-6)
    return _first_bending(rotor)


def _pair_growth() -> tuple[float, float]:
    """Ex 3: how much the split of the first bending pair (higher minus lower frequency)
    grows from rest to 1500 rpm, for the spherical-joint rig and the updated rig, Hz."""
    from ..linear import modal
    from ..rig import RIG_FITTED, thesis_rig

    growth = []
    for variant, parameters in (("spherical", {}), ("improved", RIG_FITTED)):
        rotor, _, _ = thesis_rig(variant, **parameters)
        split = []
        for speed in (0.0, units.rpm(1500.0)):
            f = modal(rotor, speed, n_modes=4).frequencies_hz
            split.append(f[1] - f[0])
        growth.append(float(split[1] - split[0]))
    return tuple(growth)


def _clearance_for_measured() -> float:
    """Ex 4: the diametral clearance of both 6206 bearings that puts the ball-bearing rig's
    first horizontal bending mode at the measured one (thesis Table 6.1), m."""
    from scipy.optimize import brentq

    from ..rig import THESIS_FREQUENCIES, thesis_rig

    target = THESIS_FREQUENCIES["measured"][0]

    def miss(clearance):
        rotor, _, _ = thesis_rig("ball-bearing", clearance=clearance)
        return _first_bending(rotor)[0] - target

    return brentq(miss, 0.0, 40e-6, xtol=1e-10)


def _pinned_refit() -> float:
    """Ex 5: the largest relative residual of the fit with the horizontal housing pinned
    near 1e8 N/m (a fraction)."""
    import numpy as np

    from ..rig import RIG_BOUNDS, RIG_PARAMETERS, fit_thesis_rig

    fit = fit_thesis_rig(initial=dict(RIG_PARAMETERS, housing_kx=_PINNED_KX),
                         bounds=dict(RIG_BOUNDS, housing_kx=_PINNED_BOUNDS))
    return float(np.max(np.abs(fit.errors_percent)) / 100.0)


EXERCISES = (
    Choice(
        "06.1", "why horizontal is softer",
        options={
            "a": "The rotor's weight loads each bearing vertically; with clearance only the "
                 "few balls near the load line carry it, and they push along the load.",
            "b": "Gravity bends the shaft down, and a pre-bent shaft is softer horizontally.",
            "c": "The disc's gyroscopic moment splits the pair into a lower and a higher mode.",
            "d": "The belt pulls the shaft down and stiffens the vertical direction.",
        },
        correct="a",
        why={
            "a": "Each loaded ball adds (3/2)Kδ^½ cos²ψ to the stiffness along the load and "
                 "(3/2)Kδ^½ sin²ψ across it; in a narrow load zone cos²ψ ≈ 1 and sin²ψ ≈ 0 "
                 "(§1.2), so the bearing is several times stiffer vertically.",
            "b": "The shaft is round and linearly elastic: its bending stiffness is the same "
                 "in every direction, and a static sag does not change it.",
            "c": "The split is there at 0 rpm, where there is no gyroscopic coupling; "
                 "gyroscopic splitting separates forward from backward whirl, not horizontal "
                 "from vertical.",
            "d": "The ball-bearing variant has no pulley and no belt; they come only with the "
                 "improved model.",
        },
    ),
    Numeric("06.2", "the clearance", _clearance_80,
            asked="the first horizontal and the first vertical bending frequency with 80 µm "
                  "clearance, (f_H, f_V) in Hz",
            rtol=0.01, why_rtol="1 %: the static solution and the modes are exact to far "
                                "better; 1 % leaves room for frequencies read to a few tenths "
                                "of a hertz",
            hint="rig.thesis_rig('ball-bearing', clearance=...) takes the diametral clearance "
                 "in m; sort the modes into horizontal and vertical with "
                 "rl.linear.updating.bending_frequencies; horizontal first",
            display_unit="Hz"),
    Numeric("06.3", "joints at the speed of the rig", _pair_growth,
            asked="how much the split of the first bending pair (higher minus lower "
                  "frequency) grows from 0 to 1500 rpm, (spherical joints, updated rig) in Hz",
            rtol=0.03, why_rtol="3 %: the growth is a difference of two frequencies over ten "
                                "times larger, so a few hundredths of a hertz rounded in each "
                                "are a few per cent of it",
            hint="the split at a speed is the second-lowest minus the lowest frequency of "
                 "rl.modal(rotor, speed, n_modes=4); the speed in rad/s (rl.rpm); the updated "
                 "rig uses rig.RIG_FITTED; subtract the split at rest",
            display_unit="Hz"),
    Numeric("06.4", "updating by hand: the clearance", _clearance_for_measured,
            asked="the diametral clearance P_d of both bearings that gives the measured first "
                  "horizontal bending frequency, in m",
            rtol=0.05, why_rtol="5 %: near the answer f_H falls only by about 0.08 % per % of "
                                "clearance, so a clearance 5 % off still gives f_H within "
                                "0.1 Hz of the measured frequency",
            hint="rig.thesis_rig('ball-bearing', clearance=...) in m; f_H falls as the "
                 "clearance grows, so bracket the root of f_H(P_d) − 27.21 Hz between 0 and "
                 "the C3 clearance, e.g. with scipy.optimize.brentq",
            kind="inverse", display_unit="µm", display_scale=1e6),
    Numeric("06.5", "what the measurements can see", _pinned_refit,
            asked="the largest |relative residual| of the five modes with housing_kx pinned "
                  "near 1e8 N/m, as a fraction (0.01 = 1 %)",
            rtol=0.03, why_rtol="3 % of the residual: an optimiser's end point moves with its "
                                "start and its BLAS kernel in the last digits, and a residual "
                                "read to 0.05 percentage points is 3 % of it",
            hint="rig.fit_thesis_rig(initial=..., bounds=...) with housing_kx's bounds "
                 "(0.99e8, 1.01e8) and its start 1e8; errors_percent are in %, the answer a "
                 "fraction",
            display_unit="%", display_scale=100.0),
    Open(
        "06.6", "a prediction instead of a fit",
        points=(
            "The bending modes barely feel the belt (its sensitivity column holds only a few "
            "hundredths, through the load split between the bearings), so without the torsion "
            "the fit cannot identify the belt stiffness.",
            "Where the belt ends then depends on the start: near the starting guess or on a "
            "bound. Fits with equally small bending residuals predict torsional frequencies "
            "far apart.",
            "A good fit is no validation: small residuals on the fitted modes say nothing about "
            "a quantity that depends on an unidentified parameter.",
            "The sensitivity matrix shows this before any fit is run: a parameter whose column "
            "is near zero for the data used is not identified by them.",
            "The remedy is a measurement that sees the parameter: the torsional mode itself, or "
            "a static test of the belt's stiffness.",
        ),
    ),
)
