"""The simulated measurement of an impact (hammer) modal test on a linear rotor model.

A modal hammer taps the rotor at one point (:class:`TestPoint`), a load cell in its head
records the force and an accelerometer records the response, at each point of a test plan in
turn (a roving accelerometer, as in the thesis's §5.1) or at all of them at once. The
analyser samples both channels, several hits are averaged. :func:`simulate_impact_test`
produces those records from the linear rotor model; the processing (windows, FRF estimates,
coherence) is not done here.

What is simulated, and why so
-----------------------------
Hammer
    The tip is a linear spring k between the head mass m and the (locally rigid) structure:
    the contact is half a period of m on k, a half-sine of duration T_c = π√(m/k)
    (:class:`Hammer`). Its spectrum is flat at low frequency and falls to −10 dB near 1/T_c
    (:meth:`Hammer.usable_band_hz`): a hard tip excites a wide band with little energy per
    hertz, a soft one a narrow band.
Analyser
    By default an ideal anti-aliasing filter (flat below fs/2, nothing above) is applied to
    both channels, as every FFT analyser does before it samples: the records are the Fourier
    series, up to fs/2, of the force and of the response over the record length. Because
    the same filter is on both channels the ratio of their spectra is the rotor's FRF exactly
    (in the noise-free case, to rounding, once the response has decayed), whatever the tip;
    the filter's ringing around a short pulse wraps around the record, as it does in a real
    analyser. ``Acquisition(anti_aliasing=False)`` instead samples the continuous signals
    directly: then a hammer whose spectrum reaches above fs/2 aliases, and is refused.
Rotor
    The linear model of :attr:`rotorlab.Rotor.assembled` on its free DOFs, spinning at
    ``speed``: M q̈ + (C + C_add + ΩG) q̇ + K q = f. Its modes are found once per
    accelerometer position (the accelerometer's mass loads the point it sits on): the
    state-space matrix in the coordinates of the undamped modes at rest (nearly normal for a
    lightly damped rotor, so its eigenvectors are well conditioned) is diagonalised, and every
    response is a sum over all its modes, none truncated. No time stepping: the filtered
    records follow from each mode's exact frequency response; with ``anti_aliasing=False``
    each mode's response to the half-sine is integrated in closed form.
Record length
    A single hit from rest is what is recorded: the decay a record cuts off is not wrapped
    into its start (the exact response of every mode to the hits of the record's periodic
    continuation is subtracted). A record shorter than the decay therefore leaks exactly as a
    measured one does, and :func:`simulate_impact_test` warns with how much of the slowest
    excited mode is left at the end (:class:`LeakageWarning`).
Damping
    The FE rotor has damping only where its supports have it; ``added_damping_ratio`` adds
    modal damping: every undamped mode of the rotor at rest (without the accelerometer) gets
    that fraction of critical damping, C_add = M Φ diag(2ζω) Φᵀ M (Φ mass-normalised). Unlike
    Rayleigh damping it gives every mode the same ratio, which is what a test sees on a
    lightly damped steel structure to first order. The accelerometer's mass then lowers the
    frequencies without changing C_add.
Torsion
    rotorlab's lateral model has no torsional DOFs: the moment of a hit off the shaft axis
    (``TestPoint.offset``) cannot excite the torsional mode the thesis sees in its horizontal
    FRF (§5.1); it is ignored with a :class:`TorsionIgnoredWarning`, never silently.

:func:`model_under_test` returns the rotor as tested (accelerometer masses, added damping)
as an ordinary :class:`~rotorlab.Rotor`, so that :func:`rotorlab.frf` and
:func:`rotorlab.modal` give the true FRFs and modes a test should find.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import warnings
import weakref
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq

from .. import _validate as v
from .._blas import single_threaded_blas
from ..rotor.model import Rotor
from ..rotor.supports import BallBearingSupport

__all__ = [
    "Accelerometer",
    "Acquisition",
    "ClippingWarning",
    "DoubleHitWarning",
    "Hammer",
    "HammerBandWarning",
    "ImpactTest",
    "LeakageWarning",
    "MeasurementWarning",
    "TIP_STIFFNESS",
    "TestPoint",
    "TorsionIgnoredWarning",
    "model_under_test",
    "simulate_impact_test",
]


# --- warnings -------------------------------------------------------------------------------
class MeasurementWarning(UserWarning):
    """Something in a simulated test that a real one would also suffer from."""


class LeakageWarning(MeasurementWarning):
    """The record is shorter than the response's decay: its spectrum leaks."""


class ClippingWarning(MeasurementWarning):
    """The response exceeded the accelerometer's range and was clipped."""


class DoubleHitWarning(MeasurementWarning):
    """A hit had a second contact (the hammer bounced)."""


class TorsionIgnoredWarning(MeasurementWarning):
    """An offset from the shaft axis asks for torsion, which the lateral model lacks."""


class HammerBandWarning(MeasurementWarning):
    """The hammer's force spectrum falls off inside the band asked for."""


# --- hammer ---------------------------------------------------------------------------------
#: Head mass of the hammer, kg: a light modal hammer of the size used on small rigs.
DEFAULT_HEAD_MASS = 0.16

#: Effective contact stiffness of the usual tips, N/m (the tip in series with the local
#: contact on a steel surface). Chosen so that with the 0.16 kg head the −10 dB band
#: (≈ 1.02/T_c) is ≈ 0.5 kHz (rubber), 2 kHz (plastic) and 8 kHz (steel): the orders modal
#: hammer makers give for their soft, medium and hard tips. A soft tip puts its energy into
#: the low band (the rig's modes below 200 Hz), a hard one spreads it up to the housing
#: modes near 1–1.6 kHz of thesis §5.2.
TIP_STIFFNESS = {"rubber": 4.0e5, "plastic": 6.3e6, "steel": 1.0e8}

#: Largest hammer force accepted, N (a sledge hammer on a building stays far below).
MAX_FORCE = 1e7


def _sinc(u):
    """sin(πu)/(πu) for real or complex u (numpy's sinc is real only)."""
    pu = np.pi * np.asarray(u)
    small = np.abs(pu) < 1e-3
    safe = np.where(small, 1.0, pu)
    # the series' next term, (πu)⁶/5040, is below 1e-21 where it is used
    return np.where(small, 1.0 - pu**2 / 6.0 + pu**4 / 120.0, np.sin(safe) / safe)


def _half_sine_shape(x):
    """cos(πx/2)/(1 − x²): the half-sine's spectrum relative to its value at 0, at x = 2fT_c.

    Real or complex x. The singularities at x = ±1 are removable; the shape is even, so it is
    evaluated at the x with Re x ≥ 0 as (π/2)·sinc((1 − x)/2)/(1 + x), regular there.
    """
    x = np.asarray(x)
    xp = np.where(x.real < 0.0, -x, x)
    return 0.5 * np.pi * _sinc(0.5 * (1.0 - xp)) / (1.0 + xp)


def _check_double_hit(name: str, value, contact_duration: float):
    """None or (delay s ≥ T_c, amplitude ratio in (0, 1]) as a tuple of floats."""
    if value is None:
        return None
    arr = v.vector(name, value, 2)
    delay, ratio = float(arr[0]), float(arr[1])
    if not contact_duration <= delay <= 10.0:
        raise ValueError(f"{name}=({delay:.6g}, {ratio:.6g}): its delay must lie in "
                         f"[{contact_duration:.6g}, 10] s: the second contact can only start "
                         "once the first has ended (the contact lasts T_c)")
    v.in_range(f"{name}[1] (amplitude ratio)", ratio, 0.0, 1.0, low_open=True)
    return delay, ratio


