"""Where a bearing defect's lines should be, and whether a spectrum shows them.

:func:`fault_markers` is a thin view of :func:`rotorlab.bearing.kinematics.defect_lines`
(the kinematics live there, once) shaped for plots; :func:`match_peaks` finds, for each
expected line, a local maximum of a spectrum within a tolerance and says how far it stands
above the local background ("BPFO found at 71.0 Hz, 24 dB above background").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.signal as sps

from .. import _validate as v
from ..bearing.kinematics import BearingFrequencies, DefectLines, defect_lines

PICKS = ("largest", "nearest")
# the background of a line is the median amplitude within ± max(BACKGROUND_SPAN × tolerance,
# BACKGROUND_SPAN bins) of it
BACKGROUND_SPAN = 10


@dataclass(frozen=True)
class FaultMarkers:
    """Lines of one defect, ready to draw.

    Made by :func:`fault_markers`.

    Attributes
    ----------
    defect : str
        "outer", "inner", "ball" or "cage".
    frequency_hz : ndarray
        (n,) line frequencies, Hz, ≥ 0, sorted.
    label : tuple of str
        (n,) text such as "2×BPFI − 1×f_i".
    is_sideband : ndarray of bool
        (n,) True for a sideband, False for a harmonic (carrier).
    lines : DefectLines
        The :class:`~rotorlab.bearing.kinematics.DefectLines` they come from.
    """

    defect: str
    frequency_hz: np.ndarray
    label: tuple[str, ...]
    is_sideband: np.ndarray
    lines: DefectLines


def fault_markers(freqs: BearingFrequencies, defect: str, *, n_harmonics: int = 3,
                  n_sidebands: int = 2, max_frequency: float | None = None) -> FaultMarkers:
    """Marker frequencies (Hz) and labels of ``defect`` at the operating point ``freqs``.

    Arguments as :func:`~rotorlab.bearing.kinematics.defect_lines`, which computes the lines
    (and checks the arguments).

    Parameters
    ----------
    freqs : BearingFrequencies
        Frequencies of one operating speed (scalar speeds), from
        :func:`rotorlab.bearing.kinematics.bearing_frequencies`.
    defect : {"outer", "inner", "ball", "cage"}
        "outer": n·BPFO, modulated at the outer-ring speed (none for a stationary outer
        ring); "inner": n·BPFI ± j·f_i; "ball": 2n·BSF ± j·FTF; "cage": n·FTF.
    n_harmonics : int, optional
        Number of harmonics n, in [1, 1000]; default 3.
    n_sidebands : int, optional
        Sidebands j on each side of every harmonic, in [0, 1000]; default 2.
    max_frequency : float, optional
        Hz, > 0: lines above it are dropped. Default None (all kept).

    Returns
    -------
    FaultMarkers
        The lines sorted by frequency (Hz), their labels and which are sidebands.

    Raises
    ------
    TypeError
        If ``freqs`` is not the :class:`BearingFrequencies` of one operating speed.
    ValueError
        If ``defect`` is unknown or a count or ``max_frequency`` is out of range.
    """
    lines = defect_lines(freqs, defect, n_harmonics=n_harmonics, n_sidebands=n_sidebands,
                         max_frequency=max_frequency)
    return FaultMarkers(
        defect=lines.defect,
        frequency_hz=lines.frequency_hz,
        label=lines.label,
        is_sideband=lines.sideband != 0,
        lines=lines,
    )


@dataclass(frozen=True)
class PeakMatches:
    """For each expected line: the spectral peak matched to it.

    Attributes
    ----------
    expected_hz : (n,) expected frequencies, Hz. label : (n,) their names.
    found : (n,) bool: a local maximum within ± ``tolerance_hz`` standing at least
        ``min_snr_db`` above the background.
    frequency_hz, amplitude : (n,) the peak's bin frequency (Hz) and amplitude (the
        spectrum's unit); NaN where ``found`` is False — test ``found`` first.
    background : (n,) median amplitude of the spectrum around each line (see module).
    tolerance_hz, min_snr_db : the criteria used.
    """

    expected_hz: np.ndarray
    label: tuple[str, ...]
    found: np.ndarray
    frequency_hz: np.ndarray
    amplitude: np.ndarray
    background: np.ndarray
    tolerance_hz: float
    min_snr_db: float

    @property
    def error_hz(self) -> np.ndarray:
        """frequency_hz − expected_hz, Hz (NaN where not found)."""
        return self.frequency_hz - self.expected_hz

    @property
    def snr_db(self) -> np.ndarray:
        """20·log10(amplitude / background), dB (NaN where not found)."""
        with np.errstate(divide="ignore"):
            return 20.0 * np.log10(self.amplitude / self.background)

    @property
    def all_found(self) -> bool:
        """True when every expected line was found."""
        return bool(np.all(self.found))

    def describe(self) -> list[str]:
        """One sentence per line, in the order of :attr:`label`.

        Returns
        -------
        list of str
            E.g. "BPFO found at 71.0 Hz (expected 70.9 Hz), amplitude 0.0123, 24.1 dB above
            background", or, for a line not found, "BPFO not found within ±1 Hz of 70.9 Hz
            (10 dB above background)".
        """
        out = []
        for i, name in enumerate(self.label):
            if self.found[i]:
                out.append(f"{name} found at {self.frequency_hz[i]:.1f} Hz (expected "
                           f"{self.expected_hz[i]:.1f} Hz), amplitude {self.amplitude[i]:.3g}, "
                           f"{self.snr_db[i]:.1f} dB above background")
            else:
                out.append(f"{name} not found within ±{self.tolerance_hz:.3g} Hz of "
                           f"{self.expected_hz[i]:.1f} Hz ({self.min_snr_db:.3g} dB above "
                           f"background)")
        return out


def _expected(lines) -> tuple[np.ndarray, tuple[str, ...]]:
    if isinstance(lines, DefectLines | FaultMarkers):
        return np.asarray(lines.frequency_hz, dtype=float), tuple(lines.label)
    f = v.real_array("lines", lines, "Hz")
    if f.ndim > 1 or np.any(f < 0):
        raise ValueError("lines must be DefectLines, FaultMarkers or a 1-D array of "
                         "frequencies >= 0 Hz")
    f = np.atleast_1d(f)
    return f, tuple(f"{fk:.6g} Hz" for fk in f)


def _amplitude_of(spec, channel) -> tuple[np.ndarray, np.ndarray]:
    if not (hasattr(spec, "frequencies_hz") and hasattr(spec, "amplitude")):
        raise TypeError(f"spectrum must be a Spectrum (frequencies_hz, amplitude), got "
                        f"{type(spec).__name__}")
    f, a = np.asarray(spec.frequencies_hz), np.asarray(spec.amplitude)
    if a.ndim == 2:
        if channel is None:
            raise ValueError(f"spectrum has {a.shape[0]} channels: give channel= in "
                             f"[0, {a.shape[0] - 1}]")
        a = a[v.integer("channel", channel, 0, a.shape[0] - 1)]
    elif channel is not None and v.integer("channel", channel) != 0:
        raise ValueError(f"channel={channel!r}: the spectrum has one channel")
    return f, a


def match_peaks(spectrum, lines, tolerance_hz, *, min_snr_db=10.0, pick="largest",
                channel=None) -> PeakMatches:
    """Match each expected line to a local maximum of ``spectrum``.

    Parameters
    ----------
    spectrum : Spectrum or EnvelopeSpectrum (anything with ``frequencies_hz`` and a 0-peak
        ``amplitude``).
    lines : FaultMarkers, DefectLines or an array of frequencies, Hz.
    tolerance_hz : half-width of the search window around each line, Hz (> 0); allow for
        the bin spacing and for slip (real cages run 1–2 % slower than the kinematics).
    min_snr_db : a peak counts only if it stands this many dB above the background, the
        median amplitude of the spectrum within ± max(10·tolerance, 10 bins). Default
        10 dB: for a noise-only amplitude spectrum (Rayleigh, median 1.18 σ) a bin exceeds
        3.7 σ with probability exp(−3.72²/2) ≈ 1e-3.
    pick : "largest" (default: the highest qualifying peak in the window — robust when the
        line is off its nominal frequency) or "nearest" (the qualifying peak closest to the
        expected frequency).
    channel : which channel of a 2-D spectrum, in [0, n_channels − 1] (required then); for
        a 1-D spectrum None (default) or 0.

    Returns
    -------
    PeakMatches
        Per expected line: whether a qualifying peak was found, its bin frequency (Hz) and
        amplitude (NaN where not found), and the background it was judged against.
    """
    f, a = _amplitude_of(spectrum, channel)
    expected, labels = _expected(lines)
    tol = v.positive("tolerance_hz", tolerance_hz, "Hz")
    min_snr = v.in_range("min_snr_db", min_snr_db, -300.0, 300.0, "dB")
    v.choice("pick", pick, PICKS)
    peaks, _ = sps.find_peaks(a)
    df = f[1] - f[0] if f.size > 1 else tol
    span = max(BACKGROUND_SPAN * tol, BACKGROUND_SPAN * df)
    n = expected.size
    found = np.zeros(n, dtype=bool)
    freq, amp, background = np.full(n, np.nan), np.full(n, np.nan), np.empty(n)
    for i, fe in enumerate(expected):
        near = np.abs(f - fe) <= span
        background[i] = np.median(a[near]) if near.any() else np.median(a)
        cand = peaks[(np.abs(f[peaks] - fe) <= tol)
                     & (a[peaks] >= background[i] * 10.0 ** (min_snr / 20.0))]
        if cand.size == 0:
            continue
        if pick == "largest":
            k = cand[np.argmax(a[cand])]
        else:
            k = cand[np.lexsort((-a[cand], np.abs(f[cand] - fe)))[0]]
        found[i], freq[i], amp[i] = True, f[k], a[k]
    return PeakMatches(expected_hz=expected, label=labels, found=found, frequency_hz=freq,
                       amplitude=amp, background=background, tolerance_hz=tol,
                       min_snr_db=min_snr)
