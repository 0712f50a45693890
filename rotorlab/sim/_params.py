"""The named structures the numba kernels take (plain floats and float arrays, nothing else).

Each is a :class:`typing.NamedTuple`: numba compiles one into a struct whose fields it
resolves by name at compile time, so a kernel reads ``bearing.ball_stiffness`` where it
used to read slot 2 of a parameter vector, at no cost in the time loop (the kernels got
faster, tests/benchmarks/bench_sim.py and bench_rotor.py). Two things to know: numba
passes a structure to a function that it does not inline as all its fields, one argument
each (so the helpers called in the time loops are inlined, see ``_contact.py``), and it
types a field by its value, so the packers in :mod:`rotorlab.sim.pack` give every field
the exact type written here (a float as ``float``, never an int): a field of another type
is a new compilation, not an error.

Units are SI throughout; angles are in rad, measured from +x towards +y.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

#: Race profile place codes (:attr:`RaceProfile.spall_place`, :attr:`RaceProfile.wave_place`)
OUTER_RACE = 0
INNER_RACE = 1
BALL = 2  # a spall on ball 0, which strikes the outer and the inner race in turn


class ShaftMotion(NamedTuple):
    """A prescribed shaft speed: linear between breakpoints, constant after the last one."""

    times: np.ndarray   #: (n,) breakpoint times, s, increasing from 0
    speeds: np.ndarray  #: (n,) shaft speed at the breakpoints, rad/s
    angles: np.ndarray  #: (n,) angle turned from t = 0 to each breakpoint, ∫ω dt, rad


class HousingParams(NamedTuple):
    """The housing an outer ring sits in: a mass on springs and dampers to ground."""

    present: bool   #: False: the outer ring is fixed and the other fields are unused
    mass: float     #: kg
    kxx: float      #: stiffness to ground, N/m
    kyy: float
    cxx: float      #: damping to ground, N·s/m
    cyy: float
    load_x: float   #: constant force on the housing, N (its weight in a rotor run)
    load_y: float


class BearingParams(NamedTuple):
    """One ball bearing: its ball contacts, where its balls are, and its housing.

    Ball j sits at the angle ψ_j = ``cage_start`` + ``cage_ratio``·θ + 2πj/Z for the shaft
    angle θ; its direction's cosine and sine are formed from the cage's and the tabulated
    ``pitch_cos``, ``pitch_sin`` of 2πj/Z."""

    half_clearance: float   #: radial clearance / 2, m: a ball touches beyond this approach
    ball_stiffness: float   #: load–deflection constant of a ball, both races in series, N/m^1.5
    contact_damping: float  #: N·s/m, acting only while a ball is in contact
    pitch_cos: np.ndarray   #: (Z,) cos 2πj/Z
    pitch_sin: np.ndarray   #: (Z,) sin 2πj/Z
    cage_start: float       #: cage angle at θ = 0, rad
    cage_ratio: float       #: cage angle per shaft angle (slip included)
    spin_ratio: float       #: ball spin angle, relative to the cage, per shaft angle
    ball_radius: float      #: m
    inner_race_radius: float  #: m
    outer_race_radius: float  #: m
    housing: HousingParams


class RaceProfile(NamedTuple):
    """Where the races and balls depart from round: spalls (m of them) and waviness terms
    (n). A spall dips a ball that crosses it (:func:`rotorlab.sim._contact.spall_drop`); a
    waviness term adds ``wave_amplitude``·cos(``wave_order``·φ + ``wave_phase``) of
    compression at the angle φ on its race."""

    spall_place: np.ndarray      #: (m,) int: OUTER_RACE, INNER_RACE or BALL
    spall_start: np.ndarray      #: (m,) angle of the spall's start, rad (see rotorlab.Spall)
    spall_width: np.ndarray      #: (m,) arc length along the rolling direction, m
    spall_depth: np.ndarray      #: (m,) m
    wave_place: np.ndarray       #: (n,) int: OUTER_RACE or INNER_RACE
    wave_order: np.ndarray       #: (n,) float, lobes per turn
    wave_amplitude: np.ndarray   #: (n,) m
    wave_phase: np.ndarray       #: (n,) rad


class Journal(NamedTuple):
    """The journal (inner ring) of :func:`rotorlab.simulate_bearing`."""

    mass: float             #: kg
    damping: float          #: to ground, N·s/m
    stiffness: float        #: to ground (a soft parallel path), N/m
    load_x: float           #: constant load, N
    load_y: float
    unbalance: float        #: mass × radius turning with the shaft, kg·m
    unbalance_phase: float  #: its angle at θ = 0, rad


class RotorMatrices(NamedTuple):
    """The reduced (Craig–Bampton) rotor, n coordinates, as products with M⁻¹ formed once:
    q̈ = ``load_acceleration`` − ``stiffness``·q − (``damping`` + ω ``gyroscopic``)·q̇
    + ``bearing_inverse_mass``·F_bearings + the order forces. The first 2·n_b coordinates
    are the shaft's x, y at the ball bearings."""

    load_acceleration: np.ndarray     #: (n,) M⁻¹f₀ of the constant load (weight, belt pull)
    stiffness: np.ndarray             #: (n, n) M⁻¹K, 1/s²
    damping: np.ndarray               #: (n, n) M⁻¹C, 1/s
    gyroscopic: np.ndarray            #: (n, n) M⁻¹G, per rad/s of shaft speed
    bearing_inverse_mass: np.ndarray  #: (n, 2 n_b) the columns of M⁻¹ at the bearings, 1/kg


class OrderForces(NamedTuple):
    """Forces turning at an order k of the shaft speed (u of them): an unbalance (k = 1) or
    the drive motor felt through the belt. Each is the force of a mass × radius at the
    angle k·θ + ``phase`` on a shaft turning at k·ω; a ``directional`` one (the motor's
    pull) acts along the angle α only, with that rotating force's x component."""

    mass_radius: np.ndarray  #: (u,) kg·m
    phase: np.ndarray        #: (u,) rad
    order: np.ndarray        #: (u,) k
    directional: np.ndarray  #: (u,) bool
    cos_angle: np.ndarray    #: (u,) cos α of a directional force
    sin_angle: np.ndarray    #: (u,) sin α
    accel_x: np.ndarray      #: (u, n) M⁻¹ × the reduced force of a unit x force at its node
    accel_y: np.ndarray      #: (u, n) the same for a unit y force