@dataclass(frozen=True)
class Hammer:
    """A modal impact hammer: a head mass on a tip that acts as a linear contact spring.

    The contact is half a period of the head mass on the tip's stiffness, a half-sine force
    of duration T_c = π√(m/k) and peak v₀√(km) for an impact speed v₀.

    Parameters
    ----------
    tip_stiffness : float, optional
        Contact stiffness of the tip, N/m, in [1, 1e15]; default the plastic tip of
        :data:`TIP_STIFFNESS` (6.3e6 N/m).
    head_mass : float, optional
        Mass of the head behind the load cell, kg, in [1e-4, 1e4]; default 0.16.
    noise : float, optional
        Rms noise of the force channel, N, in [0, 1e7]; default 0.
    name : str, optional
        Label, e.g. the tip's name (default "").

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    tip_stiffness: float = TIP_STIFFNESS["plastic"]
    head_mass: float = DEFAULT_HEAD_MASS
    noise: float = 0.0
    name: str = ""

    def __post_init__(self):
        v.in_range("tip_stiffness", v.positive("tip_stiffness", self.tip_stiffness, "N/m"),
                   1.0, v.MAX_COEFFICIENT, "N/m")
        v.in_range("head_mass", v.positive("head_mass", self.head_mass, "kg"), 1e-4, 1e4, "kg")
        v.in_range("noise", self.noise, 0.0, MAX_FORCE, "N")
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")

    @classmethod
    def with_tip(cls, tip: str, head_mass: float = DEFAULT_HEAD_MASS,
                 noise: float = 0.0) -> Hammer:
        """A hammer with one of the named tips of :data:`TIP_STIFFNESS`.

        Parameters
        ----------
        tip : {"rubber", "plastic", "steel"}
            The tip.
        head_mass : float, optional
            Head mass, kg, in [1e-4, 1e4]; default 0.16.
        noise : float, optional
            Rms force noise, N, in [0, 1e7]; default 0.

        Returns
        -------
        Hammer
            Named after the tip.
        """
        v.choice("tip", tip, tuple(TIP_STIFFNESS))
        return cls(TIP_STIFFNESS[tip], head_mass, noise, name=tip)

    @property
    def contact_duration(self) -> float:
        """T_c = π√(m/k), s: half a period of the head on the tip."""
        return math.pi * math.sqrt(self.head_mass / self.tip_stiffness)

    def _pulses(self, peak_force: float, delay: float, double_hit):
        """((start s, peak N), …) of the hit and its optional second contact."""
        pulses = [(delay, peak_force)]
        if double_hit is not None:
            pulses.append((delay + double_hit[0], peak_force * double_hit[1]))
        return tuple(pulses)

    def _check_pulse_args(self, peak_force, delay, double_hit):
        peak_force = v.in_range("peak_force", v.positive("peak_force", peak_force, "N"),
                                1e-9, MAX_FORCE, "N")
        delay = v.in_range("delay", delay, 0.0, 1e4, "s")
        double_hit = _check_double_hit("double_hit", double_hit, self.contact_duration)
        return peak_force, delay, double_hit

    def spectrum(self, freqs_hz, peak_force: float = 1.0, *, delay: float = 0.0,
                 double_hit=None) -> np.ndarray:
        """Fourier transform of the force pulse, F(f) = ∫ f(t) e^{−i2πft} dt.

        For one half-sine of peak A from t₀: F = A (2T_c/π) e^{−iω(t₀ + T_c/2)}
        cos(πx/2)/(1 − x²) with x = 2fT_c: 2AT_c/π (the impulse) at 0 Hz, −9.5 dB at 1/T_c,
        the first zero at 1.5/T_c, side lobes falling as 1/f².

        Parameters
        ----------
        freqs_hz : array_like
            Frequencies, Hz, finite (any sign).
        peak_force : float, optional
            Peak force, N, in [1e-9, 1e7]; default 1.
        delay : float, optional
            Start of the contact, s, in [0, 1e4]; default 0.
        double_hit : (float, float), optional
            (delay of a second contact after the first one's start, s, in [T_c, 10]; its peak
            relative to the first, in (0, 1]); default None.

        Returns
        -------
        ndarray
            Complex F(f), N·s, shaped like ``freqs_hz``.
        """
        f = v.real_array("freqs_hz", freqs_hz, "Hz")
        peak_force, delay, double_hit = self._check_pulse_args(peak_force, delay, double_hit)
        return self._spectrum(f, self._pulses(peak_force, delay, double_hit))

    def _spectrum(self, f, pulses):
        tc = self.contact_duration
        w = 2.0 * np.pi * f
        shape = (2.0 * tc / np.pi) * _half_sine_shape(2.0 * f * tc)
        return sum(a * np.exp(-1j * w * (t0 + 0.5 * tc)) for t0, a in pulses) * shape

    def usable_band_hz(self, drop_db: float = 10.0) -> float:
        """Frequency up to which the force spectrum stays within ``drop_db`` of its 0 Hz value.

        The exact root of |F(f)/F(0)| = 10^(−drop/20) on the main lobe (0 to its first zero at
        1.5/T_c, where it falls monotonically): 10 dB at 1.02/T_c, the usual rule "the
        band reaches 1/T_c"; 20·log₁₀3 = 9.54 dB at exactly 1/T_c; 40 dB (1 %) at 1.43/T_c.

        Parameters
        ----------
        drop_db : float, optional
            Allowed drop, dB of amplitude, in (0, 200]; default 10.

        Returns
        -------
        float
            The band's upper end, Hz.
        """
        drop = v.in_range("drop_db", drop_db, 0.0, 200.0, "dB", low_open=True)
        level = 10.0 ** (-drop / 20.0)
        x = brentq(lambda x: float(_half_sine_shape(x).real) - level, 0.0, 3.0, xtol=1e-15,
                   rtol=1e-15)
        return x / (2.0 * self.contact_duration)

    def pulse(self, fs: float, n: int, peak_force: float, *, delay: float = 0.0,
              double_hit=None) -> np.ndarray:
        """The force, sampled at t_k = k/fs, k = 0 … n − 1, without any filter.

        Parameters
        ----------
        fs : float
            Sampling rate, Hz, in (0, 1e7].
        n : int
            Number of samples, in [1, 1e8].
        peak_force : float
            Peak force, N, in [1e-9, 1e7].
        delay : float, optional
            Start of the contact, s, in [0, 1e4]; default 0.
        double_hit : (float, float), optional
            As :meth:`spectrum`; default None.

        Returns
        -------
        ndarray
            (n,) force, N.
        """
        fs = v.in_range("fs", fs, 0.0, v.MAX_FREQUENCY, "Hz", low_open=True)
        n = v.integer("n", n, 1, 10**8)
        peak_force, delay, double_hit = self._check_pulse_args(peak_force, delay, double_hit)
        return self._pulse_samples(np.arange(n) / fs, self._pulses(peak_force, delay,
                                                                    double_hit))

    def _pulse_samples(self, t, pulses):
        tc = self.contact_duration
        out = np.zeros(t.shape)
        for t0, a in pulses:
            s = t - t0
            inside = (s >= 0.0) & (s <= tc)
            out[inside] += a * np.sin(np.pi * s[inside] / tc)
        return out


# --- accelerometer, acquisition, test points ------------------------------------------------
#: g, m/s² (for the defaults written in g)
_G = 9.80665


@dataclass(frozen=True)
class Accelerometer:
    """A uniaxial accelerometer.

    Parameters
    ----------
    sensitivity : float, optional
        V/(m/s²), in [1e-9, 1e3]; default 100 mV/g (0.0102 V/(m/s²)). Only
        :attr:`ImpactTest.response_volts` uses it.
    mass : float, optional
        Mass, kg, in [0, 10]; default 0 (no loading). Added to both translations of the point
        it is mounted on (a light uniaxial sensor of 5–10 g is typical).
    noise : float, optional
        Rms noise on the response, m/s², in [0, 1e9]; default 0.
    snr_db : float, optional
        Instead of ``noise``: signal-to-noise ratio, dB, in [−100, 300], the rms of each
        channel's noise-free record over the rms of its noise; default None.
    full_scale : float, optional
        Range, m/s² (peak), in (0, 1e9]; default 50 g (490 m/s², a 100 mV/g sensor at
        ±5 V). Beyond it the record is clipped and flagged.

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range, or both ``noise`` and
        ``snr_db`` are given.
    """

    sensitivity: float = 0.1 / _G
    mass: float = 0.0
    noise: float = 0.0
    snr_db: float | None = None
    full_scale: float = 50.0 * _G

    def __post_init__(self):
        v.in_range("sensitivity", self.sensitivity, 1e-9, 1e3, "V/(m/s²)")
        v.in_range("mass", self.mass, 0.0, 10.0, "kg")
        v.in_range("noise", self.noise, 0.0, 1e9, "m/s²")
        if self.snr_db is not None:
            v.in_range("snr_db", self.snr_db, -100.0, 300.0, "dB")
            if self.noise:
                raise ValueError(f"noise={self.noise:.6g} m/s² and snr_db={self.snr_db:.6g} dB: "
                                 "give the noise either way, not both")
        v.in_range("full_scale", self.full_scale, 0.0, 1e9, "m/s²", low_open=True)


@dataclass(frozen=True)
class Acquisition:
    """The analyser's settings.

    Parameters
    ----------
    fs : float, optional
        Sampling rate, Hz, in [1, 1e7]; default 2560.
    record_length : float, optional
        Length of one record, s, > 0: fs × record_length rounds to the number of samples,
        at least 16; default 2.
    pretrigger : float, optional
        Time before the hit, s, in [0, record_length); default 0.01.
    n_averages : int, optional
        Hits averaged, in [1, 10000]; default 5.
    band_hz : float, optional
        The band of interest (the analyser's span), Hz, in (0, fs/2]; default fs/2.56,
        the analysers' usual ratio (the rest is the anti-aliasing filter's transition).
    anti_aliasing : bool, optional
        Apply an ideal anti-aliasing filter to both channels (default True; see the module
        docstring). False samples the continuous signals.
    exponential_tau : float, optional
        Time constant of the exponential window the processing should apply, s, > 0
        (stored only: windows are applied by the processing). Default None.
    force_window : float, optional
        Length of the force window from the record's start, s, in (pretrigger,
        record_length] (stored only). Default None.

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range; ``band_hz`` above fs/2
        means ``fs`` is too low for the band asked.
    """

    fs: float = 2560.0
    record_length: float = 2.0
    pretrigger: float = 0.01
    n_averages: int = 5
    band_hz: float | None = None
    anti_aliasing: bool = True
    exponential_tau: float | None = None
    force_window: float | None = None

    def __post_init__(self):
        fs = v.in_range("fs", self.fs, 1.0, v.MAX_FREQUENCY, "Hz")
        length = v.positive("record_length", self.record_length, "s")
        n = round(fs * length)
        if n < 16:
            raise ValueError(f"record_length={length:.6g} s: at fs={fs:.6g} Hz it holds {n} "
                             "samples; at least 16 are needed")
        v.allocation("record_length", length, n)
        v.in_range("pretrigger", self.pretrigger, 0.0, n / fs, "s", high_open=True)
        v.integer("n_averages", self.n_averages, 1, 10_000)
        if self.band_hz is not None:
            band = v.positive("band_hz", self.band_hz, "Hz")
            if band > 0.5 * fs:
                raise ValueError(f"band_hz={band:.6g} Hz is above the Nyquist frequency "
                                 f"fs/2 = {0.5 * fs:.6g} Hz: fs={fs:.6g} Hz is too low for the "
                                 f"band asked; raise fs to at least {2.56 * band:.6g} Hz "
                                 "(2.56 × band_hz, the analysers' ratio)")
        v.flag("anti_aliasing", self.anti_aliasing)
        if self.exponential_tau is not None:
            v.positive("exponential_tau", self.exponential_tau, "s")
        if self.force_window is not None:
            v.in_range("force_window", self.force_window, self.pretrigger, n / fs, "s",
                       low_open=True)

    @property
    def n_samples(self) -> int:
        """Samples per record, round(fs × record_length)."""
        return round(self.fs * self.record_length)

    @property
    def duration(self) -> float:
        """The record's exact length n_samples/fs, s."""
        return self.n_samples / self.fs

    @property
    def band(self) -> float:
        """The band of interest, Hz (``band_hz`` or fs/2.56)."""
        return self.fs / 2.56 if self.band_hz is None else float(self.band_hz)

    @property
    def frequency_resolution(self) -> float:
        """fs/n_samples, Hz."""
        return self.fs / self.n_samples


