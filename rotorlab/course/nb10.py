"""Exercises of notebook 10, the capstone: the thesis's method on its rig (model, predict,
compare, update, predict again), their reference answers, from rotorlab.

The data are the rig's (:mod:`rotorlab.rig`): its dimensions, the starting guess
:data:`~rotorlab.rig.RIG_PARAMETERS`, the measured frequencies of thesis Table 6.1, and the
updated parameters :data:`~rotorlab.rig.RIG_FITTED`. Only 10.5 runs a fit (a few seconds,
once); the others are modal analyses of the linear model.
"""

from __future__ import annotations

import numpy as np

from .. import units
from ._exercise import Choice, Numeric, Open

#: the bending modes among thesis Table 6.1's five (THESIS_MODES without the torsion)
_BENDING = (0, 1, 3, 4)
#: the run-up range of the thesis, rpm
_TOP_RPM = 1200.0


def _assembled() -> tuple[float, float]:
    """10.1: the first horizontal and first vertical bending frequency at rest of the improved
    rig at its starting guess (the model the student assembles), Hz."""
    from ..rig import thesis_rig_frequencies

    f = thesis_rig_frequencies("improved")
    return float(f[0]), float(f[1])


def _first_bending() -> tuple[float, float, float, float]:
    """10.2: the first bending frequency of the cylindrical- and of the spherical-joint rig
    (a double frequency each), and the first horizontal and vertical one of the ball-bearing
    rig at the starting tilt stiffness, Hz."""
    from ..rig import thesis_rig_frequencies

    cylindrical = thesis_rig_frequencies("cylindrical")
    spherical = thesis_rig_frequencies("spherical")
    ball = thesis_rig_frequencies("ball-bearing")
    return float(cylindrical[0]), float(spherical[0]), float(ball[0]), float(ball[1])


def _worst_errors() -> tuple[float, ...]:
    """10.3: the largest |f/f_measured − 1| over the four bending modes of each support model
    (cylindrical, spherical, ball-bearing, improved at its starting guess), fractions."""
    from ..rig import RIG_VARIANTS, THESIS_FREQUENCIES, thesis_rig_frequencies

    measured = np.asarray(THESIS_FREQUENCIES["measured"])[list(_BENDING)]
    return tuple(float(np.max(np.abs(thesis_rig_frequencies(variant)[list(_BENDING)]
                                     / measured - 1.0)))
                 for variant in RIG_VARIANTS)


def _fitted() -> tuple[float, float, float]:
    """10.5: the vertical housing stiffness (N/m), the belt stiffness (N/m) and the bearings'
    tilt stiffness (N·m/rad) the update finds from RIG_PARAMETERS within RIG_BOUNDS."""
    from ..rig import fit_thesis_rig

    p = fit_thesis_rig().parameters
    return float(p["housing_ky"]), float(p["belt_stiffness"]), float(p["tilt_stiffness"])


def _belt_criticals() -> tuple[float, ...]:
    """10.7: the speeds in 0–1200 rpm at which the belt order (RIG_BELT_RATIO ×) crosses the
    four lowest lateral modes of the updated rig (RIG_FITTED), rad/s, ascending."""
    from ..linear import campbell
    from ..rig import RIG_BELT_RATIO, RIG_FITTED, thesis_rig

    rotor, _, _ = thesis_rig("improved", **RIG_FITTED)
    cb = campbell(rotor, units.rpm(np.linspace(0.0, _TOP_RPM, 61)), 4, orders=(RIG_BELT_RATIO,))
    return tuple(sorted(float(c.speed) for c in cb.critical_speeds))


