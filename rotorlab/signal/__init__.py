"""Signal processing of vibration records: amplitude spectrum, Welch PSD, spectral kurtosis
and envelope spectrum, and bearing-fault markers matched against spectral peaks.

Signals are arrays (n_t,) or (n_channels, n_t) — time last — sampled at ``fs`` Hz;
frequencies are in Hz; amplitude spectra are single-sided 0-peak.
"""

from .._dsp import anti_alias_decimate
from .envelope import (
    BandSelection,
    EnvelopeSpectrum,
    SpectralKurtosis,
    envelope_spectrum,
    select_band,
    spectral_kurtosis,
)
from .markers import FaultMarkers, PeakMatches, fault_markers, match_peaks
from .order_tracking import (
    AngleSignal,
    OrderCut,
    OrderMap,
    OrderSpectrum,
    order_cut,
    order_map,
    order_spectrum,
    resample_angle,
    tacho_to_angle,
)
from .runup_analysis import NaturalFrequencyLines, OrderLine, RunupAnalysis, runup_analysis
from .spectrum import PowerSpectralDensity, Spectrum, psd, spectrum
from .stft import Ridge, STFTCampbell, stft_campbell

__all__ = [
    "AngleSignal",
    "BandSelection",
    "EnvelopeSpectrum",
    "FaultMarkers",
    "NaturalFrequencyLines",
    "OrderCut",
    "OrderLine",
    "OrderMap",
    "OrderSpectrum",
    "PeakMatches",
    "PowerSpectralDensity",
    "Ridge",
    "RunupAnalysis",
    "STFTCampbell",
    "SpectralKurtosis",
    "Spectrum",
    "anti_alias_decimate",
    "envelope_spectrum",
    "fault_markers",
    "match_peaks",
    "order_cut",
    "order_map",
    "order_spectrum",
    "psd",
    "resample_angle",
    "runup_analysis",
    "select_band",
    "spectral_kurtosis",
    "spectrum",
    "stft_campbell",
    "tacho_to_angle",
]

#: The architecture's name for computed order tracking: the order spectrum of a signal
#: resampled at constant shaft-angle increments.
order_track = order_spectrum
__all__.append("order_track")
