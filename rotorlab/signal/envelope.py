"""Envelope analysis: band-pass, Hilbert envelope, amplitude spectrum of the envelope; and
the spectral kurtosis that chooses the band.

A localised bearing defect strikes once per ball pass; each strike rings a structural
resonance, usually kilohertz above the defect frequencies. The raw spectrum shows the
resonance, not the repetition rate. Band-passing around the resonance and taking the
envelope |x + j·H[x]| (H the Hilbert transform) demodulates it: the envelope's spectrum has
lines at the defect frequency, its harmonics and the sidebands of its modulation
(Randall & Antoni, "Rolling element bearing diagnostics — a tutorial", MSSP 25, 2011).

Band selection by spectral kurtosis (SK). The STFT X(t, f) of the signal with a window of
nperseg samples gives, per frequency, SK(f) = ⟨|X|⁴⟩ / ⟨|X|²⟩² − 2 (average over the
segments): 0 for stationary Gaussian noise, −1 for a steady sine, large and positive where
the energy comes in bursts (J. Antoni, "The spectral kurtosis: a useful tool for
characterising non-stationary signals", MSSP 20(2), 282–307, 2006). Like Antoni's fast
kurtogram ("Fast computation of the kurtogram for the detection of transient faults",
MSSP 21(1), 108–124, 2007) the selection here scans a dyadic set of resolutions — one STFT
per window length 16, 32, … samples rather than Antoni's filter-bank tree — and takes the
(window length, frequency) with the largest SK. The band is centred on that frequency and
2·fs/nperseg wide: the −6 dB width of the Hann analysis window's main lobe (Harris 1978),
i.e. the band over which that STFT bin integrated the signal. Short windows resolve short
bursts (wide bands); a window longer than the spacing of the bursts averages several of
them and its SK falls, so the scan settles on a band wide enough to carry the sidebands.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.signal as sps

from .. import _validate as v
from .spectrum import (
    Spectrum,
    check_band,
    check_fs,
    check_nperseg,
    check_signal,
    spectrum,
    window_array,
)

# window lengths (samples) scanned by the band selection, those ≤ n_t // 4 kept
SK_NPERSEGS = (16, 32, 64, 128, 256, 512)
MIN_SK_SAMPLES = 4 * SK_NPERSEGS[0]


# ---------------------------------------------------------------- spectral kurtosis


@dataclass(frozen=True)
class SpectralKurtosis:
    """Spectral kurtosis of one STFT resolution.

    Attributes
    ----------
    frequencies_hz : (n_f,) bin frequencies k·fs/nperseg, Hz.
    kurtosis : (n_f,) or (n_channels, n_f), dimensionless; 0 for Gaussian noise, −1 for a
        steady sine, > 0 for bursts. The DC and Nyquist bins are real-valued and read 1 for
        Gaussian noise; the band selection ignores them.
    fs : Hz. nperseg, noverlap : window length and overlap, samples.
    n_segments : number of STFT segments averaged.
    n_samples : length of the analysed signal, samples.
    """

    frequencies_hz: np.ndarray
    kurtosis: np.ndarray
    fs: float
    nperseg: int
    noverlap: int
    n_segments: int
    n_samples: int

    @property
    def resolution_hz(self) -> float:
        """Bin spacing fs/nperseg, Hz."""
        return self.fs / self.nperseg

    @property
    def noise_level(self) -> float:
        """Standard deviation of the SK estimate for stationary Gaussian noise (large-sample):
        √[(4/M)(1 + 2 Σ_j ρ_j²)], M = n_segments. For M independent segments the delta
        method gives var = 4/M; segments j hops apart have |X|² correlated by
        ρ_j = (Σ w[n] w[n + j·hop])² / (Σ w²)² and the SK's influence function by ρ_j².
        An SK several times this is a finding, not estimation noise."""
        w = window_array("hann", self.nperseg)
        hop = self.nperseg - self.noverlap
        rho = [np.dot(w[: self.nperseg - j * hop], w[j * hop:]) ** 2 / np.dot(w, w) ** 2
               for j in range(1, -(-self.nperseg // hop))]
        return float(np.sqrt(4.0 / self.n_segments * (1.0 + 2.0 * np.sum(np.square(rho)))))


def _stft_magnitude_squared(x: np.ndarray, nperseg: int, noverlap: int) -> np.ndarray:
    """|X|² of the Hann STFT: shape (..., n_segments, nperseg // 2 + 1).

    The segments are those of :func:`rotorlab.signal.stft_campbell`, which uses
    :class:`scipy.signal.ShortTimeFFT`: segment p on samples p·hop … p·hop + nperseg − 1,
    all wholly inside the record. They are framed here as one strided view and a single
    batched FFT, though, because ShortTimeFFT transforms one segment per pass of a Python
    loop. The SK scan hops 4 to 128 samples, so it has thousands of segments: on
    ShortTimeFFT, :func:`select_band` took 31 times longer on a 1 s record at 20 kHz
    (120 ms against 3.9 ms) and 20 to 40 times longer on 4 s records at 20 to 50 kHz
    (0.48 to 1.2 s). tests/test_signal.py checks that these segments equal ShortTimeFFT's.
    """
    step = nperseg - noverlap
    segments = np.lib.stride_tricks.sliding_window_view(x, nperseg, axis=-1)[..., ::step, :]
    w = window_array("hann", nperseg)
    return np.abs(np.fft.rfft(segments * w, axis=-1)) ** 2


def spectral_kurtosis(x, fs, nperseg, *, noverlap=None) -> SpectralKurtosis:
    """STFT-based spectral kurtosis SK(f) = ⟨|X|⁴⟩/⟨|X|²⟩² − 2 (Antoni 2006).

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t), time last; its mean is removed.
    fs : sampling rate, Hz.
    nperseg : Hann window length, samples, in [4, n_t]; the frequency resolution is
        fs/nperseg.
    noverlap : overlap, samples, in [0, nperseg − 1]; default 3·nperseg // 4 (Antoni's
        choice for a Hann window).

    Returns
    -------
    SpectralKurtosis
        ``kurtosis`` (n_f,) or (n_channels, n_f), dimensionless, at the n_f = nperseg // 2 + 1
        bin frequencies k·fs/nperseg, Hz. A bin carrying no power at all (⟨|X|²⟩ = 0) reads
        0.

    Raises
    ------
    ValueError
        A channel that is identically constant has no spectral kurtosis.
    """
    fs = check_fs(fs)
    x = check_signal(x)
    n = x.shape[-1]
    nperseg = check_nperseg(nperseg, n)
    noverlap = (3 * nperseg) // 4 if noverlap is None else v.integer(
        "noverlap", noverlap, 0, nperseg - 1)
    x = x - x.mean(axis=-1, keepdims=True)
    flat = ~np.any(x != 0.0, axis=-1)
    if np.any(flat):
        which = "x" if x.ndim == 1 else f"x[{int(np.flatnonzero(flat)[0])}]"
        raise ValueError(f"{which} is constant: its spectral kurtosis is undefined")
    power = _stft_magnitude_squared(x, nperseg, noverlap)
    m2 = power.mean(axis=-2)
    m4 = (power**2).mean(axis=-2)
    with np.errstate(divide="ignore", invalid="ignore"):
        sk = np.where(m2 > 0.0, m4 / np.where(m2 > 0.0, m2, 1.0) ** 2 - 2.0, 0.0)
    return SpectralKurtosis(
        frequencies_hz=np.fft.rfftfreq(nperseg, d=1.0 / fs),
        kurtosis=sk,
        fs=fs,
        nperseg=nperseg,
        noverlap=noverlap,
        n_segments=power.shape[-2],
        n_samples=n,
    )


# ---------------------------------------------------------------- band selection


@dataclass(frozen=True)
class BandSelection:
    """The band chosen by maximum spectral kurtosis.

    Attributes
    ----------
    band_hz : (2,) or (n_channels, 2): (f_lo, f_hi), Hz.
    center_hz : () or (n_channels,): frequency of the maximum SK, Hz.
    nperseg : () or (n_channels,): window length that gave it, samples; the bandwidth is
        2·fs/nperseg (clipped to stay inside (0, fs/2)).
    kurtosis : () or (n_channels,): the maximum SK itself.
    levels : one :class:`SpectralKurtosis` per window length scanned (a kurtogram).
    """

    band_hz: np.ndarray
    center_hz: np.ndarray
    nperseg: np.ndarray
    kurtosis: np.ndarray
    levels: tuple[SpectralKurtosis, ...]


def _band_around(center: float, nperseg: int, fs: float) -> tuple[float, float]:
    """center ± fs/nperseg, kept inside [center/2, (center + fs/2)/2] ⊂ (0, fs/2)."""
    half = fs / nperseg
    return max(center - half, center / 2.0), min(center + half, (center + fs / 2.0) / 2.0)


def select_band(x, fs, *, npersegs=None) -> BandSelection:
    """Band of maximum spectral kurtosis over several STFT window lengths (see the module
    notes; Antoni 2006, 2007).

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t), n_t ≥ 64; each channel gets its own band.
    fs : sampling rate, Hz.
    npersegs : window lengths to scan, samples (each in [8, n_t]); default those of
        16, 32, …, 512 that are ≤ n_t // 4 (at least four segments each).

    Returns
    -------
    BandSelection
        Per channel, the band (f_lo, f_hi), Hz, centred on the frequency of the largest SK
        (the DC and Nyquist bins left out) and 2·fs/nperseg wide, kept inside (0, fs/2);
        ``levels`` holds the :class:`SpectralKurtosis` of every window length scanned.
    """
    fs = check_fs(fs)
    x = check_signal(x, min_samples=MIN_SK_SAMPLES,
                     purpose="for the spectral-kurtosis band selection (or give band=(f_lo, f_hi))")
    n = x.shape[-1]
    if npersegs is None:
        npersegs = [m for m in SK_NPERSEGS if m <= n // 4]
    elif np.ndim(npersegs) != 1 or len(npersegs) == 0:
        raise ValueError(f"npersegs={npersegs!r}: it must be a non-empty sequence of integers")
    npersegs = [v.integer(f"npersegs[{i}]", m, 8, n) for i, m in enumerate(npersegs)]
    levels = tuple(spectral_kurtosis(x, fs, m) for m in npersegs)
    # DC and Nyquist bins are real-valued (SK = 1 for Gaussian noise): left out
    best = np.stack([lv.kurtosis[..., 1:-1].max(axis=-1) for lv in levels])  # (n_lev, ...)
    where = np.stack([lv.kurtosis[..., 1:-1].argmax(axis=-1) + 1 for lv in levels])
    level = best.argmax(axis=0)
    channels = np.atleast_1d(level).size
    bands, centers, lengths, peaks = [], [], [], []
    for c in range(channels):
        i = int(np.atleast_1d(level)[c])
        k = int(np.atleast_1d(where[i])[c])
        center = float(levels[i].frequencies_hz[k])
        bands.append(_band_around(center, npersegs[i], fs))
        centers.append(center)
        lengths.append(npersegs[i])
        peaks.append(float(np.atleast_1d(best[i])[c]))
    squeeze = x.ndim == 1
    return BandSelection(
        band_hz=np.array(bands[0] if squeeze else bands),
        center_hz=np.array(centers[0] if squeeze else centers),
        nperseg=np.array(lengths[0] if squeeze else lengths),
        kurtosis=np.array(peaks[0] if squeeze else peaks),
        levels=levels,
    )


# ---------------------------------------------------------------- envelope spectrum


@dataclass(frozen=True)
class EnvelopeSpectrum(Spectrum):
    """0-peak amplitude spectrum of the (mean-removed) envelope of the band-passed signal.

    Made by :func:`envelope_spectrum`: the :class:`Spectrum` fields (``frequencies_hz``,
    ``amplitude`` — in the signal's unit, unit² when ``squared`` —, ``fs``, ``window``,
    ``nfft``, ``n_samples``, ``enbw_hz``), plus those below.

    Attributes
    ----------
    band_hz : ndarray
        (2,) or (n_channels, 2): the band-pass (f_lo, f_hi), Hz.
    band_selection : BandSelection or None
        The :class:`BandSelection` that chose it, or None if the user gave it.
    envelope : ndarray
        (n_t,) or (n_channels, n_t): the Hilbert envelope |x_b + j·H[x_b]| (or its square if
        ``squared``), mean included, in the signal's unit (squared).
    squared : bool
        True for the squared-envelope spectrum.
    """

    band_hz: np.ndarray
    band_selection: BandSelection | None
    envelope: np.ndarray
    squared: bool

    @property
    def band_source(self) -> str:
        """"user" or "spectral kurtosis"."""
        return "user" if self.band_selection is None else "spectral kurtosis"


def band_pass(x: np.ndarray, fs: float, band: tuple[float, float], order: int) -> np.ndarray:
    """Zero-phase Butterworth band-pass (sosfiltfilt: the gain is |H|², order 2·order per
    edge) of the last axis."""
    sos = sps.butter(order, band, btype="bandpass", fs=fs, output="sos")
    padlen = min(3 * (2 * len(sos) + 1), x.shape[-1] - 1)
    try:
        with np.errstate(all="ignore"):
            out = sps.sosfiltfilt(sos, x, axis=-1, padlen=padlen)
    except np.linalg.LinAlgError:
        out = None
    if out is None or not np.all(np.isfinite(out)):
        raise ValueError(
            f"band=({band[0]:.6g}, {band[1]:.6g}) Hz: a Butterworth band-pass of order {order} "
            f"cannot be realised that narrow or that close to 0 Hz at fs={fs:.6g} Hz (its "
            "poles sit on the unit circle to rounding); widen the band or move it up")
    return out


def envelope_spectrum(x, fs, *, band=None, filter_order=4, squared=False, window="hann",
                      nfft=None, npersegs=None) -> EnvelopeSpectrum:
    """Envelope spectrum of ``x``: band-pass, Hilbert envelope, mean removed, amplitude
    spectrum (0-peak, as :func:`rotorlab.signal.spectrum`).

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t), time last, n_t ≥ 16 (≥ 64 for automatic band).
    fs : sampling rate, Hz.
    band : (f_lo, f_hi) in Hz with 0 < f_lo < f_hi < fs/2; or None / "kurtogram": chosen per
        channel by maximum spectral kurtosis (:func:`select_band`).
    filter_order : Butterworth order, 1 … 12, applied forward and backward (zero phase).
    squared : use the squared envelope (the "squared envelope spectrum"); its lines are in
        unit².
    window, nfft : passed to :func:`~rotorlab.signal.spectrum` for the envelope.
    npersegs : window lengths scanned by the automatic band selection, samples.

    Returns
    -------
    EnvelopeSpectrum
        The 0-peak amplitude spectrum of the mean-removed envelope (the signal's unit, unit²
        if ``squared``), with the band used, the :class:`BandSelection` that chose it (None
        for a given band) and the envelope itself.
    """
    fs = check_fs(fs)
    x = check_signal(x)
    order = v.integer("filter_order", filter_order, 1, 12)
    if not isinstance(squared, bool):
        raise TypeError(f"squared must be True or False, got {squared!r}")
    selection = None
    if band is None or (isinstance(band, str) and band == "kurtogram"):
        selection = select_band(x, fs, npersegs=npersegs)
        bands = np.atleast_2d(selection.band_hz)
    elif isinstance(band, str):
        raise ValueError(f"band={band!r}: it must be (f_lo, f_hi) in Hz, 'kurtogram' or None")
    else:
        bands = np.array([check_band(band, fs)])
    x2 = np.atleast_2d(x)
    if len(bands) == 1:
        filtered = band_pass(x2, fs, tuple(bands[0]), order)
    else:
        filtered = np.stack([band_pass(row, fs, tuple(b), order)
                             for row, b in zip(x2, bands, strict=True)])
    env = np.abs(sps.hilbert(filtered, axis=-1))
    if squared:
        env = env**2
    env = env.reshape(x.shape)
    s = spectrum(env, fs, window=window, detrend="constant", nfft=nfft)
    return EnvelopeSpectrum(
        frequencies_hz=s.frequencies_hz,
        amplitude=s.amplitude,
        fs=s.fs,
        window=s.window,
        nfft=s.nfft,
        n_samples=s.n_samples,
        enbw_hz=s.enbw_hz,
        band_hz=bands[0].copy() if x.ndim == 1 else np.broadcast_to(bands, (len(x2), 2)).copy(),
        band_selection=selection,
        envelope=env,
        squared=squared,
    )