EXERCISES = (
    Numeric("10.1", "the model, assembled", _assembled,
            asked="the first horizontal and first vertical bending frequency of your assembled "
                  "rig at rest, (f_1H, f_1V) in Hz",
            rtol=0.005, why_rtol="0.5 %: frequencies read to a tenth of a hertz; the same "
                                 "model assembled from the same parts gives the same numbers "
                                 "to ten digits, and a missing part (the pulley, the belt, "
                                 "the housings) moves them by several per cent",
            hint="the rig has the pulley (a Disc at node 0) and the belt with its pull at node "
                 "0, one Housing under both BallBearingSupport (6206) at nodes 5 and 10, the "
                 "disc at node 20, all at rig.RIG_PARAMETERS; linearise with "
                 "rl.linearise_ball_bearings before rl.modal; compare with "
                 "rig.thesis_rig('improved')",
            display_unit="Hz"),
    Numeric("10.2", "the predictions", _first_bending,
            asked="the first bending frequency of the cylindrical- and of the spherical-joint "
                  "rig, and the first horizontal and first vertical one of the ball-bearing rig, "
                  "(f_cyl, f_sph, f_bb,H, f_bb,V) in Hz",
            rtol=0.005, why_rtol="0.5 %: frequencies read to a tenth of a hertz",
            hint="rig.thesis_rig(variant) for 'cylindrical', 'spherical', 'ball-bearing' at "
                 "their defaults; a joint rig's first pair is one double frequency; sort the "
                 "ball-bearing rig's modes into horizontal and vertical with "
                 "bending_frequencies, horizontal first",
            display_unit="Hz"),
    Numeric("10.3", "how far off?", _worst_errors,
            asked="the largest |f/f_measured − 1| over the four bending modes of the "
                  "cylindrical, spherical, ball-bearing and improved (starting guess) models, "
                  "as fractions (0.01 = 1 %)",
            rtol=0.02, why_rtol="2 %: errors read to a tenth of a percentage point on the "
                                "smallest of them, a few per cent",
            hint="compare mode with mode: 1st H, 1st V, 2nd H, 2nd V against the measured "
                 "27.21, 31.35, 169.27 and 174.48 Hz (the torsion is no bending mode); relative "
                 "errors, not hertz; the improved model at rig.RIG_PARAMETERS",
            display_unit="%", display_scale=100.0),
    Choice(
        "10.4", "which model predicts better, and why",
        options={
            "a": "The ball-bearing model: its supports are the loaded balls' Hertz springs, "
                 "softer than any joint, and the narrow load zone under the rotor's weight makes "
                 "them stiffer vertically than horizontally, as the measured pairs are.",
            "b": "The improved model: it holds the most physics (housings, pulley, belt).",
            "c": "The spherical-joint model: a model that is too stiff errs on the safe side.",
            "d": "None of them: a model can only be judged after it has been updated.",
        },
        correct="a",
        why={
            "a": "Its worst bending error is a few per cent against tens of per cent for the "
                 "joints. A joint is a rigid constraint, and constraints only raise "
                 "frequencies (notebook 06 §1.1); a ball bearing with clearance is also softer "
                 "across its load than along it, so its first horizontal mode lies below its "
                 "vertical one, as measured.",
            "b": "Physics with guessed parameters is only as good as the guesses: at "
                 "RIG_PARAMETERS the improved model misses the first horizontal mode by more "
                 "than a third. Its extra parameters pay off only once they are updated.",
            "c": "A model that is too stiff puts the critical speeds too high, and a machine "
                 "designed on them may run into a resonance: no direction of a frequency error "
                 "is safe.",
            "d": "A prediction made before the comparison is exactly what tests a model; after "
                 "updating, agreement on the fitted modes is what the fit was made to give and "
                 "proves little.",
        },
    ),
    Numeric("10.5", "updating the rig", _fitted,
            asked="the fitted vertical housing stiffness, belt stiffness and tilt stiffness, "
                  "(housing_ky in N/m, belt_stiffness in N/m, tilt_stiffness in N·m/rad)",
            rtol=0.03, why_rtol="3 %: an optimiser stops where the residuals no longer fall; "
                                "where exactly moves with its start and with the BLAS kernel "
                                "in the last digits, and two significant digits are within "
                                "3 %",
            hint="rig.fit_thesis_rig() starts from rig.RIG_PARAMETERS within rig.RIG_BOUNDS; "
                 "its .parameters are a dict by name, in SI units",
            kind="inverse"),
    Choice(
        "10.6", "what the fit cannot see",
        options={
            "a": "housing_kx, the horizontal housing stiffness",
            "b": "housing_ky, the vertical housing stiffness",
            "c": "belt_stiffness, the belt's stiffness",
            "d": "tilt_stiffness, the bearings' tilt (bushing) stiffness",
        },
        correct="a",
        why={
            "a": "It ends on its upper bound and its sensitivity column is all but zero: in "
                 "series with the bearings' much softer horizontal stiffness any stiff housing "
                 "is rigid, so the frequencies say only 'stiff, at least about 1e8 N/m' "
                 "(notebook 06, exercise 5). Its fitted value is the bound, not a measurement.",
            "b": "It moves the vertical modes (sensitivities of a few hundredths) and ends "
                 "inside its bounds: weakly identified, with a wide uncertainty, but seen.",
            "c": "The torsional mode feels it (the largest entry of the torsion's row): that "
                 "one measured frequency pins it, though on that one mode alone.",
            "d": "It moves the first horizontal mode more than any other parameter moves any "
                 "mode: the best identified of the four.",
        },
    ),
    Numeric("10.7", "the belt's critical speeds", _belt_criticals,
            asked="the speeds in 0–1200 rpm at which the belt order crosses the four lowest "
                  "lateral modes of the updated rig, ascending, in rad/s",
            rtol=0.01, close_rtol=0.02,
            why_rtol="1 %: the crossings read from a Campbell diagram to a few rpm; the "
                     "frequencies at rest divided by the order miss the second pair's by "
                     "several per cent, since its modes move with speed",
            hint="rl.campbell(rotor, speeds, 4, orders=(rig.RIG_BELT_RATIO,)) of "
                 "rig.thesis_rig('improved', **rig.RIG_FITTED) over 0–1200 rpm in rad/s; the "
                 "gyroscopic moment moves the second bending pair with speed, so the "
                 "frequencies at rest are not enough",
            display_unit="rpm", display_scale=30 / np.pi),
    Open(
        "10.8", "what a modal test would add",
        points=(
            "A hammer test gives frequency response functions, not only peaks: mode shapes "
            "(so model and test modes are paired by their shapes, with a MAC, not by their "
            "order), damping ratios (the model assumes 2 % for the housings) and amplitudes, "
            "which scale with mass and stiffness separately.",
            "A receptance measured on a housing sees its stiffness directly (thesis §5.2): it "
            "could pin housing_kx, which the five frequencies cannot, and check housing_ky.",
            "More measured quantities than parameters let some be held back: fit on some, "
            "predict the others, and the held-back ones test the model.",
            "A test at rest does not see what speed changes: gyroscopic splitting, the "
            "bearings' loads with the belt running, the 11× forcing; a run-up tests those.",
            "The test's own limits: accelerometer mass, the hammer's force level against the "
            "clearance's nonlinearity, the rig's boundary (belt tension, motor) as in "
            "operation.",
        ),
    ),
)
