"""Nonlinear time simulation of a ball bearing: a journal (inner ring) on Z Hertzian ball
contacts with clearance, optional housing, constant load, unbalance, defects and waviness.
The physics is in :mod:`rotorlab.sim._bearing_kernel` (with the contact law of
:mod:`rotorlab.sim._contact`); this module validates, packs and wraps."""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .._dsp import anti_alias_decimate
from ..bearing.geometry import BallBearing
from ..bearing.kinematics import BearingFrequencies, bearing_frequencies
from ..bearing.load import load_distribution
from ..bearing.stiffness import bearing_stiffness
from ..rotor.supports import Housing
from . import _bearing_kernel as kern
from .defects import Spall, Waviness
from .pack import (
    is_perfect,
    pack_bearing,
    pack_housing,
    pack_journal,
    pack_motion,
    pack_profile,
)
from .profiles import SpeedProfile, constant

METHODS = ("rk4", "dopri5")
#: Bounds of the fixed-step integration: substeps per output sample, and RK4 steps in all
#: (2e9 steps are tens of minutes: a longer run is a mistake in duration, fs or substeps).
MAX_SUBSTEPS = 100_000
MAX_STEPS = 2_000_000_000


def sample_count(duration: float, fs: float) -> int:
    """Number of output samples of a record: round(duration × fs) + 1.

    A product beyond any record (it would overflow the integer conversion) is refused, naming
    both arguments. The arguments are not checked otherwise: the callers have validated them.

    Parameters
    ----------
    duration : float
        Record length, s (> 0, as the callers check).
    fs : float
        Sampling rate, Hz (> 0, as the callers check).

    Returns
    -------
    int
        round(duration × fs) + 1, at least 1.

    Raises
    ------
    ValueError
        If duration × fs exceeds :data:`MAX_STEPS` (2e9) or is not a number.
    """
    span = duration * fs
    if not span <= MAX_STEPS:
        raise ValueError(f"duration={duration:.6g} s at fs={fs:.6g} Hz gives {span:.3g} "
                         f"samples: at most {MAX_STEPS:.3g} are allowed; shorten duration or "
                         "lower fs")
    return int(round(span)) + 1


def check_steps(n_sub: int, n_t: int, fs: float) -> None:
    """Refuse a fixed-step (RK4) run that is too fine or too long.

    Too fine: more than :data:`MAX_SUBSTEPS` substeps per sample (the contact stiffness or
    damping against ``fs``); too long: more than :data:`MAX_STEPS` steps in all.

    Parameters
    ----------
    n_sub : int
        RK4 substeps per output sample, ≥ 1.
    n_t : int
        Number of output samples, ≥ 1.
    fs : float
        Sampling rate, Hz; only named in the message.

    Raises
    ------
    ValueError
        If ``n_sub`` > :data:`MAX_SUBSTEPS` (100 000) or (``n_t`` − 1) × ``n_sub`` >
        :data:`MAX_STEPS` (2e9).
    """
    if n_sub > MAX_SUBSTEPS:
        raise ValueError(
            f"fs={fs:.6g} Hz: a stable RK4 step needs {n_sub:.3g} substeps per sample (at most "
            f"{MAX_SUBSTEPS}) at this contact stiffness and contact_damping; raise fs or lower "
            "contact_damping")
    if (n_t - 1) * n_sub > MAX_STEPS:
        raise ValueError(
            f"duration × fs × substeps = {(n_t - 1) * n_sub:.3g} RK4 steps: at most "
            f"{MAX_STEPS:.3g} are allowed; shorten duration or lower fs")
#: Contact damping of the thesis (100 N·s/mm), N·s/m. On a journal of a few kilograms it
#: overdamps the contacts and makes the equations stiff (an explicit step must then be far
#: shorter than the sampling interval); the default below is a modest 200 N·s/m per contact,
#: a damping ratio of a few per cent for a 1 kg journal on a 6206.
THESIS_CONTACT_DAMPING = 1e5
DEFAULT_CONTACT_DAMPING = 200.0


