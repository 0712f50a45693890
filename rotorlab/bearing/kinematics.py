"""Rolling kinematics of a ball bearing without gross slip (Harris & Kotzalas ch. 8) and the
spectral lines that localised defects produce.

With ring speeds f_i, f_o (Hz, signed, same positive sense) and γ = D cos α / d_m:

    cage (FTF)        f_c = [f_i (1 − γ) + f_o (1 + γ)] / 2
    ball spin         f_b = (d_m / 2D)(1 − γ²)(f_o − f_i)     (relative to the cage)
    BPFO = Z |f_c − f_o|,  BPFI = Z |f_i − f_c|,  BSF = |f_b|

These are the thesis's eqs. 3.31–3.42 with the misprints corrected (see the module
``rotorlab.bearing`` notes): 3.30 has d_m + D cos α, 3.33 and
3.38–3.41 divide by d_m, 3.37 reads 1 − γ², and 3.42 has no factor Z.

BSF is the rate at which a point on a ball meets the *same* race; a spall on a ball strikes
the inner and the outer race once each per spin revolution, so its impacts repeat at 2×BSF.
Both are given (``bsf`` and ``bsf2``), labelled.

The load is taken as fixed in space (gravity, a belt pull); the load zone then modulates an
inner-race defect at the inner-ring speed, a ball defect at the cage speed and an outer-race
defect at the outer-ring speed (zero for a stationary outer ring).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .geometry import BallBearing

DEFECTS = ("outer", "inner", "ball", "cage")
MAX_TIME = 1e9  # s (30 years): the angles stay far inside double precision


def _as_freq(x):
    return float(x) if np.ndim(x) == 0 else np.asarray(x, dtype=float)


@dataclass(frozen=True)
class BearingOrders:
    """Characteristic frequencies as orders: multiples of the relative ring speed |f_i − f_o|.

    The relative ring speed is the shaft speed when the outer ring stands still.

    Attributes
    ----------
    ftf : float or ndarray
        Cage (fundamental train) frequency / |f_i − f_o|, dimensionless.
    bpfo : float or ndarray
        Ball-pass frequency of the outer race / |f_i − f_o|.
    bpfi : float or ndarray
        Ball-pass frequency of the inner race / |f_i − f_o|.
    bsf : float or ndarray
        Ball spin frequency / |f_i − f_o|.
    bsf2 : float or ndarray
        2×BSF (a ball spall striking both races) / |f_i − f_o|.
    """

    ftf: float
    bpfo: float
    bpfi: float
    bsf: float
    bsf2: float


@dataclass(frozen=True)
class BearingFrequencies:
    """Kinematic frequencies in Hz (floats, or arrays broadcast over the speeds given).

    Made by :func:`bearing_frequencies`.

    Attributes
    ----------
    inner_hz, outer_hz : float or ndarray
        Ring rotation frequencies (signed), Hz.
    cage_hz : float or ndarray
        Cage rotation frequency (signed, absolute), Hz. :attr:`ftf` is its magnitude.
    ball_spin_hz : float or ndarray
        Ball spin about its own axis relative to the cage (signed), Hz.
    n_balls : int
        Number of balls Z used.
    diameter_ratio : float
        γ = D cos α / d_m used, dimensionless.

    Notes
    -----
    The derived properties: :attr:`bpfo`, :attr:`bpfi`, the ball-pass frequencies of the
    outer and inner race, Hz; :attr:`bsf`, the ball spin frequency |ball_spin_hz|, Hz, and
    :attr:`bsf2` = 2×BSF, the impact rate of a ball spall on both races.
    """

    inner_hz: float
    outer_hz: float
    cage_hz: float
    ball_spin_hz: float
    n_balls: int
    diameter_ratio: float

    @property
    def ftf(self):
        """Fundamental train (cage) frequency |f_c|, Hz."""
        return np.abs(self.cage_hz) if np.ndim(self.cage_hz) else abs(self.cage_hz)

    @property
    def bpfo(self):
        """Ball-pass frequency, outer race: Z |f_c − f_o|, Hz."""
        return _as_freq(self.n_balls * np.abs(self.cage_hz - self.outer_hz))

    @property
    def bpfi(self):
        """Ball-pass frequency, inner race: Z |f_i − f_c|, Hz."""
        return _as_freq(self.n_balls * np.abs(self.inner_hz - self.cage_hz))

    @property
    def bsf(self):
        """Ball spin frequency |f_b|, Hz (one point of a ball meets one race once)."""
        return _as_freq(np.abs(self.ball_spin_hz))

    @property
    def bsf2(self):
        """2×BSF, Hz: impact rate of a ball spall striking both races."""
        return _as_freq(2.0 * np.abs(self.ball_spin_hz))

    @property
    def relative_hz(self):
        """Relative ring speed |f_i − f_o|, Hz: the shaft speed relative to the housing."""
        return _as_freq(np.abs(self.inner_hz - self.outer_hz))

    @property
    def varying_compliance_hz(self):
        """Rate Z |f_c| at which balls pass a load fixed in space, Hz.

        The parametric ("varying compliance") excitation of a healthy bearing.
        """
        return _as_freq(self.n_balls * np.abs(self.cage_hz))

    @property
    def orders(self) -> BearingOrders:
        """FTF, BPFO, BPFI, BSF and 2×BSF divided by |f_i − f_o| (each in Hz as given here).

        Raises ValueError when inner_speed == outer_speed (no relative rotation: orders are
        undefined).
        """
        rel = self.relative_hz
        if np.any(np.asarray(rel) == 0.0):
            raise ValueError(
                "orders are undefined when inner_speed == outer_speed (no relative rotation)"
            )
        return BearingOrders(
            ftf=self.ftf / rel,
            bpfo=self.bpfo / rel,
            bpfi=self.bpfi / rel,
            bsf=self.bsf / rel,
            bsf2=self.bsf2 / rel,
        )

    def table(self) -> list[tuple[str, str, float, float]]:
        """Rows for display, one per characteristic frequency (scalar speeds only).

        Returns
        -------
        list of (str, str, float, float)
            (symbol, meaning, frequency in Hz, order) for FTF, BPFO, BPFI, BSF and 2×BSF.

        Raises
        ------
        ValueError
            If there is no relative rotation (see :attr:`orders`).
        """
        o = self.orders
        return [
            ("FTF", "cage (fundamental train)", float(self.ftf), float(o.ftf)),
            ("BPFO", "ball pass, outer race", float(self.bpfo), float(o.bpfo)),
            ("BPFI", "ball pass, inner race", float(self.bpfi), float(o.bpfi)),
            ("BSF", "ball spin (one race)", float(self.bsf), float(o.bsf)),
            ("2×BSF", "ball spall on both races", float(self.bsf2), float(o.bsf2)),
        ]


def bearing_frequencies(
    bearing: BallBearing,
    inner_speed,
    outer_speed=0.0,
    *,
    contact_angle: float | None = None,
    slip: float = 0.0,
) -> BearingFrequencies:
    """Kinematic frequencies of ``bearing`` (rolling without gross slip).

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    inner_speed, outer_speed : float or array_like
        Ring angular speeds, rad/s, signed, the same positive sense for both, at most 1e7
        rad/s in magnitude; broadcast together. ``outer_speed`` defaults to 0.
    contact_angle : float, optional
        Contact angle, rad, in [0, π/2); defaults to ``bearing.contact_angle``.
    slip : float, optional
        Fraction in [0, 0.5) by which the cage's speed relative to the outer ring, and the
        balls' spin with it, fall short of pure rolling (real bearings: 0.01–0.02); default 0.
        It moves FTF, BPFO, BPFI and BSF (as :func:`rotorlab.simulate_bearing`'s ``slip``
        does).

    Returns
    -------
    BearingFrequencies
        Floats for scalar speeds, arrays broadcast over the speeds otherwise.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    ValueError
        If a speed is not finite or exceeds 1e7 rad/s, the speeds do not broadcast, or
        ``contact_angle`` or ``slip`` is out of range.
    """
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    wi = v.real_array("inner_speed", inner_speed, "rad/s")
    wo = v.real_array("outer_speed", outer_speed, "rad/s")
    for name, w in (("inner_speed", wi), ("outer_speed", wo)):
        if np.any(np.abs(w) > v.MAX_SPEED):
            raise ValueError(f"{name} contains {w[np.abs(w) > v.MAX_SPEED].ravel()[0]:.6g} "
                             f"rad/s: speeds must be at most {v.MAX_SPEED:g} rad/s in magnitude")
    v.broadcastable(("inner_speed", wi), ("outer_speed", wo))
    alpha = bearing.contact_angle if contact_angle is None else v.in_range(
        "contact_angle", contact_angle, 0.0, math.pi / 2, "rad", high_open=True
    )
    lag = v.in_range("slip", slip, 0.0, 0.5, high_open=True)
    gamma = bearing.ball_diameter * math.cos(alpha) / bearing.pitch_diameter
    fi, fo = wi / (2.0 * math.pi), wo / (2.0 * math.pi)
    # pure rolling: f_c − f_o = (f_i − f_o)(1 − γ)/2; slip shortens it and the spin alike
    cage = fo + (1.0 - lag) * 0.5 * (fi - fo) * (1.0 - gamma)
    spin = (1.0 - lag) * bearing.pitch_diameter / (2.0 * bearing.ball_diameter) * (
        1.0 - gamma**2) * (fo - fi)
    return BearingFrequencies(
        inner_hz=_as_freq(fi),
        outer_hz=_as_freq(fo),
        cage_hz=_as_freq(cage),
        ball_spin_hz=_as_freq(spin),
        n_balls=bearing.n_balls,
        diameter_ratio=gamma,
    )


@dataclass(frozen=True)
class DefectLines:
    """Spectral lines of one defect: arrays of equal length, sorted by frequency.

    Made by :func:`defect_lines`.

    Attributes
    ----------
    defect : str
        "outer", "inner", "ball" or "cage".
    fundamental_name : str
        Name of the fundamental, e.g. "BPFI" or "2×BSF".
    fundamental_hz : float
        Fundamental frequency (the first harmonic), Hz.
    modulation_name : str
        Name of the modulating frequency, e.g. "f_i" ("" when there is none).
    modulation_hz : float
        Modulating frequency, Hz (0 when there is none).
    frequency_hz : ndarray
        Line frequencies, Hz, ≥ 0.
    harmonic : ndarray of int
        n of n × fundamental.
    sideband : ndarray of int
        j of n × fundamental + j × modulation (0 for the carrier).
    label : tuple of str
        Text of each line, such as "2×BPFI − 1×f_i".
    """

    defect: str
    fundamental_name: str
    fundamental_hz: float
    modulation_name: str
    modulation_hz: float
    frequency_hz: np.ndarray
    harmonic: np.ndarray
    sideband: np.ndarray
    label: tuple[str, ...]

    @property
    def carriers(self) -> np.ndarray:
        """Frequencies of the harmonics themselves (sideband 0), Hz."""
        return self.frequency_hz[self.sideband == 0]


def defect_lines(
    freqs: BearingFrequencies,
    defect: str,
    *,
    n_harmonics: int = 3,
    n_sidebands: int = 2,
    max_frequency: float | None = None,
) -> DefectLines:
    """Harmonics and sidebands produced by a localised defect under a load fixed in space.

    A sideband that falls below 0 Hz is folded to |f|, where a real signal shows it.

    Parameters
    ----------
    freqs : BearingFrequencies
        Frequencies of one operating speed (scalar speeds).
    defect : {"outer", "inner", "ball", "cage"}
        "outer": lines n·BPFO, modulated at the outer-ring speed, i.e. none for a stationary
        outer ring; "inner": n·BPFI ± j·f_i; "ball": 2n·BSF ± j·FTF (a ball spall strikes
        both races); "cage": n·FTF (no sidebands).
    n_harmonics : int, optional
        Number of harmonics n, in [1, 1000]; default 3.
    n_sidebands : int, optional
        Sidebands j on each side of every harmonic, in [0, 1000]; default 2.
    max_frequency : float, optional
        Hz, > 0: lines above it are dropped. Default None (all kept).

    Returns
    -------
    DefectLines
        The lines, sorted by frequency.

    Raises
    ------
    TypeError
        If ``freqs`` is not the :class:`BearingFrequencies` of one operating speed.
    ValueError
        If ``defect`` is unknown or a count or ``max_frequency`` is out of range.
    """
    if not isinstance(freqs, BearingFrequencies) or np.ndim(freqs.cage_hz) != 0:
        raise TypeError("freqs must be the BearingFrequencies of one operating speed")
    v.choice("defect", defect, DEFECTS)
    n_h = v.integer("n_harmonics", n_harmonics, 1, 1000)
    n_s = v.integer("n_sidebands", n_sidebands, 0, 1000)
    if max_frequency is not None:
        v.positive("max_frequency", max_frequency, "Hz")
    # (name of the base line, multiple of it per harmonic, value), (modulation name, value)
    fundamental, modulation = {
        "outer": (("BPFO", 1, freqs.bpfo), ("f_o", abs(freqs.outer_hz))),
        "inner": (("BPFI", 1, freqs.bpfi), ("f_i", abs(freqs.inner_hz))),
        "ball": (("BSF", 2, freqs.bsf), ("FTF", freqs.ftf)),
        "cage": (("FTF", 1, freqs.ftf), ("", 0.0)),
    }[defect]
    (base_name, per_harmonic, base), (m_name, fm) = fundamental, modulation
    f0 = per_harmonic * base
    f_name = f"{per_harmonic}×{base_name}" if per_harmonic > 1 else base_name
    if fm == 0.0:
        n_s = 0
    rows = []
    for n in range(1, n_h + 1):
        multiple = n * per_harmonic
        for j in range(-n_s, n_s + 1):
            # a sideband below 0 Hz shows up at |f| in a real signal's spectrum
            f = abs(n * f0 + j * fm)
            if max_frequency is not None and f > max_frequency:
                continue
            text = f"{multiple}×{base_name}" if multiple > 1 else base_name
            if j:
                text += f" {'+' if j > 0 else '−'} {abs(j)}×{m_name}"
            rows.append((f, n, j, text))
    rows.sort(key=lambda r: r[0])
    return DefectLines(
        defect=defect,
        fundamental_name=f_name,
        fundamental_hz=float(f0),
        modulation_name=m_name,
        modulation_hz=float(fm),
        frequency_hz=np.array([r[0] for r in rows], dtype=float),
        harmonic=np.array([r[1] for r in rows], dtype=int),
        sideband=np.array([r[2] for r in rows], dtype=int),
        label=tuple(r[3] for r in rows),
    )


@dataclass(frozen=True)
class KinematicState:
    """Angles of the bearing parts at one instant.

    All angles are measured from the same fixed reference in the positive sense. Made by
    :func:`kinematic_state`.

    Attributes
    ----------
    time : float
        The instant, s.
    inner, outer : float
        Inner and outer ring angles, rad.
    cage : float
        Cage angle of ball 0, rad.
    ball_centres : ndarray
        (Z,) angles of the ball centres, rad.
    ball_spin : float
        Absolute rotation of every ball about its own centre (the same for all balls), rad.
    """

    time: float
    inner: float
    outer: float
    cage: float
    ball_centres: np.ndarray
    ball_spin: float


def kinematic_state(freqs: BearingFrequencies, time: float) -> KinematicState:
    """Where every part of the bearing is at time ``time``.

    All parts start at angle 0 at t = 0 and turn at the frequencies ``freqs`` (rolling
    without slip, or with the ``slip`` given to :func:`bearing_frequencies`).

    Parameters
    ----------
    freqs : BearingFrequencies
        Frequencies of one operating speed (scalar speeds).
    time : float
        Time, s, at most 1e9 in magnitude (negative times run backwards).

    Returns
    -------
    KinematicState
        The angles of rings, cage and balls, rad.

    Raises
    ------
    TypeError
        If ``freqs`` is not the :class:`BearingFrequencies` of one operating speed.
    ValueError
        If ``time`` is not finite or exceeds 1e9 s in magnitude.
    """
    if not isinstance(freqs, BearingFrequencies) or np.ndim(freqs.cage_hz) != 0:
        raise TypeError("freqs must be the BearingFrequencies of one operating speed")
    t = v.bounded("time", time, MAX_TIME, "s", kind="real")
    two_pi_t = 2.0 * math.pi * t
    cage = two_pi_t * freqs.cage_hz
    pitch = 2.0 * math.pi / freqs.n_balls
    return KinematicState(
        time=t,
        inner=two_pi_t * freqs.inner_hz,
        outer=two_pi_t * freqs.outer_hz,
        cage=cage,
        ball_centres=cage + pitch * np.arange(freqs.n_balls),
        # absolute spin = cage rotation + spin relative to the cage
        ball_spin=two_pi_t * (freqs.cage_hz + freqs.ball_spin_hz),
    )