DIRECTIONS = ("x", "y")


@dataclass(frozen=True)
class TestPoint:
    """A point of the test plan: where the hammer hits or the accelerometer sits.

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0 (checked against the rotor by :func:`simulate_impact_test`).
    direction : {"x", "y"}
        "x" horizontal, "y" vertical (rotorlab's axes; gravity is −y).
    offset : float, optional
        Distance of the hit's line of action from the shaft axis, m, |offset| ≤ 100; default
        0. A tangential hit excites torsion, which the lateral model has no DOFs for: a
        non-zero offset is ignored with a :class:`TorsionIgnoredWarning`.
    housing : bool, optional
        The point is on the housing of the bearing at ``node`` instead of on the shaft
        (default False).

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    __test__ = False  # not a pytest test class despite its name

    node: int
    direction: str
    offset: float = 0.0
    housing: bool = False

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.choice("direction", self.direction, DIRECTIONS)
        v.in_range("offset", self.offset, -v.MAX_LENGTH, v.MAX_LENGTH, "m")
        v.flag("housing", self.housing)

    @classmethod
    def at(cls, rotor: Rotor, z: float, direction: str, **kwargs) -> TestPoint:
        """The point at the shaft node at axial position ``z`` (m), see
        :meth:`rotorlab.Rotor.node_at` (which raises when no node lies there).

        Parameters
        ----------
        rotor : Rotor
            The rotor.
        z : float
            Axial position, m.
        direction : {"x", "y"}
            As the class.
        **kwargs
            ``offset``, ``housing`` as the class.

        Returns
        -------
        TestPoint
        """
        v.instance("rotor", rotor, Rotor)
        return cls(rotor.node_at(z), direction, **kwargs)

    def label(self) -> str:
        """A short name of the point.

        Returns
        -------
        str
            E.g. "node 20 x" or "housing 5 y".
        """
        return f"{'housing' if self.housing else 'node'} {self.node} {self.direction}"


# --- result ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class ImpactTest:
    """The records of a simulated impact test, made by :func:`simulate_impact_test`.

    No window is applied; the force and response records share the time axis.

    Attributes
    ----------
    fs : float
        Sampling rate, Hz.
    time : ndarray
        (n_t,) sample times, s, from 0.
    force : ndarray
        (n_avg, n_t) force records, N (noise included).
    response : ndarray
        (n_avg, n_points, n_t) acceleration records, m/s² (noise and clipping included).
        With a roving accelerometer, record [a, p] is the a-th hit measured at point p.
    hit, points : TestPoint, tuple of TestPoint
        Where the hammer hit and where the responses were measured.
    hit_dof : int
        Global DOF index of the hit (``rotor.assembled`` numbering; ``rl.frf`` accepts it).
    point_dofs : ndarray of int
        (n_points,) global DOF indices of the responses.
    clipped : ndarray of bool
        (n_avg, n_points): the record exceeded the accelerometer's full scale.
    double_hit : ndarray of bool
        (n_avg,): the hit had a second contact.
    residual_decay : float
        The largest amplitude left at the end of the record, relative to its value at the
        hit, of the modes that the test excites and measures in the band: above 0.01 the
        records leak (a :class:`LeakageWarning` was issued).
    noise_rms : ndarray
        (n_points,) rms of the noise added to each response channel, m/s².
    rotor : Rotor
        The rotor as given (without accelerometer or added damping; see :meth:`model`).
    speed : float
        Shaft speed, rad/s.
    added_damping_ratio : float
        The modal damping added, fraction of critical.
    roving : bool
        One accelerometer moved from point to point (True) or one per point, all mounted.
    hammer, accelerometer, acquisition : Hammer, Accelerometer, Acquisition
        The equipment and settings.
    peak_force : float
        Peak of the (first) contact force, N.
    description : str
        What was simulated, in words.
    """

    fs: float
    time: np.ndarray
    force: np.ndarray
    response: np.ndarray
    hit: TestPoint
    points: tuple
    hit_dof: int
    point_dofs: np.ndarray
    clipped: np.ndarray
    double_hit: np.ndarray
    residual_decay: float
    noise_rms: np.ndarray
    rotor: Rotor
    speed: float
    added_damping_ratio: float
    roving: bool
    hammer: Hammer
    accelerometer: Accelerometer
    acquisition: Acquisition
    peak_force: float
    description: str

    @property
    def n_averages(self) -> int:
        """Number of hits (records per point)."""
        return self.force.shape[0]

    @property
    def n_points(self) -> int:
        """Number of response points."""
        return self.response.shape[1]

    @property
    def any_clipped(self) -> bool:
        """True when any record was clipped."""
        return bool(self.clipped.any())

    @property
    def response_volts(self) -> np.ndarray:
        """The response records as the accelerometer's output voltage, V."""
        return self.response * self.accelerometer.sensitivity

    def model(self, point: int = 0) -> Rotor:
        """The rotor that produced the records of one point, as tested.

        With the accelerometer mass(es) where they were during that point's records and the
        added damping; :func:`rotorlab.frf` of it from :attr:`hit_dof` to
        ``point_dofs[point]`` is the FRF the records measure.

        Parameters
        ----------
        point : int, optional
            Index into :attr:`points`, in [0, n_points − 1]; default 0.

        Returns
        -------
        Rotor
        """
        point = v.integer("point", point, 0, self.n_points - 1)
        mounted = [self.points[point]] if self.roving else list(self.points)
        return model_under_test(self.rotor, mounted, accelerometer_mass=self.accelerometer.mass,
                                added_damping_ratio=self.added_damping_ratio)


