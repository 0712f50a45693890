"""Amplitude spectrum and Welch power spectral density of sampled signals.

Conventions (SI; time is the last axis, ``(n_channels, n_t)``, frequency likewise):

* :func:`spectrum` returns the single-sided **0-peak amplitude** spectrum: a sine
  ``A sin(2π f t + φ)`` whose frequency ``f`` falls on a bin comes back as ``A`` at that bin
  (a DC offset ``c`` as ``c`` at 0 Hz). The window's coherent gain ``Σw/N`` is divided out,
  so the value is right for a *line*; off a bin it is low by the window's scalloping loss
  (up to 15 % for Hann, about 1e-3 for flat-top). Broadband noise is not measured by an
  amplitude spectrum: use :func:`psd`.
* :func:`psd` is Welch's averaged periodogram (:func:`scipy.signal.welch`, density
  scaling) in units²/Hz, single-sided, so that ∫ PSD df over [0, fs/2] is the mean power
  (the variance once the mean is removed): :meth:`PowerSpectralDensity.rms`.

References: F. J. Harris, "On the use of windows for harmonic analysis with the discrete
Fourier transform", Proc. IEEE 66(1), 1978; P. D. Welch, IEEE Trans. Audio Electroacoust.
15(2), 1967; G. Heinzel, A. Rüdiger, R. Schilling, "Spectrum and spectral density
estimation by the DFT", MPI Hannover, 2002.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.signal as sps

from .. import _validate as v

MIN_SAMPLES = 16
#: Sampling rates accepted, Hz (their reciprocals and the spectral scalings stay finite).
MIN_FS, MAX_FS = 1e-9, 1e12
#: Largest magnitude of a sample: powers (x², x⁴ for the kurtosis) stay finite.
MAX_SIGNAL = 1e60
DETRENDS = ("constant", "linear", None)
# amplitudes below reference × DB_FLOOR are shown at 20·log10(DB_FLOOR) = −300 dB, not −inf
DB_FLOOR = 1e-15


# ---------------------------------------------------------------- shared argument checks


def check_fs(fs) -> float:
    """Sampling rate ``fs`` in Hz, finite, > 0 and within MAX_FS."""
    return v.in_range("fs", v.positive("fs", fs, "Hz"), MIN_FS, MAX_FS, "Hz")


def check_signal(x, name: str = "x", min_samples: int = MIN_SAMPLES,
                 purpose: str = "") -> np.ndarray:
    """A real, finite float array of shape (n_t,) or (n_channels, n_t) with n_t ≥ min_samples
    (``purpose`` completes the message: "at least 64 are needed <purpose>")."""
    if isinstance(x, np.ndarray) and np.iscomplexobj(x):
        raise TypeError(f"{name} must be real-valued, got a complex array")
    arr = v.real_array(name, x)
    if arr.ndim not in (1, 2):
        raise ValueError(
            f"{name} has shape {arr.shape}: it must be (n_t,) or (n_channels, n_t), time last"
        )
    if arr.size and np.max(np.abs(arr)) > MAX_SIGNAL:
        raise ValueError(f"{name} contains {arr.ravel()[np.argmax(np.abs(arr))]:.6g}: its "
                         f"entries must be at most {MAX_SIGNAL:g} in magnitude (spectra square "
                         "them); rescale the signal or change its unit")
    if arr.shape[-1] < min_samples:
        raise ValueError(
            f"{name} has n_t={arr.shape[-1]} samples along its last (time) axis: "
            f"at least {min_samples} are needed" + (f" {purpose}" if purpose else "")
        )
    if arr.ndim == 2 and arr.shape[0] == 0:
        raise ValueError(f"{name} has shape {arr.shape}: it has no channels")
    return arr


def check_nperseg(nperseg, n: int, low: int = 4) -> int:
    """Segment length in samples, an integer in [low, n]."""
    return v.integer("nperseg", nperseg, low, n)


def window_array(window, n: int, name: str = "window") -> np.ndarray:
    """The window ``window`` as n samples: a name or (name, parameter) tuple understood by
    :func:`scipy.signal.get_window` (periodic, DFT-even), or an array of n weights ≥ 0."""
    if isinstance(window, str | tuple):
        try:
            return sps.get_window(window, n, fftbins=True)
        except (ValueError, TypeError) as exc:
            raise ValueError(
                f"{name}={window!r}: not a window scipy.signal.get_window knows "
                f"(e.g. 'hann', 'boxcar', 'flattop', ('kaiser', 8.0))"
            ) from exc
    w = v.real_array(name, window)
    if w.shape != (n,) or np.any(w < 0) or w.sum() <= 0:
        raise ValueError(
            f"{name} given as an array of shape {w.shape}: it must have shape ({n},) "
            f"(one weight per sample), weights >= 0 and a positive sum"
        )
    return w


def _window_name(window) -> str:
    if isinstance(window, str):
        return window
    return repr(window) if isinstance(window, tuple) else "custom"


def _detrend(x: np.ndarray, detrend) -> np.ndarray:
    v.choice("detrend", detrend, DETRENDS)
    return x if detrend is None else sps.detrend(x, axis=-1, type=detrend)


# ---------------------------------------------------------------- amplitude spectrum


@dataclass(frozen=True)
class Spectrum:
    """Single-sided 0-peak amplitude spectrum.

    Attributes
    ----------
    frequencies_hz : (n_f,) bin frequencies k·fs/nfft, Hz, 0 … fs/2.
    amplitude : (n_f,) or (n_channels, n_f) 0-peak amplitude in the signal's unit.
    fs : sampling rate, Hz.
    window : name of the window used ("custom" for an array).
    nfft : FFT length (≥ n_samples; zero padding interpolates the spectrum, it does not
        sharpen it).
    n_samples : number of samples analysed.
    enbw_hz : equivalent noise bandwidth of one bin, fs·Σw²/(Σw)², Hz: an amplitude A of
        broadband noise in a bin corresponds to a PSD of A²/(2·enbw_hz).
    """

    frequencies_hz: np.ndarray
    amplitude: np.ndarray
    fs: float
    window: str
    nfft: int
    n_samples: int
    enbw_hz: float

    @property
    def resolution_hz(self) -> float:
        """Bin spacing fs/nfft, Hz."""
        return self.fs / self.nfft

    def db(self, reference: float = 1.0) -> np.ndarray:
        """The amplitude in decibels, 20·log10(amplitude / reference).

        Parameters
        ----------
        reference : float, optional
            The 0 dB amplitude, in the signal's unit, > 0 (finite); default 1.

        Returns
        -------
        ndarray
            Shape of :attr:`amplitude`, dB re ``reference``; amplitudes below
            reference·1e-15 are reported at −300 dB instead of −inf.
        """
        ref = v.positive("reference", reference)
        return 20.0 * np.log10(np.maximum(self.amplitude / ref, DB_FLOOR))


def amplitude_scale(nfft: int, coherent_sum: float) -> np.ndarray:
    """Factors turning |rfft| into 0-peak amplitude: 2/Σw, except 1/Σw at DC and (nfft even)
    at the Nyquist bin, which have no negative-frequency twin."""
    scale = np.full(nfft // 2 + 1, 2.0 / coherent_sum)
    scale[0] = 1.0 / coherent_sum
    if nfft % 2 == 0:
        scale[-1] = 1.0 / coherent_sum
    return scale


def spectrum(x, fs, *, window="hann", detrend="constant", nfft=None) -> Spectrum:
    """Single-sided 0-peak amplitude spectrum of ``x`` sampled at ``fs``.

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t)
        Real samples, time last, any unit; n_t ≥ 16.
    fs : float
        Sampling rate, Hz.
    window : str, tuple or array
        Window (see :func:`window_array`): "hann" (default), "boxcar" (rectangular: exact
        for lines on bins), "flattop" (amplitude to ~1e-3 anywhere), ...
    detrend : "constant" (default: mean removed), "linear" or None.
    nfft : int, optional
        FFT length ≥ n_t (zero padding); default n_t.

    Returns
    -------
    Spectrum
        A line ``A sin(2π f t)`` with f on a bin reads ``A`` (0-peak, the window's coherent
        gain corrected).
    """
    fs = check_fs(fs)
    x = check_signal(x)
    n = x.shape[-1]
    nfft = n if nfft is None else v.integer("nfft", nfft, n, 2**31)
    # the zero-padded signal and its transform (complex: two doubles a bin), per channel
    v.allocation("nfft", nfft, 2.0 * nfft * (x.shape[0] if x.ndim == 2 else 1))
    w = window_array(window, n)
    x = _detrend(x, detrend)
    coefficients = np.fft.rfft(x * w, n=nfft, axis=-1)
    amplitude = np.abs(coefficients) * amplitude_scale(nfft, float(w.sum()))
    return Spectrum(
        frequencies_hz=np.fft.rfftfreq(nfft, d=1.0 / fs),
        amplitude=amplitude,
        fs=fs,
        window=_window_name(window),
        nfft=nfft,
        n_samples=n,
        enbw_hz=float(fs * np.sum(w**2) / w.sum() ** 2),
    )


# ---------------------------------------------------------------- power spectral density


@dataclass(frozen=True)
class PowerSpectralDensity:
    """Single-sided Welch PSD.

    Attributes
    ----------
    frequencies_hz : (n_f,) Hz, 0 … fs/2, spacing fs/nperseg.
    psd : (n_f,) or (n_channels, n_f) in (signal unit)²/Hz.
    fs : sampling rate, Hz. nperseg, noverlap : segment length and overlap, samples.
    n_segments : number of segments averaged. window : window name.
    """

    frequencies_hz: np.ndarray
    psd: np.ndarray
    fs: float
    nperseg: int
    noverlap: int
    n_segments: int
    window: str

    @property
    def resolution_hz(self) -> float:
        """Bin spacing fs/nperseg, Hz."""
        return self.fs / self.nperseg

    def rms(self, band=None):
        """Root of ∫ PSD df over all bins or over a band: the RMS (Parseval).

        The integral is the sum of :attr:`psd` over the bins kept times the bin spacing
        :attr:`resolution_hz`.

        Parameters
        ----------
        band : (float, float), optional
            (f_lo, f_hi), Hz, with 0 < f_lo < f_hi < fs/2: the bins with f_lo ≤ f ≤ f_hi are
            summed. Default None: all bins, 0 … fs/2.

        Returns
        -------
        float or ndarray
            The RMS in the signal's unit (the standard deviation when the mean was removed):
            a float for one channel, an (n_channels,) array otherwise.
        """
        keep = np.ones(self.frequencies_hz.size, dtype=bool)
        if band is not None:
            lo, hi = check_band(band, self.fs)
            keep = (self.frequencies_hz >= lo) & (self.frequencies_hz <= hi)
        power = np.sum(self.psd[..., keep], axis=-1) * self.resolution_hz
        root = np.sqrt(power)
        return float(root) if root.ndim == 0 else root

    def db(self, reference: float = 1.0) -> np.ndarray:
        """The PSD in decibels, 10·log10(psd / reference).

        Parameters
        ----------
        reference : float, optional
            The 0 dB density, (signal unit)²/Hz, > 0 (finite); default 1.

        Returns
        -------
        ndarray
            Shape of :attr:`psd`, dB re ``reference`` (unit²/Hz); floor −300 dB (densities
            below reference·1e-30).
        """
        ref = v.positive("reference", reference)
        return 10.0 * np.log10(np.maximum(self.psd / ref, DB_FLOOR**2))


def check_band(band, fs: float, name: str = "band") -> tuple[float, float]:
    """A frequency band (f_lo, f_hi) in Hz with 0 < f_lo < f_hi < fs/2."""
    try:
        lo, hi = band
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a pair (f_lo, f_hi) in Hz, got {band!r}") from exc
    nyquist = fs / 2.0
    lo = v.in_range(f"{name}[0] (f_lo)", lo, 0.0, nyquist, "Hz", low_open=True, high_open=True)
    hi = v.in_range(f"{name}[1] (f_hi)", hi, 0.0, nyquist, "Hz", low_open=True, high_open=True)
    if not lo < hi:
        raise ValueError(f"{name}=({lo:.6g}, {hi:.6g}) Hz: it must have f_lo < f_hi")
    return lo, hi


def psd(x, fs, *, nperseg=None, window="hann", noverlap=None,
        detrend="constant") -> PowerSpectralDensity:
    """Welch power spectral density of ``x`` (density scaling, single-sided).

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t), time last, n_t ≥ 16.
    fs : sampling rate, Hz.
    nperseg : segment length in samples, in [4, n_t]; default min(n_t, 1024).
    window : window name or (name, parameter) tuple (default "hann").
    noverlap : overlap in samples, in [0, nperseg − 1]; default nperseg // 2.
    detrend : "constant" (default), "linear" or None, applied per segment.

    Returns
    -------
    PowerSpectralDensity
        ``psd`` in unit²/Hz with ∑ psd · fs/nperseg = mean over segments of
        Σ(w·x)²/Σw², an unbiased estimate of the variance of stationary noise.
    """
    fs = check_fs(fs)
    x = check_signal(x)
    n = x.shape[-1]
    nperseg = min(n, 1024) if nperseg is None else check_nperseg(nperseg, n)
    noverlap = nperseg // 2 if noverlap is None else v.integer("noverlap", noverlap, 0,
                                                                nperseg - 1)
    w = window_array(window, nperseg)
    v.choice("detrend", detrend, DETRENDS)
    f, p = sps.welch(x, fs=fs, window=w, nperseg=nperseg, noverlap=noverlap,
                     detrend=False if detrend is None else detrend, scaling="density",
                     axis=-1)
    return PowerSpectralDensity(
        frequencies_hz=f,
        psd=p,
        fs=fs,
        nperseg=nperseg,
        noverlap=noverlap,
        n_segments=1 + (n - nperseg) // (nperseg - noverlap),
        window=_window_name(window),
    )
