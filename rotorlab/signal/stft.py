"""Short-time amplitude spectra against time and shaft speed: the measured Campbell diagram.

An FFT analyser sampling at a fixed rate during a run-up, one spectrum per time segment,
plotted against the shaft speed at that segment, gives the Campbell diagram of the thesis
(§3.2.2, Fig. 3.14): harmonics of the shaft speed lie on radial lines f = k·Ω/2π through
the origin, structural resonances on horizontal lines. Each segment's spectrum has the
scaling of :func:`rotorlab.signal.spectrum` — a steady sine of amplitude A on a bin reads A
(0-peak, the window's coherent gain divided out) — and the frequency resolution fs/nperseg.
A component whose frequency sweeps by Δf during one segment is *smeared* over Δf/(fs/nperseg)
bins and reads low: this is the smearing that order tracking (:mod:`.order_tracking`)
removes. :meth:`STFTCampbell.ridge` follows the strongest bin near an order line
k·Ω/2π or near any frequency track (e.g. a natural frequency from a linear Campbell
analysis), so a measured diagram can be checked against a computed one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.signal as sps

from .. import _validate as v
from ..units import to_rpm
from .spectrum import (
    DB_FLOOR,
    _window_name,
    check_fs,
    check_nperseg,
    check_signal,
    window_array,
)

# the log-amplitude parabola through the peak bin and its neighbours is evaluated with the
# amplitudes floored here (relative to the largest), so that an empty neighbour is finite
_LOG_FLOOR = 1e-300


@dataclass(frozen=True)
class Ridge:
    """The strongest bin near an expected frequency track, one per STFT segment.

    Attributes
    ----------
    expected_hz : (n_seg,) the track followed (order·Ω/2π or the given one), Hz.
    frequency_hz : (n_seg,) or (n_channels, n_seg) ridge frequency, Hz: the vertex of the
        parabola through the log amplitudes of the peak bin and its two neighbours (for a
        steady Hann-windowed line within 0.02 bin of the truth, against 0.5 bin for the peak
        bin alone); NaN where not ``valid``.
    bin_hz : same shape, the frequency of the peak bin itself, Hz; NaN where not ``valid``.
    amplitude : same shape, the parabola's peak amplitude, signal unit (0-peak): for a
        steady Hann-windowed line within 4 % (the peak bin alone: up to 15 % low); NaN
        where not ``valid``.
    valid : (n_seg,) bool, False where the band expected ± tolerance holds no bin of the
        diagram (the track has left the analysed frequency range).
    times : (n_seg,) s; speeds : (n_seg,) rad/s, of the segment centres.
    tolerance_hz : half-width of the search band, Hz.
    """

    expected_hz: np.ndarray
    frequency_hz: np.ndarray
    bin_hz: np.ndarray
    amplitude: np.ndarray
    valid: np.ndarray
    times: np.ndarray
    speeds: np.ndarray
    tolerance_hz: float

    @property
    def rpm(self) -> np.ndarray:
        """Shaft speed at the segment centres, rpm."""
        return to_rpm(self.speeds)

    @property
    def deviation_hz(self) -> np.ndarray:
        """frequency_hz − expected_hz, Hz."""
        return self.frequency_hz - self.expected_hz


@dataclass(frozen=True)
class STFTCampbell:
    """Short-time amplitude spectra of a record against time and shaft speed.

    Attributes
    ----------
    frequencies_hz : (n_f,) bin frequencies k·fs/nperseg, Hz, 0 … max_frequency.
    times : (n_seg,) segment centres (the window's centroid), s from the first sample.
    speeds : (n_seg,) shaft speed at the segment centres, rad/s.
    amplitude : (n_f, n_seg) or (n_channels, n_f, n_seg) 0-peak amplitude, signal unit;
        time (segment) last.
    fs : Hz. nperseg, noverlap : segment length and overlap, samples. window : its name.
    enbw_hz : equivalent noise bandwidth of a bin, fs·Σw²/(Σw)², Hz.
    """

    frequencies_hz: np.ndarray
    times: np.ndarray
    speeds: np.ndarray
    amplitude: np.ndarray
    fs: float
    nperseg: int
    noverlap: int
    window: str
    enbw_hz: float

    @property
    def rpm(self) -> np.ndarray:
        """Shaft speed at the segment centres, rpm."""
        return to_rpm(self.speeds)

    @property
    def resolution_hz(self) -> float:
        """Bin spacing fs/nperseg, Hz."""
        return self.fs / self.nperseg

    def db(self, reference: float = 1.0) -> np.ndarray:
        """The amplitude in decibels, 20·log10(amplitude / reference).

        Parameters
        ----------
        reference : float, optional
            The 0 dB amplitude, in the signal's unit, > 0 (finite); default 1.

        Returns
        -------
        ndarray
            Shape of :attr:`amplitude`, dB re ``reference``; floor −300 dB (amplitudes below
            reference·1e-15).
        """
        ref = v.positive("reference", reference)
        return 20.0 * np.log10(np.maximum(self.amplitude / ref, DB_FLOOR))

    def order_line(self, order) -> np.ndarray:
        """Frequency of a shaft order at each segment, order·Ω/2π.

        Parameters
        ----------
        order : float
            The shaft order, cycles/rev, finite and ≥ 0 (e.g. 1, 2, 3.58).

        Returns
        -------
        ndarray
            (n_seg,) frequency, Hz, at the segments' speeds :attr:`speeds`.
        """
        order = v.non_negative("order", order)
        return order * self.speeds / (2.0 * math.pi)

    def ridge(self, order=None, tolerance_hz=None, *, track_hz=None) -> Ridge:
        """Follow the strongest bin within ``tolerance_hz`` of an expected track.

        Parameters
        ----------
        order : float ≥ 0, optional
            Follow the order line order·Ω/2π (:meth:`order_line`).
        tolerance_hz : float, optional
            Half-width of the search band around the track, Hz, ≥ half a bin
            (fs/(2·nperseg)) so that the band always holds a bin; default two bins. Keep
            it below half the spacing of neighbouring lines (orders k and k+1 are Ω/2π
            apart: narrow at low speed) or the ridge may jump to the stronger neighbour.
        track_hz : float, array (n_seg,) or callable, optional (instead of ``order``)
            A frequency track, Hz: a constant (a resonance: a horizontal Campbell line),
            one value per segment, or a function of the shaft speed in rad/s returning Hz
            (e.g. a natural frequency interpolated from :func:`rotorlab.campbell`).

        Returns
        -------
        Ridge
            Per segment, the expected frequency (Hz) and the refined frequency (Hz) and
            0-peak amplitude (signal unit) of the strongest bin within the band, NaN where
            the band holds no bin of the diagram (``valid`` False).

        Raises
        ------
        TypeError
            If neither or both of ``order`` and ``track_hz`` are given.
        ValueError
            If ``order`` is negative, ``tolerance_hz`` is below half a bin (or not finite), or
            ``track_hz`` has neither one value nor one per segment.
        """
        expected = self._expected(order, track_hz)
        half_bin = 0.5 * self.resolution_hz
        tol = 2.0 * self.resolution_hz if tolerance_hz is None else v.in_range(
            "tolerance_hz", tolerance_hz, half_bin, math.inf, "Hz")
        f = self.frequencies_hz
        inside = np.abs(f[:, None] - expected[None, :]) <= tol  # (n_f, n_seg)
        valid = inside.any(axis=0)
        masked = np.where(inside, self.amplitude, -np.inf)
        peak = np.argmax(masked, axis=-2)  # (..., n_seg)
        freq, amp = _refine_peak(self.amplitude, peak, f)
        nan = ~valid
        return Ridge(
            expected_hz=expected,
            frequency_hz=np.where(nan, np.nan, freq),
            bin_hz=np.where(nan, np.nan, f[peak]),
            amplitude=np.where(nan, np.nan, amp),
            valid=valid,
            times=self.times,
            speeds=self.speeds,
            tolerance_hz=tol,
        )

    def _expected(self, order, track_hz) -> np.ndarray:
        """The track to follow, Hz, (n_seg,), from exactly one of order / track_hz."""
        if (order is None) == (track_hz is None):
            raise TypeError("ridge needs exactly one of order (a shaft order) or track_hz "
                            f"(a frequency track in Hz), got order={order!r}, "
                            f"track_hz={track_hz!r}")
        if order is not None:
            return self.order_line(order)
        n_seg = self.times.size
        values = track_hz(self.speeds) if callable(track_hz) else track_hz
        track = v.real_array("track_hz", values, "Hz")
        if track.ndim > 1 or track.size not in (1, n_seg):
            raise ValueError(f"track_hz has shape {track.shape}: it must be a scalar or have "
                             f"one value per segment, shape ({n_seg},)")
        return np.broadcast_to(track, (n_seg,)).astype(float)


def _refine_peak(amplitude: np.ndarray, peak: np.ndarray, f: np.ndarray):
    """Vertex of the parabola through ln(amplitude) at bins peak−1, peak, peak+1: frequency
    (Hz) and amplitude. Only where the peak bin is a local maximum (then the vertex lies
    within half a bin); elsewhere — the ends of the frequency axis, or a search band whose
    strongest bin sits on the flank of a stronger line outside it, where the parabola's
    vertex would be extrapolated far away — the peak bin itself."""
    n_f = f.size
    inner = (peak > 0) & (peak < n_f - 1)
    k = np.clip(peak, 1, n_f - 2) if n_f >= 3 else peak

    def at(offset):
        idx = np.clip(k + offset, 0, n_f - 1)[..., None, :]
        return np.log(np.maximum(np.take_along_axis(amplitude, idx, axis=-2)[..., 0, :],
                                 _LOG_FLOOR))

    lo, mid, hi = at(-1), at(0), at(1)
    curvature = lo - 2.0 * mid + hi
    ok = inner & (curvature < 0.0) & (mid >= lo) & (mid >= hi)
    delta = np.where(ok, 0.5 * (lo - hi) / np.where(ok, curvature, -1.0), 0.0)
    log_peak = np.where(ok, mid - 0.25 * (lo - hi) * delta, 0.0)
    df = f[1] - f[0] if n_f > 1 else 0.0
    freq = np.where(ok, f[k] + delta * df, f[peak])
    amp = np.where(ok, np.exp(log_peak),
                   np.take_along_axis(amplitude, peak[..., None, :], axis=-2)[..., 0, :])
    return freq, amp


def _segment_speeds(speed, times: np.ndarray, centres: np.ndarray, n: int) -> np.ndarray:
    """Shaft speed (rad/s) at the segment centres, from an array sampled like x (linear
    interpolation at the centre, a fractional sample index) or a callable of t (s)."""
    if callable(speed) or callable(getattr(speed, "speed", None)):
        fn: Callable = speed if callable(speed) else speed.speed
        values = v.real_array("speed(t)", fn(times), "rad/s")
        if values.ndim > 1 or values.size not in (1, times.size):
            raise ValueError(f"speed(t) returned shape {values.shape} for {times.size} "
                             f"segment times: it must return one speed per time")
        values = np.broadcast_to(values, times.shape).astype(float)
        name = "speed(t)"
    else:
        arr = v.real_array("speed", speed, "rad/s")
        if arr.shape != (n,):
            raise ValueError(f"speed has shape {arr.shape}: it must be sampled like x, "
                             f"shape ({n},) in rad/s, or be a callable of t (s)")
        values = np.interp(centres, np.arange(n), arr)
        name = "speed"
    if np.any(values < 0.0):
        raise ValueError(f"{name} contains {values[values < 0][0]:.6g} rad/s: shaft speeds "
                         f"must be >= 0 (give the magnitude for a reversed shaft)")
    return values


def _remove_mean(segment: np.ndarray) -> np.ndarray:
    """``segment`` less its mean along the last (time) axis."""
    return segment - segment.mean(axis=-1, keepdims=True)


def stft_campbell(x, fs, speed, *, nperseg, noverlap=None, window="hann",
                  max_frequency=None, detrend=True) -> STFTCampbell:
    """Short-time amplitude spectra of ``x`` against time and shaft speed.

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t)
        Real samples, time last, any unit; n_t ≥ 16.
    fs : float
        Sampling rate, Hz.
    speed : array (n_t,), callable or speed profile
        Shaft speed in rad/s sampled like ``x``; or a callable ``speed(t)`` of the time in s
        from the first sample (vectorised); or an object with a ``speed(t)`` method such as
        :func:`rotorlab.sim.profiles.runup`. Evaluated at each segment's centre.
    nperseg : int
        Segment length, samples, in [4, n_t]: frequency resolution fs/nperseg Hz, time
        span nperseg/fs s.
    noverlap : int, optional
        Overlap of consecutive segments, samples, in [0, nperseg − 1]; default nperseg // 2.
    window : str, tuple or array
        Window of each segment (see :func:`rotorlab.signal.spectrum.window_array`).
    max_frequency : float, optional
        Keep the bins up to this frequency, Hz, in (0, fs/2]; default fs/2.
    detrend : bool
        Remove each segment's mean before windowing (default True, as ``spectrum``).

    Returns
    -------
    STFTCampbell
        ``amplitude`` (n_f, n_seg) [time last], 0-peak: a steady sine of amplitude A on a
        bin reads A. Segments lie wholly inside the record (no padding): n_seg =
        1 + (n_t − nperseg) // (nperseg − noverlap). A segment's time is the centroid of
        its window (nperseg/2 samples after its start for the periodic Hann window).

    Notes
    -----
    The spectra come from :class:`scipy.signal.ShortTimeFFT`: "magnitude" scaling (the
    window divided by Σw) and the one-sided bins doubled except DC and Nyquist
    ("onesided2X"). That is the 0-peak scaling of :func:`rotorlab.signal.spectrum`. By
    default, ShortTimeFFT centres slice p on sample p·hop and also returns the slices that
    stick out of the record, zero-padded. A steady line would read low in those. Here the
    slices are shifted by ``k_offset = nperseg // 2`` and only slices 0 … n_seg − 1 are
    kept, so segment p covers samples p·hop … p·hop + nperseg − 1, with hop =
    nperseg − noverlap.
    """
    fs = check_fs(fs)
    x = check_signal(x)
    n = x.shape[-1]
    nperseg = check_nperseg(nperseg, n)
    noverlap = nperseg // 2 if noverlap is None else v.integer("noverlap", noverlap, 0,
                                                                nperseg - 1)
    if not isinstance(detrend, bool):
        raise TypeError(f"detrend must be True or False, got {detrend!r}")
    w = window_array(window, nperseg)
    f_top = fs / 2.0 if max_frequency is None else v.in_range(
        "max_frequency", max_frequency, 0.0, fs / 2.0, "Hz", low_open=True)
    step = nperseg - noverlap
    n_seg = 1 + (n - nperseg) // step
    # 0-peak amplitude: the window scaled to unit sum ("magnitude") and the one-sided bins
    # doubled except DC and (nperseg even) Nyquist ("onesided2X"); no phase shift, so each
    # segment's DFT is referred to its first sample (it does not matter for |X|). A copy of
    # w: ShortTimeFFT makes the array it is given read-only, and w may be the caller's.
    sft = sps.ShortTimeFFT(w.copy(), step, fs, fft_mode="onesided2X", scale_to="magnitude",
                           phase_shift=None)
    # ShortTimeFFT centres slice p on sample p·hop and pads the slices that stick out of the
    # record; k_offset = nperseg // 2 and slices 0 … n_seg − 1 put slice p on the samples
    # p·hop … p·hop + nperseg − 1: every segment wholly inside the record, none padded
    coefficients = sft.stft_detrend(x, _remove_mean if detrend else None, p0=0, p1=n_seg,
                                    k_offset=sft.m_num_mid)  # (..., n_f, n_seg)
    freqs = sft.f
    keep = freqs <= f_top
    centres = np.arange(n_seg) * step + float(np.dot(np.arange(nperseg), w) / w.sum())
    times = centres / fs
    return STFTCampbell(
        frequencies_hz=freqs[keep],
        times=times,
        speeds=_segment_speeds(speed, times, centres, n),
        amplitude=np.abs(coefficients[..., keep, :]),
        fs=fs,
        nperseg=nperseg,
        noverlap=noverlap,
        window=_window_name(window),
        enbw_hz=float(fs * np.sum(w**2) / w.sum() ** 2),
    )