# --- the rotor as tested --------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class _TestAttachments:
    """Private support: the accelerometers' masses and the added damping on a rotor's global
    DOFs, stamped after every other support (so that the housings' DOFs already exist)."""

    mass: np.ndarray  # (n,) added to the diagonal of M, kg
    damping: np.ndarray  # (n, n) added to C, N·s/m (N·m·s/rad on tilts)
    node: int = 0  # the Rotor checks every support's node

    def _stamp(self, asm):
        n = self.mass.size
        if asm.n != n:  # pragma: no cover - only if someone reorders the supports
            raise ValueError("the test attachments must be the rotor's last support")
        asm.add(np.arange(n), M=np.diag(self.mass), C=self.damping)
        return None


def _check_rotor(rotor) -> Rotor:
    v.instance("rotor", rotor, Rotor, "rotorlab Rotor")
    for i, s in enumerate(rotor.supports):
        if isinstance(s, BallBearingSupport) and s.load is None:
            raise ValueError(f"rotor: supports[{i}] (ball bearing at node {s.node}) has no "
                             "operating load, so no stiffness: linearise the rotor first, "
                             "rl.linearise_ball_bearings(rotor) (rig.thesis_rig returns it "
                             "linearised)")
    asm = rotor.assembled
    if asm.free.size == 0:
        raise ValueError("rotor: its joints fix every degree of freedom; nothing can respond")
    return rotor


def _modal_damping(M, K, zeta: float):
    """(w², Φ) of the undamped rotor and C_add = MΦ diag(2ζω) ΦᵀM; refuses rigid-body modes."""
    w2, phi = sla.eigh(K, M, check_finite=False)
    top = max(abs(w2[-1]), 1e-300)
    if w2[0] <= 1e-12 * top:
        raise ValueError(
            "rotor: it has a rigid-body mode (a motion no support resists, natural frequency "
            f"{math.sqrt(max(w2[0], 0.0)) / (2 * math.pi):.3g} Hz): an impact sets it drifting "
            "and no record decays; support it, e.g. on soft springs as a free-free test hangs "
            "the shaft")
    if zeta == 0.0:
        return w2, phi, np.zeros_like(M)
    mphi = M @ phi
    return w2, phi, (mphi * (2.0 * zeta * np.sqrt(w2))) @ mphi.T


def _location_dofs(rotor: Rotor, point: TestPoint, name: str) -> np.ndarray:
    """The two global translation DOFs (x, y) of a point, checked against the rotor."""
    last = rotor.n_nodes - 1
    if point.node > last:
        raise ValueError(f"{name}.node={point.node}: the point is off the shaft, whose nodes "
                         f"are 0 … {last}")
    if not point.housing:
        return 4 * point.node + np.arange(2)
    asm = rotor.assembled
    for i, dofs in asm.housing_dofs.items():
        if rotor.supports[i].node == point.node:
            return np.asarray(dofs)
    where = sorted(rotor.supports[i].node for i in asm.housing_dofs)
    raise ValueError(f"{name}: there is no bearing housing at node {point.node} (housings at "
                     f"nodes {where or 'none'}); set housing=False for the shaft")


def _point_dof(rotor: Rotor, point: TestPoint, name: str) -> int:
    dof = int(_location_dofs(rotor, point, name)[DIRECTIONS.index(point.direction)])
    if dof not in set(rotor.assembled.free.tolist()):
        raise ValueError(f"{name}={point.label()}: that DOF is fixed by a joint, nothing moves "
                         "there")
    return dof


