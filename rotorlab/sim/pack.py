"""Packing models into the named structures the kernels take (once per simulation).

numba compiles a kernel for the types of its structures' fields, so every field is given
the type :mod:`rotorlab.sim._params` declares: floats as ``float``, flags as ``bool``,
arrays as contiguous float64 (int64 for place codes). A field packed as an int would
compile the kernels again.
"""

from __future__ import annotations

import math

import numpy as np

from ..bearing.geometry import BallBearing
from ..bearing.hertz import ball_stiffness
from ..rotor.supports import Housing
from ._params import (
    BALL,
    INNER_RACE,
    OUTER_RACE,
    BearingParams,
    HousingParams,
    Journal,
    OrderForces,
    RaceProfile,
    RotorMatrices,
    ShaftMotion,
)
from .defects import Spall, Waviness
from .profiles import SpeedProfile

_PLACE_CODE = {"outer": OUTER_RACE, "inner": INNER_RACE, "ball": BALL}

#: the outer ring fixed: no housing
NO_HOUSING = HousingParams(False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def pack_housing(housing: Housing | None, load=(0.0, 0.0)) -> HousingParams:
    """The :class:`HousingParams` of the housing an outer ring sits in.

    Parameters
    ----------
    housing : Housing or None
        The housing (validated on construction), or None: the outer ring is fixed.
    load : sequence of 2 floats, optional
        Constant force on the housing (x, y), N (its weight in a rotor run); default (0, 0).
        Not checked.

    Returns
    -------
    HousingParams
        Its mass, stiffness, damping and load as floats; :data:`NO_HOUSING` for None.
    """
    if housing is None:
        return NO_HOUSING
    return HousingParams(True, float(housing.mass), float(housing.kxx), float(housing.kyy),
                         float(housing.cxx), float(housing.cyy), float(load[0]),
                         float(load[1]))


def pack_bearing(bearing: BallBearing, *, contact_damping: float, slip: float,
                 cage_angle: float, housing: HousingParams) -> BearingParams:
    """The :class:`BearingParams` of a ball bearing.

    The arguments are not checked: the simulations validate them first.

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    contact_damping : float
        Damping per loaded contact, N·s/m.
    slip : float
        Fraction by which the cage lags its no-slip speed (the simulations allow [0, 0.5)).
    cage_angle : float
        Cage angle at shaft angle θ = 0, rad.
    housing : HousingParams
        The housing of its outer ring (:func:`pack_housing`; :data:`NO_HOUSING`: fixed).

    Returns
    -------
    BearingParams
        Clearance, ball stiffness, damping, ball pitch, cage and ball-spin ratios (outer
        ring fixed, slip included), radii and housing.
    """
    gamma = bearing.diameter_ratio
    z = bearing.n_balls
    pitch = 2.0 * np.pi * np.arange(z) / z  # each ball's angle ahead of ball 0
    return BearingParams(
        half_clearance=0.5 * float(bearing.clearance),
        ball_stiffness=float(ball_stiffness(bearing)),
        contact_damping=float(contact_damping),
        pitch_cos=np.cos(pitch),
        pitch_sin=np.sin(pitch),
        cage_start=float(cage_angle),
        # cage and ball-spin angles per shaft angle, outer ring fixed; slip holds the cage back
        cage_ratio=float(0.5 * (1.0 - gamma) * (1.0 - slip)),
        spin_ratio=float(-bearing.pitch_diameter / (2 * bearing.ball_diameter)
                         * (1 - gamma**2) * (1.0 - slip)),
        ball_radius=0.5 * float(bearing.ball_diameter),
        inner_race_radius=0.5 * float(bearing.inner_race_diameter),
        outer_race_radius=0.5 * float(bearing.outer_race_diameter),
        housing=housing,
    )


def pack_journal(*, mass: float, damping: float, stiffness: float, load, unbalance: float,
                 unbalance_phase: float) -> Journal:
    """The :class:`Journal` of a bearing simulation.

    The arguments are not checked: :func:`~rotorlab.sim.simulate_bearing` validates them.

    Parameters
    ----------
    mass : float
        Journal mass, kg.
    damping : float
        Damping to ground, N·s/m.
    stiffness : float
        Stiffness to ground, N/m.
    load : sequence of 2 floats
        Constant load (x, y), N.
    unbalance : float
        Mass × radius turning with the shaft, kg·m.
    unbalance_phase : float
        Its angle at θ = 0, rad.

    Returns
    -------
    Journal
        The same values as floats.
    """
    return Journal(float(mass), float(damping), float(stiffness), float(load[0]),
                   float(load[1]), float(unbalance), float(unbalance_phase))


def pack_motion(profile: SpeedProfile) -> ShaftMotion:
    """The :class:`ShaftMotion` of a speed profile.

    Parameters
    ----------
    profile : SpeedProfile
        The speed profile.

    Returns
    -------
    ShaftMotion
        Its breakpoint times (s), speeds (rad/s) and angles (rad), contiguous float64.
    """
    # contiguous float64 whatever the caller gave: another array layout is another compilation
    return ShaftMotion(np.ascontiguousarray(profile.times, dtype=float),
                       np.ascontiguousarray(profile.speeds, dtype=float),
                       profile.breakpoint_angles)


def pack_profile(bearing: BallBearing, defects=(), waviness=(), *,
                 name: str = "defects") -> RaceProfile:
    """The :class:`RaceProfile` of a bearing with its spalls and its waviness.

    Checks each spall fits its race or ball.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (its race and ball diameters size the spalls' limits).
    defects : iterable of Spall, optional
        The spalls (default none); each narrower than its race's circumference, or a ball
        spall than half the ball's.
    waviness : iterable of Waviness, optional
        The waviness of its races (default none).
    name : str, optional
        What the errors call ``defects`` (default "defects").

    Returns
    -------
    RaceProfile
        One entry per spall, and one per waviness term (per order of each
        :class:`Waviness`).

    Raises
    ------
    TypeError
        If an entry of ``defects`` is not a :class:`Spall` or one of ``waviness`` not a
        :class:`Waviness`.
    ValueError
        If a spall is too wide for its race or ball.
    """
    spalls = []
    for i, d in enumerate(defects):
        if not isinstance(d, Spall):
            raise TypeError(f"{name}[{i}] must be a Spall, got {type(d).__name__}")
        circumference = 2 * math.pi * {
            "outer": 0.5 * bearing.outer_race_diameter,
            "inner": 0.5 * bearing.inner_race_diameter,
            "ball": 0.5 * bearing.ball_diameter,
        }[d.place]
        limit = circumference if d.place != "ball" else 0.5 * circumference
        if d.width >= limit:
            raise ValueError(
                f"{name}[{i}].width={d.width:.6g} m is wider than the {d.place} "
                f"{'race' if d.place != 'ball' else 'half-circumference'} "
                f"({limit:.6g} m)"
            )
        spalls.append((_PLACE_CODE[d.place], d.angle, d.width, d.depth))
    waves = []
    for i, w in enumerate(waviness):
        if not isinstance(w, Waviness):
            raise TypeError(f"waviness[{i}] must be a Waviness, got {type(w).__name__}")
        waves += [(_PLACE_CODE[w.place], n, a, ph)
                  for n, a, ph in zip(w.orders, w.amplitudes, w.phases, strict=True)]

    return RaceProfile(_column(spalls, 0, np.int64), _column(spalls, 1), _column(spalls, 2),
                       _column(spalls, 3), _column(waves, 0, np.int64), _column(waves, 1),
                       _column(waves, 2), _column(waves, 3))


def _column(rows, k: int, dtype=float) -> np.ndarray:
    """Entry ``k`` of every row as a 1-D array (empty for no rows)."""
    return np.array([r[k] for r in rows], dtype=dtype)


def is_perfect(profile: RaceProfile) -> bool:
    """Whether a race profile is perfect: neither a spall nor waviness.

    The kernels then compile without the profile code.

    Parameters
    ----------
    profile : RaceProfile
        A profile made by :func:`pack_profile`.

    Returns
    -------
    bool
        True when it has no spall and no waviness term.
    """
    return profile.spall_place.size == 0 and profile.wave_place.size == 0


def pack_rotor(reduced, inverse_mass: np.ndarray, n_bearings: int) -> RotorMatrices:
    """The :class:`RotorMatrices` of a reduced rotor: the products with M⁻¹, formed once.

    Parameters
    ----------
    reduced : ReducedRotor
        The :class:`~rotorlab.sim.ReducedRotor`, its first 2·``n_bearings`` coordinates at
        the ball bearings.
    inverse_mass : ndarray
        (n, n) the inverse of its mass matrix M, 1/kg.
    n_bearings : int
        Number of ball bearings, ≥ 1.

    Returns
    -------
    RotorMatrices
        M⁻¹f₀, M⁻¹K, M⁻¹C, M⁻¹G and the columns of M⁻¹ at the bearings.
    """
    return RotorMatrices(
        load_acceleration=inverse_mass @ reduced.gravity,
        stiffness=inverse_mass @ reduced.K,
        damping=inverse_mass @ reduced.C,
        gyroscopic=inverse_mass @ reduced.G,
        bearing_inverse_mass=np.ascontiguousarray(inverse_mass[:, : 2 * n_bearings]))


def pack_order_forces(reduced, inverse_mass: np.ndarray, unbalances, motor) -> OrderForces:
    """The :class:`OrderForces` on a reduced rotor of its unbalances and the motor.

    Parameters
    ----------
    reduced : ReducedRotor
        The :class:`~rotorlab.sim.ReducedRotor`.
    inverse_mass : ndarray
        (n, n) the inverse of its mass matrix M, 1/kg.
    unbalances : iterable of Unbalance
        :class:`~rotorlab.rotor.Unbalance` (order 1, turning), at nodes on the shaft.
    motor : MotorExcitation or None
        The :class:`~rotorlab.sim.MotorExcitation` (at its order, along the belt), or None.

    Returns
    -------
    OrderForces
        One row per unbalance, then the motor's.
    """
    rows = [(u.magnitude, u.phase, 1.0, False, 1.0, 0.0, u.node) for u in unbalances]
    if motor is not None:
        rows.append((motor.mass_radius, motor.phase, motor.order, True, math.cos(motor.angle),
                     math.sin(motor.angle), motor.node))
    n = reduced.K.shape[0]
    accel_x = np.zeros((len(rows), n))
    accel_y = np.zeros((len(rows), n))
    for i, row in enumerate(rows):
        accel_x[i] = inverse_mass @ reduced.shape(row[-1], "x")
        accel_y[i] = inverse_mass @ reduced.shape(row[-1], "y")
    return OrderForces(_column(rows, 0), _column(rows, 1), _column(rows, 2),
                       _column(rows, 3, bool), _column(rows, 4), _column(rows, 5), accel_x,
                       accel_y)
