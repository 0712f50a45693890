"""Analysis of a simulated (or measured) bearing signal for defect diagnosis: the amplitude
spectrum, the envelope spectrum in a band chosen by spectral kurtosis or by hand, and the
kinematic fault lines matched against its peaks — one record, :class:`DefectSpectra`, that
the defect-spectra app and notebook plot. An anti-aliasing decimation is part of it: the
sharp spall strikes of a simulation sampled without a filter fold back below fs/2."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .._dsp import anti_alias_decimate
from ..bearing.kinematics import BearingFrequencies
from .envelope import EnvelopeSpectrum, envelope_spectrum
from .markers import FaultMarkers, PeakMatches, fault_markers, match_peaks
from .spectrum import Spectrum, spectrum

#: Defect kinds a :class:`DefectSpectra` describes ("none": a healthy bearing).
DEFECT_KINDS = ("outer", "inner", "ball", "none")




@dataclass(frozen=True)
class DefectSpectra:
    """One vibration signal of a (damaged or healthy) bearing, analysed for plotting.

    Attributes
    ----------
    defect : "outer", "inner", "ball" or "none" (healthy).
    label : one line saying what was simulated (figure titles).
    time : (n_t,) s. signal : (n_t,) the analysed channel (with any sensor noise), ``unit``.
    quantity, unit : what ``signal`` is, e.g. "vertical acceleration of the journal", "m/s²".
    fs : sampling rate, Hz. noise_rms : the sensor noise added, ``unit`` rms.
    frequencies : kinematic frequencies at the mean speed of the simulation.
    spectrum : amplitude spectrum (0-peak) of ``signal``.
    envelope : envelope spectrum of ``signal`` (its band and how it was chosen included).
    markers : the lines of ``family`` (the defect's; "outer" = BPFO = Z·f_c, the
        ball-pass rate, for a healthy bearing) up to ``max_frequency_hz``.
    matches : ``markers`` matched against ``envelope`` (:func:`~rotorlab.signal.match_peaks`).
    compliance_matches : the ball-pass harmonics Z·f_c (1–3) matched against
        ``spectrum``: the varying-compliance vibration every bearing has.
    tolerance_hz : search half-width used for both matches, Hz.
    max_frequency_hz : right end of the envelope-spectrum plot and of the markers, Hz.
    healthy : the healthy bearing at the same operating point, analysed with the same
        envelope band, or None.
    """

    defect: str
    label: str
    time: np.ndarray
    signal: np.ndarray
    quantity: str
    unit: str
    fs: float
    noise_rms: float
    frequencies: BearingFrequencies
    spectrum: Spectrum
    envelope: EnvelopeSpectrum
    family: str
    markers: FaultMarkers
    matches: PeakMatches
    compliance_matches: PeakMatches
    tolerance_hz: float
    max_frequency_hz: float
    healthy: DefectSpectra | None = None

    @property
    def band_hz(self) -> tuple[float, float]:
        """The envelope band (f_lo, f_hi), Hz."""
        lo, hi = np.asarray(self.envelope.band_hz, dtype=float)
        return float(lo), float(hi)

    def band_text(self) -> str:
        """E.g. "2.00–8.00 kHz (user)" or "… (spectral kurtosis, SK = 25.1)"."""
        lo, hi = self.band_hz
        src = self.envelope.band_source
        if self.envelope.band_selection is not None:
            src += f", SK = {float(self.envelope.band_selection.kurtosis):.1f}"
        return f"{lo / 1e3:.2f}–{hi / 1e3:.2f} kHz ({src})"


def envelope_max_frequency(freqs: BearingFrequencies) -> float:
    """Right end of an envelope-spectrum plot, Hz: 10 % above the highest of the lines the
    markers draw (3×BPFI + f_i is the highest for a fixed outer ring)."""
    top = max(3 * freqs.bpfi + abs(freqs.inner_hz), 3 * freqs.bsf2 + freqs.ftf,
              3 * freqs.bpfo + abs(freqs.outer_hz))
    return 1.1 * float(top)


def _family(defect: str) -> str:
    return "outer" if defect == "none" else defect


def defect_spectra(sim, defect: str, *, band=None, healthy=None, channel: int = 1,
                   decimate: int = 1, noise_rms: float = 0.0, seed: int = 0,
                   n_harmonics: int = 3,
                   n_sidebands: int = 1, tolerance_hz: float | None = None,
                   min_snr_db: float = 10.0, label: str | None = None) -> DefectSpectra:
    """Analyse the journal acceleration of ``sim`` (a :class:`~rotorlab.sim.BearingSimulation`)
    for plotting: amplitude spectrum, envelope spectrum, the lines of ``defect`` ("outer",
    "inner", "ball" or "none") and which of them the envelope spectrum shows.

    band : envelope band (f_lo, f_hi) in Hz, or None / "kurtogram" to choose it by spectral
        kurtosis (:func:`~rotorlab.signal.envelope_spectrum`).
    healthy : the simulation of the same bearing without the defect, or None; it is analysed
        with the band used here, so that both envelopes look through the same window.
    channel : 0 (x) or 1 (y, the load direction, default) of ``sim.acceleration``.
    decimate : analyse at ``sim.fs / decimate`` after :func:`anti_alias_decimate`. The
        simulation samples the state at instants; the sharp strikes of a spall have content
        above fs/2, which then folds back near fs/2. There it changes from impact to impact
        with where the impact falls between samples, so its envelope beats with the sample
        grid, and the spectral kurtosis prefers such a band. Simulating at 2·fs and
        decimating by 2 removes those false lines (at the defaults the RK4 step is the
        same, so it costs little).
    noise_rms : Gaussian sensor noise added to the signal, m/s² rms (seeded by ``seed``; the
        healthy signal gets ``seed + 1``). A simulation has no noise floor, and without one
        the spectral kurtosis is large wherever a weak but impulsive component lives.
    n_harmonics, n_sidebands : lines per family (:func:`~rotorlab.signal.fault_markers`).
    tolerance_hz : half-width of the peak search, Hz; default two frequency bins, but less
        than half the sideband spacing.
    min_snr_db : how far above the local background a peak must stand (dB).
    """
    if defect not in DEFECT_KINDS:
        raise ValueError(f"defect={defect!r}: it must be one of {', '.join(DEFECT_KINDS)}")
    if channel not in (0, 1):
        raise ValueError(f"channel={channel!r}: it must be 0 (x) or 1 (y)")
    noise_rms = float(noise_rms)
    if not np.isfinite(noise_rms) or noise_rms < 0.0:
        raise ValueError(f"noise_rms={noise_rms!r} m/s²: it must be finite and >= 0")
    if isinstance(decimate, bool) or not float(decimate).is_integer() or decimate < 1:
        raise ValueError(f"decimate={decimate!r}: it must be an integer >= 1")
    decimate = int(decimate)
    x = anti_alias_decimate(np.array(sim.acceleration[channel], dtype=float), decimate)
    if noise_rms > 0.0:
        x = x + np.random.default_rng(seed).normal(0.0, noise_rms, x.size)
    fs = float(sim.fs) / decimate
    freqs = sim.frequencies
    fmax = envelope_max_frequency(freqs)
    spec = spectrum(x, fs)
    env = envelope_spectrum(x, fs, band=band)
    family = _family(defect)
    markers = fault_markers(freqs, family, n_harmonics=n_harmonics, n_sidebands=n_sidebands,
                            max_frequency=fmax)
    df = spec.resolution_hz
    if tolerance_hz is None:
        tolerance_hz = 2.0 * df
        fm = markers.lines.modulation_hz
        if fm > 0.0 and n_sidebands > 0:
            tolerance_hz = max(min(tolerance_hz, 0.45 * fm), 0.6 * df)
    matches = match_peaks(env, markers, tolerance_hz, min_snr_db=min_snr_db)
    bpf = fault_markers(freqs, "outer", n_harmonics=3, n_sidebands=0)
    compliance = match_peaks(spec, bpf, tolerance_hz, min_snr_db=min_snr_db)
    twin = None
    if healthy is not None:
        lo, hi = np.asarray(env.band_hz, dtype=float)
        twin = defect_spectra(healthy, "none", band=(float(lo), float(hi)), channel=channel,
                              decimate=decimate, noise_rms=noise_rms, seed=seed + 1,
                              n_harmonics=n_harmonics, n_sidebands=n_sidebands,
                              tolerance_hz=tolerance_hz,
                              min_snr_db=min_snr_db, label="healthy bearing")
        # the healthy record is matched against the damaged bearing's lines too
        twin = _replace_matches(twin, family, markers, tolerance_hz, min_snr_db)
    axis = "xy"[channel]
    direction = "load direction" if channel else "across the load"
    return DefectSpectra(
        defect=defect,
        label=label or ("healthy bearing" if defect == "none" else f"{defect} defect"),
        time=np.asarray(sim.time, dtype=float)[::decimate],
        signal=x,
        quantity=f"acceleration of the journal, {axis} ({direction})",
        unit="m/s²",
        fs=fs,
        noise_rms=noise_rms,
        frequencies=freqs,
        spectrum=spec,
        envelope=env,
        family=family,
        markers=markers,
        matches=matches,
        compliance_matches=compliance,
        tolerance_hz=float(tolerance_hz),
        max_frequency_hz=fmax,
        healthy=twin,
    )


def _replace_matches(result: DefectSpectra, family, markers, tol, min_snr_db) -> DefectSpectra:
    return replace(result, family=family, markers=markers,
                   matches=match_peaks(result.envelope, markers, tol, min_snr_db=min_snr_db))