def model_under_test(rotor: Rotor, points=(), *, accelerometer_mass: float = 0.0,
                     added_damping_ratio: float = 0.0) -> Rotor:
    """The rotor as a test sees it: accelerometer masses at the points, added modal damping.

    The same model :func:`simulate_impact_test` computes its records from, as an ordinary
    Rotor for :func:`rotorlab.frf` and :func:`rotorlab.modal`.

    Parameters
    ----------
    rotor : Rotor
        The (linear) rotor.
    points : sequence of TestPoint, optional
        Where accelerometers are mounted (one per distinct location, whatever the
        direction); default none.
    accelerometer_mass : float, optional
        Mass of each accelerometer, kg, in [0, 10]; default 0.
    added_damping_ratio : float, optional
        Modal damping added to every undamped mode of ``rotor`` at rest, fraction of
        critical, in [0, 1); default 0.

    Returns
    -------
    Rotor
        ``rotor`` with one more (private) support holding the masses and the damping.

    Raises
    ------
    TypeError, ValueError
        If an argument is invalid, a point is not on the rotor, a ball bearing is not
        linearised or the rotor has a rigid-body mode.
    """
    rotor = _check_rotor(rotor)
    pts = v.items_of("points", points, TestPoint)
    mass = v.in_range("accelerometer_mass", accelerometer_mass, 0.0, 10.0, "kg")
    zeta = v.in_range("added_damping_ratio", added_damping_ratio, 0.0, 1.0, high_open=True)
    asm = rotor.assembled
    n = asm.M.shape[0]
    added_mass = np.zeros(n)
    for loc in {tuple(_location_dofs(rotor, p, f"points[{i}]")) for i, p in enumerate(pts)}:
        added_mass[list(loc)] += mass
    M, K, _, _ = asm.reduced()
    _, _, c_add = _modal_damping(M, K, zeta)
    damping = np.zeros((n, n))
    damping[np.ix_(asm.free, asm.free)] = c_add
    name = f"{rotor.name} as tested".strip()
    supports = rotor.supports + (_TestAttachments(added_mass, damping),)
    return dataclasses.replace(rotor, supports=supports, name=name)


# --- the modal engine -----------------------------------------------------------------------
@dataclass(frozen=True)
class _Modes:
    """One model's complex modes, reduced to what the records of one hit need.

    The state matrix is real, so its modes come in conjugate pairs (λ, r) and (λ̄, r̄); only
    one of each pair is kept (Im λ > 0, ``factor`` 2) besides the real eigenvalues of
    overdamped modes (``factor`` 1). lam (m,) eigenvalues 1/s; residue (n_out, m)
    displacement residues, q_p(t) = Re Σ_j factor_j r_pj ∫ e^{λ_j(t−τ)} f(τ) dτ; direct
    (n_out,) the M⁻¹ entry (the acceleration's feed-through)."""

    lam: np.ndarray
    residue: np.ndarray
    factor: np.ndarray
    direct: np.ndarray

    def total(self, values) -> np.ndarray:
        """Σ over all the modes of a quantity that is conjugate on the pair: Re Σ factor·x."""
        return (values * self.factor).real.sum(axis=-1)


@dataclass(frozen=True)
class _Decomposition:
    """Eigen-solution of one model, independent of the hit: undamped modes (ω, Φ) and the
    state matrix's eigenvalues, eigenvectors and their LU factors."""

    omega: np.ndarray
    phi: np.ndarray
    lam: np.ndarray
    vec: np.ndarray
    lu: tuple


#: Tolerance of the residue identities Σ r = 0 and Σ rλ = M⁻¹ (relative to the sums of
#: magnitudes): a well-conditioned eigenbasis meets them to ~1e-14; a (nearly) defective one
#: (two modes coalescing) does not, and its modal sum would be inaccurate.
_IDENTITY_TOL = 1e-9

#: Decompositions kept for reuse (a roving test in x and then in y needs the same ones; each
#: is ~1 MB for the thesis rig), keyed by the rotor (by identity, held weakly) and the model.
_CACHE_SIZE = 24
_CACHE: OrderedDict = OrderedDict()


def _decompose(M, K, C, eig=None) -> _Decomposition:
    """Complex modes of M q̈ + C q̇ + K q = f on the free DOFs (C may hold ΩG).

    In mass-normalised undamped modal coordinates q = Φη the state s = [ωη; η̇] obeys
    ṡ = [[0, diag ω], [−diag ω, −ΦᵀCΦ]] s + [0; Φᵀf]: skew plus a small damping block, so the
    eigenvectors V are nearly orthogonal and the modal sum loses little to rounding.
    """
    w2, phi = sla.eigh(K, M, check_finite=False) if eig is None else eig
    omega = np.sqrt(w2)
    n = omega.size
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.diag(omega)
    a[n:, :n] = -np.diag(omega)
    a[n:, n:] = -(phi.T @ C @ phi)
    lam, vec = sla.eig(a, check_finite=False, overwrite_a=True)
    return _Decomposition(omega, phi, lam, vec, sla.lu_factor(vec, check_finite=False))


_CACHE_LOCK = threading.Lock()


def _cached_decomposition(rotor, key, build) -> _Decomposition:
    """``build()``, or its result for the same rotor object and key kept from before."""
    full = (id(rotor),) + key
    with _CACHE_LOCK:
        hit = _CACHE.get(full)
        if hit is not None and hit[0]() is rotor:
            _CACHE.move_to_end(full)
            return hit[1]
    dec = build()
    with _CACHE_LOCK:
        # the entry leaves with its rotor (the id may then be reused by another object)
        _CACHE[full] = (weakref.ref(rotor, lambda _, k=full: _forget(k)), dec)
        while len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    return dec


def _forget(key) -> None:
    with _CACHE_LOCK:
        _CACHE.pop(key, None)


def _modes(dec: _Decomposition, hit: int, rows) -> _Modes:
    """The residues of a unit force at free DOF ``hit`` seen at free DOFs ``rows``."""
    n = dec.omega.size
    b = sla.lu_solve(dec.lu, np.concatenate([np.zeros(n), dec.phi[hit]]), check_finite=False)
    residue = ((dec.phi[rows] / dec.omega) @ dec.vec[:n]) * b
    direct = dec.phi[rows] @ dec.phi[hit]
    lam = dec.lam
    # the impulse response starts at rest with velocity M⁻¹e: Σr = 0, Σrλ = M⁻¹ (row h)
    err0 = np.abs(residue.sum(axis=1)) / np.maximum(np.abs(residue).sum(axis=1), 1e-300)
    err1 = (np.abs((residue * lam).sum(axis=1) - direct)
            / np.maximum(np.abs(residue * lam).sum(axis=1), 1e-300))
    err = max(err0.max(initial=0.0), err1.max(initial=0.0))
    if err > _IDENTITY_TOL:
        raise ValueError(
            "rotor: its modes at this speed and damping are (nearly) defective (two "
            "eigenvalues coalesce), so the modal superposition would be inaccurate (error "
            f"{err:.1e}); change speed or added_damping_ratio a little")
    keep = lam.imag >= 0.0  # LAPACK returns each pair's members as exact conjugates
    factor = np.where(lam[keep].imag > 0.0, 2.0, 1.0)
    return _Modes(lam[keep], residue[:, keep], factor, direct)


def _pulse_laplace(lam, pulses, tc, ref):
    """Σ_i ∫ f_i(t) e^{−λ(t − ref)} dt for the half-sines (start t_i, peak A_i): the exact
    modal weight of the pulses, as the Fourier transform at ω = −iλ."""
    shape = (2.0 * tc / np.pi) * _half_sine_shape(-1j * lam * tc / np.pi)
    return sum(a * np.exp(lam * (ref - t0 - 0.5 * tc)) for t0, a in pulses) * shape