@dataclass(frozen=True)
class BearingSimulation:
    """Time record of a simulated ball bearing.

    Made by :func:`simulate_bearing`. Arrays have time as the last axis; Z is the number of
    balls. With ``oversample`` > 1 the displacements, velocities and accelerations are
    low-pass filtered and decimated (an acquisition system's anti-aliasing filter); the ball
    forces and the angles are point samples.

    Attributes
    ----------
    time : ndarray
        (n_t,) sample times, s, from 0.
    displacement : ndarray
        (2, n_t) journal (inner ring) displacement in x, y, m.
    velocity : ndarray
        (2, n_t) journal velocity in x, y, m/s.
    acceleration : ndarray
        (2, n_t) journal acceleration in x, y, m/s².
    housing_displacement : ndarray or None
        (2, n_t) housing displacement in x, y, m; None without a housing (outer ring fixed).
    housing_acceleration : ndarray or None
        (2, n_t) housing acceleration in x, y, m/s²; None without a housing.
    ball_forces : ndarray
        (Z, n_t) contact force of each ball, N.
    shaft_angle : ndarray
        (n_t,) shaft angle, rad.
    cage_angle : ndarray
        (n_t,) cage angle, rad.
    fs : float
        Sampling rate of the record, Hz (the ``fs`` asked for).
    frequencies : BearingFrequencies
        The kinematic frequencies at the mean speed, with the simulation's slip.
    method : str
        The integrator used, "rk4" or "dopri5".
    stats : dict
        Integrator counters: "substeps" (per sample) and "steps" (in all) for RK4;
        "accepted", "rejected" (steps) and "smallest_step" (s) for dopri5.
    elapsed : float
        Wall time of the integration, s.
    """

    time: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    housing_displacement: np.ndarray | None
    housing_acceleration: np.ndarray | None
    ball_forces: np.ndarray
    shaft_angle: np.ndarray
    cage_angle: np.ndarray
    fs: float
    frequencies: BearingFrequencies
    method: str
    stats: dict
    elapsed: float

    @property
    def speed(self) -> np.ndarray:
        """(n_t,) shaft speed at every sample, rad/s, from the shaft angle (its gradient)."""
        return np.gradient(self.shaft_angle, self.time)


def _profile(speed) -> SpeedProfile:
    if isinstance(speed, SpeedProfile):
        return speed
    return constant(v.non_negative("speed", speed, "rad/s"))


