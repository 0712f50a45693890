"""FRF estimation from impact-test records: H1, H2 and the coherence over the averages, the
force and exponential windows, the three forms of an FRF and the exponential window's added
damping.

An impact record is a transient that has (nearly) died out within the record, so each average
is transformed whole, with one DFT and no overlapping segments (a Welch average would cut the
transient into pieces that no longer see the same force). The spectra are averaged over the
hits (Ewins, Modal Testing, 2000; Bendat & Piersol, Random Data, 2010):

    S_ff = ⟨|F|²⟩,  S_xx = ⟨|X|²⟩,  S_fx = ⟨F̄ X⟩,  S_xf = conj(S_fx),
    H1 = S_fx / S_ff,  H2 = S_xx / S_xf,  γ² = |S_fx|² / (S_ff S_xx) = H1 / H2.

H1 is unbiased by noise on the response and H2 by noise on the force; γ² is 1 for a noise-free
linear system and falls where the noise is comparable with the signal.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.fft as sfft

from .. import _validate as v

__all__ = [
    "ESTIMATORS",
    "FRFEstimate",
    "KINDS",
    "convert_frf",
    "estimate_frf",
    "exponential_window_correction",
]

#: The forms of an FRF and their units for a translation per force (those of
#: :data:`rotorlab.linear.frf.KINDS`): receptance x/F, mobility v/F, inertance a/F.
KINDS = {"receptance": "m/N", "mobility": "m/(N·s)", "inertance": "m/(N·s²)"}
#: The power of iω that takes a receptance to each form: mobility = iω α, inertance = −ω² α.
_POWER = {"receptance": 0, "mobility": 1, "inertance": 2}
#: The FRF estimators.
ESTIMATORS = ("H1", "H2")
#: The fastest sampling rate accepted, Hz (far above any accelerometer's).
MAX_SAMPLING_RATE = 1e9
#: The force window refuses nothing but warns when the force it cuts off reaches this
#: fraction of the pulse's peak: above any noise floor a usable record has, so what it cuts
#: is part of the hit (a window shorter than the pulse) or a second hit.
_CUT_FORCE_WARNING = 0.1


@dataclass(frozen=True)
class FRFEstimate:
    """FRFs estimated from impact-test records, made by :func:`estimate_frf`.

    Attributes
    ----------
    frequency_hz : ndarray
        (n_f,) frequencies of the DFT bins, Hz: 0, fs/n_t, …, fs/2 (n_f = n_t // 2 + 1).
    values : ndarray
        (n_points, n_f) complex FRF of every response point to the force, in :attr:`units`.
    coherence : ndarray
        (n_points, n_f) ordinary coherence γ² in [0, 1] over the averages (1 by construction
        for a single average; 0 where the force or the response has no energy).
    estimator : str
        "H1" or "H2".
    kind : str
        "receptance", "mobility" or "inertance": what :attr:`values` are.
    exponential_tau : float or None
        Time constant τ of the exponential window e^(−t/τ) applied to both channels, s
        (None: none). It adds 1/τ to every mode's decay rate; see
        :func:`exponential_window_correction`.
    force_window : float or None
        Length of the rectangular force window centred on each hit's peak, s (None: none).
    n_averages : int
        Number of hits averaged.
    force_spectrum : ndarray
        (n_f,) RMS over the averages of the windowed force's Fourier transform, N/Hz
        (dt × DFT: an impulse of I N·s gives I at low frequency). The FRF is trustworthy
        where it is well above zero: above 1 % of its peak, say, the band the hammer tip
        excites.
    """

    frequency_hz: np.ndarray
    values: np.ndarray
    coherence: np.ndarray
    estimator: str
    kind: str
    exponential_tau: float | None
    force_window: float | None
    n_averages: int
    force_spectrum: np.ndarray

    @property
    def units(self) -> str:
        """Unit of :attr:`values` for a translation per force: "m/N", "m/(N·s)" or
        "m/(N·s²)"."""
        return KINDS[self.kind]

    @property
    def magnitude(self) -> np.ndarray:
        """|H(f)|, in :attr:`units`."""
        return np.abs(self.values)

    @property
    def phase(self) -> np.ndarray:
        """Phase of H(f), rad, in (−π, π]."""
        return np.angle(self.values)

    def as_kind(self, kind: str) -> FRFEstimate:
        """The same estimate in another form of FRF (Table 5.1 of the thesis).

        Parameters
        ----------
        kind : {"receptance", "mobility", "inertance"}
            The form wanted.

        Returns
        -------
        FRFEstimate
            A copy with :attr:`values` converted by :func:`convert_frf` and :attr:`kind` set.
            A conversion that divides by iω (to a form lower in receptance → mobility →
            inertance) drops the 0 Hz bin, where it is infinite: :attr:`frequency_hz`,
            :attr:`coherence` and :attr:`force_spectrum` lose that bin too. The coherence is
            unchanged (a deterministic factor per bin cancels in it).

        Raises
        ------
        ValueError
            If ``kind`` is not one of the three forms.
        """
        v.choice("kind", kind, tuple(KINDS))
        keep = slice(None)
        if _POWER[kind] < _POWER[self.kind] and self.frequency_hz.size and \
                self.frequency_hz[0] == 0.0:
            keep = slice(1, None)
        f = self.frequency_hz[keep]
        # not convert_frf: an estimate may hold NaN where an estimator is undefined (it
        # warned then), and those bins stay NaN in every form
        values = self.values[:, keep] * _factor(f, _POWER[kind] - _POWER[self.kind])
        return dataclasses.replace(self, frequency_hz=f, values=values,
                                   coherence=self.coherence[:, keep], kind=kind,
                                   force_spectrum=self.force_spectrum[keep])


def _frequency_axis(name: str, value) -> np.ndarray:
    f = v.real_array(name, value, "Hz")
    if f.ndim != 1 or f.size == 0 or np.any(f < 0.0) or np.any(f > v.MAX_FREQUENCY):
        raise ValueError(f"{name}={value!r:.80}: it must be a non-empty 1-D array of "
                         f"frequencies in [0, {v.MAX_FREQUENCY:g}] Hz")
    return f


def convert_frf(values, frequency_hz, from_kind: str, to_kind: str) -> np.ndarray:
    """Convert an FRF between receptance, mobility and inertance.

    Receptance α = X/F, mobility Y = V/F = iω α, inertance A = −ω² α (Ewins 2000; the
    thesis's Table 5.1 writes A = ω² α, the magnitude: the minus sign is the 180° between
    acceleration and displacement), with ω = 2π f.

    Parameters
    ----------
    values : array_like
        (..., n_f) FRF values, real or complex, frequency last, in the unit of ``from_kind``
        (:data:`KINDS`).
    frequency_hz : array_like
        (n_f,) frequencies of the last axis of ``values``, Hz, each in [0, 1e7].
    from_kind, to_kind : {"receptance", "mobility", "inertance"}
        The form given and the form wanted.

    Returns
    -------
    ndarray
        Complex array of the shape of ``values``, in the unit of ``to_kind``.

    Raises
    ------
    TypeError
        If ``values`` is not an array of numbers or a kind is not a string.
    ValueError
        If a kind is unknown, an entry is not finite, the shapes disagree, or the conversion
        divides by iω (to a form lower in receptance → mobility → inertance) while
        ``frequency_hz`` holds 0 Hz, where the result is infinite: drop that bin first (or
        use :meth:`FRFEstimate.as_kind`, which drops it).
    """
    v.choice("from_kind", from_kind, tuple(KINDS))
    v.choice("to_kind", to_kind, tuple(KINDS))
    h = v.complex_array("values", values)
    f = _frequency_axis("frequency_hz", frequency_hz)
    if h.ndim == 0 or h.shape[-1] != f.size:
        raise ValueError(f"values has shape {h.shape}: its last axis must hold the "
                         f"{f.size} frequencies of frequency_hz")
    power = _POWER[to_kind] - _POWER[from_kind]
    if power < 0 and np.any(f == 0.0):
        j = int(np.flatnonzero(f == 0.0)[0])
        raise ValueError(f"converting {from_kind} to {to_kind} divides by (iω)^{-power}, "
                         f"infinite at frequency_hz[{j}] = 0 Hz: drop that bin first "
                         f"(values[..., {j + 1}:], frequency_hz[{j + 1}:] for a leading 0 Hz), "
                         "or use FRFEstimate.as_kind, which drops it")
    return h * _factor(f, power)


def _factor(frequency_hz: np.ndarray, power: int) -> np.ndarray:
    """(iω)^power at every frequency: the factor from one form of FRF to another."""
    return (2j * math.pi * frequency_hz) ** power


def _force_window_mask(force: np.ndarray, fs: float, length: float) -> np.ndarray:
    """(n_avg, n_t) True inside the rectangular window of ``length`` s centred on each
    record's largest |force| sample, and the warning when it cuts off a sizeable force."""
    n_t = force.shape[-1]
    peak = np.argmax(np.abs(force), axis=-1)
    half = 0.5 * length * fs  # samples
    # a tolerance of 1e-9 sample keeps a window of exactly k samples from losing its edges
    # to rounding
    mask = np.abs(np.arange(n_t)[None, :] - peak[:, None]) <= half + 1e-9
    cut = np.where(mask, 0.0, np.abs(force)).max(axis=-1)
    top = np.abs(force[np.arange(force.shape[0]), peak])
    ratio = cut / top
    worst = int(np.argmax(ratio))
    if ratio[worst] > _CUT_FORCE_WARNING:
        warnings.warn(f"force_window={length:.6g} s cuts off a force of {ratio[worst]:.0%} of "
                      f"the peak in average {worst} (a window shorter than the pulse, or a "
                      "second hit): the response still holds its effect, so the FRF is wrong "
                      "there; lengthen the window or drop that average", RuntimeWarning,
                      stacklevel=3)
    return mask


def _ratio(num: np.ndarray, den: np.ndarray, estimator: str) -> np.ndarray:
    """num / den with the bins where den is exactly 0 set to NaN, and a warning saying how
    many (an estimator undefined there, never a silent number)."""
    zero = den == 0.0
    if not zero.any():
        return num / den
    out = np.full(np.broadcast_shapes(num.shape, den.shape), np.nan + 0j)
    np.divide(num, den, out=out, where=~zero)
    zero = np.broadcast_to(zero, out.shape)
    point, bin_ = np.argwhere(zero)[0]
    warnings.warn(f"{estimator} is undefined (NaN) at {int(zero.sum())} bin(s), first at "
                  f"point {point}, bin {bin_}: its denominator, the "
                  + ("force's auto-spectrum" if estimator == "H1" else
                     "response–force cross-spectrum")
                  + " is exactly 0 there (a channel without signal in that band?)",
                  RuntimeWarning, stacklevel=3)
    return out


def _auto_spectrum(spec: np.ndarray) -> np.ndarray:
    """Σ over the first axis of |spec|², from a float view of the complex array (C-ordered,
    as rfft returns it)."""
    pairs = np.ascontiguousarray(spec).view(np.float64)
    sq = np.einsum("a...,a...->...", pairs, pairs)
    return sq.reshape(*sq.shape[:-1], -1, 2).sum(axis=-1)


def estimate_frf(force, response, fs: float, *, estimator: str = "H1", force_window=None,
                 exponential_tau=None, kind: str = "inertance") -> FRFEstimate:
    """FRFs and coherence from impact-test records averaged over several hits.

    Each average is transformed whole (one DFT per record, no overlapping segments: the
    impact response is a transient), after the windows; the auto- and cross-spectra are
    averaged over the hits and H1 = S_fx/S_ff, H2 = S_xx/S_xf, γ² = |S_fx|²/(S_ff S_xx).

    Parameters
    ----------
    force : array_like
        (n_avg, n_t) hammer force of every hit, N, real and finite; no record may be zero.
    response : array_like
        (n_avg, n_points, n_t) responses of every point to each hit, sampled with the
        force: acceleration, m/s², for ``kind="inertance"`` (velocity, m/s, for
        "mobility"; displacement, m, for "receptance").
    fs : float
        Sampling rate, Hz, in (0, 1e9].
    estimator : {"H1", "H2"}, optional
        H1 (default: unbiased by noise on the response, the usual choice for impact tests)
        or H2 (unbiased by noise on the force).
    force_window : float or None, optional
        Length of a rectangular force window, s, in (0, n_t/fs]: the force is kept within
        ±length/2 of each record's largest |force| sample and set to zero elsewhere,
        removing the load cell's noise away from the hit. Default None (no window). A
        RuntimeWarning is raised when the force cut off reaches 10 % of the peak (the
        window is shorter than the pulse, or the record holds a second hit).
    exponential_tau : float or None, optional
        Time constant τ of the exponential window w(t) = e^(−t/τ) (t from the record's first
        sample), s, in [1/fs, 1e9], applied to force and response alike: it forces a
        response that outlasts the record to decay inside it (no leakage), at the price of
        an added decay rate 1/τ in every mode (:func:`exponential_window_correction`).
        Default None (no window).
    kind : {"receptance", "mobility", "inertance"}, optional
        What ``response`` measures, hence what the FRF is; default "inertance"
        (accelerometers). :meth:`FRFEstimate.as_kind` converts.

    Returns
    -------
    FRFEstimate
        The FRF of every point and its coherence at the n_t // 2 + 1 DFT bins.

    Raises
    ------
    TypeError
        If an array is not real, or a setting has the wrong type.
    ValueError
        If the shapes disagree (named with both shapes), a setting is out of range (a window
        longer than the record included), an entry is not finite, or a force record is zero
        everywhere (no hit recorded).

    Warns
    -----
    RuntimeWarning
        If the force window cuts off a sizeable force (see ``force_window``), or an
        estimator's denominator is exactly 0 at some bin (those values are NaN).

    Notes
    -----
    Because both channels get the same exponential window and the response is a convolution
    of the force, the windowed records are exactly those of a system whose impulse response
    is h(t)e^(−t/τ): every pole λ moves to λ − 1/τ, which is why the correction of the
    identified damping is exact in the decay rate. Where the window starts does not matter
    for the FRF: a later origin is a constant factor, the same on both channels. With a
    single average γ² is 1 at every
    bin and says nothing; the noise tests need several.
    """
    fs = v.bounded("fs", fs, MAX_SAMPLING_RATE, "Hz", kind="positive")
    v.choice("estimator", estimator, ESTIMATORS)
    v.choice("kind", kind, tuple(KINDS))
    f = v.real_array("force", force, "N")
    x = v.real_array("response", response)
    if f.ndim != 2:
        raise ValueError(f"force has shape {f.shape}: it must be (n_avg, n_t), one record "
                         "per hit")
    if x.ndim != 3:
        raise ValueError(f"response has shape {x.shape}: it must be (n_avg, n_points, n_t), "
                         "the records of every point for each hit")
    n_avg, n_t = f.shape
    if x.shape[0] != n_avg or x.shape[2] != n_t or x.shape[1] == 0 or n_avg == 0:
        raise ValueError(f"force has shape {f.shape} and response {x.shape}: they must be "
                         "(n_avg, n_t) and (n_avg, n_points, n_t) with the same n_avg ≥ 1 "
                         "and n_t, and n_points ≥ 1")
    if n_t < 2:
        raise ValueError(f"the records hold n_t={n_t} sample(s): at least 2 are needed")
    v.allocation("response", x.shape, x.size, 16)  # the spectra: complex, as large as x
    silent = ~np.any(f != 0.0, axis=-1)
    if silent.any():
        raise ValueError(f"force[{int(np.argmax(silent))}] is zero everywhere: that average "
                         "recorded no hit")
    duration = n_t / fs
    if force_window is not None:
        force_window = v.in_range("force_window", force_window, 0.0, duration, "s",
                                  low_open=True)
        f = np.where(_force_window_mask(f, fs, force_window), f, 0.0)
    if exponential_tau is not None:
        # below one sample the window is a single nonzero sample: no record left
        exponential_tau = v.in_range("exponential_tau", exponential_tau, 1.0 / fs, 1e9, "s")
        w = np.exp(-np.arange(n_t) / (fs * exponential_tau))
        f = f * w
        x = x * w
    big_f = sfft.rfft(f, axis=-1)  # (n_avg, n_f)
    big_x = sfft.rfft(x, axis=-1)  # (n_avg, n_points, n_f)
    # the averages over the hits as contractions (einsum), the auto-spectra on the real and
    # imaginary parts side by side (a float view): no temporary as large as the records
    s_ff = _auto_spectrum(big_f) / n_avg  # (n_f,)
    s_xx = _auto_spectrum(big_x) / n_avg  # (n_points, n_f)
    s_fx = np.einsum("af,apf->pf", big_f.conj(), big_x) / n_avg  # (n_points, n_f)
    if estimator == "H1":
        values = _ratio(s_fx, s_ff[None, :], "H1")
    else:
        values = _ratio(s_xx.astype(complex), s_fx.conj(), "H2")
    den = s_ff[None, :] * s_xx
    coherence = np.zeros(den.shape)
    np.divide(s_fx.real**2 + s_fx.imag**2, den, out=coherence, where=den > 0.0)
    # Cauchy–Schwarz bounds γ² by 1; rounding can exceed it by an ulp or so
    np.minimum(coherence, 1.0, out=coherence)
    frequency = sfft.rfftfreq(n_t, 1.0 / fs)
    return FRFEstimate(frequency, values, coherence, estimator, kind,
                       None if exponential_tau is None else float(exponential_tau),
                       None if force_window is None else float(force_window), n_avg,
                       np.sqrt(s_ff) / fs)


def exponential_window_correction(frequency_hz, damping_ratio, tau):
    """Remove the damping an exponential window added to identified modes.

    The window e^(−t/τ) multiplies the impulse response of every mode, so a mode's
    identified pole is λ_id = λ − 1/τ: its decay rate σ = −Re λ grows by 1/τ and its damped
    frequency ω_d = Im λ is unchanged. From an identified natural frequency f = |λ_id|/2π
    and damping ratio ζ_id = σ_id/|λ_id| (what pole-based identification reports):

        σ_id = 2πf ζ_id,  ω_d = 2πf √(1 − ζ_id²),  σ = σ_id − 1/τ,  ζ = σ / √(σ² + ω_d²),

    exact for the decay rate; to first order in 1/(τω), ζ ≈ ζ_id − 1/(τ · 2πf).

    Parameters
    ----------
    frequency_hz : array_like
        Identified natural frequencies |λ_id|/2π, Hz, each > 0.
    damping_ratio : array_like
        Identified damping ratios ζ_id, each in [0, 1), broadcasting with ``frequency_hz``.
    tau : float or array_like
        The window's time constant, s, each > 0 (:attr:`FRFEstimate.exponential_tau`),
        broadcasting with the others.

    Returns
    -------
    float or ndarray
        The damping ratio of the unwindowed structure, of the broadcast shape (a float for
        scalar arguments). The true natural frequency is √(σ² + ω_d²)/2π, below ``f`` by
        second order in 1/(τω); it is not returned.

    Raises
    ------
    TypeError
        If an argument is not real.
    ValueError
        If an argument is out of range or not finite, the shapes do not broadcast, or the
        window's decay rate 1/τ exceeds the identified one σ_id (the corrected damping would
        be negative: τ is not the window the records were processed with, or the mode's
        damping was misidentified).
    """
    f = v.real_array("frequency_hz", frequency_hz, "Hz", positive_only=True)
    zeta = v.real_array("damping_ratio", damping_ratio)
    t = v.real_array("tau", tau, "s", positive_only=True)
    v.broadcastable(("frequency_hz", f), ("damping_ratio", zeta), ("tau", t))
    if np.any((zeta < 0.0) | (zeta >= 1.0)):
        bad = zeta[(zeta < 0.0) | (zeta >= 1.0)].ravel()[0]
        raise ValueError(f"damping_ratio contains {bad:.6g}: every entry must lie in [0, 1) "
                         "(an oscillating mode)")
    f, zeta, t = np.broadcast_arrays(f, zeta, t)
    w_n = 2.0 * math.pi * f
    sigma_id = zeta * w_n
    w_d = w_n * np.sqrt(1.0 - zeta**2)
    sigma = sigma_id - 1.0 / t
    if np.any(sigma < 0.0):
        i = np.unravel_index(int(np.argmin(sigma)), sigma.shape) if sigma.ndim else ()
        raise ValueError(f"the window's decay rate 1/tau = {1.0 / t[i]:.6g} 1/s exceeds the "
                         f"identified one 2π·f·ζ = {sigma_id[i]:.6g} 1/s (f = {f[i]:.6g} Hz, "
                         f"damping_ratio = {zeta[i]:.6g}): the corrected damping would be "
                         "negative; check tau and the identified damping")
    out = sigma / np.hypot(sigma, w_d)
    return float(out) if out.ndim == 0 else out