def _modal_sum(modes: _Modes, coef, iw):
    """Σ over all modes of c_j/(iω − λ_j), (n_out, n_f), from the kept half: a pair adds
    c/(iω − λ) + c̄/(iω − λ̄) = (2Re c·iω − 2Re(cλ̄)) / (|λ|² − ω² − 2iω Re λ), one
    reciprocal per pair and bin instead of two."""
    lam = modes.lam
    pair = modes.factor == 2.0
    out = np.zeros((coef.shape[0], iw.size), dtype=complex)
    if pair.any():
        lp, cp = lam[pair], coef[:, pair]
        w = iw.imag
        # 1/den with den = |λ|² − ω² − 2iω Re λ, written in place: this is the costly part
        den = np.empty((lp.size, w.size), dtype=complex)
        np.subtract.outer(np.abs(lp) ** 2, w**2, out=den.real)
        np.multiply.outer(-2.0 * lp.real, w, out=den.imag)
        np.reciprocal(den, out=den)
        alpha = (-2.0 * (cp * lp.conj()).real).astype(complex)
        beta = (2.0 * cp.real).astype(complex)
        out += alpha @ den + iw * (beta @ den)
    if not pair.all():
        out += coef[:, ~pair] @ (1.0 / (iw[None, :] - lam[~pair][:, None]))
    return out


def _inertance(modes: _Modes, f_hz):
    """H_a(f) = (iω)² Σ_j r_j/(iω − λ_j) = M⁻¹ + Σ_j r_j λ_j²/(iω − λ_j), (n_out, n_f).

    Equal in exact arithmetic (Σr = 0, Σrλ = M⁻¹); in floating point the first form errs by
    ω·|Σr| (absolute), the second by |Σrλ − M⁻¹|, which is small against the inertance
    (∝ ω²) only well above 0 Hz: each bin takes the form with the smaller error."""
    r, lam = modes.residue, modes.lam
    iw = 2j * np.pi * np.asarray(f_hz, dtype=float)
    eps = np.finfo(float).eps
    err0 = np.abs(modes.total(r)) + eps * modes.total(np.abs(r))
    err1 = np.abs(modes.total(r * lam) - modes.direct) + eps * modes.total(np.abs(r * lam))
    split = (np.abs(iw)[None, :] * err0[:, None] > err1[:, None]).any(axis=0)
    out = np.empty((r.shape[0], iw.size), dtype=complex)
    low = ~split
    if low.any():
        out[:, low] = iw[low] ** 2 * _modal_sum(modes, r, iw[low])
    if split.any():
        out[:, split] = modes.direct[:, None] + _modal_sum(modes, r * lam**2, iw[split])
    return out