def simulate_bearing(
    bearing: BallBearing,
    speed,
    radial_load: float,
    duration: float,
    fs: float,
    *,
    defects=(),
    waviness=(),
    load_angle: float = -0.5 * math.pi,
    unbalance: float = 0.0,
    unbalance_phase: float = 0.0,
    journal_mass: float = 1.0,
    journal_damping: float = 0.0,
    journal_stiffness: float = 0.0,
    contact_damping: float = DEFAULT_CONTACT_DAMPING,
    housing: Housing | None = None,
    slip: float = 0.0,
    method: str = "rk4",
    substeps: int | None = None,
    rtol: float = 1e-7,
    atol: float = 1e-12,
    max_frequency: float | None = None,
    resolution: float | None = None,
    cage_angle: float = 0.0,
    initial_velocity=(0.0, 0.0),
    oversample: int = 1,
) -> BearingSimulation:
    """Nonlinear time simulation of a ball bearing carrying a journal (the inner ring).

    The journal of ``journal_mass`` sits on the Z Hertzian ball contacts of ``bearing``, with
    its clearance; the outer ring is fixed, or sits in a ``housing``. A constant radial load,
    an unbalance turning with the shaft, spalls and race waviness drive it. The journal
    starts at its static equilibrium, moving at ``initial_velocity`` (a kick for
    free-vibration studies). The physics is in :mod:`rotorlab.sim._bearing_kernel`.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (its clearance, geometry and material).
    speed : float or SpeedProfile
        Shaft speed, rad/s, finite and ≥ 0; or a :class:`SpeedProfile`.
    radial_load : float
        Constant radial load on the journal, N, finite and ≥ 0, towards ``load_angle``.
    duration : float
        Record length, s, > 0.
    fs : float
        Output sampling rate, Hz, > 0. duration × fs must give at least 2 samples
        (round(duration × fs) + 1) and at most 2e9 (:data:`MAX_STEPS`), and the record (at
        ``oversample`` × fs, 13 + Z floats a sample) at most 2 GiB.
    defects : list or tuple of Spall, optional
        The spalls (default none); each must be narrower than its race's circumference (a
        ball spall: than half the ball's).
    waviness : list or tuple of Waviness, optional
        The race waviness (default none).
    load_angle : float, optional
        Direction of the load, rad from +x towards +y, any finite value; default −π/2 (−y).
    unbalance : float, optional
        Mass × radius turning with the shaft, kg·m, 0 or in [1e-21, 1e9]; default 0.
    unbalance_phase : float, optional
        Angle of the unbalance at t = 0, rad from +x, any finite value; default 0.
    journal_mass : float, optional
        Mass of the journal, kg, in [1e-21, 1e9]; default 1.
    journal_damping : float, optional
        Damping of the journal to ground, N·s/m, 0 or in [1e-15, 1e15]; default 0.
    journal_stiffness : float, optional
        Stiffness of the journal to ground (a soft parallel path), N/m, 0 or in
        [1e-15, 1e15]; default 0.
    contact_damping : float, optional
        Damping per loaded contact (acting only while a ball touches), N·s/m, 0 or in
        [1e-15, 1e15]; default 200 (:data:`DEFAULT_CONTACT_DAMPING`). The thesis used
        100 N·s/mm (:data:`THESIS_CONTACT_DAMPING`) with the much heavier rotor of its rig.
    housing : Housing or None, optional
        The :class:`rotorlab.Housing` the outer ring sits in (its mass on its springs), or
        None (default: outer ring fixed).
    slip : float, optional
        Fraction by which the cage lags its no-slip speed, in [0, 0.5); default 0 (measured
        cage slip in loaded ball bearings is a few per cent).
    method : {"rk4", "dopri5"}, optional
        "rk4" (default): fixed step, ``substeps`` per sample; "dopri5": adaptive, to
        ``rtol`` and ``atol``.
    substeps : int or None, optional
        RK4 substeps per sample (of the integration rate ``oversample`` × fs), in
        [1, 100000]; None (default) chooses them from the contact stiffness and damping
        (h × rate ≤ 0.3). Used (and checked) by "rk4" only.
    rtol : float, optional
        Relative tolerance of "dopri5", > 0; default 1e-7. Used (and checked) by "dopri5"
        only.
    atol : float, optional
        Absolute tolerance of "dopri5" on the displacements, m, > 0 (× 1e4 on the
        velocities, a 10⁴ rad/s scale); default 1e-12. Used (and checked) by "dopri5" only.
    max_frequency : float or None, optional
        The highest frequency you intend to analyse, Hz, > 0: fs must be at least twice it
        (Nyquist). None (default): not checked.
    resolution : float or None, optional
        The frequency resolution you intend, Hz, > 0: duration must be at least
        1/resolution. None (default): not checked.
    cage_angle : float, optional
        Cage angle at t = 0, rad, any finite value; default 0.
    initial_velocity : sequence of 2 floats, optional
        Initial velocity of the journal (x, y), m/s, finite; default (0, 0).
    oversample : int, optional
        In [1, 64]; default 1 (no filter). Integrate and sample at ``oversample`` × fs, then
        low-pass the displacements, velocities and accelerations at 0.8 × fs/2 and keep
        every ``oversample``-th sample (:func:`rotorlab.signal.anti_alias_decimate`), as an
        acquisition system's anti-aliasing filter does. Without it the signals are the state
        at the sample instants, and the content of sharp impacts above fs/2 folds back below
        it. Ball forces, shaft and cage angles stay point samples.

    Returns
    -------
    BearingSimulation
        The record: journal and housing motion, ball forces, angles, kinematic frequencies.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`, ``housing`` not a
        :class:`rotorlab.Housing`, ``defects`` or ``waviness`` not a list of
        :class:`Spall` or :class:`Waviness`, or an argument has the wrong type (a bool or a
        string for a number, a float for an integer).
    ValueError
        If an argument lies outside its range; fs is below 2 × ``max_frequency`` or the
        record shorter than 1/``resolution``; the record has fewer than 2 samples or more
        than 2e9, or needs more than 2 GiB; a stable RK4 step needs more than 100 000
        substeps per sample or 2e9 steps in all; a spall is wider than its race; the
        dopri5 step falls below 1e-14 s; or the integration diverges (a non-finite state).

    Warns
    -----
    UserWarning
        With ``radial_load`` = 0, no unbalance and a positive clearance: no ball touches the
        races, the journal floats inside the clearance (the result is the unloaded rest
        state).
    """
    v.instance("bearing", bearing, BallBearing)
    profile = _profile(speed)
    load = v.non_negative("radial_load", radial_load, "N")
    duration = v.positive("duration", duration, "s")
    fs = v.positive("fs", fs, "Hz")
    v.choice("method", method, METHODS)
    theta = v.real("load_angle", load_angle, "rad")
    v.bounded("unbalance", unbalance, v.MAX_MASS, "kg·m")
    unbalance_phase = v.real("unbalance_phase", unbalance_phase, "rad")
    cage_angle = v.real("cage_angle", cage_angle, "rad")
    v.bounded("journal_mass", journal_mass, v.MAX_MASS, "kg", kind="positive")
    v.bounded("journal_damping", journal_damping, v.MAX_COEFFICIENT, "N·s/m")
    v.bounded("journal_stiffness", journal_stiffness, v.MAX_COEFFICIENT, "N/m")
    v.bounded("contact_damping", contact_damping, v.MAX_COEFFICIENT, "N·s/m")
    v.in_range("slip", slip, 0.0, 0.5, high_open=True)
    velocity0 = v.vector("initial_velocity", initial_velocity, 2, "m/s")
    defects = v.items_of("defects", defects, Spall)
    waviness = v.items_of("waviness", waviness, Waviness)
    if housing is not None:
        v.instance("housing", housing, Housing, "rotorlab.Housing")
    if max_frequency is not None and fs < 2.0 * v.positive("max_frequency", max_frequency, "Hz"):
        raise ValueError(f"fs={fs:.6g} Hz is below twice max_frequency={max_frequency:.6g} Hz "
                         "(Nyquist): raise fs or lower max_frequency")
    if resolution is not None and duration < 1.0 / v.positive("resolution", resolution, "Hz"):
        raise ValueError(f"duration={duration:.6g} s is too short for a resolution of "
                         f"{resolution:.6g} Hz: it needs at least {1 / resolution:.6g} s")
    n_t = sample_count(duration, fs)
    if n_t < 2:
        raise ValueError(f"duration={duration:.6g} s at fs={fs:.6g} Hz gives fewer than 2 samples")
    over = v.integer("oversample", oversample, 1, 64)
    fs_out = fs
    fs = fs * over
    n_t = (n_t - 1) * over + 1
    # states, accelerations and ball forces, time last: refuse a record they would not fit in
    v.allocation("duration", duration, n_t * (13 + bearing.n_balls))
    force = load * np.array([math.cos(theta), math.sin(theta)])
    journal = pack_journal(mass=journal_mass, damping=journal_damping,
                           stiffness=journal_stiffness, load=force, unbalance=unbalance,
                           unbalance_phase=unbalance_phase)
    params = pack_bearing(bearing, contact_damping=contact_damping, slip=slip,
                          cage_angle=cage_angle, housing=pack_housing(housing))
    race_profile = pack_profile(bearing, defects, waviness)
    if is_perfect(race_profile):
        race_profile = None  # perfect races: the kernels compile without the profile code
    s0 = _static_start(bearing, load, theta, cage_angle, force, housing)
    s0[2:4] = velocity0
    if load == 0.0 and unbalance == 0.0 and bearing.clearance > 0.0:
        warnings.warn("radial_load=0 N and no unbalance: no ball touches the races, the journal "
                      "floats inside the clearance (the result is the unloaded rest state)",
                      stacklevel=2)
    t_out = np.arange(n_t) / fs
    # time is the last axis, as in the result: the arrays below are views, not copies
    states = np.empty((9, n_t))
    accel = np.empty((4, n_t))
    forces = np.empty((bearing.n_balls, n_t))
    motion = pack_motion(profile)
    stats = {}
    start = time.perf_counter()
    if method == "rk4":
        if substeps is None:
            n_sub = _auto_substeps(bearing, load, journal_mass, contact_damping, fs, housing,
                                   journal_damping, journal_stiffness)
        else:
            n_sub = v.integer("substeps", substeps, 1, MAX_SUBSTEPS)
        check_steps(n_sub, n_t, fs_out)
        # the balls' profile offsets at the middle and the end of a step (scratch), or
        # None for perfect races: the kernel then compiles without the profile code
        offsets = ((None, None) if race_profile is None
                   else (np.empty(bearing.n_balls), np.empty(bearing.n_balls)))
        kern.integrate_rk4(s0, t_out, n_sub, journal, params, race_profile, motion, *offsets,
                           states, accel, forces)
        stats = {"substeps": n_sub, "steps": (n_t - 1) * n_sub}
    else:
        atol_vec = np.full(9, v.positive("atol", atol, "m"))
        atol_vec[2:4] *= 1e4  # velocities: displacement tolerance × a 10⁴ rad/s scale
        atol_vec[6:8] *= 1e4
        counters = np.zeros(3)
        code = kern.integrate_dopri5(s0, t_out, v.positive("rtol", rtol), atol_vec, 1e-14,
                                     journal, params, race_profile, motion, states, accel,
                                     forces, counters)
        if code != 0:
            raise ValueError(f"dopri5: the step size fell below 1e-14 s at rtol={rtol:g}, "
                             f"atol={atol:g} m; the controller cannot meet that tolerance")
        stats = {"accepted": int(counters[0]), "rejected": int(counters[1]),
                 "smallest_step": float(counters[2])}
    elapsed = time.perf_counter() - start
    if not (np.all(np.isfinite(states)) and np.all(np.isfinite(forces))):
        raise ValueError("the integration diverged (non-finite state or ball force): the time "
                         "step is too large for the contact stiffness; give more substeps or "
                         "use dopri5")
    if over > 1:
        t_out = t_out[::over]
        states = np.concatenate([anti_alias_decimate(states[:8], over), states[8:, ::over]])
        accel = anti_alias_decimate(accel, over)
        forces = forces[:, ::over]
        fs = fs_out
    mean_speed = float(np.mean(profile.speed(t_out)))
    with_housing = housing is not None
    return BearingSimulation(
        time=t_out,
        displacement=states[0:2],
        velocity=states[2:4],
        acceleration=accel[0:2],
        housing_displacement=states[4:6] if with_housing else None,
        housing_acceleration=accel[2:4] if with_housing else None,
        ball_forces=forces,
        shaft_angle=states[8],
        cage_angle=cage_angle + params.cage_ratio * states[8],
        fs=fs,
        frequencies=bearing_frequencies(bearing, mean_speed, slip=slip),
        method=method,
        stats=stats,
        elapsed=elapsed,
    )