def _records_filtered(modes: _Modes, hammer: Hammer, pulses, fs: float, n_t: int):
    """Force and response records through an ideal anti-aliasing filter, for one hit.

    The Fourier series (period T = n_t/fs, harmonics below fs/2) of the pulse times the exact
    inertance H_a(f_k) = (iω_k)² Σ_j r_j/(iω_k − λ_j) gives the periodic response; the
    decay left over from the hits of the earlier periods, Σ_j r_j λ_j² L_j e^{λ_j(t+T)}/(1 −
    e^{λ_jT}) with L_j the pulse's exact modal weight, is subtracted (only where e^{λT} is
    not negligible in double precision).
    """
    period = n_t / fs
    f_k = np.arange(n_t // 2 + 1) * (fs / n_t)
    spec = hammer._spectrum(f_k, pulses)
    if n_t % 2 == 0:
        spec[-1] = 0.0  # the filter passes |f| < fs/2 only: no ambiguous Nyquist term
    lam, r = modes.lam, modes.residue
    force = np.fft.irfft(fs * spec, n_t)
    response = np.fft.irfft(fs * _inertance(modes, f_k) * spec, n_t)
    slow = lam.real * period > -40.0  # e^{λT} > 4e-18: its wrapped decay is not rounding
    if slow.any():
        ls = lam[slow]
        wrap = 1.0 - np.exp(ls * period)
        if np.abs(wrap).min() < 1e-9:
            # an (all but) undamped mode on a harmonic of 1/T: the periodic response is
            # unbounded there and the records would be rounding
            f_hz = abs(ls[np.argmin(np.abs(wrap))].imag) / (2 * np.pi)
            raise ValueError(
                f"acquisition.record_length={period:.6g} s: the rotor's mode at {f_hz:.6g} Hz "
                "is (nearly) undamped and falls on a harmonic of 1/record_length, where the "
                "filtered record of a hit is ill-conditioned; give the model damping "
                "(added_damping_ratio) or change record_length")
        weight = _pulse_laplace(ls, pulses, hammer.contact_duration, period)
        coef = r[:, slow] * (modes.factor[slow] * ls**2 * weight / wrap)
        t = np.arange(n_t) / fs
        response -= (coef @ np.exp(ls[:, None] * t[None, :])).real
    return force, response


def _exp_diff(mu, lam, s):
    """(e^{μs} − e^{λs})/(μ − λ), stable when (μ − λ)s is small (series of e^{λs} s φ₁)."""
    d = (mu - lam) * s
    small = np.abs(d) < 1e-2
    safe = np.where(small, 1.0, mu - lam)
    direct = (np.exp(mu * s) - np.exp(lam * s)) / safe
    # φ₁(d) = (e^d − 1)/d to d⁵: the next term, d⁶/5040, is below 2e-16 for |d| < 1e-2
    series = s * np.exp(lam * s) * (1 + d / 2 + d**2 / 6 + d**3 / 24 + d**4 / 120
                                    + d**5 / 720)
    return np.where(small, series, direct)


def _records_sampled(modes: _Modes, hammer: Hammer, pulses, fs: float, n_t: int):
    """Force and response sampled without a filter, from rest at t = 0: each mode's exact
    response to each half-sine, ∫₀ˢ e^{λ(s−u)} sin(au) du = [ψ(ia) − ψ(−ia)]/(2i) with
    ψ(μ) = (e^{μs} − e^{λs})/(μ − λ) during the contact, then free decay from its end."""
    tc = hammer.contact_duration
    a = np.pi / tc
    t = np.arange(n_t) / fs
    lam, r = modes.lam, modes.residue
    z = np.zeros((lam.size, n_t), dtype=complex)  # the kept half of the modes
    lc = lam[:, None]
    for t0, amp in pulses:
        s = t - t0
        inside = (s >= 0.0) & (s <= tc)
        after = s > tc
        si = s[inside][None, :]
        z[:, inside] += amp * (_exp_diff(1j * a, lc, si) - _exp_diff(-1j * a, lc, si)) / 2j
        end = (_exp_diff(1j * a, lam, tc) - _exp_diff(-1j * a, lam, tc)) / 2j
        z[:, after] += amp * end[:, None] * np.exp(lc * (s[after][None, :] - tc))
    force = hammer._pulse_samples(t, pulses)
    response = modes.direct[:, None] * force + ((r * (modes.factor * lam**2)) @ z).real
    return force, response


# --- the test -------------------------------------------------------------------------------
def _check_seed(seed):
    if seed is None:
        return None
    return v.integer("seed", seed, 0, None)


def _alias_check(hammer: Hammer, acq: Acquisition):
    """Without the filter, refuse a hammer whose spectrum above fs/2 exceeds 1 % of F(0)."""
    tc = hammer.contact_duration
    x_n = acq.fs * tc  # x = 2 f T_c at f = fs/2
    # side lobes fall monotonically: the largest level above fs/2 is within two lobes of it
    x = np.linspace(x_n, x_n + 4.0, 4001)
    level = float(np.abs(_half_sine_shape(x)).max())
    if level > 0.01:
        tip = f"the {hammer.name} tip" if hammer.name else "the hammer"
        fs_min = 2.0 * math.sqrt(101.0) / (2.0 * tc)  # 1/(x² − 1) ≤ 1 % bounds every lobe
        raise ValueError(
            f"acquisition.fs={acq.fs:.6g} Hz is too low for {tip} without an anti-aliasing "
            f"filter: its force spectrum (T_c = {1e3 * tc:.3g} ms) is still {100 * level:.3g} % "
            f"of its peak above the Nyquist frequency {0.5 * acq.fs:.6g} Hz and would alias "
            f"into the records; raise fs to at least {fs_min:.4g} Hz, use a softer tip, or "
            "set anti_aliasing=True")


def _leakage(modes_list, acq: Acquisition, t_hit: float):
    """Largest amplitude left at the record's end of the excited in-band modes, and that
    mode's (frequency Hz, damping ratio, record length needed for 1 % s)."""
    worst, info = 0.0, None
    for modes in modes_list:
        lam = modes.lam
        inband = (lam.imag >= 0.0) & (lam.imag <= 2.0 * np.pi * acq.band)
        if not inband.any():
            continue
        weight = np.abs(modes.residue * lam**2).max(axis=0)
        excited = inband & (weight >= 1e-3 * weight[inband].max())
        left = np.exp(lam.real * (acq.duration - t_hit))
        j = int(np.argmax(np.where(excited, left, -1.0)))
        if excited[j] and left[j] > worst:
            sigma = -lam[j].real
            need = t_hit + math.log(100.0) / sigma if sigma > 0 else math.inf
            worst = float(left[j])
            info = (lam[j].imag / (2 * np.pi), sigma / abs(lam[j]), need)
    return worst, info


#: Frames from warnings.warn to the caller of simulate_impact_test (its BLAS decorator adds
#: one).
_STACK = 3


@single_threaded_blas()
def simulate_impact_test(rotor: Rotor, hit: TestPoint, points, *, hammer: Hammer | None = None,
                         accelerometer: Accelerometer | None = None,
                         acquisition: Acquisition | None = None, speed: float = 0.0,
                         added_damping_ratio: float = 0.0, peak_force: float = 100.0,
                         double_hit=None, double_hit_averages=None, roving: bool = True,
                         seed: int | None = None) -> ImpactTest:
    """Simulate an impact test of a linear rotor: force and acceleration records per hit.

    The records are exact for the linear model (module docstring): with an ideal
    anti-aliasing filter (the default) and no noise, the ratio of a response record's DFT to
    the force record's DFT is the model's inertance (:func:`rotorlab.frf` of
    :meth:`ImpactTest.model`) to rounding, once the response has decayed within the record.

    Parameters
    ----------
    rotor : Rotor
        The linear rotor (ball bearings linearised, as :func:`rotorlab.rig.thesis_rig`
        returns them), with no rigid-body mode.
    hit : TestPoint
        Where and in which direction the hammer hits (the force acts along +direction).
    points : sequence of TestPoint
        The response points, at least one; each accelerometer measures along its direction.
    hammer : Hammer, optional
        Default ``Hammer()`` (plastic tip).
    accelerometer : Accelerometer, optional
        Default ``Accelerometer()`` (massless, noise-free, 50 g range).
    acquisition : Acquisition, optional
        Default ``Acquisition()`` (2560 Hz, 2 s, 5 averages).
    speed : float, optional
        Shaft speed, rad/s, 0 or in [1e-23, 1e7] (the gyroscopic matrix acts); default 0.
    added_damping_ratio : float, optional
        Modal damping added to every mode of the rotor at rest, fraction of critical, in
        [0, 1) (module docstring); default 0.
    peak_force : float, optional
        Peak of the contact force, N, in [1e-9, 1e7]; default 100 (a light tap).
    double_hit : (float, float), optional
        A second contact: (its delay after the first one's start, s, in [T_c, 10]; its peak
        relative to the first, in (0, 1]). Default None.
    double_hit_averages : sequence of int, optional
        The hits (indices in [0, n_averages − 1]) that have the double hit; default all.
    roving : bool, optional
        True (default): one accelerometer moved from point to point (thesis §5.1), its mass
        at the measured point only; False: one accelerometer per point, all mounted at once.
    seed : int, optional
        Seed of the noise, ≥ 0; default None (fresh noise).

    Returns
    -------
    ImpactTest
        The records, flags and what was simulated.

    Raises
    ------
    TypeError, ValueError
        If an argument is invalid; a point is off the shaft, on a missing housing or on a DOF
        a joint fixes; the record does not hold the hit; ``anti_aliasing=False`` with a
        hammer whose spectrum reaches above fs/2 (fs too low: aliasing); the rotor has a
        rigid-body mode or an unlinearised ball bearing.

    Warns
    -----
    LeakageWarning
        The record ends before the response has decayed to 1 % (says by how much).
    ClippingWarning, DoubleHitWarning
        Records clipped or hits doubled (also flagged in the result).
    TorsionIgnoredWarning
        A point has an offset from the shaft axis.
    HammerBandWarning
        The hammer's force falls by more than 10 dB inside the band of interest.
    """
    rotor = _check_rotor(rotor)
    hammer = Hammer() if hammer is None else v.instance("hammer", hammer, Hammer)
    accelerometer = Accelerometer() if accelerometer is None else v.instance(
        "accelerometer", accelerometer, Accelerometer)
    acq = Acquisition() if acquisition is None else v.instance("acquisition", acquisition,
                                                               Acquisition)
    v.instance("hit", hit, TestPoint)
    pts = v.items_of("points", points, TestPoint)
    if not pts:
        raise ValueError("points is empty: give at least one response TestPoint")
    speed = v.speed("speed", speed)
    zeta = v.in_range("added_damping_ratio", added_damping_ratio, 0.0, 1.0, high_open=True)
    peak_force, _, double_hit = hammer._check_pulse_args(peak_force, 0.0, double_hit)
    roving = v.flag("roving", roving)
    seed = _check_seed(seed)
    n_avg, n_t, fs = acq.n_averages, acq.n_samples, float(acq.fs)
    if double_hit_averages is None:
        doubled = np.full(n_avg, double_hit is not None)
    else:
        if not isinstance(double_hit_averages, list | tuple | np.ndarray):
            raise TypeError("double_hit_averages must be a sequence of hit indices, got "
                            f"{type(double_hit_averages).__name__}")
        doubled = np.zeros(n_avg, dtype=bool)
        for i, a in enumerate(double_hit_averages):
            doubled[v.integer(f"double_hit_averages[{i}]", a, 0, n_avg - 1)] = True
        doubled &= double_hit is not None
    v.allocation("points", f"{len(pts)} points", n_avg * len(pts) * n_t)

    # the hit must lie wholly inside the record
    tc = hammer.contact_duration
    t_hit = float(acq.pretrigger)
    end = t_hit + tc + (double_hit[0] if doubled.any() else 0.0)
    if end > acq.duration:
        raise ValueError(f"acquisition.pretrigger={t_hit:.6g} s: the hit (contact "
                         f"{1e3 * tc:.3g} ms{', with its double hit' if doubled.any() else ''}) "
                         f"ends at {end:.6g} s, after the record's end {acq.duration:.6g} s")
    if not acq.anti_aliasing:
        _alias_check(hammer, acq)
    band10 = hammer.usable_band_hz(10.0)
    if band10 < acq.band:
        warnings.warn(HammerBandWarning(
            f"the hammer's force spectrum (T_c = {1e3 * tc:.3g} ms) falls by 10 dB at "
            f"{band10:.4g} Hz, inside the band of interest (acquisition band "
            f"{acq.band:.4g} Hz): above it the FRF rests on little force and noise dominates; "
            "a harder tip widens the band"), stacklevel=_STACK)

    # where: global DOFs, and the accelerometers' locations (translation pairs)
    hit_dof = _point_dof(rotor, hit, "hit")
    point_dofs = np.array([_point_dof(rotor, p, f"points[{i}]") for i, p in enumerate(pts)])
    locations = [tuple(_location_dofs(rotor, p, f"points[{i}]")) for i, p in enumerate(pts)]
    offsets = [(name, p) for name, p in [("hit", hit)]
               + [(f"points[{i}]", p) for i, p in enumerate(pts)] if p.offset != 0.0]
    for name, p in offsets:
        warnings.warn(TorsionIgnoredWarning(
            f"{name}.offset={p.offset:.6g} m: a hit off the shaft axis also applies the moment "
            f"F·e (peak {peak_force * abs(p.offset):.3g} N·m) about it, which would excite the "
            "torsional modes (rotorlab.torsional_modes; the thesis sees the rig's, near 45 "
            "Hz, this way, §5.1); the lateral model has no torsional DOFs, so the offset is "
            "ignored"),
            stacklevel=_STACK)

    # the models: one per accelerometer position (roving), else one
    asm = rotor.assembled
    free_index = {int(g): i for i, g in enumerate(asm.free)}
    M, K, C, G = asm.reduced()
    w2, phi, c_add = _modal_damping(M, K, zeta)
    c_total = C + c_add + speed * G
    hit_free = free_index[hit_dof]
    mass = accelerometer.mass
    def loaded(locs):  # the free DOFs an accelerometer's mass sits on, sorted
        return tuple(sorted({free_index[g] for loc in locs for g in loc if g in free_index}))

    if mass == 0.0:
        groups = [((), list(range(len(pts))))]
    elif roving:
        order = list(dict.fromkeys(locations))
        groups = [(loaded([loc]), [i for i, lc in enumerate(locations) if lc == loc])
                  for loc in order]
    else:
        groups = [(loaded(locations), list(range(len(pts))))]
    pulses_of = [hammer._pulses(peak_force, t_hit, double_hit if d else None) for d in doubled]
    unique = list(dict.fromkeys(pulses_of))
    which = np.array([unique.index(p) for p in pulses_of])
    records = _records_filtered if acq.anti_aliasing else _records_sampled
    response = np.empty((n_avg, len(pts), n_t))
    force = None
    modes_list = []
    for locs, idx in groups:
        def build(locs=locs):
            if not locs:
                return _decompose(M, K, c_total, (w2, phi))
            m_l = M.copy()
            for i in locs:
                m_l[i, i] += mass
            return _decompose(m_l, K, c_total)

        dec = _cached_decomposition(rotor, (speed, zeta, mass if locs else 0.0, locs), build)
        rows = [free_index[int(point_dofs[i])] for i in idx]
        modes = _modes(dec, hit_free, rows)
        modes_list.append(modes)
        for u, pulses in enumerate(unique):
            f_u, r_u = records(modes, hammer, pulses, fs, n_t)
            if force is None:
                force = np.empty((len(unique), n_t))
            force[u] = f_u
            response[np.ix_(which == u, idx)] = r_u[None]
    force = force[which]

    # leakage: the decay the record cuts off
    residual, info = _leakage(modes_list, acq, t_hit)
    if residual > 0.01:
        f_hz, z_j, need = info
        warnings.warn(LeakageWarning(
            f"acquisition.record_length={acq.duration:.6g} s is shorter than the response's "
            f"decay: the {f_hz:.4g} Hz mode (damping ratio {z_j:.3g}) still has "
            f"{100 * residual:.3g} % ({20 * math.log10(residual):.1f} dB) of its amplitude at "
            f"the end of the record, and needs a record of {need:.3g} s to decay to 1 %: its "
            "FRF leaks; lengthen the record, apply an exponential window in processing, or "
            "give the model damping (added_damping_ratio)"),
            stacklevel=_STACK)

    # noise (seeded), then the accelerometer's range
    rng = np.random.default_rng(seed)
    if accelerometer.snr_db is not None:
        clean_rms = np.sqrt(np.mean(response**2, axis=(0, 2)))
        noise_rms = clean_rms / 10.0 ** (accelerometer.snr_db / 20.0)
    else:
        noise_rms = np.full(len(pts), float(accelerometer.noise))
    if hammer.noise:
        force = force + hammer.noise * rng.standard_normal(force.shape)
    if noise_rms.any():
        response += noise_rms[None, :, None] * rng.standard_normal(response.shape)
    full = accelerometer.full_scale
    clipped = np.abs(response).max(axis=2) > full
    if clipped.any():
        np.clip(response, -full, full, out=response)
        peak = float(np.abs(response).max())
        warnings.warn(ClippingWarning(
            f"accelerometer.full_scale={full:.6g} m/s²: {int(clipped.sum())} of "
            f"{clipped.size} records exceeded it and were clipped (flagged in "
            f"ImpactTest.clipped; peak now {peak:.4g} m/s²): lower peak_force or use a less "
            "sensitive accelerometer"), stacklevel=_STACK)
    if doubled.any():
        warnings.warn(DoubleHitWarning(
            f"double_hit={double_hit}: {int(doubled.sum())} of {n_avg} hits had a second "
            "contact (flagged in ImpactTest.double_hit); a measured test would reject them"),
            stacklevel=_STACK)

    kind = "roving accelerometer" if roving else "one accelerometer per point"
    tip = hammer.name or f"{hammer.tip_stiffness:.3g} N/m"
    filt = "ideal anti-aliasing filter" if acq.anti_aliasing else "no anti-aliasing filter"
    noise = (f"SNR {accelerometer.snr_db:.3g} dB" if accelerometer.snr_db is not None
             else f"{accelerometer.noise:.3g} m/s² rms")
    description = (
        f"impact test of {rotor.name or 'a rotor'} at {speed:.6g} rad/s: hit at "
        f"{hit.label()}, {len(pts)} response points ({kind}, {1e3 * mass:.3g} g); {tip} tip "
        f"(T_c = {1e3 * tc:.3g} ms, −10 dB at {band10:.4g} Hz), peak {peak_force:.4g} N; "
        f"{n_avg} hits of {acq.duration:.6g} s at {fs:.6g} Hz ({filt}); added modal damping "
        f"{100 * zeta:.3g} %; response noise {noise}, force noise {hammer.noise:.3g} N rms")
    return ImpactTest(
        fs=fs, time=np.arange(n_t) / fs, force=force, response=response, hit=hit,
        points=pts, hit_dof=hit_dof, point_dofs=point_dofs, clipped=clipped,
        double_hit=doubled, residual_decay=residual, noise_rms=noise_rms, rotor=rotor,
        speed=speed, added_damping_ratio=zeta, roving=roving, hammer=hammer,
        accelerometer=accelerometer, acquisition=acq, peak_force=peak_force,
        description=description)