def _static_start(bearing, load, theta, cage_angle, force, housing):
    s0 = np.zeros(9)
    if load > 0.0 or bearing.clearance < 0.0:
        ld = load_distribution(bearing, load, load_angle=theta, cage_angle=cage_angle)
        s0[0:2] = ld.displacement[:2]
    if housing is not None:
        s0[4] = force[0] / housing.kxx
        s0[5] = force[1] / housing.kyy
        s0[0:2] += s0[4:6]
    return s0


def _auto_substeps(bearing, load, mass, contact_damping, fs, housing, journal_damping=0.0,
                   journal_stiffness=0.0):
    """RK4 substeps per output sample so that h·rate ≤ 0.3, rate the larger of the contact
    frequency √(k/m) — k the tangent stiffness at twice the static load, which covers the
    dynamic load swings (k ∝ F^⅓: ×1.26) — and the damping rate c·Z/(2m). RK4 is stable to
    h·rate ≈ 2.8; 0.3 keeps its phase error per step near 2e-5 (a coarser step, tried with
    Hermite-interpolated samples in between, put 1 % errors into the spall strikes)."""
    try:
        # one cage position is enough for an estimate
        k = float(np.max(np.abs(bearing_stiffness(bearing, 2.0 * max(load, 1.0),
                                                  n_angles=1).radial)))
    except ValueError:
        k = 1e8
    rate = math.sqrt((k + journal_stiffness) / mass)
    damping_rate = (0.5 * bearing.n_balls * contact_damping + journal_damping) / mass
    if housing is not None:
        rate = max(rate, math.sqrt(k / housing.mass),
                   math.sqrt(max(housing.kxx, housing.kyy) / housing.mass))
        damping_rate = max(damping_rate, 0.5 * bearing.n_balls * contact_damping / housing.mass)
    need = max(rate, damping_rate) / (0.3 * fs)
    return max(1, math.ceil(need)) if need <= MAX_SUBSTEPS else MAX_SUBSTEPS + 1
